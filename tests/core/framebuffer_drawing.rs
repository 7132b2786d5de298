//! Drawing through framebuffer objects (GL 3.0 §4.4): drawing, clearing and reading through
//! one with the window left alone, render-to-texture, glCopyTexImage from the read
//! framebuffer, glBlitFramebuffer, glGenerateMipmap, display lists and the attribute stack,
//! attachments of different sizes, DEPTH_STENCIL read-backs. The helpers are
//! `framebuffers.rs`'s.

use super::framebuffers::*;
use crate::{ctx, run};
use glemu::gl_enums as gl;
use glemu::{Cmd, Context};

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
