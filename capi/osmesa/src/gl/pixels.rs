//! Pixel storage and reading pixels back (§3.6.1, §4.3.2).

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;

#[no_mangle]
pub extern "C" fn glPixelStoref(pname: GLenum, param: GLfloat) {
    with_gl(|c| c.pixel_store(pname, param));
}
#[no_mangle]
pub extern "C" fn glPixelStorei(pname: GLenum, param: GLint) {
    // Exact for every value that can matter (|param| < 2^24).
    with_gl(|c| c.pixel_store(pname, param as f32));
}

/// The core says how many bytes the packed rectangle occupies under the current pack
/// state (`pixel_pack_size`, None for a bad format/type); that many bytes at `pixels`
/// become the destination slice.
///
/// # Safety
/// With a pixel pack buffer bound, `pixels` is an offset into it and is not dereferenced.
/// Otherwise `pixels` is NULL (nothing is read; errors are still checked) or has room for the
/// rectangle as packed by the GL_PACK_* state (§4.3.2).
#[no_mangle]
pub unsafe extern "C" fn glReadPixels(x: GLint, y: GLint, width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pixels: *mut c_void) {
    with_gl(|c| {
        let len = c.pixel_pack_size(width, height, format, ty);
        // With PIXEL_PACK_BUFFER bound `pixels` is an offset into it (§4.3.5).
        if c.with_pack_buffer(pixels as usize, len, ty, |c, dst| c.read_pixels(x, y, width, height, format, ty, dst)) {
            return;
        }
        // SAFETY: the function's contract.
        let dst = unsafe { ptr::bytes_mut(pixels as *mut u8, len.unwrap_or(0)) };
        c.read_pixels(x, y, width, height, format, ty, dst);
    });
}
