//! Texture objects and images (§3.8.1–3.8.5, 3.8.12, 6.1.3–6.1.4). The core computes how
//! many client bytes an image covers (`tex_image_unpack_size`, `tex_image_pack_size`); that
//! many bytes at the pointer become the slice. NULL image data is glTexImage's "undefined
//! contents"; other NULL arrays make the call do nothing but its error checks.
//! With PIXEL_UNPACK_BUFFER (PIXEL_PACK_BUFFER for glGetTexImage) bound the pointer is an
//! offset into that buffer (§4.3.5) and the core reads or writes the buffer instead.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::CopyTex;
use glemu::{Cmd, P4};

use crate::ptr::read_n;

/// # Safety
/// `textures` is NULL (only n is checked) or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenTextures(n: GLsizei, textures: *mut GLuint) {
    // SAFETY: the function's contract.
    unsafe { super::gen_names(n, textures, |c, n, o| c.gen_textures(n, o)) }
}

/// # Safety
/// `textures` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteTextures(n: GLsizei, textures: *const GLuint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { read_n(textures, n) };
        c.delete_textures(if n < 0 { n } else { names.len() as i32 }, &names);
    });
}
#[no_mangle]
pub extern "C" fn glBindTexture(target: GLenum, texture: GLuint) {
    with_gl(|c| c.submit(Cmd::BindTexture(target, texture)));
}
#[no_mangle]
pub extern "C" fn glIsTexture(texture: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_texture(texture)))
}

/// Every texture is resident: TRUE, and `residences` is not written.
///
/// # Safety
/// `textures` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glAreTexturesResident(n: GLsizei, textures: *const GLuint, _residences: *mut GLboolean) -> GLboolean {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { read_n(textures, n) };
        from_bool(c.are_textures_resident(if n < 0 { n } else { names.len() as i32 }, &names))
    })
}

/// # Safety
/// `textures` and `priorities` are NULL (nothing changes) or hold `n` values each.
#[no_mangle]
pub unsafe extern "C" fn glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let (t, p) = unsafe { (read_n(textures, n), read_n(priorities, n)) };
        c.prioritize(n, &t, &p);
    });
}

// ----- glTexParameter

fn tex_parameter(target: GLenum, pname: GLenum, p: P4, vector: bool) {
    with_gl(|c| c.submit(Cmd::TexParameter(target, pname, p, vector)));
}
/// Components a glTexParameter*v reads for `pname` (the core's table; none for a pname the
/// command refuses).
fn param_count(pname: GLenum) -> usize {
    glemu::raw::params::tex_parameter(pname).unwrap_or(0)
}
#[no_mangle]
pub extern "C" fn glTexParameterf(target: GLenum, pname: GLenum, param: GLfloat) {
    tex_parameter(target, pname, P4::F([param, 0.0, 0.0, 0.0]), false);
}
#[no_mangle]
pub extern "C" fn glTexParameteri(target: GLenum, pname: GLenum, param: GLint) {
    tex_parameter(target, pname, P4::I([param, 0, 0, 0]), false);
}
/// # Safety
/// `params` is NULL (ignored) or holds the values of `pname` (4 for BORDER_COLOR, else 1).
#[no_mangle]
pub unsafe extern "C" fn glTexParameterfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    // SAFETY: the function's contract.
    if let Some(v) = unsafe { ptr::read4(params, param_count(pname), 0.0) } {
        tex_parameter(target, pname, P4::F(v), true);
    }
}
/// # Safety
/// As glTexParameterfv.
#[no_mangle]
pub unsafe extern "C" fn glTexParameteriv(target: GLenum, pname: GLenum, params: *const GLint) {
    // SAFETY: the function's contract.
    if let Some(v) = unsafe { ptr::read4(params, param_count(pname), 0) } {
        tex_parameter(target, pname, P4::I(v), true);
    }
}

/// # Safety
/// `params` is NULL (ignored) or has room for the values of `pname`.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameterfv(target: GLenum, pname: GLenum, params: *mut GLfloat) {
    with_gl(|c| {
        if let Some(g) = c.get_tex_parameter(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_floats()) };
        }
    });
}
/// # Safety
/// As glGetTexParameterfv.
#[no_mangle]
pub unsafe extern "C" fn glGetTexParameteriv(target: GLenum, pname: GLenum, params: *mut GLint) {
    with_gl(|c| {
        if let Some(g) = c.get_tex_parameter(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_ints()) };
        }
    });
}
/// # Safety
/// `params` is NULL (ignored) or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameterfv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLfloat) {
    with_gl(|c| {
        if let Some(g) = c.get_tex_level_parameter(target, level, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_floats()) };
        }
    });
}
/// # Safety
/// As glGetTexLevelParameterfv.
#[no_mangle]
pub unsafe extern "C" fn glGetTexLevelParameteriv(target: GLenum, level: GLint, pname: GLenum, params: *mut GLint) {
    with_gl(|c| {
        if let Some(g) = c.get_tex_level_parameter(target, level, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_ints()) };
        }
    });
}

// ----- images

/// The client bytes of an image: None for NULL, else `len` bytes (empty if the size is
/// not computable, which the core reports as an error).
///
/// # Safety
/// `pixels` is NULL or holds `len` readable bytes.
unsafe fn image<'a>(pixels: *const c_void, len: Option<usize>) -> Option<&'a [u8]> {
    if pixels.is_null() {
        return None;
    }
    // SAFETY: the caller's contract.
    Some(unsafe { ptr::bytes(pixels as *const u8, len.unwrap_or(0)) })
}

