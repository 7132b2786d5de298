//! Resampling between environment-map parameterisations (cube map, sphere map,
//! latitude/longitude, dual paraboloid; conventions in `maps.rs` and `cube.rs`).
//!
//! Filter: each destination texel is the mean of n × n samples at the subtexel centres
//! ((x + (a + ½)/n)/W, (y + (b + ½)/n)/H), a, b ∈ 0..n; each sample is the source's bilinear
//! lookup ([`EnvMap::sample`]) towards the direction the destination shows there. n = 1 is
//! bilinear at the exact texel-centre direction; larger n is a box filter over the
//! destination texel's footprint, for shrinking a map (the sphere map's rim compresses a
//! whole hemisphere into a thin ring, so n = 2–4 is worth it there). `supersample` 0 is
//! taken as 1. Work is split over the cores by destination texel.

use super::cube::{face_to_direction, CubeMap, Face};
use super::image::EnvImage;
use super::maps::{DualParaboloid, EnvMap, LatLongMap, SphereMap};
use super::par::par_map;

/// A W × H image whose texel (x, y) is the n × n mean of `src` towards `dir(s, t)`.
fn resample(src: &dyn EnvMap, w: u32, h: u32, n: u32, dir: impl Fn(f32, f32) -> [f32; 3] + Sync) -> EnvImage {
    let n = n.max(1);
    let inv = 1.0 / (n * n) as f32;
    let data = par_map(w as usize * h as usize, 256, |i| {
        let (x, y) = ((i % w as usize) as f32, (i / w as usize) as f32);
        let mut acc = [0.0f32; 4];
        for b in 0..n {
            for a in 0..n {
                let s = (x + (a as f32 + 0.5) / n as f32) / w as f32;
                let t = (y + (b as f32 + 0.5) / n as f32) / h as f32;
                let p = src.sample(dir(s, t));
                for c in 0..4 {
                    acc[c] += p[c];
                }
            }
        }
        acc.map(|c| c * inv)
    });
    EnvImage { width: w, height: h, data }
}

impl CubeMap {
    /// A `size`² cube map resampled from any map (see the module note for the filter).
    pub fn from_env(src: &dyn EnvMap, size: u32, supersample: u32) -> CubeMap {
        let faces = Face::ALL.map(|f| resample(src, size, size, supersample, |s, t| face_to_direction(f, s, t)));
        CubeMap { size, faces }
    }
}

impl SphereMap {
    /// A `size`² sphere map resampled from any map; texels outside the disc get the −z
    /// direction's value (the rim's).
    pub fn from_env(src: &dyn EnvMap, size: u32, supersample: u32) -> SphereMap {
        SphereMap(resample(src, size, size, supersample, SphereMap::direction))
    }
}

impl LatLongMap {
    /// A `width` × `height` latitude/longitude map resampled from any map.
    pub fn from_env(src: &dyn EnvMap, width: u32, height: u32, supersample: u32) -> LatLongMap {
        LatLongMap(resample(src, width, height, supersample, LatLongMap::direction))
    }
}

impl DualParaboloid {
    /// Two `size`² paraboloid images resampled from any map.
    pub fn from_env(src: &dyn EnvMap, size: u32, supersample: u32) -> DualParaboloid {
        DualParaboloid {
            front: resample(src, size, size, supersample, |s, t| DualParaboloid::direction(true, s, t)),
            back: resample(src, size, size, supersample, |s, t| DualParaboloid::direction(false, s, t)),
        }
    }
}

/// Cube map → sphere map ([`SphereMap::from_env`]).
pub fn cube_to_sphere(cube: &CubeMap, size: u32, supersample: u32) -> SphereMap {
    SphereMap::from_env(cube, size, supersample)
}

/// Sphere map → cube map ([`CubeMap::from_env`]).
pub fn sphere_to_cube(sphere: &SphereMap, size: u32, supersample: u32) -> CubeMap {
    CubeMap::from_env(sphere, size, supersample)
}

/// Cube map → latitude/longitude map ([`LatLongMap::from_env`]).
pub fn cube_to_latlong(cube: &CubeMap, width: u32, height: u32, supersample: u32) -> LatLongMap {
    LatLongMap::from_env(cube, width, height, supersample)
}

/// Latitude/longitude map → cube map.
pub fn latlong_to_cube(ll: &LatLongMap, size: u32, supersample: u32) -> CubeMap {
    CubeMap::from_env(ll, size, supersample)
}

/// Cube map → dual paraboloid ([`DualParaboloid::from_env`]).
pub fn cube_to_paraboloid(cube: &CubeMap, size: u32, supersample: u32) -> DualParaboloid {
    DualParaboloid::from_env(cube, size, supersample)
}

/// Dual paraboloid → cube map.
pub fn paraboloid_to_cube(p: &DualParaboloid, size: u32, supersample: u32) -> CubeMap {
    CubeMap::from_env(p, size, supersample)
}
