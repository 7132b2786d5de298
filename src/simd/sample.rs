//! The texture level functions written once over [`Lanes`]: LINEAR and NEAREST on a 2D
//! level with border 0 and REPEAT (a power of two or not) or CLAMP_TO_EDGE on both axes —
//! the common case of every level. Each level compiles them at its width by
//! [`level_fns!`] (`simd/<isa>/sample.rs`; the portable level in [`portable_fns`]); the
//! arithmetic is the scalar filter's (`linear` / `nearest` of texture/sample) lane for lane,
//! so every level gives its bits (simd/sample_tests.rs).
//!
//! A chunk's last partial step runs at full width: lanes n.. hold whatever coordinates are
//! there, every index is clamped into the storage, and their results, written to `out[n..]`,
//! are never read.

use super::lanes::{self, Lanes};
use super::portable::Portable;
use super::Isa;
use crate::texture::sample::{LevelFn, Lvl, TexCoords, CHUNK};

/// The (NEAREST, LINEAR) level functions of level `isa` for the common case (the module
/// note; `rep`: REPEAT, `npot`: not a power of two, else CLAMP_TO_EDGE). At AVX-512 NEAREST
/// stays AVX2's: sixteen-lane gathers were not measured faster there.
pub(crate) fn level_fns_at(isa: Isa, rep: bool, npot: bool) -> (LevelFn, LevelFn) {
    #[cfg(target_arch = "x86_64")]
    {
        use super::{avx2, avx512, sse2};
        if let (Some(t5), Some(t2)) = (isa.avx512(), isa.avx2()) {
            return (avx2::sample::nearest(t2, rep, npot), avx512::sample::bilinear(t5, rep, npot));
        }
        if let Some(t) = isa.avx2() {
            return (avx2::sample::nearest(t, rep, npot), avx2::sample::bilinear(t, rep, npot));
        }
        if let Some(t) = isa.sse2() {
            return (sse2::sample::nearest(t, rep, npot), sse2::sample::bilinear(t, rep, npot));
        }
    }
    let _ = isa;
    portable_fns(Portable, rep, npot)
}

/// LINEAR for fragments 0..n of `c` on `l` (see the module note); `REP`: REPEAT (`NPOT`: not
/// a power of two), else CLAMP_TO_EDGE.
#[inline(always)]
pub(crate) fn bilinear_level<L: Lanes, const REP: bool, const NPOT: bool>(k: L, l: &Lvl, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    let n = n.min(CHUNK);
    if tex.is_empty() || n == 0 {
        return;
    }
    // A row of an axis-aligned quad (2D drawing, sprites, text, the fill benchmark) has one t
    // for the whole chunk: its rows and weight are then computed once.
    let t0 = c.t[0].to_bits();
    if c.t[..n].iter().fold(true, |a, t| a & (t.to_bits() == t0)) {
        bilinear_steps::<L, REP, NPOT, true>(k, l, tex, c, n, out)
    } else {
        bilinear_steps::<L, REP, NPOT, false>(k, l, tex, c, n, out)
    }
}

/// `ONE_T`: every fragment has the t of fragment 0 (lanes past n may take it too).
#[inline(always)]
fn bilinear_steps<L: Lanes, const REP: bool, const NPOT: bool, const ONE_T: bool>(k: L, l: &Lvl, tex: &[u32], c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let row_t = lanes::axis::<L, REP, NPOT>(k, k.splat_f(c.t[0]), l.h, l.hf);
    let row_w = k.weights(row_t.2);
    let mut q = 0;
    while q < n {
        let (i0, i1, ws) = lanes::axis::<L, REP, NPOT>(k, k.load_f(&c.s[q..]), l.w, l.wf);
        let ((j0, j1, _), wt) = if ONE_T {
            (row_t, row_w)
        } else {
            let t = lanes::axis::<L, REP, NPOT>(k, k.load_f(&c.t[q..]), l.h, l.hf);
            (t, k.weights(t.2))
        };
        let texels = k.quad(l, tex, (i0, i1), (j0, j1), ONE_T);
        k.store_u(lanes::bilerp(k, texels, k.weights(ws), wt), &mut out[q..]);
        q += L::N;
    }
}

/// NEAREST for fragments 0..n, wraps as [`bilinear_level`].
#[inline(always)]
pub(crate) fn nearest_level<L: Lanes, const REP: bool, const NPOT: bool>(k: L, l: &Lvl, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    let n = n.min(CHUNK);
    if tex.is_empty() {
        return;
    }
    let mut q = 0;
    while q < n {
        let i = lanes::near_axis::<L, REP, NPOT>(k, k.load_f(&c.s[q..]), l.w, l.wf);
        let j = lanes::near_axis::<L, REP, NPOT>(k, k.load_f(&c.t[q..]), l.h, l.hf);
        k.store_u(k.texel(tex, k.row(l, j), i), &mut out[q..]);
        q += L::N;
    }
}

