//! Fragment-operation state groups (§4.1–4.3, Tables 6.18–6.21, 6.17 fog, 6.30 pixel store):
//! GL_DEPTH_BUFFER_BIT, GL_STENCIL_BUFFER_BIT, GL_COLOR_BUFFER_BIT, GL_FOG_BIT,
//! GL_SCISSOR_BIT and the client pixel-store group.
//!
//! GLenums are converted to the typed enums below once, by `crate::api::fragment`; the
//! fragment pipeline (`crate::fragment`) only sees typed values.

use super::Got;
use crate::gl_enums as gl;

/// Comparison functions of the alpha, stencil and depth tests (§4.1.4–4.1.6).
/// The discriminants are the GLenum minus GL_NEVER, in GL order.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum CompareFunc {
    Never = 0,
    Less = 1,
    Equal = 2,
    Lequal = 3,
    Greater = 4,
    Notequal = 5,
    Gequal = 6,
    Always = 7,
}

/// glDepthFunc's functions.
pub type DepthFunc = CompareFunc;

impl CompareFunc {
    pub const ALL: [CompareFunc; 8] = [
        CompareFunc::Never,
        CompareFunc::Less,
        CompareFunc::Equal,
        CompareFunc::Lequal,
        CompareFunc::Greater,
        CompareFunc::Notequal,
        CompareFunc::Gequal,
        CompareFunc::Always,
    ];
    pub fn from_gl(e: u32) -> Option<CompareFunc> {
        let i = e.wrapping_sub(gl::NEVER);
        CompareFunc::ALL.get(i as usize).copied()
    }
    pub fn to_gl(self) -> u32 {
        gl::NEVER + self as u32
    }
    /// From the discriminant (const-generic parameters carry it as a u8).
    #[inline(always)]
    pub const fn from_u8(v: u8) -> CompareFunc {
        match v {
            0 => CompareFunc::Never,
            1 => CompareFunc::Less,
            2 => CompareFunc::Equal,
            3 => CompareFunc::Lequal,
            4 => CompareFunc::Greater,
            5 => CompareFunc::Notequal,
            6 => CompareFunc::Gequal,
            _ => CompareFunc::Always,
        }
    }
    /// `incoming FUNC stored`: the test passes when this is true.
    #[inline(always)]
    pub fn test<T: PartialOrd>(self, incoming: T, stored: T) -> bool {
        match self {
            CompareFunc::Never => false,
            CompareFunc::Less => incoming < stored,
            CompareFunc::Equal => incoming == stored,
            CompareFunc::Lequal => incoming <= stored,
            CompareFunc::Greater => incoming > stored,
            CompareFunc::Notequal => incoming != stored,
            CompareFunc::Gequal => incoming >= stored,
            CompareFunc::Always => true,
        }
    }
}

/// glStencilOp actions (§4.1.5, EXT_stencil_wrap).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StencilOp {
    Keep,
    Zero,
    Replace,
    Incr,
    Decr,
    Invert,
    IncrWrap,
    DecrWrap,
}

impl StencilOp {
    pub fn from_gl(e: u32) -> Option<StencilOp> {
        Some(match e {
            gl::KEEP => StencilOp::Keep,
            gl::ZERO => StencilOp::Zero,
            gl::REPLACE => StencilOp::Replace,
            gl::INCR => StencilOp::Incr,
            gl::DECR => StencilOp::Decr,
            gl::INVERT => StencilOp::Invert,
            gl::INCR_WRAP => StencilOp::IncrWrap,
            gl::DECR_WRAP => StencilOp::DecrWrap,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            StencilOp::Keep => gl::KEEP,
            StencilOp::Zero => gl::ZERO,
            StencilOp::Replace => gl::REPLACE,
            StencilOp::Incr => gl::INCR,
            StencilOp::Decr => gl::DECR,
            StencilOp::Invert => gl::INVERT,
            StencilOp::IncrWrap => gl::INCR_WRAP,
            StencilOp::DecrWrap => gl::DECR_WRAP,
        }
    }
}

/// Blend factors (§4.1.8, Table 4.2), EXT_blend_color's constant factors included.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum BlendFactor {
    Zero,
    One,
    SrcColor,
    OneMinusSrcColor,
    DstColor,
    OneMinusDstColor,
    SrcAlpha,
    OneMinusSrcAlpha,
    DstAlpha,
    OneMinusDstAlpha,
    ConstantColor,
    OneMinusConstantColor,
    ConstantAlpha,
    OneMinusConstantAlpha,
    SrcAlphaSaturate,
}

