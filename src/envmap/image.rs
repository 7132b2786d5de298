//! [`EnvImage`]: a float RGBA image with GL's orientation (row 0 at the bottom, t = 0), and
//! its bilinear filter.
//!
//! Texel (x, y) covers s ∈ [x/W, (x+1)/W], t ∈ [y/H, (y+1)/H]; its centre is at
//! ((x + ½)/W, (y + ½)/H). `data[y * W + x]`, so `data` is laid out exactly as glTexImage2D
//! reads an RGBA FLOAT image with the default unpack modes (the first row is t = 0).
//!
//! Bilinear filtering is GL's LINEAR (§3.8.8): u = s·W − ½, i₀ = ⌊u⌋, α = frac(u), the four
//! texels (i₀, i₀ + 1) × (j₀, j₀ + 1) weighted (1 − α, α) × (1 − β, β); indices outside the
//! image are clamped (CLAMP_TO_EDGE) or wrapped (REPEAT) per axis.

/// How an axis treats coordinates beyond [0, 1] (GL's CLAMP_TO_EDGE and REPEAT).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Wrap {
    /// Coordinates outside the image take the edge texel.
    ClampToEdge,
    /// Coordinates wrap around.
    Repeat,
}

impl Wrap {
    fn index(self, i: i64, n: u32) -> usize {
        let n = n as i64;
        match self {
            Wrap::ClampToEdge => i.clamp(0, n - 1) as usize,
            Wrap::Repeat => i.rem_euclid(n) as usize,
        }
    }
}

/// A width × height float RGBA image, row 0 at the bottom (GL's t = 0).
#[derive(Clone, Debug, PartialEq)]
pub struct EnvImage {
    /// Width in texels.
    pub width: u32,
    /// Height in texels.
    pub height: u32,
    /// `width * height` texels, row by row from the bottom.
    pub data: Vec<[f32; 4]>,
}

impl EnvImage {
    /// A transparent black image.
    pub fn new(width: u32, height: u32) -> EnvImage {
        EnvImage::filled(width, height, [0.0; 4])
    }

    /// An image of one colour.
    pub fn filled(width: u32, height: u32, c: [f32; 4]) -> EnvImage {
        EnvImage { width, height, data: vec![c; width as usize * height as usize] }
    }

    /// An image whose texel (x, y) is `f(x, y)`.
    pub fn from_fn(width: u32, height: u32, mut f: impl FnMut(u32, u32) -> [f32; 4]) -> EnvImage {
        let mut data = Vec::with_capacity(width as usize * height as usize);
        for y in 0..height {
            for x in 0..width {
                data.push(f(x, y));
            }
        }
        EnvImage { width, height, data }
    }

    /// From tightly packed RGBA8 bytes (4 per texel, first row t = 0), each byte c → c / 255.
    /// None when `bytes` is not exactly width × height × 4 long.
    pub fn from_rgba8(width: u32, height: u32, bytes: &[u8]) -> Option<EnvImage> {
        let n = (width as usize).checked_mul(height as usize)?.checked_mul(4)?;
        if bytes.len() != n {
            return None;
        }
        let data = bytes.chunks_exact(4).map(|p| [p[0], p[1], p[2], p[3]].map(|c| c as f32 / 255.0)).collect();
        Some(EnvImage { width, height, data })
    }

    /// RGBA8 bytes (first row t = 0): each channel clamped to [0, 1] and rounded to the
    /// nearest of the 256 levels, round(255·c) (GL's float → unorm8 conversion, §2.14.9);
    /// NaN becomes 0.
    pub fn to_rgba8(&self) -> Vec<u8> {
        let q = |c: f32| if c.is_nan() { 0 } else { (c.clamp(0.0, 1.0) * 255.0).round() as u8 };
        self.data.iter().flat_map(|p| p.map(q)).collect()
    }

    /// The texel at (x, y); row 0 is the bottom.
    pub fn texel(&self, x: u32, y: u32) -> [f32; 4] {
        self.data[y as usize * self.width as usize + x as usize]
    }

