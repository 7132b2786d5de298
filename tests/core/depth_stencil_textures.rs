//! DEPTH_STENCIL textures (ARB_framebuffer_object, from EXT_packed_depth_stencil; GL 2.1
//! §3.8.1 as those extensions amend it): DEPTH_STENCIL / DEPTH24_STENCIL8 levels with
//! DEPTH_STENCIL / UNSIGNED_INT_24_8 or DEPTH_COMPONENT client data, their errors and
//! queries, sampling their depth, glCopyTexImage of depth and stencil, and a DEPTH_STENCIL
//! texture as a framebuffer object's depth and stencil buffer (MuJoCo's shadow map is one).
//! Every value below was probed on Mesa 22.3.6 llvmpipe unless the comment says where glemu
//! differs (and tests/README.md says why).

use crate::{ctx, run};
use glemu::internals::api::texture::CopyTex;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, ContextConfig, P4};

/// The four texels of the 2×2 image the probes upload: depth << 8 | stencil.
const DS: [u32; 4] = [0x40_0000 << 8 | 0x55, 0xC0_0000 << 8 | 0x12, 0xFF_FFFF << 8 | 0xFF, 7];

fn i4(v: u32) -> P4 {
    P4::I([v as i32; 4])
}

fn bytes(v: &[u32]) -> Vec<u8> {
    v.iter().flat_map(|x| x.to_ne_bytes()).collect()
}

fn words(b: &[u8]) -> Vec<u32> {
    b.chunks(4).map(|x| u32::from_ne_bytes([x[0], x[1], x[2], x[3]])).collect()
}

fn tex2d(c: &mut Context) -> u32 {
    let mut t = [0];
    c.gen_textures(1, &mut t);
    run(c, &[Cmd::BindTexture(gl::TEXTURE_2D, t[0])]);
    t[0]
}

/// glTexImage2D of `w × h` UNSIGNED_INT_24_8 data (None: NULL); the error it set.
fn ds_image(c: &mut Context, ifmt: u32, w: i32, h: i32, d: Option<&[u32]>) -> u32 {
    let b = d.map(bytes);
    c.tex_image(2, gl::TEXTURE_2D, 0, ifmt as i32, w, h, 0, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, b.as_deref());
    c.get_error()
}

/// glGetTexImage of `level` as DEPTH_STENCIL / UNSIGNED_INT_24_8.
fn ds_back(c: &mut Context, level: i32, n: usize) -> Vec<u32> {
    let mut b = vec![0u8; 4 * n];
    c.get_tex_image(gl::TEXTURE_2D, level, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, &mut b);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    words(&b)
}

fn level_int(c: &mut Context, pname: u32) -> i64 {
    c.get_tex_level_parameter(gl::TEXTURE_2D, 0, pname).map(|g| g.values()[0] as i64).unwrap_or(-1)
}

