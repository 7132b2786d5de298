//! Every kernel against the f64 reference (reference.rs) on random textures, parameters
//! and coordinates; and NaN/Inf/huge coordinates through every kernel.

use super::reference::RefTex;
use super::tests::level;
use super::*;
use crate::texture::Params;

struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    fn f(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * ((self.next() >> 40) as f32 / (1u64 << 24) as f32)
    }
}

const FILTERS: [Filter; 6] = [
    Filter::Nearest,
    Filter::Linear,
    Filter::NearestMipmapNearest,
    Filter::LinearMipmapNearest,
    Filter::NearestMipmapLinear,
    Filter::LinearMipmapLinear,
];
const WRAPS: [Wrap; 5] = [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::ClampToBorder, Wrap::MirroredRepeat];

/// Random texture: `faces` faces of a mip chain from w×h (inner) with `border`.
fn random_levels(rng: &mut Rng, target: Target, w: u32, h: u32, border: u32) -> Vec<Vec<LevelRef>> {
    (0..target.faces())
        .map(|_| {
            let (mut w, mut h) = (w, h);
            let mut v = vec![];
            loop {
                let (tw, th) = (w + 2 * border, if target == Target::T1D { 1 } else { h + 2 * border });
                v.push(level(tw, th, border, (0..tw * th).map(|_| rng.next() as u32).collect()));
                if w == 1 && h == 1 {
                    break;
                }
                w = (w / 2).max(1);
                h = (h / 2).max(1);
            }
            v
        })
        .collect()
}

