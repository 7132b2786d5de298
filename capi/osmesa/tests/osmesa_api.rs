//! The OSMesa API through the C exports: client-buffer formats, row order and row length,
//! when pixels reach the client buffer, the queries, and the parameter conversions the C
//! layer does on the way to the core.

mod common;
use common::*;
use std::ffi::CStr;
use std::ptr::null_mut;

fn clear(r: f32, g: f32, b: f32, a: f32) {
    glClearColor(r, g, b, a);
    glClear(gl::COLOR_BUFFER_BIT);
}

#[test]
fn glfinish_writes_every_client_format() {
    // Clear colour (1, 0.5, 0, 0.25): 0.5 → 128 and 0.25 → 64 (round to nearest, Table 2.9 inverse).
    let cases: [(u32, usize, &[u8]); 5] = [
        (OSMESA_RGBA, 4, &[255, 128, 0, 64]),
        (OSMESA_BGRA, 4, &[0, 128, 255, 64]),
        (OSMESA_ARGB, 4, &[64, 255, 128, 0]),
        (OSMESA_RGB, 3, &[255, 128, 0]),
        (OSMESA_BGR, 3, &[0, 128, 255]),
    ];
    for (format, bpp, want) in cases {
        let s = Session::new(format, bpp, 3, 2, 0x11);
        clear(1.0, 0.5, 0.0, 0.25);
        assert!(s.buf.iter().all(|&b| b == 0x11), "format {format:#x}: nothing copied before glFinish");
        glFinish();
        for y in 0..2 {
            for x in 0..3 {
                assert_eq!(s.px(x, y, bpp), want, "format {format:#x} pixel ({x},{y})");
            }
        }
    }
    let s = Session::new(OSMESA_RGB_565, 2, 2, 2, 0);
    clear(1.0, 0.0, 1.0, 1.0);
    glFlush();
    assert_eq!(u16::from_ne_bytes([s.buf[0], s.buf[1]]), 0xf81f, "565: red and blue full, green 0");
}

#[test]
fn y_up_and_row_length_choose_where_rows_go() {
    // 4×3 buffer, 6 pixels per row: the last two of each row are never written.
    let (w, h, row) = (4i32, 3usize, 6usize);
    let mut buf = vec![0xEEu8; row * h * 4];
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: the buffer holds 3 rows of 6 RGBA pixels and outlives the context.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, w, h as i32) }, GL_TRUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, row as i32);
    let mut v = 0;
    // SAFETY: room for one GLint.
    unsafe { OSMesaGetIntegerv(OSMESA_Y_UP, &mut v) };
    assert_eq!(v, 1, "Y_UP is on by default");
    clear(0.0, 0.0, 1.0, 1.0);
    // Window row 0 (the bottom) red.
    glEnable(gl::SCISSOR_TEST);
    glScissor(0, 0, w, 1);
    clear(1.0, 0.0, 0.0, 1.0);
    glFinish();
    let at = |buf: &[u8], x: usize, my: usize| buf[(my * row + x) * 4..(my * row + x) * 4 + 4].to_vec();
    assert_eq!(at(&buf, 0, 0), [255, 0, 0, 255], "Y_UP: memory row 0 is the bottom row");
    assert_eq!(at(&buf, 3, 2), [0, 0, 255, 255]);
    for my in 0..h {
        assert_eq!(at(&buf, 4, my), [0xEE; 4], "row padding untouched");
        assert_eq!(at(&buf, 5, my), [0xEE; 4]);
    }
    OSMesaPixelStore(OSMESA_Y_UP, 0);
    glFinish();
    assert_eq!(at(&buf, 0, 2), [255, 0, 0, 255], "Y_UP off: the bottom row is the last in memory");
    assert_eq!(at(&buf, 0, 0), [0, 0, 255, 255]);
    // A row length shorter than the width would overlap rows: the buffer is left alone.
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 2);
    clear(0.0, 1.0, 0.0, 1.0);
    glFinish();
    assert_eq!(at(&buf, 0, 2), [255, 0, 0, 255]);
    OSMesaDestroyContext(ctx);
}

