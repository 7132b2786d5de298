//! A lit, textured, accumulated scene through glemu's typed Rust API: no `unsafe`, no raw
//! enums; every call returns `Result<_, GlError>`. Renders a checkered, lit quad tilted
//! towards the viewer, antialiased by four jittered passes into the accumulation buffer,
//! and writes it as a PNG.
//!
//! ```text
//! cargo run --release --example typed_scene -- [out.png]
//! ```

use glemu::typed::*;
use glemu::{ContextConfig, Gl, GlError};

/// Texture, lights, material and the quad's display list; returns the list.
pub fn setup(gl: &mut Gl, size: i32) -> Result<u32, GlError> {
    // An 8×8 checker of orange and blue texels.
    let mut texels = Vec::new();
    for i in 0..64 {
        texels.extend_from_slice(if (i % 8 + i / 8) % 2 == 0 { &[255, 140, 0, 255] } else { &[30, 60, 200, 255] });
    }
    let tex = gl.gen_textures(1)?[0];
    gl.bind_texture(TextureTarget::Texture2D, tex)?;
    gl.tex_image_2d(ImageTarget::Texture2D, 0, InternalFormat::Rgba8, 8, 8, PixelFormat::Rgba, PixelType::UnsignedByte, &texels)?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter(Filter::Nearest))?;
    gl.tex_parameter(TextureTarget::Texture2D, TexParam::MagFilter(Filter::Nearest))?;
    gl.tex_env(TexEnv::Mode(TexEnvMode::Modulate))?;

    gl.viewport(0, 0, size, size)?;
    gl.enable(Capability::DepthTest)?;
    gl.enable(Capability::Lighting)?;
    gl.enable(Capability::Light0)?;
    gl.enable(Capability::Texture2D)?;
    gl.light(0, LightParam::Position([1.0, 1.0, 2.0, 0.0]))?;
    gl.material(Face::FrontAndBack, MaterialParam::AmbientAndDiffuse([0.8, 0.8, 0.8, 1.0]))?;
    gl.clear_color([0.1, 0.1, 0.1, 1.0])?;
    gl.clear_accum([0.0; 4])?;
    gl.clear(ClearMask::ACCUM)?;

    let list = gl.gen_lists(1)?;
    gl.new_list(list, ListMode::Compile)?;
    gl.begin(Primitive::Quads)?;
    gl.normal([0.0, 0.0, 1.0])?;
    for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
        gl.tex_coord([s, t])?;
        gl.vertex([2.0 * s - 1.0, 2.0 * t - 1.0, 0.0])?;
    }
    gl.end()?;
    gl.end_list()?;
    Ok(list)
}

/// One pass, moved by `jitter` pixels, added to the accumulation buffer with `weight`.
pub fn pass(gl: &mut Gl, size: i32, list: u32, jitter: [f32; 2], weight: f32) -> Result<(), GlError> {
    gl.clear(ClearMask::COLOR | ClearMask::DEPTH)?;
    gl.matrix_mode(MatrixMode::Projection)?;
    gl.load_identity()?;
    // 2 / size is one pixel in clip space.
    gl.translate(2.0 * jitter[0] / size as f32, 2.0 * jitter[1] / size as f32, 0.0)?;
    gl.frustum(-0.6, 0.6, -0.6, 0.6, 1.0, 10.0)?;
    gl.matrix_mode(MatrixMode::Modelview)?;
    gl.load_identity()?;
    gl.translate(0.0, 0.0, -2.5)?;
    gl.rotate(-35.0, 1.0, 0.0, 0.0)?;
    gl.rotate(20.0, 0.0, 0.0, 1.0)?;
    gl.call_list(list)?;
    gl.accum(AccumOp::Accum, weight)
}

/// The whole scene at `size`², one pass per jitter offset.
pub fn render(gl: &mut Gl, size: i32, jitter: &[[f32; 2]]) -> Result<(), GlError> {
    let list = setup(gl, size)?;
    for &j in jitter {
        pass(gl, size, list, j, 1.0 / jitter.len() as f32)?;
    }
    gl.accum(AccumOp::Return, 1.0)?;
    gl.finish()
}

/// The four jitter offsets of the Red Book's accumulation examples.
pub const JITTER4: [[f32; 2]; 4] = [[0.375, 0.25], [0.125, 0.75], [0.875, 0.25], [0.625, 0.75]];

/// A context with the accumulation buffer the scene needs.
pub fn context(size: u32) -> Gl {
    Gl::with_config(ContextConfig { accum_bits: 16, ..ContextConfig::default() }, size, size)
}

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "typed_scene.png".into());
    let size = 256;
    let mut gl = context(size);
    render(&mut gl, size as i32, &JITTER4)?;
    let (w, h, rgba) = gl.read_rgba();
    image::save_buffer(&out, &rgba, w, h, image::ExtendedColorType::Rgba8)?;
    println!("wrote {out}");
    Ok(())
}
