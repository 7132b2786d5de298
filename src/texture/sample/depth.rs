//! Depth textures (§3.8.14, ARB_depth_texture / ARB_shadow): sampling a DEPTH_COMPONENT
//! level, the texture comparison, and DEPTH_TEXTURE_MODE.
//!
//! ## Per fragment
//! ```text
//!  texel values D (stored integers / (2^bits − 1); the border is TEXTURE_BORDER_COLOR's R)
//!  COMPARE_R_TO_TEXTURE: each fetched D → 1 or 0 by "r OP D", r = R/Q clamped to [0, 1]
//!  filter (NEAREST: one value; LINEAR: the 2×2 (1D: 2) values, bilinear weights in float;
//!  mipmaps and λ as for colour textures) ─► v in [0, 1]
//!  v to 8 bits (nearest) ─► LUMINANCE (v, v, v, 1), INTENSITY (v, v, v, v), ALPHA (0, 0, 0, v)
//! ```
//! The result is an RGBA8 texel like every other sampler's, and the texture environment sees
//! the DEPTH_TEXTURE_MODE base format (`units.rs`), so nothing after sampling knows about
//! depth.
//!
//! ## llvmpipe (Mesa 22.3.6, probed with 2×1 textures over 64 pixels)
//! - LINEAR with comparison is percentage-closer filtering: each of the texels is compared,
//!   and the results are weighted by the bilinear weights frac(u − ½) in float (not the 8-bit
//!   weights of colour textures): a result of 0.015625 writes 4 (= round(0.015625·255)).
//!   LINEAR without comparison filters the depth values with the same float weights.
//! - The border of CLAMP_TO_BORDER is the border colour's R as a depth value, compared like a
//!   texel.
//! - r is clamped to [0, 1] before the comparison (§3.8.14); texel values are converted to
//!   float (D = v / (2^bits − 1)) and compared in float.
//!
//! Where glemu differs: llvmpipe keeps v in float through the texture environment and rounds
//! once at the framebuffer; glemu rounds v to 8 bits here (as every texel), so MODULATE of a
//! partly shadowed (PCF) or non-compared value may differ by one step.
//!
//! ## No per-fragment branch on state
//! The kernel is chosen in [`select`] by the wrap modes and dimensionality (const generics);
//! the comparison is `a·D + lt·[r < D] + eq·[r = D] + gt·[r > D]` with the four weights
//! fixed by TEXTURE_COMPARE_MODE/FUNC (`Cmp`), so every function runs the same code; the
//! filter is chosen once per chunk (λ-dependent choices are the algorithm's, §3.8.8).

use super::{frac, ifloor, lambda, mip_nearest, mirror, near_axis, rep, Inner, Kernel, Lvl, TexCoords, CHUNK};
use super::{BORDER, CLAMP, EDGE, MIRROR, REPEAT};
use crate::simd::sample::{depth_fn_at, DepthCmp, DepthLevelFn};
use crate::state::fragment::CompareFunc;
use crate::texture::{DepthMode, DepthParams, Filter, Target};

/// What a depth sampler needs besides the levels.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DepthK {
    /// The comparison as weights: v = a·D + lt·[r < D] + eq·[r = D] + gt·[r > D].
    cmp: Cmp,
    /// 1 / (2^bits − 1).
    scale: f32,
    /// The texel's depth bits (a DEPTH_STENCIL texel's stencil is masked off).
    mask: u32,
    /// The border value D (TEXTURE_BORDER_COLOR's R, clamped).
    border: f32,
    mode: DepthMode,
    /// TEXTURE_COMPARE_MODE is COMPARE_R_TO_TEXTURE (the R coordinate is read).
    pub(crate) compare: bool,
    /// With the comparison: the level function at the process's SIMD level for the common
    /// case (NEAREST, CLAMP_TO_EDGE, 2D, border 0; `k_depth` takes it when the kernel and the
    /// level fit), and its constants.
    near: Option<(DepthLevelFn, DepthCmp)>,
}

