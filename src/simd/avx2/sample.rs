//! AVX2 level functions for the case of the SSE2 kernel (simd/sse2/sample.rs: 2D, border
//! 0, REPEAT on both axes or CLAMP_TO_EDGE on both) and NEAREST for the same wraps: eight
//! fragments per step, texels by vpgatherdd, the scalar path's operations lane for lane, so
//! the same bits (tests in simd/sample_tests.rs). Reached only through [`bilinear`] and
//! [`nearest`], which take the Avx2 token.

// Kernels index several parallel per-fragment arrays by one index.
#![allow(clippy::needless_range_loop)]

use crate::simd::Avx2;
use crate::texture::sample::{LevelFn, Lvl, TexCoords, CHUNK};
use std::arch::x86_64::*;

/// The AVX2 bilinear level function: `rep` REPEAT (`npot`: not a power of two), else
/// CLAMP_TO_EDGE.
pub(crate) fn bilinear(_: Avx2, rep: bool, npot: bool) -> LevelFn {
    match (rep, npot) {
        (true, false) => level_bilinear_avx2::<true, false>,
        (true, true) => level_bilinear_avx2::<true, true>,
        _ => level_bilinear_avx2::<false, false>,
    }
}

/// The AVX2 NEAREST level function, wraps as [`bilinear`].
pub(crate) fn nearest(_: Avx2, rep: bool, npot: bool) -> LevelFn {
    match (rep, npot) {
        (true, false) => level_nearest_avx2::<true, false>,
        (true, true) => level_nearest_avx2::<true, true>,
        _ => level_nearest_avx2::<false, false>,
    }
}

/// [`level_bilinear`] for CPUs with AVX2: the same operations eight lanes wide, so the
/// same results (test `simd_matches_scalar` runs both). Reached only through [`bilinear`].
///
/// The last partial step of eight runs in SIMD too: lanes n.. of the chunk hold whatever
/// coordinates are there (every index is clamped into the image, so any value is safe) and
/// their results, written to `out[n..]`, are never read.
fn level_bilinear_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n8 = ((n + 7) & !7).min(CHUNK);
    // A row of an axis-aligned quad (2D drawing, sprites, text, the fill benchmark) has one
    // t for the whole chunk: its rows and weight are then computed once. Lanes n..n8 are
    // never read, so they may take that t too.
    // SAFETY: reached only through `bilinear` / `nearest`, which take the Avx2 token.
    unsafe {
        if n > 0 && one_t_avx2(c, n.min(CHUNK)) {
            body_avx2::<REP, NPOT, true>(l, c, n8, out)
        } else {
            body_avx2::<REP, NPOT, false>(l, c, n8, out)
        }
    };
}

