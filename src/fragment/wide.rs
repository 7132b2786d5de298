//! The fragment path's last step for 16-bit and float colour buffers
//! (`framebuffer/wide.rs`): blending (§4.1.8) in f32 or the logical operation (§4.1.10) on
//! unorm16 values (none on float buffers, `ops/logic.rs`), the colour mask (§4.2.2), and the
//! write through the buffer's [`Store`] (16-bit: clamped and converted as llvmpipe's
//! fragment shader converts, `unorm16_fragment`; float: the value itself, or clamped after
//! OSMesaColorClamp).
//!
//! Such buffers are drawn by the general path only (one fragment at a time; `general.rs`
//! with [`WideOut`]), never deferred to the band renderer and without the RGBA8 fast paths:
//! the path is chosen once from the colour format when state changes.
//!
//! Blending: factors and equations as §4.1.8 gives them, in f32 on the fragment colour
//! (in [0, 1]) and the destination as stored — llvmpipe blends these targets in float
//! (probed: ONE/ONE of 0.6 over 1.5 stores 2.1 in a float buffer, 0.9 over 0.3 in a 16-bit
//! one). The result is not clamped before the store, which clamps for 16-bit buffers.

use super::general::ColorOut;
use super::Consts;
use crate::framebuffer::wide::{unorm16_fragment, Store};
use crate::framebuffer::FbView;
use crate::state::fragment::{BlendEquation, BlendFactor};

/// What a wide buffer's write needs, chosen with the path.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct WideK {
    pub store: Store,
    /// The constant blend colour (clamped when specified, §4.1.8).
    pub blend_color: [f32; 4],
    /// Channels the colour mask lets through.
    pub mask: [bool; 4],
}

/// The factor for channel `ch` (3 = alpha) in float.
#[inline(always)]
fn factor(f: BlendFactor, ch: usize, s: [f32; 4], d: [f32; 4], c: [f32; 4]) -> f32 {
    use BlendFactor::*;
    match f {
        Zero => 0.0,
        One => 1.0,
        SrcColor => s[ch],
        OneMinusSrcColor => 1.0 - s[ch],
        DstColor => d[ch],
        OneMinusDstColor => 1.0 - d[ch],
        SrcAlpha => s[3],
        OneMinusSrcAlpha => 1.0 - s[3],
        DstAlpha => d[3],
        OneMinusDstAlpha => 1.0 - d[3],
        ConstantColor => c[ch],
        OneMinusConstantColor => 1.0 - c[ch],
        ConstantAlpha => c[3],
        OneMinusConstantAlpha => 1.0 - c[3],
        SrcAlphaSaturate if ch == 3 => 1.0,
        SrcAlphaSaturate => s[3].min(1.0 - d[3]),
    }
}

/// §4.1.8's blend of source `s` over destination `d` in float, per channel.
pub fn blend(bk: &super::blend::BlendK, s: [f32; 4], d: [f32; 4], c: [f32; 4]) -> [f32; 4] {
    std::array::from_fn(|ch| {
        let (sf, df, eq) = if ch == 3 { (bk.src_alpha, bk.dst_alpha, bk.eq_alpha) } else { (bk.src_rgb, bk.dst_rgb, bk.eq_rgb) };
        let (ts, td) = (s[ch] * factor(sf, ch, s, d, c), d[ch] * factor(df, ch, s, d, c));
        match eq {
            BlendEquation::Add => ts + td,
            BlendEquation::Subtract => ts - td,
            BlendEquation::ReverseSubtract => td - ts,
            BlendEquation::Min => s[ch].min(d[ch]),
            BlendEquation::Max => s[ch].max(d[ch]),
        }
    })
}

/// The wide colour buffer's write (see the module note).
pub(crate) struct WideOut;

impl ColorOut for WideOut {
    #[inline(always)]
    fn write(k: &Consts, fb: &mut FbView, i: usize, rgba: [f32; 4]) {
        let Some(w) = &k.wide else { return };
        let Some(old) = fb.wide.get(i).copied() else { return };
        let s = rgba.map(super::convert::sat01);
        let v = match (&k.logic, &k.blend) {
            // 16-bit buffers: the operation on the unorm16 values; float buffers: none.
            (Some(m), _) if w.store.is_unorm16() => {
                let (f, u) = (unorm16_fragment, crate::framebuffer::wide::unorm16);
                std::array::from_fn(|ch| (super::ops::logic::apply(m, f(s[ch]) as u32, u(old[ch]) as u32) & 0xFFFF) as f32 / 65535.0)
            }
            (Some(_), _) => s,
            (None, Some(bk)) => blend(bk, s, old, w.blend_color),
            (None, None) => s,
        };
        // Masked channels keep the stored value, which converts back to itself.
        let v = std::array::from_fn(|ch| if w.mask[ch] { v[ch] } else { old[ch] });
        fb.wide[i] = w.store.apply_fragment(v);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fragment::blend::BlendK;

    fn bk(src: BlendFactor, dst: BlendFactor, eq: BlendEquation) -> BlendK {
        BlendK { src_rgb: src, dst_rgb: dst, src_alpha: src, dst_alpha: dst, eq_rgb: eq, eq_alpha: eq, color: [0; 4] }
    }

    #[test]
    fn float_blending_is_unclamped_and_follows_the_equations() {
        use BlendEquation::*;
        use BlendFactor::*;
        let (s, d, c) = ([0.6, 0.6, 0.6, 0.6], [0.3, 1.5, -0.25, 0.7], [0.5; 4]);
        // Probed on llvmpipe's float buffer: ONE/ONE of 0.6 over the unclamped clear colour.
        let v = blend(&bk(One, One, Add), s, d, c);
        assert_eq!(v, [0.6 + 0.3, 0.6 + 1.5, 0.6 - 0.25, 0.6 + 0.7]);
        assert_eq!(blend(&bk(One, One, Subtract), s, d, c)[1], 0.6 - 1.5);
        assert_eq!(blend(&bk(One, One, ReverseSubtract), s, d, c)[1], 1.5 - 0.6);
        assert_eq!(blend(&bk(Zero, Zero, Min), s, d, c), [0.3, 0.6, -0.25, 0.6], "MIN/MAX ignore the factors");
        assert_eq!(blend(&bk(Zero, Zero, Max), s, d, c), [0.6, 1.5, 0.6, 0.7]);
        let a = blend(&bk(SrcAlpha, OneMinusSrcAlpha, Add), s, d, c);
        assert_eq!(a[0], 0.6 * 0.6 + 0.3 * (1.0 - 0.6));
        let sat = blend(&bk(SrcAlphaSaturate, Zero, Add), s, d, c);
        assert_eq!((sat[0], sat[3]), (0.6 * (0.6f32).min(1.0 - 0.7), 0.6));
        assert_eq!(blend(&bk(ConstantAlpha, OneMinusConstantColor, Add), s, d, c)[0], 0.6 * 0.5 + 0.3 * 0.5);
    }
}
