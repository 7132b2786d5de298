//! Constant-colour primitives: proving, once per triangle, that every fragment gets the same
//! RGBA8 colour, so that the fused opaque path can skip 1/w and the colour planes.
//!
//! ## Flat shading: exact; equal smooth colours: a proof
//! A flat-shaded triangle's fragments all get the provoking vertex's colour c (§2.14.7);
//! llvmpipe interpolates flat colours as constants, so its fragments get exactly c. The
//! colour planes hold c/w (perspective-correct interpolation, §3.5.1), and the shade stage
//! computes C(x, y) · 1/W(x, y) in f32 per pixel: c up to a few ulps. So a flat-shaded
//! triangle on the constant-colour path is written with unorm8(c) itself ([`exact`]); the
//! per-pixel paths (fog, textures, blending, …) still compute c up to those ulps, which
//! changes a pixel only when c·255 lies within them of a rounding tie.
//!
//! A smooth triangle whose vertex colours happen to be equal is interpolated per pixel by
//! llvmpipe too (with its own roundings). For those, [`constant_color`] bounds the f32
//! result over the triangle's pixel rectangle and returns the colour only when the whole
//! interval quantises to one value per channel; otherwise the primitive takes the per-pixel
//! path, so the pixels are those of the per-pixel path.
//!
//! ## The bound, per channel (u = 2⁻²⁴, the f32 unit roundoff)
//! - The planes' real values C_r = a·x + b·y + c, W_r (f32 coefficients, exact arithmetic)
//!   are linear; their ratio is linear-fractional, monotone along every segment where W_r > 0,
//!   so over the rectangle of pixel centres its extremes are at the four corners.
//! - The f32 evaluation fl(fl(a·xc) + fl(fl(b·yc) + c)) is off by at most
//!   3u·(|a·xc| + |b·yc| + |c|) (we use 4u, plus an absolute term for underflow), at most
//!   3u·(|a|·max|xc| + |b|·max|yc| + |c|) over the rectangle.
//! - Then |C/W − C_r/W_r| ≤ (E_C + |r|·E_W) / (W_min − E_W), and the two roundings of
//!   C · fl(1/W) add 2u relatively (we use 3u); the colour sum adds one more rounding.
//! - unorm8 (clamp, ×255, round) is monotone, so equal results at the interval's ends mean
//!   one result for every value in it.
//!
//! Textured paths never use this (`Stages::select` gives them no constant-colour variant).

use super::convert::unorm8;
use crate::framebuffer::pack_rgba;
use crate::raster::{var, Plane, Planes};

const U: f64 = 1.0 / 16_777_216.0;

/// Real-valued plane at a pixel centre.
#[inline]
fn at(p: &Plane, x: f64, y: f64) -> f64 {
    p.a as f64 * x + p.b as f64 * y + p.c as f64
}

/// The bound on the error of the plane's f32 evaluation at every pixel centre with
/// |xc| ≤ `mx`, |yc| ≤ `my`.
#[inline]
fn err(p: &Plane, mx: f64, my: f64) -> f64 {
    4.0 * U * ((p.a as f64).abs() * mx + (p.b as f64).abs() * my + (p.c as f64).abs()) + 1e-36
}

/// 1/w at the corners of the pixel-centre rectangle: the real plane value's reciprocal at
/// each corner, the largest error bound E_W and the smallest value W_min.
struct WCorners {
    inv: [f64; 4],
    e_w: f64,
    w_min: f64,
}

/// Over the bounding rectangle, not the triangle: W may reach 0 beyond the triangle when
/// 1/w varies a lot, and such primitives are refused (they take the per-pixel path).
#[inline(always)]
fn w_corners(w: &Plane, corners: &[(f64, f64); 4], m: (f64, f64)) -> Option<WCorners> {
    let mut wc = WCorners { inv: [0.0; 4], e_w: err(w, m.0, m.1), w_min: f64::INFINITY };
    for (k, &(x, y)) in corners.iter().enumerate() {
        let wv = at(w, x, y);
        if !(wv > 0.0 && wv.is_finite()) {
            return None;
        }
        wc.inv[k] = 1.0 / wv;
        wc.w_min = wc.w_min.min(wv);
    }
    // Keep W well away from 0 (the bound below needs W − E_W > 0; ½ leaves no doubt).
    (wc.e_w < 0.5 * wc.w_min).then_some(wc)
}

