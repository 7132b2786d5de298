//! The SSE2 level functions: simd/sample.rs's, four lanes ([`Lanes`](crate::simd::lanes::Lanes)
//! at SSE2: simd/sse2/lanes.rs). SSE2 is the x86-64 baseline, so they need no
//! `#[target_feature]`.

use crate::simd::Sse2;

crate::simd::sample::level_fns!(Sse2);
