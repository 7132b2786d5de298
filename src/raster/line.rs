//! Line rasterization (§3.4) as llvmpipe does it (lp_setup_line.c, non-rectangular lines:
//! OSMesa has no multisample buffer and line smoothing is not offered).
//!
//! A line becomes a parallelogram rasterized with the polygon edge functions of `edge.rs`:
//! for an x-major line, vertical ends at the endpoints' x and horizontal extent ±w/2 around
//! the line (w = the width rounded to an integer, at least 1); y-major lines likewise with
//! the axes swapped. Width-1 lines then produce one fragment per column (per row for
//! y-major lines). The GL diamond-exit rule decides whether the first and last pixels are
//! drawn: llvmpipe tests each endpoint against its pixel's diamond and, where the plain
//! parallelogram would disagree, moves that end by half a pixel along the major axis.
//! The tests are done in f32 in llvmpipe's y-down frame, exactly as it does them.
//! Checked against Mesa 22.3.6 on 24 000 random lines (widths 0.5–5, endpoints on 1/2,
//! 1/4, 1/512 and 1/1024 grids inside 64² and 256² windows): all but 5 identical; those
//! differ by one pixel where Mesa's own f32 viewport rounding (its y is flipped) moved an
//! endpoint across a diamond boundary.
//!
//! Attributes vary along the major axis only (llvmpipe's "preferred wide-lines formula"):
//! a = a₁ + (x − x₁)·(a₁ − a₂)/(x₁ − x₂) for x-major lines, perspective-correct through the
//! var/w and 1/w planes like triangles. Depth is linear in window space.

use super::edge::{self, Edge, Fx};
use super::{ClipRect, Plane, Planes, SpanSink, WinVertex};

/// Widest line drawn (Mesa's ALIASED_LINE_WIDTH_RANGE maximum).
pub const MAX_WIDTH: f32 = 255.0;

#[inline]
fn sign(x: f32) -> bool {
    x >= 0.0
}

#[inline]
fn fracf(f: f32) -> f32 {
    f - f.floor()
}

