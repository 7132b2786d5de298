//! Fixed-point edge functions: the coverage model shared by triangles, lines and points.
//!
//! This is the model of Mesa's llvmpipe (lp_setup_tri.c, lp_rast_tri_tmp.h), which is what
//! OSMesa renders with, reproduced so that coverage matches it pixel for pixel:
//!
//! * Vertices are snapped to 8 sub-pixel bits after subtracting the pixel-centre offset ½, so
//!   the sample of pixel (px, py) sits at the integer fixed-point position (256·px, 256·py).
//! * Every edge a→b of a convex polygon (triangle, line quad, point square) gets an integer
//!   edge function, positive inside; a pixel is covered when all are > 0.
//! * Ties (a sample exactly on an edge) are broken by adding 1 to the edge constant of the
//!   edges that own their samples: left edges, and horizontal edges on the bottom side in GL
//!   window coordinates. Two polygons sharing an edge therefore never both cover a sample,
//!   and never both miss it.
//!
//! Mesa renders OSMesa buffers y-flipped (gallium surfaces are y-down; OSMesa's framebuffer
//! is a window-system one, so the state tracker inverts the viewport and selects
//! `bottom_edge_rule`; OSMesa flips rows again when it copies to the client buffer). The
//! rules above are written in that y-down frame, so this module works in it too. The
//! "lp frame" is gallium's translated by whole pixels (which changes nothing): fixed-point x
//! as gallium's, fixed-point y = gallium's − 256·(H − 1), so the sample of GL pixel (px, py)
//! is at (256·px, −256·py). In floats, a point at GL y has lp-frame y′ = −y (gallium's y − H);
//! llvmpipe's snapping formulas apply to y′ unchanged, and the result is then moved by +256.
//!
//! Spans are found per row analytically: each edge bounds the row's run from one side at
//! ⌊n/d⌋ for a numerator n linear in the row. The first row divides; every next row steps
//! the quotient and remainder by the constant ⌊Δn/d⌋, Δn mod d with one carry, so a row
//! costs a few additions per edge (64-bit division is tens of cycles), the same integers as
//! dividing each row (tested), and coverage costs O(rows), not O(pixels).

use super::ClipRect;

/// Sub-pixel bits (llvmpipe FIXED_ORDER).
pub const ORDER: u32 = 8;
/// One pixel in fixed point.
pub const ONE: i64 = 1 << ORDER;
/// Largest |window coordinate| (pixels) rasterized. Beyond this the fixed-point products
/// could overflow; such primitives are dropped (the caller clips to the view volume, so
/// only absurd viewports get here).
pub const MAX_COORD: f32 = (1 << 20) as f32;

/// A point in the lp frame, fixed point.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Fx {
    pub x: i64,
    pub y: i64,
}

/// Whether `v` can be rasterized (finite and not absurdly far away).
#[inline]
pub fn in_range(v: f32) -> bool {
    v.abs() <= MAX_COORD // false for NaN
}

/// Triangle snapping: (v − ½)·256 in f32, rounded to nearest, ties to even (llvmpipe uses
/// `cvtps2dq` in the default rounding mode).
#[inline]
pub fn snap_tri(v: f32) -> i64 {
    round_ties_even((v - 0.5) * 256.0) as i64
}

/// `f32::round_ties_even` without a libm call (baseline x86-64 has no rounding
/// instruction): below 2^23 in magnitude, adding and removing ±2^23 rounds to an integer in
/// the default rounding mode, ties to even; from 2^23 on every f32 is an integer already.
/// The same value for every input (NaN stays NaN; the sign of a zero may differ, which the
/// conversion to an integer ignores).
#[inline(always)]
fn round_ties_even(t: f32) -> f32 {
    const M: f32 = 8_388_608.0;
    if t.abs() < M {
        let m = M.copysign(t);
        (t + m) - m
    } else {
        t
    }
}


