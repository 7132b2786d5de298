//! glDrawBuffers (GL 2.0 §4.2.1, ARB_draw_buffers; with a framebuffer object bound, the
//! rules of GL 3.0 §4.2.1 / ARB_framebuffer_object).
//!
//! ## MAX_DRAW_BUFFERS = 1
//! Fixed-function fragment processing writes its one colour to every listed buffer, and
//! there is only one colour buffer to list: an OSMesa window has FRONT_LEFT alone (no back,
//! right or aux buffers) and a framebuffer object at most COLOR_ATTACHMENT0
//! (MAX_COLOR_ATTACHMENTS = 1). A second entry could only ever be NONE, so glemu reports
//! MAX_DRAW_BUFFERS 1 — the GL 2.0 minimum (Table 6.35) — rather than a count it cannot
//! honour; Mesa reports 8. DRAW_BUFFER0 is then the state DRAW_BUFFER names (GL 2.0 Table
//! 6.21: DRAW_BUFFER is DRAW_BUFFER0), so glDrawBuffer and glDrawBuffers set one value,
//! saved by glPushAttrib(COLOR_BUFFER_BIT) and kept per framebuffer as glDrawBuffer's is.
//!
//! ## Errors (in this order)
//! - n < 0 (§2.5, a negative sizei) or n > MAX_DRAW_BUFFERS: INVALID_VALUE;
//! - FRONT, BACK, LEFT, RIGHT, FRONT_AND_BACK ("not allowed in the bufs array since they
//!   may refer to multiple buffers") and constants outside Table 4.4 / COLOR_ATTACHMENTi:
//!   INVALID_ENUM. Mesa takes BACK (a GL 4.5 rule for the default framebuffer);
//! - a buffer the context lacks (FRONT_RIGHT, BACK_LEFT, BACK_RIGHT, AUXi on the window;
//!   the window's names or COLOR_ATTACHMENTi, i ≥ MAX_COLOR_ATTACHMENTS, with a framebuffer
//!   object bound; COLOR_ATTACHMENTi on the window), or one listed twice (other than NONE):
//!   INVALID_OPERATION;
//! - inside glBegin/glEnd: INVALID_OPERATION (as every command, `Context::execute`).
//!
//! glDrawBuffers is compiled into display lists (it is not among §5.4's exceptions), its
//! errors raised when the list runs (as Mesa: a compiled n = −1 errs at glCallList).

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::framebuffers::MAX_COLOR_ATTACHMENTS;
use crate::state::dirty::Dirty;

/// GL_MAX_DRAW_BUFFERS (module note).
pub const MAX_DRAW_BUFFERS: usize = 1;

/// Check one entry of `bufs` for the window (`fbo` false) or a framebuffer object.
fn check_entry(b: u32, fbo: bool) -> GlResult {
    let attachment = (gl::COLOR_ATTACHMENT0..=gl::COLOR_ATTACHMENT15).contains(&b);
    let window_name = matches!(b, gl::FRONT_LEFT | gl::FRONT_RIGHT | gl::BACK_LEFT | gl::BACK_RIGHT | gl::AUX0 | gl::AUX1 | gl::AUX2 | gl::AUX3);
    match b {
        gl::NONE => Ok(()),
        gl::FRONT | gl::BACK | gl::LEFT | gl::RIGHT | gl::FRONT_AND_BACK => Err(ErrorCode::InvalidEnum),
        _ if fbo && attachment => {
            if b - gl::COLOR_ATTACHMENT0 < MAX_COLOR_ATTACHMENTS {
                Ok(())
            } else {
                Err(ErrorCode::InvalidOperation)
            }
        }
        gl::FRONT_LEFT if !fbo => Ok(()),
        _ if window_name || attachment => Err(ErrorCode::InvalidOperation),
        _ => Err(ErrorCode::InvalidEnum),
    }
}

impl Context {
    /// glDrawBuffers(n, bufs): `bufs` holds the n entries (the C layer reads them only when
    /// 0 ≤ n ≤ MAX_DRAW_BUFFERS; fewer than n is a caller's short array: INVALID_VALUE).
    pub(crate) fn draw_buffers(&mut self, n: i32, bufs: &[u32]) -> GlResult {
        if n < 0 || n as usize > MAX_DRAW_BUFFERS || bufs.len() < n as usize {
            return Err(ErrorCode::InvalidValue);
        }
        let bufs = &bufs[..n as usize];
        let fbo = self.fbo.table.draw != 0;
        for (i, &b) in bufs.iter().enumerate() {
            check_entry(b, fbo)?;
            if b != gl::NONE && bufs[..i].contains(&b) {
                return Err(ErrorCode::InvalidOperation);
            }
        }
        // Fragment colour 0 goes to bufs[0]; the (nonexistent) colours beyond n to NONE.
        let b0 = bufs.first().copied().unwrap_or(gl::NONE);
        if fbo {
            return self.fbo_draw_buffer(b0);
        }
        self.st.color.set_draw_buffer(b0);
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn entries() {
        assert_eq!(check_entry(gl::FRONT_LEFT, false), Ok(()));
        assert_eq!(check_entry(gl::NONE, true), Ok(()));
        assert_eq!(check_entry(gl::COLOR_ATTACHMENT0, true), Ok(()));
        assert_eq!(check_entry(gl::COLOR_ATTACHMENT1, true), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_entry(gl::COLOR_ATTACHMENT0, false), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_entry(gl::FRONT_LEFT, true), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_entry(gl::BACK_LEFT, false), Err(ErrorCode::InvalidOperation));
        assert_eq!(check_entry(gl::AUX0, false), Err(ErrorCode::InvalidOperation));
        for b in [gl::FRONT, gl::BACK, gl::LEFT, gl::RIGHT, gl::FRONT_AND_BACK] {
            assert_eq!(check_entry(b, false), Err(ErrorCode::InvalidEnum));
            assert_eq!(check_entry(b, true), Err(ErrorCode::InvalidEnum));
        }
        assert_eq!(check_entry(0x1234, false), Err(ErrorCode::InvalidEnum));
    }
}
