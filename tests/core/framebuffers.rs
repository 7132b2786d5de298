//! Framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit, GL 3.0 §4.4): every
//! error and query, completeness, drawing / clearing / reading through a framebuffer
//! object, render-to-texture, the window left alone, glBlitFramebuffer and glGenerateMipmap.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

fn i4(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

fn gen_fb(c: &mut Context) -> u32 {
    let mut n = [0];
    c.gen_framebuffers(1, &mut n);
    n[0]
}

fn gen_rb(c: &mut Context) -> u32 {
    let mut n = [0];
    c.gen_renderbuffers(1, &mut n);
    n[0]
}

/// A renderbuffer of `format`, `w` × `h`, bound.
fn rb(c: &mut Context, format: u32, w: i32, h: i32) -> u32 {
    let r = gen_rb(c);
    c.bind_renderbuffer(gl::RENDERBUFFER, r);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, format, w, h);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    r
}

/// A bound framebuffer with an RGBA8 colour and a DEPTH24_STENCIL8 renderbuffer, w × h.
fn rb_fbo(c: &mut Context, w: i32, h: i32) -> (u32, u32, u32) {
    let f = gen_fb(c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    let col = rb(c, gl::RGBA8, w, h);
    let ds = rb(c, gl::DEPTH24_STENCIL8, w, h);
    c.framebuffer_renderbuffer(
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::RENDERBUFFER,
        col,
    );
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, ds);
    c.framebuffer_renderbuffer(
        gl::FRAMEBUFFER,
        gl::STENCIL_ATTACHMENT,
        gl::RENDERBUFFER,
        ds,
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(
        c.check_framebuffer_status(gl::FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    (f, col, ds)
}

fn clear_to(c: &mut Context, rgba: [f32; 4]) {
    assert_eq!(
        run(
            c,
            &[Cmd::ClearColor(rgba), Cmd::Clear(gl::COLOR_BUFFER_BIT)]
        ),
        gl::NO_ERROR
    );
}

fn read(c: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let mut px = [0u8; 4];
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    px
}

fn int(c: &mut Context, pname: u32) -> i64 {
    c.get(pname).map(|g| g.values()[0] as i64).unwrap_or(-1)
}

/// A unit-ortho quad over window pixels (x0, y0)–(x1, y1) of a w × h target at depth z.
fn quad(c: &mut Context, w: f64, h: f64, r: [f32; 4], z: f32, color: [f32; 4]) {
    let [x0, y0, x1, y1] = r;
    let cmds = [
        Cmd::Viewport(0, 0, w as i32, h as i32),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([0.0, w, 0.0, h, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::Color(color),
        Cmd::Begin(gl::QUADS),
        Cmd::TexCoord(gl::TEXTURE0, [0.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([x0, y0, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [1.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([x1, y0, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [1.0, 1.0, 0.0, 1.0]),
        Cmd::Vertex([x1, y1, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [0.0, 1.0, 0.0, 1.0]),
        Cmd::Vertex([x0, y1, z, 1.0]),
        Cmd::End,
    ];
    assert_eq!(run(c, &cmds), gl::NO_ERROR);
}

#[test]
fn initial_state_and_limits() {
    let mut c = ctx(8, 8);
    for p in [
        gl::FRAMEBUFFER_BINDING,
        gl::READ_FRAMEBUFFER_BINDING,
        gl::RENDERBUFFER_BINDING,
    ] {
        assert_eq!(int(&mut c, p), 0, "{p:#x}");
    }
    assert_eq!(int(&mut c, gl::MAX_SAMPLES), 4, "llvmpipe's");
    assert_eq!(int(&mut c, gl::MAX_COLOR_ATTACHMENTS), 1);
    assert_eq!(int(&mut c, gl::MAX_RENDERBUFFER_SIZE), 4096);
    // The window is complete (as Mesa's OSMesa says; MuJoCo reads UNDEFINED as "no window").
    assert_eq!(
        c.check_framebuffer_status(gl::FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    assert_eq!(
        c.check_framebuffer_status(gl::READ_FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    assert_eq!(c.check_framebuffer_status(gl::TEXTURE_2D), 0);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    let ext = c.get_string(gl::EXTENSIONS).unwrap();
    assert!(ext.contains("GL_EXT_framebuffer_object") && ext.contains("GL_EXT_framebuffer_blit"));
    assert!(ext.contains("GL_ARB_framebuffer_object") && ext.contains("GL_EXT_framebuffer_multisample"), "4-sample renderbuffers (MAX_SAMPLES 4)");
}

#[test]
fn renderbuffer_names_storage_and_queries() {
    let mut c = ctx(8, 8);
    let r = gen_rb(&mut c);
    assert!(!c.is_renderbuffer(r), "generated, not yet bound");
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::RGBA8, 4, 4);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "none bound");
    c.bind_renderbuffer(gl::FRAMEBUFFER, r);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.bind_renderbuffer(gl::RENDERBUFFER, r);
    assert!(c.is_renderbuffer(r));
    assert_eq!(int(&mut c, gl::RENDERBUFFER_BINDING), r as i64);
    let q = |c: &mut Context, p| {
        c.get_renderbuffer_parameter(gl::RENDERBUFFER, p)
            .map(|g| g.values()[0] as i64)
    };
    assert_eq!(
        q(&mut c, gl::RENDERBUFFER_INTERNAL_FORMAT),
        Some(gl::RGBA as i64)
    );
    assert_eq!(q(&mut c, gl::RENDERBUFFER_WIDTH), Some(0));
    for (f, sizes) in [
        (gl::RGBA8, [8, 8, 8, 8, 0, 0]),
        (gl::RGB, [8, 8, 8, 0, 0, 0]),
        (gl::RGBA4, [8, 8, 8, 8, 0, 0]),
        (gl::DEPTH_COMPONENT16, [0, 0, 0, 0, 16, 0]),
        (gl::DEPTH_COMPONENT, [0, 0, 0, 0, 24, 0]),
        (gl::DEPTH_COMPONENT32, [0, 0, 0, 0, 32, 0]),
        (gl::STENCIL_INDEX8, [0, 0, 0, 0, 0, 8]),
        (gl::DEPTH24_STENCIL8, [0, 0, 0, 0, 24, 8]),
        (gl::DEPTH_STENCIL, [0, 0, 0, 0, 24, 8]),
    ] {
        c.renderbuffer_storage(gl::RENDERBUFFER, 0, f, 5, 3);
        assert_eq!(c.get_error(), gl::NO_ERROR, "{f:#x}");
        assert_eq!(q(&mut c, gl::RENDERBUFFER_INTERNAL_FORMAT), Some(f as i64));
        assert_eq!(
            (
                q(&mut c, gl::RENDERBUFFER_WIDTH),
                q(&mut c, gl::RENDERBUFFER_HEIGHT)
            ),
            (Some(5), Some(3))
        );
        let got: Vec<i64> = (gl::RENDERBUFFER_RED_SIZE..=gl::RENDERBUFFER_STENCIL_SIZE)
            .map(|p| q(&mut c, p).unwrap())
            .collect();
        assert_eq!(got, sizes.to_vec(), "{f:#x}");
        assert_eq!(q(&mut c, gl::RENDERBUFFER_SAMPLES), Some(0));
    }
    // Bad formats, sizes and sample counts change nothing.
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::LUMINANCE8, 2, 2);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::RGBA8, -1, 2);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::RGBA8, 4097, 2);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    // MAX_SAMPLES is 4: a sample count above it is INVALID_VALUE (ARB_framebuffer_object §4.4.2.1).
    c.renderbuffer_storage(gl::RENDERBUFFER, 5, gl::RGBA8, 2, 2);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.renderbuffer_storage(gl::RENDERBUFFER, -1, gl::RGBA8, 2, 2);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert_eq!(
        q(&mut c, gl::RENDERBUFFER_INTERNAL_FORMAT),
        Some(gl::DEPTH_STENCIL as i64)
    );
    assert_eq!(q(&mut c, gl::RENDERBUFFER_WIDTH), Some(5));
    assert_eq!(q(&mut c, gl::FRAMEBUFFER), None);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.delete_renderbuffers(1, &[r]);
    assert!(!c.is_renderbuffer(r));
    assert_eq!(
        int(&mut c, gl::RENDERBUFFER_BINDING),
        0,
        "deleting the bound renderbuffer unbinds it"
    );
    assert_eq!(q(&mut c, gl::RENDERBUFFER_WIDTH), None);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.gen_renderbuffers(-1, &mut []);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.delete_renderbuffers(-1, &[]);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
}

#[test]
fn framebuffer_binding_and_attachment_errors() {
    let mut c = ctx(8, 8);
    let f = gen_fb(&mut c);
    assert!(!c.is_framebuffer(f));
    // Names never generated: INVALID_OPERATION for the core names, created by the EXT ones.
    c.bind_framebuffer(gl::FRAMEBUFFER, 4242);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.bind_renderbuffer(gl::RENDERBUFFER, 4242);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert!(!c.is_framebuffer(4242) && !c.is_renderbuffer(4242));
    c.bind_framebuffer_ext(gl::FRAMEBUFFER, 4242);
    c.bind_renderbuffer_ext(gl::RENDERBUFFER, 4243);
    assert!(c.is_framebuffer(4242) && c.is_renderbuffer(4243));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    c.delete_framebuffers(1, &[4242]);
    c.bind_framebuffer(gl::FRAMEBUFFER, 4242);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "deleted");
    c.bind_renderbuffer(gl::RENDERBUFFER, 0);
    c.bind_framebuffer(gl::RENDERBUFFER, f);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 0);
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "the window has no attachments to change"
    );
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, f);
    assert!(c.is_framebuffer(f));
    assert_eq!(
        (
            int(&mut c, gl::DRAW_FRAMEBUFFER_BINDING),
            int(&mut c, gl::READ_FRAMEBUFFER_BINDING)
        ),
        (f as i64, 0)
    );
    assert_eq!(
        c.check_framebuffer_status(gl::DRAW_FRAMEBUFFER),
        gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    );
    assert_eq!(
        c.check_framebuffer_status(gl::READ_FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::COLOR_ATTACHMENT0 as i64);
    let r = rb(&mut c, gl::RGBA8, 4, 4);
    for (att, rbt, name, err) in [
        (
            gl::COLOR_ATTACHMENT1,
            gl::RENDERBUFFER,
            r,
            gl::INVALID_OPERATION,
        ),
        (gl::TEXTURE_2D, gl::RENDERBUFFER, r, gl::INVALID_ENUM),
        (gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, r, gl::INVALID_ENUM),
        (
            gl::COLOR_ATTACHMENT0,
            gl::RENDERBUFFER,
            777,
            gl::INVALID_OPERATION,
        ),
    ] {
        c.framebuffer_renderbuffer(gl::DRAW_FRAMEBUFFER, att, rbt, name);
        assert_eq!(c.get_error(), err, "{att:#x} {rbt:#x} {name}");
    }
    assert_eq!(
        c.check_framebuffer_status(gl::DRAW_FRAMEBUFFER),
        gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
        "errors attached nothing"
    );
    // Textures: 3D and layers cannot exist; a name of the wrong kind is INVALID_OPERATION.
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_CUBE_MAP_POSITIVE_X,
        t[0],
        0,
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_1D,
        t[0],
        0,
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_2D,
        t[0],
        -1,
    );
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_2D,
        999,
        0,
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.framebuffer_texture(
        3,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_3D,
        t[0],
        0,
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.framebuffer_texture(0, gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, 0, t[0], 0);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.framebuffer_texture(
        3,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_3D,
        0,
        0,
    );
    assert_eq!(c.get_error(), gl::NO_ERROR, "texture 0 detaches");
    // Draw and read buffers of a framebuffer object.
    assert_eq!(
        run(&mut c, &[Cmd::DrawBuffer(gl::FRONT)]),
        gl::INVALID_OPERATION
    );
    assert_eq!(
        run(&mut c, &[Cmd::DrawBuffer(gl::COLOR_ATTACHMENT1)]),
        gl::INVALID_VALUE
    );
    assert_eq!(run(&mut c, &[Cmd::DrawBuffer(gl::NONE)]), gl::NO_ERROR);
    // Inside glBegin/glEnd every framebuffer command is INVALID_OPERATION.
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    assert_eq!(
        int(&mut c, gl::DRAW_BUFFER),
        gl::FRONT as i64,
        "the window's draw buffer is back"
    );
    assert_eq!(
        run(&mut c, &[Cmd::DrawBuffer(gl::COLOR_ATTACHMENT0)]),
        gl::INVALID_OPERATION
    );
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    assert_eq!(
        int(&mut c, gl::DRAW_BUFFER),
        gl::NONE as i64,
        "the object's draw buffer was kept"
    );
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    run(&mut c, &[Cmd::Begin(gl::POINTS)]);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), 0);
    let mut n = [0];
    c.gen_framebuffers(1, &mut n);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    run(&mut c, &[Cmd::End]);
    assert_eq!(int(&mut c, gl::FRAMEBUFFER_BINDING), 0);
    // Deleting a bound framebuffer rebinds the window.
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    c.delete_framebuffers(1, &[f]);
    assert_eq!(
        (
            int(&mut c, gl::DRAW_FRAMEBUFFER_BINDING),
            int(&mut c, gl::READ_FRAMEBUFFER_BINDING)
        ),
        (0, 0)
    );
    assert!(!c.is_framebuffer(f));
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn completeness_cases() {
    let mut c = ctx(8, 8);
    let f = gen_fb(&mut c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    let st = |c: &mut Context| c.check_framebuffer_status(gl::FRAMEBUFFER);
    // An attached renderbuffer without storage: attachment incomplete.
    let empty = gen_rb(&mut c);
    c.bind_renderbuffer(gl::RENDERBUFFER, empty);
    c.framebuffer_renderbuffer(
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::RENDERBUFFER,
        empty,
    );
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    // A depth format on the colour point, a colour format on the depth point.
    let d = rb(&mut c, gl::DEPTH_COMPONENT24, 4, 4);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, d);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    let col = rb(&mut c, gl::RGBA8, 4, 4);
    c.framebuffer_renderbuffer(
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::RENDERBUFFER,
        col,
    );
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_COMPLETE);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, col);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, d);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, d);
    assert_eq!(
        st(&mut c),
        gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT,
        "depth-only on the stencil point"
    );
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, 0);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_COMPLETE);
    // Sizes may differ (ARB_framebuffer_object drops EXT's INCOMPLETE_DIMENSIONS).
    c.bind_renderbuffer(gl::RENDERBUFFER, d);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::DEPTH_COMPONENT24, 4, 5);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_COMPLETE);
    // A stencil renderbuffer without storage: incomplete.
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, empty);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    // An incomplete draw framebuffer: drawing, clearing and reading are INVALID_FRAMEBUFFER_OPERATION.
    assert_eq!(
        run(&mut c, &[Cmd::Clear(gl::COLOR_BUFFER_BIT)]),
        gl::INVALID_FRAMEBUFFER_OPERATION
    );
    assert_eq!(
        run(&mut c, &[Cmd::Begin(gl::TRIANGLES)]),
        gl::INVALID_FRAMEBUFFER_OPERATION
    );
    assert_eq!(
        run(&mut c, &[Cmd::End]),
        gl::INVALID_OPERATION,
        "glBegin did not begin"
    );
    assert_eq!(
        run(&mut c, &[Cmd::Rect([0.0, 0.0, 1.0, 1.0])]),
        gl::INVALID_FRAMEBUFFER_OPERATION
    );
    assert_eq!(
        run(&mut c, &[Cmd::Accum(gl::ACCUM, 1.0)]),
        gl::INVALID_FRAMEBUFFER_OPERATION
    );
    read(&mut c, 0, 0);
    assert_eq!(c.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION);
    assert_eq!(int(&mut c, gl::RED_BITS), 0);
    // Colour attachment removed: the draw buffer COLOR_ATTACHMENT0 has nothing to draw to.
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, gl::DEPTH_COMPONENT24, 4, 4);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, 0);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 0);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER);
    assert_eq!(run(&mut c, &[Cmd::DrawBuffer(gl::NONE)]), gl::NO_ERROR);
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_READ_BUFFER);
    assert_eq!(run(&mut c, &[Cmd::ReadBuffer(gl::NONE)]), gl::NO_ERROR);
    assert_eq!(
        st(&mut c),
        gl::FRAMEBUFFER_COMPLETE,
        "depth only, no colour buffers"
    );
    assert_eq!(int(&mut c, gl::DEPTH_BITS), 24);
    assert_eq!(
        run(
            &mut c,
            &[Cmd::ClearDepth(0.5), Cmd::Clear(gl::DEPTH_BUFFER_BIT)]
        ),
        gl::NO_ERROR
    );
    read(&mut c, 0, 0);
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "colour read with READ_BUFFER NONE"
    );
    let mut z = [0u8; 4];
    c.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, &mut z);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(
        u32::from_ne_bytes(z) >> 8,
        0x80_0000,
        "0.5 in 24 bits, rounded"
    );
    // A texture level that does not exist, then one that does; every base format renders.
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::LUMINANCE as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        None,
    );
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_2D,
        t[0],
        1,
    );
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_2D,
        t[0],
        0,
    );
    assert_eq!(st(&mut c), gl::FRAMEBUFFER_COMPLETE);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn attachment_queries() {
    let mut c = ctx(8, 8);
    let q = |c: &mut Context, a: u32, p: u32| {
        c.get_framebuffer_attachment_parameter(gl::FRAMEBUFFER, a, p)
            .map(|g| g.values()[0] as i64)
    };
    // The window.
    assert_eq!(
        q(
            &mut c,
            gl::FRONT_LEFT,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
        ),
        Some(gl::FRAMEBUFFER_DEFAULT as i64)
    );
    assert_eq!(
        q(&mut c, gl::DEPTH, gl::FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE),
        Some(24)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
        ),
        None
    );
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    let (_, col, ds) = rb_fbo(&mut c, 4, 4);
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
        ),
        Some(gl::RENDERBUFFER as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME
        ),
        Some(col as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE
        ),
        Some(8)
    );
    assert_eq!(
        q(
            &mut c,
            gl::DEPTH_STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME
        ),
        Some(ds as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE
        ),
        Some(8)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL
        ),
        None
    );
    assert_eq!(
        c.get_error(),
        gl::INVALID_ENUM,
        "a renderbuffer has no level"
    );
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::RENDERBUFFER, 0);
    assert_eq!(
        q(
            &mut c,
            gl::DEPTH_STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME
        ),
        None
    );
    assert_eq!(
        c.get_error(),
        gl::INVALID_OPERATION,
        "depth and stencil differ"
    );
    assert_eq!(
        q(
            &mut c,
            gl::STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
        ),
        Some(gl::NONE as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME
        ),
        Some(0)
    );
    assert_eq!(
        q(
            &mut c,
            gl::STENCIL_ATTACHMENT,
            gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE
        ),
        None
    );
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_CUBE_MAP, t[0])]);
    c.tex_image(
        2,
        gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
        1,
        gl::RGB as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        None,
    );
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
        t[0],
        1,
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE
        ),
        Some(gl::TEXTURE as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL
        ),
        Some(1)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE
        ),
        Some(gl::TEXTURE_CUBE_MAP_NEGATIVE_Y as i64)
    );
    assert_eq!(
        q(
            &mut c,
            gl::COLOR_ATTACHMENT0,
            gl::FRAMEBUFFER_ATTACHMENT_ALPHA_SIZE
        ),
        Some(0)
    );
    assert_eq!(
        c.check_framebuffer_status(gl::FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    assert_eq!(int(&mut c, gl::ALPHA_BITS), 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn drawing_into_renderbuffers_leaves_the_window_alone() {
    let mut c = ctx(8, 8);
    clear_to(&mut c, [0.0, 0.0, 1.0, 1.0]);
    let (f, ..) = rb_fbo(&mut c, 4, 2);
    assert_eq!(int(&mut c, gl::RED_BITS), 8);
    assert_eq!(
        (int(&mut c, gl::DEPTH_BITS), int(&mut c, gl::STENCIL_BITS)),
        (24, 8)
    );
    clear_to(&mut c, [1.0, 0.0, 0.0, 1.0]);
    // Depth and stencil in use: a far green quad, a near one masked out by the stencil.
    run(
        &mut c,
        &[
            Cmd::ClearStencil(0),
            Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT),
            Cmd::Enable(gl::DEPTH_TEST),
            Cmd::Enable(gl::STENCIL_TEST),
            Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, gl::ALWAYS, 1, 0xff),
            Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, gl::KEEP, gl::KEEP, gl::REPLACE),
        ],
    );
    quad(
        &mut c,
        4.0,
        2.0,
        [0.0, 0.0, 2.0, 2.0],
        0.5,
        [0.0, 1.0, 0.0, 1.0],
    );
    run(
        &mut c,
        &[Cmd::StencilFuncSeparate(
            gl::FRONT_AND_BACK,
            gl::EQUAL,
            0,
            0xff,
        )],
    );
    quad(
        &mut c,
        4.0,
        2.0,
        [0.0, 0.0, 4.0, 2.0],
        0.0,
        [1.0, 1.0, 1.0, 1.0],
    );
    assert_eq!(
        read(&mut c, 1, 1),
        [0, 255, 0, 255],
        "stencil kept the first quad"
    );
    assert_eq!(read(&mut c, 3, 0), [255, 255, 255, 255]);
    read(&mut c, 4, 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let mut s = [0u8];
    c.read_pixels(1, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut s);
    assert_eq!(s[0], 1);
    assert_eq!(
        c.framebuffer().pixel(1, 1),
        Some([0, 0, 255, 255]),
        "the window is untouched"
    );
    assert_eq!(
        run(&mut c, &[Cmd::Accum(gl::ACCUM, 1.0)]),
        gl::INVALID_OPERATION,
        "no accumulation buffer"
    );
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    assert_eq!(read(&mut c, 1, 1), [0, 0, 255, 255]);
    // The renderbuffer kept its pixels while unbound.
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, f);
    assert_eq!(read(&mut c, 1, 1), [0, 255, 0, 255]);
    // The window has an accumulation buffer, but the read framebuffer is another one.
    let mut a = Context::new(glemu::ContextConfig { accum_bits: 16, ..Default::default() }, 4, 4);
    assert_eq!(run(&mut a, &[Cmd::Accum(gl::ACCUM, 1.0)]), gl::NO_ERROR);
    let (fa, ..) = rb_fbo(&mut a, 2, 2);
    a.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
    assert_eq!(int(&mut a, gl::READ_FRAMEBUFFER_BINDING), fa as i64);
    assert_eq!(run(&mut a, &[Cmd::Accum(gl::ACCUM, 1.0)]), gl::INVALID_OPERATION, "draw and read framebuffers differ");
    a.bind_framebuffer(gl::READ_FRAMEBUFFER, 0);
    assert_eq!(run(&mut a, &[Cmd::Accum(gl::RETURN, 1.0)]), gl::NO_ERROR);
    assert_eq!(c.framebuffer().pixel(7, 7), Some([0, 0, 255, 255]));
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn render_to_texture_is_sampled_afterwards_and_texture_contents_are_drawn_over() {
    let mut c = ctx(8, 8);
    let mut t = [0];
    c.gen_textures(1, &mut t);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    let mut texels = vec![0u8; 4 * 4 * 4];
    for (i, p) in texels.chunks_mut(4).enumerate() {
        p.copy_from_slice(&[10 * i as u8, 7, 200, 255]);
    }
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&texels),
    );
    run(
        &mut c,
        &[
            Cmd::TexParameter(
                gl::TEXTURE_2D,
                gl::TEXTURE_MIN_FILTER,
                i4(gl::NEAREST),
                false,
            ),
            Cmd::TexParameter(
                gl::TEXTURE_2D,
                gl::TEXTURE_MAG_FILTER,
                i4(gl::NEAREST),
                false,
            ),
        ],
    );
    let f = gen_fb(&mut c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    c.framebuffer_texture(
        2,
        gl::FRAMEBUFFER,
        gl::COLOR_ATTACHMENT0,
        gl::TEXTURE_2D,
        t[0],
        0,
    );
    assert_eq!(
        c.check_framebuffer_status(gl::FRAMEBUFFER),
        gl::FRAMEBUFFER_COMPLETE
    );
    assert_eq!(
        read(&mut c, 1, 0),
        [10, 7, 200, 255],
        "the texture's contents are the buffer's"
    );
    // Draw the left half yellow.
    quad(
        &mut c,
        4.0,
        4.0,
        [0.0, 0.0, 2.0, 4.0],
        0.0,
        [1.0, 1.0, 0.0, 1.0],
    );
    // glTexSubImage while attached and bound: what is drawn next sees it, drawing is kept.
    c.tex_sub_image(
        2,
        gl::TEXTURE_2D,
        0,
        3,
        3,
        1,
        1,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&[1, 2, 3, 4]),
    );
    assert_eq!(read(&mut c, 3, 3), [1, 2, 3, 4]);
    assert_eq!(read(&mut c, 0, 3), [255, 255, 0, 255]);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    // Sample it over the window: left half yellow, right half the original texels.
    run(
        &mut c,
        &[
            Cmd::Enable(gl::TEXTURE_2D),
            Cmd::TexEnv {
                target: gl::TEXTURE_ENV,
                pname: gl::TEXTURE_ENV_MODE,
                p: i4(gl::REPLACE),
                vector: false,
            },
        ],
    );
    quad(&mut c, 8.0, 8.0, [0.0, 0.0, 8.0, 8.0], 0.0, [1.0; 4]);
    let fb = c.framebuffer();
    assert_eq!(fb.pixel(1, 1), Some([255, 255, 0, 255]));
    assert_eq!(fb.pixel(5, 1), Some([20, 7, 200, 255]), "texel (2, 0)");
    assert_eq!(fb.pixel(7, 7), Some([1, 2, 3, 4]), "texel (3, 3)");
    // glGetTexImage sees the drawing too.
    let mut back = vec![0u8; 64];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut back);
    assert_eq!(&back[0..4], &[255, 255, 0, 255]);
    // Deleting the attached texture while bound detaches it.
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    c.delete_textures(1, &[t[0]]);
    assert_eq!(
        c.check_framebuffer_status(gl::FRAMEBUFFER),
        gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn copy_tex_image_reads_the_read_framebuffer() {
    let mut c = ctx(8, 8);
    clear_to(&mut c, [0.0, 0.0, 1.0, 1.0]);
    let (f, ..) = rb_fbo(&mut c, 4, 4);
    clear_to(&mut c, [0.0, 1.0, 0.0, 1.0]);
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
    assert_eq!(int(&mut c, gl::READ_FRAMEBUFFER_BINDING), f as i64);
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    let cp = glemu::internals::api::texture::CopyTex {
        dims: 2,
        sub: false,
        target: gl::TEXTURE_2D,
        level: 0,
        internal_format: gl::RGBA as i32,
        border: 0,
        xoffset: 0,
        yoffset: 0,
        x: 0,
        y: 0,
        width: 2,
        height: 2,
    };
    assert_eq!(run(&mut c, &[Cmd::CopyTex(cp)]), gl::NO_ERROR);
    let mut back = vec![0u8; 16];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut back);
    assert_eq!(
        &back[0..4],
        &[0, 255, 0, 255],
        "from the framebuffer object, not the window"
    );
}

