//! AVX-512 (F + BW) bilinear for the same case as `simd::level_bilinear_avx2` (2D, LINEAR,
//! border 0, REPEAT or CLAMP_TO_EDGE on both axes): sixteen fragments per step, the AVX2
//! operations lane for lane (the same float ops, cvtps2dq round-half-even, the one-multiply
//! lerp on 16-bit lanes, packs and unpacks per 128-bit lane as there), so the same bits
//! (tests `simd_matches_scalar` and `window_path_matches_scalar` in sample_simd.rs run it
//! against the scalar filter).
//! A row of sixteen fragments that reads one row pair within sixteen neighbouring columns
//! loads those texels once and permutes; otherwise four gathers. Chosen at run time when the
//! CPU has AVX-512F/BW and GLEMU_NO_AVX512 is unset.

use super::*;
use std::arch::x86_64::*;

/// Whether the AVX-512 level function may be chosen (checked once per Sampler::new).
pub(super) fn have_avx512() -> bool {
    std::arch::is_x86_feature_detected!("avx512f") && std::arch::is_x86_feature_detected!("avx512bw") && std::env::var_os("GLEMU_NO_AVX512").is_none()
}

/// A [`LevelFn`]; `REP`: REPEAT (`NPOT`: not a power of two), else CLAMP_TO_EDGE.
pub(super) fn level_bilinear_avx512<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n16 = ((n + 15) & !15).min(CHUNK);
    // SAFETY: chosen only after `have_avx512` (sample_kernels.rs). Lanes n..n16 hold whatever
    // coordinates are there; every index is clamped into the image, and their results,
    // written to out[n..], are never read.
    unsafe {
        if n > 0 && one_t(c, n.min(CHUNK)) {
            body::<REP, NPOT, true>(l, c, n16, out)
        } else {
            body::<REP, NPOT, false>(l, c, n16, out)
        }
    }
}

#[target_feature(enable = "avx512f")]
unsafe fn one_t(c: &TexCoords, n: usize) -> bool {
    let t0 = c.t[0].to_bits();
    let first = _mm512_set1_epi32(t0 as i32);
    let n16 = n & !15;
    let mut all: u16 = 0xFFFF;
    let mut q = 0;
    while q < n16 {
        let v = _mm512_loadu_si512(c.t[q..q + 16].as_ptr() as *const _);
        all &= _mm512_cmpeq_epi32_mask(v, first);
        q += 16;
    }
    all == 0xFFFF && c.t[n16..n].iter().all(|v| v.to_bits() == t0)
}

#[target_feature(enable = "avx512f")]
unsafe fn axis16<const REP: bool, const NPOT: bool>(s: __m512, n: i32, nf: f32) -> (__m512i, __m512i, __m512i) {
    let nfv = _mm512_set1_ps(nf);
    let u = if REP {
        let abs = _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(s), _mm512_set1_epi32(0x7FFF_FFFF)));
        let ok = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(abs, _mm512_set1_ps(8_388_608.0));
        let t = _mm512_cvtepi32_ps(_mm512_cvttps_epi32(s));
        let t = _mm512_mask_sub_ps(t, _mm512_cmp_ps_mask::<_CMP_GT_OQ>(t, s), t, _mm512_set1_ps(1.0));
        _mm512_mul_ps(_mm512_maskz_mov_ps(ok, _mm512_sub_ps(s, t)), nfv)
    } else {
        _mm512_min_ps(_mm512_max_ps(_mm512_mul_ps(s, nfv), _mm512_set1_ps(0.5)), _mm512_set1_ps(nf - 0.5))
    };
    let v = _mm512_sub_epi32(_mm512_cvtps_epi32(_mm512_mul_ps(u, _mm512_set1_ps(256.0))), _mm512_set1_epi32(128));
    let i0 = _mm512_srai_epi32::<8>(v);
    let w = _mm512_and_si512(v, _mm512_set1_epi32(255));
    let one = _mm512_set1_epi32(1);
    if REP && NPOT {
        let rep = |i: __m512i| {
            let nv = _mm512_set1_epi32(n);
            let i = _mm512_mask_add_epi32(i, _mm512_cmplt_epi32_mask(i, _mm512_setzero_si512()), i, nv);
            _mm512_mask_sub_epi32(i, _mm512_cmpgt_epi32_mask(i, _mm512_set1_epi32(n - 1)), i, nv)
        };
        (rep(i0), rep(_mm512_add_epi32(i0, one)), w)
    } else if REP {
        let m = _mm512_set1_epi32(n - 1);
        (_mm512_and_si512(i0, m), _mm512_and_si512(_mm512_add_epi32(i0, one), m), w)
    } else {
        (i0, _mm512_min_epi32(_mm512_add_epi32(i0, one), _mm512_set1_epi32(n - 1)), w)
    }
}

#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn spread_w16(w: __m512i) -> (__m512i, __m512i) {
    let p = _mm512_packs_epi32(w, w);
    let p = _mm512_unpacklo_epi16(p, p);
    (_mm512_unpacklo_epi32(p, p), _mm512_unpackhi_epi32(p, p))
}

