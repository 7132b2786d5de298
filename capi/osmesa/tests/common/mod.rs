//! A context with its own client buffer, current on the calling thread (each test thread
//! sets up its own: the current context is thread-local).
#![allow(dead_code)]

pub use glemu::gl_enums as gl;
pub use OSMesa::*;

pub struct Session {
    pub ctx: OSMesaContext,
    pub buf: Vec<u8>,
    pub w: i32,
    pub h: i32,
}

impl Session {
    /// An RGBA context with depth 24 / stencil 8, current on a `w` × `h` buffer of `fill`.
    pub fn rgba(w: i32, h: i32, fill: u8) -> Session {
        Session::new(OSMESA_RGBA, 4, w, h, fill)
    }

    pub fn new(format: u32, bpp: usize, w: i32, h: i32, fill: u8) -> Session {
        let ctx = OSMesaCreateContextExt(format, 24, 8, 0, std::ptr::null_mut());
        assert!(!ctx.is_null());
        let mut s = Session { ctx, buf: vec![fill; w as usize * h as usize * bpp], w, h };
        let ty = if format == OSMESA_RGB_565 { gl::UNSIGNED_SHORT_5_6_5 } else { gl::UNSIGNED_BYTE };
        // SAFETY: the buffer holds w × h pixels of the format and outlives the binding
        // (the context is destroyed in Drop before the Vec is freed).
        let ok = unsafe { OSMesaMakeCurrent(s.ctx, s.buf.as_mut_ptr().cast(), ty, w, h) };
        assert_eq!(ok, GL_TRUE);
        s
    }

    /// Bytes of pixel (x, y) counted from the start of the buffer.
    pub fn px(&self, x: i32, y: i32, bpp: usize) -> &[u8] {
        let i = (y as usize * self.w as usize + x as usize) * bpp;
        &self.buf[i..i + bpp]
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.ctx);
    }
}

pub const GL_TRUE: u8 = 1;
pub const GL_FALSE: u8 = 0;
