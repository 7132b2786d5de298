//! [`Lanes`] at AVX2: eight lanes in `__m256` / `__m256i`, texels by `vpgatherdd`, and the
//! fetch of a magnified row by one load and permutes ([`Lanes::quad`]).

use crate::simd::lanes::Lanes;
use crate::simd::Avx2;
use crate::texture::sample::Lvl;
use std::arch::x86_64::*;

impl Lanes for Avx2 {
    const N: usize = 8;
    type F = __m256;
    type I = __m256i;
    type M = __m256i;

    #[inline(always)]
    fn add_f(self, a: __m256, b: __m256) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_add_ps(a, b) }
    }
    #[inline(always)]
    fn lt_f(self, a: __m256, b: __m256) -> __m256i {
        // SAFETY: as above.
        unsafe { _mm256_castps_si256(_mm256_cmp_ps::<_CMP_LT_OQ>(a, b)) }
    }
    #[inline(always)]
    fn bits(self, a: __m256) -> __m256i {
        // SAFETY: as above.
        unsafe { _mm256_castps_si256(a) }
    }
    #[inline(always)]
    fn select_i(self, m: __m256i, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: as above.
        unsafe { _mm256_blendv_epi8(b, a, m) }
    }
    #[inline(always)]
    fn cmp_u<const F: u8>(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: as above.
        unsafe {
            // Unsigned order as the signed order of the values with the sign bit flipped.
            let s = _mm256_set1_epi32(i32::MIN);
            let (a, b) = (_mm256_xor_si256(a, s), _mm256_xor_si256(b, s));
            let ones = _mm256_set1_epi32(-1);
            match F {
                0 => _mm256_setzero_si256(),
                1 => _mm256_cmpgt_epi32(b, a),
                2 => _mm256_cmpeq_epi32(a, b),
                3 => _mm256_xor_si256(_mm256_cmpgt_epi32(a, b), ones),
                4 => _mm256_cmpgt_epi32(a, b),
                5 => _mm256_xor_si256(_mm256_cmpeq_epi32(a, b), ones),
                6 => _mm256_xor_si256(_mm256_cmpgt_epi32(b, a), ones),
                _ => ones,
            }
        }
    }

    #[inline(always)]
    fn splat_f(self, x: f32) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_set1_ps(x) }
    }
    #[inline(always)]
    fn splat_i(self, x: i32) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_set1_epi32(x) }
    }
    #[inline(always)]
    fn load_f(self, v: &[f32]) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2; 32 bytes from a slice of eight f32.
        unsafe { _mm256_loadu_ps(v[..8].as_ptr()) }
    }
    #[inline(always)]
    fn store_u(self, v: __m256i, out: &mut [u32]) {
        // SAFETY: the Avx2 token proves the CPU runs AVX2; 32 bytes into a slice of eight u32.
        unsafe { _mm256_storeu_si256(out[..8].as_mut_ptr() as *mut __m256i, v) }
    }
    #[inline(always)]
    fn mul_f(self, a: __m256, b: __m256) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_mul_ps(a, b) }
    }
    #[inline(always)]
    fn to_f(self, a: __m256i) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_cvtepi32_ps(a) }
    }
    #[inline(always)]
    fn max_f(self, a: __m256, b: __m256) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_max_ps(a, b) }
    }
    #[inline(always)]
    fn min_f(self, a: __m256, b: __m256) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_min_ps(a, b) }
    }
    #[inline(always)]
    fn frac(self, s: __m256) -> __m256 {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe {
            let abs = _mm256_and_ps(s, _mm256_castsi256_ps(_mm256_set1_epi32(0x7FFF_FFFF)));
            let ok = _mm256_cmp_ps::<_CMP_LT_OQ>(abs, _mm256_set1_ps(8_388_608.0));
            let t = _mm256_cvtepi32_ps(_mm256_cvttps_epi32(s));
            let t = _mm256_sub_ps(t, _mm256_and_ps(_mm256_cmp_ps::<_CMP_GT_OQ>(t, s), _mm256_set1_ps(1.0)));
            _mm256_and_ps(_mm256_sub_ps(s, t), ok)
        }
    }
    #[inline(always)]
    fn round_i(self, x: __m256) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_cvtps_epi32(x) }
    }
    #[inline(always)]
    fn trunc_i(self, x: __m256) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_cvttps_epi32(x) }
    }
    #[inline(always)]
    fn add_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_add_epi32(a, b) }
    }
    #[inline(always)]
    fn sub_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_sub_epi32(a, b) }
    }
    #[inline(always)]
    fn mul_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_mullo_epi32(a, b) }
    }
    #[inline(always)]
    fn and_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_and_si256(a, b) }
    }
    #[inline(always)]
    fn or_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_or_si256(a, b) }
    }
    #[inline(always)]
    fn min_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_min_epi32(a, b) }
    }
    #[inline(always)]
    fn gt_i(self, a: __m256i, b: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_cmpgt_epi32(a, b) }
    }
    #[inline(always)]
    fn sra8(self, a: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_srai_epi32::<8>(a) }
    }
    #[inline(always)]
    fn srl8(self, a: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_srli_epi32::<8>(a) }
    }
    #[inline(always)]
    fn sll8(self, a: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe { _mm256_slli_epi32::<8>(a) }
    }
    #[inline(always)]
    fn lerp16(self, a: __m256i, b: __m256i, w: __m256i) -> __m256i {
        // SAFETY: the Avx2 token proves the CPU runs AVX2.
        unsafe {
            let d = _mm256_mullo_epi16(_mm256_sub_epi16(b, a), w);
            _mm256_srli_epi16::<8>(_mm256_add_epi16(_mm256_add_epi16(_mm256_slli_epi16::<8>(a), d), _mm256_set1_epi16(128)))
        }
    }
    #[inline(always)]
    fn gather(self, tex: &[u32], idx: __m256i) -> __m256i {
        if tex.is_empty() {
            return self.splat_i(0);
        }
        // SAFETY: the Avx2 token proves the CPU runs AVX2; every index is clamped into `tex` (not empty) before the gather.
        unsafe {
            let idx = _mm256_min_epi32(_mm256_max_epi32(idx, _mm256_setzero_si256()), _mm256_set1_epi32(tex.len() as i32 - 1));
            _mm256_i32gather_epi32::<4>(tex.as_ptr() as *const i32, idx)
        }
    }

    /// A row of eight fragments that reads one row pair within eight neighbouring columns
    /// (a magnified or axis-aligned span): those texels by one load per row and a permute
    /// each instead of four gathers — the same texels.
    #[inline(always)]
    fn quad(self, l: &Lvl, tex: &[u32], i: (__m256i, __m256i), j: (__m256i, __m256i), one_row: bool) -> [__m256i; 4] {
        let rows_same = one_row || (same8(self, j.0) && same8(self, j.1));
        match if rows_same { window8(self, j, i, l.origin as i64, l.stride as i64, tex.len()) } else { None } {
            Some((a0, a1, lo)) => {
                // SAFETY: the Avx2 token proves the CPU runs AVX2; `window8` checked a0 + 8 and
                // a1 + 8 ≤ tex.len().
                unsafe {
                    let row0 = _mm256_loadu_si256(tex.as_ptr().add(a0) as *const __m256i);
                    let row1 = _mm256_loadu_si256(tex.as_ptr().add(a1) as *const __m256i);
                    let (k0, k1) = (_mm256_sub_epi32(i.0, lo), _mm256_sub_epi32(i.1, lo));
                    [
                        _mm256_permutevar8x32_epi32(row0, k0),
                        _mm256_permutevar8x32_epi32(row0, k1),
                        _mm256_permutevar8x32_epi32(row1, k0),
                        _mm256_permutevar8x32_epi32(row1, k1),
                    ]
                }
            }
            None => {
                let (r0, r1) = (self.row(l, j.0), self.row(l, j.1));
                [self.texel(tex, r0, i.0), self.texel(tex, r0, i.1), self.texel(tex, r1, i.0), self.texel(tex, r1, i.1)]
            }
        }
    }
}