    /// Set texel (x, y) (row 0 at the bottom, as GL stores images).
    pub fn set(&mut self, x: u32, y: u32, c: [f32; 4]) {
        let w = self.width as usize;
        self.data[y as usize * w + x as usize] = c;
    }

    /// GL's NEAREST at (s, t): texel (⌊s·W⌋, ⌊t·H⌋), clamped to the image.
    pub fn sample_nearest(&self, s: f32, t: f32) -> [f32; 4] {
        let i = Wrap::ClampToEdge.index((s * self.width as f32).floor() as i64, self.width);
        let j = Wrap::ClampToEdge.index((t * self.height as f32).floor() as i64, self.height);
        self.data[j * self.width as usize + i]
    }

    /// GL's LINEAR at (s, t) with the given wrap per axis (see the module note).
    pub fn sample_bilinear(&self, s: f32, t: f32, wrap_s: Wrap, wrap_t: Wrap) -> [f32; 4] {
        let u = s * self.width as f32 - 0.5;
        let v = t * self.height as f32 - 0.5;
        let (fu, fv) = (u.floor(), v.floor());
        let (a, b) = (u - fu, v - fv);
        let (i0, j0) = (fu as i64, fv as i64);
        let i = [wrap_s.index(i0, self.width), wrap_s.index(i0 + 1, self.width)];
        let j = [wrap_t.index(j0, self.height), wrap_t.index(j0 + 1, self.height)];
        let w = self.width as usize;
        let mut out = [0.0f32; 4];
        for (jj, wy) in [(j[0], 1.0 - b), (j[1], b)] {
            for (ii, wx) in [(i[0], 1.0 - a), (i[1], a)] {
                let p = self.data[jj * w + ii];
                for c in 0..4 {
                    out[c] += wx * wy * p[c];
                }
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rgba8_round_trip_rounds_to_nearest() {
        let img = EnvImage::from_rgba8(2, 1, &[0, 1, 127, 255, 128, 200, 254, 3]).unwrap();
        assert_eq!(img.texel(1, 0)[0], 128.0 / 255.0);
        assert_eq!(img.to_rgba8(), [0, 1, 127, 255, 128, 200, 254, 3], "c/255 → round(255·x) is the identity");
        // 0.5 → 127.5 → 128 (round half away from zero); out of range clamps; NaN → 0.
        let f = EnvImage { width: 1, height: 1, data: vec![[0.5, -1.0, 2.0, f32::NAN]] };
        assert_eq!(f.to_rgba8(), [128, 0, 255, 0]);
        // 0.501/255 above a level rounds down to it, 0.499 below the next rounds up.
        let g = EnvImage { width: 1, height: 1, data: vec![[10.4 / 255.0, 10.6 / 255.0, 0.0, 1.0]] };
        assert_eq!(g.to_rgba8(), [10, 11, 0, 255]);
        assert!(EnvImage::from_rgba8(2, 2, &[0; 15]).is_none());
    }

    #[test]
    fn bilinear_is_gl_linear() {
        // 2×2: values 0, 1 (bottom row), 2, 3 (top row) in the red channel.
        let img = EnvImage::from_fn(2, 2, |x, y| [(x + 2 * y) as f32, 0.0, 0.0, 1.0]);
        let r = |s, t, w| img.sample_bilinear(s, t, w, w)[0];
        // Texel centres give the texel exactly.
        assert_eq!(r(0.25, 0.25, Wrap::ClampToEdge), 0.0);
        assert_eq!(r(0.75, 0.75, Wrap::ClampToEdge), 3.0);
        // The middle averages all four.
        assert_eq!(r(0.5, 0.5, Wrap::ClampToEdge), 1.5);
        // Beyond the last centre CLAMP_TO_EDGE holds the edge, REPEAT mixes in the far side.
        assert_eq!(r(1.0, 0.25, Wrap::ClampToEdge), 1.0);
        assert_eq!(r(1.0, 0.25, Wrap::Repeat), 0.5);
        assert_eq!(img.sample_nearest(0.99, 0.01)[0], 1.0);
        assert_eq!(img.sample_nearest(0.0, 1.0)[0], 2.0, "t = 1 clamps to the top row");
    }
}
