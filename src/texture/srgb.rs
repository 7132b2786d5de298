//! sRGB textures (GL 2.1 §3.8.15, EXT_texture_sRGB): the SRGB / SLUMINANCE internal
//! formats of Table 3.17.
//!
//! ## Design
//! A level keeps the encoded texels it was given (glGetTexImage, glTexSubImage, copies
//! and rendering into it see and write those, unconverted: GL 2.1 has no
//! FRAMEBUFFER_SRGB). §3.8.15 converts R, G and B (L for SLUMINANCE) to linear "on each
//! sample prior to filtering", alpha unchanged. Because that conversion is per texel, the
//! sampler is handed a decoded copy of each level — fetching from the copy is decoding each
//! fetched texel — and every filter, wrap mode and SIMD kernel works unchanged on it.
//!
//! The copies are made when a sampler is built (state validation, `units.rs`) and cached
//! per level in the object ([`LinearCache`]): an entry holds a `Weak` to the level it was
//! decoded from, and is reused while that level is still the object's. glTexImage replaces
//! the level's `Arc`; glTexSubImage and rendering into the texture go through
//! `Arc::make_mut`, which moves or copies the level to a new allocation whenever a `Weak`
//! to it exists — either way the pointer changes and the entry no longer matches, so a
//! stale copy is never sampled, and nothing else had to learn about the cache.
//!
//! ## Precision
//! The copy is 8-bit: each value is the §3.8.15 formula evaluated in f64 and rounded to
//! nearest. llvmpipe decodes to float (a polynomial approximation) and filters in float;
//! here the decoded values are rounded once more before the 8.8 filter. Measured against
//! llvmpipe in `tests/README.md` (sRGB row).
//!
//! ## Mipmap generation
//! EXT_texture_sRGB leaves the space of the box filter to the implementation; this follows
//! Mesa 22.3.6 (probed: 300 random 2×2 images per format). glGenerateMipmap /
//! GENERATE_MIPMAP average SRGB and SRGB_ALPHA levels in linear space (0 and 255 give 187,
//! 10 and 50 give 36 — not 128 and 30), alpha as stored: [`avg_linear`] decodes, averages
//! the taps in f32, encodes with the inverse formula and rounds (within 1 of every probed
//! value: llvmpipe's conversions are approximations). SLUMINANCE and SLUMINANCE_ALPHA
//! levels Mesa averages as stored, truncating: sum / 4 (0 mismatches of 900 values), which
//! [`avg_truncated`] reproduces.

use super::{Level, LevelRef};
use crate::gl_enums as gl;
use std::sync::{Arc, Mutex, OnceLock, Weak};

/// Whether `internal_format` is one of the sRGB formats (its R, G, B are decoded).
pub fn is_srgb(internal_format: i32) -> bool {
    matches!(
        internal_format as u32,
        gl::SRGB
            | gl::SRGB8
            | gl::SRGB_ALPHA
            | gl::SRGB8_ALPHA8
            | gl::SLUMINANCE
            | gl::SLUMINANCE8
            | gl::SLUMINANCE_ALPHA
            | gl::SLUMINANCE8_ALPHA8
            | gl::COMPRESSED_SRGB
            | gl::COMPRESSED_SRGB_ALPHA
            | gl::COMPRESSED_SLUMINANCE
            | gl::COMPRESSED_SLUMINANCE_ALPHA
    )
}

/// §3.8.15: c_l = c_s / 12.92 for c_s ≤ 0.04045, ((c_s + 0.055) / 1.055)^2.4 otherwise.
pub fn to_linear(cs: f64) -> f64 {
    if cs <= 0.04045 {
        cs / 12.92
    } else {
        ((cs + 0.055) / 1.055).powf(2.4)
    }
}

/// The inverse (the sRGB standard's encoding), for mipmap generation.
pub fn to_srgb(cl: f64) -> f64 {
    if cl <= 0.0031308 {
        cl * 12.92
    } else {
        1.055 * cl.powf(1.0 / 2.4) - 0.055
    }
}

struct Tables {
    /// Encoded byte → linear byte (rounded to nearest).
    byte: [u8; 256],
    /// Encoded byte → linear value in [0, 1].
    float: [f32; 256],
}

fn tables() -> &'static Tables {
    static T: OnceLock<Tables> = OnceLock::new();
    T.get_or_init(|| {
        let mut t = Tables { byte: [0; 256], float: [0.0; 256] };
        for i in 0..256 {
            let l = to_linear(i as f64 / 255.0);
            t.byte[i] = (l * 255.0).round() as u8;
            t.float[i] = l as f32;
        }
        t
    })
}