#[test]
fn storage_queries_and_read_backs() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 2, 2, Some(&DS)), gl::NO_ERROR);
    assert_eq!(level_int(&mut c, gl::TEXTURE_DEPTH_SIZE), 24);
    assert_eq!(level_int(&mut c, gl::TEXTURE_STENCIL_SIZE), 8);
    assert_eq!(level_int(&mut c, gl::TEXTURE_RED_SIZE), 0);
    assert_eq!(level_int(&mut c, gl::TEXTURE_INTERNAL_FORMAT), gl::DEPTH24_STENCIL8 as i64);
    assert_eq!(level_int(&mut c, gl::TEXTURE_DEPTH_TYPE), gl::UNSIGNED_NORMALIZED as i64);
    assert_eq!(ds_back(&mut c, 0, 4), DS, "DEPTH_STENCIL data round-trips exactly");
    let mut b = [0u8; 16];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT, gl::FLOAT, &mut b);
    let f: Vec<f32> = words(&b).into_iter().map(f32::from_bits).collect();
    assert_eq!(f, [0.25000003, 0.75000006, 1.0, 0.0], "the depth part alone, d = v / (2^24 − 1)");
    // The generic DEPTH_STENCIL internal format is kept as given.
    assert_eq!(ds_image(&mut c, gl::DEPTH_STENCIL, 2, 2, Some(&DS)), gl::NO_ERROR);
    assert_eq!(level_int(&mut c, gl::TEXTURE_INTERNAL_FORMAT), gl::DEPTH_STENCIL as i64);
    // DEPTH_COMPONENT data into part of a DEPTH_STENCIL level: the depth (truncated, as
    // every glTexImage depth) and, in glemu, the stencil index already there (llvmpipe
    // leaves an undefined value).
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, Some(&0.25f32.to_ne_bytes()));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(ds_back(&mut c, 0, 4), [0x3F_FFFF << 8 | 0x55, DS[1], DS[2], DS[3]]);
    // A DEPTH_COMPONENT24 level takes DEPTH_STENCIL data (its depth), a DEPTH24_STENCIL8
    // level DEPTH_COMPONENT data (stencil 0).
    assert_eq!(ds_image(&mut c, gl::DEPTH_COMPONENT24, 2, 2, Some(&DS)), gl::NO_ERROR);
    assert_eq!(level_int(&mut c, gl::TEXTURE_STENCIL_SIZE), 0);
    assert_eq!(ds_back(&mut c, 0, 4), DS.map(|v| v & !0xFF));
    let d: Vec<u8> = [0.5f32, 1.0, 0.0, 0.25].iter().flat_map(|v| v.to_ne_bytes()).collect();
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::DEPTH24_STENCIL8 as i32, 2, 2, 0, gl::DEPTH_COMPONENT, gl::FLOAT, Some(&d));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(ds_back(&mut c, 0, 4), [0x7F_FFFF << 8, 0xFF_FFFF << 8, 0, 0x3F_FFFF << 8]);
}

#[test]
fn errors() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    let z = [0u8; 64];
    let e = |c: &mut Context, target: u32, ifmt: u32, f: u32, t: u32| {
        c.tex_image(2, target, 0, ifmt as i32, 2, 2, 0, f, t, Some(&z));
        c.get_error()
    };
    let t2 = gl::TEXTURE_2D;
    assert_eq!(e(&mut c, t2, gl::DEPTH24_STENCIL8, gl::DEPTH_STENCIL, gl::UNSIGNED_INT), gl::INVALID_ENUM, "DEPTH_STENCIL takes UNSIGNED_INT_24_8 alone");
    assert_eq!(e(&mut c, t2, gl::DEPTH24_STENCIL8, gl::DEPTH_STENCIL, gl::FLOAT), gl::INVALID_ENUM);
    assert_eq!(e(&mut c, t2, gl::RGBA, gl::RGBA, gl::UNSIGNED_INT_24_8), gl::INVALID_OPERATION, "UNSIGNED_INT_24_8 needs DEPTH_STENCIL");
    assert_eq!(e(&mut c, t2, gl::DEPTH_COMPONENT24, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT_24_8), gl::INVALID_OPERATION);
    assert_eq!(e(&mut c, t2, gl::RGBA, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8), gl::INVALID_OPERATION, "colour level, depth data");
    assert_eq!(e(&mut c, t2, gl::DEPTH24_STENCIL8, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_OPERATION, "depth level, colour data");
    // GL 2.1 §3.8.1: depth textures are 1D and 2D only (Mesa 22.3 takes cube maps, as GL 3.0).
    assert_eq!(e(&mut c, gl::TEXTURE_CUBE_MAP_POSITIVE_X, gl::DEPTH24_STENCIL8, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8), gl::INVALID_OPERATION);
    c.tex_image(1, gl::TEXTURE_1D, 0, gl::DEPTH24_STENCIL8 as i32, 2, 1, 0, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, Some(&z));
    assert_eq!(c.get_error(), gl::NO_ERROR, "1D DEPTH_STENCIL textures exist");
    assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 2, 2, Some(&DS)), gl::NO_ERROR);
    c.tex_sub_image(2, t2, 0, 1, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(&z));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    let mut b = [0u8; 64];
    for (f, t, want) in [
        (gl::RGBA, gl::UNSIGNED_BYTE, gl::INVALID_OPERATION),
        (gl::DEPTH_STENCIL, gl::UNSIGNED_INT, gl::INVALID_ENUM),
        (gl::DEPTH_COMPONENT, gl::UNSIGNED_INT_24_8, gl::INVALID_OPERATION),
        // GL 2.1 §6.1.4 has no STENCIL_INDEX read-back (Mesa takes it, as GL 4.4).
        (gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, gl::INVALID_ENUM),
    ] {
        c.get_tex_image(t2, 0, f, t, &mut b);
        assert_eq!(c.get_error(), want, "glGetTexImage({f:#x}, {t:#x})");
    }
    assert_eq!(ds_back(&mut c, 0, 4), DS, "the errors changed nothing");
}

