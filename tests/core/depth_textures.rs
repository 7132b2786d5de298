//! Depth textures and the texture comparison (GL 2.1 §3.8.1, §3.8.4, §3.8.14; ARB_depth_texture,
//! ARB_shadow): errors, storage and queries (values probed on Mesa 22.3.6 llvmpipe where
//! stated), glCopyTexImage from the depth buffer, the depth parameters under glPushAttrib,
//! rendering into a depth texture through a framebuffer object and sampling it with the
//! comparison. Pictures of shadow-mapped scenes against Mesa: rig/tests/c_programs.rs (osm_shadow).

use crate::{ctx, run};
use glemu::internals::api::texture::CopyTex;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, ContextConfig, P4};

fn i4(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

fn tex2d(c: &mut Context) -> u32 {
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    t[0]
}

fn depth_image(c: &mut Context, ifmt: u32, w: i32, h: i32, d: &[f32]) -> u32 {
    let bytes: Vec<u8> = d.iter().flat_map(|v| v.to_ne_bytes()).collect();
    c.tex_image(2, gl::TEXTURE_2D, 0, ifmt as i32, w, h, 0, gl::DEPTH_COMPONENT, gl::FLOAT, Some(&bytes));
    c.get_error()
}

fn level_int(c: &mut Context, pname: u32) -> i64 {
    c.get_tex_level_parameter(gl::TEXTURE_2D, 0, pname).map(|g| g.values()[0] as i64).unwrap_or(-1)
}

fn tex_int(c: &mut Context, pname: u32) -> u32 {
    c.get_tex_parameter(gl::TEXTURE_2D, pname).map(|g| g.values()[0] as u32).unwrap_or(u32::MAX)
}

fn back_f32(c: &mut Context, n: usize) -> Vec<f32> {
    let mut b = vec![0u8; 4 * n];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, &mut b);
    b.chunks(4).map(|x| f32::from_ne_bytes([x[0], x[1], x[2], x[3]])).collect()
}

fn copy(depth_fmt: u32, sub: bool) -> Cmd {
    Cmd::CopyTex(CopyTex { dims: 2, sub, target: gl::TEXTURE_2D, level: 0, internal_format: depth_fmt as i32, border: 0, xoffset: 0, yoffset: 0, x: 0, y: 0, width: 2, height: 2 })
}

