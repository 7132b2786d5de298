//! The typed calls, one row per GL command: its Rust signature, the GL name its errors
//! carry, and the raw [`Cmd`] it lowers to. Calls that are not display-list commands
//! (object names, images, reads) are written out below the table.

use super::enums::*;
use super::Gl;
use crate::command::{Cmd, P4};
use crate::error::{ErrorCode, GlError};
use crate::gl_enums as gl;

/// `[x, 0, 0, 0]` as floats (the scalar forms of the …f calls).
fn f1(x: f32) -> P4 {
    P4::F([x, 0.0, 0.0, 0.0])
}

/// An enum or integer value as the …i calls pass it.
fn i1(x: u32) -> P4 {
    P4::I([x as i32, 0, 0, 0])
}

/// One row per call: `doc; fn name(args) => "glName", Cmd`.
macro_rules! calls {
    ($( $(#[$m:meta])* fn $name:ident($($a:ident: $t:ty),* $(,)?) => $gl:literal, $cmd:expr; )*) => {
        impl Gl {
            $(
                $(#[$m])*
                #[doc = concat!("\n\n`", $gl, "`; its errors are returned.")]
                pub fn $name(&mut self, $($a: $t),*) -> Result<(), GlError> {
                    self.cmd($gl, $cmd)
                }
            )*
        }
    };
}

calls! {
    /// Turn a capability on.
    fn enable(cap: Capability) => "glEnable", Cmd::Enable(cap.into());
    /// Turn a capability off.
    fn disable(cap: Capability) => "glDisable", Cmd::Disable(cap.into());
    /// Start a primitive; vertices follow until [`Gl::end`].
    fn begin(mode: Primitive) => "glBegin", Cmd::Begin(mode.into());
    /// End the primitive [`Gl::begin`] started.
    fn end() => "glEnd", Cmd::End;
    /// A vertex (x, y, z), w = 1.
    fn vertex(v: [f32; 3]) => "glVertex3f", Cmd::Vertex([v[0], v[1], v[2], 1.0]);
    /// A vertex in homogeneous coordinates.
    fn vertex4(v: [f32; 4]) => "glVertex4f", Cmd::Vertex(v);
    /// The current normal.
    fn normal(n: [f32; 3]) => "glNormal3f", Cmd::Normal(n);
    /// The current colour (r, g, b, a).
    fn color(c: [f32; 4]) => "glColor4f", Cmd::Color(c);
    /// The current texture coordinates of unit 0 (s, t), r = 0, q = 1.
    fn tex_coord(t: [f32; 2]) => "glTexCoord2f", Cmd::TexCoord(gl::TEXTURE0, [t[0], t[1], 0.0, 1.0]);
    /// The current texture coordinates (s, t, r, q) of unit `unit` (0-based).
    fn multi_tex_coord(unit: u32, t: [f32; 4]) => "glMultiTexCoord4f", Cmd::TexCoord(gl::TEXTURE0 + unit, t);
    /// A rectangle in the z = 0 plane, corners (x1, y1) and (x2, y2).
    fn rect(x1: f32, y1: f32, x2: f32, y2: f32) => "glRectf", Cmd::Rect([x1, y1, x2, y2]);
    /// Select the matrix stack later matrix calls change.
    fn matrix_mode(mode: MatrixMode) => "glMatrixMode", Cmd::MatrixMode(mode.into());
    /// Replace the current matrix with the identity.
    fn load_identity() => "glLoadIdentity", Cmd::LoadIdentity;
    /// Replace the current matrix (column-major, as GL stores it).
    fn load_matrix(m: [f32; 16]) => "glLoadMatrixf", Cmd::LoadMatrix(m);
    /// Multiply the current matrix by `m` (column-major) on the right.
    fn mult_matrix(m: [f32; 16]) => "glMultMatrixf", Cmd::MultMatrix(m);
    /// Multiply by a translation.
    fn translate(x: f32, y: f32, z: f32) => "glTranslatef", Cmd::Translate([x, y, z]);
    /// Multiply by a rotation of `angle` degrees about (x, y, z).
    fn rotate(angle: f32, x: f32, y: f32, z: f32) => "glRotatef", Cmd::Rotate(angle, [x, y, z]);
    /// Multiply by a scale.
    fn scale(x: f32, y: f32, z: f32) => "glScalef", Cmd::Scale([x, y, z]);
    /// Multiply by a parallel projection.
    fn ortho(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) => "glOrtho", Cmd::Ortho([left, right, bottom, top, near, far]);
    /// Multiply by a perspective projection.
    fn frustum(left: f64, right: f64, bottom: f64, top: f64, near: f64, far: f64) => "glFrustum", Cmd::Frustum([left, right, bottom, top, near, far]);
    /// Push the current matrix stack.
    fn push_matrix() => "glPushMatrix", Cmd::PushMatrix;
    /// Pop the current matrix stack.
    fn pop_matrix() => "glPopMatrix", Cmd::PopMatrix;
    /// The viewport rectangle.
    fn viewport(x: i32, y: i32, width: i32, height: i32) => "glViewport", Cmd::Viewport(x, y, width, height);
    /// The depth range window z maps to.
    fn depth_range(near: f64, far: f64) => "glDepthRange", Cmd::DepthRange(near, far);
    /// The scissor rectangle.
    fn scissor(x: i32, y: i32, width: i32, height: i32) => "glScissor", Cmd::Scissor(x, y, width, height);
    /// The colour glClear writes.
    fn clear_color(c: [f32; 4]) => "glClearColor", Cmd::ClearColor(c);
    /// The depth glClear writes.
    fn clear_depth(d: f64) => "glClearDepth", Cmd::ClearDepth(d);
    /// The stencil value glClear writes.
    fn clear_stencil(s: i32) => "glClearStencil", Cmd::ClearStencil(s);
    /// The value glClear writes into the accumulation buffer.
    fn clear_accum(c: [f32; 4]) => "glClearAccum", Cmd::ClearAccum(c);
    /// Clear the buffers of `mask`.
    fn clear(mask: ClearMask) => "glClear", Cmd::Clear(mask.into());
    /// An accumulation buffer operation.
    fn accum(op: AccumOp, value: f32) => "glAccum", Cmd::Accum(op.into(), value);
    /// Flat or smooth shading.
    fn shade_model(mode: ShadeModel) => "glShadeModel", Cmd::ShadeModel(mode.into());
    /// Which material colour follows the current colour while COLOR_MATERIAL is enabled.
    fn color_material(face: Face, mode: ColorMaterialMode) => "glColorMaterial", Cmd::ColorMaterial(face.into(), mode.into());
    /// Which faces are culled.
    fn cull_face(face: Face) => "glCullFace", Cmd::CullFace(face.into());
    /// Which orientation is front-facing.
    fn front_face(dir: FrontFace) => "glFrontFace", Cmd::FrontFace(dir.into());
    /// How polygons of `face` are rasterized.
    fn polygon_mode(face: Face, mode: PolygonMode) => "glPolygonMode", Cmd::PolygonMode(face.into(), mode.into());
    /// The depth offset of polygons.
    fn polygon_offset(factor: f32, units: f32) => "glPolygonOffset", Cmd::PolygonOffset(factor, units);
    /// The width of lines.
    fn line_width(width: f32) => "glLineWidth", Cmd::LineWidth(width);
    /// The size of points.
    fn point_size(size: f32) => "glPointSize", Cmd::PointSize(size);
    /// The depth test's function.
    fn depth_func(func: Func) => "glDepthFunc", Cmd::DepthFunc(func.into());
    /// Whether depth values are written.
    fn depth_mask(write: bool) => "glDepthMask", Cmd::DepthMask(write);
    /// The stencil test of both faces.
    fn stencil_func(func: Func, reference: i32, mask: u32) => "glStencilFunc", Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, func.into(), reference, mask);
    /// The stencil test of `face`.
    fn stencil_func_separate(face: Face, func: Func, reference: i32, mask: u32) => "glStencilFuncSeparate", Cmd::StencilFuncSeparate(face.into(), func.into(), reference, mask);
    /// The stencil operations of both faces (stencil fails, depth fails, both pass).
    fn stencil_op(sfail: StencilOp, dpfail: StencilOp, dppass: StencilOp) => "glStencilOp", Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, sfail.into(), dpfail.into(), dppass.into());
    /// The stencil bits written, both faces.
    fn stencil_mask(mask: u32) => "glStencilMask", Cmd::StencilMaskSeparate(gl::FRONT_AND_BACK, mask);
    /// The alpha test.
    fn alpha_func(func: Func, reference: f32) => "glAlphaFunc", Cmd::AlphaFunc(func.into(), reference);
    /// The blend factors (source, destination) for colour and alpha.
    fn blend_func(src: BlendFactor, dst: BlendFactor) => "glBlendFunc", Cmd::BlendFuncSeparate(src.into(), dst.into(), src.into(), dst.into());
    /// The blend factors, colour and alpha apart.
    fn blend_func_separate(src_rgb: BlendFactor, dst_rgb: BlendFactor, src_alpha: BlendFactor, dst_alpha: BlendFactor) => "glBlendFuncSeparate", Cmd::BlendFuncSeparate(src_rgb.into(), dst_rgb.into(), src_alpha.into(), dst_alpha.into());
    /// The blend equation for colour and alpha.
    fn blend_equation(eq: BlendEquation) => "glBlendEquation", Cmd::BlendEquationSeparate(eq.into(), eq.into());
    /// The constant blend colour.
    fn blend_color(c: [f32; 4]) => "glBlendColor", Cmd::BlendColor(c);
    /// Which colour channels are written.
    fn color_mask(r: bool, g: bool, b: bool, a: bool) => "glColorMask", Cmd::ColorMask([r, g, b, a]);
    /// Push the attribute groups of `mask`.
    fn push_attrib(mask: AttribMask) => "glPushAttrib", Cmd::PushAttrib(mask.into());
    /// Pop the attribute groups last pushed.
    fn pop_attrib() => "glPopAttrib", Cmd::PopAttrib;
    /// Select the texture unit (0-based) later texture state calls change.
    fn active_texture(unit: u32) => "glActiveTexture", Cmd::ActiveTexture(gl::TEXTURE0 + unit);
    /// Bind texture object `name` (0: the default) to `target` of the active unit.
    fn bind_texture(target: TextureTarget, name: u32) => "glBindTexture", Cmd::BindTexture(target.into(), name);
    /// Execute display list `list`.
    fn call_list(list: u32) => "glCallList", Cmd::CallList(list);
    /// The raster position, in object coordinates.
    fn raster_pos(v: [f32; 3]) => "glRasterPos3f", Cmd::RasterPos([v[0], v[1], v[2], 1.0]);
}

calls! {
    /// User clip plane `index` (0–5; GL_INVALID_ENUM from 6 on), in object coordinates
    /// (transformed by the modelview matrix when set).
    fn clip_plane(index: u32, eq: [f64; 4]) => "glClipPlane", Cmd::ClipPlane(gl::CLIP_PLANE0.saturating_add(index), eq);
    /// An implementation hint.
    fn hint(target: HintTarget, mode: HintMode) => "glHint", Cmd::Hint(target.into(), mode.into());
    /// The raster position in window coordinates.
    fn window_pos(p: [f32; 3]) => "glWindowPos3f", Cmd::WindowPos(p);
    /// Copy a rectangle of the read buffer into level `level` of a 2D texture or cube face
    /// (internal format `internal`, no border).
    fn copy_tex_image_2d(target: ImageTarget, level: i32, internal: InternalFormat, x: i32, y: i32, width: i32, height: i32) => "glCopyTexImage2D", Cmd::CopyTex(crate::api::texture::CopyTex {
        dims: 2, sub: false, target: target.into(), level, internal_format: u32::from(internal) as i32,
        border: 0, xoffset: 0, yoffset: 0, x, y, width, height,
    });
}

impl Gl {
    /// A rectangle of the read buffer (window coordinates, rows bottom-up) in `format` and
    /// `ty`, under the current pack modes.
    ///
    /// `glReadPixels`; its errors are returned.
    #[allow(clippy::too_many_arguments)]
    pub fn read_pixels(&mut self, x: i32, y: i32, width: i32, height: i32, format: PixelFormat, ty: PixelType) -> Result<Vec<u8>, GlError> {
        let n = self.ctx.pixel_pack_size(width, height, format.into(), ty.into()).unwrap_or(0);
        let mut out = vec![0u8; n];
        self.ctx.read_pixels(x, y, width, height, format.into(), ty.into(), &mut out);
        self.check("glReadPixels").map(|_| out)
    }

    /// Replace a rectangle of level `level` of a 2D texture or cube face with client pixels
    /// (see [`Gl::tex_image_2d`] for the layout); a short slice is GL_INVALID_VALUE.
    ///
    /// `glTexSubImage2D`; its errors are returned.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image_2d(&mut self, target: ImageTarget, level: i32, x: i32, y: i32, width: i32, height: i32, format: PixelFormat, ty: PixelType, pixels: &[u8]) -> Result<(), GlError> {
        let need = self.ctx.tex_image_unpack_size(width, height, format.into(), ty.into());
        if need.is_some_and(|n| pixels.len() < n) {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glTexSubImage2D" });
        }
        self.ctx.tex_sub_image(2, target.into(), level, x, y, width, height, format.into(), ty.into(), Some(pixels));
        self.check("glTexSubImage2D")
    }

    /// A string of the implementation (GL_VENDOR, GL_RENDERER, GL_VERSION, GL_EXTENSIONS,
    /// GL_SHADING_LANGUAGE_VERSION).
    ///
    /// `glGetString`; its errors are returned.
    pub fn get_string(&mut self, name: StringName) -> Result<&'static str, GlError> {
        let s = self.ctx.get_string(name.into());
        self.check("glGetString")?;
        s.ok_or(GlError { code: ErrorCode::InvalidEnum, call: "glGetString" })
    }
}

