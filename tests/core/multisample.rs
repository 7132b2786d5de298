//! Multisample framebuffer objects (ARB_framebuffer_object, EXT_framebuffer_multisample):
//! storage and its sample counts, the queries, FRAMEBUFFER_INCOMPLETE_MULTISAMPLE, reads
//! refused, glBlitFramebuffer's resolve, replication and errors, and per-sample coverage,
//! depth and shading checked on single pixels whose expected values follow from llvmpipe's
//! sample positions (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875) and its
//! resolve rule (tests/README.md).

use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};

fn gen_fb(c: &mut Context) -> u32 {
    let mut n = [0];
    c.gen_framebuffers(1, &mut n);
    n[0]
}

/// A renderbuffer of `samples` samples, bound.
fn rb(c: &mut Context, samples: i32, format: u32, w: i32, h: i32) -> u32 {
    let mut n = [0];
    c.gen_renderbuffers(1, &mut n);
    c.bind_renderbuffer(gl::RENDERBUFFER, n[0]);
    c.renderbuffer_storage(gl::RENDERBUFFER, samples, format, w, h);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    n[0]
}

/// A framebuffer (bound to FRAMEBUFFER) with a colour renderbuffer of `format` and a
/// DEPTH24_STENCIL8 one, both of `samples` samples.
fn fbo(c: &mut Context, samples: i32, format: u32, w: i32, h: i32) -> u32 {
    let f = gen_fb(c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    let col = rb(c, samples, format, w, h);
    let ds = rb(c, samples, gl::DEPTH24_STENCIL8, w, h);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, col);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::RENDERBUFFER, ds);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    f
}

fn int(c: &mut Context, pname: u32) -> i64 {
    c.get(pname).map(|g| g.values()[0] as i64).unwrap_or(-1)
}

fn rb_samples(c: &mut Context) -> i64 {
    c.get_renderbuffer_parameter(gl::RENDERBUFFER, gl::RENDERBUFFER_SAMPLES)
        .map(|g| g.values()[0] as i64)
        .unwrap_or(-1)
}

/// Window-pixel orthographic projection over a w × h target.
fn ortho(w: i32, h: i32) -> Vec<Cmd> {
    vec![
        Cmd::Viewport(0, 0, w, h),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([0.0, w as f64, 0.0, h as f64, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::LoadIdentity,
    ]
}

/// A rectangle (x0, y0)–(x1, y1) at depth `z` (window z = (1 − z)/2 … as glOrtho maps it).
fn rect(x0: f32, y0: f32, x1: f32, y1: f32, z: f32, color: [f32; 4]) -> Vec<Cmd> {
    vec![
        Cmd::Color(color),
        Cmd::Begin(gl::QUADS),
        Cmd::Vertex([x0, y0, z, 1.0]),
        Cmd::Vertex([x1, y0, z, 1.0]),
        Cmd::Vertex([x1, y1, z, 1.0]),
        Cmd::Vertex([x0, y1, z, 1.0]),
        Cmd::End,
    ]
}

/// Resolve the bound multisample framebuffer `ms` into a new single-sample one and read
/// pixel (x, y); the multisample one is bound again afterwards.
fn resolved(c: &mut Context, ms: u32, w: i32, h: i32, x: i32, y: i32) -> [u8; 4] {
    let ss = fbo(c, 0, gl::RGBA8, w, h);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ms);
    c.blit_framebuffer([0, 0, w, h], [0, 0, w, h], gl::COLOR_BUFFER_BIT, gl::NEAREST);
    assert_eq!(c.get_error(), gl::NO_ERROR, "the resolve");
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ss);
    let mut px = [0u8; 4];
    c.read_pixels(x, y, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.bind_framebuffer(gl::FRAMEBUFFER, ms);
    px
}

#[test]
fn storage_sample_counts_and_queries() {
    let mut c = ctx(8, 8);
    assert_eq!(int(&mut c, gl::MAX_SAMPLES), 4);
    assert_eq!((int(&mut c, gl::SAMPLE_BUFFERS), int(&mut c, gl::SAMPLES)), (0, 0), "the window");
    rb(&mut c, 0, gl::RGBA8, 2, 2);
    // Every request of 1..=4 samples is stored with 4, as llvmpipe (RENDERBUFFER_SAMPLES).
    for (req, got) in [(0, 0), (1, 4), (2, 4), (3, 4), (4, 4)] {
        c.renderbuffer_storage(gl::RENDERBUFFER, req, gl::DEPTH_COMPONENT24, 3, 2);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(rb_samples(&mut c), got, "{req} samples requested");
    }
    // Above MAX_SAMPLES (and negative): INVALID_VALUE, the storage unchanged.
    for bad in [5, 64, i32::MAX, -1] {
        c.renderbuffer_storage(gl::RENDERBUFFER, bad, gl::RGBA8, 5, 5);
        assert_eq!(c.get_error(), gl::INVALID_VALUE, "{bad} samples");
        assert_eq!(rb_samples(&mut c), 4);
        let w = c.get_renderbuffer_parameter(gl::RENDERBUFFER, gl::RENDERBUFFER_WIDTH);
        assert_eq!(w.map(|g| g.values()[0] as i64), Some(3));
    }
    // SAMPLE_BUFFERS and SAMPLES are the draw framebuffer's.
    let ms = fbo(&mut c, 4, gl::RGBA8, 4, 4);
    assert_eq!((int(&mut c, gl::SAMPLE_BUFFERS), int(&mut c, gl::SAMPLES)), (1, 4));
    let ss = fbo(&mut c, 0, gl::RGBA8, 4, 4);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ms);
    assert_eq!((int(&mut c, gl::SAMPLE_BUFFERS), int(&mut c, gl::SAMPLES)), (0, 0));
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, ms);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ss);
    assert_eq!((int(&mut c, gl::SAMPLE_BUFFERS), int(&mut c, gl::SAMPLES)), (1, 4));
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    assert_eq!((int(&mut c, gl::SAMPLE_BUFFERS), int(&mut c, gl::SAMPLES)), (0, 0));
    // The EXT name is a ARB one's alias at the C layer; GL_MULTISAMPLE is an enable.
    assert!(c.is_enabled(gl::MULTISAMPLE));
}