/// The interval holding the f32 value fl(P · fl(1/W)) at every pixel centre of the
/// rectangle, or None when anything is not finite ([`ratio_ranges`] does four at once).
#[cfg(test)]
fn ratio_range(p: &Plane, w: &WCorners, corners: &[(f64, f64); 4], m: (f64, f64)) -> Option<(f64, f64)> {
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for (k, &(x, y)) in corners.iter().enumerate() {
        // P·(1/W) in f64 instead of P/W: off by 2⁻⁵², inside the 1e-12 slack below.
        let r = at(p, x, y) * w.inv[k];
        lo = lo.min(r);
        hi = hi.max(r);
    }
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let r = lo.abs().max(hi.abs());
    let d = (err(p, m.0, m.1) + r * w.e_w) / (w.w_min - w.e_w);
    let slack = d + 3.0 * U * (r + d) + 1e-12 * r;
    Some((lo - slack, hi + slack))
}

/// `v` as f32, rounded down (`up` false) or up, so that the interval stays inside.
#[inline(always)]
fn to_f32(v: f64, up: bool) -> f32 {
    let f = v as f32;
    match (up, (f as f64) < v, (f as f64) > v) {
        (true, true, _) => f.next_up(),
        (false, _, true) => f.next_down(),
        _ => f,
    }
}

/// The packed RGBA8 colour every pixel centre of `bounds` (inclusive pixel rectangle, as
/// `edge::pixel_bounds` gives) gets from the shade stage without fog or textures, with the
/// colour sum when `spec` — or None when it is not provably one colour.
///
/// The four channels go through [`ratio_ranges`] side by side (the same operations per
/// channel as one [`ratio_range`] each, so the same intervals, without a branch per
/// channel).
pub(crate) fn constant_color(p: &Planes, bounds: (i32, i32, i32, i32), spec: bool) -> Option<u32> {
    constant_color_at(crate::simd::isa(), p, bounds, spec)
}

crate::simd::multiversion! {
    /// [`constant_color`] at each level (AVX2: the four channels' f64 arithmetic in one
    /// register). The same IEEE operations (Rust never contracts them into fused
    /// multiply-adds), so the same decisions.
    fn constant_color_at(p: &Planes, bounds: (i32, i32, i32, i32), spec: bool) -> Option<u32> = constant_color_body;
}

#[inline(always)]
fn constant_color_body(p: &Planes, bounds: (i32, i32, i32, i32), spec: bool) -> Option<u32> {
    let (x0, y0, x1, y1) = bounds;
    let (xa, xb) = (x0 as f64 + 0.5, x1 as f64 + 0.5);
    let (ya, yb) = (y0 as f64 + 0.5, y1 as f64 + 0.5);
    // Beyond 2^23 the pixel-centre coordinates are not exact in f32.
    if xa.abs().max(xb.abs()).max(ya.abs()).max(yb.abs()) >= 4_194_304.0 {
        return None;
    }
    let corners = [(xa, ya), (xb, ya), (xa, yb), (xb, yb)];
    let m = (xa.abs().max(xb.abs()), ya.abs().max(yb.abs()));
    let w = w_corners(&p.inv_w, &corners, m)?;
    let (mut lo, mut hi, ok) = ratio_ranges(&p.var[var::COLOR..var::COLOR + 4], &w, &corners, m);
    if !ok.iter().all(|&o| o) {
        return None;
    }
    if spec {
        // The secondary colour's alpha is not added (its slot is computed and ignored).
        let (slo, shi, sok) = ratio_ranges(&p.var[var::SPEC..var::SPEC + 4], &w, &corners, m);
        if !sok[..3].iter().all(|&o| o) {
            return None;
        }
        for i in 0..3 {
            let m = lo[i].abs().max(hi[i].abs()) + slo[i].abs().max(shi[i].abs());
            lo[i] = lo[i] + slo[i] - 2.0 * U * m;
            hi[i] = hi[i] + shi[i] + 2.0 * U * m;
        }
    }
    let mut a = [0u8; 4];
    for i in 0..4 {
        let (l, h) = (unorm8(to_f32(lo[i], false)), unorm8(to_f32(hi[i], true)));
        if l != h {
            return None;
        }
        a[i] = l;
    }
    Some(pack_rgba(a))
}

