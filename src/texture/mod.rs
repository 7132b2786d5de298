//! Textures (§3.8): objects and their images, completeness, sampling, cube maps.
//!
//! ```text
//!  glTexImage* ─► unpack.rs (client pixels, any format/type, unpack state) ─► Level (RGBA8)
//!  object.rs: TextureTable (names, default objects), TextureObject (params, levels, faces),
//!             completeness (§3.8.10) ─► sample::Sampler (built at validate time)
//!  fragment stage: (s, t, r)/q and derivatives per pixel ─► Sampler::sample ─► texenv
//! ```
//!
//! ## Storage
//! Every image is stored as RGBA8 texels (`u32`, R in the low byte, as the framebuffer),
//! already converted to RGBA by the base-format rule of Table 3.20 (ALPHA → (0,0,0,A),
//! LUMINANCE → (L,L,L,1), LUMINANCE_ALPHA → (L,L,L,A), INTENSITY → (I,I,I,I), RGB →
//! (R,G,B,1)); the texture environment still sees the base format, which decides which
//! components it uses. Internal formats with more than 8 bits per component are stored
//! with 8 (§3.8.1 lets an implementation choose the resolution; GetTexLevelParameter reports
//! the sizes actually kept).
//!
//! sRGB levels (Table 3.17) keep their encoded texels; samplers read decoded copies cached
//! per level in the object (srgb.rs).
//!
//! Levels are `Arc<Level>`: a Sampler holds the levels it samples, so a draw still waiting in
//! the deferred queue keeps the images it was issued with; glTexSubImage uses
//! `Arc::make_mut` (copy only when such a draw exists), glTexImage replaces the Arc.

pub mod cube;
pub mod format;
pub mod mipmap;
pub mod object;
pub mod sample;
pub mod srgb;
pub mod units;
pub mod unpack;

use std::sync::Arc;

/// The kind of a texture object (its binding point). Proxy targets are handled by the API.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Target {
    T1D,
    T2D,
    Cube,
}

impl Target {
    pub const ALL: [Target; 3] = [Target::T1D, Target::T2D, Target::Cube];
    /// Index into per-unit binding arrays.
    pub fn index(self) -> usize {
        self as usize
    }
    /// Number of faces (6 for cube maps).
    pub fn faces(self) -> usize {
        if self == Target::Cube {
            6
        } else {
            1
        }
    }
}

/// Base internal format (Table 3.15), which the texture environment looks at.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BaseFormat {
    Alpha,
    Luminance,
    LuminanceAlpha,
    Intensity,
    Rgb,
    Rgba,
    /// DEPTH_COMPONENT (§3.8.1): texels hold depth values of [`Level::depth_bits`] bits, not
    /// colours; the sampler turns them into LUMINANCE, INTENSITY or ALPHA texels
    /// (DEPTH_TEXTURE_MODE, after the comparison of §3.8.14), so the texture environment
    /// never sees this format.
    Depth,
}

impl BaseFormat {
    pub fn is_depth(self) -> bool {
        self == BaseFormat::Depth
    }
}

/// DEPTH_TEXTURE_MODE (§3.8.14): the base format a depth texture's result r takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum DepthMode {
    Luminance,
    Intensity,
    Alpha,
}

impl DepthMode {
    pub fn from_gl(e: u32) -> Option<DepthMode> {
        Some(match e {
            crate::gl_enums::LUMINANCE => DepthMode::Luminance,
            crate::gl_enums::INTENSITY => DepthMode::Intensity,
            crate::gl_enums::ALPHA => DepthMode::Alpha,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            DepthMode::Luminance => crate::gl_enums::LUMINANCE,
            DepthMode::Intensity => crate::gl_enums::INTENSITY,
            DepthMode::Alpha => crate::gl_enums::ALPHA,
        }
    }
    /// The base format the texture environment sees.
    pub fn base(self) -> BaseFormat {
        match self {
            DepthMode::Luminance => BaseFormat::Luminance,
            DepthMode::Intensity => BaseFormat::Intensity,
            DepthMode::Alpha => BaseFormat::Alpha,
        }
    }
}

/// The depth-texture parameters of a texture object (ARB_shadow, GL 1.4 §3.8.4, Table
/// 6.20): DEPTH_TEXTURE_MODE, TEXTURE_COMPARE_MODE (`compare`: COMPARE_R_TO_TEXTURE) and
/// TEXTURE_COMPARE_FUNC.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct DepthParams {
    pub mode: DepthMode,
    pub compare: bool,
    pub func: crate::state::fragment::CompareFunc,
}

