//! The GL enum groups the typed API takes, one Rust enum each, with `From<_> for u32` and
//! `TryFrom<u32>` (GL_INVALID_ENUM for a value outside the group). Only values glemu
//! implements are listed: an unsupported capability cannot be named.

use crate::error::ErrorCode;
use crate::gl_enums as gl;

/// One enum group: `Name { Variant = GL_NAME, … }` (the GL name without its `GL_` prefix).
macro_rules! gl_enum {
    ($(#[$m:meta])* $name:ident { $($v:ident = $gl:ident),* $(,)? }) => {
        $(#[$m])*
        #[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
        pub enum $name {
            $( #[doc = concat!("`GL_", stringify!($gl), "`")] $v, )*
        }

        impl From<$name> for u32 {
            fn from(v: $name) -> u32 {
                match v {
                    $( $name::$v => gl::$gl, )*
                }
            }
        }

        impl TryFrom<u32> for $name {
            type Error = ErrorCode;
            fn try_from(v: u32) -> Result<$name, ErrorCode> {
                match v {
                    $( gl::$gl => Ok($name::$v), )*
                    _ => Err(ErrorCode::InvalidEnum),
                }
            }
        }

        impl $name {
            /// Every value of the group.
            pub const ALL: &'static [$name] = &[$($name::$v),*];
        }
    };
}

gl_enum! {
    /// A capability of glEnable / glDisable / glIsEnabled (§2.13 and Table 6.*).
    Capability {
        AlphaTest = ALPHA_TEST, Blend = BLEND,
        ClipPlane0 = CLIP_PLANE0, ClipPlane1 = CLIP_PLANE1, ClipPlane2 = CLIP_PLANE2,
        ClipPlane3 = CLIP_PLANE3, ClipPlane4 = CLIP_PLANE4, ClipPlane5 = CLIP_PLANE5,
        ColorLogicOp = COLOR_LOGIC_OP, IndexLogicOp = INDEX_LOGIC_OP, LineStipple = LINE_STIPPLE,
        ColorMaterial = COLOR_MATERIAL, ColorSum = COLOR_SUM, CullFace = CULL_FACE,
        DepthTest = DEPTH_TEST, Dither = DITHER, Fog = FOG,
        Light0 = LIGHT0, Light1 = LIGHT1, Light2 = LIGHT2, Light3 = LIGHT3,
        Light4 = LIGHT4, Light5 = LIGHT5, Light6 = LIGHT6, Light7 = LIGHT7,
        Lighting = LIGHTING, Normalize = NORMALIZE, RescaleNormal = RESCALE_NORMAL,
        PolygonOffsetFill = POLYGON_OFFSET_FILL, PolygonOffsetLine = POLYGON_OFFSET_LINE,
        PolygonOffsetPoint = POLYGON_OFFSET_POINT, ScissorTest = SCISSOR_TEST,
        StencilTest = STENCIL_TEST, Multisample = MULTISAMPLE,
        SampleAlphaToCoverage = SAMPLE_ALPHA_TO_COVERAGE, SampleAlphaToOne = SAMPLE_ALPHA_TO_ONE,
        SampleCoverage = SAMPLE_COVERAGE, VertexProgramPointSize = VERTEX_PROGRAM_POINT_SIZE,
        TextureCubeMapSeamless = TEXTURE_CUBE_MAP_SEAMLESS, PointSprite = POINT_SPRITE,
        Texture1D = TEXTURE_1D, Texture2D = TEXTURE_2D, TextureCubeMap = TEXTURE_CUBE_MAP,
        TextureGenS = TEXTURE_GEN_S, TextureGenT = TEXTURE_GEN_T,
        TextureGenR = TEXTURE_GEN_R, TextureGenQ = TEXTURE_GEN_Q,
    }
}

gl_enum! {
    /// The primitive of glBegin (§2.6.1).
    Primitive {
        Points = POINTS, Lines = LINES, LineLoop = LINE_LOOP, LineStrip = LINE_STRIP,
        Triangles = TRIANGLES, TriangleStrip = TRIANGLE_STRIP, TriangleFan = TRIANGLE_FAN,
        Quads = QUADS, QuadStrip = QUAD_STRIP, Polygon = POLYGON,
    }
}

gl_enum! {
    /// The matrix stack glMatrixMode selects (§2.11.2).
    MatrixMode { Modelview = MODELVIEW, Projection = PROJECTION, Texture = TEXTURE }
}

gl_enum! {
    /// A texture object's target (glBindTexture, glTexParameter, glGenerateMipmap).
    TextureTarget { Texture1D = TEXTURE_1D, Texture2D = TEXTURE_2D, CubeMap = TEXTURE_CUBE_MAP }
}

gl_enum! {
    /// The image a glTexImage2D call specifies: a 2D texture or one cube-map face.
    ImageTarget {
        Texture2D = TEXTURE_2D,
        CubeMapPositiveX = TEXTURE_CUBE_MAP_POSITIVE_X, CubeMapNegativeX = TEXTURE_CUBE_MAP_NEGATIVE_X,
        CubeMapPositiveY = TEXTURE_CUBE_MAP_POSITIVE_Y, CubeMapNegativeY = TEXTURE_CUBE_MAP_NEGATIVE_Y,
        CubeMapPositiveZ = TEXTURE_CUBE_MAP_POSITIVE_Z, CubeMapNegativeZ = TEXTURE_CUBE_MAP_NEGATIVE_Z,
    }
}

gl_enum! {
    /// Minification and magnification filters (§3.8.8–3.8.9; magnification takes only
    /// `Nearest` and `Linear`).
    Filter {
        Nearest = NEAREST, Linear = LINEAR,
        NearestMipmapNearest = NEAREST_MIPMAP_NEAREST, LinearMipmapNearest = LINEAR_MIPMAP_NEAREST,
        NearestMipmapLinear = NEAREST_MIPMAP_LINEAR, LinearMipmapLinear = LINEAR_MIPMAP_LINEAR,
    }
}

gl_enum! {
    /// Texture coordinate wrap modes (§3.8.7).
    Wrap {
        Repeat = REPEAT, Clamp = CLAMP, ClampToEdge = CLAMP_TO_EDGE,
        ClampToBorder = CLAMP_TO_BORDER, MirroredRepeat = MIRRORED_REPEAT,
    }
}

gl_enum! {
    /// TEXTURE_COMPARE_MODE (§3.8.14).
    CompareMode { None = NONE, CompareRToTexture = COMPARE_R_TO_TEXTURE }
}

gl_enum! {
    /// DEPTH_TEXTURE_MODE: how a depth texel reads as a colour (§3.8.14).
    DepthTextureMode { Luminance = LUMINANCE, Intensity = INTENSITY, Alpha = ALPHA }
}

gl_enum! {
    /// A comparison (depth, alpha and stencil tests, texture compare functions).
    Func {
        Never = NEVER, Less = LESS, Equal = EQUAL, Lequal = LEQUAL, Greater = GREATER,
        Notequal = NOTEQUAL, Gequal = GEQUAL, Always = ALWAYS,
    }
}

gl_enum! {
    /// TEXTURE_ENV_MODE (§3.8.13).
    TexEnvMode { Replace = REPLACE, Modulate = MODULATE, Decal = DECAL, Blend = BLEND, Add = ADD, Combine = COMBINE }
}

gl_enum! {
    /// COMBINE_RGB and COMBINE_ALPHA (Table 3.23; the DOT3 forms are RGB only).
    CombineOp {
        Replace = REPLACE, Modulate = MODULATE, Add = ADD, AddSigned = ADD_SIGNED,
        Interpolate = INTERPOLATE, Subtract = SUBTRACT, Dot3Rgb = DOT3_RGB, Dot3Rgba = DOT3_RGBA,
    }
}

gl_enum! {
    /// A combiner argument's source (Table 3.24; `Texture0`… are the crossbar).
    CombineSource {
        Texture = TEXTURE, Constant = CONSTANT, PrimaryColor = PRIMARY_COLOR, Previous = PREVIOUS,
        Texture0 = TEXTURE0, Texture1 = TEXTURE1, Texture2 = TEXTURE2, Texture3 = TEXTURE3,
    }
}

gl_enum! {
    /// A combiner argument's operand (Table 3.24; alpha arguments take the alpha forms).
    CombineOperand {
        SrcColor = SRC_COLOR, OneMinusSrcColor = ONE_MINUS_SRC_COLOR,
        SrcAlpha = SRC_ALPHA, OneMinusSrcAlpha = ONE_MINUS_SRC_ALPHA,
    }
}

gl_enum! {
    /// A texture coordinate texgen makes (§2.11.4).
    TexCoord { S = S, T = T, R = R, Q = Q }
}

gl_enum! {
    /// TEXTURE_GEN_MODE (§2.11.4; the map modes take S, T, R).
    TexGenMode {
        ObjectLinear = OBJECT_LINEAR, EyeLinear = EYE_LINEAR, SphereMap = SPHERE_MAP,
        ReflectionMap = REFLECTION_MAP, NormalMap = NORMAL_MAP,
    }
}

gl_enum! {
    /// Which faces a call applies to.
    Face { Front = FRONT, Back = BACK, FrontAndBack = FRONT_AND_BACK }
}

gl_enum! {
    /// glFrontFace's orientation (§2.14.1).
    FrontFace { Cw = CW, Ccw = CCW }
}

gl_enum! {
    /// glPolygonMode's rasterization (§3.5.4).
    PolygonMode { Point = POINT, Line = LINE, Fill = FILL }
}

gl_enum! {
    /// glShadeModel (§2.14.7).
    ShadeModel { Flat = FLAT, Smooth = SMOOTH }
}

gl_enum! {
    /// The material colour glColorMaterial tracks (§2.14.3).
    ColorMaterialMode {
        Ambient = AMBIENT, Diffuse = DIFFUSE, Specular = SPECULAR, Emission = EMISSION,
        AmbientAndDiffuse = AMBIENT_AND_DIFFUSE,
    }
}

gl_enum! {
    /// LIGHT_MODEL_COLOR_CONTROL (§2.14.1).
    ColorControl { SingleColor = SINGLE_COLOR, SeparateSpecularColor = SEPARATE_SPECULAR_COLOR }
}

gl_enum! {
    /// Blend factors (Table 4.2).
    BlendFactor {
        Zero = ZERO, One = ONE, SrcColor = SRC_COLOR, OneMinusSrcColor = ONE_MINUS_SRC_COLOR,
        DstColor = DST_COLOR, OneMinusDstColor = ONE_MINUS_DST_COLOR, SrcAlpha = SRC_ALPHA,
        OneMinusSrcAlpha = ONE_MINUS_SRC_ALPHA, DstAlpha = DST_ALPHA, OneMinusDstAlpha = ONE_MINUS_DST_ALPHA,
        ConstantColor = CONSTANT_COLOR, OneMinusConstantColor = ONE_MINUS_CONSTANT_COLOR,
        ConstantAlpha = CONSTANT_ALPHA, OneMinusConstantAlpha = ONE_MINUS_CONSTANT_ALPHA,
        SrcAlphaSaturate = SRC_ALPHA_SATURATE,
    }
}

gl_enum! {
    /// Blend equations (Table 4.1).
    BlendEquation {
        Add = FUNC_ADD, Subtract = FUNC_SUBTRACT, ReverseSubtract = FUNC_REVERSE_SUBTRACT,
        Min = MIN, Max = MAX,
    }
}

gl_enum! {
    /// Stencil operations (§4.1.5).
    StencilOp {
        Keep = KEEP, Zero = ZERO, Replace = REPLACE, Incr = INCR, Decr = DECR,
        Invert = INVERT, IncrWrap = INCR_WRAP, DecrWrap = DECR_WRAP,
    }
}

gl_enum! {
    /// FOG_MODE (§3.10).
    FogMode { Linear = LINEAR, Exp = EXP, Exp2 = EXP2 }
}

gl_enum! {
    /// FOG_COORD_SRC (§3.10).
    FogCoordSrc { FogCoord = FOG_COORD, FragmentDepth = FRAGMENT_DEPTH }
}

gl_enum! {
    /// glAccum's operation (§4.2.4).
    AccumOp { Accum = ACCUM, Load = LOAD, Return = RETURN, Mult = MULT, Add = ADD }
}

gl_enum! {
    /// glNewList's mode (§5.4).
    ListMode { Compile = COMPILE, CompileAndExecute = COMPILE_AND_EXECUTE }
}

gl_enum! {
    /// Client pixel formats (Table 3.6) the typed image calls take.
    PixelFormat {
        Rgba = RGBA, Rgb = RGB, Bgra = BGRA, Bgr = BGR, Red = RED, Green = GREEN, Blue = BLUE,
        Alpha = ALPHA, Luminance = LUMINANCE, LuminanceAlpha = LUMINANCE_ALPHA,
        DepthComponent = DEPTH_COMPONENT,
    }
}

gl_enum! {
    /// Client pixel component types (Table 3.5) the typed image calls take.
    PixelType {
        UnsignedByte = UNSIGNED_BYTE, Byte = BYTE, UnsignedShort = UNSIGNED_SHORT, Short = SHORT,
        UnsignedInt = UNSIGNED_INT, Int = INT, Float = FLOAT,
    }
}

gl_enum! {
    /// Internal formats of textures (Table 3.16–3.17, the sized forms glemu stores).
    InternalFormat {
        Alpha = ALPHA, Luminance = LUMINANCE, LuminanceAlpha = LUMINANCE_ALPHA,
        Intensity = INTENSITY, Rgb = RGB, Rgba = RGBA, Rgb8 = RGB8, Rgba8 = RGBA8,
        Srgb8 = SRGB8, Srgb8Alpha8 = SRGB8_ALPHA8, DepthComponent = DEPTH_COMPONENT,
    }
}

/// A mask of buffers for glClear (§4.2.3): combine with `|`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct ClearMask(u32);

impl ClearMask {
    /// `GL_COLOR_BUFFER_BIT`.
    pub const COLOR: ClearMask = ClearMask(gl::COLOR_BUFFER_BIT);
    /// `GL_DEPTH_BUFFER_BIT`.
    pub const DEPTH: ClearMask = ClearMask(gl::DEPTH_BUFFER_BIT);
    /// `GL_STENCIL_BUFFER_BIT`.
    pub const STENCIL: ClearMask = ClearMask(gl::STENCIL_BUFFER_BIT);
    /// `GL_ACCUM_BUFFER_BIT`.
    pub const ACCUM: ClearMask = ClearMask(gl::ACCUM_BUFFER_BIT);
}

impl std::ops::BitOr for ClearMask {
    type Output = ClearMask;
    fn bitor(self, o: ClearMask) -> ClearMask {
        ClearMask(self.0 | o.0)
    }
}

impl From<ClearMask> for u32 {
    fn from(m: ClearMask) -> u32 {
        m.0
    }
}

/// A mask of attribute groups for glPushAttrib (Table 6.*'s groups): combine with `|`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub struct AttribMask(u32);

impl AttribMask {
    /// `GL_ALL_ATTRIB_BITS`.
    pub const ALL: AttribMask = AttribMask(gl::ALL_ATTRIB_BITS);
    /// `GL_CURRENT_BIT`.
    pub const CURRENT: AttribMask = AttribMask(gl::CURRENT_BIT);
    /// `GL_ENABLE_BIT`.
    pub const ENABLE: AttribMask = AttribMask(gl::ENABLE_BIT);
    /// `GL_LIGHTING_BIT`.
    pub const LIGHTING: AttribMask = AttribMask(gl::LIGHTING_BIT);
    /// `GL_TEXTURE_BIT`.
    pub const TEXTURE: AttribMask = AttribMask(gl::TEXTURE_BIT);
    /// `GL_TRANSFORM_BIT`.
    pub const TRANSFORM: AttribMask = AttribMask(gl::TRANSFORM_BIT);
    /// `GL_VIEWPORT_BIT`.
    pub const VIEWPORT: AttribMask = AttribMask(gl::VIEWPORT_BIT);
    /// `GL_COLOR_BUFFER_BIT`.
    pub const COLOR_BUFFER: AttribMask = AttribMask(gl::COLOR_BUFFER_BIT);
    /// `GL_DEPTH_BUFFER_BIT`.
    pub const DEPTH_BUFFER: AttribMask = AttribMask(gl::DEPTH_BUFFER_BIT);
    /// `GL_STENCIL_BUFFER_BIT`.
    pub const STENCIL_BUFFER: AttribMask = AttribMask(gl::STENCIL_BUFFER_BIT);
    /// `GL_FOG_BIT`.
    pub const FOG: AttribMask = AttribMask(gl::FOG_BIT);
    /// `GL_POLYGON_BIT`.
    pub const POLYGON: AttribMask = AttribMask(gl::POLYGON_BIT);
    /// `GL_POINT_BIT`.
    pub const POINT: AttribMask = AttribMask(gl::POINT_BIT);
    /// `GL_LINE_BIT`.
    pub const LINE: AttribMask = AttribMask(gl::LINE_BIT);
    /// `GL_SCISSOR_BIT`.
    pub const SCISSOR: AttribMask = AttribMask(gl::SCISSOR_BIT);
}

impl std::ops::BitOr for AttribMask {
    type Output = AttribMask;
    fn bitor(self, o: AttribMask) -> AttribMask {
        AttribMask(self.0 | o.0)
    }
}

impl From<AttribMask> for u32 {
    fn from(m: AttribMask) -> u32 {
        m.0
    }
}

/// A glTexParameter setting (Table 6.22), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexParam {
    /// `GL_TEXTURE_MIN_FILTER`.
    MinFilter(Filter),
    /// `GL_TEXTURE_MAG_FILTER` (`Nearest` or `Linear`).
    MagFilter(Filter),
    /// `GL_TEXTURE_WRAP_S`.
    WrapS(Wrap),
    /// `GL_TEXTURE_WRAP_T`.
    WrapT(Wrap),
    /// `GL_TEXTURE_WRAP_R`.
    WrapR(Wrap),
    /// `GL_TEXTURE_BORDER_COLOR`.
    BorderColor([f32; 4]),
    /// `GL_TEXTURE_MIN_LOD`.
    MinLod(f32),
    /// `GL_TEXTURE_MAX_LOD`.
    MaxLod(f32),
    /// `GL_TEXTURE_BASE_LEVEL`.
    BaseLevel(i32),
    /// `GL_TEXTURE_MAX_LEVEL`.
    MaxLevel(i32),
    /// `GL_TEXTURE_LOD_BIAS` (the object's bias, GL 1.4).
    LodBias(f32),
    /// `GL_TEXTURE_PRIORITY`.
    Priority(f32),
    /// `GL_GENERATE_MIPMAP`.
    GenerateMipmap(bool),
    /// `GL_TEXTURE_COMPARE_MODE`.
    CompareMode(CompareMode),
    /// `GL_TEXTURE_COMPARE_FUNC`.
    CompareFunc(Func),
    /// `GL_DEPTH_TEXTURE_MODE`.
    DepthTextureMode(DepthTextureMode),
}

/// A glTexEnv setting (Table 6.23), value typed. `Source`/`Operand` take the argument
/// index 0–2.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexEnv {
    /// `GL_TEXTURE_ENV_MODE`.
    Mode(TexEnvMode),
    /// `GL_TEXTURE_ENV_COLOR`.
    Color([f32; 4]),
    /// `GL_COMBINE_RGB`.
    CombineRgb(CombineOp),
    /// `GL_COMBINE_ALPHA`.
    CombineAlpha(CombineOp),
    /// `GL_SOURCEn_RGB`.
    SourceRgb(usize, CombineSource),
    /// `GL_SOURCEn_ALPHA`.
    SourceAlpha(usize, CombineSource),
    /// `GL_OPERANDn_RGB`.
    OperandRgb(usize, CombineOperand),
    /// `GL_OPERANDn_ALPHA`.
    OperandAlpha(usize, CombineOperand),
    /// `GL_RGB_SCALE` (1, 2 or 4).
    RgbScale(f32),
    /// `GL_ALPHA_SCALE` (1, 2 or 4).
    AlphaScale(f32),
    /// `GL_TEXTURE_LOD_BIAS` of the unit (target `GL_TEXTURE_FILTER_CONTROL`).
    LodBias(f32),
    /// `GL_COORD_REPLACE` (target `GL_POINT_SPRITE`).
    CoordReplace(bool),
}

/// A glTexGen setting (§2.11.4), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum TexGen {
    /// `GL_TEXTURE_GEN_MODE`.
    Mode(TexGenMode),
    /// `GL_OBJECT_PLANE`.
    ObjectPlane([f32; 4]),
    /// `GL_EYE_PLANE` (transformed by the modelview matrix when set).
    EyePlane([f32; 4]),
}

