//! AVX2 kernels written with intrinsics, each behind the [`crate::simd::Avx2`] token. (Most
//! AVX2 code is the compiler's: `multiversion!` instances of portable bodies.)

pub mod lanes;
pub mod sample;