/// The packed colour of a flat-shaded triangle whose colour varyings are `c` (COLOR, then
/// SPEC): the shade stage's operations on the exact values — the colour sum when `spec`,
/// the clamp, unorm8.
pub(crate) fn exact(c: [f32; 8], spec: bool) -> u32 {
    let v: [u8; 4] = std::array::from_fn(|i| unorm8(if spec && i < 3 { c[i] + c[4 + i] } else { c[i] }));
    pack_rgba(v)
}

/// [`ratio_range`] of four planes at once: (lo, hi, finite) per plane.
#[inline(always)]
fn ratio_ranges(p: &[Plane], w: &WCorners, corners: &[(f64, f64); 4], m: (f64, f64)) -> ([f64; 4], [f64; 4], [bool; 4]) {
    let pa: [f64; 4] = std::array::from_fn(|i| p[i].a as f64);
    let pb: [f64; 4] = std::array::from_fn(|i| p[i].b as f64);
    let pc: [f64; 4] = std::array::from_fn(|i| p[i].c as f64);
    let (mut lo, mut hi) = ([f64::INFINITY; 4], [f64::NEG_INFINITY; 4]);
    for (k, &(x, y)) in corners.iter().enumerate() {
        for i in 0..4 {
            // As `at(p, x, y) * w.inv[k]`.
            let r = (pa[i] * x + pb[i] * y + pc[i]) * w.inv[k];
            lo[i] = lo[i].min(r);
            hi[i] = hi[i].max(r);
        }
    }
    let mut ok = [false; 4];
    for i in 0..4 {
        ok[i] = lo[i].is_finite() && hi[i].is_finite();
        let r = lo[i].abs().max(hi[i].abs());
        // As `err(p, m.0, m.1)`.
        let e = 4.0 * U * (pa[i].abs() * m.0 + pb[i].abs() * m.1 + pc[i].abs()) + 1e-36;
        let d = (e + r * w.e_w) / (w.w_min - w.e_w);
        let slack = d + 3.0 * U * (r + d) + 1e-12 * r;
        lo[i] -= slack;
        hi[i] += slack;
    }
    (lo, hi, ok)
}