/// A glLight setting (Table 2.10), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightParam {
    /// `GL_AMBIENT`.
    Ambient([f32; 4]),
    /// `GL_DIFFUSE`.
    Diffuse([f32; 4]),
    /// `GL_SPECULAR`.
    Specular([f32; 4]),
    /// `GL_POSITION` (transformed by the modelview matrix when set).
    Position([f32; 4]),
    /// `GL_SPOT_DIRECTION` (transformed by the modelview matrix when set).
    SpotDirection([f32; 3]),
    /// `GL_SPOT_EXPONENT` (0–128).
    SpotExponent(f32),
    /// `GL_SPOT_CUTOFF` (0–90, or 180).
    SpotCutoff(f32),
    /// `GL_CONSTANT_ATTENUATION`.
    ConstantAttenuation(f32),
    /// `GL_LINEAR_ATTENUATION`.
    LinearAttenuation(f32),
    /// `GL_QUADRATIC_ATTENUATION`.
    QuadraticAttenuation(f32),
}

/// A glMaterial setting (Table 2.10), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum MaterialParam {
    /// `GL_AMBIENT`.
    Ambient([f32; 4]),
    /// `GL_DIFFUSE`.
    Diffuse([f32; 4]),
    /// `GL_AMBIENT_AND_DIFFUSE`.
    AmbientAndDiffuse([f32; 4]),
    /// `GL_SPECULAR`.
    Specular([f32; 4]),
    /// `GL_EMISSION`.
    Emission([f32; 4]),
    /// `GL_SHININESS` (0–128).
    Shininess(f32),
}

