//! The gl* exports, one file per GL area. Listable commands become `Cmd`s submitted to the
//! core (`Context::submit`); queries and client-side calls are `Context` methods.

pub mod arrays;
pub mod fragment;
pub mod lighting;
pub mod lists;
pub mod pixels;
pub mod raster;
pub mod rasterpos;
pub mod state;
pub mod transform;
pub mod unsupported;
pub mod vertex;
