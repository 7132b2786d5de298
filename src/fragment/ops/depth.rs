//! The depth test (§4.1.6): the fragment's window z in the buffer's fixed point
//! (`convert::depth_fixed`, as llvmpipe rounds it) compared with the stored value by the
//! function of glDepthFunc, the value written where it passes and writes are on
//! (glDepthMask). The stage instances per function and write mask, the level dispatch (the
//! AVX-512 instance of the ≤ 24-bit test is simd/avx512/depth.rs), and the per-fragment form
//! the stencil and general paths use.

use crate::fragment::convert::{depth_fixed, depth_fixed_narrow};
use crate::fragment::stages::ZsFn;
use crate::fragment::stages::{Chunk, Rows};
use crate::fragment::{eval, Consts};
use crate::raster::Planes;
use crate::simd::{multiversion, Isa};
use crate::state::fragment::CompareFunc;

/// Window depth of a fragment in the buffer's fixed point.
#[inline(always)]
pub(crate) fn frag_depth(p: &Planes, r: &Rows, xc: f32, max: f64) -> u32 {
    depth_fixed(eval(&p.z, xc, r.z), max)
}

/// The depth test of one fragment of window depth `z` (fixed point) against `stored`: the
/// rule every path applies (the SIMD instances in simd/ are its lane forms). `alive` false
/// fails it. With `write` (glDepthMask) the stored value becomes z where it passes and is
/// rewritten with itself elsewhere (branch-free; callers pass constants where they can).
#[inline(always)]
pub(crate) fn test_one(f: CompareFunc, write: bool, alive: bool, z: u32, stored: &mut u32) -> bool {
    let old = *stored;
    let pass = alive & f.test(z, old);
    if write {
        *stored = if pass { z } else { old };
    }
    pass
}

/// Depth test for buffers of up to 24 bits (`NARROW`, see [`depth_fixed_narrow`]) or 32.
/// Branch-free: the stored value is rewritten with itself where the test fails. At AVX-512
/// the ≤ 24-bit test is the hand-written one (simd/avx512/depth.rs); otherwise
/// [`depth_body`] at the level given — the same operations, so the same bits.
#[allow(clippy::too_many_arguments)]
pub(crate) fn depth<const F: u8, const WRITE: bool, const NARROW: bool>(isa: Isa, k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], s: &mut [u8], face: usize) -> bool {
    #[cfg(target_arch = "x86_64")]
    if let (true, Some(t)) = (NARROW, isa.avx512()) {
        return crate::simd::avx512::depth::depth_avx512::<F, WRITE>(t, k, p, r, c, d);
    }
    depth_at::<F, WRITE, NARROW>(isa, k, p, r, c, d, s, face)
}

multiversion! {
pub(crate) fn depth_at<const F: u8, const WRITE: bool, const NARROW: bool>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], s: &mut [u8], face: usize) -> bool = depth_body;
}

#[inline(always)]
pub(crate) fn depth_body<const F: u8, const WRITE: bool, const NARROW: bool>(k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32], _s: &mut [u8], _face: usize) -> bool {
    let f = CompareFunc::from_u8(F);
    let max = k.depth.map_or(0.0, |d| d.max);
    let maxf = max as f32;
    let n = c.len();
    let x0 = c.x0;
    let d = &mut d[..n];
    let alive = &mut c.alive[..n];
    let mut any = false;
    for i in 0..n {
        let xc = (x0 + i as i32) as f32 + 0.5;
        let zw = eval(&p.z, xc, r.z);
        let z = if NARROW { depth_fixed_narrow(zw, maxf) } else { depth_fixed(zw, max) };
        let pass = test_one(f, WRITE, alive[i], z, &mut d[i]);
        alive[i] = pass;
        any |= pass;
    }
    any
}

/// The depth stage instance for `func` and the write mask.
pub(crate) fn depth_fn<const NARROW: bool>(func: CompareFunc, write: bool) -> ZsFn {
    match (func, write) {
        (CompareFunc::Never, _) => depth::<0, false, NARROW>,
        (CompareFunc::Less, false) => depth::<1, false, NARROW>,
        (CompareFunc::Less, true) => depth::<1, true, NARROW>,
        (CompareFunc::Equal, false) => depth::<2, false, NARROW>,
        (CompareFunc::Equal, true) => depth::<2, true, NARROW>,
        (CompareFunc::Lequal, false) => depth::<3, false, NARROW>,
        (CompareFunc::Lequal, true) => depth::<3, true, NARROW>,
        (CompareFunc::Greater, false) => depth::<4, false, NARROW>,
        (CompareFunc::Greater, true) => depth::<4, true, NARROW>,
        (CompareFunc::Notequal, false) => depth::<5, false, NARROW>,
        (CompareFunc::Notequal, true) => depth::<5, true, NARROW>,
        (CompareFunc::Gequal, false) => depth::<6, false, NARROW>,
        (CompareFunc::Gequal, true) => depth::<6, true, NARROW>,
        (CompareFunc::Always, false) => depth::<7, false, NARROW>,
        (CompareFunc::Always, true) => depth::<7, true, NARROW>,
    }
}