/// A glLightModel setting (Table 2.10), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum LightModel {
    /// `GL_LIGHT_MODEL_AMBIENT`.
    Ambient([f32; 4]),
    /// `GL_LIGHT_MODEL_LOCAL_VIEWER`.
    LocalViewer(bool),
    /// `GL_LIGHT_MODEL_TWO_SIDE`.
    TwoSide(bool),
    /// `GL_LIGHT_MODEL_COLOR_CONTROL`.
    ColorControl(ColorControl),
}

/// A glFog setting (Table 6.9), value typed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum FogParam {
    /// `GL_FOG_MODE`.
    Mode(FogMode),
    /// `GL_FOG_DENSITY` (≥ 0).
    Density(f32),
    /// `GL_FOG_START`.
    Start(f32),
    /// `GL_FOG_END`.
    End(f32),
    /// `GL_FOG_COLOR`.
    Color([f32; 4]),
    /// `GL_FOG_COORD_SRC`.
    CoordSrc(FogCoordSrc),
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn groups_round_trip_and_refuse_other_values() {
        for &c in Capability::ALL {
            assert_eq!(Capability::try_from(u32::from(c)), Ok(c));
        }
        for &f in Filter::ALL {
            assert_eq!(Filter::try_from(u32::from(f)), Ok(f));
        }
        assert_eq!(u32::from(Primitive::QuadStrip), gl::QUAD_STRIP);
        assert_eq!(Capability::try_from(gl::POLYGON_STIPPLE), Err(ErrorCode::InvalidEnum), "not implemented: not nameable");
        assert_eq!(Func::try_from(gl::TRIANGLES), Err(ErrorCode::InvalidEnum));
        assert_eq!(u32::from(ClearMask::COLOR | ClearMask::DEPTH), gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
    }
}