#[test]
fn make_current_loads_the_client_buffer() {
    let (w, h) = (3, 2);
    let mut buf: Vec<u8> = (0..w * h * 4).map(|i| i as u8 * 7).collect();
    let orig = buf.clone();
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: 3×2 RGBA, outlives the context.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, w as i32, h as i32) }, GL_TRUE);
    let mut read = vec![0u8; w * h * 4];
    // SAFETY: room for 3×2 RGBA (default pack alignment 4 = one row of 12 bytes).
    unsafe { glReadPixels(0, 0, w as i32, h as i32, gl::RGBA, gl::UNSIGNED_BYTE, read.as_mut_ptr().cast()) };
    assert_eq!(glGetError(), 0);
    assert_eq!(read, orig, "the framebuffer starts with the buffer's pixels (Y_UP: same row order)");
    glFinish();
    assert_eq!(buf, orig, "and a glFinish without drawing gives them back unchanged");
    OSMesaDestroyContext(ctx);
}

#[test]
fn switching_contexts_brings_the_old_buffer_up_to_date() {
    let mut a = vec![0u8; 4];
    let mut b = vec![0u8; 4];
    let (ca, cb) = (OSMesaCreateContext(OSMESA_RGBA, null_mut()), OSMesaCreateContext(OSMESA_RGBA, null_mut()));
    // SAFETY: 1×1 RGBA buffers that outlive both contexts.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ca, a.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), GL_TRUE);
        clear(0.0, 1.0, 0.0, 1.0); // no glFinish
        assert_eq!(OSMesaMakeCurrent(cb, b.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), GL_TRUE);
        assert_eq!(a, [0, 255, 0, 255], "A's pixels were copied out when B became current");
        clear(1.0, 0.0, 0.0, 1.0);
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), GL_TRUE);
        assert_eq!(b, [255, 0, 0, 255], "and B's when it was released");
    }
    OSMesaDestroyContext(ca);
    OSMesaDestroyContext(cb);
}

#[test]
fn osmesa_queries() {
    let s = Session::new(OSMESA_BGRA, 4, 5, 3, 0);
    let get = |p| {
        let mut v = -1;
        // SAFETY: room for one GLint.
        unsafe { OSMesaGetIntegerv(p, &mut v) };
        v
    };
    assert_eq!(
        [OSMESA_WIDTH, OSMESA_HEIGHT, OSMESA_FORMAT, OSMESA_TYPE, OSMESA_ROW_LENGTH, OSMESA_Y_UP, OSMESA_MAX_WIDTH, OSMESA_MAX_HEIGHT].map(get),
        [5, 3, OSMESA_BGRA as i32, gl::UNSIGNED_BYTE as i32, 0, 1, 16384, 16384]
    );
    assert_eq!(get(0x7777), -1, "unknown names write nothing");
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 8);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, -3); // ignored
    assert_eq!(get(OSMESA_ROW_LENGTH), 8);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 0);

    let (mut w, mut h, mut f, mut p) = (0, 0, 0, null_mut());
    // SAFETY: each output has room for its value.
    assert_eq!(unsafe { OSMesaGetColorBuffer(s.ctx, &mut w, &mut h, &mut f, &mut p) }, GL_TRUE);
    assert_eq!((w, h, f, p as *const u8), (5, 3, OSMESA_BGRA as i32, s.buf.as_ptr()));

    glClearDepth(1.0);
    glClear(gl::DEPTH_BUFFER_BIT);
    let mut bpv = 0;
    // SAFETY: as above.
    assert_eq!(unsafe { OSMesaGetDepthBuffer(s.ctx, &mut w, &mut h, &mut bpv, &mut p) }, GL_TRUE);
    assert_eq!((w, h, bpv), (5, 3, 4));
    // SAFETY: the depth storage holds w × h values of bpv bytes while the context lives.
    let z = unsafe { std::slice::from_raw_parts(p as *const u32, 15) };
    assert!(z.iter().all(|&d| d == 0xff_ffff), "cleared to 1.0 with 24 depth bits");

    let nodepth = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, null_mut());
    let mut buf = [0u8; 4];
    // SAFETY: a 1×1 RGBA buffer outliving the context; outputs have room.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(nodepth, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 1, 1), GL_TRUE);
        assert_eq!(OSMesaGetDepthBuffer(nodepth, &mut w, &mut h, &mut bpv, &mut p), GL_FALSE);
    }
    assert_eq!((w, h, bpv, p), (0, 0, 0, null_mut()));
    OSMesaDestroyContext(nodepth);
    assert!(OSMesaGetCurrentContext().is_null(), "destroying the current context released it");

    // Accepted no-ops.
    OSMesaColorClamp(GL_TRUE);
    OSMesaPostprocess(s.ctx, c"pp_jimenezmlaa".as_ptr(), 1);
}

