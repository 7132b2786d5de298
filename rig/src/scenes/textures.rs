//! Texture scenes: 2D filtering, wrap modes, base formats × environment modes, combine and
//! multitexture, and 1D texgen stripes (texgen.c style).
//!
//! Textures are made once per context (a fixed object name per texture; `glIsTexture` tells
//! whether it exists), so a benchmark frame times drawing, not uploads. Texel patterns and
//! coordinates avoid exact texel-edge ties (NEAREST) and pixel-centre ties, as the other scenes do.

use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, types::GLenum, Gl};

/// Base of the object names the texture scenes use (far from anything a program allocates).
pub const NAME_BASE: u32 = 7000;

/// Puts every texture unit back to its defaults (disabled, no texgen, MODULATE, identity
/// texture matrix) and selects unit 0.
pub fn reset_units(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for u in (0..4).rev() {
            g.ActiveTexture(gl::TEXTURE0 + u);
            for cap in [gl::TEXTURE_1D, gl::TEXTURE_2D, gl::TEXTURE_CUBE_MAP, gl::TEXTURE_GEN_S, gl::TEXTURE_GEN_T, gl::TEXTURE_GEN_R, gl::TEXTURE_GEN_Q] {
                g.Disable(cap);
            }
            g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
            g.MatrixMode(gl::TEXTURE);
            g.LoadIdentity();
        }
        g.MatrixMode(gl::MODELVIEW);
    }
}

/// Binds texture `name` to `target`; runs `make` (uploads) only the first time.
pub fn texture(g: &Gl, target: GLenum, name: u32, make: impl FnOnce(&Gl)) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        let fresh = g.IsTexture(name) == gl::FALSE;
        g.BindTexture(target, name);
        if fresh {
            make(g);
        }
    }
}

/// `w` × `h` RGBA8 texels from `f(i, j)` (i along s, j along t).
pub fn pixels(w: usize, h: usize, f: impl Fn(usize, usize) -> [u8; 4]) -> Vec<u8> {
    let mut v = Vec::with_capacity(w * h * 4);
    for j in 0..h {
        for i in 0..w {
            v.extend_from_slice(&f(i, j));
        }
    }
    v
}

pub fn image_2d(g: &Gl, target: GLenum, level: i32, internal: GLenum, w: usize, h: usize, format: GLenum, data: &[u8]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.PixelStorei(gl::UNPACK_ALIGNMENT, 1);
        g.TexImage2D(target, level, internal as i32, w as i32, h as i32, 0, format, gl::UNSIGNED_BYTE, data.as_ptr().cast());
    }
}

pub fn filters(g: &Gl, target: GLenum, min: GLenum, mag: GLenum) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.TexParameteri(target, gl::TEXTURE_MIN_FILTER, min as i32);
        g.TexParameteri(target, gl::TEXTURE_MAG_FILTER, mag as i32);
    }
}

pub(super) fn wrap(g: &Gl, target: GLenum, s: GLenum, t: GLenum) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.TexParameteri(target, gl::TEXTURE_WRAP_S, s as i32);
        g.TexParameteri(target, gl::TEXTURE_WRAP_T, t as i32);
    }
}

/// A coloured checker with a smooth gradient across it: 8 × 8 cells of `size / 8` texels.
pub fn checker(size: usize) -> Vec<u8> {
    pixels(size, size, |i, j| {
        let cell = ((i * 8 / size) + (j * 8 / size)) % 2 == 0;
        let (u, v) = ((i * 255 / (size - 1)) as u8, (j * 255 / (size - 1)) as u8);
        if cell {
            [255, u, v, 255]
        } else {
            [v / 3, 40 + u / 2, 200, 160]
        }
    })
}