gl_enum! {
    /// glHint's targets (§5.6).
    HintTarget {
        PerspectiveCorrection = PERSPECTIVE_CORRECTION_HINT, PointSmooth = POINT_SMOOTH_HINT,
        LineSmooth = LINE_SMOOTH_HINT, PolygonSmooth = POLYGON_SMOOTH_HINT, Fog = FOG_HINT,
        GenerateMipmap = GENERATE_MIPMAP_HINT, TextureCompression = TEXTURE_COMPRESSION_HINT,
        FragmentShaderDerivative = FRAGMENT_SHADER_DERIVATIVE_HINT,
    }
}

gl_enum! {
    /// glHint's modes.
    HintMode { Fastest = FASTEST, Nicest = NICEST, DontCare = DONT_CARE }
}

gl_enum! {
    /// glGetString's names (§6.1.11).
    StringName {
        Vendor = VENDOR, Renderer = RENDERER, Version = VERSION, Extensions = EXTENSIONS,
        ShadingLanguageVersion = SHADING_LANGUAGE_VERSION,
    }
}

gl_enum! {
    /// The binding points of glBindFramebuffer (ARB_framebuffer_object).
    FramebufferTarget { Framebuffer = FRAMEBUFFER, Read = READ_FRAMEBUFFER, Draw = DRAW_FRAMEBUFFER }
}

