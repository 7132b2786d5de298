//! Mipmap generation (§3.8.8, GENERATE_MIPMAP): each level is a box filter of the one
//! above, 2×2 texels (2 along an axis whose size is already 1, so 1D and 1×N images take
//! 2 taps), per component. Rounding follows llvmpipe (probed, Mesa 22.3.6): pairs are
//! averaged with (a + b + 1) >> 1, horizontally first and then vertically, so 2×2 sums
//! round up more often than (sum + 2) / 4 would (B = 255, 255, 255, 0 gives 192).
//! Border texels (border 1) come from the source border: edge texels average the two source border texels beside
//! them, corners copy the source corner. Odd sizes drop the last row/column (sizes floor).
//! sRGB levels average as Mesa does for them instead (srgb.rs: SRGB in linear space).

use super::Level;

/// The two source taps (stored indices, border included; equal for a single tap) of each
/// stored index of the next level along one axis of inner size `n` with border `b`.
fn taps(n: u32, b: u32) -> Vec<(usize, usize)> {
    let nd = (n / 2).max(1) as i64;
    let b = b as i64;
    (-b..nd + b)
        .map(|x| {
            let (s0, s1) = if x < 0 {
                (-1, -1)
            } else if x >= nd {
                (n as i64, n as i64)
            } else if n == 1 {
                (0, 0)
            } else {
                (2 * x, 2 * x + 1)
            };
            ((s0 + b) as usize, (s1 + b) as usize)
        })
        .collect()
}

/// Per-byte (a + b + 1) >> 1 of two RGBA8 texels (equal inputs give themselves back).
fn avg(a: u32, b: u32) -> u32 {
    (a | b) - (((a ^ b) & 0xFEFE_FEFE) >> 1)
}

/// The next level (half size) of `l`.
pub fn next_level(l: &Level) -> Level {
    // A 1D image (height 1) has no border rows.
    let vb = if l.height == 1 { 0 } else { l.border };
    let (w, h) = (l.inner_width(), if l.height == 1 { 1 } else { l.height - 2 * vb });
    let tx = taps(w, l.border);
    let ty = taps(h, vb);
    let sw = l.width as usize;
    let t = &l.texels;
    let mut texels = Vec::with_capacity(tx.len() * ty.len());
    let mask = l.depth_mask();
    let srgb = super::srgb::mipmap_average(l.internal_format);
    for &(r0, r1) in &ty {
        for &(c0, c1) in &tx {
            // Horizontal pairs first, then vertical, each rounding half up.
            // `generate` never passes an image too small for its taps; a direct caller with
            // one gets 0 texels there rather than a panic.
            let at = |r: usize, c: usize| t.get(r * sw + c).copied().unwrap_or(0);
            if l.base.is_depth() {
                // A DEPTH_STENCIL texel averages its depth and keeps the first tap's stencil
                // index (an average of indices means nothing; Mesa refuses to generate).
                let taps = [at(r0, c0), at(r0, c1), at(r1, c0), at(r1, c1)];
                let sum: u64 = taps.iter().map(|&v| (v & mask) as u64).sum();
                texels.push(((sum + 2) / 4) as u32 | (taps[0] & !mask));
                continue;
            }
            if let Some(avg4) = srgb {
                // Once over the four taps (srgb.rs); a single tap along an axis counts twice.
                texels.push(avg4(&[at(r0, c0), at(r0, c1), at(r1, c0), at(r1, c1)]));
                continue;
            }
            let top = avg(at(r0, c0), at(r0, c1));
            let bottom = avg(at(r1, c0), at(r1, c1));
            texels.push(avg(top, bottom));
        }
    }
    Level { width: tx.len() as u32, height: ty.len() as u32, border: l.border, internal_format: l.internal_format, base: l.base, texels }
}

