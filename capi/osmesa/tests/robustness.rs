//! (c) The C ABI survives bad input: no current context, NULL pointers, bad handles,
//! bad buffers, a destroyed current context, panics, two threads on one context.

mod common;
use common::*;
use std::ffi::c_void;
use std::ptr::{null, null_mut};

#[test]
fn without_a_current_context_calls_do_nothing() {
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 0.0, 0.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    glEnable(0xdead); // would be INVALID_ENUM with a context
    glPassThrough(1.0); // unsupported: INVALID_OPERATION with one
    // SAFETY: NULL bitmap.
    unsafe { glBitmap(1, 1, 0.0, 0.0, 0.0, 0.0, null()) };
    glRasterPos2f(1.0, 1.0);
    glBegin(gl::TRIANGLES);
    glVertex3f(0.0, 0.0, 0.0);
    glEnd();
    glFinish();
    assert_eq!(glGetError(), 0);
    assert!(glGetString(gl::RENDERER).is_null());
    assert_eq!(glIsEnabled(gl::SCISSOR_TEST), 0);
    assert_eq!(glGenLists(3), 0);
    assert_eq!(glIsList(1), 0);
    let mut v = [7i32; 4];
    // SAFETY: room for four GLints.
    unsafe { glGetIntegerv(gl::VIEWPORT, v.as_mut_ptr()) };
    assert_eq!(v, [7; 4], "nothing is written without a context");
    let mut w = -1;
    // SAFETY: room for one GLint.
    unsafe { OSMesaGetIntegerv(OSMESA_WIDTH, &mut w) };
    assert_eq!(w, 0);
    // SAFETY: a call of the C ABI with pointers to live locals of the sizes it reads and writes.
    unsafe { OSMesaGetIntegerv(OSMESA_MAX_WIDTH, &mut w) };
    assert_eq!(w, 16384);
    OSMesaPixelStore(OSMESA_Y_UP, 0);
}

#[test]
fn null_pointers_are_ignored() {
    let _s = Session::rgba(4, 4, 0);
    // SAFETY: NULL is what is being tested; each call documents it as ignored.
    unsafe {
        glGetIntegerv(gl::VIEWPORT, null_mut());
        glGetFloatv(gl::VIEWPORT, null_mut());
        glGetBooleanv(gl::VIEWPORT, null_mut());
        glGetDoublev(gl::VIEWPORT, null_mut());
        glLightfv(gl::LIGHT0, gl::AMBIENT, null());
        glLightiv(gl::LIGHT0, gl::AMBIENT, null());
        glMaterialfv(gl::FRONT, gl::DIFFUSE, null());
        glGetLightfv(gl::LIGHT0, gl::AMBIENT, null_mut());
        glGetMaterialfv(gl::FRONT, gl::AMBIENT, null_mut());
        glFogfv(gl::FOG_COLOR, null());
        glVertex3fv(null());
        glColor4ubv(null());
        glNormal3bv(null());
        glMultiTexCoord2fvARB(gl::TEXTURE0, null());
        glRectfv(null(), null());
        glLoadMatrixf(null());
        glMultTransposeMatrixd(null());
        glClipPlane(gl::CLIP_PLANE0, null());
        glGetClipPlane(gl::CLIP_PLANE0, null_mut());
        glGetPointerv(gl::VERTEX_ARRAY_POINTER, null_mut());
        glEdgeFlagv(null());
        glCallLists(3, gl::UNSIGNED_BYTE, null());
        glMultiDrawArrays(gl::TRIANGLES, null(), null(), 2);
        glMultiDrawElements(gl::TRIANGLES, null(), gl::UNSIGNED_BYTE, null(), 2);
    }
    assert_eq!(glGetError(), 0, "NULL pointers are no-ops, not errors");

    // Drawing with NULL indices or NULL arrays draws nothing and does not crash.
    glEnableClientState(gl::VERTEX_ARRAY);
    glVertexPointer(3, gl::FLOAT, 0, null());
    // SAFETY: NULL indices draw nothing.
    unsafe { glDrawElements(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, null()) };
    glDrawArrays(gl::TRIANGLES, 0, 3);
    glArrayElement(0);
    assert_eq!(glGetError(), 0);
    // Errors are still checked: a bad mode with NULL indices is INVALID_ENUM.
    // SAFETY: as above.
    unsafe { glDrawElements(0xffff, 3, gl::UNSIGNED_BYTE, null()) };
    assert_eq!(glGetError(), gl::INVALID_ENUM);

    // glReadPixels into NULL: no crash; the core reports the missing room.
    // SAFETY: NULL is tested.
    unsafe { glReadPixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, null_mut()) };
    assert_eq!(glGetError(), gl::INVALID_OPERATION);

    // OSMesa queries with NULL outputs.
    // SAFETY: NULL outputs are skipped.
    unsafe {
        OSMesaGetIntegerv(OSMESA_WIDTH, null_mut());
        let s = OSMesaGetCurrentContext();
        assert_eq!(OSMesaGetColorBuffer(s, null_mut(), null_mut(), null_mut(), null_mut()), GL_TRUE);
        assert_eq!(OSMesaGetDepthBuffer(s, null_mut(), null_mut(), null_mut(), null_mut()), GL_TRUE);
        let defaults = OSMesaCreateContextAttribs(null(), null_mut());
        assert!(!defaults.is_null(), "a NULL attribute list means all defaults");
        OSMesaDestroyContext(defaults);
    }
}