impl Gl {
    /// A texture object parameter of the texture bound to `target`.
    ///
    /// `glTexParameter`; its errors are returned.
    pub fn tex_parameter(&mut self, target: TextureTarget, param: TexParam) -> Result<(), GlError> {
        use TexParam as T;
        let (pname, p, vector) = match param {
            T::MinFilter(f) => (gl::TEXTURE_MIN_FILTER, i1(f.into()), false),
            T::MagFilter(f) => (gl::TEXTURE_MAG_FILTER, i1(f.into()), false),
            T::WrapS(w) => (gl::TEXTURE_WRAP_S, i1(w.into()), false),
            T::WrapT(w) => (gl::TEXTURE_WRAP_T, i1(w.into()), false),
            T::WrapR(w) => (gl::TEXTURE_WRAP_R, i1(w.into()), false),
            T::BorderColor(c) => (gl::TEXTURE_BORDER_COLOR, P4::F(c), true),
            T::MinLod(x) => (gl::TEXTURE_MIN_LOD, f1(x), false),
            T::MaxLod(x) => (gl::TEXTURE_MAX_LOD, f1(x), false),
            T::BaseLevel(l) => (gl::TEXTURE_BASE_LEVEL, P4::I([l, 0, 0, 0]), false),
            T::MaxLevel(l) => (gl::TEXTURE_MAX_LEVEL, P4::I([l, 0, 0, 0]), false),
            T::LodBias(x) => (gl::TEXTURE_LOD_BIAS, f1(x), false),
            T::Priority(x) => (gl::TEXTURE_PRIORITY, f1(x), false),
            T::GenerateMipmap(b) => (gl::GENERATE_MIPMAP, i1(b as u32), false),
            T::CompareMode(m) => (gl::TEXTURE_COMPARE_MODE, i1(m.into()), false),
            T::CompareFunc(f) => (gl::TEXTURE_COMPARE_FUNC, i1(f.into()), false),
            T::DepthTextureMode(m) => (gl::DEPTH_TEXTURE_MODE, i1(m.into()), false),
        };
        self.cmd("glTexParameter", Cmd::TexParameter(target.into(), pname, p, vector))
    }

