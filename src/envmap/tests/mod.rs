//! Tests of the environment-map tools that span several files: round trips between
//! parameterisations, irradiance (brute force vs SH9 vs closed forms), glossy prefiltering
//! and capture from a rendered scene.

mod capture;
mod conversions;
mod irradiance;

use super::cube::{CubeMap, Face};

/// Largest per-channel difference (RGB) between two cube maps of one size, over the texels
/// whose direction satisfies `keep`.
pub fn max_diff(a: &CubeMap, b: &CubeMap, keep: impl Fn([f32; 3]) -> bool) -> f32 {
    let mut m = 0.0f32;
    for f in Face::ALL {
        for y in 0..a.size {
            for x in 0..a.size {
                if !keep(a.texel_direction(f, x, y)) {
                    continue;
                }
                let (p, q) = (a.face(f).texel(x, y), b.face(f).texel(x, y));
                for c in 0..3 {
                    m = m.max((p[c] - q[c]).abs());
                }
            }
        }
    }
    m
}

/// A smooth environment, different in every channel (so any mirrored or rotated face shows):
/// (½ + ½x, ½ + ½y, ½ + ½z, 1).
pub fn linear_env(d: [f32; 3]) -> [f32; 4] {
    [0.5 + 0.5 * d[0], 0.5 + 0.5 * d[1], 0.5 + 0.5 * d[2], 1.0]
}
