//! The typed API: [`Gl`], a context whose calls take Rust enums and return
//! `Result<_, GlError>`.
//!
//! Every call lowers onto the raw [`Context`] (a [`Cmd`] through [`Context::submit`], so it
//! compiles into display lists like the C ABI's calls) and then reads the GL error flag: a
//! call that raised an error returns it, with the command's name, instead of leaving it for
//! glGetError. The spec's rule that an erroneous command changes nothing (§2.5) holds as for
//! the C ABI. While a display list is compiled (`ListMode::Compile`) commands are recorded,
//! not executed, and so return `Ok` (their errors appear when the list is called).
//!
//! ```
//! use glemu::typed::*;
//! use glemu::Gl;
//!
//! # fn main() -> Result<(), glemu::GlError> {
//! let mut gl = Gl::new(64, 64);
//! gl.clear_color([0.0, 0.0, 0.0, 1.0])?;
//! gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
//! gl.matrix_mode(MatrixMode::Projection)?;
//! gl.ortho(0.0, 64.0, 0.0, 64.0, -1.0, 1.0)?;
//! gl.color([1.0, 0.5, 0.0, 1.0])?;
//! gl.begin(Primitive::Quads)?;
//! for (x, y) in [(8.0, 8.0), (56.0, 8.0), (56.0, 56.0), (8.0, 56.0)] {
//!     gl.vertex([x, y, 0.0])?;
//! }
//! gl.end()?;
//! assert_eq!(gl.pixel(32, 32), Some([255, 128, 0, 255]));
//! // A value outside what the call takes is an error value, not a silent flag:
//! let e = gl.tex_parameter(TextureTarget::Texture2D, TexParam::MagFilter(Filter::LinearMipmapLinear)).unwrap_err();
//! assert_eq!(e.to_string(), "GL_INVALID_ENUM in glTexParameter");
//! # Ok(())
//! # }
//! ```

mod calls;
mod enums;
mod objects;

pub use objects::Arrays;
#[cfg(feature = "image")]
mod image;

pub use enums::*;

use crate::command::Cmd;
use crate::context::{Context, ContextConfig};
use crate::error::{ErrorCode, GlError};

/// A GL context driven through typed, `Result`-returning calls (see the [module
/// documentation](self)). It owns a raw [`Context`], reachable with [`Gl::context_mut`] for
/// what the typed calls do not cover.
///
/// `Gl` is `Send` (it may move to another thread with everything it owns) but not `Sync`:
/// every call takes `&mut self`.
pub struct Gl {
    ctx: Context,
}

impl Gl {
    /// A context of `width` × `height` with a 24-bit depth and an 8-bit stencil buffer and
    /// no accumulation buffer ([`ContextConfig::default`]).
    pub fn new(width: u32, height: u32) -> Gl {
        Gl::with_config(ContextConfig::default(), width, height)
    }

    /// A context with the buffers of `config`.
    pub fn with_config(config: ContextConfig, width: u32, height: u32) -> Gl {
        Gl { ctx: Context::new(config, width, height) }
    }

    /// The raw context.
    pub fn context(&self) -> &Context {
        &self.ctx
    }

    /// The raw context, for calls the typed API does not cover. An error it leaves in the
    /// error flag is returned by the next typed call.
    pub fn context_mut(&mut self) -> &mut Context {
        &mut self.ctx
    }

    /// The raw context back.
    pub fn into_context(self) -> Context {
        self.ctx
    }

    /// Submit one command and return the error it raised.
    fn cmd(&mut self, call: &'static str, cmd: Cmd) -> Result<(), GlError> {
        self.ctx.submit(cmd);
        self.check(call)
    }

    /// The error flag as this call's result (and cleared, as glGetError does).
    fn check(&mut self, call: &'static str) -> Result<(), GlError> {
        match ErrorCode::from_gl(self.ctx.get_error()) {
            None => Ok(()),
            Some(code) => Err(GlError { code, call }),
        }
    }
}

impl From<Context> for Gl {
    /// Wrap a raw context; an error already in its flag is discarded.
    fn from(mut ctx: Context) -> Gl {
        ctx.get_error();
        Gl { ctx }
    }
}
