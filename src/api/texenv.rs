//! glTexEnv and glGetTexEnv (§3.8.13–3.8.14), on the active texture unit.
//!
//! Targets: TEXTURE_ENV, TEXTURE_FILTER_CONTROL (pname TEXTURE_LOD_BIAS only) and POINT_SPRITE
//! (pname COORD_REPLACE, TRUE or FALSE, else INVALID_VALUE as Mesa; stored in the point group,
//! §3.4.1).
//! - Unknown target or pname, or a value outside the pname's set → INVALID_ENUM: the mode
//!   (no SUBTRACT there), COMBINE_ALPHA without the DOT3 forms, OPERANDn_ALPHA only the
//!   SRC_ALPHA pair, sources TEXTURE, TEXTUREi (i < MAX_TEXTURE_UNITS), CONSTANT,
//!   PRIMARY_COLOR, PREVIOUS (Mesa also takes ZERO / ONE, an extension).
//! - RGB_SCALE / ALPHA_SCALE other than 1, 2, 4 → INVALID_VALUE.
//! - TEXTURE_ENV_COLOR only through the …v forms (the scalar form → INVALID_ENUM, as the
//!   man page lists; Mesa takes (v, 0, 0, 0)); integers map by Table 2.9 ((2c + 1)/(2³² − 1),
//!   as Mesa), then clamp to [0, 1].
//! - Enum values given as floats are truncated (as Mesa).
//! - TEXTURE_LOD_BIAS is stored as given (any float; the sampler clamps it). glGetTexEnviv
//!   of it rounds (§6.1.2); Mesa truncates.

use crate::api::texgen::enum_param;
use crate::command::P4;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::texenv::{nth, CombineFunc, EnvMode, Operand, Source};
use crate::state::Got;
use crate::state::dirty::Dirty;

