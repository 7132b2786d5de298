//! The AVX2 level functions: simd/sample.rs's, eight lanes ([`Lanes`](crate::simd::lanes::Lanes)
//! at AVX2: simd/avx2/lanes.rs, with its one-load fetch of a magnified row).

use crate::simd::Avx2;

crate::simd::sample::level_fns!(Avx2, "avx2");
