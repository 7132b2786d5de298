//! Shadow mapping with depth textures, the fixed-function way (the Red Book's shadowmap.c,
//! MuJoCo's shadows). Two scenes differ only in how the depth map is made:
//! - `shadow_map`: the light's depth pass goes into a DEPTH_COMPONENT24 texture attached to a
//!   framebuffer object (with an RGBA8 colour renderbuffer beside it, colour writes off);
//! - `shadow_copy`: the depth pass goes into the window's depth buffer and
//!   glCopyTexImage2D(DEPTH_COMPONENT24) copies it into the texture, as shadowmap.c does.
//!
//! Then the camera's pass, twice over the same geometry: an ambient-only pass, and a
//! diffuse + specular pass added on top (blend ONE, ONE; depth LEQUAL, no depth writes) with
//! the depth texture on unit 1: EYE_LINEAR texgen on S, T, R and Q with identity planes given
//! under the camera's view matrix (so the coordinates are world positions), the texture
//! matrix = bias · light projection · light view, TEXTURE_COMPARE_MODE =
//! COMPARE_R_TO_TEXTURE, TEXTURE_COMPARE_FUNC = LEQUAL, DEPTH_TEXTURE_MODE = LUMINANCE,
//! NEAREST, MODULATE: a fragment the light sees gets its direct light, a shadowed one only
//! the ambient pass. Unit 0 carries the checker on the floor (OBJECT_LINEAR).
//!
//! The depth pass uses glPolygonOffset(2, 4) so lit surfaces do not shadow themselves; the
//! depth map is SIZE² whatever the window size (at most the window's size for `shadow_copy`).

use super::fbo::complete;
use super::textures::{checker, filters, image_2d, object_linear, reset_units, texture, NAME_BASE};
use super::{begin_frame, light, meshes, Material};
use crate::gl::{self, Gl};
use std::sync::Mutex;

/// The depth map's size.
const SIZE: i32 = 512;
const LIGHT_POS: [f32; 3] = [2.5, 5.0, 2.0];
const LIGHT_AT: [f32; 3] = [0.0, -0.5, 0.0];
const EYE: [f32; 3] = [0.3, 2.7, 7.2];
const EYE_AT: [f32; 3] = [0.0, -0.7, 0.0];

#[derive(Clone, Copy, PartialEq)]
enum Source {
    Framebuffer,
    CopyTexImage,
}

pub fn shadow_map(g: &Gl, w: i32, h: i32) {
    scene(g, w, h, Source::Framebuffer)
}

pub fn shadow_copy(g: &Gl, w: i32, h: i32) {
    scene(g, w, h, Source::CopyTexImage)
}

/// The framebuffer and depth texture of `shadow_map`, made once per context.
static TARGET: Mutex<Option<(u32, u32)>> = Mutex::new(None);

/// The `shadow_map` framebuffer (bound on return) and its depth texture.
unsafe fn depth_target(g: &Gl) -> (u32, u32) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let mut t = TARGET.lock().unwrap_or_else(|e| e.into_inner());
        if let Some((fb, tex)) = *t {
            if g.IsFramebuffer(fb) == gl::TRUE {
                g.BindFramebuffer(gl::FRAMEBUFFER, fb);
                return (fb, tex);
            }
        }
        let (mut fb, mut rb, mut tex) = (0u32, 0u32, 0u32);
        g.GenFramebuffers(1, &mut fb);
        g.GenRenderbuffers(1, &mut rb);
        g.GenTextures(1, &mut tex);
        g.BindTexture(gl::TEXTURE_2D, tex);
        g.TexImage2D(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24 as i32, SIZE, SIZE, 0, gl::DEPTH_COMPONENT, gl::UNSIGNED_INT, std::ptr::null());
        shadow_parameters(g);
        g.BindRenderbuffer(gl::RENDERBUFFER, rb);
        g.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, SIZE, SIZE);
        g.BindRenderbuffer(gl::RENDERBUFFER, 0);
        g.BindFramebuffer(gl::FRAMEBUFFER, fb);
        g.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rb);
        g.FramebufferTexture2D(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::TEXTURE_2D, tex, 0);
        complete(g, "of the shadow map (DEPTH_COMPONENT24 texture + RGBA8 renderbuffer)");
        *t = Some((fb, tex));
        (fb, tex)
    }
}

/// NEAREST, CLAMP_TO_EDGE, R compared LEQUAL to the texel, the result as luminance.
unsafe fn shadow_parameters(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        filters(g, gl::TEXTURE_2D, gl::NEAREST, gl::NEAREST);
        for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T] {
            g.TexParameteri(gl::TEXTURE_2D, p, gl::CLAMP_TO_EDGE as i32);
        }
        g.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_MODE, gl::COMPARE_R_TO_TEXTURE as i32);
        g.TexParameteri(gl::TEXTURE_2D, gl::TEXTURE_COMPARE_FUNC, gl::LEQUAL as i32);
        g.TexParameteri(gl::TEXTURE_2D, gl::DEPTH_TEXTURE_MODE, gl::LUMINANCE as i32);
    }
}

