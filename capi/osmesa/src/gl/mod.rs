//! The gl* exports, one file per GL area. Listable commands become `Cmd`s submitted to the
//! core (`Context::submit`); queries and client-side calls are `Context` methods.

/// `name(c0, c1, …)` and `namev(const T *v)` of one attribute: a listable command
/// built by `$make` from the components (vertex.rs, rasterpos.rs).
macro_rules! attr {
    ($f:ident, $fv:ident, $t:ty, $n:literal, [$($a:ident),+], $make:ident) => {
        #[no_mangle]
        pub extern "C" fn $f($($a: $t),+) {
            with_gl(|c| c.submit($make(&[$($a),+])));
        }
        /// # Safety
        /// `v` is NULL (the call is ignored) or points to the components.
        #[no_mangle]
        pub unsafe extern "C" fn $fv(v: *const $t) {
            with_gl(|c| {
                // SAFETY: the function's contract.
                if let Some(v) = unsafe { ptr::read::<$t, $n>(v) } {
                    c.submit($make(&v));
                }
            });
        }
    };
}

pub mod aliases;
pub mod arrays;
pub mod buffers;
pub mod fragment;
pub mod framebuffers;
pub mod lighting;
pub mod lists;
pub mod pixels;
pub mod query;
pub mod raster;
pub mod rasterpos;
pub mod state;
pub mod texenv;
pub mod texture;
pub mod transform;
pub mod unsupported;
pub mod vertex;