#[test]
fn get_string_is_a_static_c_string() {
    let _s = Session::rgba(1, 1, 0);
    let r = glGetString(gl::RENDERER);
    assert!(!r.is_null());
    // SAFETY: glGetString returns a NUL-terminated string.
    let text = unsafe { CStr::from_ptr(r.cast()) }.to_str().unwrap();
    assert!(text.contains("glemu"), "{text}");
    assert_eq!(glGetString(gl::RENDERER), r, "the same string every time");
    assert!(glGetString(0x1234).is_null());
    assert_eq!(glGetError(), gl::INVALID_ENUM);
}

#[test]
fn lighting_parameters_read_as_many_values_as_the_pname_takes() {
    let _s = Session::rgba(1, 1, 0);
    let get = |pname| {
        let mut v = [-9.0f32; 5];
        // SAFETY: room for up to four values (plus one that must stay untouched).
        unsafe { glGetLightfv(gl::LIGHT1, pname, v.as_mut_ptr()) };
        v
    };
    // SPOT_DIRECTION takes three values: the fourth of the array is not part of it.
    let dir = [0.0f32, 1.0, -1.0, 77.0];
    // SAFETY: three readable floats (four given).
    unsafe { glLightfv(gl::LIGHT1, gl::SPOT_DIRECTION, dir.as_ptr()) };
    assert_eq!(get(gl::SPOT_DIRECTION), [0.0, 1.0, -1.0, -9.0, -9.0], "three values written back");
    // Integer colours are normalised by the core (Table 2.9): i32::MAX → 1.0, 0 → 1/(2^32 − 1).
    let amb = [i32::MAX, 0, i32::MAX, i32::MAX];
    // SAFETY: four readable ints.
    unsafe { glLightiv(gl::LIGHT1, gl::AMBIENT, amb.as_ptr()) };
    assert_eq!(get(gl::AMBIENT)[..4], [1.0, glemu::raw::convert::int_to_float(0), 1.0, 1.0]);
    // The scalar form.
    glLightf(gl::LIGHT1, gl::SPOT_CUTOFF, 45.0);
    assert_eq!(get(gl::SPOT_CUTOFF)[..2], [45.0, -9.0]);
    glLighti(gl::LIGHT1, gl::SPOT_EXPONENT, 3);
    assert_eq!(get(gl::SPOT_EXPONENT)[0], 3.0);
    assert_eq!(glGetError(), 0);
    // An unknown pname reads nothing and is the core's INVALID_ENUM.
    // SAFETY: nothing is read for an unknown pname.
    unsafe { glLightfv(gl::LIGHT1, 0x7777, dir.as_ptr()) };
    assert_eq!(glGetError(), gl::INVALID_ENUM);

    let mut m = [0i32; 4];
    let diffuse = [0.25f32, 0.5, 0.75, 1.0];
    // SAFETY: four floats in, room for four ints out.
    unsafe {
        glMaterialfv(gl::FRONT, gl::DIFFUSE, diffuse.as_ptr());
        glGetMaterialiv(gl::FRONT, gl::DIFFUSE, m.as_mut_ptr());
    }
    // §6.1.2: colours map linearly to the integer range; 1.0 → 2^31 − 1.
    assert_eq!(m[3], i32::MAX);
    assert!((m[0] as f64 / i32::MAX as f64 - 0.25).abs() < 1e-6);
}

#[test]
fn clip_planes_and_array_pointers_round_trip() {
    let _s = Session::rgba(1, 1, 0);
    let eq = [1.0, -2.0, 0.5, 3.0];
    let mut back = [0.0f64; 4];
    // SAFETY: four doubles each way.
    unsafe {
        glClipPlane(gl::CLIP_PLANE0 + 2, eq.as_ptr());
        glGetClipPlane(gl::CLIP_PLANE0 + 2, back.as_mut_ptr());
    }
    assert_eq!(back, eq, "identity modelview: the plane is stored as given");
    let verts = [0.0f32; 9];
    glVertexPointer(3, gl::FLOAT, 12, verts.as_ptr().cast());
    let mut p = null_mut();
    // SAFETY: room for one pointer.
    unsafe { glGetPointerv(gl::VERTEX_ARRAY_POINTER, &mut p) };
    assert_eq!(p as *const f32, verts.as_ptr());
    assert_eq!(glGetError(), 0);
}

