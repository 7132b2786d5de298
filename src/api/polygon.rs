//! STUB: the raster helper replaces this file.
use crate::context::Context;
use crate::error::GlResult;

impl Context {
    pub(crate) fn cull_face(&mut self, _m: u32) -> GlResult { Ok(()) }
    pub(crate) fn front_face(&mut self, _m: u32) -> GlResult { Ok(()) }
    pub(crate) fn polygon_mode(&mut self, _face: u32, _mode: u32) -> GlResult { Ok(()) }
    pub(crate) fn polygon_offset(&mut self, _f: f32, _u: f32) -> GlResult { Ok(()) }
    pub(crate) fn line_width(&mut self, _w: f32) -> GlResult { Ok(()) }
    pub(crate) fn point_size(&mut self, _s: f32) -> GlResult { Ok(()) }
}
