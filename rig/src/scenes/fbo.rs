//! `fbo_chain`: render to texture and back, the way offscreen renderers (MuJoCo's Renderer,
//! thumbnailers, post-processing) use framebuffer objects on OSMesa. One frame:
//! 1. framebuffer A — an RGBA8 w×h texture and a DEPTH_COMPONENT24 renderbuffer — gets a lit,
//!    textured scene: a checker floor and a torus and sphere with the checker through
//!    OBJECT_LINEAR texgen, MODULATEd with smooth lighting (specular too), depth tested;
//! 2. framebuffer B — an RGBA8 w×h renderbuffer, no depth — gets A's texture on a slightly
//!    rotated, shrunk quad (LINEAR, MODULATE with a vertex-colour gradient) and an upright
//!    inset at a third of the size (LINEAR minification) in the top right corner;
//! 3. glBlitFramebuffer copies B to the window 1:1 (NEAREST), and glReadPixels reads B back
//!    into client memory, as an offscreen renderer hands its frame to the application.
//!
//! The objects are made once per context (fixed names would be an error for
//! ARB_framebuffer_object, so generated names are kept with the size they were made for and
//! checked with glIsFramebuffer), so a benchmark frame times drawing, not allocation.

use super::textures::{checker, filters, image_2d, object_linear, reset_units, texture, NAME_BASE};
use super::{begin_frame, light, meshes, perspective, Material};
use crate::gl::{self, Gl};
use std::sync::Mutex;

/// The framebuffer objects of one context: A (texture + depth) and B (colour renderbuffer).
#[derive(Clone, Copy)]
struct Targets {
    size: (i32, i32),
    fb_a: u32,
    tex_a: u32,
    fb_b: u32,
}

static TARGETS: Mutex<Option<Targets>> = Mutex::new(None);
/// Client memory glReadPixels reads B into (kept between frames).
static READBACK: Mutex<Vec<u8>> = Mutex::new(Vec::new());

fn targets(g: &Gl, w: i32, h: i32) -> Targets {
    let mut t = TARGETS.lock().unwrap_or_else(|e| e.into_inner());
    if let Some(x) = *t {
        // SAFETY: GL calls on the context the harness made current; every pointer passed points to
        // live local data of the length the call reads.
        if x.size == (w, h) && unsafe { g.IsFramebuffer(x.fb_a) } == gl::TRUE {
            return x;
        }
    }
    // SAFETY: make_targets' contract: GL calls on the context the harness made current; every
    // pointer passed points to live local data of the length the call reads.
    let x = unsafe { make_targets(g, w, h) };
    *t = Some(x);
    x
}

/// Makes A and B; panics (naming the status) when either is not complete, so a broken
/// framebuffer never passes for a drawn frame.
unsafe fn make_targets(g: &Gl, w: i32, h: i32) -> Targets {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let (mut fbs, mut rbs, mut tex) = ([0u32; 2], [0u32; 2], 0u32);
        g.GenFramebuffers(2, fbs.as_mut_ptr());
        g.GenRenderbuffers(2, rbs.as_mut_ptr());
        g.GenTextures(1, &mut tex);
        g.BindTexture(gl::TEXTURE_2D, tex);
        g.TexImage2D(gl::TEXTURE_2D, 0, gl::RGBA8 as i32, w, h, 0, gl::RGBA, gl::UNSIGNED_BYTE, std::ptr::null());
        filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        for p in [gl::TEXTURE_WRAP_S, gl::TEXTURE_WRAP_T] {
            g.TexParameteri(gl::TEXTURE_2D, p, gl::CLAMP_TO_EDGE as i32);
        }
        g.BindTexture(gl::TEXTURE_2D, 0);
        g.BindRenderbuffer(gl::RENDERBUFFER, rbs[0]);
        g.RenderbufferStorage(gl::RENDERBUFFER, gl::DEPTH_COMPONENT24, w, h);
        g.BindRenderbuffer(gl::RENDERBUFFER, rbs[1]);
        g.RenderbufferStorage(gl::RENDERBUFFER, gl::RGBA8, w, h);
        g.BindRenderbuffer(gl::RENDERBUFFER, 0);
        g.BindFramebuffer(gl::FRAMEBUFFER, fbs[0]);
        g.FramebufferTexture2D(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::TEXTURE_2D, tex, 0);
        g.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::DEPTH_ATTACHMENT, gl::RENDERBUFFER, rbs[0]);
        complete(g, "A (RGBA8 texture + DEPTH_COMPONENT24 renderbuffer)");
        g.BindFramebuffer(gl::FRAMEBUFFER, fbs[1]);
        g.FramebufferRenderbuffer(gl::FRAMEBUFFER, gl::COLOR_ATTACHMENT0, gl::RENDERBUFFER, rbs[1]);
        complete(g, "B (RGBA8 renderbuffer)");
        g.BindFramebuffer(gl::FRAMEBUFFER, 0);
        Targets { size: (w, h), fb_a: fbs[0], tex_a: tex, fb_b: fbs[1] }
    }
}

