//! Selection (§5.2): glRenderMode, glSelectBuffer and the name stack. The core keeps the
//! hit records; when glRenderMode leaves selection mode this layer copies them to the
//! buffer glSelectBuffer gave (the core holds its address and size, and never more words
//! than the size).

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::Cmd;

/// # Safety
/// `buffer` has room for `size` GLuints until selection mode ends (or is NULL).
#[no_mangle]
pub unsafe extern "C" fn glSelectBuffer(size: GLsizei, buffer: *mut GLuint) {
    with_gl(|c| c.select_buffer(size, buffer as usize));
}

#[no_mangle]
pub extern "C" fn glRenderMode(mode: GLenum) -> GLint {
    with_gl(|c| {
        let r = c.render_mode(mode);
        if let Some((addr, words)) = r.records {
            // SAFETY: glSelectBuffer's contract: `addr` has room for its size, and the core
            // returns at most that many words.
            unsafe { ptr::copy_out(&words, addr as *mut GLuint) };
        }
        r.value
    })
}

#[no_mangle]
pub extern "C" fn glInitNames() {
    with_gl(|c| c.submit(Cmd::InitNames));
}
#[no_mangle]
pub extern "C" fn glLoadName(name: GLuint) {
    with_gl(|c| c.submit(Cmd::LoadName(name)));
}
#[no_mangle]
pub extern "C" fn glPushName(name: GLuint) {
    with_gl(|c| c.submit(Cmd::PushName(name)));
}
#[no_mangle]
pub extern "C" fn glPopName() {
    with_gl(|c| c.submit(Cmd::PopName));
}
