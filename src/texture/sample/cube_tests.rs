//! Cube map sampling tests: piglit-style two-colour quadrants per face at ±0.99 (NEAREST and
//! NEAREST_MIPMAP_NEAREST down to 1×1), seamless LINEAR on 1×1 faces (ARB_seamless_cube_map),
//! and the application's wrap mode honoured without seamless.

use super::reference::RefTex;
use super::tests::{level, rgba};
use super::*;
use crate::texture::Params;

/// Direction on face `f` with face coordinates (sc, tc) and |ma| = 1 (Table 3.19 inverted).
fn dir(f: usize, sc: f32, tc: f32) -> [f32; 3] {
    match f {
        cube::POS_X => [1.0, -tc, -sc],
        cube::NEG_X => [-1.0, -tc, sc],
        cube::POS_Y => [sc, 1.0, tc],
        cube::NEG_Y => [sc, -1.0, -tc],
        cube::POS_Z => [sc, -tc, 1.0],
        _ => [-sc, -tc, -1.0],
    }
}

/// Quadrant colour of face f, level d, quadrant q (bit 0: right half, bit 1: top half t).
fn quad_colour(f: usize, d: usize, q: usize) -> u32 {
    rgba(40 * f as u32 + 5, 30 * d as u32, 60 * q as u32, 255)
}

fn quadrant_cube(size: u32) -> Vec<Vec<LevelRef>> {
    (0..6)
        .map(|f| {
            let mut levels = vec![];
            let mut n = size;
            loop {
                let d = levels.len();
                let h = (n / 2).max(1);
                let tex = (0..n * n)
                    .map(|k| {
                        let (i, j) = (k % n, k / n);
                        let q = if n == 1 { 0 } else { (i >= h) as usize + 2 * (j >= h) as usize };
                        quad_colour(f, d, q)
                    })
                    .collect();
                levels.push(level(n, n, 0, tex));
                if n == 1 {
                    break;
                }
                n /= 2;
            }
            levels
        })
        .collect()
}

fn params(min: Filter, mag: Filter, wrap: Wrap) -> Params {
    Params { min_filter: min, mag_filter: mag, wrap: [wrap; 3], ..Params::default() }
}

#[test]
fn quadrants_per_face_nearest_and_mipmap_nearest() {
    let size = 64;
    let faces = quadrant_cube(size);
    let nearest = Sampler::new(Target::Cube, &params(Filter::Nearest, Filter::Nearest, Wrap::ClampToEdge), faces.clone(), false);
    let mip = Sampler::new(Target::Cube, &params(Filter::NearestMipmapNearest, Filter::Nearest, Wrap::ClampToEdge), faces, false);
    for f in 0..6 {
        for (q, (sc, tc)) in [(-0.99f32, -0.99f32), (0.99, -0.99), (-0.99, 0.99), (0.99, 0.99)].into_iter().enumerate() {
            let r = dir(f, sc, tc);
            let mut c = TexCoords::default();
            (c.s[0], c.t[0], c.r[0]) = (r[0], r[1], r[2]);
            let mut out = [0u32; CHUNK];
            nearest.sample(&c, 1, 0.0, &mut out);
            assert_eq!(out[0], quad_colour(f, 0, q), "face {f} quadrant {q} NEAREST");
            for d in 0..=6usize {
                // ∂s/∂x = 2^d / size (a change of sc by 2·2^d/size, ma fixed): λ = d exactly.
                let step = 2.0 * (1u32 << d) as f32 / size as f32;
                let r2 = dir(f, sc + step, tc);
                for k in 0..3 {
                    c.dx[k][0] = r2[k] - r[k];
                    c.dy[k][0] = 0.0;
                }
                mip.sample(&c, 1, 0.0, &mut out);
                let want = quad_colour(f, d, if d == 6 { 0 } else { q });
                assert_eq!(out[0], want, "face {f} quadrant {q} level {d}");
            }
        }
    }
}

fn face_colour(f: usize) -> u32 {
    rgba(50 * f as u32, 255 - 40 * f as u32, (97 * f as u32) % 256, 255)
}

fn one_by_one(seamless: bool) -> (Sampler, RefTex) {
    let faces: Vec<Vec<LevelRef>> = (0..6).map(|f| vec![level(1, 1, 0, vec![face_colour(f)])]).collect();
    let p = params(Filter::Linear, Filter::Linear, Wrap::Repeat);
    let sm = Sampler::new(Target::Cube, &p, faces.clone(), seamless);
    (sm, RefTex { target: Target::Cube, params: p, levels: faces, seamless })
}

