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
//! ```
//!
//! The safe entry point is [`Context`]; the C ABI in `capi/osmesa` only adapts to it.

pub mod api;
pub mod command;
pub mod context;
pub mod convert;
pub mod derived;
pub mod draw;
pub mod error;
pub mod fragment;
pub mod framebuffer;
#[allow(clippy::all)]
pub mod gl_enums;
pub mod matrix;
pub mod raster;
pub mod state;
pub mod tnl;
pub mod vertex;

pub use command::{Cmd, P4};
pub use context::{Context, ContextConfig};
pub use error::GlError;
