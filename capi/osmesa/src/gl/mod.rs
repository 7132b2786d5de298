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

/// glGen*'s shape for every object type: fill `out` (NULL: nothing written) with `n` names
/// made by `gen`, in chunks, so a huge `n` needs no huge temporary; a negative `n` reaches
/// `gen` for its GL error.
///
/// # Safety
/// `out` is NULL or has room for `n` names.
pub(crate) unsafe fn gen_names(n: crate::types::GLsizei, out: *mut crate::types::GLuint, gen: impl Fn(&mut glemu::Context, i32, &mut [u32])) {
    crate::boundary::with_gl(|c| {
        if n < 0 || out.is_null() {
            return gen(c, n.min(0), &mut []);
        }
        let mut done = 0usize;
        let mut buf = vec![0u32; (n as usize).min(4096)];
        while done < n as usize {
            let k = (n as usize - done).min(buf.len());
            gen(c, k as i32, &mut buf[..k]);
            // SAFETY: the caller promises room for n names; done + k ≤ n.
            unsafe { crate::ptr::write(out.add(done), buf[..k].iter().copied()) };
            done += k;
        }
    });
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
pub mod select;
pub mod state;
pub mod texenv;
pub mod texture;
pub mod transform;
pub mod unsupported;
pub mod vertex;
