//! `polygon_modes`: a 3×3 grid of viewports.
//! Top row: glPolygonMode LINE (lit sphere), POINT (torus, point size 2), FRONT=FILL/BACK=LINE
//! (open tube). Middle row: cull BACK with glFrontFace(CW) (inside-out torus), polygon offset
//! hidden-line (filled sphere pushed back, black wireframe on top), cull FRONT (cube).
//! Bottom row: fog LINEAR, EXP and EXP2 over a row of receding spheres.

use super::{light, meshes, Material};
use crate::gl::{self, types::GLenum, Gl};

/// Light in front of the objects (the usual case).
const FRONT_LIGHT: [f32; 4] = [1.0, 2.0, 5.0, 1.0];
/// Light behind the objects, for the culled cells whose visible faces look away from the viewer.
const BACK_LIGHT: [f32; 4] = [0.7, 1.4, -7.0, 1.0];

fn cell(g: &Gl, w: i32, h: i32, col: i32, row: i32, light_pos: [f32; 4]) {
    let (cw, ch) = (w / 3, h / 3);
    let top = 50.0f64.to_radians() / 2.0;
    let near = 1.0;
    let t = near * top.tan();
    let a = cw as f64 / ch as f64;
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Viewport(col * cw, h - (row + 1) * ch, cw, ch);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Frustum(-t * a, t * a, -t, t, near, 20.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        light(g, gl::LIGHT0, gl::POSITION, light_pos);
        g.Translatef(0.0113, -0.0171, -3.3);
    }
}

fn mat(g: &Gl, diffuse: [f32; 4]) {
    Material::new([0.3, 0.3, 0.3, 1.0], diffuse, [0.7, 0.7, 0.7, 1.0], 30.0)
        .apply(g, gl::FRONT_AND_BACK);
}

pub fn polygon_modes(g: &Gl, w: i32, h: i32) {
    super::begin_frame(g, w, h, [0.15, 0.15, 0.2, 1.0]);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.2f32, 0.2, 0.2, 1.0].as_ptr());

        // LINE mode, lit.
        cell(g, w, h, 0, 0, FRONT_LIGHT);
        g.Rotatef(30.0, 1.0, 0.4, 0.0);
        mat(g, [0.9, 0.8, 0.3, 1.0]);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::LINE);
        m.sphere.draw_arrays(g);

        // POINT mode.
        cell(g, w, h, 1, 0, FRONT_LIGHT);
        g.Rotatef(50.0, 1.0, 0.0, 0.0);
        mat(g, [0.3, 0.9, 0.5, 1.0]);
        g.PointSize(2.0);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::POINT);
        m.torus.draw_arrays(g);
        g.PointSize(1.0);

        // Front filled, back as lines, on an open tube.
        cell(g, w, h, 2, 0, FRONT_LIGHT);
        g.Rotatef(60.0, 0.0, 1.0, 0.0);
        g.Rotatef(25.0, 1.0, 0.0, 0.0);
        mat(g, [0.4, 0.6, 0.95, 1.0]);
        g.PolygonMode(gl::FRONT, gl::FILL);
        g.PolygonMode(gl::BACK, gl::LINE);
        m.tube.draw_arrays(g);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::FILL);

        // Cull back faces with clockwise fronts: the torus's far inside shows.
        cell(g, w, h, 0, 1, BACK_LIGHT);
        g.Rotatef(40.0, 1.0, 0.0, 0.0);
        mat(g, [0.9, 0.4, 0.3, 1.0]);
        g.Enable(gl::CULL_FACE);
        g.FrontFace(gl::CW);
        g.CullFace(gl::BACK);
        m.fine_torus.draw_arrays(g);
        g.FrontFace(gl::CCW);

        // Cull front faces on a cube: its three far inner faces show.
        cell(g, w, h, 2, 1, BACK_LIGHT);
        g.Rotatef(35.0, 1.0, 0.0, 0.0);
        g.Rotatef(40.0, 0.0, 1.0, 0.0);
        mat(g, [0.7, 0.7, 0.9, 1.0]);
        g.CullFace(gl::FRONT);
        m.cube.draw_arrays(g);
        g.CullFace(gl::BACK);
        g.Disable(gl::CULL_FACE);

        // Polygon offset hidden-line: fill pushed back, unlit black lines drawn over it.
        cell(g, w, h, 1, 1, FRONT_LIGHT);
        g.Rotatef(20.0, 1.0, 0.3, 0.0);
        mat(g, [0.8, 0.5, 0.9, 1.0]);
        g.Enable(gl::POLYGON_OFFSET_FILL);
        g.PolygonOffset(1.0, 1.0);
        m.sphere.draw_arrays(g);
        g.Disable(gl::POLYGON_OFFSET_FILL);
        g.Disable(gl::LIGHTING);
        g.Color3f(0.0, 0.0, 0.0);
        g.DepthFunc(gl::LEQUAL);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::LINE);
        m.sphere.draw_arrays(g);
        g.PolygonMode(gl::FRONT_AND_BACK, gl::FILL);
        g.DepthFunc(gl::LESS);
        g.Enable(gl::LIGHTING);

        // Fog rows (spheres scaled down: GL_NORMALIZE keeps their lighting right).
        g.Enable(gl::NORMALIZE);
        g.Fogfv(gl::FOG_COLOR, [0.55f32, 0.55, 0.6, 1.0].as_ptr());
        g.Fogf(gl::FOG_START, 2.5);
        g.Fogf(gl::FOG_END, 9.0);
        let fogs: [(GLenum, f32); 3] = [(gl::LINEAR, 0.0), (gl::EXP, 0.22), (gl::EXP2, 0.17)];
        for (col, (mode, density)) in fogs.into_iter().enumerate() {
            cell(g, w, h, col as i32, 2, FRONT_LIGHT);
            g.Enable(gl::FOG);
            g.Fogi(gl::FOG_MODE, mode as i32);
            g.Fogf(gl::FOG_DENSITY, density);
            mat(g, [0.9, 0.3, 0.2, 1.0]);
            for k in 0..4 {
                g.PushMatrix();
                g.Translatef(
                    -0.72 + 0.62 * k as f32,
                    -0.4 + 0.22 * k as f32,
                    0.8 - 2.1 * k as f32,
                );
                g.Scalef(0.45, 0.45, 0.45);
                m.sphere.draw_arrays(g);
                g.PopMatrix();
            }
            g.Disable(gl::FOG);
        }
        g.Disable(gl::NORMALIZE);
        g.Fogi(gl::FOG_MODE, gl::EXP as i32);
        g.Fogf(gl::FOG_DENSITY, 1.0);
    }
}
