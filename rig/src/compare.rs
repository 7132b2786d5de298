//! Per-channel comparison of two RGBA8 pictures of the same size, and the side-by-side
//! "ours | reference | difference (amplified)" picture written when a comparison fails.

use crate::picture::Picture;
use std::fmt;
use std::path::Path;

/// How far two pictures are apart. A pixel is "within N" when all four channels differ by ≤ N.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Diff {
    pub pixels: usize,
    /// Percent of pixels within ±1 LSB on every channel.
    pub within1_pct: f64,
    /// Percent of pixels within ±2 LSB on every channel.
    pub within2_pct: f64,
    /// Pixels off by more than 8 LSB in any channel.
    pub over8: usize,
    /// Mean absolute difference over all channels of all pixels, in 1/255 units.
    pub mean_abs: f64,
    /// Largest difference in any channel.
    pub max: u8,
}

impl Diff {
    pub fn identical(&self) -> bool {
        self.max == 0
    }
}

impl fmt::Display for Diff {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{:>8.3}% | {:>8.3}% | {:>6} | {:>7.4} | {:>3}",
            self.within1_pct, self.within2_pct, self.over8, self.mean_abs, self.max
        )
    }
}

/// Markdown header matching `Diff`'s Display.
pub const TABLE_HEADER: &str =
    "| pair | ≤1 LSB | ≤2 LSB | >8 LSB | mean /255 | max |\n|---|---|---|---|---|---|";

pub fn compare(a: &Picture, b: &Picture) -> Result<Diff, String> {
    if (a.width, a.height) != (b.width, b.height) {
        return Err(format!(
            "size {}x{} vs {}x{}",
            a.width, a.height, b.width, b.height
        ));
    }
    let (mut w1, mut w2, mut over8, mut sum, mut max) = (0usize, 0usize, 0usize, 0u64, 0u8);
    for (pa, pb) in a.rgba.chunks_exact(4).zip(b.rgba.chunks_exact(4)) {
        let mut worst = 0u8;
        for k in 0..4 {
            let d = pa[k].abs_diff(pb[k]);
            sum += d as u64;
            worst = worst.max(d);
        }
        w1 += (worst <= 1) as usize;
        w2 += (worst <= 2) as usize;
        over8 += (worst > 8) as usize;
        max = max.max(worst);
    }
    let n = (a.width as usize * a.height as usize).max(1);
    Ok(Diff {
        pixels: n,
        within1_pct: 100.0 * w1 as f64 / n as f64,
        within2_pct: 100.0 * w2 as f64 / n as f64,
        over8,
        mean_abs: sum as f64 / (4 * n) as f64,
        max,
    })
}

/// Writes `ours | reference | |difference|·16` side by side (alpha forced opaque so the
/// picture is viewable; the difference includes the alpha channel, shown as grey where only
/// alpha differs).
pub fn write_side_by_side(ours: &Picture, reference: &Picture, path: &Path) -> Result<(), String> {
    let (w, h) = (ours.width as usize, ours.height as usize);
    if (reference.width as usize, reference.height as usize) != (w, h) {
        return Err("size mismatch".into());
    }
    let mut out = vec![0u8; 3 * w * h * 4];
    for y in 0..h {
        for x in 0..w {
            let i = (y * w + x) * 4;
            let (a, b) = (&ours.rgba[i..i + 4], &reference.rgba[i..i + 4]);
            let da = a[3].abs_diff(b[3]) as u32;
            let put = |out: &mut [u8], col: usize, px: [u8; 3]| {
                let o = (y * 3 * w + col * w + x) * 4;
                out[o..o + 3].copy_from_slice(&px);
                out[o + 3] = 255;
            };
            put(&mut out, 0, [a[0], a[1], a[2]]);
            put(&mut out, 1, [b[0], b[1], b[2]]);
            let amp = |k: usize| ((a[k].abs_diff(b[k]) as u32).max(da) * 16).min(255) as u8;
            put(&mut out, 2, [amp(0), amp(1), amp(2)]);
        }
    }
    let pic = Picture {
        width: 3 * w as u32,
        height: h as u32,
        rgba: out,
    };
    pic.save(path)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pic(px: &[[u8; 4]]) -> Picture {
        Picture {
            width: px.len() as u32,
            height: 1,
            rgba: px.concat(),
        }
    }

    #[test]
    fn figures() {
        let a = pic(&[
            [10, 10, 10, 255],
            [10, 10, 10, 255],
            [10, 10, 10, 255],
            [0, 0, 0, 0],
        ]);
        let b = pic(&[
            [10, 10, 10, 255],
            [11, 10, 10, 255],
            [10, 12, 10, 255],
            [0, 0, 9, 0],
        ]);
        let d = compare(&a, &b).unwrap();
        assert_eq!(d.within1_pct, 50.0);
        assert_eq!(d.within2_pct, 75.0);
        assert_eq!(d.over8, 1);
        assert_eq!(d.max, 9);
        assert!((d.mean_abs - 12.0 / 16.0).abs() < 1e-12);
        assert!(!d.identical());
        assert!(compare(&a, &a).unwrap().identical());
    }

    #[test]
    fn size_mismatch_is_an_error() {
        assert!(compare(&pic(&[[0; 4]]), &pic(&[[0; 4], [0; 4]])).is_err());
    }
}