#[test]
fn errors_of_3_8_1() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    let z = [0u8; 64];
    let e = |c: &mut Context, target: u32, ifmt: u32, f: u32, t: u32| {
        c.tex_image(2, target, 0, ifmt as i32, 2, 2, 0, f, t, Some(&z));
        c.get_error()
    };
    assert_eq!(e(&mut c, gl::TEXTURE_2D, gl::RGBA, gl::DEPTH_COMPONENT, gl::FLOAT), gl::INVALID_OPERATION, "colour internal format, depth data");
    assert_eq!(e(&mut c, gl::TEXTURE_2D, gl::DEPTH_COMPONENT, gl::RGBA, gl::FLOAT), gl::INVALID_OPERATION, "depth internal format, colour data");
    assert_eq!(e(&mut c, gl::TEXTURE_2D, gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, gl::UNSIGNED_SHORT_5_6_5), gl::INVALID_OPERATION, "packed type (as Mesa)");
    assert_eq!(e(&mut c, gl::TEXTURE_2D, gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, gl::BITMAP), gl::INVALID_ENUM, "as Mesa");
    // GL 2.1 §3.8.1: depth textures are 1D and 2D only (Mesa 22.3 also takes cube maps, as GL 3.0).
    assert_eq!(e(&mut c, gl::TEXTURE_CUBE_MAP_POSITIVE_X, gl::DEPTH_COMPONENT, gl::DEPTH_COMPONENT, gl::FLOAT), gl::INVALID_OPERATION);
    assert_eq!(e(&mut c, gl::PROXY_TEXTURE_CUBE_MAP, gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::FLOAT), gl::INVALID_OPERATION);
    assert_eq!(e(&mut c, gl::PROXY_TEXTURE_2D, gl::DEPTH_COMPONENT16, gl::DEPTH_COMPONENT, gl::FLOAT), gl::NO_ERROR);
    c.tex_image(1, gl::TEXTURE_1D, 0, gl::DEPTH_COMPONENT as i32, 2, 1, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, Some(&z));
    assert_eq!(c.get_error(), gl::NO_ERROR, "1D depth textures exist");
    // Parameters: GL 2.1 takes LUMINANCE / INTENSITY / ALPHA (Mesa also GL 3.0's RED).
    let p = |c: &mut Context, pname: u32, v: u32| run(c, &[Cmd::TexParameter(gl::TEXTURE_2D, pname, i4(v), false)]);
    assert_eq!(p(&mut c, gl::DEPTH_TEXTURE_MODE, gl::RED), gl::INVALID_ENUM);
    assert_eq!(p(&mut c, gl::DEPTH_TEXTURE_MODE, gl::RGBA), gl::INVALID_ENUM);
    assert_eq!(p(&mut c, gl::TEXTURE_COMPARE_MODE, gl::LEQUAL), gl::INVALID_ENUM);
    assert_eq!(p(&mut c, gl::TEXTURE_COMPARE_FUNC, gl::NEVER), gl::NO_ERROR);
    assert_eq!(p(&mut c, gl::TEXTURE_COMPARE_FUNC, gl::ALWAYS + 1), gl::INVALID_ENUM);
    // Sub-images and read-backs must match the level's kind (as Mesa).
    assert_eq!(depth_image(&mut c, gl::DEPTH_COMPONENT, 2, 2, &[0.5; 4]), gl::NO_ERROR);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGBA, gl::FLOAT, Some(&[0u8; 16]));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    let mut b = [0u8; 64];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::FLOAT, &mut b);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&z));
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, &mut b);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    // glCopyTexImage of a depth format needs a depth buffer (§3.8.2).
    let mut nd = Context::new(ContextConfig { depth_bits: 0, ..ContextConfig::default() }, 4, 4);
    tex2d(&mut nd);
    assert_eq!(run(&mut nd, &[copy(gl::DEPTH_COMPONENT, false)]), gl::INVALID_OPERATION);
    assert_eq!(run(&mut nd, &[copy(gl::RGBA, false)]), gl::NO_ERROR);
}

