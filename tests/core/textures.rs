//! Texture objects and images (§3.8.1–3.8.5, 3.8.10–3.8.12, 6.1.3–6.1.4) through the safe API.

use crate::{ctx, run};
use glemu::internals::api::texture::CopyTex;
use glemu::gl_enums as gl;
use glemu::internals::texture::Target;
use glemu::{Cmd, Context, P4};

fn int(c: &mut Context, target: u32, level: i32, pname: u32) -> i32 {
    let g = c.get_tex_level_parameter(target, level, pname).expect("valid query");
    let v = g.to_ints().next().unwrap();
    v
}

fn param(c: &mut Context, target: u32, pname: u32) -> Vec<f32> {
    c.get_tex_parameter(target, pname).expect("valid query").to_floats().collect()
}

fn tex2d(c: &mut Context, w: i32, h: i32, ifmt: u32, format: u32, ty: u32, data: &[u8]) -> u32 {
    c.tex_image(2, gl::TEXTURE_2D, 0, ifmt as i32, w, h, 0, format, ty, Some(data));
    c.get_error()
}

fn read_rgba(c: &mut Context, target: u32, level: i32, n: usize) -> Vec<u8> {
    c.pixel_store(gl::PACK_ALIGNMENT, 1.0);
    let mut out = vec![0xEEu8; n * 4];
    c.get_tex_image(target, level, gl::RGBA, gl::UNSIGNED_BYTE, &mut out);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    out
}

#[test]
fn names_binding_and_delete() {
    let mut c = ctx(4, 4);
    let mut names = [0u32; 3];
    c.gen_textures(3, &mut names);
    assert_eq!(names, [1, 2, 3]);
    assert!(!c.is_texture(1), "a generated name is not an object until bound");
    assert_eq!(run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, 2)]), gl::NO_ERROR);
    assert!(c.is_texture(2));
    assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints().next(), Some(2));
    assert_eq!(run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_1D, 2)]), gl::INVALID_OPERATION);
    assert_eq!(run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_3D, 2)]), gl::INVALID_ENUM);
    // Bound on unit 1 too, then deleted: both units revert to 0.
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE1), Cmd::BindTexture(gl::TEXTURE_2D, 2)]);
    c.delete_textures(3, &[0, 2, 77]);
    assert_eq!(c.get_error(), gl::NO_ERROR, "0 and unknown names are ignored");
    assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints().next(), Some(0));
    run(&mut c, &[Cmd::ActiveTexture(gl::TEXTURE0)]);
    assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints().next(), Some(0));
    assert!(!c.is_texture(2));
    let mut more = [0u32; 2];
    c.gen_textures(2, &mut more);
    assert!(!more.contains(&1) && !more.contains(&3), "reserved names are not returned again");
    c.gen_textures(-1, &mut more);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert_eq!(c.get(gl::MAX_TEXTURE_SIZE).unwrap().to_ints().next(), Some(4096));
}

#[test]
fn tex_image_errors() {
    let mut c = ctx(4, 4);
    let d = [0u8; 64];
    let e = |c: &mut Context, dims: u8, target: u32, level: i32, ifmt: i32, w: i32, h: i32, border: i32, f: u32, t: u32| {
        c.tex_image(dims, target, level, ifmt, w, h, border, f, t, Some(&d));
        c.get_error()
    };
    let rgba = gl::RGBA as i32;
    assert_eq!(e(&mut c, 2, gl::TEXTURE_1D, 0, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_ENUM);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_CUBE_MAP, 0, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_ENUM);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, -1, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 13, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, 5, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_OPERATION, "depth internal format, colour data (§3.8.1)");
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 2, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, -1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE, "w < 2·border");
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 4097, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 1, rgba, 2049, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE, "per-level max");
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 3, 5, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::NO_ERROR, "NPOT allowed");
    assert_eq!(e(&mut c, 2, gl::TEXTURE_CUBE_MAP_POSITIVE_Y, 0, rgba, 2, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 0, gl::COLOR_INDEX, gl::UNSIGNED_BYTE), gl::INVALID_ENUM);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 0, gl::RGBA, gl::BITMAP), gl::INVALID_ENUM);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 0, gl::BGR, gl::UNSIGNED_SHORT_5_6_5), gl::INVALID_OPERATION);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_SHORT_5_6_5), gl::INVALID_OPERATION);
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_OPERATION, "64 bytes < 256");
    assert_eq!(e(&mut c, 1, gl::TEXTURE_1D, 0, rgba, 3, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE), gl::NO_ERROR);
    // A 1<<30-texel request never allocates: refused by the size limits.
    assert_eq!(e(&mut c, 2, gl::TEXTURE_2D, 0, rgba, 1 << 15, 1 << 15, 0, gl::RGBA, gl::UNSIGNED_BYTE), gl::INVALID_VALUE);
    c.tex_image(2, gl::TEXTURE_2D, 0, rgba, 1 << 15, 1 << 15, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.submit(Cmd::Begin(gl::POINTS));
    c.tex_image(2, gl::TEXTURE_2D, 0, rgba, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&d));
    c.submit(Cmd::End);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
}