/// A textured quad in the xy plane from (x0, y0) to (x1, y1) with texture coordinates (s0, t0)
/// to (s1, t1) and vertex colours from `c0` (lower left) to `c1` (upper right).
#[allow(clippy::too_many_arguments)]
pub(super) fn quad(g: &Gl, p0: [f32; 2], p1: [f32; 2], t0: [f32; 2], t1: [f32; 2], c0: [f32; 4], c1: [f32; 4]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Begin(gl::QUADS);
        g.Color4fv(c0.as_ptr());
        g.TexCoord2f(t0[0], t0[1]);
        g.Vertex2f(p0[0], p0[1]);
        g.TexCoord2f(t1[0], t0[1]);
        g.Vertex2f(p1[0], p0[1]);
        g.Color4fv(c1.as_ptr());
        g.TexCoord2f(t1[0], t1[1]);
        g.Vertex2f(p1[0], p1[1]);
        g.TexCoord2f(t0[0], t1[1]);
        g.Vertex2f(p0[0], p1[1]);
        g.End();
    }
}

/// One unit per pixel: window coordinates (0, 0)–(w, h), identity modelview.
pub(super) fn pixel_ortho(g: &Gl, w: i32, h: i32) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(0.0, w as f64, 0.0, h as f64, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
    }
}

/// The 64² checker and its six smaller levels into the bound TEXTURE_2D, each level tinted
/// (white, red, green, blue, yellow, magenta, cyan): the tint shows which level λ picks.
pub(super) fn tinted_mipmaps(g: &Gl) {
    let tints = [[255, 255, 255], [255, 80, 80], [80, 255, 80], [80, 80, 255], [255, 255, 80], [255, 80, 255], [80, 255, 255]];
    let base = checker(64);
    for (level, tint) in tints.iter().enumerate() {
        let size = 64 >> level;
        let data = pixels(size, size, |i, j| {
            let t = &base[((j << level) * 64 + (i << level)) * 4..][..4];
            [(t[0] as u32 * tint[0] / 255) as u8, (t[1] as u32 * tint[1] / 255) as u8, (t[2] as u32 * tint[2] / 255) as u8, 255]
        });
        image_2d(g, gl::TEXTURE_2D, level as i32, gl::RGBA, size, size, gl::RGBA, &data);
    }
}

/// `tex_filters`: a receding checker floor with trilinear mipmaps whose levels are distinct
/// colours (the classic mipmap.c test of λ), and a strip of magnified quads with every wrap
/// mode under NEAREST and LINEAR.
pub fn tex_filters(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        // The mipmapped floor: 64² base, each level tinted (the tint shows which level λ picks).
        texture(g, gl::TEXTURE_2D, NAME_BASE, |g| {
            tinted_mipmaps(g);
            filters(g, gl::TEXTURE_2D, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR);
        });
        perspective(g, 60.0, w as f64 / h as f64, 0.5, 40.0);
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.Translatef(0.013, -1.0, -2.0);
        g.Rotatef(-72.0, 1.0, 0.0, 0.0);
        g.Rotatef(17.0, 0.0, 0.0, 1.0);
        quad(g, [-6.0, -1.0], [6.0, 30.0], [0.03, 0.02], [6.03, 15.52], [1.0; 4], [1.0; 4]);

        // The wrap strip along the top: coordinates from −1.3 to 2.3 over 6×6 texels.
        texture(g, gl::TEXTURE_2D, NAME_BASE + 1, |g| {
            let data = pixels(6, 6, |i, j| [(40 * i + 30) as u8, (40 * j + 30) as u8, if (i + j) % 2 == 0 { 230 } else { 20 }, 255]);
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGB, 6, 6, gl::RGBA, &data);
            g.TexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, [0.9f32, 0.5, 0.1, 1.0].as_ptr());
        });
        pixel_ortho(g, w, h);
        let modes = [gl::REPEAT, gl::MIRRORED_REPEAT, gl::CLAMP_TO_EDGE, gl::CLAMP_TO_BORDER, gl::CLAMP];
        let cw = w as f32 / modes.len() as f32;
        let ch = h as f32 * 0.19;
        for (k, &m) in modes.iter().enumerate() {
            for (row, filt) in [gl::NEAREST, gl::LINEAR].into_iter().enumerate() {
                filters(g, gl::TEXTURE_2D, filt, filt);
                wrap(g, gl::TEXTURE_2D, m, m);
                let x0 = k as f32 * cw + 1.37;
                let y0 = h as f32 - (row as f32 + 1.0) * (ch + 2.0) - 0.61;
                quad(g, [x0, y0], [x0 + cw - 3.0, y0 + ch], [-1.3, -1.17], [2.3, 2.21], [1.0; 4], [1.0; 4]);
            }
        }
    }
    reset_units(g);
}

