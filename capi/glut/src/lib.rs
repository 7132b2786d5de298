//! glemu-glut: a headless GLUT, built as a drop-in `libglut.so.3` (GLUT 3.7's API plus the
//! freeglut extensions programs commonly use; header `include/GL/glut.h`).
//!
//! It reaches GL only through the OSMesa C API of whatever `libOSMesa.so.8` the dynamic
//! loader finds (`gl`): glemu's, or Mesa's — then the very same GLUT runs over both and a
//! difference between two pictures isolates the GL implementation. Each window is an OSMesa
//! context on a memory buffer; nothing is shown, frames are written as PNG files.
//!
//! # Running a GLUT program headless
//!
//! `glutMainLoop` shows every window (visibility callback), calls reshape with the window
//! size, then display, and repeats for as many frames as asked (`mainloop` has the details).
//! A frame is written at `glutSwapBuffers` (double-buffered windows) or when display returns
//! (single-buffered). When the frames are done the process exits with status 0 (or
//! glutMainLoop returns, after glutLeaveMainLoop or with freeglut's
//! GLUT_ACTION_ON_WINDOW_CLOSE set to another action than GLUT_ACTION_EXIT). A program that
//! calls `exit()` itself still leaves the frame it was drawing (an atexit handler).
//!
//! Environment:
//! - `GLEMU_GLUT_FRAMES` — frames to run (default 1; with a script, 1 + its groups);
//! - `GLEMU_GLUT_OUT` — PNG path; a printf-style `%d`/`%03d` takes the frame number (0-based),
//!   without one each frame overwrites the file. Default `<program name>.png` in the current
//!   directory. Windows other than the first add `-w<id>` before the extension;
//! - `GLEMU_GLUT_KEYS` — scripted input delivered between frames (syntax in `script`): e.g.
//!   `GLEMU_GLUT_KEYS="a | shift+F1 click:left:10:20 | esc"`;
//! - `GLEMU_GLUT_FRAME_MS` — virtual milliseconds per frame for GLUT_ELAPSED_TIME and timers
//!   (default 40).
//!
//! Display modes: GLUT_RGB/RGBA, SINGLE/DOUBLE, DEPTH (24 bits), STENCIL (8), ACCUM (16),
//! ALPHA (the PNG keeps alpha only then), MULTISAMPLE (accepted, no samples).
//!
//! Shapes are tessellated exactly as freeglut 3.4 tessellates them (`shapes`, `teapot`), so
//! programs look the same under either GLUT. Fonts: one vector font of our own (`fonts`).
//!
//! Not provided: menus pop up nothing (accepted, callbacks never run), overlays, colour-index
//! windows, game mode, joystick/spaceball/tablet input, a real screen.

#![allow(non_snake_case, non_upper_case_globals)]


pub mod boundary;
pub mod callbacks;
pub mod fonts;
pub mod frame;
pub mod gl;
pub mod init;
pub mod mainloop;
pub mod query;
pub mod script;
pub mod shapes;
pub mod state;
pub mod teapot;
pub mod window;

use boundary::guard;

/// A fatal GLUT error: message on stderr, exit status 1 (GLUT's own behaviour).
pub fn fatal(msg: &str) -> ! {
    eprintln!("glemu-glut: {msg}");
    // SAFETY: ends the process (the atexit handlers, frames included, run), as GLUT's exit does.
    unsafe { libc::exit(1) }
}

// Shape exports ------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glutSolidSphere(radius: f64, slices: i32, stacks: i32) {
    guard(|| shapes::sphere(radius as f32, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireSphere(radius: f64, slices: i32, stacks: i32) {
    guard(|| shapes::sphere(radius as f32, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidCone(base: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| shapes::cone(base as f32, height as f32, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireCone(base: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| shapes::cone(base as f32, height as f32, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidTorus(inner: f64, outer: f64, sides: i32, rings: i32) {
    guard(|| shapes::torus(inner as f32, outer as f32, sides, rings, false))
}
#[no_mangle]
pub extern "C" fn glutWireTorus(inner: f64, outer: f64, sides: i32, rings: i32) {
    guard(|| shapes::torus(inner as f32, outer as f32, sides, rings, true))
}
#[no_mangle]
pub extern "C" fn glutSolidCylinder(radius: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| shapes::cylinder(radius as f32, height as f32, slices, stacks, false))
}
#[no_mangle]
pub extern "C" fn glutWireCylinder(radius: f64, height: f64, slices: i32, stacks: i32) {
    guard(|| shapes::cylinder(radius as f32, height as f32, slices, stacks, true))
}
#[no_mangle]
pub extern "C" fn glutSolidTeapot(size: f64) {
    guard(|| teapot::solid(size as f32))
}
#[no_mangle]
pub extern "C" fn glutWireTeapot(size: f64) {
    guard(|| teapot::wire(size as f32))
}

fn cube(size: f64, wire: bool) {
    use std::sync::OnceLock;
    static UNIT: OnceLock<shapes::Unrolled> = OnceLock::new();
    let u = UNIT.get_or_init(|| shapes::unroll(&shapes::CUBE));
    let size = size as f32;
    if size == 1.0 {
        shapes::draw_polyhedron(u, &u.verts, wire);
    } else {
        let scaled: Vec<f32> = u.verts.iter().map(|v| size * v).collect();
        shapes::draw_polyhedron(u, &scaled, wire);
    }
}

#[no_mangle]
pub extern "C" fn glutSolidCube(size: f64) {
    guard(|| cube(size, false))
}
#[no_mangle]
pub extern "C" fn glutWireCube(size: f64) {
    guard(|| cube(size, true))
}

macro_rules! polyhedra {
    ($( $solid:ident, $wire:ident = $shape:ident; )*) => { $(
        #[no_mangle]
        pub extern "C" fn $solid() {
            guard(|| polyhedron(&shapes::$shape, false))
        }
        #[no_mangle]
        pub extern "C" fn $wire() {
            guard(|| polyhedron(&shapes::$shape, true))
        }
    )* };
}

fn polyhedron(p: &'static shapes::Polyhedron, wire: bool) {
    use std::collections::HashMap;
    use std::sync::Mutex;
    static CACHE: Mutex<Option<HashMap<usize, &'static shapes::Unrolled>>> = Mutex::new(None);
    let u = {
        let mut c = CACHE.lock().unwrap_or_else(|e| e.into_inner());
        let map = c.get_or_insert_with(HashMap::new);
        *map.entry(p as *const _ as usize)
            .or_insert_with(|| Box::leak(Box::new(shapes::unroll(p))))
    };
    shapes::draw_polyhedron(u, &u.verts, wire);
}

polyhedra! {
    glutSolidDodecahedron, glutWireDodecahedron = DODECAHEDRON;
    glutSolidIcosahedron, glutWireIcosahedron = ICOSAHEDRON;
    glutSolidOctahedron, glutWireOctahedron = OCTAHEDRON;
    glutSolidTetrahedron, glutWireTetrahedron = TETRAHEDRON;
    glutSolidRhombicDodecahedron, glutWireRhombicDodecahedron = RHOMBIC_DODECAHEDRON;
}