impl BlendFactor {
    pub fn from_gl(e: u32) -> Option<BlendFactor> {
        use BlendFactor::*;
        Some(match e {
            gl::ZERO => Zero,
            gl::ONE => One,
            gl::SRC_COLOR => SrcColor,
            gl::ONE_MINUS_SRC_COLOR => OneMinusSrcColor,
            gl::DST_COLOR => DstColor,
            gl::ONE_MINUS_DST_COLOR => OneMinusDstColor,
            gl::SRC_ALPHA => SrcAlpha,
            gl::ONE_MINUS_SRC_ALPHA => OneMinusSrcAlpha,
            gl::DST_ALPHA => DstAlpha,
            gl::ONE_MINUS_DST_ALPHA => OneMinusDstAlpha,
            gl::CONSTANT_COLOR => ConstantColor,
            gl::ONE_MINUS_CONSTANT_COLOR => OneMinusConstantColor,
            gl::CONSTANT_ALPHA => ConstantAlpha,
            gl::ONE_MINUS_CONSTANT_ALPHA => OneMinusConstantAlpha,
            gl::SRC_ALPHA_SATURATE => SrcAlphaSaturate,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        use BlendFactor::*;
        match self {
            Zero => gl::ZERO,
            One => gl::ONE,
            SrcColor => gl::SRC_COLOR,
            OneMinusSrcColor => gl::ONE_MINUS_SRC_COLOR,
            DstColor => gl::DST_COLOR,
            OneMinusDstColor => gl::ONE_MINUS_DST_COLOR,
            SrcAlpha => gl::SRC_ALPHA,
            OneMinusSrcAlpha => gl::ONE_MINUS_SRC_ALPHA,
            DstAlpha => gl::DST_ALPHA,
            OneMinusDstAlpha => gl::ONE_MINUS_DST_ALPHA,
            ConstantColor => gl::CONSTANT_COLOR,
            OneMinusConstantColor => gl::ONE_MINUS_CONSTANT_COLOR,
            ConstantAlpha => gl::CONSTANT_ALPHA,
            OneMinusConstantAlpha => gl::ONE_MINUS_CONSTANT_ALPHA,
            SrcAlphaSaturate => gl::SRC_ALPHA_SATURATE,
        }
    }
}

/// The sixteen logical operations of §4.1.10 (Table 4.3). The GL enum's low four bits are
/// the operation's truth table: bit 0 is the result for (s, d) = (1, 1), bit 1 for (1, 0),
/// bit 2 for (0, 1), bit 3 for (0, 0) (CLEAR 0x1500 … SET 0x150F).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LogicOp(u8);

impl LogicOp {
    pub const COPY: LogicOp = LogicOp(3);

    pub fn from_gl(e: u32) -> Option<LogicOp> {
        (gl::CLEAR..=gl::SET).contains(&e).then(|| LogicOp((e - gl::CLEAR) as u8))
    }
    pub fn to_gl(self) -> u32 {
        gl::CLEAR + self.0 as u32
    }
    /// The four masks (all ones or zero) of the truth table: the result is
    /// `m[0] & s & d | m[1] & s & !d | m[2] & !s & d | m[3] & !s & !d`, bit for bit.
    pub fn masks(self) -> [u32; 4] {
        std::array::from_fn(|i| if self.0 >> i & 1 != 0 { u32::MAX } else { 0 })
    }
}

/// Blend equations (§4.1.8; EXT_blend_subtract, EXT_blend_minmax).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BlendEquation {
    Add,
    Subtract,
    ReverseSubtract,
    Min,
    Max,
}

impl BlendEquation {
    pub fn from_gl(e: u32) -> Option<BlendEquation> {
        Some(match e {
            gl::FUNC_ADD => BlendEquation::Add,
            gl::FUNC_SUBTRACT => BlendEquation::Subtract,
            gl::FUNC_REVERSE_SUBTRACT => BlendEquation::ReverseSubtract,
            gl::MIN => BlendEquation::Min,
            gl::MAX => BlendEquation::Max,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            BlendEquation::Add => gl::FUNC_ADD,
            BlendEquation::Subtract => gl::FUNC_SUBTRACT,
            BlendEquation::ReverseSubtract => gl::FUNC_REVERSE_SUBTRACT,
            BlendEquation::Min => gl::MIN,
            BlendEquation::Max => gl::MAX,
        }
    }
}

/// Fog equations (§3.11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u8)]
pub enum FogMode {
    Linear = 0,
    Exp = 1,
    Exp2 = 2,
}

impl FogMode {
    pub fn from_gl(e: u32) -> Option<FogMode> {
        Some(match e {
            gl::LINEAR => FogMode::Linear,
            gl::EXP => FogMode::Exp,
            gl::EXP2 => FogMode::Exp2,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            FogMode::Linear => gl::LINEAR,
            FogMode::Exp => gl::EXP,
            FogMode::Exp2 => gl::EXP2,
        }
    }
    #[inline(always)]
    pub const fn from_u8(v: u8) -> FogMode {
        match v {
            0 => FogMode::Linear,
            1 => FogMode::Exp,
            _ => FogMode::Exp2,
        }
    }
}

/// Where the fog coordinate comes from (GL_FOG_COORD_SRC, §3.11).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FogCoordSrc {
    FragmentDepth,
    FogCoord,
}

/// GL_DEPTH_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct DepthState {
    pub func: DepthFunc,
    pub write: bool,
    /// glClearDepth, clamped to [0, 1].
    pub clear: f64,
}

impl Default for DepthState {
    fn default() -> Self {
        DepthState { func: CompareFunc::Less, write: true, clear: 1.0 }
    }
}

impl DepthState {
    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::DEPTH_FUNC => Got::enum_(self.func.to_gl()),
            gl::DEPTH_WRITEMASK => Got::bool(self.write),
            gl::DEPTH_CLEAR_VALUE => Got::float(self.clear as f32),
            _ => return None,
        })
    }
}

