//! examples/typed_scene.rs on the raw API: the same lit, textured, accumulated scene
//! through `glemu::Context`, `Cmd`, `P4` and GL's `u32` enums, errors read from the GL
//! error flag. Kept beside the typed program to show what the typed API replaces
//! (tests/core/typed.rs checks both give the same bytes).
//!
//! ```text
//! cargo run --release --example raw_scene
//! ```

use glemu::gl_enums as gl;
use glemu::{Cmd, Context, ContextConfig, P4};

/// Texture, lights, material and the quad's display list; returns the list.
pub fn setup(c: &mut Context, size: i32) -> u32 {
    let mut texels = Vec::new();
    for i in 0..64 {
        texels.extend_from_slice(if (i % 8 + i / 8) % 2 == 0 { &[255, 140, 0, 255] } else { &[30, 60, 200, 255] });
    }
    let mut tex = [0u32; 1];
    c.gen_textures(1, &mut tex);
    c.submit(Cmd::BindTexture(gl::TEXTURE_2D, tex[0]));
    c.tex_image(2, gl::TEXTURE_2D, 0, gl::RGBA8 as i32, 8, 8, 0, gl::RGBA, gl::UNSIGNED_BYTE, Some(&texels));
    c.submit(Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER, P4::I([gl::NEAREST as i32, 0, 0, 0]), false));
    c.submit(Cmd::TexParameter(gl::TEXTURE_2D, gl::TEXTURE_MAG_FILTER, P4::I([gl::NEAREST as i32, 0, 0, 0]), false));
    c.submit(Cmd::TexEnv { target: gl::TEXTURE_ENV, pname: gl::TEXTURE_ENV_MODE, p: P4::I([gl::MODULATE as i32, 0, 0, 0]), vector: false });

    c.submit(Cmd::Viewport(0, 0, size, size));
    for cap in [gl::DEPTH_TEST, gl::LIGHTING, gl::LIGHT0, gl::TEXTURE_2D] {
        c.submit(Cmd::Enable(cap));
    }
    c.submit(Cmd::Light(gl::LIGHT0, gl::POSITION, P4::F([1.0, 1.0, 2.0, 0.0])));
    c.submit(Cmd::Material(gl::FRONT_AND_BACK, gl::AMBIENT_AND_DIFFUSE, P4::F([0.8, 0.8, 0.8, 1.0])));
    c.submit(Cmd::ClearColor([0.1, 0.1, 0.1, 1.0]));
    c.submit(Cmd::ClearAccum([0.0; 4]));
    c.submit(Cmd::Clear(gl::ACCUM_BUFFER_BIT));

    let list = c.gen_lists(1);
    c.new_list(list, gl::COMPILE);
    c.submit(Cmd::Begin(gl::QUADS));
    c.submit(Cmd::Normal([0.0, 0.0, 1.0]));
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        c.submit(Cmd::TexCoord(gl::TEXTURE0, [s, t, 0.0, 1.0]));
        c.submit(Cmd::Vertex([2.0 * s - 1.0, 2.0 * t - 1.0, 0.0, 1.0]));
    }
    c.submit(Cmd::End);
    c.end_list();
    list
}

/// One pass, moved by `jitter` pixels, added to the accumulation buffer with `weight`.
pub fn pass(c: &mut Context, size: i32, list: u32, jitter: [f32; 2], weight: f32) {
    c.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT));
    c.submit(Cmd::MatrixMode(gl::PROJECTION));
    c.submit(Cmd::LoadIdentity);
    c.submit(Cmd::Translate([2.0 * jitter[0] / size as f32, 2.0 * jitter[1] / size as f32, 0.0]));
    c.submit(Cmd::Frustum([-0.6, 0.6, -0.6, 0.6, 1.0, 10.0]));
    c.submit(Cmd::MatrixMode(gl::MODELVIEW));
    c.submit(Cmd::LoadIdentity);
    c.submit(Cmd::Translate([0.0, 0.0, -2.5]));
    c.submit(Cmd::Rotate(-35.0, [1.0, 0.0, 0.0]));
    c.submit(Cmd::Rotate(20.0, [0.0, 0.0, 1.0]));
    c.submit(Cmd::CallList(list));
    c.submit(Cmd::Accum(gl::ACCUM, weight));
}

/// The whole scene; the GL error flag afterwards (the first error of any call).
pub fn render(c: &mut Context, size: i32, jitter: &[[f32; 2]]) -> u32 {
    let list = setup(c, size);
    for &j in jitter {
        pass(c, size, list, j, 1.0 / jitter.len() as f32);
    }
    c.submit(Cmd::Accum(gl::RETURN, 1.0));
    c.finish();
    c.get_error()
}

/// A context with the accumulation buffer the scene needs.
pub fn context(size: u32) -> Context {
    Context::new(ContextConfig { accum_bits: 16, ..ContextConfig::default() }, size, size)
}

#[allow(dead_code)]
fn main() {
    let mut c = context(256);
    let e = render(&mut c, 256, &[[0.375, 0.25], [0.125, 0.75], [0.875, 0.25], [0.625, 0.75]]);
    assert_eq!(e, gl::NO_ERROR);
    println!("centre pixel {:?}", c.framebuffer().pixel(128, 128));
}
