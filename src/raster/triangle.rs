//! Triangle rasterization (§3.5.1) as llvmpipe does it (lp_setup_tri.c):
//! vertices snapped to 1/256 pixel (round to nearest even after subtracting the pixel-centre
//! offset), integer edge functions with the bottom-left tie rule (see `edge.rs`), facing from
//! the sign of the snapped (fixed-point) area, and attribute planes from the unsnapped
//! float positions. Checked against Mesa 22.3.6: 8 400 random triangles (vertices on
//! 1/2, 1/4, 1/512 and 1/1024 grids, so ties and rounding ties occur) covered identically.
//!
//! Multisample rasterization (`api/framebuffers.rs`, "Multisampling") moves a triangle by
//! `TriParams::shade_shift` so that a sample position lands on the pixel centre; its depth
//! plane then gives the sample's depth, and the other planes are moved back
//! ([`Gradients::plane_moved`]) so that colours and texture coordinates stay those of the
//! pixel centre, as llvmpipe shades once per pixel.
//!
//! Polygon offset (§3.5.5) as llvmpipe's setup computes it for filled polygons:
//! o = factor · max(|∂z/∂x|, |∂z/∂y|) + units · 2 · mrd, mrd = 1/(2^bits − 1) — the factor
//! 2 is Mesa's (measured on Mesa 22.3.6: glPolygonOffset(0, 10) raises a Z24 depth at
//! z = ½ from 8388608 to 8388627, i.e. by 20/(2^24 − 1) before rounding).

use super::edge::{self, Edge, Fx};
use super::{ClipRect, Plane, Planes, SpanSink, WinVertex};

/// glPolygonOffset's values, when the offset applies to the primitive.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PolygonOffset {
    pub factor: f32,
    pub units: f32,
}

/// What a triangle needs besides its vertices.
#[derive(Clone, Copy, Debug)]
pub struct TriParams {
    /// Number of varyings to build planes for.
    pub n_var: usize,
    /// Polygon offset, when enabled for this polygon mode.
    pub offset: Option<PolygonOffset>,
    /// Bits of the depth buffer (the offset's unit is derived from it; 0 = no depth buffer).
    pub depth_bits: u32,
    /// Copied into [`Planes::front_facing`].
    pub front_facing: bool,
    /// Copied into [`Planes::flat_colors`].
    pub flat_colors: Option<[f32; 8]>,
    /// How far the vertices were moved (x, y) to rasterize one sample of a multisample
    /// framebuffer; every plane but depth is evaluated as if they had not been. Zero
    /// otherwise.
    pub shade_shift: [f32; 2],
}

impl Default for TriParams {
    fn default() -> Self {
        TriParams { n_var: 0, offset: None, depth_bits: 24, front_facing: true, flat_colors: None, shade_shift: [0.0; 2] }
    }
}

/// The snapped vertices (lp frame) of a rasterizable triangle.
/// A triangle's vertices on the rasterization grid ([`snap_triangle`]).
#[derive(Clone, Copy)]
pub struct Snapped {
    p: [Fx; 3],
    /// Twice the signed area in fixed point, > 0 when counter-clockwise in GL coordinates.
    area2: i64,
}

fn snap(v: &[WinVertex; 3]) -> Option<Snapped> {
    if !v.iter().all(|v| edge::in_range(v.x) && edge::in_range(v.y)) {
        return None;
    }
    // By index: `v.map` would copy the three vertices first.
    let p: [Fx; 3] = std::array::from_fn(|i| Fx { x: edge::snap_tri(v[i].x), y: -edge::snap_tri(v[i].y) });
    // llvmpipe's area: dx01·dy20 − dx20·dy01 in its (y-down) frame, which is the usual
    // counter-clockwise-positive area in GL's (y-up) frame.
    let (dx01, dy01) = (p[0].x - p[1].x, p[0].y - p[1].y);
    let (dx20, dy20) = (p[2].x - p[0].x, p[2].y - p[0].y);
    let area2 = dx01 * dy20 - dx20 * dy01;
    Some(Snapped { p, area2 })
}

