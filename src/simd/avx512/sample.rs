//! AVX-512 (F + BW) bilinear for the case of simd/sample.rs (2D, LINEAR, border 0, REPEAT
//! or CLAMP_TO_EDGE on both axes): sixteen fragments per step, the coordinates, weights and
//! lerp of the lane math (simd/lanes.rs at `Avx512`: simd/avx512/lanes.rs), so the same bits
//! (tests `simd_matches_scalar` and `window_path_matches_scalar` in simd/sample_tests.rs run
//! it against the scalar filter). What is AVX-512's own is the fetch, written and timed on a
//! Zen 4 machine when the kernel was built (the AVX2 machine of later rounds cannot run it):
//! a row of sixteen fragments that reads one row pair within sixteen neighbouring columns
//! loads those texels once and permutes (the textured path's blocks, which span two rows
//! of a triangle, use a window of three texel rows, `window3`); otherwise each row's texel
//! pairs (i0, i0 + 1) come from two 64-bit gathers of eight — half the elements of 32-bit
//! gathers, which is what costs on Zen 4 — with a masked 32-bit gather for the lanes
//! whose right texel is not the next one (REPEAT's wrap, CLAMP_TO_EDGE's last column,
//! 1-texel-wide levels), and four plain gathers when a pair could reach past the storage.
//! `cube_bilinear_avx512` does the same for a cube chunk's fragments on several faces in
//! one pass. Reached only through [`bilinear`] and [`cube_bilinear`], which take the Avx512
//! token, and by the whole-triangle textured path (tex_poly.rs, itself behind the token).

use crate::simd::lanes::{self, Lanes};
use crate::simd::Avx512;
use crate::texture::sample::*;
use std::arch::x86_64::*;

/// The AVX-512 bilinear level function: `rep` REPEAT (`npot`: not a power of two), else
/// CLAMP_TO_EDGE.
pub(crate) fn bilinear(_: Avx512, rep: bool, npot: bool) -> LevelFn {
    match (rep, npot) {
        (true, false) => level_bilinear_avx512::<true, false>,
        (true, true) => level_bilinear_avx512::<true, true>,
        _ => level_bilinear_avx512::<false, false>,
    }
}

/// The joint cube bilinear ([`cube_bilinear_avx512`]) for these faces, with their offsets
/// (None when the faces' layouts differ); wraps as [`bilinear`].
pub(crate) fn cube_bilinear(_: Avx512, rep: bool, npot: bool, faces: &[Vec<Lvl>]) -> Option<(JointFn, [i64; 6])> {
    let f: JointFn = match (rep, npot) {
        (true, false) => cube_bilinear_avx512::<true, false>,
        (true, true) => cube_bilinear_avx512::<true, true>,
        _ => cube_bilinear_avx512::<false, false>,
    };
    cube_offsets(faces).map(|o| (f, o))
}

