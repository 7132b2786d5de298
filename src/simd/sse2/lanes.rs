//! [`Lanes`] at SSE2: four lanes in `__m128` / `__m128i`. SSE2 has no 32-bit multiply,
//! min/max of i32 or gather: those are composed (`mul_epu32` halves, compare and select,
//! four loads).

use crate::simd::lanes::Lanes;
use crate::simd::Sse2;
use std::arch::x86_64::*;

impl Lanes for Sse2 {
    const N: usize = 4;
    type F = __m128;
    type I = __m128i;
    type M = __m128i;

    #[inline(always)]
    fn add_f(self, a: __m128, b: __m128) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_add_ps(a, b) }
    }
    #[inline(always)]
    fn lt_f(self, a: __m128, b: __m128) -> __m128i {
        // SAFETY: as above.
        unsafe { _mm_castps_si128(_mm_cmplt_ps(a, b)) }
    }
    #[inline(always)]
    fn bits(self, a: __m128) -> __m128i {
        // SAFETY: as above.
        unsafe { _mm_castps_si128(a) }
    }
    #[inline(always)]
    fn select_i(self, m: __m128i, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: as above.
        unsafe { _mm_or_si128(_mm_and_si128(m, a), _mm_andnot_si128(m, b)) }
    }
    #[inline(always)]
    fn cmp_u<const F: u8>(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: as above.
        unsafe {
            // Unsigned order as the signed order of the values with the sign bit flipped.
            let s = _mm_set1_epi32(i32::MIN);
            let (a, b) = (_mm_xor_si128(a, s), _mm_xor_si128(b, s));
            let ones = _mm_set1_epi32(-1);
            match F {
                0 => _mm_setzero_si128(),
                1 => _mm_cmpgt_epi32(b, a),
                2 => _mm_cmpeq_epi32(a, b),
                3 => _mm_xor_si128(_mm_cmpgt_epi32(a, b), ones),
                4 => _mm_cmpgt_epi32(a, b),
                5 => _mm_xor_si128(_mm_cmpeq_epi32(a, b), ones),
                6 => _mm_xor_si128(_mm_cmpgt_epi32(b, a), ones),
                _ => ones,
            }
        }
    }

    #[inline(always)]
    fn splat_f(self, x: f32) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_set1_ps(x) }
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_set1_epi32(x) }
    }
    #[inline(always)]
    fn load_f(self, v: &[f32]) -> __m128 {
        // SAFETY: the Sse2 token proves SSE2; 16 bytes from a slice of four f32.
        unsafe { _mm_loadu_ps(v[..4].as_ptr()) }
    }
    #[inline(always)]
    fn store_u(self, v: __m128i, out: &mut [u32]) {
        // SAFETY: the Sse2 token proves SSE2; 16 bytes into a slice of four u32.
        unsafe { _mm_storeu_si128(out[..4].as_mut_ptr() as *mut __m128i, v) }
    }
    #[inline(always)]
    fn mul_f(self, a: __m128, b: __m128) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_mul_ps(a, b) }
    }
    #[inline(always)]
    fn to_f(self, a: __m128i) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_cvtepi32_ps(a) }
    }
    #[inline(always)]
    fn max_f(self, a: __m128, b: __m128) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_max_ps(a, b) }
    }
    #[inline(always)]
    fn min_f(self, a: __m128, b: __m128) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_min_ps(a, b) }
    }
    #[inline(always)]
    fn frac(self, s: __m128) -> __m128 {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe {
            // ⌊s⌋ via truncation and a correction; |s| ≥ 2^23 (integers), ±Inf and NaN → 0.
            let abs = _mm_and_ps(s, _mm_castsi128_ps(_mm_set1_epi32(0x7FFF_FFFF)));
            let ok = _mm_cmplt_ps(abs, _mm_set1_ps(8_388_608.0));
            let t = _mm_cvtepi32_ps(_mm_cvttps_epi32(s));
            let t = _mm_sub_ps(t, _mm_and_ps(_mm_cmpgt_ps(t, s), _mm_set1_ps(1.0)));
            _mm_and_ps(_mm_sub_ps(s, t), ok)
        }
    }
    #[inline(always)]
    fn round_i(self, x: __m128) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_cvtps_epi32(x) }
    }
    #[inline(always)]
    fn trunc_i(self, x: __m128) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_cvttps_epi32(x) }
    }
    #[inline(always)]
    fn add_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_add_epi32(a, b) }
    }
    #[inline(always)]
    fn sub_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_sub_epi32(a, b) }
    }
    #[inline(always)]
    fn mul_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe {
            // Lanes 0, 2 and 1, 3 by the unsigned 32×32 → 64 multiply (its low half is the
            // signed product's too), then interleaved.
            let p02 = _mm_mul_epu32(a, b);
            let p13 = _mm_mul_epu32(_mm_srli_si128::<4>(a), _mm_srli_si128::<4>(b));
            _mm_unpacklo_epi32(_mm_shuffle_epi32::<0b00_00_10_00>(p02), _mm_shuffle_epi32::<0b00_00_10_00>(p13))
        }
    }
    #[inline(always)]
    fn and_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_and_si128(a, b) }
    }
    #[inline(always)]
    fn or_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_or_si128(a, b) }
    }
    #[inline(always)]
    fn min_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe {
            let m = _mm_cmpgt_epi32(a, b);
            _mm_or_si128(_mm_and_si128(m, b), _mm_andnot_si128(m, a))
        }
    }
    #[inline(always)]
    fn gt_i(self, a: __m128i, b: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_cmpgt_epi32(a, b) }
    }
    #[inline(always)]
    fn sra8(self, a: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_srai_epi32::<8>(a) }
    }
    #[inline(always)]
    fn srl8(self, a: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_srli_epi32::<8>(a) }
    }
    #[inline(always)]
    fn sll8(self, a: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe { _mm_slli_epi32::<8>(a) }
    }
    #[inline(always)]
    fn lerp16(self, a: __m128i, b: __m128i, w: __m128i) -> __m128i {
        // SAFETY: the Sse2 token proves the CPU runs SSE2 (the x86-64 baseline).
        unsafe {
            let d = _mm_mullo_epi16(_mm_sub_epi16(b, a), w);
            _mm_srli_epi16::<8>(_mm_add_epi16(_mm_add_epi16(_mm_slli_epi16::<8>(a), d), _mm_set1_epi16(128)))
        }
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: __m128i) -> __m128i {
        let mut i = [0i32; 4];
        let last = tex.len().saturating_sub(1);
        let g = |i: i32| tex.get((i.max(0) as usize).min(last)).copied().unwrap_or(0) as i32;
        // SAFETY: the Sse2 token proves the CPU runs SSE2; 16 bytes into the four i32 of `i`.
        unsafe {
            _mm_storeu_si128(i.as_mut_ptr() as *mut __m128i, idx);
            _mm_setr_epi32(g(i[0]), g(i[1]), g(i[2]), g(i[3]))
        }
    }
}