#[derive(Clone, Copy, Debug)]
struct Cmp {
    a: f32,
    lt: f32,
    eq: f32,
    gt: f32,
}

impl Cmp {
    fn new(p: &DepthParams) -> Cmp {
        if !p.compare {
            return Cmp { a: 1.0, lt: 0.0, eq: 0.0, gt: 0.0 };
        }
        // "r OP D" (§3.8.14, Table 3.27): which of r < D, r = D, r > D pass.
        let (lt, eq, gt) = match p.func {
            CompareFunc::Never => (0.0, 0.0, 0.0),
            CompareFunc::Less => (1.0, 0.0, 0.0),
            CompareFunc::Equal => (0.0, 1.0, 0.0),
            CompareFunc::Lequal => (1.0, 1.0, 0.0),
            CompareFunc::Greater => (0.0, 0.0, 1.0),
            CompareFunc::Notequal => (1.0, 0.0, 1.0),
            CompareFunc::Gequal => (0.0, 1.0, 1.0),
            CompareFunc::Always => (1.0, 1.0, 1.0),
        };
        Cmp { a: 0.0, lt, eq, gt }
    }

    #[inline(always)]
    fn apply(&self, r: f32, d: f32) -> f32 {
        let b = |x: bool| x as u32 as f32;
        self.a * d + self.lt * b(r < d) + self.eq * b(r == d) + self.gt * b(r > d)
    }
}

impl DepthK {
    pub(crate) fn new(isa: crate::simd::Isa, p: &DepthParams, bits: u32, mask: u32, border_color: [f32; 4]) -> DepthK {
        let r = border_color[0];
        // Bits above the depth value's (DEPTH_STENCIL's stencil index) are not depth.
        let d_mask = mask & crate::texture::depth_max(bits);
        let cmp = Cmp::new(p);
        let scale = 1.0 / crate::texture::depth_max(bits) as f32;
        let mode = match p.mode {
            DepthMode::Luminance => 0,
            DepthMode::Intensity => 1,
            DepthMode::Alpha => 2,
        };
        let w = |x: f32| (x * 255.0 + 0.5) as i32;
        // The lane kernel converts the masked texel as a signed integer: only masks below 2³¹.
        let near = (p.compare && d_mask <= i32::MAX as u32).then(|| {
            (depth_fn_at(isa, mode), DepthCmp { scale, mask: d_mask as i32, lt: w(cmp.lt), eq: w(cmp.eq), gt: w(cmp.gt) })
        });
        DepthK {
            cmp,
            scale,
            mask: d_mask,
            border: if r.is_nan() { 0.0 } else { r.max(0.0).min(1.0) },
            mode: p.mode,
            compare: p.compare,
            near,
        }
    }
}

/// The kernel for a depth sampler of `target` (1D or 2D) with wrap codes `ws`, `wt`.
pub(super) fn select(target: Target, ws: u8, wt: u8) -> Kernel {
    macro_rules! t {
        ($s:ident) => {
            match wt {
                REPEAT => k_depth::<$s, REPEAT, true> as Kernel,
                CLAMP => k_depth::<$s, CLAMP, true>,
                BORDER => k_depth::<$s, BORDER, true>,
                MIRROR => k_depth::<$s, MIRROR, true>,
                _ => k_depth::<$s, EDGE, true>,
            }
        };
    }
    macro_rules! s1 {
        ($s:ident) => {
            if target == Target::T1D {
                k_depth::<$s, EDGE, false> as Kernel
            } else {
                t!($s)
            }
        };
    }
    match ws {
        REPEAT => s1!(REPEAT),
        CLAMP => s1!(CLAMP),
        BORDER => s1!(BORDER),
        MIRROR => s1!(MIRROR),
        _ => s1!(EDGE),
    }
}

