//! The chunk kernels of [`super::Sampler`] and their selection (see the design note of texture/sample/mod.rs;
//! the cube map kernel is in cube_kernel.rs).
//!
//! λ kernels first compute λ for the whole chunk; when every fragment magnifies, or every
//! fragment minifies with λ spanning at most `MAX_PASSES` levels, each level needed goes
//! through the whole-chunk level functions (SIMD where available) once, and each fragment
//! picks (or, for *_MIPMAP_LINEAR, blends) its own; otherwise each fragment takes its own
//! path (`filtered`). The results are the same either way.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use super::cube_kernel::k_cube;
use super::*;

/// Whole-chunk sampling of one level with a fixed filter (`LIN`: LINEAR).
fn level_fn<const LIN: bool, const WS: u8, const WT: u8, const POT: bool, const D2: bool>(
    l: &Lvl,
    bc: u32,
    c: &TexCoords,
    n: usize,
    out: &mut [u32; CHUNK],
) {
    for i in 0..n {
        out[i] = if LIN { linear::<WS, WT, POT, D2>(l, bc, c.s[i], c.t[i]) } else { nearest::<WS, WT, POT, D2>(l, bc, c.s[i], c.t[i]) };
    }
}

/// Fixed filter on level 0 (no λ).
fn k_fixed<const LIN: bool>(k: &Inner, c: &TexCoords, n: usize, _bias: f32, out: &mut [u32; CHUNK]) {
    let f = if LIN { k.lin } else { k.near };
    f(&k.faces[0][0], k.border, c, n, out)
}

/// 1D/2D with λ from the derivatives.
fn k_lod<const WS: u8, const WT: u8, const POT: bool, const D2: bool>(
    k: &Inner,
    c: &TexCoords,
    n: usize,
    bias: f32,
    out: &mut [u32; CHUNK],
) {
    let l0 = &k.faces[0][0];
    let (w, h) = (l0.wf, if D2 { l0.hf } else { 0.0 });
    let mut lam = [0f32; CHUNK];
    for i in 0..n {
        let (ux, vx, uy, vy) = (c.dx[0][i] * w, c.dx[1][i] * h, c.dy[0][i] * w, c.dy[1][i] * h);
        lam[i] = lambda(k, (ux * ux + vx * vx).max(uy * uy + vy * vy), bias);
    }
    if n > 0 && whole_chunk(k, 0, &lam[..n], c, n, out, |_| true) {
        return;
    }
    for i in 0..n {
        out[i] = filtered::<WS, WT, POT, D2, false>(k, 0, lam[i], c.s[i], c.t[i]);
    }
}

/// At most this many whole-chunk passes (levels) per chunk before falling back to per
/// fragment sampling (a chunk whose λ spans more levels is cheaper fragment by fragment).
const MAX_PASSES: usize = 4;

