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
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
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
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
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

/// `flat_ties`: flat-shaded, unlit triangles under a steep perspective, each coloured a
/// few ulps from a unorm8 rounding tie ((k + ½)/255 ± 1–3 ulps per channel). The exact
/// provoking-vertex colour (§2.14.7) rounds one way; an interpolation of c·(1/w) per pixel
/// would round some pixels the other way. Depth-tested, so the constant-colour path draws
/// them.
pub fn flat_ties(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        super::perspective(g, 60.0, w as f64 / h as f64, 0.5, 50.0);
        g.Enable(gl::DEPTH_TEST);
        g.ShadeModel(gl::FLAT);
        g.Begin(gl::TRIANGLES);
        let near_tie = |k: u32, ulps: i32| {
            let t = (k as f32 + 0.5) / 255.0;
            f32::from_bits((t.to_bits() as i32 + ulps) as u32)
        };
        for i in 0..12u32 {
            for j in 0..8u32 {
                let k = (i * 8 + j) * 2 + 7;
                let u = [-3, -2, -1, 1, 2, 3][((i + j) % 6) as usize];
                g.Color3f(near_tie(k % 255, u), near_tie((k * 3) % 255, -u), near_tie((k * 7) % 255, u));
                let (x, z) = (-3.0 + i as f32 * 0.5, -1.0 - j as f32 * 2.5);
                // Receding along z: 1/w varies strongly across each triangle.
                g.Vertex3f(x, -1.0, z);
                g.Vertex3f(x + 0.5, -1.0, z);
                g.Vertex3f(x + 0.25, 1.0, z - 2.5);
            }
        }
        g.End();
        g.ShadeModel(gl::SMOOTH);
    }
}