/// What the depth-comparison level function needs of a depth sampler (texture/sample/depth.rs
/// makes it): D = (texel & mask)·scale, and the result, 0 or 255, for r < D, r = D, r > D.
#[derive(Clone, Copy, Debug)]
pub(crate) struct DepthCmp {
    pub(crate) scale: f32,
    pub(crate) mask: i32,
    pub(crate) lt: i32,
    pub(crate) eq: i32,
    pub(crate) gt: i32,
}

/// A depth-comparison level function: NEAREST, CLAMP_TO_EDGE on both axes of a 2D level with
/// border 0, COMPARE_R_TO_TEXTURE, the texel as DEPTH_TEXTURE_MODE makes it.
pub(crate) type DepthLevelFn = fn(&Lvl, &DepthCmp, &TexCoords, usize, &mut [u32; CHUNK]);

/// [`DepthLevelFn`]'s body: `k_depth`'s NEAREST compare (texture/sample/depth.rs) lane for lane
/// — r clamped to [0, 1], D in float, the pass 0 or 255 — and MODE 0 LUMINANCE (x, x, x, 255),
/// 1 INTENSITY (x, x, x, x), 2 ALPHA (0, 0, 0, x).
#[inline(always)]
pub(crate) fn depth_nearest_level<L: Lanes, const MODE: u8>(k: L, l: &Lvl, d: &DepthCmp, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    let n = n.min(CHUNK);
    if tex.is_empty() {
        return;
    }
    let (zero, one, scale, mask) = (k.splat_f(0.0), k.splat_f(1.0), k.splat_f(d.scale), k.splat_i(d.mask));
    let (lt, eq, gt) = (k.splat_i(d.lt), k.splat_i(d.eq), k.splat_i(d.gt));
    let mut q = 0;
    while q < n {
        let i = lanes::near_axis::<L, false, false>(k, k.load_f(&c.s[q..]), l.w, l.wf);
        let j = lanes::near_axis::<L, false, false>(k, k.load_f(&c.t[q..]), l.h, l.hf);
        let dd = k.mul_f(k.to_f(k.and_i(k.texel(tex, k.row(l, j), i), mask)), scale);
        let r = k.min_f(k.max_f(k.load_f(&c.r[q..]), zero), one);
        let x = k.select_i(k.lt_f(r, dd), lt, k.select_i(k.lt_f(dd, r), gt, eq));
        let t = match MODE {
            0 => k.or_i(k.or_i(x, k.sll8(x)), k.or_i(k.sll8(k.sll8(x)), k.splat_i(0xFF00_0000u32 as i32))),
            1 => k.mul_i(x, k.splat_i(0x0101_0101)),
            _ => k.sll8(k.sll8(k.sll8(x))),
        };
        k.store_u(t, &mut out[q..]);
        q += L::N;
    }
}

/// The depth-comparison level function of level `isa` for DEPTH_TEXTURE_MODE `mode` (0
/// LUMINANCE, 1 INTENSITY, 2 ALPHA).
pub(crate) fn depth_fn_at(isa: Isa, mode: u8) -> DepthLevelFn {
    #[cfg(target_arch = "x86_64")]
    {
        use super::{avx2, avx512, sse2};
        if let Some(t) = isa.avx512() {
            return avx512::sample::depth_nearest(t, mode);
        }
        if let Some(t) = isa.avx2() {
            return avx2::sample::depth_nearest(t, mode);
        }
        if let Some(t) = isa.sse2() {
            return sse2::sample::depth_nearest(t, mode);
        }
    }
    let _ = isa;
    fn dn<const MODE: u8>(l: &Lvl, d: &DepthCmp, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
        depth_nearest_level::<Portable, MODE>(Portable, l, d, c, n, out)
    }
    match mode {
        0 => dn::<0>,
        1 => dn::<1>,
        _ => dn::<2>,
    }
}