/// `tex_env_formats`: every classic environment mode (rows: REPLACE, MODULATE, DECAL, BLEND,
/// ADD) on every base format (columns: ALPHA, LUMINANCE, LUMINANCE_ALPHA, INTENSITY, RGB,
/// RGBA), over vertex-colour gradients, blended so alpha is visible.
pub fn tex_env_formats(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.3, 0.3, 0.35, 1.0]);
    reset_units(g);
    let formats: [(GLenum, GLenum); 6] = [
        (gl::ALPHA, gl::ALPHA),
        (gl::LUMINANCE, gl::LUMINANCE),
        (gl::LUMINANCE_ALPHA, gl::LUMINANCE_ALPHA),
        (gl::INTENSITY, gl::LUMINANCE),
        (gl::RGB, gl::RGB),
        (gl::RGBA, gl::RGBA),
    ];
    let envs = [gl::REPLACE, gl::MODULATE, gl::DECAL, gl::BLEND, gl::ADD];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        pixel_ortho(g, w, h);
        g.Enable(gl::BLEND);
        g.BlendFunc(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, [0.2f32, 0.9, 0.4, 0.7].as_ptr());
        let cw = w as f32 / formats.len() as f32;
        let ch = h as f32 / envs.len() as f32;
        for (fi, &(internal, format)) in formats.iter().enumerate() {
            texture(g, gl::TEXTURE_2D, NAME_BASE + 10 + fi as u32, |g| {
                let comps = match format {
                    gl::ALPHA | gl::LUMINANCE => 1,
                    gl::LUMINANCE_ALPHA => 2,
                    gl::RGB => 3,
                    _ => 4,
                };
                let mut data = Vec::new();
                for j in 0..16usize {
                    for i in 0..16usize {
                        let v = [(i * 16 + 8) as u8, (j * 16 + 8) as u8, ((i ^ j) * 16 + 8) as u8, (255 - (i + j) * 7) as u8];
                        let pick: &[u8] = match comps {
                            1 => &v[0..1],
                            2 => &[v[0], v[3]],
                            3 => &v[0..3],
                            _ => &v,
                        };
                        data.extend_from_slice(pick);
                    }
                }
                image_2d(g, gl::TEXTURE_2D, 0, internal, 16, 16, format, &data);
                filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
            });
            for (ei, &env) in envs.iter().enumerate() {
                g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, env as i32);
                let x0 = fi as f32 * cw + 2.31;
                let y0 = ei as f32 * ch + 2.17;
                quad(g, [x0, y0], [x0 + cw - 4.0, y0 + ch - 4.0], [0.01, 0.02], [0.99, 0.97], [0.9, 0.2, 0.1, 0.9], [0.1, 0.5, 0.95, 0.6]);
            }
        }
    }
    reset_units(g);
}