#[test]
fn kernels_match_reference_on_random_inputs() {
    let mut rng = Rng(0x9E37_79B9_7F4A_7C15);
    let mut checked = 0usize;
    for case in 0..3000 {
        let target = Target::ALL[case % 3];
        let pot = rng.below(2) == 0;
        let size = |rng: &mut Rng| if pot { 1 << rng.below(5) } else { 1 + rng.below(9) as u32 };
        let w = size(&mut rng);
        let h = match target {
            Target::T1D => 1,
            Target::Cube => w,
            Target::T2D => size(&mut rng),
        };
        let seamless = target == Target::Cube && rng.below(2) == 0;
        let border = if target != Target::Cube && rng.below(3) == 0 { 1 } else { 0 };
        let mut levels = random_levels(&mut rng, target, w, h, border);
        let keep = 1 + rng.below(levels[0].len() as u64) as usize;
        for f in levels.iter_mut() {
            f.truncate(keep);
        }
        let p = Params {
            min_filter: FILTERS[rng.below(6) as usize],
            mag_filter: if rng.below(2) == 0 { Filter::Nearest } else { Filter::Linear },
            wrap: [0; 3].map(|_| WRAPS[rng.below(5) as usize]),
            border_color: [0; 4].map(|_| rng.f(0.0, 1.0)),
            lod_bias: if rng.below(4) == 0 { rng.f(-2.0, 2.0) } else { 0.0 },
            min_lod: if rng.below(4) == 0 { rng.f(-1.0, 2.0) } else { -1000.0 },
            max_lod: if rng.below(4) == 0 { rng.f(0.0, 4.0) } else { 1000.0 },
            ..Params::default()
        };
        let sm = Sampler::new(target, &p, levels.clone(), seamless);
        let reference = RefTex { target, params: p.clone(), levels, seamless };
        let mut c = TexCoords::default();
        let n = 1 + rng.below(CHUNK as u64) as usize;
        // Half the chunks share one derivative (like a 64-pixel span of one primitive), so
        // the whole-chunk paths of kernels.rs run; the rest vary per fragment.
        let uniform = rng.below(2) == 0;
        let (ud, uscale) = ([0; 6].map(|_| rng.f(-1.0, 1.0)), 2f32.powf(rng.f(-4.0, 4.0)) / w as f32);
        for i in 0..n {
            if target == Target::Cube && uniform {
                // Clustered directions (mostly one face per chunk: the whole-chunk path).
                (c.s[i], c.t[i], c.r[i]) = (ud[0] + rng.f(-0.3, 0.3), ud[1] + rng.f(-0.3, 0.3), ud[2] + rng.f(-0.3, 0.3));
            } else if target == Target::Cube {
                (c.s[i], c.t[i], c.r[i]) = (rng.f(-1.0, 1.0), rng.f(-1.0, 1.0), rng.f(-1.0, 1.0));
            } else {
                (c.s[i], c.t[i], c.r[i]) = (rng.f(-2.5, 2.5), rng.f(-2.5, 2.5), 0.0);
            }
            let scale = 2f32.powf(rng.f(-4.0, 4.0)) / w as f32;
            for k in 0..3 {
                c.dx[k][i] = rng.f(-1.0, 1.0) * scale;
                c.dy[k][i] = rng.f(-1.0, 1.0) * scale;
                if uniform {
                    c.dx[k][i] = ud[k] * uscale;
                    c.dy[k][i] = ud[k + 3] * uscale;
                }
            }
        }
        let bias = if rng.below(4) == 0 { rng.f(-3.0, 3.0) } else { 0.0 };
        let mut out = [0u32; CHUNK];
        sm.sample(&c, n, bias, &mut out);
        for i in 0..n {
            let str_ = [c.s[i], c.t[i], c.r[i]];
            if target == Target::Cube {
                // Near a face tie f32 and f64 may choose different faces: skip.
                let mut a = str_.map(f32::abs);
                a.sort_by(|x, y| y.partial_cmp(x).unwrap());
                if a[0] - a[1] < 1e-3 || a[0] < 1e-2 {
                    continue;
                }
            }
            let dx = [c.dx[0][i], c.dx[1][i], c.dx[2][i]];
            let dy = [c.dy[0][i], c.dy[1][i], c.dy[2][i]];
            let r = reference.sample(str_, dx, dy, bias);
            let lam = r.lambda;
            // λ within 1e-3 of a decision point: f32 vs f64 may decide differently: skip.
            let c_ = if p.mag_filter == Filter::Linear && matches!(p.min_filter, Filter::NearestMipmapNearest | Filter::NearestMipmapLinear) { 0.5 } else { 0.0 };
            if (lam - c_).abs() < 1e-3 || (lam - 0.5 - (lam - 0.5).round()).abs() < 1e-3 {
                continue;
            }
            if r.edge_dist < 1e-3 {
                continue; // NEAREST at a texel edge (f32 vs f64 coordinates)
            }
            // Tolerance: 8.8 fixed-point weights and rounding ≤ 1 LSB per lerp stage
            // (bilinear 2 stages; a mip blend one more, plus ≤ 1 LSB for its truncated weight).
            let tol = if matches!(p.min_filter, Filter::NearestMipmapLinear | Filter::LinearMipmapLinear) && lam > c_ { 4.0 } else { 2.0 };
            let got = out[i];
            for k in 0..4 {
                let g = ((got >> (8 * k)) & 255) as f64;
                assert!(
                    (g - r.rgba[k]).abs() <= tol,
                    "case {case} frag {i}: {target:?} {w}x{h} b{border} seamless {seamless} {p:?} bias {bias} at {str_:?} dx {dx:?} dy {dy:?}: λ {lam}, got {:?} want {:?}",
                    [0, 8, 16, 24].map(|s| (got >> s) & 255),
                    r.rgba
                );
            }
            checked += 1;
        }
    }
    assert!(checked > 30_000, "only {checked} samples compared");
}

#[test]
fn nan_inf_and_huge_coordinates_never_panic() {
    let bad = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, -0.0, 1e-40, 0.99999994, 8388609.0, -16777217.0];
    let mut rng = Rng(12345);
    let mut c = TexCoords::default();
    for i in 0..CHUNK {
        (c.s[i], c.t[i], c.r[i]) = (bad[i % 10], bad[(i / 10) % 10], bad[(i * 7 + 3) % 10]);
        for k in 0..3 {
            c.dx[k][i] = bad[(i + k) % 10];
            c.dy[k][i] = bad[(i * 3 + k) % 10];
        }
    }
    for target in Target::ALL {
        for min in FILTERS {
            for mag in [Filter::Nearest, Filter::Linear] {
                for wrap in WRAPS {
                    for (w, border) in [(4, 0), (3, 0), (1, 0), (4, 1), (5, 1)] {
                        if target == Target::Cube && border == 1 {
                            continue;
                        }
                        let h = if target == Target::T1D { 1 } else { w };
                        let levels = random_levels(&mut rng, target, w, h, border);
                        let p = Params { min_filter: min, mag_filter: mag, wrap: [wrap; 3], ..Params::default() };
                        for seamless in [false, true] {
                            let sm = Sampler::new(target, &p, levels.clone(), seamless);
                            let mut out = [0u32; CHUNK];
                            for bias in [0.0, f32::NAN, f32::INFINITY, -1e30] {
                                sm.sample(&c, CHUNK, bias, &mut out);
                            }
                        }
                    }
                }
            }
        }
    }
}