/// An RGBA8 texel (R in the low byte) with R, G, B decoded, alpha kept.
pub fn decode_texel(t: u32) -> u32 {
    let b = &tables().byte;
    let [r, g, bl, a] = t.to_le_bytes();
    u32::from_le_bytes([b[r as usize], b[g as usize], b[bl as usize], a])
}

/// The linear internal format a decoded copy reports (so it is never decoded twice).
fn linear_format(internal_format: i32) -> i32 {
    (match internal_format as u32 {
        gl::SRGB | gl::SRGB8 | gl::COMPRESSED_SRGB => gl::RGB8,
        gl::SRGB_ALPHA | gl::SRGB8_ALPHA8 | gl::COMPRESSED_SRGB_ALPHA => gl::RGBA8,
        gl::SLUMINANCE | gl::SLUMINANCE8 | gl::COMPRESSED_SLUMINANCE => gl::LUMINANCE8,
        gl::SLUMINANCE_ALPHA | gl::SLUMINANCE8_ALPHA8 | gl::COMPRESSED_SLUMINANCE_ALPHA => gl::LUMINANCE8_ALPHA8,
        f => f,
    }) as i32
}

/// The level as the sampler must see it: decoded when its format is sRGB.
pub fn decode_level(l: &Level) -> Level {
    Level { internal_format: linear_format(l.internal_format), texels: l.texels.iter().map(|&t| decode_texel(t)).collect(), ..l.clone() }
}

/// How mipmap generation averages the taps of a level of `internal_format` (module note),
/// or None for a linear format.
pub fn mipmap_average(internal_format: i32) -> Option<fn(&[u32; 4]) -> u32> {
    match internal_format as u32 {
        gl::SLUMINANCE | gl::SLUMINANCE8 | gl::COMPRESSED_SLUMINANCE | gl::SLUMINANCE_ALPHA | gl::SLUMINANCE8_ALPHA8 | gl::COMPRESSED_SLUMINANCE_ALPHA => {
            Some(avg_truncated)
        }
        f if is_srgb(f as i32) => Some(avg_linear),
        _ => None,
    }
}

/// Per-byte ⌊sum / 4⌋ of four taps, as stored.
pub fn avg_truncated(t: &[u32; 4]) -> u32 {
    let mut out = [0u8; 4];
    for (c, o) in out.iter_mut().enumerate() {
        *o = (t.iter().map(|&x| x.to_le_bytes()[c] as u32).sum::<u32>() / 4) as u8;
    }
    u32::from_le_bytes(out)
}

/// Per-byte average of four taps in linear space for R, G, B and as stored for alpha
/// ((sum + 2) / 4), re-encoded and rounded to nearest.
pub fn avg_linear(t: &[u32; 4]) -> u32 {
    let f = &tables().float;
    let mut out = [0u8; 4];
    for c in 0..3 {
        let sum: f32 = t.iter().map(|&x| f[x.to_le_bytes()[c] as usize]).sum();
        out[c] = (to_srgb((sum / 4.0) as f64) * 255.0).round().clamp(0.0, 255.0) as u8;
    }
    let sa: u32 = t.iter().map(|&x| x >> 24).sum();
    out[3] = ((sa + 2) / 4) as u8;
    u32::from_le_bytes(out)
}

/// Decoded copies of an object's sRGB levels (module note). Cloning an object (or the
/// cache) starts an empty cache; two caches always compare equal (derived data).
#[derive(Default)]
pub struct LinearCache(Mutex<Vec<(Weak<Level>, LevelRef)>>);

impl Clone for LinearCache {
    fn clone(&self) -> Self {
        LinearCache::default()
    }
}

impl PartialEq for LinearCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl std::fmt::Debug for LinearCache {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("LinearCache")
    }
}

impl LinearCache {
    /// `levels` with every sRGB level replaced by its decoded copy (cached; module note).
    /// The cache then holds exactly the levels of this call.
    pub fn sampled(&self, levels: Vec<Vec<LevelRef>>) -> Vec<Vec<LevelRef>> {
        if !levels.iter().flatten().any(|l| is_srgb(l.internal_format)) {
            return levels;
        }
        let mut cache = self.0.lock().unwrap_or_else(|e| e.into_inner());
        let mut next = Vec::new();
        let out = levels
            .into_iter()
            .map(|face| {
                face.into_iter()
                    .map(|l| {
                        if !is_srgb(l.internal_format) {
                            return l;
                        }
                        let hit = cache.iter().find(|(w, _)| w.upgrade().is_some_and(|o| Arc::ptr_eq(&o, &l))).map(|(_, d)| d.clone());
                        let d = hit.unwrap_or_else(|| Arc::new(decode_level(&l)));
                        next.push((Arc::downgrade(&l), d.clone()));
                        d
                    })
                    .collect()
            })
            .collect();
        *cache = next;
        out
    }