#[test]
fn mixed_sample_counts_are_incomplete() {
    let mut c = ctx(8, 8);
    let f = gen_fb(&mut c);
    c.bind_framebuffer(gl::FRAMEBUFFER, f);
    let col = rb(&mut c, 4, gl::RGBA8, 4, 4);
    let depth = rb(&mut c, 0, gl::DEPTH_COMPONENT24, 4, 4);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, col);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    c.framebuffer_renderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, depth);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
    assert_eq!(run(&mut c, &[Cmd::Clear(gl::COLOR_BUFFER_BIT)]), gl::INVALID_FRAMEBUFFER_OPERATION);
    // 2 and 4 requested are both 4 samples: complete.
    c.bind_renderbuffer(gl::RENDERBUFFER, depth);
    c.renderbuffer_storage(gl::RENDERBUFFER, 2, gl::DEPTH_COMPONENT24, 4, 4);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    // A texture has no samples.
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t[0], 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
}

#[test]
fn reads_of_a_multisample_framebuffer_are_invalid_operation() {
    let mut c = ctx(8, 8);
    let ms = fbo(&mut c, 4, gl::RGBA8, 4, 4);
    let mut px = [0u8; 16];
    for format in [gl::RGBA, gl::DEPTH_COMPONENT, gl::STENCIL_INDEX] {
        c.read_pixels(0, 0, 1, 1, format, gl::UNSIGNED_BYTE, &mut px);
        assert_eq!(c.get_error(), gl::INVALID_OPERATION, "glReadPixels {format:#x}");
    }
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
    assert_eq!(run(&mut c, &[Cmd::CopyTex(cp)]), gl::INVALID_OPERATION, "glCopyTexImage2D");
    // With the multisample framebuffer bound for drawing only, reads see the window.
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, 0);
    c.read_pixels(0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, &mut px);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(ms, int(&mut c, gl::DRAW_FRAMEBUFFER_BINDING) as u32);
}