#[test]
fn level_parameters_and_proxies() {
    let mut c = ctx(4, 4);
    c.tex_image(2, gl::TEXTURE_2D, 1, gl::LUMINANCE_ALPHA as i32, 3, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let t = gl::TEXTURE_2D;
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_WIDTH), 3);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_HEIGHT), 2);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_INTERNAL_FORMAT), gl::LUMINANCE_ALPHA as i32);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_LUMINANCE_SIZE), 8);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_ALPHA_SIZE), 8);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_RED_SIZE), 0);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_DEPTH), 1);
    assert_eq!(int(&mut c, t, 1, gl::TEXTURE_COMPRESSED), 0);
    assert_eq!(int(&mut c, t, 0, gl::TEXTURE_WIDTH), 0, "undefined level");
    assert_eq!(int(&mut c, t, 0, gl::TEXTURE_INTERNAL_FORMAT), gl::RGBA as i32, "as Mesa");
    assert!(c.get_tex_level_parameter(t, 13, gl::TEXTURE_WIDTH).is_none());
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    assert!(c.get_tex_level_parameter(gl::TEXTURE_CUBE_MAP, 0, gl::TEXTURE_WIDTH).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert!(c.get_tex_level_parameter(t, 0, gl::TEXTURE_MIN_FILTER).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Proxies: a supported size sets the proxy state; too big sets zeros, no error.
    c.tex_image(2, gl::PROXY_TEXTURE_2D, 0, gl::RGB5 as i32, 64, 32, 1, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 64);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_BORDER), 1);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_RED_SIZE), 8);
    c.tex_image(2, gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, 1 << 20, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 0);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_RED_SIZE), 0);
    c.tex_image(2, gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, -1, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "bad values still error on proxies");
    c.tex_image(2, gl::PROXY_TEXTURE_CUBE_MAP, 0, gl::RGBA as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_CUBE_MAP, 0, gl::TEXTURE_HEIGHT), 8);
    // The proxy did not touch the real 2D texture.
    assert_eq!(int(&mut c, t, 0, gl::TEXTURE_WIDTH), 0);
    // Cube faces have their own levels.
    c.tex_image(2, gl::TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl::RGB as i32, 4, 4, 0, gl::RGB, gl::UNSIGNED_BYTE, None);
    assert_eq!(int(&mut c, gl::TEXTURE_CUBE_MAP_NEGATIVE_Z, 0, gl::TEXTURE_WIDTH), 4);
    assert_eq!(int(&mut c, gl::TEXTURE_CUBE_MAP_POSITIVE_Z, 0, gl::TEXTURE_WIDTH), 0);
    // 1D: height 1.
    c.tex_image(1, gl::TEXTURE_1D, 0, gl::ALPHA as i32, 6, 1, 1, gl::ALPHA, gl::UNSIGNED_BYTE, None);
    assert_eq!((int(&mut c, gl::TEXTURE_1D, 0, gl::TEXTURE_WIDTH), int(&mut c, gl::TEXTURE_1D, 0, gl::TEXTURE_HEIGHT)), (6, 1));
}

