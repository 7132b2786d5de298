//! SSE2 kernel for the common case: 2D, LINEAR for both filters (no λ), border 0, wrap
//! REPEAT on a power-of-two texture or CLAMP_TO_EDGE on both axes. Four fragments per step:
//! coordinates, wrap, 8.8 fixed-point weights in SSE registers; the 16 texel loads are
//! scalar (SSE2 has no gather); the three lerps run on 16-bit lanes (two pixels × four
//! channels per register). The arithmetic is the scalar path's (`linear` in sample.rs)
//! operation for operation — same float ops, cvtps2dq = round-half-even like `fixed8`,
//! same lerp formula — so results are bit-identical (test `simd_matches_scalar`). An AVX2
//! variant (eight per step, vpgatherdd loads) is chosen at run time when the CPU has it.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use super::*;
use std::arch::x86_64::*;

/// `REP`: REPEAT (power of two) on S and T; otherwise CLAMP_TO_EDGE on both. A [`LevelFn`].
pub(super) fn level_bilinear<const REP: bool>(l: &Lvl, bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n4 = n & !3;
    // SAFETY: SSE2 is part of the x86_64 baseline; the body only reads in-bounds memory.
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
#[inline(always)]
unsafe fn axis<const REP: bool>(s: __m128, n: i32, nf: f32) -> (__m128i, __m128i, __m128i) {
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
#[inline(always)]
unsafe fn spread_w(w: __m128i) -> (__m128i, __m128i) {
    let p = _mm_packs_epi32(w, w);
    let p = _mm_unpacklo_epi16(p, p);
    (_mm_unpacklo_epi32(p, p), _mm_unpackhi_epi32(p, p))
}

/// [`lerp16x`] four pixels wide: one multiply, the same bits.
#[inline(always)]
unsafe fn lerp16(a: __m128i, b: __m128i, w: __m128i) -> __m128i {
    let d = _mm_mullo_epi16(_mm_sub_epi16(b, a), w);
    let r = _mm_add_epi16(_mm_add_epi16(_mm_slli_epi16(a, 8), d), _mm_set1_epi16(128));
    _mm_srli_epi16(r, 8)
}

#[inline(always)]
unsafe fn store(v: __m128i) -> [i32; 4] {
    let mut a = [0i32; 4];
    _mm_storeu_si128(a.as_mut_ptr() as *mut __m128i, v);
    a
}

unsafe fn body<const REP: bool>(l: &Lvl, c: &TexCoords, n4: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    let z = _mm_setzero_si128();
    let mut q = 0;
    while q < n4 {
        let s = _mm_loadu_ps(c.s[q..q + 4].as_ptr());
        let t = _mm_loadu_ps(c.t[q..q + 4].as_ptr());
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
        let ld = |k: usize| _mm_loadu_si128(tx[k].as_ptr() as *const __m128i);
        let (t00, t10, t01, t11) = (ld(0), ld(1), ld(2), ld(3));
        let (wsl, wsh) = spread_w(ws);
        let (wtl, wth) = spread_w(wt);
        let lo = |v| _mm_unpacklo_epi8(v, z);
        let hi = |v| _mm_unpackhi_epi8(v, z);
        let rl = lerp16(lerp16(lo(t00), lo(t10), wsl), lerp16(lo(t01), lo(t11), wsl), wtl);
        let rh = lerp16(lerp16(hi(t00), hi(t10), wsh), lerp16(hi(t01), hi(t11), wsh), wth);
        _mm_storeu_si128(out[q..q + 4].as_mut_ptr() as *mut __m128i, _mm_packus_epi16(rl, rh));
        q += 4;
    }
}

// ---- AVX2: eight fragments per step, texels by vpgatherdd ----

/// Whether the AVX2 level function may be chosen (checked once per Sampler::new).
pub(super) fn have_avx2() -> bool {
    crate::cpu::avx2()
}

/// [`level_bilinear`] for CPUs with AVX2: the same operations eight lanes wide, so the
/// same results (test `simd_matches_scalar` runs both). Selected only when [`have_avx2`].
///
/// The last partial step of eight runs in SIMD too: lanes n.. of the chunk hold whatever
/// coordinates are there (every index is clamped into the image, so any value is safe) and
/// their results, written to `out[n..]`, are never read.
pub(super) fn level_bilinear_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n8 = ((n + 7) & !7).min(CHUNK);
    // A row of an axis-aligned quad (2D drawing, sprites, text, the fill benchmark) has one
    // t for the whole chunk: its rows and weight are then computed once. Lanes n..n8 are
    // never read, so they may take that t too.
    // SAFETY: chosen only after `cpu::avx2` (sample_kernels.rs).
    unsafe {
        if n > 0 && one_t_avx2(c, n.min(CHUNK)) {
            body_avx2::<REP, NPOT, true>(l, c, n8, out)
        } else {
            body_avx2::<REP, NPOT, false>(l, c, n8, out)
        }
    };
}

#[target_feature(enable = "avx2")]
unsafe fn axis8<const REP: bool, const NPOT: bool>(s: __m256, n: i32, nf: f32) -> (__m256i, __m256i, __m256i) {
    let nfv = _mm256_set1_ps(nf);
    let u = if REP {
        let abs = _mm256_and_ps(s, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFF_FFFF)));
        let ok = _mm256_cmp_ps::<_CMP_LT_OQ>(abs, _mm256_set1_ps(8_388_608.0));
        let t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(s));
        let t = _mm256_sub_ps(t, _mm256_and_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(t, s), _mm256_set1_ps(1.0)));
        _mm256_mul_ps(_mm256_and_ps(_mm256_sub_ps(s, t), ok), nfv)
    } else {
        _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(s, nfv), _mm256_set1_ps(0.5)), _mm256_set1_ps(nf - 0.5))
    };
    let v = _mm256_sub_epi32(_mm256_cvtps_epi32(_mm256_mul_ps(u, _mm256_set1_ps(256.0))), _mm256_set1_epi32(128));
    let i0 = _mm256_srai_epi32::<8>(v);
    let w = _mm256_and_si256(v, _mm256_set1_epi32(255));
    if REP && NPOT {
        let i1 = _mm256_add_epi32(i0, _mm256_set1_epi32(1));
        (rep8(i0, n), rep8(i1, n), w)
    } else if REP {
        let m = _mm256_set1_epi32(n - 1);
        (_mm256_and_si256(i0, m), _mm256_and_si256(_mm256_add_epi32(i0, _mm256_set1_epi32(1)), m), w)
    } else {
        (i0, _mm256_min_epi32(_mm256_add_epi32(i0, _mm256_set1_epi32(1)), _mm256_set1_epi32(n - 1)), w)
    }
}