#[test]
fn blit_scales_flips_and_checks_its_arguments() {
    let mut c = ctx(8, 8);
    let (f, ..) = rb_fbo(&mut c, 2, 2);
    // A 2×2 source: (0,0) red, (1,0) green, (0,1) blue, (1,1) white.
    let px = [
        (0, 0, [1.0, 0.0, 0.0, 1.0]),
        (1, 0, [0.0, 1.0, 0.0, 1.0]),
        (0, 1, [0.0, 0.0, 1.0, 1.0]),
        (1, 1, [1.0; 4]),
    ];
    for (x, y, col) in px {
        quad(
            &mut c,
            2.0,
            2.0,
            [x as f32, y as f32, x as f32 + 1.0, y as f32 + 1.0],
            0.0,
            col,
        );
    }
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
    c.blit_framebuffer(
        [0, 0, 2, 2],
        [0, 0, 8, 8],
        gl::COLOR_BUFFER_BIT,
        gl::NEAREST,
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let fb = c.framebuffer();
    assert_eq!(
        (
            fb.pixel(0, 0),
            fb.pixel(3, 3),
            fb.pixel(4, 0),
            fb.pixel(0, 4),
            fb.pixel(7, 7)
        ),
        (
            Some([255, 0, 0, 255]),
            Some([255, 0, 0, 255]),
            Some([0, 255, 0, 255]),
            Some([0, 0, 255, 255]),
            Some([255; 4])
        )
    );
    // Flipped in x.
    c.blit_framebuffer(
        [0, 0, 2, 2],
        [8, 0, 0, 8],
        gl::COLOR_BUFFER_BIT,
        gl::NEAREST,
    );
    assert_eq!(c.framebuffer().pixel(7, 0), Some([255, 0, 0, 255]));
    // LINEAR: the centre between red and green is their mix; edges clamp.
    c.blit_framebuffer([0, 0, 2, 2], [0, 0, 8, 8], gl::COLOR_BUFFER_BIT, gl::LINEAR);
    let fb = c.framebuffer();
    assert_eq!(fb.pixel(0, 0), Some([255, 0, 0, 255]));
    let mid = fb.pixel(3, 0).unwrap();
    assert!(
        mid[0] > 140 && mid[0] < 180 && mid[1] > 70 && mid[1] < 110,
        "{mid:?}"
    );
    // Errors, none of which copies anything.
    for (mask, filter, err) in [
        (gl::ACCUM_BUFFER_BIT, gl::NEAREST, gl::INVALID_VALUE),
        (
            gl::COLOR_BUFFER_BIT,
            gl::LINEAR_MIPMAP_LINEAR,
            gl::INVALID_ENUM,
        ),
        (gl::DEPTH_BUFFER_BIT, gl::LINEAR, gl::INVALID_OPERATION),
        (gl::STENCIL_BUFFER_BIT, gl::LINEAR, gl::INVALID_OPERATION),
    ] {
        c.blit_framebuffer([0, 0, 1, 1], [0, 0, 8, 8], mask, filter);
        assert_eq!(c.get_error(), err, "{mask:#x} {filter:#x}");
    }
    // Depth formats must match: a DEPTH_COMPONENT16 window cannot take 24-bit depth.
    let mut c16 = Context::new(
        glemu::ContextConfig {
            depth_bits: 16,
            ..Default::default()
        },
        4,
        4,
    );
    rb_fbo(&mut c16, 2, 2);
    c16.bind_framebuffer(gl::DRAW_FRAMEBUFFER, 0);
    c16.blit_framebuffer(
        [0, 0, 2, 2],
        [0, 0, 2, 2],
        gl::DEPTH_BUFFER_BIT,
        gl::NEAREST,
    );
    assert_eq!(c16.get_error(), gl::INVALID_OPERATION);
    // An incomplete read framebuffer.
    let g = gen_fb(&mut c);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, g);
    c.blit_framebuffer(
        [0, 0, 1, 1],
        [0, 0, 1, 1],
        gl::COLOR_BUFFER_BIT,
        gl::NEAREST,
    );
    assert_eq!(c.get_error(), gl::INVALID_FRAMEBUFFER_OPERATION);
    // Depth and stencil, NEAREST, into another framebuffer object.
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, f);
    run(&mut c, &[Cmd::Disable(gl::DEPTH_TEST)]);
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, f);
    run(
        &mut c,
        &[
            Cmd::ClearDepth(0.25),
            Cmd::ClearStencil(9),
            Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT),
        ],
    );
    let (h, ..) = rb_fbo(&mut c, 4, 4);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, f);
    assert_eq!(int(&mut c, gl::DRAW_FRAMEBUFFER_BINDING), h as i64);
    c.blit_framebuffer(
        [0, 0, 2, 2],
        [0, 0, 4, 4],
        gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT,
        gl::NEAREST,
    );
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, h);
    let mut s = [0u8];
    c.read_pixels(3, 3, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut s);
    assert_eq!(s[0], 9);
    let mut z = [0u8; 4];
    c.read_pixels(3, 3, 1, 1, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, &mut z);
    assert_eq!(
        u32::from_ne_bytes(z) >> 8,
        0x40_0000,
        "0.25 in 24 bits, rounded"
    );
}