/// A [`LevelFn`]; `REP`: REPEAT (`NPOT`: not a power of two), else CLAMP_TO_EDGE.
fn level_bilinear_avx512<const REP: bool, const NPOT: bool>(l: &Lvl, _bc: u32, c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n16 = ((n + 15) & !15).min(CHUNK);
    // SAFETY: reached only through `bilinear`, which takes the Avx512 token. Lanes n..n16 hold whatever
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
fn one_t(c: &TexCoords, n: usize) -> bool {
    let t0 = c.t[0].to_bits();
    let first = _mm512_set1_epi32(t0 as i32);
    let n16 = n & !15;
    let mut all: u16 = 0xFFFF;
    let mut q = 0;
    while q < n16 {
        // SAFETY: 64 bytes from a slice of sixteen f32.
        let v = unsafe { _mm512_loadu_si512(c.t[q..q + 16].as_ptr() as *const _) };
        all &= _mm512_cmpeq_epi32_mask(v, first);
        q += 16;
    }
    all == 0xFFFF && c.t[n16..n].iter().all(|v| v.to_bits() == t0)
}

/// The sixteen-column window of `window8` (simd/avx2/lanes.rs): (first texel of each row, first column)
/// when every i0, i1 of the `live` lanes lies in [lo, lo + 16) with lo ≥ 0 and both windows
/// inside the storage.
#[target_feature(enable = "avx512f")]
fn window16(r0: i64, r1: i64, i0: __m512i, i1: __m512i, live: __mmask16, len: usize) -> Option<(usize, usize, i32)> {
    // The smallest column of the first and the last live lane (a row's columns run one way
    // in a block), then every live column checked against it: it passes only when it is the
    // smallest of all, as a full reduction would find — without the reduction's shuffles.
    let m = _mm512_min_epi32(i0, i1);
    let first = _mm512_set1_epi32(live.trailing_zeros().min(15) as i32);
    let last = _mm512_set1_epi32(15 - live.leading_zeros().min(15) as i32);
    let lo = _mm512_min_epi32(_mm512_permutexvar_epi32(first, m), _mm512_permutexvar_epi32(last, m));
    let sixteen = _mm512_set1_epi32(16);
    let inside = |i: __m512i| _mm512_mask_cmplt_epu32_mask(live, _mm512_sub_epi32(i, lo), sixteen) == live;
    let lo = _mm512_cvtsi512_si32(lo);
    if lo < 0 || !(inside(i0) && inside(i1)) {
        return None;
    }
    let (a0, a1) = (r0 + lo as i64, r1 + lo as i64);
    let ok = |a: i64| a >= 0 && a as usize + 16 <= len;
    (ok(a0) && ok(a1)).then_some((a0 as usize, a1 as usize, lo))
}

/// Blocks through [`window3`] (the tests check that some ran).
#[cfg(test)]
static ROWS3_BLOCKS: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// A window of three rows for blocks whose lanes read two neighbouring row pairs (the
/// textured path's blocks span rows of the triangle): the first texel of rows J, J + 1 and
/// J + 2 of the window, its first column lo, and J — when every live lane has j0 ∈ {J, J + 1}
/// (J the smallest) and j1 = j0 + 1 (not REPEAT's wrap, not CLAMP_TO_EDGE's last row),
/// every i0, i1 lies in [lo, lo + 16) (lo the smallest), and the three rows of the window
/// lie inside the storage.
#[target_feature(enable = "avx512f")]
fn window3(l: &Lvl, j0: __m512i, j1: __m512i, i0: __m512i, i1: __m512i, live: __mmask16, len: usize) -> Option<([usize; 3], i32, __m512i)> {
    let jm = _mm512_mask_reduce_min_epi32(live, j0);
    let jv = _mm512_set1_epi32(jm);
    let next = _mm512_mask_cmpeq_epi32_mask(live, j1, _mm512_add_epi32(j0, _mm512_set1_epi32(1)));
    if _mm512_mask_cmplt_epu32_mask(live, _mm512_sub_epi32(j0, jv), _mm512_set1_epi32(2)) != live || next != live {
        return None;
    }
    let lo = _mm512_mask_reduce_min_epi32(live, _mm512_min_epi32(i0, i1));
    let lov = _mm512_set1_epi32(lo);
    let sixteen = _mm512_set1_epi32(16);
    let inside = |i: __m512i| _mm512_mask_cmplt_epu32_mask(live, _mm512_sub_epi32(i, lov), sixteen) == live;
    if lo < 0 || !(inside(i0) && inside(i1)) {
        return None;
    }
    let a = l.origin as i64 + jm as i64 * l.stride as i64 + lo as i64;
    let row = |k: i64| {
        let r = a + k * l.stride as i64;
        (r >= 0 && r as usize + 16 <= len).then_some(r as usize)
    };
    Some(([row(0)?, row(1)?, row(2)?], lo, jv))
}

/// Texels a and a + 1 for the sixteen indices `a` (each in [0, len − 2]) by two 64-bit
/// gathers of eight pairs — half the elements of two 32-bit gathers, which is what costs on
/// Zen 4 — split into (tex[a], tex[a + 1]) vectors by two permutes.
#[target_feature(enable = "avx512f")]
unsafe fn pairs(a: __m512i, base: *const i32) -> (__m512i, __m512i) {
    // SAFETY: the caller's contract: each pair a, a + 1 of the lanes lies inside the storage at `base`
    // (checked by the caller against `pair_last`); this function has AVX-512 F.
    unsafe {
        let b = base as *const i64;
        let g0 = _mm512_i32gather_epi64::<4>(_mm512_castsi512_si256(a), b);
        let g1 = _mm512_i32gather_epi64::<4>(_mm512_extracti64x4_epi64::<1>(a), b);
        let even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
        let odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
        (_mm512_permutex2var_epi32(g0, even, g1), _mm512_permutex2var_epi32(g0, odd, g1))
    }
}

#[target_feature(enable = "avx512f,avx512bw")]
fn body<const REP: bool, const NPOT: bool, const ONE_T: bool>(l: &Lvl, c: &TexCoords, n16: usize, out: &mut [u32; CHUNK]) {
    // SAFETY: Block16's methods need AVX-512 F/BW, which this function has.
    let Some(b) = (unsafe { Block16::new(l) }) else { return };
    let k = b.k;
    let row_t = lanes::axis::<Avx512, REP, NPOT>(k, k.splat_f(c.t[0]), l.h, l.hf);
    let row_w = k.weights(row_t.2);
    let mut q = 0;
    while q < n16 {
        let s = lanes::axis::<Avx512, REP, NPOT>(k, k.load_f(&c.s[q..]), l.w, l.wf);
        let (t, wt) = if ONE_T {
            (row_t, row_w)
        } else {
            let t = lanes::axis::<Avx512, REP, NPOT>(k, k.load_f(&c.t[q..]), l.h, l.hf);
            (t, k.weights(t.2))
        };
        // SAFETY: Block16 as above; 64 bytes into a slice of sixteen u32.
        unsafe { _mm512_storeu_si512(out[q..q + 16].as_mut_ptr() as *mut _, b.filter::<false>(s, (t.0, t.1), wt, ONE_T, 0xFFFF)) };
        q += 16;
    }
}

/// The bilinear of sixteen fragments on one level: [`body`]'s step, also taken by the
/// whole-triangle textured path (`fragment::tex_poly`) one block at a time. Lanes outside
/// `live` get some texels (every index is clamped into the storage) and are only ignored
/// when choosing between the window and the gathers, which read the same texels.
pub(crate) struct Block16<'a> {
    /// Made by `new`, whose contract is that the CPU has AVX-512 F/BW.
    k: Avx512,
    l: &'a Lvl,
    tex: &'a [u32],
    last: __m512i,
    pair_last: __m512i,
    stride: __m512i,
    origin: __m512i,
}