#[test]
fn call_lists_reads_every_name_type() {
    let _s = Session::rgba(1, 1, 0);
    // Lists base+0 .. base+7 each enable one light.
    let base = glGenLists(8);
    assert_ne!(base, 0);
    for i in 0..8 {
        glNewList(base + i, gl::COMPILE);
        glEnable(gl::LIGHT0 + i);
        glEndList();
    }
    assert_eq!(glIsEnabled(gl::LIGHT0), 0, "COMPILE only records");
    glListBase(base);
    let lit = || (0..8).filter(|&i| glIsEnabled(gl::LIGHT0 + i) != 0).collect::<Vec<u32>>();
    let off = || (0..8).for_each(|i| glDisable(gl::LIGHT0 + i));
    let cases: [(u32, Vec<u8>, Vec<u32>); 9] = [
        (gl::UNSIGNED_BYTE, vec![1, 3], vec![1, 3]),
        (gl::BYTE, vec![2, 5], vec![2, 5]),
        (gl::UNSIGNED_SHORT, [4u16, 6].iter().flat_map(|x| x.to_ne_bytes()).collect(), vec![4, 6]),
        (gl::SHORT, [7i16].iter().flat_map(|x| x.to_ne_bytes()).collect(), vec![7]),
        (gl::UNSIGNED_INT, [0u32, 2].iter().flat_map(|x| x.to_ne_bytes()).collect(), vec![0, 2]),
        (gl::FLOAT, [5.0f32].iter().flat_map(|x| x.to_ne_bytes()).collect(), vec![5]),
        (gl::_2_BYTES, vec![0, 1, 0, 6], vec![1, 6]),
        (gl::_3_BYTES, vec![0, 0, 3], vec![3]),
        (gl::_4_BYTES, vec![0, 0, 0, 7, 0, 0, 0, 4], vec![4, 7]),
    ];
    for (ty, bytes, want) in cases {
        off();
        let n = want.len() as i32;
        // SAFETY: `bytes` holds n names of the type.
        unsafe { glCallLists(n, ty, bytes.as_ptr().cast()) };
        assert_eq!(glGetError(), 0, "type {ty:#x}");
        assert_eq!(lit(), want, "type {ty:#x}");
    }
    let names = [0u8];
    // SAFETY: one name given; the calls fail before reading more.
    unsafe {
        glCallLists(1, gl::DOUBLE, names.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_ENUM);
        glCallLists(-1, gl::UNSIGNED_BYTE, names.as_ptr().cast());
        assert_eq!(glGetError(), gl::INVALID_VALUE);
    }
}

#[test]
fn an_rgba_buffer_is_the_colour_buffer() {
    // Aligned RGBA bytes, rows of the width, bottom row first: glemu renders into the
    // buffer itself (as osmesa.h describes and classic Mesa did; Gallium OSMesa renders into
    // a texture and copies out at flush, see tests/README.md).
    let (w, h) = (4usize, 2usize);
    let mut words = vec![0u32; w * h];
    let buf = words.as_mut_ptr().cast::<u8>();
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: 4×2 RGBA pixels (u32-aligned), outliving the context; written below only
    // between GL calls.
    unsafe {
        assert_eq!(OSMesaMakeCurrent(ctx, buf.cast(), gl::UNSIGNED_BYTE, w as i32, h as i32), GL_TRUE);
        clear(0.0, 0.0, 1.0, 1.0);
        glFinish();
        assert!(words.iter().all(|&p| p.to_le_bytes() == [0, 0, 255, 255]), "glFinish: every pixel blue");
        // What the application writes between calls is the colour buffer's.
        words[1] = u32::from_le_bytes([9, 8, 7, 6]);
        let mut px = [0u8; 4];
        glReadPixels(1, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr().cast());
        assert_eq!(px, [9, 8, 7, 6], "glReadPixels reads the buffer");
        // Additive blending onto it.
        glEnable(gl::BLEND);
        glBlendFunc(gl::ONE, gl::ONE);
        glEnable(gl::SCISSOR_TEST);
        glScissor(1, 0, 1, 1);
        clear(0.0, 0.0, 0.0, 0.0);
        glDisable(gl::SCISSOR_TEST);
        glColor4f(10.0 / 255.0, 0.0, 0.0, 0.0);
        glBegin(gl::QUADS);
        glVertex2f(-1.0, -1.0);
        glVertex2f(1.0, -1.0);
        glVertex2f(1.0, 1.0);
        glVertex2f(-1.0, 1.0);
        glEnd();
        // Made current again on the same buffer (as programs do every frame): nothing lost.
        assert_eq!(OSMesaMakeCurrent(ctx, buf.cast(), gl::UNSIGNED_BYTE, w as i32, h as i32), GL_TRUE);
        glFinish();
        assert_eq!(words[0].to_le_bytes(), [10, 0, 255, 255], "blended onto the buffer's blue");
        assert_eq!(words[1].to_le_bytes(), [10, 0, 0, 0], "the scissored clear went to the buffer");
        // Released, the buffer may go: binding another one never reads it again.
        assert_eq!(OSMesaMakeCurrent(null_mut(), null_mut(), 0, 0, 0), GL_TRUE);
        drop(words);
        let mut other = vec![0x5555_5555u32; w * h];
        assert_eq!(OSMesaMakeCurrent(ctx, other.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, w as i32, h as i32), GL_TRUE);
        let mut px = [0u8; 4];
        glReadPixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, px.as_mut_ptr().cast());
        assert_eq!(px, [0x55; 4], "the new buffer's pixels");
        glDisable(gl::BLEND);
        clear(0.0, 1.0, 0.0, 1.0);
        glFinish();
        assert!(other.iter().all(|&p| p.to_le_bytes() == [0, 255, 0, 255]));
        OSMesaDestroyContext(ctx);
    }
}

