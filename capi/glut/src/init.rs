//! glutInit and the initial window parameters; window creation and management exports.

use crate::boundary::guard;
use crate::state::{self, mode};
use crate::window;
use glemu_ffi::ptr;
use std::ffi::{c_char, c_int, c_uint, c_void};

/// (size, position) from a geometry string, each optional.
pub type Geometry = (Option<(c_int, c_int)>, Option<(c_int, c_int)>);

/// Parses X11 geometry `[=][W{xX}H][{+-}X{+-}Y]`.
pub fn parse_geometry(g: &str) -> Geometry {
    let g = g.strip_prefix('=').unwrap_or(g);
    let split = g.find(['+', '-']).unwrap_or(g.len());
    let (size, pos) = g.split_at(split);
    let size = size
        .split_once(['x', 'X'])
        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)));
    let pos = (|| {
        let second = pos.get(1..)?.find(['+', '-'])? + 1;
        let (x, y) = pos.split_at(second);
        let num = |s: &str| -> Option<c_int> {
            let v: c_int = s.get(1..)?.parse().ok()?;
            Some(if s.starts_with('-') { -v } else { v })
        };
        Some((num(x)?, num(y)?))
    })();
    (size, pos)
}

/// Removes GLUT's own options from argv (`-geometry G`, `-display D`, `-direct`,
/// `-indirect`, `-iconic`, `-gldebug`, `-sync`), returning the geometry.
unsafe fn strip_options(argcp: *mut c_int, argv: *mut *mut c_char) -> Option<String> {
    if argv.is_null() {
        return None;
    }
    // SAFETY: (the reads and writes of argcp and argv below): glutInit's contract, argv holds
    // *argcp strings (and room for a NULL after them).
    // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room for the
    // NULL after them).
    let argc = unsafe { ptr::read_at(argcp, 0) }?.max(0) as usize;
    // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room for the
    // NULL after them).
    let args: Vec<*mut c_char> = (0..argc).map(|i| unsafe { ptr::read_at(argv, i) }.unwrap_or(std::ptr::null_mut())).collect();
    // SAFETY: each argument is a NUL-terminated string (or NULL).
    let text = |p: *mut c_char| unsafe { ptr::text(p) };
    let mut kept = Vec::with_capacity(argc);
    let mut geometry = None;
    let mut i = 0;
    while i < argc {
        let a = text(args[i]);
        match a.as_str() {
            "-geometry" | "-display" if i > 0 && i + 1 < argc => {
                if a == "-geometry" {
                    geometry = Some(text(args[i + 1]));
                }
                i += 2;
                continue;
            }
            "-direct" | "-indirect" | "-iconic" | "-gldebug" | "-sync" if i > 0 => {
                i += 1;
                continue;
            }
            _ => kept.push(args[i]),
        }
        i += 1;
    }
    for (k, p) in kept.iter().enumerate() {
        // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room for
        // the NULL after them).
        unsafe { ptr::write_at(argv, k, *p) };
    }
    if kept.len() < argc {
        // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room for
        // the NULL after them).
        unsafe { ptr::write_at(argv, kept.len(), std::ptr::null_mut()) };
    }
    // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room for the
    // NULL after them).
    unsafe { ptr::write_one(argcp, kept.len() as c_int) };
    geometry
}

/// # Safety
/// `argcp` and `argv` are NULL, or `argv` holds `*argcp` NUL-terminated strings (and
/// room for a NULL after them), as `main` receives them.
#[no_mangle]
pub unsafe extern "C" fn glutInit(argcp: *mut c_int, argv: *mut *mut c_char) {
    guard(|| {
        // SAFETY: glutInit's contract (argcp and argv NULL, or *argcp strings in argv).
        let program = match unsafe { (ptr::read_at(argcp, 0), ptr::read_at(argv as *const *mut c_char, 0)) } {
            // SAFETY: glutInit's contract: argcp and argv are NULL or hold *argcp strings (and room
            // for the NULL after them).
            (Some(n), Some(a0)) if n > 0 => unsafe { ptr::text(a0) }.rsplit('/').next().unwrap_or("").to_string(),
            _ => String::new(),
        };
        // SAFETY: glutInit's contract (as above).
        let geometry = unsafe { strip_options(argcp, argv) };
        let mut s = state::lock();
        s.initialised = true;
        s.program = program;
        if let Some(g) = geometry {
            let (size, pos) = parse_geometry(&g);
            if let Some((w, h)) = size {
                s.init_w = w;
                s.init_h = h;
            }
            if let Some((x, y)) = pos {
                s.init_x = x;
                s.init_y = y;
            }
        }
        drop(s);
        // Fail early and clearly when there is no GL to draw with.
        crate::gl::gl();
    })
}

