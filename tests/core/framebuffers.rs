//! Framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit, GL 3.0 §4.4): every
//! error and query, and completeness; drawing through them is `framebuffer_drawing.rs`,
//! which shares the helpers here.

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

pub(super) fn i4(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

pub(super) fn gen_fb(c: &mut Context) -> u32 {
    let mut n = [0];
    c.gen_framebuffers(1, &mut n);
    n[0]
}

pub(super) fn gen_rb(c: &mut Context) -> u32 {
    let mut n = [0];
    c.gen_renderbuffers(1, &mut n);
    n[0]
}

/// A renderbuffer of `format`, `w` × `h`, bound.
pub(super) fn rb(c: &mut Context, format: u32, w: i32, h: i32) -> u32 {
    let r = gen_rb(c);
    c.bind_renderbuffer(gl::RENDERBUFFER, r);
    c.renderbuffer_storage(gl::RENDERBUFFER, 0, format, w, h);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    r
}

/// A bound framebuffer with an RGBA8 colour and a DEPTH24_STENCIL8 renderbuffer, w × h.
pub(super) fn rb_fbo(c: &mut Context, w: i32, h: i32) -> (u32, u32, u32) {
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

pub(super) fn clear_to(c: &mut Context, rgba: [f32; 4]) {
    assert_eq!(
        run(
            c,
            &[Cmd::ClearColor(rgba), Cmd::Clear(gl::COLOR_BUFFER_BIT)]
        ),
        gl::NO_ERROR
    );
}

pub(super) fn read(c: &mut Context, x: i32, y: i32) -> [u8; 4] {
    let mut px = [0u8; 4];
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    px
}

pub(super) fn int(c: &mut Context, pname: u32) -> i64 {
    c.get(pname).map(|g| g.values()[0] as i64).unwrap_or(-1)
}

/// A unit-ortho quad over window pixels (x0, y0)–(x1, y1) of a w × h target at depth z.
pub(super) fn quad(c: &mut Context, w: f64, h: f64, r: [f32; 4], z: f32, color: [f32; 4]) {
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
