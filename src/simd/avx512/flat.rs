//! The constant-colour fused path (`stages::fused_flat`) written for AVX-512 by hand.
//!
//! Spans of small triangles are short (13 pixels on average in the antialiasing frames);
//! the compiler's vectorisation of `fused_flat_body` runs them through its 4-wide and
//! scalar remainder loops. Here every 16 pixels, the last partial group included, take one
//! masked step: masked loads never touch memory past the span, masked stores write exactly
//! the pixels that pass.
//!
//! The same arithmetic as `fused_flat_body`, operation for operation, so the same bits:
//! x_c = (x as f32) + ½, z = a·x_c + row (a product and a sum, each rounded: no fused
//! multiply-add), `sat01` as max(z, 0) (NaN → 0, as `f32::max`) then min(·, 1), ×max,
//! round half to even through + 2^23 below 2^23 (`depth_fixed_narrow`), the unsigned compare
//! of LESS or LEQUAL. The path equivalence tests (fragment/tests.rs) run it against the
//! general path.

use super::depth::{lanes, Depth16};
use crate::fragment::stages::{Chunk, FlatPolyFn, FusedFlatFn};
use crate::fragment::{row_part, Consts, CHUNK};
use crate::simd::lanes::Lanes as _;
use crate::simd::Avx512;
use crate::framebuffer::FbView;
use crate::raster::edge::{self, Edge};
use crate::raster::{Plane, Planes};
use crate::state::fragment::CompareFunc;
use std::arch::x86_64::*;

/// The `FusedFlatFn` instance for `func` (LESS, LEQUAL) and quantisation.
pub(crate) fn fused_flat_fn(_: Avx512, func: CompareFunc, quant: bool) -> Option<FusedFlatFn> {
    match (func, quant) {
        (CompareFunc::Less, false) => Some(fused_flat_avx512::<1, false>),
        (CompareFunc::Less, true) => Some(fused_flat_avx512::<1, true>),
        (CompareFunc::Lequal, false) => Some(fused_flat_avx512::<3, false>),
        (CompareFunc::Lequal, true) => Some(fused_flat_avx512::<3, true>),
        _ => None,
    }
}

/// A `stages::FusedFlatFn`: `F` is the compare function's discriminant (1 LESS, 3 LEQUAL),
/// `QUANT` whether the colour is quantised. Reached only through [`fused_flat_fn`], which
/// takes the Avx512 token (the level argument of the stage type is not needed).
#[allow(clippy::too_many_arguments)]
fn fused_flat_avx512<const F: u8, const QUANT: bool>(_: crate::simd::Isa, k: &Consts, p: &Planes, rz: f32, v: u32, c: &mut Chunk, d: &mut [u32], row: &mut [u32]) {
    let maxf = k.depth.map_or(0.0, |d| d.max) as f32;
    let v = if QUANT { k.quant.apply(v) } else { v };
    let n = c.n.min(CHUNK).min(d.len()).min(row.len());
    // SAFETY: reached only through `fused_flat_fn` (the token: the CPU has the features);
    // every access is masked to the first n elements of `d` and `row`.
    unsafe { body::<F>(p.z.a, rz, maxf, v, c.x0, n, d.as_mut_ptr(), row.as_mut_ptr()) }
}

/// Calls of the whole-triangle path (the deferred tests check that it ran).
#[cfg(test)]
pub(crate) static FLAT_POLYS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// The `FlatPolyFn` instance for `func` (LESS, LEQUAL) and quantisation.
pub(crate) fn flat_poly_fn(_: Avx512, func: CompareFunc, quant: bool) -> Option<FlatPolyFn> {
    match (func, quant) {
        (CompareFunc::Less, false) => Some(flat_poly_avx512::<1, false>),
        (CompareFunc::Less, true) => Some(flat_poly_avx512::<1, true>),
        (CompareFunc::Lequal, false) => Some(flat_poly_avx512::<3, false>),
        (CompareFunc::Lequal, true) => Some(flat_poly_avx512::<3, true>),
        _ => None,
    }
}

/// A whole constant-colour triangle (its spans within `bounds` and the band `view`): the
/// row walk of `edge::for_each_span` and the span clipping of `FragmentPath::span`, with
/// [`body`] on each span, all in one function compiled for AVX-512 — no call per span.
/// The same spans, the same x positions and the same arithmetic as the span path (a span
/// longer than a chunk is one call here instead of several; `body` counts x from the span's
/// start either way), so the same pixels.
fn flat_poly_avx512<const F: u8, const QUANT: bool>(k: &Consts, z: &Plane, v: u32, edges: &[Edge; 3], bounds: (i32, i32, i32, i32), view: &mut FbView) {
    #[cfg(test)]
    FLAT_POLYS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    let maxf = k.depth.map_or(0.0, |d| d.max) as f32;
    let v = if QUANT { k.quant.apply(v) } else { v };
    // SAFETY: reached only through `flat_poly_fn`, which takes the Avx512 token.
    unsafe { poly::<F>(z, v, maxf, edges, bounds, view) }
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
unsafe fn poly<const F: u8>(z: &Plane, v: u32, maxf: f32, edges: &[Edge; 3], bounds: (i32, i32, i32, i32), view: &mut FbView) {
    edge::for_each_span(edges, bounds, |y, x0, x1| {
        let Some((x0, d, row)) = view.span_mut(y, x0, x1) else { return };
        let n = d.len();
        let rz = row_part(z, y as f32 + 0.5);
        // SAFETY: the features are enabled here; body touches the first n elements only.
        unsafe { body::<F>(z.a, rz, maxf, v, x0, n, d.as_mut_ptr(), row.as_mut_ptr()) }
    });
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn body<const F: u8>(za: f32, rz: f32, maxf: f32, v: u32, x0: i32, n: usize, d: *mut u32, row: *mut u32) {
    // SAFETY: this function has AVX-512 F/BW/VL, which Depth16's methods need.
    let depth = unsafe { Depth16::new(za, rz, maxf) };
    let colour = _mm512_set1_epi32(v as i32);
    let mut q = 0;
    while q < n {
        let lanes = lanes(n - q);
        // SAFETY: this function has AVX-512 F/BW/VL, which Depth16's methods need.
        let zi = unsafe { depth.at(x0 + q as i32) };
        // SAFETY: masked to the span's lanes: values q .. n of the n at `d` (the contract).
        let old = unsafe { _mm512_maskz_loadu_epi32(lanes, d.add(q) as *const _) };
        // SAFETY: this function has the features (the token of them).
        let pass = lanes & unsafe { super::assume() }.cmp_u::<F>(zi, old);
        // SAFETY: masked to passing lanes of the span, in `d` and in `row` (n values each).
        unsafe { _mm512_mask_storeu_epi32(d.add(q) as *mut _, pass, zi) };
        // SAFETY: as above.
        unsafe { _mm512_mask_storeu_epi32(row.add(q) as *mut _, pass, colour) };
        q += 16;
    }
}