#[test]
fn tex_parameters() {
    let mut c = ctx(4, 4);
    let t = gl::TEXTURE_2D;
    assert_eq!(param(&mut c, t, gl::TEXTURE_MIN_FILTER), [gl::NEAREST_MIPMAP_LINEAR as f32]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_WRAP_R), [gl::REPEAT as f32]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_MAX_LEVEL), [1000.0]);
    let tp = |p, v: i32| Cmd::TexParameter(t, p, P4::I([v, 0, 0, 0]), false);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_MIN_FILTER, gl::LINEAR as i32)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_MAG_FILTER, gl::LINEAR_MIPMAP_LINEAR as i32)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_WRAP_S, gl::MIRRORED_REPEAT as i32)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_WRAP_T, gl::NEAREST as i32)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_BASE_LEVEL, -1)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_MAX_LEVEL, -1)]), gl::INVALID_VALUE);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_BASE_LEVEL, 2)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_BORDER_COLOR, 1)]), gl::INVALID_ENUM, "scalar form");
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_COMPARE_FUNC, gl::GEQUAL as i32)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_COMPARE_MODE, gl::COMPARE_R_TO_TEXTURE as i32)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[tp(gl::DEPTH_TEXTURE_MODE, gl::RGB as i32)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[tp(gl::TEXTURE_PRIORITY, 3)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_CUBE_MAP_POSITIVE_X, gl::TEXTURE_MIN_FILTER, P4::I([gl::LINEAR as i32; 4]), false)]), gl::INVALID_ENUM);
    assert_eq!(run(&mut c, &[Cmd::TexParameter(t, gl::TEXTURE_BORDER_COLOR, P4::F([2.0, 0.5, -1.0, 0.25]), true)]), gl::NO_ERROR);
    assert_eq!(run(&mut c, &[Cmd::TexParameter(t, gl::TEXTURE_MIN_LOD, P4::F([-2.5, 0.0, 0.0, 0.0]), false)]), gl::NO_ERROR);
    assert_eq!(param(&mut c, t, gl::TEXTURE_MIN_FILTER), [gl::LINEAR as f32]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_WRAP_S), [gl::MIRRORED_REPEAT as f32]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_BASE_LEVEL), [2.0]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_BORDER_COLOR), [1.0, 0.5, 0.0, 0.25], "clamped");
    assert_eq!(param(&mut c, t, gl::TEXTURE_PRIORITY), [1.0], "clamped");
    assert_eq!(param(&mut c, t, gl::TEXTURE_MIN_LOD), [-2.5]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_COMPARE_FUNC), [gl::GEQUAL as f32]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_RESIDENT), [1.0]);
    assert!(c.get_tex_parameter(gl::PROXY_TEXTURE_2D, gl::TEXTURE_MIN_FILTER).is_none());
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Parameters belong to the object: another binding sees defaults.
    run(&mut c, &[Cmd::BindTexture(t, 5)]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_MIN_FILTER), [gl::NEAREST_MIPMAP_LINEAR as f32]);
    run(&mut c, &[Cmd::BindTexture(t, 0)]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_MIN_FILTER), [gl::LINEAR as f32]);
    // Priority through glPrioritizeTextures (clamped); GetTexParameteriv maps [0,1] (as Mesa).
    run(&mut c, &[Cmd::PrioritizeTextures(vec![(5, 0.5), (99, 0.1)])]);
    run(&mut c, &[Cmd::BindTexture(t, 5)]);
    assert_eq!(param(&mut c, t, gl::TEXTURE_PRIORITY), [0.5]);
    assert!(c.are_textures_resident(1, &[5]));
    assert!(!c.are_textures_resident(1, &[99]));
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
}

