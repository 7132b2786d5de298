//! Point rasterization (§3.3, non-smooth points) as llvmpipe does it (lp_setup_point.c).
//!
//! GL 2.1's rule for non-antialiased points: a point of size s covers a w × w square of
//! pixels, w = s rounded to an integer (at least 1), centred on the pixel containing the
//! point for odd w and on the nearest pixel corner for even w — with llvmpipe's rounding
//! (see `point_rect`; measured against Mesa 22.3.6: sizes 1.5 and 2.5 draw 1 and 2 pixels
//! wide, and a size-4 point at y = 43.5 covers rows 42..45). Sizes are clamped to
//! [`MAX_SIZE`]. Every attribute is constant over the point (the vertex's values).

use super::edge;
use super::{ClipRect, Plane, Planes, SpanSink, WinVertex};

/// Largest point size drawn (Mesa's ALIASED_POINT_SIZE_RANGE maximum).
pub const MAX_SIZE: f32 = 255.0;

/// The planes of a point: the vertex's values, constant.
pub fn point_planes(v: &WinVertex, n_var: usize) -> Planes {
    let mut p = Planes { n_var: n_var.min(super::MAX_VARYINGS), ..Default::default() };
    p.z = Plane::constant(v.z);
    p.inv_w = Plane::constant(v.inv_w);
    for i in 0..p.n_var {
        p.var[i] = Plane::constant(v.var[i] * v.inv_w);
    }
    p
}

/// The inclusive GL pixel rectangle (x0, y0, x1, y1) a point covers: llvmpipe's "legacy"
/// GL 2.1 point rule (used without multisampling and point sprites). The size is rounded
/// to an integer w ≥ 1 (halves round down); odd sizes centre on the pixel holding the
/// point, even sizes on the pixel corner nearest to it. Coordinates are snapped to 1/256
/// first, in llvmpipe's y-down frame, as it does.
fn point_rect(v: &WinVertex, size: f32) -> Option<(i64, i64, i64, i64)> {
    if !(edge::in_range(v.x) && edge::in_range(v.y)) {
        return None;
    }
    let size = if size.is_nan() { 1.0 } else { size.clamp(0.0, MAX_SIZE) };
    let w = (((edge::iround_fixed(size) + edge::ONE / 2 - 1) & !(edge::ONE - 1)).max(edge::ONE)) >> edge::ORDER;
    // Gallium: x0 = iround(256·x); y0 = iround(256·y_g) − 1 with y_g = H − y (the −1 is
    // the bottom-edge-rule adjustment). Here y_g − H = −y; rows are mapped back below.
    let x0 = edge::iround_fixed(v.x);
    let y0 = edge::iround_fixed_y(-v.y) - 1;
    let (gx, gy) = if w & 1 == 1 {
        ((x0 >> edge::ORDER) - (w - 1) / 2, (y0 >> edge::ORDER) - (w - 1) / 2)
    } else {
        (((x0 + edge::ONE / 2) >> edge::ORDER) - w / 2, ((y0 + edge::ONE / 2) >> edge::ORDER) - w / 2)
    };
    // Gallium rows H + gy .. H + gy + w − 1 are GL rows −gy − w .. −gy − 1.
    Some((gx, -gy - w, gx + w - 1, -gy - 1))
}

/// Rasterize one point of the given size.
pub fn rasterize_point(v: &WinVertex, size: f32, n_var: usize, clip: &ClipRect, sink: &mut dyn SpanSink) {
    let Some((x0, y0, x1, y1)) = point_rect(v, size) else { return };
    let x0 = x0.max(clip.x0 as i64);
    let x1 = (x1 + 1).min(clip.x1 as i64);
    let y0 = y0.max(clip.y0 as i64);
    let y1 = (y1 + 1).min(clip.y1 as i64);
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let planes = point_planes(v, n_var);
    sink.primitive(&planes);
    for y in y0..y1 {
        sink.span(&planes, y as i32, x0 as i32, x1 as i32);
    }
}

/// What a point sprite needs besides its vertex and size (GL 2.0 §3.4.1).
#[derive(Clone, Copy, Debug)]
pub struct Sprite {
    /// Bit u: texture unit u's coordinates are replaced (COORD_REPLACE).
    pub replace: u8,
    /// POINT_SPRITE_COORD_ORIGIN is UPPER_LEFT: t runs from 1 at the bottom to 0 at the top.
    pub upper_left: bool,
    pub n_var: usize,
    pub depth_bits: u32,
}