impl Context {
    /// glTexEnv{i,f}{,v}: `vector` for the …v forms.
    pub(crate) fn tex_env(&mut self, target: u32, pname: u32, p: P4, vector: bool) -> GlResult {
        let unit = self.st.active_texture;
        let env = &mut self.st.texunits[unit].env;
        match target {
            gl::TEXTURE_ENV => {}
            gl::TEXTURE_FILTER_CONTROL if pname == gl::TEXTURE_LOD_BIAS => {
                env.lod_bias = p.floats()[0];
                self.touch(Dirty::TEXTURE);
                return Ok(());
            }
            gl::POINT_SPRITE if pname == gl::COORD_REPLACE => {
                let on = match enum_param(&p) {
                    0 => false,
                    1 => true,
                    _ => return Err(ErrorCode::InvalidValue),
                };
                self.st.point.coord_replace[unit] = on;
                self.touch(Dirty::TEXTURE);
                return Ok(());
            }
            _ => return Err(ErrorCode::InvalidEnum),
        }
        let e = enum_param(&p);
        let bad = ErrorCode::InvalidEnum;
        match pname {
            gl::TEXTURE_ENV_MODE => env.mode = EnvMode::from_gl(e).ok_or(bad)?,
            gl::TEXTURE_ENV_COLOR if vector => env.color = p.colors().map(|x| x.max(0.0).min(1.0)),
            gl::COMBINE_RGB => env.combine_rgb = CombineFunc::from_gl(e, false).ok_or(bad)?,
            gl::COMBINE_ALPHA => env.combine_alpha = CombineFunc::from_gl(e, true).ok_or(bad)?,
            gl::RGB_SCALE | gl::ALPHA_SCALE => {
                let s = p.floats()[0];
                if s != 1.0 && s != 2.0 && s != 4.0 {
                    return Err(ErrorCode::InvalidValue);
                }
                if pname == gl::RGB_SCALE {
                    env.rgb_scale = s;
                } else {
                    env.alpha_scale = s;
                }
            }
            p => {
                if let Some(n) = nth(p, gl::SRC0_RGB) {
                    env.source_rgb[n] = Source::from_gl(e).ok_or(bad)?;
                } else if let Some(n) = nth(p, gl::SRC0_ALPHA) {
                    env.source_alpha[n] = Source::from_gl(e).ok_or(bad)?;
                } else if let Some(n) = nth(p, gl::OPERAND0_RGB) {
                    env.operand_rgb[n] = Operand::from_gl(e, false).ok_or(bad)?;
                } else if let Some(n) = nth(p, gl::OPERAND0_ALPHA) {
                    env.operand_alpha[n] = Operand::from_gl(e, true).ok_or(bad)?;
                } else {
                    return Err(bad);
                }
            }
        }
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    /// glGetTexEnv{i,f}v: `None` (with the error recorded) for a bad target or pname, or
    /// between Begin and End.
    pub fn get_tex_env(&mut self, target: u32, pname: u32) -> Option<Got> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let unit = self.st.active_texture;
        let g = if target == gl::POINT_SPRITE && pname == gl::COORD_REPLACE {
            Some(Got::bool(self.st.point.coord_replace[unit]))
        } else {
            self.st.texunits[unit].env.get(target, pname)
        };
        if g.is_none() {
            self.record(ErrorCode::InvalidEnum);
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::Cmd;
    use crate::context::ContextConfig;
    use crate::state::texenv::TexEnvState;

    fn te(pname: u32, p: P4) -> Cmd {
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname, p, vector: true }
    }
    fn i1(v: u32) -> P4 {
        P4::I([v as i32, 0, 0, 0])
    }

    #[test]
    fn sets_typed_state_on_the_active_unit() {
        let mut c = Context::new(ContextConfig::default(), 4, 4);
        c.submit(Cmd::ActiveTexture(gl::TEXTURE1));
        c.submit(te(gl::TEXTURE_ENV_MODE, i1(gl::COMBINE)));
        c.submit(te(gl::COMBINE_RGB, i1(gl::DOT3_RGBA)));
        c.submit(te(gl::COMBINE_ALPHA, P4::F([gl::SUBTRACT as f32, 0.0, 0.0, 0.0])));
        c.submit(te(gl::SRC2_ALPHA, i1(gl::TEXTURE3)));
        c.submit(te(gl::OPERAND1_RGB, i1(gl::ONE_MINUS_SRC_ALPHA)));
        c.submit(te(gl::OPERAND2_ALPHA, i1(gl::ONE_MINUS_SRC_ALPHA)));
        c.submit(te(gl::RGB_SCALE, P4::I([4, 0, 0, 0])));
        c.submit(te(gl::TEXTURE_ENV_COLOR, P4::F([2.0, -1.0, 0.5, f32::NAN])));
        c.submit(Cmd::TexEnv { target: gl::TEXTURE_FILTER_CONTROL, pname: gl::TEXTURE_LOD_BIAS, p: P4::F([-3.5, 0.0, 0.0, 0.0]), vector: false });
        assert_eq!(c.get_error(), gl::NO_ERROR);
        let e = &c.st.texunits[1].env;
        assert_eq!(e.mode, EnvMode::Combine);
        assert_eq!(e.combine_rgb, CombineFunc::Dot3Rgba);
        assert_eq!(e.combine_alpha, CombineFunc::Subtract);
        assert_eq!(e.source_alpha, [Source::Texture, Source::Previous, Source::Unit(3)]);
        assert_eq!(e.operand_rgb[1], Operand::OneMinusSrcAlpha);
        assert_eq!(e.operand_alpha[2], Operand::OneMinusSrcAlpha);
        assert_eq!(e.rgb_scale, 4.0);
        assert_eq!(e.color, [1.0, 0.0, 0.5, 0.0], "clamped; NaN → 0");
        assert_eq!(e.lod_bias, -3.5);
        assert_eq!(c.st.texunits[0].env, TexEnvState::default());
    }
}
