//! GL semantics: validation, GL errors and state changes, one file per GL area.
//! Rendering work lives elsewhere (tnl/, raster/, fragment/).

pub mod arrays;
pub mod attrib;
pub mod buffers;
pub mod enable;
pub mod fragment;
pub mod fbo_target;
pub mod framebuffers;
pub mod renderbuffers;
pub mod blit;
pub mod draw_buffers;
pub mod get;
pub mod lighting;
pub mod matrix;
pub mod misc;
pub mod params;
pub mod pixels;
pub mod polygon;
pub mod query;
pub mod raster_pos;
pub mod select;
pub mod texture;
pub mod texenv;
pub mod texgen;