/// Every format/type class round-trips through GetTexImage (values chosen so rounding is
/// exact: 8-bit values at 8 bits, 0 and full scale for the other widths).
#[test]
fn round_trips() {
    let mut c = ctx(4, 4);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let px: Vec<u8> = vec![0, 51, 102, 255, 17, 34, 68, 136];
    assert_eq!(tex2d(&mut c, 2, 1, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &px), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 2), px);
    // BGRA in, RGBA out.
    assert_eq!(tex2d(&mut c, 1, 1, gl::RGBA, gl::BGRA, gl::UNSIGNED_BYTE, &[1, 2, 3, 4]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 1), [3, 2, 1, 4]);
    // UNSIGNED_SHORT / UNSIGNED_INT / FLOAT back as the same type.
    for (ty, bytes) in [
        (gl::UNSIGNED_SHORT, [0u16, 65535, 257 * 51, 65535].iter().flat_map(|v| v.to_ne_bytes()).collect::<Vec<u8>>()),
        (gl::UNSIGNED_INT, [0u32, u32::MAX, 0x3333_3333, u32::MAX].iter().flat_map(|v| v.to_ne_bytes()).collect()),
        (gl::FLOAT, [0.0f32, 1.0, 0.2, 1.0].iter().flat_map(|v| v.to_ne_bytes()).collect()),
    ] {
        assert_eq!(tex2d(&mut c, 1, 1, gl::RGBA8, gl::RGBA, ty, &bytes), gl::NO_ERROR);
        let mut out = vec![0u8; bytes.len()];
        c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, ty, &mut out);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(out, bytes, "type {ty:#x}");
    }
    // Packed types.
    for (ty, f, v) in [
        (gl::UNSIGNED_SHORT_5_6_5, gl::RGB, 0xF81Fu32),
        (gl::UNSIGNED_SHORT_4_4_4_4, gl::RGBA, 0xF0A5),
        (gl::UNSIGNED_SHORT_1_5_5_5_REV, gl::BGRA, 0x83E0),
        (gl::UNSIGNED_INT_8_8_8_8_REV, gl::BGRA, 0x80FF_3300),
        (gl::UNSIGNED_INT_2_10_10_10_REV, gl::RGBA, 0xC00F_FC00),
        (gl::UNSIGNED_BYTE_3_3_2, gl::RGB, 0xE3),
    ] {
        let n = glemu::internals::texture::format::pix_type(ty).unwrap().size();
        let bytes = &v.to_ne_bytes()[..n];
        let bytes: Vec<u8> = if n == 2 { (v as u16).to_ne_bytes().to_vec() } else if n == 1 { vec![v as u8] } else { bytes.to_vec() };
        assert_eq!(tex2d(&mut c, 1, 1, gl::RGBA, f, ty, &bytes), gl::NO_ERROR);
        let mut out = vec![0u8; n];
        c.get_tex_image(gl::TEXTURE_2D, 0, f, ty, &mut out);
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(out, bytes, "type {ty:#x}");
    }
    // Base formats: LUMINANCE stored (L,L,L,1), read back as (L,0,0,1) and as L = R.
    assert_eq!(tex2d(&mut c, 1, 1, gl::LUMINANCE, gl::RGBA, gl::UNSIGNED_BYTE, &[90, 10, 20, 30]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 1), [90, 0, 0, 255]);
    let mut l = [0u8; 1];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, &mut l);
    assert_eq!(l, [90]);
    assert_eq!(tex2d(&mut c, 1, 1, gl::ALPHA, gl::RGBA, gl::UNSIGNED_BYTE, &[90, 10, 20, 30]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 1), [0, 0, 0, 30]);
    assert_eq!(tex2d(&mut c, 1, 1, gl::RGB, gl::LUMINANCE_ALPHA, gl::UNSIGNED_BYTE, &[70, 5]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 1), [70, 70, 70, 255]);
    // RGBA as LUMINANCE: L = R (§6.1.4), not R + G + B.
    assert_eq!(tex2d(&mut c, 1, 1, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &[200, 100, 50, 25]), gl::NO_ERROR);
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::LUMINANCE, gl::UNSIGNED_BYTE, &mut l);
    assert_eq!(l, [200]);
    // Too-short destination.
    let mut short = [0u8; 3];
    c.get_tex_image(gl::TEXTURE_2D, 0, gl::RGBA, gl::UNSIGNED_BYTE, &mut short);
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
}