#[test]
fn make_current_rejects_bad_buffers() {
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    let mut buf = vec![0u8; 4 * 4 * 4];
    let p = buf.as_mut_ptr().cast();
    // SAFETY: every call either fails before touching the buffer or gets a valid one.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, null_mut(), gl::UNSIGNED_BYTE, 4, 4), GL_FALSE, "NULL buffer");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_BYTE, 0, 4), GL_FALSE, "width 0");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_BYTE, 4, -1), GL_FALSE, "height < 1");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_BYTE, 16385, 1), GL_FALSE, "wider than OSMESA_MAX_WIDTH");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_INT, 4, 4), GL_FALSE, "no RGBA buffer of unsigned ints");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::BYTE, 4, 4), GL_FALSE, "no RGBA buffer of signed bytes");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_SHORT_5_6_5, 4, 4), GL_FALSE, "565 is for OSMESA_RGB_565 only");
        let bogus = 0x1234usize as OSMesaContext;
        assert_eq!(OSMesaMakeCurrent(bogus, p, gl::UNSIGNED_BYTE, 4, 4), GL_FALSE, "unknown handle");
        assert!(OSMesaGetCurrentContext().is_null(), "nothing became current");
        assert_eq!(OSMesaMakeCurrent(ctx, p, gl::UNSIGNED_BYTE, 4, 4), GL_TRUE);
        assert_eq!(OSMesaGetCurrentContext(), ctx);
        // NULL context: release, GL_TRUE.
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), GL_TRUE);
        assert!(OSMesaGetCurrentContext().is_null());
    }
    OSMesaDestroyContext(ctx);
}

/// osmesa.h: OSMesaDestroyContext does not touch the application's buffer — programs free
/// it first (Mesa's osdemo16 / osdemo32: free(buffer), then OSMesaDestroyContext), so a copy
/// into it would write freed memory. Copied layouts (RGB, 16-bit, float) and the direct RGBA
/// one alike.
#[test]
fn destroying_a_context_leaves_its_buffer_alone() {
    for (format, ty, bpp) in [(OSMESA_RGB, gl::UNSIGNED_BYTE, 3), (OSMESA_RGBA, gl::UNSIGNED_SHORT, 8), (OSMESA_RGBA, gl::FLOAT, 16), (OSMESA_RGBA, gl::UNSIGNED_BYTE, 4)] {
        let mut buf = vec![0u8; 4 * 4 * bpp];
        let ctx = OSMesaCreateContextExt(format, 16, 0, 0, null_mut());
        // SAFETY: a 4×4 buffer of the layout that outlives the context.
        assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), ty, 4, 4) }, GL_TRUE);
        glClearColor(1.0, 1.0, 1.0, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        glFinish();
        // The application reuses its buffer, draws more, and destroys the context.
        buf.fill(0x5A);
        glClearColor(0.0, 0.0, 1.0, 1.0);
        glClear(gl::COLOR_BUFFER_BIT);
        OSMesaDestroyContext(ctx);
        assert!(buf.iter().all(|&b| b == 0x5A), "format {format:#x} type {ty:#x}: the buffer was written at destroy");
    }
}

