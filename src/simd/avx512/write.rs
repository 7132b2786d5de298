//! The unblended colour write (`stages::write` in REPLACE mode) written for AVX-512 by
//! hand: every 16 pixels, the last partial group included, in one masked step (see
//! `depth.rs` for why short spans want that).
//!
//! The same operations as `stages::write`: `unorm8` per channel (`lanes::unorm8_bits`, the
//! definition `convert::unorm8` is the one-lane instance of), packed RGBA8,
//! the colour mask merged with the old value, then the buffer's quantisation, written where
//! the fragment lives. The path equivalence tests (fragment/tests.rs) run it against the
//! general path.

use super::depth::lanes;
use crate::fragment::stages::{Chunk, WriteFn};
use crate::fragment::{Consts, CHUNK};
use crate::simd::Avx512;
use std::arch::x86_64::*;

/// The REPLACE write; `masked`: some colour channel is not written.
pub(crate) fn replace(_: Avx512, masked: bool) -> WriteFn {
    if masked {
        write_replace_avx512::<true>
    } else {
        write_replace_avx512::<false>
    }
}

/// A `stages::WriteFn` for REPLACE; `MASKED`: some colour channel is not written. Reached
/// only through [`replace`], which takes the Avx512 token.
fn write_replace_avx512<const MASKED: bool>(_: crate::simd::Isa, k: &Consts, c: &Chunk, row: &mut [u32]) {
    let n = c.n.min(CHUNK).min(row.len());
    // SAFETY: reached only through `replace` (the token: the CPU has the features); the chunk's arrays
    // are CHUNK long (whole 16-lane groups are read from them), the row is read and written
    // under the mask of its first n elements only.
    unsafe { body::<MASKED>(k, c, n, row.as_mut_ptr()) }
}

/// `unorm8` of sixteen values already in [0, 1] (`lanes::unit8_bits`): the byte is the low
/// eight bits of each lane (the textured path masks it as it packs the channels).
#[inline(always)]
pub(crate) unsafe fn unit_to_bits(v: __m512) -> __m512i {
    // SAFETY: inlined into callers compiled with AVX-512 F (this function's contract).
    crate::simd::lanes::unit8_bits(unsafe { super::assume() }, v)
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
unsafe fn body<const MASKED: bool>(k: &Consts, c: &Chunk, n: usize, row: *mut u32) {
    // SAFETY: this function has the features (the token of them).
    let t = unsafe { super::assume() };
    let q = k.quant;
    let (keep, lo5, lo6, force) = (_mm512_set1_epi32(q.keep as i32), _mm512_set1_epi32(q.lo5 as i32), _mm512_set1_epi32(q.lo6 as i32), _mm512_set1_epi32(q.force as i32));
    let m = _mm512_set1_epi32(k.color_mask as i32);
    let unorm = |v: __m512| _mm512_and_si512(crate::simd::lanes::unorm8_bits(t, v), _mm512_set1_epi32(0xFF));
    let [cr, cg, cb, ca] = &c.rgba;
    let mut i = 0;
    while i < n {
        let lanes = lanes(n - i);
        // SAFETY: the chunk's arrays are CHUNK long and i + 16 ≤ CHUNK (the contract).
        let live = unsafe { _mm_loadu_si128(c.alive.as_ptr().add(i) as *const __m128i) };
        let live = _mm_test_epi8_mask(live, live) & lanes;
        // SAFETY: as above, sixteen f32 of each channel array.
        let (r, g, b, a) = unsafe { (_mm512_loadu_ps(cr.as_ptr().add(i)), _mm512_loadu_ps(cg.as_ptr().add(i)), _mm512_loadu_ps(cb.as_ptr().add(i)), _mm512_loadu_ps(ca.as_ptr().add(i))) };
        let (r, g, b, a) = (unorm(r), unorm(g), unorm(b), unorm(a));
        let mut v = _mm512_or_si512(_mm512_or_si512(r, _mm512_slli_epi32::<8>(g)), _mm512_or_si512(_mm512_slli_epi32::<16>(b), _mm512_slli_epi32::<24>(a)));
        if MASKED {
            // SAFETY: masked to the first n values at `row` (the contract).
            let old = unsafe { _mm512_maskz_loadu_epi32(lanes, row.add(i) as *const _) };
            // m ? v : old, bit by bit (imm 0xCA = a ? b : c).
            v = _mm512_ternarylogic_epi32::<0xCA>(m, v, old);
        }
        // (v & keep) | ((v >> 5) & lo5) | ((v >> 6) & lo6) | force
        let qv = _mm512_or_si512(
            _mm512_or_si512(_mm512_and_si512(v, keep), _mm512_and_si512(_mm512_srli_epi32::<5>(v), lo5)),
            _mm512_or_si512(_mm512_and_si512(_mm512_srli_epi32::<6>(v), lo6), force),
        );
        // SAFETY: masked to live lanes among the first n values at `row`.
        unsafe { _mm512_mask_storeu_epi32(row.add(i) as *mut _, live, qv) };
        i += 16;
    }
}