#[test]
fn unaligned_and_other_layouts_are_copied() {
    // One byte off 4-byte alignment, and Y_UP off on an aligned one: rendering arrives the
    // same way through the copy.
    let (w, h) = (3usize, 2usize);
    let mut store = vec![0u32; w * h + 1];
    let base = store.as_mut_ptr().cast::<u8>();
    let ctx = OSMesaCreateContext(OSMESA_RGBA, null_mut());
    // SAFETY: both views lie inside `store`, which outlives the context.
    unsafe {
        let odd = base.add(1);
        assert_eq!(OSMesaMakeCurrent(ctx, odd.cast(), gl::UNSIGNED_BYTE, w as i32, h as i32), GL_TRUE);
        clear(1.0, 0.0, 0.0, 1.0);
        glFinish();
        let bytes = std::slice::from_raw_parts(odd, w * h * 4);
        assert!(bytes.chunks(4).all(|p| p == [255, 0, 0, 255]), "unaligned: copied at glFinish");
        assert_eq!(OSMesaMakeCurrent(ctx, base.cast(), gl::UNSIGNED_BYTE, w as i32, h as i32), GL_TRUE);
        // Rendering into it directly, then Y_UP off: the pixels go back to being copied.
        glEnable(gl::SCISSOR_TEST);
        glScissor(0, 0, w as i32, 1);
        clear(0.0, 1.0, 0.0, 1.0);
        glFinish();
        OSMesaPixelStore(OSMESA_Y_UP, 0);
        glDisable(gl::SCISSOR_TEST);
        glFinish();
        let bytes = std::slice::from_raw_parts(base, w * h * 4);
        let row = |my: usize| &bytes[my * w * 4..(my + 1) * w * 4];
        assert!(row(1).chunks(4).all(|p| p == [0, 255, 0, 255]), "Y_UP off: the bottom (green) row last in memory");
        OSMesaDestroyContext(ctx);
    }
}

