//! The level functions of every level the CPU has (portable, SSE2, AVX2, AVX-512) against
//! the scalar filter of texture/sample.rs, fragment for fragment.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use crate::texture::sample::tests::{level, xorshift};
use crate::texture::sample::{linear, nearest, LevelFn, Sampler, TexCoords, CHUNK, EDGE, REPEAT};
use crate::texture::{Filter, Params, Target, Wrap};

/// Magnified rows (constant t, s in small steps: one t for the chunk, and the permute
/// windows of AVX2 and AVX-512), also across the REPEAT wrap and the image's last row, equal
/// the scalar filter at every level.
#[test]
fn window_path_matches_scalar() {
    let isa = crate::simd::isa();
    let mut rnd = xorshift(0x9e37_79b9_7f4a_7c15u64);
    for (w, h, wrap) in [(16u32, 16u32, Wrap::Repeat), (8, 4, Wrap::Repeat), (12, 5, Wrap::Repeat), (16, 16, Wrap::ClampToEdge), (9, 3, Wrap::ClampToEdge)] {
        let tex = level(w, h, 0, (0..w * h).map(|_| rnd() as u32).collect());
        let p = Params { min_filter: Filter::Linear, mag_filter: Filter::Linear, wrap: [wrap; 3], ..Params::default() };
        let k = Sampler::new(Target::T2D, &p, vec![vec![tex]], false);
        let l0 = &k.inner().faces[0][0];
        let pot = w.is_power_of_two() && h.is_power_of_two();
        for round in 0..400 {
            let mut c = TexCoords::default();
            let s0 = (rnd() % 4000) as f32 / 1000.0 - 2.0;
            let ds = (rnd() % 100) as f32 / (400.0 * w as f32);
            // Special t (one value for the chunk: the ONE_T paths) every few rounds.
            let special = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -1e-10, 1.0, 0.0, -0.0, 1e30];
            let t = if round % 7 == 0 {
                1.0 - 0.1 / h as f32
            } else if round % 5 == 0 {
                special[(round / 5) % special.len()]
            } else {
                (rnd() % 4000) as f32 / 1000.0 - 2.0
            };
            // Partial chunks too: lanes past n keep an earlier round's coordinates.
            let n = CHUNK - round % 11;
            for i in 0..n {
                c.s[i] = s0 + ds * i as f32;
                c.t[i] = t;
            }
            for i in n..CHUNK {
                c.s[i] = rnd() as f32;
                c.t[i] = rnd() as f32 - 1e9;
            }
            let mut got = [0u32; CHUNK];
            // Each level the CPU has in turn (AVX2's and AVX-512's permute windows included).
            let rep = wrap == Wrap::Repeat;
            let levels = isa.levels();
            let f = super::sample::level_fns_at(levels[round % levels.len()], rep, rep && !pot).1;
            f(l0, 0, &c, n, &mut got);
            for i in 0..n {
                let want = match (wrap, pot) {
                    (Wrap::Repeat, true) => linear::<REPEAT, REPEAT, true, true>(l0, 0, c.s[i], c.t[i]),
                    (Wrap::Repeat, false) => linear::<REPEAT, REPEAT, false, true>(l0, 0, c.s[i], c.t[i]),
                    _ => linear::<EDGE, EDGE, true, true>(l0, 0, c.s[i], c.t[i]),
                };
                assert_eq!(got[i], want, "{w}×{h} {wrap:?} s={} t={}", c.s[i], c.t[i]);
            }
        }
    }
}