/// The `shadow_copy` depth texture (bound on return), made once per context.
unsafe fn copy_texture(g: &Gl) -> u32 {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let name = NAME_BASE + 131;
        texture(g, gl::TEXTURE_2D, name, |g| shadow_parameters(g));
        name
    }
}

/// gluLookAt's matrix, column-major for glMultMatrixf.
fn look_at(eye: [f32; 3], at: [f32; 3], up: [f32; 3]) -> [f32; 16] {
    let norm = |v: [f32; 3]| {
        let l = (v[0] * v[0] + v[1] * v[1] + v[2] * v[2]).sqrt();
        [v[0] / l, v[1] / l, v[2] / l]
    };
    let cross = |a: [f32; 3], b: [f32; 3]| [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
    let dot = |a: [f32; 3], b: [f32; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let f = norm([at[0] - eye[0], at[1] - eye[1], at[2] - eye[2]]);
    let s = norm(cross(f, up));
    let u = cross(s, f);
    [
        s[0], u[0], -f[0], 0.0,
        s[1], u[1], -f[1], 0.0,
        s[2], u[2], -f[2], 0.0,
        -dot(s, eye), -dot(u, eye), dot(f, eye), 1.0,
    ]
}

/// glFrustum for `fovy` degrees, `aspect`, near and far, on the current matrix.
unsafe fn frustum(g: &Gl, fovy: f64, aspect: f64, near: f64, far: f64) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let top = near * (fovy.to_radians() / 2.0).tan();
        g.Frustum(-top * aspect, top * aspect, -top, top, near, far);
    }
}

/// The light's projection and view on the current matrix.
unsafe fn light_transform(g: &Gl) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        frustum(g, 62.0, 1.0, 2.5, 11.0);
        g.MultMatrixf(look_at(LIGHT_POS, LIGHT_AT, [0.0, 1.0, 0.0]).as_ptr());
    }
}

/// The floor (checker on unit 0 when `textured`), a torus, a sphere and a cube, in world
/// coordinates under the current modelview.
unsafe fn geometry(g: &Gl, textured: bool) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let m = meshes();
        let grey = Material::new([1.0, 1.0, 1.0, 1.0], [0.85, 0.85, 0.8, 1.0], [0.3, 0.3, 0.3, 1.0], 16.0);
        grey.apply(g, gl::FRONT);
        if textured {
            g.ActiveTexture(gl::TEXTURE0);
            texture(g, gl::TEXTURE_2D, NAME_BASE + 130, |g| {
                image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 64, 64, gl::RGBA, &checker(64));
                filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
            });
            g.Enable(gl::TEXTURE_2D);
            object_linear(g, [0.4, 0.0, 0.0, 0.013], [0.0, 0.4, 0.0, 0.007]);
        }
        g.PushMatrix();
        g.Translatef(0.0, -1.0, 0.0);
        g.Rotatef(-90.0, 1.0, 0.0, 0.0);
        m.floor.draw_arrays(g);
        g.PopMatrix();
        if textured {
            g.ActiveTexture(gl::TEXTURE0);
            g.Disable(gl::TEXTURE_2D);
            g.Disable(gl::TEXTURE_GEN_S);
            g.Disable(gl::TEXTURE_GEN_T);
        }
        Material::new([1.0, 0.5, 0.3, 1.0], [0.9, 0.45, 0.25, 1.0], [0.6, 0.6, 0.6, 1.0], 40.0).apply(g, gl::FRONT);
        g.PushMatrix();
        g.Translatef(-0.7, 0.1, 0.2);
        g.Rotatef(60.0, 1.0, 0.2, 0.0);
        m.fine_torus.draw_arrays(g);
        g.PopMatrix();
        Material::new([0.3, 0.5, 1.0, 1.0], [0.3, 0.5, 0.95, 1.0], [0.6, 0.6, 0.6, 1.0], 40.0).apply(g, gl::FRONT);
        g.PushMatrix();
        g.Translatef(1.0, -0.35, 0.6);
        g.Scalef(0.6, 0.6, 0.6);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();
        Material::new([0.4, 0.9, 0.4, 1.0], [0.35, 0.8, 0.35, 1.0], [0.2, 0.2, 0.2, 1.0], 10.0).apply(g, gl::FRONT);
        g.PushMatrix();
        g.Translatef(0.5, -0.55, -1.1);
        g.Rotatef(25.0, 0.0, 1.0, 0.0);
        g.Scalef(0.6, 0.6, 0.6);
        m.cube.draw_arrays(g);
        g.PopMatrix();
    }
}

/// The depth pass from the light into the bound framebuffer's SIZE² (or `size`²) corner.
unsafe fn depth_pass(g: &Gl, size: i32) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        g.Viewport(0, 0, size, size);
        g.ColorMask(gl::FALSE, gl::FALSE, gl::FALSE, gl::FALSE);
        g.Disable(gl::LIGHTING);
        g.Enable(gl::DEPTH_TEST);
        g.DepthFunc(gl::LESS);
        g.Clear(gl::DEPTH_BUFFER_BIT);
        g.Enable(gl::POLYGON_OFFSET_FILL);
        g.PolygonOffset(2.0, 4.0);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        light_transform(g);
        geometry(g, false);
        g.Disable(gl::POLYGON_OFFSET_FILL);
        g.ColorMask(gl::TRUE, gl::TRUE, gl::TRUE, gl::TRUE);
    }
}

