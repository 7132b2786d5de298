//! The texture-coordinate families of the stability pictures: sphere map (singularity, rim
//! smear, grazing angles, view dependence), cube-map ties and special directions, seams with
//! seamless off and on and λ at face edges, texgen with zero and non-unit normals.

use super::{frustum, ortho, panel, quad, texgen};
use crate::gl::{self, types::GLenum, Gl};
use crate::scenes::envmaps::{face_dir, FACES};
use crate::scenes::textures::{filters, image_2d, pixels, reset_units, texture, NAME_BASE};
use crate::scenes::{begin_frame, light, meshes, Material};

/// A 64² sphere map of rings: white at the centre (r → (0, 0, 1)), rings darkening outwards,
/// the rim red on the left half and blue on the right, so smears and rim hits stand out.
fn ring_map(g: &Gl) {
    texture(g, gl::TEXTURE_2D, NAME_BASE + 200, |g| {
        let data = pixels(64, 64, |i, j| {
            let (x, y) = ((i as f32 + 0.5) / 32.0 - 1.0, (j as f32 + 0.5) / 32.0 - 1.0);
            let r = (x * x + y * y).sqrt();
            if r > 0.85 {
                return if x < 0.0 {
                    [230, 40, 40, 255]
                } else {
                    [40, 80, 230, 255]
                };
            }
            let ring = ((r * 8.0) as i32 % 2) as u8;
            let v = 255 - (r * 200.0) as u8;
            [v, v - ring * 60, (v / 2) + ring * 100, 255]
        });
        image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 64, 64, gl::RGBA, &data);
        filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
    });
}

/// The colour of face `f`'s texel (i, j) of an `n`² face: a hue per face, a shade per texel.
fn face_texel(f: usize, i: usize, j: usize, n: usize) -> [u8; 4] {
    const HUE: [[u8; 3]; 6] = [
        [255, 40, 40],
        [40, 220, 220],
        [40, 230, 40],
        [220, 40, 220],
        [50, 80, 255],
        [235, 220, 40],
    ];
    let shade = 110 + (145 * (i + n * j) / (n * n - 1).max(1)) as u32;
    let c = HUE[f].map(|v| (v as u32 * shade / 255) as u8);
    [c[0], c[1], c[2], 255]
}

/// A cube map of `n`² faces from `face_texel`, `filter` both ways, CLAMP_TO_EDGE.
fn face_cube(g: &Gl, name: u32, n: usize, filter: GLenum) {
    texture(g, gl::TEXTURE_CUBE_MAP, name, |g| {
        for (k, &face) in FACES.iter().enumerate() {
            let data = pixels(n, n, |i, j| face_texel(k, i, j, n));
            image_2d(g, face, 0, gl::RGBA, n, n, gl::RGBA, &data);
        }
        filters(g, gl::TEXTURE_CUBE_MAP, filter, filter);
        clamp_edges(g);
    });
}

fn clamp_edges(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T, gl::TEXTURE_WRAP_R] {
            g.TexParameteri(gl::TEXTURE_CUBE_MAP, p, gl::CLAMP_TO_EDGE as i32);
        }
    }
}

/// `stab_sphere_map`: four panels of SPHERE_MAP into the ring map.
pub fn sphere_map(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        ring_map(g);
        g.Enable(gl::TEXTURE_2D);
        texgen(g, gl::SPHERE_MAP, &[gl::S, gl::T]);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);

        // 1. A triangle whose vertex normals point near the rim on three sides: the texture
        // coordinates are interpolated straight through the map's centre (the smear).
        panel(g, w, h, 2, 2, 0);
        frustum(g, 0.5);
        g.Begin(gl::TRIANGLES);
        for k in 0..3 {
            let a = (90.0 + 120.0 * k as f32).to_radians();
            let n = [0.995 * a.cos(), 0.995 * a.sin(), 0.0998];
            g.Normal3f(n[0], n[1], n[2]);
            g.Vertex3f(1.9 * a.cos() + 0.013, 1.9 * a.sin() - 0.011, -4.0);
        }
        g.End();

        // 2. A fan around the view axis: its centre vertex is on the axis (u = (0, 0, −1))
        // with n ⟂ u, so r = (0, 0, −1) and m = 0 (undefined: glemu ½, Mesa NaN → texel 0).
        panel(g, w, h, 2, 2, 1);
        frustum(g, 0.5);
        g.Begin(gl::TRIANGLE_FAN);
        g.Normal3f(1.0, 0.0, 0.0);
        g.Vertex3f(0.0, 0.0, -4.0);
        for k in 0..=8 {
            let a = (45.0 * k as f32 + 10.0).to_radians();
            g.Normal3f(0.3 * a.cos(), 0.3 * a.sin(), 0.954);
            g.Vertex3f(1.6 * a.cos(), 1.6 * a.sin(), -4.0);
        }
        g.End();

        // 3. A sphere: its silhouette is all grazing angles (the rim of the map).
        panel(g, w, h, 2, 2, 2);
        frustum(g, 0.5);
        g.Translatef(0.013, 0.011, -4.0);
        m.fine_sphere.draw_arrays(g);

        // 4. The same sphere moved off the view axis: u changes, so does the picture.
        panel(g, w, h, 2, 2, 3);
        frustum(g, 0.5);
        g.Translatef(1.1, 0.9, -4.0);
        m.fine_sphere.draw_arrays(g);
        g.Disable(gl::SCISSOR_TEST);
    }
    reset_units(g);
}

