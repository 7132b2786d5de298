//! State: glEnable/glDisable/glIsEnabled, glGet*, glGetError, glGetString, glHint,
//! glPushAttrib/glPopAttrib and their client forms, glFlush/glFinish.

use crate::boundary::{with_bound, with_gl};
use crate::ptr;
use crate::types::*;
use glemu::Cmd;
use std::collections::HashMap;
use std::ffi::CString;
use std::sync::Mutex;

#[no_mangle]
pub extern "C" fn glEnable(cap: GLenum) {
    with_gl(|c| c.submit(Cmd::Enable(cap)));
}
#[no_mangle]
pub extern "C" fn glDisable(cap: GLenum) {
    with_gl(|c| c.submit(Cmd::Disable(cap)));
}
#[no_mangle]
pub extern "C" fn glIsEnabled(cap: GLenum) -> GLboolean {
    with_gl(|c| from_bool(c.is_enabled(cap)))
}
#[no_mangle]
pub extern "C" fn glHint(target: GLenum, mode: GLenum) {
    with_gl(|c| c.submit(Cmd::Hint(target, mode)));
}
#[no_mangle]
pub extern "C" fn glGetError() -> GLenum {
    with_gl(|c| c.get_error())
}
#[no_mangle]
pub extern "C" fn glPushAttrib(mask: GLbitfield) {
    with_gl(|c| c.submit(Cmd::PushAttrib(mask)));
}
#[no_mangle]
pub extern "C" fn glPopAttrib() {
    with_gl(|c| c.submit(Cmd::PopAttrib));
}
#[no_mangle]
pub extern "C" fn glPushClientAttrib(mask: GLbitfield) {
    with_gl(|c| c.push_client_attrib(mask));
}
#[no_mangle]
pub extern "C" fn glPopClientAttrib() {
    with_gl(|c| c.pop_client_attrib());
}

/// glFlush and glFinish: rendering is complete when each command returns, so both copy
/// the framebuffer to the client buffer (unless called between glBegin and glEnd).
#[no_mangle]
pub extern "C" fn glFinish() {
    with_bound(|b| {
        if b.gl.finish() {
            b.export();
        }
    });
}
#[no_mangle]
pub extern "C" fn glFlush() {
    glFinish()
}

/// glGetString's strings as NUL-terminated C strings, made once per distinct string and
/// kept for the life of the process (the core's strings are `'static` too).
fn c_string(s: &'static str) -> *const GLubyte {
    static CACHE: Mutex<Option<HashMap<&'static str, CString>>> = Mutex::new(None);
    let mut cache = CACHE.lock().unwrap_or_else(|e| e.into_inner());
    let map = cache.get_or_insert_with(HashMap::new);
    let c = map.entry(s).or_insert_with(|| CString::new(s.replace('\0', "")).unwrap_or_default());
    // The CString's heap buffer does not move when the map rehashes, and entries are never
    // removed, so the pointer stays valid.
    c.as_ptr() as *const GLubyte
}

#[no_mangle]
pub extern "C" fn glGetString(name: GLenum) -> *const GLubyte {
    with_gl(|c| c.get_string(name).map_or(std::ptr::null(), c_string))
}

/// glGet{Boolean,Integer,Float,Double}v: `Got::n` values converted by §6.1.2.
macro_rules! get_fn {
    ($f:ident, $t:ty, $conv:ident, $map:expr) => {
        /// # Safety
        /// `data` is NULL (the call is ignored) or has room for every value of `pname`.
        #[no_mangle]
        pub unsafe extern "C" fn $f(pname: GLenum, data: *mut $t) {
            if data.is_null() {
                return;
            }
            with_gl(|c| {
                if let Some(g) = c.get(pname) {
                    // SAFETY: the function's contract.
                    unsafe { ptr::write(data, g.$conv().map($map)) };
                }
            });
        }
    };
}
get_fn!(glGetBooleanv, GLboolean, to_bools, from_bool);
get_fn!(glGetIntegerv, GLint, to_ints, |x| x);
get_fn!(glGetFloatv, GLfloat, to_floats, |x| x);
get_fn!(glGetDoublev, GLdouble, to_doubles, |x| x);

/// # Safety
/// `params` is NULL (the call is ignored) or has room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetPointerv(pname: GLenum, params: *mut *mut c_void) {
    if params.is_null() {
        return;
    }
    with_gl(|c| {
        if let Some(p) = c.get_pointer(pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, [p as *mut c_void]) };
        }
    });
}

/// glActiveTexture selects the unit later texture state applies to (texturing itself is
/// not implemented yet, but the unit is state: matrices and enables follow it).
#[no_mangle]
pub extern "C" fn glActiveTexture(texture: GLenum) {
    with_gl(|c| c.submit(Cmd::ActiveTexture(texture)));
}
#[no_mangle]
pub extern "C" fn glActiveTextureARB(texture: GLenum) {
    glActiveTexture(texture)
}
