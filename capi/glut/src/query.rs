//! glutGet and the other queries. Buffer sizes are asked of the GL of the current window
//! (what the implementation really gave), falling back to what was requested when the
//! implementation does not answer the query.

use crate::boundary::guard;
use crate::gl;
use crate::state::{self, mode};
use std::ffi::{c_char, c_int, c_void};

/// A virtual screen (glutGet(GLUT_SCREEN_*)).
pub const SCREEN_W: c_int = 1920;
pub const SCREEN_H: c_int = 1080;

fn gl_bits(name: gl::GLenum, requested: c_int) -> c_int {
    gl::integer(name).unwrap_or(requested)
}

fn window_get(what: c_int) -> Option<c_int> {
    let (id, x, y, w, h, m, depth, stencil, accum, parent, children) = {
        let s = state::lock();
        let win = s.current_window()?;
        let children = s.windows.iter().filter(|c| c.parent == win.id).count() as c_int;
        (
            win.id,
            win.x,
            win.y,
            win.w,
            win.h,
            win.mode,
            win.depth_bits,
            win.stencil_bits,
            win.accum_bits,
            win.parent,
            children,
        )
    };
    let _ = id;
    let alpha = if m & mode::ALPHA != 0 { 8 } else { 0 };
    Some(match what {
        0x0064 => x,
        0x0065 => y,
        0x0066 => w,
        0x0067 => h,
        0x0068 => {
            gl_bits(gl::GL_RED_BITS, 8)
                + gl_bits(gl::GL_GREEN_BITS, 8)
                + gl_bits(gl::GL_BLUE_BITS, 8)
                + gl_bits(gl::GL_ALPHA_BITS, alpha)
        }
        0x0069 => gl_bits(gl::GL_STENCIL_BITS, stencil),
        0x006A => gl_bits(gl::GL_DEPTH_BITS, depth),
        0x006B => gl_bits(gl::GL_RED_BITS, 8),
        0x006C => gl_bits(gl::GL_GREEN_BITS, 8),
        0x006D => gl_bits(gl::GL_BLUE_BITS, 8),
        0x006E => gl_bits(gl::GL_ALPHA_BITS, alpha),
        0x006F => gl_bits(gl::GL_ACCUM_RED_BITS, accum),
        0x0070 => gl_bits(gl::GL_ACCUM_GREEN_BITS, accum),
        0x0071 => gl_bits(gl::GL_ACCUM_BLUE_BITS, accum),
        0x0072 => gl_bits(gl::GL_ACCUM_ALPHA_BITS, accum),
        0x0073 => (m & mode::DOUBLE != 0) as c_int,
        0x0074 => (m & mode::INDEX == 0) as c_int,
        0x0075 => parent,
        0x0076 => children,
        0x0077 => 0,
        0x0078 => 0,
        0x0079 => 0,
        0x007A => 0,
        0x007B => 1,
        _ => return None,
    })
}

#[no_mangle]
pub extern "C" fn glutGet(what: c_int) -> c_int {
    guard(|| {
        if let Some(v) = window_get(what) {
            return v;
        }
        let s = state::lock();
        match what {
            // Window queries without a current window.
            0x0064..=0x007B => 0,
            0x007C => s.initialised as c_int, // GLUT_INIT_STATE
            0x00C8 => SCREEN_W,               // GLUT_SCREEN_WIDTH
            0x00C9 => SCREEN_H,               // GLUT_SCREEN_HEIGHT
            0x00CA => 508,                    // GLUT_SCREEN_WIDTH_MM
            0x00CB => 286,                    // GLUT_SCREEN_HEIGHT_MM
            0x012C => {
                drop(s);
                crate::callbacks::menu_items()
            } // GLUT_MENU_NUM_ITEMS
            0x0190 => 1,                      // GLUT_DISPLAY_MODE_POSSIBLE
            0x01F4 => s.init_x,               // GLUT_INIT_WINDOW_X
            0x01F5 => s.init_y,
            0x01F6 => s.init_w,
            0x01F7 => s.init_h,
            0x01F8 => s.init_mode as c_int, // GLUT_INIT_DISPLAY_MODE
            0x01F9 => s.action_on_close,    // GLUT_ACTION_ON_WINDOW_CLOSE
            0x01FC => 30400,                // GLUT_VERSION (freeglut 3.4 level)
            0x02BC => s.now_ms.min(c_int::MAX as u64) as c_int, // GLUT_ELAPSED_TIME
            _ => 0,
        }
    })
}

#[no_mangle]
pub extern "C" fn glutDeviceGet(what: c_int) -> c_int {
    match what {
        0x0258 => 1, // GLUT_HAS_KEYBOARD
        0x0259 => 1, // GLUT_HAS_MOUSE
        0x025D => 3, // GLUT_NUM_MOUSE_BUTTONS
        _ => 0,
    }
}

#[no_mangle]
pub extern "C" fn glutLayerGet(what: c_int) -> c_int {
    match what {
        0x0321 => 0,  // GLUT_LAYER_IN_USE: GLUT_NORMAL
        0x0323 => -1, // GLUT_TRANSPARENT_INDEX
        _ => 0,
    }
}

#[no_mangle]
pub extern "C" fn glutVideoResizeGet(what: c_int) -> c_int {
    let _ = what;
    0
}

#[no_mangle]
pub extern "C" fn glutGameModeGet(what: c_int) -> c_int {
    let _ = what;
    0
}

/// Valid in keyboard, special and mouse callbacks (scripted modifiers); 0 elsewhere.
#[no_mangle]
pub extern "C" fn glutGetModifiers() -> c_int {
    guard(|| state::lock().modifiers)
}

/// Whether `name` is one of the words of glGetString(GL_EXTENSIONS) of the current window.
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutExtensionSupported(name: *const c_char) -> c_int {
    guard(|| {
        if name.is_null() || state::lock().current == 0 {
            return 0;
        }
        // SAFETY: the function's contract: a NUL-terminated string.
        let name = unsafe { glemu_ffi::ptr::text(name) };
        if name.is_empty() || name.contains(' ') {
            return 0;
        }
        gl::string(gl::GL_EXTENSIONS)
            .split_whitespace()
            .any(|e| e == name) as c_int
    })
}

/// freeglut's glutSetOption: GLUT_ACTION_ON_WINDOW_CLOSE is kept (glutMainLoop returns
/// unless it is GLUT_ACTION_EXIT); other options are accepted.
#[no_mangle]
pub extern "C" fn glutSetOption(what: c_int, value: c_int) {
    guard(|| {
        let mut s = state::lock();
        match what {
            0x01F9 => s.action_on_close = value,
            0x01F4 => s.init_x = value,
            0x01F5 => s.init_y = value,
            0x01F6 => s.init_w = value,
            0x01F7 => s.init_h = value,
            0x01F8 => s.init_mode = value as u32,
            _ => {}
        }
    })
}

/// A GL function by name (from the OSMesa library GLUT uses).
///
/// # Safety
/// `name` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutGetProcAddress(name: *const c_char) -> *const c_void {
    guard(|| {
        if name.is_null() {
            return std::ptr::null();
        }
        match gl::try_gl() {
            // SAFETY: `name` is NULL or NUL-terminated (the function's contract), as
            // OSMesaGetProcAddress takes it.
            Ok(g) => unsafe { (g.OSMesaGetProcAddress)(name) },
            Err(_) => std::ptr::null(),
        }
    })
}
