//! Texture environment and coordinate generation (§3.8.13, §2.11.4): glTexEnv, glTexGen and
//! their queries.
//!
//! As in lighting.rs: the `…v` forms read as many values as the pname takes
//! (`glemu::raw::params`; nothing for a pname the command does not take, which then records
//! GL_INVALID_ENUM); a NULL pointer is ignored. The scalar forms pass their value as the
//! first of four and say so (`vector: false`), since only the vector forms take planes and
//! colours. glTexGend* convert to float, as Mesa does (the planes are float state).

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;
use glemu::raw::params;
use glemu::{Cmd, P4};

fn env(target: GLenum, pname: GLenum, p: P4, vector: bool) -> Cmd {
    Cmd::TexEnv { target, pname, p, vector }
}
fn gen(coord: GLenum, pname: GLenum, p: P4, vector: bool) -> Cmd {
    Cmd::TexGen { coord, pname, p, vector }
}

#[no_mangle]
pub extern "C" fn glTexEnvf(target: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(env(target, pname, P4::F([param, 0.0, 0.0, 0.0]), false)));
}
#[no_mangle]
pub extern "C" fn glTexEnvi(target: GLenum, pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(env(target, pname, P4::I([param, 0, 0, 0]), false)));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexEnvfv(target: GLenum, pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        let n = params::tex_env(target, pname).unwrap_or(0);
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, n, 0.0) } {
            c.submit(env(target, pname, P4::F(p), true));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexEnviv(target: GLenum, pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        let n = params::tex_env(target, pname).unwrap_or(0);
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, n, 0) } {
            c.submit(env(target, pname, P4::I(p), true));
        }
    });
}

#[no_mangle]
pub extern "C" fn glTexGenf(coord: GLenum, pname: GLenum, param: GLfloat) {
    with_gl(|c| c.submit(gen(coord, pname, P4::F([param, 0.0, 0.0, 0.0]), false)));
}
#[no_mangle]
pub extern "C" fn glTexGend(coord: GLenum, pname: GLenum, param: GLdouble) {
    with_gl(|c| c.submit(gen(coord, pname, P4::F([param as f32, 0.0, 0.0, 0.0]), false)));
}
#[no_mangle]
pub extern "C" fn glTexGeni(coord: GLenum, pname: GLenum, param: GLint) {
    with_gl(|c| c.submit(gen(coord, pname, P4::I([param, 0, 0, 0]), false)));
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGenfv(coord: GLenum, pname: GLenum, params: *const GLfloat) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, params::tex_gen(pname).unwrap_or(0), 0.0) } {
            c.submit(gen(coord, pname, P4::F(p), true));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGendv(coord: GLenum, pname: GLenum, params: *const GLdouble) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, params::tex_gen(pname).unwrap_or(0), 0.0) } {
            c.submit(gen(coord, pname, P4::F(p.map(|x| x as f32)), true));
        }
    });
}
/// # Safety
/// `params` is NULL (the call is ignored) or holds the values `pname` takes.
#[no_mangle]
pub unsafe extern "C" fn glTexGeniv(coord: GLenum, pname: GLenum, params: *const GLint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        if let Some(p) = unsafe { ptr::read4(params, params::tex_gen(pname).unwrap_or(0), 0) } {
            c.submit(gen(coord, pname, P4::I(p), true));
        }
    });
}

/// glGetTexEnv{f,i}v / glGetTexGen{f,i,d}v: the core answers with a `Got`; its `n` values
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
get_fn!(glGetTexEnvfv, get_tex_env, GLfloat, to_floats);
get_fn!(glGetTexEnviv, get_tex_env, GLint, to_ints);
get_fn!(glGetTexGenfv, get_tex_gen, GLfloat, to_floats);
get_fn!(glGetTexGeniv, get_tex_gen, GLint, to_ints);
get_fn!(glGetTexGendv, get_tex_gen, GLdouble, to_doubles);
