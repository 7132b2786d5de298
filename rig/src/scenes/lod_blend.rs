//! GL 1.4's LOD bias and GL 2.0's separate blend equations, each beside the case without
//! them, for the comparison against Mesa:
//! - `lod_bias`: a receding checker floor whose mipmap levels are distinct tints (as
//!   `tex_filters`), in eight viewports: LINEAR_MIPMAP_LINEAR (top row) and
//!   NEAREST_MIPMAP_NEAREST with NEAREST magnification (bottom row) with the texture object's TEXTURE_LOD_BIAS and the
//!   texture unit's TEXTURE_FILTER_CONTROL / TEXTURE_LOD_BIAS set to (0, 0), (1.3, 0),
//!   (0, −1.2) and (0.8, 1.1): λ' = λ + bias_object + bias_unit (§3.8.8), so the tint bands
//!   move along the floor by the bias.
//! - `blend_equations`: a colour-gradient background under a grid of translucent quads, one
//!   column per glBlendEquationSeparate(RGB, alpha) pair — (ADD, MAX), (SUBTRACT, MIN),
//!   (REVERSE_SUBTRACT, ADD), (MIN, SUBTRACT), (MAX, REVERSE_SUBTRACT) — and one row per
//!   glBlendFuncSeparate choice: (SRC_ALPHA, ONE_MINUS_SRC_ALPHA; ONE, ZERO),
//!   (ONE, ONE; ONE_MINUS_DST_ALPHA, SRC_ALPHA), (CONSTANT_COLOR, ONE_MINUS_CONSTANT_ALPHA;
//!   CONSTANT_ALPHA, ONE) with glBlendColor. MIN and MAX ignore the factors (§4.1.8).

use super::textures::{filters, pixel_ortho, quad, reset_units, texture, tinted_mipmaps, NAME_BASE};
use super::{begin_frame, perspective};
use crate::gl::{self, Gl};

/// (texture object bias, texture unit bias) of the four columns.
const BIASES: [(f32, f32); 4] = [(0.0, 0.0), (1.3, 0.0), (0.0, -1.2), (0.8, 1.1)];

pub fn lod_bias(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    reset_units(g);
    let (cw, ch) = (w / 4, h / 2);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to
    // live local data of the length the call reads.
    unsafe {
        texture(g, gl::TEXTURE_2D, NAME_BASE + 150, tinted_mipmaps);
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        // NEAREST_MIPMAP_NEAREST with NEAREST magnification: with LINEAR the switch-over c
        // would be ½ (§3.8.8), where llvmpipe keeps 0 (tests/README.md's divergences).
        for (row, (min, mag)) in [(gl::NEAREST_MIPMAP_NEAREST, gl::NEAREST), (gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR)].into_iter().enumerate() {
            filters(g, gl::TEXTURE_2D, min, mag);
            for (col, (object, unit)) in BIASES.into_iter().enumerate() {
                g.TexParameterf(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, object);
                g.TexEnvf(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, unit);
                g.Viewport(col as i32 * cw, row as i32 * ch, cw, ch);
                perspective(g, 60.0, cw as f64 / ch as f64, 0.5, 40.0);
                g.Translatef(0.013, -1.0, -2.0);
                g.Rotatef(-72.0, 1.0, 0.0, 0.0);
                g.Rotatef(17.0, 0.0, 0.0, 1.0);
                quad(g, [-6.0, -1.0], [6.0, 30.0], [0.03, 0.02], [6.03, 15.52], [1.0; 4], [1.0; 4]);
            }
        }
        g.TexParameterf(gl::TEXTURE_2D, gl::TEXTURE_LOD_BIAS, 0.0);
        g.TexEnvf(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_LOD_BIAS, 0.0);
        g.Viewport(0, 0, w, h);
    }
    reset_units(g);
}

/// (RGB, alpha) equations of the five columns.
const EQUATIONS: [(u32, u32); 5] = [
    (gl::FUNC_ADD, gl::MAX),
    (gl::FUNC_SUBTRACT, gl::MIN),
    (gl::FUNC_REVERSE_SUBTRACT, gl::FUNC_ADD),
    (gl::MIN, gl::FUNC_SUBTRACT),
    (gl::MAX, gl::FUNC_REVERSE_SUBTRACT),
];

/// (src RGB, dst RGB, src alpha, dst alpha) of the three rows.
const FACTORS: [[u32; 4]; 3] = [
    [gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO],
    [gl::ONE, gl::ONE, gl::ONE_MINUS_DST_ALPHA, gl::SRC_ALPHA],
    [gl::CONSTANT_COLOR, gl::ONE_MINUS_CONSTANT_ALPHA, gl::CONSTANT_ALPHA, gl::ONE],
];

pub fn blend_equations(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.2, 0.3, 0.4, 0.6]);
    reset_units(g);
    pixel_ortho(g, w, h);
    let (wf, hf) = (w as f32, h as f32);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to
    // live local data of the length the call reads.
    unsafe {
        // The destination: a gradient with alpha varying across it.
        quad(g, [0.0, 0.0], [wf, hf], [0.0; 2], [0.0; 2], [0.9, 0.1, 0.3, 0.2], [0.1, 0.8, 0.6, 0.9]);
        g.Enable(gl::BLEND);
        g.BlendColor(0.3, 0.6, 0.9, 0.45);
        let (cw, ch) = (wf / EQUATIONS.len() as f32, hf / FACTORS.len() as f32);
        for (row, f) in FACTORS.iter().enumerate() {
            g.BlendFuncSeparate(f[0], f[1], f[2], f[3]);
            for (col, &(rgb, alpha)) in EQUATIONS.iter().enumerate() {
                g.BlendEquationSeparate(rgb, alpha);
                let (x0, y0) = (col as f32 * cw + 0.37, row as f32 * ch + 0.61);
                // Two overlapping quads per cell, so the second also blends with the first.
                quad(g, [x0 + 2.0, y0 + 2.0], [x0 + cw * 0.7, y0 + ch * 0.7], [0.0; 2], [0.0; 2], [0.8, 0.7, 0.1, 0.55], [0.2, 0.9, 0.9, 0.35]);
                quad(g, [x0 + cw * 0.3, y0 + ch * 0.3], [x0 + cw - 2.0, y0 + ch - 2.0], [0.0; 2], [0.0; 2], [0.1, 0.2, 0.95, 0.8], [0.95, 0.4, 0.2, 0.25]);
            }
        }
        g.BlendEquationSeparate(gl::FUNC_ADD, gl::FUNC_ADD);
        g.BlendFuncSeparate(gl::ONE, gl::ZERO, gl::ONE, gl::ZERO);
        g.BlendColor(0.0, 0.0, 0.0, 0.0);
        g.Disable(gl::BLEND);
    }
}
