//! `npot_textures`: non-power-of-two textures (GL 2.0 §3.8.1, ARB_texture_non_power_of_two)
//! minified and magnified through every way their levels come to be:
//! - a 37 × 19 image with an explicit chain (18 × 9, 9 × 4, …, 1 × 1: sizes floor),
//!   LINEAR_MIPMAP_LINEAR, REPEAT along s and MIRRORED_REPEAT along t;
//! - a 23 × 13 image with GENERATE_MIPMAP, LINEAR_MIPMAP_NEAREST;
//! - a 41 × 7 image through glGenerateMipmap, LINEAR_MIPMAP_LINEAR;
//! - a 5 × 3 RGB image magnified NEAREST, CLAMP_TO_EDGE along s, REPEAT along t;
//! - a 5 × 5 cube map through glGenerateMipmap, LINEAR_MIPMAP_LINEAR, CLAMP_TO_EDGE
//!   (llvmpipe clamps cube maps whatever the wrap mode: tests/README.md).
//! Each 2D image is drawn at three scales so λ crosses several levels. Coordinates avoid
//! texel-edge ties (NEAREST) and pixel-centre ties.

use super::begin_frame;
use super::textures::{filters, image_2d, pixel_ortho, pixels, quad, reset_units, texture, wrap, NAME_BASE};
use crate::gl::{self, Gl};

/// Texel (x, y) of image `seed`: distinct along both axes, not a smooth ramp.
fn texels(w: usize, h: usize, seed: usize) -> Vec<u8> {
    pixels(w, h, |x, y| [((x * 37 + seed * 11) & 255) as u8, ((y * 53 + seed * 29) & 255) as u8, (((x ^ y) * 17 + seed) & 255) as u8, 255])
}

/// The image drawn at three scales side by side from (x0, y0), `size` high. (The texture
/// coordinates are chosen off the texel grid: 1.4142 is one of them, not √2.)
#[allow(clippy::approx_constant)]
fn three_scales(g: &Gl, x0: f32, y0: f32, size: f32, scales: [f32; 3]) {
    let mut x = x0;
    for (k, s) in scales.into_iter().enumerate() {
        let d = size / (1 << k) as f32;
        quad(g, [x, y0], [x + 2.0 * d, y0 + d], [-0.3123 * s, -0.2071 * s], [1.7071 * s, 1.4142 * s], [1.0; 4], [1.0; 4]);
        x += 2.0 * d + 3.0;
    }
}

// The coordinates of `three_scales` again (1.4142 is not √2).
#[allow(clippy::approx_constant)]
pub fn npot_textures(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    reset_units(g);
    pixel_ortho(g, w, h);
    let (fw, fh) = (w as f32, h as f32);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 140, |g| {
            let (mut tw, mut th, mut level) = (37, 19, 0);
            loop {
                image_2d(g, gl::TEXTURE_2D, level, gl::RGBA8, tw, th, gl::RGBA, &texels(tw, th, level as usize));
                if tw == 1 && th == 1 {
                    break;
                }
                (tw, th, level) = ((tw / 2).max(1), (th / 2).max(1), level + 1);
            }
            filters(g, gl::TEXTURE_2D, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR);
            wrap(g, gl::TEXTURE_2D, gl::REPEAT, gl::MIRRORED_REPEAT);
        });
        three_scales(g, 2.1, 2.3, fh * 0.3, [1.0, 3.0, 5.0]);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 141, |g| {
            g.TexParameteri(gl::TEXTURE_2D, gl::GENERATE_MIPMAP, gl::TRUE as i32);
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA8, 23, 13, gl::RGBA, &texels(23, 13, 7));
            filters(g, gl::TEXTURE_2D, gl::LINEAR_MIPMAP_NEAREST, gl::LINEAR);
        });
        three_scales(g, 2.1, fh * 0.34, fh * 0.22, [2.0, 4.0, 6.0]);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 142, |g| {
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA8, 41, 7, gl::RGBA, &texels(41, 7, 3));
            g.GenerateMipmap(gl::TEXTURE_2D);
            filters(g, gl::TEXTURE_2D, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR);
        });
        three_scales(g, 2.1, fh * 0.6, fh * 0.12, [2.0, 5.0, 3.0]);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 143, |g| {
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGB8, 5, 3, gl::RGBA, &texels(5, 3, 9));
            filters(g, gl::TEXTURE_2D, gl::NEAREST, gl::NEAREST);
            wrap(g, gl::TEXTURE_2D, gl::CLAMP_TO_EDGE, gl::REPEAT);
        });
        quad(g, [2.1, fh * 0.76], [fw * 0.3, fh * 0.98], [-0.3123, -0.2071], [1.7071, 1.4142], [1.0; 4], [1.0; 4]);
        g.Disable(gl::TEXTURE_2D);
        texture(g, gl::TEXTURE_CUBE_MAP, NAME_BASE + 144, |g| {
            for f in 0..6 {
                image_2d(g, gl::TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, gl::RGBA8, 5, 5, gl::RGBA, &texels(5, 5, 13 * f as usize));
            }
            g.GenerateMipmap(gl::TEXTURE_CUBE_MAP);
            filters(g, gl::TEXTURE_CUBE_MAP, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR);
            wrap(g, gl::TEXTURE_CUBE_MAP, gl::CLAMP_TO_EDGE, gl::CLAMP_TO_EDGE);
        });
        g.Enable(gl::TEXTURE_CUBE_MAP);
        let (x0, y0, x1, y1) = (fw * 0.35, fh * 0.76, fw * 0.6, fh * 0.98);
        g.Begin(gl::QUADS);
        g.TexCoord3f(1.0, -0.7, -0.6);
        g.Vertex2f(x0, y0);
        g.TexCoord3f(0.4, 1.0, -0.8);
        g.Vertex2f(x1, y0);
        g.TexCoord3f(-0.5, 0.6, 1.0);
        g.Vertex2f(x1, y1);
        g.TexCoord3f(-1.0, -0.3, 0.2);
        g.Vertex2f(x0, y1);
        g.End();
        g.Disable(gl::TEXTURE_CUBE_MAP);
    }
    reset_units(g);
}
