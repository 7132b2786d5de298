//! Mipmap generation (§3.8.8, GENERATE_MIPMAP): each level is a box filter of the one
//! above, 2×2 texels (2 along an axis whose size is already 1, so 1D and 1×N images take
//! 2 taps), per component. Rounding follows llvmpipe (probed, Mesa 22.3.6): pairs are
//! averaged with (a + b + 1) >> 1, horizontally first and then vertically, so 2×2 sums
//! round up more often than (sum + 2) / 4 would (B = 255, 255, 255, 0 gives 192).
//! Border texels (border 1) come from the source border: edge texels average the two source border texels beside
//! them, corners copy the source corner. Odd sizes drop the last row/column (sizes floor).
//! sRGB levels average as Mesa does for them instead (srgb.rs: SRGB in linear space).
//!
//! An odd dimension above 1 (a non-power-of-two image without a border) is resampled as
//! llvmpipe generates it — a LINEAR, CLAMP_TO_EDGE blit of the level above into the next
//! level's size, each destination texel sampled at its centre, s = (i + ½) · (1 / w′) in
//! f32 (`sample::linear_edge`, llvmpipe's filtering arithmetic). Even sizes give the box
//! filter above exactly (the blit's weights are then ½, whose rounding is (a + b + 1) >> 1);
//! dropping the last row/column of an odd size, as the box filter would, is not what
//! llvmpipe does (a 23 × 13 image with GENERATE_MIPMAP: 4 011 of 7 150 pixels of a minified
//! quad off by more than 2, max 117, before this rule).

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

/// The next level of a borderless colour image with an odd dimension above 1 (module
/// note): llvmpipe's blit resample.
fn resampled(l: &Level) -> Level {
    let (sw, sh) = (l.width, l.height);
    let (dw, dh) = ((sw / 2).max(1), (sh / 2).max(1));
    let (ks, kt) = (1.0 / dw as f32, 1.0 / dh as f32);
    let mut texels = Vec::with_capacity(dw as usize * dh as usize);
    for j in 0..dh {
        let t = (j as f32 + 0.5) * kt;
        for i in 0..dw {
            texels.push(super::sample::linear_edge(&l.texels, sw, sh, (i as f32 + 0.5) * ks, t));
        }
    }
    Level { width: dw, height: dh, border: 0, internal_format: l.internal_format, base: l.base, texels }
}

/// The next level (half size) of `l`.
pub fn next_level(l: &Level) -> Level {
    let odd = |n: u32| n > 1 && n % 2 == 1;
    if l.border == 0 && !l.base.is_depth() && super::srgb::mipmap_average(l.internal_format).is_none() && (odd(l.width) || odd(l.height)) && l.texels.len() >= l.width as usize * l.height as usize {
        return resampled(l);
    }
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

    /// Non-power-of-two images resample as llvmpipe generates them: every level of a 41 × 7
    /// and a 5 × 3 image (texel (x, y) = R (37x + 33), G (53y + 87), B (17(x ^ y) + 3), A 255,
    /// mod 256) against glGetTexImage of the levels glGenerateMipmap made on Mesa 22.3.6
    /// llvmpipe (the first 12 texels of each level, RGB).
    #[test]
    fn npot_levels_are_llvmpipes() {
        let image = |w: u32, h: u32| {
            let t = (0..h).flat_map(|y| (0..w).map(move |x| u32::from_le_bytes([((x * 37 + 33) & 255) as u8, ((y * 53 + 87) & 255) as u8, (((x ^ y) * 17 + 3) & 255) as u8, 255])));
            level(w, h, 0, t.collect())
        };
        // glGetTexImage's RGB bytes printed as rrggbb: r << 16 | g << 8 | b.
        let rgb = |l: &Level| l.texels.iter().take(12).map(|t| t.to_le_bytes()).map(|[r, g, b, _]| (r as u32) << 16 | (g as u32) << 8 | b as u32).collect::<Vec<_>>();
        let want41: [&[u32]; 5] = [
            &[0x347a0b, 0x807a2d, 0xcc7a4f, 0x6b7a71, 0x647a92, 0xb07ab4, 0x287ad6, 0x477a98, 0x937a19, 0xdf7a3b, 0x2b7a5d, 0x777a82],
            &[0x5af61c, 0x9cf65e, 0x8af6a1, 0x38f6cc, 0xb9f625, 0x51f66d, 0x69f69f, 0x80f679, 0x6ff648, 0xb0f691],
            &[0x7bf63d, 0x61f6b7, 0x85f649, 0x75f68c, 0x90f66d],
            &[0x68f699, 0x7cf684],
            &[0x72f68f],
        ];
        let want5: [&[u32]; 2] = [&[0x3d8c07, 0x998c32], &[0x6b8c1d]];
        for (img, want) in [(image(41, 7), &want41[..]), (image(5, 3), &want5[..])] {
            let got = generate(&img);
            assert_eq!(got.len(), want.len());
            for (l, w) in got.iter().zip(want) {
                assert_eq!(&rgb(l)[..], *w, "{}×{}", l.width, l.height);
            }
        }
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