/// The one-multiply lerp of `simd::lerp16x`, 32 lanes.
#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn lerp(a: __m512i, b: __m512i, w: __m512i) -> __m512i {
    let d = _mm512_mullo_epi16(_mm512_sub_epi16(b, a), w);
    let r = _mm512_add_epi16(_mm512_add_epi16(_mm512_slli_epi16::<8>(a), d), _mm512_set1_epi16(128));
    _mm512_srli_epi16::<8>(r)
}

/// The sixteen-column window of `simd::window8`: (first texel of each row, first column)
/// when every i0, i1 lies in [lo, lo + 16) with lo ≥ 0 and both windows inside the storage.
#[target_feature(enable = "avx512f")]
unsafe fn window16(r0: i64, r1: i64, i0: __m512i, i1: __m512i, len: usize) -> Option<(usize, usize, i32)> {
    let lo = _mm512_reduce_min_epi32(_mm512_min_epi32(i0, i1));
    let hi = _mm512_reduce_max_epi32(_mm512_max_epi32(i0, i1));
    if lo < 0 || hi - lo >= 16 {
        return None;
    }
    let (a0, a1) = (r0 + lo as i64, r1 + lo as i64);
    let ok = |a: i64| a >= 0 && a as usize + 16 <= len;
    (ok(a0) && ok(a1)).then_some((a0 as usize, a1 as usize, lo))
}

#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn body<const REP: bool, const NPOT: bool, const ONE_T: bool>(l: &Lvl, c: &TexCoords, n16: usize, out: &mut [u32; CHUNK]) {
    let tex: &[u32] = &l.texels.texels;
    if tex.is_empty() {
        return;
    }
    let base = tex.as_ptr() as *const i32;
    let last = _mm512_set1_epi32(tex.len() as i32 - 1);
    let zero = _mm512_setzero_si512();
    let (stride, origin) = (_mm512_set1_epi32(l.stride as i32), _mm512_set1_epi32(l.origin as i32));
    let row_t = axis16::<REP, NPOT>(_mm512_set1_ps(c.t[0]), l.h, l.hf);
    let row_w = spread_w16(row_t.2);
    let mut q = 0;
    while q < n16 {
        let s = _mm512_loadu_ps(c.s[q..q + 16].as_ptr());
        let (i0, i1, ws) = axis16::<REP, NPOT>(s, l.w, l.wf);
        let ((j0, j1, _), (wtl, wth)) = if ONE_T {
            (row_t, row_w)
        } else {
            let t = axis16::<REP, NPOT>(_mm512_loadu_ps(c.t[q..q + 16].as_ptr()), l.h, l.hf);
            (t, spread_w16(t.2))
        };
        let same = |v: __m512i| _mm512_cmpeq_epi32_mask(v, _mm512_permutexvar_epi32(zero, v)) == 0xFFFF;
        let window = if ONE_T || (same(j0) && same(j1)) {
            let row = |j: __m512i| l.origin as i64 + _mm512_cvtsi512_si32(j) as i64 * l.stride as i64;
            window16(row(j0), row(j1), i0, i1, tex.len())
        } else {
            None
        };
        let (t00, t10, t01, t11) = match window {
            Some((a0, a1, lo)) => {
                // SAFETY: `window16` checked a0 + 16 and a1 + 16 ≤ tex.len().
                let row0 = _mm512_loadu_si512(tex.as_ptr().add(a0) as *const _);
                let row1 = _mm512_loadu_si512(tex.as_ptr().add(a1) as *const _);
                let lo = _mm512_set1_epi32(lo);
                let (k0, k1) = (_mm512_sub_epi32(i0, lo), _mm512_sub_epi32(i1, lo));
                (
                    _mm512_permutexvar_epi32(k0, row0),
                    _mm512_permutexvar_epi32(k1, row0),
                    _mm512_permutexvar_epi32(k0, row1),
                    _mm512_permutexvar_epi32(k1, row1),
                )
            }
            None => {
                let g = |r: __m512i, i: __m512i| {
                    let idx = _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(r, i), zero), last);
                    _mm512_i32gather_epi32::<4>(idx, base)
                };
                let r0 = _mm512_add_epi32(origin, _mm512_mullo_epi32(j0, stride));
                let r1 = _mm512_add_epi32(origin, _mm512_mullo_epi32(j1, stride));
                (g(r0, i0), g(r0, i1), g(r1, i0), g(r1, i1))
            }
        };
        let (wsl, wsh) = spread_w16(ws);
        let lo = |v| _mm512_unpacklo_epi8(v, zero);
        let hi = |v| _mm512_unpackhi_epi8(v, zero);
        let rl = lerp(lerp(lo(t00), lo(t10), wsl), lerp(lo(t01), lo(t11), wsl), wtl);
        let rh = lerp(lerp(hi(t00), hi(t10), wsh), lerp(hi(t01), hi(t11), wsh), wth);
        _mm512_storeu_si512(out[q..q + 16].as_mut_ptr() as *mut _, _mm512_packus_epi16(rl, rh));
        q += 16;
    }
}
