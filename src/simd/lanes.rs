//! The lane abstraction: one trait, [`Lanes`], for a vector of N f32 and N i32 lanes at one
//! level — 4 (portable, SSE2), 8 (AVX2), 16 (AVX-512) — and the lane math of the texture
//! kernels written once over it: the wrap of a coordinate, the 8-bit weights, the lerp of
//! packed RGBA8 texels.
//!
//! Design (tiny-skia's `wide/` is the model, with run-time levels instead of cfg):
//! - A `Lanes` value is a level's token ([`super::Portable`], [`super::Sse2`],
//!   [`super::Avx2`], [`super::Avx512`]), so an operation is a safe method: holding the token
//!   proves the CPU runs its instructions. The vector types are plain data.
//! - Every method is `#[inline(always)]`; a kernel generic over `L: Lanes` is compiled for a
//!   level by calling it from that level's `#[target_feature]` entry (`simd/<isa>/sample.rs`),
//!   so the intrinsics inline into code compiled for the level.
//! - Each operation is defined lane for lane as the scalar code computes it (the float
//!   operations of IEEE f32, `max`/`min` as x86's maxps/minps: `a > b ? a : b`, so a NaN in
//!   `a` gives `b`; `round` half to even; 16-bit lerps modulo 2^16), so every level gives
//!   the scalar filter's bits (simd/sample_tests.rs checks each level against it).
//! - A level overrides a method where its instructions do better, with the same result:
//!   AVX-512's lerp by `vpmulhrsw`, AVX2's fetch of a magnified row by one load and permutes.

use crate::texture::sample::Lvl;

/// N lanes of f32 ([`Lanes::F`]) and of i32 ([`Lanes::I`], also N packed RGBA8 pixels or 2N
/// 16-bit halves) with the operations the texture kernels take; see the module note.
pub(crate) trait Lanes: Copy {
    /// Lanes per vector.
    const N: usize;
    type F: Copy;
    type I: Copy;
    /// A lane mask: what comparisons give and [`Lanes::select_i`] takes.
    type M: Copy;

    fn splat_f(self, x: f32) -> Self::F;
    fn splat_i(self, x: i32) -> Self::I;
    /// The first N values of `v` (at least N long).
    fn load_f(self, v: &[f32]) -> Self::F;
    /// Into the first N values of `out` (at least N long).
    fn store_u(self, v: Self::I, out: &mut [u32]);

    fn add_f(self, a: Self::F, b: Self::F) -> Self::F;
    fn mul_f(self, a: Self::F, b: Self::F) -> Self::F;
    /// Each integer lane as f32 (cvtdq2ps: exact below 2^24, rounded to nearest above).
    fn to_f(self, a: Self::I) -> Self::F;
    /// a < b per lane (false where either is NaN).
    fn lt_f(self, a: Self::F, b: Self::F) -> Self::M;
    /// The bits of each f32 lane.
    fn bits(self, a: Self::F) -> Self::I;
    /// `a > b ? a : b` per lane (NaN in `a` gives `b`).
    fn max_f(self, a: Self::F, b: Self::F) -> Self::F;
    /// `a < b ? a : b` per lane (NaN in `a` gives `b`).
    fn min_f(self, a: Self::F, b: Self::F) -> Self::F;
    /// s − ⌊s⌋ where |s| < 2^23, else 0 (integers, ±Inf and NaN): REPEAT's reduction.
    fn frac(self, s: Self::F) -> Self::F;
    /// Round half to even to i32 (the values here are far inside i32's range).
    fn round_i(self, x: Self::F) -> Self::I;
    /// Truncate to i32 (as above).
    fn trunc_i(self, x: Self::F) -> Self::I;

    fn add_i(self, a: Self::I, b: Self::I) -> Self::I;
    fn sub_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// Low 32 bits of the product.
    fn mul_i(self, a: Self::I, b: Self::I) -> Self::I;
    fn and_i(self, a: Self::I, b: Self::I) -> Self::I;
    fn or_i(self, a: Self::I, b: Self::I) -> Self::I;
    fn min_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// −1 where a > b (signed), else 0.
    fn gt_i(self, a: Self::I, b: Self::I) -> Self::I;
    /// `a` where `m`, else `b`.
    fn select_i(self, m: Self::M, a: Self::I, b: Self::I) -> Self::I;
    /// The comparison of glDepthFunc (`CompareFunc::test`, by its discriminant `F`: NEVER,
    /// LESS, EQUAL, LEQUAL, GREATER, NOTEQUAL, GEQUAL, ALWAYS) of incoming `a` against stored
    /// `b`, on unsigned lanes.
    #[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))] // by the AVX-512 kernels
    fn cmp_u<const F: u8>(self, a: Self::I, b: Self::I) -> Self::M;
    /// Arithmetic shift right by 8.
    fn sra8(self, a: Self::I) -> Self::I;
    /// Logical shifts by 8 of each 32-bit lane.
    fn srl8(self, a: Self::I) -> Self::I;
    fn sll8(self, a: Self::I) -> Self::I;