/// Panics unless the bound framebuffer is complete.
pub(super) unsafe fn complete(g: &Gl, what: &str) {
    // SAFETY: GL calls on the context the harness made current (this function's contract); every
    // pointer passed points to live local data of the length the call reads.
    unsafe {
        let s = g.CheckFramebufferStatus(gl::FRAMEBUFFER);
        assert_eq!(s, gl::FRAMEBUFFER_COMPLETE, "framebuffer {what} is not complete: 0x{s:04x}");
    }
}

pub fn fbo_chain(g: &Gl, w: i32, h: i32) {
    let t = targets(g, w, h);
    let m = meshes();
    // SAFETY: GL calls on the context the harness made current; every pointer passed points to live
    // local data of the length the call reads.
    unsafe {
        // 1. The lit, textured scene into A.
        g.BindFramebuffer(gl::FRAMEBUFFER, t.fb_a);
        begin_frame(g, w, h, [0.08, 0.1, 0.16, 1.0]);
        reset_units(g);
        perspective(g, 40.0, w as f64 / h as f64, 1.0, 20.0);
        light(g, gl::LIGHT0, gl::POSITION, [0.4, 1.0, 0.8, 0.0]);
        light(g, gl::LIGHT0, gl::SPECULAR, [1.0, 1.0, 1.0, 1.0]);
        g.Enable(gl::LIGHTING);
        g.Enable(gl::LIGHT0);
        g.Enable(gl::DEPTH_TEST);
        g.Enable(gl::NORMALIZE);
        texture(g, gl::TEXTURE_2D, NAME_BASE + 120, |g| {
            image_2d(g, gl::TEXTURE_2D, 0, gl::RGBA, 64, 64, gl::RGBA, &checker(64));
            filters(g, gl::TEXTURE_2D, gl::LINEAR, gl::LINEAR);
        });
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        object_linear(g, [0.5, 0.0, 0.0, 0.013], [0.0, 0.5, 0.0, 0.007]);
        Material::new([0.25, 0.25, 0.25, 1.0], [0.9, 0.9, 0.9, 1.0], [0.5, 0.5, 0.5, 1.0], 24.0).apply(g, gl::FRONT);
        g.Translatef(0.011, -0.3, -6.0);
        g.PushMatrix();
        g.Translatef(0.0, -0.9, 0.0);
        g.Rotatef(-75.0, 1.0, 0.0, 0.0);
        m.floor.draw_arrays(g);
        g.PopMatrix();
        g.PushMatrix();
        g.Translatef(-0.8, 0.1, 0.3);
        g.Rotatef(35.0, 1.0, 0.3, 0.0);
        m.fine_torus.draw_arrays(g);
        g.PopMatrix();
        g.PushMatrix();
        g.Translatef(1.1, 0.0, -0.4);
        g.Scalef(0.7, 0.7, 0.7);
        m.fine_sphere.draw_arrays(g);
        g.PopMatrix();
        reset_units(g);

        // 2. A's texture on two quads into B.
        g.BindFramebuffer(gl::FRAMEBUFFER, t.fb_b);
        begin_frame(g, w, h, [0.2, 0.18, 0.15, 1.0]);
        g.BindTexture(gl::TEXTURE_2D, t.tex_a);
        g.Enable(gl::TEXTURE_2D);
        g.TexEnvi(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, gl::MODULATE as i32);
        g.PushMatrix();
        g.Rotatef(6.0, 0.0, 0.0, 1.0);
        g.Scalef(0.86, 0.86, 1.0);
        g.Begin(gl::QUADS);
        for (s, tc, c) in [(0.0, 0.0, [1.0, 0.9, 0.8]), (1.0, 0.0, [0.9, 1.0, 0.9]), (1.0, 1.0, [0.8, 0.9, 1.0]), (0.0, 1.0, [1.0, 1.0, 1.0])] {
            g.Color3f(c[0], c[1], c[2]);
            g.TexCoord2f(s, tc);
            g.Vertex2f(2.0 * s - 1.0, 2.0 * tc - 1.0);
        }
        g.End();
        g.PopMatrix();
        g.Color3f(1.0, 1.0, 1.0);
        g.Begin(gl::QUADS);
        for (s, tc) in [(0.0f32, 0.0f32), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            g.TexCoord2f(s, tc);
            g.Vertex2f(0.31 + 0.62 * s, 0.31 + 0.62 * tc);
        }
        g.End();
        g.Disable(gl::TEXTURE_2D);
        g.BindTexture(gl::TEXTURE_2D, 0);

        // 3. B to the window, and B back to client memory.
        g.BindFramebuffer(gl::READ_FRAMEBUFFER, t.fb_b);
        g.BindFramebuffer(gl::DRAW_FRAMEBUFFER, 0);
        g.BlitFramebuffer(0, 0, w, h, 0, 0, w, h, gl::COLOR_BUFFER_BIT, gl::NEAREST);
        let mut rb = READBACK.lock().unwrap_or_else(|e| e.into_inner());
        rb.resize(w as usize * h as usize * 4, 0);
        g.PixelStorei(gl::PACK_ALIGNMENT, 4);
        g.ReadPixels(0, 0, w, h, gl::RGBA, gl::UNSIGNED_BYTE, rb.as_mut_ptr().cast());
        g.BindFramebuffer(gl::FRAMEBUFFER, 0);
    }
}