impl<'a> Block16<'a> {
    /// None for an empty level (a contract breach: nothing is sampled). Like the other
    /// methods, always inlined (into callers compiled with AVX-512 F/BW, which is what makes
    /// calling them sound).
    #[inline(always)]
    pub(crate) unsafe fn new(l: &'a Lvl) -> Option<Block16<'a>> {
        let tex: &[u32] = &l.texels.texels;
        if tex.is_empty() {
            return None;
        }
        // SAFETY: (every intrinsic in these methods): the caller has AVX-512 F/BW.
        unsafe { Some(Block16 {
            k: Avx512(()),
            l,
            tex,
            last: _mm512_set1_epi32(tex.len() as i32 - 1),
            pair_last: _mm512_set1_epi32(tex.len() as i32 - 2),
            stride: _mm512_set1_epi32(l.stride as i32),
            origin: _mm512_set1_epi32(l.origin as i32),
        }) }
    }

    /// Texels of coordinates (s, t): the level's axes, then [`Block16::filter`].
    #[inline(always)]
    pub(crate) unsafe fn at<const REP: bool, const NPOT: bool>(&self, s: __m512, t: __m512, live: __mmask16) -> __m512i {
        let l = self.l;
        // SAFETY: the caller has AVX-512 F/BW (this method's contract).
        unsafe {
            let k = self.k;
            let s = lanes::axis::<Avx512, REP, NPOT>(k, s, l.w, l.wf);
            let t = lanes::axis::<Avx512, REP, NPOT>(k, t, l.h, l.hf);
            self.filter::<true>(s, (t.0, t.1), k.weights(t.2), false, live)
        }
    }

    /// `s`: (i0, i1, weight) of each lane, `t`: (j0, j1), `wt`: the t weights by `Lanes::weights`;
    /// `one_row`: every lane is known to read the same row pair. `ROWS3`: the window is
    /// [`window3`]'s (the textured path's blocks over two rows), else [`window16`]'s.
    #[inline(always)]
    unsafe fn filter<const ROWS3: bool>(&self, s: (__m512i, __m512i, __m512i), t: (__m512i, __m512i), wt: __m512i, one_row: bool, live: __mmask16) -> __m512i {
        // SAFETY: the caller has AVX-512 F/BW (this method's contract, as `new`'s); the loads are
        // bounded by `window3` / `window16` and the gathers' indices are clamped, as noted below.
        unsafe {
            let (l, tex) = (self.l, self.tex);
            let base = tex.as_ptr() as *const i32;
            let zero = _mm512_setzero_si512();
            let ((i0, i1, ws), (j0, j1)) = (s, t);
            // The first live lane's value in every lane.
            let first = _mm512_set1_epi32(live.trailing_zeros().min(15) as i32);
            let same = |v: __m512i| _mm512_mask_cmpeq_epi32_mask(live, v, _mm512_permutexvar_epi32(first, v)) == live;
            let window = if !ROWS3 && (one_row || (same(j0) && same(j1))) {
                let row = |j: __m512i| l.origin as i64 + _mm512_cvtsi512_si32(_mm512_permutexvar_epi32(first, j)) as i64 * l.stride as i64;
                window16(row(j0), row(j1), i0, i1, live, tex.len())
            } else {
                None
            };
            let rows3 = if ROWS3 { window3(l, j0, j1, i0, i1, live, tex.len()) } else { None };
            let (t00, t10, t01, t11) = match (rows3, window) {
                (Some(([a, b, c], lo, jm)), _) => {
                    #[cfg(test)]
                    ROWS3_BLOCKS.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                    // SAFETY: `window3` checked each row's a + 16 ≤ tex.len().
                    let load = |a: usize| _mm512_loadu_si512(tex.as_ptr().add(a) as *const _);
                    let (ra, rb, rc) = (load(a), load(b), load(c));
                    let lo = _mm512_set1_epi32(lo);
                    let (k0, k1) = (_mm512_sub_epi32(i0, lo), _mm512_sub_epi32(i1, lo));
                    // Bit 4 of a two-table permute's index picks the second row: row j0 from
                    // (J, J + 1), row j1 = j0 + 1 from (J + 1, J + 2).
                    let sel = _mm512_slli_epi32::<4>(_mm512_sub_epi32(j0, jm));
                    let (k0, k1) = (_mm512_or_si512(k0, sel), _mm512_or_si512(k1, sel));
                    (
                        _mm512_permutex2var_epi32(ra, k0, rb),
                        _mm512_permutex2var_epi32(ra, k1, rb),
                        _mm512_permutex2var_epi32(rb, k0, rc),
                        _mm512_permutex2var_epi32(rb, k1, rc),
                    )
                }
                (None, Some((a0, a1, lo))) => {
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
                (None, None) => {
                    let last = self.last;
                    let g = |r: __m512i, i: __m512i| {
                        let idx = _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(r, i), zero), last);
                        _mm512_i32gather_epi32::<4>(idx, base)
                    };
                    let r0 = _mm512_add_epi32(self.origin, _mm512_mullo_epi32(j0, self.stride));
                    let r1 = _mm512_add_epi32(self.origin, _mm512_mullo_epi32(j1, self.stride));
                    let (a0, a1) = (_mm512_add_epi32(r0, i0), _mm512_add_epi32(r1, i0));
                    // Pairs (i0, i0 + 1) need both texels inside the storage: a in [0, len − 2]
                    // (in every lane: the pair gathers are not masked).
                    let out_of = |a: __m512i| _mm512_cmplt_epi32_mask(a, zero) | _mm512_cmpgt_epi32_mask(a, self.pair_last);
                    if out_of(a0) | out_of(a1) == 0 {
                        let (t00, mut t10) = pairs(a0, base);
                        let (t01, mut t11) = pairs(a1, base);
                        // Lanes whose right texel is not the next one (i0 = w − 1: REPEAT's wrap to
                        // column 0, CLAMP_TO_EDGE's i1 = i0; a 1-texel-wide level): that texel by
                        // a masked gather, clamped as `g` does.
                        let fix = _mm512_cmpneq_epi32_mask(i1, _mm512_add_epi32(i0, _mm512_set1_epi32(1)));
                        if fix != 0 {
                            let idx = |r: __m512i| _mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(r, i1), zero), last);
                            t10 = _mm512_mask_i32gather_epi32::<4>(t10, fix, idx(r0), base);
                            t11 = _mm512_mask_i32gather_epi32::<4>(t11, fix, idx(r1), base);
                        }
                        (t00, t10, t01, t11)
                    } else {
                        (g(r0, i0), g(r0, i1), g(r1, i0), g(r1, i1))
                    }
                }
            };
            lanes::bilerp(self.k, [t00, t10, t01, t11], self.k.weights(ws), wt)
        }
    }
}

