//! Sampler tests: llvmpipe probe values, wrap modes and borders, λ boundaries and c, cube
//! maps (piglit-style quadrants, seamless 1×1 faces), NaN/Inf safety, and every kernel
//! against the f64 reference on random inputs.

use super::*;
use crate::texture::{Level, Params};

pub(crate) fn level(w: u32, h: u32, border: u32, texels: Vec<u32>) -> LevelRef {
    assert_eq!(texels.len(), (w * h) as usize);
    Arc::new(Level { width: w, height: h, border, internal_format: 0x1908, base: BaseFormat::Rgba, texels })
}

/// The tests' pseudo-random numbers: xorshift64 from `seed` (nonzero).
pub(crate) fn xorshift(mut seed: u64) -> impl FnMut() -> u64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    }
}

pub(crate) fn rgba(r: u32, g: u32, b: u32, a: u32) -> u32 {
    r | g << 8 | b << 16 | a << 24
}

fn params(min: Filter, mag: Filter, wrap: Wrap) -> Params {
    Params { min_filter: min, mag_filter: mag, wrap: [wrap; 3], ..Params::default() }
}

fn coords(pts: &[[f32; 3]]) -> TexCoords {
    let mut c = TexCoords::default();
    for (i, p) in pts.iter().enumerate() {
        c.s[i] = p[0];
        c.t[i] = p[1];
        c.r[i] = p[2];
    }
    c
}

fn run(sm: &Sampler, c: &TexCoords, n: usize) -> Vec<u32> {
    let mut out = [0u32; CHUNK];
    sm.sample(c, n, 0.0, &mut out);
    out[..n].to_vec()
}

/// Values read back from llvmpipe (/tmp probe p1.c): a 2×1 RGBA texture (0,0,3,200),
/// (255,1,128,100), LINEAR, CLAMP_TO_EDGE, magnified so that pixel x of 512 samples
/// u − ½ = (x + ½)/512. Exact equality: the weight and lerp rule was fitted to all 512.
#[test]
fn llvmpipe_bilinear_probe_values() {
    let tex = level(2, 1, 0, vec![rgba(0, 0, 3, 200), rgba(255, 1, 128, 100)]);
    let sm = Sampler::new(Target::T2D, &params(Filter::Linear, Filter::Linear, Wrap::ClampToEdge), vec![vec![tex]], false);
    let expect: [(usize, [u32; 4]); 8] = [
        (0, [0, 0, 3, 200]),
        (1, [1, 0, 3, 200]),
        (16, [8, 0, 7, 197]),
        (80, [40, 0, 23, 184]),
        (256, [128, 1, 66, 150]),
        (272, [135, 1, 69, 147]),
        (400, [199, 1, 101, 122]),
        (496, [247, 1, 124, 103]),
    ];
    let pts: Vec<[f32; 3]> = expect.iter().map(|&(x, _)| [0.25 + 0.5 * ((x as f32 + 0.5) / 512.0), 0.5, 0.0]).collect();
    let got = run(&sm, &coords(&pts), pts.len());
    for (k, &(x, e)) in expect.iter().enumerate() {
        assert_eq!(got[k], rgba(e[0], e[1], e[2], e[3]), "pixel {x}");
    }
}

/// 4×1 texture (texel i has R = 10·(i + 1)), border colour R = 200.
fn row4(border: u32) -> LevelRef {
    if border == 0 {
        level(4, 1, 0, (0..4).map(|i| rgba(10 * (i + 1), 0, 0, 255)).collect())
    } else {
        // A 1D-style row with border texels R = 99 at both ends, embedded in a 6×3 2D image
        // whose border rows are also R = 99.
        let mut t = vec![rgba(99, 0, 0, 255); 18];
        for i in 0..4 {
            t[6 + 1 + i] = rgba(10 * (i as u32 + 1), 0, 0, 255);
        }
        level(6, 3, 1, t)
    }
}

fn red_at(wrap: Wrap, filter: Filter, border: u32, s: f32) -> u32 {
    let mut p = params(filter, filter, wrap);
    p.border_color = [200.0 / 255.0, 0.0, 0.0, 1.0];
    let sm = Sampler::new(Target::T2D, &p, vec![vec![row4(border)]], false);
    run(&sm, &coords(&[[s, 0.5, 0.0]]), 1)[0] & 255
}