/// The stencil state of one face.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct StencilFace {
    pub func: CompareFunc,
    /// Reference value, clamped to [0, 2^s − 1] when set (§4.1.5).
    pub reference: i32,
    pub value_mask: u32,
    pub write_mask: u32,
    pub sfail: StencilOp,
    pub dpfail: StencilOp,
    pub dppass: StencilOp,
}

impl Default for StencilFace {
    fn default() -> Self {
        StencilFace {
            func: CompareFunc::Always,
            reference: 0,
            value_mask: !0,
            write_mask: !0,
            sfail: StencilOp::Keep,
            dpfail: StencilOp::Keep,
            dppass: StencilOp::Keep,
        }
    }
}

/// GL_STENCIL_BUFFER_BIT. Back-facing polygons use `back` (GL 2.0 two-sided stencil).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StencilState {
    pub front: StencilFace,
    pub back: StencilFace,
    /// glClearStencil, as given (masked to the buffer's bits when used).
    pub clear: i32,
}

impl StencilState {
    pub fn get(&self, pname: u32) -> Option<Got> {
        let (f, b) = (&self.front, &self.back);
        // Masks are GLuint in GL but Mesa returns them as GLint (all ones → −1).
        let m = |v: u32| Got::int(v as i32 as i64);
        Some(match pname {
            gl::STENCIL_FUNC => Got::enum_(f.func.to_gl()),
            gl::STENCIL_REF => Got::int(f.reference as i64),
            gl::STENCIL_VALUE_MASK => m(f.value_mask),
            gl::STENCIL_WRITEMASK => m(f.write_mask),
            gl::STENCIL_FAIL => Got::enum_(f.sfail.to_gl()),
            gl::STENCIL_PASS_DEPTH_FAIL => Got::enum_(f.dpfail.to_gl()),
            gl::STENCIL_PASS_DEPTH_PASS => Got::enum_(f.dppass.to_gl()),
            gl::STENCIL_BACK_FUNC => Got::enum_(b.func.to_gl()),
            gl::STENCIL_BACK_REF => Got::int(b.reference as i64),
            gl::STENCIL_BACK_VALUE_MASK => m(b.value_mask),
            gl::STENCIL_BACK_WRITEMASK => m(b.write_mask),
            gl::STENCIL_BACK_FAIL => Got::enum_(b.sfail.to_gl()),
            gl::STENCIL_BACK_PASS_DEPTH_FAIL => Got::enum_(b.dpfail.to_gl()),
            gl::STENCIL_BACK_PASS_DEPTH_PASS => Got::enum_(b.dppass.to_gl()),
            gl::STENCIL_CLEAR_VALUE => Got::int(self.clear as i64),
            _ => return None,
        })
    }
}