    /// A pixel's 8-bit weight (0..=255 in each 32-bit lane) in the form [`Lanes::lerp16`]
    /// takes, for both 16-bit halves of the lane.
    fn weights(self, w: Self::I) -> Self::I {
        self.or_i(w, self.sll8(self.sll8(w)))
    }
    /// Per 16-bit half (a, b ≤ 255, w from [`Lanes::weights`]): the quotient of
    /// (256·a + (b − a)·w + 128) by 256 computed modulo 2^16 — llvmpipe's lerp
    /// (a·(256 − w) + b·w + 128) >> 8, since the sum lies in [128, 65408] (test
    /// `lerp_one_multiply`).
    fn lerp16(self, a: Self::I, b: Self::I, w: Self::I) -> Self::I;

    /// `tex[idx]` per lane, each index clamped into [0, tex.len() − 1] first (0 for an
    /// empty `tex`), so that no value reads outside the storage.
    fn gather(self, tex: &[u32], idx: Self::I) -> Self::I;

    /// The four texels (i0, j0), (i1, j0), (i0, j1), (i1, j1) of each lane's bilinear on
    /// level `l` (indices inside the level, as [`axis`] gives them), every storage index
    /// clamped into the storage; `one_row`: the j are known to be equal across lanes.
    #[inline(always)]
    fn quad(self, l: &Lvl, tex: &[u32], i: (Self::I, Self::I), j: (Self::I, Self::I), one_row: bool) -> [Self::I; 4] {
        let _ = one_row;
        let (r0, r1) = (self.row(l, j.0), self.row(l, j.1));
        [self.texel(tex, r0, i.0), self.texel(tex, r0, i.1), self.texel(tex, r1, i.0), self.texel(tex, r1, i.1)]
    }

    /// The storage index of column 0 of rows `j` of level `l`.
    #[inline(always)]
    fn row(self, l: &Lvl, j: Self::I) -> Self::I {
        self.add_i(self.splat_i(l.origin as i32), self.mul_i(j, self.splat_i(l.stride as i32)))
    }

    /// `tex[r + i]` with the index clamped into the storage ([`Lanes::gather`]).
    #[inline(always)]
    fn texel(self, tex: &[u32], r: Self::I, i: Self::I) -> Self::I {
        self.gather(tex, self.add_i(r, i))
    }

    /// [`rep`]; a level may do it in fewer instructions.
    #[inline(always)]
    fn rep(self, i: Self::I, n: i32) -> Self::I {
        rep(self, i, n)
    }
}

/// `rep::<false>` of texture/sample: i < 0 → i + n, then i ≥ n → i − n (REPEAT on a size
/// that is not a power of two, for i in [−1, n]).
#[inline(always)]
pub(crate) fn rep<L: Lanes>(k: L, i: L::I, n: i32) -> L::I {
    let nv = k.splat_i(n);
    let i = k.add_i(i, k.and_i(nv, k.gt_i(k.splat_i(0), i)));
    k.sub_i(i, k.and_i(nv, k.gt_i(i, k.splat_i(n - 1))))
}

/// LINEAR along one axis of `n` texels (`nf` = n as f32), as `lin_axis` of texture/sample:
/// (i0, i1, weight of i1 in 0..=255). `REP`: REPEAT (`NPOT`: n not a power of two), else
/// CLAMP_TO_EDGE. Fixed point as llvmpipe: round_half_even(u·256) − 128.
#[inline(always)]
pub(crate) fn axis<L: Lanes, const REP: bool, const NPOT: bool>(k: L, s: L::F, n: i32, nf: f32) -> (L::I, L::I, L::I) {
    let nfv = k.splat_f(nf);
    let u = if REP {
        k.mul_f(k.frac(s), nfv)
    } else {
        // max first: a NaN coordinate gives 0.5 (f32::max drops NaN).
        k.min_f(k.max_f(k.mul_f(s, nfv), k.splat_f(0.5)), k.splat_f(nf - 0.5))
    };
    let v = k.sub_i(k.round_i(k.mul_f(u, k.splat_f(256.0))), k.splat_i(128));
    let i0 = k.sra8(v);
    let w = k.and_i(v, k.splat_i(255));
    let i1 = k.add_i(i0, k.splat_i(1));
    if REP && NPOT {
        (k.rep(i0, n), k.rep(i1, n), w)
    } else if REP {
        let m = k.splat_i(n - 1);
        (k.and_i(i0, m), k.and_i(i1, m), w)
    } else {
        (i0, k.min_i(i1, k.splat_i(n - 1)), w)
    }
}