#[test]
fn wrap_modes_nearest_at_and_past_edges() {
    use Wrap::*;
    // (wrap, s, expected R) for border 0 and border 1.
    let cases: [(Wrap, f32, u32, u32); 16] = [
        (Repeat, 0.0, 10, 10),
        (Repeat, 1.0, 10, 10),
        (Repeat, -0.1, 40, 40),
        (Repeat, 1.3, 20, 20),
        (ClampToEdge, -5.0, 10, 10),
        (ClampToEdge, 1.0, 40, 40),
        (Clamp, 1.0, 40, 40),
        (Clamp, -1.0, 10, 10),
        (ClampToBorder, -0.1, 200, 99),
        (ClampToBorder, 1.1, 200, 99),
        (ClampToBorder, 0.99, 40, 40),
        (MirroredRepeat, 1.1, 40, 40),
        (MirroredRepeat, -0.1, 10, 10),
        (MirroredRepeat, 1.9, 10, 10),
        (MirroredRepeat, 2.1, 10, 10),
        (MirroredRepeat, -1.1, 40, 40),
    ];
    for (w, s, e0, e1) in cases {
        assert_eq!(red_at(w, Filter::Nearest, 0, s), e0, "{w:?} s={s} border 0");
        assert_eq!(red_at(w, Filter::Nearest, 1, s), e1, "{w:?} s={s} border 1");
    }
}

#[test]
fn wrap_modes_linear_at_and_past_edges() {
    use Wrap::*;
    // At s = 0 the filter straddles the left edge half and half: REPEAT mixes texels 3 and
    // 0, CLAMP mixes texel 0 with the border (colour or texel), CLAMP_TO_EDGE is texel 0.
    // lerp(a, b, 128) = (a + b + 1) >> 1 exactly in 8.8 fixed point.
    let h = |a: u32, b: u32| (a + b + 1) >> 1;
    let cases: [(Wrap, f32, u32, u32); 9] = [
        (Repeat, 0.0, h(40, 10), h(40, 10)),
        (Clamp, 0.0, h(200, 10), h(99, 10)),
        (Clamp, -3.0, h(200, 10), h(99, 10)),
        (Clamp, 1.0, h(40, 200), h(40, 99)),
        (ClampToEdge, 0.0, 10, 10),
        (ClampToEdge, 1.0, 40, 40),
        (ClampToBorder, -1.0, 200, 99),
        (ClampToBorder, 2.0, 200, 99),
        (MirroredRepeat, 1.0, 40, 40),
    ];
    for (w, s, e0, e1) in cases {
        assert_eq!(red_at(w, Filter::Linear, 0, s), e0, "{w:?} s={s} border 0");
        assert_eq!(red_at(w, Filter::Linear, 1, s), e1, "{w:?} s={s} border 1");
    }
    // Between texel centres 1 and 2 (u = 2): their average.
    assert_eq!(red_at(Repeat, Filter::Linear, 0, 0.5), h(20, 30));
}

/// Mip chain of a `size`×`size` 2D texture whose level d is a solid colour R = 10·d + 5.
fn chain(size: u32) -> Vec<LevelRef> {
    let mut v = vec![];
    let mut n = size;
    loop {
        let d = v.len() as u32;
        v.push(level(n, n, 0, vec![rgba(10 * d + 5, 0, 0, 255); (n * n) as usize]));
        if n == 1 {
            break;
        }
        n /= 2;
    }
    v
}

/// Sample fragment 0 with ∂(u, v)/∂x = (ux, vx) (texels per pixel), so ρ² = ux² + vx².
fn at_uv(sm: &Sampler, size: u32, ux: f32, vx: f32, s: f32) -> u32 {
    let mut c = coords(&[[s, 0.5, 0.0]]);
    c.dx[0][0] = ux / size as f32;
    c.dx[1][0] = vx / size as f32;
    run(sm, &c, 1)[0]
}

#[test]
fn lambda_boundaries_nearest_mipmap_nearest() {
    let sm = Sampler::new(Target::T2D, &params(Filter::NearestMipmapNearest, Filter::Nearest, Wrap::Repeat), vec![chain(64)], false);
    assert!(sm.needs_derivatives());
    let lvl = |u: f32, v: f32| ((at_uv(&sm, 64, u, v, 0.3) & 255) - 5) / 10;
    // log2_approx is exact at powers of two: ρ² = 2 → λ = ½ exactly → level 0 (spec;
    // llvmpipe would take level 1), just above → level 1; λ = 1.5 → 1 (llvmpipe: 2).
    assert_eq!(lvl(1.0, 0.0), 0);
    assert_eq!(lvl(1.0, 1.0), 0);
    assert_eq!(lvl(1.0001, 1.0), 1);
    assert_eq!(lvl(2.0, 2.0), 1);
    assert_eq!(lvl(2.0002, 2.0), 2);
    assert_eq!(lvl(32.0, 0.0), 5);
    assert_eq!(lvl(512.0, 0.0), 6); // λ = 9, clamped to the 1×1 level
    assert_eq!(lvl(0.0, 0.0), 0);
}

