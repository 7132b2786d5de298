//! Per-fragment operations and the framebuffer (§4.1–4.2): depth, stencil, alpha, blend,
//! masks, clears, scissor, fog, the accumulation buffer, draw/read buffer selection.
//!
//! The one-sided and combined forms are the command table's separate forms:
//! glStencilFunc/Op/Mask → …Separate(GL_FRONT_AND_BACK, …), glBlendFunc →
//! glBlendFuncSeparate(s, d, s, d), glBlendEquation(m) → glBlendEquationSeparate(m, m);
//! the EXT spellings are aliases.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::params;
use glemu::gl_enums as gl;
use glemu::{Cmd, P4};

#[no_mangle]
pub extern "C" fn glDepthFunc(func: GLenum) {
    with_gl(|c| c.submit(Cmd::DepthFunc(func)));
}
#[no_mangle]
pub extern "C" fn glDepthMask(flag: GLboolean) {
    with_gl(|c| c.submit(Cmd::DepthMask(to_bool(flag))));
}
#[no_mangle]
pub extern "C" fn glClearDepth(depth: GLclampd) {
    with_gl(|c| c.submit(Cmd::ClearDepth(depth)));
}

#[no_mangle]
pub extern "C" fn glStencilFuncSeparate(face: GLenum, func: GLenum, r: GLint, mask: GLuint) {
    with_gl(|c| c.submit(Cmd::StencilFuncSeparate(face, func, r, mask)));
}
#[no_mangle]
pub extern "C" fn glStencilFunc(func: GLenum, r: GLint, mask: GLuint) {
    glStencilFuncSeparate(gl::FRONT_AND_BACK, func, r, mask)
}
#[no_mangle]
pub extern "C" fn glStencilOpSeparate(face: GLenum, sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    with_gl(|c| c.submit(Cmd::StencilOpSeparate(face, sfail, dpfail, dppass)));
}
#[no_mangle]
pub extern "C" fn glStencilOp(sfail: GLenum, dpfail: GLenum, dppass: GLenum) {
    glStencilOpSeparate(gl::FRONT_AND_BACK, sfail, dpfail, dppass)
}
#[no_mangle]
pub extern "C" fn glStencilMaskSeparate(face: GLenum, mask: GLuint) {
    with_gl(|c| c.submit(Cmd::StencilMaskSeparate(face, mask)));
}
#[no_mangle]
pub extern "C" fn glStencilMask(mask: GLuint) {
    glStencilMaskSeparate(gl::FRONT_AND_BACK, mask)
}
#[no_mangle]
pub extern "C" fn glClearStencil(s: GLint) {
    with_gl(|c| c.submit(Cmd::ClearStencil(s)));
}

#[no_mangle]
pub extern "C" fn glAlphaFunc(func: GLenum, r: GLclampf) {
    with_gl(|c| c.submit(Cmd::AlphaFunc(func, r)));
}

#[no_mangle]
pub extern "C" fn glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_a: GLenum, dst_a: GLenum) {
    with_gl(|c| c.submit(Cmd::BlendFuncSeparate(src_rgb, dst_rgb, src_a, dst_a)));
}
#[no_mangle]
pub extern "C" fn glBlendFunc(sfactor: GLenum, dfactor: GLenum) {
    glBlendFuncSeparate(sfactor, dfactor, sfactor, dfactor)
}
#[no_mangle]
pub extern "C" fn glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum) {
    with_gl(|c| c.submit(Cmd::BlendEquationSeparate(mode_rgb, mode_alpha)));
}
#[no_mangle]
pub extern "C" fn glBlendEquation(mode: GLenum) {
    glBlendEquationSeparate(mode, mode)
}
#[no_mangle]
pub extern "C" fn glBlendEquationEXT(mode: GLenum) {
    glBlendEquation(mode)
}
#[no_mangle]
pub extern "C" fn glClearIndex(c: GLfloat) {
    with_gl(|ctx| ctx.submit(Cmd::ClearIndex(c)));
}
#[no_mangle]
pub extern "C" fn glIndexMask(mask: GLuint) {
    with_gl(|c| c.submit(Cmd::IndexMask(mask)));
}
#[no_mangle]
pub extern "C" fn glLogicOp(opcode: GLenum) {
    with_gl(|c| c.submit(Cmd::LogicOp(opcode)));
}
#[no_mangle]
pub extern "C" fn glBlendColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    with_gl(|c| c.submit(Cmd::BlendColor([r, g, b, a])));
}
#[no_mangle]
pub extern "C" fn glBlendColorEXT(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    glBlendColor(r, g, b, a)
}

