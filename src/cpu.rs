//! Which vector instruction sets the run-time paths may use, detected once.
//!
//! Every specialised instance compiled with `#[target_feature]` (fragment stages, texture
//! level functions, the cube kernel, the accumulation kernels) is chosen only when this
//! says its features are present. AVX-512 means F, BW and VL together with AVX2 (every
//! CPU with AVX-512 BW has VL), and is turned off by the environment variable
//! `GLEMU_NO_AVX512` (the tests run both ways); `GLEMU_NO_AVX2` turns off AVX2 and with it
//! AVX-512, leaving the baseline (SSE2) instances, so a CPU with AVX2 can render and be
//! measured at every level below its own.

use std::sync::OnceLock;

/// The CPU has AVX2 and GLEMU_NO_AVX2 is unset.
pub fn avx2() -> bool {
    static V: OnceLock<bool> = OnceLock::new();
    *V.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        return std::arch::is_x86_feature_detected!("avx2") && std::env::var_os("GLEMU_NO_AVX2").is_none();
        #[cfg(not(target_arch = "x86_64"))]
        false
    })
}

/// The CPU has AVX-512 F, BW and VL and AVX2, and GLEMU_NO_AVX512 is unset.
pub fn avx512() -> bool {
    static V: OnceLock<bool> = OnceLock::new();
    *V.get_or_init(|| {
        #[cfg(target_arch = "x86_64")]
        return avx2()
            && std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512bw")
            && std::arch::is_x86_feature_detected!("avx512vl")
            && std::env::var_os("GLEMU_NO_AVX512").is_none();
        #[cfg(not(target_arch = "x86_64"))]
        false
    })
}