/// `rep::<false>` eight wide: i < 0 → i + n, then i ≥ n → i − n.
#[target_feature(enable = "avx2")]
unsafe fn rep8(i: __m256i, n: i32) -> __m256i {
    let nv = _mm256_set1_epi32(n);
    let i = _mm256_add_epi32(i, _mm256_and_si256(nv, _mm256_cmpgt_epi32(_mm256_setzero_si256(), i)));
    _mm256_sub_epi32(i, _mm256_and_si256(nv, _mm256_cmpgt_epi32(i, _mm256_set1_epi32(n - 1))))
}

#[target_feature(enable = "avx2")]
unsafe fn spread_w8(w: __m256i) -> (__m256i, __m256i) {
    let p = _mm256_packs_epi32(w, w);
    let p = _mm256_unpacklo_epi16(p, p);
    (_mm256_unpacklo_epi32(p, p), _mm256_unpackhi_epi32(p, p))
}

/// (a·(256 − w) + b·w + 128) >> 8 per 16-bit lane (a, b ≤ 255, w ≤ 255) as
/// (256·a + (b − a)·w + 128) >> 8 with one multiply: the sum is the same integer, in
/// [128, 65408], so computing it modulo 2^16 (mullo's low half of the signed product)
/// loses nothing and the logical shift gives the same bits (test `lerp_one_multiply`).
#[target_feature(enable = "avx2")]
unsafe fn lerp16x(a: __m256i, b: __m256i, w: __m256i) -> __m256i {
    let d = _mm256_mullo_epi16(_mm256_sub_epi16(b, a), w);
    let r = _mm256_add_epi16(_mm256_add_epi16(_mm256_slli_epi16::<8>(a), d), _mm256_set1_epi16(128));
    _mm256_srli_epi16::<8>(r)
}