/// The chunk on face `face` when all its fragments take one path (see the module note) and
/// `ok(level)` allows the level functions on the level(s) it needs; false otherwise.
pub(super) fn whole_chunk(k: &Inner, face: usize, lam: &[f32], c: &TexCoords, n: usize, out: &mut [u32; CHUNK], ok: impl Fn(usize) -> bool) -> bool {
    let levels = &k.faces[face];
    let (lo, hi) = lam.iter().fold((f32::INFINITY, f32::NEG_INFINITY), |(a, b), &v| (a.min(v), b.max(v)));
    let by = |lin: bool| if lin { k.lin } else { k.near };
    if hi <= k.c {
        if !ok(0) {
            return false;
        }
        by(k.mag == Filter::Linear)(&levels[0], k.border, c, n, out);
        return true;
    }
    if lo <= k.c {
        return false;
    }
    let q = levels.len() - 1;
    match k.min {
        Filter::Nearest | Filter::Linear => {
            if !ok(0) {
                return false;
            }
            by(k.min == Filter::Linear)(&levels[0], k.border, c, n, out)
        }
        Filter::NearestMipmapNearest | Filter::LinearMipmapNearest => {
            // Levels ⌈λ + ½⌉ − 1 lie in d(lo)..=d(hi) (monotonic in λ): each level once for
            // the whole chunk, then each fragment picks its own.
            let d = |l: f32| if l <= 0.5 { 0 } else { mip_nearest(l).min(q) };
            let (d0, d1) = (d(lo), d(hi));
            if d1 - d0 >= MAX_PASSES || !(d0..=d1).all(&ok) {
                return false;
            }
            let f = by(k.min == Filter::LinearMipmapNearest);
            if d0 == d1 {
                f(&levels[d0], k.border, c, n, out);
                return true;
            }
            let mut buf = [[0u32; CHUNK]; MAX_PASSES];
            for (b, l) in buf.iter_mut().zip(&levels[d0..=d1]) {
                f(l, k.border, c, n, b);
            }
            for i in 0..n {
                out[i] = buf[d(lam[i]) - d0][i];
            }
        }
        Filter::NearestMipmapLinear | Filter::LinearMipmapLinear => {
            // Fragment i blends levels d_i and d_i + 1 (or takes q alone): levels
            // d(lo)..=d(hi) + 1, capped at q, each once for the chunk.
            let fx = |l: f32| (l.max(0.0) * 256.0) as i32;
            let d = |l: f32| (fx(l) >> 8) as usize;
            let (d0, d1) = (d(lo).min(q), (d(hi) + 1).min(q));
            if d1 - d0 >= MAX_PASSES || !(d0..=d1).all(&ok) {
                return false;
            }
            let f = by(k.min == Filter::LinearMipmapLinear);
            let mut buf = [[0u32; CHUNK]; MAX_PASSES];
            for (b, l) in buf.iter_mut().zip(&levels[d0..=d1]) {
                f(l, k.border, c, n, b);
            }
            for i in 0..n {
                let di = d(lam[i]);
                out[i] = if di >= q {
                    buf[q - d0][i]
                } else {
                    let w = (fx(lam[i]) & 255) as u32;
                    pack(lerp(spread(buf[di - d0][i]), spread(buf[di + 1 - d0][i]), w))
                };
            }
        }
    }
    true
}

// ---- kernel selection ----

/// [`Inner::joint`]: for a cube map sampled LINEAR on level 0 only (no λ), not seamless,
/// without border, REPEAT (any size) or CLAMP_TO_EDGE on both axes, at the AVX-512 level,
/// when the faces share one layout (`cube_offsets`).
#[allow(clippy::too_many_arguments)]
pub(super) fn select_joint(isa: Isa, target: Target, needs: bool, mag_lin: bool, ws: u8, wt: u8, pot: bool, seamless: bool, border0: bool, faces: &[Vec<Lvl>]) -> Option<(JointFn, [i64; 6])> {
    #[cfg(target_arch = "x86_64")]
    if let Some(t) = isa.avx512() {
        if target == Target::Cube && !needs && mag_lin && !seamless && border0 {
            return match (ws, wt) {
                (EDGE, EDGE) => crate::simd::avx512::sample::cube_bilinear(t, false, false, faces),
                (REPEAT, REPEAT) => crate::simd::avx512::sample::cube_bilinear(t, true, !pot, faces),
                _ => None,
            };
        }
    }
    let _ = (isa, target, needs, mag_lin, ws, wt, pot, seamless, border0, faces);
    None
}

/// `wrap2!(Type; ws, wt, f, [pre generics], [post generics])`: `f::<pre, WS, WT, post>` as
/// `Type`, for the runtime wrap codes ws and wt (all 25 pairs instantiated).
macro_rules! wrap2 {
    ($ty:ident; $ws:expr, $wt:expr, $f:ident, $pre:tt, $post:tt) => {
        wrap2!(@s $ty; $ws, $wt, $f, $pre, $post, REPEAT CLAMP EDGE BORDER MIRROR)
    };
    (@s $ty:ident; $ws:expr, $wt:expr, $f:ident, $pre:tt, $post:tt, $($s:ident)*) => {
        match $ws {
            $( $s => wrap2!(@t $ty; $wt, $f, $pre, $s, $post, REPEAT CLAMP EDGE BORDER MIRROR), )*
            _ => unreachable!(),
        }
    };
    (@t $ty:ident; $wt:expr, $f:ident, $pre:tt, $s:ident, $post:tt, $($t:ident)*) => {
        match $wt {
            $( $t => wrap2!(@call $ty; $f, $pre, $s, $t, $post), )*
            _ => unreachable!(),
        }
    };
    (@call $ty:ident; $f:ident, [$($pre:tt)*], $s:ident, $t:ident, [$($post:tt)*]) => {
        $f::<$($pre)* $s, $t, $($post)*> as $ty
    };
}