#[test]
fn nan_maps_to_documented_texels() {
    // 2×2 texture with distinct texels; NaN s and t.
    let tex = level(2, 2, 0, vec![1, 2, 3, 4]);
    let nan = |w: Wrap, f: Filter| {
        let mut p = Params { min_filter: f, mag_filter: f, wrap: [w; 3], ..Params::default() };
        p.border_color = [0.0, 0.0, 0.0, 1.0];
        let sm = Sampler::new(Target::T2D, &p, vec![vec![tex.clone()]], false);
        let mut c = TexCoords::default();
        (c.s[0], c.t[0]) = (f32::NAN, f32::NAN);
        let mut out = [0u32; CHUNK];
        sm.sample(&c, 1, 0.0, &mut out);
        out[0]
    };
    for w in [Wrap::Repeat, Wrap::Clamp, Wrap::ClampToEdge, Wrap::MirroredRepeat] {
        assert_eq!(nan(w, Filter::Nearest), 1, "{w:?}: NaN → texel (0, 0)");
    }
    assert_eq!(nan(Wrap::ClampToBorder, Filter::Nearest), 0xFF00_0000, "NaN → low border");
    assert_eq!(nan(Wrap::ClampToEdge, Filter::Linear), 1);
}

/// The whole-chunk paths (one pass per level, SIMD level functions) give exactly what the
/// per-fragment path gives, for chunks whose λ spans one or several levels.
#[test]
fn whole_chunk_equals_per_fragment() {
    let mut rng = Rng(0xDEAD_BEEF_1234_5678);
    for case in 0..400 {
        let (wrap, pot) = [(Wrap::Repeat, true), (Wrap::ClampToEdge, true), (Wrap::ClampToEdge, false)][case % 3];
        let size = if pot { 32 } else { 23 };
        let levels = random_levels(&mut rng, Target::T2D, size, size, 0);
        let min = FILTERS[2 + case % 4];
        let mag = if case % 8 < 4 { Filter::Linear } else { Filter::Nearest };
        let p = Params { min_filter: min, mag_filter: mag, wrap: [wrap; 3], ..Params::default() };
        let sm = Sampler::new(Target::T2D, &p, levels, false);
        let k = sm.inner();
        let mut c = TexCoords::default();
        // λ from −1 up to 0.5 + spread (spread chooses how many levels the chunk covers).
        let spread = [0.0, 0.4, 1.5, 3.0, 8.0][case % 5];
        let base = rng.f(-1.0, 4.0);
        for i in 0..CHUNK {
            (c.s[i], c.t[i]) = (rng.f(-2.0, 2.0), rng.f(-2.0, 2.0));
            let lam = base + spread * (i as f32 / CHUNK as f32);
            c.dx[0][i] = 2f32.powf(lam) / size as f32;
        }
        let mut fast = [0u32; CHUNK];
        sm.sample(&c, CHUNK, 0.0, &mut fast);
        for i in 0..CHUNK {
            let u = c.dx[0][i] * size as f32;
            let lam = lambda(k, u * u, 0.0);
            let slow = match (wrap, pot) {
                (Wrap::Repeat, _) => filtered::<REPEAT, REPEAT, true, true, false>(k, 0, lam, c.s[i], c.t[i]),
                (_, true) => filtered::<EDGE, EDGE, true, true, false>(k, 0, lam, c.s[i], c.t[i]),
                _ => filtered::<EDGE, EDGE, false, true, false>(k, 0, lam, c.s[i], c.t[i]),
            };
            assert_eq!(fast[i], slow, "case {case} {min:?}/{mag:?} {wrap:?} frag {i} λ {lam}");
        }
    }
}