#[test]
fn storage_sizes_and_values_as_llvmpipe() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    // (format, DEPTH_SIZE, 0.25 / 0.75 / 0.3 read back as FLOAT) — llvmpipe's numbers: depths
    // are stored as d·(2^bits − 1) truncated.
    for (f, bits, want) in [
        (gl::DEPTH_COMPONENT, 24, [0.249999955f32, 0.75, 0.299999982]),
        (gl::DEPTH_COMPONENT16, 16, [0.249988556, 0.749996185, 0.299992383]),
        (gl::DEPTH_COMPONENT24, 24, [0.249999955, 0.75, 0.299999982]),
        (gl::DEPTH_COMPONENT32, 32, [0.25, 0.75, 0.300000012]),
    ] {
        assert_eq!(depth_image(&mut c, f, 2, 2, &[0.25, 0.75, 0.3, 1.0]), gl::NO_ERROR);
        assert_eq!(level_int(&mut c, gl::TEXTURE_DEPTH_SIZE), bits);
        assert_eq!(level_int(&mut c, gl::TEXTURE_INTERNAL_FORMAT), f as i64);
        assert_eq!(level_int(&mut c, gl::TEXTURE_DEPTH_TYPE), gl::UNSIGNED_NORMALIZED as i64);
        for p in [gl::TEXTURE_RED_SIZE, gl::TEXTURE_ALPHA_SIZE, gl::TEXTURE_LUMINANCE_SIZE, gl::TEXTURE_INTENSITY_SIZE] {
            assert_eq!(level_int(&mut c, p), 0);
        }
        assert_eq!(level_int(&mut c, gl::TEXTURE_RED_TYPE), gl::NONE as i64);
        let b = back_f32(&mut c, 4);
        assert_eq!(&b[..3], &want, "{f:#x}");
        assert_eq!(b[3], 1.0);
    }
    // Out-of-range floats clamp (§3.6.5): −0.5 → 0, 1.5 → 1 (as Mesa).
    depth_image(&mut c, gl::DEPTH_COMPONENT24, 2, 2, &[-0.5, 0.5, 1.5, f32::NAN]);
    assert_eq!(back_f32(&mut c, 4), vec![0.0, 0.49999997, 1.0, 0.0]);
    // UNSIGNED_BYTE data are c / 255 (Table 2.9), rows packed as the pixel store says.
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.pixel_store(gl::PACK_ALIGNMENT, 1.0);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT16 as i32, 2, 2, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE, Some(&[0, 1, 128, 255]));
    let mut u = [0u8; 4];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_BYTE, &mut u);
    assert_eq!(u, [0, 1, 128, 255]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn copy_from_the_depth_buffer_keeps_its_values() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    assert_eq!(run(&mut c, &[Cmd::ClearDepth(0.375), Cmd::Clear(gl::DEPTH_BUFFER_BIT), copy(gl::DEPTH_COMPONENT, false)]), gl::NO_ERROR);
    // llvmpipe: 0.37500003 (the 24-bit buffer's 6291456 moved as it is), 16 bits 0.375005722.
    assert_eq!(back_f32(&mut c, 4), vec![0.37500003; 4]);
    assert_eq!(level_int(&mut c, gl::TEXTURE_DEPTH_SIZE), 24);
    assert_eq!(run(&mut c, &[copy(gl::DEPTH_COMPONENT16, false)]), gl::NO_ERROR);
    assert_eq!(back_f32(&mut c, 4), vec![0.375005722; 4]);
    // glCopyTexSubImage into a depth level reads depth, into a colour level colour.
    assert_eq!(run(&mut c, &[Cmd::ClearDepth(1.0), Cmd::Clear(gl::DEPTH_BUFFER_BIT), copy(0, true)]), gl::NO_ERROR);
    assert_eq!(back_f32(&mut c, 4), vec![1.0; 4]);
}

#[test]
fn depth_parameters_are_texture_state_pushed_with_texture_bit() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    assert_eq!(tex_int(&mut c, gl::DEPTH_TEXTURE_MODE), gl::LUMINANCE);
    assert_eq!(tex_int(&mut c, gl::TEXTURE_COMPARE_MODE), gl::NONE);
    assert_eq!(tex_int(&mut c, gl::TEXTURE_COMPARE_FUNC), gl::LEQUAL);
    let set = |m: u32, cm: u32, f: u32| {
        vec![
            Cmd::TexParameter(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, i4(m), false),
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, i4(cm), false),
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, i4(f), false),
        ]
    };
    assert_eq!(run(&mut c, &set(gl::INTENSITY, gl::COMPARE_R_TO_TEXTURE, gl::GREATER)), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[Cmd::PushAttrib(gl::TEXTURE_BIT)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &set(gl::ALPHA, gl::NONE, gl::NEVER)), gl::NO_ERROR);
    assert_eq!(tex_int(&mut c, gl::DEPTH_TEXTURE_MODE), gl::ALPHA);
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(tex_int(&mut c, gl::DEPTH_TEXTURE_MODE), gl::INTENSITY);
    assert_eq!(tex_int(&mut c, gl::TEXTURE_COMPARE_MODE), gl::COMPARE_R_TO_TEXTURE);
    assert_eq!(tex_int(&mut c, gl::TEXTURE_COMPARE_FUNC), gl::GREATER);
}

