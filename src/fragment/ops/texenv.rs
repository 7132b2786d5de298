//! The texture environment (§3.8.13): how each enabled unit combines its texel with the
//! previous unit's colour. Every unit's environment is a [`CombineK`]: the classic modes
//! (REPLACE, MODULATE, DECAL, BLEND, ADD) are translated, per base format, into the combine
//! operation that gives Table 3.22's result (as Mesa does), so one evaluator serves all
//! (ARB_texture_env_combine's Tables 3.23–3.24). Each operation and argument source is
//! chosen by a `match` outside the pixel loops; results are clamped to [0, 1] after each
//! unit. Coordinates and sampling, which come first, are fragment/texturing.rs.

use crate::fragment::texturing::{lanes16, unorm};
use crate::fragment::CHUNK;
use crate::texture::BaseFormat;

/// Where a combine argument comes from (§3.8.13, Table 3.24).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Src {
    /// This unit's texel.
    Texture,
    /// Another unit's texel (GL 1.4 crossbar); the index into [`TexK::units`] if that unit is
    /// enabled, None (zeros) if not — the spec leaves that case undefined.
    TextureOf(Option<usize>),
    Constant,
    Primary,
    Previous,
}

/// Operand applied to a source (Table 3.24): for RGB args the colour or the alpha, either
/// possibly inverted; alpha args use only the alpha forms.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    Color,
    OneMinusColor,
    Alpha,
    OneMinusAlpha,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    /// 4·((a0 − ½)·(a1 − ½)) summed over RGB, replicated (RGB only).
    Dot3Rgb,
    /// As Dot3Rgb, and written to alpha too (the alpha combiner is ignored).
    Dot3Rgba,
}

impl Op {
    fn args(self) -> usize {
        match self {
            Op::Replace => 1,
            Op::Interpolate => 3,
            _ => 2,
        }
    }
}

/// One half (RGB or alpha) of a unit's combiner.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Combiner {
    pub op: Op,
    pub src: [Src; 3],
    pub operand: [Operand; 3],
    pub scale: f32,
}

/// A unit's texture environment, resolved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CombineK {
    pub rgb: Combiner,
    pub alpha: Combiner,
    /// TEXTURE_ENV_COLOR.
    pub constant: [f32; 4],
}

/// The classic modes of Table 3.22.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClassicMode {
    Replace,
    Modulate,
    Decal,
    Blend,
    Add,
}

impl CombineK {
    /// The combiner giving `mode`'s result (Table 3.22) for a texture of base format `base`.
    /// DECAL on formats other than RGB and RGBA is undefined in the spec; it passes the
    /// fragment colour through here.
    pub fn classic(mode: ClassicMode, base: BaseFormat, constant: [f32; 4]) -> CombineK {
        use BaseFormat as B;
        use Op::*;
        use Operand::*;
        use Src::*;
        let c = |op: Op, src: [Src; 3], operand: [Operand; 3]| Combiner { op, src, operand, scale: 1.0 };
        let keep_c = c(Replace, [Previous; 3], [Color; 3]);
        let keep_a = c(Replace, [Previous; 3], [Alpha; 3]);
        let has_color = !matches!(base, B::Alpha);
        let has_alpha = matches!(base, B::Alpha | B::LuminanceAlpha | B::Intensity | B::Rgba);
        let (rgb, alpha) = match mode {
            ClassicMode::Replace => (
                if has_color { c(Replace, [Texture; 3], [Color; 3]) } else { keep_c },
                if has_alpha { c(Replace, [Texture; 3], [Alpha; 3]) } else { keep_a },
            ),
            ClassicMode::Modulate => (
                if has_color { c(Modulate, [Previous, Texture, Texture], [Color; 3]) } else { keep_c },
                if has_alpha { c(Modulate, [Previous, Texture, Texture], [Alpha; 3]) } else { keep_a },
            ),
            ClassicMode::Decal => match base {
                B::Rgb => (c(Replace, [Texture; 3], [Color; 3]), keep_a),
                // Cf (1 − At) + Ct At = interpolate(Ct, Cf, At).
                B::Rgba => (c(Interpolate, [Texture, Previous, Texture], [Color, Color, Alpha]), keep_a),
                _ => (keep_c, keep_a),
            },
            ClassicMode::Blend => (
                // Cf (1 − Ct) + Cc Ct = interpolate(Cc, Cf, Ct).
                if has_color { c(Interpolate, [Constant, Previous, Texture], [Color; 3]) } else { keep_c },
                match base {
                    B::Intensity => c(Interpolate, [Constant, Previous, Texture], [Alpha; 3]),
                    _ if has_alpha => c(Modulate, [Previous, Texture, Texture], [Alpha; 3]),
                    _ => keep_a,
                },
            ),
            ClassicMode::Add => (
                if has_color { c(Add, [Previous, Texture, Texture], [Color; 3]) } else { keep_c },
                match base {
                    B::Intensity => c(Add, [Previous, Texture, Texture], [Alpha; 3]),
                    _ if has_alpha => c(Modulate, [Previous, Texture, Texture], [Alpha; 3]),
                    _ => keep_a,
                },
            ),
        };
        CombineK { rgb, alpha, constant }
    }
}