#[test]
fn blit_rules_with_multisample_framebuffers() {
    let mut c = ctx(8, 8);
    let ms = fbo(&mut c, 4, gl::RGBA8, 4, 4);
    run(&mut c, &[Cmd::ClearColor([0.2, 0.4, 0.6, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    let ss = fbo(&mut c, 0, gl::RGBA8, 4, 4);
    let rgb = fbo(&mut c, 0, gl::RGB8, 4, 4);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ms);
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, ss);
    let col = gl::COLOR_BUFFER_BIT;
    // Scaled: INVALID_OPERATION (ARB_framebuffer_object §4.3.3).
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 2, 2], col, gl::NEAREST);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 3], col, gl::LINEAR);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // Same size: flipped or moved is accepted (as Mesa).
    c.blit_framebuffer([0, 0, 2, 2], [4, 4, 2, 2], col, gl::NEAREST);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // Different colour formats: INVALID_OPERATION; depth and stencil alone are fine.
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, rgb);
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], col, gl::NEAREST);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT, gl::NEAREST);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // Depth with LINEAR stays INVALID_OPERATION.
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], gl::DEPTH_BUFFER_BIT, gl::LINEAR);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // The cleared colour resolves to itself: 0.2·255 = 51, 102, 153.
    c.bind_framebuffer(gl::FRAMEBUFFER, ms);
    assert_eq!(resolved(&mut c, ms, 4, 4, 3, 3), [51, 102, 153, 255]);
    // Into a multisample framebuffer every sample gets the copy: a single-sample source
    // replicated, then resolved, is the source.
    c.bind_framebuffer(gl::FRAMEBUFFER, ss);
    run(&mut c, &[Cmd::ClearColor([1.0, 0.0, 0.5, 1.0]), Cmd::Clear(col)]);
    c.bind_framebuffer(gl::DRAW_FRAMEBUFFER, ms);
    c.blit_framebuffer([0, 0, 2, 4], [0, 0, 2, 4], col, gl::NEAREST);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.bind_framebuffer(gl::FRAMEBUFFER, ms);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 1), [255, 0, 128, 255]);
    assert_eq!(resolved(&mut c, ms, 4, 4, 2, 1), [51, 102, 153, 255], "outside the blit");
    // Multisample to multisample of the same count copies sample by sample.
    let ms2 = fbo(&mut c, 4, gl::RGBA8, 4, 4);
    c.bind_framebuffer(gl::READ_FRAMEBUFFER, ms);
    c.blit_framebuffer([0, 0, 4, 4], [0, 0, 4, 4], col, gl::NEAREST);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    c.bind_framebuffer(gl::FRAMEBUFFER, ms2);
    assert_eq!(resolved(&mut c, ms2, 4, 4, 1, 1), [255, 0, 128, 255]);
}

#[test]
fn coverage_depth_and_stencil_are_per_sample() {
    let mut c = ctx(8, 8);
    let ms = fbo(&mut c, 4, gl::RGBA8, 4, 4);
    let mut cmds = ortho(4, 4);
    cmds.extend([Cmd::ClearColor([0.0, 0.0, 0.0, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)]);
    // x < 1.6 in pixel 1 holds samples 0 (x 0.375) and 2 (0.125): two of four, 2·(1/255)·255
    // summed, ×¼, ×255 = 127.5, rounded to even: 128.
    cmds.extend(rect(0.0, 0.0, 1.6, 4.0, 0.0, [1.0, 1.0, 1.0, 1.0]));
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 2), [128, 128, 128, 255]);
    assert_eq!(resolved(&mut c, ms, 4, 4, 0, 2), [255, 255, 255, 255]);
    // y < 2.4 in row 2 holds samples 0 (y 0.125) and 1 (0.375); with x < 1.6 only sample 0.
    let mut cmds = vec![Cmd::Clear(gl::COLOR_BUFFER_BIT)];
    cmds.extend(rect(0.0, 0.0, 1.6, 2.4, 0.0, [1.0, 0.0, 0.0, 1.0]));
    run(&mut c, &cmds);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 2)[0], 64, "one sample of four: 63.75 → 64");
    // GL_MULTISAMPLE disabled: the pixel centre decides for every sample.
    let mut cmds = vec![Cmd::Clear(gl::COLOR_BUFFER_BIT), Cmd::Disable(gl::MULTISAMPLE)];
    cmds.extend(rect(0.0, 0.0, 1.6, 2.4, 0.0, [1.0, 0.0, 0.0, 1.0]));
    cmds.push(Cmd::Enable(gl::MULTISAMPLE));
    run(&mut c, &cmds);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 2)[0], 0, "centre (1.5, 2.5) outside");
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 1)[0], 255, "centre (1.5, 1.5) inside");
    // Depth per sample: a far red layer, a near green one over samples 0 and 2, then a blue
    // one between them everywhere: it replaces red only.
    let mut cmds = vec![Cmd::Enable(gl::DEPTH_TEST), Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)];
    cmds.extend(rect(0.0, 0.0, 4.0, 4.0, -0.5, [1.0, 0.0, 0.0, 1.0]));
    cmds.extend(rect(0.0, 0.0, 1.6, 4.0, 0.5, [0.0, 1.0, 0.0, 1.0]));
    cmds.extend(rect(0.0, 0.0, 4.0, 4.0, 0.0, [0.0, 0.0, 1.0, 1.0]));
    cmds.push(Cmd::Disable(gl::DEPTH_TEST));
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 1), [0, 128, 128, 255]);
    // Stencil per sample: mark samples 0 and 2, then draw where the stencil is 1.
    let mut cmds = vec![
        Cmd::ClearStencil(0),
        Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT),
        Cmd::Enable(gl::STENCIL_TEST),
        Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, gl::ALWAYS, 1, 0xff),
        Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, gl::KEEP, gl::KEEP, gl::REPLACE),
        Cmd::ColorMask([false; 4]),
    ];
    cmds.extend(rect(0.0, 0.0, 1.6, 4.0, 0.0, [1.0, 1.0, 1.0, 1.0]));
    cmds.extend([Cmd::ColorMask([true; 4]), Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, gl::EQUAL, 1, 0xff)]);
    cmds.extend(rect(0.0, 0.0, 4.0, 4.0, 0.0, [1.0, 1.0, 0.0, 1.0]));
    cmds.push(Cmd::Disable(gl::STENCIL_TEST));
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 1), [128, 128, 0, 255]);
    assert_eq!(resolved(&mut c, ms, 4, 4, 3, 1), [0, 0, 0, 255]);
    // A scissored clear reaches every sample of its pixels only.
    let cmds = vec![
        Cmd::Enable(gl::SCISSOR_TEST),
        Cmd::Scissor(2, 0, 2, 4),
        Cmd::ClearColor([0.0, 0.0, 1.0, 1.0]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT),
        Cmd::Disable(gl::SCISSOR_TEST),
    ];
    run(&mut c, &cmds);
    assert_eq!(resolved(&mut c, ms, 4, 4, 3, 1), [0, 0, 255, 255]);
    assert_eq!(resolved(&mut c, ms, 4, 4, 1, 1), [128, 128, 0, 255]);
}

