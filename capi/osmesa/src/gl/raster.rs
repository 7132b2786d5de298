//! Rasterization state (§3.3–3.5): points, lines, polygons, culling, polygon offset.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::params::point_parameter;
use glemu::{Cmd, P4};

#[no_mangle]
pub extern "C" fn glCullFace(mode: GLenum) {
    with_gl(|c| c.submit(Cmd::CullFace(mode)));
}
#[no_mangle]
pub extern "C" fn glFrontFace(mode: GLenum) {
    with_gl(|c| c.submit(Cmd::FrontFace(mode)));
}
#[no_mangle]
pub extern "C" fn glPolygonMode(face: GLenum, mode: GLenum) {
    with_gl(|c| c.submit(Cmd::PolygonMode(face, mode)));
}
#[no_mangle]
pub extern "C" fn glPolygonOffset(factor: GLfloat, units: GLfloat) {
    with_gl(|c| c.submit(Cmd::PolygonOffset(factor, units)));
}
#[no_mangle]
pub extern "C" fn glLineStipple(factor: GLint, pattern: GLushort) {
    with_gl(|c| c.submit(Cmd::LineStipple(factor, pattern)));
}
#[no_mangle]
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_gl(|c| c.submit(Cmd::LineWidth(width)));
}
#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_gl(|c| c.submit(Cmd::PointSize(size)));
}

/// `glPointParameter{f,i}[v]` (§3.4): the …v forms read as many values as `pname` takes
/// (`glemu::raw::params::point_parameter`; none for an unknown pname, which the core rejects).
#[no_mangle]
pub extern "C" fn glPointParameterf(pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(Cmd::PointParameter { pname, p: P4::F([param, 0.0, 0.0, 0.0]), vector: false }));
}
#[no_mangle]
pub extern "C" fn glPointParameteri(pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(Cmd::PointParameter { pname, p: P4::I([param, 0, 0, 0]), vector: false }));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glPointParameterfv(pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, point_parameter(pname).unwrap_or(0), 0.0) } {
            c.submit(Cmd::PointParameter { pname, p: P4::F(p), vector: true });
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glPointParameteriv(pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, point_parameter(pname).unwrap_or(0), 0) } {
            c.submit(Cmd::PointParameter { pname, p: P4::I(p), vector: true });
        }
    });
}
