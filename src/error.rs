//! GL errors (§2.5): the first error recorded sticks until glGetError reads it.

use crate::gl_enums as gl;

/// A GL error, as recorded by the spec's error flag.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum GlError {
    InvalidEnum,
    InvalidValue,
    InvalidOperation,
    StackOverflow,
    StackUnderflow,
    OutOfMemory,
    /// Drawing, reading or clearing with an incomplete framebuffer object bound (§4.4.4.4).
    InvalidFramebufferOperation,
}

impl GlError {
    /// The GLenum value glGetError returns for this error.
    pub fn to_gl(self) -> u32 {
        match self {
            GlError::InvalidEnum => gl::INVALID_ENUM,
            GlError::InvalidValue => gl::INVALID_VALUE,
            GlError::InvalidOperation => gl::INVALID_OPERATION,
            GlError::StackOverflow => gl::STACK_OVERFLOW,
            GlError::StackUnderflow => gl::STACK_UNDERFLOW,
            GlError::OutOfMemory => gl::OUT_OF_MEMORY,
            GlError::InvalidFramebufferOperation => gl::INVALID_FRAMEBUFFER_OPERATION,
        }
    }
}

/// Result of validating a GL command: `Err` carries the error to record.
pub type GlResult<T = ()> = Result<T, GlError>;
