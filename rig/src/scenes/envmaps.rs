//! Environment-mapping scenes: REFLECTION_MAP into cube maps (NEAREST, LINEAR, mipmapped),
//! SPHERE_MAP into a sphere map (lit, MODULATE), NORMAL_MAP into a checker cube (cubemap.c
//! style), a cube map made from the scene with glCopyTexImage2D, and a flat mirror under an
//! orthographic projection (every reflection vector parallel: one texel magnified).
//! Also the three benchmark frames of the textures issue: `bench_reflect` (a sphere filling
//! the view, REFLECTION_MAP into a 256² LINEAR cube map), `bench_spheremap` (a lit sphere,
//! SPHERE_MAP) and `bench_bilinear` (100 full-screen bilinear quads).
//!
//! The environment is analytic (`env`): the cube faces and the sphere map are sampled from the
//! same function, so the maps show the same world.

use super::textures::{filters, image_2d, pixels, reset_units, texture, NAME_BASE};
use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, types::GLenum, Gl};

/// GL's cube faces in order +X, −X, +Y, −Y, +Z, −Z.
pub const FACES: [GLenum; 6] = [
    gl::TEXTURE_CUBE_MAP_POSITIVE_X,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_X,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Y,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Y,
    gl::TEXTURE_CUBE_MAP_POSITIVE_Z,
    gl::TEXTURE_CUBE_MAP_NEGATIVE_Z,
];

/// The direction of face `f`'s point (s, t) (the inverse of Table 3.19).
pub fn face_dir(f: usize, s: f32, t: f32) -> [f32; 3] {
    let (sc, tc) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    match f {
        0 => [1.0, -tc, -sc],
        1 => [-1.0, -tc, sc],
        2 => [sc, 1.0, tc],
        3 => [sc, -1.0, -tc],
        4 => [sc, -tc, 1.0],
        _ => [-sc, -tc, -1.0],
    }
}

/// The analytic environment: a sky gradient, a ground with a grid, a warm sun and a blue
/// marker, so orientation errors show.
pub fn env(d: [f32; 3]) -> [u8; 4] {
    let l = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt().max(1e-20);
    let [x, y, z] = [d[0] / l, d[1] / l, d[2] / l];
    let sun = x * 0.48 + y * 0.6 + z * 0.64;
    let mut c = if y >= 0.0 {
        [0.35 + 0.3 * (1.0 - y), 0.55 + 0.3 * (1.0 - y), 0.95, 1.0]
    } else {
        let (u, v) = (x / -y.min(-0.05), z / -y.min(-0.05));
        let line = (u * 2.0).fract().abs() < 0.12 || (v * 2.0).fract().abs() < 0.12;
        if line { [0.15, 0.12, 0.1, 1.0] } else { [0.55, 0.42, 0.25, 1.0] }
    };
    if sun > 0.97 {
        c = [1.0, 0.9, 0.6, 1.0];
    }
    if (x - 0.75).abs() < 0.12 && y.abs() < 0.12 {
        c = [0.1, 0.2, 0.9, 1.0];
    }
    c.map(|v| (v.clamp(0.0, 1.0) * 255.0 + 0.5) as u8)
}

/// Uploads the six faces of `size`² texels from `f(face, s, t)` at `level`.
fn cube_level(g: &Gl, level: i32, size: usize, f: &dyn Fn(usize, f32, f32) -> [u8; 4]) {
    for (k, &face) in FACES.iter().enumerate() {
        let data = pixels(size, size, |i, j| f(k, (i as f32 + 0.5) / size as f32, (j as f32 + 0.5) / size as f32));
        image_2d(g, face, level, gl::RGBA, size, size, gl::RGBA, &data);
    }
}

/// The environment as a cube map of `size`² faces, with a full mipmap chain when `mip`.
fn env_cube(g: &Gl, name: u32, size: usize, min: GLenum, mag: GLenum, mip: bool) {
    texture(g, gl::TEXTURE_CUBE_MAP, name, |g| {
        let mut s = size;
        let mut level = 0;
        loop {
            cube_level(g, level, s, &|k, u, v| env(face_dir(k, u, v)));
            if !mip || s == 1 {
                break;
            }
            s /= 2;
            level += 1;
        }
        filters(g, gl::TEXTURE_CUBE_MAP, min, mag);
        edge_clamp(g);
    });
}