#[test]
fn unpack_state() {
    let mut c = ctx(4, 4);
    // 3×2 RGB ubyte: rows of 9 bytes, padded by the alignment.
    let img = |align: usize| -> Vec<u8> {
        let stride = 9usize.div_ceil(align) * align;
        let mut d = vec![0xAAu8; stride + 9];
        for j in 0..2 {
            for i in 0..9 {
                d[j * stride + i] = (j * 9 + i) as u8;
            }
        }
        d
    };
    let want: Vec<u8> = (0..2).flat_map(|j| (0..3).flat_map(move |i| [(j * 9 + 3 * i) as u8, (j * 9 + 3 * i + 1) as u8, (j * 9 + 3 * i + 2) as u8, 255])).collect();
    for a in [1, 2, 4, 8] {
        c.pixel_store(gl::UNPACK_ALIGNMENT, a as f32);
        assert_eq!(tex2d(&mut c, 3, 2, gl::RGBA, gl::RGB, gl::UNSIGNED_BYTE, &img(a)), gl::NO_ERROR, "alignment {a}");
        assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 6), want, "alignment {a}");
    }
    // Row length 4 pixels, skip 1 row and 1 pixel, alignment 1: pixel (i, j) at
    // (1 + j)·4 + 1 + i.
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.pixel_store(gl::UNPACK_ROW_LENGTH, 4.0);
    c.pixel_store(gl::UNPACK_SKIP_ROWS, 1.0);
    c.pixel_store(gl::UNPACK_SKIP_PIXELS, 1.0);
    let d: Vec<u8> = (0..12u8).collect();
    assert_eq!(tex2d(&mut c, 2, 2, gl::ALPHA, gl::ALPHA, gl::UNSIGNED_BYTE, &d), gl::NO_ERROR);
    let got: Vec<u8> = read_rgba(&mut c, gl::TEXTURE_2D, 0, 4).chunks(4).map(|p| p[3]).collect();
    assert_eq!(got, [5, 6, 9, 10]);
    assert_eq!(tex2d(&mut c, 2, 2, gl::ALPHA, gl::ALPHA, gl::UNSIGNED_BYTE, &d[..10]), gl::INVALID_OPERATION, "needs 11 bytes");
    // Swap bytes on 16-bit data.
    c.pixel_store(gl::UNPACK_ROW_LENGTH, 0.0);
    c.pixel_store(gl::UNPACK_SKIP_ROWS, 0.0);
    c.pixel_store(gl::UNPACK_SKIP_PIXELS, 0.0);
    c.pixel_store(gl::UNPACK_SWAP_BYTES, 1.0);
    let d = [0xFFu8, 0x00];
    let native = u16::from_ne_bytes(d);
    let swapped = native.swap_bytes();
    assert_eq!(tex2d(&mut c, 1, 1, gl::ALPHA, gl::ALPHA, gl::UNSIGNED_SHORT, &d), gl::NO_ERROR);
    c.pixel_store(gl::UNPACK_SWAP_BYTES, 0.0);
    let a = read_rgba(&mut c, gl::TEXTURE_2D, 0, 1)[3];
    assert_eq!(a, ((swapped as f64 / 65535.0) * 255.0).round() as u8);
    assert_ne!(a, ((native as f64 / 65535.0) * 255.0).round() as u8, "the swap mattered");
}

#[test]
fn sub_image_and_copy() {
    let mut c = ctx(4, 4);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[1, 2, 3, 4]));
    assert_eq!(c.get_error(), gl::INVALID_OPERATION, "level never specified");
    assert_eq!(tex2d(&mut c, 3, 2, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &[0; 24]), gl::NO_ERROR);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 1, 1, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, Some(&[10, 20, 30, 40, 50, 60]));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let got = read_rgba(&mut c, gl::TEXTURE_2D, 0, 6);
    assert_eq!(&got[16..24], &[10, 20, 30, 255, 40, 50, 60, 255]);
    assert_eq!(&got[..16], &[0; 16]);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 2, 0, 2, 1, gl::RGB, gl::UNSIGNED_BYTE, Some(&[0; 6]));
    assert_eq!(c.get_error(), gl::INVALID_VALUE);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, -1, 0, 1, 1, gl::RGB, gl::UNSIGNED_BYTE, Some(&[0; 3]));
    assert_eq!(c.get_error(), gl::INVALID_VALUE, "no border");
    c.tex_sub_image(2, gl::PROXY_TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGB, gl::UNSIGNED_BYTE, Some(&[0; 3]));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    // Copy: clear to a colour, copy a rectangle partly outside the framebuffer.
    run(&mut c, &[Cmd::ClearColor([1.0, 0.0, 0.2, 1.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    let copy = CopyTex { dims: 2, sub: false, target: gl::TEXTURE_2D, level: 0, internal_format: gl::RGB as i32, border: 0, xoffset: 0, yoffset: 0, x: 3, y: 2, width: 2, height: 1 };
    assert_eq!(run(&mut c, &[Cmd::CopyTex(copy)]), gl::NO_ERROR);
    assert_eq!(int(&mut c, gl::TEXTURE_2D, 0, gl::TEXTURE_INTERNAL_FORMAT), gl::RGB as i32);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 2), [255, 0, 51, 255, 0, 0, 0, 255], "outside reads 0, RGB keeps A = 1");
    assert_eq!(run(&mut c, &[Cmd::CopyTex(CopyTex { internal_format: 3, ..copy })]), gl::INVALID_ENUM, "1..4 refused (as Mesa)");
    let sub = CopyTex { sub: true, xoffset: 1, x: 0, y: 0, width: 1, ..copy };
    run(&mut c, &[Cmd::ClearColor([0.0, 1.0, 0.0, 0.0]), Cmd::Clear(gl::COLOR_BUFFER_BIT)]);
    assert_eq!(run(&mut c, &[Cmd::CopyTex(sub)]), gl::NO_ERROR);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 2), [255, 0, 51, 255, 0, 255, 0, 255]);
    assert_eq!(run(&mut c, &[Cmd::CopyTex(CopyTex { xoffset: 2, ..sub })]), gl::INVALID_VALUE);
}

