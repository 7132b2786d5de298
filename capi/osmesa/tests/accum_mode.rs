//! Choosing the accumulation buffer's arithmetic at context creation: the GLEMU_ACCUM_MODE
//! attribute of OSMesaCreateContextAttribs (include/GL/glemu.h) and the GLEMU_ACCUM
//! environment variable. One test function, because the variable is process-wide.

mod common;
use common::*;
use OSMesa::osmesa::{GLEMU_ACCUM_FLOAT, GLEMU_ACCUM_MESA, GLEMU_ACCUM_MODE, OSMESA_ACCUM_BITS, OSMESA_FORMAT};

/// Creates a 1×1 RGBA context (with `attribs`, or through OSMesaCreateContextExt when None),
/// makes it current and returns (GL_ACCUM_RED_BITS, the red byte after ClearAccum(0.5) +
/// RETURN 1): 16 and 127 in Mesa mode, 32 and 128 in float mode.
fn probe(attribs: Option<&[i32]>) -> Option<(i32, u8)> {
    let ctx = match attribs {
        // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and
        // writes.
        Some(a) => unsafe { OSMesaCreateContextAttribs(a.as_ptr(), std::ptr::null_mut()) },
        None => OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 16, std::ptr::null_mut()),
    };
    if ctx.is_null() {
        return None;
    }
    let mut buf = [0u8; 4];
    // SAFETY: a 1×1 RGBA buffer that outlives the binding (destroyed below).
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1) }, GL_TRUE);
    let mut bits = -1;
    // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and writes.
    unsafe { glGetIntegerv(gl::ACCUM_RED_BITS, &mut bits) };
    glClearAccum(0.5, 0.5, 0.5, 0.5);
    glClear(gl::ACCUM_BUFFER_BIT);
    glAccum(gl::RETURN, 1.0);
    glFinish();
    assert_eq!(glGetError(), gl::NO_ERROR);
    OSMesaDestroyContext(ctx);
    Some((bits, buf[0]))
}

#[test]
fn attribute_then_environment_then_float() {
    let with = |mode: i32| [OSMESA_FORMAT, OSMESA_RGBA as i32, OSMESA_ACCUM_BITS, 16, GLEMU_ACCUM_MODE, mode, 0];
    std::env::remove_var("GLEMU_ACCUM");
    assert_eq!(probe(None), Some((32, 128)), "default: float");
    assert_eq!(probe(Some(&with(GLEMU_ACCUM_MESA))), Some((16, 127)));
    assert_eq!(probe(Some(&with(GLEMU_ACCUM_FLOAT))), Some((32, 128)));
    assert_eq!(probe(Some(&with(0x1234))), None, "unknown mode value → NULL context");
    std::env::set_var("GLEMU_ACCUM", "mesa");
    assert_eq!(probe(None), Some((16, 127)), "GLEMU_ACCUM=mesa");
    assert_eq!(probe(Some(&with(GLEMU_ACCUM_FLOAT))), Some((32, 128)), "the attribute wins");
    std::env::set_var("GLEMU_ACCUM", "Float");
    assert_eq!(probe(Some(&[OSMESA_FORMAT, OSMESA_RGBA as i32, OSMESA_ACCUM_BITS, 16, 0])), Some((32, 128)));
    std::env::set_var("GLEMU_ACCUM", "bogus");
    assert_eq!(probe(None), Some((32, 128)), "unknown values are ignored");
    std::env::remove_var("GLEMU_ACCUM");
}