/// Given that all eight fragments use the same two texel rows (`j0`, `j1` equal across
/// lanes, rows starting at origin + j·stride): when their columns i0, i1 lie in a window of
/// eight starting at the smallest i0 (no wrap between them), the texel indices of that
/// window in both rows and the window's first column; None otherwise (or if a window would
/// reach past the image's storage).
#[target_feature(enable = "avx2")]
unsafe fn window8(j0: __m256i, j1: __m256i, i0: __m256i, i1: __m256i, origin: i64, stride: i64, len: usize) -> Option<(usize, usize, __m256i)> {
    let lo = hmin8(_mm256_min_epi32(i0, i1));
    let hi = hmax8(_mm256_max_epi32(i0, i1));
    if lo < 0 || hi - lo >= 8 {
        return None;
    }
    let row = |j: __m256i| origin + _mm256_cvtsi256_si32(j) as i64 * stride;
    let (a0, a1) = (row(j0) + lo as i64, row(j1) + lo as i64);
    let ok = |a: i64| a >= 0 && a as usize + 8 <= len;
    (ok(a0) && ok(a1)).then(|| (a0 as usize, a1 as usize, _mm256_set1_epi32(lo)))
}

/// The smallest of eight lanes.
#[target_feature(enable = "avx2")]
unsafe fn hmin8(v: __m256i) -> i32 {
    let m = _mm256_min_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
    let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
    _mm256_cvtsi256_si32(m)
}

/// The largest of eight lanes.
#[target_feature(enable = "avx2")]
unsafe fn hmax8(v: __m256i) -> i32 {
    let m = _mm256_max_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
    _mm256_cvtsi256_si32(m)
}


/// Whether t of fragments 0..n all have fragment 0's bits.
#[target_feature(enable = "avx2")]
unsafe fn one_t_avx2(c: &TexCoords, n: usize) -> bool {
    let t0 = c.t[0].to_bits();
    let first = _mm256_set1_epi32(t0 as i32);
    let mut acc = _mm256_set1_epi32(-1);
    let n8 = n & !7;
    let mut q = 0;
    while q < n8 {
        let v = _mm256_loadu_si256(c.t[q..q + 8].as_ptr() as *const __m256i);
        acc = _mm256_and_si256(acc, _mm256_cmpeq_epi32(v, first));
        q += 8;
    }
    _mm256_movemask_epi8(acc) == -1 && c.t[n8..n].iter().all(|v| v.to_bits() == t0)
}

/// `ONE_T`: every fragment of the chunk has the t of fragment 0.
#[target_feature(enable = "avx2")]
unsafe fn body_avx2<const REP: bool, const NPOT: bool, const ONE_T: bool>(l: &Lvl, c: &TexCoords, n8: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    if tex.is_empty() {
        return;
    }
    let base = tex.as_ptr() as *const i32;
    // Clamp every index into the image (they already are; this makes the gather safe by
    // construction).
    let last = _mm256_set1_epi32(tex.len() as i32 - 1);
    let zero = _mm256_setzero_si256();
    let (stride, origin) = (_mm256_set1_epi32(l.stride as i32), _mm256_set1_epi32(l.origin as i32));
    let row_t = axis8::<REP, NPOT>(_mm256_set1_ps(c.t[0]), l.h, l.hf);
    let row_w = spread_w8(row_t.2);
    let mut q = 0;
    while q < n8 {
        let s = _mm256_loadu_ps(c.s[q..q + 8].as_ptr());
        let (i0, i1, ws) = axis8::<REP, NPOT>(s, l.w, l.wf);
        let ((j0, j1, _), (wtl, wth)) = if ONE_T {
            (row_t, row_w)
        } else {
            let t = axis8::<REP, NPOT>(_mm256_loadu_ps(c.t[q..q + 8].as_ptr()), l.h, l.hf);
            (t, spread_w8(t.2))
        };
        let g = |r: __m256i, i: __m256i| {
            let idx = _mm256_min_epi32(_mm256_max_epi32(_mm256_add_epi32(r, i), zero), last);
            _mm256_i32gather_epi32::<4>(base, idx)
        };
        let rows_same = ONE_T || (same8(j0) && same8(j1));
        let window = if rows_same { window8(j0, j1, i0, i1, l.origin as i64, l.stride as i64, tex.len()) } else { None };
        let (t00, t10, t01, t11) = match window {
            // The eight fragments read one row pair and at most eight neighbouring columns
            // (a magnified or axis-aligned span): load those texels once and pick each
            // fragment's with a permute instead of four gathers — the same texels.
            Some((a0, a1, lo)) => {
                // SAFETY: `window8` checked a0 + 8 and a1 + 8 ≤ tex.len().
                let row0 = _mm256_loadu_si256(tex.as_ptr().add(a0) as *const __m256i);
                let row1 = _mm256_loadu_si256(tex.as_ptr().add(a1) as *const __m256i);
                let (k0, k1) = (_mm256_sub_epi32(i0, lo), _mm256_sub_epi32(i1, lo));
                (
                    _mm256_permutevar8x32_epi32(row0, k0),
                    _mm256_permutevar8x32_epi32(row0, k1),
                    _mm256_permutevar8x32_epi32(row1, k0),
                    _mm256_permutevar8x32_epi32(row1, k1),
                )
            }
            None => {
                let r0 = _mm256_add_epi32(origin, _mm256_mullo_epi32(j0, stride));
                let r1 = _mm256_add_epi32(origin, _mm256_mullo_epi32(j1, stride));
                (g(r0, i0), g(r0, i1), g(r1, i0), g(r1, i1))
            }
        };
        let (wsl, wsh) = spread_w8(ws);
        let lo = |v| _mm256_unpacklo_epi8(v, zero);
        let hi = |v| _mm256_unpackhi_epi8(v, zero);
        let rl = lerp16x(lerp16x(lo(t00), lo(t10), wsl), lerp16x(lo(t01), lo(t11), wsl), wtl);
        let rh = lerp16x(lerp16x(hi(t00), hi(t10), wsh), lerp16x(hi(t01), hi(t11), wsh), wth);
        _mm256_storeu_si256(out[q..q + 8].as_mut_ptr() as *mut __m256i, _mm256_packus_epi16(rl, rh));
        q += 8;
    }
}