/// The (NEAREST, LINEAR) level functions of a level whose token is `$tok`, compiled with
/// `#[target_feature(enable = $features)]` (none: the baseline's), as `nearest(token, rep,
/// npot)` and `bilinear(token, rep, npot)`: REPEAT (`npot`: not a power of two) or
/// CLAMP_TO_EDGE on both axes.
#[cfg(target_arch = "x86_64")]
macro_rules! level_fns {
    ($tok:ident $(, $features:literal)?) => {
        /// The LINEAR level function (`rep`: REPEAT, `npot`: not a power of two; else
        /// CLAMP_TO_EDGE).
        pub(crate) fn bilinear(_: $tok, rep: bool, npot: bool) -> $crate::texture::sample::LevelFn {
            match (rep, npot) {
                (true, false) => lin::<true, false>,
                (true, true) => lin::<true, true>,
                _ => lin::<false, false>,
            }
        }

        /// The NEAREST level function, wraps as [`bilinear`].
        pub(crate) fn nearest(_: $tok, rep: bool, npot: bool) -> $crate::texture::sample::LevelFn {
            match (rep, npot) {
                (true, false) => near::<true, false>,
                (true, true) => near::<true, true>,
                _ => near::<false, false>,
            }
        }

        $crate::simd::sample::level_fns!(@entry lin, bilinear_level, $tok $(, $features)?);
        $crate::simd::sample::level_fns!(@entry near, nearest_level, $tok $(, $features)?);

        /// The depth-comparison level function (`simd::sample::DepthLevelFn`) for
        /// DEPTH_TEXTURE_MODE `mode` (0 LUMINANCE, 1 INTENSITY, 2 ALPHA).
        pub(crate) fn depth_nearest(_: $tok, mode: u8) -> $crate::simd::sample::DepthLevelFn {
            match mode {
                0 => dnear::<0>,
                1 => dnear::<1>,
                _ => dnear::<2>,
            }
        }
        $crate::simd::sample::level_fns!(@depth dnear, $tok $(, $features)?);
    };
    (@depth $name:ident, $tok:ident, $features:literal) => {
        fn $name<const MODE: u8>(l: &$crate::texture::sample::Lvl, d: &$crate::simd::sample::DepthCmp, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
            #[target_feature(enable = $features)]
            fn run<const MODE: u8>(l: &$crate::texture::sample::Lvl, d: &$crate::simd::sample::DepthCmp, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
                // The token: this function runs only through the pointer `depth_nearest`
                // hands out, and it takes one.
                $crate::simd::sample::depth_nearest_level::<$crate::simd::$tok, MODE>($crate::simd::$tok(()), l, d, c, n, out)
            }
            // SAFETY: as above: reached only through a function that takes the token, which
            // proves the CPU runs these features.
            unsafe { run::<MODE>(l, d, c, n, out) }
        }
    };
    (@depth $name:ident, $tok:ident) => {
        fn $name<const MODE: u8>(l: &$crate::texture::sample::Lvl, d: &$crate::simd::sample::DepthCmp, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
            // The token: reached only through `depth_nearest`, which takes one.
            $crate::simd::sample::depth_nearest_level::<$crate::simd::$tok, MODE>($crate::simd::$tok(()), l, d, c, n, out)
        }
    };
    (@entry $name:ident, $body:ident, $tok:ident, $features:literal) => {
        fn $name<const REP: bool, const NPOT: bool>(l: &$crate::texture::sample::Lvl, _bc: u32, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
            #[target_feature(enable = $features)]
            fn run<const REP: bool, const NPOT: bool>(l: &$crate::texture::sample::Lvl, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
                // The token: this function runs only through the pointers `bilinear` and
                // `nearest` hand out, and they take one.
                $crate::simd::sample::$body::<$crate::simd::$tok, REP, NPOT>($crate::simd::$tok(()), l, c, n, out)
            }
            // SAFETY: as above: reached only through a function that takes the token, which
            // proves the CPU runs these features.
            unsafe { run::<REP, NPOT>(l, c, n, out) }
        }
    };
    (@entry $name:ident, $body:ident, $tok:ident) => {
        fn $name<const REP: bool, const NPOT: bool>(l: &$crate::texture::sample::Lvl, _bc: u32, c: &$crate::texture::sample::TexCoords, n: usize, out: &mut [u32; $crate::texture::sample::CHUNK]) {
            // The token: reached only through `bilinear` and `nearest`, which take one.
            $crate::simd::sample::$body::<$crate::simd::$tok, REP, NPOT>($crate::simd::$tok(()), l, c, n, out)
        }
    };
}
#[cfg(target_arch = "x86_64")]
pub(crate) use level_fns;

/// The portable level's (NEAREST, LINEAR) level functions, wraps as [`level_fns!`]'s.
pub(crate) fn portable_fns(_: Portable, rep: bool, npot: bool) -> (LevelFn, LevelFn) {
    fn near<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
        nearest_level::<Portable, REP, NPOT>(Portable, l, c, n, out)
    }
    fn lin<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
        bilinear_level::<Portable, REP, NPOT>(Portable, l, c, n, out)
    }
    match (rep, npot) {
        (true, false) => (near::<true, false>, lin::<true, false>),
        (true, true) => (near::<true, true>, lin::<true, true>),
        _ => (near::<false, false>, lin::<false, false>),
    }
}