/// GL_COLOR_BUFFER_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct ColorBufferState {
    pub alpha_func: CompareFunc,
    /// Clamped to [0, 1].
    pub alpha_ref: f32,
    pub src_rgb: BlendFactor,
    pub dst_rgb: BlendFactor,
    pub src_alpha: BlendFactor,
    pub dst_alpha: BlendFactor,
    pub eq_rgb: BlendEquation,
    pub eq_alpha: BlendEquation,
    /// Clamped to [0, 1].
    pub blend_color: [f32; 4],
    /// LOGIC_OP_MODE (§4.1.10).
    pub logic_op: LogicOp,
    /// INDEX_CLEAR_VALUE and INDEX_WRITEMASK: colour-index state, kept for queries and the
    /// attribute stack (an RGBA context neither clears nor masks with them).
    pub clear_index: f32,
    pub index_mask: u32,
    pub color_mask: [bool; 4],
    /// Clamped to [0, 1].
    pub clear_color: [f32; 4],
    /// The clear colour as given, unclamped: what a float colour buffer is cleared to
    /// (ARB_color_buffer_float with CLAMP_FRAGMENT_COLOR = FIXED_ONLY, as Mesa; glGet reads
    /// the clamped value, GL 2.1 Table 6.21).
    pub clear_color_unclamped: [f32; 4],
    /// GL_NONE or GL_FRONT(_LEFT / _AND_BACK, LEFT): the only buffer OSMesa has.
    pub draw_buffer: u32,
    pub read_buffer: u32,
}

impl Default for ColorBufferState {
    fn default() -> Self {
        ColorBufferState {
            alpha_func: CompareFunc::Always,
            alpha_ref: 0.0,
            src_rgb: BlendFactor::One,
            dst_rgb: BlendFactor::Zero,
            src_alpha: BlendFactor::One,
            dst_alpha: BlendFactor::Zero,
            eq_rgb: BlendEquation::Add,
            eq_alpha: BlendEquation::Add,
            blend_color: [0.0; 4],
            logic_op: LogicOp::COPY,
            clear_index: 0.0,
            index_mask: u32::MAX,
            color_mask: [true; 4],
            clear_color: [0.0; 4],
            clear_color_unclamped: [0.0; 4],
            // A single-buffered context: the initial draw and read buffer is FRONT.
            draw_buffer: gl::FRONT,
            read_buffer: gl::FRONT,
        }
    }
}

impl ColorBufferState {
    pub fn set_draw_buffer(&mut self, b: u32) {
        self.draw_buffer = b;
    }
    pub fn set_read_buffer(&mut self, b: u32) {
        self.read_buffer = b;
    }
    /// Whether colour writes reach a buffer at all (DrawBuffer(NONE) writes none).
    pub fn draws(&self) -> bool {
        self.draw_buffer != gl::NONE
    }
    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::ALPHA_TEST_FUNC => Got::enum_(self.alpha_func.to_gl()),
            gl::ALPHA_TEST_REF => Got::color(&[self.alpha_ref]),
            gl::BLEND_SRC_RGB => Got::enum_(self.src_rgb.to_gl()), // = BLEND_SRC
            gl::BLEND_DST_RGB => Got::enum_(self.dst_rgb.to_gl()), // = BLEND_DST
            gl::BLEND_SRC => Got::enum_(self.src_rgb.to_gl()),
            gl::BLEND_DST => Got::enum_(self.dst_rgb.to_gl()),
            gl::BLEND_SRC_ALPHA => Got::enum_(self.src_alpha.to_gl()),
            gl::BLEND_DST_ALPHA => Got::enum_(self.dst_alpha.to_gl()),
            gl::BLEND_EQUATION_RGB => Got::enum_(self.eq_rgb.to_gl()), // = BLEND_EQUATION
            gl::BLEND_EQUATION_ALPHA => Got::enum_(self.eq_alpha.to_gl()),
            gl::BLEND_COLOR => Got::color(&self.blend_color),
            gl::COLOR_WRITEMASK => Got::bools(&self.color_mask),
            gl::COLOR_CLEAR_VALUE => Got::color(&self.clear_color),
            // DRAW_BUFFER is DRAW_BUFFER0 (GL 2.0 Table 6.21; MAX_DRAW_BUFFERS 1, api::draw_buffers).
            gl::DRAW_BUFFER | gl::DRAW_BUFFER0 => Got::enum_(self.draw_buffer),
            gl::READ_BUFFER => Got::enum_(self.read_buffer),
            gl::LOGIC_OP_MODE => Got::enum_(self.logic_op.to_gl()),
            gl::INDEX_CLEAR_VALUE => Got::float(self.clear_index),
            // A GLint, as Mesa answers (~0 reads as −1 through every glGet).
            gl::INDEX_WRITEMASK => Got::int(self.index_mask as i32 as i64),
            _ => return None,
        })
    }
}

