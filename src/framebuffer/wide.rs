//! Colour buffers of more than 8 bits per channel: the 16-bit unorm and 32-bit float buffers
//! OSMesa renders to when OSMesaMakeCurrent is given GL_UNSIGNED_SHORT or GL_FLOAT.
//!
//! Storage: one `[f32; 4]` per pixel (`Framebuffer::wide`; the RGBA8 `color` store is empty
//! meanwhile). A 16-bit buffer holds each channel as `k / 65535` exactly as it converts back
//! (`(v · 65535).round()` gives `k`); a float buffer holds the values themselves. Formats
//! without alpha hold alpha 1, which is what reads and blending as destination alpha see.
//!
//! What each holds, as Mesa 22.3.6 llvmpipe (R16G16B16A16_UNORM and R32G32B32A32_FLOAT
//! render targets, probed):
//! - 16-bit: every write clamps to [0, 1] and rounds `v · 65535` (f32) half up: the clear
//!   colour 0.7 stores 45875, 0.3 stores 19661 (llvmpipe's values);
//! - float: fragment colours are in [0, 1] (vertex colours, texture environments and fog are
//!   clamped, GL 2.1 §2.14.6, §3.8.13), but blending is not clamped (ARB_color_buffer_float's
//!   CLAMP_FRAGMENT_COLOR = FIXED_ONLY, Mesa's default: ONE/ONE of 0.6 over 1.5 stores 2.1);
//!   `OSMesaColorClamp(GL_TRUE)` clamps every write to [0, 1] as Mesa's does.
//!
//! Client layouts: RGBA, BGRA, ARGB, RGB and BGR with 16-bit or float channels, in the
//! order the layout names (Mesa 22.3's gallium OSMesa writes RGBA order for BGRA and ARGB of
//! these types; tests/README.md records the divergence).

use super::{ColorFormat, CopyError, Framebuffer};
use crate::gl_enums as gl;

/// The component type of a wide client buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WideType {
    /// GL_UNSIGNED_SHORT: unorm16, native endian.
    U16,
    /// GL_FLOAT: native-endian f32.
    F32,
}

/// Channel order of a client layout.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Layout {
    Rgba,
    Bgra,
    Argb,
    Rgb,
    Bgr,
}

impl Layout {
    /// For each memory channel, the RGBA channel it holds.
    fn order(self) -> &'static [usize] {
        match self {
            Layout::Rgba => &[0, 1, 2, 3],
            Layout::Bgra => &[2, 1, 0, 3],
            Layout::Argb => &[3, 0, 1, 2],
            Layout::Rgb => &[0, 1, 2],
            Layout::Bgr => &[2, 1, 0],
        }
    }
    pub fn has_alpha(self) -> bool {
        matches!(self, Layout::Rgba | Layout::Bgra | Layout::Argb)
    }
}

/// A client buffer of 16-bit or float channels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WideFormat {
    pub layout: Layout,
    pub ty: WideType,
}

impl WideFormat {
    /// From OSMesa's `format` and OSMesaMakeCurrent's `type` (GL_UNSIGNED_SHORT, GL_FLOAT).
    pub fn from_osmesa(format: u32, ty: u32) -> Option<WideFormat> {
        let layout = match format {
            gl::RGBA => Layout::Rgba,
            super::OSMESA_BGRA => Layout::Bgra,
            super::OSMESA_ARGB => Layout::Argb,
            gl::RGB => Layout::Rgb,
            super::OSMESA_BGR => Layout::Bgr,
            _ => return None,
        };
        let ty = match ty {
            gl::UNSIGNED_SHORT => WideType::U16,
            gl::FLOAT => WideType::F32,
            _ => return None,
        };
        Some(WideFormat { layout, ty })
    }
    pub fn color_format(self) -> ColorFormat {
        match (self.ty, self.layout.has_alpha()) {
            (WideType::U16, true) => ColorFormat::Rgba16,
            (WideType::U16, false) => ColorFormat::Rgb16,
            (WideType::F32, true) => ColorFormat::Rgba32F,
            (WideType::F32, false) => ColorFormat::Rgb32F,
        }
    }
    fn channel_bytes(self) -> usize {
        match self.ty {
            WideType::U16 => 2,
            WideType::F32 => 4,
        }
    }
    pub fn bytes_per_pixel(self) -> usize {
        self.layout.order().len() * self.channel_bytes()
    }
    /// Write one pixel (`out` is [`Self::bytes_per_pixel`] long).
    pub fn encode(self, v: [f32; 4], out: &mut [u8]) {
        let n = self.channel_bytes();
        for (d, &c) in out.chunks_exact_mut(n).zip(self.layout.order()) {
            match self.ty {
                WideType::U16 => d.copy_from_slice(&unorm16(v[c]).to_ne_bytes()),
                WideType::F32 => d.copy_from_slice(&v[c].to_ne_bytes()),
            }
        }
    }
    /// Read one pixel; alpha is 1 for layouts without it.
    pub fn decode(self, p: &[u8]) -> [f32; 4] {
        let mut v = [0.0, 0.0, 0.0, 1.0];
        let n = self.channel_bytes();
        for (b, &c) in p.chunks_exact(n).zip(self.layout.order()) {
            v[c] = match self.ty {
                WideType::U16 => u16::from_ne_bytes([b[0], b[1]]) as f32 / 65535.0,
                WideType::F32 => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            };
        }
        v
    }
}