macro_rules! pot {
    ($pot:expr, $body:ident) => {
        if $pot {
            $body!(true)
        } else {
            $body!(false)
        }
    };
}

/// (chunk kernel, NEAREST level fn, LINEAR level fn) for this state.
#[allow(clippy::too_many_arguments)]
pub(super) fn select_kernel(isa: Isa, target: Target, needs: bool, mag_lin: bool, ws: u8, wt: u8, pot: bool, seamless: bool, border0: bool) -> (Kernel, LevelFn, LevelFn) {
    let d2 = target != Target::T1D;
    // Seamless cube maps ignore the wrap modes: their level functions clamp to the edge.
    let (ws, wt) = if target == Target::Cube && seamless { (EDGE, EDGE) } else { (ws, wt) };
    macro_rules! lv {
        ($lin:tt, $p:tt) => {
            if d2 {
                wrap2!(LevelFn; ws, wt, level_fn, [$lin,], [$p, true])
            } else {
                wrap2!(LevelFn; ws, EDGE, level_fn, [$lin,], [$p, false])
            }
        };
    }
    let (mut near, mut lin): (LevelFn, LevelFn) = if pot { (lv!(false, true), lv!(true, true)) } else { (lv!(false, false), lv!(true, false)) };
    // The lane kernels (simd/sample.rs) of the run-time level for the common case.
    if target != Target::T1D && border0 && ((ws == REPEAT && wt == REPEAT) || (ws == EDGE && wt == EDGE)) {
        let rep = ws == REPEAT;
        (near, lin) = crate::simd::sample::level_fns_at(isa, rep, rep && !pot);
    }
    // `cube!(ws, wt, pot, seam, lod)`: that k_cube (`cube!(EDGE, …)`: CLAMP_TO_EDGE on both
    // axes, for seamless filtering); it runs the instance of the sampler's level (`Inner::isa`).
    macro_rules! cube {
        (EDGE, $p:tt, $seam:tt, $lod:tt) => {
            k_cube::<EDGE, EDGE, $p, $seam, $lod> as Kernel
        };
        ($ws:expr, $wt:expr, $p:tt, $seam:tt, $lod:tt) => {
            wrap2!(Kernel; $ws, $wt, k_cube, [], [$p, $seam, $lod])
        };
    }
    let kernel: Kernel = match target {
        Target::Cube if seamless => {
            // ARB_seamless_cube_map: wrap modes are ignored (CLAMP_TO_EDGE for NEAREST).
            match (pot, needs) {
                (true, true) => cube!(EDGE, true, true, true),
                (true, false) => cube!(EDGE, true, true, false),
                (false, true) => cube!(EDGE, false, true, true),
                (false, false) => cube!(EDGE, false, true, false),
            }
        }
        Target::Cube => {
            macro_rules! body {
                ($p:tt) => {
                    if needs {
                        cube!(ws, wt, $p, false, true)
                    } else {
                        cube!(ws, wt, $p, false, false)
                    }
                };
            }
            pot!(pot, body)
        }
        _ if !needs => {
            if mag_lin {
                k_fixed::<true>
            } else {
                k_fixed::<false>
            }
        }
        _ => {
            macro_rules! body {
                ($p:tt) => {
                    if d2 {
                        wrap2!(Kernel; ws, wt, k_lod, [], [$p, true])
                    } else {
                        wrap2!(Kernel; ws, EDGE, k_lod, [], [$p, false])
                    }
                };
            }
            pot!(pot, body)
        }
    };
    (kernel, near, lin)
}