/// `tex_combine`: two units — a base texture MODULATEd by the lit colour on unit 0, and on unit 1
/// a second texture through COMBINE (INTERPOLATE, ADD_SIGNED, SUBTRACT, DOT3_RGB, with the
/// crossbar, constant and primary-colour sources and inverted operands), one sphere per combiner.
pub fn tex_combine(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.05, 0.05, 0.05, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        light(g, gl::LIGHT0, gl::POSITION, [1.0, 2.0, 4.0, 0.0]);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        Material::new([0.2, 0.2, 0.2, 1.0], [0.9, 0.9, 0.9, 1.0], [0.0, 0.0, 0.0, 1.0], 1.0).apply(g, gl::FRONT);
        // Unit 0: checker, object-linear texgen (the meshes have no texture coordinates).
        g.ActiveTexture(gl::TEXTURE0);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 20, |g| {
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 32, 32, gl::RGBA, &checker(32));
            filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        });
        g.Enable(gl::TEXTURE_2D);
        object_linear(g, [0.61, 0.0, 0.13, 0.5], [0.0, 0.57, 0.21, 0.5]);
        // Unit 1: stripes.
        g.ActiveTexture(gl::TEXTURE1);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 21, |g| {
            let data = pixels(16, 16, |i, j| [(i * 17) as u8, 255 - (j * 15) as u8, if i % 4 < 2 { 240 } else { 30 }, (j * 16 + 10) as u8]);
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 16, 16, gl::RGBA, &data);
            filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        });
        g.Enable(gl::TEXTURE_2D);
        object_linear(g, [0.0, 0.43, -0.31, 0.5], [0.37, 0.0, 0.29, 0.5]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::COMBINE as i32);
        g.TexEnvfv(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR, [0.8f32, 0.3, 0.6, 0.5].as_ptr());
        type Setup = (GLenum, [GLenum; 3], [GLenum; 3], GLenum, f32);
        let setups: [Setup; 4] = [
            (gl::INTERPOLATE, [gl::TEXTURE, gl::PREVIOUS, gl::TEXTURE0], [gl::SRC_COLOR, gl::SRC_COLOR, gl::ONE_MINUS_SRC_ALPHA], gl::MODULATE, 1.0),
            (gl::ADD_SIGNED, [gl::PREVIOUS, gl::TEXTURE, gl::CONSTANT], [gl::SRC_COLOR, gl::ONE_MINUS_SRC_COLOR, gl::SRC_ALPHA], gl::ADD, 2.0),
            (gl::SUBTRACT, [gl::PRIMARY_COLOR, gl::TEXTURE, gl::CONSTANT], [gl::SRC_COLOR, gl::SRC_ALPHA, gl::SRC_ALPHA], gl::REPLACE, 4.0),
            (gl::DOT3_RGB, [gl::TEXTURE, gl::CONSTANT, gl::CONSTANT], [gl::SRC_COLOR, gl::SRC_COLOR, gl::SRC_COLOR], gl::INTERPOLATE, 1.0),
        ];
        for (k, &(op, src, operand, alpha_op, scale)) in setups.iter().enumerate() {
            g.TexEnvi(gl::TEXTURE_ENV, gl::COMBINE_RGB, op as i32);
            g.TexEnvi(gl::TEXTURE_ENV, gl::COMBINE_ALPHA, alpha_op as i32);
            for a in 0..3 {
                g.TexEnvi(gl::TEXTURE_ENV, gl::SOURCE0_RGB + a, src[a as usize] as i32);
                g.TexEnvi(gl::TEXTURE_ENV, gl::OPERAND0_RGB + a, operand[a as usize] as i32);
                g.TexEnvi(gl::TEXTURE_ENV, gl::SOURCE0_ALPHA + a, src[a as usize] as i32);
                g.TexEnvi(gl::TEXTURE_ENV, gl::OPERAND0_ALPHA + a, gl::SRC_ALPHA as i32);
            }
            g.TexEnvf(gl::TEXTURE_ENV, gl::RGB_SCALE, scale);
            g.TexEnvf(gl::TEXTURE_ENV, gl::ALPHA_SCALE, if k == 1 { 2.0 } else { 1.0 });
            g.PushMatrix();
            g.Translatef(-1.65 + 1.1 * k as f32 + 0.013, 0.017 + if k % 2 == 0 { 0.4 } else { -0.4 }, -6.0);
            g.Rotatef(20.0 + 15.0 * k as f32, 0.3, 1.0, 0.1);
            g.Scalef(0.55, 0.55, 0.55);
            m.fine_sphere.draw_arrays(g);
            g.PopMatrix();
        }
        g.TexEnvf(gl::TEXTURE_ENV, gl::RGB_SCALE, 1.0);
        g.TexEnvf(gl::TEXTURE_ENV, gl::ALPHA_SCALE, 1.0);
    }
    reset_units(g);
}

