//! Renderbuffers (EXT_framebuffer_object / ARB_framebuffer_object, GL 3.0 §4.4.2.1): the
//! gl*Renderbuffer* commands and their errors; how their images become a framebuffer's is
//! framebuffers.rs.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::framebuffers::{self as fbs, Attachment, RbKind, Renderbuffer};
use crate::state::Got;

impl Context {
    // ----- renderbuffers (§4.4.2.1)

    /// glGenRenderbuffers: fills `out` (n must equal its length; negative is INVALID_VALUE).
    pub fn gen_renderbuffers(&mut self, n: i32, out: &mut [u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let names = self
            .fbo
            .table
            .gen_renderbuffers((n as usize).min(out.len()));
        out[..names.len()].copy_from_slice(&names);
    }

    /// glDeleteRenderbuffers: a bound renderbuffer unbinds; one attached to a bound
    /// framebuffer is detached from it (§4.4.2.1).
    pub fn delete_renderbuffers(&mut self, n: i32, names: &[u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        self.with_parked(|c| {
            for &name in names.iter().take(n as usize) {
                if name == 0 || c.fbo.table.renderbuffers.remove(&name).is_none() {
                    continue;
                }
                if c.fbo.table.renderbuffer == name {
                    c.fbo.table.renderbuffer = 0;
                }
                c.detach_from_bound(|a| a == Attachment::Renderbuffer(name));
            }
        });
    }

    /// glIsRenderbuffer: true for a name bound at least once and not deleted.
    pub fn is_renderbuffer(&mut self, name: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.fbo.table.renderbuffer(name).is_some()
    }

    /// glBindRenderbuffer (ARB_framebuffer_object §4.4.2.1): a name not from
    /// glGenRenderbuffers (or deleted) is INVALID_OPERATION; a generated one is created on
    /// first bind.
    pub fn bind_renderbuffer(&mut self, target: u32, name: u32) {
        self.bind_renderbuffer_as(target, name, false);
    }

    /// glBindRenderbufferEXT (EXT_framebuffer_object): any unused name creates an object.
    pub fn bind_renderbuffer_ext(&mut self, target: u32, name: u32) {
        self.bind_renderbuffer_as(target, name, true);
    }

    fn bind_renderbuffer_as(&mut self, target: u32, name: u32, any_name: bool) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if target != gl::RENDERBUFFER {
            return self.record(ErrorCode::InvalidEnum);
        }
        if name != 0 {
            if !any_name && !self.fbo.table.renderbuffers.contains_key(&name) {
                return self.record(ErrorCode::InvalidOperation);
            }
            self.fbo.table.renderbuffers.entry(name).or_insert(None).get_or_insert_with(Renderbuffer::default);
        }
        self.fbo.table.renderbuffer = name;
    }

    /// glRenderbufferStorage / glRenderbufferStorageMultisample (`samples` 0 for the former).
    pub fn renderbuffer_storage(
        &mut self,
        target: u32,
        samples: i32,
        internal_format: u32,
        width: i32,
        height: i32,
    ) {
        if let Err(e) =
            self.try_renderbuffer_storage(target, samples, internal_format, width, height)
        {
            self.record(e);
        }
    }

    fn try_renderbuffer_storage(
        &mut self,
        target: u32,
        samples: i32,
        internal_format: u32,
        width: i32,
        height: i32,
    ) -> GlResult {
        if self.in_begin() {
            return Err(ErrorCode::InvalidOperation);
        }
        if target != gl::RENDERBUFFER {
            return Err(ErrorCode::InvalidEnum);
        }
        let name = self.fbo.table.renderbuffer;
        if name == 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        let kind = RbKind::from_gl(internal_format).ok_or(ErrorCode::InvalidEnum)?;
        let max = fbs::MAX_RENDERBUFFER_SIZE as i32;
        if !(0..=max).contains(&width) || !(0..=max).contains(&height) {
            return Err(ErrorCode::InvalidValue);
        }
        // ARB_framebuffer_object §4.4.2.1: above MAX_SAMPLES is INVALID_VALUE (Mesa says
        // INVALID_OPERATION, GL 4.2's per-format rule: tests/README.md).
        if !(0..=fbs::MAX_SAMPLES as i32).contains(&samples) {
            return Err(ErrorCode::InvalidValue);
        }
        let mut rb = Renderbuffer::default();
        if (width as usize)
            .checked_mul(height as usize)
            .map_or(true, |n| n > 1 << 26)
        {
            return Err(ErrorCode::OutOfMemory);
        }
        let samples = fbs::storage_samples(samples as u32);
        if (width as usize * height as usize).saturating_mul(samples.max(1) as usize) > 1 << 26 {
            return Err(ErrorCode::OutOfMemory);
        }
        rb.allocate(internal_format, kind, width as u32, height as u32, samples);
        self.with_parked(|c| {
            if let Some(slot) = c.fbo.table.renderbuffer_mut(name) {
                *slot = rb;
            }
        });
        Ok(())
    }

    /// glGetRenderbufferParameteriv.
    pub fn get_renderbuffer_parameter(&mut self, target: u32, pname: u32) -> Option<Got> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            if target != gl::RENDERBUFFER {
                return Err(ErrorCode::InvalidEnum);
            }
            let rb = self
                .fbo
                .table
                .renderbuffer(self.fbo.table.renderbuffer)
                .ok_or(ErrorCode::InvalidOperation)?;
            let sizes = rb.kind.map_or([0; 6], |k| k.sizes());
            Ok(Got::int(match pname {
                gl::RENDERBUFFER_WIDTH => rb.width as i64,
                gl::RENDERBUFFER_HEIGHT => rb.height as i64,
                gl::RENDERBUFFER_INTERNAL_FORMAT => return Ok(Got::enum_(rb.internal_format)),
                gl::RENDERBUFFER_SAMPLES => rb.samples as i64,
                gl::RENDERBUFFER_RED_SIZE..=gl::RENDERBUFFER_STENCIL_SIZE => {
                    sizes[(pname - gl::RENDERBUFFER_RED_SIZE) as usize] as i64
                }
                _ => return Err(ErrorCode::InvalidEnum),
            }))
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    // ----- framebuffers (§4.4.1)
}
