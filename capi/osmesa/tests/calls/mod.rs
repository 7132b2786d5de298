//! A table of GL calls with random arguments, decoded from bytes, and a harness that runs a
//! sequence of them on a fresh OSMesa context — shared by tests/proptest_calls.rs (bytes from
//! proptest, so cases shrink) and fuzz/fuzz_targets/gl_calls.rs (bytes from libFuzzer).
//!
//! Every pointer handed to GL honours GL's contract (that is the application's side, not what
//! is being tested): arrays point into [`Harness`] buffers large enough for any element index
//! below [`ELEMS`] at any size/type/stride the table can produce, draw counts and indices stay
//! below [`ELEMS`], and pixel buffers hold [`PIX`] bytes, more than any image the table can
//! describe needs under any pixel-store setting it can make. Everything else — enums,
//! sizes, orders, NaN/Inf/1e30 floats, singular matrices, unbalanced push/pop and
//! begin/end — is arbitrary, valid or not.
#![allow(dead_code)]

use glemu::gl_enums as gl;
use std::ffi::c_void;
use std::ptr::{null, null_mut};
use OSMesa::*;

/// Framebuffer size of a run.
pub const W: i32 = 16;
pub const H: i32 = 16;
/// Array elements (the largest index drawn is ELEMS - 1).
pub const ELEMS: usize = 64;
/// Bytes per array element: room for size 4 × GLdouble at a stride of up to 64.
const ELEM_BYTES: usize = 64;
/// Bytes of every pixel source/destination buffer. The table keeps images ≤ 20×20 texels,
/// rows ≤ 32 pixels long (GL_*_ROW_LENGTH), ≤ 4 skipped rows/pixels, ≤ 16 bytes a pixel,
/// alignment ≤ 8: (4 + 20) × (32 + 8) × 16 + 8 ≈ 15.4 KB, so 64 KB is ample.
pub const PIX: usize = 64 * 1024;

/// Reads argument bytes; past the end it yields zeros (so every input decodes).
pub struct Src<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Src<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Src { data, pos: 0 }
    }
    pub fn done(&self) -> bool {
        self.pos >= self.data.len()
    }
    pub fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    fn u32(&mut self) -> u32 {
        u32::from_le_bytes([self.u8(), self.u8(), self.u8(), self.u8()])
    }
    /// One entry of `table`.
    fn pick<T: Copy>(&mut self, table: &[T]) -> T {
        table[self.u8() as usize % table.len()]
    }
    /// An integer in lo..=hi.
    fn int(&mut self, lo: i32, hi: i32) -> i32 {
        lo + (self.u8() as i32 % (hi - lo + 1))
    }
    /// A float: mostly (23 in 32) ordinary values in [-4, 4), else NaN, ±Inf, ±1e30, ±0, a
    /// denormal, or any bit pattern.
    fn f(&mut self) -> f32 {
        match self.u8() % 32 {
            0 => f32::NAN,
            1 => f32::INFINITY,
            2 => f32::NEG_INFINITY,
            3 => 1e30,
            4 => -1e30,
            5 => 0.0,
            6 => -0.0,
            7 => 1e-40,
            8 => f32::from_bits(self.u32()),
            _ => (self.u8() as f32 - 128.0) / 32.0,
        }
    }
    fn f4(&mut self) -> [f32; 4] {
        [self.f(), self.f(), self.f(), self.f()]
    }
    /// A matrix: identity-ish, all zeros (singular), a rank-deficient one, or random entries.
    fn mat(&mut self) -> [f32; 16] {
        let mut m = [0.0; 16];
        match self.u8() % 4 {
            0 => {}
            1 => {
                m[0] = 1.0;
                m[5] = 1.0; // rows 2 and 3 zero: singular
            }
            2 => {
                for i in [0, 5, 10, 15] {
                    m[i] = self.f();
                }
            }
            _ => {
                for v in &mut m {
                    *v = self.f();
                }
            }
        }
        m
    }
}

mod tables;
use tables::*;

