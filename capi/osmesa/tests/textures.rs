//! The texture entry points through the C ABI: slices sized by the unpack/pack state,
//! NULL pointers, absurd sizes (errors, never a crash).

mod common;
use common::*;
use std::ptr::{null, null_mut};

#[test]
fn round_trip_through_pointers() {
    let _s = Session::rgba(4, 4, 0);
    let mut names = [0u32; 2];
    // SAFETY: room for two names.
    unsafe { glGenTextures(2, names.as_mut_ptr()) };
    assert_eq!(names, [1, 2]);
    glBindTexture(gl::TEXTURE_2D, names[1]);
    assert_eq!(glIsTexture(names[1]), GL_TRUE);
    assert_eq!(glIsTexture(names[0]), GL_FALSE);
    // 3×1 RGB with UNPACK_ALIGNMENT 1: exactly 9 bytes are read.
    glPixelStorei(gl::UNPACK_ALIGNMENT, 1);
    let px: Vec<u8> = (1..=9).collect();
    // SAFETY: 9 bytes, the size the unpack state gives.
    unsafe { glTexImage2D(gl::TEXTURE_2D, 0, gl::RGB as i32, 3, 1, 0, gl::RGB, gl::UNSIGNED_BYTE, px.as_ptr().cast()) };
    assert_eq!(glGetError(), 0);
    let mut out = [0u8; 12];
    // SAFETY: 12 bytes for 3 RGBA ubyte texels (PACK_ALIGNMENT 4: one row of 12).
    unsafe { glGetTexImage(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, out.as_mut_ptr().cast()) };
    assert_eq!(out, [1, 2, 3, 255, 4, 5, 6, 255, 7, 8, 9, 255]);
    let mut w = 0;
    // SAFETY: room for one value.
    unsafe { glGetTexLevelParameteriv(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH, &mut w) };
    assert_eq!(w, 3);
    let border = [0.25f32, 0.5, 2.0, -1.0];
    // SAFETY: four floats.
    unsafe { glTexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, border.as_ptr()) };
    let mut got = [0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetTexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, got.as_mut_ptr()) };
    assert_eq!(got, [0.25, 0.5, 1.0, 0.0]);
    let mut b = 0i32;
    // SAFETY: room for one GLint.
    unsafe { glGetIntegerv(gl::TEXTURE_BINDING_2D, &mut b) };
    assert_eq!(b, 2);
    // SAFETY: one name.
    unsafe { glDeleteTextures(1, &names[1]) };
    unsafe { glGetIntegerv(gl::TEXTURE_BINDING_2D, &mut b) };
    assert_eq!(b, 0);
    assert_eq!(glGetError(), 0);
}

#[test]
fn null_and_absurd_arguments() {
    let _s = Session::rgba(4, 4, 0);
    // SAFETY: NULL and invalid sizes are what is tested; each call documents them.
    unsafe {
        glGenTextures(3, null_mut());
        assert_eq!(glGetError(), 0);
        glGenTextures(-1, null_mut());
        assert_eq!(glGetError(), gl::INVALID_VALUE);
        glDeleteTextures(5, null());
        glPrioritizeTextures(2, null(), null());
        assert_eq!(glGetError(), 0);
        assert_eq!(glAreTexturesResident(1, null(), null_mut()), GL_TRUE);
        glTexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, null());
        glTexParameteriv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, null());
        glGetTexParameteriv(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, null_mut());
        glGetTexLevelParameterfv(gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH, null_mut());
        assert_eq!(glGetError(), 0);
        // NULL image data: undefined contents, no error.
        glTexImage2D(gl::TEXTURE_2D, 0, gl::RGBA as i32, 16, 16, 0, gl::RGBA, gl::UNSIGNED_BYTE, null());
        assert_eq!(glGetError(), 0);
        glTexSubImage2D(gl::TEXTURE_2D, 0, 0, 0, 2, 2, gl::RGBA, gl::UNSIGNED_BYTE, null());
        assert_eq!(glGetError(), 0);
        glGetTexImage(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, null_mut());
        assert_eq!(glGetError(), gl::INVALID_OPERATION, "no room for the image");
        // 1<<30 texels: refused before anything is read or allocated.
        let one = [0u8; 4];
        glTexImage2D(gl::TEXTURE_2D, 0, gl::RGBA as i32, 1 << 15, 1 << 15, 0, gl::RGBA, gl::UNSIGNED_BYTE, one.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_VALUE);
        glTexImage2D(gl::TEXTURE_2D, 0, gl::RGBA as i32, i32::MAX, i32::MAX, 0, gl::RGBA, gl::FLOAT, one.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_VALUE);
        glTexSubImage2D(gl::TEXTURE_2D, 0, 0, 0, i32::MAX, i32::MAX, gl::RGBA, gl::UNSIGNED_BYTE, one.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_VALUE);
        glTexImage1D(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, 0x1234, gl::UNSIGNED_BYTE, one.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_ENUM);
        glCopyTexImage2D(gl::TEXTURE_2D, 0, gl::RGBA, -100, -100, 8, 8, 0);
        assert_eq!(glGetError(), 0, "outside the framebuffer reads 0");
        glCopyTexSubImage2D(gl::TEXTURE_2D, 0, 0, 0, i32::MIN, i32::MAX, 8, 8);
        assert_eq!(glGetError(), 0);
        glCopyTexImage1D(gl::TEXTURE_1D, 0, gl::RGBA, 0, 0, 3, 1);
        glCopyTexSubImage1D(gl::TEXTURE_1D, 0, -1, 0, 0, 3);
        assert_eq!(glGetError(), 0);
    }
}
