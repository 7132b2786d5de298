//! The command table: every GL command that may be compiled into a display list (§5.4),
//! in one canonical form. Immediate execution and display-list playback both go through
//! [`Context::submit`] → [`Context::execute`], so they cannot diverge.
//!
//! The C layer converts each gl* variant (f/d/i/s/b/ub, v) to its canonical form here;
//! GL semantics (validation, errors, state changes) live in `crate::api`.

use crate::context::Context;
use crate::error::GlResult;

/// Up to four parameters given as floats or as integers (glLightiv and friends convert
/// integer colours differently from integer positions, so the form is kept).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum P4 {
    F([f32; 4]),
    I([i32; 4]),
}

impl P4 {
    /// Components as floats, integers converted directly (positions, exponents, …).
    pub fn floats(&self) -> [f32; 4] {
        match *self {
            P4::F(f) => f,
            P4::I(i) => i.map(|x| x as f32),
        }
    }
    /// Components as floats, integers mapped to [-1, 1] as colours are (§2.14.2, Table 2.9).
    pub fn colors(&self) -> [f32; 4] {
        match *self {
            P4::F(f) => f,
            P4::I(i) => i.map(crate::convert::int_to_float),
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Cmd {
    // --- vertex specification (§2.6–2.7): allowed between Begin and End
    Begin(u32),
    End,
    Vertex([f32; 4]),
    Normal([f32; 3]),
    Color([f32; 4]),
    /// glMultiTexCoord(target, …); glTexCoord is unit TEXTURE0.
    TexCoord(u32, [f32; 4]),
    EdgeFlag(bool),
    /// glSecondaryColor3 (r, g, b), integers already normalised (Table 2.9).
    SecondaryColor([f32; 3]),
    /// glFogCoord.
    FogCoord(f32),
    Material(u32, u32, P4),
    CallList(u32),
    /// glCallLists: list names before adding the list base, which applies at execution.
    CallLists(Vec<u32>),
    // --- everything else: INVALID_OPERATION between Begin and End
    Rect([f32; 4]),
    Enable(u32),
    Disable(u32),
    MatrixMode(u32),
    LoadIdentity,
    LoadMatrix([f32; 16]),
    MultMatrix([f32; 16]),
    Translate([f32; 3]),
    Rotate(f32, [f32; 3]),
    Scale([f32; 3]),
    Frustum([f64; 6]),
    Ortho([f64; 6]),
    PushMatrix,
    PopMatrix,
    Viewport(i32, i32, i32, i32),
    DepthRange(f64, f64),
    ClipPlane(u32, [f64; 4]),
    ShadeModel(u32),
    Light(u32, u32, P4),
    LightModel(u32, P4),
    ColorMaterial(u32, u32),
    CullFace(u32),
    FrontFace(u32),
    PolygonMode(u32, u32),
    PolygonOffset(f32, f32),
    LineWidth(f32),
    PointSize(f32),
    /// glPointParameter{f,i}[v](pname, …); `vector`: a …v form (only those take the
    /// attenuation's three values).
    PointParameter { pname: u32, p: P4, vector: bool },
    DepthFunc(u32),
    DepthMask(bool),
    ClearDepth(f64),
    StencilFuncSeparate(u32, u32, i32, u32),
    StencilOpSeparate(u32, u32, u32, u32),
    StencilMaskSeparate(u32, u32),
    ClearStencil(i32),
    AlphaFunc(u32, f32),
    BlendFuncSeparate(u32, u32, u32, u32),
    BlendEquationSeparate(u32, u32),
    BlendColor([f32; 4]),
    ColorMask([bool; 4]),
    ClearColor([f32; 4]),
    Scissor(i32, i32, i32, i32),
    Fog(u32, P4),
    Hint(u32, u32),
    Clear(u32),
    ClearAccum([f32; 4]),
    Accum(u32, f32),
    ListBase(u32),
    PushAttrib(u32),
    PopAttrib,
    DrawBuffer(u32),
    /// glDrawBuffers(n, bufs): n as given, the entries when 0 ≤ n ≤ MAX_DRAW_BUFFERS.
    DrawBuffers(i32, Vec<u32>),
    ReadBuffer(u32),
    ActiveTexture(u32),
    /// glTexGen*(coord, pname, …); `vector`: a …v form (only those take the planes).
    /// The eye plane is transformed when the command executes (`api::texgen`).
    TexGen { coord: u32, pname: u32, p: P4, vector: bool },
    /// glTexEnv*(target, pname, …); `vector`: a …v form (only those take the colour).
    TexEnv { target: u32, pname: u32, p: P4, vector: bool },
    /// glRasterPos: object coordinates (x, y, z, w).
    RasterPos([f32; 4]),
    /// glWindowPos: window coordinates (x, y, z).
    WindowPos([f32; 3]),
    /// glBitmap with its bits already unpacked (`Context::bitmap` makes it).
    Bitmap(std::rc::Rc<crate::raster::bitmap::BitmapImage>),
    // --- textures (api/texture.rs)
    /// glBindTexture(target, name).
    BindTexture(u32, u32),
    /// glTexParameter(target, pname, value(s), vector form?).
    TexParameter(u32, u32, P4, bool),
    /// glPrioritizeTextures: (name, priority) pairs.
    PrioritizeTextures(Vec<(u32, f32)>),
    /// glTexImage1D/2D with the client pixels already unpacked (`Context::tex_image`).
    TexImage(std::rc::Rc<crate::api::texture::TexImage>),
    /// glTexSubImage1D/2D with the pixels already unpacked (`Context::tex_sub_image`).
    TexSubImage(std::rc::Rc<crate::api::texture::TexSubImage>),
    /// glCopyTexImage1D/2D and glCopyTexSubImage1D/2D (these read the framebuffer).
    CopyTex(crate::api::texture::CopyTex),
    // --- occlusion queries (api/query.rs)
    /// glBeginQuery(target, id).
    BeginQuery(u32, u32),
    /// glEndQuery(target).
    EndQuery(u32),
}

impl Cmd {
    /// Commands allowed between glBegin and glEnd (§2.6.3).
    pub fn allowed_in_begin(&self) -> bool {
        matches!(
            self,
            Cmd::End
                | Cmd::Vertex(_)
                | Cmd::Normal(_)
                | Cmd::Color(_)
                | Cmd::TexCoord(..)
                | Cmd::EdgeFlag(_)
                | Cmd::SecondaryColor(_)
                | Cmd::FogCoord(_)
                | Cmd::Material(..)
                | Cmd::CallList(_)
                | Cmd::CallLists(_)
        )
    }

    /// Whether the command reads or writes framebuffer pixels other than by drawing, so
    /// that deferred spans (`fragment::deferred`) must be rendered before it runs. Only
    /// commands known to touch state alone (or to draw) say no; any other command, including
    /// one added later, flushes.
    pub fn needs_framebuffer(&self) -> bool {
        !matches!(
            self,
            Cmd::Begin(_)
                | Cmd::End
                | Cmd::Vertex(_)
                | Cmd::Normal(_)
                | Cmd::Color(_)
                | Cmd::TexCoord(..)
                | Cmd::EdgeFlag(_)
                | Cmd::SecondaryColor(_)
                | Cmd::FogCoord(_)
                | Cmd::Material(..)
                | Cmd::CallList(_)
                | Cmd::CallLists(_)
                | Cmd::Rect(_)
                | Cmd::Enable(_)
                | Cmd::Disable(_)
                | Cmd::MatrixMode(_)
                | Cmd::LoadIdentity
                | Cmd::LoadMatrix(_)
                | Cmd::MultMatrix(_)
                | Cmd::Translate(_)
                | Cmd::Rotate(..)
                | Cmd::Scale(_)
                | Cmd::Frustum(_)
                | Cmd::Ortho(_)
                | Cmd::PushMatrix
                | Cmd::PopMatrix
                | Cmd::Viewport(..)
                | Cmd::DepthRange(..)
                | Cmd::ClipPlane(..)
                | Cmd::ShadeModel(_)
                | Cmd::Light(..)
                | Cmd::LightModel(..)
                | Cmd::ColorMaterial(..)
                | Cmd::CullFace(_)
                | Cmd::FrontFace(_)
                | Cmd::PolygonMode(..)
                | Cmd::PolygonOffset(..)
                | Cmd::LineWidth(_)
                | Cmd::PointSize(_)
                | Cmd::PointParameter { .. }
                | Cmd::DepthFunc(_)
                | Cmd::DepthMask(_)
                | Cmd::ClearDepth(_)
                | Cmd::StencilFuncSeparate(..)
                | Cmd::StencilOpSeparate(..)
                | Cmd::StencilMaskSeparate(..)
                | Cmd::ClearStencil(_)
                | Cmd::AlphaFunc(..)
                | Cmd::BlendFuncSeparate(..)
                | Cmd::BlendEquationSeparate(..)
                | Cmd::BlendColor(_)
                | Cmd::ColorMask(_)
                | Cmd::ClearColor(_)
                | Cmd::Scissor(..)
                | Cmd::Fog(..)
                | Cmd::Hint(..)
                // Clears (accumulation buffer included) and glAccum join the queue.
                | Cmd::Clear(_)
                | Cmd::ClearAccum(_)
                | Cmd::Accum(..)
                | Cmd::ListBase(_)
                | Cmd::PushAttrib(_)
                | Cmd::PopAttrib
                | Cmd::DrawBuffer(_)
                | Cmd::DrawBuffers(..)
                | Cmd::ReadBuffer(_)
                | Cmd::ActiveTexture(_)
                | Cmd::TexGen { .. }
                | Cmd::TexEnv { .. }
                | Cmd::RasterPos(_)
                | Cmd::WindowPos(_)
                // Bitmaps are drawn through the queue like primitives.
                | Cmd::Bitmap(_)
                // Texture state and images: queued draws keep their own Arc'd levels.
                | Cmd::BindTexture(..)
                | Cmd::TexParameter(..)
                | Cmd::PrioritizeTextures(_)
                | Cmd::TexImage(_)
                | Cmd::TexSubImage(_)
                // Queued draws keep the counter of the query active when they were drawn.
                | Cmd::BeginQuery(..)
                | Cmd::EndQuery(_)
        )
    }
}

impl Context {
    /// Entry point of every listable command: compile it, execute it, or both (glNewList mode).
    pub fn submit(&mut self, cmd: Cmd) {
        if self.lists.compiling() {
            let execute = self.lists.compile_and_execute();
            if execute {
                self.lists.record(cmd.clone());
                self.execute(cmd);
            } else {
                self.lists.record(cmd);
            }
        } else {
            self.execute(cmd);
        }
    }

    /// Execute one command, recording the GL error it raises.
    pub fn execute(&mut self, cmd: Cmd) {
        if self.in_begin() && !cmd.allowed_in_begin() {
            self.record(crate::error::GlError::InvalidOperation);
            return;
        }
        if cmd.needs_framebuffer() {
            self.flush_deferred();
        }
        let r = self.execute_inner(cmd);
        if let Err(e) = r {
            self.record(e);
        }
    }

    fn execute_inner(&mut self, cmd: Cmd) -> GlResult {
        match cmd {
            Cmd::Begin(mode) => self.begin(mode),
            Cmd::End => self.end(),
            Cmd::Vertex(v) => {
                self.vertex(v);
                Ok(())
            }
            Cmd::Normal(n) => {
                self.st.current.normal = n;
                Ok(())
            }
            Cmd::Color(c) => self.color(c),
            Cmd::TexCoord(unit, t) => self.tex_coord(unit, t),
            Cmd::EdgeFlag(e) => {
                self.st.current.edge_flag = e;
                Ok(())
            }
            Cmd::SecondaryColor([r, g, b]) => {
                self.st.current.secondary = [r, g, b, 1.0];
                Ok(())
            }
            Cmd::FogCoord(f) => {
                self.st.current.fog_coord = f;
                Ok(())
            }
            Cmd::Material(face, pname, p) => self.material(face, pname, p),
            Cmd::CallList(l) => self.call_list(l),
            Cmd::CallLists(ls) => self.call_lists(&ls),
            Cmd::Rect(r) => self.rect(r),
            Cmd::Enable(cap) => self.set_enabled(cap, true),
            Cmd::Disable(cap) => self.set_enabled(cap, false),
            Cmd::MatrixMode(m) => self.matrix_mode(m),
            Cmd::LoadIdentity => self.load_identity(),
            Cmd::LoadMatrix(m) => self.load_matrix(m),
            Cmd::MultMatrix(m) => self.mult_matrix(m),
            Cmd::Translate(v) => self.translate(v),
            Cmd::Rotate(a, v) => self.rotate(a, v),
            Cmd::Scale(v) => self.scale(v),
            Cmd::Frustum(p) => self.frustum(p),
            Cmd::Ortho(p) => self.ortho(p),
            Cmd::PushMatrix => self.push_matrix(),
            Cmd::PopMatrix => self.pop_matrix(),
            Cmd::Viewport(x, y, w, h) => self.viewport(x, y, w, h),
            Cmd::DepthRange(n, f) => self.depth_range(n, f),
            Cmd::ClipPlane(p, eq) => self.clip_plane(p, eq),
            Cmd::ShadeModel(m) => self.shade_model(m),
            Cmd::Light(l, pname, p) => self.light(l, pname, p),
            Cmd::LightModel(pname, p) => self.light_model(pname, p),
            Cmd::ColorMaterial(face, mode) => self.color_material(face, mode),
            Cmd::CullFace(m) => self.cull_face(m),
            Cmd::FrontFace(m) => self.front_face(m),
            Cmd::PolygonMode(face, mode) => self.polygon_mode(face, mode),
            Cmd::PolygonOffset(f, u) => self.polygon_offset(f, u),
            Cmd::LineWidth(w) => self.line_width(w),
            Cmd::PointSize(s) => self.point_size(s),
            Cmd::PointParameter { pname, p, vector } => self.point_parameter(pname, p, vector),
            Cmd::DepthFunc(f) => self.depth_func(f),
            Cmd::DepthMask(m) => self.depth_mask(m),
            Cmd::ClearDepth(d) => self.clear_depth(d),
            Cmd::StencilFuncSeparate(face, f, r, m) => self.stencil_func_separate(face, f, r, m),
            Cmd::StencilOpSeparate(face, a, b, c) => self.stencil_op_separate(face, a, b, c),
            Cmd::StencilMaskSeparate(face, m) => self.stencil_mask_separate(face, m),
            Cmd::ClearStencil(s) => self.clear_stencil(s),
            Cmd::AlphaFunc(f, r) => self.alpha_func(f, r),
            Cmd::BlendFuncSeparate(a, b, c, d) => self.blend_func_separate(a, b, c, d),
            Cmd::BlendEquationSeparate(a, b) => self.blend_equation_separate(a, b),
            Cmd::BlendColor(c) => self.blend_color(c),
            Cmd::ColorMask(m) => self.color_mask(m),
            Cmd::ClearColor(c) => self.clear_color(c),
            Cmd::Scissor(x, y, w, h) => self.scissor(x, y, w, h),
            Cmd::Fog(pname, p) => self.fog(pname, p),
            Cmd::Hint(t, m) => self.hint(t, m),
            Cmd::Clear(mask) => self.clear(mask),
            Cmd::ClearAccum(c) => self.clear_accum(c),
            Cmd::Accum(op, v) => self.accum(op, v),
            Cmd::ListBase(b) => {
                self.st.list_base = b;
                Ok(())
            }
            Cmd::PushAttrib(mask) => self.push_attrib(mask),
            Cmd::PopAttrib => self.pop_attrib(),
            Cmd::DrawBuffer(b) => self.draw_buffer(b),
            Cmd::DrawBuffers(n, bufs) => self.draw_buffers(n, &bufs),
            Cmd::ReadBuffer(b) => self.read_buffer(b),
            Cmd::ActiveTexture(t) => self.active_texture(t),
            Cmd::TexGen { coord, pname, p, vector } => self.tex_gen(coord, pname, p, vector),
            Cmd::TexEnv { target, pname, p, vector } => self.tex_env(target, pname, p, vector),
            Cmd::RasterPos(v) => self.raster_pos(v),
            Cmd::WindowPos(p) => self.window_pos(p),
            Cmd::Bitmap(img) => self.draw_bitmap(&img),
            Cmd::BindTexture(t, name) => self.bind_texture(t, name),
            Cmd::TexParameter(t, pname, p, v) => self.tex_parameter(t, pname, p, v),
            Cmd::PrioritizeTextures(p) => self.prioritize_textures(&p),
            // Texture images may be a bound framebuffer's attachments: changed parked
            // (`api/framebuffers.rs`).
            Cmd::TexImage(img) => self.with_parked(|c| c.exec_tex_image(&img)),
            Cmd::TexSubImage(s) => self.with_parked(|c| c.exec_tex_sub_image(&s)),
            Cmd::CopyTex(c) => self.with_parked(|ctx| ctx.exec_copy_tex(&c)),
            Cmd::BeginQuery(t, id) => self.begin_query(t, id),
            Cmd::EndQuery(t) => self.end_query(t),
        }
    }
}