#[test]
fn colours_are_those_of_the_pixel_centre() {
    // A horizontal ramp 0 → 1 over 4 pixels: each fully covered pixel resolves to the ramp's
    // value at its centre in every sample (shade-once values, as llvmpipe), not the mean of
    // values at the sample positions — equal here since the ramp is affine — and a
    // partly covered pixel to coverage × that centre value.
    let mut c = ctx(8, 8);
    let ms = fbo(&mut c, 4, gl::RGBA8, 4, 1);
    let mut cmds = ortho(4, 1);
    cmds.extend([
        Cmd::ClearColor([0.0, 0.0, 0.0, 0.0]),
        Cmd::Clear(gl::COLOR_BUFFER_BIT),
        Cmd::Begin(gl::QUADS),
        Cmd::Color([0.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([0.0, 0.0, 0.0, 1.0]),
        Cmd::Color([1.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([3.6, 0.0, 0.0, 1.0]),
        Cmd::Color([1.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([3.6, 1.0, 0.0, 1.0]),
        Cmd::Color([0.0, 0.0, 0.0, 1.0]),
        Cmd::Vertex([0.0, 1.0, 0.0, 1.0]),
        Cmd::End,
    ]);
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    // Pixel 3: samples 0 (x 3.375) and 2 (3.125) covered; the centre's red is 3.5/3.6
    // (above 1 is not reached: it is the interpolated colour, clamped at 1 only past x 3.6).
    let centre = 3.5f32 / 3.6;
    let v = (centre * 255.0).round() as u8;
    let sample = |n: usize| -> u8 {
        let s = (0..n).fold(0.0f32, |s, _| s + v as f32 * (1.0 / 255.0));
        ((s * 0.25) * 255.0).round_ties_even() as u8
    };
    let px = resolved(&mut c, ms, 4, 1, 3, 0);
    assert!((px[0] as i32 - sample(2) as i32).abs() <= 1, "{px:?} vs {}", sample(2));
    assert_eq!(px[3], 128, "alpha 1 on two samples of four");
    let px = resolved(&mut c, ms, 4, 1, 1, 0);
    assert!((px[0] as i32 - (1.5f32 / 3.6 * 255.0).round() as i32).abs() <= 1, "{px:?}");
}

#[test]
fn multisample_enable_is_saved_by_push_attrib() {
    let mut c = ctx(4, 4);
    for bit in [gl::ENABLE_BIT, gl::MULTISAMPLE_BIT] {
        run(&mut c, &[Cmd::PushAttrib(bit), Cmd::Disable(gl::MULTISAMPLE)]);
        assert!(!c.is_enabled(gl::MULTISAMPLE));
        run(&mut c, &[Cmd::PopAttrib]);
        assert!(c.is_enabled(gl::MULTISAMPLE), "{bit:#x}");
    }
}
