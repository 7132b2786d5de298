//! Texturing in the fragment stage (§3.8.6–3.8.14): coordinates, sampling, environments.
//!
//! ## Per chunk, for every enabled unit in order
//! ```text
//!  (S, T, R, Q) planes (attribute/w) ─► s = S/Q, t = T/Q, r = R/Q   (1D/2D; w cancels)
//!                                       (S, T, R) as the direction   (cube maps: q and w only
//!                                                                     scale it, §3.8.6)
//!  derivatives for λ: finite differences over the fragment's 2×2 quad (as llvmpipe)
//!  Sampler::sample ─► RGBA8 texels ─► texture environment (combine) ─► next unit
//! ```
//! The environment of every unit is a [`CombineK`]: the classic modes (REPLACE, MODULATE,
//! DECAL, BLEND, ADD) are translated, per base format, into the combine operation that gives
//! Table 3.22's result (as Mesa does), so one evaluator serves all. Each operation and each
//! argument source is chosen by a `match` outside the pixel loops; the loops themselves run
//! over the chunk's arrays without tests of GL state. Results are clamped to [0, 1] after each
//! unit (§3.8.13).
//!
//! A texture unit whose texture is incomplete is as if disabled (§3.8.10): it is not listed.

use super::CHUNK;
use crate::raster::{var, Planes};
use crate::texture::sample::{Sampler, TexCoords};
use crate::texture::{BaseFormat, Target};
use std::sync::Arc;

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

/// One enabled texture unit, ready to shade with.
#[derive(Clone, Debug)]
pub struct UnitK {
    /// The GL unit number (its coordinates are the TEX + 4·unit varyings).
    pub unit: usize,
    pub target: Target,
    pub sampler: Sampler,
    pub env: CombineK,
    /// The unit's TEXTURE_LOD_BIAS (TEXTURE_FILTER_CONTROL).
    pub bias: f32,
}

/// Every enabled unit, in unit order.
#[derive(Clone, Debug)]
pub struct TexK {
    pub units: Vec<UnitK>,
    /// Whether some combiner reads the primary colour (then it is kept aside).
    pub needs_primary: bool,
}

/// Shared texturing constants; compared by identity (a new one is built at every validate).
#[derive(Clone, Debug)]
pub struct TexRef(pub Arc<TexK>);

impl PartialEq for TexRef {
    fn eq(&self, o: &TexRef) -> bool {
        Arc::ptr_eq(&self.0, &o.0)
    }
}

/// Per-chunk scratch of the texturing stage.
pub(crate) struct TexScratch {
    pub coords: TexCoords,
    /// Texels of every enabled unit (index into `TexK::units`).
    pub texels: [[u32; CHUNK]; crate::state::MAX_TEXTURE_UNITS],
    pub primary: [[f32; CHUNK]; 4],
    args: [[[f32; CHUNK]; 4]; 3],
}

impl TexScratch {
    pub fn new() -> Box<TexScratch> {
        // Plain data: zeroed is a valid value of every field.
        Box::new(TexScratch {
            coords: TexCoords::default(),
            texels: [[0; CHUNK]; crate::state::MAX_TEXTURE_UNITS],
            primary: [[0.0; CHUNK]; 4],
            args: [[[0.0; CHUNK]; 4]; 3],
        })
    }
}

/// (s, t, r) of fragment (x, y): divided by q for 1D/2D, the raw direction for cube maps.
#[inline(always)]
fn coords_at(p: &Planes, base: usize, cube: bool, x: f32, y: f32) -> [f32; 3] {
    let s = p.var[base].at(x, y);
    let t = p.var[base + 1].at(x, y);
    let r = p.var[base + 2].at(x, y);
    if cube {
        [s, t, r]
    } else {
        let iq = 1.0 / p.var[base + 3].at(x, y);
        [s * iq, t * iq, r * iq]
    }
}

/// 0, 1, 2, … as floats: a pixel's offset in its chunk without an integer conversion.
static IOTA: [f32; CHUNK] = {
    let mut a = [0.0f32; CHUNK];
    let mut i = 0;
    while i < CHUNK {
        a[i] = i as f32;
        i += 1;
    }
    a
};

/// `lanes16!(n, i, { … })`: the body for i in 0..n rounded up to whole blocks of 16 lanes
/// (≤ CHUNK; lanes n.. compute values nobody reads). Each block is straight-line code of
/// sixteen lanes — one AVX-512 register, four SSE ones — with no scalar remainder (a
/// small triangle's span is often shorter than an unrolled vector loop, which left it all to
/// the remainder); the early exit keeps the block loop itself from being vectorised (with
/// gathers, across blocks).
macro_rules! lanes16 {
    ($n:expr, $i:ident, $body:block) => {
        for b in 0..CHUNK / 16 {
            if 16 * b >= $n {
                break;
            }
            #[allow(clippy::needless_range_loop)]
            for $i in 16 * b..16 * b + 16 $body
        }
    };
}
pub(crate) use lanes16;