/// CLAMP_TO_EDGE on S and T of the bound cube map. With the default REPEAT, LINEAR filtering
/// at a face edge blends in texels from the face's opposite edge (the spec's rule, a visible
/// seam; softpipe does it, llvmpipe always clamps to the edge) — `cube_seams` shows that.
pub fn edge_clamp(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T, gl::TEXTURE_WRAP_R] {
            g.TexParameteri(gl::TEXTURE_CUBE_MAP, p, gl::CLAMP_TO_EDGE as i32);
        }
    }
}

/// The environment as a sphere map (SPHERE_MAP's parameterisation: the mirrored ball seen
/// along −z; texels outside the disc repeat the rim direction).
fn env_sphere_map(g: &Gl, name: u32, size: usize) {
    texture(g, gl::TEXTURE_2D, name, |g| {
        let data = pixels(size, size, |i, j| {
            let x = 2.0 * (i as f32 + 0.5) / size as f32 - 1.0;
            let y = 2.0 * (j as f32 + 0.5) / size as f32 - 1.0;
            let r2 = (x * x + y * y).min(1.0);
            let nz = (1.0 - r2).sqrt();
            // Reflection of the view direction (0, 0, −1) about n = (x, y, nz).
            env([2.0 * nz * x, 2.0 * nz * y, 2.0 * nz * nz - 1.0])
        });
        image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, size, size, gl::RGBA, &data);
        filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
    });
}

/// glTexGen `mode` on `coords` (S, T, R, Q) and their enables.
pub fn texgen_all(g: &Gl, mode: GLenum, coords: &[GLenum]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for &c in coords {
            g.TexGeni(c, gl::TEXTURE_GEN_MODE, mode as i32);
            g.Enable(match c {
                gl::S => gl::TEXTURE_GEN_S,
                gl::T => gl::TEXTURE_GEN_T,
                gl::R => gl::TEXTURE_GEN_R,
                _ => gl::TEXTURE_GEN_Q,
            });
        }
    }
}

fn lit_white(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        light(g, gl::LIGHT0, gl::POSITION, [0.3, 0.8, 1.0, 0.0]);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        Material::new([0.3, 0.3, 0.3, 1.0], [0.8, 0.8, 0.8, 1.0], [1.0, 1.0, 1.0, 1.0], 40.0).apply(g, gl::FRONT);
    }
}

/// `cube_reflect`: a sphere (LINEAR), a torus (NEAREST, lit and MODULATEd) and a small sphere
/// (LINEAR_MIPMAP_LINEAR) reflecting the environment through REFLECTION_MAP.
pub fn cube_reflect(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        texgen_all(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
        g.Translatef(0.011, 0.023, -6.0);
        g.Rotatef(18.0, 1.0, 0.0, 0.0);
        g.Rotatef(-25.0, 0.0, 1.0, 0.0);

        env_cube(g, NAME_BASE + 40, 64, gl::LINEAR, gl::LINEAR, false);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.PushMatrix();
        g.Translatef(-0.9, 0.35, 0.0);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();

        env_cube(g, NAME_BASE + 41, 32, gl::NEAREST, gl::NEAREST, false);
        lit_white(g);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        placed(g, &m.fine_torus, [1.05, 0.2, 0.3], 70.0, [1.0, 0.2, 0.0]);
        g.Disable(gl::LIGHTING);

        env_cube(g, NAME_BASE + 42, 64, gl::LINEAR_MIPMAP_LINEAR, gl::LINEAR, true);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.PushMatrix();
        g.Translatef(0.15, -1.1, 0.6);
        g.Scalef(0.35, 0.35, 0.35);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();
    }
    reset_units(g);
}

/// `sphere_map`: a lit sphere and torus MODULATEd by SPHERE_MAP texgen into a 128² sphere map.
pub fn sphere_map(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.05, 0.05, 0.08, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        lit_white(g);
        env_sphere_map(g, NAME_BASE + 50, 128);
        g.Enable(gl::TEXTURE_2D);
        texgen_all(g, gl::SPHERE_MAP, &[gl::S, gl::T]);
        g.Translatef(0.013, -0.019, -6.0);
        placed(g, &m.fine_sphere, [-0.95, 0.1, 0.0], 30.0, [0.0, 1.0, 0.0]);
        placed(g, &m.fine_torus, [1.0, -0.1, 0.0], 60.0, [1.0, 0.0, 0.0]);
    }
    reset_units(g);
}

