//! `bitmaps`: glBitmap at raster positions from glRasterPos and glWindowPos (§2.13, §3.7).
//! Over a depth-tested backdrop (a smooth quad and a tilted one), bitmaps of widths 1 to 64
//! unpacked with alignments 1, 2, 4 and 8, MSB and LSB first, with skip rows / pixels and a
//! row length; runs of glyph-like cells advanced by xmove; a raster position clipped away
//! (its bitmaps draw nothing and glBitmap(0, 0, …, NULL) does not move it); a valid one
//! moved by glBitmap(0, 0, …, NULL); glWindowPos partly outside the window; blended bitmaps;
//! and a raster colour lit by a directional light under a rotated modelview.
//!
//! Mesa draws consecutive bitmaps of one colour as one textured quad, so where two of them
//! overlap a pixel gets one fragment, not two, and draws that quad with the state of the
//! moment its cache is flushed: the blended bitmaps here do not overlap each other, and a
//! glFlush precedes every state change that bitmaps drawn before it must not see.

use super::{begin_frame, light};
use crate::gl::{self, Gl};

/// A bitmap's client bytes for `w` × `h` bits `set(i, j)` (j from the bottom) laid out with
/// `align`, MSB or LSB first, `skip` (rows, pixels) of padding bits and `row_len` bits a row
/// (0: the width).
fn pack(
    w: usize,
    h: usize,
    align: usize,
    lsb: bool,
    skip: (usize, usize),
    row_len: usize,
    set: impl Fn(usize, usize) -> bool,
) -> Vec<u8> {
    let l = if row_len > 0 { row_len } else { w };
    let k = align * l.div_ceil(8 * align);
    let mut out = vec![0u8; k * (skip.0 + h)];
    for j in 0..h {
        for i in 0..w {
            if set(i, j) {
                let bit = skip.1 + i;
                let mask = if lsb {
                    1 << (bit % 8)
                } else {
                    0x80 >> (bit % 8)
                };
                out[(skip.0 + j) * k + bit / 8] |= mask;
            }
        }
    }
    out
}

fn store(g: &Gl, align: i32, lsb: bool, skip: (i32, i32), row_len: i32) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.PixelStorei(gl::UNPACK_ALIGNMENT, align);
        g.PixelStorei(gl::UNPACK_LSB_FIRST, lsb as i32);
        g.PixelStorei(gl::UNPACK_SKIP_ROWS, skip.0);
        g.PixelStorei(gl::UNPACK_SKIP_PIXELS, skip.1);
        g.PixelStorei(gl::UNPACK_ROW_LENGTH, row_len);
    }
}

/// A ring: set where the distance from the centre is between 0.55 and 0.95 of the radius.
fn ring(w: usize, h: usize) -> impl Fn(usize, usize) -> bool {
    move |i, j| {
        let (x, y) = (
            (i as f32 + 0.5) / w as f32 * 2.0 - 1.0,
            (j as f32 + 0.5) / h as f32 * 2.0 - 1.0,
        );
        let r = (x * x + y * y).sqrt();
        (0.55..0.95).contains(&r)
    }
}

/// A glyph-like cell pattern varying with `c`.
fn glyph(c: usize) -> impl Fn(usize, usize) -> bool {
    move |i, j| (i * 7 + j * 3 + c * 5) % 11 < 5 || i == 0 || j == 12
}

