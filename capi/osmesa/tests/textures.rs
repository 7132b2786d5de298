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
    // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and writes.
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

/// 1D images through pixel buffers (GL 2.1 §4.3.5) at the C ABI: glTexImage1D and
/// glTexSubImage1D read an unpack buffer at their offsets, glGetTexImage writes a pack
/// buffer at its offset; NULL is offset 0 while a buffer is bound.
#[test]
fn one_dimensional_images_through_pixel_buffers() {
    let _s = Session::rgba(4, 4, 0);
    let mut b = [0u32; 2];
    let src: Vec<u8> = (0..32).map(|i| (i * 9) as u8).collect();
    glPixelStorei(gl::UNPACK_ALIGNMENT, 1);
    // SAFETY: room for two names; `src` holds the 32 bytes glBufferData reads; every image
    // pointer below is an offset into a bound buffer, never read as an address.
    unsafe {
        glGenBuffers(2, b.as_mut_ptr());
        glBindBuffer(gl::PIXEL_UNPACK_BUFFER, b[0]);
        glBufferData(gl::PIXEL_UNPACK_BUFFER, 32, src.as_ptr().cast(), gl::STATIC_DRAW);
        glTexImage1D(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, 8 as *const _);
        glTexSubImage1D(gl::TEXTURE_1D, 0, 1, 1, gl::RGB, gl::UNSIGNED_BYTE, null());
        assert_eq!(glGetError(), 0);
        glTexImage1D(gl::TEXTURE_1D, 0, gl::RGBA as i32, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, 8 as *const _);
        assert_eq!(glGetError(), gl::INVALID_OPERATION, "24 bytes from offset 8 of 32");
        glBindBuffer(gl::PIXEL_UNPACK_BUFFER, 0);
        glBindBuffer(gl::PIXEL_PACK_BUFFER, b[1]);
        glBufferData(gl::PIXEL_PACK_BUFFER, 20, null(), gl::STREAM_READ);
        glGetTexImage(gl::TEXTURE_1D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 4 as *mut _);
        assert_eq!(glGetError(), 0);
        let mut out = [0u8; 20];
        glGetBufferSubData(gl::PIXEL_PACK_BUFFER, 0, 20, out.as_mut_ptr().cast());
        let mut want = vec![0u8; 4];
        want.extend_from_slice(&src[8..12]);
        want.extend_from_slice(&[src[0], src[1], src[2], 255]); // RGB data: alpha 1
        want.extend_from_slice(&src[16..24]);
        assert_eq!(&out[..], &want[..]);
        glGetTexImage(gl::TEXTURE_1D, 0, gl::RGBA, gl::UNSIGNED_BYTE, 5 as *mut _);
        assert_eq!(glGetError(), gl::INVALID_OPERATION, "16 bytes from offset 5 of 20");
    }
}