/// Whether all eight lanes equal lane 0.
#[target_feature(enable = "avx2")]
unsafe fn same8(v: __m256i) -> bool {
    let first = _mm256_permutevar8x32_epi32(v, _mm256_setzero_si256());
    _mm256_movemask_epi8(_mm256_cmpeq_epi32(v, first)) == -1
}

/// NEAREST for 2D, border 0, REPEAT (power of two) or CLAMP_TO_EDGE on both axes, eight
/// per step with AVX2 (the scalar `nearest`'s operations: frac, ×n, truncate, mask/clamp).
/// As [`level_bilinear_avx2`], the last partial step of eight in SIMD too.
pub(super) fn level_nearest_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n8 = ((n + 7) & !7).min(CHUNK);
    // SAFETY: chosen only after `cpu::avx2` (sample_kernels.rs).
    unsafe { near_avx2::<REP, NPOT>(l, c, n8, out) };
}

#[target_feature(enable = "avx2")]
unsafe fn near_axis8<const REP: bool, const NPOT: bool>(s: __m256, n: i32, nf: f32) -> __m256i {
    let nfv = _mm256_set1_ps(nf);
    if REP {
        let abs = _mm256_and_ps(s, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFF_FFFF)));
        let ok = _mm256_cmp_ps::<_CMP_LT_OQ>(abs, _mm256_set1_ps(8_388_608.0));
        let t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(s));
        let t = _mm256_sub_ps(t, _mm256_and_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(t, s), _mm256_set1_ps(1.0)));
        let u = _mm256_mul_ps(_mm256_and_ps(_mm256_sub_ps(s, t), ok), nfv);
        if NPOT {
            rep8(_mm256_cvttps_epi32(u), n)
        } else {
            _mm256_and_si256(_mm256_cvttps_epi32(u), _mm256_set1_epi32(n - 1))
        }
    } else {
        let u = _mm256_min_ps(_mm256_max_ps(_mm256_mul_ps(s, nfv), _mm256_setzero_ps()), _mm256_set1_ps(nf - 1.0));
        _mm256_cvttps_epi32(u)
    }
}