    /// A texture environment setting of the active unit.
    ///
    /// `glTexEnv`; its errors are returned (an argument index above 2 is GL_INVALID_ENUM,
    /// as the GL name it would make is).
    pub fn tex_env(&mut self, param: TexEnv) -> Result<(), GlError> {
        use TexEnv as E;
        let arg = |base: u32, n: usize| if n < 3 { Ok(base + n as u32) } else { Err(GlError { code: ErrorCode::InvalidEnum, call: "glTexEnv" }) };
        let (target, pname, p, vector) = match param {
            E::Mode(m) => (gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, i1(m.into()), false),
            E::Color(c) => (gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, P4::F(c), true),
            E::CombineRgb(op) => (gl::TEXTURE_ENV, gl::COMBINE_RGB, i1(op.into()), false),
            E::CombineAlpha(op) => (gl::TEXTURE_ENV, gl::COMBINE_ALPHA, i1(op.into()), false),
            E::SourceRgb(n, s) => (gl::TEXTURE_ENV, arg(gl::SOURCE0_RGB, n)?, i1(s.into()), false),
            E::SourceAlpha(n, s) => (gl::TEXTURE_ENV, arg(gl::SOURCE0_ALPHA, n)?, i1(s.into()), false),
            E::OperandRgb(n, o) => (gl::TEXTURE_ENV, arg(gl::OPERAND0_RGB, n)?, i1(o.into()), false),
            E::OperandAlpha(n, o) => (gl::TEXTURE_ENV, arg(gl::OPERAND0_ALPHA, n)?, i1(o.into()), false),
            E::RgbScale(x) => (gl::TEXTURE_ENV, gl::RGB_SCALE, f1(x), false),
            E::AlphaScale(x) => (gl::TEXTURE_ENV, gl::ALPHA_SCALE, f1(x), false),
            E::LodBias(x) => (gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, f1(x), false),
            E::CoordReplace(b) => (gl::POINT_SPRITE, gl::COORD_REPLACE, i1(b as u32), false),
        };
        self.cmd("glTexEnv", Cmd::TexEnv { target, pname, p, vector })
    }

