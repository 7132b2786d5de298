//! Irradiance maps from 9 spherical-harmonic coefficients (Ramamoorthi & Hanrahan 2001, "An
//! efficient representation for irradiance environment maps").
//!
//! Projection onto the real SH basis Y_lm, l ≤ 2, by the texel sum with exact solid angles:
//! L_lm = Σ_i L(ω_i) Y_lm(ω_i) Ω_i. The basis (x, y, z the unit direction):
//!
//! ```text
//!   Y00 = 0.282095                     Y2−2 = 1.092548 xy    Y2−1 = 1.092548 yz
//!   Y1−1 = 0.488603 y                  Y20  = 0.315392 (3z² − 1)
//!   Y10  = 0.488603 z                  Y21  = 1.092548 xz    Y22  = 0.546274 (x² − y²)
//!   Y11  = 0.488603 x
//! ```
//!
//! Irradiance E(n) = Σ Â_l L_lm Y_lm(n) with the clamped-cosine coefficients Â_0 = π,
//! Â_1 = 2π/3, Â_2 = π/4, divided by π to match `irradiance.rs` (constant L → E = L).
//!
//! Error against brute force: by the addition theorem Σ_m Y_lm(n) Y_lm(ω) =
//! (2l + 1)/4π P_l(n·ω), so with the same texels SH9 computes
//! (1/π) Σ_i L_i Ω_i K₉(n·ω_i), K₉(t) = ¼ + ½t + (5/16)(3t² − 1)/2, in place of
//! K(t) = max(0, t). |K₉ − K| ≤ 3/32, reached at t = 0, so
//! |E_SH9(n) − E_brute(n)| ≤ (3/32π) Σ_i L_i Ω_i for any environment, and the difference
//! vanishes for environments with no band above 2 (up to the quadrature of both).

use super::cube::{normalize, CubeMap};
use super::irradiance::{cube_par, Texels};

/// Nine RGBA SH coefficients L_lm in the order (0,0), (1,−1), (1,0), (1,1), (2,−2), (2,−1),
/// (2,0), (2,1), (2,2).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Sh9 {
    /// The nine coefficients (bands 0–2), each RGBA.
    pub coeffs: [[f32; 4]; 9],
}

/// Â_l / π for the nine coefficients (1, 2/3 ×3, 1/4 ×5).
const A_OVER_PI: [f32; 9] = [1.0, 2.0 / 3.0, 2.0 / 3.0, 2.0 / 3.0, 0.25, 0.25, 0.25, 0.25, 0.25];

impl Sh9 {
    /// The nine basis functions at a direction (normalised first).
    pub fn basis(dir: [f32; 3]) -> [f32; 9] {
        let [x, y, z] = normalize(dir);
        [
            0.282095,
            0.488603 * y,
            0.488603 * z,
            0.488603 * x,
            1.092548 * x * y,
            1.092548 * y * z,
            0.315392 * (3.0 * z * z - 1.0),
            1.092548 * x * z,
            0.546274 * (x * x - y * y),
        ]
    }

    /// Project a cube map (texel sum with exact solid angles, in f64).
    pub fn project(cube: &CubeMap) -> Sh9 {
        let t = Texels::of(cube);
        let mut acc = [[0.0f64; 4]; 9];
        for i in 0..t.len() {
            let y = Sh9::basis([t.x[i], t.y[i], t.z[i]]);
            let w = t.omega[i] as f64;
            for (a, yk) in acc.iter_mut().zip(y) {
                for (ac, l) in a.iter_mut().zip(t.color[i]) {
                    *ac += l as f64 * yk as f64 * w;
                }
            }
        }
        Sh9 { coeffs: acc.map(|a| a.map(|v| v as f32)) }
    }

    /// The band-limited radiance Σ L_lm Y_lm(dir).
    pub fn radiance(&self, dir: [f32; 3]) -> [f32; 4] {
        self.eval(dir, [1.0; 9])
    }

    /// Irradiance / π at normal `n`: Σ (Â_l/π) L_lm Y_lm(n).
    pub fn irradiance(&self, n: [f32; 3]) -> [f32; 4] {
        self.eval(n, A_OVER_PI)
    }

    fn eval(&self, dir: [f32; 3], k: [f32; 9]) -> [f32; 4] {
        let y = Sh9::basis(dir);
        let mut out = [0.0f32; 4];
        for i in 0..9 {
            for (o, l) in out.iter_mut().zip(self.coeffs[i]) {
                *o += k[i] * l * y[i];
            }
        }
        out
    }

    /// The irradiance as an `out_size`² cube map (for NORMAL_MAP texgen).
    pub fn irradiance_cube(&self, out_size: u32) -> CubeMap {
        cube_par(out_size, |n| self.irradiance(n))
    }
}

/// SH9 irradiance map of `src` with `out_size`² faces.
pub fn irradiance_sh9(src: &CubeMap, out_size: u32) -> CubeMap {
    Sh9::project(src).irradiance_cube(out_size)
}