/// Given that all eight lanes read the same two texel rows (`j` equal across lanes, rows
/// starting at origin + j·stride): when their columns i0, i1 lie in a window of eight
/// starting at the smallest i0 (no wrap between them), the storage index of that window in
/// both rows and the window's first column; None otherwise (or if a window would reach past
/// the storage).
#[inline(always)]
fn window8(k: Avx2, j: (__m256i, __m256i), i: (__m256i, __m256i), origin: i64, stride: i64, len: usize) -> Option<(usize, usize, __m256i)> {
    // SAFETY: the Avx2 token proves the CPU runs AVX2.
    let (lo, hi) = unsafe { (hmin8(k, _mm256_min_epi32(i.0, i.1)), hmax8(k, _mm256_max_epi32(i.0, i.1))) };
    if lo < 0 || hi - lo >= 8 {
        return None;
    }
    // SAFETY: the Avx2 token proves the CPU runs AVX2.
    let row = |j: __m256i| origin + unsafe { _mm256_cvtsi256_si32(j) } as i64 * stride;
    let (a0, a1) = (row(j.0) + lo as i64, row(j.1) + lo as i64);
    let ok = |a: i64| a >= 0 && a as usize + 8 <= len;
    // SAFETY: as above.
    (ok(a0) && ok(a1)).then(|| (a0 as usize, a1 as usize, unsafe { _mm256_set1_epi32(lo) }))
}

