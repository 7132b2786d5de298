//! The one C boundary of glemu's libraries (libOSMesa.so.8 / libGL.so.1 in `capi/osmesa`,
//! libglut.so.3 in `capi/glut`):
//!
//! - [`guard`]: every `extern "C"` body runs under it, so no panic crosses into C; a panic
//!   (a bug in glemu) becomes the return type's default value ([`CDefault`]: 0, NULL,
//!   GL_FALSE) and a line on stderr naming the library.
//! - [`ptr`]: every read and write of client memory — NULL checks, unaligned access, length
//!   limits, C strings — so an `unsafe` dereference of a C pointer lives in one file.
//!
//! It knows nothing of GL: what a pointer holds (how many values a parameter name takes) is
//! the core's rule (`glemu::raw::params`), and what a library does without a context is that
//! library's.

pub mod ptr;

use std::panic::{catch_unwind, AssertUnwindSafe};

/// The value an export returns when it cannot do its work.
pub trait CDefault {
    fn c_default() -> Self;
}

macro_rules! c_default_zero {
    ($($t:ty),*) => { $(impl CDefault for $t { fn c_default() -> Self { 0 as $t } })* };
}
c_default_zero!(u8, i8, u16, i16, u32, i32, u64, i64, usize, isize, f32, f64);

impl CDefault for () {
    fn c_default() {}
}
impl<T> CDefault for *const T {
    fn c_default() -> Self {
        std::ptr::null()
    }
}
impl<T> CDefault for *mut T {
    fn c_default() -> Self {
        std::ptr::null_mut()
    }
}
impl<T> CDefault for Option<T> {
    fn c_default() -> Self {
        None
    }
}

/// Run `f`, turning a panic into `R::c_default()`; `lib` names the library in the message.
pub fn guard<R: CDefault>(lib: &str, f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("{lib}: internal error (a panic was caught at the C boundary)");
        R::c_default()
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_panic_becomes_the_default_value() {
        let r: *const u8 = guard("test", || panic!("inside"));
        assert!(r.is_null());
        assert_eq!(guard("test", || -> i32 { panic!("inside") }), 0);
        assert_eq!(guard("test", || 7u32), 7);
    }
}