fn sample1(sm: &Sampler, r: [f32; 3]) -> [i32; 4] {
    let mut c = TexCoords::default();
    (c.s[0], c.t[0], c.r[0]) = (r[0], r[1], r[2]);
    let mut out = [0u32; CHUNK];
    sm.sample(&c, 1, 0.0, &mut out);
    [0, 8, 16, 24].map(|sh| ((out[0] >> sh) & 255) as i32)
}

fn chan(v: u32) -> [i32; 4] {
    [0, 8, 16, 24].map(|sh| ((v >> sh) & 255) as i32)
}

#[test]
fn seamless_one_by_one_faces_average() {
    // Off: faces filter on their own; REPEAT on a 1×1 face gives that face's texel.
    let (off, _) = one_by_one(false);
    assert_eq!(sample1(&off, [0.99, 0.0, 1.0]), chan(face_colour(cube::POS_Z)));
    let (on, reference) = one_by_one(true);
    let (z, x, y) = (chan(face_colour(cube::POS_Z)), chan(face_colour(cube::POS_X)), chan(face_colour(cube::POS_Y)));
    // Edge: (0.99, 0, 1) on +Z: s = 0.995 → weights 0.505 (+Z) / 0.495 (+X). Within 2 LSB
    // of the exact reference (two 8.8 lerps, ≤ 1 LSB each) and within 2 + 0.005·255 ≈ 4 LSB of
    // the plain two-face average.
    let got = sample1(&on, [0.99, 0.0, 1.0]);
    let exact = reference.sample([0.99, 0.0, 1.0], [0.0; 3], [0.0; 3], 0.0).rgba;
    for k in 0..4 {
        assert!((got[k] as f64 - exact[k]).abs() <= 2.0, "edge ch {k}: {got:?} vs {exact:?}");
        assert!((got[k] - (z[k] + x[k]) / 2).abs() <= 4, "edge ch {k}: {got:?}");
    }
    // Corner: (0.99, 0.99, 1) touches +Z, +X and +Y: the average of the three (the corner
    // texel is their average; weights differ from ¼ by ≤ 0.01 → ≤ 1 LSB, + 2 for rounding).
    let got = sample1(&on, [0.99, 0.99, 1.0]);
    let exact = reference.sample([0.99, 0.99, 1.0], [0.0; 3], [0.0; 3], 0.0).rgba;
    for k in 0..4 {
        let avg = (z[k] + x[k] + y[k]) as f64 / 3.0;
        assert!((got[k] as f64 - exact[k]).abs() <= 2.0, "corner ch {k}: {got:?} vs {exact:?}");
        assert!((got[k] as f64 - avg).abs() <= 3.0, "corner ch {k}: {got:?} vs {avg}");
    }
}

#[test]
fn non_seamless_cube_honours_wrap_mode() {
    // 2×2 faces: texel (0, 0) dark, (1, 0) bright. On +Z at s = 0.995, t = 0.25 (texel row 0):
    // REPEAT filters texel 1 with texel 0 of the same face; CLAMP_TO_EDGE stays on texel 1.
    let face = || vec![level(2, 2, 0, vec![rgba(10, 0, 0, 255), rgba(250, 0, 0, 255), rgba(10, 0, 0, 255), rgba(250, 0, 0, 255)])];
    let faces: Vec<Vec<LevelRef>> = (0..6).map(|_| face()).collect();
    let r = dir(cube::POS_Z, 0.99, -0.5);
    let red = |w: Wrap| {
        let sm = Sampler::new(Target::Cube, &params(Filter::Linear, Filter::Linear, w), faces.clone(), false);
        sample1(&sm, r)[0]
    };
    // u = 1.99 → fixed 509 − 128 = 381: texel 1, weight 125 towards texel 2 ≡ 0.
    assert_eq!(red(Wrap::Repeat), (250 * (256 - 125) + 10 * 125 + 128) >> 8);
    assert_eq!(red(Wrap::ClampToEdge), 250);
}