gl_enum! {
    /// A framebuffer attachment point (MAX_COLOR_ATTACHMENTS is 1).
    Attachment {
        Color0 = COLOR_ATTACHMENT0, Depth = DEPTH_ATTACHMENT, Stencil = STENCIL_ATTACHMENT,
        DepthStencil = DEPTH_STENCIL_ATTACHMENT,
    }
}

gl_enum! {
    /// Renderbuffer internal formats glemu stores.
    RenderbufferFormat {
        Rgba8 = RGBA8, Rgb8 = RGB8, Rgba = RGBA, Rgb = RGB, DepthComponent16 = DEPTH_COMPONENT16,
        DepthComponent24 = DEPTH_COMPONENT24, DepthComponent32 = DEPTH_COMPONENT32,
        Depth24Stencil8 = DEPTH24_STENCIL8, StencilIndex8 = STENCIL_INDEX8,
    }
}

gl_enum! {
    /// glCheckFramebufferStatus's answers (§4.4.4.2).
    FramebufferStatus {
        Complete = FRAMEBUFFER_COMPLETE, Undefined = FRAMEBUFFER_UNDEFINED,
        IncompleteAttachment = FRAMEBUFFER_INCOMPLETE_ATTACHMENT,
        IncompleteMissingAttachment = FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
        IncompleteDrawBuffer = FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER,
        IncompleteReadBuffer = FRAMEBUFFER_INCOMPLETE_READ_BUFFER,
        Unsupported = FRAMEBUFFER_UNSUPPORTED,
        IncompleteMultisample = FRAMEBUFFER_INCOMPLETE_MULTISAMPLE,
    }
}
