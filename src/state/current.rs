//! GL_CURRENT_BIT: the current vertex attributes (§2.7).

use super::MAX_TEXTURE_UNITS;

#[derive(Clone, Debug)]
pub struct CurrentState {
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub edge_flag: bool,
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            tex: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            edge_flag: true,
        }
    }
}
