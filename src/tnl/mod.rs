//! Per-vertex operations in spec order (§2.11–2.14):
//! modelview → normal transform (NORMALIZE / RESCALE_NORMAL) → lighting → (texgen, texture
//! matrix: textures issue) → projection → user clip distances → fog coordinate.
//! Clipping (`clip`) runs on assembled primitives afterwards.

pub mod clip;
pub mod lighting;
pub mod texgen;
pub mod transform;

use crate::state::MAX_TEXTURE_UNITS;

/// Attribute slots of a [`ClipVertex`]. Both faces' colours are kept until facing is known.
pub mod slot {
    pub const FRONT: usize = 0;
    pub const BACK: usize = 4;
    pub const FRONT_SPEC: usize = 8;
    pub const BACK_SPEC: usize = 12;
    /// Fog coordinate: eye-space distance used by fog (§3.10).
    pub const FOG: usize = 16;
    /// Texture unit `i` at TEX + 4·i (s, t, r, q), after texgen and the texture matrix.
    pub const TEX: usize = 20;
    pub const COUNT: usize = TEX + 4 * super::MAX_TEXTURE_UNITS;
}

/// A vertex in clip coordinates with everything clipping must interpolate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ClipVertex {
    pub clip: [f32; 4],
    /// Signed distances to the enabled user clip planes (eye-space plane · eye position).
    pub user: [f32; crate::state::MAX_CLIP_PLANES],
    pub attr: [f32; slot::COUNT],
    pub edge: bool,
}

impl Default for ClipVertex {
    fn default() -> Self {
        ClipVertex {
            clip: [0.0, 0.0, 0.0, 1.0],
            user: [0.0; crate::state::MAX_CLIP_PLANES],
            attr: [0.0; slot::COUNT],
            edge: true,
        }
    }
}

const _: () = assert!(slot::COUNT == 20 + 4 * MAX_TEXTURE_UNITS);
