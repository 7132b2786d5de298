//! SSE2 kernels (the x86-64 baseline), each behind the [`crate::simd::Sse2`] token.

pub mod lanes;
pub mod sample;