/// What a combiner argument may read besides the previous colour.
pub(crate) struct Inputs<'a> {
    /// Every enabled unit's texels; `ui` is this unit's index.
    pub texels: &'a [[u32; CHUNK]; crate::state::MAX_TEXTURE_UNITS],
    pub ui: usize,
    pub primary: &'a [[f32; CHUNK]; 4],
    pub constant: [f32; 4],
}

/// Argument `j` of combiner half `h` (RGB: channels 0..3, alpha: channel 3) into `out`.
#[inline(always)]
fn fetch_arg(h: &Combiner, j: usize, rgb: bool, inp: &Inputs, prev: &[[f32; CHUNK]; 4], n: usize, out: &mut [[f32; CHUNK]; 4]) {
    let chans = if rgb { 0..3 } else { 3..4 };
    let op = h.operand[j];
    // The source channel each output channel reads (colour, or alpha replicated).
    let src_ch = |ch: usize| match op {
        Operand::Color | Operand::OneMinusColor => ch,
        Operand::Alpha | Operand::OneMinusAlpha => 3,
    };
    let invert = matches!(op, Operand::OneMinusColor | Operand::OneMinusAlpha);
    for ch in chans {
        let sc = src_ch(ch);
        let o = &mut out[ch][..n];
        match h.src[j] {
            Src::Texture | Src::TextureOf(Some(_)) => {
                let unit = if let Src::TextureOf(Some(u)) = h.src[j] { u } else { inp.ui };
                let t = &inp.texels[unit][..n];
                for i in 0..n {
                    o[i] = unorm(t[i], sc);
                }
            }
            Src::TextureOf(None) => o.fill(0.0),
            Src::Constant => o.fill(inp.constant[sc]),
            Src::Primary => o.copy_from_slice(&inp.primary[sc][..n]),
            Src::Previous => o.copy_from_slice(&prev[sc][..n]),
        }
        if invert {
            for v in o.iter_mut() {
                *v = 1.0 - *v;
            }
        }
    }
}