/// GL_FOG_BIT.
#[derive(Clone, Debug, PartialEq)]
pub struct FogState {
    pub mode: FogMode,
    pub density: f32,
    pub start: f32,
    pub end: f32,
    /// Colour-index fog; stored for queries only.
    pub index: f32,
    /// Clamped to [0, 1].
    pub color: [f32; 4],
    pub coord_src: FogCoordSrc,
}

impl Default for FogState {
    fn default() -> Self {
        FogState {
            mode: FogMode::Exp,
            density: 1.0,
            start: 0.0,
            end: 1.0,
            index: 0.0,
            color: [0.0; 4],
            coord_src: FogCoordSrc::FragmentDepth,
        }
    }
}

impl FogState {
    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::FOG_MODE => Got::enum_(self.mode.to_gl()),
            gl::FOG_DENSITY => Got::float(self.density),
            gl::FOG_START => Got::float(self.start),
            gl::FOG_END => Got::float(self.end),
            gl::FOG_INDEX => Got::float(self.index),
            gl::FOG_COLOR => Got::color(&self.color),
            gl::FOG_COORD_SRC => Got::enum_(match self.coord_src {
                FogCoordSrc::FragmentDepth => gl::FRAGMENT_DEPTH,
                FogCoordSrc::FogCoord => gl::FOG_COORD,
            }),
            _ => return None,
        })
    }
}

/// GL_SCISSOR_BIT: the box (the enable is in `Enables`).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct ScissorState {
    pub x: i32,
    pub y: i32,
    pub w: i32,
    pub h: i32,
}

impl ScissorState {
    pub fn set_box(&mut self, x: i32, y: i32, w: i32, h: i32) {
        *self = ScissorState { x, y, w, h };
    }
    /// The box as a clip rectangle (x0, y0, x1, y1), saturating at the i32 range.
    pub fn rect(&self) -> crate::raster::ClipRect {
        crate::raster::ClipRect {
            x0: self.x,
            y0: self.y,
            x1: self.x.saturating_add(self.w.max(0)),
            y1: self.y.saturating_add(self.h.max(0)),
        }
    }
    pub fn get(&self, pname: u32) -> Option<Got> {
        match pname {
            gl::SCISSOR_BOX => {
                Some(Got::ints(&[self.x as i64, self.y as i64, self.w as i64, self.h as i64]))
            }
            _ => None,
        }
    }
}

/// One direction of glPixelStore (§3.6.1, §4.3.2; Table 3.1 and 4.5).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelStoreModes {
    pub swap_bytes: bool,
    pub lsb_first: bool,
    pub row_length: i32,
    pub image_height: i32,
    pub skip_rows: i32,
    pub skip_pixels: i32,
    pub skip_images: i32,
    /// 1, 2, 4 or 8.
    pub alignment: i32,
}

impl Default for PixelStoreModes {
    fn default() -> Self {
        PixelStoreModes {
            swap_bytes: false,
            lsb_first: false,
            row_length: 0,
            image_height: 0,
            skip_rows: 0,
            skip_pixels: 0,
            skip_images: 0,
            alignment: 4,
        }
    }
}

/// Which glPixelStore parameter a pname names.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelStoreParam {
    SwapBytes,
    LsbFirst,
    RowLength,
    ImageHeight,
    SkipRows,
    SkipPixels,
    SkipImages,
    Alignment,
}

/// GL_CLIENT_PIXEL_STORE_BIT: pack (glReadPixels) and unpack (glTexImage, glDrawPixels) modes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct PixelStoreState {
    pub pack: PixelStoreModes,
    pub unpack: PixelStoreModes,
    /// PIXEL_PACK_BUFFER_BINDING (GL 2.1 Table 6.17, pixel-store group).
    pub pack_buffer: u32,
    /// PIXEL_UNPACK_BUFFER_BINDING (GL 2.1 Table 6.17, pixel-store group).
    pub unpack_buffer: u32,
}