/// How values are stored in a wide buffer: 16-bit quantisation or float, with or without
/// clamping, alpha forced to 1 or kept. Chosen once per format (no per-pixel test of it).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Store {
    unorm16: bool,
    clamp: bool,
    alpha: bool,
}

/// `v · 65535` rounded half up in f32, as llvmpipe stores unorm16 (v in [0, 1]) when it
/// clears and converts client data.
#[inline(always)]
pub fn unorm16(v: f32) -> u16 {
    (crate::fragment::convert::sat01(v) * 65535.0 + 0.5) as u16
}

/// A fragment colour (blended or not) to unorm16 as llvmpipe's fragment shader converts it
/// (gallivm's float-to-unorm conversion for 16 bits): `v · 65535/65536 + 128` in f32, whose
/// low 16 mantissa bits are the value — two f32 roundings, so it differs from [`unorm16`]
/// where v · 65535 lies within an ulp of a half (probed: 0.7 → 45874, 0.3 → 19660, where
/// [`unorm16`] gives 45875, 19661).
#[inline(always)]
pub fn unorm16_fragment(v: f32) -> u16 {
    let x = crate::fragment::convert::sat01(v) * (65535.0 / 65536.0) + 128.0;
    (x.to_bits() & 0xFFFF) as u16
}

impl Store {
    /// For a wide format; `clamp` is OSMesaColorClamp's (16-bit buffers always clamp).
    pub fn new(f: ColorFormat, clamp: bool) -> Store {
        let unorm16 = matches!(f, ColorFormat::Rgba16 | ColorFormat::Rgb16);
        Store { unorm16, clamp: clamp || unorm16, alpha: matches!(f, ColorFormat::Rgba16 | ColorFormat::Rgba32F) }
    }
    /// Whether the buffer holds unorm16 values (GL_UNSIGNED_SHORT).
    pub fn is_unorm16(&self) -> bool {
        self.unorm16
    }
    /// The value the buffer holds after writing `v` (a clear colour, client or blitted data).
    #[inline(always)]
    pub fn apply(&self, v: [f32; 4]) -> [f32; 4] {
        self.store_with(v, unorm16)
    }
    /// The value the buffer holds after a fragment writes `v`: 16-bit buffers convert it as
    /// llvmpipe's fragment shader does ([`unorm16_fragment`]).
    #[inline(always)]
    pub fn apply_fragment(&self, v: [f32; 4]) -> [f32; 4] {
        self.store_with(v, unorm16_fragment)
    }
    #[inline(always)]
    fn store_with(&self, v: [f32; 4], to16: fn(f32) -> u16) -> [f32; 4] {
        let mut o = v;
        if self.unorm16 {
            o = v.map(|c| to16(c) as f32 / 65535.0);
        } else if self.clamp {
            o = v.map(crate::fragment::convert::sat01);
        }
        if !self.alpha {
            o[3] = 1.0;
        }
        o
    }
}

impl ColorFormat {
    /// Whether the buffer is stored wide ([`Framebuffer::wide`]) rather than as RGBA8.
    pub fn is_wide(self) -> bool {
        matches!(self, ColorFormat::Rgba16 | ColorFormat::Rgb16 | ColorFormat::Rgba32F | ColorFormat::Rgb32F)
    }
}

