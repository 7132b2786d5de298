//! The GLX entry points of the Linux OpenGL ABI that a headless program needs from
//! libGL.so.1 (`include/GL/glemu_glx.h`): `glXGetProcAddressARB` and GLX 1.4's
//! `glXGetProcAddress`, which glad-style loaders `dlsym` from libGL.so.1 and then take
//! every gl* function through. They answer as `OSMesaGetProcAddress` does. glemu has no
//! X display, so no other GLX function is exported: a program that opens a display or
//! makes a GLX context current fails to link or load, rather than rendering nothing.

use crate::osmesa::{OSMesaGetProcAddress, OSMESAproc};
use crate::types::*;

/// # Safety
/// `proc_name` is NULL (→ NULL) or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddressARB(proc_name: *const GLubyte) -> OSMESAproc {
    // SAFETY: the function's contract, which is OSMesaGetProcAddress's.
    unsafe { OSMesaGetProcAddress(proc_name.cast()) }
}

/// # Safety
/// As [`glXGetProcAddressARB`].
#[no_mangle]
pub unsafe extern "C" fn glXGetProcAddress(proc_name: *const GLubyte) -> OSMESAproc {
    // SAFETY: as above.
    unsafe { OSMesaGetProcAddress(proc_name.cast()) }
}