impl PixelStoreState {
    /// (pack?, parameter) for a glPixelStore pname.
    pub fn param(pname: u32) -> Option<(bool, PixelStoreParam)> {
        use PixelStoreParam::*;
        Some(match pname {
            gl::PACK_SWAP_BYTES => (true, SwapBytes),
            gl::PACK_LSB_FIRST => (true, LsbFirst),
            gl::PACK_ROW_LENGTH => (true, RowLength),
            gl::PACK_IMAGE_HEIGHT => (true, ImageHeight),
            gl::PACK_SKIP_ROWS => (true, SkipRows),
            gl::PACK_SKIP_PIXELS => (true, SkipPixels),
            gl::PACK_SKIP_IMAGES => (true, SkipImages),
            gl::PACK_ALIGNMENT => (true, Alignment),
            gl::UNPACK_SWAP_BYTES => (false, SwapBytes),
            gl::UNPACK_LSB_FIRST => (false, LsbFirst),
            gl::UNPACK_ROW_LENGTH => (false, RowLength),
            gl::UNPACK_IMAGE_HEIGHT => (false, ImageHeight),
            gl::UNPACK_SKIP_ROWS => (false, SkipRows),
            gl::UNPACK_SKIP_PIXELS => (false, SkipPixels),
            gl::UNPACK_SKIP_IMAGES => (false, SkipImages),
            gl::UNPACK_ALIGNMENT => (false, Alignment),
            _ => return None,
        })
    }

    pub fn get(&self, pname: u32) -> Option<Got> {
        use PixelStoreParam::*;
        let (pack, p) = Self::param(pname)?;
        let m = if pack { &self.pack } else { &self.unpack };
        Some(match p {
            SwapBytes => Got::bool(m.swap_bytes),
            LsbFirst => Got::bool(m.lsb_first),
            RowLength => Got::int(m.row_length as i64),
            ImageHeight => Got::int(m.image_height as i64),
            SkipRows => Got::int(m.skip_rows as i64),
            SkipPixels => Got::int(m.skip_pixels as i64),
            SkipImages => Got::int(m.skip_images as i64),
            Alignment => Got::int(m.alignment as i64),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn compare_funcs_round_trip_and_test() {
        for f in CompareFunc::ALL {
            assert_eq!(CompareFunc::from_gl(f.to_gl()), Some(f));
            assert_eq!(CompareFunc::from_u8(f as u8), f);
        }
        assert_eq!(CompareFunc::from_gl(gl::NEVER - 1), None);
        assert_eq!(CompareFunc::from_gl(gl::ALWAYS + 1), None);
        assert!(CompareFunc::Less.test(1, 2) && !CompareFunc::Less.test(2, 2));
        assert!(CompareFunc::Gequal.test(2, 2) && !CompareFunc::Gequal.test(1, 2));
    }

    #[test]
    fn initial_values_answer_queries() {
        let d = DepthState::default();
        assert_eq!(d.get(gl::DEPTH_FUNC).unwrap().values(), &[gl::LESS as f64]);
        assert_eq!(d.get(gl::DEPTH_CLEAR_VALUE).unwrap().values(), &[1.0]);
        let s = StencilState::default();
        assert_eq!(s.get(gl::STENCIL_VALUE_MASK).unwrap().to_ints().next(), Some(-1));
        assert_eq!(s.get(gl::STENCIL_BACK_FUNC).unwrap().values(), &[gl::ALWAYS as f64]);
        let c = ColorBufferState::default();
        assert_eq!(c.get(gl::BLEND_DST).unwrap().values(), &[gl::ZERO as f64]);
        assert_eq!(c.get(gl::BLEND_EQUATION).unwrap().values(), &[gl::FUNC_ADD as f64]);
        assert_eq!(c.get(gl::COLOR_WRITEMASK).unwrap().n, 4);
        assert_eq!(c.get(gl::DRAW_BUFFER).unwrap().values(), &[gl::FRONT as f64]);
        let f = FogState::default();
        assert_eq!(f.get(gl::FOG_MODE).unwrap().values(), &[gl::EXP as f64]);
        assert_eq!(f.get(gl::FOG_COORD_SRC).unwrap().values(), &[gl::FRAGMENT_DEPTH as f64]);
        let p = PixelStoreState::default();
        assert_eq!(p.get(gl::PACK_ALIGNMENT).unwrap().values(), &[4.0]);
        assert_eq!(p.get(gl::UNPACK_ROW_LENGTH).unwrap().values(), &[0.0]);
        assert!(p.get(gl::DEPTH_FUNC).is_none());
    }
}