#[test]
fn completeness_and_mipmaps() {
    let mut c = ctx(4, 4);
    let complete = |c: &Context| c.bound_texture(0, Target::T2D).unwrap().is_complete();
    assert!(!complete(&c));
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 4, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert!(!complete(&c), "default min filter needs mipmaps");
    c.tex_image(2, gl::TEXTURE_2D, 1, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    c.tex_image(2, gl::TEXTURE_2D, 2, gl::RGB as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert!(!complete(&c), "level 2 has another internal format");
    c.tex_image(2, gl::TEXTURE_2D, 2, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    assert!(complete(&c));
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAX_LEVEL, P4::I([1, 0, 0, 0]), false)]);
    assert_eq!(c.bound_texture(0, Target::T2D).unwrap().sampled_levels().unwrap()[0].len(), 2);
    // GENERATE_MIPMAP: a base level change rebuilds the chain.
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, 9), Cmd::TexParameter(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, P4::I([1, 0, 0, 0]), false)]);
    let px: Vec<u8> = [[0u8, 0, 0, 0], [255, 255, 255, 255], [255, 255, 255, 255], [0, 0, 0, 0]].concat();
    assert_eq!(tex2d(&mut c, 2, 2, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &px), gl::NO_ERROR);
    assert!(complete(&c));
    assert_eq!(int(&mut c, gl::TEXTURE_2D, 1, gl::TEXTURE_WIDTH), 1);
    // llvmpipe's rounding: (0+255+1)>>1 = 128 per row, then 128.
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 1, 1), [128; 4]);
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[255, 255, 255, 255]));
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 1, 1), [192; 4]);
    // Cube: six square faces needed.
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_CUBE_MAP, 3), Cmd::TexParameter(gl::TEXTURE_CUBE_MAP, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32; 4]), false)]);
    for f in 0..6 {
        assert!(!c.bound_texture(0, Target::Cube).unwrap().is_complete());
        c.tex_image(2, gl::TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl::RGBA as i32, 2, 2, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    }
    assert!(c.bound_texture(0, Target::Cube).unwrap().is_complete());
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn display_list_and_attrib() {
    let mut c = ctx(4, 4);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    c.new_list(1, gl::COMPILE);
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA as i32, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[9, 8, 7, 6]));
    // Proxies are executed at once, not compiled.
    c.tex_image(2, gl::PROXY_TEXTURE_2D, 0, gl::RGBA as i32, 16, 16, 0, gl::RGBA, gl::UNSIGNED_BYTE, None);
    c.tex_image(2, gl::TEXTURE_2D, 0, 5, 1, 1, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[0; 4]));
    c.end_list();
    assert_eq!(c.get_error(), gl::NO_ERROR, "errors are raised when the list runs");
    assert_eq!(int(&mut c, gl::TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 0, "compiled, not executed");
    assert_eq!(int(&mut c, gl::PROXY_TEXTURE_2D, 0, gl::TEXTURE_WIDTH), 16);
    assert_eq!(run(&mut c, &[Cmd::CallList(1)]), gl::INVALID_VALUE);
    assert_eq!(read_rgba(&mut c, gl::TEXTURE_2D, 0, 1), [9, 8, 7, 6]);
    // PushAttrib(TEXTURE_BIT) restores bindings and the bound objects' parameters.
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, 4), Cmd::PushAttrib(gl::TEXTURE_BIT)]);
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_WRAP_S, P4::I([gl::CLAMP as i32; 4]), false), Cmd::BindTexture(gl::TEXTURE_2D, 6)]);
    assert_eq!(run(&mut c, &[Cmd::PopAttrib]), gl::NO_ERROR);
    assert_eq!(c.get(gl::TEXTURE_BINDING_2D).unwrap().to_ints().next(), Some(4));
    assert_eq!(param(&mut c, gl::TEXTURE_2D, gl::TEXTURE_WRAP_S), [gl::REPEAT as f32]);
}

