//! Texture environment state of one texture unit (§3.8.13–3.8.14, Table 6.27): the
//! TEXTURE_ENV parameters (mode, colour, the combiner of GL 1.3/1.4) and the
//! TEXTURE_FILTER_CONTROL LOD bias. State only: the arithmetic is in the fragment stage.
//!
//! Every value is already validated and typed: RGB_SCALE / ALPHA_SCALE are 1, 2 or 4, the
//! colour is clamped to [0, 1], a `Source::Unit` is a unit that exists. The LOD bias is
//! stored as given; the sampler clamps it to ±MAX_TEXTURE_LOD_BIAS (§3.8.8).

use crate::gl_enums as gl;
use crate::state::{Got, MAX_TEXTURE_UNITS};

/// GL_MAX_TEXTURE_LOD_BIAS (Mesa's value too).
pub const MAX_TEXTURE_LOD_BIAS: f32 = 16.0;

/// TEXTURE_ENV_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum EnvMode {
    Modulate,
    Decal,
    Replace,
    Blend,
    Add,
    Combine,
}

/// COMBINE_RGB; COMBINE_ALPHA takes the first six (not the DOT3 forms).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CombineFunc {
    Replace,
    Modulate,
    Add,
    AddSigned,
    Interpolate,
    Subtract,
    Dot3Rgb,
    Dot3Rgba,
}

/// SRCn_RGB / SRCn_ALPHA.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Source {
    /// This unit's texture.
    Texture,
    /// Unit i's texture (TEXTUREi, the GL 1.4 crossbar), i < MAX_TEXTURE_UNITS.
    Unit(u8),
    Constant,
    PrimaryColor,
    Previous,
}

/// OPERANDn_RGB (all four) and OPERANDn_ALPHA (the alpha two).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Operand {
    SrcColor,
    OneMinusSrcColor,
    SrcAlpha,
    OneMinusSrcAlpha,
}

macro_rules! gl_map {
    ($t:ty, $($v:path => $e:path),+ $(,)?) => {
        impl $t {
            pub fn to_gl(self) -> u32 {
                match self { $($v => $e),+ }
            }
            fn from_gl_any(e: u32) -> Option<$t> {
                match e { $($e => Some($v),)+ _ => None }
            }
        }
    };
}

gl_map!(EnvMode,
    EnvMode::Modulate => gl::MODULATE, EnvMode::Decal => gl::DECAL, EnvMode::Replace => gl::REPLACE,
    EnvMode::Blend => gl::BLEND, EnvMode::Add => gl::ADD, EnvMode::Combine => gl::COMBINE);
gl_map!(CombineFunc,
    CombineFunc::Replace => gl::REPLACE, CombineFunc::Modulate => gl::MODULATE,
    CombineFunc::Add => gl::ADD, CombineFunc::AddSigned => gl::ADD_SIGNED,
    CombineFunc::Interpolate => gl::INTERPOLATE, CombineFunc::Subtract => gl::SUBTRACT,
    CombineFunc::Dot3Rgb => gl::DOT3_RGB, CombineFunc::Dot3Rgba => gl::DOT3_RGBA);
gl_map!(Operand,
    Operand::SrcColor => gl::SRC_COLOR, Operand::OneMinusSrcColor => gl::ONE_MINUS_SRC_COLOR,
    Operand::SrcAlpha => gl::SRC_ALPHA, Operand::OneMinusSrcAlpha => gl::ONE_MINUS_SRC_ALPHA);

impl EnvMode {
    pub fn from_gl(e: u32) -> Option<EnvMode> {
        EnvMode::from_gl_any(e)
    }
}

impl CombineFunc {
    /// A COMBINE_RGB value (`alpha` false) or a COMBINE_ALPHA one (no DOT3).
    pub fn from_gl(e: u32, alpha: bool) -> Option<CombineFunc> {
        let f = CombineFunc::from_gl_any(e)?;
        (!alpha || !matches!(f, CombineFunc::Dot3Rgb | CombineFunc::Dot3Rgba)).then_some(f)
    }
}

