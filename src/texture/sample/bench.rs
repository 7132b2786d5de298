//! Throughput of the main kernels (`cargo test -p glemu --release texture::sample::bench --
//! --ignored --nocapture`): prints Msamples/s for one core. Not a pass/fail test.

use super::tests::level;
use super::*;
use crate::texture::Params;
use std::time::Instant;

fn tex(n: u32) -> LevelRef {
    level(n, n, 0, (0..n * n).map(|i| i.wrapping_mul(2654435761)).collect())
}

fn chain(n: u32) -> Vec<LevelRef> {
    let mut v = vec![];
    let mut k = n;
    while k >= 1 {
        v.push(tex(k));
        k /= 2;
    }
    v
}

/// How `measure` maps the screen: a plane (2D, or a cube face straight on), or a sphere
/// filling it — varying t in every chunk, as the sphere benchmark scenes: its sphere map
/// coordinates (2D) or reflection vectors (cube).
#[derive(Clone, Copy, PartialEq)]
enum Map {
    Plane,
    Sphere,
}

fn measure(name: &str, sm: &Sampler, scale: f32, cube: bool) {
    measure_map(name, sm, scale, cube, Map::Plane)
}

fn measure_map(name: &str, sm: &Sampler, scale: f32, cube: bool, map: Map) {
    // A 1024×1024 "screen" mapped onto the texture with `scale` texels per pixel.
    let mut c = TexCoords::default();
    let mut out = [0u32; CHUNK];
    let mut best = f64::INFINITY;
    let mut acc = 0u32;
    let (w, h) = (1024usize, 1024usize);
    // Best of 5 (the machine is shared); coordinates are generated inside the timed loop.
    for _ in 0..5 {
    let t0 = Instant::now();
    for y in 0..h {
        for x0 in (0..w).step_by(CHUNK) {
            for i in 0..CHUNK {
                let (x, yy) = ((x0 + i) as f32 + 0.5, y as f32 + 0.5);
                if map == Map::Sphere {
                    // Unit normal of the sphere seen head-on; r = reflect((0, 0, −1), n).
                    let (nx, ny) = (x / 512.0 - 1.0, yy / 512.0 - 1.0);
                    let nz = (1.0 - nx * nx - ny * ny).max(0.0).sqrt();
                    if cube {
                        (c.s[i], c.t[i], c.r[i]) = (2.0 * nz * nx, 2.0 * nz * ny, 2.0 * nz * nz - 1.0);
                    } else {
                        // Turned by 30° so that t varies along a row, as on the lit sphere.
                        let (sn, cs) = (0.5f32, 0.866_025_4f32);
                        (c.s[i], c.t[i]) = (0.5 * (nx * cs - ny * sn) + 0.5, 0.5 * (nx * sn + ny * cs) + 0.5);
                    }
                } else if cube {
                    (c.s[i], c.t[i], c.r[i]) = (x / 512.0 - 1.0, yy / 512.0 - 1.0, 1.0);
                } else {
                    (c.s[i], c.t[i]) = (x * scale / 256.0, yy * scale / 256.0);
                }
                c.dx[0][i] = scale / 256.0;
                c.dy[1][i] = scale / 256.0;
            }
            sm.sample(&c, CHUNK, 0.0, &mut out);
            acc = acc.wrapping_add(out[7]);
        }
    }
    best = best.min(t0.elapsed().as_secs_f64());
    }
    let dt = best;
    println!("{name:40} {:8.1} Msamples/s (checksum {acc:08x})", (w * h) as f64 / dt / 1e6);
}

#[test]
#[ignore]
fn throughput() {
    let p = |min, mag, wrap| Params { min_filter: min, mag_filter: mag, wrap: [wrap; 3], ..Params::default() };
    let s2 = |pp: &Params, lv: Vec<LevelRef>| Sampler::new(Target::T2D, pp, vec![lv], false);
    measure("2D 256² LINEAR REPEAT magnify ×0.5", &s2(&p(Filter::Linear, Filter::Linear, Wrap::Repeat), vec![tex(256)]), 0.5, false);
    measure("2D 256² LINEAR CLAMP_TO_EDGE", &s2(&p(Filter::Linear, Filter::Linear, Wrap::ClampToEdge), vec![tex(256)]), 0.5, false);
    measure("2D 200² LINEAR REPEAT (NPOT)", &s2(&p(Filter::Linear, Filter::Linear, Wrap::Repeat), vec![tex(200)]), 0.5, false);
    measure("2D 256² NEAREST REPEAT", &s2(&p(Filter::Nearest, Filter::Nearest, Wrap::Repeat), vec![tex(256)]), 0.5, false);
    measure("2D 256² LINEAR_MIPMAP_LINEAR ×2", &s2(&p(Filter::LinearMipmapLinear, Filter::Linear, Wrap::Repeat), chain(256)), 2.0, false);
    measure("2D 256² LML magnify ×0.5", &s2(&p(Filter::LinearMipmapLinear, Filter::Linear, Wrap::Repeat), chain(256)), 0.5, false);
    let faces: Vec<Vec<LevelRef>> = (0..6).map(|_| vec![tex(256)]).collect();
    let pc = p(Filter::Linear, Filter::Linear, Wrap::ClampToEdge);
    measure_map("2D 256² LINEAR CLAMP_TO_EDGE sphere", &s2(&p(Filter::Linear, Filter::Linear, Wrap::ClampToEdge), vec![tex(256)]), 0.5, false, Map::Sphere);
    measure("Cube 256² LINEAR", &Sampler::new(Target::Cube, &pc, faces.clone(), false), 0.5, true);
    measure_map("Cube 256² LINEAR sphere reflection", &Sampler::new(Target::Cube, &pc, faces.clone(), false), 0.5, true, Map::Sphere);
    measure("Cube 256² LINEAR seamless", &Sampler::new(Target::Cube, &pc, faces, true), 0.5, true);
}