#[test]
fn generate_mipmap_2d_and_cube() {
    let mut c = ctx(8, 8);
    let mut t = [0, 0];
    c.gen_textures(2, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let px: Vec<u8> = (0..16)
        .flat_map(|i| [if i % 2 == 0 { 255 } else { 0 }, 0, 0, 255])
        .collect();
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&px),
    );
    c.generate_mipmap(gl::TEXTURE_2D);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let level = |c: &mut Context, l: i32| {
        c.get_tex_level_parameter(gl::TEXTURE_2D, l, gl::TEXTURE_WIDTH)
            .map(|g| g.values()[0] as i64)
    };
    assert_eq!((level(&mut c, 1), level(&mut c, 2)), (Some(2), Some(1)));
    let q = |c: &mut Context, p: u32| c.get_tex_level_parameter(gl::TEXTURE_2D, 0, p).map(|g| g.values()[0] as i64);
    assert_eq!(q(&mut c, gl::TEXTURE_RED_TYPE), Some(gl::UNSIGNED_NORMALIZED as i64));
    assert_eq!(q(&mut c, gl::TEXTURE_LUMINANCE_TYPE), Some(gl::NONE as i64));
    assert_eq!(q(&mut c, gl::TEXTURE_DEPTH_TYPE), Some(gl::NONE as i64));
    assert_eq!(q(&mut c, gl::TEXTURE_STENCIL_SIZE), Some(0));
    let mut back = vec![0u8; 4];
    c.get_tex_image(gl::TEXTURE_2D, 2, gl::RGBA, gl::UNSIGNED_BYTE, &mut back);
    assert_eq!(
        back,
        [128, 0, 0, 255],
        "the box filter of texture/mipmap.rs"
    );
    c.generate_mipmap(gl::TEXTURE_3D);
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_CUBE_MAP, t[1])]);
    c.tex_image(
        2,
        gl::TEXTURE_CUBE_MAP_POSITIVE_X,
        0,
        gl::RGBA as i32,
        4,
        4,
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&px),
    );
    c.generate_mipmap(gl::TEXTURE_CUBE_MAP);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "not cube complete");
    for f in gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z {
        c.tex_image(
            2,
            f,
            0,
            gl::RGBA as i32,
            4,
            4,
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&px),
        );
    }
    c.generate_mipmap(gl::TEXTURE_CUBE_MAP);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let w = c
        .get_tex_level_parameter(gl::TEXTURE_CUBE_MAP_NEGATIVE_Z, 2, gl::TEXTURE_WIDTH)
        .map(|g| g.values()[0] as i64);
    assert_eq!(w, Some(1));
}

