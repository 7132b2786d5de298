//! The irradiance family (no GL: the maps are computed on the CPU and only then looked up):
//! a 16² irradiance cube map of the analytic environment by the brute-force sum over every
//! texel of a source cube map (`irradiance_brute_force`) and by 9-term spherical harmonics
//! (`irradiance_sh9`, Ramamoorthi–Hanrahan), for source cube maps of 4…128 texels a side.
//! Time: milliseconds to compute the map (median of 3; both cores, as the tools run).
//! Every source cube map is the box filter of the analytic environment over its texels,
//! estimated with at least 256 × 256 samples per face (`supersample`), so a small source
//! keeps the environment's energy (the sun) and differs only in resolution.
//! Truth: the brute-force integral over a finer source (the caller's `truth_source`, twice
//! the sweep's largest), so the error measured is that of the method and its source
//! resolution.

use super::env::Analytic;
use super::metrics::{errors, Errors, Truth};
use crate::picture::Picture;
use glemu::envmap::{irradiance_brute_force, irradiance_sh9, CubeMap};
use std::time::Instant;

pub const OUT: u32 = 16;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    BruteForce,
    Sh9,
}

impl Method {
    pub fn label(self) -> &'static str {
        match self {
            Method::BruteForce => "brute force",
            Method::Sh9 => "SH9",
        }
    }

    fn run(self, src: &CubeMap) -> CubeMap {
        match self {
            Method::BruteForce => irradiance_brute_force(src, OUT),
            Method::Sh9 => irradiance_sh9(src, OUT),
        }
    }
}

/// The six faces stacked top to bottom as one RGB picture.
fn stack(c: &CubeMap) -> (u32, u32, Vec<[f32; 3]>) {
    let rgb = c.faces.iter().flat_map(|f| f.data.iter().map(|t| [t[0], t[1], t[2]])).collect();
    (c.size, c.size * 6, rgb)
}

/// The `size`² source: each texel the mean of (256 / size)² samples (at least 2 × 2).
fn source(size: u32) -> CubeMap {
    CubeMap::from_env(&Analytic, size, (256 / size.max(1)).max(2))
}

pub struct IrrPoint {
    pub method: Method,
    pub source: u32,
    pub ms: f64,
    pub err: Errors,
}

/// Every (method, source size) of the sweep, with `progress(done, total, label)`.
pub fn sweep(sources: &[u32], truth_source: u32, progress: &mut dyn FnMut(usize, usize, &str)) -> Result<Vec<IrrPoint>, String> {
    let total = sources.len() * 2 + 1;
    progress(0, total, &format!("irradiance truth (brute force over a {truth_source}² source)"));
    let exact = irradiance_brute_force(&source(truth_source), OUT);
    let (w, h, rgb) = stack(&exact);
    let truth = Truth { width: w, height: h, rgb, mask: None };
    let mut out = Vec::new();
    for &s in sources {
        let src = source(s);
        for method in [Method::BruteForce, Method::Sh9] {
            progress(out.len() + 1, total, &format!("irradiance {} from {s}²", method.label()));
            let mut times = Vec::new();
            let mut map = None;
            for _ in 0..3 {
                let t0 = Instant::now();
                map = Some(method.run(&src));
                times.push(t0.elapsed().as_secs_f64() * 1e3);
            }
            times.sort_by(f64::total_cmp);
            let (w, h, rgb) = stack(&map.expect("ran"));
            let rgba = rgb.iter().flat_map(|c| c.map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).into_iter().chain([255])).collect();
            let pic = Picture { width: w, height: h, rgba };
            out.push(IrrPoint { method, source: s, ms: times[1], err: errors(&pic, &truth)? });
        }
    }
    Ok(out)
}