/// The smallest of eight lanes.
#[inline(always)]
fn hmin8(_: Avx2, v: __m256i) -> i32 {
    // SAFETY: the Avx2 token proves the CPU runs AVX2.
    unsafe {
        let m = _mm256_min_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
        let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
        let m = _mm256_min_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
        _mm256_cvtsi256_si32(m)
    }
}

/// The largest of eight lanes.
#[inline(always)]
fn hmax8(_: Avx2, v: __m256i) -> i32 {
    // SAFETY: the Avx2 token proves the CPU runs AVX2.
    unsafe {
        let m = _mm256_max_epi32(v, _mm256_permute2x128_si256::<1>(v, v));
        let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b01_00_11_10>(m));
        let m = _mm256_max_epi32(m, _mm256_shuffle_epi32::<0b10_11_00_01>(m));
        _mm256_cvtsi256_si32(m)
    }
}

/// Whether all eight lanes equal lane 0.
#[inline(always)]
fn same8(_: Avx2, v: __m256i) -> bool {
    // SAFETY: the Avx2 token proves the CPU runs AVX2.
    unsafe {
        let first = _mm256_permutevar8x32_epi32(v, _mm256_setzero_si256());
        _mm256_movemask_epi8(_mm256_cmpeq_epi32(v, first)) == -1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn horizontal_min_and_max_of_eight_lanes() {
        let Some(k) = crate::simd::isa().avx2() else { return println!("SKIPPED: no AVX2 on this CPU") };
        let mut s = 0x9E37_79B9u32;
        for _ in 0..10_000 {
            let v: [i32; 8] = std::array::from_fn(|_| {
                s ^= s << 13;
                s ^= s >> 17;
                s ^= s << 5;
                s as i32 >> (s % 24)
            });
            // SAFETY: AVX2 checked above; 32 bytes from the eight i32 of `v`.
            let x = unsafe { _mm256_loadu_si256(v.as_ptr() as *const __m256i) };
            assert_eq!((hmin8(k, x), hmax8(k, x)), (*v.iter().min().unwrap(), *v.iter().max().unwrap()), "{v:?}");
        }
    }
}