/// The faces of a cube map's level 0 as one texel space for [`cube_bilinear_avx512`]: face
/// f's texel i is element `off[f] + i` counted from face 0's first texel (u32 elements, so
/// 64-bit: the faces may lie in different heaps). Some when every face has the same layout
/// (size, stride, origin, storage length).
pub(crate) fn cube_offsets(faces: &[Vec<Lvl>]) -> Option<[i64; 6]> {
    let l0 = faces.first()?.first()?;
    let len = l0.texels.texels.len();
    if faces.len() != 6 || len == 0 || len > i32::MAX as usize {
        return None;
    }
    let base = l0.texels.texels.as_ptr() as i64;
    let mut off = [0i64; 6];
    for (f, o) in faces.iter().zip(off.iter_mut()) {
        let l = f.first()?;
        if (l.w, l.h, l.stride, l.origin, l.texels.texels.len()) != (l0.w, l0.h, l0.stride, l0.origin, len) {
            return None;
        }
        // Texels are u32 (4-byte aligned): the byte distance is a multiple of 4.
        *o = (l.texels.texels.as_ptr() as i64).wrapping_sub(base) / 4;
    }
    Some(off)
}

/// Bilinear on cube face coordinates (s, t) with each fragment's own face (`face`), level 0
/// of every face, sixteen fragments per step whatever their faces — instead of a batch per
/// face, whose last blocks are partly empty. The same texels and weights as
/// [`level_bilinear_avx512`] on each face: the same axis, lerp and pair gathers; the gathers
/// take 64-bit element numbers, the face's offset (`cube_offsets`) plus the in-face index
/// once that index is known to lie inside the face's storage (else the face's clamped
/// index, as in `body`), so that each reads its own face's texels.
fn cube_bilinear_avx512<const REP: bool, const NPOT: bool>(faces: &[Vec<Lvl>], off: &[i64; 6], face: &[u8; CHUNK], c: &TexCoords, n: usize, out: &mut [u32; CHUNK]) {
    let n16 = ((n + 15) & !15).min(CHUNK);
    // SAFETY: reached only through `cube_bilinear`, which takes the Avx512 token and pairs
    // the function with `cube_offsets` of these faces (Inner keeps the two together). Lanes n..n16 hold stale faces (0..5) and coordinates:
    // every index is clamped into its face, and their results are never read.
    unsafe { cube_body::<REP, NPOT>(faces, off, face, c, n16, out) }
}

