//! Irradiance (diffuse) maps by brute force, the lecture's method: for every output texel
//! direction n,
//!
//! ```text
//!   E(n) = (1/π) Σ_i L(ω_i) · max(0, n·ω_i) · Ω_i
//! ```
//!
//! over every texel i of the input cube map, ω_i its unit centre direction and Ω_i its exact
//! solid angle (`cube.rs`). The 1/π makes a constant environment L give E = L (∫ max(0,
//! n·ω) dω = π), i.e. E is the radiance a white Lambertian surface with normal n reflects;
//! look it up with NORMAL_MAP texgen. All four channels are filtered alike.
//!
//! Cost O(N_out · N_in): directions and L·Ω are precomputed into flat arrays once, and the
//! output texels are split over the cores. Take the output smaller than the input (E is
//! smooth: 16²–32² faces suffice).

use super::cube::{texel_direction, texel_solid_angle, CubeMap, Face};
use super::image::EnvImage;
use super::par::par_map;

/// Every texel of a cube map as flat arrays: unit centre direction, solid angle, colour.
pub(crate) struct Texels {
    pub x: Vec<f32>,
    pub y: Vec<f32>,
    pub z: Vec<f32>,
    pub omega: Vec<f32>,
    pub color: Vec<[f32; 4]>,
}

impl Texels {
    pub fn of(cube: &CubeMap) -> Texels {
        let n = cube.size;
        let count = 6 * n as usize * n as usize;
        let mut t = Texels {
            x: Vec::with_capacity(count),
            y: Vec::with_capacity(count),
            z: Vec::with_capacity(count),
            omega: Vec::with_capacity(count),
            color: Vec::with_capacity(count),
        };
        // Solid angles are the same on every face.
        let omega: Vec<f32> = (0..n * n).map(|i| texel_solid_angle(n, i % n, i / n)).collect();
        for f in Face::ALL {
            for y in 0..n {
                for x in 0..n {
                    let d = texel_direction(n, f, x, y);
                    t.x.push(d[0]);
                    t.y.push(d[1]);
                    t.z.push(d[2]);
                    t.omega.push(omega[(y * n + x) as usize]);
                    t.color.push(cube.face(f).texel(x, y));
                }
            }
        }
        t
    }

    pub fn len(&self) -> usize {
        self.x.len()
    }
}

/// An `out_size`² cube map whose texel (f, x, y) is `f(unit direction of its centre)`,
/// computed on all cores.
pub(crate) fn cube_par(out_size: u32, f: impl Fn([f32; 3]) -> [f32; 4] + Sync) -> CubeMap {
    let per = out_size as usize * out_size as usize;
    let all = par_map(6 * per, 16, |i| {
        let face = Face::ALL[i / per];
        let j = (i % per) as u32;
        f(texel_direction(out_size, face, j % out_size, j / out_size))
    });
    let faces = std::array::from_fn(|k| EnvImage { width: out_size, height: out_size, data: all[k * per..(k + 1) * per].to_vec() });
    CubeMap { size: out_size, faces }
}

/// Whether some point of `face` has a positive dot product with `n`: n·ω is linear in the
/// (unnormalised) face point M + aS + bT, so its maximum over the square is at a corner.
pub(crate) fn face_visible(face: Face, n: [f32; 3]) -> bool {
    let [sv, tv, mv] = face.axes();
    let (m, s, t) = (super::cube::dot(n, mv), super::cube::dot(n, sv), super::cube::dot(n, tv));
    m + s.abs() + t.abs() > 0.0
}

/// The brute-force irradiance map of `src` with `out_size`² faces (see the module note).
/// Input faces wholly behind the output direction are skipped (their terms are all 0).
pub fn irradiance_brute_force(src: &CubeMap, out_size: u32) -> CubeMap {
    let t = Texels::of(src);
    let per = src.size as usize * src.size as usize;
    // Per texel: unit direction, then L·Ω/π per channel.
    let k = 1.0 / std::f32::consts::PI;
    let packed: Vec<[f32; 8]> = (0..t.len())
        .map(|i| {
            let (c, w) = (t.color[i], t.omega[i] * k);
            [t.x[i], t.y[i], t.z[i], 0.0, c[0] * w, c[1] * w, c[2] * w, c[3] * w]
        })
        .collect();
    cube_par(out_size, |n| {
        let mut acc = [0.0f32; 4];
        for (f, texels) in Face::ALL.iter().zip(packed.chunks_exact(per.max(1))) {
            if !face_visible(*f, n) {
                continue;
            }
            for p in texels {
                let d = (n[0] * p[0] + n[1] * p[1] + n[2] * p[2]).max(0.0);
                acc[0] += d * p[4];
                acc[1] += d * p[5];
                acc[2] += d * p[6];
                acc[3] += d * p[7];
            }
        }
        acc
    })
}