/// llvmpipe with GL_TEXTURE_CUBE_MAP_SEAMLESS, LINEAR, 2×2 faces, texel i of face f =
/// (40f + 10, 60i + 20, 20f + 10i, 255), sampled with GL_POINTS (probe /tmp/tp/p6.c).
/// The first eight straddle one edge, the last two a corner.
const SEAMLESS_PROBE: [([f32; 3], [i32; 4]); 10] = [
    ([0.9f32, 0.2f32, 1f32], [106, 92, 60, 255]),
    ([-0.9f32, 0.3f32, 1f32], [122, 68, 64, 255]),
    ([0.1f32, 0.95f32, 1f32], [134, 110, 77, 255]),
    ([0.2f32, -0.9f32, 1f32], [154, 134, 91, 255]),
    ([1f32, 0.9f32, -0.3f32], [42, 82, 26, 255]),
    ([0.4f32, 1f32, 0.85f32], [118, 152, 76, 255]),
    ([-1f32, -0.2f32, -0.92f32], [117, 129, 72, 255]),
    ([0.3f32, -1f32, 0.9f32], [146, 116, 84, 255]),
    ([0.95f32, 0.93f32, 1f32], [95, 97, 55, 255]),
    ([-0.9f32, -0.95f32, -1f32], [139, 163, 88, 255]),
];

#[test]
fn seamless_matches_llvmpipe_probe() {
    let faces: Vec<Vec<LevelRef>> = (0..6u32)
        .map(|f| vec![level(2, 2, 0, (0..4u32).map(|i| rgba(40 * f + 10, 60 * i + 20, 20 * f + 10 * i, 255)).collect())])
        .collect();
    let sm = Sampler::new(Target::Cube, &params(Filter::Linear, Filter::Linear, Wrap::Repeat), faces, true);
    // 9 of 10 are bit-exact (corners included: llvmpipe also averages the three texels).
    // Tolerance 1 LSB: (−1, −0.2, −0.92) gives R 118 vs 117 — llvmpipe forms (s, t) with
    // its own operation order, which can move an 8-bit weight by one step.
    let mut exact = 0;
    for (r, want) in &SEAMLESS_PROBE {
        let got = sample1(&sm, *r);
        for c in 0..4 {
            assert!((got[c] - want[c]).abs() <= 1, "{r:?}: {got:?} vs llvmpipe {want:?}");
        }
        exact += (got == *want) as usize;
    }
    assert!(exact >= 9, "only {exact} of 10 bit-exact");
}

/// llvmpipe's cube λ comes from the projected face coordinates: with 64² faces whose level
/// d is R = 30d, LINEAR_MIPMAP_LINEAR, ∂s_face/∂x = 2^(i/4)/64 gave these R for i = 0..15,
/// the same for |ma| = 0.5, 1 and 2 (probe /tmp/tp/p7.c). Exact: λ, weight and lerp rules
/// are the 2D ones.
#[test]
fn cube_lambda_matches_llvmpipe_probe() {
    const WANT: [u32; 16] = [0, 6, 15, 21, 30, 36, 45, 51, 60, 66, 75, 81, 90, 96, 105, 111];
    let faces: Vec<Vec<LevelRef>> = (0..6)
        .map(|_| (0..7u32).map(|d| level(64 >> d, 64 >> d, 0, vec![rgba(30 * d, 0, 0, 255); (64usize >> d).pow(2)])).collect())
        .collect();
    let sm = Sampler::new(Target::Cube, &params(Filter::LinearMipmapLinear, Filter::Nearest, Wrap::ClampToEdge), faces, false);
    for ma in [0.5f32, 1.0, 2.0] {
        let mut c = TexCoords::default();
        for i in 0..16 {
            (c.s[i], c.t[i], c.r[i]) = (0.01, -0.01, ma);
            // s_face = ½(rx/ma + 1): ∂rx = 2·ma·∂s_face.
            c.dx[0][i] = 2.0 * ma * 2f32.powf(i as f32 * 0.25) / 64.0;
        }
        let mut out = [0u32; CHUNK];
        sm.sample(&c, 16, 0.0, &mut out);
        let got: Vec<u32> = out[..16].iter().map(|v| v & 255).collect();
        assert_eq!(got, WANT, "|ma| = {ma}");
    }
}