/// 64-bit element numbers (two halves of eight) of in-face indices `a` on faces with
/// element offsets `fo`.
#[target_feature(enable = "avx512f")]
fn wide(a: __m512i, fo: (__m512i, __m512i)) -> (__m512i, __m512i) {
    (
        _mm512_add_epi64(_mm512_cvtepi32_epi64(_mm512_castsi512_si256(a)), fo.0),
        _mm512_add_epi64(_mm512_cvtepi32_epi64(_mm512_extracti64x4_epi64::<1>(a)), fo.1),
    )
}

/// [`pairs`] at 64-bit element numbers.
#[target_feature(enable = "avx512f")]
unsafe fn pairs_wide(ix: (__m512i, __m512i), base: *const i32) -> (__m512i, __m512i) {
    // SAFETY: as for `pairs`, at the 64-bit element numbers the caller made from in-face indices
    // checked against `pair_last` and the faces' offsets.
    unsafe {
        let b = base as *const i64;
        let (g0, g1) = (_mm512_i64gather_epi64::<4>(ix.0, b), _mm512_i64gather_epi64::<4>(ix.1, b));
        let even = _mm512_setr_epi32(0, 2, 4, 6, 8, 10, 12, 14, 16, 18, 20, 22, 24, 26, 28, 30);
        let odd = _mm512_add_epi32(even, _mm512_set1_epi32(1));
        (_mm512_permutex2var_epi32(g0, even, g1), _mm512_permutex2var_epi32(g0, odd, g1))
    }
}

/// Texels at 64-bit element numbers for the lanes of `mask`, `src`'s elsewhere.
#[target_feature(enable = "avx512f")]
unsafe fn gather_wide(src: __m512i, mask: u16, ix: (__m512i, __m512i), base: *const i32) -> __m512i {
    // SAFETY: the caller's contract: the element numbers of the `mask` lanes address texels of the
    // faces (clamped in-face indices plus the faces' offsets).
    unsafe {
        let lo = _mm512_mask_i64gather_epi32::<4>(_mm512_castsi512_si256(src), mask as u8, ix.0, base);
        let hi = _mm512_mask_i64gather_epi32::<4>(_mm512_extracti64x4_epi64::<1>(src), (mask >> 8) as u8, ix.1, base);
        _mm512_inserti64x4::<1>(_mm512_castsi256_si512(lo), hi)
    }
}

