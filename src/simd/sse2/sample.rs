//! SSE2 kernel for the common case: 2D, LINEAR for both filters (no λ), border 0, wrap
//! REPEAT on a power-of-two texture or CLAMP_TO_EDGE on both axes. Four fragments per step:
//! coordinates, wrap, 8.8 fixed-point weights in SSE registers; the 16 texel loads are
//! scalar (SSE2 has no gather); the three lerps run on 16-bit lanes (two pixels × four
//! channels per register). The arithmetic is the scalar path's (`linear` in sample.rs)
//! operation for operation — same float ops, cvtps2dq = round-half-even like `fixed8`,
//! same lerp formula — so results are bit-identical (test `simd_matches_scalar` in
//! simd/sample_tests.rs). The AVX2 level (simd/avx2/sample.rs) runs eight per step.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use crate::simd::Sse2;
use crate::texture::sample::{linear, LevelFn, Lvl, TexCoords, CHUNK, EDGE, REPEAT};
use std::arch::x86_64::*;

/// The SSE2 bilinear level function (`rep`: REPEAT on a power of two, else CLAMP_TO_EDGE).
pub(crate) fn bilinear(_: Sse2, rep: bool) -> LevelFn {
    if rep {
        level_bilinear::<true>
    } else {
        level_bilinear::<false>
    }
}

/// `REP`: REPEAT (power of two) on S and T; otherwise CLAMP_TO_EDGE on both. A [`LevelFn`].
fn level_bilinear<const REP: bool>(l: &Lvl, bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n4 = n & !3;
    // SAFETY: reached only through `bilinear`, which takes the Sse2 token (SSE2 is part of
    // the x86_64 baseline anyway).
    unsafe { body::<REP>(l, c, n4, out) };
    for i in n4..n {
        out[i] = if REP {
            linear::<REPEAT, REPEAT, true, true>(l, bc, c.s[i], c.t[i])
        } else {
            linear::<EDGE, EDGE, true, true>(l, bc, c.s[i], c.t[i])
        };
    }
}

/// (i0, i1, weight) for four coordinates along an axis of `n` texels.
#[inline]
#[target_feature(enable = "sse2")]
fn axis<const REP: bool>(s: __m128, n: i32, nf: f32) -> (__m128i, __m128i, __m128i) {
    let nfv = _mm_set1_ps(nf);
    let u = if REP {
        // frac(s): ⌊s⌋ via truncation and a correction; |s| ≥ 2^23 (integers), ±Inf and NaN → 0.
        let abs = _mm_and_ps(s, _mm_castsi128_ps(_mm_set1_epi32(0x7FFF_FFFF)));
        let ok = _mm_cmplt_ps(abs, _mm_set1_ps(8_388_608.0));
        let t = _mm_cvtepi32_ps(_mm_cvttps_epi32(s));
        let t = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, s), _mm_set1_ps(1.0)));
        _mm_mul_ps(_mm_and_ps(_mm_sub_ps(s, t), ok), nfv)
    } else {
        // max first: maxps returns its second operand for NaN, as f32::max drops NaN.
        _mm_min_ps(_mm_max_ps(_mm_mul_ps(s, nfv), _mm_set1_ps(0.5)), _mm_set1_ps(nf - 0.5))
    };
    let v = _mm_sub_epi32(_mm_cvtps_epi32(_mm_mul_ps(u, _mm_set1_ps(256.0))), _mm_set1_epi32(128));
    let i0 = _mm_srai_epi32(v, 8);
    let w = _mm_and_si128(v, _mm_set1_epi32(255));
    if REP {
        let m = _mm_set1_epi32(n - 1);
        (_mm_and_si128(i0, m), _mm_and_si128(_mm_add_epi32(i0, _mm_set1_epi32(1)), m), w)
    } else {
        // i1 = i0 + 1 where i0 < n − 1 (cmplt gives −1 there).
        let i1 = _mm_sub_epi32(i0, _mm_cmplt_epi32(i0, _mm_set1_epi32(n - 1)));
        (i0, i1, w)
    }
}

/// Per-pixel weights [w0 ×4, w1 ×4] and [w2 ×4, w3 ×4] as 16-bit lanes.
#[inline]
#[target_feature(enable = "sse2")]
fn spread_w(w: __m128i) -> (__m128i, __m128i) {
    let p = _mm_packs_epi32(w, w);
    let p = _mm_unpacklo_epi16(p, p);
    (_mm_unpacklo_epi32(p, p), _mm_unpackhi_epi32(p, p))
}