/// Rasterize a point sprite (GL 2.0 §3.4.1): the fragments whose centres lie inside the
/// square of side `size` (not rounded) centred on the point, as a quad of two triangles
/// with the polygon rasterization rule (llvmpipe's point_quad_rasterization). Texture units
/// in `s.replace` get s = ½ + (x_f + ½ − x_w)/size and t = ½ ± (y_f + ½ − y_w)/size: the
/// corners carry 0 and 1 and the planes interpolate linearly (every corner has the point's
/// w); the other attributes are the vertex's.
pub fn rasterize_sprite(v: &WinVertex, size: f32, s: &Sprite, clip: &ClipRect, sink: &mut dyn SpanSink) {
    let h = size * 0.5;
    let corner = |dx: f32, dy: f32| {
        let mut c = *v;
        c.x = v.x + dx * h;
        c.y = v.y + dy * h;
        for u in 0..super::MAX_VARYINGS.saturating_sub(super::var::TEX) / 4 {
            if s.replace & (1 << u) != 0 {
                let t = super::var::TEX + 4 * u;
                let tc = if s.upper_left { (1.0 - dy) * 0.5 } else { (1.0 + dy) * 0.5 };
                c.var[t..t + 4].copy_from_slice(&[(1.0 + dx) * 0.5, tc, 0.0, 1.0]);
            }
        }
        c
    };
    let q = [corner(-1.0, -1.0), corner(1.0, -1.0), corner(1.0, 1.0), corner(-1.0, 1.0)];
    let p = super::triangle::TriParams { n_var: s.n_var, depth_bits: s.depth_bits, ..Default::default() };
    super::triangle::rasterize(&[q[0], q[1], q[2]], &p, clip, sink);
    super::triangle::rasterize(&[q[0], q[2], q[3]], &p, clip, sink);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::raster::triangle::tests::{covered, pixels, wv, Count, BIG, WIN64};

    fn pt(x: f32, y: f32, s: f32) -> Vec<(i32, i32)> {
        let mut c = Count::default();
        rasterize_point(&wv(x, y), s, 0, &BIG, &mut c);
        assert!(c.hits.values().all(|&n| n == 1));
        let mut k: Vec<_> = c.hits.keys().copied().collect();
        k.sort();
        k
    }

    /// Coverage recorded from Mesa 22.3.6 llvmpipe: (size, x, y), covered pixels.
    #[allow(clippy::excessive_precision)] // f32 values as printed with %.9g
    const MESA_POINTS: &[([f32; 3], &str)] = &[
        ([1.5, 63.0, 22.25], "63 22"),
        ([0.3, 37.25, 51.5], "37 51"),
        ([2.0, 28.0, 46.75], "27 46 28 46 27 47 28 47"),
        ([1.0, 41.5, 61.2988281], "41 61"),
        ([1.5, 40.5205078, 32.796875], "40 32"),
        ([4.0, 53.5224609, 43.5], "52 42 53 42 54 42 55 42 52 43 53 43 54 43 55 43 52 44 53 44 54 44 55 44 52 45 53 45 54 45 55 45"),
        ([2.5, 10.0, 10.0], "9 9 10 9 9 10 10 10"),
    ];

    #[test]
    fn matches_mesa_llvmpipe_coverage() {
        for (p, want) in MESA_POINTS {
            let mut c = Count::default();
            rasterize_point(&wv(p[1], p[2]), p[0], 0, &WIN64, &mut c);
            assert_eq!(covered(&c), pixels(want), "{p:?}");
        }
    }

    #[test]
    fn size_one_point_is_its_pixel() {
        assert_eq!(pt(3.5, 4.5, 1.0), vec![(3, 4)]);
        assert_eq!(pt(3.2, 4.9, 1.0), vec![(3, 4)]);
    }

    #[test]
    fn size_n_point_is_n_by_n() {
        for s in 1..8 {
            for &(x, y) in &[(10.5f32, 10.5f32), (10.0, 10.0), (10.3, 9.8)] {
                assert_eq!(pt(x, y, s as f32).len(), s * s, "size {s} at {x},{y}");
            }
        }
        // Size 2 at a pixel corner: the four pixels around it.
        assert_eq!(pt(10.0, 10.0, 2.0), vec![(9, 9), (9, 10), (10, 9), (10, 10)]);
    }

    #[test]
    fn nan_point_produces_nothing() {
        assert!(pt(f32::NAN, 1.0, 1.0).is_empty());
        assert!(pt(1.0, f32::INFINITY, 1.0).is_empty());
        assert_eq!(pt(1.5, 1.5, f32::NAN).len(), 1);
    }
}