/// Apply combiner half `h` to `prev` (its RGB or alpha channels; DOT3_RGBA writes all four).
/// The arguments are all fetched before anything is written, so an RGB half may read the
/// previous alpha; run the RGB half first: the alpha half reads only channel 3, which the RGB
/// half leaves alone (except DOT3_RGBA, after which there is no alpha half).
#[inline(always)]
fn combine_half(h: &Combiner, rgb: bool, inp: &Inputs, prev: &mut [[f32; CHUNK]; 4], args: &mut [[[f32; CHUNK]; 4]; 3], n: usize) {
    let n = n.min(CHUNK);
    if combine_common(h, rgb, inp, prev, n) {
        return;
    }
    for (j, a) in args.iter_mut().enumerate().take(h.op.args()) {
        fetch_arg(h, j, rgb, inp, prev, n, a);
    }
    let chans = if rgb { 0..3 } else { 3..4 };
    let sc = h.scale;
    let [a0, a1, a2] = &*args;
    match h.op {
        Op::Dot3Rgb | Op::Dot3Rgba => {
            let mut d = [0.0f32; CHUNK];
            for (i, di) in d.iter_mut().enumerate().take(n) {
                let mut acc = 0.0;
                for ch in 0..3 {
                    acc += (a0[ch][i] - 0.5) * (a1[ch][i] - 0.5);
                }
                *di = (4.0 * acc * sc).clamp(0.0, 1.0);
            }
            let last = if h.op == Op::Dot3Rgba { 4 } else { 3 };
            for o in prev.iter_mut().take(last) {
                o[..n].copy_from_slice(&d[..n]);
            }
        }
        op => {
            for ch in chans {
                let (x, y, z, o) = (&a0[ch][..n], &a1[ch][..n], &a2[ch][..n], &mut prev[ch][..n]);
                match op {
                    Op::Replace => (0..n).for_each(|i| o[i] = (x[i] * sc).clamp(0.0, 1.0)),
                    Op::Modulate => (0..n).for_each(|i| o[i] = (x[i] * y[i] * sc).clamp(0.0, 1.0)),
                    Op::Add => (0..n).for_each(|i| o[i] = ((x[i] + y[i]) * sc).clamp(0.0, 1.0)),
                    Op::AddSigned => (0..n).for_each(|i| o[i] = ((x[i] + y[i] - 0.5) * sc).clamp(0.0, 1.0)),
                    Op::Subtract => (0..n).for_each(|i| o[i] = ((x[i] - y[i]) * sc).clamp(0.0, 1.0)),
                    Op::Interpolate => (0..n).for_each(|i| o[i] = ((x[i] * z[i] + y[i] * (1.0 - z[i])) * sc).clamp(0.0, 1.0)),
                    Op::Dot3Rgb | Op::Dot3Rgba => unreachable!(),
                }
            }
        }
    }
}

/// REPLACE(texture) and MODULATE(previous, texture) with plain operands — the classic
/// REPLACE and MODULATE — computed in place without argument arrays: the same operations on
/// the same values as the general code, so the same bits. False if `h` is not one of them.
#[inline(always)]
fn combine_common(h: &Combiner, rgb: bool, inp: &Inputs, prev: &mut [[f32; CHUNK]; 4], n: usize) -> bool {
    let plain = if rgb { Operand::Color } else { Operand::Alpha };
    let chans = if rgb { 0..3 } else { 3..4 };
    let t = &inp.texels[inp.ui];
    let sc = h.scale;
    // Whole blocks of 16 (`lanes16`); lanes n.. are never read.
    match (h.op, h.src[0], h.src[1]) {
        (Op::Replace, Src::Texture, _) if h.operand[0] == plain => {
            for ch in chans {
                let o = &mut prev[ch];
                lanes16!(n, i, { o[i] = (unorm(t[i], ch) * sc).clamp(0.0, 1.0) });
            }
            true
        }
        (Op::Modulate, Src::Previous, Src::Texture) if h.operand[0] == plain && h.operand[1] == plain => {
            for ch in chans {
                let o = &mut prev[ch];
                lanes16!(n, i, { o[i] = (o[i] * unorm(t[i], ch) * sc).clamp(0.0, 1.0) });
            }
            true
        }
        _ => false,
    }
}