/// [`lerp16x`] four pixels wide: one multiply, the same bits.
#[inline]
#[target_feature(enable = "sse2")]
fn lerp16(a: __m128i, b: __m128i, w: __m128i) -> __m128i {
    let d = _mm_mullo_epi16(_mm_sub_epi16(b, a), w);
    let r = _mm_add_epi16(_mm_add_epi16(_mm_slli_epi16(a, 8), d), _mm_set1_epi16(128));
    _mm_srli_epi16(r, 8)
}

#[inline]
#[target_feature(enable = "sse2")]
fn store(v: __m128i) -> [i32; 4] {
    let mut a = [0i32; 4];
    // SAFETY: 16 bytes into the 16 of `a` (unaligned store).
    unsafe { _mm_storeu_si128(a.as_mut_ptr() as *mut __m128i, v) };
    a
}

/// Fragments 0..n4 (a multiple of four, at most CHUNK) four at a time; the loads and stores
/// are of slices of exactly four values.
#[target_feature(enable = "sse2")]
fn body<const REP: bool>(l: &Lvl, c: &TexCoords, n4: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    let z = _mm_setzero_si128();
    let mut q = 0;
    while q < n4 {
        // SAFETY: 16 bytes from slices of four f32 (unaligned loads).
        let (s, t) = unsafe { (_mm_loadu_ps(c.s[q..q + 4].as_ptr()), _mm_loadu_ps(c.t[q..q + 4].as_ptr())) };
        let (i0, i1, ws) = axis::<REP>(s, l.w, l.wf);
        let (j0, j1, wt) = axis::<REP>(t, l.h, l.hf);
        let (i0, i1, j0, j1) = (store(i0), store(i1), store(j0), store(j1));
        let mut tx = [[0u32; 4]; 4];
        for p in 0..4 {
            let r0 = l.origin + j0[p] as isize * l.stride;
            let r1 = l.origin + j1[p] as isize * l.stride;
            let g = |idx: isize| tex.get(idx as usize).copied().unwrap_or(0);
            tx[0][p] = g(r0 + i0[p] as isize);
            tx[1][p] = g(r0 + i1[p] as isize);
            tx[2][p] = g(r1 + i0[p] as isize);
            tx[3][p] = g(r1 + i1[p] as isize);
        }
        // SAFETY: 16 bytes from each row of four u32 of `tx`.
        let ld = |k: usize| unsafe { _mm_loadu_si128(tx[k].as_ptr() as *const __m128i) };
        let (t00, t10, t01, t11) = (ld(0), ld(1), ld(2), ld(3));
        let (wsl, wsh) = spread_w(ws);
        let (wtl, wth) = spread_w(wt);
        let lo = |v| _mm_unpacklo_epi8(v, z);
        let hi = |v| _mm_unpackhi_epi8(v, z);
        let rl = lerp16(lerp16(lo(t00), lo(t10), wsl), lerp16(lo(t01), lo(t11), wsl), wtl);
        let rh = lerp16(lerp16(hi(t00), hi(t10), wsh), lerp16(hi(t01), hi(t11), wsh), wth);
        // SAFETY: 16 bytes into a slice of four u32.
        unsafe { _mm_storeu_si128(out[q..q + 4].as_mut_ptr() as *mut __m128i, _mm_packus_epi16(rl, rh)) };
        q += 4;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-multiply lerp equals the two-multiply formula for every a, b, w.
    #[test]
    fn lerp_one_multiply() {
        let reference = |a: u16, b: u16, w: u16| ((a as u32 * (256 - w as u32) + b as u32 * w as u32 + 128) >> 8) as u16;
        for w in 0..256u16 {
            for a in 0..256u16 {
                let av = [a; 8];
                let bs: [u16; 256] = std::array::from_fn(|b| b as u16);
                for chunk in bs.chunks(8) {
                    // SAFETY: SSE2 is baseline on x86_64.
                    let got: [u16; 8] = unsafe {
                        let r = lerp16(
                            _mm_loadu_si128(av.as_ptr() as *const __m128i),
                            _mm_loadu_si128(chunk.as_ptr() as *const __m128i),
                            _mm_set1_epi16(w as i16),
                        );
                        std::mem::transmute(r)
                    };
                    for k in 0..8 {
                        assert_eq!(got[k], reference(a, chunk[k], w), "a {a} b {} w {w}", chunk[k]);
                    }
                }
            }
        }
    }
}