/// An RGBA8 pixel as the wide buffer's float channels.
pub fn from_rgba8(p: u32) -> [f32; 4] {
    super::unpack_rgba(p).map(crate::convert::ubyte_to_float)
}

/// A wide pixel as RGBA8 (clamped, rounded as fragment colours are).
pub fn to_rgba8(v: [f32; 4]) -> u32 {
    super::pack_rgba(crate::fragment::convert::unorm8x4(v))
}

impl Framebuffer {
    /// Copy the wide colour buffer into a client buffer of `fmt` (module note), with
    /// [`Framebuffer::export`]'s layout rules.
    pub fn export_wide(&self, out: &mut [u8], fmt: WideFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        let bpp = fmt.bytes_per_pixel();
        let stride = self.client_stride(out.len(), bpp, row_length)?;
        let (w, h) = (self.width() as usize, self.height() as usize);
        for y in 0..h {
            let my = if y_up { y } else { h - 1 - y };
            let dst = &mut out[my * stride..my * stride + w * bpp];
            for (x, d) in dst.chunks_exact_mut(bpp).enumerate() {
                fmt.encode(self.wide_pixel(y * w + x), d);
            }
        }
        Ok(())
    }

    /// Copy a client buffer of `fmt` into the wide colour buffer (stored as writes are).
    pub fn import_wide(&mut self, src: &[u8], fmt: WideFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        let bpp = fmt.bytes_per_pixel();
        let stride = self.client_stride(src.len(), bpp, row_length)?;
        let (w, h) = (self.width() as usize, self.height() as usize);
        if self.wide.len() < w * h {
            return Ok(());
        }
        let store = Store::new(self.color_format(), false);
        for y in 0..h {
            let my = if y_up { y } else { h - 1 - y };
            let s = &src[my * stride..my * stride + w * bpp];
            for (x, p) in s.chunks_exact(bpp).enumerate() {
                self.wide[y * w + x] = store.apply(fmt.decode(p));
            }
        }
        Ok(())
    }