#[no_mangle]
pub extern "C" fn glutInitDisplayMode(display_mode: c_uint) {
    guard(|| state::lock().init_mode = display_mode)
}

/// Accepts a display string by its words: `double`, `single`, `depth`, `stencil`, `acc`,
/// `alpha`, `samples`, `rgb`, `rgba`; comparisons (`depth>=16`) count as the word.
///
/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutInitDisplayString(string: *const c_char) {
    guard(|| {
        if string.is_null() {
            return;
        }
        // SAFETY: the function's contract: a NUL-terminated string.
        let text = unsafe { ptr::text(string) }.to_ascii_lowercase();
        let mut m = 0;
        for word in text.split_whitespace() {
            let name: String = word
                .chars()
                .take_while(|c| c.is_ascii_alphabetic())
                .collect();
            m |= match name.as_str() {
                "double" => mode::DOUBLE,
                "depth" => mode::DEPTH,
                "stencil" => mode::STENCIL,
                "acc" | "acca" => mode::ACCUM,
                "alpha" | "rgba" => mode::ALPHA,
                "samples" => mode::MULTISAMPLE,
                "index" => mode::INDEX,
                _ => 0,
            };
        }
        state::lock().init_mode = m;
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowSize(w: c_int, h: c_int) {
    guard(|| {
        let mut s = state::lock();
        if w > 0 && h > 0 {
            s.init_w = w;
            s.init_h = h;
        }
    })
}

#[no_mangle]
pub extern "C" fn glutInitWindowPosition(x: c_int, y: c_int) {
    guard(|| {
        let mut s = state::lock();
        s.init_x = x;
        s.init_y = y;
    })
}

/// # Safety
/// `title` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutCreateWindow(title: *const c_char) -> c_int {
    guard(|| {
        let (x, y, w, h) = {
            let s = state::lock();
            (s.init_x, s.init_y, s.init_w, s.init_h)
        };
        window::create(title, 0, x, y, w, h)
    })
}

#[no_mangle]
pub extern "C" fn glutCreateSubWindow(win: c_int, x: c_int, y: c_int, w: c_int, h: c_int) -> c_int {
    guard(|| window::create(std::ptr::null(), win, x, y, w, h))
}

#[no_mangle]
pub extern "C" fn glutDestroyWindow(win: c_int) {
    guard(|| {
        let close = state::lock().window(win).and_then(|w| w.cb.close);
        if let Some(f) = close {
            if state::make_current(win) {
                // SAFETY: a callback the application registered with GLUT, called with the
                // arguments GLUT's documentation gives.
                unsafe { f() };
            }
        }
        window::destroy(win)
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindow(win: c_int) {
    guard(|| {
        state::make_current(win);
    })
}

#[no_mangle]
pub extern "C" fn glutGetWindow() -> c_int {
    guard(|| state::lock().current)
}

#[no_mangle]
pub extern "C" fn glutReshapeWindow(w: c_int, h: c_int) {
    guard(|| {
        state::with_current(|win| win.new_size = Some((w.max(1), h.max(1))));
    })
}

#[no_mangle]
pub extern "C" fn glutPositionWindow(x: c_int, y: c_int) {
    guard(|| {
        state::with_current(|win| {
            win.x = x;
            win.y = y;
        });
    })
}

#[no_mangle]
pub extern "C" fn glutPostRedisplay() {
    guard(|| {
        state::with_current(|w| w.redisplay = true);
    })
}

#[no_mangle]
pub extern "C" fn glutPostWindowRedisplay(win: c_int) {
    guard(|| {
        if let Some(w) = state::lock().window_mut(win) {
            w.redisplay = true;
        }
    })
}

/// Double-buffered windows leave their frame here; single-buffered ones when display
/// returns (a swap on them only flushes, as in GLUT).
#[no_mangle]
pub extern "C" fn glutSwapBuffers() {
    guard(|| {
        let Some((id, double)) = state::with_current(|w| (w.id, w.double())) else {
            return;
        };
        if double {
            crate::frame::write(id);
            state::with_current(|w| w.swapped = true);
        } else {
            // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context;
            // the pointers passed are to live data of the sizes the calls read.
            unsafe { (crate::gl::gl().flush)() };
        }
    })
}

#[no_mangle]
pub extern "C" fn glutSetWindowData(data: *mut c_void) {
    guard(|| {
        state::with_current(|w| w.user_data = data as usize);
    })
}

#[no_mangle]
pub extern "C" fn glutGetWindowData() -> *mut c_void {
    guard(|| state::with_current(|w| w.user_data as *mut c_void).unwrap_or(std::ptr::null_mut()))
}

/// Screen-only window management: accepted, no effect on a headless window.
macro_rules! accepted {
    ($( fn $name:ident( $($arg:ident : $t:ty),* ); )*) => { $(
        #[no_mangle]
        pub extern "C" fn $name($($arg: $t),*) { $( let _ = $arg; )* }
    )* };
}

accepted! {
    fn glutSetWindowTitle(title: *const c_char);
    fn glutSetIconTitle(title: *const c_char);
    fn glutPopWindow();
    fn glutPushWindow();
    fn glutIconifyWindow();
    fn glutShowWindow();
    fn glutHideWindow();
    fn glutFullScreen();
    fn glutLeaveFullScreen();
    fn glutFullScreenToggle();
    fn glutSetCursor(cursor: c_int);
    fn glutWarpPointer(x: c_int, y: c_int);
    fn glutEstablishOverlay();
    fn glutRemoveOverlay();
    fn glutUseLayer(layer: c_uint);
    fn glutPostOverlayRedisplay();
    fn glutPostWindowOverlayRedisplay(win: c_int);
    fn glutShowOverlay();
    fn glutHideOverlay();
    fn glutSetColor(index: c_int, r: f32, g: f32, b: f32);
    fn glutCopyColormap(win: c_int);
    fn glutIgnoreKeyRepeat(ignore: c_int);
    fn glutSetKeyRepeat(mode: c_int);
    fn glutForceJoystickFunc();
    fn glutReportErrors();
    fn glutInitContextVersion(major: c_int, minor: c_int);
    fn glutInitContextFlags(flags: c_int);
    fn glutInitContextProfile(profile: c_int);
    fn glutGameModeString(string: *const c_char);
    fn glutLeaveGameMode();
    fn glutSetupVideoResizing();
    fn glutStopVideoResizing();
    fn glutVideoResize(x: c_int, y: c_int, w: c_int, h: c_int);
    fn glutVideoPan(x: c_int, y: c_int, w: c_int, h: c_int);
}

#[no_mangle]
pub extern "C" fn glutEnterGameMode() -> c_int {
    0
}

#[no_mangle]
pub extern "C" fn glutGetColor(index: c_int, component: c_int) -> f32 {
    let _ = (index, component);
    -1.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn geometry_strings() {
        assert_eq!(
            parse_geometry("640x480+10+20"),
            (Some((640, 480)), Some((10, 20)))
        );
        assert_eq!(parse_geometry("=320X200"), (Some((320, 200)), None));
        assert_eq!(parse_geometry("+5-7"), (None, Some((5, -7))));
        assert_eq!(parse_geometry("junk"), (None, None));
    }

    #[test]
    fn options_are_removed_from_argv() {
        let owned: Vec<std::ffi::CString> =
            ["prog", "-geometry", "64x32+1+2", "-x", "-iconic", "file"]
                .iter()
                .map(|s| std::ffi::CString::new(*s).unwrap())
                .collect();
        let mut ptrs: Vec<*mut c_char> = owned.iter().map(|s| s.as_ptr() as *mut c_char).collect();
        ptrs.push(std::ptr::null_mut());
        let mut argc: c_int = 6;
        // SAFETY: argc strings in ptrs, and the NULL after them.
        let g = unsafe { strip_options(&mut argc, ptrs.as_mut_ptr()) };
        assert_eq!(g.as_deref(), Some("64x32+1+2"));
        assert_eq!(argc, 3);
        let left: Vec<String> = (0..3)
            .map(|i| {
                // SAFETY: the test's own strings.
                unsafe { ptr::text(ptrs[i]) }
            })
            .collect();
        assert_eq!(left, ["prog", "-x", "file"]);
        assert!(ptrs[3].is_null());
    }
}
