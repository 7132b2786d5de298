//! `lit_flat`, `lit_smooth`: one pass of the accpersp-style scene — torus, cube, sphere and
//! octahedron with distinct diffuse materials, white ambient and specular, shininess 50, positional
//! LIGHT0 at (0, 0, 10, 1), model ambient 0.2, depth test, glFrustum perspective.

use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, Gl};
use crate::shapes::Mesh;

pub fn lit_flat(g: &Gl, w: i32, h: i32) {
    lit(g, w, h, gl::FLAT)
}

pub fn lit_smooth(g: &Gl, w: i32, h: i32) {
    lit(g, w, h, gl::SMOOTH)
}

const WHITE: [f32; 4] = [1.0, 1.0, 1.0, 1.0];

/// mesh, diffuse colour, position, rotations (degrees, axis) applied in order.
type Placed<'a> = (&'a Mesh, [f32; 4], [f32; 3], &'a [(f32, [f32; 3])]);

fn lit(g: &Gl, w: i32, h: i32, shade: gl::types::GLenum) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 0.0]);
    perspective(g, 50.0, w as f64 / h as f64, 1.0, 15.0);
    setup(g, shade);
    draw_objects(g);
}

/// The light, lighting model and toggles of the scene (the modelview must be the identity:
/// the light is placed in eye space).
pub(super) fn setup(g: &Gl, shade: gl::types::GLenum) {
    unsafe {
        light(g, gl::LIGHT0, gl::POSITION, [0.0, 0.0, 10.0, 1.0]);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.2f32, 0.2, 0.2, 1.0].as_ptr());
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        g.ShadeModel(shade);
    }
}

/// The four objects, each with its material; leaves the modelview matrix as it found it.
pub(super) fn draw_objects(g: &Gl) {
    let m = meshes();
    unsafe {
        g.PushMatrix();
        // Nonintegral offsets keep vertices off exact pixel centres.
        g.Translatef(0.0137, -0.1213, -5.0);
        g.Rotatef(30.0, 1.0, 0.0, 0.0);

        let objects: [Placed; 4] = [
            (
                &m.torus,
                [0.7, 0.7, 0.0, 1.0],
                [-0.8, 0.37, 0.0],
                &[(100.0, [1.0, 0.0, 0.0])],
            ),
            (
                &m.cube,
                [0.0, 0.7, 0.7, 1.0],
                [-0.73, -0.52, 0.0],
                &[(45.0, [0.0, 0.0, 1.0]), (45.0, [1.0, 0.0, 0.0])],
            ),
            (
                &m.sphere,
                [0.7, 0.0, 0.7, 1.0],
                [0.76, 0.61, 0.0],
                &[(30.0, [1.0, 0.0, 0.0])],
            ),
            (
                &m.octahedron,
                [0.7, 0.4, 0.4, 1.0],
                [0.71, -0.88, 0.25],
                &[(20.0, [0.3, 1.0, 0.2])],
            ),
        ];
        for (mesh, diffuse, at, rotations) in objects {
            g.PushMatrix();
            g.Translatef(at[0], at[1], at[2]);
            for &(angle, axis) in rotations {
                g.Rotatef(angle, axis[0], axis[1], axis[2]);
            }
            Material::new(WHITE, diffuse, WHITE, 50.0).apply(g, gl::FRONT);
            mesh.draw_arrays(g);
            g.PopMatrix();
        }
        g.PopMatrix();
    }
}
