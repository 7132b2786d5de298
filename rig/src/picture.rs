//! RGBA8 pictures, rows top to bottom (glReadPixels rows are flipped on the way in), read from
//! and written to PNG or raw `.rgba` (width·height·4 bytes, no header).

use std::path::Path;

#[derive(Clone, Debug, PartialEq)]
pub struct Picture {
    pub width: u32,
    pub height: u32,
    pub rgba: Vec<u8>,
}

impl Picture {
    /// From glReadPixels output (bottom row first).
    pub fn from_gl_rows(width: u32, height: u32, bottom_up: &[u8]) -> Picture {
        let row = width as usize * 4;
        let mut rgba = Vec::with_capacity(bottom_up.len());
        for r in bottom_up.chunks_exact(row).rev() {
            rgba.extend_from_slice(r);
        }
        Picture {
            width,
            height,
            rgba,
        }
    }

    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        let i = (y as usize * self.width as usize + x as usize) * 4;
        [
            self.rgba[i],
            self.rgba[i + 1],
            self.rgba[i + 2],
            self.rgba[i + 3],
        ]
    }

    /// Writes PNG when the name ends in `.png`, raw RGBA otherwise.
    pub fn save(&self, path: &Path) -> Result<(), String> {
        if let Some(dir) = path.parent() {
            std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
        }
        if path.extension().is_some_and(|e| e == "png") {
            image::save_buffer(
                path,
                &self.rgba,
                self.width,
                self.height,
                image::ExtendedColorType::Rgba8,
            )
            .map_err(|e| format!("{}: {e}", path.display()))
        } else {
            std::fs::write(path, &self.rgba).map_err(|e| format!("{}: {e}", path.display()))
        }
    }

    /// Reads a PNG (any colour type, converted to RGBA8).
    pub fn load_png(path: &Path) -> Result<Picture, String> {
        let img = image::open(path)
            .map_err(|e| format!("{}: {e}", path.display()))?
            .to_rgba8();
        Ok(Picture {
            width: img.width(),
            height: img.height(),
            rgba: img.into_raw(),
        })
    }

    /// Reads a raw `.rgba` file of known size.
    pub fn load_raw(path: &Path, width: u32, height: u32) -> Result<Picture, String> {
        let rgba = std::fs::read(path).map_err(|e| format!("{}: {e}", path.display()))?;
        if rgba.len() != width as usize * height as usize * 4 {
            return Err(format!(
                "{}: {} bytes, expected {width}x{height}x4",
                path.display(),
                rgba.len()
            ));
        }
        Ok(Picture {
            width,
            height,
            rgba,
        })
    }

    /// Share of pixels (0..1) whose RGB differs from the top-left pixel (the clear colour
    /// in every scene): tells a drawn scene from an empty one.
    pub fn covered_fraction(&self) -> f64 {
        let bg = self.pixel(0, 0);
        let n = self
            .rgba
            .chunks_exact(4)
            .filter(|p| p[..3] != bg[..3])
            .count();
        n as f64 / (self.width as f64 * self.height as f64)
    }
}