/// Fill `c` with unit `u`'s coordinates for pixels x0 .. x0 + n of row y (and their
/// derivatives when the sampler needs them).
#[inline(always)]
fn fill_coords(u: &UnitK, p: &Planes, x0: i32, y: i32, n: usize, c: &mut TexCoords) {
    let base = var::TEX + 4 * u.unit;
    let cube = u.target == Target::Cube;
    let yc = y as f32 + 0.5;
    let n = n.min(CHUNK);
    // Row parts first, then one multiply-add per coordinate and pixel (the loops vectorise).
    let [ps, pt, pr, pq] = [&p.var[base], &p.var[base + 1], &p.var[base + 2], &p.var[base + 3]];
    let (rs, rt, rq) = (ps.b * yc + ps.c, pt.b * yc + pt.c, pq.b * yc + pq.c);
    let xf = x0 as f32 + 0.5;
    // Whole blocks of 16 (`lanes16`): lanes n.. get the planes' values there, which the
    // samplers read only as ignored SIMD lanes.
    if cube {
        let rr = pr.b * yc + pr.c;
        lanes16!(n, i, {
            let x = xf + IOTA[i];
            c.s[i] = ps.a * x + rs;
            c.t[i] = pt.a * x + rt;
            c.r[i] = pr.a * x + rr;
        });
    } else if u.sampler.needs_r() {
        // A depth comparison reads r = R/Q too (chosen per unit, not per pixel).
        let rr = pr.b * yc + pr.c;
        lanes16!(n, i, {
            let x = xf + IOTA[i];
            let iq = 1.0 / (pq.a * x + rq);
            c.s[i] = (ps.a * x + rs) * iq;
            c.t[i] = (pt.a * x + rt) * iq;
            c.r[i] = (pr.a * x + rr) * iq;
        });
    } else if pq.a == 0.0 && pq.b == 0.0 {
        // q/w constant over the primitive (no perspective, q = 1: most 2D drawing): one
        // reciprocal for the row. 1D and 2D sampling read r only for a depth comparison.
        let iq = 1.0 / rq;
        lanes16!(n, i, {
            let x = xf + IOTA[i];
            c.s[i] = (ps.a * x + rs) * iq;
            c.t[i] = (pt.a * x + rt) * iq;
        });
    } else {
        lanes16!(n, i, {
            let x = xf + IOTA[i];
            let iq = 1.0 / (pq.a * x + rq);
            c.s[i] = (ps.a * x + rs) * iq;
            c.t[i] = (pt.a * x + rt) * iq;
        });
    }
    if !u.sampler.needs_derivatives() {
        return;
    }
    // The quad's reference fragment is its lower-left one; differences to its right and
    // upper neighbours give the derivatives of every fragment in the quad.
    let qy = (y & !1) as f32 + 0.5;
    for i in 0..n {
        let qx = ((x0 + i as i32) & !1) as f32 + 0.5;
        let v00 = coords_at(p, base, cube, qx, qy);
        let v10 = coords_at(p, base, cube, qx + 1.0, qy);
        let v01 = coords_at(p, base, cube, qx, qy + 1.0);
        for k in 0..3 {
            c.dx[k][i] = v10[k] - v00[k];
            c.dy[k][i] = v01[k] - v00[k];
        }
    }
}

#[inline(always)]
pub(crate) fn unorm(t: u32, ch: usize) -> f32 {
    ((t >> (8 * ch)) & 0xff) as f32 * (1.0 / 255.0)
}

impl TexK {
    /// Whether the result is the single unit's texel itself: one unit whose environment
    /// replaces both colour and alpha by the texture (REPLACE on a format with alpha, or the
    /// equivalent COMBINE). The fragment stage then writes texels without converting them to
    /// float (`unorm8(t / 255) = t`, so the pixels are the same).
    pub fn is_direct(&self) -> bool {
        let [u] = self.units.as_slice() else { return false };
        let direct = |h: &Combiner, operand: Operand| h.op == Op::Replace && h.src[0] == Src::Texture && h.operand[0] == operand && h.scale == 1.0;
        direct(&u.env.rgb, Operand::Color) && direct(&u.env.alpha, Operand::Alpha)
    }

    /// Whether one unit textures, with the classic MODULATE (§3.8.13, Table 3.22: both
    /// halves previous × texture, plain operands) and no primary colour kept aside: the lit,
    /// textured surface, shaded by `stages::shade_modulate` in one pass.
    pub fn is_modulate(&self) -> bool {
        let [u] = self.units.as_slice() else { return false };
        let m = |h: &Combiner, operand: Operand| h.op == Op::Modulate && h.src[0] == Src::Previous && h.src[1] == Src::Texture && h.operand[0] == operand && h.operand[1] == operand;
        !self.needs_primary && m(&u.env.rgb, Operand::Color) && m(&u.env.alpha, Operand::Alpha)
    }
}

