//! Vertex specification (§2.6–2.8): glBegin/glEnd assembly, client arrays, display lists.
//!
//! All three produce the same thing: a batch of [`VertexIn`] for one primitive mode, handed
//! to the per-vertex stages (`crate::tnl`) and then to primitive assembly (`crate::draw`).

pub mod arrays;
pub mod assemble;
pub mod lists;

use crate::state::MAX_TEXTURE_UNITS;

/// One vertex as specified: object coordinates and the current attributes it captured.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct VertexIn {
    pub pos: [f32; 4],
    pub normal: [f32; 3],
    pub color: [f32; 4],
    pub tex: [[f32; 4]; MAX_TEXTURE_UNITS],
    pub edge: bool,
    /// Secondary colour (r, g, b; glSecondaryColor, §2.7), used by the colour sum when unlit.
    pub secondary: [f32; 3],
    /// Fog coordinate (glFogCoord), used when FOG_COORD_SRC is FOG_COORD.
    pub fog: f32,
}

/// The ten primitive types of glBegin (§2.6.1).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Primitive {
    Points,
    Lines,
    LineLoop,
    LineStrip,
    Triangles,
    TriangleStrip,
    TriangleFan,
    Quads,
    QuadStrip,
    Polygon,
}

impl Primitive {
    pub fn from_gl(mode: u32) -> Option<Primitive> {
        use crate::gl_enums as gl;
        Some(match mode {
            gl::POINTS => Primitive::Points,
            gl::LINES => Primitive::Lines,
            gl::LINE_LOOP => Primitive::LineLoop,
            gl::LINE_STRIP => Primitive::LineStrip,
            gl::TRIANGLES => Primitive::Triangles,
            gl::TRIANGLE_STRIP => Primitive::TriangleStrip,
            gl::TRIANGLE_FAN => Primitive::TriangleFan,
            gl::QUADS => Primitive::Quads,
            gl::QUAD_STRIP => Primitive::QuadStrip,
            gl::POLYGON => Primitive::Polygon,
            _ => return None,
        })
    }
}