    /// Pixel `i` as float channels, whichever storage holds the colour.
    pub fn wide_pixel(&self, i: usize) -> [f32; 4] {
        match self.wide.get(i) {
            Some(v) => *v,
            None => self.color.get(i).map_or([0.0; 4], |p| from_rgba8(*p)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::{ClientFormat, FbConfig};

    fn fb(f: ColorFormat) -> Framebuffer {
        let mut fb = Framebuffer::new(3, 2, FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        fb.set_color_format(f);
        fb
    }

    #[test]
    fn unorm16_rounds_as_llvmpipe() {
        // Probed on Mesa 22.3.6 llvmpipe (R16G16B16A16_UNORM): clear 0.3 → 19661, 0.7 → 45875,
        // vertex colour 0.5 → 32768, 0.1234567 → 8091.
        assert_eq!(unorm16(0.3), 19661);
        assert_eq!(unorm16(0.7), 45875);
        assert_eq!(unorm16(0.5), 32768);
        assert_eq!(unorm16(0.1234567), 8091);
        assert_eq!((unorm16(-1.0), unorm16(2.0), unorm16(f32::NAN)), (0, 65535, 0));
        for k in [0u16, 1, 2, 255, 256, 32767, 32768, 65534, 65535] {
            assert_eq!(unorm16(k as f32 / 65535.0), k, "stored values convert back exactly");
        }
    }

    #[test]
    fn fragment_colours_convert_as_llvmpipe() {
        // Probed on Mesa 22.3.6 llvmpipe (rig's osm_logicop and a quad of colour 0.7, 0.3,
        // 0.1, 0.9 into a GL_UNSIGNED_SHORT buffer): 45874 19660 6554 58982.
        assert_eq!([0.7, 0.3, 0.1, 0.9].map(unorm16_fragment), [45874, 19660, 6554, 58982]);
        assert_eq!([0.5, 0.1234567].map(unorm16_fragment), [32768, 8091]);
        assert_eq!((unorm16_fragment(-1.0), unorm16_fragment(2.0), unorm16_fragment(f32::NAN)), (0, 65535, 0));
        for k in 0..=65535u16 {
            assert_eq!(unorm16_fragment(k as f32 / 65535.0), k, "stored values convert back exactly");
        }
    }

    #[test]
    fn stores_follow_the_format() {
        let s16 = Store::new(ColorFormat::Rgba16, false);
        assert_eq!(s16.apply([0.3, 1.5, -0.25, 0.7]), [19661.0 / 65535.0, 1.0, 0.0, 45875.0 / 65535.0]);
        let f = Store::new(ColorFormat::Rgba32F, false);
        assert_eq!(f.apply([0.3, 1.5, -0.25, 0.7]), [0.3, 1.5, -0.25, 0.7]);
        assert_eq!(Store::new(ColorFormat::Rgba32F, true).apply([0.3, 1.5, -0.25, 0.7]), [0.3, 1.0, 0.0, 0.7]);
        assert_eq!(Store::new(ColorFormat::Rgb32F, false).apply([2.0, 0.5, 0.25, 0.0]), [2.0, 0.5, 0.25, 1.0]);
    }

    #[test]
    fn switching_formats_moves_the_pixels() {
        let mut f = Framebuffer::new(2, 1, FbConfig::default());
        f.color[0] = crate::framebuffer::pack_rgba([255, 128, 0, 51]);
        f.set_color_format(ColorFormat::Rgba32F);
        assert!(f.color.is_empty());
        assert_eq!(f.wide[0], [1.0, 128.0 / 255.0, 0.0, 0.2]);
        f.wide[1] = [0.5, 2.0, -1.0, 1.0];
        f.set_color_format(ColorFormat::Rgba8);
        assert!(f.wide.is_empty());
        assert_eq!(f.pixel(0, 0), Some([255, 128, 0, 51]));
        assert_eq!(f.pixel(1, 0), Some([128, 255, 0, 255]));
    }

    #[test]
    fn export_import_every_layout_and_type() {
        for ty in [WideType::U16, WideType::F32] {
            for layout in [Layout::Rgba, Layout::Bgra, Layout::Argb, Layout::Rgb, Layout::Bgr] {
                let fmt = WideFormat { layout, ty };
                let mut a = fb(fmt.color_format());
                for (i, p) in a.wide.iter_mut().enumerate() {
                    let v = [0.1 * i as f32, 0.5, 1.0 - 0.1 * i as f32, 0.25 + 0.05 * i as f32];
                    *p = Store::new(fmt.color_format(), false).apply(v);
                }
                for y_up in [true, false] {
                    let rl = 4;
                    let mut out = vec![0xEEu8; rl * 2 * fmt.bytes_per_pixel()];
                    a.export_wide(&mut out, fmt, rl, y_up).unwrap();
                    let bpp = fmt.bytes_per_pixel();
                    // Pixel (1, 0): channel order as the layout names it.
                    let my = if y_up { 0 } else { 1 };
                    let o = (my * rl + 1) * bpp;
                    let v = a.wide[1];
                    let first = match ty {
                        WideType::U16 => u16::from_ne_bytes([out[o], out[o + 1]]) as f32 / 65535.0,
                        WideType::F32 => f32::from_ne_bytes(out[o..o + 4].try_into().unwrap()),
                    };
                    let want = match layout {
                        Layout::Rgba | Layout::Rgb => v[0],
                        Layout::Bgra | Layout::Bgr => v[2],
                        Layout::Argb => v[3],
                    };
                    assert_eq!(first, want, "{fmt:?} y_up={y_up}");
                    assert!(out[(my * rl + 3) * bpp..(my * rl + 4) * bpp].iter().all(|&b| b == 0xEE), "padding untouched");
                    let mut b = fb(fmt.color_format());
                    b.import_wide(&out, fmt, rl, y_up).unwrap();
                    assert_eq!(b.wide, a.wide, "{fmt:?} y_up={y_up}: import gives the pixels back");
                }
            }
        }
        assert_eq!(ClientFormat::from_osmesa(gl::RGBA, gl::FLOAT).map(|f| f.color_format()), Some(ColorFormat::Rgba32F));
        assert_eq!(ClientFormat::from_osmesa(gl::RGB, gl::UNSIGNED_SHORT).map(|f| f.color_format()), Some(ColorFormat::Rgb16));
        assert_eq!(ClientFormat::from_osmesa(crate::framebuffer::OSMESA_RGB_565, gl::FLOAT), None);
    }
}