#[no_mangle]
pub extern "C" fn glColorMask(r: GLboolean, g: GLboolean, b: GLboolean, a: GLboolean) {
    with_gl(|c| c.submit(Cmd::ColorMask([r, g, b, a].map(to_bool))));
}
#[no_mangle]
pub extern "C" fn glClearColor(r: GLclampf, g: GLclampf, b: GLclampf, a: GLclampf) {
    with_gl(|c| c.submit(Cmd::ClearColor([r, g, b, a])));
}
#[no_mangle]
pub extern "C" fn glClear(mask: GLbitfield) {
    with_gl(|c| c.submit(Cmd::Clear(mask)));
}
#[no_mangle]
pub extern "C" fn glScissor(x: GLint, y: GLint, width: GLsizei, height: GLsizei) {
    with_gl(|c| c.submit(Cmd::Scissor(x, y, width, height)));
}

#[no_mangle]
pub extern "C" fn glClearAccum(r: GLfloat, g: GLfloat, b: GLfloat, a: GLfloat) {
    with_gl(|c| c.submit(Cmd::ClearAccum([r, g, b, a])));
}
#[no_mangle]
pub extern "C" fn glAccum(op: GLenum, value: GLfloat) {
    with_gl(|c| c.submit(Cmd::Accum(op, value)));
}

#[no_mangle]
pub extern "C" fn glDrawBuffer(buf: GLenum) {
    with_gl(|c| c.submit(Cmd::DrawBuffer(buf)));
}
/// glDrawBuffers (GL 2.0 §4.2.1): the entries are read only when 0 ≤ n ≤
/// MAX_DRAW_BUFFERS — any other n is INVALID_VALUE without touching `bufs`; NULL with
/// n ≥ 1 reads nothing and is INVALID_VALUE (a short array, `api::draw_buffers`).
///
/// # Safety
/// `bufs` is NULL or holds `n` GLenums.
#[no_mangle]
pub unsafe extern "C" fn glDrawBuffers(n: GLsizei, bufs: *const GLenum) {
    let k = if (0..=glemu::raw::MAX_DRAW_BUFFERS as GLsizei).contains(&n) { n } else { 0 };
    // SAFETY: the function's contract; at most MAX_DRAW_BUFFERS entries are read.
    let v = unsafe { ptr::read_n(bufs, k) };
    with_gl(|c| c.submit(Cmd::DrawBuffers(n, v)));
}
#[no_mangle]
pub extern "C" fn glReadBuffer(src: GLenum) {
    with_gl(|c| c.submit(Cmd::ReadBuffer(src)));
}

/// glFog: scalar forms pass their value as the first of four (Mesa does the same).
#[no_mangle]
pub extern "C" fn glFogf(pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(Cmd::Fog(pname, P4::F([param, 0.0, 0.0, 0.0]))));
}
#[no_mangle]
pub extern "C" fn glFogi(pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(Cmd::Fog(pname, P4::I([param, 0, 0, 0]))));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glFogfv(pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract; an unknown pname reads nothing.
        if let Some(p) = unsafe { ptr::read4(params, params::fog(pname).unwrap_or(0), 0.0) } {
            c.submit(Cmd::Fog(pname, P4::F(p)));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glFogiv(pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract; an unknown pname reads nothing.
        if let Some(p) = unsafe { ptr::read4(params, params::fog(pname).unwrap_or(0), 0) } {
            c.submit(Cmd::Fog(pname, P4::I(p)));
        }
    });
}