/// The four corners of the line's parallelogram in the lp frame, or None for nothing.
fn line_quad(a: &WinVertex, b: &WinVertex, width: f32) -> Option<[Fx; 4]> {
    if !(edge::in_range(a.x) && edge::in_range(a.y) && edge::in_range(b.x) && edge::in_range(b.y)) {
        return None;
    }
    // lp frame: y down.
    let (mut v1, mut v2) = ((a.x, -a.y), (b.x, -b.y));
    let width = if width.is_nan() { 1.0 } else { width.clamp(1.0, MAX_WIDTH) };
    let dx = v1.0 - v2.0;
    let dy = v1.1 - v2.1;
    if dx * dx + dy * dy == 0.0 {
        return None;
    }
    let x1diff = v1.0 - v1.0.floor() - 0.5;
    let y1diff = v1.1 - v1.1.floor() - 0.5;
    let mut x2diff = v2.0 - v2.0.floor() - 0.5;
    let mut y2diff = v2.1 - v2.1.floor() - 0.5;
    let half_w = edge::iround(width) * edge::ONE / 2;
    let (mut x_off, mut y_off, mut x_off_end, mut y_off_end) = (0.0f32, 0.0f32, 0.0f32, 0.0f32);

    let (x, y);
    if dx.abs() >= dy.abs() {
        // x-major.
        let dydx = dy / dx;
        if y2diff == -0.5 && dy < 0.0 {
            y2diff = 0.5;
        }
        // Diamond-exit test of the first endpoint: is its pixel drawn?
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(x1diff) == sign(-dx) {
            false
        } else if sign(-y1diff) != sign(dy) {
            true
        } else {
            let yi = fracf(v1.1) + x1diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        // And of the last one (a line exiting there does not draw it).
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(x2diff) != sign(-dx) {
            false
        } else if sign(-y2diff) == sign(dy) {
            true
        } else {
            let yi = fracf(v2.1) + x2diff * dydx;
            yi < 1.0 && yi > 0.0
        };
        if dx < 0.0 {
            // v1 is to the left of v2: swap so v1 is on the right.
            std::mem::swap(&mut v1, &mut v2);
            // Left end (now v2, the original first vertex).
            if (x1diff <= 0.0) != draw_start {
                x_off_end = -x1diff - 0.5;
                y_off_end = x_off_end * dydx;
            }
            // Right end. (llvmpipe's source reads `x2diff > 0`; Mesa 22.3.6 measurably
            // behaves as `>= 0` here: an end exactly on a pixel centre is moved, which
            // changes only how the long edges round.)
            if (x2diff >= 0.0) != draw_end {
                x_off = -x2diff - 0.5;
                y_off = x_off * dydx;
            }
        } else {
            if (x1diff > 0.0) != draw_start {
                x_off = -x1diff + 0.5;
                y_off = x_off * dydx;
            }
            if (x2diff <= 0.0) != draw_end {
                x_off_end = -x2diff + 0.5;
                y_off_end = x_off_end * dydx;
            }
        }
        let xa = edge::iround_fixed(v1.0 + x_off - 0.5);
        let xb = edge::iround_fixed(v2.0 + x_off_end - 0.5);
        let ya = edge::iround_fixed_y(v1.1 + y_off - 0.5) + edge::ONE;
        let yb = edge::iround_fixed_y(v2.1 + y_off_end - 0.5) + edge::ONE;
        x = [xa, xb, xb, xa];
        y = [ya - half_w, yb - half_w, yb + half_w, ya + half_w];
    } else {
        // y-major.
        let dxdy = dx / dy;
        if x2diff == -0.5 && dx < 0.0 {
            x2diff = 0.5;
        }
        let draw_start = if x1diff.abs() + y1diff.abs() < 0.5 {
            true
        } else if sign(-y1diff) == sign(dy) {
            false
        } else if sign(x1diff) != sign(-dx) {
            true
        } else {
            let xi = fracf(v1.0) + y1diff * dxdy;
            xi < 1.0 && xi > 0.0
        };
        let draw_end = if x2diff.abs() + y2diff.abs() < 0.5 || sign(-y2diff) != sign(dy) {
            false
        } else if sign(x2diff) == sign(-dx) {
            true
        } else {
            let xi = fracf(v2.0) + y2diff * dxdy;
            (0.0..1.0).contains(&xi)
        };
        // Which ends the plain parallelogram draws follows the tie rule (bottom-left in GL,
        // i.e. llvmpipe's bottom_edge_rule in its y-down frame).
        if dy > 0.0 {
            // v1 below v2 (lp frame): swap so v1 is on top.
            std::mem::swap(&mut v1, &mut v2);
            if (y1diff >= 0.0) != draw_start {
                y_off_end = -y1diff + 0.5;
                x_off_end = y_off_end * dxdy;
            }
            // As for x-major lines: measured as `<= 0`, not the source's `< 0`.
            if (y2diff <= 0.0) != draw_end {
                y_off = -y2diff + 0.5;
                x_off = y_off * dxdy;
            }
        } else {
            if (y1diff < 0.0) != draw_start {
                y_off = -y1diff - 0.5;
                x_off = y_off * dxdy;
            }
            if (y2diff >= 0.0) != draw_end {
                y_off_end = -y2diff - 0.5;
                x_off_end = y_off_end * dxdy;
            }
        }
        let xa = edge::iround_fixed(v1.0 + x_off - 0.5);
        let xb = edge::iround_fixed(v2.0 + x_off_end - 0.5);
        let ya = edge::iround_fixed_y(v1.1 + y_off - 0.5) + edge::ONE;
        let yb = edge::iround_fixed_y(v2.1 + y_off_end - 0.5) + edge::ONE;
        x = [xa - half_w, xb - half_w, xb + half_w, xa + half_w];
        y = [ya, yb, yb, ya];
    }
    Some([0, 1, 2, 3].map(|i| Fx { x: x[i], y: y[i] }))
}

/// Planes of a line: every value interpolated along the major axis.
pub fn line_planes(a: &WinVertex, b: &WinVertex, n_var: usize) -> Planes {
    let (ax, ay, bx, by) = (a.x as f64, a.y as f64, b.x as f64, b.y as f64);
    let x_major = (ax - bx).abs() >= (ay - by).abs();
    let plane = |va: f64, vb: f64| -> Plane {
        if x_major {
            let g = (va - vb) / (ax - bx);
            if g.is_finite() {
                return Plane { a: g as f32, b: 0.0, c: (va - g * ax) as f32 };
            }
        } else {
            let g = (va - vb) / (ay - by);
            if g.is_finite() {
                return Plane { a: 0.0, b: g as f32, c: (va - g * ay) as f32 };
            }
        }
        Plane::constant(va as f32)
    };
    let mut p = Planes { n_var: n_var.min(super::MAX_VARYINGS), ..Default::default() };
    p.z = plane(a.z as f64, b.z as f64);
    let (wa, wb) = (a.inv_w as f64, b.inv_w as f64);
    p.inv_w = plane(wa, wb);
    for i in 0..p.n_var {
        p.var[i] = plane(a.var[i] as f64 * wa, b.var[i] as f64 * wb);
    }
    p
}

/// Rasterize the segment a–b of a line of the given width.
pub fn rasterize_line(
    a: &WinVertex,
    b: &WinVertex,
    width: f32,
    n_var: usize,
    clip: &ClipRect,
    sink: &mut dyn SpanSink,
) {
    if clip.is_empty() {
        return;
    }
    let Some(q) = line_quad(a, b, width) else { return };
    let Some(bounds) = edge::pixel_bounds(&q, clip) else { return };
    let edges = [Edge::new(q[0], q[1]), Edge::new(q[1], q[2]), Edge::new(q[2], q[3]), Edge::new(q[3], q[0])];
    let planes = line_planes(a, b, n_var);
    sink.primitive(&planes);
    edge::for_each_span(&edges, bounds, |y, x0, x1| sink.span(&planes, y, x0, x1));
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::triangle::tests::{covered, pixels, wv, Count, BIG, WIN64};

    fn line(a: (f32, f32), b: (f32, f32), w: f32) -> Count {
        let mut c = Count::default();
        rasterize_line(&wv(a.0, a.1), &wv(b.0, b.1), w, 0, &BIG, &mut c);
        c
    }

    /// Coverage recorded from Mesa 22.3.6 llvmpipe (see the triangle references):
    /// (width, x1, y1, x2, y2), covered pixels.
    #[allow(clippy::excessive_precision)] // f32 values as printed with %.9g
    const MESA_LINES: &[([f32; 5], &str)] = &[
        ([1.4, 25.0, 62.5, 25.0, 50.5], "24 51 24 52 24 53 24 54 24 55 24 56 24 57 24 58 24 59 24 60 24 61 24 62"),
        ([0.5, 15.5, 46.0, 6.5, 46.0], "7 45 8 45 9 45 10 45 11 45 12 45 13 45 14 45"),
        ([1.0, 23.75, 6.25, 23.75, 19.5], "23 6 23 7 23 8 23 9 23 10 23 11 23 12 23 13 23 14 23 15 23 16 23 17 23 18"),
        ([5.0, 52.5, 51.0, 52.5, 52.0], "50 51 51 51 52 51 53 51 54 51"),
        ([0.5, 36.0, 42.0, 41.5, 48.5], "36 42 37 43 38 44 38 45 39 46 40 47"),
        ([1.0, 14.25, 40.0, 26.0, 40.0], "14 39 15 39 16 39 17 39 18 39 19 39 20 39 21 39 22 39 23 39 24 39 25 39"),
        ([5.0, 59.0, 53.5, 59.5, 52.25], "56 53 57 53 58 53 59 53 60 53"),
        ([1.0, 49.75, 58.5, 36.0, 58.5], "36 58 37 58 38 58 39 58 40 58 41 58 42 58 43 58 44 58 45 58 46 58 47 58 48 58 49 58"),
        ([2.0, 49.2314453, 26.0, 50.3083, 26.7999992], "49 25 49 26"),
        ([1.0, 5.0, 53.1308594, 9.59179688, 52.8816414], "7 52 8 52 5 53 6 53"),
        ([1.0, 63.5, 30.5, 56.5, 20.9257812], "56 21 57 22 58 23 59 24 59 25 60 26 61 27 62 28 62 29 63 30"),
        ([1.0, 18.9296875, 34.5712891, 18.3566399, 36.0641594], "18 35"),
        // Ends exactly on pixel centres of the right (x-major) or top (y-major) end: these
        // pin the measured `>= 0` / `<= 0` end tests (one pixel differs otherwise).
        ([1.0, 11.4609375, 32.9648438, 40.5, 24.4101562], "39 24 35 25 36 25 37 25 38 25 32 26 33 26 34 26 28 27 29 27 30 27 31 27 25 28 26 28 27 28 22 29 23 29 24 29 18 30 19 30 20 30 21 30 15 31 16 31 17 31 11 32 12 32 13 32 14 32"),
        ([0.5, 41.0, 22.5, 9.69238281, 59.5], "40 22 40 23 39 24 38 25 37 26 36 27 35 28 35 29 34 30 33 31 32 32 31 33 30 34 29 35 29 36 28 37 27 38 26 39 25 40 24 41 24 42 23 43 22 44 21 45 20 46 19 47 19 48 18 49 17 50 16 51 15 52 14 53 13 54 13 55 12 56 11 57 10 58"),
    ];

    #[test]
    fn matches_mesa_llvmpipe_coverage() {
        for (l, want) in MESA_LINES {
            let mut c = Count::default();
            rasterize_line(&wv(l[1], l[2]), &wv(l[3], l[4]), l[0], 0, &WIN64, &mut c);
            assert_eq!(covered(&c), pixels(want), "{l:?}");
        }
    }

    #[test]
    fn x_major_width_one_gives_one_fragment_per_column() {
        for &(a, b) in &[
            ((0.3, 0.7), (17.8, 9.2)),
            ((17.8, 9.2), (0.3, 0.7)),
            ((2.5, 2.5), (12.5, 7.5)),
            ((1.0, 5.0), (30.0, 4.0)),
            ((3.2, 8.9), (20.1, -3.3)),
        ] {
            let c = line(a, b, 1.0);
            let mut cols: Vec<i32> = c.hits.keys().map(|k| k.0).collect();
            cols.sort();
            let n = cols.len();
            cols.dedup();
            assert_eq!(cols.len(), n, "two fragments in one column: {a:?}-{b:?}");
            // Contiguous columns covering the line's extent, give or take the ends.
            assert!(cols.windows(2).all(|w| w[1] == w[0] + 1), "gap: {a:?}-{b:?} {cols:?}");
            let len = (a.0 - b.0).abs();
            assert!((n as f32 - len).abs() <= 1.0, "{a:?}-{b:?}: {n} columns");
        }
    }

    #[test]
    fn y_major_width_one_gives_one_fragment_per_row() {
        let c = line((4.2, 0.6), (9.7, 20.3), 1.0);
        let mut rows: Vec<i32> = c.hits.keys().map(|k| k.1).collect();
        rows.sort();
        let n = rows.len();
        rows.dedup();
        assert_eq!(rows.len(), n);
        assert!((n as i32 - 20).abs() <= 1);
    }

    #[test]
    fn horizontal_line_through_centres_half_open() {
        // From the centre of pixel 2 to the centre of pixel 8 on row 3: the diamond-exit
        // rule draws 2..8 (the first pixel, not the last).
        let c = line((2.5, 3.5), (8.5, 3.5), 1.0);
        let mut k: Vec<_> = c.hits.keys().copied().collect();
        k.sort();
        assert_eq!(k, (2..8).map(|x| (x, 3)).collect::<Vec<_>>());
    }

    #[test]
    fn wide_line_is_width_rows_tall() {
        let c = line((2.5, 10.5), (20.5, 10.5), 3.0);
        for x in 2..20 {
            let rows: Vec<_> = c.hits.keys().filter(|k| k.0 == x).map(|k| k.1).collect();
            assert_eq!(rows.len(), 3, "column {x}");
        }
    }

    #[test]
    fn attributes_interpolate_along_the_line() {
        let (mut a, mut b) = (wv(0.5, 0.5), wv(10.5, 0.5));
        a.var[0] = 0.0;
        b.var[0] = 1.0;
        a.z = 0.25;
        b.z = 0.75;
        let p = line_planes(&a, &b, 1);
        assert!((p.var[0].at(5.5, 0.5) - 0.5).abs() < 1e-6);
        assert!((p.z.at(5.5, 7.0) - 0.5).abs() < 1e-6);
    }

    #[test]
    fn nan_and_degenerate_lines_produce_nothing() {
        assert_eq!(line((f32::NAN, 0.0), (5.0, 5.0), 1.0).spans, 0);
        assert_eq!(line((0.0, 0.0), (f32::INFINITY, 5.0), 1.0).spans, 0);
        assert_eq!(line((1e30, 0.0), (5.0, 5.0), 1.0).spans, 0);
        assert_eq!(line((3.0, 3.0), (3.0, 3.0), 1.0).spans, 0);
        assert!(line((0.0, 0.5), (5.0, 0.5), f32::NAN).spans > 0);
    }
}
