//! STUB: the fragment helper replaces this file.
use crate::command::P4;
use crate::context::Context;
use crate::error::GlResult;

impl Context {
    pub(crate) fn depth_func(&mut self, _f: u32) -> GlResult { Ok(()) }
    pub(crate) fn depth_mask(&mut self, _m: bool) -> GlResult { Ok(()) }
    pub(crate) fn clear_depth(&mut self, _d: f64) -> GlResult { Ok(()) }
    pub(crate) fn stencil_func_separate(&mut self, _face: u32, _f: u32, _r: i32, _m: u32) -> GlResult { Ok(()) }
    pub(crate) fn stencil_op_separate(&mut self, _face: u32, _a: u32, _b: u32, _c: u32) -> GlResult { Ok(()) }
    pub(crate) fn stencil_mask_separate(&mut self, _face: u32, _m: u32) -> GlResult { Ok(()) }
    pub(crate) fn clear_stencil(&mut self, _s: i32) -> GlResult { Ok(()) }
    pub(crate) fn alpha_func(&mut self, _f: u32, _r: f32) -> GlResult { Ok(()) }
    pub(crate) fn blend_func_separate(&mut self, _a: u32, _b: u32, _c: u32, _d: u32) -> GlResult { Ok(()) }
    pub(crate) fn blend_equation_separate(&mut self, _a: u32, _b: u32) -> GlResult { Ok(()) }
    pub(crate) fn blend_color(&mut self, _c: [f32; 4]) -> GlResult { Ok(()) }
    pub(crate) fn color_mask(&mut self, _m: [bool; 4]) -> GlResult { Ok(()) }
    pub(crate) fn clear_color(&mut self, _c: [f32; 4]) -> GlResult { Ok(()) }
    pub(crate) fn scissor(&mut self, _x: i32, _y: i32, _w: i32, _h: i32) -> GlResult { Ok(()) }
    pub(crate) fn fog(&mut self, _pname: u32, _p: P4) -> GlResult { Ok(()) }
    pub(crate) fn clear(&mut self, _mask: u32) -> GlResult { Ok(()) }
    pub(crate) fn clear_accum(&mut self, _c: [f32; 4]) -> GlResult { Ok(()) }
    pub(crate) fn accum(&mut self, _op: u32, _v: f32) -> GlResult { Ok(()) }
}