/// The cube kernel's AVX2 and AVX-512 instances (wider projection; compress / expand face
/// batches) give the baseline instance's bits, and without λ each fragment is the scalar
/// per-fragment filter on `cube::project`'s face: random directions over several faces,
/// special components (±0, ties, NaN, ±Inf), partial chunks with stale lanes past n,
/// seamless or not, with and without mipmaps, REPEAT or CLAMP_TO_EDGE, sizes 1 to 16 and
/// one NPOT size. Without mipmaps and seamless filtering the AVX-512 instance samples all
/// faces in one pass (`Inner::joint`): the test requires that it was chosen there.
#[test]
fn cube_kernel_instances_match_baseline_and_per_fragment() {
    let mut rnd = super::tests::xorshift(0x2545_F491_4F6C_DD1Du64);
    let unit = |r: u64| (r >> 40) as f32 / (1u64 << 24) as f32 * 2.0 - 1.0;
    let special = [0.0f32, -0.0, 1.0, -1.0, 0.5, f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e-30];
    // Every level up to the run-time one (GLEMU_SIMD caps it).
    let levels = crate::simd::isa().levels();
    let avx2 = levels.len() > 2;
    let avx512 = levels.last().is_some_and(|l| l.level() == crate::simd::Level::Avx512);
    let (mut compared, mut joint_cases) = (0usize, 0usize);
    for case in 0..240 {
        let size = [1u32, 2, 3, 4, 8, 16][case % 6];
        let (seamless, mip) = (case / 6 % 2 == 1, case / 12 % 2 == 1);
        let repeat = case / 24 % 2 == 1;
        let pot = size.is_power_of_two();
        let chain = |rnd: &mut dyn FnMut() -> u64| {
            let mut v = vec![];
            let mut k = size;
            loop {
                v.push(level(k, k, 0, (0..k * k).map(|_| rnd() as u32).collect()));
                if k == 1 || !mip {
                    break v;
                }
                k /= 2;
            }
        };
        let faces: Vec<Vec<LevelRef>> = (0..6).map(|_| chain(&mut rnd)).collect();
        let wrap = if repeat { Wrap::Repeat } else { Wrap::ClampToEdge };
        let min = if mip { Filter::LinearMipmapLinear } else { Filter::Linear };
        // One sampler per level (its kernels are that level's); the first is scalar.
        let sms: Vec<Sampler> = levels.iter().map(|&l| Sampler::new_at(l, Target::Cube, &params(min, Filter::Linear, wrap), faces.clone(), seamless)).collect();
        let k = sms[0].inner();
        if avx512 && !mip && !seamless {
            assert!(sms.last().is_some_and(|s| s.inner().joint.is_some()), "size {size} repeat {repeat}");
            joint_cases += 1;
        }
        let mut c = TexCoords::default();
        for round in 0..20 {
            let n = 1 + (rnd() % CHUNK as u64) as usize;
            // Lanes past n keep stale values (as the fragment stage leaves them).
            for i in 0..CHUNK {
                let r = rnd();
                let mut comp = |sh: u32| if (r >> sh) & 15 == 0 { special[((r >> (sh + 4)) % 10) as usize] } else { unit(rnd()) };
                (c.s[i], c.t[i], c.r[i]) = (comp(0), comp(8), comp(16));
                if round % 4 == 0 {
                    // Clustered: one or two faces per chunk.
                    (c.s[i], c.t[i], c.r[i]) = (0.6 + 0.5 * unit(r), 0.3 * unit(r >> 3), 0.7 + 0.4 * unit(r >> 6));
                }
                for a in 0..3 {
                    c.dx[a][i] = unit(rnd()) / size as f32;
                    c.dy[a][i] = unit(rnd()) / size as f32;
                }
            }
            // The output of every level's kernel.
            let outs: Vec<[u32; CHUNK]> = sms
                .iter()
                .map(|sm| {
                    let inner = sm.inner();
                    let mut o = [0u32; CHUNK];
                    (inner.kernel)(inner, &c, n, 0.0, &mut o);
                    o
                })
                .collect();
            for (v, o) in outs.iter().enumerate().skip(1) {
                assert_eq!(&o[..n], &outs[0][..n], "instance {v}: size {size} seamless {seamless} mip {mip} repeat {repeat}");
                compared += n;
            }
            if !mip && !seamless {
                for i in 0..n {
                    let (f, s, t) = cube::project([c.s[i], c.t[i], c.r[i]]);
                    let want = match (repeat, pot) {
                        (true, true) => filtered::<REPEAT, REPEAT, true, true, false>(k, f, 0.0, s, t),
                        (true, false) => filtered::<REPEAT, REPEAT, false, true, false>(k, f, 0.0, s, t),
                        _ => filtered::<EDGE, EDGE, true, true, false>(k, f, 0.0, s, t),
                    };
                    assert_eq!(outs[0][i], want, "per fragment: size {size} repeat {repeat} r {:?}", [c.s[i], c.t[i], c.r[i]]);
                }
            }
        }
    }
    if avx2 {
        assert!(compared > 100_000, "{compared}");
    }
    if avx512 {
        assert!(joint_cases > 20, "{joint_cases}");
    }
}
