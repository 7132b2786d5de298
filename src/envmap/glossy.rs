//! Prefiltered glossy maps (cosine-power lobes), for the lecture's glossy surfaces: per
//! output texel direction r,
//!
//! ```text
//!   G(r) = Σ_i L(ω_i) w_i Ω_i / Σ_i w_i Ω_i,   w_i = max(0, r·ω_i)^k
//! ```
//!
//! over every input texel (exact solid angles Ω_i), k the Phong exponent. Normalising by the
//! weights' own sum makes a constant environment exact for every k; k = 1 is the
//! brute-force irradiance map up to its quadrature (Σ max(0, r·ω)Ω ≈ π); k → ∞ tends to the
//! mirror lookup. Look it up with REFLECTION_MAP texgen.
//!
//! Numerics: weights are computed relative to the largest cosine c_max of the output
//! texel, (c/c_max)^k, so large k never underflows to 0/0; texels with
//! (c/c_max)^k < 10⁻⁸ are skipped (their total relative weight is below 10⁻⁸ · N_in / 1,
//! at least the texel at c_max weighs 1). k = +∞ keeps only the texels at c_max; NaN or
//! negative k is taken as 0 (the hemisphere's plain mean, since 0^0 never occurs: only
//! c > 0 counts).

use super::cube::{CubeMap, Face};
use super::irradiance::{cube_par, face_visible, Texels};

/// The glossy prefiltered map of `src` with `out_size`² faces and exponent `k`.
pub fn prefilter_glossy(src: &CubeMap, out_size: u32, exponent: f32) -> CubeMap {
    let k = if exponent >= 0.0 { exponent } else { 0.0 };
    let t = Texels::of(src);
    let per = (src.size as usize * src.size as usize).max(1);
    let cutoff_rel = if k == 0.0 { 0.0 } else { 1e-8f32.powf(1.0 / k) };
    cube_par(out_size, |r| {
        // Cosines for the texels of the faces r can see (the others weigh 0).
        let mut dots: Vec<(usize, f32)> = Vec::with_capacity(3 * per);
        for (fi, f) in Face::ALL.iter().enumerate() {
            if face_visible(*f, r) {
                dots.extend((fi * per..(fi + 1) * per).map(|i| (i, r[0] * t.x[i] + r[1] * t.y[i] + r[2] * t.z[i])));
            }
        }
        let cmax = dots.iter().fold(0.0f32, |m, d| m.max(d.1));
        if cmax.is_nan() || cmax <= 0.0 {
            return [0.0; 4];
        }
        let cut = cmax * cutoff_rel;
        let mut acc = [0.0f64; 4];
        let mut wsum = 0.0f64;
        for &(i, c) in &dots {
            if c.is_nan() || c <= 0.0 || c < cut {
                continue;
            }
            let w = ((c / cmax).min(1.0).powf(k) * t.omega[i]) as f64;
            wsum += w;
            for (a, l) in acc.iter_mut().zip(t.color[i]) {
                *a += w * l as f64;
            }
        }
        if wsum.is_nan() || wsum <= 0.0 {
            return [0.0; 4];
        }
        acc.map(|a| (a / wsum) as f32)
    })
}
