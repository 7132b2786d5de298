//! Client pixel memory ↔ RGBA8 texels for glTexImage / glTexSubImage (unpack, §3.6.4–3.6.5,
//! §3.8.1) and glGetTexImage (pack, §6.1.4 with §4.3.2).
//!
//! ## Unpack
//! bytes (UNPACK_* layout, SWAP_BYTES) ─► elements ─► floats: unsigned c/(2^b−1), signed
//! (2c+1)/(2^b−1) (GL 2.1 Table 2.9), FLOAT as is, packed fields c/(2^b−1) ─► RGBA
//! (missing R,G,B = 0, A = 1; LUMINANCE copied to R,G,B) ─► pixel transfer (identity: glemu
//! has no scale/bias/maps) ─► clamp [0,1] (NaN → 0) ─► 8 bits, round to nearest, ties to
//! even (as Mesa's `_mesa_float_to_unorm`; integer sources never tie at 8 bits).
//! The result is a "raw" RGBA8 image; [`to_base`] then applies Table 3.15 and the storage
//! expansion of `texture::mod` when the target level's base format is known (at execute
//! time, so a display list can hold the unpacked pixels before the format is checked).
//!
//! ## Pack
//! stored texel ─► Table 6.1 (LUMINANCE → (L,0,0,1), …) ─► format components (L = R) ─►
//! type: unsigned round(f·(2^b−1)); signed round(f·(2^(b−1)−1)) as Mesa (not GL 2.1's
//! ((2^b−1)f − 1)/2, see `encode`); FLOAT c/255.
//!
//! Unpack of signed types follows GL 2.1 ((2c+1)/(2^b−1)); Mesa uses c/(2^(b−1)−1)
//! clamped at −1, so small positive BYTE values differ by one (BYTE 1: 3 here, 2 in Mesa;
//! probed). Both map 127 to 255 and negatives to 0.

use super::format::{ClientFormat, Comp, PixType};
use super::BaseFormat;
use crate::framebuffer::{pack_rgba, unpack_rgba};
use crate::state::fragment::PixelStoreModes;

/// Byte layout of a w × h client image (§3.6.4, Table 3.1 / §4.3.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Layout {
    /// Offset of the first group used (after SKIP_ROWS / SKIP_PIXELS).
    pub start: usize,
    pub stride: usize,
    /// Bytes per group.
    pub group: usize,
    /// Bytes the image spans from the start of client memory (0 for an empty image).
    pub total: usize,
}

/// The layout, or None on arithmetic overflow or negative sizes.
pub fn layout(m: &PixelStoreModes, w: i32, h: i32, cf: &ClientFormat) -> Option<Layout> {
    if w < 0 || h < 0 {
        return None;
    }
    let (w, h) = (w as usize, h as usize);
    let n = cf.elements();
    let s = cf.ty.size();
    let l = if m.row_length > 0 { m.row_length as usize } else { w };
    let a = m.alignment.max(1) as usize;
    let k = if s >= a { n.checked_mul(l)? } else { (a / s).checked_mul(s.checked_mul(n)?.checked_mul(l)?.div_ceil(a))? };
    let stride = k.checked_mul(s)?;
    let group = n * s;
    let start = (m.skip_rows.max(0) as usize).checked_mul(stride)?.checked_add((m.skip_pixels.max(0) as usize).checked_mul(group)?)?;
    let total = if w == 0 || h == 0 {
        0
    } else {
        start.checked_add((h - 1).checked_mul(stride)?)?.checked_add(w.checked_mul(group)?)?
    };
    Some(Layout { start, stride, group, total })
}

/// Bytes of client memory a w × h image of `format` / `ty` reads under `m`; None for a
/// bad format/type, negative sizes or overflow.
pub fn required_len(m: &PixelStoreModes, w: i32, h: i32, format: u32, ty: u32) -> Option<usize> {
    let cf = super::format::client_format(format, ty).ok()?;
    layout(m, w, h, &cf).map(|l| l.total)
}

