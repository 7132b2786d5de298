//! Error of a picture against a ground truth, in linear 0–1 units (8-bit values / 255;
//! fixed-function GL does no gamma, so the framebuffer's values are the linear ones): RMSE
//! over the scored pixels' R, G, B, the largest channel error, and a perceptual figure,
//! 1 − SSIM from the `image-compare` crate's hybrid comparison (SSIM over 8 × 8 windows on
//! luma, RMS on the two chroma channels), on the bounding box of the scored pixels with the
//! unscored ones set equal to the truth. We use it because it is maintained, MIT, pure Rust
//! and built on the `image` crate the rig already uses (dssim-core is AGPL; NVIDIA's FLIP
//! crate builds C++).

use crate::picture::Picture;

/// A ground-truth picture, rows top to bottom like `Picture`, with the pixels scored.
pub struct Truth {
    pub width: u32,
    pub height: u32,
    pub rgb: Vec<[f32; 3]>,
    /// `None` scores every pixel.
    pub mask: Option<Vec<bool>>,
}

impl Truth {
    /// From rows bottom to top (as computed in GL's window coordinates).
    pub fn from_bottom_up(width: u32, height: u32, rgb: Vec<[f32; 3]>, mask: Option<Vec<bool>>) -> Truth {
        fn flip<T: Clone>(v: Vec<T>, w: usize) -> Vec<T> {
            v.chunks(w.max(1)).rev().flat_map(|r| r.to_vec()).collect()
        }
        let w = width as usize;
        Truth { width, height, rgb: flip(rgb, w), mask: mask.map(|m| flip(m, w)) }
    }

    fn scored(&self, i: usize) -> bool {
        self.mask.as_ref().is_none_or(|m| m[i])
    }

    /// The truth quantised to RGBA8 (for showing it).
    pub fn picture(&self) -> Picture {
        let rgba = self
            .rgb
            .iter()
            .flat_map(|c| [q(c[0]), q(c[1]), q(c[2]), 255])
            .collect();
        Picture { width: self.width, height: self.height, rgba }
    }
}

fn q(v: f32) -> u8 {
    (v.clamp(0.0, 1.0) * 255.0).round() as u8
}

#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Errors {
    pub rmse: f64,
    pub max: f64,
    /// 1 − image-compare's hybrid SSIM score.
    pub perceptual: f64,
    /// Pixels scored.
    pub pixels: usize,
}

pub fn errors(pic: &Picture, truth: &Truth) -> Result<Errors, String> {
    if (pic.width, pic.height) != (truth.width, truth.height) {
        return Err(format!("picture {}x{} vs truth {}x{}", pic.width, pic.height, truth.width, truth.height));
    }
    let (mut sum, mut max, mut n) = (0.0f64, 0.0f64, 0usize);
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for (i, t) in truth.rgb.iter().enumerate() {
        if !truth.scored(i) {
            continue;
        }
        let (x, y) = ((i % truth.width as usize) as u32, (i / truth.width as usize) as u32);
        (x0, y0, x1, y1) = (x0.min(x), y0.min(y), x1.max(x), y1.max(y));
        for c in 0..3 {
            let d = pic.rgba[i * 4 + c] as f64 / 255.0 - t[c] as f64;
            sum += d * d;
            max = max.max(d.abs());
        }
        n += 1;
    }
    if n == 0 {
        return Err("no pixel scored".into());
    }
    let rmse = (sum / (3 * n) as f64).sqrt();
    // SSIM needs at least one 8 × 8 window.
    let (bw, bh) = ((x1 - x0 + 1).max(8), (y1 - y0 + 1).max(8));
    let (x0, y0) = (x0.min(truth.width.saturating_sub(bw)), y0.min(truth.height.saturating_sub(bh)));
    let crop = |from_pic: bool| {
        image::RgbImage::from_fn(bw.min(truth.width), bh.min(truth.height), |x, y| {
            let i = ((y + y0) * truth.width + x + x0) as usize;
            let t = truth.rgb[i];
            if from_pic && truth.scored(i) {
                image::Rgb([pic.rgba[i * 4], pic.rgba[i * 4 + 1], pic.rgba[i * 4 + 2]])
            } else {
                image::Rgb([q(t[0]), q(t[1]), q(t[2])])
            }
        })
    };
    let s = image_compare::rgb_hybrid_compare(&crop(true), &crop(false)).map_err(|e| e.to_string())?;
    Ok(Errors { rmse, max, perceptual: (1.0 - s.score).max(0.0), pixels: n })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn truth(w: u32, h: u32, v: f32, mask: Option<Vec<bool>>) -> Truth {
        Truth { width: w, height: h, rgb: vec![[v; 3]; (w * h) as usize], mask }
    }

    #[test]
    fn identical_is_zero_and_offsets_are_measured() {
        let t = truth(16, 16, 0.5, None);
        let same = t.picture();
        let e = errors(&same, &t).unwrap();
        // The picture is the truth rounded to 8 bits: 0.5 → 128, off by 0.5/255.
        assert!((e.rmse - 0.5 / 255.0).abs() < 1e-6 && (e.max - 0.5 / 255.0).abs() < 1e-6, "{e:?}");
        let mut off = same.clone();
        for p in off.rgba.chunks_exact_mut(4) {
            p[0] = 128 + 51;
        }
        let e = errors(&off, &t).unwrap();
        // Red off by 51.5/255, green and blue by the rounding's 0.5/255.
        let want = ((51.5f64.powi(2) + 2.0 * 0.25) / 3.0).sqrt() / 255.0;
        assert!((e.rmse - want).abs() < 1e-6, "{e:?} vs {want}");
        assert!((e.max - 51.5 / 255.0).abs() < 1e-6);
        assert!(e.perceptual > 0.0);
    }

    #[test]
    fn masked_pixels_do_not_count() {
        let mut mask = vec![false; 256];
        mask[17] = true;
        let t = truth(16, 16, 0.0, Some(mask));
        let mut p = t.picture();
        p.rgba[16 * 4] = 255; // pixel 16: unscored
        let e = errors(&p, &t).unwrap();
        assert_eq!((e.rmse, e.max, e.pixels), (0.0, 0.0, 1));
        assert_eq!(e.perceptual, 0.0);
    }

    #[test]
    fn bottom_up_rows_are_flipped() {
        let t = Truth::from_bottom_up(1, 2, vec![[0.0; 3], [1.0; 3]], Some(vec![true, false]));
        assert_eq!(t.rgb, vec![[1.0; 3], [0.0; 3]]);
        assert_eq!(t.mask, Some(vec![false, true]));
    }
}
