//! The one SIMD layer: which instruction-set level the run-time paths use, the tokens that
//! prove it, and the one way a kernel is compiled for each level.
//!
//! Design:
//! - [`Level`] orders the levels: `Scalar` (portable code only, what every target runs),
//!   `Sse2` (the x86-64 baseline plus the hand-written SSE2 kernels), `Avx2`, `Avx512` (F, BW
//!   and VL with AVX2). The host's level is detected once and capped by the environment
//!   variable `GLEMU_SIMD=scalar|sse2|avx2|avx512` (`GLEMU_NO_AVX512` and `GLEMU_NO_AVX2`
//!   stay as aliases for caps at avx2 and sse2), so a CPU renders and is measured at every
//!   level up to its own.
//! - An [`Isa`] is a level the CPU has: only detection ([`isa`]) makes one, and lowering it
//!   ([`Isa::cap`]) keeps it true. The tokens [`Sse2`], [`Avx2`], [`Avx512`] come only from an
//!   `Isa`; a hand-written kernel that takes one is a safe function, because holding the token
//!   proves the CPU runs its instructions.
//! - [`multiversion!`] is the one multiversioning mechanism: an `#[inline(always)]` body
//!   compiled as `#[target_feature]` instances for AVX2 and AVX-512 and called through a
//!   dispatcher that takes the `Isa`. The instances run the same IEEE operations lane for
//!   lane (Rust never contracts a·b + c into a fused multiply-add), so every level gives the
//!   same bits; the tests render at each level and compare.
//! - The lane math the hand-written kernels share (wrap, weights, lerp) is written once over
//!   the [`lanes::Lanes`] trait, which each level's token implements at its width — the
//!   portable level and SSE2 four lanes, AVX2 eight, AVX-512 sixteen — and the texture level
//!   functions over it once (sample.rs); a level adds its own code only where its
//!   instructions were measured to matter (AVX2's and AVX-512's fetch of a magnified row,
//!   AVX-512's pair gathers). The portable level is plain Rust on arrays of four: what
//!   `GLEMU_SIMD=scalar` runs, and what a target without a level of its own compiles (LLVM
//!   vectorises it: NEON on AArch64).
//! - Intrinsics live in `simd/<isa>/`, one folder per level, and nowhere else.

use std::sync::OnceLock;

#[cfg(target_arch = "x86_64")]
pub mod avx2;
#[cfg(target_arch = "x86_64")]
pub mod avx512;
pub mod lanes;
pub mod portable;
pub mod sample;
#[cfg(target_arch = "x86_64")]
pub mod sse2;

/// An instruction-set level, lowest first.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Level {
    Scalar,
    Sse2,
    Avx2,
    Avx512,
}

impl Level {
    pub const ALL: [Level; 4] = [Level::Scalar, Level::Sse2, Level::Avx2, Level::Avx512];

    /// The name `GLEMU_SIMD` takes.
    pub fn name(self) -> &'static str {
        match self {
            Level::Scalar => "scalar",
            Level::Sse2 => "sse2",
            Level::Avx2 => "avx2",
            Level::Avx512 => "avx512",
        }
    }

    pub fn parse(s: &str) -> Option<Level> {
        Level::ALL.into_iter().find(|l| l.name().eq_ignore_ascii_case(s.trim()))
    }
}

/// The highest level the CPU itself has.
pub fn host_level() -> Level {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::is_x86_feature_detected as has;
        if has!("avx512f") && has!("avx512bw") && has!("avx512vl") && has!("avx2") {
            return Level::Avx512;
        }
        if has!("avx2") {
            return Level::Avx2;
        }
        Level::Sse2
    }
    #[cfg(not(target_arch = "x86_64"))]
    Level::Scalar
}

/// The level asked for by the environment, if any: `GLEMU_SIMD`, else the aliases. An
/// unknown value is reported on stderr and ignored.
fn requested() -> Option<Level> {
    if let Some(v) = std::env::var_os("GLEMU_SIMD") {
        let v = v.to_string_lossy();
        match Level::parse(&v) {
            Some(l) => return Some(l),
            None => eprintln!("glemu: GLEMU_SIMD={v:?} is not one of scalar, sse2, avx2, avx512; ignored"),
        }
    }
    if std::env::var_os("GLEMU_NO_AVX2").is_some() {
        return Some(Level::Sse2);
    }
    if std::env::var_os("GLEMU_NO_AVX512").is_some() {
        return Some(Level::Avx2);
    }
    None
}

/// A level the CPU has (see the module note): made only by [`isa`] and lowered by [`Isa::cap`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Isa(Level);

/// The level the run-time paths use: the host's, capped by the environment; detected once.
pub fn isa() -> Isa {
    static V: OnceLock<Isa> = OnceLock::new();
    *V.get_or_init(|| {
        let host = host_level();
        let level = match requested() {
            Some(r) if r > host => {
                eprintln!("glemu: GLEMU_SIMD asks for {} but the CPU has {} at most; using {}", r.name(), host.name(), host.name());
                host
            }
            Some(r) => r,
            None => host,
        };
        Isa(level)
    })
}

impl Isa {
    /// The portable level, which every CPU has.
    pub const SCALAR: Isa = Isa(Level::Scalar);

    pub fn level(self) -> Level {
        self.0
    }