impl Default for DepthParams {
    fn default() -> Self {
        DepthParams { mode: DepthMode::Luminance, compare: false, func: crate::state::fragment::CompareFunc::Lequal }
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Wrap {
    Repeat,
    Clamp,
    ClampToEdge,
    ClampToBorder,
    MirroredRepeat,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Filter {
    Nearest,
    Linear,
    NearestMipmapNearest,
    LinearMipmapNearest,
    NearestMipmapLinear,
    LinearMipmapLinear,
}

impl Filter {
    pub fn is_mipmap(self) -> bool {
        !matches!(self, Filter::Nearest | Filter::Linear)
    }
}

/// Texture object parameters (Table 6.24 / §3.8.4), GL initial values by `Default`.
#[derive(Clone, Debug, PartialEq)]
pub struct Params {
    pub min_filter: Filter,
    pub mag_filter: Filter,
    /// S, T, R.
    pub wrap: [Wrap; 3],
    /// Clamped to [0, 1] when specified.
    pub border_color: [f32; 4],
    pub priority: f32,
    pub min_lod: f32,
    pub max_lod: f32,
    pub base_level: u32,
    pub max_level: u32,
    pub lod_bias: f32,
    pub generate_mipmap: bool,
    pub depth: DepthParams,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            min_filter: Filter::NearestMipmapLinear,
            mag_filter: Filter::Linear,
            wrap: [Wrap::Repeat; 3],
            border_color: [0.0; 4],
            priority: 1.0,
            min_lod: -1000.0,
            max_lod: 1000.0,
            base_level: 0,
            max_level: 1000,
            lod_bias: 0.0,
            generate_mipmap: false,
            depth: DepthParams::default(),
        }
    }
}

/// One mipmap level of one face.
#[derive(Clone, Debug, PartialEq)]
pub struct Level {
    /// Width and height as specified, borders included (GL's TEXTURE_WIDTH/HEIGHT).
    /// 1D textures have height 1 (+ 0 border rows).
    pub width: u32,
    pub height: u32,
    /// 0 or 1.
    pub border: u32,
    /// The internalformat argument as given (GL's TEXTURE_INTERNAL_FORMAT).
    pub internal_format: i32,
    pub base: BaseFormat,
    /// `width × height` RGBA8 texels (border included), row-major, row 0 at t = 0.
    /// For 1D textures with a border the one row holds the border texels at both ends.
    /// A depth level (`BaseFormat::Depth`) holds unsigned integers of `depth_bits()` bits
    /// instead (the framebuffer's depth representation); a DEPTH_STENCIL level the 24-bit
    /// depth in the low bits and the stencil index in the top 8 ([`DS_DEPTH_MASK`]).
    pub texels: Vec<u32>,
}

/// The depth bits of a DEPTH_STENCIL texel (its stencil index is `texel >> 24`).
pub const DS_DEPTH_MASK: u32 = 0x00FF_FFFF;

/// A DEPTH_STENCIL / DEPTH24_STENCIL8 internal format (texels carry stencil too).
pub fn has_stencil_of(internal_format: i32) -> bool {
    matches!(internal_format as u32, crate::gl_enums::DEPTH_STENCIL | crate::gl_enums::DEPTH24_STENCIL8)
}

/// The stored bits of a depth internal format: 16 for DEPTH_COMPONENT16, 32 for
/// DEPTH_COMPONENT32, 24 otherwise (DEPTH_COMPONENT, DEPTH_COMPONENT24, DEPTH_STENCIL,
/// DEPTH24_STENCIL8; as llvmpipe).
pub fn depth_bits_of(internal_format: i32) -> u32 {
    match internal_format as u32 {
        crate::gl_enums::DEPTH_COMPONENT16 => 16,
        crate::gl_enums::DEPTH_COMPONENT32 => 32,
        _ => 24,
    }
}

/// The largest stored value of `bits`-bit depth (1.0).
pub fn depth_max(bits: u32) -> u32 {
    if bits >= 32 {
        u32::MAX
    } else {
        (1u32 << bits) - 1
    }
}

impl Level {
    /// Bits per depth texel (0 for colour levels).
    pub fn depth_bits(&self) -> u32 {
        if self.base.is_depth() {
            depth_bits_of(self.internal_format)
        } else {
            0
        }
    }

    /// A DEPTH_STENCIL level: 8 stencil bits in the top of each texel.
    pub fn has_stencil(&self) -> bool {
        self.base.is_depth() && has_stencil_of(self.internal_format)
    }

    /// The mask of a texel's depth bits (all of it but a DEPTH_STENCIL level's stencil).
    pub fn depth_mask(&self) -> u32 {
        if self.has_stencil() {
            DS_DEPTH_MASK
        } else {
            u32::MAX
        }
    }

    /// Width without borders (w_t of §3.8.7).
    pub fn inner_width(&self) -> u32 {
        self.width.saturating_sub(2 * self.border)
    }
    /// Height without borders (1 for 1D textures).
    pub fn inner_height(&self) -> u32 {
        if self.height <= 1 {
            1
        } else {
            self.height.saturating_sub(2 * self.border)
        }
    }
}

/// Levels shared between an object and the samplers built from it.
pub type LevelRef = Arc<Level>;