/// Line/point snapping of an already offset value `t` (util_iround(256·t):
/// `(int)(f + 0.5f)` for f ≥ 0, `(int)(f − 0.5f)` otherwise), for x, which is the same in
/// the lp frame as in gallium's.
#[inline]
pub fn iround_fixed(t: f32) -> i64 {
    let f = t * 256.0;
    if f >= 0.0 {
        (f + 0.5).trunc() as i64
    } else {
        (f - 0.5).trunc() as i64
    }
}

/// The same for y′ = −(GL y) (the caller adds [`ONE`] to the result, see the frame above):
/// gallium's y is y′ plus the framebuffer height, positive on screen, so its
/// half-away-from-zero rounding is half-up here.
#[inline]
pub fn iround_fixed_y(t: f32) -> i64 {
    (t * 256.0 + 0.5).floor() as i64
}

/// util_iround of a plain value.
#[inline]
pub fn iround(f: f32) -> i64 {
    if f >= 0.0 {
        (f + 0.5).trunc() as i64
    } else {
        (f - 0.5).trunc() as i64
    }
}

/// One edge function E(X, Y) = c + dcdy·Y − dcdx·X (lp frame, fixed point); inside when > 0.
#[derive(Clone, Copy, Debug)]
pub struct Edge {
    dcdx: i64,
    dcdy: i64,
    c: i64,
}

impl Edge {
    /// The edge a→b of a polygon wound so that its inside is positive, with the tie rule.
    pub fn new(a: Fx, b: Fx) -> Edge {
        let dcdx = a.y - b.y;
        let dcdy = a.x - b.x;
        let mut c = dcdx * a.x - dcdy * a.y;
        // Left edges own their samples; of horizontal edges the one at the bottom in GL
        // coordinates (llvmpipe's bottom_edge_rule, chosen for window-system buffers).
        if dcdx < 0 || (dcdx == 0 && dcdy < 0) {
            c += 1;
        }
        Edge { dcdx, dcdy, c }
    }

    /// An edge from explicit coefficients (points use axis-aligned planes).
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn raw(dcdx: i64, dcdy: i64, c: i64) -> Edge {
        Edge { dcdx, dcdy, c }
    }

    /// Value at lp-frame fixed point (x, y).
    #[inline]
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn at(&self, x: i64, y: i64) -> i64 {
        self.c + self.dcdy * y - self.dcdx * x
    }
}

/// Inclusive GL pixel bounds of the samples inside the fixed-point hull of `pts`,
/// intersected with `clip` (exclusive upper bounds there). None when empty.
pub fn pixel_bounds(pts: &[Fx], clip: &ClipRect) -> Option<(i32, i32, i32, i32)> {
    let (mut x0, mut x1, mut y0, mut y1) = (i64::MAX, i64::MIN, i64::MAX, i64::MIN);
    for p in pts {
        x0 = x0.min(p.x);
        x1 = x1.max(p.x);
        y0 = y0.min(p.y);
        y1 = y1.max(p.y);
    }
    // Samples at X = 256·px; GL row py samples at lp Y = −256·py.
    let px0 = ceil_div(x0, ONE).max(clip.x0 as i64);
    let px1 = x1.div_euclid(ONE).min(clip.x1 as i64 - 1);
    let py0 = ceil_div(-y1, ONE).max(clip.y0 as i64);
    let py1 = (-y0).div_euclid(ONE).min(clip.y1 as i64 - 1);
    if px0 > px1 || py0 > py1 {
        return None;
    }
    Some((px0 as i32, py0 as i32, px1 as i32, py1 as i32))
}

