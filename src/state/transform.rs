//! GL_TRANSFORM_BIT: matrix mode and user clip planes (§2.11, §2.12).

use super::MAX_CLIP_PLANES;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MatrixMode {
    ModelView,
    Projection,
    Texture,
}

#[derive(Clone, Debug)]
pub struct TransformState {
    pub matrix_mode: MatrixMode,
    /// Clip planes in eye coordinates (already multiplied by the inverse modelview at
    /// glClipPlane time).
    pub clip_planes: [[f64; 4]; MAX_CLIP_PLANES],
}

impl Default for TransformState {
    fn default() -> Self {
        TransformState { matrix_mode: MatrixMode::ModelView, clip_planes: [[0.0; 4]; MAX_CLIP_PLANES] }
    }
}