/// LINEAR indices and the float weight of the second along one axis (the rules of
/// `lin_axis` with weights frac(u − ½) in float, as llvmpipe filters depth).
#[inline(always)]
fn lin_axis_f<const W: u8>(s: f32, n: i32, nf: f32) -> (i32, i32, f32) {
    let split = |u: f32| {
        let x = u - 0.5;
        let i0 = ifloor(x).unwrap_or(0);
        (i0, x - i0 as f32)
    };
    let edge = |u: f32| {
        let (i0, w) = split(u.max(0.5).min(nf - 0.5));
        (i0, (i0 + 1).min(n - 1), w)
    };
    match W {
        REPEAT => {
            let (i0, w) = split(frac(s) * nf);
            (rep::<false>(i0, n), rep::<false>(i0 + 1, n), w)
        }
        CLAMP => {
            let (i0, w) = split(s.max(0.0).min(1.0) * nf);
            (i0, i0 + 1, w)
        }
        BORDER => {
            let (i0, w) = split((s * nf).max(-0.5).min(nf + 0.5));
            (i0, i0 + 1, w)
        }
        MIRROR => edge(mirror(s) * nf),
        _ => edge(s * nf),
    }
}

/// The value D of texel (i, j) (inner coordinates), the border value outside the image.
#[inline(always)]
fn fetch(l: &Lvl, k: &DepthK, i: i32, j: i32) -> f32 {
    if i < -l.b || i >= l.w + l.b || j < -l.bt || j >= l.h + l.bt {
        return k.border;
    }
    let idx = l.origin + j as isize * l.stride + i as isize;
    match l.texels.texels.get(idx as usize) {
        Some(&v) => (v & k.mask) as f32 * k.scale,
        None => k.border,
    }
}

/// The filtered (and compared) value of one level.
#[inline(always)]
fn one<const WS: u8, const WT: u8, const D2: bool>(l: &Lvl, k: &DepthK, lin: bool, s: f32, t: f32, r: f32) -> f32 {
    if !lin {
        let i = near_axis::<WS, false>(s, l.w, l.wf);
        let j = if D2 { near_axis::<WT, false>(t, l.h, l.hf) } else { 0 };
        return k.cmp.apply(r, fetch(l, k, i, j));
    }
    let (i0, i1, ws) = lin_axis_f::<WS>(s, l.w, l.wf);
    let f = |i, j| k.cmp.apply(r, fetch(l, k, i, j));
    if D2 {
        let (j0, j1, wt) = lin_axis_f::<WT>(t, l.h, l.hf);
        let a = f(i0, j0) + ws * (f(i1, j0) - f(i0, j0));
        let b = f(i0, j1) + ws * (f(i1, j1) - f(i0, j1));
        a + wt * (b - a)
    } else {
        f(i0, 0) + ws * (f(i1, 0) - f(i0, 0))
    }
}

