//! glRenderMode, glSelectBuffer and the name-stack commands (§5.2): validation and GL
//! errors; the selection itself is `crate::select`, the hits come from drawing (`draw.rs`)
//! and the raster position.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::select::{RenderMode, MAX_NAME_STACK_DEPTH};

/// What glRenderMode returns, and the hit records to copy into the client's selection
/// buffer at the address given to glSelectBuffer (when selection mode ended).
#[derive(Debug, Default)]
pub struct RenderModeResult {
    pub value: i32,
    pub records: Option<(usize, Vec<u32>)>,
}

impl Context {
    /// glSelectBuffer(size, buffer): `addr` is the buffer's address, kept for the C layer
    /// (which writes the records there) and SELECTION_BUFFER_POINTER.
    pub fn select_buffer(&mut self, size: i32, addr: usize) {
        let r = if self.in_begin() || self.select.mode == RenderMode::Select {
            Err(ErrorCode::InvalidOperation)
        } else if size < 0 {
            Err(ErrorCode::InvalidValue)
        } else {
            self.select.buffer = Some((addr, size as u32));
            Ok(())
        };
        if let Err(e) = r {
            self.record(e);
        }
    }

    /// glRenderMode. Leaving selection mode returns the number of hit records (−1 after an
    /// overflow) and the records; any other change returns 0. SELECT before glSelectBuffer,
    /// and FEEDBACK (glFeedbackBuffer is not implemented, so it was never called), are
    /// INVALID_OPERATION and change nothing (§5.2, §5.3).
    pub fn render_mode(&mut self, mode: u32) -> RenderModeResult {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let new = match mode {
                gl::RENDER => RenderMode::Render,
                gl::SELECT => RenderMode::Select,
                gl::FEEDBACK => RenderMode::Feedback,
                _ => return Err(ErrorCode::InvalidEnum),
            };
            if (new == RenderMode::Select && self.select.buffer.is_none()) || new == RenderMode::Feedback {
                return Err(ErrorCode::InvalidOperation);
            }
            let mut out = RenderModeResult::default();
            if self.select.mode == RenderMode::Select {
                (out.value, out.records) = self.select.end();
            }
            self.select.mode = RenderMode::Render;
            if new == RenderMode::Select {
                self.select.begin();
            }
            Ok(out)
        })();
        r.unwrap_or_else(|e| {
            self.record(e);
            RenderModeResult::default()
        })
    }

    /// Whether drawing only gathers selection hits.
    pub(crate) fn selecting(&self) -> bool {
        self.select.mode == RenderMode::Select
    }

    /// glInitNames: ignored outside selection mode (as Mesa).
    pub(crate) fn init_names(&mut self) -> GlResult {
        if self.selecting() {
            self.select.write_record();
            self.select.names.clear();
        }
        Ok(())
    }

    /// glLoadName: replaces the top name; INVALID_OPERATION on an empty stack.
    pub(crate) fn load_name(&mut self, n: u32) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        if self.select.names.is_empty() {
            return Err(ErrorCode::InvalidOperation);
        }
        self.select.write_record();
        if let Some(top) = self.select.names.last_mut() {
            *top = n;
        }
        Ok(())
    }

    /// glPushName: STACK_OVERFLOW beyond MAX_NAME_STACK_DEPTH.
    pub(crate) fn push_name(&mut self, n: u32) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        self.select.write_record();
        if self.select.names.len() >= MAX_NAME_STACK_DEPTH {
            return Err(ErrorCode::StackOverflow);
        }
        self.select.names.push(n);
        Ok(())
    }

    /// glPopName: STACK_UNDERFLOW on an empty stack.
    pub(crate) fn pop_name(&mut self) -> GlResult {
        if !self.selecting() {
            return Ok(());
        }
        self.select.write_record();
        self.select.names.pop().map(|_| ()).ok_or(ErrorCode::StackUnderflow)
    }
}