pub fn bitmaps(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.05, 0.05, 0.1, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        g.Enable(gl::DEPTH_TEST);

        // Backdrop: a smooth quad at z 0 (window depth 0.5) and a tilted quad crossing it.
        g.Begin(gl::QUADS);
        g.Color3f(0.2, 0.3, 0.5);
        g.Vertex3f(4.3, 4.7, 0.0);
        g.Color3f(0.5, 0.2, 0.3);
        g.Vertex3f(251.6, 4.7, 0.0);
        g.Color3f(0.3, 0.5, 0.2);
        g.Vertex3f(251.6, 251.2, 0.0);
        g.Color3f(0.4, 0.4, 0.4);
        g.Vertex3f(4.3, 251.2, 0.0);
        g.End();
        g.Begin(gl::QUADS);
        g.Color3f(0.6, 0.6, 0.1);
        g.Vertex3f(130.2, 150.3, 0.9);
        g.Vertex3f(250.4, 150.3, -0.9);
        g.Vertex3f(250.4, 250.6, -0.9);
        g.Vertex3f(130.2, 250.6, 0.9);
        g.End();

        // Rings of every width class, each with another alignment and bit order; z 0.3 in
        // front of the backdrop (eye z 0.3 → window depth 0.35).
        let sizes = [
            (1usize, 9usize),
            (7, 7),
            (8, 8),
            (9, 11),
            (13, 13),
            (17, 15),
            (33, 29),
            (64, 48),
        ];
        let mut x = 8.3f32;
        for (k, &(bw, bh)) in sizes.iter().enumerate() {
            let align = [1usize, 2, 4, 8][k % 4];
            let lsb = k % 3 == 1;
            store(g, align as i32, lsb, (0, 0), 0);
            let bits = pack(bw, bh, align, lsb, (0, 0), 0, ring(bw, bh));
            g.Color3f(1.0, 0.3 + 0.08 * k as f32, 0.1);
            g.RasterPos3f(x, 10.2, 0.3);
            g.Bitmap(bw as i32, bh as i32, 0.0, 0.0, 0.0, 0.0, bits.as_ptr());
            x += bw as f32 + 4.0;
        }

        // A sub-image: skip 3 rows and 5 pixels of a 40-bit-wide source, 24 × 20 of it, with
        // the origin inside the bitmap (xorig, yorig).
        store(g, 4, false, (3, 5), 40);
        let bits = pack(24, 20, 4, false, (3, 5), 40, |i, j| {
            (i / 3 + j / 3) % 2 == 0
        });
        g.Color3f(0.1, 1.0, 0.9);
        g.RasterPos3f(30.6, 95.4, 0.5);
        g.Bitmap(24, 20, 6.25, 4.5, 0.0, 0.0, bits.as_ptr());

        // A line of glyph cells, advanced by xmove (8 × 13 cells, 9 pixels apart), then a
        // second line reached by glBitmap(0, 0, …, NULL) moving down and back.
        store(g, 1, false, (0, 0), 0);
        g.Color3f(1.0, 1.0, 0.6);
        g.RasterPos3f(12.2, 222.3, 0.4);
        for c in 0..12 {
            let bits = pack(8, 13, 1, false, (0, 0), 0, glyph(c));
            g.Bitmap(8, 13, 0.0, 3.0, 9.0, 0.0, bits.as_ptr());
        }
        g.Bitmap(0, 0, 0.0, 0.0, -9.0 * 12.0, -17.0, std::ptr::null());
        for c in 0..12 {
            let bits = pack(8, 13, 1, false, (0, 0), 0, glyph(c + 3));
            g.Bitmap(8, 13, 0.0, 3.0, 9.0, 0.0, bits.as_ptr());
        }

        // Bitmaps partly behind the tilted quad: depth 0.5 − 0.5·0.2 = 0.4 against its
        // 0.05 … 0.95 slope.
        let big = pack(64, 40, 1, false, (0, 0), 0, |i, j| (i + j) % 4 != 0);
        g.Color3f(0.9, 0.2, 0.9);
        g.RasterPos3f(150.4, 170.3, 0.2);
        g.Bitmap(64, 40, 0.0, 0.0, 0.0, 0.0, big.as_ptr());

        // A raster position clipped away (x < 0): invalid, so the bitmap draws nothing and
        // the NULL move does not bring it back into view.
        g.RasterPos2f(-20.0, 120.0);
        g.Bitmap(0, 0, 0.0, 0.0, 60.0, 0.0, std::ptr::null());
        g.Bitmap(64, 40, 0.0, 0.0, 0.0, 0.0, big.as_ptr());
        // A valid one moved by a NULL bitmap first.
        g.Color3f(0.3, 0.9, 0.3);
        g.RasterPos3f(100.3, 60.2, 0.4);
        g.Bitmap(0, 0, 0.0, 0.0, 35.5, 12.25, std::ptr::null());
        let r = pack(33, 29, 1, false, (0, 0), 0, ring(33, 29));
        g.Bitmap(33, 29, 0.0, 0.0, 0.0, 0.0, r.as_ptr());

        // glWindowPos: window coordinates directly, partly left of the window, and at the top.
        g.Color3f(0.95, 0.6, 0.2);
        g.WindowPos3f(-20.7, 140.2, 0.2);
        g.Bitmap(64, 40, 0.0, 0.0, 0.0, 0.0, big.as_ptr());
        g.WindowPos2f(200.6, 240.3);
        g.Bitmap(33, 29, 0.0, 0.0, 0.0, 0.0, r.as_ptr());

        // Blended: alpha 0.5 over the backdrop, bitmaps side by side (no overlap). Mesa
        // keeps small bitmaps (≤ 32 rows) in a cache drawn at its next flush with the state
        // of that moment, so glFlush comes before each state change that bitmaps must not see.
        g.Flush();
        g.Enable(gl::BLEND);
        g.BlendFunc(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.Color4f(1.0, 1.0, 1.0, 0.5);
        g.RasterPos3f(80.3, 130.2, 0.6);
        for _ in 0..3 {
            g.Bitmap(33, 29, 0.0, 0.0, 36.0, 0.0, r.as_ptr());
        }
        g.Flush();
        g.Disable(gl::BLEND);

        // A lit raster colour: a directional light and a specular material under a rotated
        // modelview (the lit colour does not depend on the position then), drawn unlit.
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        light(g, gl::LIGHT0, gl::POSITION, [0.3, 0.5, 0.8, 0.0]);
        light(g, gl::LIGHT0, gl::DIFFUSE, [0.9, 0.8, 0.6, 1.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        super::Material::new(
            [0.2, 0.1, 0.1, 1.0],
            [0.3, 0.5, 0.9, 1.0],
            [0.6, 0.6, 0.6, 1.0],
            12.0,
        )
        .apply(g, gl::FRONT);
        g.PushMatrix();
        g.Translatef(128.0, 128.0, 0.0);
        g.Rotatef(20.0, 0.0, 0.0, 1.0);
        g.Normal3f(0.0, 0.6, 0.8);
        g.RasterPos3f(-40.3, 40.2, 0.4);
        g.PopMatrix();
        g.Disable(gl::LIGHTING);
        g.Bitmap(64, 40, 0.0, 0.0, 0.0, 0.0, big.as_ptr());
        store(g, 4, false, (0, 0), 0);
    }
}
