//! sRGB textures (GL 2.1 §3.8.1 Table 3.17, §3.8.15; EXT_texture_sRGB) through the safe API:
//! formats and queries, decoding before filtering, stored values, mipmap generation.

use crate::{ctx, run};
use glemu::internals::api::texture::CopyTex;
use glemu::gl_enums as gl;
use glemu::{Cmd, Context, P4};

fn int(c: &mut Context, target: u32, level: i32, pname: u32) -> i32 {
    c.get_tex_level_parameter(target, level, pname).expect("valid query").to_ints().next().unwrap()
}

fn read_rgba(c: &mut Context, level: i32, n: usize) -> Vec<u8> {
    c.pixel_store(gl::PACK_ALIGNMENT, 1.0);
    let mut out = vec![0xEEu8; n * 4];
    c.get_tex_image(gl::TEXTURE_2D, level, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    out
}

/// §3.8.15 as an 8-bit value, rounded to nearest.
fn decoded(c: u8) -> u8 {
    let x = c as f64 / 255.0;
    let l = if x <= 0.04045 { x / 12.92 } else { ((x + 0.055) / 1.055).powf(2.4) };
    (l * 255.0).round() as u8
}

/// A 2×2 NEAREST, REPLACE texture over a 2×2 buffer: pixel (i, j) shows texel (i, j).
fn draw(c: &mut Context) {
    let e = run(
        c,
        &[
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32; 4]), false),
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, P4::I([gl::NEAREST as i32; 4]), false),
            Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::REPLACE as i32; 4]), vector: false },
            Cmd::Enable(gl::TEXTURE_2D),
            Cmd::LoadIdentity,
            Cmd::Ortho([0.0, 2.0, 0.0, 2.0, -1.0, 1.0]),
            Cmd::Begin(gl::QUADS),
            Cmd::TexCoord(gl::TEXTURE0, [0.0, 0.0, 0.0, 1.0]),
            Cmd::Vertex([0.0, 0.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [1.0, 0.0, 0.0, 1.0]),
            Cmd::Vertex([2.0, 0.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [1.0, 1.0, 0.0, 1.0]),
            Cmd::Vertex([2.0, 2.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [0.0, 1.0, 0.0, 1.0]),
            Cmd::Vertex([0.0, 2.0, 0.0, 1.0]),
            Cmd::End,
        ],
    );
    assert_eq!(e, gl::NO_ERROR);
}

const FORMATS: [(u32, u32); 12] = [
    (gl::SRGB, gl::RGB),
    (gl::SRGB8, gl::RGB),
    (gl::COMPRESSED_SRGB, gl::RGB),
    (gl::SRGB_ALPHA, gl::RGBA),
    (gl::SRGB8_ALPHA8, gl::RGBA),
    (gl::COMPRESSED_SRGB_ALPHA, gl::RGBA),
    (gl::SLUMINANCE, gl::LUMINANCE),
    (gl::SLUMINANCE8, gl::LUMINANCE),
    (gl::COMPRESSED_SLUMINANCE, gl::LUMINANCE),
    (gl::SLUMINANCE_ALPHA, gl::LUMINANCE_ALPHA),
    (gl::SLUMINANCE8_ALPHA8, gl::LUMINANCE_ALPHA),
    (gl::COMPRESSED_SLUMINANCE_ALPHA, gl::LUMINANCE_ALPHA),
];

