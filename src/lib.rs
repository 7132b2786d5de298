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
//! The safe entry point is [`Context`]; the C ABI in `capi/osmesa` only adapts to it.
//! Every listable GL command is a [`Cmd`] given to [`Context::submit`] (so immediate mode and
//! display lists share one path); queries and client-side calls are methods.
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

pub mod accum;
pub mod color_store;
pub mod api;
pub mod command;
pub mod context;
pub mod convert;
pub mod derived;
pub mod draw;
pub mod envmap;
pub mod error;
pub mod fragment;
pub mod framebuffer;
#[allow(clippy::all)]
pub mod gl_enums;
pub mod matrix;
pub mod query;
pub mod raster;
pub mod simd;
pub mod state;
pub mod texture;
pub mod tnl;
pub mod typed;
pub mod vertex;

pub use command::{Cmd, P4};
pub use context::{Context, ContextConfig};
pub use error::{ErrorCode, GlError};
pub use typed::Gl;
/// The raw GL enums (`gl::TRIANGLES` …) the raw [`Context`] and [`Cmd`] take.
pub use gl_enums as gl;