    /// A texture coordinate generation setting of the active unit.
    ///
    /// `glTexGen`; its errors are returned.
    pub fn tex_gen(&mut self, coord: TexCoord, param: TexGen) -> Result<(), GlError> {
        let (pname, p, vector) = match param {
            TexGen::Mode(m) => (gl::TEXTURE_GEN_MODE, i1(m.into()), false),
            TexGen::ObjectPlane(v) => (gl::OBJECT_PLANE, P4::F(v), true),
            TexGen::EyePlane(v) => (gl::EYE_PLANE, P4::F(v), true),
        };
        self.cmd("glTexGen", Cmd::TexGen { coord: coord.into(), pname, p, vector })
    }

    /// A parameter of light `index` (0-based; GL_INVALID_ENUM from 8 on).
    ///
    /// `glLight`; its errors are returned.
    pub fn light(&mut self, index: u32, param: LightParam) -> Result<(), GlError> {
        use LightParam as L;
        let (pname, p) = match param {
            L::Ambient(c) => (gl::AMBIENT, P4::F(c)),
            L::Diffuse(c) => (gl::DIFFUSE, P4::F(c)),
            L::Specular(c) => (gl::SPECULAR, P4::F(c)),
            L::Position(v) => (gl::POSITION, P4::F(v)),
            L::SpotDirection(d) => (gl::SPOT_DIRECTION, P4::F([d[0], d[1], d[2], 0.0])),
            L::SpotExponent(x) => (gl::SPOT_EXPONENT, f1(x)),
            L::SpotCutoff(x) => (gl::SPOT_CUTOFF, f1(x)),
            L::ConstantAttenuation(x) => (gl::CONSTANT_ATTENUATION, f1(x)),
            L::LinearAttenuation(x) => (gl::LINEAR_ATTENUATION, f1(x)),
            L::QuadraticAttenuation(x) => (gl::QUADRATIC_ATTENUATION, f1(x)),
        };
        self.cmd("glLight", Cmd::Light(gl::LIGHT0.saturating_add(index), pname, p))
    }

