//! The C types of `GL/gl.h`, spelled as the header spells them, so that each export's
//! signature reads like its prototype.

#![allow(non_camel_case_types)]

pub use std::ffi::{c_char, c_int, c_uint, c_void};

pub type GLenum = u32;
pub type GLboolean = u8;
pub type GLbitfield = u32;
pub type GLvoid = c_void;
pub type GLbyte = i8;
pub type GLshort = i16;
pub type GLint = i32;
pub type GLubyte = u8;
pub type GLushort = u16;
pub type GLuint = u32;
pub type GLsizei = i32;
pub type GLfloat = f32;
pub type GLclampf = f32;
pub type GLdouble = f64;
pub type GLclampd = f64;
pub type GLchar = c_char;
/// `ptrdiff_t` in gl.h.
pub type GLintptr = isize;
/// `ptrdiff_t` in gl.h.
pub type GLsizeiptr = isize;

pub const GL_TRUE: GLboolean = 1;
pub const GL_FALSE: GLboolean = 0;

/// GLboolean → bool: any nonzero value is true (§2.3).
pub fn to_bool(b: GLboolean) -> bool {
    b != 0
}

/// bool → GLboolean.
pub fn from_bool(b: bool) -> GLboolean {
    if b { GL_TRUE } else { GL_FALSE }
}