#[test]
fn destroying_the_current_context_makes_later_calls_no_ops() {
    let mut buf = vec![0u8; 2 * 2 * 4];
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: a 2×2 RGBA buffer that outlives the context.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 2, 2) }, GL_TRUE);
    glEnable(0xdead);
    OSMesaDestroyContext(ctx);
    assert!(OSMesaGetCurrentContext().is_null());
    assert_eq!(glGetError(), 0, "the pending error went with the context");
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(buf, vec![0u8; 16], "no drawing after the context is gone");
    // The handle is dead: every use fails instead of crashing.
    OSMesaDestroyContext(ctx);
    OSMesaDestroyContext(null_mut());
    OSMesaDestroyContext(0x5678usize as OSMesaContext);
    // SAFETY: the calls fail on the handle before touching the buffer.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 2, 2), GL_FALSE);
        let (mut w, mut p) = (-1, std::ptr::dangling_mut::<std::ffi::c_void>());
        assert_eq!(OSMesaGetColorBuffer(ctx, &mut w, null_mut(), null_mut(), &mut p), GL_FALSE);
        assert_eq!((w, p), (0, null_mut()));
    }
}

#[test]
fn a_context_destroyed_by_another_thread_goes_quiet_here() {
    let mut buf = vec![0u8; 4];
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: a 1×1 RGBA buffer that outlives the context.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1) }, GL_TRUE);
    let h = ctx as usize;
    std::thread::spawn(move || OSMesaDestroyContext(h as OSMesaContext)).join().unwrap();
    assert!(OSMesaGetCurrentContext().is_null());
    glClearColor(1.0, 1.0, 1.0, 1.0);
    glClear(gl::COLOR_BUFFER_BIT);
    glFinish();
    assert_eq!(glGetString(gl::RENDERER), null());
    assert_eq!(buf, [0; 4], "the buffer is not touched after the context was destroyed");
    // SAFETY: releasing.
    assert_eq!(unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) }, GL_TRUE);
}

#[test]
fn create_context_rejects_what_mesa_rejects() {
    let nul = null_mut();
    // Colour index: Mesa 22.3 makes the context and refuses every buffer for it.
    let ci = OSMesaCreateContext(OSMESA_COLOR_INDEX, nul);
    assert!(!ci.is_null(), "a colour-index context is made, as Mesa makes one");
    let mut buf = [0u8; 64];
    for ty in [gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::FLOAT] {
        // SAFETY: 64 bytes hold 2×2 pixels of any type.
        assert_eq!(unsafe { OSMesaMakeCurrent(ci, buf.as_mut_ptr().cast(), ty, 2, 2) }, GL_FALSE, "no colour-index rendering");
    }
    OSMesaDestroyContext(ci);
    assert!(OSMesaCreateContext(0x1234, nul).is_null());
    assert!(OSMesaCreateContextExt(OSMESA_RGBA, -1, 0, 0, nul).is_null(), "negative depth bits");
    let attribs = |list: &[i32]| {
        // SAFETY: 0-terminated (key, value) pairs.
        let c = unsafe { OSMesaCreateContextAttribs(list.as_ptr(), nul) };
        let ok = !c.is_null();
        OSMesaDestroyContext(c);
        ok
    };
    assert!(attribs(&[OSMESA_FORMAT, OSMESA_BGRA as i32, OSMESA_DEPTH_BITS, 16, 0]));
    assert!(attribs(&[OSMESA_PROFILE, OSMESA_COMPAT_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 1, 0]));
    assert!(!attribs(&[OSMESA_PROFILE, OSMESA_CORE_PROFILE, 0]), "core profile");
    assert!(!attribs(&[OSMESA_PROFILE, 0x99, 0]), "unknown profile");
    assert!(!attribs(&[OSMESA_CONTEXT_MAJOR_VERSION, 3, 0]), "GL 3.0");
    assert!(!attribs(&[OSMESA_CONTEXT_MAJOR_VERSION, 2, OSMESA_CONTEXT_MINOR_VERSION, 2, 0]), "GL 2.2");
    assert!(!attribs(&[OSMESA_CONTEXT_MAJOR_VERSION, 0, 0]), "major < 1");
    assert!(!attribs(&[0x7777, 1, 0]), "unknown attribute");
    assert!(!attribs(&[OSMESA_FORMAT, 0x1234, 0]), "unknown format");
    assert!(!attribs(&[OSMESA_STENCIL_BITS, -8, 0]), "negative stencil bits");
}