    /// A material parameter of `face`.
    ///
    /// `glMaterial`; its errors are returned.
    pub fn material(&mut self, face: Face, param: MaterialParam) -> Result<(), GlError> {
        use MaterialParam as M;
        let (pname, p) = match param {
            M::Ambient(c) => (gl::AMBIENT, P4::F(c)),
            M::Diffuse(c) => (gl::DIFFUSE, P4::F(c)),
            M::AmbientAndDiffuse(c) => (gl::AMBIENT_AND_DIFFUSE, P4::F(c)),
            M::Specular(c) => (gl::SPECULAR, P4::F(c)),
            M::Emission(c) => (gl::EMISSION, P4::F(c)),
            M::Shininess(x) => (gl::SHININESS, f1(x)),
        };
        self.cmd("glMaterial", Cmd::Material(face.into(), pname, p))
    }

    /// A light model parameter.
    ///
    /// `glLightModel`; its errors are returned.
    pub fn light_model(&mut self, param: LightModel) -> Result<(), GlError> {
        let (pname, p) = match param {
            LightModel::Ambient(c) => (gl::LIGHT_MODEL_AMBIENT, P4::F(c)),
            LightModel::LocalViewer(b) => (gl::LIGHT_MODEL_LOCAL_VIEWER, i1(b as u32)),
            LightModel::TwoSide(b) => (gl::LIGHT_MODEL_TWO_SIDE, i1(b as u32)),
            LightModel::ColorControl(c) => (gl::LIGHT_MODEL_COLOR_CONTROL, i1(c.into())),
        };
        self.cmd("glLightModel", Cmd::LightModel(pname, p))
    }