/// A quad over the whole `w × h` window with texture coordinates (s, t) over [0, 1]² and
/// r = `r`, texture environment REPLACE.
fn textured_quad(c: &mut Context, w: f64, h: f64, r: f32) {
    let v = |s: f32, t: f32| [Cmd::TexCoord(gl::TEXTURE0, [s, t, r, 1.0]), Cmd::Vertex([s * w as f32, t * h as f32, 0.0, 1.0])];
    let mut cmds = vec![
        Cmd::Viewport(0, 0, w as i32, h as i32),
        Cmd::MatrixMode(gl::PROJECTION),
        Cmd::LoadIdentity,
        Cmd::Ortho([0.0, w, 0.0, h, -1.0, 1.0]),
        Cmd::MatrixMode(gl::MODELVIEW),
        Cmd::Enable(gl::TEXTURE_2D),
        Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: i4(gl::REPLACE), vector: false },
        Cmd::Begin(gl::QUADS),
    ];
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        cmds.extend(v(s, t));
    }
    cmds.push(Cmd::End);
    assert_eq!(run(c, &cmds), gl::NO_ERROR);
}

#[test]
fn sampling_reads_the_depth_not_the_stencil() {
    let mut c = ctx(8, 8);
    tex2d(&mut c);
    assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 2, 2, Some(&DS)), gl::NO_ERROR);
    let nearest = [
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, i4(gl::NEAREST), false),
    ];
    assert_eq!(run(&mut c, &nearest), gl::NO_ERROR);
    textured_quad(&mut c, 8.0, 8.0, 0.0);
    let px = |c: &mut Context| [(1, 1), (6, 1), (1, 6), (6, 6)].map(|(x, y)| c.framebuffer().pixel(x, y).unwrap());
    // DEPTH_TEXTURE_MODE LUMINANCE: round(d · 255) (0.25 → 64, 0.75 → 191).
    assert_eq!(px(&mut c), [[64, 64, 64, 255], [191, 191, 191, 255], [255; 4], [0, 0, 0, 255]]);
    let cmp = [
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, i4(gl::COMPARE_R_TO_TEXTURE), false),
        Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, i4(gl::LEQUAL), false),
    ];
    assert_eq!(run(&mut c, &cmp), gl::NO_ERROR);
    textured_quad(&mut c, 8.0, 8.0, 0.5);
    let (lit, dark) = ([255, 255, 255, 255], [0, 0, 0, 255]);
    assert_eq!(px(&mut c), [dark, lit, lit, dark], "r = 0.5 LEQUAL d");
}

fn copy(ifmt: u32, sub: bool) -> Cmd {
    Cmd::CopyTex(CopyTex { dims: 2, sub, target: gl::TEXTURE_2D, level: 0, internal_format: ifmt as i32, border: 0, xoffset: 0, yoffset: 0, x: 0, y: 0, width: 2, height: 2 })
}

#[test]
fn copy_tex_image_takes_depth_and_stencil() {
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    let clear = [Cmd::ClearDepth(0.375), Cmd::ClearStencil(0x5A), Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)];
    assert_eq!(run(&mut c, &clear), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[copy(gl::DEPTH24_STENCIL8, false)]), gl::NO_ERROR);
    assert_eq!(ds_back(&mut c, 0, 4), [0x60_0000 << 8 | 0x5A; 4]);
    assert_eq!(run(&mut c, &[Cmd::ClearStencil(3), Cmd::Clear(gl::STENCIL_BUFFER_BIT), copy(0, true)]), gl::NO_ERROR);
    assert_eq!(ds_back(&mut c, 0, 4), [0x60_0000 << 8 | 3; 4]);
    // Without a stencil buffer there is nothing to copy the stencil part from
    // (EXT_packed_depth_stencil: INVALID_OPERATION); a depth-only level still copies.
    let mut w = Context::new(ContextConfig { stencil_bits: 0, ..Default::default() }, 4, 4);
    tex2d(&mut w);
    assert_eq!(run(&mut w, &[copy(gl::DEPTH24_STENCIL8, false)]), gl::INVALID_OPERATION);
    assert_eq!(run(&mut w, &[copy(gl::DEPTH_COMPONENT24, false)]), gl::NO_ERROR);
    assert_eq!(run(&mut w, &[copy(gl::DEPTH_STENCIL, false)]), gl::INVALID_OPERATION);
}

