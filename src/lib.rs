//! glemu — a legacy OpenGL 2.1 fixed-function pipeline rendering on the CPU.
//!
//! ```text
//!  gl* call ─► command table (command.rs) ─► api/ (validate, GL errors, state/)
//!                   │ display lists record the same commands (vertex/lists.rs)
//!  glBegin/glEnd, vertex arrays (vertex/) ─► batch of VertexIn
//!     ─► tnl/ per vertex: modelview, normals, lighting, projection, clip distances
//!     ─► draw.rs: primitive assembly, clipping (tnl/clip.rs), divide, viewport, facing, cull
//!     ─► raster/: triangles, lines, points → spans with plane equations
//!     ─► fragment/: the fragment path chosen when state changed (derived.rs):
//!        fog, scissor, alpha, stencil, depth, blend, colour mask → framebuffer.rs
//!  glRasterPos ─► api/raster_pos.rs: one vertex through tnl/, clip test, viewport
//!  glBitmap ─► raster/bitmap.rs: set bits at the raster position → spans → fragment/
//!  glAccum ─► accum.rs: the accumulation buffer's ops (float or Mesa-exact SNORM16)
//! ```
//!
//! ## The API
//! - [`Gl`] (with [`typed`]'s enums): typed calls returning `Result<_, GlError>`. Start here.
//! - [`Context`]: the raw API the C ABI adapts to, taking GL's `u32` enums ([`gl`]); every
//!   listable GL command is a [`Cmd`] given to [`Context::submit`] (so immediate mode and
//!   display lists share one path), queries and client-side calls are methods, and errors
//!   go to GL's error flag ([`Context::get_error`]). [`raw`] holds the forms it takes.
//! - [`envmap`]: environment-map tools (conversions, irradiance, prefiltering).
//!
//! A [`Context`] (and so a [`Gl`]) is `Send`, not `Sync`. The `image` feature adds
//! conversions to and from the `image` crate's buffers.
//!
//! ```
//! use glemu::gl_enums as gl;
//! use glemu::{Cmd, Context, ContextConfig};
//!
//! let mut ctx = Context::new(ContextConfig::default(), 64, 64);
//! ctx.submit(Cmd::ClearColor([0.0, 0.0, 0.0, 1.0]));
//! ctx.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT));
//! ctx.submit(Cmd::Ortho([0.0, 64.0, 0.0, 64.0, -1.0, 1.0])); // glOrtho
//! ctx.submit(Cmd::Color([1.0, 0.5, 0.0, 1.0]));              // glColor4f
//! ctx.submit(Cmd::Rect([8.0, 8.0, 56.0, 56.0]));             // glRectf
//! assert_eq!(ctx.get_error(), gl::NO_ERROR);
//! assert_eq!(ctx.framebuffer().pixel(32, 32), Some([255, 128, 0, 255]));
//! assert_eq!(ctx.framebuffer().pixel(2, 2), Some([0, 0, 0, 255]));
//! ```

// Every public item is documented; with `internals` the pipeline stages are public too,
// and are not an API to document.
#![cfg_attr(not(feature = "internals"), warn(missing_docs))]

pub mod envmap;
#[allow(clippy::all)]
pub mod gl_enums;
pub mod raw;
pub mod typed;

pub(crate) mod accum;
pub(crate) mod api;
pub(crate) mod color_store;
pub(crate) mod command;
pub(crate) mod context;
pub(crate) mod convert;
pub(crate) mod derived;
pub(crate) mod draw;
pub(crate) mod error;
pub(crate) mod fragment;
pub(crate) mod framebuffer;
pub(crate) mod matrix;
pub(crate) mod query;
pub(crate) mod raster;
pub(crate) mod select;
pub(crate) mod simd;
pub(crate) mod state;
pub(crate) mod texture;
pub(crate) mod tnl;
pub(crate) mod vertex;

pub use accum::AccumMode;
pub use command::{Cmd, P4};
pub use context::{Context, ContextConfig};
pub use error::{ErrorCode, GlError, GlResult};
pub use framebuffer::{ColorFormat, FbConfig, Framebuffer};
pub use typed::Gl;
/// The raw GL enums (`gl::TRIANGLES` …) the raw [`Context`] and [`Cmd`] take.
pub use gl_enums as gl;

/// Not part of the API: the pipeline's stages, reachable for glemu's own benches and
/// tests. Anything here may change in any release.
#[doc(hidden)]
#[cfg(feature = "internals")]
pub mod internals {
    pub mod accum {
        pub use crate::accum::*;
    }
    pub mod api {
        pub use crate::api::*;
    }
    pub mod color_store {
        pub use crate::color_store::*;
    }
    pub mod convert {
        pub use crate::convert::*;
    }
    pub mod fragment {
        pub use crate::fragment::*;
    }
    pub mod framebuffer {
        pub use crate::framebuffer::*;
    }
    pub mod matrix {
        pub use crate::matrix::*;
    }
    pub mod raster {
        pub use crate::raster::*;
    }
    pub mod simd {
        pub use crate::simd::*;
    }
    pub mod state {
        pub use crate::state::*;
    }
    pub mod texture {
        pub use crate::texture::*;
    }
    pub mod tnl {
        pub use crate::tnl::*;
    }
    pub mod vertex {
        pub use crate::vertex::*;
    }
}