/// The tie and special directions of `stab_cube_ties`, one per quad.
fn tie_directions() -> Vec<[f32; 3]> {
    let mut v = Vec::new();
    for s in [1.0f32, -1.0] {
        v.push([s, s, 0.3 * s]);
        v.push([s, -s, 0.2]);
        v.push([0.4 * s, s, s]);
        v.push([s, 0.1, -s]);
        v.push([s, s, s]);
        v.push([s, -s, s]);
        v.push([-s, s, s]);
        v.push([-s, -s, s]);
    }
    let (nan, inf) = (f32::NAN, f32::INFINITY);
    v.extend([
        [0.0, 0.0, -0.0],
        [-0.0, 0.0, 1.0],
        [0.0, -0.0, -1.0],
        [0.0, 0.0, 0.0],
        [nan, 0.2, 0.5],
        [inf, 0.5, 0.5],
        [0.3, -inf, 0.2],
        [nan, nan, nan],
    ]);
    v
}

/// `stab_cube_ties`: each quad one constant direction through a NEAREST 2²-face cube map.
pub fn cube_ties(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.1, 0.1, 0.1, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        face_cube(g, NAME_BASE + 201, 2, gl::NEAREST);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        ortho(g, 1.0);
        let dirs = tie_directions();
        let (cols, rows) = (6, dirs.len().div_ceil(6));
        for (k, d) in dirs.iter().enumerate() {
            let (c, r) = ((k % cols) as f32, (rows - 1 - k / cols) as f32);
            let (x0, y0) = (-1.0 + 2.0 * c / cols as f32, -1.0 + 2.0 * r / rows as f32);
            let (dx, dy) = (2.0 / cols as f32, 2.0 / rows as f32);
            g.TexCoord3f(d[0], d[1], d[2]);
            quad(
                g,
                x0 + 0.1 * dx + 0.0013,
                y0 + 0.1 * dy + 0.0011,
                x0 + 0.9 * dx,
                y0 + 0.9 * dy,
                0.0,
            );
        }
    }
    reset_units(g);
}

/// `stab_cube_seams`: directions sweeping across the +X | +Z edge, seamless off and on; a
/// sphere reflecting a mipmapped cube map whose levels are coloured per level.
pub fn cube_seams(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        face_cube(g, NAME_BASE + 202, 4, gl::LINEAR);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        for (i, seamless) in [(0, false), (2, true)] {
            panel(g, w, h, 2, 2, i);
            ortho(g, 1.0);
            if seamless {
                g.Enable(TEXTURE_CUBE_MAP_SEAMLESS);
            }
            // Left edge +X major (x = 1, z = 0.7), right edge +Z major: the edge x = z is the
            // middle column; the y sweep covers the face from bottom to top.
            g.Begin(gl::QUADS);
            g.TexCoord3f(1.0, 0.9, 0.7);
            g.Vertex2f(-1.0, -1.0);
            g.TexCoord3f(0.7, 0.9, 1.0);
            g.Vertex2f(1.0, -1.0);
            g.TexCoord3f(0.7, -0.9, 1.0);
            g.Vertex2f(1.0, 1.0);
            g.TexCoord3f(1.0, -0.9, 0.7);
            g.Vertex2f(-1.0, 1.0);
            g.End();
            g.Disable(TEXTURE_CUBE_MAP_SEAMLESS);
        }
        // λ at face edges: NEAREST_MIPMAP_NEAREST, level k one flat colour.
        texture(g, gl::TEXTURE_CUBE_MAP, NAME_BASE + 203, |g| {
            const LEVEL: [[u8; 4]; 6] = [
                [255, 255, 255, 255],
                [255, 60, 60, 255],
                [60, 255, 60, 255],
                [60, 60, 255, 255],
                [255, 255, 60, 255],
                [255, 60, 255, 255],
            ];
            for (level, c) in LEVEL.iter().enumerate() {
                let n = 32 >> level;
                for &face in FACES.iter() {
                    let data = pixels(n, n, |i, j| {
                        // A faint face-direction tint so the faces are told apart.
                        let d = face_dir(
                            FACES.iter().position(|&f| f == face).unwrap_or(0),
                            (i as f32 + 0.5) / n as f32,
                            (j as f32 + 0.5) / n as f32,
                        );
                        let t = (d[0].abs() * 40.0) as u8;
                        [c[0].saturating_sub(t), c[1], c[2], 255]
                    });
                    image_2d(g, face, level as i32, gl::RGBA, n, n, gl::RGBA, &data);
                }
            }
            filters(
                g,
                gl::TEXTURE_CUBE_MAP,
                gl::NEAREST_MIPMAP_NEAREST,
                gl::NEAREST,
            );
            clamp_edges(g);
        });
        for i in [1, 3] {
            panel(g, w, h, 2, 2, i);
            frustum(g, 0.5);
            texgen(g, gl::REFLECTION_MAP, &[gl::S, gl::T, gl::R]);
            g.Translatef(0.013, 0.011, if i == 1 { -4.0 } else { -9.0 });
            g.Rotatef(30.0, 1.0, 0.5, 0.0);
            meshes().fine_sphere.draw_arrays(g);
        }
        g.Disable(gl::SCISSOR_TEST);
    }
    reset_units(g);
}