#[test]
fn a_depth_stencil_texture_is_a_framebuffers_depth_and_stencil() {
    let mut c = ctx(8, 8);
    let ct = tex2d(&mut c);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    let ds = tex2d(&mut c);
    assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 4, 4, None), gl::NO_ERROR);
    assert_eq!(ds_back(&mut c, 0, 16), [0; 16], "NULL data: zeros");
    let mut f = [0];
    c.gen_framebuffers(1, &mut f);
    c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, ct, 0);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::TEXTURE_2D, ds, 0);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    let get = |c: &mut Context, p: u32| c.get(p).map(|g| g.values()[0] as i64);
    assert_eq!((get(&mut c, gl::DEPTH_BITS), get(&mut c, gl::STENCIL_BITS)), (Some(24), Some(8)));
    let att = |c: &mut Context, a: u32, p: u32| c.get_framebuffer_attachment_parameter(gl::FRAMEBUFFER, a, p).map(|g| g.values()[0] as i64);
    assert_eq!(att(&mut c, gl::STENCIL_ATTACHMENT, gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE), Some(8));
    assert_eq!(att(&mut c, gl::DEPTH_ATTACHMENT, gl::FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE), Some(24));
    assert_eq!(att(&mut c, gl::DEPTH_STENCIL_ATTACHMENT, gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME), Some(ds as i64));
    // Clear, then a quad over the left half at window depth 0.5 writing stencil 0x77.
    let cmds = [
        Cmd::Viewport(0, 0, 4, 4),
        Cmd::ClearDepth(0.625),
        Cmd::ClearStencil(0x21),
        Cmd::Clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT | gl::COLOR_BUFFER_BIT),
        Cmd::Enable(gl::STENCIL_TEST),
        Cmd::StencilFuncSeparate(gl::FRONT_AND_BACK, gl::ALWAYS, 0x77, 0xFF),
        Cmd::StencilOpSeparate(gl::FRONT_AND_BACK, gl::KEEP, gl::KEEP, gl::REPLACE),
        Cmd::Enable(gl::DEPTH_TEST),
        Cmd::Begin(gl::QUADS),
        Cmd::Vertex([-1.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([0.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([0.0, 1.0, 0.0, 1.0]),
        Cmd::Vertex([-1.0, 1.0, 0.0, 1.0]),
        Cmd::End,
        Cmd::Disable(gl::STENCIL_TEST),
        Cmd::Disable(gl::DEPTH_TEST),
    ];
    assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
    let want = [0x80_0000 << 8 | 0x77, 0x80_0000 << 8 | 0x77, 0x9F_FFFF << 8 | 0x21, 0x9F_FFFF << 8 | 0x21];
    let mut b = [0u8; 16];
    c.read_pixels(0, 0, 4, 1, gl::DEPTH_STENCIL, gl::UNSIGNED_INT_24_8, &mut b);
    assert_eq!(words(&b), want, "glReadPixels of the framebuffer");
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, ds)]);
    assert_eq!(ds_back(&mut c, 0, 16)[..4], want, "the texture holds both");
    // Attached at STENCIL_ATTACHMENT alone it is a stencil buffer; a DEPTH_COMPONENT24
    // texture is not (§4.4.4 attachment completeness).
    c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::DEPTH_STENCIL_ATTACHMENT, gl::TEXTURE_2D, 0, 0);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::TEXTURE_2D, ds, 0);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    let d24 = tex2d(&mut c);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24 as i32, 4, 4, 0, gl::DEPTH_COMPONENT, gl::FLOAT, None);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::STENCIL_ATTACHMENT, gl::TEXTURE_2D, d24, 0);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn mipmaps_average_the_depth_and_keep_a_stencil_index() {
    // Mesa 22.3 refuses glGenerateMipmap of a DEPTH_STENCIL level (INVALID_OPERATION);
    // GL 3.0 §3.9.7 does not, so glemu generates: depths averaged as a DEPTH_COMPONENT
    // level's are, the stencil index of the first of the four texels.
    let mut c = ctx(4, 4);
    tex2d(&mut c);
    assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 2, 2, Some(&DS)), gl::NO_ERROR);
    c.generate_mipmap(gl::TEXTURE_2D);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // (0x400000 + 0xC00000 + 0xFFFFFF + 0 + 2) / 4 = 0x800000.
    assert_eq!(ds_back(&mut c, 1, 1), [0x80_0000 << 8 | 0x55]);
}

