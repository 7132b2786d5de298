//! glReadPixels (§4.3.2) and the pack-side pixel storage layout (§4.3.2, §3.6.1 Table 3.1).
//!
//! Supported: formats RGBA, RGB, BGRA, BGR, RED, GREEN, BLUE, ALPHA, LUMINANCE,
//! LUMINANCE_ALPHA, DEPTH_COMPONENT, STENCIL_INDEX; types UNSIGNED_BYTE, UNSIGNED_SHORT,
//! UNSIGNED_INT and FLOAT. Signed and packed types are GL_INVALID_ENUM here (not
//! implemented). LUMINANCE is R + G + B clamped to 1 (§4.3.2, as Mesa packs it). Pixels of
//! the rectangle outside the framebuffer leave the client memory untouched.

use crate::context::Context;
use crate::error::ErrorCode;
use crate::framebuffer::unpack_rgba;
use crate::gl_enums as gl;
use crate::state::fragment::PixelStoreModes;

/// What one component of a pixel group holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Comp {
    R,
    G,
    B,
    A,
    /// Luminance: R + G + B, clamped.
    L,
    Depth,
    Stencil,
}

fn components(format: u32) -> Option<&'static [Comp]> {
    use Comp::*;
    Some(match format {
        gl::RGBA => &[R, G, B, A],
        gl::RGB => &[R, G, B],
        gl::BGRA => &[B, G, R, A],
        gl::BGR => &[B, G, R],
        gl::RED => &[R],
        gl::GREEN => &[G],
        gl::BLUE => &[B],
        gl::ALPHA => &[A],
        gl::LUMINANCE => &[L],
        gl::LUMINANCE_ALPHA => &[L, A],
        gl::DEPTH_COMPONENT => &[Depth],
        gl::STENCIL_INDEX => &[Stencil],
        _ => return None,
    })
}

/// Component types read back; the size in bytes.
fn type_size(ty: u32) -> Option<usize> {
    Some(match ty {
        gl::UNSIGNED_BYTE => 1,
        gl::UNSIGNED_SHORT => 2,
        gl::UNSIGNED_INT | gl::FLOAT => 4,
        _ => return None,
    })
}

/// Byte layout of a packed w × h image: (offset of the first pixel, row stride, bytes per
/// pixel group, total bytes needed).
fn layout(m: &PixelStoreModes, w: usize, h: usize, n: usize, s: usize) -> (usize, usize, usize, usize) {
    let l = if m.row_length > 0 { m.row_length as usize } else { w };
    let a = m.alignment.max(1) as usize;
    // §4.3.2 / Table 3.1: k = n·l when s ≥ a, else (a/s)·⌈s·n·l / a⌉ elements.
    let k = if s >= a { n * l } else { (a / s) * (s * n * l).div_ceil(a) };
    let stride = k * s;
    let group = n * s;
    let start = m.skip_rows.max(0) as usize * stride + m.skip_pixels.max(0) as usize * group;
    let total = if w == 0 || h == 0 { 0 } else { start + (h - 1) * stride + w * group };
    (start, stride, group, total)
}

/// One component value before conversion to the client type.
#[derive(Clone, Copy)]
enum Val {
    /// Colour in unorm8.
    U8(u8),
    /// A normalized value in [0, 1] (depth).
    Norm(f64),
    /// An index (stencil): converted without scaling.
    Index(u32),
    /// A channel of a 16-bit or float colour buffer, clamped to [0, 1] for every type: GL
    /// 2.1's colours lie in [0, 1], and Mesa's OSMesa reads its float buffers clamped too
    /// (its framebuffer counts as fixed point for CLAMP_READ_COLOR; probed on 22.3.6). A
    /// float buffer's values outside [0, 1] are in the client buffer.
    Float(f32),
}

