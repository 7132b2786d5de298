//! The antialiasing family: a flat-coloured 2D test card drawn n times through a jittered
//! glOrtho with glAccum(GL_ACCUM, 1/n), then glAccum(GL_RETURN, 1) (the accpersp idea on an
//! orthographic view), and its ground truth.
//!
//! The card is a list of triangles in unit coordinates ([0, 1]², y up) with one colour each,
//! painted in order without depth test: a 20-sector Siemens star (its centre is detail finer
//! than any sample set), a thin red bar at 7°, a thinner near-vertical green bar and a blue
//! square at 30°. Because nothing is lit, interpolated or textured, the exact picture is
//! coverage alone: the truth is the box filter of the card over each pixel, estimated with
//! `TRUTH_SIDE`² = 4096 stratified samples per pixel by point-in-triangle tests (independent
//! of the GL pipeline). A straight edge through a pixel can be off by up to one row of
//! samples, 1/64 of the colour step; glemu-chart measures the estimate's error as the RMSE
//! between the 32² and the 64² estimates (the 64² one's is about half that) and writes it
//! to chart.md, and the chart test requires it far below the antialiasing errors charted.

use super::jitter::Pattern;
use crate::gl::{self, Gl};
use crate::scenes::begin_frame;

/// Samples per pixel side of the truth.
pub const TRUTH_SIDE: u32 = 64;

/// The background colour.
pub const BACKGROUND: [f32; 3] = [0.1, 0.1, 0.1];

/// One triangle of the card: vertices in unit coordinates, its colour.
pub type Tri = ([[f64; 2]; 3], [f32; 3]);

/// The test card's triangles in paint order.
pub fn card() -> Vec<Tri> {
    let mut t = Vec::new();
    let white = [1.0, 1.0, 1.0];
    let (cx, cy, r, sectors) = (0.53, 0.55, 0.36, 20);
    for k in (0..sectors).step_by(2) {
        let a0 = std::f64::consts::TAU * k as f64 / sectors as f64 + 0.05;
        let a1 = std::f64::consts::TAU * (k + 1) as f64 / sectors as f64 + 0.05;
        t.push(([[cx, cy], [cx + r * a0.cos(), cy + r * a0.sin()], [cx + r * a1.cos(), cy + r * a1.sin()]], white));
    }
    let mut quad = |c: [f64; 2], half: [f64; 2], angle_deg: f64, colour: [f32; 3]| {
        let (s, co) = angle_deg.to_radians().sin_cos();
        let p = |u: f64, v: f64| [c[0] + u * half[0] * co - v * half[1] * s, c[1] + u * half[0] * s + v * half[1] * co];
        let (a, b, cc, d) = (p(-1.0, -1.0), p(1.0, -1.0), p(1.0, 1.0), p(-1.0, 1.0));
        t.push(([a, b, cc], colour));
        t.push(([a, cc, d], colour));
    };
    quad([0.5, 0.1], [0.46, 0.006], 7.0, [0.9, 0.2, 0.1]);
    quad([0.12, 0.5], [0.0025, 0.42], 3.0, [0.1, 0.8, 0.3]);
    quad([0.2, 0.83], [0.11, 0.11], 30.0, [0.2, 0.3, 0.9]);
    t
}