/// The direct path's texels ([`TexK::is_direct`]): unit 0's samples of fragments
/// x0 .. x0 + n of row y into `out`.
#[inline(always)]
pub(crate) fn sample_direct(k: &TexK, p: &Planes, x0: i32, y: i32, n: usize, s: &mut TexScratch, out: &mut [u32; CHUNK]) {
    let u = &k.units[0];
    fill_coords(u, p, x0, y, n, &mut s.coords);
    u.sampler.sample(&s.coords, n, u.bias, out);
}

/// What a combiner argument may read besides the previous colour.
struct Inputs<'a> {
    /// Every enabled unit's texels; `ui` is this unit's index.
    texels: &'a [[u32; CHUNK]; crate::state::MAX_TEXTURE_UNITS],
    ui: usize,
    primary: &'a [[f32; CHUNK]; 4],
    constant: [f32; 4],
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
fn combine_unit(env: &CombineK, inp: &Inputs, rgba: &mut [[f32; CHUNK]; 4], args: &mut [[[f32; CHUNK]; 4]; 3], n: usize) {
    combine_half(&env.rgb, true, inp, rgba, args, n);
    if env.rgb.op != Op::Dot3Rgba {
        combine_half(&env.alpha, false, inp, rgba, args, n);
    }
}

/// Texture fragments x0 .. x0 + n of row y whose interpolated primary colours are in `rgba`,
/// leaving the colour after the last enabled unit's environment there.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
pub(crate) fn apply(k: &TexK, p: &Planes, x0: i32, y: i32, n: usize, rgba: &mut [[f32; CHUNK]; 4], s: &mut TexScratch) {
    if k.needs_primary {
        s.primary = *rgba;
    }
    for (ui, u) in k.units.iter().enumerate() {
        fill_coords(u, p, x0, y, n, &mut s.coords);
        u.sampler.sample(&s.coords, n, u.bias, &mut s.texels[ui]);
    }
    for (ui, u) in k.units.iter().enumerate() {
        let inp = Inputs { texels: &s.texels, ui, primary: &s.primary, constant: u.env.constant };
        combine_unit(&u.env, &inp, rgba, &mut s.args, n);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

#[cfg(test)]
mod path_tests {
    use super::*;
    use crate::fragment::{FragmentInputs, FragmentPath};
    use crate::framebuffer::{FbConfig, Framebuffer};
    use crate::state::State;
    use crate::texture::{Filter, Level, Params};

    fn unit(unit: usize, base: BaseFormat, mode: ClassicMode) -> UnitK {
        let level = Arc::new(Level { width: 2, height: 2, border: 0, internal_format: 0x1908, base, texels: vec![0xff00_00ff; 4] });
        let params = Params { min_filter: Filter::Nearest, mag_filter: Filter::Nearest, ..Params::default() };
        let sampler = Sampler::new(Target::T2D, &params, vec![vec![level]], false);
        UnitK { unit, target: Target::T2D, sampler, env: CombineK::classic(mode, base, [0.0; 4]), bias: 0.0 }
    }

    fn path(st: &State, units: Vec<UnitK>) -> String {
        let fb = Framebuffer::new(4, 4, FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let tex = Some(TexRef(Arc::new(TexK { units, needs_primary: false })));
        FragmentPath::new(st, &fb, &FragmentInputs { color_sum: false, tex, count: None }).describe()
    }

    /// The direct texel path is chosen exactly when the texel is the colour (one unit,
    /// REPLACE of a format with alpha, nothing after it), so tests/core's comparison of it
    /// with the float path compares two different paths.
    #[test]
    fn direct_path_is_chosen_only_when_the_texel_is_the_colour() {
        let st = State::default();
        assert!(path(&st, vec![unit(0, BaseFormat::Rgba, ClassicMode::Replace)]).contains("texel-direct"));
        assert!(path(&st, vec![unit(0, BaseFormat::LuminanceAlpha, ClassicMode::Replace)]).contains("texel-direct"));
        for units in [
            vec![unit(0, BaseFormat::Rgb, ClassicMode::Replace)],
            vec![unit(0, BaseFormat::Rgba, ClassicMode::Modulate)],
            vec![unit(0, BaseFormat::Rgba, ClassicMode::Replace), unit(1, BaseFormat::Rgba, ClassicMode::Replace)],
        ] {
            let d = path(&st, units);
            assert!(d.contains("shade+tex") && !d.contains("direct"), "{d}");
        }
        let mut fog = State::default();
        fog.enables.fog = true;
        assert!(!path(&fog, vec![unit(0, BaseFormat::Rgba, ClassicMode::Replace)]).contains("direct"), "fog follows the texel");
    }
}