#[target_feature(enable = "avx512f,avx512bw")]
unsafe fn cube_body<const REP: bool, const NPOT: bool>(faces: &[Vec<Lvl>], off: &[i64; 6], face: &[u8; CHUNK], c: &TexCoords, n16: usize, out: &mut [u32; CHUNK]) {
    // SAFETY: the caller's contract: `off` is `cube_offsets` of these faces; the loads and stores are
    // of slices of sixteen values; CubeBlock16 needs AVX-512 F/BW, which this function has.
    unsafe {
        let Some(b) = CubeBlock16::new(faces, off) else { return };
        let mut q = 0;
        while q < n16 {
            let (s, t) = (_mm512_loadu_ps(c.s[q..q + 16].as_ptr()), _mm512_loadu_ps(c.t[q..q + 16].as_ptr()));
            let f: &[u8; 16] = face[q..q + 16].try_into().unwrap();
            _mm512_storeu_si512(out[q..q + 16].as_mut_ptr() as *mut _, b.at::<REP, NPOT>(s, t, f));
            q += 16;
        }
    }
}

/// [`cube_body`]'s step: the bilinear of sixteen fragments on their own faces' level 0, also
/// taken by the whole-triangle textured path (`fragment::tex_poly`) one block at a time.
pub(crate) struct CubeBlock16<'a> {
    /// Made by `new`, whose contract is that the CPU has AVX-512 F/BW.
    k: Avx512,
    l: &'a Lvl,
    base: *const i32,
    last: __m512i,
    pair_last: __m512i,
    offs: __m512i,
    stride: __m512i,
    origin: __m512i,
}