fn encode(v: Val, ty: u32, swap: bool, out: &mut [u8]) {
    let bytes: [u8; 4] = match (ty, v) {
        (gl::UNSIGNED_BYTE, Val::U8(c)) => [c, 0, 0, 0],
        (gl::UNSIGNED_BYTE, Val::Norm(f)) => [(f * 255.0).round() as u8, 0, 0, 0],
        (gl::UNSIGNED_BYTE, Val::Index(i)) => [i as u8, 0, 0, 0],
        (gl::UNSIGNED_SHORT, Val::U8(c)) => ((c as u16) * 257).to_ne_bytes_4(),
        (gl::UNSIGNED_SHORT, Val::Norm(f)) => ((f * 65535.0).round() as u16).to_ne_bytes_4(),
        (gl::UNSIGNED_SHORT, Val::Index(i)) => (i as u16).to_ne_bytes_4(),
        (gl::UNSIGNED_INT, Val::U8(c)) => (c as u32 * 0x0101_0101).to_ne_bytes(),
        (gl::UNSIGNED_INT, Val::Norm(f)) => ((f * 4294967295.0).round() as u32).to_ne_bytes(),
        (gl::UNSIGNED_INT, Val::Index(i)) => i.to_ne_bytes(),
        (_, Val::U8(c)) => (c as f32 / 255.0).to_ne_bytes(),
        (_, Val::Norm(f)) => (f as f32).to_ne_bytes(),
        (_, Val::Index(i)) => (i as f32).to_ne_bytes(),
        (gl::FLOAT, Val::Float(f)) => crate::fragment::convert::sat01(f).to_ne_bytes(),
        (_, Val::Float(f)) => return encode(Val::Norm(crate::fragment::convert::sat01(f) as f64), ty, swap, out),
    };
    let n = out.len();
    out.copy_from_slice(&bytes[..n]);
    if swap {
        out.reverse();
    }
}

trait NeBytes4 {
    fn to_ne_bytes_4(self) -> [u8; 4];
}
impl NeBytes4 for u16 {
    fn to_ne_bytes_4(self) -> [u8; 4] {
        let b = self.to_ne_bytes();
        [b[0], b[1], 0, 0]
    }
}

/// The byte orders glReadPixels copies straight from an 8-bit colour buffer.
#[derive(Clone, Copy)]
enum Bytes {
    Rgba,
    Bgra,
    Rgb,
}

impl Context {
    /// The number of bytes glReadPixels writes for a w × h rectangle in `format` / `ty`
    /// under the current pack modes (alignment, row length, skip pixels / rows); None when
    /// the arguments are invalid.
    pub fn pixel_pack_size(&self, w: i32, h: i32, format: u32, ty: u32) -> Option<usize> {
        if w < 0 || h < 0 {
            return None;
        }
        if format == gl::DEPTH_STENCIL {
            // One packed 32-bit value per pixel (UNSIGNED_INT_24_8 only).
            return (ty == gl::UNSIGNED_INT_24_8).then(|| layout(&self.client.pixel.pack, w as usize, h as usize, 1, 4).3);
        }
        let n = components(format)?.len();
        let s = type_size(ty)?;
        Some(layout(&self.client.pixel.pack, w as usize, h as usize, n, s).3)
    }

