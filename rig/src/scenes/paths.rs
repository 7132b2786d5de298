//! `paths_immediate`, `paths_arrays`, `paths_list`: the same lit group (torus: indexed strips,
//! cube: indexed triangles, octahedron: glDrawArrays) submitted three ways — glBegin/glEnd, client
//! arrays with glDrawElements/glDrawArrays, and a display list compiled from the array path with
//! its transforms and materials inside. All three must give identical pixels.

use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, Gl};
use crate::shapes::Mesh;

#[derive(Clone, Copy, PartialEq)]
enum Path {
    Immediate,
    Arrays,
}

fn submit(g: &Gl, mesh: &Mesh, path: Path) {
    match path {
        Path::Immediate => mesh.draw_immediate(g),
        Path::Arrays => mesh.draw_arrays(g),
    }
}

fn setup(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.02, 0.02, 0.05, 1.0]);
    perspective(g, 40.0, w as f64 / h as f64, 2.0, 12.0);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        light(g, gl::LIGHT0, gl::POSITION, [-2.0, 3.0, 4.0, 1.0]);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.2f32, 0.2, 0.2, 1.0].as_ptr());
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::NORMALIZE); // the cube and octahedron are scaled
        g.Translatef(0.0219, 0.0131, -6.0);
        g.Rotatef(20.0, 1.0, 0.0, 0.0);
    }
}

/// Transforms, materials and geometry of the group (what the display list captures).
fn group(g: &Gl, path: Path) {
    let m = meshes();
    let spec = [0.9, 0.9, 0.9, 1.0];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.PushMatrix();
        g.Translatef(-0.1, 0.25, 0.0);
        g.Rotatef(48.0, 1.0, 0.2, 0.0);
        Material::new([0.3, 0.25, 0.1, 1.0], [0.8, 0.6, 0.2, 1.0], spec, 40.0).apply(g, gl::FRONT);
        submit(g, &m.fine_torus, path);
        g.PopMatrix();

        g.PushMatrix();
        g.Translatef(-0.9, -0.65, 0.3);
        g.Rotatef(33.0, 0.3, 1.0, 0.1);
        g.Scalef(0.5, 0.5, 0.5);
        Material::new([0.1, 0.2, 0.3, 1.0], [0.2, 0.5, 0.8, 1.0], spec, 20.0).apply(g, gl::FRONT);
        submit(g, &m.cube, path);
        g.PopMatrix();

        g.PushMatrix();
        g.Translatef(0.95, -0.6, 0.2);
        g.Rotatef(25.0, 1.0, 1.0, 0.0);
        g.Scalef(0.6, 0.6, 0.6);
        Material::new([0.2, 0.1, 0.1, 1.0], [0.8, 0.3, 0.3, 1.0], spec, 60.0).apply(g, gl::FRONT);
        submit(g, &m.octahedron, path);
        g.PopMatrix();
    }
}

pub fn paths_immediate(g: &Gl, w: i32, h: i32) {
    setup(g, w, h);
    group(g, Path::Immediate);
}

pub fn paths_arrays(g: &Gl, w: i32, h: i32) {
    setup(g, w, h);
    group(g, Path::Arrays);
}

pub fn paths_list(g: &Gl, w: i32, h: i32) {
    setup(g, w, h);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        let list = g.GenLists(1);
        g.NewList(list, gl::COMPILE);
        group(g, Path::Arrays); // arrays are dereferenced at compile time
        g.EndList();
        g.CallList(list);
        g.DeleteLists(list, 1);
    }
}
