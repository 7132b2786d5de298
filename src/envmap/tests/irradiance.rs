use super::max_diff;
use crate::envmap::cube::{CubeMap, Face};
use crate::envmap::glossy::prefilter_glossy;
use crate::envmap::irradiance::irradiance_brute_force;
use crate::envmap::sh9::{irradiance_sh9, Sh9};
use crate::envmap::cube::texel_solid_angle;

/// (3/32π) Σ_i L_i Ω_i over the red channel: the bound on |E_SH9 − E_brute| proven in sh9.rs.
fn sh9_bound(src: &CubeMap) -> f32 {
    let mut s = 0.0f64;
    for f in Face::ALL {
        for y in 0..src.size {
            for x in 0..src.size {
                s += src.face(f).texel(x, y)[0] as f64 * texel_solid_angle(src.size, x, y) as f64;
            }
        }
    }
    (3.0 / (32.0 * std::f64::consts::PI) * s) as f32
}

/// Largest |E_SH9 − E_brute| (RGB) over all output texels, with the brute-force map.
fn sh9_vs_brute(src: &CubeMap, out: u32) -> (f32, CubeMap) {
    let bf = irradiance_brute_force(src, out);
    let sh = irradiance_sh9(src, out);
    (max_diff(&bf, &sh, |_| true), bf)
}

#[test]
fn constant_environment() {
    let src = CubeMap::from_fn(32, |_| [0.6, 0.6, 0.6, 1.0]);
    let (d, bf) = sh9_vs_brute(&src, 8);
    // SH9 of a constant is exact: L00 = 0.6·4π·Y00 (Σ Ω = 4π exactly), E = L00·Y00 = 0.6;
    // the higher L_lm cancel by the cube's symmetry. Brute force is the midpoint-rule sum of
    // max(0, n·ω) over 6·32² texels, an O(h²) quadrature error (h = 1/16 in face units; the
    // kink of max(0, ·) cuts through texels): measured 3.0e−5 (5e−5 relative); bound 1e−4
    // absolute.
    let sh = irradiance_sh9(&src, 8);
    assert!(sh.faces.iter().all(|f| f.data.iter().all(|p| (p[0] - 0.6).abs() < 1e-5)), "SH9");
    let e = max_diff(&bf, &CubeMap::from_fn(8, |_| [0.6; 4]), |_| true);
    println!("constant: brute-force error {e}, SH9 vs brute {d}");
    assert!(e < 1e-4, "brute force: {e}");
    assert!(d < 1e-4, "SH9 vs brute: {d}");
}

#[test]
fn band_limited_gradient_agrees() {
    // L = 0.5 + 0.3x + 0.2(z² − y²) + 0.1xy: bands 0–2 only, so E_SH9 = E_brute up to
    // quadrature (sh9.rs). Measured max difference 2.5e−5; bound 1e−4 (the constant case's
    // quadrature bound; the general bound (3/32π)ΣLΩ would be 0.19 here).
    let src = CubeMap::from_fn(32, |d| {
        let v = 0.5 + 0.3 * d[0] + 0.2 * (d[2] * d[2] - d[1] * d[1]) + 0.1 * d[0] * d[1];
        [v, v, v, 1.0]
    });
    let (d, bf) = sh9_vs_brute(&src, 8);
    println!("gradient: SH9 vs brute {d} (bound {})", sh9_bound(&src));
    assert!(d < 1e-4, "{d}");
    // And brute force matches the closed form by Funk–Hecke, E = 0.5 + (2/3)·0.3 nx +
    // (1/4)(0.2(nz² − ny²) + 0.1 nx ny): measured 4.3e−5; bound 2e−4 (quadrature, as above).
    let exact = CubeMap::from_fn(8, |n| {
        let v = 0.5 + 0.2 * n[0] + 0.25 * (0.2 * (n[2] * n[2] - n[1] * n[1]) + 0.1 * n[0] * n[1]);
        [v, v, v, 1.0]
    });
    let e = max_diff(&bf, &exact, |_| true);
    println!("gradient: brute vs closed form {e}");
    assert!(e < 2e-4, "closed form: {e}");
}

#[test]
fn two_colour_hemisphere() {
    // Sky 1.0 for y > 0, ground 0.2 below. The irradiance is a + (b − a)(1 + n_y)/2, linear in
    // n (the step's even bands above 0 vanish, and the clamped cosine kills odd bands above 1),
    // so SH9 is exact in theory. The equator is a texel boundary (32 is even). Measured:
    // brute vs closed form 1.6e−4, SH9 vs brute 3.0e−5 (both integrate the same texels, so
    // their common quadrature error cancels); bounds 4e−4 and 1e−4 (quadrature of the
    // cosine's kink and of the step, ~2.5× measured).
    let src = CubeMap::from_fn(32, |d| if d[1] > 0.0 { [1.0; 4] } else { [0.2, 0.2, 0.2, 1.0] });
    let (d, bf) = sh9_vs_brute(&src, 8);
    let exact = CubeMap::from_fn(8, |n| {
        let v = 0.2 + 0.8 * (1.0 + n[1]) / 2.0;
        [v, v, v, 1.0]
    });
    let e = max_diff(&bf, &exact, |_| true);
    println!("hemisphere: brute vs exact {e}, SH9 vs brute {d}");
    assert!(e < 4e-4, "{e}");
    assert!(d < 1e-4, "{d}");
}

