//! GL state, one struct per glPushAttrib group (§6.2, Tables 6.3–6.45).
//!
//! Each group is `Clone` so glPushAttrib can save it whole, and `Default` gives the GL
//! initial values. Each group answers its own queries through a `get(pname)` method;
//! `crate::api::get` asks them in turn. Values derived from state (inverse matrices,
//! the chosen fragment path, …) are not here: they live in `crate::derived`.

pub mod buffers;
pub mod current;
pub mod dirty;
pub mod enable;
pub mod fragment;
pub mod framebuffers;
pub mod get;
pub mod hint;
pub mod lighting;
pub mod polygon;
pub mod texenv;
pub mod texgen;
pub mod texunit;
pub mod transform;
pub mod viewport;

pub use enable::{Enables, MAX_CLIP_PLANES, MAX_LIGHTS, MAX_TEXTURE_UNITS};
pub use get::Got;

/// All server-side state that glPushAttrib can save.
#[derive(Clone, Debug, Default)]
pub struct State {
    /// GL_ENABLE_BIT.
    pub enables: Enables,
    /// GL_CURRENT_BIT.
    pub current: current::CurrentState,
    /// GL_TRANSFORM_BIT (matrix mode, clip planes; NORMALIZE/RESCALE_NORMAL are in `enables`).
    pub transform: transform::TransformState,
    /// GL_VIEWPORT_BIT.
    pub viewport: viewport::ViewportState,
    /// GL_LIGHTING_BIT.
    pub lighting: lighting::LightingState,
    /// GL_POINT_BIT.
    pub point: polygon::PointState,
    /// GL_LINE_BIT.
    pub line: polygon::LineState,
    /// GL_POLYGON_BIT.
    pub polygon: polygon::PolygonState,
    /// GL_DEPTH_BUFFER_BIT.
    pub depth: fragment::DepthState,
    /// GL_STENCIL_BUFFER_BIT.
    pub stencil: fragment::StencilState,
    /// GL_COLOR_BUFFER_BIT.
    pub color: fragment::ColorBufferState,
    /// GL_FOG_BIT.
    pub fog: fragment::FogState,
    /// GL_SCISSOR_BIT.
    pub scissor: fragment::ScissorState,
    /// GL_HINT_BIT.
    pub hint: hint::HintState,
    /// GL_ACCUM_BUFFER_BIT: the accumulation clear value.
    pub accum_clear: [f32; 4],
    /// GL_LIST_BIT.
    pub list_base: u32,
    /// GL_TEXTURE_BIT: the active unit (glActiveTexture) and every unit's bindings,
    /// environment and texgen.
    pub active_texture: usize,
    pub texunits: [texunit::TexUnitState; MAX_TEXTURE_UNITS],
}

/// Client state (glPushClientAttrib): pixel store and vertex arrays.
#[derive(Clone, Debug, Default)]
pub struct ClientState {
    /// GL_CLIENT_PIXEL_STORE_BIT.
    pub pixel: fragment::PixelStoreState,
    /// GL_CLIENT_VERTEX_ARRAY_BIT.
    pub arrays: crate::vertex::arrays::ArrayState,
}