/// The chunk kernel of a depth sampler.
fn k_depth<const WS: u8, const WT: u8, const D2: bool>(k: &Inner, c: &TexCoords, n: usize, bias: f32, out: &mut [u32; CHUNK]) {
    let Some(dk) = k.depth.as_ref() else { return };
    let levels = &k.faces[0];
    let q = levels.len() - 1;
    let mut v = [0f32; CHUNK];
    // r only matters when comparing (the fragment stage fills it only then).
    let r_of = |i: usize| if dk.compare { c.r[i].max(0.0).min(1.0) } else { 0.0 };
    if !(k.min.is_mipmap() || k.min != k.mag) {
        let lin = k.mag == Filter::Linear;
        if WS == EDGE && WT == EDGE && D2 && !lin {
            if let (Some((f, d)), l0) = (&dk.near, &levels[0]) {
                if l0.b == 0 && l0.bt == 0 {
                    return f(l0, d, c, n, out);
                }
            }
        }
        for i in 0..n {
            v[i] = one::<WS, WT, D2>(&levels[0], dk, lin, c.s[i], c.t[i], r_of(i));
        }
    } else {
        let l0 = &levels[0];
        let (w, h) = (l0.wf, if D2 { l0.hf } else { 0.0 });
        for i in 0..n {
            let (ux, vx, uy, vy) = (c.dx[0][i] * w, c.dx[1][i] * h, c.dy[0][i] * w, c.dy[1][i] * h);
            let lam = lambda(k, (ux * ux + vx * vx).max(uy * uy + vy * vy), bias);
            let (s, t, r) = (c.s[i], c.t[i], r_of(i));
            let at = |d: usize, lin: bool| one::<WS, WT, D2>(&levels[d], dk, lin, s, t, r);
            v[i] = if lam <= k.c {
                at(0, k.mag == Filter::Linear)
            } else {
                match k.min {
                    Filter::Nearest => at(0, false),
                    Filter::Linear => at(0, true),
                    Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
                        let d = if lam <= 0.5 { 0 } else { mip_nearest(lam) };
                        at(d.min(q), k.min == Filter::LinearMipmapNearest)
                    }
                    Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
                        let lin = k.min == Filter::LinearMipmapLinear;
                        let d = lam.max(0.0) as usize;
                        if d >= q {
                            at(q, lin)
                        } else {
                            let f = lam.max(0.0) - d as f32;
                            let (a, b) = (at(d, lin), at(d + 1, lin));
                            a + f * (b - a)
                        }
                    }
                }
            };
        }
    }
    let (lum, alpha_only) = match dk.mode {
        DepthMode::Luminance => (0xFF00_0000u32, false),
        DepthMode::Intensity => (0, false),
        DepthMode::Alpha => (0, true),
    };
    for i in 0..n {
        let x = (v[i].max(0.0).min(1.0) * 255.0 + 0.5) as u32;
        out[i] = if alpha_only {
            x << 24
        } else if lum != 0 {
            x | x << 8 | x << 16 | lum
        } else {
            x * 0x0101_0101
        };
    }
}

#[cfg(test)]
mod tests {
    use super::super::Sampler;
    use super::*;
    use crate::texture::{BaseFormat, Level, Params, Wrap};
    use std::sync::Arc;

    /// A 2×1 DEPTH_COMPONENT24 texture holding 0.25 and 0.75 (as llvmpipe stores them).
    fn sampler(filter: Filter, compare: bool, mode: DepthMode, wrap: Wrap) -> Sampler {
        let texels = [0.25f64, 0.75].iter().map(|d| (d * 16777215.0) as u32).collect();
        let l = Level { width: 2, height: 1, border: 0, internal_format: crate::gl_enums::DEPTH_COMPONENT24 as i32, base: BaseFormat::Depth, texels };
        let mut p = Params { min_filter: filter, mag_filter: filter, wrap: [wrap; 3], ..Params::default() };
        p.depth = DepthParams { mode, compare, func: CompareFunc::Lequal };
        p.border_color = [1.0, 0.0, 0.0, 0.0];
        Sampler::new(Target::T2D, &p, vec![vec![Arc::new(l)]], false)
    }

    /// Fragment x of a 64-pixel row over s in [0, 1] (t = ½, r = `r`).
    fn row(sm: &Sampler, r: f32) -> Vec<u32> {
        let mut out = vec![];
        for x0 in (0..64).step_by(CHUNK.min(64)) {
            let mut c = TexCoords::default();
            for i in 0..CHUNK.min(64) {
                c.s[i] = (x0 + i) as f32 / 64.0 + 0.5 / 64.0;
                c.t[i] = 0.5;
                c.r[i] = r;
            }
            let mut o = [0u32; CHUNK];
            sm.sample(&c, CHUNK.min(64), 0.0, &mut o);
            out.extend_from_slice(&o[..CHUNK.min(64)]);
        }
        out
    }

    /// llvmpipe's values for the probes of the module note (rows printed by a probe program
    /// on Mesa 22.3.6: LINEAR, LEQUAL, r = 0.5, CLAMP_TO_EDGE, LUMINANCE).
    #[test]
    fn percentage_closer_filtering_as_llvmpipe() {
        let got: Vec<u32> = row(&sampler(Filter::Linear, true, DepthMode::Luminance, Wrap::ClampToEdge), 0.5).iter().map(|t| t & 255).collect();
        let mut want = vec![0u32; 16];
        want.extend([4, 12, 20, 28, 36, 44, 52, 60, 68, 76, 84, 92, 100, 108, 116, 124, 131, 139, 147, 155, 163, 171, 179, 187, 195, 203, 211, 219, 227, 235, 243, 251]);
        want.extend([255; 16]);
        assert_eq!(got, want);
        assert!(row(&sampler(Filter::Linear, true, DepthMode::Luminance, Wrap::ClampToEdge), 0.5).iter().all(|t| t >> 24 == 255));
    }

