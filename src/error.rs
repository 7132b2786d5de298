//! GL errors (§2.5): the first error recorded sticks until glGetError reads it.
//!
//! [`ErrorCode`] is the spec's error (what glGetError returns, and what the raw
//! [`crate::Context`] records); [`GlError`] is what the typed API ([`crate::Gl`]) returns:
//! the code and the call that raised it.

use crate::gl_enums as gl;

/// A GL error, as recorded by the spec's error flag (Table 2.3).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum ErrorCode {
    /// GL_INVALID_ENUM: an enum argument out of range.
    InvalidEnum,
    /// GL_INVALID_VALUE: a numeric argument out of range.
    InvalidValue,
    /// GL_INVALID_OPERATION: the call is illegal in the current state.
    InvalidOperation,
    /// GL_STACK_OVERFLOW: a push onto a full stack.
    StackOverflow,
    /// GL_STACK_UNDERFLOW: a pop from an empty stack.
    StackUnderflow,
    /// GL_OUT_OF_MEMORY: not enough memory left to execute the command.
    OutOfMemory,
    /// GL_INVALID_FRAMEBUFFER_OPERATION: drawing, reading or clearing with an incomplete
    /// framebuffer object bound (§4.4.4.4).
    InvalidFramebufferOperation,
}

impl ErrorCode {
    /// The GLenum value glGetError returns for this error.
    pub fn to_gl(self) -> u32 {
        match self {
            ErrorCode::InvalidEnum => gl::INVALID_ENUM,
            ErrorCode::InvalidValue => gl::INVALID_VALUE,
            ErrorCode::InvalidOperation => gl::INVALID_OPERATION,
            ErrorCode::StackOverflow => gl::STACK_OVERFLOW,
            ErrorCode::StackUnderflow => gl::STACK_UNDERFLOW,
            ErrorCode::OutOfMemory => gl::OUT_OF_MEMORY,
            ErrorCode::InvalidFramebufferOperation => gl::INVALID_FRAMEBUFFER_OPERATION,
        }
    }

    /// The error of a glGetError value; `None` for GL_NO_ERROR and anything else.
    pub fn from_gl(e: u32) -> Option<ErrorCode> {
        Some(match e {
            gl::INVALID_ENUM => ErrorCode::InvalidEnum,
            gl::INVALID_VALUE => ErrorCode::InvalidValue,
            gl::INVALID_OPERATION => ErrorCode::InvalidOperation,
            gl::STACK_OVERFLOW => ErrorCode::StackOverflow,
            gl::STACK_UNDERFLOW => ErrorCode::StackUnderflow,
            gl::OUT_OF_MEMORY => ErrorCode::OutOfMemory,
            gl::INVALID_FRAMEBUFFER_OPERATION => ErrorCode::InvalidFramebufferOperation,
            _ => return None,
        })
    }

    /// The spec's name, e.g. `GL_INVALID_ENUM`.
    pub fn name(self) -> &'static str {
        match self {
            ErrorCode::InvalidEnum => "GL_INVALID_ENUM",
            ErrorCode::InvalidValue => "GL_INVALID_VALUE",
            ErrorCode::InvalidOperation => "GL_INVALID_OPERATION",
            ErrorCode::StackOverflow => "GL_STACK_OVERFLOW",
            ErrorCode::StackUnderflow => "GL_STACK_UNDERFLOW",
            ErrorCode::OutOfMemory => "GL_OUT_OF_MEMORY",
            ErrorCode::InvalidFramebufferOperation => "GL_INVALID_FRAMEBUFFER_OPERATION",
        }
    }
}

impl std::fmt::Display for ErrorCode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// Result of validating a GL command: `Err` carries the error to record.
pub type GlResult<T = ()> = Result<T, ErrorCode>;

/// The error a call of the typed API ([`crate::Gl`]) raised: the GL error and the GL
/// command's name. The call had no effect other than the spec says for that error (for
/// nearly every error: none, §2.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct GlError {
    /// The GL error.
    pub code: ErrorCode,
    /// The GL command that raised it, e.g. `"glTexParameteri"`.
    pub call: &'static str,
}

impl std::fmt::Display for GlError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{} in {}", self.code.name(), self.call)
    }
}

impl std::error::Error for GlError {}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn codes_round_trip_and_name_themselves() {
        for c in [
            ErrorCode::InvalidEnum,
            ErrorCode::InvalidValue,
            ErrorCode::InvalidOperation,
            ErrorCode::StackOverflow,
            ErrorCode::StackUnderflow,
            ErrorCode::OutOfMemory,
            ErrorCode::InvalidFramebufferOperation,
        ] {
            assert_eq!(ErrorCode::from_gl(c.to_gl()), Some(c));
            assert!(c.name().starts_with("GL_") && c.to_string() == c.name());
        }
        assert_eq!(ErrorCode::from_gl(gl::NO_ERROR), None);
        let e = GlError { code: ErrorCode::InvalidEnum, call: "glEnable" };
        assert_eq!(e.to_string(), "GL_INVALID_ENUM in glEnable");
    }
}
