//! Buffer objects (GL 1.5 §2.9, GL 2.1 pixel buffers): thin adapters over `glemu::api::buffers`.
//! The ARB_vertex_buffer_object names (glBindBufferARB, …) are the same functions.
//!
//! Sizes and offsets are checked by the core before any client memory is touched here:
//! a negative size reads nothing, and glBufferSubData / glGetBufferSubData read or write
//! `size` bytes only (the core writes at most that many, and only when the range is valid).

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;

/// # Safety
/// `buffers` is NULL (only n is checked) or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffers(n: GLsizei, buffers: *mut GLuint) {
    // SAFETY: the function's contract.
    unsafe { super::gen_names(n, buffers, |c, n, o| c.gen_buffers(n, o)) }
}

/// # Safety
/// `buffers` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffers(n: GLsizei, buffers: *const GLuint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { ptr::read_n(buffers, n) };
        c.delete_buffers(if n < 0 { n } else { names.len() as i32 }, &names);
    });
}

#[no_mangle]
pub extern "C" fn glIsBuffer(buffer: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_buffer(buffer)))
}

#[no_mangle]
pub extern "C" fn glBindBuffer(target: GLenum, buffer: GLuint) {
    with_gl(|c| c.bind_buffer(target, buffer));
}

/// # Safety
/// `data` is NULL (undefined contents) or holds `size` readable bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferData(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    with_gl(|c| {
        // SAFETY: the function's contract (nothing is read for a negative size).
        let bytes = unsafe { ptr::bytes(data as *const u8, size.max(0) as usize) };
        c.buffer_data(target, size, (!data.is_null()).then_some(bytes), usage);
    });
}

/// # Safety
/// `data` is NULL (nothing is written) or holds `size` readable bytes.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let bytes = unsafe { ptr::bytes(data as *const u8, size.max(0) as usize) };
        c.buffer_sub_data(target, offset, size, (!data.is_null()).then_some(bytes));
    });
}

/// # Safety
/// `data` is NULL (nothing is written) or has room for `size` bytes.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubData(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let out = unsafe { ptr::bytes_mut(data as *mut u8, size.max(0) as usize) };
        c.get_buffer_sub_data(target, offset, size, out);
    });
}

/// The whole store of the bound buffer, or NULL with the error recorded.
#[no_mangle]
pub extern "C" fn glMapBuffer(target: GLenum, access: GLenum) -> *mut c_void {
    with_gl(|c| c.map_buffer(target, access).map_or(std::ptr::null_mut(), |p| p as *mut c_void))
}

#[no_mangle]
pub extern "C" fn glUnmapBuffer(target: GLenum) -> GLboolean {
    with_gl(|c| from_bool(c.unmap_buffer(target)))
}

/// # Safety
/// `params` is NULL (ignored) or has room for one GLint.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl(|c| {
        if let Some(g) = c.get_buffer_parameter(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_ints().take(1)) };
        }
    });
}

/// # Safety
/// `params` is NULL (ignored) or has room for one pointer.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointerv(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    with_gl(|c| {
        if let Some(p) = c.get_buffer_pointer(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, [p as *mut c_void]) };
        }
    });
}

// ----- ARB_vertex_buffer_object: the same functions under their extension names.

/// # Safety
/// As glGenBuffers.
#[no_mangle]
pub unsafe extern "C" fn glGenBuffersARB(n: GLsizei, buffers: *mut GLuint) {
    // SAFETY: the same contract.
    unsafe { glGenBuffers(n, buffers) }
}
/// # Safety
/// As glDeleteBuffers.
#[no_mangle]
pub unsafe extern "C" fn glDeleteBuffersARB(n: GLsizei, buffers: *const GLuint) {
    // SAFETY: the same contract.
    unsafe { glDeleteBuffers(n, buffers) }
}
#[no_mangle]
pub extern "C" fn glIsBufferARB(buffer: GLuint) -> GLboolean {
    glIsBuffer(buffer)
}
#[no_mangle]
pub extern "C" fn glBindBufferARB(target: GLenum, buffer: GLuint) {
    glBindBuffer(target, buffer)
}
/// # Safety
/// As glBufferData.
#[no_mangle]
pub unsafe extern "C" fn glBufferDataARB(target: GLenum, size: GLsizeiptr, data: *const c_void, usage: GLenum) {
    // SAFETY: the same contract.
    unsafe { glBufferData(target, size, data, usage) }
}
/// # Safety
/// As glBufferSubData.
#[no_mangle]
pub unsafe extern "C" fn glBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *const c_void) {
    // SAFETY: the same contract.
    unsafe { glBufferSubData(target, offset, size, data) }
}
/// # Safety
/// As glGetBufferSubData.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferSubDataARB(target: GLenum, offset: GLintptr, size: GLsizeiptr, data: *mut c_void) {
    // SAFETY: the same contract.
    unsafe { glGetBufferSubData(target, offset, size, data) }
}
#[no_mangle]
pub extern "C" fn glMapBufferARB(target: GLenum, access: GLenum) -> *mut c_void {
    glMapBuffer(target, access)
}
#[no_mangle]
pub extern "C" fn glUnmapBufferARB(target: GLenum) -> GLboolean {
    glUnmapBuffer(target)
}
/// # Safety
/// As glGetBufferParameteriv.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferParameterivARB(target: GLenum, pname: GLenum, params: *mut GLint) {
    // SAFETY: the same contract.
    unsafe { glGetBufferParameteriv(target, pname, params) }
}
/// # Safety
/// As glGetBufferPointerv.
#[no_mangle]
pub unsafe extern "C" fn glGetBufferPointervARB(target: GLenum, pname: GLenum, params: *mut *mut c_void) {
    // SAFETY: the same contract.
    unsafe { glGetBufferPointerv(target, pname, params) }
}
