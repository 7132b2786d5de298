//! `spot_twoside`: the rest of fixed-function lighting in one picture.
//! - LIGHT0: spot light (exponent, cutoff) with constant/linear/quadratic attenuation, positioned
//!   under a view transform (positions and directions go through the modelview);
//! - LIGHT1: a second, directional, coloured light;
//! - two-sided lighting with a different back material, seen inside an open tube;
//! - LOCAL_VIEWER and SEPARATE_SPECULAR_COLOR;
//! - emission on a small sphere; glColorMaterial(AMBIENT_AND_DIFFUSE) with a colour array on a
//!   torus; GL_NORMALIZE on a non-uniformly scaled sphere; a tessellated floor under the spot.

use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, Gl};

pub fn spot_twoside(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.05, 0.05, 0.1, 1.0]);
    perspective(g, 45.0, w as f64 / h as f64, 1.5, 20.0);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::LIGHTING);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.12f32, 0.12, 0.12, 1.0].as_ptr());
        g.LightModeli(gl::LIGHT_MODEL_TWO_SIDE, 1);
        g.LightModeli(gl::LIGHT_MODEL_LOCAL_VIEWER, 1);
        g.LightModeli(
            gl::LIGHT_MODEL_COLOR_CONTROL,
            gl::SEPARATE_SPECULAR_COLOR as i32,
        );

        // View transform first, then the lights, so their positions are transformed by it.
        g.Translatef(0.021, -0.317, -7.0);
        g.Rotatef(25.0, 1.0, 0.0, 0.0);
        g.Rotatef(-12.0, 0.0, 1.0, 0.0);

        light(g, gl::LIGHT0, gl::POSITION, [1.2, 2.6, 2.1, 1.0]);
        light(g, gl::LIGHT0, gl::SPOT_DIRECTION, [-0.35, -1.0, -0.55, 0.0]);
        light(g, gl::LIGHT0, gl::AMBIENT, [0.05, 0.05, 0.05, 1.0]);
        light(g, gl::LIGHT0, gl::DIFFUSE, [1.0, 0.95, 0.8, 1.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        g.Lightf(gl::LIGHT0, gl::SPOT_EXPONENT, 10.0);
        g.Lightf(gl::LIGHT0, gl::SPOT_CUTOFF, 26.0);
        g.Lightf(gl::LIGHT0, gl::CONSTANT_ATTENUATION, 0.6);
        g.Lightf(gl::LIGHT0, gl::LINEAR_ATTENUATION, 0.08);
        g.Lightf(gl::LIGHT0, gl::QUADRATIC_ATTENUATION, 0.02);
        g.Enable(gl::LIGHT0);

        light(g, gl::LIGHT1, gl::POSITION, [-0.6, 0.4, 0.7, 0.0]);
        light(g, gl::LIGHT1, gl::AMBIENT, [0.0, 0.0, 0.0, 1.0]);
        light(g, gl::LIGHT1, gl::DIFFUSE, [0.25, 0.3, 0.6, 1.0]);
        light(g, gl::LIGHT1, gl::SPECULAR, [0.3, 0.3, 0.5, 1.0]);
        g.Enable(gl::LIGHT1);

        // Floor at y = -1 (grid is in xy with normal +z: rotate it to face +y).
        g.PushMatrix();
        g.Translatef(0.0, -1.0, 0.0);
        g.Rotatef(-90.0, 1.0, 0.0, 0.0);
        Material::new(
            [0.6, 0.6, 0.6, 1.0],
            [0.6, 0.6, 0.6, 1.0],
            [0.3, 0.3, 0.3, 1.0],
            20.0,
        )
        .apply(g, gl::FRONT_AND_BACK);
        m.floor.draw_arrays(g);
        g.PopMatrix();

        // Open tube, tilted so its inside (back faces, orange) shows next to its outside (green).
        g.PushMatrix();
        g.Translatef(-0.9, -0.2, 0.3);
        g.Rotatef(35.0, 0.0, 1.0, 0.0);
        g.Rotatef(15.0, 1.0, 0.0, 0.0);
        Material::new(
            [0.2, 0.7, 0.3, 1.0],
            [0.2, 0.7, 0.3, 1.0],
            [0.8, 0.8, 0.8, 1.0],
            40.0,
        )
        .apply(g, gl::FRONT);
        Material::new(
            [0.9, 0.5, 0.1, 1.0],
            [0.9, 0.5, 0.1, 1.0],
            [0.2, 0.2, 0.2, 1.0],
            10.0,
        )
        .apply(g, gl::BACK);
        m.tube.draw_arrays(g);
        g.PopMatrix();

        // Emissive sphere.
        g.PushMatrix();
        g.Translatef(0.35, 0.9, -0.6);
        g.Scalef(0.3, 0.3, 0.3);
        g.Enable(gl::NORMALIZE);
        let mut glow = Material::new(
            [0.2, 0.2, 0.2, 1.0],
            [0.3, 0.3, 0.3, 1.0],
            [0.5, 0.5, 0.5, 1.0],
            30.0,
        );
        glow.emission = [0.5, 0.35, 0.1, 1.0];
        glow.apply(g, gl::FRONT_AND_BACK);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();

        // Colour-material torus: per-vertex colours drive ambient and diffuse.
        g.PushMatrix();
        g.Translatef(1.05, -0.45, 0.4);
        g.Rotatef(70.0, 1.0, 0.0, 0.0);
        Material::new(
            [0.2, 0.2, 0.2, 1.0],
            [0.8, 0.8, 0.8, 1.0],
            [0.9, 0.9, 0.9, 1.0],
            60.0,
        )
        .apply(g, gl::FRONT_AND_BACK);
        g.ColorMaterial(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE);
        g.Enable(gl::COLOR_MATERIAL);
        m.color_torus.draw_arrays(g);
        g.Disable(gl::COLOR_MATERIAL);
        g.Color4f(1.0, 1.0, 1.0, 1.0); // the current colour after a colour array is undefined
        g.PopMatrix();

        // Non-uniformly scaled sphere: GL_NORMALIZE (still enabled) renormalises its normals.
        g.PushMatrix();
        g.Translatef(0.15, -0.55, 1.2);
        g.Scalef(0.7, 0.32, 0.5);
        Material::new(
            [0.8, 0.8, 0.9, 1.0],
            [0.8, 0.8, 0.9, 1.0],
            [1.0, 1.0, 1.0, 1.0],
            80.0,
        )
        .apply(g, gl::FRONT_AND_BACK);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();
        g.Disable(gl::NORMALIZE);

        // Light model back to defaults for the next scene run on this context.
        g.LightModeli(gl::LIGHT_MODEL_TWO_SIDE, 0);
        g.LightModeli(gl::LIGHT_MODEL_LOCAL_VIEWER, 0);
        g.LightModeli(gl::LIGHT_MODEL_COLOR_CONTROL, gl::SINGLE_COLOR as i32);
    }
}
