//! Rasterization state (§3.3–3.5): points, lines, polygons, culling, polygon offset.

use crate::boundary::with_gl;
use crate::types::*;
use glemu::Cmd;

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
pub extern "C" fn glLineWidth(width: GLfloat) {
    with_gl(|c| c.submit(Cmd::LineWidth(width)));
}
#[no_mangle]
pub extern "C" fn glPointSize(size: GLfloat) {
    with_gl(|c| c.submit(Cmd::PointSize(size)));
}