/// One unit's environment on `rgba` (both halves, RGB first).
#[inline(always)]
pub(crate) fn combine_unit(env: &CombineK, inp: &Inputs, rgba: &mut [[f32; CHUNK]; 4], args: &mut [[[f32; CHUNK]; 4]; 3], n: usize) {
    combine_half(&env.rgb, true, inp, rgba, args, n);
    if env.rgb.op != Op::Dot3Rgba {
        combine_half(&env.alpha, false, inp, rgba, args, n);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fragment::texturing::TexScratch;

    fn eval_one(env: CombineK, prev: [f32; 4], tex: [u8; 4], primary: [f32; 4]) -> [f32; 4] {
        let mut s = TexScratch::new();
        s.texels[0][0] = u32::from_le_bytes(tex);
        let mut rgba = [[0.0; CHUNK]; 4];
        for ch in 0..4 {
            rgba[ch][0] = prev[ch];
            s.primary[ch][0] = primary[ch];
        }
        let inp = Inputs { texels: &s.texels, ui: 0, primary: &s.primary, constant: env.constant };
        combine_unit(&env, &inp, &mut rgba, &mut s.args, 1);
        [rgba[0][0], rgba[1][0], rgba[2][0], rgba[3][0]]
    }

    fn close(a: [f32; 4], b: [f32; 4]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-6)
    }

    /// Table 3.22, every classic mode on every base format, against the table's formulas.
    #[test]
    fn classic_modes_follow_table_3_22() {
        use BaseFormat as B;
        let cf = [0.2, 0.4, 0.6, 0.8];
        let cc = [0.9, 0.1, 0.5, 0.3];
        // Texels as stored (Table 3.20 expansion): values chosen on the 1/255 grid.
        let (l, a, r, g, b) = (51.0 / 255.0, 204.0 / 255.0, 102.0 / 255.0, 153.0 / 255.0, 255.0 / 255.0);
        let stored = |base: B| -> ([u8; 4], [f32; 4]) {
            match base {
                B::Alpha => ([0, 0, 0, 204], [0.0, 0.0, 0.0, a]),
                B::Luminance => ([51, 51, 51, 255], [l, l, l, 1.0]),
                B::LuminanceAlpha => ([51, 51, 51, 204], [l, l, l, a]),
                B::Intensity => ([51, 51, 51, 51], [l, l, l, l]),
                B::Rgb => ([102, 153, 255, 255], [r, g, b, 1.0]),
                B::Rgba => ([102, 153, 255, 204], [r, g, b, a]),
                B::Depth => unreachable!("the environment never sees DEPTH_COMPONENT"),
            }
        };
        let lerp = |f: f32, c: f32, t: f32| f * (1.0 - t) + c * t;
        for base in [B::Alpha, B::Luminance, B::LuminanceAlpha, B::Intensity, B::Rgb, B::Rgba] {
            let (bytes, t) = stored(base);
            let has_c = base != B::Alpha;
            let has_a = matches!(base, B::Alpha | B::LuminanceAlpha | B::Intensity | B::Rgba);
            let pick = |c: [f32; 3], al: f32| [c[0], c[1], c[2], al];
            let fc = [cf[0], cf[1], cf[2]];
            let tc = [t[0], t[1], t[2]];
            let expect = |mode: ClassicMode| -> [f32; 4] {
                match mode {
                    ClassicMode::Replace => pick(if has_c { tc } else { fc }, if has_a { t[3] } else { cf[3] }),
                    ClassicMode::Modulate => pick(if has_c { [fc[0] * tc[0], fc[1] * tc[1], fc[2] * tc[2]] } else { fc }, if has_a { cf[3] * t[3] } else { cf[3] }),
                    ClassicMode::Decal => match base {
                        B::Rgb => pick(tc, cf[3]),
                        B::Rgba => pick([lerp(fc[0], tc[0], t[3]), lerp(fc[1], tc[1], t[3]), lerp(fc[2], tc[2], t[3])], cf[3]),
                        _ => cf,
                    },
                    ClassicMode::Blend => pick(
                        if has_c { [lerp(fc[0], cc[0], tc[0]), lerp(fc[1], cc[1], tc[1]), lerp(fc[2], cc[2], tc[2])] } else { fc },
                        match base {
                            B::Intensity => lerp(cf[3], cc[3], t[3]),
                            _ if has_a => cf[3] * t[3],
                            _ => cf[3],
                        },
                    ),
                    ClassicMode::Add => pick(
                        if has_c { [(fc[0] + tc[0]).min(1.0), (fc[1] + tc[1]).min(1.0), (fc[2] + tc[2]).min(1.0)] } else { fc },
                        match base {
                            B::Intensity => (cf[3] + t[3]).min(1.0),
                            _ if has_a => cf[3] * t[3],
                            _ => cf[3],
                        },
                    ),
                }
            };
            for mode in [ClassicMode::Replace, ClassicMode::Modulate, ClassicMode::Decal, ClassicMode::Blend, ClassicMode::Add] {
                let got = eval_one(CombineK::classic(mode, base, cc), cf, bytes, [0.0; 4]);
                assert!(close(got, expect(mode)), "{mode:?} {base:?}: {got:?} vs {:?}", expect(mode));
            }
        }
    }

    #[test]
    fn combine_ops_operands_scale_and_dot3() {
        use Operand::*;
        use Src::*;
        let half = |op: Op, src: [Src; 3], operand: [Operand; 3], scale: f32| Combiner { op, src, operand, scale };
        let prev = [0.5, 0.25, 1.0, 0.5];
        let prim = [0.1, 0.2, 0.3, 0.4];
        let tex = [255u8, 0, 51, 102];
        let t = [1.0, 0.0, 0.2, 0.4];
        let cc = [0.3, 0.6, 0.9, 0.2];
        // SUBTRACT(texture, primary) ×2, alpha ADD_SIGNED(previous, 1 − texture alpha) ×4.
        let env = CombineK {
            rgb: half(Op::Subtract, [Texture, Primary, Constant], [Color, Color, Alpha], 2.0),
            alpha: half(Op::AddSigned, [Previous, Texture, Constant], [Alpha, OneMinusAlpha, Alpha], 4.0),
            constant: cc,
        };
        let got = eval_one(env, prev, tex, prim);
        let want = [((t[0] - prim[0]) * 2.0f32).clamp(0.0, 1.0), 0.0, ((t[2] - prim[2]) * 2.0f32).clamp(0.0, 1.0), ((0.5 + (1.0 - t[3]) - 0.5) * 4.0f32).clamp(0.0, 1.0)];
        assert!(close(got, want), "{got:?} vs {want:?}");
        // INTERPOLATE(constant, previous, 1 − texture colour); alpha REPLACE(constant alpha).
        let env = CombineK {
            rgb: half(Op::Interpolate, [Constant, Previous, Texture], [Color, Color, OneMinusColor], 1.0),
            alpha: half(Op::Replace, [Constant, Previous, Texture], [Alpha; 3], 1.0),
            constant: cc,
        };
        let got = eval_one(env, prev, tex, prim);
        let l = |a: f32, b: f32, c: f32| a * c + b * (1.0 - c);
        let want = [l(cc[0], prev[0], 1.0 - t[0]), l(cc[1], prev[1], 1.0 - t[1]), l(cc[2], prev[2], 1.0 - t[2]), cc[3]];
        assert!(close(got, want), "{got:?} vs {want:?}");
        // DOT3_RGBA of (texture, constant) replicates into alpha; DOT3_RGB leaves alpha.
        let d = 4.0 * ((t[0] - 0.5) * (cc[0] - 0.5) + (t[1] - 0.5) * (cc[1] - 0.5) + (t[2] - 0.5) * (cc[2] - 0.5));
        let d = d.clamp(0.0, 1.0);
        let mut env = CombineK {
            rgb: half(Op::Dot3Rgba, [Texture, Constant, Constant], [Color; 3], 1.0),
            alpha: half(Op::Replace, [Primary; 3], [Alpha; 3], 1.0),
            constant: cc,
        };
        assert!(close(eval_one(env, prev, tex, prim), [d, d, d, d]));
        env.rgb.op = Op::Dot3Rgb;
        assert!(close(eval_one(env, prev, tex, prim), [d, d, d, prim[3]]));
    }
}

