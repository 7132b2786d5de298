//! Which texture units texture, with what (§3.8.16), resolved when state changes.
//!
//! For each unit: the enabled target of highest precedence (CUBE_MAP > 2D > 1D), its bound
//! object, and that object's sampled levels. A unit whose object is incomplete is skipped —
//! "as if texture mapping were disabled" for it (§3.8.10). The unit's environment becomes a
//! [`CombineK`]: the classic modes are translated per base format (Table 3.22), COMBINE is
//! taken as set (Tables 3.23–3.24).

use super::object::TextureTable;
use super::sample::Sampler;
use super::Target;
use crate::fragment::texturing::{ClassicMode, CombineK, Combiner, Op, Operand, Src, TexK, TexRef, UnitK};
use crate::state::texenv::{self, CombineFunc, EnvMode, Source, TexEnvState};
use crate::state::{State, MAX_TEXTURE_UNITS};
use std::sync::Arc;

/// The texturing constants for the current state, and the mask of units that texture.
pub fn resolve(st: &State, table: &TextureTable) -> (Option<TexRef>, u8) {
    let mut units = Vec::new();
    for u in 0..MAX_TEXTURE_UNITS {
        let en = &st.enables.tex[u];
        let target = if en.tex_cube {
            Target::Cube
        } else if en.tex_2d {
            Target::T2D
        } else if en.tex_1d {
            Target::T1D
        } else {
            continue;
        };
        let Some(obj) = table.get(st.texunits[u].bound[target.index()], target) else { continue };
        let Some(levels) = obj.sampled_levels() else { continue };
        let levels = obj.linear.sampled(levels);
        let seamless = st.enables.texture_cube_map_seamless;
        let sampler = Sampler::new(target, &obj.params, levels, seamless);
        let env = &st.texunits[u].env;
        units.push(UnitK { unit: u, target, env: combine_k(env, sampler.base_format()), sampler, bias: env.lod_bias });
    }
    if units.is_empty() {
        return (None, 0);
    }
    // Crossbar sources name GL units; point them at the enabled list (None: that unit does
    // not texture — an undefined result in the spec, zeros here).
    let index_of: Vec<Option<usize>> = (0..MAX_TEXTURE_UNITS).map(|u| units.iter().position(|x| x.unit == u)).collect();
    let mut needs_primary = false;
    let mask = units.iter().fold(0u8, |m, x| m | 1 << x.unit);
    for x in units.iter_mut() {
        for half in [&mut x.env.rgb, &mut x.env.alpha] {
            for s in half.src.iter_mut() {
                if let Src::TextureOf(Some(gl_unit)) = *s {
                    *s = Src::TextureOf(index_of[gl_unit]);
                }
                needs_primary |= *s == Src::Primary;
            }
        }
    }
    (Some(TexRef(Arc::new(TexK { units, needs_primary }))), mask)
}

/// The unit's environment as a combiner. `Src::TextureOf` holds the GL unit number here;
/// [`resolve`] turns it into an index of the enabled units.
fn combine_k(env: &TexEnvState, base: super::BaseFormat) -> CombineK {
    let classic = |m| CombineK::classic(m, base, env.color);
    match env.mode {
        EnvMode::Replace => classic(ClassicMode::Replace),
        EnvMode::Modulate => classic(ClassicMode::Modulate),
        EnvMode::Decal => classic(ClassicMode::Decal),
        EnvMode::Blend => classic(ClassicMode::Blend),
        EnvMode::Add => classic(ClassicMode::Add),
        EnvMode::Combine => CombineK {
            rgb: combiner(env.combine_rgb, &env.source_rgb, &env.operand_rgb, env.rgb_scale),
            alpha: combiner(env.combine_alpha, &env.source_alpha, &env.operand_alpha, env.alpha_scale),
            constant: env.color,
        },
    }
}

fn combiner(f: CombineFunc, src: &[Source; 3], operand: &[texenv::Operand; 3], scale: f32) -> Combiner {
    let op = match f {
        CombineFunc::Replace => Op::Replace,
        CombineFunc::Modulate => Op::Modulate,
        CombineFunc::Add => Op::Add,
        CombineFunc::AddSigned => Op::AddSigned,
        CombineFunc::Interpolate => Op::Interpolate,
        CombineFunc::Subtract => Op::Subtract,
        CombineFunc::Dot3Rgb => Op::Dot3Rgb,
        CombineFunc::Dot3Rgba => Op::Dot3Rgba,
    };
    let src = src.map(|s| match s {
        Source::Texture => Src::Texture,
        Source::Unit(u) => Src::TextureOf(Some(u as usize)),
        Source::Constant => Src::Constant,
        Source::PrimaryColor => Src::Primary,
        Source::Previous => Src::Previous,
    });
    let operand = operand.map(|o| match o {
        texenv::Operand::SrcColor => Operand::Color,
        texenv::Operand::OneMinusSrcColor => Operand::OneMinusColor,
        texenv::Operand::SrcAlpha => Operand::Alpha,
        texenv::Operand::OneMinusSrcAlpha => Operand::OneMinusAlpha,
    });
    Combiner { op, src, operand, scale }
}