/// `cube_normal`: NORMAL_MAP texgen into a cube map whose faces are 4×4 checkers of a colour
/// per face (the classic cubemap.c), NEAREST, on a sphere and a rotated torus.
pub fn cube_normal(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.2, 0.2, 0.2, 1.0]);
    reset_units(g);
    let m = meshes();
    let colors: [[u8; 4]; 6] = [[255, 0, 0, 255], [0, 255, 255, 255], [0, 255, 0, 255], [255, 0, 255, 255], [0, 0, 255, 255], [255, 255, 0, 255]];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        texture(g, gl::TEXTURE_CUBE_MAP, NAME_BASE + 60, |g| {
            cube_level(g, 0, 16, &|k, s, t| if ((s * 4.0) as i32 + (t * 4.0) as i32) % 2 == 0 { colors[k] } else { [255, 255, 255, 255] });
            filters(g, gl::TEXTURE_CUBE_MAP, gl::NEAREST, gl::NEAREST);
            edge_clamp(g);
        });
        g.Enable(gl::TEXTURE_CUBE_MAP);
        texgen_all(g, gl::NORMAL_MAP, &[gl::S, gl::T, gl::R]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.Translatef(0.007, 0.013, -6.0);
        placed(g, &m.fine_sphere, [-1.0, 0.0, 0.0], 25.0, [1.0, 1.0, 0.0]);
        placed(g, &m.fine_torus, [1.05, 0.0, 0.0], 55.0, [1.0, 0.3, 0.0]);
    }
    reset_units(g);
}

/// `cube_dynamic`: a cube map made from the scene — six 90° views of four coloured cubes around
/// the origin rendered into the lower-left 64² of the framebuffer and copied into the faces
/// with glCopyTexImage2D — then a mirror sphere at the origin reflecting them.
pub fn cube_dynamic(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // Look direction and up vector per face so the image lands in GL's face orientation.
    let views: [([f32; 3], [f32; 3]); 6] = [
        ([1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        ([-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]),
        ([0.0, 1.0, 0.0], [0.0, 0.0, 1.0]),
        ([0.0, -1.0, 0.0], [0.0, 0.0, -1.0]),
        ([0.0, 0.0, 1.0], [0.0, -1.0, 0.0]),
        ([0.0, 0.0, -1.0], [0.0, -1.0, 0.0]),
    ];
    let size = 64;
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.BindTexture(gl::TEXTURE_CUBE_MAP, NAME_BASE + 70);
        filters(g, gl::TEXTURE_CUBE_MAP, gl::LINEAR, gl::LINEAR);
        edge_clamp(g);
        g.Enable(gl::DEPTH_TEST);
        lit_white(g);
        g.Enable(gl::COLOR_MATERIAL);
        for (k, (dir, up)) in views.iter().enumerate() {
            g.Viewport(0, 0, size, size);
            g.ClearColor(0.1, 0.1, 0.3, 1.0);
            g.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.MatrixMode(gl::PROJECTION);
            g.LoadIdentity();
            g.Frustum(-0.5, 0.5, -0.5, 0.5, 0.5, 20.0);
            g.MatrixMode(gl::MODELVIEW);
            g.LoadIdentity();
            // With these up vectors window x runs along the face's s axis and window y
            // (bottom row first, as glCopyTexImage2D reads) along t = 0 → 1 (Table 3.19).
            look_along(g, *dir, *up);
            surroundings(g);
            g.CopyTexImage2D(FACES[k], 0, gl::RGB, 0, 0, size, size, 0);
        }
        g.Disable(gl::COLOR_MATERIAL);
        begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 30.0);
        g.Enable(gl::DEPTH_TEST);
        lit_white(g);
        g.Enable(gl::COLOR_MATERIAL);
        g.Translatef(0.013, 0.011, -7.0);
        g.Rotatef(20.0, 1.0, 0.0, 0.0);
        surroundings(g);
        g.Disable(gl::COLOR_MATERIAL);
        g.Disable(gl::LIGHTING);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        texgen_all(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        // Reflection vectors are in eye space: rotate them back to world space.
        g.MatrixMode(gl::TEXTURE);
        g.LoadIdentity();
        g.Rotatef(-20.0, 1.0, 0.0, 0.0);
        g.MatrixMode(gl::MODELVIEW);
        m.fine_sphere.draw_arrays(g);
    }
    reset_units(g);
}

/// Draws `mesh` translated to `at` and rotated by `angle` degrees about `axis` (in that
/// order), leaving the modelview as it was.
fn placed(g: &Gl, mesh: &crate::shapes::Mesh, at: [f32; 3], angle: f32, axis: [f32; 3]) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.PushMatrix();
        g.Translatef(at[0], at[1], at[2]);
        g.Rotatef(angle, axis[0], axis[1], axis[2]);
        mesh.draw_arrays(g);
        g.PopMatrix();
    }
}