    #[test]
    fn values_without_comparison_and_modes() {
        let lin: Vec<u32> = row(&sampler(Filter::Linear, false, DepthMode::Luminance, Wrap::ClampToEdge), 0.5).iter().map(|t| t & 255).collect();
        assert_eq!((lin[0], lin[16], lin[17], lin[31], lin[32], lin[63]), (64, 66, 70, 126, 129, 191), "llvmpipe's row");
        let i = row(&sampler(Filter::Nearest, false, DepthMode::Intensity, Wrap::ClampToEdge), 0.5);
        assert_eq!((i[0], i[63]), (64 * 0x0101_0101, 191 * 0x0101_0101));
        let a = row(&sampler(Filter::Nearest, false, DepthMode::Alpha, Wrap::ClampToEdge), 0.5);
        assert_eq!((a[0], a[63]), (64 << 24, 191 << 24));
    }

    #[test]
    fn border_is_the_border_colours_red() {
        // llvmpipe: CLAMP_TO_BORDER, border R = 1, r = 0.9: 124 116 … 4 0 … 0 4 … 124.
        let b: Vec<u32> = row(&sampler(Filter::Linear, true, DepthMode::Luminance, Wrap::ClampToBorder), 0.9).iter().map(|t| t & 255).collect();
        assert_eq!(&b[..4], &[124, 116, 108, 100]);
        assert_eq!(&b[16..48], &[0; 32]);
        assert_eq!(&b[60..], &[100, 108, 116, 124]);
        let n: Vec<u32> = row(&sampler(Filter::Linear, false, DepthMode::Luminance, Wrap::ClampToBorder), 0.9).iter().map(|t| t & 255).collect();
        assert_eq!((n[0], n[1], n[63]), (156, 150, 222));
    }

    #[test]
    fn every_compare_function_and_r_clamped() {
        let d = DepthParams { mode: DepthMode::Luminance, compare: true, func: CompareFunc::Lequal };
        for (f, want) in [
            (CompareFunc::Never, [0.0, 0.0, 0.0]),
            (CompareFunc::Less, [1.0, 0.0, 0.0]),
            (CompareFunc::Equal, [0.0, 1.0, 0.0]),
            (CompareFunc::Lequal, [1.0, 1.0, 0.0]),
            (CompareFunc::Greater, [0.0, 0.0, 1.0]),
            (CompareFunc::Notequal, [1.0, 0.0, 1.0]),
            (CompareFunc::Gequal, [0.0, 1.0, 1.0]),
            (CompareFunc::Always, [1.0, 1.0, 1.0]),
        ] {
            let c = Cmp::new(&DepthParams { func: f, ..d });
            assert_eq!([c.apply(0.25, 0.5), c.apply(0.5, 0.5), c.apply(0.75, 0.5)], want, "{f:?}");
        }
        // r = 1.5 clamps to 1: LEQUAL passes against D = 1 only.
        let sm = sampler(Filter::Nearest, true, DepthMode::Luminance, Wrap::ClampToBorder);
        let mut c = TexCoords::default();
        (c.s[0], c.t[0], c.r[0]) = (-0.5, 0.5, 1.5);
        (c.s[1], c.t[1], c.r[1]) = (0.9, 0.5, 1.5);
        (c.s[2], c.t[2], c.r[2]) = (0.1, 0.5, f32::NAN);
        let mut o = [0u32; CHUNK];
        sm.sample(&c, 3, 0.0, &mut o);
        assert_eq!([o[0] & 255, o[1] & 255, o[2] & 255], [255, 0, 255], "border D = 1 passes; 0.75 fails; NaN r → 0 passes");
    }

