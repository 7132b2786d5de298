//! The cube kernel's several-faces step at AVX-512 (the rest of the kernel is
//! texture/sample/cube_kernel.rs, compiled at every level by `multiversion!`).

// The face batches index several parallel per-block arrays by one index.
#![allow(clippy::needless_range_loop)]

use crate::simd::Avx512;
use crate::texture::sample::cube_kernel::{face_batch, SlowFn};
use crate::texture::sample::{Inner, TexCoords, CHUNK};
use std::arch::x86_64::*;

/// The several-faces part of the cube kernel (texture/sample/cube_kernel.rs) with AVX-512: per face, each sixteen-fragment
/// block's fragments on it are compressed (in order) into the batch, and the batch's results
/// expanded back into their lanes — the same batches, in the same order, as the scalar code.
#[allow(clippy::too_many_arguments)]
pub(crate) fn faces(_: Avx512, k: &Inner, fc: &TexCoords, face: &[u8; CHUNK], lam: &[f32; CHUNK], n: usize, out: &mut [u32; CHUNK], sub: &mut TexCoords, sl: &mut [f32; CHUNK], so: &mut [u32; CHUNK], seam: bool, lod: bool, slow: SlowFn) {
    // SAFETY: the token proves the CPU has AVX-512 F, BW, VL and AVX2.
    unsafe { faces_avx512(k, fc, face, lam, n, out, sub, sl, so, seam, lod, slow) }
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
#[allow(clippy::too_many_arguments)]
unsafe fn faces_avx512(
    k: &Inner,
    fc: &TexCoords,
    face: &[u8; CHUNK],
    lam: &[f32; CHUNK],
    n: usize,
    out: &mut [u32; CHUNK],
    sub: &mut TexCoords,
    sl: &mut [f32; CHUNK],
    so: &mut [u32; CHUNK],
    seam: bool,
    lod: bool,
    slow: SlowFn,
) {
    // SAFETY: the caller's contract: this function's features (the Avx512 token of `faces`) and
    // n ≤ CHUNK; the face loads are of `face`'s CHUNK bytes, the masked loads and stores stay
    // below n as noted below.
    unsafe {
        const B: usize = CHUNK / 16;
        let blocks = n.div_ceil(16);
        // Lanes of each block below n.
        let valid = |b: usize| -> u16 { if 16 * b + 16 <= n { 0xFFFF } else { ((1u32 << (n - 16 * b)) - 1) as u16 } };
        let mut fv = [_mm_setzero_si128(); B];
        for b in 0..blocks {
            fv[b] = _mm_loadu_si128(face.as_ptr().add(16 * b) as *const __m128i);
        }
        for f in 0..6u8 {
            let mut masks = [0u16; B];
            let mut m = 0;
            for b in 0..blocks {
                masks[b] = _mm_cmpeq_epi8_mask(fv[b], _mm_set1_epi8(f as i8)) & valid(b);
                // SAFETY: (all the masked loads and stores below): the batch position m plus the
                // popcount of a block's lanes on this face never exceeds n ≤ CHUNK.
                let (mk, cnt) = (masks[b], masks[b].count_ones() as usize);
                if cnt == 0 {
                    continue;
                }
                let dst = ((1u32 << cnt) - 1) as u16;
                let ld = |v: &[f32; CHUNK]| _mm512_maskz_compress_ps(mk, _mm512_loadu_ps(v.as_ptr().add(16 * b)));
                _mm512_mask_storeu_ps(sub.s.as_mut_ptr().add(m), dst, ld(&fc.s));
                _mm512_mask_storeu_ps(sub.t.as_mut_ptr().add(m), dst, ld(&fc.t));
                if lod {
                    _mm512_mask_storeu_ps(sl.as_mut_ptr().add(m), dst, ld(lam));
                }
                m += cnt;
            }
            if m == 0 {
                continue;
            }
            if face_batch(k, f as usize, sub, sl, m, so, seam, lod) {
                let mut j = 0;
                for b in 0..blocks {
                    let (mk, cnt) = (masks[b], masks[b].count_ones() as usize);
                    if cnt == 0 {
                        continue;
                    }
                    let v = _mm512_maskz_loadu_epi32(((1u32 << cnt) - 1) as u16, so.as_ptr().add(j) as *const i32);
                    let o = out.as_mut_ptr().add(16 * b) as *mut i32;
                    _mm512_storeu_si512(o as *mut _, _mm512_mask_expand_epi32(_mm512_loadu_si512(o as *const _), mk, v));
                    j += cnt;
                }
            } else {
                for b in 0..blocks {
                    let mut mk = masks[b];
                    while mk != 0 {
                        let i = 16 * b + mk.trailing_zeros() as usize;
                        out[i] = slow(k, f as usize, if lod { lam[i] } else { 0.0 }, fc.s[i], fc.t[i]);
                        mk &= mk - 1;
                    }
                }
            }
        }
    }
}