    /// This level or `max`, whichever is lower (a CPU has every level below its own).
    pub fn cap(self, max: Level) -> Isa {
        Isa(self.0.min(max))
    }

    /// Every level from scalar up to this one (for tests that compare the levels).
    #[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
    pub fn levels(self) -> Vec<Isa> {
        Level::ALL.into_iter().filter(|&l| l <= self.0).map(Isa).collect()
    }

    #[cfg(target_arch = "x86_64")]
    pub fn sse2(self) -> Option<Sse2> {
        (self.0 >= Level::Sse2).then_some(Sse2(()))
    }

    #[cfg(target_arch = "x86_64")]
    pub fn avx2(self) -> Option<Avx2> {
        (self.0 >= Level::Avx2).then_some(Avx2(()))
    }

    #[cfg(target_arch = "x86_64")]
    pub fn avx512(self) -> Option<Avx512> {
        (self.0 >= Level::Avx512).then_some(Avx512(()))
    }
}

/// Proof that the CPU runs SSE2 and that the SSE2 kernels are allowed.
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, Debug)]
pub struct Sse2(());

/// Proof that the CPU runs AVX2 (and that the level allows it).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, Debug)]
pub struct Avx2(());

/// Proof that the CPU runs AVX-512 F, BW and VL and AVX2 (and that the level allows it).
#[cfg(target_arch = "x86_64")]
#[derive(Clone, Copy, Debug)]
pub struct Avx512(());

/// An `#[inline(always)]` body compiled for the baseline, AVX2 and AVX-512, behind one
/// dispatcher that takes the [`Isa`] as its first argument:
///
/// ```ignore
/// simd::multiversion! {
///     /// Docs of the dispatcher.
///     pub(crate) fn shade<const F: u8>(k: &Consts, c: &mut Chunk) -> bool = shade_body;
/// }
/// // called as shade::<F>(isa, k, c)
/// ```
///
/// Const generic parameters are passed through to the body. The instances are the same
/// operations as the body (see the module note), so each level gives the same bits.
macro_rules! multiversion {
    ($(#[$m:meta])* $vis:vis fn $name:ident $(<$(const $g:ident: $gt:ty),* $(,)?>)? ($($a:ident: $t:ty),* $(,)?) $(-> $r:ty)? = $body:ident;) => {
        $(#[$m])*
        #[allow(clippy::too_many_arguments)]
        $vis fn $name $(<$(const $g: $gt),*>)? (isa: $crate::simd::Isa, $($a: $t),*) $(-> $r)? {
            #[cfg(target_arch = "x86_64")]
            {
                #[target_feature(enable = "avx2")]
                #[allow(clippy::too_many_arguments)]
                fn avx2 $(<$(const $g: $gt),*>)? ($($a: $t),*) $(-> $r)? {
                    $body $(::<$($g),*>)? ($($a),*)
                }
                #[target_feature(enable = "avx512f,avx512bw,avx512vl,avx2")]
                #[allow(clippy::too_many_arguments)]
                fn avx512 $(<$(const $g: $gt),*>)? ($($a: $t),*) $(-> $r)? {
                    $body $(::<$($g),*>)? ($($a),*)
                }
                match isa.level() {
                    // SAFETY: an Isa is made only by detection (simd::isa) and only lowered
                    // after, so the CPU has the features of its level.
                    $crate::simd::Level::Avx512 => return unsafe { avx512 $(::<$($g),*>)? ($($a),*) },
                    // SAFETY: as above.
                    $crate::simd::Level::Avx2 => return unsafe { avx2 $(::<$($g),*>)? ($($a),*) },
                    _ => {}
                }
            }
            let _ = isa;
            $body $(::<$($g),*>)? ($($a),*)
        }
    };
}
pub(crate) use multiversion;

#[cfg(test)]
mod sample_tests;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn levels_parse_and_order() {
        assert_eq!(Level::parse("AVX2"), Some(Level::Avx2));
        assert_eq!(Level::parse(" scalar"), Some(Level::Scalar));
        assert_eq!(Level::parse("neon"), None);
        assert!(Level::Scalar < Level::Sse2 && Level::Sse2 < Level::Avx2 && Level::Avx2 < Level::Avx512);
    }

    #[test]
    fn the_run_time_level_is_at_most_the_hosts_and_caps_only_lower() {
        let i = isa();
        assert!(i.level() <= host_level());
        assert_eq!(i.cap(Level::Scalar).level(), Level::Scalar);
        assert_eq!(i.cap(Level::Avx512), i);
        assert_eq!(i.levels().last().copied(), Some(i));
        assert_eq!(i.levels()[0], Isa::SCALAR);
    }

    #[inline(always)]
    fn sum_body<const K: u32>(v: &[u32]) -> u32 {
        v.iter().fold(K, |a, &b| a.wrapping_mul(31).wrapping_add(b))
    }
    multiversion! {
        fn sum<const K: u32>(v: &[u32]) -> u32 = sum_body;
    }

    #[test]
    fn every_instance_of_a_multiversioned_body_agrees() {
        let v: Vec<u32> = (0..1000u32).map(|i| i.wrapping_mul(2_654_435_761)).collect();
        let want = sum_body::<7>(&v);
        for l in isa().levels() {
            assert_eq!(sum::<7>(l, &v), want, "{:?}", l.level());
        }
    }
}