#[test]
fn unsupported_functions_record_invalid_operation() {
    let _s = Session::rgba(2, 2, 0);
    glPassThrough(1.0);
    assert_eq!(glGetError(), gl::INVALID_OPERATION);
    assert_eq!(glGetError(), 0);
    assert_eq!(glIsShader(1), 0);
    assert_eq!(glGetError(), gl::INVALID_OPERATION);
    assert!(glMapBuffer(0x8892, 0x88B8).is_null());
    assert_eq!(glGetError(), gl::INVALID_OPERATION);
    assert_eq!(glCreateProgram(), 0);
    assert_eq!(glGetError(), gl::INVALID_OPERATION);
}

/// A NULL bitmap draws nothing and still moves the raster position; NULL vectors are ignored.
#[test]
fn null_bitmap_moves_the_raster_position() {
    let s = Session::rgba(4, 4, 0);
    glWindowPos2i(1, 1);
    // SAFETY: NULL is what is being tested (documented as drawing nothing).
    unsafe {
        glBitmap(3, 3, 0.0, 0.0, 2.0, 1.0, null());
        glRasterPos3fv(null());
        glWindowPos2dv(null());
    }
    let mut p = [0.0f32; 4];
    // SAFETY: room for four floats.
    unsafe { glGetFloatv(gl::CURRENT_RASTER_POSITION, p.as_mut_ptr()) };
    assert_eq!(p, [3.0, 2.0, 0.0, 1.0]);
    assert_eq!(glGetError(), 0);
    glFinish();
    assert!(s.buf.iter().all(|&b| b == 0), "nothing drawn");
}

#[test]
fn a_panic_becomes_the_default_value() {
    let r: u32 = OSMesa::boundary::guard(|| panic!("a bug inside glemu"));
    assert_eq!(r, 0);
    let p: *const u8 = OSMesa::boundary::guard(|| panic!("again"));
    assert!(p.is_null());
}

#[test]
fn contexts_are_per_thread_and_one_context_may_serve_two_threads() {
    let mut s = Session::rgba(8, 8, 0);
    let handle = s.ctx as usize;
    // The binding belongs to the context (as in Mesa), so every thread binds the same
    // buffer, which outlives them all.
    let buf = s.buf.as_mut_ptr() as usize;
    std::thread::spawn(|| {
        assert!(OSMesaGetCurrentContext().is_null(), "a new thread has no current context");
        glEnable(0xdead);
        assert_eq!(glGetError(), 0);
    })
    .join()
    .unwrap();
    // The same context current on four threads at once: calls are serialised by its lock.
    let threads: Vec<_> = (0..4)
        .map(|_| {
            std::thread::spawn(move || {
                // SAFETY: a live handle and the session's 8×8 RGBA buffer, which outlives
                // the threads.
                let ok = unsafe { OSMesaMakeCurrent(handle as OSMesaContext, buf as *mut _, gl::UNSIGNED_BYTE, 8, 8) };
                assert_eq!(ok, GL_TRUE);
                for _ in 0..200 {
                    glEnable(gl::SCISSOR_TEST);
                    glClearColor(0.0, 1.0, 0.0, 1.0);
                    glClear(gl::COLOR_BUFFER_BIT);
                    glDisable(gl::SCISSOR_TEST);
                    glFinish();
                }
                // SAFETY: releasing.
                unsafe { OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0) };
            })
        })
        .collect();
    for t in threads {
        t.join().unwrap();
    }
    assert_eq!(OSMesaGetCurrentContext(), s.ctx);
    assert_eq!(glGetError(), 0);
    assert_eq!(s.px(7, 7, 4), [0, 255, 0, 255], "the threads' clears reached the buffer");
}

