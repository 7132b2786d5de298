//! No panic crosses into C: every export runs its body through [`guard`], which turns a
//! panic (a bug here) into the return type's zero value.

use std::panic::{catch_unwind, AssertUnwindSafe};

pub trait CDefault {
    fn c_default() -> Self;
}

macro_rules! zero_default {
    ($($t:ty),*) => { $(impl CDefault for $t { fn c_default() -> Self { 0 as $t } })* };
}
zero_default!(i32, u32, f32, f64, usize);

impl CDefault for () {
    fn c_default() {}
}
impl<T> CDefault for *mut T {
    fn c_default() -> Self {
        std::ptr::null_mut()
    }
}
impl<T> CDefault for *const T {
    fn c_default() -> Self {
        std::ptr::null()
    }
}

pub fn guard<R: CDefault>(f: impl FnOnce() -> R) -> R {
    catch_unwind(AssertUnwindSafe(f)).unwrap_or_else(|_| {
        eprintln!("glemu-glut: internal error (panic caught at the C boundary)");
        R::c_default()
    })
}