fn scene(g: &Gl, w: i32, h: i32, source: Source) {
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        // The depth map.
        let depth_tex = match source {
            Source::Framebuffer => {
                begin_frame(g, w, h, [0.1, 0.1, 0.12, 1.0]);
                reset_units(g);
                let (_, tex) = depth_target(g);
                depth_pass(g, SIZE);
                g.BindFramebuffer(gl::FRAMEBUFFER, 0);
                tex
            }
            Source::CopyTexImage => {
                begin_frame(g, w, h, [0.1, 0.1, 0.12, 1.0]);
                reset_units(g);
                let size = SIZE.min(w).min(h);
                depth_pass(g, size);
                g.ActiveTexture(gl::TEXTURE1);
                let tex = copy_texture(g);
                g.CopyTexImage2D(gl::TEXTURE_2D, 0, gl::DEPTH_COMPONENT24, 0, 0, size, size, 0);
                g.BindTexture(gl::TEXTURE_2D, 0);
                g.ActiveTexture(gl::TEXTURE0);
                tex
            }
        };

        // The camera's view.
        begin_frame(g, w, h, [0.1, 0.1, 0.12, 1.0]);
        reset_units(g);
        g.MatrixMode(gl::PROJECTION);
        g.LoadIdentity();
        frustum(g, 40.0, w as f64 / h as f64, 1.0, 20.0);
        g.MatrixMode(gl::MODELVIEW);
        g.LoadIdentity();
        g.MultMatrixf(look_at(EYE, EYE_AT, [0.0, 1.0, 0.0]).as_ptr());
        light(g, gl::LIGHT0, gl::POSITION, [LIGHT_POS[0], LIGHT_POS[1], LIGHT_POS[2], 1.0]);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::NORMALIZE);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.0f32, 0.0, 0.0, 1.0].as_ptr());

        // Ambient only.
        light(g, gl::LIGHT0, gl::AMBIENT, [0.22, 0.22, 0.25, 1.0]);
        light(g, gl::LIGHT0, gl::DIFFUSE, [0.0, 0.0, 0.0, 1.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [0.0, 0.0, 0.0, 1.0]);
        geometry(g, true);

        // Direct light where the light sees the fragment: the depth texture on unit 1.
        light(g, gl::LIGHT0, gl::AMBIENT, [0.0, 0.0, 0.0, 1.0]);
        light(g, gl::LIGHT0, gl::DIFFUSE, [0.85, 0.82, 0.75, 1.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [0.5, 0.5, 0.5, 1.0]);
        g.ActiveTexture(gl::TEXTURE1);
        g.BindTexture(gl::TEXTURE_2D, depth_tex);
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        // Identity eye planes under the camera's view matrix: (s, t, r, q) = world position.
        for (coord, gen, plane) in [
            (gl::S, gl::TEXTURE_GEN_S, [1.0f32, 0.0, 0.0, 0.0]),
            (gl::T, gl::TEXTURE_GEN_T, [0.0, 1.0, 0.0, 0.0]),
            (gl::R, gl::TEXTURE_GEN_R, [0.0, 0.0, 1.0, 0.0]),
            (gl::Q, gl::TEXTURE_GEN_Q, [0.0, 0.0, 0.0, 1.0]),
        ] {
            g.TexGeni(coord, gl::TEXTURE_GEN_MODE, gl::EYE_LINEAR as i32);
            g.TexGenfv(coord, gl::EYE_PLANE, plane.as_ptr());
            g.Enable(gen);
        }
        g.MatrixMode(gl::TEXTURE);
        g.LoadIdentity();
        g.Translatef(0.5, 0.5, 0.5);
        g.Scalef(0.5, 0.5, 0.5);
        light_transform(g);
        g.MatrixMode(gl::MODELVIEW);
        g.ActiveTexture(gl::TEXTURE0);
        g.Enable(gl::BLEND);
        g.BlendFunc(gl::ONE, gl::ONE);
        g.DepthFunc(gl::LEQUAL);
        g.DepthMask(gl::FALSE);
        geometry(g, true);
        g.DepthMask(gl::TRUE);
        g.ActiveTexture(gl::TEXTURE1);
        g.BindTexture(gl::TEXTURE_2D, 0);
        g.ActiveTexture(gl::TEXTURE0);
        g.LightModelfv(gl::LIGHT_MODEL_AMBIENT, [0.2f32, 0.2, 0.2, 1.0].as_ptr());
        light(g, gl::LIGHT0, gl::AMBIENT, [0.0, 0.0, 0.0, 1.0]);
        light(g, gl::LIGHT0, gl::DIFFUSE, [1.0, 1.0, 1.0, 1.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [1.0, 1.0, 1.0, 1.0]);
    }
    reset_units(g);
}