/// 16-bit and float client buffers: which format × type pairs OSMesaMakeCurrent takes (Mesa
/// 22.3's list, plus OSMESA_BGR, which glemu renders with every type), the queries, the
/// channel order and the clamping (`glemu::framebuffer::wide`).
#[test]
fn sixteen_bit_and_float_buffers() {
    let formats = [OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR, OSMESA_RGB_565];
    let types = [gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::FLOAT, gl::UNSIGNED_SHORT_5_6_5, gl::UNSIGNED_INT, gl::BYTE];
    let mut buf = vec![0u8; 2 * 2 * 16];
    for f in formats {
        let ctx = OSMesaCreateContextExt(f, 24, 8, 0, null_mut());
        for ty in types {
            // SAFETY: 64 bytes hold 2 × 2 pixels of any layout; the context goes before the Vec.
            let ok = unsafe { OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), ty, 2, 2) } == GL_TRUE;
            let want = match f {
                OSMESA_RGB_565 => ty == gl::UNSIGNED_SHORT_5_6_5,
                _ => [gl::UNSIGNED_BYTE, gl::UNSIGNED_SHORT, gl::FLOAT].contains(&ty),
            };
            assert_eq!(ok, want, "format {f:#x} type {ty:#x}");
            if ok {
                let mut v = 0;
                // SAFETY: room for one GLint.
                unsafe { OSMesaGetIntegerv(OSMESA_TYPE, &mut v) };
                assert_eq!(v as u32, ty);
                let mut bits = [0i32; 4];
                for (b, p) in bits.iter_mut().zip([gl::RED_BITS, gl::GREEN_BITS, gl::BLUE_BITS, gl::ALPHA_BITS]) {
                    // SAFETY: room for one GLint.
                    unsafe { glGetIntegerv(p, b) };
                }
                let c = match ty {
                    gl::UNSIGNED_SHORT => 16,
                    gl::FLOAT => 32,
                    _ => 8,
                };
                let alpha = if matches!(f, OSMESA_RGB | OSMESA_BGR | OSMESA_RGB_565) { 0 } else { c };
                let want = if f == OSMESA_RGB_565 { [5, 6, 5, 0] } else { [c, c, c, alpha] };
                assert_eq!(bits, want, "format {f:#x} type {ty:#x}: as Mesa reports them");
            }
        }
        OSMesaDestroyContext(ctx);
    }

    // BGRA float: channels in the named order; the clear colour kept outside [0, 1] unless
    // OSMesaColorClamp; glReadPixels reads it clamped (as Mesa's OSMesa does).
    let mut px = vec![0f32; 4 * 3 * 2];
    let ctx = OSMesaCreateContextExt(OSMESA_BGRA, 0, 0, 0, null_mut());
    // SAFETY: 3 × 2 BGRA float pixels; the context goes before the Vec.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, px.as_mut_ptr().cast(), gl::FLOAT, 3, 2) }, GL_TRUE);
    clear(1.5, -0.25, 0.5, 2.0);
    glFinish();
    assert_eq!(&px[..4], &[0.5, -0.25, 1.5, 2.0], "B G R A, unclamped");
    let mut back = [0f32; 4];
    // SAFETY: one RGBA float pixel.
    unsafe { glReadPixels(0, 0, 1, 1, gl::RGBA, gl::FLOAT, back.as_mut_ptr().cast()) };
    assert_eq!(back, [1.0, 0.0, 0.5, 1.0]);
    let mut v = 0;
    // SAFETY: room for one GLint.
    unsafe { glGetFloatv(gl::COLOR_CLEAR_VALUE, back.as_mut_ptr()) };
    assert_eq!(back, [1.0, 0.0, 0.5, 1.0], "glGet reads the clear colour clamped (Table 6.21)");
    OSMesaColorClamp(GL_TRUE);
    clear(1.5, -0.25, 0.5, 2.0);
    glFinish();
    assert_eq!(&px[..4], &[0.5, 0.0, 1.0, 1.0], "OSMesaColorClamp(GL_TRUE) clamps");
    OSMesaColorClamp(GL_FALSE);
    // Blending past 1 is kept.
    clear(0.75, 0.0, 0.0, 1.0);
    glEnable(gl::BLEND);
    glBlendFunc(gl::ONE, gl::ONE);
    glColor4f(0.5, 0.25, 0.0, 1.0);
    glRectf(-1.0, -1.0, 1.0, 1.0);
    glFinish();
    assert_eq!(&px[..4], &[0.0, 0.25, 1.25, 2.0]);
    // SAFETY: room for one GLint.
    unsafe { OSMesaGetIntegerv(OSMESA_FORMAT, &mut v) };
    assert_eq!(v as u32, OSMESA_BGRA);
    OSMesaDestroyContext(ctx);

    // RGB 16-bit with a row length: rows of 4 pixels, the fourth untouched; clamped values.
    let mut px = vec![0xAAAAu16; 3 * 4 * 2];
    let ctx = OSMesaCreateContextExt(OSMESA_RGB, 0, 0, 0, null_mut());
    // SAFETY: 2 rows of 4 RGB u16 pixels; the context goes before the Vec.
    assert_eq!(unsafe { OSMesaMakeCurrent(ctx, px.as_mut_ptr().cast(), gl::UNSIGNED_SHORT, 3, 2) }, GL_TRUE);
    OSMesaPixelStore(OSMESA_ROW_LENGTH, 4);
    clear(0.3, 1.5, 0.7, 1.0);
    glFinish();
    // Rounded as llvmpipe stores unorm16 (0.3 → 19661, 0.7 → 45875).
    assert_eq!(&px[..3], &[19661, 65535, 45875]);
    assert_eq!(&px[9..12], &[0xAAAA; 3], "the row's padding pixel is not written");
    assert_eq!(&px[12..15], &[19661, 65535, 45875]);
    OSMesaDestroyContext(ctx);
}