#[test]
fn simd_matches_scalar() {
    let isa = crate::simd::isa();
    let mut rnd = xorshift(0x1234_5678_9abc_def0u64);
    let special = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, -0.0, 0.0, 1.0, -1e-10, 8388609.0];
    // 1- and 2-texel-wide levels: the AVX-512 pair gathers' right texel is the fixed-up
    // one (REPEAT's wrap, CLAMP_TO_EDGE's i1 = i0) in half or all of the lanes.
    let sizes = [
        (1u32, 1u32, Wrap::Repeat),
        (4, 2, Wrap::Repeat),
        (16, 64, Wrap::Repeat),
        (5, 3, Wrap::Repeat),
        (7, 1, Wrap::Repeat),
        (1, 8, Wrap::Repeat),
        (2, 4, Wrap::Repeat),
        (3, 5, Wrap::Repeat),
        (1, 1, Wrap::ClampToEdge),
        (5, 3, Wrap::ClampToEdge),
        (64, 16, Wrap::ClampToEdge),
        (1, 4, Wrap::ClampToEdge),
        (2, 3, Wrap::ClampToEdge),
    ];
    for (w, h, wrap) in sizes {
        let pot = w.is_power_of_two() && h.is_power_of_two();
        let tex = level(w, h, 0, (0..w * h).map(|_| rnd() as u32).collect());
        let p = Params { min_filter: Filter::Linear, mag_filter: Filter::Linear, wrap: [wrap; 3], ..Params::default() };
        let k = Sampler::new(Target::T2D, &p, vec![vec![tex]], false);
        let inner = k.inner();
        for round in 0..200 {
            let mut c = TexCoords::default();
            for i in 0..CHUNK {
                let r = rnd();
                let f = |r: u64| ((r >> 40) as f32 / (1u64 << 24) as f32) * 6.0 - 3.0;
                c.s[i] = if round % 10 == 0 { special[(r % 10) as usize] } else { f(r) };
                c.t[i] = if round % 10 == 1 { special[(r >> 8) as usize % 10] } else { f(rnd()) };
                if round % 10 == 2 {
                    // Around the last column and row (the storage's last texel; REPEAT's
                    // wrap): u within a texel of w − ½.
                    let near = |r: u64, n: u32| ((r >> 40) % 3) as f32 - ((r >> 20) % 1000) as f32 / (1000.0 * n as f32);
                    (c.s[i], c.t[i]) = (near(r, w), near(r >> 3, h));
                }
            }
            let n = CHUNK - (round % 11);
            let l0 = &inner.faces[0][0];
            // Variants: (function, linear?, repeat?, for power-of-two sizes only?), the level
            // functions of every level the CPU has (the portable one included).
            let mut fns: Vec<(LevelFn, bool, bool, bool)> = Vec::new();
            for l in isa.levels() {
                for (rep, npot, pot_only) in [(true, false, true), (true, true, false), (false, false, false)] {
                    let (near, lin) = super::sample::level_fns_at(l, rep, npot);
                    fns.extend([(lin, true, rep, pot_only), (near, false, rep, pot_only)]);
                }
            }
            for (v, &(f, lin, rep, pot_only)) in fns.iter().enumerate() {
            if rep != (wrap == Wrap::Repeat) || (pot_only && !pot) {
                continue;
            }
            let mut fast = [0u32; CHUNK];
            f(l0, 0, &c, n, &mut fast);
            for i in 0..n {
                let (s, t) = (c.s[i], c.t[i]);
                let slow = match (lin, rep, pot) {
                    (true, true, true) => linear::<REPEAT, REPEAT, true, true>(l0, 0, s, t),
                    (true, true, false) => linear::<REPEAT, REPEAT, false, true>(l0, 0, s, t),
                    (true, false, _) => linear::<EDGE, EDGE, true, true>(l0, 0, s, t),
                    (false, true, true) => nearest::<REPEAT, REPEAT, true, true>(l0, 0, s, t),
                    (false, true, false) => nearest::<REPEAT, REPEAT, false, true>(l0, 0, s, t),
                    (false, false, _) => nearest::<EDGE, EDGE, true, true>(l0, 0, s, t),
                };
                assert_eq!(fast[i], slow, "variant {v}: {w}x{h} {wrap:?} s {} t {}", c.s[i], c.t[i]);
            }
            }
        }
    }
}