/// One GL call of the table, arguments decoded (variants are named after the GL functions,
/// hence `Call::CallList`).
#[allow(clippy::enum_variant_names)]
#[derive(Debug, Clone)]
pub enum Call {
    Enable(u32),
    Disable(u32),
    BlendFunc(u32, u32),
    BlendEquation(u32),
    BlendColor([f32; 4]),
    DepthFunc(u32),
    AlphaFunc(u32, f32),
    StencilFunc(u32, i32, u32),
    StencilOp(u32, u32, u32),
    StencilMask(u32),
    ColorMask([u8; 4]),
    DepthMask(u8),
    ShadeModel(u32),
    CullFace(u32),
    FrontFace(u32),
    PolygonMode(u32, u32),
    PolygonOffset(f32, f32),
    LineWidth(f32),
    PointSize(f32),
    Hint(u32, u32),
    Fogi(u32, i32),
    Fogfv(u32, [f32; 4]),
    TexParameteri(u32, u32, i32),
    TexParameterf(u32, u32, f32),
    TexEnvi(u32, u32, i32),
    TexEnvfv(u32, u32, [f32; 4]),
    TexGeni(u32, u32, i32),
    TexGenfv(u32, u32, [f32; 4]),
    Lightfv(u32, u32, [f32; 4]),
    Materialfv(u32, u32, [f32; 4]),
    LightModelfv(u32, [f32; 4]),
    ColorMaterial(u32, u32),
    Begin(u32),
    End,
    Vertex2f(f32, f32),
    Vertex3f(f32, f32, f32),
    Vertex4f([f32; 4]),
    Normal3f(f32, f32, f32),
    TexCoord2f(f32, f32),
    TexCoord4f([f32; 4]),
    MultiTexCoord2f(u32, f32, f32),
    Color4f([f32; 4]),
    Color4ub([u8; 4]),
    EdgeFlag(u8),
    Rectf([f32; 4]),
    RasterPos3f(f32, f32, f32),
    Bitmap(i32, i32, [f32; 4]),
    EnableClientState(u32),
    DisableClientState(u32),
    VertexPointer(i32, u32, i32),
    NormalPointer(u32, i32),
    ColorPointer(i32, u32, i32),
    TexCoordPointer(i32, u32, i32),
    DrawArrays(u32, i32, i32),
    DrawElements(u32, i32, u32),
    ArrayElement(i32),
    GenTextures(i32),
    BindTexture(u32, u32),
    DeleteTextures(u32),
    TexImage2D { target: u32, level: i32, ifmt: i32, w: i32, h: i32, border: i32, fmt: u32, ty: u32, null: bool },
    TexSubImage2D { target: u32, level: i32, x: i32, y: i32, w: i32, h: i32, fmt: u32, ty: u32 },
    CopyTexImage2D { target: u32, level: i32, ifmt: u32, x: i32, y: i32, w: i32, h: i32, border: i32 },
    CopyTexSubImage2D { target: u32, level: i32, xo: i32, yo: i32, x: i32, y: i32, w: i32, h: i32 },
    PixelStorei(u32, i32),
    MatrixMode(u32),
    LoadIdentity,
    LoadMatrixf([f32; 16]),
    MultMatrixf([f32; 16]),
    Translatef(f32, f32, f32),
    Rotatef([f32; 4]),
    Scalef(f32, f32, f32),
    Frustum([f32; 6]),
    Ortho([f32; 6]),
    Viewport(i32, i32, i32, i32),
    Scissor(i32, i32, i32, i32),
    DepthRange(f32, f32),
    ClipPlane(u32, [f32; 4]),
    PushMatrix,
    PopMatrix,
    PushAttrib(u32),
    PopAttrib,
    Clear(u32),
    ClearColor([f32; 4]),
    ClearDepth(f32),
    ClearStencil(i32),
    ClearAccum([f32; 4]),
    Accum(u32, f32),
    ReadPixels(i32, i32, i32, i32, u32, u32),
    GenLists(i32),
    NewList(u32, u32),
    EndList,
    CallList(u32),
    DeleteLists(u32, i32),
    GetError,
    Finish,
    /// OSMesaMakeCurrent on the same buffer with another component type (GL_UNSIGNED_BYTE,
    /// GL_UNSIGNED_SHORT, GL_FLOAT): the rest of the run draws into that colour format.
    MakeCurrent(u32),
    // Buffer objects (GL 1.5, 2.1 pixel buffers). Names: see `Harness::buffer_name`.
    GenBuffers(i32),
    BindBuffer(u32, u32),
    DeleteBuffers(u32),
    BufferData(u32, isize, bool, u32),
    BufferSubData(u32, isize, isize),
    GetBufferSubData(u32, isize, isize),
    MapBuffer(u32, u32),
    UnmapBuffer(u32),
    GetBufferParameteriv(u32, u32),
    /// The offset (an index into [`BUFFER_OFFSETS`]) pointer calls and pixel transfers use
    /// from now on while the matching buffer is bound.
    SetOffset(u8),
    SecondaryColor3f([f32; 3]),
    SecondaryColor3ub([u8; 3]),
    FogCoordf(f32),
    SecondaryColorPointer(i32, u32, i32),
    FogCoordPointer(u32, i32),
    GenQueries(i32),
    DeleteQueries(u32),
    BeginQuery(u32, u32),
    EndQuery(u32),
    GetQueryiv(u32, u32),
    GetQueryObjectuiv(u32, u32),
    PointParameterf(u32, f32),
    PointParameterfv(u32, [f32; 4]),
    // Framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit). Names: see
    // `Harness::fbo_name`.
    GenFramebuffers(i32),
    GenRenderbuffers(i32),
    BindFramebuffer(u32, u32),
    BindRenderbuffer(u32, u32),
    DeleteFramebuffers(u32),
    DeleteRenderbuffers(u32),
    RenderbufferStorage(u32, i32, u32, i32, i32),
    FramebufferRenderbuffer(u32, u32, u32, u32),
    FramebufferTexture2D(u32, u32, u32, u32, i32),
    CheckFramebufferStatus(u32),
    GetFramebufferAttachmentParameteriv(u32, u32, u32),
    GetRenderbufferParameteriv(u32),
    BlitFramebuffer([i32; 8], u32, u32),
    GenerateMipmap(u32),
    /// glDrawBuffers(n, bufs) (or glDrawBuffersARB when the flag is set), n ≤ 4 entries.
    DrawBuffers(i32, [u32; 4], bool),
}

