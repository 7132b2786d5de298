//! Conversions between the fragment stage's floats and the framebuffer's fixed point.
//!
//! Colour (§2.14.9, §4.1.8 for unorm targets): clamp to [0, 1], scale by 255 and round to
//! nearest, ties to even. This is what llvmpipe does for RGBA8 targets: gallivm
//! `lp_bld_conv.c`, the "4x4x32 → 1x16x8" / "2x8x32 → 1x16x8" special cases of
//! `lp_build_conv`, multiply by 255.0 and round with `lp_build_iround` (cvtps2dq, round to
//! nearest even), then rely on the saturating packs to clamp; NaN becomes 0.
//!
//! Depth (§2.11.1, §4.1.6): window z clamped to [0, 1], times 2^bits − 1 in f32, rounded to
//! nearest (ties to even), as llvmpipe does (see `depth_fixed`). glClearDepth converts its
//! f64 value the same way in f64, as gallium's `util_pack_z` (u_pack_color.h, `lrint`) does.

/// Clamp to [0, 1] with NaN → 0 (`f32::clamp` would keep NaN; max/min return the
/// non-NaN operand).
#[inline(always)]
#[allow(clippy::manual_clamp)]
pub fn sat01(v: f32) -> f32 {
    v.max(0.0).min(1.0)
}

/// A colour component in [0, 1] (anything else is clamped, NaN → 0) as unorm8.
#[inline(always)]
pub fn unorm8(c: f32) -> u8 {
    // Adding 2^23 leaves the value rounded to an integer (ties to even, the default FP
    // rounding) in the low mantissa bits: `lanes::unorm8_bits`, the one definition, at one
    // lane (the AVX-512 write takes it at sixteen).
    crate::simd::lanes::unorm8_bits(crate::simd::portable::One, c) as u8
}

#[inline(always)]
pub fn unorm8x4(c: [f32; 4]) -> [u8; 4] {
    [unorm8(c[0]), unorm8(c[1]), unorm8(c[2]), unorm8(c[3])]
}

/// Window depth z as a fixed-point value of a buffer whose largest value is `max`.
///
/// The product is taken in f32 and rounded to nearest (ties to even): llvmpipe's Z16 and
/// Z24 values are exactly `lrintf(z * max)` (probed on Mesa 22.3.6 over 4096 depths each).
/// z itself is an f32, so an f64 product would not carry more real precision; for 32-bit
/// buffers the f32 product is clamped to `max`.
#[inline(always)]
pub fn depth_fixed(z: f32, max: f64) -> u32 {
    let v = ((sat01(z) * max as f32) as f64).min(max);
    // As in `unorm8`: adding 2^52 rounds to an integer (ties to even) held in the low
    // mantissa bits; v ≤ 2^32 − 1 fits in the low 32. No libm call needed.
    (v + 4_503_599_627_370_496.0).to_bits() as u32
}

/// The largest `max` [`depth_fixed_narrow`] handles: 2^24 − 1 (16- and 24-bit buffers).
pub const NARROW_MAX: u32 = (1 << 24) - 1;

/// [`depth_fixed`] for buffers of at most 24 bits (`maxf` = 2^bits − 1 ≤ [`NARROW_MAX`], exact
/// in f32), all in f32 so it vectorises four wide: the f32 product v = sat01(z)·max is at
/// most max (so the f64 `min` is a no-op), and rounding it to an integer, ties to even, is
/// that of v + 2^23 for v < 2^23, while v ≥ 2^23 is already an integer in f32.
/// Same result as `depth_fixed` for every z (tested below).
#[inline(always)]
pub fn depth_fixed_narrow(z: f32, maxf: f32) -> u32 {
    // The integers read from the bits instead of converted (a float → int conversion with
    // Rust's saturating semantics does not vectorise): `lanes::depth_unorm`, the one
    // definition, at one lane (the AVX-512 depth kernels take it at sixteen).
    crate::simd::lanes::depth_unorm(crate::simd::portable::One, z, maxf) as u32
}

/// A depth-buffer value back to [0, 1] (glReadPixels of DEPTH_COMPONENT as FLOAT).
#[inline]
#[cfg_attr(not(feature = "internals"), allow(dead_code))] // for the tests and benches
pub fn depth_float(d: u32, max: u32) -> f32 {
    if max == 0 {
        0.0
    } else {
        (d as f64 / max as f64) as f32
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unorm8_matches_round_half_even_of_x_times_255() {
        for i in 0..=100_000 {
            let x = i as f32 / 100_000.0;
            let want = (x * 255.0).round_ties_even() as u8;
            assert_eq!(unorm8(x), want, "x = {x}");
        }
        assert_eq!(unorm8(-0.5), 0);
        assert_eq!(unorm8(7.0), 255);
        assert_eq!(unorm8(f32::NAN), 0);
        assert_eq!(unorm8(f32::INFINITY), 255);
        assert_eq!(unorm8(f32::NEG_INFINITY), 0);
        // 0.5·255 = 127.5: a tie, rounds to the even 128; 2.5 → 2 (not 3 as +0.5 would give).
        assert_eq!(unorm8(0.5), 128);
        assert_eq!(unorm8(2.5 / 255.0), (2.5f32 / 255.0 * 255.0).round_ties_even() as u8);
    }

    #[test]
    fn depth_rounds_to_nearest() {
        assert_eq!(depth_fixed(1.0, 65535.0), 65535);
        assert_eq!(depth_fixed(0.0, 65535.0), 0);
        assert_eq!(depth_fixed(2.0, 65535.0), 65535);
        assert_eq!(depth_fixed(f32::NAN, 65535.0), 0);
        // 0.25·65535 = 16383.75 → 16384.
        assert_eq!(depth_fixed(0.25, 65535.0), 16384);
        assert_eq!(depth_fixed(1.0, u32::MAX as f64), u32::MAX);
        assert_eq!(depth_fixed(0.5, 16_777_215.0), 8_388_608);
        for i in 0..=10_000 {
            let z = i as f32 / 10_000.0;
            for max in [65535.0, 16_777_215.0, u32::MAX as f64] {
                let want = ((z * max as f32) as f64).min(max).round_ties_even() as u32;
                assert_eq!(depth_fixed(z, max), want, "{z} of {max}");
            }
        }
        assert_eq!(depth_float(65535, 65535), 1.0);
    }

    #[test]
    fn narrow_depth_conversion_equals_the_general_one() {
        let check = |z: f32| {
            for max in [65535u32, NARROW_MAX] {
                assert_eq!(depth_fixed_narrow(z, max as f32), depth_fixed(z, max as f64), "{z:e} of {max}");
            }
        };
        for z in [f32::NAN, f32::INFINITY, f32::NEG_INFINITY, -0.0, 0.0, 1.0, 2.0, -1.0, f32::MIN_POSITIVE, 0.5, 0.25] {
            check(z);
        }
        // Every f32 in [0, 1] with the low mantissa bits stepped (2^21 values, all exponents).
        let (lo, hi) = (0u32, 1.0f32.to_bits());
        for b in (lo..=hi).step_by(509) {
            check(f32::from_bits(b));
        }
        // Densely around every rounding tie of the 16- and 24-bit scales near the top.
        for k in (0..4096u32).map(|i| NARROW_MAX - i) {
            let z = (k as f32 + 0.5) / NARROW_MAX as f32;
            for d in -3i32..=3 {
                check(f32::from_bits((z.to_bits() as i32 + d) as u32));
            }
        }
    }
}
