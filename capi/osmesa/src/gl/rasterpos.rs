//! The current raster position and bitmaps (§2.13, §3.7): glRasterPos, glWindowPos (GL 1.4),
//! glBitmap.
//!
//! Positions are converted as is (integers to float, doubles rounded to float; missing z 0,
//! w 1). glBitmap reads as many bytes as the core says the bitmap occupies under the current
//! GL_UNPACK_* state (`Context::bitmap_size`); a NULL bitmap draws nothing but still moves the
//! raster position, as glBitmap(0, 0, …, NULL) is used to do.

use crate::boundary::with_gl;
use crate::ptr::{self, Comp};
use crate::types::*;
use glemu::Cmd;

fn raster_pos<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    Cmd::RasterPos(ptr::raw(v, [0.0, 0.0, 0.0, 1.0]))
}
fn window_pos<T: Comp, const N: usize>(v: &[T; N]) -> Cmd {
    let [x, y, z, _] = ptr::raw(v, [0.0; 4]);
    Cmd::WindowPos([x, y, z])
}


attr!(glRasterPos2s, glRasterPos2sv, GLshort, 2, [x, y], raster_pos);
attr!(glRasterPos2i, glRasterPos2iv, GLint, 2, [x, y], raster_pos);
attr!(glRasterPos2f, glRasterPos2fv, GLfloat, 2, [x, y], raster_pos);
attr!(glRasterPos2d, glRasterPos2dv, GLdouble, 2, [x, y], raster_pos);
attr!(glRasterPos3s, glRasterPos3sv, GLshort, 3, [x, y, z], raster_pos);
attr!(glRasterPos3i, glRasterPos3iv, GLint, 3, [x, y, z], raster_pos);
attr!(glRasterPos3f, glRasterPos3fv, GLfloat, 3, [x, y, z], raster_pos);
attr!(glRasterPos3d, glRasterPos3dv, GLdouble, 3, [x, y, z], raster_pos);
attr!(glRasterPos4s, glRasterPos4sv, GLshort, 4, [x, y, z, w], raster_pos);
attr!(glRasterPos4i, glRasterPos4iv, GLint, 4, [x, y, z, w], raster_pos);
attr!(glRasterPos4f, glRasterPos4fv, GLfloat, 4, [x, y, z, w], raster_pos);
attr!(glRasterPos4d, glRasterPos4dv, GLdouble, 4, [x, y, z, w], raster_pos);

attr!(glWindowPos2s, glWindowPos2sv, GLshort, 2, [x, y], window_pos);
attr!(glWindowPos2i, glWindowPos2iv, GLint, 2, [x, y], window_pos);
attr!(glWindowPos2f, glWindowPos2fv, GLfloat, 2, [x, y], window_pos);
attr!(glWindowPos2d, glWindowPos2dv, GLdouble, 2, [x, y], window_pos);
attr!(glWindowPos3s, glWindowPos3sv, GLshort, 3, [x, y, z], window_pos);
attr!(glWindowPos3i, glWindowPos3iv, GLint, 3, [x, y, z], window_pos);
attr!(glWindowPos3f, glWindowPos3fv, GLfloat, 3, [x, y, z], window_pos);
attr!(glWindowPos3d, glWindowPos3dv, GLdouble, 3, [x, y, z], window_pos);

/// # Safety
/// With a pixel unpack buffer bound `bitmap` is an offset into it, not dereferenced;
/// otherwise `bitmap` is NULL or holds the bitmap as laid out by the GL_UNPACK_* state (§3.6.1,
/// Table 3.1 with type GL_BITMAP): at least as many bytes as `Context::bitmap_size` says.
#[no_mangle]
pub unsafe extern "C" fn glBitmap(
    width: GLsizei,
    height: GLsizei,
    xorig: GLfloat,
    yorig: GLfloat,
    xmove: GLfloat,
    ymove: GLfloat,
    bitmap: *const GLubyte,
) {
    with_gl(|c| {
        let len = c.bitmap_size(width, height);
        // With PIXEL_UNPACK_BUFFER bound `bitmap` is an offset into it (§4.3.5).
        let pbo = |c: &mut glemu::Context, d: &[u8]| c.bitmap(width, height, xorig, yorig, xmove, ymove, Some(d));
        if c.with_unpack_buffer(bitmap as usize, Some(len), glemu::gl_enums::BITMAP, pbo).is_some() {
            return;
        }
        // SAFETY: the function's contract.
        let data = unsafe { ptr::bytes(bitmap, len) };
        let data = (!bitmap.is_null()).then_some(data);
        c.bitmap(width, height, xorig, yorig, xmove, ymove, data);
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variants_become_the_canonical_form() {
        assert_eq!(raster_pos(&[1i16, 2]), Cmd::RasterPos([1.0, 2.0, 0.0, 1.0]));
        assert_eq!(raster_pos(&[1.5f64, 2.0, 3.0]), Cmd::RasterPos([1.5, 2.0, 3.0, 1.0]));
        assert_eq!(raster_pos(&[1i32, 2, 3, 4]), Cmd::RasterPos([1.0, 2.0, 3.0, 4.0]));
        assert_eq!(window_pos(&[7i32, 8]), Cmd::WindowPos([7.0, 8.0, 0.0]));
        assert_eq!(window_pos(&[0.5f32, 1.0, 0.25]), Cmd::WindowPos([0.5, 1.0, 0.25]));
    }
}