/// Signed area (pixels²) of the triangle after snapping to the rasterization grid:
/// positive when counter-clockwise in GL window coordinates, 0 when degenerate or not
/// rasterizable (NaN, Inf, huge). Facing and culling use this sign, as llvmpipe does.
pub fn snapped_area(v: &[WinVertex; 3]) -> f64 {
    area_of(snap(v).as_ref())
}

/// The triangle on the grid, for [`area_of`] and [`rasterize_snapped`] (one snap for both);
/// None when not rasterizable.
pub fn snap_triangle(v: &[WinVertex; 3]) -> Option<Snapped> {
    snap(v)
}

/// [`snapped_area`] of a triangle snapped by [`snap_triangle`].
pub fn area_of(s: Option<&Snapped>) -> f64 {
    s.map_or(0.0, |s| s.area2 as f64 / (2.0 * (edge::ONE * edge::ONE) as f64))
}

/// Rasterize one triangle: one `sink.span` per covered run of a row.
pub fn rasterize(v: &[WinVertex; 3], p: &TriParams, clip: &ClipRect, sink: &mut dyn SpanSink) {
    rasterize_snapped(v, snap(v), p, clip, sink)
}

/// [`rasterize`] with `s` = `snap_triangle(v)`.
pub fn rasterize_snapped(v: &[WinVertex; 3], s: Option<Snapped>, p: &TriParams, clip: &ClipRect, sink: &mut dyn SpanSink) {
    let Some(s) = s else { return };
    if s.area2 == 0 || clip.is_empty() {
        return;
    }
    // Wind counter-clockwise in GL terms (positive inside), as llvmpipe swaps v0 and v1.
    let pts = if s.area2 > 0 { s.p } else { [s.p[1], s.p[0], s.p[2]] };
    let Some(bounds) = edge::pixel_bounds(&pts, clip) else { return };
    let edges = [Edge::new(pts[0], pts[1]), Edge::new(pts[1], pts[2]), Edge::new(pts[2], pts[0])];
    let planes = triangle_planes(v, p);
    sink.edges(&planes, &edges, bounds);
}

/// Gradients of a value over a triangle: (∂/∂x, ∂/∂y), computed relative to vertex 0.
struct Gradients {
    x0: f64,
    y0: f64,
    /// (dy20, dy01, dx20, dx01) / det.
    k: [f64; 4],
}

impl Gradients {
    #[inline(always)]
    fn new(v: &[WinVertex; 3]) -> Gradients {
        let (x0, y0) = (v[0].x as f64, v[0].y as f64);
        let (dx01, dy01) = (x0 - v[1].x as f64, y0 - v[1].y as f64);
        let (dx20, dy20) = (v[2].x as f64 - x0, v[2].y as f64 - y0);
        let det = dx01 * dy20 - dx20 * dy01;
        // The snapped area was nonzero; an unsnapped determinant of 0 (or subnormal
        // nonsense) would only give infinities: use constant planes then.
        let k = if det.is_normal() {
            [dy20 / det, dy01 / det, dx20 / det, dx01 / det]
        } else {
            [0.0; 4]
        };
        Gradients { x0, y0, k }
    }

    #[inline(always)]
    fn plane(&self, a0: f64, a1: f64, a2: f64) -> Plane {
        self.plane_moved(a0, a1, a2, [0.0; 2])
    }

    /// The plane of the triangle as it was before its vertices were moved by `d`: the same
    /// gradients, the value at vertex 0 found at its old position.
    #[inline(always)]
    fn plane_moved(&self, a0: f64, a1: f64, a2: f64, d: [f64; 2]) -> Plane {
        let (da01, da20) = (a0 - a1, a2 - a0);
        let [dy20, dy01, dx20, dx01] = self.k;
        let a = da01 * dy20 - da20 * dy01;
        let b = da20 * dx01 - da01 * dx20;
        let c = a0 - a * (self.x0 - d[0]) - b * (self.y0 - d[1]);
        Plane { a: a as f32, b: b as f32, c: c as f32 }
    }
}