/// Buffer objects through the C ABI: NULL arguments are no-ops or GL errors, and pointers
/// given while a buffer is bound are offsets, never dereferenced — drawing, packing and
/// unpacking at absurd offsets (NULL, 0x10, near the top of the address space) cannot
/// crash. After glDeleteBuffers an array that lived in the buffer reads nothing.
#[test]
fn buffer_offsets_are_never_dereferenced() {
    let _s = Session::rgba(4, 4, 0);
    let mut names = [0u32; 2];
    // SAFETY: NULL outputs and inputs are what is tested; `names` has room for 2.
    unsafe {
        glGenBuffers(2, null_mut());
        glDeleteBuffers(2, null());
        glGenBuffers(2, names.as_mut_ptr());
        glGetBufferParameteriv(gl::ARRAY_BUFFER, gl::BUFFER_SIZE, null_mut());
        glGetBufferPointerv(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER, null_mut());
    }
    assert_eq!(glGetError(), gl::INVALID_OPERATION, "no buffer bound");
    assert_eq!(glIsBuffer(names[0]), GL_FALSE);
    glBindBufferARB(gl::ARRAY_BUFFER, names[0]);
    assert_eq!(glIsBufferARB(names[0]), GL_TRUE, "the ARB names are the same functions");
    let far = usize::MAX - 8;
    // SAFETY: NULL data (zero-filled store); every pointer below is an offset into a bound
    // buffer, which the GL must not dereference.
    unsafe {
        glBufferData(gl::ARRAY_BUFFER, 64, null(), gl::STATIC_DRAW);
        glBufferSubData(gl::ARRAY_BUFFER, 0, 8, null());
        glGetBufferSubData(gl::ARRAY_BUFFER, 0, 8, null_mut());
        assert_eq!(glGetError(), 0, "NULL sub-data pointers are no-ops");
        glEnableClientState(gl::VERTEX_ARRAY);
        for off in [0usize, 0x10, far] {
            glVertexPointer(3, gl::FLOAT, 0, off as *const c_void);
            glDrawArrays(gl::TRIANGLES, 0, 3);
            glArrayElement(2);
        }
        glBindBuffer(gl::ELEMENT_ARRAY_BUFFER, names[1]);
        glBufferData(gl::ELEMENT_ARRAY_BUFFER, 3, [0u8, 1, 2].as_ptr().cast(), gl::STATIC_DRAW);
        glVertexPointer(3, gl::FLOAT, 0, null());
        for off in [0usize, 0x10, far] {
            glDrawElements(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, off as *const c_void);
            glDrawRangeElements(gl::TRIANGLES, 0, 2, 3, gl::UNSIGNED_INT, off as *const c_void);
        }
        let offs = [0x10usize as *const c_void, far as *const c_void];
        let counts = [3, 3];
        glMultiDrawElements(gl::TRIANGLES, counts.as_ptr(), gl::UNSIGNED_BYTE, offs.as_ptr(), 2);
        assert_eq!(glGetError(), 0, "short or out-of-range buffer reads draw what is there");
        glBindBuffer(gl::PIXEL_PACK_BUFFER, names[1]);
        glReadPixels(0, 0, 4, 4, gl::RGBA, gl::UNSIGNED_BYTE, far as *mut c_void);
        assert_eq!(glGetError(), gl::INVALID_OPERATION, "packing past the pack buffer");
        glBindBuffer(gl::PIXEL_PACK_BUFFER, 0);
        glBindBuffer(gl::PIXEL_UNPACK_BUFFER, names[1]);
        glTexImage2D(gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, 0x10 as *const c_void);
        assert_eq!(glGetError(), gl::INVALID_OPERATION, "unpacking past the unpack buffer");
        glBitmap(8, 8, 0.0, 0.0, 0.0, 0.0, far as *const u8);
        assert_eq!(glGetError(), gl::INVALID_OPERATION);
        glBindBuffer(gl::PIXEL_UNPACK_BUFFER, 0);
        let p = glMapBuffer(gl::ARRAY_BUFFER, gl::WRITE_ONLY) as *mut u8;
        assert!(!p.is_null());
        p.write_bytes(0x3f, 64);
        let mut q: *mut c_void = null_mut();
        glGetBufferPointerv(gl::ARRAY_BUFFER, gl::BUFFER_MAP_POINTER, &mut q);
        assert_eq!(q as *mut u8, p);
        assert_eq!(glUnmapBufferARB(gl::ARRAY_BUFFER), GL_TRUE);
        // The vertex array lives in buffer names[0]; deleting it leaves an array that reads
        // nothing (its offset is not taken for an address).
        glVertexPointer(3, gl::FLOAT, 0, 0x10 as *const c_void);
        glDeleteBuffers(1, names.as_ptr());
        glDrawArrays(gl::TRIANGLES, 0, 3);
        glBindBuffer(gl::ELEMENT_ARRAY_BUFFER, 0);
        glDrawElements(gl::TRIANGLES, 3, gl::UNSIGNED_BYTE, [0u8, 1, 2].as_ptr().cast());
    }
    assert_eq!(glGetError(), 0);
}