#[test]
fn framebuffer_commands_are_not_compiled_into_lists() {
    let mut c = ctx(8, 8);
    let f = gen_fb(&mut c);
    c.new_list(1, gl::COMPILE);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    c.end_list();
    assert_eq!(
        int(&mut c, gl::FRAMEBUFFER_BINDING),
        f as i64,
        "executed at once"
    );
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    run(&mut c, &[Cmd::CallList(1)]);
    assert_eq!(
        int(&mut c, gl::FRAMEBUFFER_BINDING),
        0,
        "the list holds nothing"
    );
}

#[test]
fn pop_attrib_restores_draw_buffers_the_bound_framebuffer_can_take() {
    let mut c = ctx(8, 8);
    let (f, ..) = rb_fbo(&mut c, 4, 4);
    // Pushed with the window bound (FRONT), popped with the object bound: it keeps its own.
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    run(&mut c, &[Cmd::PushAttrib(gl::COLOR_BUFFER_BIT)]);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::COLOR_ATTACHMENT0 as i64);
    // Pushed with the object bound, NONE set, popped: COLOR_ATTACHMENT0 again, and drawn into.
    run(&mut c, &[Cmd::PushAttrib(gl::COLOR_BUFFER_BIT), Cmd::DrawBuffer(gl::NONE)]);
    clear_to(&mut c, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, 0, 0), [0, 0, 0, 0], "NONE drew nothing");
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::COLOR_ATTACHMENT0 as i64);
    clear_to(&mut c, [0.0, 1.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, 0, 0), [0, 255, 0, 255]);
    // Pushed with the object bound, popped with the window bound: the window keeps FRONT.
    run(&mut c, &[Cmd::PushAttrib(gl::COLOR_BUFFER_BIT)]);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::DRAW_BUFFER), gl::FRONT as i64);
}

