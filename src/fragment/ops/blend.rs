//! Blending (§4.1.8) in 8-bit unorm arithmetic, as llvmpipe blends RGBA8 targets.
//!
//! llvmpipe (`drivers/llvmpipe/lp_bld_blend_aos.c`, `lp_bld_blend.c`, gallivm
//! `lp_bld_arit.c`) converts the fragment colour to unorm8 first (see `convert.rs`), then:
//! - each factor is an unorm8 value: ONE = 255, ONE_MINUS_x = 255 − x (`lp_build_comp`),
//!   SRC_ALPHA_SATURATE = min(As, 255 − Ad) for RGB and 255 for alpha, constant colour
//!   converted like a fragment colour;
//! - term = x·f / 255 with `lp_build_mul_norm`'s rounding: t = x·f, (t + (t >> 8) + 128) >> 8
//!   (round-to-nearest of x·f/255 except that some products above 2^15 come out one lower);
//! - ADD / SUBTRACT / REVERSE_SUBTRACT saturate to [0, 255] (`lp_build_add` / `lp_build_sub`
//!   on unorm types); MIN / MAX take min / max of source and destination, the state tracker
//!   having replaced their factors by ONE (st_atom_blend.c), which §4.1.8 also says.
//!
//! Its "complementary factors → lerp" shortcut in `lp_build_blend` only fires when RGB and
//! alpha factors are each equal to themselves src = dst, which never holds for GL's
//! complementary pairs, so the plain multiply-add above is what runs.
//!
//! Checked against Mesa 22.3.6 llvmpipe: DST_COLOR/ZERO and SRC_ALPHA/ONE_MINUS_SRC_ALPHA
//! over all 256 × 256 source/destination pairs give exactly these values (softpipe blends
//! in float and differs by one in half of the alpha-blend cases).

use crate::state::fragment::{BlendEquation, BlendFactor};

/// Blend state with the constant colour already in unorm8.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BlendK {
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub eq_rgb: BlendEquation,
    pub eq_alpha: BlendEquation,
    pub color: [u8; 4],
}

/// x·f/255 rounded to nearest, as llvmpipe's `lp_build_mul_norm` computes it.
#[inline(always)]
pub fn mul_norm(x: u8, f: u8) -> u8 {
    let t = x as u32 * f as u32;
    ((t + (t >> 8) + 128) >> 8) as u8
}

/// The factor for channel `ch` (3 = alpha).
#[inline(always)]
fn factor(f: BlendFactor, ch: usize, s: [u8; 4], d: [u8; 4], c: [u8; 4]) -> u8 {
    use BlendFactor::*;
    match f {
        Zero => 0,
        One => 255,
        SrcColor => s[ch],
        OneMinusSrcColor => 255 - s[ch],
        DstColor => d[ch],
        OneMinusDstColor => 255 - d[ch],
        SrcAlpha => s[3],
        OneMinusSrcAlpha => 255 - s[3],
        DstAlpha => d[3],
        OneMinusDstAlpha => 255 - d[3],
        ConstantColor => c[ch],
        OneMinusConstantColor => 255 - c[ch],
        ConstantAlpha => c[3],
        OneMinusConstantAlpha => 255 - c[3],
        SrcAlphaSaturate => {
            if ch == 3 {
                255
            } else {
                s[3].min(255 - d[3])
            }
        }
    }
}

#[inline(always)]
fn channel(eq: BlendEquation, sf: BlendFactor, df: BlendFactor, ch: usize, s: [u8; 4], d: [u8; 4], c: [u8; 4]) -> u8 {
    match eq {
        BlendEquation::Min => s[ch].min(d[ch]),
        BlendEquation::Max => s[ch].max(d[ch]),
        _ => {
            let a = mul_norm(s[ch], factor(sf, ch, s, d, c));
            let b = mul_norm(d[ch], factor(df, ch, s, d, c));
            match eq {
                BlendEquation::Add => a.saturating_add(b),
                BlendEquation::Subtract => a.saturating_sub(b),
                _ => b.saturating_sub(a),
            }
        }
    }
}

