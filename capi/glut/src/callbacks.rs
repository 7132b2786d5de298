//! Callback registration (per window, as in GLUT: each window keeps its own), timers, idle,
//! and menus (accepted: a headless window has no menu to pop up, so menu callbacks never run).

use crate::boundary::guard;
use crate::state::{self, Int2Fn, Int3Fn, Int4Fn, IntFn, KeyFn, Timer, VoidFn};
use std::ffi::{c_char, c_int, c_uint};

macro_rules! window_callbacks {
    ($( $name:ident : $field:ident : $ty:ty; )*) => { $(
        #[no_mangle]
        pub extern "C" fn $name(func: $ty) {
            guard(|| { state::with_current(|w| w.cb.$field = func); })
        }
    )* };
}

window_callbacks! {
    glutDisplayFunc: display: VoidFn;
    glutReshapeFunc: reshape: Int2Fn;
    glutKeyboardFunc: keyboard: KeyFn;
    glutKeyboardUpFunc: keyboard_up: KeyFn;
    glutSpecialFunc: special: Int3Fn;
    glutSpecialUpFunc: special_up: Int3Fn;
    glutMouseFunc: mouse: Int4Fn;
    glutMotionFunc: motion: Int2Fn;
    glutPassiveMotionFunc: passive_motion: Int2Fn;
    glutVisibilityFunc: visibility: IntFn;
    glutEntryFunc: entry: IntFn;
    glutWindowStatusFunc: window_status: IntFn;
    glutCloseFunc: close: VoidFn;
    glutWMCloseFunc: close: VoidFn;
}

/// Input devices a headless GLUT never has: registration accepted, never called.
macro_rules! never_called {
    ($( $name:ident : $ty:ty; )*) => { $(
        #[no_mangle]
        pub extern "C" fn $name(func: $ty) { let _ = func; }
    )* };
}

never_called! {
    glutSpaceballMotionFunc: Int3Fn;
    glutSpaceballRotateFunc: Int3Fn;
    glutSpaceballButtonFunc: Int2Fn;
    glutButtonBoxFunc: Int2Fn;
    glutDialsFunc: Int2Fn;
    glutTabletMotionFunc: Int2Fn;
    glutTabletButtonFunc: Int4Fn;
    glutOverlayDisplayFunc: VoidFn;
    glutMenuStateFunc: IntFn;
}

#[no_mangle]
pub extern "C" fn glutMenuStatusFunc(func: Int3Fn) {
    guard(|| state::lock().menu_status = func)
}

#[no_mangle]
pub extern "C" fn glutJoystickFunc(
    func: Option<unsafe extern "C" fn(c_uint, c_int, c_int, c_int)>,
    poll: c_int,
) {
    let _ = (func, poll);
}

#[no_mangle]
pub extern "C" fn glutIdleFunc(func: VoidFn) {
    guard(|| state::lock().idle = func)
}

/// The timer fires when the virtual clock (GLUT_ELAPSED_TIME) reaches now + `ms`.
#[no_mangle]
pub extern "C" fn glutTimerFunc(ms: c_uint, func: IntFn, value: c_int) {
    guard(|| {
        let mut s = state::lock();
        s.timer_seq += 1;
        let t = Timer {
            due_ms: s.now_ms + ms as u64,
            seq: s.timer_seq,
            func,
            value,
        };
        s.timers.push(t);
    })
}

// Menus -------------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glutCreateMenu(func: IntFn) -> c_int {
    guard(|| {
        let _ = func;
        let mut s = state::lock();
        let id = s.next_menu_id;
        s.next_menu_id += 1;
        s.menus.push(state::Menu { id, items: 0 });
        s.current_menu = id;
        id
    })
}

#[no_mangle]
pub extern "C" fn glutDestroyMenu(menu: c_int) {
    guard(|| {
        let mut s = state::lock();
        s.menus.retain(|m| m.id != menu);
        if s.current_menu == menu {
            s.current_menu = 0;
        }
    })
}

#[no_mangle]
pub extern "C" fn glutGetMenu() -> c_int {
    guard(|| state::lock().current_menu)
}

#[no_mangle]
pub extern "C" fn glutSetMenu(menu: c_int) {
    guard(|| {
        let mut s = state::lock();
        if s.menus.iter().any(|m| m.id == menu) {
            s.current_menu = menu;
        }
    })
}

fn add_items(n: c_int) {
    let mut s = state::lock();
    let cur = s.current_menu;
    if let Some(m) = s.menus.iter_mut().find(|m| m.id == cur) {
        m.items = (m.items + n).max(0);
    }
}

pub fn menu_items() -> c_int {
    let s = state::lock();
    s.menus
        .iter()
        .find(|m| m.id == s.current_menu)
        .map_or(0, |m| m.items)
}

#[no_mangle]
pub extern "C" fn glutAddMenuEntry(label: *const c_char, value: c_int) {
    let _ = (label, value);
    guard(|| add_items(1))
}

#[no_mangle]
pub extern "C" fn glutAddSubMenu(label: *const c_char, submenu: c_int) {
    let _ = (label, submenu);
    guard(|| add_items(1))
}

#[no_mangle]
pub extern "C" fn glutChangeToMenuEntry(item: c_int, label: *const c_char, value: c_int) {
    let _ = (item, label, value);
}

#[no_mangle]
pub extern "C" fn glutChangeToSubMenu(item: c_int, label: *const c_char, submenu: c_int) {
    let _ = (item, label, submenu);
}

#[no_mangle]
pub extern "C" fn glutRemoveMenuItem(item: c_int) {
    let _ = item;
    guard(|| add_items(-1))
}

#[no_mangle]
pub extern "C" fn glutAttachMenu(button: c_int) {
    let _ = button;
}

#[no_mangle]
pub extern "C" fn glutDetachMenu(button: c_int) {
    let _ = button;
}
