//! The headless main loop.
//!
//! Each iteration: windows shown for the first time get visibility/window-status, windows
//! with a new size get reshape (or the default glViewport), due timers fire, idle runs, then
//! every window with a redisplay pending is displayed — one "frame". After frame k the k-th
//! group of scripted events (GLEMU_GLUT_KEYS) is delivered. The loop ends after
//! GLEMU_GLUT_FRAMES frames (default 1, or 1 + the number of script groups), when nothing
//! can happen any more (no redisplay, idle, timer or script pending), when the last window
//! is gone, or at glutLeaveMainLoop. Time is virtual: GLUT_ELAPSED_TIME advances by
//! GLEMU_GLUT_FRAME_MS (default 40) per iteration, or jumps to the next timer when nothing
//! else is pending, so runs are reproducible.

use crate::boundary::guard;
use crate::script::{self, Event};
use crate::state::{self, Window};
use crate::{frame, gl, window};
use std::ffi::c_int;

const GLUT_VISIBLE: c_int = 1;
const GLUT_FULLY_RETAINED: c_int = 1;
const GLUT_DOWN: c_int = 0;
const GLUT_UP: c_int = 1;
/// glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_EXIT): glutMainLoop never returns.
pub const GLUT_ACTION_EXIT: c_int = 0;
/// Iterations without a frame after which a program spinning in idle is stopped.
const MAX_IDLE_SPINS: u32 = 10_000;

fn env_number(name: &str) -> Option<u64> {
    let v = std::env::var(name).ok()?;
    match v.trim().parse() {
        Ok(n) => Some(n),
        Err(_) => {
            eprintln!("glemu-glut: ignoring {name}={v:?} (not a number)");
            None
        }
    }
}

struct Loop {
    frames_target: u64,
    frame_ms: u64,
    script: Vec<Vec<Event>>,
    next_group: usize,
    target_window: c_int,
}

impl Loop {
    fn from_env() -> Loop {
        let script = match std::env::var("GLEMU_GLUT_KEYS") {
            Ok(s) => script::parse(&s).unwrap_or_else(|e| crate::fatal(&e)),
            Err(_) => Vec::new(),
        };
        let frames_target = env_number("GLEMU_GLUT_FRAMES").unwrap_or(1 + script.len() as u64);
        Loop {
            frames_target,
            frame_ms: env_number("GLEMU_GLUT_FRAME_MS").unwrap_or(40),
            script,
            next_group: 0,
            target_window: 0,
        }
    }
}

/// Calls `f` with window `id` current (GLUT's rule for every window callback).
fn on_window(id: c_int, f: impl FnOnce()) {
    if state::make_current(id) {
        f();
    }
}

fn window_ids() -> Vec<c_int> {
    state::lock().windows.iter().map(|w| w.id).collect()
}

fn callbacks_of(id: c_int) -> Option<state::Callbacks> {
    state::lock().window(id).map(|w| w.cb)
}

/// Shows new windows and delivers owed reshapes.
fn window_events() {
    for id in window_ids() {
        window::apply_new_size(id);
        let (show, reshape, cb, w, h) = {
            let mut s = state::lock();
            let Some(win) = s.window_mut(id) else {
                continue;
            };
            let show = !win.shown;
            win.shown = true;
            let reshape = std::mem::take(&mut win.reshape_pending);
            (show, reshape, win.cb, win.w, win.h)
        };
        if show {
            if let Some(f) = cb.window_status {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(id, || unsafe { f(GLUT_FULLY_RETAINED) });
            } else if let Some(f) = cb.visibility {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(id, || unsafe { f(GLUT_VISIBLE) });
            }
        }
        if reshape {
            match cb.reshape {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                Some(f) => on_window(id, || unsafe { f(w, h) }),
                // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's
                // context; the pointers passed are to live data of the sizes the calls read.
                None => on_window(id, || unsafe { (gl::gl().viewport)(0, 0, w, h) }),
            }
        }
    }
}

fn fire_due_timers() {
    loop {
        let due = {
            let mut s = state::lock();
            let now = s.now_ms;
            let next = s
                .timers
                .iter()
                .enumerate()
                .filter(|(_, t)| t.due_ms <= now)
                .min_by_key(|(_, t)| (t.due_ms, t.seq))
                .map(|(i, _)| i);
            next.map(|i| s.timers.remove(i))
        };
        match due {
            Some(t) => {
                if let Some(f) = t.func {
                    // SAFETY: a callback the application registered with GLUT, called with the
                    // arguments GLUT's documentation gives.
                    unsafe { f(t.value) };
                }
            }
            None => break,
        }
    }
}

/// Displays one window; single-buffered windows leave their frame when display returns.
pub fn display(id: c_int) {
    let Some(cb) = callbacks_of(id) else { return };
    {
        let mut s = state::lock();
        let Some(w) = s.window_mut(id) else { return };
        w.redisplay = false;
        if cb.display.is_none() {
            return;
        }
        w.in_display = true;
        w.swapped = false;
    }
    // SAFETY: a callback the application registered with GLUT, called with the arguments GLUT's
    // documentation gives.
    on_window(id, || unsafe { (cb.display.expect("checked"))() });
    let single = {
        let mut s = state::lock();
        let Some(w) = s.window_mut(id) else { return };
        w.in_display = false;
        !w.double()
    };
    if single && state::make_current(id) {
        frame::write(id);
    }
}