/// A quad over window pixels [x0, x1) × [0, h) at object z (glOrtho's near −1 / far 1 give
/// window depth (1 − z)/2), texture coordinates (s, t) over [0, 1]² and r = `r`.
fn quad(c: &mut Context, w: f64, h: f64, x0: f32, x1: f32, z: f32, r: f32) {
    let cmds = [
        Cmd::Viewport(0, 0, w as i32, h as i32),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([0.0, w, 0.0, h, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::Color([1.0; 4]),
        Cmd::Begin(gl::QUADS),
        Cmd::TexCoord(gl::TEXTURE0, [0.0, 0.0, r, 1.0]),
        Cmd::Vertex([x0, 0.0, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [1.0, 0.0, r, 1.0]),
        Cmd::Vertex([x1, 0.0, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [1.0, 1.0, r, 1.0]),
        Cmd::Vertex([x1, h as f32, z, 1.0]),
        Cmd::TexCoord(gl::TEXTURE0, [0.0, 1.0, r, 1.0]),
        Cmd::Vertex([x0, h as f32, z, 1.0]),
        Cmd::End,
    ];
    assert_eq!(run(c, &cmds), gl::NO_ERROR);
}

#[test]
fn render_into_a_depth_texture_and_compare_against_it() {
    let mut c = ctx(8, 8);
    let t = tex2d(&mut c);
    assert_eq!(depth_image(&mut c, gl::DEPTH_COMPONENT24, 4, 4, &[1.0; 16]), gl::NO_ERROR);
    let mut f = [0];
    c.gen_framebuffers(1, &mut f);
    c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, t, 0);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER, "draw buffer still COLOR_ATTACHMENT0");
    assert_eq!(run(&mut c, &[Cmd::DrawBuffer(gl::NONE), Cmd::ReadBuffer(gl::NONE)]), gl::NO_ERROR);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    let depth_bits = c.get(gl::DEPTH_BITS).map(|g| g.values()[0] as i64);
    assert_eq!(depth_bits, Some(24));
    let size = c.get_framebuffer_attachment_parameter(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE);
    assert_eq!(size.map(|g| g.values()[0] as i64), Some(24));
    // The left half of the texture at window depth 0.25 (object z = −0.5 under glOrtho).
    assert_eq!(run(&mut c, &[Cmd::Enable(gl::DEPTH_TEST)]), gl::NO_ERROR);
    quad(&mut c, 4.0, 4.0, 0.0, 2.0, 0.5, 0.0);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    let b = back_f32(&mut c, 16);
    assert!((b[0] - 0.25).abs() < 1e-6 && (b[5] - 0.25).abs() < 1e-6, "drawn half: {b:?}");
    assert_eq!((b[2], b[15]), (1.0, 1.0), "the other half keeps its depth");
    // Sample with the comparison over the window: r = 0.5 passes LEQUAL against 1.0 only.
    let cmds = [
        Cmd::Disable(gl::DEPTH_TEST),
        Cmd::Enable(gl::TEXTURE_2D),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, i4(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, i4(gl::COMPARE_R_TO_TEXTURE), false),
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i4(gl::REPLACE), vector: false },
    ];
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    quad(&mut c, 8.0, 8.0, 0.0, 8.0, 0.0, 0.5);
    let fb = c.framebuffer();
    assert_eq!(fb.pixel(1, 1), Some([0, 0, 0, 255]), "0.5 > 0.25: shadowed");
    assert_eq!(fb.pixel(6, 1), Some([255, 255, 255, 255]), "0.5 ≤ 1: lit");
    // INTENSITY, GEQUAL: the other way round, alpha too.
    let cmds = [
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, i4(gl::GEQUAL), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, i4(gl::INTENSITY), false),
    ];
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    quad(&mut c, 8.0, 8.0, 0.0, 8.0, 0.0, 0.5);
    let fb = c.framebuffer();
    assert_eq!(fb.pixel(1, 1), Some([255; 4]));
    assert_eq!(fb.pixel(6, 1), Some([0; 4]));
}
