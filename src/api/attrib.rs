//! glPushAttrib / glPopAttrib, glPushClientAttrib / glPopClientAttrib (§6.1.14).

use crate::context::Context;
use crate::error::GlResult;

pub struct SavedAttrib {}
pub struct SavedClientAttrib {}

impl Context {
    pub(crate) fn push_attrib(&mut self, _mask: u32) -> GlResult {
        Ok(())
    }
    pub(crate) fn pop_attrib(&mut self) -> GlResult {
        Ok(())
    }
}
