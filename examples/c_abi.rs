//! glemu through its C ABI from Rust, with no build script: `OSMesa::OsMesaContext` owns
//! the context and its buffer, and `OSMesa::bindings` are GL 2.1 compatibility bindings
//! (glBegin, glTexGen, glAccum — which the `gl` crate lacks) loaded through
//! OSMesaGetProcAddress. Draws a quad striped by texgen from a 1D texture, then blends a
//! second, shifted pass in through the accumulation buffer, and writes a PNG.
//!
//! ```text
//! cargo run --release --example c_abi -- [out.png]
//! ```

use OSMesa::{bindings as gl, OsMesaContext, OsMesaError, PixelFormat};

/// The frame at `size`², RGBA rows bottom-up.
pub fn render(size: u32) -> Result<Vec<u8>, OsMesaError> {
    let mut ctx = OsMesaContext::new(PixelFormat::Rgba, 24, 0, 16, size, size)?;
    let g = ctx.gl().clone();
    // Four texels: red, white, red, white.
    let stripes: [u8; 16] = [255, 0, 0, 255, 255, 255, 255, 255, 255, 0, 0, 255, 255, 255, 255, 255];
    // The object plane makes s = x / 2 + 1/2 over the quad (x in [−1, 1]).
    let plane: [f32; 4] = [0.5, 0.0, 0.0, 0.5];
    // SAFETY: the bindings were loaded for `ctx`, current on this thread; every pointer
    // passed points to live data of the length the call reads.
    unsafe {
        g.TexImage1D(gl::TEXTURE_1D, 0, gl::RGBA as i32, 4, 0, gl::RGBA, gl::UNSIGNED_BYTE, stripes.as_ptr().cast());
        g.TexParameteri(gl::TEXTURE_1D, gl::TEXTURE_MIN_FILTER, gl::NEAREST as i32);
        g.TexParameteri(gl::TEXTURE_1D, gl::TEXTURE_MAG_FILTER, gl::NEAREST as i32);
        g.Enable(gl::TEXTURE_1D);
        g.TexGeni(gl::S, gl::TEXTURE_GEN_MODE, gl::OBJECT_LINEAR as i32);
        g.TexGenfv(gl::S, gl::OBJECT_PLANE, plane.as_ptr());
        g.Enable(gl::TEXTURE_GEN_S);
        g.ClearColor(0.0, 0.0, 0.0, 1.0);
        g.ClearAccum(0.0, 0.0, 0.0, 0.0);
        g.Clear(gl::ACCUM_BUFFER_BIT);
        for (shift, weight) in [(0.0f32, 0.75f32), (0.5, 0.25)] {
            g.Clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT);
            g.MatrixMode(gl::TEXTURE);
            g.LoadIdentity();
            g.Translatef(shift / 4.0, 0.0, 0.0);
            g.Begin(gl::QUADS);
            for (x, y) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
                g.Vertex2f(x, y);
            }
            g.End();
            g.Accum(gl::ACCUM, weight);
        }
        g.Accum(gl::RETURN, 1.0);
    }
    Ok(ctx.pixels().to_vec())
}

#[allow(dead_code)]
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let out = std::env::args().nth(1).unwrap_or_else(|| "c_abi.png".into());
    let size = 128;
    let mut rgba = render(size)?;
    // OSMesa's rows are bottom-up; image files are top-down.
    let row = size as usize * 4;
    let flipped: Vec<u8> = rgba.chunks(row).rev().flatten().copied().collect();
    rgba.copy_from_slice(&flipped);
    image::save_buffer(&out, &rgba, size, size, image::ExtendedColorType::Rgba8)?;
    println!("wrote {out}");
    Ok(())
}
