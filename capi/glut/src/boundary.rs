//! No panic crosses into C: every export runs its body through [`guard`] (glemu_ffi's, shared
//! with libOSMesa), which turns a panic (a bug here) into the return type's zero value.

pub use glemu_ffi::CDefault;

pub fn guard<R: CDefault>(f: impl FnOnce() -> R) -> R {
    glemu_ffi::guard("glemu-glut", f)
}