/// One element (native byte order after any swap) as a float per Table 2.9.
fn element_reader(ty: PixType) -> fn(&[u8]) -> f64 {
    match ty {
        PixType::U8 => |b| b[0] as f64 / 255.0,
        PixType::I8 => |b| (2.0 * (b[0] as i8) as f64 + 1.0) / 255.0,
        PixType::U16 => |b| u16::from_ne_bytes([b[0], b[1]]) as f64 / 65535.0,
        PixType::I16 => |b| (2.0 * i16::from_ne_bytes([b[0], b[1]]) as f64 + 1.0) / 65535.0,
        PixType::U32 => |b| u32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64 / 4294967295.0,
        PixType::I32 => |b| (2.0 * i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64 + 1.0) / 4294967295.0,
        PixType::F32 => |b| f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as f64,
        // Packed groups are decoded by fields (see `unpack`).
        PixType::Packed(_) => |_| 0.0,
    }
}

fn raw_packed(b: &[u8]) -> u32 {
    match b.len() {
        1 => b[0] as u32,
        2 => u16::from_ne_bytes([b[0], b[1]]) as u32,
        _ => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
    }
}

/// A float in [0, 1] (clamped; NaN → 0) to 8 bits, nearest, ties to even.
pub fn to_unorm8(x: f64) -> u8 {
    let c = if x.is_nan() { 0.0 } else { x.clamp(0.0, 1.0) };
    (c * 255.0).round_ties_even() as u8
}

/// Unpack a w × h client image to raw RGBA8 (R in the low byte; Table 3.15 not yet
/// applied). None when `data` is shorter than [`layout`]'s total (nothing is read then).
///
/// DEPTH_COMPONENT data gives each depth in [0, 1] (clamped, NaN → 0; §3.6.5's final
/// clamp) as the bits of an f32 instead ([`depth_from_f32`] stores it in a level);
/// DEPTH_STENCIL data its UNSIGNED_INT_24_8 element as it is (depth << 8 | stencil;
/// [`ds_texel`] stores it).
pub fn unpack(data: &[u8], w: i32, h: i32, cf: &ClientFormat, m: &PixelStoreModes) -> Option<Vec<u32>> {
    let lay = layout(m, w, h, cf)?;
    if data.len() < lay.total {
        return None;
    }
    let (w, h) = (w as usize, h as usize);
    if w == 0 || h == 0 {
        // Nothing to read (the row loop below would slice rows the layout does not have).
        return Some(Vec::new());
    }
    if cf.is_depth() {
        return unpack_depth(data, w, h, cf, m, &lay);
    }
    let mut out = Vec::new();
    out.try_reserve_exact(w.checked_mul(h)?).ok()?;
    let s = cf.ty.size();
    let swap = m.swap_bytes && s > 1;
    let read = element_reader(cf.ty);
    // Index into [R, G, B, A] of each component (L: R, copied to G and B afterwards).
    let slot: Vec<usize> = cf.comps.iter().map(|c| match c {
        Comp::R | Comp::L | Comp::D | Comp::S => 0,
        Comp::G => 1,
        Comp::B => 2,
        Comp::A => 3,
    }).collect();
    let lum = cf.comps.contains(&Comp::L);
    let mut row = vec![0u8; w * lay.group];
    for j in 0..h {
        let o = lay.start + j * lay.stride;
        row.copy_from_slice(&data[o..o + w * lay.group]);
        if swap {
            for e in row.chunks_exact_mut(s) {
                e.reverse();
            }
        }
        if cf.ty == PixType::U8 {
            // Bytes are already 8-bit unsigned normalized: no arithmetic.
            for g in row.chunks_exact(lay.group) {
                let mut rgba = [0u8, 0, 0, 255];
                for (&v, &k) in g.iter().zip(&slot) {
                    rgba[k] = v;
                }
                if lum {
                    rgba[1] = rgba[0];
                    rgba[2] = rgba[0];
                }
                out.push(pack_rgba(rgba));
            }
            continue;
        }
        for g in row.chunks_exact(lay.group) {
            let mut rgba = [0.0f64, 0.0, 0.0, 1.0];
            if let PixType::Packed(p) = cf.ty {
                let raw = raw_packed(g);
                for (i, &k) in slot.iter().enumerate() {
                    let (shift, bits) = p.field(i);
                    let mask = (1u32 << bits) - 1;
                    rgba[k] = ((raw >> shift) & mask) as f64 / mask as f64;
                }
            } else {
                for (i, &k) in slot.iter().enumerate() {
                    rgba[k] = read(&g[i * s..i * s + s]);
                }
            }
            if lum {
                rgba[1] = rgba[0];
                rgba[2] = rgba[0];
            }
            out.push(pack_rgba(rgba.map(to_unorm8)));
        }
    }
    Some(out)
}

