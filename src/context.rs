//! The GL context: state, framebuffer, vertex assembly, display lists and the error flag.
//!
//! `Context` is the safe Rust face of glemu. Every GL entry point is a method: listable
//! commands go through [`Context::submit`] (see `command.rs`), queries and client-side
//! calls are plain methods in `crate::api`. Nothing here touches raw pointers: the C layer
//! turns pointers into slices before it calls in.

use crate::derived::Derived;
use crate::error::ErrorCode;
use crate::framebuffer::{FbConfig, Framebuffer};
use crate::matrix::MatrixStacks;
use crate::state::{ClientState, State};
use crate::vertex::assemble::Assembler;
use crate::vertex::lists::DisplayLists;
use crate::state::dirty::Dirty;

/// What a context is created with (OSMesaCreateContextExt's arguments).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ContextConfig {
    /// Depth buffer bits (0: none; 16, 24 or 32).
    pub depth_bits: u32,
    /// Stencil buffer bits (0: none, or 8).
    pub stencil_bits: u32,
    /// Accumulation buffer bits per channel (0: none).
    pub accum_bits: u32,
    /// How the accumulation buffer computes (float, or Mesa's SNORM16 exactly; `crate::accum`).
    pub accum_mode: crate::accum::AccumMode,
}

impl Default for ContextConfig {
    fn default() -> Self {
        ContextConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0, accum_mode: crate::accum::AccumMode::Float }
    }
}

/// A GL context with its framebuffer: the raw API, taking GL's enums as `u32` and recording errors in the GL error flag (glGetError). [`crate::Gl`] wraps it with typed, `Result`-returning calls.
///
/// `Context` is `Send` (it may move to another thread with everything it owns) but not `Sync`.
pub struct Context {
    pub(crate) config: ContextConfig,
    pub(crate) st: State,
    pub(crate) client: ClientState,
    pub(crate) mats: MatrixStacks,
    pub(crate) fb: Framebuffer,
    pub(crate) asm: Assembler,
    pub(crate) lists: DisplayLists,
    /// Texture objects (names, default objects, proxies).
    pub(crate) textures: crate::texture::object::TextureTable,
    /// Buffer objects (§2.9); their bindings are client state.
    pub(crate) buffers: crate::state::buffers::BufferTable,
    /// Occlusion query objects and the active query (`crate::query`).
    pub(crate) queries: crate::query::Queries,
    /// The render mode and selection (`crate::select`).
    pub(crate) select: crate::select::Selection,
    /// Framebuffer and renderbuffer objects; while one is bound for drawing `fb` holds its
    /// images and the window framebuffer waits here (`api/framebuffers.rs`).
    pub(crate) fbo: crate::api::framebuffers::FboState,
    pub(crate) attrib_stack: Vec<crate::api::attrib::SavedAttrib>,
    pub(crate) client_attrib_stack: Vec<crate::api::attrib::SavedClientAttrib>,
    pub(crate) error: Option<ErrorCode>,
    pub(crate) derived: Derived,
    /// The attribute groups changed since the last draw (`state/dirty.rs`); the derived
    /// pieces that read them are rebuilt before the next one.
    pub(crate) dirty: crate::state::dirty::Dirty,
    /// Rebuild every derived piece at every draw, whatever changed: what the tests compare
    /// the partial rebuild with.
    pub(crate) full_rebuild: bool,
    /// The viewport is set to the buffer size on the first MakeCurrent only (§2.11.1 / OSMesa).
    pub(crate) viewport_initialized: bool,
}

impl Context {
    /// A context with a framebuffer of `width` × `height` (it can be resized with
    /// [`Context::resize`], as OSMesaMakeCurrent does).
    pub fn new(config: ContextConfig, width: u32, height: u32) -> Context {
        let fbc = FbConfig {
            depth_bits: config.depth_bits,
            stencil_bits: config.stencil_bits,
            accum_bits: config.accum_bits,
        };
        let mut ctx = Context {
            config,
            st: State::default(),
            client: ClientState::default(),
            mats: MatrixStacks::default(),
            fb: Framebuffer::new(width, height, fbc),
            asm: Assembler::default(),
            lists: DisplayLists::default(),
            textures: Default::default(),
            buffers: Default::default(),
            queries: Default::default(),
            select: Default::default(),
            fbo: Default::default(),
            attrib_stack: Vec::new(),
            client_attrib_stack: Vec::new(),
            error: None,
            derived: Derived::default(),
            dirty: Dirty::ALL,
            full_rebuild: false,
            viewport_initialized: false,
        };
        ctx.resize(width, height);
        ctx
    }