/// The planes of a triangle: depth (plus polygon offset), 1/w and var/w.
pub fn triangle_planes(v: &[WinVertex; 3], p: &TriParams) -> Planes {
    // The same f64 operations compiled for AVX2 (four varyings per instruction instead of
    // two): the same values.
    triangle_planes_at(crate::simd::isa(), v, p)
}

crate::simd::multiversion! {
    fn triangle_planes_at(v: &[WinVertex; 3], p: &TriParams) -> Planes = triangle_planes_body;
}

#[inline(always)]
fn triangle_planes_body(v: &[WinVertex; 3], p: &TriParams) -> Planes {
    let g = Gradients::new(v);
    let mut planes = Planes { n_var: p.n_var.min(super::MAX_VARYINGS), front_facing: p.front_facing, flat_colors: p.flat_colors, ..Default::default() };
    let (z0, z1, z2) = (v[0].z as f64, v[1].z as f64, v[2].z as f64);
    let mut z = g.plane(z0, z1, z2);
    if let Some(off) = p.offset {
        let slope = (z.a.abs() as f64).max(z.b.abs() as f64);
        z.c = (z.c as f64 + offset_value(off, slope, p.depth_bits)) as f32;
    }
    planes.z = z;
    let w = [v[0].inv_w as f64, v[1].inv_w as f64, v[2].inv_w as f64];
    let d = p.shade_shift.map(|s| s as f64);
    planes.inv_w = g.plane_moved(w[0], w[1], w[2], d);
    for i in 0..planes.n_var {
        planes.var[i] = g.plane_moved(
            v[0].var[i] as f64 * w[0],
            v[1].var[i] as f64 * w[1],
            v[2].var[i] as f64 * w[2],
            d,
        );
    }
    planes
}

/// The offset o of §3.5.5 for a polygon of maximum depth slope `slope`.
fn offset_value(off: PolygonOffset, slope: f64, depth_bits: u32) -> f64 {
    let mrd = if depth_bits == 0 { 0.0 } else { 1.0 / ((1u64 << depth_bits.min(32)) - 1) as f64 };
    let o = off.factor as f64 * slope + off.units as f64 * 2.0 * mrd;
    if o.is_finite() {
        o
    } else {
        0.0
    }
}