/// DEPTH_COMPONENT client data (a single component of a non-packed type; packed types are
/// refused by `client_format`) to f32 bits of the clamped depth; DEPTH_STENCIL data (one
/// UNSIGNED_INT_24_8 element) to its raw value.
fn unpack_depth(data: &[u8], w: usize, h: usize, cf: &ClientFormat, m: &PixelStoreModes, lay: &Layout) -> Option<Vec<u32>> {
    let s = cf.ty.size();
    let swap = m.swap_bytes && s > 1;
    let read = element_reader(cf.ty);
    let mut out = Vec::new();
    out.try_reserve_exact(w.checked_mul(h)?).ok()?;
    let mut e = [0u8; 4];
    let ds = cf.is_depth_stencil();
    for j in 0..h {
        let row = &data[lay.start + j * lay.stride..][..w * lay.group];
        for g in row.chunks_exact(lay.group) {
            e[..s].copy_from_slice(&g[..s]);
            if swap {
                e[..s].reverse();
            }
            if ds {
                out.push(u32::from_ne_bytes(e));
                continue;
            }
            let d = read(&e[..s]);
            let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
            out.push((d as f32).to_bits());
        }
    }
    Some(out)
}

/// A depth in [0, 1] (f32 bits, as [`unpack`] gives it) as a `bits`-bit stored value:
/// d·(2^bits − 1) truncated, as llvmpipe stores glTexImage's depths (probed: 0.25 in a
/// 24-bit texture reads back as 4194303 / 16777215).
pub fn depth_from_f32(raw: u32, bits: u32) -> u32 {
    let d = f32::from_bits(raw) as f64;
    let d = if d.is_nan() { 0.0 } else { d.clamp(0.0, 1.0) };
    (d * super::depth_max(bits) as f64) as u32
}

/// A raw UNSIGNED_INT_24_8 value (depth << 8 | stencil) as a stored texel: a DEPTH_STENCIL
/// level's (depth | stencil << 24), or a depth level's `bits`-bit depth.
pub fn ds_texel(raw: u32, stencil_level: bool, bits: u32) -> u32 {
    if stencil_level {
        (raw >> 8) | (raw << 24)
    } else {
        convert_depth(raw >> 8, 24, bits)
    }
}

/// A `from`-bit depth value as a `to`-bit one, to nearest (glCopyTexImage from a depth
/// buffer of other depth; probed: 24-bit 0.375 → 16-bit 24576).
pub fn convert_depth(v: u32, from: u32, to: u32) -> u32 {
    if from == to {
        return v;
    }
    let (mf, mt) = (super::depth_max(from) as f64, super::depth_max(to) as f64);
    ((v.min(super::depth_max(from)) as f64 / mf * mt).round()) as u32
}

