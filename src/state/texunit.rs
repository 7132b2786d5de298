//! Per texture unit state of the GL_TEXTURE_BIT group (§3.8.16, Table 6.25–6.27): the bound
//! objects, the texture environment and texture-coordinate generation.
//! (The unit's enables are in `enable.rs`, its texture matrix stack in `matrix.rs`.)

use super::texenv::TexEnvState;
use super::texgen::TexGenState;

#[derive(Clone, Debug, Default, PartialEq)]
pub struct TexUnitState {
    /// Bound object names per `texture::Target` index (0 = the default object).
    pub bound: [u32; 3],
    pub env: TexEnvState,
    pub gen: TexGenState,
}