    /// A fog parameter.
    ///
    /// `glFog`; its errors are returned.
    pub fn fog(&mut self, param: FogParam) -> Result<(), GlError> {
        let (pname, p) = match param {
            FogParam::Mode(m) => (gl::FOG_MODE, i1(m.into())),
            FogParam::Density(x) => (gl::FOG_DENSITY, f1(x)),
            FogParam::Start(x) => (gl::FOG_START, f1(x)),
            FogParam::End(x) => (gl::FOG_END, f1(x)),
            FogParam::Color(c) => (gl::FOG_COLOR, P4::F(c)),
            FogParam::CoordSrc(s) => (gl::FOG_COORD_SRC, i1(s.into())),
        };
        self.cmd("glFog", Cmd::Fog(pname, p))
    }

    /// Whether a capability is on.
    ///
    /// `glIsEnabled`; its errors are returned.
    pub fn is_enabled(&mut self, cap: Capability) -> Result<bool, GlError> {
        let on = self.ctx.is_enabled(cap.into());
        self.check("glIsEnabled").map(|_| on)
    }

    /// `n` unused texture object names.
    ///
    /// `glGenTextures`; its errors are returned.
    pub fn gen_textures(&mut self, n: usize) -> Result<Vec<u32>, GlError> {
        let mut names = vec![0; n];
        self.ctx.gen_textures(i32::try_from(n).unwrap_or(i32::MAX), &mut names);
        self.check("glGenTextures").map(|_| names)
    }

    /// Delete texture objects (unknown names and 0 are ignored).
    ///
    /// `glDeleteTextures`; its errors are returned.
    pub fn delete_textures(&mut self, names: &[u32]) -> Result<(), GlError> {
        self.ctx.delete_textures(i32::try_from(names.len()).unwrap_or(i32::MAX), names);
        self.check("glDeleteTextures")
    }