/// Pack `w × h` depth texels of `bits` bits (bottom row first; `stencil`: DEPTH_STENCIL
/// texels, [`ds_texel`]) as DEPTH_COMPONENT data of `cf`'s type into `out` by the pack
/// modes `m` (glGetTexImage; the caller checked the size). Unsigned types scale
/// d = v / (2^bits − 1) to their range to nearest, signed ones as [`pack`] does, FLOAT
/// gives d. DEPTH_STENCIL data is depth << 8 | stencil (a depth level's depth to 24 bits
/// to nearest, stencil 0).
#[allow(clippy::too_many_arguments)]
pub fn pack_depth(texels: &[u32], w: usize, h: usize, bits: u32, stencil: bool, cf: &ClientFormat, m: &PixelStoreModes, out: &mut [u8]) {
    let Some(lay) = layout(m, w as i32, h as i32, cf) else { return };
    let s = cf.ty.size();
    let swap = m.swap_bytes && s > 1;
    let max = super::depth_max(bits) as f64;
    let mask = if stencil { super::DS_DEPTH_MASK } else { u32::MAX };
    for j in 0..h {
        for i in 0..w {
            let t = texels[j * w + i];
            let d = (t & mask) as f64 / max;
            let o = lay.start + j * lay.stride + i * lay.group;
            let g = &mut out[o..o + s];
            if cf.is_depth_stencil() {
                let v = if stencil { ((t & mask) << 8) | (t >> 24) } else { convert_depth(t, bits, 24) << 8 };
                g.copy_from_slice(&v.to_ne_bytes());
                if swap {
                    g.reverse();
                }
                continue;
            }
            match cf.ty {
                PixType::U8 => g[0] = (d * 255.0).round() as u8,
                PixType::I8 => g[0] = (d * 127.0).round() as i8 as u8,
                PixType::U16 => g.copy_from_slice(&((d * 65535.0).round() as u16).to_ne_bytes()),
                PixType::I16 => g.copy_from_slice(&((d * 32767.0).round() as i16).to_ne_bytes()),
                PixType::U32 => g.copy_from_slice(&((d * 4294967295.0).round() as u32).to_ne_bytes()),
                PixType::I32 => g.copy_from_slice(&((d * 2147483647.0).round() as i32).to_ne_bytes()),
                PixType::F32 => g.copy_from_slice(&(d as f32).to_ne_bytes()),
                PixType::Packed(_) => {}
            }
            if swap {
                g.reverse();
            }
        }
    }
}

/// Raw RGBA8 → stored texel of `base`: keep the base format's components (Table 3.15;
/// L and I take R) and expand as `texture::mod` describes.
pub fn to_base(raw: u32, base: BaseFormat) -> u32 {
    let [r, g, b, a] = unpack_rgba(raw);
    pack_rgba(match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance => [r, r, r, 255],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, b, 255],
        BaseFormat::Rgba => [r, g, b, a],
        // Depth levels are stored by `depth_from_f32`, never from colours.
        BaseFormat::Depth => [r, g, b, a],
    })
}

/// A stored texel as glGetTexImage sees it (Table 6.1).
pub fn returned(texel: u32, base: BaseFormat) -> [u8; 4] {
    let [r, g, b, a] = unpack_rgba(texel);
    match base {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance | BaseFormat::Intensity => [r, 0, 0, 255],
        BaseFormat::LuminanceAlpha => [r, 0, 0, a],
        BaseFormat::Rgb => [r, g, b, 255],
        BaseFormat::Rgba | BaseFormat::Depth => [r, g, b, a],
    }
}

fn encode(c: u8, ty: PixType, out: &mut [u8]) {
    let f = c as f64 / 255.0;
    // Signed types: round(f·(2^(b−1) − 1)), as Mesa (and GL 4.2) pack them; GL 2.1's
    // ((2^b − 1)f − 1)/2 differs by at most one step and has ties (probed: ubyte 50 as
    // SHORT is 6425 in Mesa, 6424.5 by GL 2.1).
    let signed = |max: f64| (max * f).round();
    match ty {
        PixType::U8 => out[0] = c,
        PixType::I8 => out[0] = signed(127.0) as i8 as u8,
        PixType::U16 => out.copy_from_slice(&(c as u16 * 257).to_ne_bytes()),
        PixType::I16 => out.copy_from_slice(&(signed(32767.0) as i16).to_ne_bytes()),
        PixType::U32 => out.copy_from_slice(&(c as u32 * 0x0101_0101).to_ne_bytes()),
        PixType::I32 => out.copy_from_slice(&(signed(2147483647.0) as i32).to_ne_bytes()),
        PixType::F32 => out.copy_from_slice(&(f as f32).to_ne_bytes()),
        PixType::Packed(_) => {}
    }
}

