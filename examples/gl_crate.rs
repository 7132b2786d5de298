//! glemu through the `gl` crate: its core-profile calls (glClear, glScissor, glReadPixels,
//! …) load from glemu's OSMesaGetProcAddress like any GL's. The fixed-function calls it
//! does not have (glBegin, glColor, glVertex) come from `OSMesa::bindings`, the
//! compatibility bindings. Clears the frame blue, a scissored square green, draws a red
//! triangle, and reads a row back with glReadPixels.
//!
//! ```text
//! cargo run --release --example gl_crate
//! ```

use OSMesa::{bindings, OsMesaContext, OsMesaError, PixelFormat};
use std::ffi::{c_void, CString};

/// The frame at `size`², RGBA rows bottom-up, as glReadPixels returns it.
pub fn render(size: u32) -> Result<Vec<u8>, OsMesaError> {
    let mut ctx = OsMesaContext::new(PixelFormat::Rgba, 24, 8, 0, size, size)?;
    gl::load_with(|name| {
        let Ok(c) = CString::new(name) else { return std::ptr::null() };
        // SAFETY: `c` is a NUL-terminated name that lives across the call.
        unsafe { OSMesa::OSMesaGetProcAddress(c.as_ptr()) }.map_or(std::ptr::null(), |f| f as *const c_void)
    });
    let compat = ctx.gl().clone();
    let s = size as i32;
    let mut out = vec![0u8; size as usize * size as usize * 4];
    // SAFETY: both sets of bindings were loaded from this library, whose context `ctx` is
    // current on this thread; `out` holds the size² RGBA pixels glReadPixels writes.
    unsafe {
        gl::ClearColor(0.0, 0.0, 1.0, 1.0);
        gl::Clear(gl::COLOR_BUFFER_BIT);
        gl::Enable(gl::SCISSOR_TEST);
        gl::Scissor(0, 0, s / 2, s / 2);
        gl::ClearColor(0.0, 1.0, 0.0, 1.0);
        gl::Clear(gl::COLOR_BUFFER_BIT);
        gl::Disable(gl::SCISSOR_TEST);
        // The triangle covers the top-right corner only.
        compat.Color3f(1.0, 0.0, 0.0);
        compat.Begin(bindings::TRIANGLES);
        compat.Vertex2f(0.5, 0.5);
        compat.Vertex2f(1.0, 0.5);
        compat.Vertex2f(1.0, 1.0);
        compat.End();
        gl::ReadPixels(0, 0, s, s, gl::RGBA, gl::UNSIGNED_BYTE, out.as_mut_ptr().cast());
        assert_eq!(gl::GetError(), gl::NO_ERROR);
    }
    Ok(out)
}

#[allow(dead_code)]
fn main() -> Result<(), OsMesaError> {
    let px = render(64)?;
    let at = |x: usize, y: usize| &px[(y * 64 + x) * 4..][..4];
    println!("bottom-left {:?}, top-left {:?}, top-right {:?}", at(2, 2), at(2, 61), at(61, 61));
    Ok(())
}
