//! Derived state: values computed from GL state when it changes, never stored in it.
//! Rebuilt by [`Context::validate`] before a draw when `dirty` is set.

use crate::context::Context;

#[derive(Default)]
pub struct Derived {}

impl Context {
    /// Rebuild derived state if any state changed since the last draw.
    pub(crate) fn validate(&mut self) {
        if !self.dirty {
            return;
        }
        self.dirty = false;
    }
}