/// Every level below `level` down to 1×1 (inner size), in order.
/// An empty image (zero width or height, or no texels stored: a zero-size or proxy-like
/// level) has no levels below it.
pub fn generate(level: &Level) -> Vec<Level> {
    let mut out: Vec<Level> = Vec::new();
    let empty = |l: &Level| {
        l.width < 2 * l.border + 1 || l.height == 0 || (l.height > 1 && l.height < 2 * l.border + 1) || l.texels.len() < l.width as usize * l.height as usize
    };
    if empty(level) {
        return out;
    }
    loop {
        let src = out.last().unwrap_or(level);
        let h = if src.height == 1 { 1 } else { src.inner_height() };
        if src.inner_width() <= 1 && h <= 1 {
            return out;
        }
        let next = next_level(src);
        out.push(next);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl_enums as gl;
    use crate::texture::BaseFormat;

    fn level(w: u32, h: u32, border: u32, texels: Vec<u32>) -> Level {
        Level { width: w, height: h, border, internal_format: gl::RGBA as i32, base: BaseFormat::Rgba, texels }
    }

    /// Zero-size images (w × 0, or a border-1 image of inner width 0, as the proptest over
    /// the C ABI found with GENERATE_MIPMAP on) generate nothing and never panic.
    #[test]
    fn empty_images_have_no_levels() {
        assert!(generate(&level(2, 0, 0, vec![])).is_empty());
        assert!(generate(&level(2, 4, 1, vec![0; 8])).is_empty());
        assert!(generate(&level(4, 4, 0, vec![])).is_empty(), "no texels stored");
        assert_eq!(next_level(&level(2, 4, 1, vec![])).texels.len(), 3 * 3);
    }

    #[test]
    fn box_filter_rounds_as_llvmpipe() {
        let l = level(2, 2, 0, vec![u32::from_le_bytes([0, 1, 255, 10]), u32::from_le_bytes([1, 1, 255, 10]), u32::from_le_bytes([0, 0, 255, 10]), u32::from_le_bytes([1, 0, 0, 11])]);
        let g = generate(&l);
        assert_eq!(g.len(), 1);
        assert_eq!((g[0].width, g[0].height), (1, 1));
        // As llvmpipe: B rows (255, 255) → 255 and (255, 0) → 128, then (255, 128) → 192;
        // A (10, 10) → 10, (10, 11) → 11, then 11.
        assert_eq!(g[0].texels[0].to_le_bytes(), [1, 1, 192, 11]);
    }

    #[test]
    fn chain_sizes_and_1d() {
        let l = level(8, 2, 0, vec![0; 16]);
        let sizes: Vec<_> = generate(&l).iter().map(|l| (l.width, l.height)).collect();
        assert_eq!(sizes, vec![(4, 1), (2, 1), (1, 1)]);
        let l1 = level(4, 1, 0, vec![u32::from_le_bytes([10, 0, 0, 0]), u32::from_le_bytes([20, 0, 0, 0]), 0, u32::from_le_bytes([3, 0, 0, 0])]);
        let g = generate(&l1);
        assert_eq!(g[0].texels.iter().map(|t| t.to_le_bytes()[0]).collect::<Vec<_>>(), vec![15, 2]);
        assert_eq!(g[1].texels[0].to_le_bytes()[0], 9, "(15 + 2 + 1) / 2");
    }

    #[test]
    fn swar_average_matches_per_byte() {
        for (a, b) in [(0u8, 255u8), (1, 2), (254, 255), (10, 11), (128, 127), (7, 7)] {
            let want = ((a as u32 + b as u32 + 1) >> 1) as u8;
            let pa = u32::from_le_bytes([a, b, a, 255]);
            let pb = u32::from_le_bytes([b, a, a, 0]);
            assert_eq!(avg(pa, pb).to_le_bytes(), [want, want, a, 128]);
        }
    }

    #[test]
    fn depth_levels_average_values() {
        let mut l = level(2, 2, 0, vec![0, 1, 0xFF_FFFF, 0xFF_FFFF]);
        l.internal_format = gl::DEPTH_COMPONENT24 as i32;
        l.base = BaseFormat::Depth;
        let g = generate(&l);
        assert_eq!(g[0].texels, vec![(0x1FF_FFFE + 1 + 2) / 4]);
        assert_eq!(g[0].base, BaseFormat::Depth);
        l.texels = vec![u32::MAX; 4];
        l.internal_format = gl::DEPTH_COMPONENT32 as i32;
        assert_eq!(generate(&l)[0].texels, vec![u32::MAX], "no overflow at 32 bits");
    }

    #[test]
    fn border_kept() {
        // 1D, inner 2 with border: [B, a, b, B'] → [B, avg, B'].
        let t = |v: u8| u32::from_le_bytes([v, 0, 0, 0]);
        let l = level(4, 1, 1, vec![t(100), t(10), t(20), t(200)]);
        let g = generate(&l);
        assert_eq!(g.len(), 1);
        assert_eq!(g[0].width, 3);
        assert_eq!(g[0].texels, vec![t(100), t(15), t(200)]);
    }
}
