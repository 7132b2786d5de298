//! The depth stage (`stages::depth`, buffers of up to 24 bits) written for AVX-512 by hand.
//!
//! Spans are short (a 768-triangle sphere at 512² averages about 15 pixels), and the
//! compiler's vectorisation of `depth_body` runs such spans through its narrower remainder
//! loops. Here every 16 pixels, the last partial group included, take one masked step:
//! masked loads and stores never touch the depth row past the span.
//!
//! The same rules as `depth_body`: the window depth's conversion is `lanes::depth_unorm`,
//! the one definition `depth_fixed_narrow` is the one-lane instance of, and the comparison
//! `Lanes::cmp_u` (CompareFunc's, on unsigned lanes), so the same bits; the path
//! equivalence tests (fragment/tests.rs) run it against the general path.

use crate::fragment::stages::{Chunk, Rows};
use crate::fragment::{Consts, CHUNK};
use crate::raster::Planes;
use crate::simd::lanes::Lanes as _;
use crate::simd::Avx512;
use std::arch::x86_64::*;

/// `stages::depth` for ≤ 24-bit buffers: `F` is the compare function's discriminant,
/// `WRITE` whether depth writes are on.
pub(crate) fn depth_avx512<const F: u8, const WRITE: bool>(_: Avx512, k: &Consts, p: &Planes, r: &Rows, c: &mut Chunk, d: &mut [u32]) -> bool {
    let maxf = k.depth.map_or(0.0, |d| d.max) as f32;
    let n = c.n.min(CHUNK).min(d.len());
    let x0 = c.x0;
    // SAFETY: the token proves the CPU has the features; every access of `d`
    // is masked to its first n elements; `c.alive` is accessed in whole groups of 16 below
    // CHUNK (a multiple of 16).
    unsafe { body::<F, WRITE>(p.z.a, r.z, maxf, x0, n, d.as_mut_ptr(), c.alive.as_mut_ptr()) }
}

/// Window depths of sixteen pixels of a row in the buffer's fixed point: the arithmetic
/// of `depth_fixed_narrow(eval(z, x_c, row), max)` (module note), shared with `flat.rs`.
pub(crate) struct Depth16 {
    a: __m512,
    r: __m512,
    m: __m512,
}

impl Depth16 {
    #[inline(always)]
    pub(crate) unsafe fn new(za: f32, rz: f32, maxf: f32) -> Depth16 {
        // SAFETY: (all intrinsics here): callers are compiled with AVX-512 F/BW/VL.
        unsafe { Depth16 { a: _mm512_set1_ps(za), r: _mm512_set1_ps(rz), m: _mm512_set1_ps(maxf) } }
    }

    /// Pixels x .. x + 16.
    #[inline(always)]
    pub(crate) unsafe fn at(&self, x: i32) -> __m512i {
        // SAFETY: callers are compiled with AVX-512 F/BW/VL (this method's contract).
        unsafe {
            let iota = _mm512_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15);
            let xc = _mm512_add_ps(_mm512_cvtepi32_ps(_mm512_add_epi32(_mm512_set1_epi32(x), iota)), _mm512_set1_ps(0.5));
            fixed16(_mm512_add_ps(_mm512_mul_ps(self.a, xc), self.r), self.m)
        }
    }
}

/// Window depths `z` (interpolated, before the clamp) in the fixed point of a buffer whose
/// largest value is `m` (in every lane): [`Depth16::at`]'s conversion, also taken by the
/// textured path for blocks whose lanes come from several rows.
#[inline(always)]
pub(crate) unsafe fn fixed16(z: __m512, m: __m512) -> __m512i {
    // SAFETY: callers are compiled with AVX-512 F/BW/VL (this function's contract).
    crate::simd::lanes::depth_unorm(unsafe { super::assume() }, z, m)
}

/// The lanes of the 16-pixel group starting `left` pixels before the end of a span.
#[inline(always)]
pub(crate) fn lanes(left: usize) -> __mmask16 {
    if left >= 16 {
        0xFFFF
    } else {
        (1u16 << left) - 1
    }
}

#[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
unsafe fn body<const F: u8, const WRITE: bool>(za: f32, rz: f32, maxf: f32, x0: i32, n: usize, d: *mut u32, alive: *mut bool) -> bool {
    // SAFETY: this function has AVX-512 F/BW/VL, which Depth16's methods need.
    let depth = unsafe { Depth16::new(za, rz, maxf) };
    // SAFETY: as above (the token of this function's features).
    let k = unsafe { super::assume() };
    let mut q = 0;
    let mut any: __mmask16 = 0;
    while q < n {
        let lanes = lanes(n - q);
        // SAFETY: this function has AVX-512 F/BW/VL, which Depth16's methods need.
        let zi = unsafe { depth.at(x0 + q as i32) };
        // SAFETY: masked to the span's lanes: values q .. n of the n at `d` (the contract).
        let old = unsafe { _mm512_maskz_loadu_epi32(lanes, d.add(q) as *const _) };
        // Whole 16-byte accesses of `alive` (q + 16 ≤ CHUNK): a masked load cannot take its
        // bytes from the stores that just wrote them and waits for them to reach the cache.
        // SAFETY: `alive` holds CHUNK bytes and q + 16 ≤ CHUNK (the contract; CHUNK is a
        // multiple of 16).
        let live = unsafe { _mm_loadu_si128(alive.add(q) as *const __m128i) };
        let live = _mm_test_epi8_mask(live, live) & lanes;
        let test = k.cmp_u::<F>(zi, old);
        let pass = live & test;
        any |= pass;
        if WRITE {
            // SAFETY: masked to passing lanes of the span, as the load above.
            unsafe { _mm512_mask_storeu_epi32(d.add(q) as *mut _, pass, zi) };
        }
        // bool is one byte, 0 or 1; lanes past the span get false (nobody reads them).
        // SAFETY: 16 bytes of `alive` below CHUNK, as the load above.
        unsafe { _mm_storeu_si128(alive.add(q) as *mut __m128i, _mm_maskz_set1_epi8(pass, 1)) };
        q += 16;
    }
    any != 0
}

// `body` accesses `alive` in whole groups of 16.
const _: () = assert!(CHUNK.is_multiple_of(16));
