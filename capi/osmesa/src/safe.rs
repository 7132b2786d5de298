//! glemu's OSMesa from Rust, safely: [`OsMesaContext`] owns a context and the buffer it
//! renders into, loads GL 2.1 compatibility bindings ([`crate::bindings`]) through
//! OSMesaGetProcAddress, and destroys the context when dropped.
//!
//! ```
//! use OSMesa::{bindings as gl, OsMesaContext, PixelFormat};
//!
//! let mut ctx = OsMesaContext::new(PixelFormat::Rgba, 24, 0, 16, 32, 32).unwrap();
//! let g = ctx.gl().clone();
//! // SAFETY: the bindings were loaded for `ctx`, which is current on this thread.
//! unsafe {
//!     g.ClearColor(0.0, 0.0, 1.0, 1.0);
//!     g.Clear(gl::COLOR_BUFFER_BIT);
//!     g.Color3f(1.0, 0.0, 0.0);
//!     g.Begin(gl::TRIANGLES); // the fixed function the `gl` crate does not have
//!     g.Vertex2f(-1.0, -1.0);
//!     g.Vertex2f(3.0, -1.0);
//!     g.Vertex2f(-1.0, 3.0);
//!     g.End();
//! }
//! assert_eq!(&ctx.pixels()[..4], &[255, 0, 0, 255]);
//! ```

use crate::bindings;
use crate::osmesa::{OSMesaCreateContextExt, OSMesaDestroyContext, OSMesaGetCurrentContext, OSMesaGetProcAddress, OSMesaMakeCurrent};
use crate::osmesa::OSMesaContext;
use std::ffi::{c_void, CString};

/// The layout of the buffer an [`OsMesaContext`] renders into (8 bits per channel).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PixelFormat {
    /// R, G, B, A bytes (OSMESA_RGBA).
    Rgba,
    /// B, G, R, A bytes (OSMESA_BGRA).
    Bgra,
    /// A, R, G, B bytes (OSMESA_ARGB).
    Argb,
    /// R, G, B bytes (OSMESA_RGB).
    Rgb,
    /// B, G, R bytes (OSMESA_BGR).
    Bgr,
}

impl PixelFormat {
    fn osmesa(self) -> u32 {
        match self {
            PixelFormat::Rgba => 0x1908,
            PixelFormat::Bgra => 0x1,
            PixelFormat::Argb => 0x2,
            PixelFormat::Rgb => 0x1907,
            PixelFormat::Bgr => 0x4,
        }
    }

    /// Bytes per pixel.
    pub fn bytes(self) -> usize {
        match self {
            PixelFormat::Rgba | PixelFormat::Bgra | PixelFormat::Argb => 4,
            PixelFormat::Rgb | PixelFormat::Bgr => 3,
        }
    }
}

/// Why an [`OsMesaContext`] could not be made.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum OsMesaError {
    /// OSMesaCreateContextExt refused the format or buffer sizes.
    Create,
    /// OSMesaMakeCurrent refused the buffer (a size of 0 or above the maximum viewport).
    MakeCurrent,
}

impl std::fmt::Display for OsMesaError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            OsMesaError::Create => "OSMesaCreateContextExt failed",
            OsMesaError::MakeCurrent => "OSMesaMakeCurrent failed",
        })
    }
}

impl std::error::Error for OsMesaError {}

/// An OSMesa context of this library with its own buffer, current on the thread that
/// made it. GL calls go to the thread's current context: [`OsMesaContext::gl`] makes this
/// one current first. Not `Send`: OSMesa's current context is per thread.
pub struct OsMesaContext {
    raw: OSMesaContext,
    buffer: Vec<u8>,
    format: PixelFormat,
    width: u32,
    height: u32,
    gl: bindings::Gl,
}

impl OsMesaContext {
    /// A context rendering `width` × `height` pixels of `format` into a buffer it owns,
    /// with depth, stencil and accumulation buffers of the bits given (0: none), made
    /// current on this thread.
    pub fn new(format: PixelFormat, depth_bits: i32, stencil_bits: i32, accum_bits: i32, width: u32, height: u32) -> Result<OsMesaContext, OsMesaError> {
        let raw = OSMesaCreateContextExt(format.osmesa(), depth_bits, stencil_bits, accum_bits, std::ptr::null_mut());
        if raw.is_null() {
            return Err(OsMesaError::Create);
        }
        let len = (width as usize).saturating_mul(height as usize).saturating_mul(format.bytes());
        let gl = bindings::Gl::load_with(|name| {
            let Ok(c) = CString::new(name) else { return std::ptr::null() };
            // SAFETY: `c` is a NUL-terminated name that lives across the call.
            unsafe { OSMesaGetProcAddress(c.as_ptr()) }.map_or(std::ptr::null(), |f| f as *const c_void)
        });
        let mut ctx = OsMesaContext { raw, buffer: vec![0; len], format, width, height, gl };
        ctx.make_current()?;
        Ok(ctx)
    }

    /// Make this context current on the calling thread, rendering into its buffer.
    pub fn make_current(&mut self) -> Result<(), OsMesaError> {
        let (w, h) = (i32::try_from(self.width), i32::try_from(self.height));
        let (Ok(w), Ok(h)) = (w, h) else { return Err(OsMesaError::MakeCurrent) };
        // SAFETY: the buffer holds width × height pixels of the context's format and lives
        // as long as the context (Drop destroys the context before the buffer is freed; the
        // vector is never resized, so moving `self` does not move its pixels).
        let ok = unsafe { OSMesaMakeCurrent(self.raw, self.buffer.as_mut_ptr().cast(), 0x1401, w, h) };
        if ok == 0 {
            return Err(OsMesaError::MakeCurrent);
        }
        Ok(())
    }

    /// The GL 2.1 compatibility bindings, with this context made current on the calling
    /// thread (if another was). Calling them is `unsafe`: they are C functions taking raw
    /// pointers; with this context current their other preconditions are GL's.
    pub fn gl(&mut self) -> &bindings::Gl {
        if OSMesaGetCurrentContext() != self.raw {
            // The buffer was accepted when the context was made; it is accepted again.
            let _ = self.make_current();
        }
        &self.gl
    }

    /// The finished frame: everything drawn is rendered (glFinish), then the buffer's
    /// pixels, rows bottom-up (OSMesa's default), in the context's format.
    pub fn pixels(&mut self) -> &[u8] {
        let g = self.gl().clone();
        // SAFETY: glFinish takes no arguments; the bindings were loaded for this context,
        // current on this thread (`gl`).
        unsafe { g.Finish() };
        &self.buffer
    }

    /// The buffer's width, height and format.
    pub fn size(&self) -> (u32, u32, PixelFormat) {
        (self.width, self.height, self.format)
    }
}

impl Drop for OsMesaContext {
    fn drop(&mut self) {
        OSMesaDestroyContext(self.raw);
    }
}
