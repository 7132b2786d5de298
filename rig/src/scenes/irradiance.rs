//! Scenes built on glemu's environment-map tools (`glemu::envmap`, pure Rust): the maps are
//! computed once per process and uploaded through whichever libOSMesa is under test.
//!
//! - `irradiance`: diffuse objects lit only by the environment — a cube map of irradiance
//!   looked up with NORMAL_MAP texgen and MODULATEd with the object colour; the left sphere
//!   uses the 9-term spherical-harmonics map (Ramamoorthi–Hanrahan), the right one the
//!   brute-force sum over every texel, the torus the SH9 map again. The texture matrix turns
//!   eye-space normals back into world directions (the inverse of the view rotation).
//! - `paraboloid`: a mirror sphere through a dual-paraboloid map in fixed function (the
//!   Heidrich–Seidel method): REFLECTION_MAP texgen, a texture matrix that maps r to the
//!   front (or back) paraboloid image's (s, t, q), two passes, each image masked to its disc
//!   by alpha and the alpha test (CLAMP_TO_BORDER with a transparent border outside).

use super::envmaps::{edge_clamp, env, FACES};
use super::textures::{filters, image_2d, reset_units, texture, NAME_BASE};
use super::{begin_frame, meshes, perspective};
use crate::gl::{self, Gl};
use glemu::envmap::{self, CubeMap, EnvImage};
use std::sync::OnceLock;

/// The analytic environment of `envmaps::env` as a float cube map.
fn env_cube(size: u32) -> CubeMap {
    CubeMap::from_fn(size, |d| env(d).map(|v| v as f32 / 255.0))
}

struct Maps {
    sh9: CubeMap,
    brute: CubeMap,
    front: EnvImage,
    back: EnvImage,
}

fn maps() -> &'static Maps {
    static M: OnceLock<Maps> = OnceLock::new();
    M.get_or_init(|| {
        let src = env_cube(32);
        let p = envmap::conversions::cube_to_paraboloid(&env_cube(64), 128, 2);
        // Alpha 1 inside the paraboloid's disc, 0 outside (the mask of each pass).
        let mask = crate::chart::env::disc_alpha;
        Maps {
            sh9: envmap::sh9::irradiance_sh9(&src, 16),
            brute: envmap::irradiance::irradiance_brute_force(&src, 16),
            front: mask(p.front),
            back: mask(p.back),
        }
    })
}

fn upload_cube(g: &Gl, cube: &CubeMap) {
    for (k, &face) in FACES.iter().enumerate() {
        let img = &cube.faces[k];
        image_2d(g, face, 0, gl::RGBA, img.width as usize, img.height as usize, gl::RGBA, &img.to_rgba8());
    }
    filters(g, gl::TEXTURE_CUBE_MAP, gl::LINEAR, gl::LINEAR);
    edge_clamp(g);
}

fn normal_map(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        for (c, cap) in [(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T), (gl::R, gl::TEXTURE_GEN_R)] {
            g.TexGeni(c, gl::TEXTURE_GEN_MODE, gl::NORMAL_MAP as i32);
            g.Enable(cap);
        }
    }
}

pub fn irradiance(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let m = meshes();
    let maps = maps();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::TEXTURE_CUBE_MAP);
        normal_map(g);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        // View: a rotation about x; the texture matrix undoes it for the normals.
        g.MatrixMode(gl::TEXTURE);
        g.LoadIdentity();
        g.Rotatef(-15.0, 1.0, 0.0, 0.0);
        g.MatrixMode(gl::MODELVIEW);
        g.Translatef(0.013, 0.021, -6.0);
        g.Rotatef(15.0, 1.0, 0.0, 0.0);
        let objects: [(u32, &CubeMap, [f32; 3], [f32; 4], bool); 3] = [
            (NAME_BASE + 110, &maps.sh9, [-1.05, 0.45, 0.0], [0.95, 0.95, 0.95, 1.0], false),
            (NAME_BASE + 111, &maps.brute, [1.05, 0.45, 0.0], [0.95, 0.95, 0.95, 1.0], false),
            (NAME_BASE + 110, &maps.sh9, [0.0, -0.85, 0.4], [0.9, 0.6, 0.3, 1.0], true),
        ];
        for (name, cube, at, color, torus) in objects {
            texture(g, gl::TEXTURE_CUBE_MAP, name, |g| upload_cube(g, cube));
            g.Color4fv(color.as_ptr());
            g.PushMatrix();
            g.Translatef(at[0], at[1], at[2]);
            if torus {
                g.Rotatef(60.0, 1.0, 0.0, 0.0);
                m.fine_torus.draw_arrays(g);
            } else {
                g.Scalef(0.8, 0.8, 0.8);
                g.Enable(gl::NORMALIZE);
                m.fine_sphere.draw_arrays(g);
                g.Disable(gl::NORMALIZE);
            }
            g.PopMatrix();
        }
    }
    reset_units(g);
}

pub fn paraboloid(g: &Gl, w: i32, h: i32) {
    begin_frame(g, w, h, [0.0, 0.0, 0.0, 1.0]);
    reset_units(g);
    let maps = maps();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        perspective(g, 45.0, w as f64 / h as f64, 1.0, 20.0);
        g.Enable(gl::DEPTH_TEST);
        g.DepthFunc(gl::LEQUAL);
        g.Enable(gl::ALPHA_TEST);
        g.AlphaFunc(gl::GREATER, 0.5);
        g.Enable(gl::TEXTURE_2D);
        for (c, cap) in [(gl::S, gl::TEXTURE_GEN_S), (gl::T, gl::TEXTURE_GEN_T), (gl::R, gl::TEXTURE_GEN_R)] {
            g.TexGeni(c, gl::TEXTURE_GEN_MODE, gl::REFLECTION_MAP as i32);
            g.Enable(cap);
        }
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::REPLACE as i32);
        g.Translatef(0.011, 0.017, -4.0);
        for (k, (front, img)) in [(true, &maps.front), (false, &maps.back)].into_iter().enumerate() {
            texture(g, gl::TEXTURE_2D, NAME_BASE + 120 + k as u32, |g| {
                image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, img.width as usize, img.height as usize, gl::RGBA, &img.to_rgba8());
                filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
                for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T] {
                    g.TexParameteri(gl::TEXTURE_2D, p, gl::CLAMP_TO_BORDER as i32);
                }
                g.TexParameterfv(gl::TEXTURE_2D, gl::TEXTURE_BORDER_COLOR, [0.0f32; 4].as_ptr());
            });
            g.MatrixMode(gl::TEXTURE);
            g.LoadMatrixf(envmap::maps::paraboloid_texture_matrix(front).as_ptr());
            g.MatrixMode(gl::MODELVIEW);
            meshes().fine_sphere.draw_arrays(g);
        }
    }
    reset_units(g);
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        g.Disable(gl::ALPHA_TEST);
        g.DepthFunc(gl::LESS);
    }
}