#[test]
fn attachments_of_different_sizes_draw_into_their_intersection() {
    let mut c = ctx(8, 8);
    let f = gen_fb(&mut c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    let col = rb(&mut c, gl::RGBA8, 8, 4);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, col);
    clear_to(&mut c, [0.0, 0.0, 1.0, 1.0]);
    let d = rb(&mut c, gl::DEPTH24_STENCIL8, 3, 6);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, d);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    run(&mut c, &[Cmd::ClearDepth(0.5), Cmd::ClearStencil(3), Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)]);
    // A full-window quad: only the 3 × 4 intersection is drawn.
    quad(&mut c, 8.0, 8.0, [0.0, 0.0, 8.0, 8.0], 0.0, [1.0, 0.0, 0.0, 1.0]);
    assert_eq!(read(&mut c, 2, 3), [255, 0, 0, 255]);
    // The colour renderbuffer alone: outside the intersection it kept its clear colour.
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, 0);
    assert_eq!(read(&mut c, 2, 3), [255, 0, 0, 255]);
    assert_eq!(read(&mut c, 3, 0), [0, 0, 255, 255]);
    assert_eq!(read(&mut c, 7, 3), [0, 0, 255, 255]);
    // The depth-stencil renderbuffer alone: cleared inside the intersection, 0 above it.
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, 0);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, d);
    run(&mut c, &[Cmd::DrawBuffer(gl::NONE), Cmd::ReadBuffer(gl::NONE)]);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    let mut s = [9u8; 8];
    c.read_pixels(1, 3, 1, 2, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut s);
    assert_eq!([s[0], s[4]], [3, 0], "row 3 cleared, row 4 outside the old intersection (rows 4 bytes apart)");
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn read_pixels_depth_stencil_packs_24_8() {
    let mut c = ctx(8, 8);
    rb_fbo(&mut c, 4, 4);
    run(&mut c, &[Cmd::ClearDepth(0.5), Cmd::ClearStencil(7), Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)]);
    let mut v = [0u8; 8];
    c.read_pixels(2, 2, 2, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, &mut v);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(u32::from_ne_bytes(v[0..4].try_into().unwrap()), (0x80_0000 << 8) | 7);
    assert_eq!(c.pixel_pack_size(2, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8), Some(8));
    c.read_pixels(2, 2, 1, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT, &mut v);
    assert_eq!(c.get_error(), gl::INVALID_ENUM, "DEPTH_STENCIL takes UNSIGNED_INT_24_8 only");
    // A 16-bit depth buffer scales to 24 bits; no stencil buffer: INVALID_OPERATION.
    let mut w = Context::new(glemu::ContextConfig { depth_bits: 16, stencil_bits: 0, ..Default::default() }, 2, 2);
    w.read_pixels(0, 0, 1, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, &mut v);
    assert_eq!(w.get_error(), gl::INVALID_OPERATION);
    let mut w = Context::new(glemu::ContextConfig { depth_bits: 16, stencil_bits: 8, ..Default::default() }, 2, 2);
    run(&mut w, &[Cmd::ClearDepth(1.0), Cmd::ClearStencil(255), Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)]);
    w.read_pixels(0, 0, 1, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, &mut v);
    assert_eq!(u32::from_ne_bytes(v[0..4].try_into().unwrap()), u32::MAX);
}
