//! Lighting (§2.14): glLight, glLightModel, glMaterial, glColorMaterial, glShadeModel and
//! the glGetLight / glGetMaterial queries.
//!
//! The `…v` forms read as many values as the parameter takes (`glemu::raw::params`); for a
//! pname the command does not take nothing is read and the command records
//! GL_INVALID_ENUM. The scalar forms pass their value as the first of four, the rest zero
//! (as Mesa does); integer forms keep the integer form (`P4::I`) so the core can convert
//! colours and positions differently.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::params;
use glemu::{Cmd, P4};

/// # Safety
/// `p` is NULL or holds `count(pname)` values.
unsafe fn read_f(p: *const GLfloat, n: Option<usize>) -> Option<P4> {
    // SAFETY: the caller's contract.
    unsafe { ptr::read4(p, n.unwrap_or(0), 0.0) }.map(P4::F)
}
/// # Safety
/// `p` is NULL or holds `count(pname)` values.
unsafe fn read_i(p: *const GLint, n: Option<usize>) -> Option<P4> {
    // SAFETY: the caller's contract.
    unsafe { ptr::read4(p, n.unwrap_or(0), 0) }.map(P4::I)
}

#[no_mangle]
pub extern "C" fn glLightf(light: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(Cmd::Light(light, pname, P4::F([param, 0.0, 0.0, 0.0]))));
}
#[no_mangle]
pub extern "C" fn glLighti(light: GLenum, pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(Cmd::Light(light, pname, P4::I([param, 0, 0, 0]))));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightfv(light: GLenum, pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_f(params, params::light(pname)) } {
            c.submit(Cmd::Light(light, pname, p));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightiv(light: GLenum, pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_i(params, params::light(pname)) } {
            c.submit(Cmd::Light(light, pname, p));
        }
    });
}

#[no_mangle]
pub extern "C" fn glLightModelf(pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(Cmd::LightModel(pname, P4::F([param, 0.0, 0.0, 0.0]))));
}
#[no_mangle]
pub extern "C" fn glLightModeli(pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(Cmd::LightModel(pname, P4::I([param, 0, 0, 0]))));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModelfv(pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_f(params, params::light_model(pname)) } {
            c.submit(Cmd::LightModel(pname, p));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glLightModeliv(pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_i(params, params::light_model(pname)) } {
            c.submit(Cmd::LightModel(pname, p));
        }
    });
}

#[no_mangle]
pub extern "C" fn glMaterialf(face: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(Cmd::Material(face, pname, P4::F([param, 0.0, 0.0, 0.0]))));
}
#[no_mangle]
pub extern "C" fn glMateriali(face: GLenum, pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(Cmd::Material(face, pname, P4::I([param, 0, 0, 0]))));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialfv(face: GLenum, pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_f(params, params::material(pname)) } {
            c.submit(Cmd::Material(face, pname, p));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glMaterialiv(face: GLenum, pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { read_i(params, params::material(pname)) } {
            c.submit(Cmd::Material(face, pname, p));
        }
    });
}

#[no_mangle]
pub extern "C" fn glColorMaterial(face: GLenum, mode: GLenum) {
    with_gl(|c| c.submit(Cmd::ColorMaterial(face, mode)));
}
#[no_mangle]
pub extern "C" fn glShadeModel(mode: GLenum) {
    with_gl(|c| c.submit(Cmd::ShadeModel(mode)));
}

/// glGetLight{f,i}v / glGetMaterial{f,i}v: the core answers with a `Got`; its `n` values
/// are written.
macro_rules! get_fn {
    ($f:ident, $core:ident, $t:ty, $conv:ident) => {
        /// # Safety
        /// `params` is NULL (the call is ignored) or has room for the values of `pname`.
        #[no_mangle]
        pub unsafe extern "C" fn $f(which: GLenum, pname: GLenum, params: *mut $t) {
            if params.is_null() {
                return;
            }
            with_gl(|c| {
                if let Some(g) = c.$core(which, pname) {
                    // SAFETY: the function's contract.
                    unsafe { ptr::write(params, g.$conv()) };
                }
            });
        }
    };
}
get_fn!(glGetLightfv, get_light, GLfloat, to_floats);
get_fn!(glGetLightiv, get_light, GLint, to_ints);
get_fn!(glGetMaterialfv, get_material, GLfloat, to_floats);
get_fn!(glGetMaterialiv, get_material, GLint, to_ints);