/// Number of entries of the table ([`Call::decode`]'s opcode is taken modulo this).
pub const OPS: u8 = 144;

impl Call {
    /// The call numbered `op` (mod [`OPS`]), its arguments read from `s`.
    pub fn decode(op: u8, s: &mut Src) -> Call {
        use Call::*;
        let f6 = |s: &mut Src| [s.f(), s.f(), s.f(), s.f(), s.f(), s.f()];
        match op % OPS {
            0 | 1 => Enable(s.pick(CAPS)),
            2 => Disable(s.pick(CAPS)),
            3 => BlendFunc(s.pick(BLEND_FACTORS), s.pick(BLEND_FACTORS)),
            4 => BlendEquation(s.pick(BLEND_EQS)),
            5 => BlendColor(s.f4()),
            6 => DepthFunc(s.pick(FUNCS)),
            7 => AlphaFunc(s.pick(FUNCS), s.f()),
            8 => StencilFunc(s.pick(FUNCS), s.int(-1, 300), s.u8() as u32 * 0x0101_0101),
            9 => StencilOp(s.pick(STENCIL_OPS), s.pick(STENCIL_OPS), s.pick(STENCIL_OPS)),
            10 => StencilMask(s.u8() as u32),
            11 => ColorMask([s.u8() & 1, s.u8() & 1, s.u8() & 1, s.u8() % 3]),
            12 => DepthMask(s.u8() % 3),
            13 => ShadeModel(s.pick(&[gl::FLAT, gl::SMOOTH, BAD])),
            14 => CullFace(s.pick(FACES)),
            15 => FrontFace(s.pick(&[gl::CW, gl::CCW, BAD])),
            16 => PolygonMode(s.pick(FACES), s.pick(&[gl::POINT, gl::LINE, gl::FILL, BAD])),
            17 => PolygonOffset(s.f(), s.f()),
            18 => LineWidth(s.f()),
            19 => PointSize(s.f()),
            20 => Hint(
                s.pick(&[gl::PERSPECTIVE_CORRECTION_HINT, gl::FOG_HINT, gl::GENERATE_MIPMAP_HINT, BAD]),
                s.pick(&[gl::FASTEST, gl::NICEST, gl::DONT_CARE, BAD]),
            ),
            21 => {
                let (p, vs) = s.pick(FOG_PARAMS);
                Fogi(p, s.pick(vs))
            }
            22 => Fogfv(s.pick(&[gl::FOG_COLOR, gl::FOG_DENSITY, gl::FOG_START, gl::FOG_END, BAD]), s.f4()),
            23 | 24 => {
                let (p, vs) = s.pick(TEX_PARAMS);
                TexParameteri(s.pick(TEX_TARGETS), p, s.pick(vs))
            }
            25 => TexParameterf(s.pick(TEX_TARGETS), s.pick(TEX_PARAMS).0, s.f()),
            26 | 27 => {
                let (p, vs) = s.pick(TEXENV_PARAMS);
                TexEnvi(s.pick(TEXENV_TARGETS), p, s.pick(vs))
            }
            28 => TexEnvfv(s.pick(TEXENV_TARGETS), s.pick(&[gl::TEXTURE_ENV_COLOR, gl::TEXTURE_LOD_BIAS, BAD]), s.f4()),
            29 => TexGeni(s.pick(TEXGEN_COORDS), s.pick(&[gl::TEXTURE_GEN_MODE, BAD]), s.pick(TEXGEN_MODES)),
            30 => TexGenfv(s.pick(TEXGEN_COORDS), s.pick(&[gl::OBJECT_PLANE, gl::EYE_PLANE, gl::TEXTURE_GEN_MODE, BAD]), s.f4()),
            31 | 32 => Lightfv(s.pick(LIGHTS), s.pick(LIGHT_PARAMS), s.f4()),
            33 => Materialfv(s.pick(FACES), s.pick(MATERIAL_PARAMS), s.f4()),
            34 => LightModelfv(s.pick(LIGHT_MODEL), s.f4()),
            35 => ColorMaterial(s.pick(FACES), s.pick(MATERIAL_PARAMS)),
            36..=38 => Begin(s.pick(PRIMS)),
            39..=41 => End,
            42 => Vertex2f(s.f(), s.f()),
            43..=46 => Vertex3f(s.f(), s.f(), s.f()),
            47 => Vertex4f(s.f4()),
            48 => Normal3f(s.f(), s.f(), s.f()),
            49 => TexCoord2f(s.f(), s.f()),
            50 => TexCoord4f(s.f4()),
            51 => MultiTexCoord2f(gl::TEXTURE0 + s.int(0, 8) as u32, s.f(), s.f()),
            52 => Color4f(s.f4()),
            53 => Color4ub([s.u8(), s.u8(), s.u8(), s.u8()]),
            54 => EdgeFlag(s.u8() & 1),
            55 => Rectf(s.f4()),
            56 => RasterPos3f(s.f(), s.f(), s.f()),
            57 => Bitmap(s.int(-1, 16), s.int(-1, 16), s.f4()),
            58 => EnableClientState(s.pick(ARRAYS)),
            59 => DisableClientState(s.pick(ARRAYS)),
            60 => VertexPointer(s.int(1, 5), s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            61 => NormalPointer(s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            62 => ColorPointer(s.int(2, 5), s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            63 => TexCoordPointer(s.int(0, 5), s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            64 | 65 => {
                let first = s.int(-1, ELEMS as i32 - 1);
                let count = s.int(-1, ELEMS as i32 - first.max(0));
                DrawArrays(s.pick(PRIMS), first, count)
            }
            66 => DrawElements(s.pick(PRIMS), s.int(-1, ELEMS as i32), s.pick(INDEX_TYPES)),
            67 => ArrayElement(s.int(-1, ELEMS as i32 - 1)),
            68 => GenTextures(s.int(-1, 3)),
            69 => BindTexture(s.pick(TEX_TARGETS), s.int(0, 6) as u32),
            70 => DeleteTextures(s.int(0, 6) as u32),
            71 | 72 => TexImage2D {
                target: s.pick(TEX_TARGETS),
                level: s.pick(&[0, 0, 0, 1, 2, 4, -1, 1000]),
                ifmt: s.pick(INTERNAL_FORMATS),
                w: s.pick(&[1, 2, 4, 4, 8, 16, 3, 5, 18, 0, -1]),
                h: s.pick(&[1, 2, 4, 4, 8, 16, 3, 7, 18, 0, -2]),
                border: s.pick(&[0, 0, 0, 1, 2]),
                fmt: s.pick(FORMATS),
                ty: s.pick(TYPES),
                null: s.u8() < 32, // one in eight: NULL pixels
            },
            73 => TexSubImage2D {
                target: s.pick(TEX_TARGETS),
                level: s.pick(&[0, 0, 1, 5, -1]),
                x: s.int(-2, 8),
                y: s.int(-2, 8),
                w: s.int(-1, 18),
                h: s.int(-1, 18),
                fmt: s.pick(FORMATS),
                ty: s.pick(TYPES),
            },
            74 => CopyTexImage2D {
                target: s.pick(TEX_TARGETS),
                level: s.pick(&[0, 0, 1, -1, 1000]),
                ifmt: s.pick(INTERNAL_FORMATS) as u32,
                x: s.int(-4, 20),
                y: s.int(-4, 20),
                w: s.pick(&[1, 2, 4, 8, 16, 5, 0, -1]),
                h: s.pick(&[1, 2, 4, 8, 16, 3, 0, -1]),
                border: s.pick(&[0, 0, 1, 3]),
            },
            75 => CopyTexSubImage2D {
                target: s.pick(TEX_TARGETS),
                level: s.pick(&[0, 0, 1, -1]),
                xo: s.int(-2, 8),
                yo: s.int(-2, 8),
                x: s.int(-4, 20),
                y: s.int(-4, 20),
                w: s.int(-1, 18),
                h: s.int(-1, 18),
            },
            76 => {
                let (p, vs) = s.pick(STORE_PARAMS);
                PixelStorei(p, s.pick(vs))
            }
            77 => MatrixMode(s.pick(MATRIX_MODES)),
            78 => LoadIdentity,
            79 => LoadMatrixf(s.mat()),
            80 => MultMatrixf(s.mat()),
            81 => Translatef(s.f(), s.f(), s.f()),
            82 => Rotatef(s.f4()),
            83 => Scalef(s.f(), s.f(), s.f()),
            84 => Frustum(f6(s)),
            85 => Ortho(f6(s)),
            86 => Viewport(s.int(-20, 20), s.int(-20, 20), s.pick(&[16, 8, 0, 1, -1, 100_000]), s.pick(&[16, 4, 0, -3, 100_000])),
            87 => Scissor(s.int(-4, 20), s.int(-4, 20), s.int(-1, 20), s.int(-1, 20)),
            88 => DepthRange(s.f(), s.f()),
            89 => ClipPlane(gl::CLIP_PLANE0 + s.int(0, 6) as u32, s.f4()),
            90 => [PushMatrix, PopMatrix, PushAttrib(s.pick(ATTRIB_MASKS)), PopAttrib][s.u8() as usize % 4].clone(),
            91 => [Clear(s.pick(CLEAR_MASKS)), ClearColor(s.f4()), ClearDepth(s.f()), ClearStencil(s.int(-1, 300)), ClearAccum(s.f4())]
                [s.u8() as usize % 5]
                .clone(),
            92 => Accum(s.pick(ACCUM_OPS), s.f()),
            93 => ReadPixels(s.int(-4, 18), s.int(-4, 18), s.int(-1, 20), s.int(-1, 20), s.pick(FORMATS), s.pick(TYPES)),
            94 => [GenLists(s.int(-1, 3)), EndList, DeleteLists(s.int(0, 4) as u32, s.int(-1, 3))][s.u8() as usize % 3].clone(),
            95 => NewList(s.int(0, 4) as u32, s.pick(&[gl::COMPILE, gl::COMPILE_AND_EXECUTE, gl::COMPILE_AND_EXECUTE, BAD])),
            96 => CallList(s.int(0, 5) as u32),
            97 => [GetError, Finish, MakeCurrent(s.pick(BUFFER_TYPES))][s.u8() as usize % 3].clone(),
            // Weight towards what ends a list or a primitive and what reaches the pixels, so
            // that sequences do not spend most of their length compiling or inside glBegin.
            98 | 99 => EndList,
            100 => End,
            101 => Clear(s.pick(CLEAR_MASKS)),
            102 => Rectf([s.int(-4, 4) as f32 / 4.0, s.int(-4, 4) as f32 / 4.0, s.int(-4, 4) as f32 / 4.0, s.int(-4, 4) as f32 / 4.0]),
            103 => GenBuffers(s.int(-1, 3)),
            104 | 105 => BindBuffer(s.pick(BUFFER_TARGETS), s.int(0, 5) as u32),
            106 => DeleteBuffers(s.int(0, 5) as u32),
            107 | 108 => BufferData(s.pick(BUFFER_TARGETS), s.pick(BUFFER_SIZES), s.u8() < 64, s.pick(BUFFER_USAGES)),
            109 => BufferSubData(s.pick(BUFFER_TARGETS), s.int(-1, 300) as isize, s.int(-1, 300) as isize),
            110 => GetBufferSubData(s.pick(BUFFER_TARGETS), s.int(-1, 300) as isize, s.int(-1, 300) as isize),
            111 => MapBuffer(s.pick(BUFFER_TARGETS), s.pick(BUFFER_ACCESS)),
            112 => UnmapBuffer(s.pick(BUFFER_TARGETS)),
            113 => GetBufferParameteriv(s.pick(BUFFER_TARGETS), s.pick(BUFFER_PARAMS)),
            114 => SetOffset(s.u8() % BUFFER_OFFSETS.len() as u8),
            115 => SecondaryColor3f([s.f(), s.f(), s.f()]),
            116 => SecondaryColor3ub([s.u8(), s.u8(), s.u8()]),
            117 => FogCoordf(s.f()),
            118 => SecondaryColorPointer(s.int(2, 4), s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            119 => FogCoordPointer(s.pick(ARRAY_TYPES), s.pick(STRIDES)),
            120 => [GenQueries(s.int(-1, 3)), DeleteQueries(s.int(0, 4) as u32)][s.u8() as usize % 2].clone(),
            121 | 122 => BeginQuery(s.pick(&[gl::SAMPLES_PASSED, gl::SAMPLES_PASSED, BAD]), s.int(0, 4) as u32),
            123 => EndQuery(s.pick(&[gl::SAMPLES_PASSED, gl::SAMPLES_PASSED, BAD])),
            124 => GetQueryiv(s.pick(&[gl::SAMPLES_PASSED, BAD]), s.pick(&[gl::CURRENT_QUERY, gl::QUERY_COUNTER_BITS, BAD])),
            126 => PointParameterf(s.pick(POINT_PARAMS), s.f()),
            127 => PointParameterfv(s.pick(POINT_PARAMS), s.f4()),
            125 => GetQueryObjectuiv(s.int(0, 4) as u32, s.pick(&[gl::QUERY_RESULT, gl::QUERY_RESULT_AVAILABLE, BAD])),
            128 => GenFramebuffers(s.int(-1, 3)),
            129 => GenRenderbuffers(s.int(-1, 3)),
            130 | 131 => BindFramebuffer(s.pick(FB_TARGETS), s.int(0, 5) as u32),
            132 => BindRenderbuffer(s.pick(&[gl::RENDERBUFFER, gl::RENDERBUFFER, BAD]), s.int(0, 5) as u32),
            133 => DeleteFramebuffers(s.int(0, 5) as u32),
            134 => DeleteRenderbuffers(s.int(0, 5) as u32),
            135 => RenderbufferStorage(s.pick(&[gl::RENDERBUFFER, BAD]), s.pick(&[0, 0, 0, 1, 4, -1]), s.pick(RB_FORMATS), s.int(-1, 20), s.int(-1, 20)),
            136 => FramebufferRenderbuffer(s.pick(FB_TARGETS), s.pick(FB_ATTACHMENTS), s.pick(&[gl::RENDERBUFFER, BAD]), s.int(0, 5) as u32),
            137 => FramebufferTexture2D(s.pick(FB_TARGETS), s.pick(FB_ATTACHMENTS), s.pick(&[gl::TEXTURE_2D, gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP_POSITIVE_X, gl::TEXTURE_1D, BAD]), s.int(0, 5) as u32, s.int(-1, 3)),
            138 => CheckFramebufferStatus(s.pick(FB_TARGETS)),
            139 => GetFramebufferAttachmentParameteriv(s.pick(FB_TARGETS), s.pick(FB_ATTACHMENTS), s.pick(FB_ATTACHMENT_PARAMS)),
            140 => {
                let r = |s: &mut Src| s.int(-4, 20);
                BlitFramebuffer([r(s), r(s), r(s), r(s), r(s), r(s), r(s), r(s)], s.pick(&[gl::COLOR_BUFFER_BIT, gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT, 0x4700, 0x10]), s.pick(&[gl::NEAREST, gl::LINEAR, BAD]))
            }
            141 => {
                let t = s.pick(&[gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP, gl::TEXTURE_1D, BAD]);
                if s.u8() < 128 { GenerateMipmap(t) } else { GetRenderbufferParameteriv(s.pick(RB_PARAMS)) }
            }
            142 => DrawBuffers(s.int(-1, 3), [s.pick(DRAW_BUFFERS), s.pick(DRAW_BUFFERS), s.pick(DRAW_BUFFERS), s.pick(DRAW_BUFFERS)], s.u8() < 64),
            _ => {
                let first = s.int(0, 8);
                DrawArrays(s.pick(PRIMS), first, s.int(0, 40))
            }
        }
    }
}

/// Decode a whole input: opcode byte, then the call's argument bytes, until the input ends.
pub fn decode_all(data: &[u8], max: usize) -> Vec<Call> {
    let mut s = Src::new(data);
    let mut calls = Vec::new();
    while !s.done() && calls.len() < max {
        let op = s.u8();
        calls.push(Call::decode(op, &mut s));
    }
    calls
}

/// True for the values glGetError may return in GL 2.1.
pub fn valid_error(e: u32) -> bool {
    matches!(e, gl::NO_ERROR | gl::INVALID_ENUM | gl::INVALID_VALUE | gl::INVALID_OPERATION | gl::STACK_OVERFLOW | gl::STACK_UNDERFLOW | gl::OUT_OF_MEMORY | gl::TABLE_TOO_LARGE | gl::INVALID_FRAMEBUFFER_OPERATION)
}

/// What a run leaves behind.
#[derive(Debug, PartialEq, Eq)]
pub struct Outcome {
    /// The colour buffer (client memory) after glFinish.
    pub color: Vec<u8>,
    /// Every glReadPixels destination, concatenated.
    pub reads: Vec<u8>,
    /// Every value glGetError returned, mid-sequence and at the end.
    pub errors: Vec<u32>,
    /// Set if an error code outside GL's list came back.
    pub bad_error: Option<u32>,
    /// glGetError right after the final one (must be NO_ERROR).
    pub after: u32,
}

mod harness;
pub use harness::Harness;

/// Inputs that hit a known, unfixed glemu bug (none now: the zero-width unpack panic of
/// src/texture/unpack.rs, reported by the property test, is fixed and kept as a regression
/// test in tests/proptest_calls.rs). Sequences with such inputs are skipped when asked.
pub fn known_bug(_c: &Call) -> bool {
    false
}

/// Run `calls` on a fresh context.
pub fn run(calls: &[Call]) -> Outcome {
    run_with(calls, false)
}

/// Run `calls` on a fresh context, skipping [`known_bug`] inputs if asked.
pub fn run_with(calls: &[Call], avoid_known_bugs: bool) -> Outcome {
    let mut h = Harness::new();
    h.avoid_known_bugs = avoid_known_bugs;
    for c in calls {
        h.call(c);
    }
    h.finish()
}