    /// Specify level `level` of a 2D texture or cube-map face from client pixels (rows
    /// bottom-up, as GL reads them, under the current unpack modes). `pixels` must hold the
    /// whole image: a shorter slice is GL_INVALID_VALUE, and nothing is read.
    ///
    /// `glTexImage2D`; its errors are returned.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image_2d(&mut self, target: ImageTarget, level: i32, internal: InternalFormat, width: i32, height: i32, format: PixelFormat, ty: PixelType, pixels: &[u8]) -> Result<(), GlError> {
        let need = self.ctx.tex_image_unpack_size(width, height, format.into(), ty.into());
        if need.is_some_and(|n| pixels.len() < n) {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glTexImage2D" });
        }
        self.ctx.tex_image(2, target.into(), level, u32::from(internal) as i32, width, height, 0, format.into(), ty.into(), Some(pixels));
        self.check("glTexImage2D")
    }

    /// Specify level `level` of a 1D texture (see [`Gl::tex_image_2d`]).
    ///
    /// `glTexImage1D`; its errors are returned.
    pub fn tex_image_1d(&mut self, level: i32, internal: InternalFormat, width: i32, format: PixelFormat, ty: PixelType, pixels: &[u8]) -> Result<(), GlError> {
        let need = self.ctx.tex_image_unpack_size(width, 1, format.into(), ty.into());
        if need.is_some_and(|n| pixels.len() < n) {
            return Err(GlError { code: ErrorCode::InvalidValue, call: "glTexImage1D" });
        }
        self.ctx.tex_image(1, gl::TEXTURE_1D, level, u32::from(internal) as i32, width, 1, 0, format.into(), ty.into(), Some(pixels));
        self.check("glTexImage1D")
    }

    /// Generate every mipmap level of the texture bound to `target` from its base level.
    ///
    /// `glGenerateMipmap`; its errors are returned.
    pub fn generate_mipmap(&mut self, target: TextureTarget) -> Result<(), GlError> {
        self.ctx.generate_mipmap(target.into());
        self.check("glGenerateMipmap")
    }

    /// `range` consecutive unused display-list names; the first is returned (0 when `range`
    /// is 0).
    ///
    /// `glGenLists`; its errors are returned.
    pub fn gen_lists(&mut self, range: u32) -> Result<u32, GlError> {
        let first = self.ctx.gen_lists(i32::try_from(range).unwrap_or(i32::MAX));
        self.check("glGenLists").map(|_| first)
    }

    /// Start compiling display list `list`; later calls are recorded until
    /// [`Gl::end_list`].
    ///
    /// `glNewList`; its errors are returned.
    pub fn new_list(&mut self, list: u32, mode: ListMode) -> Result<(), GlError> {
        self.ctx.new_list(list, mode.into());
        self.check("glNewList")
    }

    /// End the display list [`Gl::new_list`] started.
    ///
    /// `glEndList`; its errors are returned.
    pub fn end_list(&mut self) -> Result<(), GlError> {
        self.ctx.end_list();
        self.check("glEndList")
    }

    /// Delete display lists `first` .. `first + range`.
    ///
    /// `glDeleteLists`; its errors are returned.
    pub fn delete_lists(&mut self, first: u32, range: u32) -> Result<(), GlError> {
        self.ctx.delete_lists(first, i32::try_from(range).unwrap_or(i32::MAX));
        self.check("glDeleteLists")
    }

    /// Render everything pending (the frame is then complete in [`Gl::context`]'s
    /// framebuffer).
    ///
    /// `glFinish`; its errors are returned.
    pub fn finish(&mut self) -> Result<(), GlError> {
        self.ctx.finish();
        self.check("glFinish")
    }

    /// The colour of pixel (x, y) as RGBA8, y counted from the bottom row (window
    /// coordinates); `None` outside the buffer.
    pub fn pixel(&mut self, x: u32, y: u32) -> Option<[u8; 4]> {
        self.ctx.framebuffer().pixel(x, y)
    }

    /// The colour buffer as RGBA8 rows, top row first (as image files store them).
    pub fn read_rgba(&mut self) -> (u32, u32, Vec<u8>) {
        let fb = self.ctx.framebuffer();
        (fb.width(), fb.height(), fb.rgba_top_down())
    }
}