/// The single-plane form [`constant_color`] was written with, kept as the reference its
/// tests compare with.
#[cfg(test)]
fn constant_color_ref(p: &Planes, bounds: (i32, i32, i32, i32), spec: bool) -> Option<u32> {
    let (x0, y0, x1, y1) = bounds;
    let (xa, xb) = (x0 as f64 + 0.5, x1 as f64 + 0.5);
    let (ya, yb) = (y0 as f64 + 0.5, y1 as f64 + 0.5);
    if xa.abs().max(xb.abs()).max(ya.abs()).max(yb.abs()) >= 4_194_304.0 {
        return None;
    }
    let corners = [(xa, ya), (xb, ya), (xa, yb), (xb, yb)];
    let m = (xa.abs().max(xb.abs()), ya.abs().max(yb.abs()));
    let w = w_corners(&p.inv_w, &corners, m)?;
    let mut out = [0u8; 4];
    for (i, o) in out.iter_mut().enumerate() {
        let (mut lo, mut hi) = ratio_range(&p.var[var::COLOR + i], &w, &corners, m)?;
        if spec && i < 3 {
            let (slo, shi) = ratio_range(&p.var[var::SPEC + i], &w, &corners, m)?;
            let m = lo.abs().max(hi.abs()) + slo.abs().max(shi.abs());
            lo = lo + slo - 2.0 * U * m;
            hi = hi + shi + 2.0 * U * m;
        }
        let (a, b) = (unorm8(to_f32(lo, false)), unorm8(to_f32(hi, true)));
        if a != b {
            return None;
        }
        *o = a;
    }
    Some(pack_rgba(out))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn planes(c: f32, w: [f32; 3]) -> Planes {
        use crate::raster::triangle::{triangle_planes, TriParams};
        use crate::raster::WinVertex;
        let mut v = [(3.0, 2.0), (60.0, 9.0), (20.0, 50.0)].map(|(x, y)| WinVertex { x, y, ..Default::default() });
        for (k, vv) in v.iter_mut().enumerate() {
            vv.inv_w = w[k];
            vv.var[..4].fill(c);
        }
        triangle_planes(&v, &TriParams { n_var: 12, ..Default::default() })
    }

    #[test]
    fn flat_perspective_colour_is_found_and_ties_are_refused() {
        let b = (3, 2, 60, 50);
        let p = planes(0.2, [1.0, 0.6, 0.4]);
        assert_eq!(constant_color(&p, b, false), Some(pack_rgba([unorm8(0.2); 4])));
        // 0.5/255·(2k+1) sits on a rounding tie: perturbed by ulps, so not provably constant.
        let tie = 127.5f32 / 255.0;
        assert_eq!(constant_color(&planes(tie, [1.0, 0.6, 0.4]), b, false), None);
        // W reaching 0 (here beyond the triangle, in its bounding rectangle) or NaN: refused.
        assert_eq!(constant_color(&planes(0.3, [1.0, 0.0, 0.05]), b, false), None);
        assert_eq!(constant_color(&planes(f32::NAN, [1.0, 0.2, 0.05]), b, false), None);
    }

    /// The four-channel form decides exactly as the per-channel reference: random
    /// triangles' planes (flat and smooth colours, values near rounding ties, secondary
    /// colour on and off, w from near 0 to large, NaN and huge values, rectangles large and
    /// small).
    #[test]
    fn four_channels_at_once_match_per_channel_reference() {
        use crate::raster::triangle::{triangle_planes, TriParams};
        use crate::raster::WinVertex;
        let mut s = 0x1234_5678_9abc_def1u64;
        let mut rnd = move || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let (mut found, mut refused) = (0, 0);
        for i in 0..40_000 {
            let scale = [4.0, 60.0, 600.0, 5.0e6][i % 4];
            let mut v = [0; 3].map(|_| WinVertex { x: (rnd() * scale) as f32, y: (rnd() * scale) as f32, ..Default::default() });
            let flat: [f32; 8] = std::array::from_fn(|_| match (rnd() * 5.0) as u32 {
                0 => (rnd() * 255.0).round() as f32 / 255.0,
                1 => ((rnd() * 255.0).floor() as f32 + 0.5) / 255.0,
                // A few ulps from a tie: decided by how tight the bound is.
                4 => {
                    let t = ((rnd() * 255.0).floor() as f32 + 0.5) / 255.0;
                    f32::from_bits((t.to_bits() as i64 + (rnd() * 129.0) as i64 - 64) as u32)
                }
                2 => rnd() as f32,
                _ => (rnd() * 3.0 - 1.0) as f32,
            });
            let smooth = i % 5 == 0;
            for vv in v.iter_mut() {
                vv.inv_w = match i % 7 {
                    0 => (rnd() * 1e-3) as f32,
                    1 => (rnd() * 100.0) as f32,
                    _ => (0.2 + rnd()) as f32,
                };
                for k in 0..8 {
                    vv.var[k] = if smooth { rnd() as f32 } else { flat[k] } * vv.inv_w;
                }
            }
            if i % 997 == 0 {
                v[1].var[(i / 997) % 8] = if i % 2 == 0 { f32::NAN } else { f32::INFINITY };
            }
            let p = triangle_planes(&v, &TriParams { n_var: 12, ..Default::default() });
            let (xs, ys) = (v.map(|v| v.x as i32), v.map(|v| v.y as i32));
            let b = (*xs.iter().min().unwrap(), *ys.iter().min().unwrap(), *xs.iter().max().unwrap(), *ys.iter().max().unwrap());
            for spec in [false, true] {
                let got = constant_color(&p, b, spec);
                assert_eq!(got, constant_color_ref(&p, b, spec), "{v:?} {b:?} {spec}");
                if got.is_some() { found += 1 } else { refused += 1 }
            }
        }
        assert!(found > 3_000 && refused > 10_000, "both outcomes occur: {found} {refused}");
    }
}