#[test]
fn formats_are_accepted_and_report_what_is_stored() {
    let mut c = ctx(2, 2);
    let ext = c.get_string(gl::EXTENSIONS).unwrap();
    assert!(ext.split(' ').any(|e| e == "GL_EXT_texture_sRGB"));
    let t = gl::TEXTURE_2D;
    for (f, base) in FORMATS {
        c.tex_image(2, t, 0, f as i32, 2, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[10, 100, 188, 7, 255, 0, 1, 200]));
        assert_eq!(c.get_error(), gl::NO_ERROR, "{f:#x}");
        assert_eq!(int(&mut c, t, 0, gl::TEXTURE_INTERNAL_FORMAT), f as i32);
        assert_eq!(int(&mut c, t, 0, gl::TEXTURE_COMPRESSED), 0, "stored uncompressed: {f:#x}");
        let rgb = if matches!(base, gl::RGB | gl::RGBA) { 8 } else { 0 };
        let lum = if matches!(base, gl::LUMINANCE | gl::LUMINANCE_ALPHA) { 8 } else { 0 };
        let alpha = if matches!(base, gl::RGBA | gl::LUMINANCE_ALPHA) { 8 } else { 0 };
        let sizes = [gl::TEXTURE_RED_SIZE, gl::TEXTURE_GREEN_SIZE, gl::TEXTURE_BLUE_SIZE, gl::TEXTURE_LUMINANCE_SIZE, gl::TEXTURE_ALPHA_SIZE, gl::TEXTURE_INTENSITY_SIZE];
        assert_eq!(sizes.map(|p| int(&mut c, t, 0, p)), [rgb, rgb, rgb, lum, alpha, 0], "{f:#x}");
        // glGetTexImage returns the stored (encoded) values, by the base format's rule.
        let got = read_rgba(&mut c, 0, 2);
        let want: [u8; 8] = match base {
            gl::RGB => [10, 100, 188, 255, 255, 0, 1, 255],
            gl::RGBA => [10, 100, 188, 7, 255, 0, 1, 200],
            gl::LUMINANCE => [10, 0, 0, 255, 255, 0, 0, 255],
            _ => [10, 0, 0, 7, 255, 0, 0, 200],
        };
        assert_eq!(got, want, "{f:#x}");
        // Proxies take every format.
        c.tex_image(2, gl::PROXY_TEXTURE_2D, 0, f as i32, 16, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 16);
        assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT), f as i32);
        assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_ALPHA_SIZE), alpha);
    }
    // 1D and cube maps take them too.
    c.tex_image(1, gl::TEXTURE_1D, 0, gl::SLUMINANCE8 as i32, 4, 1, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, Some(&[0; 4]));
    c.tex_image(2, gl::TEXTURE_CUBE_MAP_NEGATIVE_Y, 0, gl::SRGB8_ALPHA8 as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0; 4]));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    // The client format is still a client format: SRGB is not one (Table 3.6).
    c.tex_image(2, t, 0, gl::SRGB8 as i32, 1, 1, 0, gl::SRGB, gl::UNSIGNED_BYTE, Some(&[0; 4]));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
}

#[test]
fn texels_are_decoded_before_filtering_and_stored_encoded() {
    let mut c = ctx(2, 2);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let px = [10u8, 100, 188, 7, 255, 0, 1, 200, 40, 41, 120, 0, 230, 3, 60, 255];
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SRGB8_ALPHA8 as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&px));
    draw(&mut c);
    for (k, (i, j)) in [(0, 0), (1, 0), (0, 1), (1, 1)].into_iter().enumerate() {
        let t = &px[4 * k..4 * k + 4];
        let want = [decoded(t[0]), decoded(t[1]), decoded(t[2]), t[3]];
        assert_eq!(c.framebuffer().pixel(i, j), Some(want), "texel {k}: R, G, B decoded, alpha kept");
    }
    assert_eq!(c.framebuffer().pixel(0, 0), Some([1, 32, 128, 7]), "10 → 1, 100 → 32, 188 → 128");
    // glTexSubImage stores as given; the next draw decodes the new texel.
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 1, 1, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[188, 188, 188, 9]));
    assert_eq!(read_rgba(&mut c, 0, 4)[12..], [188, 188, 188, 9]);
    draw(&mut c);
    assert_eq!(c.framebuffer().pixel(1, 1), Some([128, 128, 128, 9]));
    assert_eq!(c.framebuffer().pixel(0, 0), Some([1, 32, 128, 7]));
    // SLUMINANCE_ALPHA: L decoded into R, G, B; alpha kept.
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SLUMINANCE8_ALPHA8 as i32, 2, 2, 0, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, Some(&[100, 100, 188, 50, 0, 0, 255, 255]));
    draw(&mut c);
    assert_eq!(c.framebuffer().pixel(0, 0), Some([32, 32, 32, 100]));
    assert_eq!(c.framebuffer().pixel(1, 0), Some([128, 128, 128, 50]));
    // The same bytes as LUMINANCE8_ALPHA8 are not decoded.
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::LUMINANCE8_ALPHA8 as i32, 2, 2, 0, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, Some(&[100, 100, 188, 50, 0, 0, 255, 255]));
    draw(&mut c);
    assert_eq!(c.framebuffer().pixel(0, 0), Some([100, 100, 100, 100]));
    // A copy from the framebuffer stores its values unencoded.
    let copy = CopyTex { dims: 2, sub: false, target: gl::TEXTURE_2D, level: 0, internal_format: gl::SRGB8 as i32, border: 0, xoffset: 0, yoffset: 0, x: 0, y: 0, width: 1, height: 1 };
    assert_eq!(run(&mut c, &[Cmd::CopyTex(copy)]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, 0, 1), [100, 100, 100, 255]);
}