/// A 2×2 NEAREST texture on a quad covering an 8×8 buffer: each quarter shows one texel.
fn textured_quad(c: &mut Context) {
    run(
        c,
        &[
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32; 4]), false),
            Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, P4::I([gl::NEAREST as i32; 4]), false),
            Cmd::Enable(gl::TEXTURE_2D),
            Cmd::LoadIdentity,
            Cmd::Ortho([0.0, 8.0, 0.0, 8.0, -1.0, 1.0]),
            Cmd::Begin(gl::QUADS),
            Cmd::TexCoord(gl::TEXTURE0, [0.0, 0.0, 0.0, 1.0]),
            Cmd::Vertex([0.0, 0.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [1.0, 0.0, 0.0, 1.0]),
            Cmd::Vertex([8.0, 0.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [1.0, 1.0, 0.0, 1.0]),
            Cmd::Vertex([8.0, 8.0, 0.0, 1.0]),
            Cmd::TexCoord(gl::TEXTURE0, [0.0, 1.0, 0.0, 1.0]),
            Cmd::Vertex([0.0, 8.0, 0.0, 1.0]),
            Cmd::End,
        ],
    );
}

#[test]
fn images_reach_the_fragments_and_queued_draws_keep_theirs() {
    let mut c = ctx(8, 8);
    c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
    let px: Vec<u8> = [[255u8, 0, 0, 255], [0, 255, 0, 255], [0, 0, 255, 255], [255, 255, 255, 255]].concat();
    assert_eq!(tex2d(&mut c, 2, 2, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &px), gl::NO_ERROR);
    textured_quad(&mut c);
    // Replace texel (0, 0) before the framebuffer is read: the draw already issued keeps
    // the image it was issued with (TexSubImage copies a level a queued draw holds).
    c.tex_sub_image(2, gl::TEXTURE_2D, 0, 0, 0, 1, 1, gl::RGBA, gl::UNSIGNED_BYTE, Some(&[9, 9, 9, 255]));
    assert_eq!(c.get_error(), gl::NO_ERROR);
    let fb = c.framebuffer();
    assert_eq!(fb.pixel(1, 1), Some([255, 0, 0, 255]));
    assert_eq!(fb.pixel(6, 1), Some([0, 255, 0, 255]));
    assert_eq!(fb.pixel(1, 6), Some([0, 0, 255, 255]));
    assert_eq!(fb.pixel(6, 6), Some([255, 255, 255, 255]));
    textured_quad(&mut c);
    assert_eq!(c.framebuffer().pixel(1, 1), Some([9, 9, 9, 255]), "the next draw sees the new texel");
    // An incomplete texture (mipmap filter, one level) disables texturing: the quad takes
    // the current colour (white).
    run(&mut c, &[Cmd::BindTexture(gl::TEXTURE_2D, 3)]);
    assert_eq!(tex2d(&mut c, 2, 2, gl::RGBA, gl::RGBA, gl::UNSIGNED_BYTE, &px), gl::NO_ERROR);
    textured_quad(&mut c);
    run(&mut c, &[Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, P4::I([gl::LINEAR_MIPMAP_LINEAR as i32; 4]), false)]);
    run(&mut c, &[Cmd::Begin(gl::QUADS), Cmd::Vertex([0.0, 0.0, 0.0, 1.0]), Cmd::Vertex([8.0, 0.0, 0.0, 1.0]), Cmd::Vertex([8.0, 8.0, 0.0, 1.0]), Cmd::Vertex([0.0, 8.0, 0.0, 1.0]), Cmd::End]);
    assert_eq!(c.framebuffer().pixel(1, 1), Some([255, 255, 255, 255]));
}
