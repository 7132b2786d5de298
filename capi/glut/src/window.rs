//! Windows: an OSMesa context (depth 24 / stencil 8 / accumulation 16 bits when the display
//! mode asks for them) bound to a buffer of the window's size. Window management calls that
//! only make sense on a screen (title, icon, stacking, cursor, full screen) are accepted and
//! change nothing but what glutGet reports.

use crate::gl;
use crate::state::{self, mode, Callbacks, Window};
use crate::{boundary, frame};
use std::ffi::{c_char, c_int};

pub const DEPTH_BITS: c_int = 24;
pub const STENCIL_BITS: c_int = 8;
pub const ACCUM_BITS: c_int = 16;

/// The buffer sizes a display mode asks for: (depth, stencil, accum).
pub fn buffer_bits(display_mode: u32) -> (c_int, c_int, c_int) {
    let pick = |bit: u32, bits: c_int| if display_mode & bit != 0 { bits } else { 0 };
    (
        pick(mode::DEPTH, DEPTH_BITS),
        pick(mode::STENCIL, STENCIL_BITS),
        pick(mode::ACCUM, ACCUM_BITS),
    )
}

extern "C" fn write_frames_at_exit() {
    boundary::guard(|| {
        // A program that calls exit() itself still leaves its picture: the window whose
        // display is running, and any window never written, are written now.
        let pending: Vec<c_int> = {
            let s = state::lock();
            s.windows
                .iter()
                .filter(|w| w.in_display || w.frames_written == 0)
                .map(|w| w.id)
                .collect()
        };
        for id in pending {
            if state::make_current(id) {
                frame::write(id);
            }
            if let Some(w) = state::lock().window_mut(id) {
                w.in_display = false;
            }
        }
    })
}

pub fn create(
    title: *const c_char,
    parent: c_int,
    x: c_int,
    y: c_int,
    w: c_int,
    h: c_int,
) -> c_int {
    let _ = title;
    let g = gl::gl();
    let display_mode = state::lock().init_mode;
    let (depth, stencil, accum) = buffer_bits(display_mode);
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    let ctx = unsafe {
        (g.OSMesaCreateContextExt)(gl::OSMESA_RGBA, depth, stencil, accum, std::ptr::null_mut())
    };
    if ctx.is_null() {
        crate::fatal("OSMesaCreateContextExt failed (no visual for this display mode)");
    }
    let (w, h) = (w.max(1), h.max(1));
    let mut s = state::lock();
    let id = s.next_window_id;
    s.next_window_id += 1;
    s.windows.push(Window {
        id,
        parent,
        ctx,
        buf: vec![0; w as usize * h as usize * 4],
        x: x.max(0),
        y: y.max(0),
        w,
        h,
        mode: display_mode,
        depth_bits: depth,
        stencil_bits: stencil,
        accum_bits: accum,
        cb: Callbacks::default(),
        redisplay: true,
        reshape_pending: true,
        new_size: None,
        shown: false,
        frames_written: 0,
        in_display: false,
        swapped: false,
        user_data: 0,
    });
    let register_atexit = !std::mem::replace(&mut s.atexit_registered, true);
    drop(s);
    state::make_current(id);
    // Registered after the first context exists and is current: atexit handlers run in
    // reverse order, so ours runs before the teardown handlers the GL library registers
    // while creating its first context (Mesa stops its worker threads in one).
    if register_atexit {
        // SAFETY: registers an extern "C" fn() that lives for the whole program.
        unsafe { libc::atexit(write_frames_at_exit) };
    }
    id
}

pub fn destroy(id: c_int) {
    let mut s = state::lock();
    // Sub-windows go with their parent.
    let mut doomed = vec![id];
    let mut i = 0;
    while i < doomed.len() {
        let p = doomed[i];
        doomed.extend(s.windows.iter().filter(|w| w.parent == p).map(|w| w.id));
        i += 1;
    }
    let (gone, kept): (Vec<Window>, Vec<Window>) = std::mem::take(&mut s.windows)
        .into_iter()
        .partition(|w| doomed.contains(&w.id));
    s.windows = kept;
    if doomed.contains(&s.current) {
        s.current = 0;
    }
    drop(s);
    // The contexts go first: an implementation may still write a context's picture into its
    // buffer until the context is destroyed, so each buffer outlives its context.
    for w in &gone {
        // SAFETY: the window's own context, destroyed once as the window goes.
        unsafe { (gl::gl().OSMesaDestroyContext)(w.ctx) };
    }
    drop(gone);
}

/// Applies a size requested by glutReshapeWindow: a new buffer, bound again; reshape and
/// redisplay owed. The old buffer is freed only once the context is bound to the new one.
pub fn apply_new_size(id: c_int) {
    let mut old_buf = Vec::new();
    let rebind = {
        let mut s = state::lock();
        let Some(w) = s.window_mut(id) else {
            return;
        };
        match w.new_size.take() {
            Some((nw, nh)) if (nw, nh) != (w.w, w.h) => {
                w.w = nw.max(1);
                w.h = nh.max(1);
                old_buf = std::mem::replace(&mut w.buf, vec![0; w.w as usize * w.h as usize * 4]);
                w.reshape_pending = true;
                w.redisplay = true;
                true
            }
            _ => false,
        }
    };
    if rebind {
        let cur = state::lock().current;
        state::make_current(id);
        if cur != id && cur != 0 {
            state::make_current(cur);
        }
    }
    drop(old_buf);
}
