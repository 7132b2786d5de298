//! [`Lanes`] at AVX-512 (F and BW): sixteen lanes in `__m512` / `__m512i`, ⌊s⌋ by
//! `vrndscaleps`, the lerp by `vpmulhrsw` on 128·w, REPEAT's wrap by masked adds.

use crate::simd::lanes::Lanes;
use crate::simd::Avx512;
use std::arch::x86_64::*;

impl Lanes for Avx512 {
    const N: usize = 16;
    type F = __m512;
    type I = __m512i;
    type M = __mmask16;

    #[inline(always)]
    fn add_f(self, a: __m512, b: __m512) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_add_ps(a, b) }
    }
    #[inline(always)]
    fn lt_f(self, a: __m512, b: __m512) -> __mmask16 {
        // SAFETY: as above.
        unsafe { _mm512_cmp_ps_mask::<_CMP_LT_OQ>(a, b) }
    }
    #[inline(always)]
    fn bits(self, a: __m512) -> __m512i {
        // SAFETY: as above.
        unsafe { _mm512_castps_si512(a) }
    }
    #[inline(always)]
    fn select_i(self, m: __mmask16, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: as above.
        unsafe { _mm512_mask_blend_epi32(m, b, a) }
    }
    #[inline(always)]
    fn cmp_u<const F: u8>(self, a: __m512i, b: __m512i) -> __mmask16 {
        // SAFETY: as above.
        unsafe {
            match F {
                0 => 0,
                1 => _mm512_cmplt_epu32_mask(a, b),
                2 => _mm512_cmpeq_epu32_mask(a, b),
                3 => _mm512_cmple_epu32_mask(a, b),
                4 => _mm512_cmpgt_epu32_mask(a, b),
                5 => _mm512_cmpneq_epu32_mask(a, b),
                6 => _mm512_cmpge_epu32_mask(a, b),
                _ => 0xFFFF,
            }
        }
    }

    /// 128·w in both 16-bit halves (the form of [`Lanes::lerp16`] here).
    #[inline(always)]
    fn weights(self, w: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe {
            let w = _mm512_slli_epi32::<7>(w);
            _mm512_or_si512(w, _mm512_slli_epi32::<16>(w))
        }
    }
    /// REPEAT's wrap by masked adds.
    #[inline(always)]
    fn rep(self, i: __m512i, n: i32) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F.
        unsafe {
            let nv = _mm512_set1_epi32(n);
            let i = _mm512_mask_add_epi32(i, _mm512_cmplt_epi32_mask(i, _mm512_setzero_si512()), i, nv);
            _mm512_mask_sub_epi32(i, _mm512_cmpgt_epi32_mask(i, _mm512_set1_epi32(n - 1)), i, nv)
        }
    }
    #[inline(always)]
    fn splat_f(self, x: f32) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_set1_ps(x) }
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_set1_epi32(x) }
    }
    #[inline(always)]
    fn load_f(self, v: &[f32]) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW; 64 bytes from a slice of sixteen f32.
        unsafe { _mm512_loadu_ps(v[..16].as_ptr()) }
    }
    #[inline(always)]
    fn store_u(self, v: __m512i, out: &mut [u32]) {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW; 64 bytes into a slice of sixteen u32.
        unsafe { _mm512_storeu_si512(out[..16].as_mut_ptr() as *mut _, v) }
    }
    #[inline(always)]
    fn mul_f(self, a: __m512, b: __m512) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_mul_ps(a, b) }
    }
    #[inline(always)]
    fn to_f(self, a: __m512i) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_cvtepi32_ps(a) }
    }
    #[inline(always)]
    fn max_f(self, a: __m512, b: __m512) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_max_ps(a, b) }
    }
    #[inline(always)]
    fn min_f(self, a: __m512, b: __m512) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_min_ps(a, b) }
    }
    #[inline(always)]
    fn frac(self, s: __m512) -> __m512 {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe {
            let abs = _mm512_castsi512_ps(_mm512_and_si512(_mm512_castps_si512(s), _mm512_set1_epi32(0x7FFF_FFFF)));
            let ok = _mm512_cmp_ps_mask::<_CMP_LT_OQ>(abs, _mm512_set1_ps(8_388_608.0));
            // ⌊s⌋ in one rounding instruction: for |s| < 2^23 the integer the other levels'
            // truncate-and-adjust gives; other lanes (and NaN) are zeroed by `ok` either way.
            let t = _mm512_roundscale_ps::<{ _MM_FROUND_TO_NEG_INF | _MM_FROUND_NO_EXC }>(s);
            _mm512_maskz_mov_ps(ok, _mm512_sub_ps(s, t))
        }
    }
    #[inline(always)]
    fn round_i(self, x: __m512) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_cvtps_epi32(x) }
    }
    #[inline(always)]
    fn trunc_i(self, x: __m512) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_cvttps_epi32(x) }
    }
    #[inline(always)]
    fn add_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_add_epi32(a, b) }
    }
    #[inline(always)]
    fn sub_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_sub_epi32(a, b) }
    }
    #[inline(always)]
    fn mul_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_mullo_epi32(a, b) }
    }
    #[inline(always)]
    fn and_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_and_si512(a, b) }
    }
    #[inline(always)]
    fn or_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_or_si512(a, b) }
    }
    #[inline(always)]
    fn min_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_min_epi32(a, b) }
    }
    #[inline(always)]
    fn gt_i(self, a: __m512i, b: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_maskz_mov_epi32(_mm512_cmpgt_epi32_mask(a, b), _mm512_set1_epi32(-1)) }
    }
    #[inline(always)]
    fn sra8(self, a: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_srai_epi32::<8>(a) }
    }
    #[inline(always)]
    fn srl8(self, a: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_srli_epi32::<8>(a) }
    }
    #[inline(always)]
    fn sll8(self, a: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_slli_epi32::<8>(a) }
    }
    /// With `w` = 128·w from [`Lanes::weights`]: a + mulhrs(b − a, 128·w), the same value
    /// (`vpmulhrsw` gives ⌊(x·y + 2^14) / 2^15⌋ = ⌊((b − a)·w + 128) / 256⌋; test
    /// `lerp_mulhrs_is_exact`).
    #[inline(always)]
    fn lerp16(self, a: __m512i, b: __m512i, w: __m512i) -> __m512i {
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW.
        unsafe { _mm512_add_epi16(a, _mm512_mulhrs_epi16(_mm512_sub_epi16(b, a), w)) }
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: __m512i) -> __m512i {
        if tex.is_empty() {
            return self.splat_i(0);
        }
        // SAFETY: the Avx512 token proves the CPU runs AVX-512 F and BW; every index is clamped into `tex` (not empty) before the gather.
        unsafe {
            let idx = _mm512_min_epi32(_mm512_max_epi32(idx, _mm512_setzero_si512()), _mm512_set1_epi32(tex.len() as i32 - 1));
            _mm512_i32gather_epi32::<4>(idx, tex.as_ptr() as *const i32)
        }
    }
}

