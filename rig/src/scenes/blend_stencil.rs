//! `blend_stencil`: stencil-masked drawing (a disc written to stencil with colour writes masked
//! off, then stripes where stencil == 1 and a gradient where it is not), alpha blending with
//! SRC_ALPHA/ONE_MINUS_SRC_ALPHA, additive ONE/ONE, glBlendEquation MAX and MIN, a scissored
//! triangle and a colour-masked quad. glOrtho over the unit square.

use super::begin_frame;
use crate::gl::{self, Gl};

/// Axis-aligned quad with corner colours c[0] at (x0,y0), c[1] at (x1,y0), c[2] at (x0,y1); the
/// fourth corner gets c[1] + c[2] - c[0], so colour is affine across the quad and the result does
/// not depend on which diagonal an implementation splits it along (the spec leaves that open;
/// llvmpipe and softpipe differ).
fn quad(g: &Gl, x0: f32, y0: f32, x1: f32, y1: f32, c: [[f32; 4]; 3]) {
    let c11: [f32; 4] = std::array::from_fn(|k| c[1][k] + c[2][k] - c[0][k]);
    let corners = [
        (x0, y0, c[0]),
        (x1, y0, c[1]),
        (x1, y1, c11),
        (x0, y1, c[2]),
    ];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Begin(gl::QUADS);
        for (x, y, c) in corners {
            g.Color4fv(c.as_ptr());
            g.Vertex2f(x, y);
        }
        g.End();
    }
}

fn flat(c: [f32; 4]) -> [[f32; 4]; 3] {
    [c; 3]
}

pub fn blend_stencil(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.2, 0.2, 0.25, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(0.0, 1.0, 0.0, 1.0, -1.0, 1.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();

        // 1. Disc into the stencil buffer only.
        g.Enable(gl::STENCIL_TEST);
        g.StencilFunc(gl::ALWAYS, 1, 0xff);
        g.StencilOp(gl::KEEP, gl::KEEP, gl::REPLACE);
        g.ColorMask(gl::FALSE, gl::FALSE, gl::FALSE, gl::FALSE);
        g.Begin(gl::TRIANGLE_FAN);
        g.Vertex2f(0.4213, 0.5371);
        for i in 0..=40 {
            let a = 2.0 * std::f32::consts::PI * i as f32 / 40.0;
            g.Vertex2f(0.4213 + 0.3117 * a.cos(), 0.5371 + 0.3117 * a.sin());
        }
        g.End();
        g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);

        // 2. Stripes inside the disc, a gradient outside it.
        g.StencilOp(gl::KEEP, gl::KEEP, gl::KEEP);
        g.StencilFunc(gl::EQUAL, 1, 0xff);
        for i in 0..8 {
            let y = 0.2 + i as f32 * 0.0837;
            let c = if i % 2 == 0 {
                [0.9, 0.2, 0.15, 1.0]
            } else {
                [0.95, 0.85, 0.2, 1.0]
            };
            quad(
                g,
                0.0513,
                y,
                0.8123,
                y + 0.0837,
                [c, [0.3, 0.1, 0.6, 1.0], c],
            );
        }
        g.StencilFunc(gl::NOTEQUAL, 1, 0xff);
        quad(
            g,
            0.0,
            0.0,
            1.0,
            1.0,
            [
                [0.1, 0.3, 0.5, 1.0],
                [0.4, 0.5, 0.3, 1.0],
                [0.1, 0.1, 0.7, 1.0],
            ],
        );
        g.Disable(gl::STENCIL_TEST);

        // 3. Translucent quads over everything, including a gradient alpha.
        g.Enable(gl::BLEND);
        g.BlendFunc(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA);
        quad(
            g,
            0.5517,
            0.1123,
            0.9431,
            0.5219,
            flat([0.1, 0.9, 0.3, 0.5]),
        );
        quad(
            g,
            0.6719,
            0.3317,
            0.9771,
            0.7313,
            flat([0.9, 0.2, 0.8, 0.35]),
        );
        quad(
            g,
            0.0317,
            0.0419,
            0.5113,
            0.2711,
            [
                [1.0, 1.0, 1.0, 0.1],
                [1.0, 1.0, 1.0, 0.9],
                [0.0, 0.0, 0.0, 0.1],
            ],
        );

        // 4. Additive.
        g.BlendFunc(gl::ONE, gl::ONE);
        quad(
            g,
            0.6113,
            0.6419,
            0.9617,
            0.9613,
            flat([0.3, 0.2, 0.1, 0.2]),
        );

        // 5. MAX and MIN equations (blend factors are ignored for these).
        g.BlendEquation(gl::MAX);
        quad(
            g,
            0.0213,
            0.7719,
            0.3319,
            0.9813,
            [
                [0.1, 0.1, 0.1, 0.5],
                [0.9, 0.1, 0.5, 0.5],
                [0.1, 0.9, 0.4, 0.5],
            ],
        );
        g.BlendEquation(gl::MIN);
        quad(
            g,
            0.2617,
            0.6613,
            0.5711,
            0.8717,
            [
                [0.9, 0.9, 0.9, 0.3],
                [0.2, 0.8, 0.5, 0.3],
                [0.7, 0.3, 0.4, 0.3],
            ],
        );
        g.BlendEquation(gl::FUNC_ADD);
        g.BlendFunc(gl::ONE, gl::ZERO);
        g.Disable(gl::BLEND);

        // 6. Scissored triangle (box in window pixels, a proportion of the viewport).
        g.Enable(gl::SCISSOR_TEST);
        g.Scissor(w * 3 / 8, h / 16, w / 4, h / 5);
        g.Begin(gl::TRIANGLES);
        g.Color3f(1.0, 0.5, 0.0);
        g.Vertex2f(0.2017, 0.0131);
        g.Color3f(0.0, 1.0, 1.0);
        g.Vertex2f(0.8123, 0.1419);
        g.Color3f(1.0, 1.0, 1.0);
        g.Vertex2f(0.4711, 0.4517);
        g.End();
        g.Disable(gl::SCISSOR_TEST);

        // 7. Colour mask: only red and alpha are written.
        g.ColorMask(gl::TRUE, gl::FALSE, gl::FALSE, gl::TRUE);
        quad(
            g,
            0.8213,
            0.0517,
            0.9811,
            0.2917,
            flat([1.0, 1.0, 1.0, 0.5]),
        );
        g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
    }
}