impl Operand {
    /// An OPERANDn_RGB value (`alpha` false) or an OPERANDn_ALPHA one (SRC_ALPHA forms only).
    pub fn from_gl(e: u32, alpha: bool) -> Option<Operand> {
        let o = Operand::from_gl_any(e)?;
        (!alpha || matches!(o, Operand::SrcAlpha | Operand::OneMinusSrcAlpha)).then_some(o)
    }
}

impl Source {
    pub fn from_gl(e: u32) -> Option<Source> {
        Some(match e {
            gl::TEXTURE => Source::Texture,
            gl::CONSTANT => Source::Constant,
            gl::PRIMARY_COLOR => Source::PrimaryColor,
            gl::PREVIOUS => Source::Previous,
            _ => {
                let i = e.wrapping_sub(gl::TEXTURE0) as usize;
                if i >= MAX_TEXTURE_UNITS {
                    return None;
                }
                Source::Unit(i as u8)
            }
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            Source::Texture => gl::TEXTURE,
            Source::Unit(i) => gl::TEXTURE0 + i as u32,
            Source::Constant => gl::CONSTANT,
            Source::PrimaryColor => gl::PRIMARY_COLOR,
            Source::Previous => gl::PREVIOUS,
        }
    }
}

/// The texture environment of one unit.
#[derive(Clone, Debug, PartialEq)]
pub struct TexEnvState {
    pub mode: EnvMode,
    /// TEXTURE_ENV_COLOR, each component in [0, 1].
    pub color: [f32; 4],
    pub combine_rgb: CombineFunc,
    /// Never Dot3Rgb / Dot3Rgba.
    pub combine_alpha: CombineFunc,
    pub source_rgb: [Source; 3],
    pub source_alpha: [Source; 3],
    pub operand_rgb: [Operand; 3],
    /// Only SrcAlpha / OneMinusSrcAlpha.
    pub operand_alpha: [Operand; 3],
    /// 1.0, 2.0 or 4.0.
    pub rgb_scale: f32,
    /// 1.0, 2.0 or 4.0.
    pub alpha_scale: f32,
    /// TEXTURE_FILTER_CONTROL / TEXTURE_LOD_BIAS, unclamped.
    pub lod_bias: f32,
}

impl Default for TexEnvState {
    fn default() -> Self {
        let sources = [Source::Texture, Source::Previous, Source::Constant];
        TexEnvState {
            mode: EnvMode::Modulate,
            color: [0.0; 4],
            combine_rgb: CombineFunc::Modulate,
            combine_alpha: CombineFunc::Modulate,
            source_rgb: sources,
            source_alpha: sources,
            operand_rgb: [Operand::SrcColor, Operand::SrcColor, Operand::SrcAlpha],
            operand_alpha: [Operand::SrcAlpha; 3],
            rgb_scale: 1.0,
            alpha_scale: 1.0,
            lod_bias: 0.0,
        }
    }
}

/// Index n of SRCn_RGB / SRCn_ALPHA / OPERANDn_RGB / OPERANDn_ALPHA when `pname` is the
/// n-th of the family starting at `first`.
pub fn nth(pname: u32, first: u32) -> Option<usize> {
    let n = pname.wrapping_sub(first) as usize;
    (n < 3).then_some(n)
}

impl TexEnvState {
    /// glGetTexEnv(target, pname): `None` for a target / pname pair it does not know.
    pub fn get(&self, target: u32, pname: u32) -> Option<Got> {
        match target {
            gl::TEXTURE_ENV => {}
            gl::TEXTURE_FILTER_CONTROL if pname == gl::TEXTURE_LOD_BIAS => return Some(Got::float(self.lod_bias)),
            _ => return None,
        }
        Some(match pname {
            gl::TEXTURE_ENV_MODE => Got::enum_(self.mode.to_gl()),
            gl::TEXTURE_ENV_COLOR => Got::color(&self.color),
            gl::COMBINE_RGB => Got::enum_(self.combine_rgb.to_gl()),
            gl::COMBINE_ALPHA => Got::enum_(self.combine_alpha.to_gl()),
            gl::RGB_SCALE => Got::float(self.rgb_scale),
            gl::ALPHA_SCALE => Got::float(self.alpha_scale),
            p => {
                if let Some(n) = nth(p, gl::SRC0_RGB) {
                    Got::enum_(self.source_rgb[n].to_gl())
                } else if let Some(n) = nth(p, gl::SRC0_ALPHA) {
                    Got::enum_(self.source_alpha[n].to_gl())
                } else if let Some(n) = nth(p, gl::OPERAND0_RGB) {
                    Got::enum_(self.operand_rgb[n].to_gl())
                } else if let Some(n) = nth(p, gl::OPERAND0_ALPHA) {
                    Got::enum_(self.operand_alpha[n].to_gl())
                } else {
                    return None;
                }
            }
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn e(st: &TexEnvState, pname: u32) -> u32 {
        st.get(gl::TEXTURE_ENV, pname).unwrap().values()[0] as u32
    }

    #[test]
    fn defaults_per_table_6_27() {
        let s = TexEnvState::default();
        assert_eq!(e(&s, gl::TEXTURE_ENV_MODE), gl::MODULATE);
        assert_eq!(e(&s, gl::COMBINE_RGB), gl::MODULATE);
        assert_eq!(e(&s, gl::COMBINE_ALPHA), gl::MODULATE);
        assert_eq!(e(&s, gl::SRC0_RGB), gl::TEXTURE);
        assert_eq!(e(&s, gl::SRC1_ALPHA), gl::PREVIOUS);
        assert_eq!(e(&s, gl::SRC2_RGB), gl::CONSTANT);
        assert_eq!(e(&s, gl::OPERAND1_RGB), gl::SRC_COLOR);
        assert_eq!(e(&s, gl::OPERAND2_RGB), gl::SRC_ALPHA);
        assert_eq!(e(&s, gl::OPERAND0_ALPHA), gl::SRC_ALPHA);
        assert_eq!(s.get(gl::TEXTURE_ENV, gl::RGB_SCALE).unwrap().values(), &[1.0]);
        assert_eq!(s.get(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR).unwrap().values(), &[0.0; 4]);
        assert_eq!(s.get(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS).unwrap().values(), &[0.0]);
        assert!(s.get(gl::TEXTURE_ENV, gl::TEXTURE_LOD_BIAS).is_none());
        assert!(s.get(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_ENV_MODE).is_none());
        assert!(s.get(gl::TEXTURE_2D, gl::TEXTURE_ENV_MODE).is_none());
        assert!(s.get(gl::TEXTURE_ENV, gl::SRC0_RGB + 3).is_none());
    }

    #[test]
    fn value_families() {
        assert_eq!(CombineFunc::from_gl(gl::DOT3_RGBA, false), Some(CombineFunc::Dot3Rgba));
        assert_eq!(CombineFunc::from_gl(gl::DOT3_RGB, true), None);
        assert_eq!(CombineFunc::from_gl(gl::SUBTRACT, true), Some(CombineFunc::Subtract));
        assert_eq!(Operand::from_gl(gl::SRC_COLOR, true), None);
        assert_eq!(Operand::from_gl(gl::ONE_MINUS_SRC_ALPHA, true), Some(Operand::OneMinusSrcAlpha));
        assert_eq!(Source::from_gl(gl::TEXTURE0 + 3), Some(Source::Unit(3)));
        assert_eq!(Source::from_gl(gl::TEXTURE0 + 4), None);
        assert_eq!(Source::from_gl(gl::ZERO), None);
        assert_eq!(Source::Unit(2).to_gl(), gl::TEXTURE2);
        assert_eq!(EnvMode::from_gl(gl::SUBTRACT), None);
    }
}
