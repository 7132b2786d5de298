//! GL_CURRENT_BIT: the current vertex attributes (§2.7) and the current raster position
//! with its associated data (§2.13), so glPushAttrib(GL_CURRENT_BIT) saves both.

use super::MAX_TEXTURE_UNITS;

#[derive(Clone, Debug)]
pub struct CurrentState {
    pub color: [f32; 4],
    pub normal: [f32; 3],
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub edge_flag: bool,
    /// GL_CURRENT_SECONDARY_COLOR (glSecondaryColor3 sets r, g, b; alpha stays 1).
    pub secondary: [f32; 4],
    /// GL_CURRENT_FOG_COORD (glFogCoord).
    pub fog_coord: f32,
    /// GL_CURRENT_INDEX (glIndex): kept for queries and the attribute stack; an RGBA
    /// context draws nothing with it.
    pub index: f32,
    /// The current raster position (glRasterPos, glWindowPos; moved by glBitmap).
    pub raster: RasterPos,
}

impl Default for CurrentState {
    fn default() -> Self {
        CurrentState {
            color: [1.0; 4],
            normal: [0.0, 0.0, 1.0],
            tex: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
            edge_flag: true,
            secondary: [0.0, 0.0, 0.0, 1.0],
            fog_coord: 0.0,
            index: 1.0,
            raster: RasterPos::default(),
        }
    }
}

/// The current raster position (§2.13, Table 6.5).
#[derive(Clone, Debug, PartialEq)]
pub struct RasterPos {
    /// Window x, y, z (z after glDepthRange) and the clip-space w.
    pub window: [f32; 4],
    /// GL_CURRENT_RASTER_POSITION_VALID. When a glRasterPos is clipped only this changes:
    /// the other values keep what they were (they are undefined by the spec; Mesa keeps them).
    pub valid: bool,
    /// GL_CURRENT_RASTER_COLOR: lit (or the current colour), clamped to [0, 1].
    pub color: [f32; 4],
    /// GL_CURRENT_RASTER_SECONDARY_COLOR: the separate specular colour when lighting, else 0.
    pub secondary: [f32; 4],
    /// GL_CURRENT_RASTER_DISTANCE: eye-space distance from the origin (fog, §3.10).
    pub distance: f32,
    /// GL_CURRENT_RASTER_TEXTURE_COORDS per unit.
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
}

impl Default for RasterPos {
    fn default() -> Self {
        RasterPos {
            window: [0.0, 0.0, 0.0, 1.0],
            valid: true,
            color: [1.0; 4],
            secondary: [0.0, 0.0, 0.0, 1.0],
            distance: 0.0,
            tex: [[0.0, 0.0, 0.0, 1.0]; MAX_TEXTURE_UNITS],
        }
    }
}