/// OBJECT_LINEAR texgen on S and T of the active unit with the given planes.
pub fn object_linear(g: &Gl, s: [f32; 4], t: [f32; 4]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.TexGeni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.TexGeni(gl::T, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.TexGenfv(gl::S, gl::OBJECT_PLANE, s.as_ptr());
        g.TexGenfv(gl::T, gl::OBJECT_PLANE, t.as_ptr());
        g.Enable(gl::TEXTURE_GEN_S);
        g.Enable(gl::TEXTURE_GEN_T);
    }
}

/// `texgen_stripes`: texgen.c's four variants — OBJECT_LINEAR and EYE_LINEAR, each with the
/// plane s = x and the slanted plane s = x + y + z — a 1D stripe texture on lit tori, the
/// objects rotated so object- and eye-linear stripes differ.
pub fn texgen_stripes(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 40.0, w as f64 / h as f64, 1.0, 30.0);
        light(g, gl::LIGHT0, gl::POSITION, [0.5, 1.0, 2.0, 0.0]);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        Material::new([0.2, 0.2, 0.2, 1.0], [0.9, 0.9, 0.9, 1.0], [0.6, 0.6, 0.6, 1.0], 30.0).apply(g, gl::FRONT);
        texture(g, gl::TEXTURE_1D, NAME_BASE + 30, |g| {
            // texgen.c's stripe: 32 texels, red with a green band.
            let mut data = Vec::new();
            for i in 0..32u32 {
                data.extend_from_slice(&if i < 6 { [255u8, 60, 0, 255] } else if i < 10 { [40, 255, 90, 255] } else { [230, 200, 200, 255] });
            }
            g.PixelStorei(gl::UNPACK_ALIGNMENT, 1);
            g.TexImage1D(gl::TEXTURE_1D, 0, gl::RGBA as i32, 32, 0, gl::RGBA, gl::UNSIGNED_BYTE, data.as_ptr().cast());
            filters(g, gl::TEXTURE_1D, gl::LINEAR, gl::LINEAR);
            g.TexParameteri(gl::TEXTURE_1D, gl::TEXTURE_WRAP_S, gl::REPEAT as i32);
        });
        g.Enable(gl::TEXTURE_1D);
        g.Enable(gl::TEXTURE_GEN_S);
        let planes = [[1.47f32, 0.0, 0.0, 0.0], [0.93, 0.93, 0.93, 0.0]];
        for (k, (mode, plane)) in [(gl::OBJECT_LINEAR, 0), (gl::OBJECT_LINEAR, 1), (gl::EYE_LINEAR, 0), (gl::EYE_LINEAR, 1)].into_iter().enumerate() {
            let p = planes[plane];
            g.TexGeni(gl::S, gl::TEXTURE_GEN_MODE, mode as i32);
            if mode == gl::OBJECT_LINEAR {
                g.TexGenfv(gl::S, gl::OBJECT_PLANE, p.as_ptr());
            } else {
                // Captured under the identity modelview: the stripes stay fixed in eye space.
                g.TexGenfv(gl::S, gl::EYE_PLANE, p.as_ptr());
            }
            g.PushMatrix();
            g.Translatef(if k % 2 == 0 { -1.1 } else { 1.1 } + 0.013, if k < 2 { 0.9 } else { -0.9 } + 0.021, -7.0);
            g.Rotatef(35.0 + 20.0 * k as f32, 1.0, 0.6, 0.2);
            m.fine_torus.draw_arrays(g);
            g.PopMatrix();
        }
    }
    reset_units(g);
}