/// # Safety
/// `pixels` is NULL (undefined contents) or holds the image as laid out by GL_UNPACK_*.
#[no_mangle]
pub unsafe extern "C" fn glTexImage1D(target: GLenum, level: GLint, internalformat: GLint, width: GLsizei, border: GLint, format: GLenum, ty: GLenum, pixels: *const c_void) {
    with_gl(|c| {
        let len = c.tex_image_unpack_size(width, 1, format, ty);
        if c.with_unpack_buffer(pixels as usize, len, ty, |c, d| c.tex_image(1, target, level, internalformat, width, 1, border, format, ty, Some(d))).is_some() {
            return;
        }
        // SAFETY: the function's contract.
        let data = unsafe { image(pixels, len) };
        c.tex_image(1, target, level, internalformat, width, 1, border, format, ty, data);
    });
}
/// # Safety
/// As glTexImage1D.
#[no_mangle]
pub unsafe extern "C" fn glTexImage2D(
    target: GLenum,
    level: GLint,
    internalformat: GLint,
    width: GLsizei,
    height: GLsizei,
    border: GLint,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_gl(|c| {
        let len = c.tex_image_unpack_size(width, height, format, ty);
        if c.with_unpack_buffer(pixels as usize, len, ty, |c, d| c.tex_image(2, target, level, internalformat, width, height, border, format, ty, Some(d))).is_some() {
            return;
        }
        // SAFETY: the function's contract.
        let data = unsafe { image(pixels, len) };
        c.tex_image(2, target, level, internalformat, width, height, border, format, ty, data);
    });
}
/// # Safety
/// `pixels` is NULL (nothing written) or holds the sub-image as laid out by GL_UNPACK_*.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void) {
    with_gl(|c| {
        let len = c.tex_image_unpack_size(width, 1, format, ty);
        if c.with_unpack_buffer(pixels as usize, len, ty, |c, d| c.tex_sub_image(1, target, level, xoffset, 0, width, 1, format, ty, Some(d))).is_some() {
            return;
        }
        // SAFETY: the function's contract.
        let data = unsafe { image(pixels, len) };
        c.tex_sub_image(1, target, level, xoffset, 0, width, 1, format, ty, data);
    });
}
/// # Safety
/// As glTexSubImage1D.
#[no_mangle]
pub unsafe extern "C" fn glTexSubImage2D(
    target: GLenum,
    level: GLint,
    xoffset: GLint,
    yoffset: GLint,
    width: GLsizei,
    height: GLsizei,
    format: GLenum,
    ty: GLenum,
    pixels: *const c_void,
) {
    with_gl(|c| {
        let len = c.tex_image_unpack_size(width, height, format, ty);
        if c.with_unpack_buffer(pixels as usize, len, ty, |c, d| c.tex_sub_image(2, target, level, xoffset, yoffset, width, height, format, ty, Some(d))).is_some() {
            return;
        }
        // SAFETY: the function's contract.
        let data = unsafe { image(pixels, len) };
        c.tex_sub_image(2, target, level, xoffset, yoffset, width, height, format, ty, data);
    });
}

/// # Safety
/// `pixels` is NULL (INVALID_OPERATION if the level is defined) or has room for the level
/// as laid out by GL_PACK_*.
#[no_mangle]
pub unsafe extern "C" fn glGetTexImage(target: GLenum, level: GLint, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    with_gl(|c| {
        let len = c.tex_image_pack_size(target, level, format, ty);
        if c.with_pack_buffer(pixels as usize, Some(len), ty, |c, out| c.get_tex_image(target, level, format, ty, out)) {
            return;
        }
        // SAFETY: the function's contract.
        let out = unsafe { ptr::bytes_mut(pixels as *mut u8, len) };
        c.get_tex_image(target, level, format, ty, out);
    });
}

fn copy(cp: CopyTex) {
    with_gl(|c| c.submit(Cmd::CopyTex(cp)));
}
const COPY: CopyTex =
    CopyTex { dims: 2, sub: false, target: 0, level: 0, internal_format: 0, border: 0, xoffset: 0, yoffset: 0, x: 0, y: 0, width: 0, height: 1 };

#[no_mangle]
pub extern "C" fn glCopyTexImage1D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, border: GLint) {
    copy(CopyTex { dims: 1, target, level, internal_format: internalformat as i32, x, y, width, border, ..COPY });
}
#[no_mangle]
pub extern "C" fn glCopyTexImage2D(target: GLenum, level: GLint, internalformat: GLenum, x: GLint, y: GLint, width: GLsizei, height: GLsizei, border: GLint) {
    copy(CopyTex { target, level, internal_format: internalformat as i32, x, y, width, height, border, ..COPY });
}
#[no_mangle]
pub extern "C" fn glCopyTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, x: GLint, y: GLint, width: GLsizei) {
    copy(CopyTex { dims: 1, sub: true, target, level, xoffset, x, y, width, ..COPY });
}
#[no_mangle]
pub extern "C" fn glCopyTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    copy(CopyTex { sub: true, target, level, xoffset, yoffset, x, y, width, height, ..COPY });
}
