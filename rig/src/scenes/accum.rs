//! Accumulation-buffer scene `accum_ops` (it needs a context with an accumulation buffer:
//! `glemu-render --accum-bits 16`). The picture is cut into [`BANDS`] horizontal bands; each
//! band is drawn with flat 1-pixel columns whose colours run through all 256 values of every
//! channel (glColor4ub on pixel-aligned quads, so every implementation stores the same
//! bytes), then one sequence of glClearAccum / glAccum calls runs on it with the scissor box
//! set to the band. The sequences cover every op, negative and out-of-range values, overflow
//! (wraps in Mesa), the colour mask, DrawBuffer(NONE) and ops that read what RETURN wrote.
//!
//! The speed of the ops is measured by glemu-accum-bench, which times glAccum calls directly.

use super::begin_frame;
use crate::gl::{self, Gl};

/// One step of a band's sequence.
#[derive(Clone, Copy, Debug)]
pub enum Step {
    /// glClearAccum(c) then glClear(GL_ACCUM_BUFFER_BIT).
    Clear([f32; 4]),
    Load(f32),
    Accum(f32),
    Mult(f32),
    Add(f32),
    Return(f32),
    /// glColorMask.
    Mask([bool; 4]),
    /// glDrawBuffer(GL_NONE) (false) or glDrawBuffer(GL_FRONT) (true).
    Draw(bool),
    /// 32 × glAccum(GL_ACCUM, 1/32).
    Repeat32,
}

use Step::*;

const Z: [f32; 4] = [0.0; 4];

/// The sequences, band 0 at the bottom. Each starts from a cleared accumulation band.
pub const SEQUENCES: &[&[Step]] = &[
    &[Clear(Z), Load(1.0), Return(1.0)],
    // Overflow: 2.0 wraps to about −0 in Mesa (black); float mode keeps 2.0 (white).
    &[Clear(Z), Load(1.0), Accum(1.0), Return(1.0)],
    // The antialiasing pattern: 8 passes of 1/8.
    &[Clear(Z), Accum(0.125), Accum(0.125), Accum(0.125), Accum(0.125), Accum(0.125), Accum(0.125), Accum(0.125), Accum(0.125), Return(1.0)],
    &[Clear(Z), Load(0.5), Mult(1.7), Add(-0.1), Return(1.3)],
    &[Clear([0.5, -0.25, 1.0, -1.0]), Accum(0.3), Return(1.0)],
    // Beyond 1 on LOAD: Mesa wraps the short.
    &[Clear(Z), Load(1.22074), Return(-1.0)],
    &[Clear(Z), Load(-0.7), Return(-1.2)],
    &[Clear([0.9; 4]), Add(0.5), Return(-1.0)],
    &[Clear(Z), Load(1.0), Mult(3.0), Return(-1.0)],
    &[Clear(Z), Load(0.75), Mask([true, false, true, false]), Return(1.0), Mask([true; 4])],
    &[Clear(Z), Load(1.0), Accum(-1.5), Mult(-0.9), Return(0.8)],
    // 32 passes of 1/32: Mesa truncates every pass.
    &[Clear(Z), Repeat32, Return(1.0)],
    &[Clear(Z), Load(2.0), Return(0.5)],
    // No-ops (ADD 1e6 adds s16(3.3e10) = 0 in Mesa; float mode really adds).
    &[Clear([0.3, 0.6, -0.6, 0.1]), Add(1e6), Mult(1.0), Accum(0.0), Return(1.0)],
    // ACCUM after RETURN reads the colour RETURN wrote; RETURN with no draw buffer writes nothing.
    &[Clear(Z), Load(0.3), Return(1.0), Accum(0.3), Accum(0.3), Draw(false), Return(0.0), Draw(true), Return(1.1)],
    &[Clear([-1.0, 1.0, 0.5, -0.5]), Mult(-1.0), Add(0.25), Return(2.5)],
];

/// Bands the picture is cut into (one per sequence).
pub const BANDS: usize = 16;

/// Rows of band `k` in a picture of height `h` (GL rows, bottom up): `[y0, y1)`.
pub fn band_rows(k: usize, h: i32) -> (i32, i32) {
    let per = h / BANDS as i32;
    (k as i32 * per, if k + 1 == BANDS { h } else { (k as i32 + 1) * per })
}

/// The colour of column `x` in band `k`: every channel runs through all 256 values.
pub fn column_color(x: i32, k: usize) -> [u8; 4] {
    let (x, k) = (x as u32 & 255, k as u32);
    [x as u8, (x * 7 + k * 29) as u8, (255 - x + k * 53) as u8, (x * 13 + k * 101) as u8]
}

pub fn accum_ops(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 0.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        super::textures::pixel_ortho(g, w, h);
        g.ShadeModel(gl::FLAT);
        g.DrawBuffer(gl::FRONT);
        g.ReadBuffer(gl::FRONT);
        g.Begin(gl::QUADS);
        for k in 0..BANDS {
            let (y0, y1) = band_rows(k, h);
            for x in 0..w {
                let c = column_color(x, k);
                g.Color4ub(c[0], c[1], c[2], c[3]);
                let (x0, x1, y0, y1) = (x as f32, x as f32 + 1.0, y0 as f32, y1 as f32);
                g.Vertex2f(x0, y0);
                g.Vertex2f(x1, y0);
                g.Vertex2f(x1, y1);
                g.Vertex2f(x0, y1);
            }
        }
        g.End();
        g.Enable(gl::SCISSOR_TEST);
        for (k, seq) in SEQUENCES.iter().enumerate().take(BANDS) {
            let (y0, y1) = band_rows(k, h);
            g.Scissor(0, y0, w, y1 - y0);
            for step in seq.iter() {
                run_step(g, *step);
            }
        }
        g.Disable(gl::SCISSOR_TEST);
        g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
        g.DrawBuffer(gl::FRONT);
    }
}

unsafe fn run_step(g: &Gl, s: Step) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        match s {
            Clear(c) => {
                g.ClearAccum(c[0], c[1], c[2], c[3]);
                g.Clear(gl::ACCUM_BUFFER_BIT);
            }
            Load(v) => g.Accum(gl::LOAD, v),
            Accum(v) => g.Accum(gl::ACCUM, v),
            Mult(v) => g.Accum(gl::MULT, v),
            Add(v) => g.Accum(gl::ADD, v),
            Return(v) => g.Accum(gl::RETURN, v),
            Mask(m) => g.ColorMask(m[0] as u8, m[1] as u8, m[2] as u8, m[3] as u8),
            Draw(on) => g.DrawBuffer(if on { gl::FRONT } else { gl::NONE }),
            Repeat32 => {
                for _ in 0..32 {
                    g.Accum(gl::ACCUM, 1.0 / 32.0);
                }
            }
        }
    }
}
