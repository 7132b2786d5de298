//! Texturing in the fragment stage (§3.8.6–3.8.14): coordinates and sampling, then each
//! unit's environment (fragment/ops/texenv.rs).
//!
//! ## Per chunk, for every enabled unit in order
//! ```text
//!  (S, T, R, Q) planes (attribute/w) ─► s = S/Q, t = T/Q, r = R/Q   (1D/2D; w cancels)
//!                                       (S, T, R) as the direction   (cube maps: q and w only
//!                                                                     scale it, §3.8.6)
//!  derivatives for λ: finite differences over the fragment's 2×2 quad (as llvmpipe)
//!  Sampler::sample ─► RGBA8 texels ─► texture environment (combine) ─► next unit
//! ```
//! The environment of every unit is a [`CombineK`] (fragment/ops/texenv.rs); the loops run
//! over the chunk's arrays without tests of GL state.
//!
//! A texture unit whose texture is incomplete is as if disabled (§3.8.10): it is not listed.

use super::CHUNK;
use crate::raster::{var, Planes};
use crate::texture::sample::{Sampler, TexCoords};
use crate::texture::Target;
use std::sync::Arc;

pub use super::ops::texenv::{ClassicMode, CombineK, Combiner, Op, Operand, Src};
use super::ops::texenv::{combine_unit, Inputs};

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
    /// The combiner arguments of one unit (fragment/ops/texenv.rs).
    pub args: [[[f32; CHUNK]; 4]; 3],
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
mod path_tests {
    use super::*;
    use crate::texture::BaseFormat;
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