#[target_feature(enable = "avx2")]
unsafe fn near_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, c: &TexCoords, n8: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    if tex.is_empty() {
        return;
    }
    let base = tex.as_ptr() as *const i32;
    let last = _mm256_set1_epi32(tex.len() as i32 - 1);
    let (stride, origin) = (_mm256_set1_epi32(l.stride as i32), _mm256_set1_epi32(l.origin as i32));
    let mut q = 0;
    while q < n8 {
        let i = near_axis8::<REP, NPOT>(_mm256_loadu_ps(c.s[q..q + 8].as_ptr()), l.w, l.wf);
        let j = near_axis8::<REP, NPOT>(_mm256_loadu_ps(c.t[q..q + 8].as_ptr()), l.h, l.hf);
        let idx = _mm256_add_epi32(_mm256_add_epi32(origin, _mm256_mullo_epi32(j, stride)), i);
        let idx = _mm256_min_epi32(_mm256_max_epi32(idx, _mm256_setzero_si256()), last);
        _mm256_storeu_si256(out[q..q + 8].as_mut_ptr() as *mut __m256i, _mm256_i32gather_epi32::<4>(base, idx));
        q += 8;
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::level;
    use super::*;
    use crate::texture::Params;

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
        if have_avx2() {
            for w in [0u16, 1, 127, 128, 200, 255] {
                let a: [u16; 16] = std::array::from_fn(|k| (k as u16 * 17) % 256);
                let b: [u16; 16] = std::array::from_fn(|k| 255 - (k as u16 * 29) % 256);
                // SAFETY: AVX2 checked.
                let got: [u16; 16] = unsafe {
                    std::mem::transmute(lerp16x(
                        _mm256_loadu_si256(a.as_ptr() as *const __m256i),
                        _mm256_loadu_si256(b.as_ptr() as *const __m256i),
                        _mm256_set1_epi16(w as i16),
                    ))
                };
                for k in 0..16 {
                    assert_eq!(got[k], reference(a[k], b[k], w));
                }
            }
        }
    }

    #[test]
    fn horizontal_min_and_max_of_eight_lanes() {
        if !have_avx2() {
            return println!("SKIPPED: no AVX2 on this CPU");
        }
        let mut s = 0x9E37_79B9u32;
        for _ in 0..10_000 {
            let v: [i32; 8] = std::array::from_fn(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                s as i32 >> (s % 24)
            });
            // SAFETY: AVX2 checked above.
            let (lo, hi) = unsafe {
                let x = _mm256_loadu_si256(v.as_ptr() as *const __m256i);
                (hmin8(x), hmax8(x))
            };
            assert_eq!((lo, hi), (*v.iter().min().unwrap(), *v.iter().max().unwrap()), "{v:?}");
        }
    }

    /// Magnified rows (constant t, s in small steps: the permute window of `window8`), also
    /// across the REPEAT wrap and the image's last row, equal the scalar filter.
    #[test]
    fn window_path_matches_scalar() {
        if !have_avx2() {
            return;
        }
        let mut rnd = super::super::tests::xorshift(0x9e37_79b9_7f4a_7c15u64);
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
                // Even rounds the AVX2 function, odd ones the AVX-512 one where the CPU has it.
                let wide = round % 2 == 1 && super::super::simd512::have_avx512();
                use super::super::simd512::level_bilinear_avx512 as b512;
                match (wrap, pot, wide) {
                    (Wrap::Repeat, true, false) => level_bilinear_avx2::<true, false>(l0, 0, &c, n, &mut got),
                    (Wrap::Repeat, false, false) => level_bilinear_avx2::<true, true>(l0, 0, &c, n, &mut got),
                    (_, _, false) => level_bilinear_avx2::<false, false>(l0, 0, &c, n, &mut got),
                    (Wrap::Repeat, true, true) => b512::<true, false>(l0, 0, &c, n, &mut got),
                    (Wrap::Repeat, false, true) => b512::<true, true>(l0, 0, &c, n, &mut got),
                    (_, _, true) => b512::<false, false>(l0, 0, &c, n, &mut got),
                }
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
        let mut rnd = super::super::tests::xorshift(0x1234_5678_9abc_def0u64);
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
                // Variants: (function, linear?, repeat?, for power-of-two sizes only?).
                let mut fns: Vec<(LevelFn, bool, bool, bool)> = vec![(level_bilinear::<true>, true, true, true), (level_bilinear::<false>, true, false, false)];
                if have_avx2() {
                    fns.extend([
                        (level_bilinear_avx2::<true, false> as LevelFn, true, true, true),
                        (level_bilinear_avx2::<true, true>, true, true, false),
                        (level_bilinear_avx2::<false, false>, true, false, false),
                        (level_nearest_avx2::<true, false>, false, true, true),
                        (level_nearest_avx2::<true, true>, false, true, false),
                        (level_nearest_avx2::<false, false>, false, false, false),
                    ]);
                }
                if super::super::simd512::have_avx512() {
                    use super::super::simd512::level_bilinear_avx512;
                    fns.extend([
                        (level_bilinear_avx512::<true, false> as LevelFn, true, true, true),
                        (level_bilinear_avx512::<true, true>, true, true, false),
                        (level_bilinear_avx512::<false, false>, true, false, false),
                    ]);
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
}