/// A DEPTH_STENCIL texture at DEPTH_ATTACHMENT alone keeps its stencil bytes, whether they
/// are zero (its texels then move into the framebuffer as they are) or not (copied in and
/// merged back); a texture drawn into while it is also sampled (a feedback loop, §4.4.3:
/// undefined results) and a copy from a framebuffer into its own attachment neither panic
/// nor lose the drawing.
#[test]
fn attached_textures_move_and_come_back_whole() {
    for stencil in [0u32, 0x5A] {
        let mut c = ctx(4, 4);
        let ds = tex2d(&mut c);
        let init: Vec<u32> = (0..16).map(|_| 0x20_0000 << 8 | stencil).collect();
        assert_eq!(ds_image(&mut c, gl::DEPTH24_STENCIL8, 4, 4, Some(&init)), gl::NO_ERROR);
        let mut f = [0];
        c.gen_framebuffers(1, &mut f);
        c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
        c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, ds, 0);
        run(&mut c, &[Cmd::DrawBuffer(gl::NONE), Cmd::ReadBuffer(gl::NONE)]);
        assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
        let cmds = [Cmd::Viewport(0, 0, 4, 4), Cmd::ClearDepth(0.5), Cmd::Clear(gl::DEPTH_BUFFER_BIT)];
        assert_eq!(run(&mut c, &cmds), gl::NO_ERROR);
        // Bound, unbound, bound again: nothing is lost on the way.
        c.bind_framebuffer(gl::FRAMEBUFFER, 0);
        c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
        c.bind_framebuffer(gl::FRAMEBUFFER, 0);
        let want: Vec<u32> = (0..16).map(|_| 0x80_0000 << 8 | stencil).collect();
        assert_eq!(ds_back(&mut c, 0, 16), want, "stencil {stencil:#x}");
    }
    // RGBA colour texture sampled while it is the colour attachment.
    let mut c = ctx(4, 4);
    let t = tex2d(&mut c);
    let red: Vec<u8> = [255u8, 0, 0, 255].repeat(16);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&red));
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, i4(gl::NEAREST), false), Cmd::Enable(gl::TEXTURE_2D)]);
    let mut f = [0];
    c.gen_framebuffers(1, &mut f);
    c.bind_framebuffer(gl::FRAMEBUFFER, f[0]);
    c.framebuffer_texture(2, gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, t, 0);
    assert_eq!(c.check_framebuffer_status(gl::FRAMEBUFFER), gl::FRAMEBUFFER_COMPLETE);
    let quad = [
        Cmd::Viewport(0, 0, 4, 4),
        Cmd::Color([0.0, 1.0, 0.0, 1.0]),
        Cmd::Begin(gl::QUADS),
        Cmd::TexCoord(gl::TEXTURE0, [0.5, 0.5, 0.0, 1.0]),
        Cmd::Vertex([-1.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([1.0, -1.0, 0.0, 1.0]),
        Cmd::Vertex([1.0, 1.0, 0.0, 1.0]),
        Cmd::Vertex([-1.0, 1.0, 0.0, 1.0]),
        Cmd::End,
    ];
    assert_eq!(run(&mut c, &quad), gl::NO_ERROR, "a feedback loop draws");
    // glCopyTexSubImage2D from the framebuffer into its own attachment: undefined, no panic.
    run(&mut c, &[copy(0, true)]);
    c.bind_framebuffer(gl::FRAMEBUFFER, 0);
    let mut b = vec![0u8; 64];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut b);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert!(b.chunks(4).all(|p| p[3] == 255 && p[2] == 0), "drawn or as uploaded, never zeros: {b:?}");
    assert!(b.chunks(4).all(|p| p[..3] == [0, 255, 0]), "the quad's colour (the unit is incomplete while its image is drawn into): {b:?}");
}

