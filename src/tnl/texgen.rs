//! TEXTURE ISSUE HOOK: texture coordinate generation (§2.12.4) and the texture matrices.
//!
//! For now texture coordinates pass through unchanged. The texture work replaces
//! [`TexSetup`]: `new` sees the state when it changes (texgen modes and planes, enabled
//! texture matrices), `apply` runs per vertex with the eye-space position and normal.

use crate::state::{State, MAX_TEXTURE_UNITS};
use crate::vertex::VertexIn;
use glam::{Vec3, Vec4};

/// Texture-coordinate stage prepared for the current state.
#[derive(Clone, Debug, Default)]
pub struct TexSetup {}

impl TexSetup {
    pub fn new(_st: &State) -> TexSetup {
        TexSetup {}
    }

    /// Whether `apply` needs the eye-space normal (sphere / reflection / normal maps).
    pub fn needs_normal(&self) -> bool {
        false
    }

    /// Write s, t, r, q of every unit into `out` (4 × MAX_TEXTURE_UNITS floats).
    #[inline]
    pub fn apply(&self, v: &VertexIn, _eye: Vec4, _normal: Vec3, out: &mut [f32]) {
        for u in 0..MAX_TEXTURE_UNITS {
            out[4 * u..4 * u + 4].copy_from_slice(&v.tex[u]);
        }
    }
}
