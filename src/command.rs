//! The command table: every GL command that may be compiled into a display list (§5.4),
//! in one canonical form. Immediate execution and display-list playback both go through
//! [`Context::submit`] → [`Context::execute`], so they cannot diverge.
//!
//! The C layer converts each gl* variant (f/d/i/s/b/ub, v) to its canonical form here;
//! GL semantics (validation, errors, state changes) live in `crate::api`.
//!
//! The table is one `commands!` row per command (below): the variant, its legality inside
//! glBegin/glEnd, whether it may touch pixels, and its handler are written once, and the
//! macro makes [`Cmd`], [`Cmd::allowed_in_begin`], [`Cmd::needs_framebuffer`] and the
//! dispatch of [`Context::execute`] from them.

use crate::context::Context;
use crate::error::GlResult;

/// Up to four parameters given as floats or as integers (glLightiv and friends convert
/// integer colours differently from integer positions, so the form is kept).
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum P4 {
    /// Float values (the …f and …fv forms).
    F([f32; 4]),
    /// Integer values (the …i and …iv forms).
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

/// The command table, one row per command:
/// `Name(field: Type, …) [begin|outside, state|pixels] => handler,` (or `Name { … }`, or a
/// bare `Name`). The row makes the [`Cmd`] variant (its doc comments above it), its legality
/// between glBegin and glEnd (`begin`: allowed there, §2.6.3; `outside`: INVALID_OPERATION),
/// whether it leaves the framebuffer's pixels alone (`state`: the deferred spans need not be
/// rendered first; `pixels`: they must, see [`Cmd::needs_framebuffer`]) and its handler, an
/// expression on the context `ctx` and the fields — so the variant, recording, replay and
/// the flags cannot drift apart.
macro_rules! commands {
    (
        $ctx:ident;
        $(
            $(#[$m:meta])*
            $name:ident $( ( $($f:ident : $t:ty),* $(,)? ) )? $( { $($sf:ident : $st:ty),* $(,)? } )?
            [$where:ident, $fb:ident] => $handler:expr
        ),* $(,)?
    ) => {
        /// A GL command in canonical form (the module note): what [`Context::submit`]
        /// executes and display lists record. Each variant is the GL command of its name.
        #[derive(Clone, Debug, PartialEq)]
        pub enum Cmd {
            $( #[doc = concat!("`gl", stringify!($name), "`.")] $(#[$m])* $name $( ( $($t),* ) )? $( { $( #[doc = concat!("The `", stringify!($sf), "` argument.")] $sf: $st),* } )?, )*
        }

        impl Cmd {
            /// Commands allowed between glBegin and glEnd (§2.6.3).
            pub fn allowed_in_begin(&self) -> bool {
                match self {
                    $( Cmd::$name { .. } => commands!(@begin $where), )*
                }
            }

            /// Whether the command reads or writes framebuffer pixels other than by drawing,
            /// so that deferred spans (`fragment::deferred`) must be rendered before it runs.
            /// Only the rows marked `state` (known to touch state alone, or to draw through
            /// the queue) say no.
            pub fn needs_framebuffer(&self) -> bool {
                match self {
                    $( Cmd::$name { .. } => commands!(@pixels $fb), )*
                }
            }
        }

        impl Context {
            fn execute_inner(&mut self, cmd: Cmd) -> GlResult {
                let $ctx = self;
                match cmd {
                    $( Cmd::$name $( ( $($f),* ) )? $( { $($sf),* } )? => $handler, )*
                }
            }
        }
    };
    (@begin begin) => { true };
    (@begin outside) => { false };
    (@pixels state) => { false };
    (@pixels pixels) => { true };
}

commands! {
    ctx;
    // --- vertex specification (§2.6–2.7): allowed between Begin and End
    Begin(mode: u32) [outside, state] => ctx.begin(mode),
    End [begin, state] => ctx.end(),
    Vertex(v: [f32; 4]) [begin, state] => {
        ctx.vertex(v);
        Ok(())
    },
    Normal(n: [f32; 3]) [begin, state] => {
        ctx.st.current.normal = n;
        Ok(())
    },
    Color(c: [f32; 4]) [begin, state] => ctx.color(c),
    /// glMultiTexCoord(target, …); glTexCoord is unit TEXTURE0.
    TexCoord(unit: u32, t: [f32; 4]) [begin, state] => ctx.tex_coord(unit, t),
    EdgeFlag(e: bool) [begin, state] => {
        ctx.st.current.edge_flag = e;
        Ok(())
    },
    /// glSecondaryColor3 (r, g, b), integers already normalised (Table 2.9).
    SecondaryColor(c: [f32; 3]) [begin, state] => {
        ctx.st.current.secondary = [c[0], c[1], c[2], 1.0];
        Ok(())
    },
    /// glFogCoord.
    FogCoord(f: f32) [begin, state] => {
        ctx.st.current.fog_coord = f;
        Ok(())
    },
    /// glIndex: the current colour index (no effect on drawing in an RGBA context).
    Index(i: f32) [begin, state] => {
        ctx.st.current.index = i;
        Ok(())
    },
    Material(face: u32, pname: u32, p: P4) [begin, state] => ctx.material(face, pname, p),
    CallList(l: u32) [begin, state] => ctx.call_list(l),
    /// glCallLists: list names before adding the list base, which applies at execution.
    CallLists(ls: Vec<u32>) [begin, state] => ctx.call_lists(&ls),
    // --- everything else: INVALID_OPERATION between Begin and End
    Rect(r: [f32; 4]) [outside, state] => ctx.rect(r),
    Enable(cap: u32) [outside, state] => ctx.set_enabled(cap, true),
    Disable(cap: u32) [outside, state] => ctx.set_enabled(cap, false),
    MatrixMode(m: u32) [outside, state] => ctx.matrix_mode(m),
    LoadIdentity [outside, state] => ctx.load_identity(),
    LoadMatrix(m: [f32; 16]) [outside, state] => ctx.load_matrix(m),
    MultMatrix(m: [f32; 16]) [outside, state] => ctx.mult_matrix(m),
    Translate(v: [f32; 3]) [outside, state] => ctx.translate(v),
    Rotate(a: f32, v: [f32; 3]) [outside, state] => ctx.rotate(a, v),
    Scale(v: [f32; 3]) [outside, state] => ctx.scale(v),
    Frustum(p: [f64; 6]) [outside, state] => ctx.frustum(p),
    Ortho(p: [f64; 6]) [outside, state] => ctx.ortho(p),
    PushMatrix [outside, state] => ctx.push_matrix(),
    PopMatrix [outside, state] => ctx.pop_matrix(),
    Viewport(x: i32, y: i32, w: i32, h: i32) [outside, state] => ctx.viewport(x, y, w, h),
    DepthRange(n: f64, f: f64) [outside, state] => ctx.depth_range(n, f),
    ClipPlane(p: u32, eq: [f64; 4]) [outside, state] => ctx.clip_plane(p, eq),
    ShadeModel(m: u32) [outside, state] => ctx.shade_model(m),
    Light(l: u32, pname: u32, p: P4) [outside, state] => ctx.light(l, pname, p),
    LightModel(pname: u32, p: P4) [outside, state] => ctx.light_model(pname, p),
    ColorMaterial(face: u32, mode: u32) [outside, state] => ctx.color_material(face, mode),
    CullFace(m: u32) [outside, state] => ctx.cull_face(m),
    FrontFace(m: u32) [outside, state] => ctx.front_face(m),
    PolygonMode(face: u32, mode: u32) [outside, state] => ctx.polygon_mode(face, mode),
    PolygonOffset(f: f32, u: f32) [outside, state] => ctx.polygon_offset(f, u),
    LineWidth(w: f32) [outside, state] => ctx.line_width(w),
    LineStipple(factor: i32, pattern: u16) [outside, state] => ctx.line_stipple(factor, pattern),
    PointSize(s: f32) [outside, state] => ctx.point_size(s),
    /// `glPointParameter{f,i}[v](pname, …)`; `vector`: a …v form (only those take the
    /// attenuation's three values).
    PointParameter { pname: u32, p: P4, vector: bool } [outside, state] => ctx.point_parameter(pname, p, vector),
    DepthFunc(f: u32) [outside, state] => ctx.depth_func(f),
    DepthMask(m: bool) [outside, state] => ctx.depth_mask(m),
    ClearDepth(d: f64) [outside, state] => ctx.clear_depth(d),
    StencilFuncSeparate(face: u32, f: u32, r: i32, m: u32) [outside, state] => ctx.stencil_func_separate(face, f, r, m),
    StencilOpSeparate(face: u32, a: u32, b: u32, c: u32) [outside, state] => ctx.stencil_op_separate(face, a, b, c),
    StencilMaskSeparate(face: u32, m: u32) [outside, state] => ctx.stencil_mask_separate(face, m),
    ClearStencil(s: i32) [outside, state] => ctx.clear_stencil(s),
    AlphaFunc(f: u32, r: f32) [outside, state] => ctx.alpha_func(f, r),
    BlendFuncSeparate(a: u32, b: u32, c: u32, d: u32) [outside, state] => ctx.blend_func_separate(a, b, c, d),
    BlendEquationSeparate(a: u32, b: u32) [outside, state] => ctx.blend_equation_separate(a, b),
    BlendColor(c: [f32; 4]) [outside, state] => ctx.blend_color(c),
    LogicOp(op: u32) [outside, state] => ctx.logic_op(op),
    ClearIndex(i: f32) [outside, state] => ctx.clear_index(i),
    IndexMask(m: u32) [outside, state] => ctx.index_mask(m),
    InitNames [outside, state] => ctx.init_names(),
    LoadName(n: u32) [outside, state] => ctx.load_name(n),
    PushName(n: u32) [outside, state] => ctx.push_name(n),
    PopName [outside, state] => ctx.pop_name(),
    ColorMask(m: [bool; 4]) [outside, state] => ctx.color_mask(m),
    ClearColor(c: [f32; 4]) [outside, state] => ctx.clear_color(c),
    Scissor(x: i32, y: i32, w: i32, h: i32) [outside, state] => ctx.scissor(x, y, w, h),
    Fog(pname: u32, p: P4) [outside, state] => ctx.fog(pname, p),
    Hint(t: u32, m: u32) [outside, state] => ctx.hint(t, m),
    Clear(mask: u32) [outside, state] => ctx.clear(mask),
    ClearAccum(c: [f32; 4]) [outside, state] => ctx.clear_accum(c),
    Accum(op: u32, v: f32) [outside, state] => ctx.accum(op, v),
    ListBase(b: u32) [outside, state] => {
        ctx.st.list_base = b;
        Ok(())
    },
    PushAttrib(mask: u32) [outside, state] => ctx.push_attrib(mask),
    PopAttrib [outside, state] => ctx.pop_attrib(),
    DrawBuffer(b: u32) [outside, state] => ctx.draw_buffer(b),
    /// glDrawBuffers(n, bufs): n as given, the entries when 0 ≤ n ≤ MAX_DRAW_BUFFERS.
    DrawBuffers(n: i32, bufs: Vec<u32>) [outside, state] => ctx.draw_buffers(n, &bufs),
    ReadBuffer(b: u32) [outside, state] => ctx.read_buffer(b),
    ActiveTexture(t: u32) [outside, state] => ctx.active_texture(t),
    /// glTexGen*(coord, pname, …); `vector`: a …v form (only those take the planes).
    /// The eye plane is transformed when the command executes (`api::texgen`).
    TexGen { coord: u32, pname: u32, p: P4, vector: bool } [outside, state] => ctx.tex_gen(coord, pname, p, vector),
    /// glTexEnv*(target, pname, …); `vector`: a …v form (only those take the colour).
    TexEnv { target: u32, pname: u32, p: P4, vector: bool } [outside, state] => ctx.tex_env(target, pname, p, vector),
    /// glRasterPos: object coordinates (x, y, z, w).
    RasterPos(v: [f32; 4]) [outside, state] => ctx.raster_pos(v),
    /// glWindowPos: window coordinates (x, y, z).
    WindowPos(p: [f32; 3]) [outside, state] => ctx.window_pos(p),
    /// glBitmap with its bits already unpacked (`Context::bitmap` makes it).
    Bitmap(img: std::sync::Arc<crate::raster::bitmap::BitmapImage>) [outside, state] => ctx.draw_bitmap(&img),
    // --- textures (api/texture.rs)
    /// glBindTexture(target, name).
    BindTexture(t: u32, name: u32) [outside, state] => ctx.bind_texture(t, name),
    /// glTexParameter(target, pname, value(s), vector form?).
    TexParameter(t: u32, pname: u32, p: P4, v: bool) [outside, state] => ctx.tex_parameter(t, pname, p, v),
    /// glPrioritizeTextures: (name, priority) pairs.
    PrioritizeTextures(p: Vec<(u32, f32)>) [outside, state] => ctx.prioritize_textures(&p),
    /// glTexImage1D/2D with the client pixels already unpacked (`Context::tex_image`).
            // Texture images may be a bound framebuffer's attachments: changed parked
            // (`api/framebuffers.rs`).
    TexImage(img: std::sync::Arc<crate::api::texture::TexImage>) [outside, state] => ctx.with_parked(|c| c.exec_tex_image(&img)),
    /// glTexSubImage1D/2D with the pixels already unpacked (`Context::tex_sub_image`).
    TexSubImage(s: std::sync::Arc<crate::api::texture::TexSubImage>) [outside, state] => ctx.with_parked(|c| c.exec_tex_sub_image(&s)),
    /// glCopyTexImage1D/2D and glCopyTexSubImage1D/2D (these read the framebuffer).
    CopyTex(c: crate::api::texture::CopyTex) [outside, pixels] => ctx.with_parked(|ctx| ctx.exec_copy_tex(&c)),
    // --- occlusion queries (api/query.rs)
    /// glBeginQuery(target, id).
    BeginQuery(t: u32, id: u32) [outside, state] => ctx.begin_query(t, id),
    /// glEndQuery(target).
    EndQuery(t: u32) [outside, state] => ctx.end_query(t),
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
            self.record(crate::error::ErrorCode::InvalidOperation);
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
}