/// Pack `w × h` stored texels (row-major, bottom row first) of `base` into `out` by the
/// pack modes `m`. The caller checked that `out` holds [`layout`]'s total.
pub fn pack(texels: &[u32], w: usize, h: usize, base: BaseFormat, cf: &ClientFormat, m: &PixelStoreModes, out: &mut [u8]) {
    let Some(lay) = layout(m, w as i32, h as i32, cf) else { return };
    let s = cf.ty.size();
    let swap = m.swap_bytes && s > 1;
    for j in 0..h {
        for i in 0..w {
            let rgba = returned(texels[j * w + i], base);
            let comp = |c: Comp| match c {
                Comp::R | Comp::L | Comp::D | Comp::S => rgba[0],
                Comp::G => rgba[1],
                Comp::B => rgba[2],
                Comp::A => rgba[3],
            };
            let o = lay.start + j * lay.stride + i * lay.group;
            let g = &mut out[o..o + lay.group];
            if let PixType::Packed(p) = cf.ty {
                let mut raw = 0u32;
                for (k, &c) in cf.comps.iter().enumerate() {
                    let (shift, bits) = p.field(k);
                    let max = ((1u64 << bits) - 1) as f64;
                    raw |= ((comp(c) as f64 / 255.0 * max).round() as u32) << shift;
                }
                match s {
                    1 => g[0] = raw as u8,
                    2 => g.copy_from_slice(&(raw as u16).to_ne_bytes()),
                    _ => g.copy_from_slice(&raw.to_ne_bytes()),
                }
            } else {
                for (k, &c) in cf.comps.iter().enumerate() {
                    encode(comp(c), cf.ty, &mut g[k * s..k * s + s]);
                }
            }
            if swap {
                for e in g.chunks_exact_mut(s) {
                    e.reverse();
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl_enums as gl;
    use crate::texture::format::client_format;

    fn modes(align: i32) -> PixelStoreModes {
        PixelStoreModes { alignment: align, ..Default::default() }
    }

    #[test]
    fn layout_alignment_and_skips() {
        let cf = client_format(gl::RGB, gl::UNSIGNED_BYTE).unwrap();
        assert_eq!(layout(&modes(4), 3, 2, &cf).unwrap().total, 12 + 9);
        assert_eq!(layout(&modes(1), 3, 2, &cf).unwrap().total, 18);
        assert_eq!(layout(&modes(8), 3, 2, &cf).unwrap().total, 16 + 9);
        let m = PixelStoreModes { row_length: 5, skip_rows: 1, skip_pixels: 2, ..modes(4) };
        // RGB ubyte row of 5 = 15 → 16; start = 16 + 6.
        assert_eq!(layout(&m, 2, 2, &cf).unwrap(), Layout { start: 22, stride: 16, group: 3, total: 22 + 16 + 6 });
        let p = client_format(gl::RGB, gl::UNSIGNED_SHORT_5_6_5).unwrap();
        assert_eq!(layout(&modes(4), 3, 2, &p).unwrap().total, 8 + 6);
        assert_eq!(required_len(&modes(4), 0, 5, gl::RGBA, gl::FLOAT), Some(0));
        assert_eq!(required_len(&modes(4), 1, 1, gl::RGBA, gl::BITMAP), None);
        let long = PixelStoreModes { row_length: i32::MAX, ..modes(8) };
        assert_eq!(required_len(&long, 4, 4, gl::RGBA, gl::FLOAT), Some(3 * (i32::MAX as usize) * 16 + 64));
        let huge = PixelStoreModes { skip_rows: i32::MAX, ..long };
        assert_eq!(required_len(&huge, 4, 4, gl::RGBA, gl::FLOAT), None, "2^66 bytes: overflow");
    }

    #[test]
    fn conversions() {
        let m = modes(1);
        let px = |data: &[u8], f, t| unpack(data, 1, 1, &client_format(f, t).unwrap(), &m).unwrap()[0].to_le_bytes();
        assert_eq!(px(&[10, 20, 30], gl::BGR, gl::UNSIGNED_BYTE), [30, 20, 10, 255]);
        assert_eq!(px(&[77], gl::LUMINANCE, gl::UNSIGNED_BYTE), [77, 77, 77, 255]);
        assert_eq!(px(&[9], gl::GREEN, gl::UNSIGNED_BYTE), [0, 9, 0, 255]);
        // BYTE: (2c+1)/255 → 2c+1 at 8 bits; negatives clamp to 0.
        assert_eq!(px(&[64, 0x80, 127, 0], gl::RGBA, gl::BYTE), [129, 0, 255, 1]);
        let us: Vec<u8> = [65535u16, 0, 32896, 257].iter().flat_map(|v| v.to_ne_bytes()).collect();
        assert_eq!(px(&us, gl::RGBA, gl::UNSIGNED_SHORT), [255, 0, 128, 1]);
        let f: Vec<u8> = [0.5f32, 2.0, -1.0, f32::NAN].iter().flat_map(|v| v.to_ne_bytes()).collect();
        assert_eq!(px(&f, gl::RGBA, gl::FLOAT), [128, 255, 0, 0], "127.5 ties to even");
        // 5_6_5: R = 31, G = 0, B = 31.
        assert_eq!(px(&0xF81Fu16.to_ne_bytes(), gl::RGB, gl::UNSIGNED_SHORT_5_6_5), [255, 0, 255, 255]);
        assert_eq!(px(&0x001Fu16.to_ne_bytes(), gl::RGB, gl::UNSIGNED_SHORT_5_6_5_REV), [255, 0, 0, 255]);
        assert_eq!(px(&0x8000u16.to_ne_bytes(), gl::BGRA, gl::UNSIGNED_SHORT_1_5_5_5_REV), [0, 0, 0, 255]);
        assert_eq!(px(&0x11223344u32.to_ne_bytes(), gl::RGBA, gl::UNSIGNED_INT_8_8_8_8), [0x11, 0x22, 0x33, 0x44]);
        assert_eq!(px(&0x11223344u32.to_ne_bytes(), gl::RGBA, gl::UNSIGNED_INT_8_8_8_8_REV), [0x44, 0x33, 0x22, 0x11]);
        assert_eq!(px(&[0b1110_0010], gl::RGB, gl::UNSIGNED_BYTE_3_3_2), [255, 0, 170, 255]);
    }

    #[test]
    fn swap_and_short_data() {
        let m = PixelStoreModes { swap_bytes: true, ..modes(1) };
        let cf = client_format(gl::ALPHA, gl::UNSIGNED_SHORT).unwrap();
        // Bytes [0x00, 0xFF] swapped are [0xFF, 0x00]: 0x00FF read little-endian.
        let v = unpack(&[0x00, 0xFF], 1, 1, &cf, &m).unwrap();
        let want = if cfg!(target_endian = "little") { 1 } else { 254 };
        assert_eq!(v[0].to_le_bytes()[3], want);
        assert!(unpack(&[0; 3], 2, 1, &cf, &modes(1)).is_none(), "4 bytes needed");
    }

    #[test]
    fn base_and_pack() {
        let raw = pack_rgba([10, 20, 30, 40]);
        assert_eq!(to_base(raw, BaseFormat::Intensity).to_le_bytes(), [10; 4]);
        assert_eq!(to_base(raw, BaseFormat::Alpha).to_le_bytes(), [0, 0, 0, 40]);
        let t = to_base(raw, BaseFormat::LuminanceAlpha);
        let cf = client_format(gl::RGBA, gl::UNSIGNED_BYTE).unwrap();
        let mut out = [0u8; 4];
        pack(&[t], 1, 1, BaseFormat::LuminanceAlpha, &cf, &modes(4), &mut out);
        assert_eq!(out, [10, 0, 0, 40], "Table 6.1");
        let cf = client_format(gl::RGBA, gl::BYTE).unwrap();
        pack(&[pack_rgba([255, 0, 1, 3])], 1, 1, BaseFormat::Rgba, &cf, &modes(4), &mut out);
        assert_eq!(out, [127, 0, 0, 1], "round(c·127/255)");
        // Mesa (probed): ubyte 200, 100, 50, 25 as SHORT.
        let cf = client_format(gl::RGBA, gl::SHORT).unwrap();
        let mut out = [0u8; 8];
        pack(&[pack_rgba([200, 100, 50, 25])], 1, 1, BaseFormat::Rgba, &cf, &modes(4), &mut out);
        let s: Vec<i16> = out.chunks(2).map(|b| i16::from_ne_bytes([b[0], b[1]])).collect();
        assert_eq!(s, [25700, 12850, 6425, 3212]);
    }
}