#[test]
fn framebuffer_calls_with_null_pointers_and_no_context() {
    // No context: nothing happens, status 0.
    assert!(OSMesaGetCurrentContext().is_null());
    assert_eq!(glCheckFramebufferStatus(gl::FRAMEBUFFER), 0);
    glBindFramebuffer(gl::FRAMEBUFFER, 1);
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, gl::COLOR_BUFFER_BIT, gl::NEAREST);
    let _s = Session::rgba(4, 4, 0);
    // SAFETY: NULL is what is being tested; each call documents it as ignored.
    unsafe {
        glGenFramebuffers(2, null_mut());
        glGenRenderbuffers(2, null_mut());
        glDeleteFramebuffers(2, null());
        glDeleteRenderbuffers(2, null());
        glGetRenderbufferParameteriv(gl::RENDERBUFFER, gl::RENDERBUFFER_WIDTH, null_mut());
    }
    assert_eq!(glGetError(), gl::INVALID_OPERATION, "no renderbuffer bound");
    // SAFETY: as above.
    unsafe {
        glGetFramebufferAttachmentParameteriv(gl::FRAMEBUFFER, gl::FRONT_LEFT, gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, null_mut());
        glGenFramebuffersEXT(-1, null_mut());
    }
    assert_eq!(glGetError(), gl::INVALID_VALUE, "glGenFramebuffersEXT(-1)");
    // Huge or negative arguments: errors, never a panic or an allocation failure.
    glBindRenderbufferEXT(gl::RENDERBUFFER, 5); // EXT: any unused name is created
    glRenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, i32::MAX, i32::MAX);
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glRenderbufferStorageMultisample(gl::RENDERBUFFER, i32::MIN, gl::RGBA8, 1, 1);
    assert_eq!(glGetError(), gl::INVALID_VALUE);
    glBindFramebuffer(gl::FRAMEBUFFER, 0);
    glBlitFramebuffer(i32::MIN, i32::MIN, i32::MAX, i32::MAX, i32::MAX, i32::MAX, i32::MIN, i32::MIN, gl::COLOR_BUFFER_BIT, gl::LINEAR);
    glBlitFramebuffer(0, 0, 4, 4, 0, 0, 0, 4, gl::COLOR_BUFFER_BIT, gl::NEAREST);
    assert_eq!(glGetError(), 0);
    assert_eq!(glCheckFramebufferStatus(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
}