#[test]
fn linear_filtering_mixes_decoded_texels() {
    // A 2×1 LINEAR texture sampled half way between its texels: the mean of the decoded
    // values (0 and 255 → 128), not the decoded mean (128 → 55).
    let mut c = ctx(2, 2);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SRGB8 as i32, 2, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0, 0, 0, 255, 255, 255, 255, 255]));
    let lin = P4::I([gl::LINEAR as i32; 4]);
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, lin.clone(), false), Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, lin, false)]);
    run(&mut c, &[Cmd::Enable(gl::TEXTURE_2D), Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::REPLACE as i32; 4]), vector: false }]);
    run(&mut c, &[Cmd::Begin(gl::QUADS), Cmd::TexCoord(gl::TEXTURE0, [0.5, 0.5, 0.0, 1.0])]);
    run(&mut c, &[Cmd::Vertex([-1.0, -1.0, 0.0, 1.0]), Cmd::Vertex([1.0, -1.0, 0.0, 1.0]), Cmd::Vertex([1.0, 1.0, 0.0, 1.0]), Cmd::Vertex([-1.0, 1.0, 0.0, 1.0]), Cmd::End]);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(c.framebuffer().pixel(0, 0), Some([128, 128, 128, 255]));
}

#[test]
fn mipmap_generation_as_mesa() {
    let mut c = ctx(2, 2);
    let img = [0u8, 0, 0, 0, 255, 255, 255, 255, 0, 0, 0, 0, 255, 255, 255, 255];
    // SRGB8_ALPHA8: R, G, B averaged in linear space (0.5 → 188), alpha as stored (128).
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SRGB8_ALPHA8 as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&img));
    c.generate_mipmap(gl::TEXTURE_2D);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, 1, 1), [188, 188, 188, 128]);
    assert_eq!(int(&mut c, gl::TEXTURE_2D, 1, gl::TEXTURE_INTERNAL_FORMAT), gl::SRGB8_ALPHA8 as i32);
    // GENERATE_MIPMAP: the same rule; 10 and 50 → 36 (linear), alpha 30.
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, P4::I([1; 4]), false)]);
    let dark = [10u8, 10, 10, 10, 50, 50, 50, 50, 10, 10, 10, 10, 50, 50, 50, 50];
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SRGB as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&dark));
    assert_eq!(read_rgba(&mut c, 1, 1), [36, 36, 36, 255]);
    // SLUMINANCE_ALPHA: as stored, truncated (Mesa: 127, 127).
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::SLUMINANCE8_ALPHA8 as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&img));
    assert_eq!(read_rgba(&mut c, 1, 1), [127, 0, 0, 127]);
    // A linear format keeps llvmpipe's pairwise rule (128).
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&img));
    assert_eq!(read_rgba(&mut c, 1, 1), [128, 128, 128, 128]);
}