/// A modelview looking from the origin along `dir` with `up`.
fn look_along(g: &Gl, dir: [f32; 3], up: [f32; 3]) {
    let f = dir;
    // side = f × up, u = side × f
    let s = [f[1] * up[2] - f[2] * up[1], f[2] * up[0] - f[0] * up[2], f[0] * up[1] - f[1] * up[0]];
    let u = [s[1] * f[2] - s[2] * f[1], s[2] * f[0] - s[0] * f[2], s[0] * f[1] - s[1] * f[0]];
    let m = [s[0], u[0], -f[0], 0.0, s[1], u[1], -f[1], 0.0, s[2], u[2], -f[2], 0.0, 0.0, 0.0, 0.0, 1.0f32];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe { g.MultMatrixf(m.as_ptr()) }
}

/// Four coloured cubes and a floor around the origin (world space).
fn surroundings(g: &Gl) {
    let m = meshes();
    let items: [([f32; 3], [f32; 4]); 5] = [
        ([2.6, 0.2, 0.0], [0.9, 0.2, 0.2, 1.0]),
        ([-2.6, -0.3, 0.4], [0.2, 0.9, 0.2, 1.0]),
        ([1.9, -0.5, 1.9], [0.2, 0.3, 0.95, 1.0]),
        ([-0.4, 0.5, -2.6], [0.95, 0.85, 0.2, 1.0]),
        ([0.0, 2.7, 0.0], [0.9, 0.3, 0.9, 1.0]),
    ];
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for (at, c) in items {
            g.Color4fv(c.as_ptr());
            g.PushMatrix();
            g.Translatef(at[0], at[1], at[2]);
            g.Rotatef(30.0, 0.2, 1.0, 0.1);
            g.Scalef(0.8, 0.8, 0.8);
            m.cube.draw_arrays(g);
            g.PopMatrix();
        }
    }
}

/// `mirror_ortho`: the seed's limitation — flat mirrors far down −z under an orthographic
/// projection. GL's texgen reflects the eye-space position direction u = e/|e| (not the
/// projection's view direction), and far from the eye u barely changes across a mirror, so
/// every reflection vector is nearly parallel and REFLECTION_MAP (left) and SPHERE_MAP
/// (right) each show one small, magnified region of the map; tilted mirrors show other regions.
pub fn mirror_ortho(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.Ortho(-2.0, 2.0, -2.0, 2.0, -5.0, 5.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        for (k, tilt) in [0.0f32, 25.0, -40.0].into_iter().enumerate() {
            let y = 1.2 - 1.2 * k as f32 + 0.013;
            for (side, cube) in [true, false].into_iter().enumerate() {
                reset_units(g);
                if cube {
                    env_cube(g, NAME_BASE + 80, 32, gl::LINEAR, gl::LINEAR, false);
                    g.Enable(gl::TEXTURE_CUBE_MAP);
                    texgen_all(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
                } else {
                    env_sphere_map(g, NAME_BASE + 81, 64);
                    g.Enable(gl::TEXTURE_2D);
                    texgen_all(g, gl::SPHERE_MAP, &[gl::S, gl::T]);
                }
                g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
                g.PushMatrix();
                g.Translatef(-1.0 + 2.0 * side as f32 + 0.011, y, -4.0);
                g.Rotatef(tilt, 1.0, 0.3, 0.0);
                g.Begin(gl::QUADS);
                g.Normal3f(0.0, 0.0, 1.0);
                g.Vertex2f(-0.8, -0.5);
                g.Vertex2f(0.8, -0.5);
                g.Vertex2f(0.8, 0.5);
                g.Vertex2f(-0.8, 0.5);
                g.End();
                g.PopMatrix();
            }
        }
    }
    reset_units(g);
}

/// `bench_reflect`: one sphere filling most of the view, REFLECTION_MAP into a 256² LINEAR
/// cube map, REPLACE.
pub fn bench_reflect(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 40.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        env_cube(g, NAME_BASE + 90, 256, gl::LINEAR, gl::LINEAR, false);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        texgen_all(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.Translatef(0.011, 0.007, -3.2);
        meshes().fine_sphere.draw_arrays(g);
    }
    reset_units(g);
}

/// `bench_spheremap`: the same sphere lit, MODULATEd by SPHERE_MAP into a 256² sphere map.
pub fn bench_spheremap(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 40.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        lit_white(g);
        env_sphere_map(g, NAME_BASE + 91, 256);
        g.Enable(gl::TEXTURE_2D);
        texgen_all(g, gl::SPHERE_MAP, &[gl::S, gl::T]);
        g.Translatef(0.011, 0.007, -3.2);
        meshes().fine_sphere.draw_arrays(g);
    }
    reset_units(g);
}