    /// glReadPixels from the read buffer (the colour buffer), depth or stencil buffer into
    /// `out`, laid out by the pack modes. A too-short `out` records INVALID_OPERATION and
    /// writes nothing.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(&mut self, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, out: &mut [u8]) {
        self.flush_deferred();
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        let color = !matches!(format, gl::DEPTH_COMPONENT | gl::STENCIL_INDEX | gl::DEPTH_STENCIL);
        if let Err(e) = self.check_pixel_read(color) {
            return self.record(e);
        }
        self.with_read_target(|c| c.read_pixels_from_target(x, y, w, h, format, ty, out));
    }

    /// glReadPixels of DEPTH_STENCIL (ARB_framebuffer_object §4.3.2, from
    /// EXT_packed_depth_stencil): type UNSIGNED_INT_24_8 only (else INVALID_ENUM), both a
    /// depth and a stencil buffer (else INVALID_OPERATION); each pixel is depth in the top 24
    /// bits, stencil in the low 8, laid out as one 4-byte element by the pack modes.
    #[allow(clippy::too_many_arguments)]
    fn read_depth_stencil(&mut self, x: i32, y: i32, w: i32, h: i32, ty: u32, out: &mut [u8]) -> Result<(), ErrorCode> {
        if ty != gl::UNSIGNED_INT_24_8 {
            return Err(ErrorCode::InvalidEnum);
        }
        let fb = &self.fb;
        if !fb.has_depth() || !fb.has_stencil() {
            return Err(ErrorCode::InvalidOperation);
        }
        let m = self.client.pixel.pack;
        let (start, stride, group, total) = layout(&m, w as usize, h as usize, 1, 4);
        if out.len() < total {
            return Err(ErrorCode::InvalidOperation);
        }
        let (fw, fh) = (fb.width() as i64, fb.height() as i64);
        let dmax = fb.depth_max().max(1) as f64;
        for j in 0..h as i64 {
            let fy = y as i64 + j;
            if fy < 0 || fy >= fh {
                continue;
            }
            for i in (-(x as i64)).max(0)..(fw - x as i64).min(w as i64) {
                let idx = (fy * fw + x as i64 + i) as usize;
                let d24 = if fb.depth_bits() == 24 { fb.depth[idx] } else { (fb.depth[idx] as f64 / dmax * 16_777_215.0).round() as u32 };
                let v = (d24 << 8) | fb.stencil[idx] as u32;
                let o = start + j as usize * stride + i as usize * group;
                let bytes = if m.swap_bytes { v.swap_bytes() } else { v }.to_ne_bytes();
                out[o..o + 4].copy_from_slice(&bytes);
            }
        }
        Ok(())
    }

    /// glReadPixels once the read framebuffer is `self.fb`.
    #[allow(clippy::too_many_arguments)]
    fn read_pixels_from_target(&mut self, x: i32, y: i32, w: i32, h: i32, format: u32, ty: u32, out: &mut [u8]) {
        if format == gl::DEPTH_STENCIL {
            if let Err(e) = self.read_depth_stencil(x, y, w, h, ty, out) {
                self.record(e);
            }
            return;
        }
        if w < 0 || h < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        if format == gl::COLOR_INDEX {
            // An RGBA framebuffer has no colour indices (§4.3.2).
            return self.record(ErrorCode::InvalidOperation);
        }
        let (Some(comps), Some(s)) = (components(format), type_size(ty)) else {
            return self.record(ErrorCode::InvalidEnum);
        };
        if (comps[0] == Comp::Depth && !self.fb.has_depth()) || (comps[0] == Comp::Stencil && !self.fb.has_stencil()) {
            return self.record(ErrorCode::InvalidOperation);
        }
        let m = self.client.pixel.pack;
        let (start, stride, group, total) = layout(&m, w as usize, h as usize, comps.len(), s);
        if out.len() < total {
            return self.record(ErrorCode::InvalidOperation);
        }
        let fb = &self.fb;
        let (fw, fh) = (fb.width() as i64, fb.height() as i64);
        let dmax = fb.depth_max();
        let swap = m.swap_bytes && s > 1;
        // RGBA, BGRA or RGB bytes of an 8-bit colour buffer: the stored pixels' bytes (what
        // the per-component path below encodes, U8 to UNSIGNED_BYTE being the identity).
        let bytes_order = match (format, ty) {
            (gl::RGBA, gl::UNSIGNED_BYTE) => Some(Bytes::Rgba),
            (gl::BGRA, gl::UNSIGNED_BYTE) => Some(Bytes::Bgra),
            (gl::RGB, gl::UNSIGNED_BYTE) => Some(Bytes::Rgb),
            _ => None,
        };
        if let (Some(order), true) = (bytes_order, fb.wide.is_empty()) {
            let (i0, i1) = ((-(x as i64)).max(0), (fw - x as i64).min(w as i64));
            for j in 0..h as i64 {
                let fy = y as i64 + j;
                if fy < 0 || fy >= fh || i0 >= i1 {
                    continue;
                }
                let row = &fb.color[(fy * fw + x as i64 + i0) as usize..(fy * fw + x as i64 + i1) as usize];
                let o = start + j as usize * stride + i0 as usize * group;
                let out = &mut out[o..o + row.len() * group];
                match order {
                    Bytes::Rgba => out.chunks_exact_mut(4).zip(row).for_each(|(d, &p)| d.copy_from_slice(&unpack_rgba(p))),
                    Bytes::Bgra => out.chunks_exact_mut(4).zip(row).for_each(|(d, &p)| {
                        let [r, g, b, a] = unpack_rgba(p);
                        d.copy_from_slice(&[b, g, r, a])
                    }),
                    Bytes::Rgb => out.chunks_exact_mut(3).zip(row).for_each(|(d, &p)| d.copy_from_slice(&unpack_rgba(p)[..3])),
                }
            }
            return;
        }
        for j in 0..h as i64 {
            let fy = y as i64 + j;
            if fy < 0 || fy >= fh {
                continue;
            }
            // Only the columns inside the framebuffer.
            let i0 = (-(x as i64)).max(0);
            let i1 = (fw - x as i64).min(w as i64);
            for i in i0..i1 {
                let idx = (fy * fw + x as i64 + i) as usize;
                let base = start + j as usize * stride + i as usize * group;
                if let Some(px) = fb.wide.get(idx) {
                    for (ci, c) in comps.iter().enumerate() {
                        let v = match c {
                            Comp::R => Val::Float(px[0]),
                            Comp::G => Val::Float(px[1]),
                            Comp::B => Val::Float(px[2]),
                            Comp::A => Val::Float(px[3]),
                            Comp::L => Val::Float(px[0] + px[1] + px[2]),
                            Comp::Depth => Val::Norm(fb.depth[idx] as f64 / dmax.max(1) as f64),
                            Comp::Stencil => Val::Index(fb.stencil[idx] as u32),
                        };
                        let o = base + ci * s;
                        encode(v, ty, swap, &mut out[o..o + s]);
                    }
                    continue;
                }
                let rgba = unpack_rgba(fb.color[idx]);
                for (ci, c) in comps.iter().enumerate() {
                    let v = match c {
                        Comp::R => Val::U8(rgba[0]),
                        Comp::G => Val::U8(rgba[1]),
                        Comp::B => Val::U8(rgba[2]),
                        Comp::A => Val::U8(rgba[3]),
                        Comp::L => Val::U8((rgba[0] as u32 + rgba[1] as u32 + rgba[2] as u32).min(255) as u8),
                        Comp::Depth => Val::Norm(fb.depth[idx] as f64 / dmax.max(1) as f64),
                        Comp::Stencil => Val::Index(fb.stencil[idx] as u32),
                    };
                    let o = base + ci * s;
                    encode(v, ty, swap, &mut out[o..o + s]);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::context::ContextConfig;
    use crate::framebuffer::pack_rgba;

    /// A 4×3 context whose pixel (x, y) is (10x, 20y, 200, 100 + x + y); depth x·y·1000,
    /// stencil 16y + x.
    fn ctx() -> Context {
        let mut c = Context::new(ContextConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0, ..Default::default() }, 4, 3);
        for y in 0..3u32 {
            for x in 0..4u32 {
                let i = c.fb.index(x, y);
                c.fb.color[i] = pack_rgba([(10 * x) as u8, (20 * y) as u8, 200, (100 + x + y) as u8]);
                c.fb.depth[i] = x * y * 1000;
                c.fb.stencil[i] = (16 * y + x) as u8;
            }
        }
        c
    }

    #[test]
    fn rgba_ubyte_rows_bottom_up() {
        let mut c = ctx();
        let mut out = vec![0u8; 4 * 2 * 2];
        c.read_pixels(1, 1, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(&out[..8], &[10, 20, 200, 102, 20, 20, 200, 103]);
        assert_eq!(&out[8..], &[10, 40, 200, 103, 20, 40, 200, 104]);
    }

    #[test]
    fn formats_and_float() {
        let mut c = ctx();
        let px = |c: &mut Context, f: u32, ty: u32, n: usize| {
            let mut o = vec![0u8; n];
            c.read_pixels(3, 2, 1, 1, f, ty, &mut o);
            assert_eq!(c.get_error(), gl::NO_ERROR);
            o
        };
        // (3, 2) = (30, 40, 200, 105).
        assert_eq!(px(&mut c, gl::BGRA, gl::UNSIGNED_BYTE, 4), [200, 40, 30, 105]);
        assert_eq!(px(&mut c, gl::BGR, gl::UNSIGNED_BYTE, 3), [200, 40, 30]);
        assert_eq!(px(&mut c, gl::RGB, gl::UNSIGNED_BYTE, 3), [30, 40, 200]);
        assert_eq!(px(&mut c, gl::GREEN, gl::UNSIGNED_BYTE, 1), [40]);
        assert_eq!(px(&mut c, gl::ALPHA, gl::UNSIGNED_BYTE, 1), [105]);
        assert_eq!(px(&mut c, gl::LUMINANCE, gl::UNSIGNED_BYTE, 1), [255], "30+40+200 clamps");
        assert_eq!(px(&mut c, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, 2), [255, 105]);
        let f = px(&mut c, gl::RED, gl::FLOAT, 4);
        assert_eq!(f32::from_ne_bytes(f[..4].try_into().unwrap()), 30.0 / 255.0);
        let us = px(&mut c, gl::BLUE, gl::UNSIGNED_SHORT, 2);
        assert_eq!(u16::from_ne_bytes([us[0], us[1]]), 200 * 257);
        let st = px(&mut c, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, 1);
        assert_eq!(st, [35]);
        let st = px(&mut c, gl::STENCIL_INDEX, gl::FLOAT, 4);
        assert_eq!(f32::from_ne_bytes(st[..4].try_into().unwrap()), 35.0);
        let d = px(&mut c, gl::DEPTH_COMPONENT, gl::FLOAT, 4);
        assert_eq!(f32::from_ne_bytes(d[..4].try_into().unwrap()), (6000.0f64 / 16777215.0) as f32);
        let d = px(&mut c, gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE, 1);
        assert_eq!(d, [0], "6000/2^24 of 255 rounds to 0");
    }

    #[test]
    fn alignment_row_length_and_skips() {
        let mut c = ctx();
        // RGB ubyte, 3 pixels wide: 9 bytes a row, padded to 12 by alignment 4.
        assert_eq!(c.pixel_pack_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE), Some(12 + 9));
        c.pixel_store(gl::PACK_ALIGNMENT, 1.0);
        assert_eq!(c.pixel_pack_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE), Some(18));
        c.pixel_store(gl::PACK_ALIGNMENT, 8.0);
        assert_eq!(c.pixel_pack_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE), Some(16 + 9));
        // FLOAT components (4 bytes) ignore alignments ≤ 4.
        c.pixel_store(gl::PACK_ALIGNMENT, 4.0);
        assert_eq!(c.pixel_pack_size(3, 2, gl::RGB, gl::FLOAT), Some(36 + 36));
        // Row length 5 pixels, skip 1 row and 2 pixels: RGBA ubyte stride 20.
        c.pixel_store(gl::PACK_ROW_LENGTH, 5.0);
        c.pixel_store(gl::PACK_SKIP_ROWS, 1.0);
        c.pixel_store(gl::PACK_SKIP_PIXELS, 2.0);
        assert_eq!(c.pixel_pack_size(2, 2, gl::RGBA, gl::UNSIGNED_BYTE), Some(20 + 8 + 20 + 8));
        let mut out = vec![0xEEu8; 56];
        c.read_pixels(0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert!(out[..28].iter().all(|&b| b == 0xEE), "skipped bytes untouched");
        assert_eq!(&out[28..36], &[0, 0, 200, 100, 10, 0, 200, 101]);
        assert_eq!(&out[48..56], &[0, 20, 200, 101, 10, 20, 200, 102]);
        assert!(out[36..48].iter().all(|&b| b == 0xEE), "row padding untouched");
    }

    /// The RGBA / BGRA unsigned-byte copy gives the per-component path's bytes (FLOAT read
    /// back and scaled to bytes; each stored byte v reads as v/255, exact), with the pack
    /// state and partly outside the framebuffer.
    #[test]
    fn byte_copies_equal_the_component_path() {
        let mut c = ctx();
        c.pixel_store(gl::PACK_ALIGNMENT, 8.0);
        c.pixel_store(gl::PACK_SKIP_PIXELS, 1.0);
        for (x, y, w, h) in [(0, 0, 4, 3), (-1, -1, 6, 5), (2, 1, 1, 1)] {
            let n = c.pixel_pack_size(w, h, gl::RGBA, gl::UNSIGNED_BYTE).unwrap();
            let nf = c.pixel_pack_size(w, h, gl::RGBA, gl::FLOAT).unwrap();
            let n3 = c.pixel_pack_size(w, h, gl::RGB, gl::UNSIGNED_BYTE).unwrap();
            let mut rgb = vec![0xEEu8; n3];
            c.read_pixels(x, y, w, h, gl::RGB, gl::UNSIGNED_BYTE, &mut rgb);
            let stride3 = (w as usize * 3).div_ceil(8) * 8;
            let (mut rgba, mut bgra, mut f) = (vec![0xEEu8; n], vec![0xEEu8; n], vec![0u8; nf]);
            c.read_pixels(x, y, w, h, gl::RGBA, gl::UNSIGNED_BYTE, &mut rgba);
            c.read_pixels(x, y, w, h, gl::BGRA, gl::UNSIGNED_BYTE, &mut bgra);
            c.read_pixels(x, y, w, h, gl::RGBA, gl::FLOAT, &mut f);
            assert_eq!(c.get_error(), gl::NO_ERROR);
            // Rows of w pixels padded to 8 bytes; SKIP_PIXELS moves the start by one pixel.
            let stride = (w as usize * 4).div_ceil(8) * 8;
            let fstride = w as usize * 16;
            for j in 0..h as usize {
                for i in 0..w as usize {
                    let (fx, fy) = (x + i as i32, y + j as i32);
                    let px = |b: &[u8]| b[4 + j * stride + i * 4..][..4].to_vec();
                    if !(0..4).contains(&fx) || !(0..3).contains(&fy) {
                        assert_eq!(px(&rgba), [0xEE; 4], "outside untouched");
                        assert_eq!(&rgb[3 + j * stride3 + i * 3..][..3], [0xEE; 3]);
                        continue;
                    }
                    let want: Vec<u8> = (0..4)
                        .map(|k| {
                            let o = 16 + j * fstride + (i * 4 + k) * 4;
                            (f32::from_ne_bytes(f[o..o + 4].try_into().unwrap()) * 255.0).round() as u8
                        })
                        .collect();
                    assert_eq!(px(&rgba), want);
                    assert_eq!(px(&bgra), [want[2], want[1], want[0], want[3]]);
                    assert_eq!(&rgb[3 + j * stride3 + i * 3..][..3], &want[..3]);
                }
            }
        }
    }

    #[test]
    fn outside_pixels_untouched_and_errors() {
        let mut c = ctx();
        let mut out = vec![0xEEu8; 3 * 4];
        c.read_pixels(-1, 2, 3, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(&out[..4], &[0xEE; 4]);
        assert_eq!(&out[4..8], &[0, 40, 200, 102]);
        // Above the top row: nothing written.
        let mut out2 = vec![0xEEu8; 4];
        c.read_pixels(0, 3, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out2);
        assert_eq!(out2, [0xEE; 4]);
        c.read_pixels(0, 0, -1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::BYTE, &mut out);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.read_pixels(0, 0, 1, 1, 0xFFFF, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.read_pixels(0, 0, 1, 1, gl::COLOR_INDEX, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::INVALID_OPERATION);
        c.read_pixels(0, 0, 4, 3, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(c.get_error(), gl::INVALID_OPERATION, "too-short buffer");
        let mut none = Context::new(ContextConfig { depth_bits: 0, stencil_bits: 0, accum_bits: 0, ..Default::default() }, 2, 2);
        none.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut out);
        assert_eq!(none.get_error(), gl::INVALID_OPERATION);
        none.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut out);
        assert_eq!(none.get_error(), gl::INVALID_OPERATION);
    }

    #[test]
    fn swap_bytes() {
        let mut c = ctx();
        c.pixel_store(gl::PACK_SWAP_BYTES, 1.0);
        let mut out = [0u8; 2];
        c.read_pixels(0, 0, 1, 1, gl::ALPHA, gl::UNSIGNED_SHORT, &mut out);
        let v = 100u16 * 257;
        let mut want = v.to_ne_bytes();
        want.reverse();
        assert_eq!(out, want);
    }
}