    /// The lane kernel of the common case (NEAREST, CLAMP_TO_EDGE, 2D, border 0) at every
    /// level against the scalar rule (`one`), texel for texel: every function, every mode,
    /// a DEPTH24 and a DEPTH24_STENCIL8 level (the stencil masked off), s and t inside, outside
    /// and NaN, r in and out of [0, 1], ±Inf and NaN, r equal to texel values.
    #[test]
    fn lane_kernel_is_the_scalar_rule_at_every_level() {
        let (w, h) = (7u32, 5u32);
        let mut seed = 0x2545_f491u32;
        let mut rnd = move || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        for (internal, stencil) in [(crate::gl_enums::DEPTH_COMPONENT24, 0), (crate::gl_enums::DEPTH24_STENCIL8, !0u32)] {
            // Depth in the low 24 bits; DEPTH24_STENCIL8's stencil index above (random).
            let depth: Vec<u32> = (0..(w * h) as usize).map(|i| if i % 5 == 0 { (i as u32 * 0x10_0001) & 0xFF_FFFF } else { rnd() & 0xFF_FFFF }).collect();
            let texels: Vec<u32> = depth.iter().map(|&d| d | (rnd() & 255) << 24 & stencil).collect();
            let l = Arc::new(Level { width: w, height: h, border: 0, internal_format: internal as i32, base: BaseFormat::Depth, texels });
            for func in [CompareFunc::Never, CompareFunc::Less, CompareFunc::Equal, CompareFunc::Lequal, CompareFunc::Greater, CompareFunc::Notequal, CompareFunc::Gequal, CompareFunc::Always] {
                for mode in [DepthMode::Luminance, DepthMode::Intensity, DepthMode::Alpha] {
                    let mut p = Params { min_filter: Filter::Nearest, mag_filter: Filter::Nearest, wrap: [Wrap::ClampToEdge; 3], ..Params::default() };
                    p.depth = DepthParams { mode, compare: true, func };
                    let mut c = TexCoords::default();
                    for i in 0..CHUNK {
                        let f = |x: u32| (x % 2000) as f32 / 1000.0 - 0.5;
                        (c.s[i], c.t[i]) = (f(rnd()), f(rnd()));
                        let d = depth[rnd() as usize % depth.len()];
                        c.r[i] = match i % 8 {
                            0 => d as f32 / 16_777_215.0,
                            1 => f32::NAN,
                            2 => f32::INFINITY,
                            3 => f32::NEG_INFINITY,
                            _ => f(rnd()),
                        };
                        if i % 13 == 0 {
                            c.s[i] = f32::NAN;
                        }
                    }
                    let sm = Sampler::new_at(crate::simd::Isa::SCALAR, Target::T2D, &p, vec![vec![l.clone()]], false);
                    let dk = sm.inner.depth.as_ref().unwrap();
                    let lv = &sm.inner.faces[0][0];
                    let want: Vec<u32> = (0..CHUNK)
                        .map(|i| {
                            let v = one::<EDGE, EDGE, true>(lv, dk, false, c.s[i], c.t[i], c.r[i].max(0.0).min(1.0));
                            let x = (v * 255.0 + 0.5) as u32;
                            match mode {
                                DepthMode::Luminance => (x * 0x0001_0101) | 0xFF00_0000,
                                DepthMode::Intensity => x * 0x0101_0101,
                                DepthMode::Alpha => x << 24,
                            }
                        })
                        .collect();
                    for isa in crate::simd::isa().levels() {
                        let sm = Sampler::new_at(isa, Target::T2D, &p, vec![vec![l.clone()]], false);
                        assert!(sm.inner.depth.as_ref().unwrap().near.is_some(), "the lane kernel is chosen");
                        for n in [CHUNK, 3] {
                            let mut o = [0xDEAD_BEEFu32; CHUNK];
                            sm.sample(&c, n, 0.0, &mut o);
                            assert_eq!(&o[..n], &want[..n], "{isa:?} {internal:#x} {func:?} {mode:?} n = {n}");
                        }
                    }
                }
            }
        }
    }
}
