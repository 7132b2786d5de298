//! STUB: the lighting helper replaces this file.
use crate::command::P4;
use crate::context::Context;
use crate::error::GlResult;

impl Context {
    pub(crate) fn material(&mut self, _face: u32, _pname: u32, _p: P4) -> GlResult { Ok(()) }
    pub(crate) fn light(&mut self, _l: u32, _pname: u32, _p: P4) -> GlResult { Ok(()) }
    pub(crate) fn light_model(&mut self, _pname: u32, _p: P4) -> GlResult { Ok(()) }
    pub(crate) fn color_material(&mut self, _face: u32, _mode: u32) -> GlResult { Ok(()) }
    pub(crate) fn shade_model(&mut self, _m: u32) -> GlResult { Ok(()) }
}
