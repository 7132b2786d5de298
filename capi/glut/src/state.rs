//! GLUT's state: the initial window parameters, the windows (each an OSMesa context bound to
//! its own RGBA buffer, with its own callbacks), timers, the virtual clock and the menus.
//!
//! One `Mutex<State>`; it is never held while a program callback runs (callbacks call back
//! into GLUT), so every caller copies what it needs out, unlocks, then calls.

use crate::gl::{self, OSMesaContext};
use std::ffi::{c_int, c_uchar};
use std::sync::{Mutex, MutexGuard};

/// Display mode bits (GLUT's values).
pub mod mode {
    pub const INDEX: u32 = 1;
    pub const DOUBLE: u32 = 2;
    pub const ACCUM: u32 = 4;
    pub const ALPHA: u32 = 8;
    pub const DEPTH: u32 = 16;
    pub const STENCIL: u32 = 32;
    pub const MULTISAMPLE: u32 = 128;
}

pub type VoidFn = Option<unsafe extern "C" fn()>;
pub type IntFn = Option<unsafe extern "C" fn(c_int)>;
pub type Int2Fn = Option<unsafe extern "C" fn(c_int, c_int)>;
pub type Int3Fn = Option<unsafe extern "C" fn(c_int, c_int, c_int)>;
pub type Int4Fn = Option<unsafe extern "C" fn(c_int, c_int, c_int, c_int)>;
pub type KeyFn = Option<unsafe extern "C" fn(c_uchar, c_int, c_int)>;

/// The callbacks of one window.
#[derive(Clone, Copy, Default)]
pub struct Callbacks {
    pub display: VoidFn,
    pub reshape: Int2Fn,
    pub keyboard: KeyFn,
    pub keyboard_up: KeyFn,
    pub special: Int3Fn,
    pub special_up: Int3Fn,
    pub mouse: Int4Fn,
    pub motion: Int2Fn,
    pub passive_motion: Int2Fn,
    pub visibility: IntFn,
    pub entry: IntFn,
    pub window_status: IntFn,
    pub close: VoidFn,
}

pub struct Window {
    pub id: c_int,
    pub parent: c_int,
    pub ctx: OSMesaContext,
    /// RGBA8, bottom row first (OSMESA_Y_UP = 1).
    pub buf: Vec<u8>,
    pub x: c_int,
    pub y: c_int,
    pub w: c_int,
    pub h: c_int,
    pub mode: u32,
    /// Requested buffer sizes (what the context was created with).
    pub depth_bits: c_int,
    pub stencil_bits: c_int,
    pub accum_bits: c_int,
    pub cb: Callbacks,
    pub redisplay: bool,
    /// Reshape callback owed (first show, or a size change).
    pub reshape_pending: bool,
    /// Size requested by glutReshapeWindow, applied by the main loop.
    pub new_size: Option<(c_int, c_int)>,
    /// Visibility / window-status callbacks delivered yet.
    pub shown: bool,
    /// Frames written for this window so far (names the next PNG).
    pub frames_written: u32,
    /// The display callback is running (an exit() now still leaves the frame).
    pub in_display: bool,
    /// glutSwapBuffers wrote the frame during the running display.
    pub swapped: bool,
    pub user_data: usize,
}

impl Window {
    pub fn double(&self) -> bool {
        self.mode & mode::DOUBLE != 0
    }
}

#[derive(Clone, Copy)]
pub struct Timer {
    pub due_ms: u64,
    pub seq: u64,
    pub func: IntFn,
    pub value: c_int,
}

pub struct Menu {
    pub id: c_int,
    pub items: c_int,
}

pub struct State {
    pub initialised: bool,
    pub program: String,
    pub init_w: c_int,
    pub init_h: c_int,
    pub init_x: c_int,
    pub init_y: c_int,
    pub init_mode: u32,
    pub windows: Vec<Window>,
    pub next_window_id: c_int,
    pub current: c_int,
    pub idle: VoidFn,
    pub menu_status: Int3Fn,
    pub timers: Vec<Timer>,
    pub timer_seq: u64,
    /// Virtual milliseconds since glutInit (GLUT_ELAPSED_TIME).
    pub now_ms: u64,
    pub modifiers: c_int,
    pub mouse_x: c_int,
    pub mouse_y: c_int,
    pub buttons_down: u32,
    pub leave: bool,
    pub action_on_close: c_int,
    pub menus: Vec<Menu>,
    pub next_menu_id: c_int,
    pub current_menu: c_int,
    pub atexit_registered: bool,
}

// SAFETY: the raw pointers are the windows' OSMesa context handles, owned by the windows;
// GLUT is used from one thread, and the Mutex only guards re-entry.
unsafe impl Send for State {}

impl State {
    const fn new() -> State {
        State {
            initialised: false,
            program: String::new(),
            init_w: 300,
            init_h: 300,
            init_x: -1,
            init_y: -1,
            init_mode: 0,
            windows: Vec::new(),
            next_window_id: 1,
            current: 0,
            idle: None,
            menu_status: None,
            timers: Vec::new(),
            timer_seq: 0,
            now_ms: 0,
            modifiers: 0,
            mouse_x: 0,
            mouse_y: 0,
            buttons_down: 0,
            leave: false,
            action_on_close: 0,
            menus: Vec::new(),
            next_menu_id: 1,
            current_menu: 0,
            atexit_registered: false,
        }
    }

    pub fn window(&self, id: c_int) -> Option<&Window> {
        self.windows.iter().find(|w| w.id == id)
    }

    pub fn window_mut(&mut self, id: c_int) -> Option<&mut Window> {
        self.windows.iter_mut().find(|w| w.id == id)
    }

    pub fn current_mut(&mut self) -> Option<&mut Window> {
        let id = self.current;
        self.window_mut(id)
    }

    pub fn current_window(&self) -> Option<&Window> {
        self.window(self.current)
    }
}

static STATE: Mutex<State> = Mutex::new(State::new());

pub fn lock() -> MutexGuard<'static, State> {
    STATE.lock().unwrap_or_else(|e| e.into_inner())
}

/// Makes window `id` current (GLUT's current window and its GL context); false if no such
/// window.
pub fn make_current(id: c_int) -> bool {
    let mut s = lock();
    let Some(w) = s.window_mut(id) else {
        return false;
    };
    let (ctx, ptr, ww, hh) = (w.ctx, w.buf.as_mut_ptr(), w.w, w.h);
    s.current = id;
    drop(s);
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe {
        (gl::gl().OSMesaMakeCurrent)(ctx, ptr.cast(), gl::GL_UNSIGNED_BYTE, ww, hh);
        (gl::gl().OSMesaPixelStore)(gl::OSMESA_Y_UP, 1);
    }
    true
}

/// Runs `f` on the current window, or returns `None` without one.
pub fn with_current<R>(f: impl FnOnce(&mut Window) -> R) -> Option<R> {
    let mut s = lock();
    s.current_mut().map(f)
}