/// Blend source `s` (the fragment, already unorm8) with destination `d`.
#[inline(always)]
pub fn blend(k: &BlendK, s: [u8; 4], d: [u8; 4]) -> [u8; 4] {
    let c = k.color;
    [
        channel(k.eq_rgb, k.src_rgb, k.dst_rgb, 0, s, d, c),
        channel(k.eq_rgb, k.src_rgb, k.dst_rgb, 1, s, d, c),
        channel(k.eq_rgb, k.src_rgb, k.dst_rgb, 2, s, d, c),
        channel(k.eq_alpha, k.src_alpha, k.dst_alpha, 3, s, d, c),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use BlendFactor::*;

    fn k(sf: BlendFactor, df: BlendFactor, eq: BlendEquation) -> BlendK {
        BlendK { src_rgb: sf, dst_rgb: df, src_alpha: sf, dst_alpha: df, eq_rgb: eq, eq_alpha: eq, color: [10, 20, 30, 40] }
    }
    /// Round-to-nearest x·f/255 computed in floating point.
    fn r(x: u32, f: u32) -> u8 {
        (x as f64 * f as f64 / 255.0).round() as u8
    }

    #[test]
    fn mul_norm_follows_llvmpipe_not_exact_rounding() {
        let mut off_by_one = 0;
        for x in 0..=255u32 {
            assert_eq!(mul_norm(x as u8, 255), x as u8, "x·1 = x");
            assert_eq!(mul_norm(x as u8, 0), 0);
            for f in 0..=255u32 {
                let d = mul_norm(x as u8, f as u8) as i32 - r(x, f) as i32;
                assert!(d == 0 || d == -1, "{x}·{f}: {d}");
                off_by_one += (d != 0) as u32;
            }
        }
        // Blinn's (t + (t >> 8) + 128) >> 8 is exact only up to t ≈ 2^15: 152·229/255 =
        // 136.502 gives 136, as llvmpipe computes it.
        assert_eq!(mul_norm(152, 229), 136);
        assert!(off_by_one > 0 && off_by_one < 2000, "{off_by_one} products one below exact");
    }

    #[test]
    fn equations_by_hand() {
        let s = [200, 100, 50, 128];
        let d = [40, 220, 255, 64];
        // SRC_ALPHA, ONE_MINUS_SRC_ALPHA: c = s·128/255 + d·127/255, each term rounded.
        let out = blend(&k(SrcAlpha, OneMinusSrcAlpha, BlendEquation::Add), s, d);
        let want: Vec<u8> = (0..4).map(|i| r(s[i] as u32, 128) + r(d[i] as u32, 127)).collect();
        assert_eq!(out.to_vec(), want);
        assert_eq!(out, [120, 160, 152, 96]);
        // ONE, ONE saturates.
        assert_eq!(blend(&k(One, One, BlendEquation::Add), s, d), [240, 255, 255, 192]);
        // SUBTRACT: s − d clamped at 0; REVERSE_SUBTRACT: d − s.
        assert_eq!(blend(&k(One, One, BlendEquation::Subtract), s, d), [160, 0, 0, 64]);
        assert_eq!(blend(&k(One, One, BlendEquation::ReverseSubtract), s, d), [0, 120, 205, 0]);
        // MIN / MAX ignore the factors.
        assert_eq!(blend(&k(Zero, Zero, BlendEquation::Min), s, d), [40, 100, 50, 64]);
        assert_eq!(blend(&k(Zero, Zero, BlendEquation::Max), s, d), [200, 220, 255, 128]);
        // CONSTANT_COLOR / ONE_MINUS_CONSTANT_ALPHA with constant (10, 20, 30, 40).
        let out = blend(&k(ConstantColor, OneMinusConstantAlpha, BlendEquation::Add), s, d);
        let c = [10, 20, 30, 40];
        let want: Vec<u8> = (0..4).map(|i| r(s[i] as u32, c[i]).saturating_add(r(d[i] as u32, 215))).collect();
        assert_eq!(out.to_vec(), want);
        // SRC_ALPHA_SATURATE: RGB factor min(As, 1 − Ad) = min(128, 191) = 128, alpha factor 1.
        let out = blend(&k(SrcAlphaSaturate, Zero, BlendEquation::Add), s, d);
        assert_eq!(out, [r(200, 128), r(100, 128), r(50, 128), 128]);
        // DST_COLOR, ZERO (modulate); ONE_MINUS_DST_COLOR, SRC_COLOR.
        assert_eq!(blend(&k(DstColor, Zero, BlendEquation::Add), s, d), [r(200, 40), r(100, 220), 50, r(128, 64)]);
        let out = blend(&k(OneMinusDstColor, SrcColor, BlendEquation::Add), s, d);
        let want: Vec<u8> = (0..4).map(|i| r(s[i] as u32, 255 - d[i] as u32).saturating_add(r(d[i] as u32, s[i] as u32))).collect();
        assert_eq!(out.to_vec(), want);
    }

    #[test]
    fn separate_rgb_and_alpha() {
        let bk = BlendK {
            src_rgb: One,
            dst_rgb: One,
            src_alpha: Zero,
            dst_alpha: DstAlpha,
            eq_rgb: BlendEquation::Subtract,
            eq_alpha: BlendEquation::Max,
            color: [0; 4],
        };
        assert_eq!(blend(&bk, [200, 10, 0, 5], [100, 20, 0, 77]), [100, 0, 0, 77]);
        let bk = BlendK { eq_alpha: BlendEquation::Add, src_alpha: OneMinusDstAlpha, dst_alpha: One, ..bk };
        assert_eq!(blend(&bk, [0, 0, 0, 100], [0, 0, 0, 50]), [0, 0, 0, r(100, 205) + 50]);
    }
}

// ----- the instances of the colour write (ops/write.rs) and their choice

/// Blend modes with their own instances; `GENERAL` reads the factors from `Consts`.
pub(crate) mod mode {
    pub const REPLACE: u8 = 0;
    /// SRC_ALPHA, ONE_MINUS_SRC_ALPHA, FUNC_ADD for RGB and alpha.
    pub const ALPHA: u8 = 1;
    /// ONE, ONE, FUNC_ADD.
    pub const ADD: u8 = 2;
    /// ONE, ONE_MINUS_SRC_ALPHA, FUNC_ADD (premultiplied alpha).
    pub const PREMUL: u8 = 3;
    /// DST_COLOR, ZERO, FUNC_ADD (modulate).
    pub const MODULATE: u8 = 4;
    pub const GENERAL: u8 = 5;
    /// Not a blend: the logical operation replaces blending (`ops/logic.rs`).
    pub const LOGIC: u8 = 6;
}

pub(crate) fn fixed_blend(b: u8, color: [u8; 4]) -> BlendK {
    use BlendFactor::*;
    let (s, d) = match b {
        mode::ALPHA => (SrcAlpha, OneMinusSrcAlpha),
        mode::ADD => (One, One),
        mode::PREMUL => (One, OneMinusSrcAlpha),
        _ => (DstColor, Zero),
    };
    BlendK { src_rgb: s, dst_rgb: d, src_alpha: s, dst_alpha: d, eq_rgb: BlendEquation::Add, eq_alpha: BlendEquation::Add, color }
}

/// Which blend instance fits `b`.
pub(crate) fn classify_blend(b: &BlendK) -> u8 {
    use BlendFactor::*;
    let same = b.src_rgb == b.src_alpha && b.dst_rgb == b.dst_alpha;
    let add = b.eq_rgb == BlendEquation::Add && b.eq_alpha == BlendEquation::Add;
    if !(same && add) {
        return mode::GENERAL;
    }
    match (b.src_rgb, b.dst_rgb) {
        (One, Zero) => mode::REPLACE,
        (SrcAlpha, OneMinusSrcAlpha) => mode::ALPHA,
        (One, One) => mode::ADD,
        (One, OneMinusSrcAlpha) => mode::PREMUL,
        (DstColor, Zero) => mode::MODULATE,
        _ => mode::GENERAL,
    }
}
