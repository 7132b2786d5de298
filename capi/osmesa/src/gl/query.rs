//! Occlusion queries (GL 1.5 §4.1.7, §6.1.12). glBeginQuery / glEndQuery are listable
//! commands; the rest are plain calls. The core validates; here names are copied in and
//! out and results converted to the asked type (clamped: a GLint result saturates at
//! INT_MAX). NULL output pointers are not written (the core still checks its errors).

use crate::boundary::with_gl;
use crate::ptr::{self, read_n};
use crate::types::*;
use glemu::Cmd;

/// # Safety
/// `ids` is NULL (only n is checked) or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenQueries(n: GLsizei, ids: *mut GLuint) {
    // SAFETY: the function's contract.
    unsafe { super::gen_names(n, ids, |c, n, o| c.gen_queries(n, o)) }
}

/// # Safety
/// `ids` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteQueries(n: GLsizei, ids: *const GLuint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { read_n(ids, n) };
        c.delete_queries(if n < 0 { n } else { names.len() as i32 }, &names);
    });
}

#[no_mangle]
pub extern "C" fn glIsQuery(id: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_query(id)))
}

#[no_mangle]
pub extern "C" fn glBeginQuery(target: GLenum, id: GLuint) {
    with_gl(|c| c.submit(Cmd::BeginQuery(target, id)));
}

#[no_mangle]
pub extern "C" fn glEndQuery(target: GLenum) {
    with_gl(|c| c.submit(Cmd::EndQuery(target)));
}

/// # Safety
/// `params` is NULL or has room for one GLint.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl(|c| {
        if let Some(v) = c.get_query(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, [v]) };
        }
    });
}

/// # Safety
/// `params` is NULL or has room for one GLint.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint) {
    with_gl(|c| {
        if let Some(v) = c.get_query_object(id, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, [v.min(i32::MAX as u64) as GLint]) };
        }
    });
}

/// # Safety
/// `params` is NULL or has room for one GLuint.
#[no_mangle]
pub unsafe extern "C" fn glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint) {
    with_gl(|c| {
        if let Some(v) = c.get_query_object(id, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, [v.min(u32::MAX as u64) as GLuint]) };
        }
    });
}