fn inside(p: [f64; 2], tri: &[[f64; 2]; 3]) -> bool {
    let e = |a: [f64; 2], b: [f64; 2]| (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
    let (e0, e1, e2) = (e(tri[0], tri[1]), e(tri[1], tri[2]), e(tri[2], tri[0]));
    (e0 >= 0.0 && e1 >= 0.0 && e2 >= 0.0) || (e0 <= 0.0 && e1 <= 0.0 && e2 <= 0.0)
}

/// The exact picture at `w` × `h`: per pixel (row 0 at the bottom, as glReadPixels) the mean
/// colour of `side`² stratified samples.
pub fn truth(w: u32, h: u32, side: u32) -> Vec<[f32; 3]> {
    coverage(&card(), w, h, side)
}

/// The box-filtered picture of any triangle list (`truth` of the card).
pub fn coverage(card: &[Tri], w: u32, h: u32, side: u32) -> Vec<[f32; 3]> {
    let tris: Vec<([[f64; 2]; 3], [f32; 3], [f64; 4])> = card
        .iter()
        .cloned()
        .map(|(v, c)| {
            let xs = v.map(|p| p[0] * w as f64);
            let ys = v.map(|p| p[1] * h as f64);
            let bb = [xs.iter().cloned().fold(f64::MAX, f64::min), xs.iter().cloned().fold(f64::MIN, f64::max),
                      ys.iter().cloned().fold(f64::MAX, f64::min), ys.iter().cloned().fold(f64::MIN, f64::max)];
            (v.map(|p| [p[0] * w as f64, p[1] * h as f64]), c, bb)
        })
        .collect();
    let rows: Vec<Vec<[f32; 3]>> = std::thread::scope(|s| {
        let tris = &tris;
        let handles: Vec<_> = (0..2u32)
            .map(|part| {
                s.spawn(move || {
                    let mut out = Vec::new();
                    for y in (part..h).step_by(2) {
                        let mut row = Vec::with_capacity(w as usize);
                        for x in 0..w {
                            let (fx, fy) = (x as f64, y as f64);
                            // The triangles touching this pixel, in paint order.
                            let near: Vec<_> = tris
                                .iter()
                                .filter(|t| t.2[0] <= fx + 1.0 && t.2[1] >= fx && t.2[2] <= fy + 1.0 && t.2[3] >= fy)
                                .collect();
                            let mut acc = [0.0f64; 3];
                            for j in 0..side {
                                for i in 0..side {
                                    let p = [fx + (i as f64 + 0.5) / side as f64, fy + (j as f64 + 0.5) / side as f64];
                                    let c = near.iter().rev().find(|t| inside(p, &t.0)).map_or(BACKGROUND, |t| t.1);
                                    for k in 0..3 {
                                        acc[k] += c[k] as f64;
                                    }
                                }
                            }
                            let n = (side * side) as f64;
                            row.push(acc.map(|v| (v / n) as f32));
                        }
                        out.push((y, row));
                    }
                    out
                })
            })
            .collect();
        let mut all: Vec<(u32, Vec<[f32; 3]>)> = handles.into_iter().flat_map(|h| h.join().expect("truth thread")).collect();
        all.sort_by_key(|r| r.0);
        all.into_iter().map(|r| r.1).collect()
    });
    rows.into_iter().flatten().collect()
}

/// Draws the card once through an orthographic view shifted by (jx, jy) pixels.
fn draw(g: &Gl, w: i32, h: i32, jx: f64, jy: f64, tris: &[Tri]) {
    let (dx, dy) = (jx / w as f64, jy / h as f64);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(dx, 1.0 + dx, dy, 1.0 + dy, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        g.Clear(gl::COLOR_BUFFER_BIT);
        g.Begin(gl::TRIANGLES);
        for (v, c) in tris {
            g.Color3f(c[0], c[1], c[2]);
            for p in v {
                g.Vertex2d(p[0], p[1]);
            }
        }
        g.End();
    }
}

/// The chart scene `chart_aa:<pattern>:<n>`: n jittered passes accumulated (n = 1 draws once
/// with no accumulation, the aliased picture).
pub fn scene(pattern: Pattern, n: usize) -> Option<crate::scenes::Runner> {
    let jitter = pattern.points(n)?;
    let tris = card();
    Some(Box::new(move |g: &Gl, w: i32, h: i32| {
        begin_frame(g, w, h, [BACKGROUND[0], BACKGROUND[1], BACKGROUND[2], 1.0]);
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        unsafe {
            g.ShadeModel(gl::FLAT);
            if jitter.len() == 1 {
                draw(g, w, h, jitter[0].0, jitter[0].1, &tris);
                return;
            }
            g.ClearAccum(0.0, 0.0, 0.0, 0.0);
            g.Clear(gl::ACCUM_BUFFER_BIT);
            for &(jx, jy) in &jitter {
                draw(g, w, h, jx, jy, &tris);
                g.Accum(gl::ACCUM, 1.0 / jitter.len() as f32);
            }
            g.Accum(gl::RETURN, 1.0);
        }
    }))
}

#[cfg(test)]
mod tests {
    use super::{coverage, BACKGROUND};

    #[test]
    fn coverage_is_the_covered_area() {
        // A 4 × 4 picture; the triangle (0, 0)–(2, 0)–(0, 2) in pixels covers pixel (0, 0)
        // fully, pixels (1, 0) and (0, 1) by half, pixel (1, 1) not at all (its corner).
        let tri = ([[0.0, 0.0], [0.5, 0.0], [0.0, 0.5]], [1.0f32, 1.0, 1.0]);
        let pic = coverage(&[tri], 4, 4, 32);
        let at = |x: usize, y: usize| pic[y * 4 + x][0];
        let mix = |a: f32| BACKGROUND[0] + a * (1.0 - BACKGROUND[0]);
        // Stratified 32 × 32 samples: the diagonal through a pixel splits its samples
        // exactly 496 / 528 (samples on the line count as inside), so half is 528/1024.
        assert!((at(0, 0) - 1.0).abs() < 1e-6);
        assert!((at(1, 0) - mix(528.0 / 1024.0)).abs() < 1e-6, "{}", at(1, 0));
        assert!((at(0, 1) - mix(528.0 / 1024.0)).abs() < 1e-6);
        assert!((at(1, 1) - BACKGROUND[0]).abs() < 1e-6);
        assert!((at(3, 3) - BACKGROUND[0]).abs() < 1e-6);
    }
}