#[inline]
fn ceil_div(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

/// One edge's bound on the runs of successive rows (see the module note).
///
/// The row loop is branch-free: which side an edge bounds is fixed per triangle but not
/// predictable from one small triangle to the next, and the carry of the stepped remainder
/// is data-dependent, so both are selects (`cmov`) rather than jumps.
#[derive(Clone, Copy)]
struct Walk {
    /// ⌊n/d⌋ for this row, or k for a horizontal edge.
    q: i64,
    /// n mod d for this row (0 for a horizontal edge).
    r: i64,
    /// Per row: n changes by Δn = qs·d + rs (0 ≤ rs < d); a horizontal edge's k by qs.
    qs: i64,
    rs: i64,
    /// The divisor; i64::MAX for a horizontal edge, so that its remainder never carries.
    d: i64,
    /// Bounds the run from above: x ≤ q.
    upper: bool,
    /// Bounds it from below: x ≥ q + 1.
    lower: bool,
}

impl Walk {
    fn new(e: &Edge, py: i32) -> Walk {
        // Along the row: E(px) = k − d·px with k = c − dcdy·256·py; the next row's k is
        // k − dcdy·256.
        let k = e.c + e.dcdy * (-(py as i64) * ONE);
        let dk = -e.dcdy * ONE;
        let d = e.dcdx * ONE;
        // d > 0: k − d·px > 0 ⇔ px ≤ ⌊(k − 1)/d⌋; d < 0: k + |d|·px > 0 ⇔ px ≥ ⌊−k/|d|⌋ + 1.
        let (upper, n, dn, d) = match d.signum() {
            // Horizontal: the whole row is inside while k > 0.
            0 => return Walk { q: k, r: 0, qs: dk, rs: 0, d: i64::MAX, upper: false, lower: false },
            1 => (true, k - 1, dk, d),
            _ => (false, -k, -dk, -d),
        };
        Walk { q: n.div_euclid(d), r: n.rem_euclid(d), qs: dn.div_euclid(d), rs: dn.rem_euclid(d), d, upper, lower: !upper }
    }

    #[inline(always)]
    fn step(&mut self) {
        // r + rs < 2d: at most one carry.
        let r = self.r + self.rs;
        let carry = r >= self.d;
        self.r = if carry { r - self.d } else { r };
        self.q += self.qs + carry as i64;
    }
}

/// Call `f(y, x0, x1)` (x1 exclusive) for the covered run of every row of GL pixels in
/// `bounds` (inclusive, from [`pixel_bounds`]). Convex polygons have one run per row.
/// Always inlined: `f` then inlines into the row loop, also in callers compiled for wider
/// vector units (`simd::avx512::flat`).
#[inline(always)]
pub fn for_each_span(edges: &[Edge], bounds: (i32, i32, i32, i32), f: impl FnMut(i32, i32, i32)) {
    let (_, by0, _, by1) = bounds;
    if by0 > by1 {
        return;
    }
    match edges {
        [a, b, c] => walk_rows([a, b, c].map(|e| Walk::new(e, by0)), bounds, f),
        [a, b, c, d] => walk_rows([a, b, c, d].map(|e| Walk::new(e, by0)), bounds, f),
        _ => for_each_span_dividing(edges, bounds, f),
    }
}

/// The rows of `bounds` bounded by `N` edge walks (a fixed `N` keeps them in registers).
#[inline(always)]
fn walk_rows<const N: usize>(mut walks: [Walk; N], bounds: (i32, i32, i32, i32), mut f: impl FnMut(i32, i32, i32)) {
    let (bx0, by0, bx1, by1) = bounds;
    for py in by0..=by1 {
        let (mut lo, mut hi) = (bx0 as i64, bx1 as i64);
        for w in &walks {
            let horizontal_out = !(w.upper | w.lower) & (w.q <= 0);
            hi = if w.upper { hi.min(w.q) } else { hi };
            lo = if w.lower { lo.max(w.q + 1) } else { lo };
            hi = if horizontal_out { i64::MIN } else { hi };
        }
        if lo <= hi {
            f(py, lo as i32, hi as i32 + 1);
        }
        for w in &mut walks {
            w.step();
        }
    }
}

/// [`for_each_span`] with one division per edge and row: the definition the stepping
/// reproduces (used for edge lists other than triangles and quads).
fn for_each_span_dividing(edges: &[Edge], bounds: (i32, i32, i32, i32), mut f: impl FnMut(i32, i32, i32)) {
    let (bx0, by0, bx1, by1) = bounds;
    for py in by0..=by1 {
        let y = -(py as i64) * ONE;
        let mut lo = bx0 as i64;
        let mut hi = bx1 as i64;
        for e in edges {
            // Along the row: E(px) = k − d·px.
            let k = e.c + e.dcdy * y;
            let d = e.dcdx * ONE;
            if d == 0 {
                if k <= 0 {
                    hi = lo - 1;
                    break;
                }
            } else if d > 0 {
                // k − d·px > 0  ⇔  px ≤ ⌊(k − 1)/d⌋
                hi = hi.min((k - 1).div_euclid(d));
            } else {
                // k + |d|·px > 0  ⇔  px ≥ ⌊−k/|d|⌋ + 1
                lo = lo.max((-k).div_euclid(-d) + 1);
            }
        }
        if lo <= hi {
            f(py, lo as i32, hi as i32 + 1);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Stepping gives the runs of dividing each row, for random triangles and quads of every
    /// size and orientation (horizontal and vertical edges, slivers, far off-screen), over
    /// full bounds and partial row ranges (the bands of the deferred queue).
    #[test]
    fn stepping_equals_dividing() {
        let mut s = 0x1234_5678u32;
        let mut rnd = |m: i64| {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            (s as i64 % (2 * m + 1)) - m
        };
        let mut runs = 0;
        for case in 0..20_000 {
            let scale = [4, 64, 2048, 1 << 18][case % 4];
            let mut pts: Vec<Fx> = (0..3 + case % 2).map(|_| Fx { x: rnd(scale), y: rnd(scale) }).collect();
            if case % 7 == 0 {
                pts[1].y = pts[0].y; // a horizontal edge
            }
            if case % 11 == 0 {
                pts[2].x = pts[1].x; // a vertical one
            }
            let edges: Vec<Edge> = (0..pts.len()).map(|i| Edge::new(pts[i], pts[(i + 1) % pts.len()])).collect();
            let (x0, x1) = (rnd(scale / 256 + 4) as i32, rnd(scale / 256 + 4) as i32);
            let (y0, y1) = (rnd(scale / 256 + 4) as i32, rnd(scale / 256 + 4) as i32);
            let bounds = (x0.min(x1), y0.min(y1), x0.max(x1), y0.max(y1));
            let (mut a, mut b) = (Vec::new(), Vec::new());
            for_each_span(&edges, bounds, |y, l, h| a.push((y, l, h)));
            for_each_span_dividing(&edges, bounds, |y, l, h| b.push((y, l, h)));
            assert_eq!(a, b, "case {case}: {pts:?} in {bounds:?}");
            runs += a.len();
        }
        // Half the polygons are wound inside-out and the smallest are sub-pixel: no runs.
        // The rest must give plenty, or the comparison proved nothing.
        assert!(runs > 100_000, "only {runs} runs compared");
    }

    #[test]
    fn round_ties_even_matches_std() {
        let mut vals = vec![0.5f32, 1.5, 2.5, -0.5, -1.5, -2.5, 0.0, -0.0, 8_388_607.5, -8_388_607.5, 8_388_608.0, 1e9, -1e9];
        vals.extend([f32::NAN, f32::INFINITY, f32::NEG_INFINITY, f32::MIN_POSITIVE, f32::MAX, f32::MIN]);
        let mut s = 0x2545_F491u32;
        for _ in 0..200_000 {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            vals.push(f32::from_bits(s));
            vals.push((s % 2_000_000) as f32 / 8.0 - 125_000.0);
        }
        for v in vals {
            let (a, b) = (super::round_ties_even(v), v.round_ties_even());
            assert!(a == b || (a.is_nan() && b.is_nan()), "{v:e}: {a} vs {b}");
            assert_eq!(a as i64, b as i64, "{v:e}");
        }
    }
}