#[target_feature(enable = "avx2")]
fn axis8<const REP: bool, const NPOT: bool>(s: __m256, n: i32, nf: f32) -> (__m256i, __m256i, __m256i) {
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
fn rep8(i: __m256i, n: i32) -> __m256i {
    let nv = _mm256_set1_epi32(n);
    let i = _mm256_add_epi32(i, _mm256_and_si256(nv, _mm256_cmpgt_epi32(_mm256_setzero_si256(), i)));
    _mm256_sub_epi32(i, _mm256_and_si256(nv, _mm256_cmpgt_epi32(i, _mm256_set1_epi32(n - 1))))
}

#[target_feature(enable = "avx2")]
fn spread_w8(w: __m256i) -> (__m256i, __m256i) {
    let p = _mm256_packs_epi32(w, w);
    let p = _mm256_unpacklo_epi16(p, p);
    (_mm256_unpacklo_epi32(p, p), _mm256_unpackhi_epi32(p, p))
}

/// (a·(256 − w) + b·w + 128) >> 8 per 16-bit lane (a, b ≤ 255, w ≤ 255) as
/// (256·a + (b − a)·w + 128) >> 8 with one multiply: the sum is the same integer, in
/// [128, 65408], so computing it modulo 2^16 (mullo's low half of the signed product)
/// loses nothing and the logical shift gives the same bits (test `lerp_one_multiply`).
#[target_feature(enable = "avx2")]
fn lerp16x(a: __m256i, b: __m256i, w: __m256i) -> __m256i {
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
fn window8(j0: __m256i, j1: __m256i, i0: __m256i, i1: __m256i, origin: i64, stride: i64, len: usize) -> Option<(usize, usize, __m256i)> {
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
fn hmin8(v: __m256i) -> i32 {
    let m = _mm256_min_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
    let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
    _mm256_cvtsi256_si32(m)
}

/// The largest of eight lanes.
#[target_feature(enable = "avx2")]
fn hmax8(v: __m256i) -> i32 {
    let m = _mm256_max_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
    let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
    _mm256_cvtsi256_si32(m)
}


/// Whether t of fragments 0..n all have fragment 0's bits.
#[target_feature(enable = "avx2")]
fn one_t_avx2(c: &TexCoords, n: usize) -> bool {
    let t0 = c.t[0].to_bits();
    let first = _mm256_set1_epi32(t0 as i32);
    let mut acc = _mm256_set1_epi32(-1);
    let n8 = n & !7;
    let mut q = 0;
    while q < n8 {
        // SAFETY: 32 bytes from a slice of eight f32.
        let v = unsafe { _mm256_loadu_si256(c.t[q..q + 8].as_ptr() as *const __m256i) };
        acc = _mm256_and_si256(acc, _mm256_cmpeq_epi32(v, first));
        q += 8;
    }
    _mm256_movemask_epi8(acc) == -1 && c.t[n8..n].iter().all(|v| v.to_bits() == t0)
}

/// `ONE_T`: every fragment of the chunk has the t of fragment 0.
#[target_feature(enable = "avx2")]
fn body_avx2<const REP: bool, const NPOT: bool, const ONE_T: bool>(l: &Lvl, c: &TexCoords, n8: usize, out: &mut [u32; CHUNK]) {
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
        // SAFETY: 32 bytes from a slice of eight f32.
        let s = unsafe { _mm256_loadu_ps(c.s[q..q + 8].as_ptr()) };
        let (i0, i1, ws) = axis8::<REP, NPOT>(s, l.w, l.wf);
        let ((j0, j1, _), (wtl, wth)) = if ONE_T {
            (row_t, row_w)
        } else {
            // SAFETY: 32 bytes from a slice of eight f32.
            let t = axis8::<REP, NPOT>(unsafe { _mm256_loadu_ps(c.t[q..q + 8].as_ptr()) }, l.h, l.hf);
            (t, spread_w8(t.2))
        };
        let g = |r: __m256i, i: __m256i| {
            let idx = _mm256_min_epi32(_mm256_max_epi32(_mm256_add_epi32(r, i), zero), last);
            // SAFETY: every index is clamped into tex just above (0 ≤ idx ≤ len − 1).
            unsafe { _mm256_i32gather_epi32::<4>(base, idx) }
        };
        let rows_same = ONE_T || (same8(j0) && same8(j1));
        let window = if rows_same { window8(j0, j1, i0, i1, l.origin as i64, l.stride as i64, tex.len()) } else { None };
        let (t00, t10, t01, t11) = match window {
            // The eight fragments read one row pair and at most eight neighbouring columns
            // (a magnified or axis-aligned span): load those texels once and pick each
            // fragment's with a permute instead of four gathers — the same texels.
            Some((a0, a1, lo)) => {
                // SAFETY: `window8` checked a0 + 8 and a1 + 8 ≤ tex.len().
                let (row0, row1) = unsafe { (_mm256_loadu_si256(tex.as_ptr().add(a0) as *const __m256i), _mm256_loadu_si256(tex.as_ptr().add(a1) as *const __m256i)) };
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
        // SAFETY: 32 bytes into a slice of eight u32.
        unsafe { _mm256_storeu_si256(out[q..q + 8].as_mut_ptr() as *mut __m256i, _mm256_packus_epi16(rl, rh)) };
        q += 8;
    }
}

/// Whether all eight lanes equal lane 0.
#[target_feature(enable = "avx2")]
fn same8(v: __m256i) -> bool {
    let first = _mm256_permutevar8x32_epi32(v, _mm256_setzero_si256());
    _mm256_movemask_epi8(_mm256_cmpeq_epi32(v, first)) == -1
}

/// NEAREST for 2D, border 0, REPEAT (power of two) or CLAMP_TO_EDGE on both axes, eight
/// per step with AVX2 (the scalar `nearest`'s operations: frac, ×n, truncate, mask/clamp).
/// As [`level_bilinear_avx2`], the last partial step of eight in SIMD too.
fn level_nearest_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n8 = ((n + 7) & !7).min(CHUNK);
    // SAFETY: reached only through `bilinear` / `nearest`, which take the Avx2 token.
    unsafe { near_avx2::<REP, NPOT>(l, c, n8, out) };
}

#[target_feature(enable = "avx2")]
fn near_axis8<const REP: bool, const NPOT: bool>(s: __m256, n: i32, nf: f32) -> __m256i {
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
fn near_avx2<const REP: bool, const NPOT: bool>(l: &Lvl, c: &TexCoords, n8: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    if tex.is_empty() {
        return;
    }
    let base = tex.as_ptr() as *const i32;
    let last = _mm256_set1_epi32(tex.len() as i32 - 1);
    let (stride, origin) = (_mm256_set1_epi32(l.stride as i32), _mm256_set1_epi32(l.origin as i32));
    let mut q = 0;
    while q < n8 {
        // SAFETY: 32 bytes from each of two slices of eight f32.
        let (s, t) = unsafe { (_mm256_loadu_ps(c.s[q..q + 8].as_ptr()), _mm256_loadu_ps(c.t[q..q + 8].as_ptr())) };
        let i = near_axis8::<REP, NPOT>(s, l.w, l.wf);
        let j = near_axis8::<REP, NPOT>(t, l.h, l.hf);
        let idx = _mm256_add_epi32(_mm256_add_epi32(origin, _mm256_mullo_epi32(j, stride)), i);
        let idx = _mm256_min_epi32(_mm256_max_epi32(idx, _mm256_setzero_si256()), last);
        // SAFETY: the indices are clamped into tex just above; 32 bytes into a slice of eight u32.
        unsafe { _mm256_storeu_si256(out[q..q + 8].as_mut_ptr() as *mut __m256i, _mm256_i32gather_epi32::<4>(base, idx)) };
        q += 8;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one-multiply lerp equals the two-multiply formula, sixteen lanes.
    #[test]
    fn lerp_one_multiply_eight_pixels() {
        let reference = |a: u16, b: u16, w: u16| ((a as u32 * (256 - w as u32) + b as u32 * w as u32 + 128) >> 8) as u16;
        if crate::simd::isa().avx2().is_none() {
            return println!("SKIPPED: no AVX2 on this CPU");
        }
        {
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
        if crate::simd::isa().avx2().is_none() {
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

}