    /// Number of cached copies (tests).
    pub fn len(&self) -> usize {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).len()
    }

    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::texture::BaseFormat;

    #[test]
    fn formula_points() {
        // §3.8.15 at the ends, the linear segment and a midpoint.
        assert_eq!(decode_texel(0xFF00_0000), 0xFF00_0000);
        assert_eq!(decode_texel(0x80FF_FFFF), 0x80FF_FFFF, "255 → 255, alpha kept");
        // 10/255 = 0.0392 ≤ 0.04045: 10 / 12.92 = 0.774 → 1; 100 → 32.497 → 32; 188 → 127.9 → 128.
        assert_eq!(decode_texel(u32::from_le_bytes([10, 100, 188, 7])).to_le_bytes(), [1, 32, 128, 7]);
        for i in 0..=255u32 {
            let d = decode_texel(i) & 0xFF;
            assert_eq!(d, (to_linear(i as f64 / 255.0) * 255.0).round() as u32);
            assert!((to_srgb(to_linear(i as f64 / 255.0)) * 255.0 - i as f64).abs() < 1e-9, "inverse at {i}");
        }
    }

    #[test]
    fn mipmap_average_is_linear() {
        // As llvmpipe (probed): 0 and 255 → 187.5 here (rounds to 188; llvmpipe 187), 10 and 50 → 36.
        let t = |v: u8, a: u8| u32::from_le_bytes([v, v, v, a]);
        let avg = mipmap_average(gl::SRGB8_ALPHA8 as i32).unwrap();
        assert_eq!(avg(&[t(0, 0), t(255, 255), t(0, 0), t(255, 255)]).to_le_bytes(), [188, 188, 188, 128]);
        assert_eq!(avg(&[t(10, 10), t(50, 50), t(10, 10), t(50, 50)]).to_le_bytes(), [36, 36, 36, 30]);
        assert_eq!(avg(&[t(77, 3); 4]), t(77, 3), "equal taps give themselves");
        // SLUMINANCE: as stored, truncated (Mesa: 0 and 255 → 127 for luminance and alpha).
        let lum = mipmap_average(gl::SLUMINANCE8_ALPHA8 as i32).unwrap();
        assert_eq!(lum(&[t(0, 0), t(255, 255), t(0, 0), t(255, 255)]).to_le_bytes(), [127, 127, 127, 127]);
        assert_eq!(lum(&[t(1, 9), t(2, 9), t(2, 9), t(2, 10)]).to_le_bytes(), [1, 1, 1, 9]);
        assert!(mipmap_average(gl::RGBA8 as i32).is_none());
    }

    #[test]
    fn cache_follows_the_level() {
        let lv = |v: u8| Arc::new(Level { width: 1, height: 1, border: 0, internal_format: gl::SRGB8 as i32, base: BaseFormat::Rgb, texels: vec![u32::from_le_bytes([v, v, v, 255])] });
        let cache = LinearCache::default();
        let mut a = lv(100);
        let d1 = cache.sampled(vec![vec![a.clone()]]);
        assert_eq!(d1[0][0].texels[0].to_le_bytes(), [32, 32, 32, 255]);
        assert_eq!(d1[0][0].internal_format, gl::RGB8 as i32);
        let d2 = cache.sampled(vec![vec![a.clone()]]);
        assert!(Arc::ptr_eq(&d1[0][0], &d2[0][0]), "reused while the level is the same");
        // glTexSubImage's path: make_mut on the level (unique here, a Weak in the cache).
        Arc::make_mut(&mut a).texels[0] = u32::from_le_bytes([188, 188, 188, 255]);
        let d3 = cache.sampled(vec![vec![a.clone()]]);
        assert_eq!(d3[0][0].texels[0].to_le_bytes(), [128, 128, 128, 255], "edited level decoded again");
        assert_eq!(cache.len(), 1);
        let plain = Arc::new(Level { internal_format: gl::RGB8 as i32, ..(*a).clone() });
        assert!(Arc::ptr_eq(&cache.sampled(vec![vec![plain.clone()]])[0][0], &plain), "linear levels pass through");
    }
}