/// The depth and stencil buffers OSMesaCreateContextExt makes for each request, and
/// OSMesaGetDepthBuffer's layout, as Mesa 22.3.6 (llvmpipe) answers — probed with the
/// same calls: with stencil any depth > 0 is Z24_S8 (the stencil index in the top byte of
/// each 32-bit value), without it ≥ 24 is 24 bits, 16–23 is 16 bits as 16-bit values, and
/// 1–15 is no depth buffer. The copies follow later rendering at glFinish.
#[test]
fn depth_and_stencil_buffers_as_mesa_makes_them() {
    let cases: [(i32, i32, i32, i32, i32, u32); 11] = [
        // (depth asked, stencil asked) → DEPTH_BITS, STENCIL_BITS, bytes per value, value
        // after clearing depth to 0.3 and stencil to 0x5A (0: no depth buffer)
        (0, 0, 0, 0, 0, 0),
        (0, 8, 0, 8, 0, 0),
        (0, 1, 0, 8, 0, 0),
        (8, 0, 0, 0, 0, 0),
        (15, 0, 0, 0, 0, 0),
        (16, 0, 16, 0, 2, 0x4ccc),
        (17, 0, 16, 0, 2, 0x4ccc),
        (16, 8, 24, 8, 4, 0x5a4c_cccc),
        (24, 0, 24, 0, 4, 0x004c_cccc),
        (32, 0, 24, 0, 4, 0x004c_cccc),
        (32, 8, 24, 8, 4, 0x5a4c_cccc),
    ];
    for (depth, stencil, want_d, want_s, want_bpv, want_v) in cases {
        let ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth, stencil, 0, null_mut());
        assert!(!ctx.is_null());
        let mut buf = vec![0u8; 4 * 4 * 4];
        // SAFETY: a 4×4 RGBA buffer outliving the context; the outputs have room.
        unsafe { assert_eq!(OSMesaMakeCurrent(ctx, buf.as_mut_ptr().cast(), gl::UNSIGNED_BYTE, 4, 4), GL_TRUE) };
        let get = |p| {
            let mut v = -1;
            // SAFETY: room for one GLint.
            unsafe { glGetIntegerv(p, &mut v) };
            v
        };
        let what = format!("depth {depth} stencil {stencil}");
        assert_eq!((get(gl::DEPTH_BITS), get(gl::STENCIL_BITS)), (want_d, want_s), "{what}");
        glClearDepth(0.3);
        glClearStencil(0x5A);
        glClear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT);
        glFinish();
        let (mut w, mut h, mut bpv, mut p) = (0, 0, 0, null_mut());
        // SAFETY: each output has room for its value.
        let ok = unsafe { OSMesaGetDepthBuffer(ctx, &mut w, &mut h, &mut bpv, &mut p) };
        assert_eq!((ok == GL_TRUE, bpv), (want_bpv > 0, want_bpv), "{what}");
        if want_bpv > 0 {
            assert_eq!((w, h), (4, 4));
            // SAFETY: w × h values of bpv bytes while the context lives and keeps its size.
            let read = |p: *mut std::ffi::c_void| unsafe {
                if bpv == 2 {
                    std::slice::from_raw_parts(p as *const u16, 16).iter().map(|&v| v as u32).collect::<Vec<u32>>()
                } else {
                    std::slice::from_raw_parts(p as *const u32, 16).to_vec()
                }
            };
            assert!(read(p).iter().all(|&v| v == want_v), "{what}: {:x?}", read(p));
            // Drawn into afterwards: the same address holds the new values after glFinish.
            glClearDepth(1.0);
            glClear(gl::DEPTH_BUFFER_BIT);
            glFinish();
            let one = if bpv == 2 { 0xffff } else { 0xff_ffff | (want_v & 0xff00_0000) };
            assert!(read(p).iter().all(|&v| v == one), "{what} after glFinish: {:x?}", read(p));
        }
        OSMesaDestroyContext(ctx);
    }
}
