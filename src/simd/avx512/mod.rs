//! AVX-512 (F, BW, VL) kernels written with intrinsics, each reached through a function that
//! takes the [`crate::simd::Avx512`] token: the depth stage (depth.rs), the REPLACE write
//! (write.rs), the constant-colour paths (flat.rs), the whole-triangle textured path
//! (tex_poly.rs), the bilinear level functions and 16-lane texel blocks (sample.rs) and the
//! cube kernel's face batches (cube.rs).

pub mod cube;
pub mod depth;
pub mod flat;
pub mod lanes;
pub mod sample;
pub mod tex_poly;
pub mod write;

/// The AVX-512 token inside this folder's kernels, which are reached only through functions
/// that took one and are compiled with the features (or whose contracts say the CPU has them).
///
/// # Safety
/// The CPU must run AVX-512 F, BW and VL and AVX2.
#[inline(always)]
pub(crate) unsafe fn assume() -> crate::simd::Avx512 {
    crate::simd::Avx512(())
}
