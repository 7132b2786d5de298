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

    fn splat_f(self, x: f32) -> Self::F;
    fn splat_i(self, x: i32) -> Self::I;
    /// The first N values of `v` (at least N long).
    fn load_f(self, v: &[f32]) -> Self::F;
    /// Into the first N values of `out` (at least N long).
    fn store_u(self, v: Self::I, out: &mut [u32]);

    fn mul_f(self, a: Self::F, b: Self::F) -> Self::F;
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
}
