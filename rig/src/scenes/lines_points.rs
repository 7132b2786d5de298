//! `lines_points`: lines of width 1 and 3 at many slopes, a line strip and a line loop, points of
//! size 1 and 4, all with smooth colours. glOrtho over a 256×256 logical square; all coordinates
//! carry fractional parts so no endpoint sits exactly on a pixel centre or edge.

use super::begin_frame;
use crate::gl::{self, Gl};
use std::f32::consts::PI;

fn v(g: &Gl, c: [f32; 3], x: f32, y: f32) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Color3f(c[0], c[1], c[2]);
        g.Vertex2f(x, y);
    }
}

fn hue(t: f32) -> [f32; 3] {
    let f = |o: f32| 0.5 + 0.5 * (2.0 * PI * (t + o)).cos();
    [f(0.0), f(1.0 / 3.0), f(2.0 / 3.0)]
}

pub fn lines_points(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(0.0, 256.0, 0.0, 256.0, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();

        // Star of width-1 lines, white centre fading to a hue at each end.
        g.LineWidth(1.0);
        g.Begin(gl::LINES);
        for i in 0..16 {
            let a = 2.0 * PI * (i as f32 + 0.137) / 16.0;
            v(g, [1.0, 1.0, 1.0], 64.31, 190.62);
            v(
                g,
                hue(i as f32 / 16.0),
                64.31 + 52.7 * a.cos(),
                190.62 + 52.7 * a.sin(),
            );
        }
        g.End();

        // Width-3 lines: near-horizontal, near-vertical, diagonal and shallow slopes.
        g.LineWidth(3.0);
        g.Begin(gl::LINES);
        let wide: [([f32; 2], [f32; 2]); 6] = [
            ([140.23, 236.41], [246.71, 238.18]),
            ([143.62, 145.37], [145.29, 225.83]),
            ([152.4, 150.7], [231.6, 229.3]),
            ([160.55, 222.1], [240.35, 171.45]),
            ([170.13, 150.27], [244.87, 160.62]),
            ([230.3, 148.2], [188.6, 205.9]),
        ];
        for (k, (a, b)) in wide.iter().enumerate() {
            v(g, hue(k as f32 / 6.0), a[0], a[1]);
            v(g, hue(k as f32 / 6.0 + 0.5), b[0], b[1]);
        }
        g.End();

        // Line strip: a sine wave along the bottom.
        g.LineWidth(1.0);
        g.Begin(gl::LINE_STRIP);
        for i in 0..=40 {
            let t = i as f32 / 40.0;
            v(
                g,
                hue(t),
                8.37 + 240.0 * t,
                24.61 + 17.3 * (t * 4.0 * PI).sin(),
            );
        }
        g.End();

        // Line loop of width 3: a pentagon.
        g.LineWidth(3.0);
        g.Begin(gl::LINE_LOOP);
        for i in 0..5 {
            let a = 2.0 * PI * i as f32 / 5.0 + 0.31;
            v(
                g,
                hue(i as f32 / 5.0),
                192.43 + 40.2 * a.cos(),
                92.17 + 40.2 * a.sin(),
            );
        }
        g.End();
        g.LineWidth(1.0);

        // Points of size 1: an 8×8 colour grid.
        g.PointSize(1.0);
        g.Begin(gl::POINTS);
        for i in 0..8 {
            for j in 0..8 {
                v(
                    g,
                    [i as f32 / 7.0, j as f32 / 7.0, 0.6],
                    14.3 + 9.0 * i as f32,
                    60.4 + 9.0 * j as f32,
                );
            }
        }
        g.End();

        // Points of size 4, scattered.
        g.PointSize(4.0);
        g.Begin(gl::POINTS);
        for i in 0..14 {
            let t = i as f32 / 14.0;
            v(
                g,
                hue(t),
                96.7 + 40.0 * (t * 2.0 * PI).cos() * (1.0 - 0.4 * t),
                92.3 + 30.0 * (t * 2.0 * PI).sin(),
            );
        }
        g.End();
        g.PointSize(1.0);
    }
}