/// Displays every window with a redisplay pending; true if any was displayed.
fn display_pending() -> bool {
    let mut any = false;
    for id in window_ids() {
        let pending = state::lock()
            .window(id)
            .is_some_and(|w| w.redisplay && w.cb.display.is_some());
        if pending {
            display(id);
            any = true;
        }
    }
    any
}

fn deliver(ev: &Event, target: &mut c_int) {
    let win_id = {
        let s = state::lock();
        if s.window(*target).is_some() {
            *target
        } else {
            // Default: the first top-level window.
            s.windows
                .iter()
                .find(|w: &&Window| w.parent == 0)
                .map_or(0, |w| w.id)
        }
    };
    let Some(cb) = callbacks_of(win_id) else {
        return;
    };
    let (mx, my, buttons) = {
        let s = state::lock();
        (s.mouse_x, s.mouse_y, s.buttons_down)
    };
    let set_modifiers = |m: c_int| state::lock().modifiers = m;
    match *ev {
        Event::Window(n) => *target = n,
        Event::Key { key, modifiers } => {
            set_modifiers(modifiers);
            if let Some(f) = cb.keyboard {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(key, mx, my) });
            }
            if let Some(f) = callbacks_of(win_id).and_then(|c| c.keyboard_up) {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(key, mx, my) });
            }
            set_modifiers(0);
        }
        Event::Special { key, modifiers } => {
            set_modifiers(modifiers);
            if let Some(f) = cb.special {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(key, mx, my) });
            }
            if let Some(f) = callbacks_of(win_id).and_then(|c| c.special_up) {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(key, mx, my) });
            }
            set_modifiers(0);
        }
        Event::Mouse { button, down, x, y } => {
            {
                let mut s = state::lock();
                s.mouse_x = x;
                s.mouse_y = y;
                let bit = 1u32.checked_shl(button as u32).unwrap_or(0);
                if down {
                    s.buttons_down |= bit;
                } else {
                    s.buttons_down &= !bit;
                }
            }
            if let Some(f) = cb.mouse {
                let st = if down { GLUT_DOWN } else { GLUT_UP };
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(button, st, x, y) });
            }
        }
        Event::Move { x, y } => {
            {
                let mut s = state::lock();
                s.mouse_x = x;
                s.mouse_y = y;
            }
            let f = if buttons != 0 {
                cb.motion
            } else {
                cb.passive_motion
            };
            if let Some(f) = f {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                on_window(win_id, || unsafe { f(x, y) });
            }
        }
    }
}

fn nothing_pending() -> bool {
    let s = state::lock();
    s.idle.is_none()
        && s.timers.is_empty()
        && !s
            .windows
            .iter()
            .any(|w| (w.redisplay && w.cb.display.is_some()) || w.new_size.is_some())
}

/// One pass of the loop; returns whether a frame was displayed.
fn iterate() -> bool {
    window_events();
    fire_due_timers();
    // (The guard must be gone before the callback runs: it calls back into GLUT.)
    let idle = state::lock().idle;
    if let Some(idle) = idle {
        // SAFETY: a callback the application registered with GLUT, called with the arguments GLUT's
        // documentation gives.
        unsafe { idle() };
    }
    window_events();
    display_pending()
}

fn run(lp: &mut Loop) {
    let mut frames = 0u64;
    let mut spins = 0u32;
    loop {
        {
            let s = state::lock();
            if s.leave || s.windows.is_empty() {
                return;
            }
        }
        let displayed = iterate();
        if displayed {
            frames += 1;
            spins = 0;
        } else {
            spins += 1;
        }
        if frames >= lp.frames_target || spins > MAX_IDLE_SPINS {
            return;
        }
        let idle_now = nothing_pending();
        if lp.next_group < lp.script.len() && (displayed || idle_now) {
            let group = lp.script[lp.next_group].clone();
            lp.next_group += 1;
            for ev in &group {
                deliver(ev, &mut lp.target_window);
            }
        } else if idle_now {
            return;
        }
        // Advance the virtual clock: to the next timer when only timers are left.
        let mut s = state::lock();
        let only_timers = s.idle.is_none()
            && !s
                .windows
                .iter()
                .any(|w| w.redisplay || w.new_size.is_some())
            && lp.next_group >= lp.script.len();
        let next_timer = s.timers.iter().map(|t| t.due_ms).min();
        s.now_ms = match (only_timers, next_timer) {
            (true, Some(t)) => t.max(s.now_ms),
            _ => s.now_ms + lp.frame_ms,
        };
    }
}

#[no_mangle]
pub extern "C" fn glutMainLoop() {
    let returns = guard(|| {
        let mut lp = Loop::from_env();
        run(&mut lp);
        let s = state::lock();
        (s.leave || s.action_on_close != GLUT_ACTION_EXIT) as i32
    });
    if returns == 0 {
        // SAFETY: ends the process (the atexit handlers, frames included, run), as GLUT's exit
        // does.
        unsafe { libc::exit(0) };
    }
    state::lock().leave = false;
}

/// freeglut's single pass of the loop.
#[no_mangle]
pub extern "C" fn glutMainLoopEvent() {
    guard(|| {
        iterate();
        let mut s = state::lock();
        s.now_ms += env_number("GLEMU_GLUT_FRAME_MS").unwrap_or(40);
    })
}

#[no_mangle]
pub extern "C" fn glutLeaveMainLoop() {
    guard(|| state::lock().leave = true)
}