#[test]
fn single_bright_texel() {
    // One +Z texel of radiance 1000, the rest 0: far from band-limited. SH9 − brute is
    // (1/π) L Ω (K₉ − K)(n·ω), so bounded by (3/32)·peak, where peak = L Ω/π is the brute
    // force's maximum (n = ω). Measured 0.0918·peak (near n ⟂ ω, where K₉(0) = 3/32 =
    // 0.09375; no output texel is exactly perpendicular). So the "SH9 is within a few
    // percent" of RH2001 holds for smooth skies, not point lights.
    let mut src = CubeMap::new(16);
    src.face_mut(Face::PosZ).set(8, 8, [1000.0, 1000.0, 1000.0, 1.0]);
    let (d, bf) = sh9_vs_brute(&src, 16);
    let peak = bf.face(Face::PosZ).texel(8, 8)[0];
    let bound = sh9_bound(&src);
    println!("single texel: SH9 vs brute {d} = {} of peak (bound {bound})", d / peak);
    assert!((peak - 1000.0 * texel_solid_angle(16, 8, 8) / std::f32::consts::PI).abs() < 1e-3 * peak);
    assert!(d <= bound * 1.0001, "{d} > {bound}");
    assert!(d > 0.08 * peak, "SH9 cannot represent a point light: {d}");
}

#[test]
fn sh9_projection_recovers_coefficients() {
    // L = Y₁₀ + 2 Y₂₂ (unnormalised shapes): the projection gives L_10 = 0.488603 ·
    // ∫ z Y10 = 1 when L = Y10 itself. Measured 1.0000 ± 2e−5; bound 1e−3 (quadrature).
    let src = CubeMap::from_fn(32, |d| {
        let y = Sh9::basis(d);
        let v = y[2] + 2.0 * y[8];
        [v, 0.0, 0.0, 0.0]
    });
    let sh = Sh9::project(&src);
    let want = [0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0];
    for (k, w) in want.iter().enumerate() {
        assert!((sh.coeffs[k][0] - w).abs() < 1e-3, "coefficient {k}: {}", sh.coeffs[k][0]);
    }
    // E = (2/3) Y10 + (1/4)·2 Y22 (Â_l/π).
    let n = [0.6, 0.0, 0.8];
    let y = Sh9::basis(n);
    assert!((sh.irradiance(n)[0] - (2.0 / 3.0 * y[2] + 0.5 * y[8])).abs() < 1e-3);
}

#[test]
fn glossy_lobes() {
    let src = CubeMap::from_fn(16, super::linear_env);
    // Constant → the constant, for any k (the weights are normalised by their own sum).
    let k = CubeMap::from_fn(16, |_| [0.3, 0.4, 0.5, 1.0]);
    let g = prefilter_glossy(&k, 4, 7.5);
    assert!(max_diff(&g, &CubeMap::from_fn(4, |_| [0.3, 0.4, 0.5, 1.0]), |_| true) < 1e-5);
    // k = 1 is the irradiance map normalised by Σ max(0, r·ω)Ω instead of π: the two
    // differ by that sum's quadrature error (measured 1.4e−4 at 16²); bound 5e−4.
    let g1 = prefilter_glossy(&src, 4, 1.0);
    let e1 = irradiance_brute_force(&src, 4);
    let d = max_diff(&g1, &e1, |_| true);
    println!("glossy k = 1 vs irradiance: {d}");
    assert!(d < 5e-4, "k = 1 vs irradiance: {d}");
    // k = ∞ with the output the input's size: only the texel itself (c = c_max = 1).
    let mirror = prefilter_glossy(&src, 16, f32::INFINITY);
    assert_eq!(max_diff(&mirror, &src, |_| true), 0.0);
    // Larger k is sharper: on a linear environment the lobe mean of (½ + ½ r·ω-ish) moves
    // towards the centre value as k grows. Mean of cos^k lobe: (k + 1)/(k + 2) of the
    // centre's offset from ½ (∫ cos^(k+1) / ∫ cos^k over the hemisphere). Measured errors
    // 5e−5, 1.3e−4, 1.8e−5 for k = 1, 8, 64 on a 16² input; bound 5e−4 (quadrature of a
    // lobe a few texels wide).
    for (k, tol) in [(1.0f32, 5e-4), (8.0, 5e-4), (64.0, 5e-4)] {
        let g = prefilter_glossy(&src, 4, k);
        let r = g.texel_direction(Face::PosX, 1, 2);
        let want = 0.5 + 0.5 * r[0] * (k + 1.0) / (k + 2.0);
        let got = g.face(Face::PosX).texel(1, 2)[0];
        println!("glossy k = {k}: {got} vs {want}");
        assert!((got - want).abs() < tol, "k = {k}: {got} vs {want}");
    }
    // NaN / negative exponents are 0: the hemisphere's mean, never NaN.
    let g0 = prefilter_glossy(&src, 2, f32::NAN);
    assert!(g0.faces.iter().all(|f| f.data.iter().all(|p| p[0].is_finite())));
}

#[test]
fn brute_force_speed_32_from_64() {
    // The figure for the report: a 32² irradiance map from a 64² input (6144 × 24576 texel
    // pairs), measured 140–220 ms on the shared 2-core machine in the dev profile (opt 1).
    // Checks a real value too: the hemisphere closed form, within 4e−4 (as above).
    let src = CubeMap::from_fn(64, |d| if d[1] > 0.0 { [1.0; 4] } else { [0.2, 0.2, 0.2, 1.0] });
    let t = std::time::Instant::now();
    let bf = irradiance_brute_force(&src, 32);
    let dt = t.elapsed();
    let t2 = std::time::Instant::now();
    let _ = irradiance_sh9(&src, 32);
    let dt2 = t2.elapsed();
    println!("brute force 32² from 64²: {dt:?}; SH9: {dt2:?}");
    let exact = CubeMap::from_fn(32, |n| {
        let v = 0.2 + 0.8 * (1.0 + n[1]) / 2.0;
        [v, v, v, 1.0]
    });
    let e = max_diff(&bf, &exact, |_| true);
    assert!(e < 4e-4, "{e}");
}
