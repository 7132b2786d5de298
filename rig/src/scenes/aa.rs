//! `aa8`, `aa32`: the accpersp antialiased frame — the `lit_flat` scene (torus, cube, sphere,
//! octahedron, flat shaded, positional light) drawn `n` times through a glFrustum shifted by
//! a sub-pixel jitter, glAccum(GL_ACCUM, 1/n) after each pass, then glAccum(GL_RETURN, 1).
//! They need an accumulation buffer (`glemu-render --accum-bits 16`; glemu-bench asks for it
//! for every scene of `ACCUM_SCENES`). The jitter is examples/glut/jitter.h's R2 pattern
//! (n = 8 and 32 are not squares): x_i = frac(1/2 + i/g), y_i = frac(1/2 + i/g²), i = 1..n, g
//! the plastic number, shifted to mean 0.

use super::{begin_frame, lit};
use crate::gl::{self, Gl};

pub fn aa8(g: &Gl, w: i32, h: i32) {
    aa(g, w, h, 8)
}

pub fn aa32(g: &Gl, w: i32, h: i32) {
    aa(g, w, h, 32)
}

/// The R2 jitter set of `n` points in pixels, mean (0, 0).
pub fn r2_jitter(n: usize) -> Vec<(f64, f64)> {
    let g = 1.324_717_957_244_746_f64;
    let pts: Vec<(f64, f64)> = (1..=n)
        .map(|i| {
            let (a, b) = (0.5 + i as f64 / g, 0.5 + i as f64 / (g * g));
            (a.fract(), b.fract())
        })
        .collect();
    let (mx, my) = pts.iter().fold((0.0, 0.0), |(x, y), p| (x + p.0, y + p.1));
    let (mx, my) = (mx / n as f64, my / n as f64);
    pts.iter().map(|p| (p.0 - mx, p.1 - my)).collect()
}

fn aa(g: &Gl, w: i32, h: i32, n: usize) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 0.0]);
    lit::setup(g, gl::FLAT);
    // gluPerspective(50, w/h, 1, 15) as a frustum, its window moved by (dx, dy) pixels.
    let (near, far) = (1.0, 15.0);
    let top = near * (50.0f64.to_radians() / 2.0).tan();
    let right = top * w as f64 / h as f64;
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.ClearAccum(0.0, 0.0, 0.0, 0.0);
        g.Clear(gl::ACCUM_BUFFER_BIT);
        for (jx, jy) in r2_jitter(n) {
            let dx = -jx * 2.0 * right / w as f64;
            let dy = -jy * 2.0 * top / h as f64;
            g.MatrixMode(gl::PROJECTION);
            g.LoadIdentity();
            g.Frustum(-right + dx, right + dx, -top + dy, top + dy, near, far);
            g.MatrixMode(gl::MODELVIEW);
            g.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            lit::draw_objects(g);
            g.Accum(gl::ACCUM, 1.0 / n as f32);
        }
        g.Accum(gl::RETURN, 1.0);
    }
}

#[cfg(test)]
mod tests {
    use super::r2_jitter;

    #[test]
    fn r2_jitter_is_centred_and_inside_the_pixel() {
        for n in [8, 32] {
            let p = r2_jitter(n);
            let (sx, sy) = p.iter().fold((0.0, 0.0), |(x, y), q| (x + q.0, y + q.1));
            assert!(sx.abs() < 1e-12 && sy.abs() < 1e-12);
            assert!(p.iter().all(|q| q.0.abs() < 0.53 && q.1.abs() < 0.53));
        }
    }
}