/// `bench_bilinear`: 100 full-screen quads of a 256² RGBA texture, LINEAR, REPLACE, no depth
/// test (fill rate = 100 · w · h / frame time).
pub fn bench_bilinear(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        texture(g, gl::TEXTURE_2D, NAME_BASE + 92, |g| {
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 256, 256, gl::RGBA, &super::textures::checker(256));
            filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        });
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        for k in 0..100 {
            let o = k as f32 * 0.0037;
            g.Begin(gl::QUADS);
            g.TexCoord2f(o, 0.0);
            g.Vertex2f(-1.0, -1.0);
            g.TexCoord2f(1.0 + o, 0.0);
            g.Vertex2f(1.0, -1.0);
            g.TexCoord2f(1.0 + o, 1.0);
            g.Vertex2f(1.0, 1.0);
            g.TexCoord2f(o, 1.0);
            g.Vertex2f(-1.0, 1.0);
            g.End();
        }
    }
    reset_units(g);
}

/// GL 3.2 / ARB_seamless_cube_map (not in the GL 2.1 bindings); glemu and Mesa 22 accept it.
pub const TEXTURE_CUBE_MAP_SEAMLESS: GLenum = 0x884F;

/// The seam scenes: a sphere and a cube reflecting a coarse 8² LINEAR cube map (the face
/// edges are a few pixels wide on screen). `cube_seams`: the faces keep the default REPEAT
/// wrap and seamless filtering is off, so at each face edge the spec blends in texels of
/// the face's opposite edge (§3.8.7 applied per face) — the visible seam of the seed; softpipe
/// does this, llvmpipe clamps cube maps to the edge whatever the wrap mode. `cube_seamless`:
/// GL_TEXTURE_CUBE_MAP_SEAMLESS on: the filter takes its texels across the edge from the
/// adjacent face and the seams disappear.
pub fn cube_seams(g: &Gl, w: i32, h: i32) {
    seams(g, w, h, false)
}

pub fn cube_seamless(g: &Gl, w: i32, h: i32) {
    seams(g, w, h, true)
}

fn seams(g: &Gl, w: i32, h: i32, seamless: bool) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        texture(g, gl::TEXTURE_CUBE_MAP, NAME_BASE + 100, |g| {
            cube_level(g, 0, 8, &|k, u, v| env(face_dir(k, u, v)));
            filters(g, gl::TEXTURE_CUBE_MAP, gl::LINEAR, gl::LINEAR);
        });
        if seamless {
            g.Enable(TEXTURE_CUBE_MAP_SEAMLESS);
        }
        g.Enable(gl::TEXTURE_CUBE_MAP);
        texgen_all(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.Translatef(0.013, 0.017, -5.0);
        placed(g, &m.fine_sphere, [-0.9, 0.0, 0.0], 20.0, [1.0, 1.0, 0.0]);
        placed(g, &m.cube, [1.0, 0.0, 0.0], 30.0, [1.0, 0.4, 0.0]);
        g.Disable(TEXTURE_CUBE_MAP_SEAMLESS);
    }
    reset_units(g);
}