impl<'a> CubeBlock16<'a> {
    /// `off`: the faces' element offsets ([`cube_offsets`] of these faces). None for an
    /// empty face 0. Always inlined, into callers compiled with AVX-512 F/BW.
    #[inline(always)]
    pub(crate) unsafe fn new(faces: &'a [Vec<Lvl>], off: &[i64; 6]) -> Option<CubeBlock16<'a>> {
        // SAFETY: the caller has AVX-512 F/BW (this method's contract).
        unsafe {
            let l = faces.first()?.first()?;
            let tex: &[u32] = &l.texels.texels;
            if tex.is_empty() {
                return None;
            }
            Some(CubeBlock16 {
                k: Avx512(()),
                l,
                base: tex.as_ptr() as *const i32,
                last: _mm512_set1_epi32(tex.len() as i32 - 1),
                pair_last: _mm512_set1_epi32(tex.len() as i32 - 2),
                offs: _mm512_setr_epi64(off[0], off[1], off[2], off[3], off[4], off[5], 0, 0),
                stride: _mm512_set1_epi32(l.stride as i32),
                origin: _mm512_set1_epi32(l.origin as i32),
            })
        }
    }

    /// Face coordinates (s, t) of sixteen fragments on faces `face` (each 0..5).
    #[inline(always)]
    pub(crate) unsafe fn at<const REP: bool, const NPOT: bool>(&self, s: __m512, t: __m512, face: &[u8; 16]) -> __m512i {
        // SAFETY: the caller has AVX-512 F/BW (this method's contract); the face loads are of slices of
        // eight bytes; the gathers' indices are checked or clamped as in `Block16::filter`, plus
        // the faces' offsets (`cube_offsets`, given to `new`).
        unsafe {
            let l = self.l;
            let (base, last, zero) = (self.base, self.last, _mm512_setzero_si512());
            let k = self.k;
            let (i0, i1, ws) = lanes::axis::<Avx512, REP, NPOT>(k, s, l.w, l.wf);
            let (j0, j1, wt) = lanes::axis::<Avx512, REP, NPOT>(k, t, l.h, l.hf);
            let wt = k.weights(wt);
            // Each lane's face offset (only 0..5 are ever stored; 6 and 7 would read 0: face 0).
            let fb = |k: usize| _mm512_cvtepu8_epi64(_mm_loadl_epi64(face[k..k + 8].as_ptr() as *const __m128i));
            let fo = (_mm512_permutexvar_epi64(fb(0), self.offs), _mm512_permutexvar_epi64(fb(8), self.offs));
            let r0 = _mm512_add_epi32(self.origin, _mm512_mullo_epi32(j0, self.stride));
            let r1 = _mm512_add_epi32(self.origin, _mm512_mullo_epi32(j1, self.stride));
            let (a0, a1) = (_mm512_add_epi32(r0, i0), _mm512_add_epi32(r1, i0));
            let clamped = |r: __m512i, i: __m512i| wide(_mm512_min_epi32(_mm512_max_epi32(_mm512_add_epi32(r, i), zero), last), fo);
            let out_of = |a: __m512i| _mm512_cmplt_epi32_mask(a, zero) | _mm512_cmpgt_epi32_mask(a, self.pair_last);
            let (t00, t10, t01, t11) = if out_of(a0) | out_of(a1) == 0 {
                let (t00, mut t10) = pairs_wide(wide(a0, fo), base);
                let (t01, mut t11) = pairs_wide(wide(a1, fo), base);
                // Lanes whose right texel is not the next one (as in `Block16::filter`).
                let fix = _mm512_cmpneq_epi32_mask(i1, _mm512_add_epi32(i0, _mm512_set1_epi32(1)));
                if fix != 0 {
                    t10 = gather_wide(t10, fix, clamped(r0, i1), base);
                    t11 = gather_wide(t11, fix, clamped(r1, i1), base);
                }
                (t00, t10, t01, t11)
            } else {
                let g = |r: __m512i, i: __m512i| gather_wide(zero, 0xFFFF, clamped(r, i), base);
                (g(r0, i0), g(r0, i1), g(r1, i0), g(r1, i1))
            };
            lanes::bilerp(k, [t00, t10, t01, t11], k.weights(ws), wt)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::{Filter, Params, Target, Wrap};

    /// `Block16::at` with some lanes dead: the live ones equal the scalar filter, also when
    /// only the live lanes read one row pair (the window) and the dead ones — the first
    /// among them — lie elsewhere, or hold NaN and huge values.
    #[test]
    fn block16_live_lanes_match_scalar() {
        if crate::simd::isa().avx512().is_none() {
            return println!("SKIPPED: no AVX-512 on this CPU");
        }
        let mut rnd = crate::texture::sample::tests::xorshift(0x0DDB_1A5E_5BAD_5EEDu64);
        let (mut windows, mut checked) = (0, 0);
        let rows3 = ROWS3_BLOCKS.load(std::sync::atomic::Ordering::Relaxed);
        for (w, h, wrap) in [(16u32, 16u32, Wrap::Repeat), (32, 8, Wrap::Repeat), (12, 5, Wrap::Repeat), (24, 10, Wrap::ClampToEdge), (1, 1, Wrap::Repeat), (64, 64, Wrap::ClampToEdge)] {
            let tex = crate::texture::sample::tests::level(w, h, 0, (0..w * h).map(|_| rnd() as u32).collect());
            let p = Params { min_filter: Filter::Linear, mag_filter: Filter::Linear, wrap: [wrap; 3], ..Params::default() };
            let k = Sampler::new(Target::T2D, &p, vec![vec![tex]], false);
            let (kind, l0) = k.block16().expect("a single bilinear level");
            let pot = w.is_power_of_two() && h.is_power_of_two();
            assert_eq!(kind, match (wrap, pot) {
                (Wrap::Repeat, true) => Block16Wrap::RepeatPot,
                (Wrap::Repeat, false) => Block16Wrap::RepeatNpot,
                _ => Block16Wrap::Edge,
            });
            for round in 0..2000 {
                let live = (rnd() as u16) | 1 << (rnd() % 16);
                // Live lanes: one t (one row pair) most rounds, s in small steps; dead lanes
                // anywhere.
                let t0 = (rnd() % 4000) as f32 / 1000.0 - 2.0;
                let s0 = (rnd() % 4000) as f32 / 1000.0 - 2.0;
                let ds = (rnd() % 100) as f32 / (400.0 * w as f32);
                let odd = [f32::NAN, 1e30, -7.5, 3.25];
                let split = (rnd() % 16) as usize;
                let mut st = [[0f32; 16]; 2];
                for i in 0..16 {
                    if live >> i & 1 == 1 {
                        st[0][i] = s0 + ds * i as f32;
                        st[1][i] = match round % 4 {
                            0 => t0 + (rnd() % 100) as f32 / 300.0,
                            // Two neighbouring row pairs (a block over two rows of a
                            // triangle): the three-row window.
                            1 if i >= split => t0 + 1.0 / h as f32,
                            _ => t0,
                        };
                    } else {
                        st[0][i] = odd[rnd() as usize % 4];
                        st[1][i] = odd[rnd() as usize % 4];
                    }
                }
                // The test is compiled without AVX-512, so the block runs inside a function
                // that enables it.
                #[target_feature(enable = "avx512f,avx512bw")]
                unsafe fn run(l: &Lvl, kind: Block16Wrap, st: &[[f32; 16]; 2], live: u16) -> [u32; 16] {
                    // SAFETY: this function has AVX-512 F/BW (Block16's contract); the loads are of the two
                    // sixteen-value arrays of `st`; a vector of sixteen u32 is [u32; 16].
                    unsafe {
                        let b = Block16::new(l).unwrap();
                        let (s, t) = (_mm512_loadu_ps(st[0].as_ptr()), _mm512_loadu_ps(st[1].as_ptr()));
                        let v = match kind {
                            Block16Wrap::RepeatPot => b.at::<true, false>(s, t, live),
                            Block16Wrap::RepeatNpot => b.at::<true, true>(s, t, live),
                            Block16Wrap::Edge => b.at::<false, false>(s, t, live),
                        };
                        std::mem::transmute(v)
                    }
                }
                // SAFETY: AVX-512 checked at the start of the test.
                let got = unsafe { run(l0, kind, &st, live) };
                if round % 4 != 0 {
                    windows += 1;
                }
                for i in (0..16).filter(|i| live >> i & 1 == 1) {
                    let want = match kind {
                        Block16Wrap::RepeatPot => linear::<REPEAT, REPEAT, true, true>(l0, 0, st[0][i], st[1][i]),
                        Block16Wrap::RepeatNpot => linear::<REPEAT, REPEAT, false, true>(l0, 0, st[0][i], st[1][i]),
                        Block16Wrap::Edge => linear::<EDGE, EDGE, true, true>(l0, 0, st[0][i], st[1][i]),
                    };
                    assert_eq!(got[i], want, "{w}×{h} {wrap:?} lane {i} live {live:016b} s={} t={}", st[0][i], st[1][i]);
                    checked += 1;
                }
            }
        }
        assert!(windows > 5000 && checked > 50_000, "{windows} one-row blocks, {checked} lanes");
        let rows3 = ROWS3_BLOCKS.load(std::sync::atomic::Ordering::Relaxed) - rows3;
        assert!(rows3 > 3000, "{rows3} blocks through the three-row window");
    }

    /// The AVX-512 `Lanes::lerp16` equals llvmpipe's formula for every a, b (0..=255) and w
    /// (0..=255).
    #[test]
    fn lerp_mulhrs_is_exact() {
        let Some(k) = crate::simd::isa().avx512() else {
            return println!("SKIPPED: no AVX-512 on this CPU");
        };
        // a·256 + (b − a)·w + 128 = a·(256 − w) + b·w + 128 ≥ 0: no overflow in i32.
        let reference = |a: u16, b: u16, w: u16| ((a as i32 * 256 + (b as i32 - a as i32) * w as i32 + 128) >> 8) as u16 & 0xFF;
        let mut checked = 0;
        for w in 0..256u16 {
            for a in 0..256u16 {
                for b0 in (0..256u16).step_by(32) {
                    let b: [u16; 32] = std::array::from_fn(|k| b0 + k as u16);
                    // SAFETY: AVX-512 F/BW checked above.
                    let got: [u16; 32] = unsafe {
                        let wv = _mm512_set1_epi16((w << 7) as i16);
                        std::mem::transmute(k.lerp16(_mm512_set1_epi16(a as i16), _mm512_loadu_si512(b.as_ptr() as *const _), wv))
                    };
                    for k in 0..32 {
                        assert_eq!(got[k], reference(a, b[k], w), "a {a} b {} w {w}", b[k]);
                        checked += 1;
                    }
                }
            }
        }
        assert_eq!(checked, 1 << 24);
    }
}

/// The depth-comparison level function (`simd::sample::DepthLevelFn`) at sixteen lanes, the
/// body written once over Lanes (simd/sample.rs), for DEPTH_TEXTURE_MODE `mode` (0 LUMINANCE,
/// 1 INTENSITY, 2 ALPHA).
pub(crate) fn depth_nearest(_: Avx512, mode: u8) -> crate::simd::sample::DepthLevelFn {
    match mode {
        0 => dnear::<0>,
        1 => dnear::<1>,
        _ => dnear::<2>,
    }
}
crate::simd::sample::level_fns!(@depth dnear, Avx512, "avx512f,avx512bw,avx512vl,avx2");