#[test]
fn lambda_mipmap_linear_weight_and_lod_clamp() {
    let mut p = params(Filter::LinearMipmapLinear, Filter::Nearest, Wrap::Repeat);
    let sm = Sampler::new(Target::T2D, &p, vec![chain(64)], false);
    // ρ² = 4·1.5 → λ = ½·(2 + 0.5) = 1.25 → levels 1 and 2 (R 15, 25), weight 64.
    assert_eq!(at_uv(&sm, 64, 2.0, 2f32.sqrt(), 0.3) & 255, (15 * 192 + 25 * 64 + 128) >> 8);
    // max_lod 1 clamps λ to 1: level 1 alone.
    p.max_lod = 1.0;
    let sm = Sampler::new(Target::T2D, &p, vec![chain(64)], false);
    assert_eq!(at_uv(&sm, 64, 2.0, 2f32.sqrt(), 0.3) & 255, 15);
    // Unit bias + object bias, clamped to ±16: bias 100 → λ = 16 → clamped to max_lod = 1.
    p.max_lod = 1000.0;
    let sm = Sampler::new(Target::T2D, &p, vec![chain(64)], false);
    let mut out = [0u32; CHUNK];
    let mut c = coords(&[[0.3, 0.5, 0.0]]);
    c.dx[0][0] = 1.0 / 64.0; // λ = 0 without bias
    sm.sample(&c, 1, 100.0, &mut out);
    assert_eq!(out[0] & 255, 65, "λ 16 → last level");
    sm.sample(&c, 1, 1.5, &mut out);
    assert_eq!(out[0] & 255, (15 * 128 + 25 * 128 + 128) >> 8);
}

#[test]
fn switch_over_c() {
    // 2×2 texture with a black and a white column; s = 0.5 (between columns).
    let t = level(2, 2, 0, vec![rgba(0, 0, 0, 255), rgba(255, 0, 0, 255), rgba(0, 0, 0, 255), rgba(255, 0, 0, 255)]);
    let two = || vec![t.clone(), level(1, 1, 0, vec![rgba(77, 0, 0, 255)])];
    // MAG = LINEAR, MIN = NEAREST_MIPMAP_NEAREST: c = ½, so λ = ½ still magnifies.
    let sm = Sampler::new(Target::T2D, &params(Filter::NearestMipmapNearest, Filter::Linear, Wrap::ClampToEdge), vec![two()], false);
    assert_eq!(at_uv(&sm, 2, 1.0, 1.0, 0.5) & 255, 128, "λ = ½ ≤ c: LINEAR");
    assert_eq!(at_uv(&sm, 2, 1.0001, 1.0, 0.5) & 255, 77, "λ > c: minified, NEAREST level 1");
    // MAG = LINEAR, MIN = NEAREST: c = 0.
    let sm = Sampler::new(Target::T2D, &params(Filter::Nearest, Filter::Linear, Wrap::ClampToEdge), vec![vec![t.clone()]], false);
    assert_eq!(at_uv(&sm, 2, 1.0, 0.0, 0.5) & 255, 128, "λ = 0: magnify");
    assert_eq!(at_uv(&sm, 2, 1.01, 0.0, 0.5) & 255, 255, "λ > 0: minify (NEAREST)");
    // Same filter both ways: no derivatives needed.
    let sm = Sampler::new(Target::T2D, &params(Filter::Linear, Filter::Linear, Wrap::Repeat), vec![vec![t]], false);
    assert!(!sm.needs_derivatives());
}

#[test]
fn sampler_is_send_sync_clone_debug() {
    fn check<T: Send + Sync + Clone + std::fmt::Debug>() {}
    check::<Sampler>();
    let sm = Sampler::new(Target::T1D, &Params::default(), vec![vec![level(4, 1, 0, vec![0; 4])]], false);
    assert_eq!(sm.base_format(), BaseFormat::Rgba);
    assert!(format!("{sm:?}").contains("T1D"));
}

#[test]
fn malformed_level_lists_do_not_panic() {
    let mut c = TexCoords::default();
    c.s[0] = 0.3;
    let mut out = [7u32; CHUNK];
    for target in Target::ALL {
        for levels in [vec![], vec![vec![]], vec![vec![level(2, 2, 0, vec![1; 4])]], vec![vec![level(2, 2, 0, vec![1; 4]), level(1, 1, 0, vec![2])], vec![level(2, 2, 0, vec![3; 4])]]] {
            for seamless in [false, true] {
                let sm = Sampler::new(target, &Params::default(), levels.clone(), seamless);
                sm.sample(&c, CHUNK, 0.0, &mut out);
            }
        }
    }
    let sm = Sampler::new(Target::T2D, &Params::default(), vec![], false);
    sm.sample(&c, 1, 0.0, &mut out);
    assert_eq!(out[0], 0xFF00_0000, "empty → opaque black");
}