/// NEAREST along one axis, as `near_axis` of texture/sample (wraps as [`axis`]).
#[inline(always)]
pub(crate) fn near_axis<L: Lanes, const REP: bool, const NPOT: bool>(k: L, s: L::F, n: i32, nf: f32) -> L::I {
    let nfv = k.splat_f(nf);
    if REP {
        let i = k.trunc_i(k.mul_f(k.frac(s), nfv));
        if NPOT {
            k.rep(i, n)
        } else {
            k.and_i(i, k.splat_i(n - 1))
        }
    } else {
        k.trunc_i(k.min_f(k.max_f(k.mul_f(s, nfv), k.splat_f(0.0)), k.splat_f(nf - 1.0)))
    }
}

/// Window depth z in the fixed point of a buffer of at most 24 bits whose largest value is
/// `maxf` (2^bits − 1, exact in f32): convert::depth_fixed_narrow's rule, of which this is the
/// one definition (the one-lane instance is that function). v = sat01(z)·max, rounded half to
/// even by reading the bits: below 2^23 the sum v + 2^23 has bits 0x4B00_0000 + round(v) (a
/// carry into the exponent at round(v) = 2^23 gives the same); from 2^23 on, v's own bits are
/// 0x4B00_0000 + (v − 2^23). NaN gives 0 (`max_f` drops it).
#[inline(always)]
pub(crate) fn depth_unorm<L: Lanes>(k: L, z: L::F, maxf: L::F) -> L::I {
    let two23 = k.splat_f(8_388_608.0);
    let v = k.mul_f(k.min_f(k.max_f(z, k.splat_f(0.0)), k.splat_f(1.0)), maxf);
    let rounded = k.sub_i(k.bits(k.add_f(v, two23)), k.splat_i(0x4B00_0000));
    let exact = k.sub_i(k.bits(v), k.splat_i(0x4A80_0000));
    k.select_i(k.lt_f(v, two23), rounded, exact)
}

/// A colour component as unorm8 (convert::unorm8, its one-lane instance): sat01(c)·255
/// rounded half to even by adding 2^23, the byte in the low eight bits of each lane (the
/// upper bits are the sum's exponent, for callers that mask as they pack). NaN gives 0.
#[inline(always)]
pub(crate) fn unorm8_bits<L: Lanes>(k: L, c: L::F) -> L::I {
    unit8_bits(k, k.min_f(k.max_f(c, k.splat_f(0.0)), k.splat_f(1.0)))
}

/// [`unorm8_bits`] of values already in [0, 1].
#[inline(always)]
pub(crate) fn unit8_bits<L: Lanes>(k: L, v: L::F) -> L::I {
    k.bits(k.add_f(k.mul_f(v, k.splat_f(255.0)), k.splat_f(8_388_608.0)))
}

