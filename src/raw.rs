//! What the C ABI (`capi/osmesa`) adapts to besides [`crate::Cmd`] and the raw
//! [`crate::Context`] methods: the parameter-count rules of the `…v` calls, the unpacked
//! forms of commands with client data, and the types those methods take and return.

pub use crate::api::arrays::{IndexType, Indices};
pub use crate::api::draw_buffers::MAX_DRAW_BUFFERS;
pub use crate::api::misc::MAX_VIEWPORT;
pub use crate::api::texture::CopyTex;
pub use crate::framebuffer::{ClientColor, ClientFormat};
pub use crate::vertex::arrays::{ArrayKind, ArraySlices};

/// How many values each `…v` call reads for a parameter (a GL rule, kept in the core).
pub mod params {
    pub use crate::api::params::*;
}

/// GL's conversions of integer arguments to floats (Table 2.9).
pub mod convert {
    pub use crate::convert::*;
}