/// The depth offset of a polygon, for polygons drawn as lines or points (GL_LINE/GL_POINT
/// polygon modes: the caller adds it to the edges' or vertices' window z). 0 for a
/// degenerate polygon's slope.
pub fn polygon_offset(v: &[WinVertex; 3], off: PolygonOffset, depth_bits: u32) -> f32 {
    let g = Gradients::new(v);
    let z = g.plane(v[0].z as f64, v[1].z as f64, v[2].z as f64);
    let slope = (z.a.abs() as f64).max(z.b.abs() as f64);
    offset_value(off, slope, depth_bits) as f32
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use std::collections::HashMap;

    /// Counts how often each pixel is produced, and keeps the last planes.
    #[derive(Default)]
    pub struct Count {
        pub hits: HashMap<(i32, i32), u32>,
        pub spans: usize,
        pub planes: Option<Planes>,
    }
    impl SpanSink for Count {
        fn span(&mut self, planes: &Planes, y: i32, x0: i32, x1: i32) {
            assert!(x0 < x1, "empty span");
            self.spans += 1;
            for x in x0..x1 {
                *self.hits.entry((x, y)).or_default() += 1;
            }
            self.planes = Some(planes.clone());
        }
    }

    pub fn wv(x: f32, y: f32) -> WinVertex {
        WinVertex { x, y, ..Default::default() }
    }

    pub const BIG: ClipRect = ClipRect { x0: -100, y0: -100, x1: 200, y1: 200 };

    /// The 64×64 window the Mesa references below were recorded in.
    pub const WIN64: ClipRect = ClipRect { x0: 0, y0: 0, x1: 64, y1: 64 };

    /// "x y x y …" → sorted pixel list.
    pub fn pixels(s: &str) -> Vec<(i32, i32)> {
        let v: Vec<i32> = s.split_whitespace().map(|t| t.parse().unwrap()).collect();
        let mut p: Vec<_> = v.chunks(2).map(|c| (c[0], c[1])).collect();
        p.sort();
        p
    }

    pub fn covered(c: &Count) -> Vec<(i32, i32)> {
        assert!(c.hits.values().all(|&n| n == 1));
        let mut k: Vec<_> = c.hits.keys().copied().collect();
        k.sort();
        k
    }

    fn tri(c: &mut Count, a: (f32, f32), b: (f32, f32), d: (f32, f32)) {
        rasterize(&[wv(a.0, a.1), wv(b.0, b.1), wv(d.0, d.1)], &TriParams::default(), &BIG, c);
    }

    /// Pixel centres strictly inside, plus the tie cases, by brute force in exact rationals.
    fn brute(v: [(f32, f32); 3]) -> Vec<(i32, i32)> {
        let mut out = vec![];
        let s = snap(&[wv(v[0].0, v[0].1), wv(v[1].0, v[1].1), wv(v[2].0, v[2].1)]).unwrap();
        let pts = if s.area2 > 0 { s.p } else { [s.p[1], s.p[0], s.p[2]] };
        let e = [Edge::new(pts[0], pts[1]), Edge::new(pts[1], pts[2]), Edge::new(pts[2], pts[0])];
        for py in -100..200 {
            for px in -100..200 {
                let (x, y) = (px as i64 * 256, -(py as i64) * 256);
                if e.iter().all(|e| e.at(x, y) > 0) {
                    out.push((px, py));
                }
            }
        }
        out
    }

    #[test]
    fn spans_match_per_pixel_edge_tests() {
        let mut seed = 7u32;
        let mut r = || {
            seed = seed.wrapping_mul(1103515245).wrapping_add(12345);
            ((seed >> 8) % 40000) as f32 / 1000.0 - 5.0
        };
        for _ in 0..200 {
            let v = [(r(), r()), (r(), r()), (r(), r())];
            let mut c = Count::default();
            tri(&mut c, v[0], v[1], v[2]);
            let mut got: Vec<_> = c.hits.keys().copied().collect();
            got.sort_by_key(|&(x, y)| (y, x));
            let mut want = brute(v);
            want.sort_by_key(|&(x, y)| (y, x));
            assert_eq!(got, want, "{v:?}");
            assert!(c.hits.values().all(|&n| n == 1));
        }
    }

    /// Coverage recorded from Mesa 22.3.6 llvmpipe (OSMesa, 64×64, glOrtho(0,64,0,64),
    /// vertex coordinates exact in f32): (vertices, covered pixels).
    #[allow(clippy::excessive_precision)] // f32 values as printed with %.9g
    const MESA_TRIANGLES: &[([f32; 6], &str)] = &[
        ([5.0, 6.5, 9.0, 6.5, 19.5, 10.0], "5 6 6 6 7 6 8 6 9 7 10 7 11 7 13 8 14 8 17 9"),
        ([15.0, 22.5, 12.5, 22.5, 10.5, 10.0], "11 13 11 14 11 15 12 16 12 17 12 18 13 18 12 19 13 19 12 20 13 20 12 21 13 21 14 21"),
        ([14.0, 14.5, 16.5, 14.5, 11.0, 20.5], "14 14 15 14 13 15 14 15 15 15 13 16 14 16 12 17 13 17 12 18 11 19"),
        ([16.5, 17.5, 10.0, 17.5, 6.0, 16.0], "7 16 8 16"),
        ([7.0, 36.5898438, 6.27001953, 35.8432617, 11.0, 32.0187988], "10 32 9 33 8 34 7 35"),
        ([15.0, 20.7646484, 18.1159668, 18.3011475, 13.4041748, 20.4169922], "15 19 16 19 14 20"),
    ];

    #[test]
    fn matches_mesa_llvmpipe_coverage() {
        for (v, want) in MESA_TRIANGLES {
            let mut c = Count::default();
            let t = [wv(v[0], v[1]), wv(v[2], v[3]), wv(v[4], v[5])];
            rasterize(&t, &TriParams::default(), &WIN64, &mut c);
            assert_eq!(covered(&c), pixels(want), "{v:?}");
        }
    }

    #[test]
    fn quad_at_integer_coordinates_covers_exactly_its_pixels() {
        let mut c = Count::default();
        // Pixels 2..6 × 3..7.
        tri(&mut c, (2.0, 3.0), (6.0, 3.0), (6.0, 7.0));
        tri(&mut c, (2.0, 3.0), (6.0, 7.0), (2.0, 7.0));
        assert_eq!(c.hits.len(), 16);
        for y in 3..7 {
            for x in 2..6 {
                assert_eq!(c.hits.get(&(x, y)), Some(&1), "pixel {x},{y}");
            }
        }
    }

    /// Two triangles sharing the edge a–b: every pixel of the union exactly once.
    fn shared_edge(a: (f32, f32), b: (f32, f32), l: (f32, f32), r: (f32, f32)) {
        let mut both = Count::default();
        tri(&mut both, a, b, l);
        tri(&mut both, b, a, r);
        assert!(both.hits.values().all(|&n| n == 1), "double coverage on {a:?}-{b:?}");
        // The union must equal the coverage of the quad split the other way.
        let mut other = Count::default();
        tri(&mut other, l, a, r);
        tri(&mut other, l, r, b);
        assert!(other.hits.values().all(|&n| n == 1));
        let mut k1: Vec<_> = both.hits.keys().collect();
        let mut k2: Vec<_> = other.hits.keys().collect();
        k1.sort();
        k2.sort();
        assert_eq!(k1, k2, "hole or overlap along {a:?}-{b:?}");
    }

    #[test]
    fn shared_edges_cover_once() {
        // Diagonal through pixel centres.
        shared_edge((0.5, 0.5), (10.5, 10.5), (0.5, 10.5), (10.5, 0.5));
        // Vertical edge through pixel centres.
        shared_edge((5.5, 0.0), (5.5, 10.0), (0.0, 5.0), (11.0, 5.0));
        // Horizontal edge through pixel centres.
        shared_edge((0.0, 4.5), (10.0, 4.5), (5.0, 0.0), (5.0, 9.0));
        // Arbitrary.
        shared_edge((1.3, 0.7), (8.9, 9.1), (0.2, 8.0), (9.5, 1.0));
    }

    #[test]
    fn fill_rule_is_bottom_left_in_gl_coordinates() {
        // Square 2..6 with edges through pixel centres: left (x = 2.5) and bottom (y = 2.5)
        // samples are in, right (x = 5.5) and top (y = 5.5) samples out.
        let mut c = Count::default();
        tri(&mut c, (2.5, 2.5), (5.5, 2.5), (5.5, 5.5));
        tri(&mut c, (2.5, 2.5), (5.5, 5.5), (2.5, 5.5));
        let mut k: Vec<_> = c.hits.keys().copied().collect();
        k.sort();
        let want: Vec<_> = (2..5).flat_map(|x| (2..5).map(move |y| (x, y))).collect();
        assert_eq!(k, want);
    }

    #[test]
    fn facing_sign() {
        let ccw = [wv(0.0, 0.0), wv(4.0, 0.0), wv(0.0, 4.0)];
        assert_eq!(snapped_area(&ccw), 8.0);
        let cw = [ccw[0], ccw[2], ccw[1]];
        assert_eq!(snapped_area(&cw), -8.0);
        // Collapses when snapped: 1/1024 apart.
        let thin = [wv(0.0, 0.0), wv(4.0, 0.0), wv(8.0, 1.0 / 1024.0)];
        assert_eq!(snapped_area(&thin), 0.0);
    }

    #[test]
    fn plane_values_at_pixel_centres() {
        let mut v = [wv(0.0, 0.0), wv(8.0, 0.0), wv(0.0, 8.0)];
        v[0].z = 0.0;
        v[1].z = 1.0;
        v[2].z = 0.5;
        v[0].var[0] = 1.0;
        v[1].var[0] = 0.0;
        v[2].var[0] = 0.0;
        let p = TriParams { n_var: 1, ..Default::default() };
        let pl = triangle_planes(&v, &p);
        // z = x/8 + y/16 at pixel (1, 2): centre (1.5, 2.5).
        assert!((pl.z.at(1.5, 2.5) - (1.5 / 8.0 + 2.5 / 16.0)).abs() < 1e-6);
        assert!((pl.var[0].at(1.5, 2.5) - (1.0 - 1.5 / 8.0 - 2.5 / 8.0)).abs() < 1e-6);
        assert_eq!(pl.inv_w.at(3.5, 3.5), 1.0);
        // Perspective: var/w and 1/w are the planes; their ratio at a vertex is the value.
        v[1].inv_w = 0.25;
        v[1].var[0] = 2.0;
        let pl = triangle_planes(&v, &p);
        let (vw, iw) = (pl.var[0].at(8.0, 0.0), pl.inv_w.at(8.0, 0.0));
        assert!((vw / iw - 2.0).abs() < 1e-5);
    }

    #[test]
    fn polygon_offset_units_and_factor() {
        let mut v = [wv(0.0, 0.0), wv(64.0, 0.0), wv(0.0, 64.0)];
        for x in &mut v {
            x.z = 0.5;
        }
        let off = PolygonOffset { factor: 0.0, units: 1.0 };
        let p = TriParams { offset: Some(off), depth_bits: 24, ..Default::default() };
        let pl = triangle_planes(&v, &p);
        // Mesa: units · 2 / (2^24 − 1).
        let want = 0.5 + 2.0 / 16777215.0;
        assert!((pl.z.c as f64 - want).abs() < 1e-8, "{}", pl.z.c);
        // Slope 1/128 along x, factor 1.
        v[1].z = 1.0;
        let off = PolygonOffset { factor: 1.0, units: 0.0 };
        assert!((polygon_offset(&v, off, 24) - 0.5 / 64.0).abs() < 1e-7);
    }

    #[test]
    fn nan_inf_and_huge_produce_nothing() {
        for bad in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30] {
            let mut c = Count::default();
            tri(&mut c, (bad, 0.0), (10.0, 0.0), (0.0, 10.0));
            tri(&mut c, (0.0, 0.0), (10.0, bad), (0.0, 10.0));
            assert_eq!(c.spans, 0);
            assert_eq!(snapped_area(&[wv(bad, 0.0), wv(1.0, 0.0), wv(0.0, 1.0)]), 0.0);
        }
        // Large but in range: clipped to the clip rectangle, no overflow.
        let mut c = Count::default();
        tri(&mut c, (-1e6, -1e6), (1e6, -1e6), (0.0, 1e6));
        assert_eq!(c.hits.len(), 300 * 300);
    }

    #[test]
    fn clip_rect_limits_spans() {
        let mut c = Count::default();
        let clip = ClipRect { x0: 2, y0: 3, x1: 5, y1: 4 };
        rasterize(&[wv(0.0, 0.0), wv(10.0, 0.0), wv(0.0, 10.0)], &TriParams::default(), &clip, &mut c);
        let mut k: Vec<_> = c.hits.keys().copied().collect();
        k.sort();
        assert_eq!(k, vec![(2, 3), (3, 3), (4, 3)]);
    }
}
