//! `image` interop (the `image` feature): the colour and accumulation buffers and textures
//! to and from `image`'s buffers, rows top-down as image files store them (GL's are
//! bottom-up: the conversions flip them).

use super::enums::{ImageTarget, InternalFormat, PixelFormat, PixelType};
use super::Gl;
use crate::error::GlError;
use crate::framebuffer::Framebuffer;
use crate::gl_enums as gl;
use image::{ImageBuffer, Rgba, RgbaImage};

/// An image's rows in the opposite order (top-down ↔ bottom-up), `row` bytes or values each.
fn flip<T: Copy>(data: &[T], row: usize) -> Vec<T> {
    data.chunks(row.max(1)).rev().flatten().copied().collect()
}

impl Framebuffer {
    /// The colour buffer as an RGBA8 image (a wide buffer's colours converted).
    pub fn to_rgba_image(&self) -> RgbaImage {
        RgbaImage::from_raw(self.width(), self.height(), self.rgba_top_down()).unwrap_or_default()
    }
}

impl Gl {
    /// The finished frame's colour buffer as an RGBA8 image.
    pub fn to_image(&mut self) -> RgbaImage {
        self.ctx.framebuffer().to_rgba_image()
    }

    /// The accumulation buffer's values as an RGBA float image; `None` without one.
    pub fn accum_image(&mut self) -> Option<ImageBuffer<Rgba<f32>, Vec<f32>>> {
        let (w, h) = (self.ctx.framebuffer().width(), self.ctx.framebuffer().height());
        let values = self.ctx.accum_buffer()?;
        ImageBuffer::from_raw(w, h, flip(values, 4 * w as usize))
    }

    /// glTexImage2D from an RGBA8 image: level `level` of `target` (internal format RGBA8).
    pub fn tex_image_2d_from(&mut self, target: ImageTarget, level: i32, img: &RgbaImage) -> Result<(), GlError> {
        let (w, h) = img.dimensions();
        let rows = flip(img.as_raw(), 4 * w as usize);
        let (w, h) = (i32::try_from(w).unwrap_or(i32::MAX), i32::try_from(h).unwrap_or(i32::MAX));
        self.tex_image_2d(target, level, InternalFormat::Rgba8, w, h, PixelFormat::Rgba, PixelType::UnsignedByte, &rows)
    }

    /// Level `level` of the 2D texture (or cube face) bound to `target` as an RGBA8 image
    /// (glGetTexImage); `Ok(None)` when the level has no image.
    pub fn tex_image_to_image(&mut self, target: ImageTarget, level: i32) -> Result<Option<RgbaImage>, GlError> {
        let t = u32::from(target);
        let size = |gl: &mut Gl, pname| gl.ctx.get_tex_level_parameter(t, level, pname).and_then(|g| g.to_ints().next());
        let (w, h) = (size(self, gl::TEXTURE_WIDTH), size(self, gl::TEXTURE_HEIGHT));
        self.check("glGetTexLevelParameter")?;
        let (Some(w), Some(h)) = (w, h) else { return Ok(None) };
        if w <= 0 || h <= 0 {
            return Ok(None);
        }
        let mut data = vec![0u8; self.ctx.tex_image_pack_size(t, level, gl::RGBA, gl::UNSIGNED_BYTE)];
        self.ctx.get_tex_image(t, level, gl::RGBA, gl::UNSIGNED_BYTE, &mut data);
        self.check("glGetTexImage")?;
        let rows = flip(&data, data.len() / h as usize);
        Ok(RgbaImage::from_raw(w as u32, h as u32, rows.into_iter().take(w as usize * h as usize * 4).collect()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::typed::*;

    #[test]
    fn images_round_trip_top_down() {
        let mut gl = Gl::new(4, 2);
        // A texture from an image whose top row is red and bottom row blue.
        let img = RgbaImage::from_fn(2, 2, |_, y| if y == 0 { Rgba([255, 0, 0, 255]) } else { Rgba([0, 0, 255, 255]) });
        gl.tex_image_2d_from(ImageTarget::Texture2D, 0, &img).unwrap();
        assert_eq!(gl.tex_image_to_image(ImageTarget::Texture2D, 0).unwrap(), Some(img.clone()));
        assert_eq!(gl.tex_image_to_image(ImageTarget::Texture2D, 3).unwrap(), None);
        // GL's row 0 is the image's bottom row: a texel fetched at t near 0 is blue.
        gl.tex_parameter(TextureTarget::Texture2D, TexParam::MinFilter(Filter::Nearest)).unwrap();
        gl.enable(Capability::Texture2D).unwrap();
        gl.tex_env(TexEnv::Mode(TexEnvMode::Replace)).unwrap();
        gl.begin(Primitive::Quads).unwrap();
        for (s, t) in [(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)] {
            gl.tex_coord([s, t]).unwrap();
            gl.vertex([2.0 * s - 1.0, 2.0 * t - 1.0, 0.0]).unwrap();
        }
        gl.end().unwrap();
        // The frame as an image: top row red (window row 1), bottom row blue.
        let frame = gl.to_image();
        assert_eq!(frame.get_pixel(0, 0), &Rgba([255, 0, 0, 255]));
        assert_eq!(frame.get_pixel(3, 1), &Rgba([0, 0, 255, 255]));
        assert_eq!(gl.pixel(0, 0), Some([0, 0, 255, 255]));
        assert!(gl.accum_image().is_none(), "no accumulation buffer");
    }

    #[test]
    fn the_accumulation_buffer_as_a_float_image() {
        let mut gl = Gl::with_config(crate::ContextConfig { accum_bits: 16, ..Default::default() }, 2, 2);
        gl.clear_color([0.5, 0.25, 1.0, 1.0]).unwrap();
        gl.clear(ClearMask::COLOR).unwrap();
        gl.accum(AccumOp::Load, 0.5).unwrap();
        let a = gl.accum_image().expect("an accumulation buffer");
        let p = a.get_pixel(1, 0).0;
        // The colour buffer's RGBA8 values (0.5 → 128/255, 0.25 → 64/255) times 0.5.
        for (v, c) in p.iter().zip([0.5f32, 0.25, 1.0, 1.0]) {
            let want = (c * 255.0).round() / 255.0 * 0.5;
            // 1/65535: a 16-bit buffer's step.
            assert!((v - want).abs() < 2e-5, "{p:?}");
        }
    }
}