    /// What the context was created with.
    pub fn config(&self) -> ContextConfig {
        self.config
    }

    /// Give the framebuffer a new size (contents are kept where they overlap). The first
    /// call also sets the viewport and scissor box to the whole buffer, as OSMesa does.
    pub fn resize(&mut self, width: u32, height: u32) {
        self.flush_deferred();
        let win = self.window_fb_mut();
        if win.width() != width || win.height() != height {
            win.resize(width, height);
        }
        if !self.viewport_initialized && width > 0 && height > 0 {
            self.viewport_initialized = true;
            let (w, h) = (width as i32, height as i32);
            self.st.viewport.w = w;
            self.st.viewport.h = h;
            self.st.scissor.set_box(0, 0, w, h);
        }
        self.touch(Dirty::FRAMEBUFFER);
    }

    /// The colour buffer's format (what an OSMesa client format can hold: RGBA8, RGB8, 565,
    /// and the 16-bit and float formats); every colour write is quantised to it, as Mesa's
    /// own buffer would be.
    pub fn set_color_format(&mut self, f: crate::framebuffer::ColorFormat) {
        self.flush_deferred();
        let win = self.window_fb_mut();
        if win.color_format() != f {
            win.set_color_format(f);
            self.touch(Dirty::FRAMEBUFFER);
        }
    }

    /// OSMesaColorClamp: whether a float colour buffer clamps every colour write to [0, 1]
    /// (Mesa's CLAMP_FRAGMENT_COLOR TRUE rather than FIXED_ONLY; `framebuffer/wide.rs`).
    /// Other buffers clamp always.
    pub fn set_color_clamp(&mut self, on: bool) {
        if self.window_fb_mut().color_clamp != on {
            self.flush_deferred();
            self.window_fb_mut().color_clamp = on;
            self.touch(Dirty::FRAMEBUFFER);
        }
    }

    /// Mark attribute groups changed: the derived state reading them is rebuilt before
    /// the next draw.
    pub(crate) fn touch(&mut self, groups: crate::state::dirty::Dirty) {
        self.dirty |= groups;
    }

    /// Record an error: the first one sticks until glGetError (§2.5).
    pub(crate) fn record(&mut self, e: ErrorCode) {
        if self.error.is_none() {
            self.error = Some(e);
        }
    }

    /// glGetError.
    pub fn get_error(&mut self) -> u32 {
        self.error.take().map_or(crate::gl_enums::NO_ERROR, ErrorCode::to_gl)
    }

    pub(crate) fn in_begin(&self) -> bool {
        self.asm.active()
    }

    /// The window framebuffer (colour, depth, stencil, accumulation), with every deferred
    /// span rendered (hence `&mut self`); a bound framebuffer object does not change it.
    pub fn framebuffer(&mut self) -> &Framebuffer {
        self.flush_deferred();
        self.window_fb_mut()
    }

    /// Render every pending span (the work of glFinish when the colour buffer is the
    /// application's memory: no copy anywhere).
    pub fn render_pending(&mut self) {
        self.flush_deferred();
    }

    /// Render into the application's memory from now on (`color_store.rs`); false (the
    /// memory given back unused) when it does not fit the framebuffer's layout.
    pub fn attach_client_color(&mut self, c: crate::framebuffer::ClientColor) -> bool {
        self.flush_deferred();
        // Nothing derived depends on where the pixels are stored: no revalidation.
        self.window_fb_mut().attach_client_color(c).is_ok()
    }

    /// Stop rendering into the application's memory, after rendering what is pending into
    /// it: keep a copy of its pixels (`keep`) or not read it at all.
    pub fn detach_client_color(&mut self, keep: bool) {
        self.flush_deferred();
        self.window_fb_mut().detach_client_color(keep);
    }

    /// Stop rendering into the application's memory without writing it again (its context
    /// is going away, and the memory may already be freed): a batch a helper is rendering
    /// finishes first (it was handed over before this call), what is still recorded is
    /// rendered into glemu's own storage instead.
    pub fn abandon_client_color(&mut self) {
        self.derived.queue.finish_background(&mut self.fb);
        self.window_fb_mut().detach_client_color(false);
        self.flush_deferred();
    }

    /// The window framebuffer, mutably (the C layer imports a client buffer through it).
    pub fn framebuffer_mut(&mut self) -> &mut Framebuffer {
        self.flush_deferred();
        self.touch(Dirty::FRAMEBUFFER);
        self.window_fb_mut()
    }
}

// A context moves between threads with everything it owns (display lists, textures,
// framebuffers); tests/core/send.rs renders across a move.
const _: () = {
    const fn send<T: Send>() {}
    send::<Context>()
};
