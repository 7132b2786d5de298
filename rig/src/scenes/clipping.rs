//! `clipping`: smooth-coloured geometry crossing the near and far planes, and two user clip planes
//! (glClipPlane, specified under a rotation so the plane equation goes through the inverse
//! modelview) cutting a fan, a strip and a sphere. Depth test on.

use super::{begin_frame, meshes, perspective};
use crate::gl::{self, Gl};

fn vertex(g: &Gl, c: [f32; 3], p: [f32; 3]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Color3f(c[0], c[1], c[2]);
        g.Vertex3f(p[0], p[1], p[2]);
    }
}

pub fn clipping(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    perspective(g, 60.0, w as f64 / h as f64, 1.0, 6.0);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Enable(gl::DEPTH_TEST);

        // Big triangle poking through the near plane (one vertex at z = -0.4, in front of it).
        g.Begin(gl::TRIANGLES);
        vertex(g, [1.0, 0.1, 0.1], [-0.5, -0.7, -0.5]);
        vertex(g, [0.1, 1.0, 0.1], [0.3, -1.2, -2.5]);
        vertex(g, [0.1, 0.2, 1.0], [-1.6, -0.1, -2.8]);
        g.End();

        // Quad strip running from z = -1.5 to z = -9 (past the far plane at 6).
        g.Begin(gl::QUAD_STRIP);
        for i in 0..=6 {
            let t = i as f32 / 6.0;
            let z = -1.5 - 7.5 * t;
            vertex(g, [t, 0.3, 1.0 - t], [-2.1, -1.1 + 0.3 * t, z]);
            vertex(g, [1.0 - t, t, 0.4], [-0.9, -1.4 + 0.2 * t, z]);
        }
        g.End();

        // User clip planes, given under a rotation (stored in eye space at the time of the call).
        g.PushMatrix();
        g.Rotatef(17.0, 0.0, 0.0, 1.0);
        g.ClipPlane(gl::CLIP_PLANE0, [1.0f64, 0.35, 0.0, 0.9].as_ptr());
        g.ClipPlane(gl::CLIP_PLANE1, [-0.25f64, -1.0, 0.0, 1.1].as_ptr());
        g.PopMatrix();
        g.Enable(gl::CLIP_PLANE0);
        g.Enable(gl::CLIP_PLANE1);

        // Triangle fan crossing both user planes and the far plane.
        g.Begin(gl::TRIANGLE_FAN);
        vertex(g, [1.0, 1.0, 1.0], [0.9, 0.1, -3.0]);
        for i in 0..=9 {
            let a = (i as f32 / 9.0) * std::f32::consts::PI * 1.5 + 0.2;
            let c = [
                0.5 + 0.5 * a.cos(),
                0.5 + 0.5 * (a * 1.3).sin(),
                0.5 - 0.4 * a.sin(),
            ];
            vertex(
                g,
                c,
                [
                    0.9 + 1.9 * a.cos(),
                    0.1 + 1.9 * a.sin(),
                    -3.0 - 3.5 * (a * 0.7).sin(),
                ],
            );
        }
        g.End();

        // Coloured sphere cut by the user planes.
        g.PushMatrix();
        g.Translatef(-0.6, 0.55, -3.3);
        g.Scalef(0.9, 0.9, 0.9);
        g.Rotatef(35.0, 0.4, 1.0, 0.0);
        g.Color3f(0.9, 0.8, 0.2);
        let s = &meshes().fine_sphere;
        // Unlit: the sphere is shaded by a per-vertex colour derived from its normal.
        for b in &s.batches {
            g.Begin(b.mode);
            for &i in b.indices.as_ref().expect("sphere is indexed") {
                let n = s.normals[i as usize];
                g.Color3f(0.5 + 0.5 * n[0], 0.5 + 0.5 * n[1], 0.5 + 0.5 * n[2]);
                let p = s.positions[i as usize];
                g.Vertex3f(p[0], p[1], p[2]);
            }
            g.End();
        }
        g.PopMatrix();

        g.Disable(gl::CLIP_PLANE0);
        g.Disable(gl::CLIP_PLANE1);
    }
}