/// GL 3.2 / ARB_seamless_cube_map (not in the GL 2.1 bindings); glemu and Mesa 22 accept it.
const TEXTURE_CUBE_MAP_SEAMLESS: GLenum = 0x884F;

/// `stab_texgen_normals`: zero normals through three texgen modes; non-unit normals lit.
pub fn texgen_normals(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        face_cube(g, NAME_BASE + 201, 2, gl::NEAREST);
        for (i, mode) in [
            (0, gl::NORMAL_MAP),
            (1, gl::REFLECTION_MAP),
            (2, gl::SPHERE_MAP),
        ] {
            panel(g, w, h, 3, 2, i);
            frustum(g, 0.5);
            reset_units(g);
            if mode == gl::SPHERE_MAP {
                ring_map(g);
                g.Enable(gl::TEXTURE_2D);
                texgen(g, mode, &[gl::S, gl::T]);
            } else {
                g.BindTexture(gl::TEXTURE_CUBE_MAP, NAME_BASE + 201);
                g.Enable(gl::TEXTURE_CUBE_MAP);
                texgen(g, mode, &[gl::S, gl::T, gl::R]);
            }
            g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
            // A quad on the view axis and one off it, both with n = 0.
            g.Normal3f(0.0, 0.0, 0.0);
            quad(g, -0.9, -0.9, 0.3, 0.3, -4.0);
            quad(g, 0.8, 0.8, 1.8, 1.8, -4.0);
        }
        reset_units(g);
        g.Normal3f(0.0, 0.0, 1.0);
        light(g, gl::LIGHT0, gl::POSITION, [0.3, 0.5, 1.0, 0.0]);
        Material::new(
            [0.1, 0.1, 0.1, 1.0],
            [0.45, 0.45, 0.5, 1.0],
            [0.4, 0.4, 0.4, 1.0],
            20.0,
        )
        .apply(g, gl::FRONT);
        for (i, scale, cap) in [
            (3, [0.5, 0.5, 0.5], None),
            (4, [0.5, 0.5, 0.5], Some(gl::NORMALIZE)),
            (5, [0.5, 0.5, 1.0], Some(gl::RESCALE_NORMAL)),
        ] {
            panel(g, w, h, 3, 2, i);
            frustum(g, 0.5);
            g.Enable(gl::LIGHTING);
            g.Enable(gl::LIGHT0);
            g.Enable(gl::DEPTH_TEST);
            if let Some(c) = cap {
                g.Enable(c);
            }
            g.Translatef(0.013, 0.011, -2.2);
            g.Rotatef(35.0, 1.0, 0.0, 0.0);
            g.Scalef(scale[0], scale[1], scale[2]);
            m.fine_sphere.draw_arrays(g);
            for c in [
                gl::NORMALIZE,
                gl::RESCALE_NORMAL,
                gl::LIGHTING,
                gl::LIGHT0,
                gl::DEPTH_TEST,
            ] {
                g.Disable(c);
            }
        }
        g.Disable(gl::SCISSOR_TEST);
    }
    reset_units(g);
}