/// The bilinear of each lane's four RGBA8 texels `t` = [t00, t10, t01, t11] with weights
/// `ws`, `wt` from [`Lanes::weights`]: s first, then t (llvmpipe's order), each channel by
/// [`Lanes::lerp16`] — R and B in the even bytes' 16-bit halves, G and A in the odd ones —
/// and joined again (every channel result is ≤ 255, so the halves do not overlap).
#[inline(always)]
pub(crate) fn bilerp<L: Lanes>(k: L, t: [L::I; 4], ws: L::I, wt: L::I) -> L::I {
    let m = k.splat_i(0x00FF_00FF);
    let ev = |v: L::I| k.and_i(v, m);
    let od = |v: L::I| k.and_i(k.srl8(v), m);
    let re = k.lerp16(k.lerp16(ev(t[0]), ev(t[1]), ws), k.lerp16(ev(t[2]), ev(t[3]), ws), wt);
    let ro = k.lerp16(k.lerp16(od(t[0]), od(t[1]), ws), k.lerp16(od(t[2]), od(t[3]), ws), wt);
    k.or_i(re, k.sll8(ro))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::portable::Portable;
    use crate::simd::{isa, Level};

    /// Lanes 0..N of `k` holding `v[0..N]` (through `gather`, the one way in for integers).
    fn vec_of<L: Lanes>(k: L, v: &[u32]) -> L::I {
        let idx: Vec<f32> = (0..L::N).map(|i| i as f32).collect();
        k.gather(v, k.round_i(k.load_f(&idx)))
    }

    fn lanes_of<L: Lanes>(k: L, v: L::I) -> Vec<u32> {
        let mut out = vec![0u32; L::N];
        k.store_u(v, &mut out);
        out
    }

    /// `lerp16` on `weights` equals llvmpipe's lerp (a·(256 − w) + b·w + 128) >> 8 for every
    /// a, b, w in 0..=255, in both 16-bit halves; returns the values checked.
    fn lerp_exact<L: Lanes>(k: L) -> usize {
        let reference = |a: u32, b: u32, w: u32| (a * (256 - w) + b * w + 128) >> 8;
        let mut checked = 0;
        for w in 0..256u32 {
            let wv = k.weights(k.splat_i(w as i32));
            for a in 0..256u32 {
                // Lane i: b = b0 + i in the low half, 255 − (b0 + i) in the high half; a in
                // the low half, 255 − a in the high one.
                let av = k.splat_i((a | (255 - a) << 16) as i32);
                for b0 in (0..256u32).step_by(L::N) {
                    let b: Vec<u32> = (0..L::N as u32).map(|i| (b0 + i) | (255 - (b0 + i)) << 16).collect();
                    let got = lanes_of(k, k.lerp16(av, vec_of(k, &b), wv));
                    for (i, g) in got.into_iter().enumerate() {
                        let bl = b0 + i as u32;
                        let want = reference(a, bl, w) | reference(255 - a, 255 - bl, w) << 16;
                        assert_eq!(g, want, "{} lanes: a {a} b {bl} w {w}", L::N);
                        checked += 2;
                    }
                }
            }
        }
        checked
    }

    #[test]
    fn lerp_one_multiply() {
        assert_eq!(lerp_exact(Portable), 1 << 25);
        #[cfg(target_arch = "x86_64")]
        for l in isa().levels() {
            let n = match l.level() {
                Level::Sse2 => lerp_exact(l.sse2().unwrap()),
                Level::Avx2 => lerp_exact(l.avx2().unwrap()),
                Level::Avx512 => lerp_exact(l.avx512().unwrap()),
                Level::Scalar => continue,
            };
            assert_eq!(n, 1 << 25, "{:?}", l.level());
        }
    }

    /// The wrap and weights of every level against the scalar filter's `lin_axis` and
    /// `near_axis`, on special and random coordinates (NaN, ±Inf, huge, −0, integers).
    fn axes_match<L: Lanes>(k: L) -> usize {
        use crate::texture::sample::{lin_axis_for_tests as lin, near_axis_for_tests as near};
        let mut s = 0x2545_F491_4F6C_DD1Du64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let special = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, 1e30, -1e30, -0.0, 0.0, 1.0, -1e-10, 8_388_609.0, 0.5, -3.0];
        let mut checked = 0;
        for n in [1i32, 2, 3, 5, 16, 64, 100, 4096] {
            for round in 0..300 {
                let v: Vec<f32> = (0..L::N)
                    .map(|_| {
                        let r = rnd();
                        if round % 3 == 0 { special[(r % special.len() as u64) as usize] } else { (r >> 40) as f32 / (1u64 << 24) as f32 * 8.0 - 4.0 }
                    })
                    .collect();
                let x = k.load_f(&v);
                let nf = n as f32;
                let cases: [(bool, bool); 3] = [(true, false), (true, true), (false, false)];
                for (rep, npot) in cases {
                    if rep && !npot && !(n as u32).is_power_of_two() {
                        continue;
                    }
                    let (i0, i1, w) = match (rep, npot) {
                        (true, false) => axis::<L, true, false>(k, x, n, nf),
                        (true, true) => axis::<L, true, true>(k, x, n, nf),
                        _ => axis::<L, false, false>(k, x, n, nf),
                    };
                    let ni = match (rep, npot) {
                        (true, false) => near_axis::<L, true, false>(k, x, n, nf),
                        (true, true) => near_axis::<L, true, true>(k, x, n, nf),
                        _ => near_axis::<L, false, false>(k, x, n, nf),
                    };
                    let (i0, i1, w, ni) = (lanes_of(k, i0), lanes_of(k, i1), lanes_of(k, w), lanes_of(k, ni));
                    for (l, &c) in v.iter().enumerate() {
                        let want = lin(rep, !npot, c, n, nf);
                        assert_eq!((i0[l] as i32, i1[l] as i32, w[l]), want, "{} lanes: s {c} n {n} rep {rep} npot {npot}", L::N);
                        assert_eq!(ni[l] as i32, near(rep, !npot, c, n, nf), "{} lanes NEAREST: s {c} n {n} rep {rep}", L::N);
                        checked += 1;
                    }
                }
            }
        }
        checked
    }

    #[test]
    fn axes_match_the_scalar_filter() {
        assert!(axes_match(Portable) > 5000);
        #[cfg(target_arch = "x86_64")]
        for l in isa().levels() {
            let n = match l.level() {
                Level::Sse2 => axes_match(l.sse2().unwrap()),
                Level::Avx2 => axes_match(l.avx2().unwrap()),
                Level::Avx512 => axes_match(l.avx512().unwrap()),
                Level::Scalar => continue,
            };
            assert!(n > 5000, "{:?}: {n}", l.level());
        }
    }

    /// `depth_unorm`, `unorm8_bits` and `cmp_u` of a level against the one-lane instance (the
    /// per-fragment rules `depth_fixed_narrow`, `unorm8` and `CompareFunc::test`) lane for lane: window depths around
    /// 0, 1, the rounding ties and 2^23/max, NaN and ±Inf; stored values across the sign bit
    /// (the comparison is unsigned).
    fn depth_rules_match<L: Lanes>(k: L) -> usize {
        use crate::simd::portable::One;
        let mut s = 0x9E37_79B9_7F4A_7C15u64;
        let mut rnd = || {
            s ^= s << 13;
            s ^= s >> 7;
            s ^= s << 17;
            s
        };
        let special = [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 1.0, 1.5, -1e-30, 0.5 / 16_777_215.0, 0.5, 1.0 - 1e-7];
        let mut checked = 0;
        for maxf in [255.0f32, 65_535.0, 16_777_215.0] {
            for round in 0..2000 {
                let z: Vec<f32> = (0..L::N)
                    .map(|_| {
                        let r = rnd();
                        match round % 4 {
                            0 => special[(r % special.len() as u64) as usize],
                            // Ties: (m + ½)/max.
                            1 => ((r % maxf as u64) as f32 + 0.5) / maxf,
                            _ => (r >> 40) as f32 / (1u64 << 24) as f32 * 1.2 - 0.1,
                        }
                    })
                    .collect();
                let got = lanes_of(k, depth_unorm(k, k.load_f(&z), k.splat_f(maxf)));
                let bytes = lanes_of(k, unorm8_bits(k, k.load_f(&z)));
                for i in 0..L::N {
                    assert_eq!(bytes[i] as u8, crate::fragment::convert::unorm8(z[i]), "{} lanes: unorm8 of {:e}", L::N, z[i]);
                }
                let stored: Vec<u32> = (0..L::N)
                    .map(|i| match rnd() % 3 {
                        0 => got[i],
                        1 => got[i].wrapping_add(rnd() as u32 % 3).wrapping_sub(1),
                        _ => rnd() as u32,
                    })
                    .collect();
                let (a, b) = (vec_of(k, &got), vec_of(k, &stored));
                let passes: [Vec<u32>; 8] = [
                    lanes_of(k, k.select_i(k.cmp_u::<0>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<1>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<2>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<3>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<4>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<5>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<6>(a, b), k.splat_i(1), k.splat_i(0))),
                    lanes_of(k, k.select_i(k.cmp_u::<7>(a, b), k.splat_i(1), k.splat_i(0))),
                ];
                for i in 0..L::N {
                    let want = crate::fragment::convert::depth_fixed_narrow(z[i], maxf);
                    assert_eq!(got[i], want, "{} lanes: z {:e} max {maxf}", L::N, z[i]);
                    assert_eq!(want, depth_unorm(One, z[i], maxf) as u32);
                    for (f, p) in passes.iter().enumerate() {
                        let func = crate::state::fragment::CompareFunc::from_u8(f as u8);
                        assert_eq!(p[i] == 1, func.test(got[i], stored[i]), "{} lanes: {func:?} {} vs {}", L::N, got[i], stored[i]);
                    }
                    checked += 1;
                }
            }
        }
        checked
    }

    #[test]
    fn depth_and_colour_conversions_and_compares_match_the_per_fragment_rules() {
        use crate::simd::portable::One;
        assert_eq!(depth_rules_match(One), 6000);
        assert_eq!(depth_rules_match(Portable), 24_000);
        #[cfg(target_arch = "x86_64")]
        for l in isa().levels() {
            let n = match l.level() {
                Level::Sse2 => depth_rules_match(l.sse2().unwrap()),
                Level::Avx2 => depth_rules_match(l.avx2().unwrap()),
                Level::Avx512 => depth_rules_match(l.avx512().unwrap()),
                Level::Scalar => continue,
            };
            assert!(n >= 24_000, "{:?}: {n}", l.level());
        }
    }
}
