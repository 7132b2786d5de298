//! The framebuffer (§4): colour RGBA8, depth, stencil and accumulation buffers, and the
//! OSMesa client buffer formats it is copied to and from.
//!
//! Layout: every buffer is a row-major array of `width × height` values, row 0 is the
//! bottom row (GL window y = 0), so rows are contiguous and a horizontal band of rows is
//! one contiguous slice of each buffer ([`Framebuffer::bands_mut`] splits them for
//! rendering on several threads).
//!
//! - colour: one `u32` per pixel, R in the low byte (`u32::from_le_bytes([r, g, b, a])`);
//! - depth: one `u32` per pixel holding a `depth_bits` unsigned value (empty when 0 bits);
//! - stencil: one `u8` per pixel (empty when 0 bits);
//! - accumulation: RGBA `f32` per pixel when `accum_bits > 0` (the accum ops live elsewhere).
//!
//! 16-bit and float colour buffers are stored wide instead (`wide.rs`).
//!
//! Colour formats without alpha or with fewer bits ([`ColorFormat`], set from the OSMesa
//! client format) are kept in the same RGBA8 storage, but every colour write is quantised
//! to what Mesa's own buffer would hold, read back as Mesa reads it: alpha 255 for RGB
//! formats; for RGB565 the unorm8 value truncated to 5/6/5 bits and re-expanded by bit
//! replication (probed on Mesa 22.3.6 llvmpipe: readback, blending against the destination
//! and client memory all match this for every value).

mod client;
pub mod parts;
pub mod wide;

pub use client::*;
use crate::gl_enums as gl;
pub use crate::color_store::{ClientColor, ColorStore};
pub use wide::WideFormat;
#[cfg(feature = "internals")]
pub use wide::WideType;

#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
/// The ancillary buffers a framebuffer has.
pub struct FbConfig {
    /// 0, 16, 24 or 32 (other nonzero values are rounded up to one of these).
    pub depth_bits: u32,
    /// 0 or up to 8.
    pub stencil_bits: u32,
    /// Accumulation buffer bits per channel (0: none).
    pub accum_bits: u32,
}

/// Packs an RGBA8 pixel as the colour buffer stores it.
#[inline(always)]
pub fn pack_rgba(c: [u8; 4]) -> u32 {
    u32::from_le_bytes(c)
}
#[inline(always)]
pub fn unpack_rgba(p: u32) -> [u8; 4] {
    p.to_le_bytes()
}

/// What the colour buffer holds (the RGBA8 storage is quantised to it on every write).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ColorFormat {
    #[default]
    /// 8 bits per channel, RGBA.
    Rgba8,
    /// No alpha: alpha reads (and blends as destination alpha) 1.
    Rgb8,
    /// 5/6/5 bits, no alpha.
    Rgb565,
    /// 16-bit unorm channels (stored wide, `wide.rs`).
    Rgba16,
    /// 16-bit unorm, no alpha.
    Rgb16,
    /// 32-bit float channels (stored wide).
    Rgba32F,
    /// 32-bit float, no alpha.
    Rgb32F,
}

/// Branch-free quantisation of a packed RGBA8 value to a [`ColorFormat`]:
/// `(v & keep) | ((v >> 5) & lo5) | ((v >> 6) & lo6) | force`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Quantize {
    pub keep: u32,
    pub lo5: u32,
    pub lo6: u32,
    pub force: u32,
}

impl Quantize {
    #[inline(always)]
    pub fn apply(&self, v: u32) -> u32 {
        (v & self.keep) | ((v >> 5) & self.lo5) | ((v >> 6) & self.lo6) | self.force
    }
}

impl ColorFormat {
    /// The quantisation colour writes go through in this format.
    pub fn quantize(self) -> Quantize {
        match self {
            // Wide formats are not stored as RGBA8 (their writes go through `wide::Store`).
            ColorFormat::Rgba8 | ColorFormat::Rgba16 | ColorFormat::Rgb16 | ColorFormat::Rgba32F | ColorFormat::Rgb32F => {
                Quantize { keep: !0, lo5: 0, lo6: 0, force: 0 }
            }
            ColorFormat::Rgb8 => Quantize { keep: 0x00ff_ffff, lo5: 0, lo6: 0, force: 0xff00_0000 },
            // R and B keep their top 5 bits and replicate the top 3 below; G top 6, 2 below.
            ColorFormat::Rgb565 => Quantize { keep: 0x00f8_fcf8, lo5: 0x0007_0007, lo6: 0x0000_0300, force: 0xff00_0000 },
        }
    }
    /// Bits of red, green, blue, alpha.
    pub fn bits(self) -> [u32; 4] {
        match self {
            ColorFormat::Rgba8 => [8, 8, 8, 8],
            ColorFormat::Rgb8 => [8, 8, 8, 0],
            ColorFormat::Rgb565 => [5, 6, 5, 0],
            ColorFormat::Rgba16 => [16, 16, 16, 16],
            ColorFormat::Rgb16 => [16, 16, 16, 0],
            ColorFormat::Rgba32F => [32, 32, 32, 32],
            ColorFormat::Rgb32F => [32, 32, 32, 0],
        }
    }
}

#[derive(Clone, Debug)]
/// A framebuffer: colour, depth, stencil and accumulation buffers, rows bottom-up (window y = 0 first).
pub struct Framebuffer {
    w: u32,
    h: u32,
    format: ColorFormat,
    depth_bits: u32,
    stencil_bits: u32,
    accum_bits: u32,
    /// glemu's vector, or the application's memory (`color_store.rs`); empty while the
    /// format is wide.
    pub color: ColorStore,
    /// The colour of a wide format (16-bit or float, `wide.rs`); empty otherwise.
    pub wide: Vec<[f32; 4]>,
    /// OSMesaColorClamp: float buffers clamp every colour write to [0, 1] (`wide.rs`).
    pub color_clamp: bool,
    /// Depth values, one per pixel, in the buffer's fixed point.
    pub depth: Vec<u32>,
    /// Stencil values, one per pixel.
    pub stencil: Vec<u8>,
    /// Accumulation values (RGBA per pixel), when there is an accumulation buffer.
    pub accum: Option<Vec<f32>>,
}

impl Framebuffer {
    /// A framebuffer of w × h with the buffers of `c`, cleared to zero.
    pub fn new(w: u32, h: u32, c: FbConfig) -> Framebuffer {
        let depth_bits = match c.depth_bits {
            0 => 0,
            1..=16 => 16,
            17..=24 => 24,
            _ => 32,
        };
        let stencil_bits = c.stencil_bits.min(8);
        let n = w as usize * h as usize;
        Framebuffer {
            w,
            h,
            format: ColorFormat::Rgba8,
            depth_bits,
            stencil_bits,
            accum_bits: c.accum_bits,
            color: vec![0; n].into(),
            wide: Vec::new(),
            color_clamp: false,
            depth: if depth_bits > 0 { vec![0; n] } else { Vec::new() },
            stencil: if stencil_bits > 0 { vec![0; n] } else { Vec::new() },
            accum: if c.accum_bits > 0 { Some(vec![0.0; 4 * n]) } else { None },
        }
    }
    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.w
    }
    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.h
    }
    /// The ancillary buffers it was made with.
    pub fn config(&self) -> FbConfig {
        FbConfig {
            depth_bits: self.depth_bits,
            stencil_bits: self.stencil_bits,
            accum_bits: self.accum_bits,
        }
    }
    /// The colour buffer's format.
    pub fn color_format(&self) -> ColorFormat {
        self.format
    }
    /// Set the colour format (OSMesaMakeCurrent, from the client format); the current
    /// contents are converted (between RGBA8 and wide storage) and quantised to it.
    pub fn set_color_format(&mut self, f: ColorFormat) {
        if f.is_wide() && self.wide.is_empty() {
            self.wide = self.color.iter().map(|p| wide::from_rgba8(*p)).collect();
            self.color = Vec::new().into();
        } else if !f.is_wide() && !self.wide.is_empty() {
            self.color = self.wide.iter().map(|v| wide::to_rgba8(*v)).collect::<Vec<u32>>().into();
            self.wide = Vec::new();
        }
        self.format = f;
        if f.is_wide() {
            let store = wide::Store::new(f, false);
            for v in &mut self.wide {
                *v = store.apply(*v);
            }
            return;
        }
        let q = f.quantize();
        for p in self.color.iter_mut() {
            *p = q.apply(*p);
        }
    }
    /// Depth buffer bits (0: none).
    pub fn depth_bits(&self) -> u32 {
        self.depth_bits
    }
    /// Stencil buffer bits (0: none).
    pub fn stencil_bits(&self) -> u32 {
        self.stencil_bits
    }
    /// The largest depth value, 2^bits − 1 (0 without a depth buffer).
    pub fn depth_max(&self) -> u32 {
        match self.depth_bits {
            0 => 0,
            32 => u32::MAX,
            b => (1u32 << b) - 1,
        }
    }
    /// The largest stencil value, 2^bits − 1 (0 without a stencil buffer).
    pub fn stencil_max(&self) -> u8 {
        ((1u32 << self.stencil_bits) - 1) as u8
    }
    /// Whether there is a depth buffer.
    pub fn has_depth(&self) -> bool {
        self.depth_bits > 0
    }
    /// Whether there is a stencil buffer.
    pub fn has_stencil(&self) -> bool {
        self.stencil_bits > 0
    }
    /// Whether there is an accumulation buffer.
    pub fn has_accum(&self) -> bool {
        self.accum.is_some()
    }

    /// Index of pixel (x, y); the caller keeps x < width, y < height.
    #[inline]
    pub fn index(&self, x: u32, y: u32) -> usize {
        y as usize * self.w as usize + x as usize
    }
    /// The colour buffer as RGBA8 bytes, top row first (as image files store them; a wide
    /// buffer's colours converted).
    pub fn rgba_top_down(&self) -> Vec<u8> {
        let mut out = Vec::with_capacity(self.w as usize * self.h as usize * 4);
        for y in (0..self.h).rev() {
            for x in 0..self.w {
                out.extend_from_slice(&self.pixel(x, y).unwrap_or([0; 4]));
            }
        }
        out
    }

    /// The RGBA8 colour at (x, y) (a wide buffer's converted), or None outside the buffer.
    pub fn pixel(&self, x: u32, y: u32) -> Option<[u8; 4]> {
        if x >= self.w || y >= self.h {
            return None;
        }
        let i = self.index(x, y);
        Some(match self.wide.get(i) {
            Some(v) => unpack_rgba(wide::to_rgba8(*v)),
            None => unpack_rgba(self.color[i]),
        })
    }

    /// New size; contents are kept where old and new overlap (anchored at the bottom-left,
    /// window (0, 0)); new pixels are zero.
    pub fn resize(&mut self, w: u32, h: u32) {
        fn regrid<T: Copy>(v: &[T], ow: u32, oh: u32, nw: u32, nh: u32, per: usize, z: T) -> Vec<T> {
            let mut out = vec![z; nw as usize * nh as usize * per];
            let cw = ow.min(nw) as usize * per;
            for y in 0..oh.min(nh) as usize {
                let s = y * ow as usize * per;
                let d = y * nw as usize * per;
                out[d..d + cw].copy_from_slice(&v[s..s + cw]);
            }
            out
        }
        let (ow, oh) = (self.w, self.h);
        if self.format.is_wide() {
            self.wide = regrid(&self.wide, ow, oh, w, h, 1, [0.0; 4]);
        } else {
            self.color = regrid(&self.color, ow, oh, w, h, 1, 0).into();
        }
        if self.has_depth() {
            self.depth = regrid(&self.depth, ow, oh, w, h, 1, 0);
        }
        if self.has_stencil() {
            self.stencil = regrid(&self.stencil, ow, oh, w, h, 1, 0);
        }
        if let Some(a) = &self.accum {
            self.accum = Some(regrid(a, ow, oh, w, h, 4, 0.0));
        }
        self.w = w;
        self.h = h;
    }

    /// glGet of the framebuffer's sizes (Table 6.33): RED_BITS … ALPHA_BITS (of the colour
    /// format), DEPTH_BITS, STENCIL_BITS, ACCUM_*_BITS (16 per channel when
    /// there is an accumulation buffer, as Mesa's RGBA16 SNORM storage reports).
    pub fn get(&self, pname: u32) -> Option<crate::state::Got> {
        use crate::state::Got;
        Some(match pname {
            gl::RED_BITS => Got::int(self.format.bits()[0] as i64),
            gl::GREEN_BITS => Got::int(self.format.bits()[1] as i64),
            gl::BLUE_BITS => Got::int(self.format.bits()[2] as i64),
            gl::ALPHA_BITS => Got::int(self.format.bits()[3] as i64),
            gl::DEPTH_BITS => Got::int(self.depth_bits as i64),
            gl::STENCIL_BITS => Got::int(self.stencil_bits as i64),
            gl::ACCUM_RED_BITS | gl::ACCUM_GREEN_BITS | gl::ACCUM_BLUE_BITS | gl::ACCUM_ALPHA_BITS => {
                Got::int(if self.has_accum() { 16 } else { 0 })
            }
            _ => return None,
        })
    }

    /// A mutable view of the whole buffer, as the fragment stage writes it.
    pub fn view_mut(&mut self) -> FbView<'_> {
        FbView {
            y0: 0,
            rows: self.h,
            width: self.w,
            color: &mut self.color,
            wide: &mut self.wide,
            depth: &mut self.depth,
            stencil: &mut self.stencil,
            accum: self.accum.as_deref_mut().unwrap_or(&mut []),
        }
    }

    /// Render into the application's memory from now on (`color_store.rs`): its pixels
    /// become the colour buffer's. Refused (given back) unless it holds exactly width ×
    /// height pixels and the colour format is RGBA8 (nothing to quantise).
    pub fn attach_client_color(&mut self, c: ClientColor) -> Result<(), ClientColor> {
        if c.len() != self.w as usize * self.h as usize || self.format != ColorFormat::Rgba8 {
            return Err(c);
        }
        self.color = ColorStore::Client(c);
        Ok(())
    }

    /// Back to glemu's own storage: with a copy of the application's pixels (`keep`), or
    /// without reading them (the memory may be gone: the colour buffer becomes black).
    pub fn detach_client_color(&mut self, keep: bool) {
        if self.color.is_client() {
            self.color = if keep { self.color.to_vec() } else { vec![0; self.color.len()] }.into();
        }
    }

    /// Move the pixel storage out (colour, depth, stencil, accumulation), leaving empty
    /// vectors; the size, formats and `has_accum` stay. While it is out nothing may read or
    /// write the pixels (the deferred queue's background batch owns them, `overlap.rs`);
    /// [`Framebuffer::put_pixels`] brings it back.
    pub fn take_pixels(&mut self) -> Pixels {
        Pixels {
            color: std::mem::take(&mut self.color),
            wide: std::mem::take(&mut self.wide),
            depth: std::mem::take(&mut self.depth),
            stencil: std::mem::take(&mut self.stencil),
            accum: self.accum.as_mut().map(std::mem::take).unwrap_or_default(),
        }
    }

    /// Put back what [`Framebuffer::take_pixels`] took.
    pub fn put_pixels(&mut self, p: Pixels) {
        self.color = p.color;
        self.wide = p.wide;
        self.depth = p.depth;
        self.stencil = p.stencil;
        if let Some(a) = self.accum.as_mut() {
            *a = p.accum;
        }
    }

    /// Split into horizontal bands of `rows_per_band` rows (the last may be shorter), each
    /// borrowing contiguous slices, for rendering bands on several threads.
    pub fn bands_mut(&mut self, rows_per_band: u32) -> Vec<FbView<'_>> {
        let rpb = rows_per_band.max(1);
        let w = self.w as usize;
        let n = (rpb as usize * w).max(1);
        let mut colors = self.color.chunks_mut(n);
        let mut wides = self.wide.chunks_mut(n);
        let mut depths = self.depth.chunks_mut(n);
        let mut stencils = self.stencil.chunks_mut(n);
        let mut accums = self.accum.as_deref_mut().unwrap_or(&mut []).chunks_mut(4 * n);
        let mut out = Vec::new();
        let mut y0 = 0;
        while y0 < self.h {
            let rows = rpb.min(self.h - y0);
            out.push(FbView {
                y0,
                rows,
                width: self.w,
                color: colors.next().unwrap_or(&mut []),
                wide: wides.next().unwrap_or(&mut []),
                depth: depths.next().unwrap_or(&mut []),
                stencil: stencils.next().unwrap_or(&mut []),
                accum: accums.next().unwrap_or(&mut []),
            });
            y0 += rows;
        }
        out
    }
}

/// A framebuffer's pixel storage, moved out ([`Framebuffer::take_pixels`]); `accum` is
/// empty without an accumulation buffer.
#[derive(Debug, Default)]
pub struct Pixels {
    pub color: ColorStore,
    pub wide: Vec<[f32; 4]>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
    pub accum: Vec<f32>,
}

/// Rows `y0 .. y0 + rows` of a framebuffer, borrowed mutably. `depth` / `stencil` are
/// empty when the framebuffer has no such buffer.
pub struct FbView<'a> {
    pub y0: u32,
    pub rows: u32,
    pub width: u32,
    pub color: &'a mut [u32],
    /// The colour of a wide format (empty otherwise; `color` is empty then).
    pub wide: &'a mut [[f32; 4]],
    pub depth: &'a mut [u32],
    pub stencil: &'a mut [u8],
    /// Four channels per pixel; empty without an accumulation buffer.
    pub accum: &'a mut [f32],
}

impl FbView<'_> {
    /// Offset of the first pixel of window row `y` in this view's slices, if the row is in it.
    #[inline]
    pub fn row_offset(&self, y: i32) -> Option<usize> {
        let r = y.checked_sub(self.y0 as i32)?;
        (r >= 0 && (r as u32) < self.rows).then(|| r as usize * self.width as usize)
    }

    /// Pixels x0..x1 of window row `y` clipped to the view, as the span paths take them: the
    /// first x and that run's depth and colour elements. None when nothing is left (a row
    /// outside the view, an empty run, or buffers without those elements).
    #[inline]
    pub fn span_mut(&mut self, y: i32, x0: i32, x1: i32) -> Option<(i32, &mut [u32], &mut [u32])> {
        let (x0, o, n) = self.span_range(y, x0, x1)?;
        Some((x0, self.depth.get_mut(o..o + n)?, self.color.get_mut(o..o + n)?))
    }

    /// [`FbView::span_mut`]'s run as (first x, element offset, length), within both the
    /// depth and the colour elements: for callers that hold pointers into several rows at
    /// once (taken from the buffers' base pointers, not from one borrow per row).
    #[inline]
    pub fn span_range(&self, y: i32, x0: i32, x1: i32) -> Option<(i32, usize, usize)> {
        let off = self.row_offset(y)?;
        let (x0, x1) = (x0.max(0), x1.min(self.width as i32));
        if x0 >= x1 {
            return None;
        }
        let (o, n) = (off + x0 as usize, (x1 - x0) as usize);
        (o + n <= self.depth.len().min(self.color.len())).then_some((x0, o, n))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cfg() -> FbConfig {
        FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 16 }
    }

    /// A 3×2 buffer whose pixel (x, y) is (10x + y, 100 + y, 200 − x, 50 + x + y).
    fn sample() -> Framebuffer {
        let mut fb = Framebuffer::new(3, 2, cfg());
        for y in 0..2u32 {
            for x in 0..3u32 {
                let i = fb.index(x, y);
                fb.color[i] = pack_rgba([(10 * x + y) as u8, (100 + y) as u8, (200 - x) as u8, (50 + x + y) as u8]);
            }
        }
        fb
    }

    #[test]
    fn buffers_follow_config() {
        let fb = Framebuffer::new(4, 3, cfg());
        assert_eq!((fb.color.len(), fb.depth.len(), fb.stencil.len()), (12, 12, 12));
        assert_eq!(fb.accum.as_ref().map(|a| a.len()), Some(48));
        assert_eq!(fb.depth_max(), 0xff_ffff);
        let fb = Framebuffer::new(4, 3, FbConfig { depth_bits: 16, stencil_bits: 0, accum_bits: 0 });
        assert_eq!((fb.depth_max(), fb.has_stencil(), fb.has_accum()), (0xffff, false, false));
        assert_eq!(Framebuffer::new(1, 1, FbConfig { depth_bits: 32, ..cfg() }).depth_max(), u32::MAX);
        assert_eq!(fb.get(gl::DEPTH_BITS).unwrap().values(), &[16.0]);
        assert_eq!(fb.get(gl::ACCUM_RED_BITS).unwrap().values(), &[0.0]);
        assert_eq!(Framebuffer::new(1, 1, cfg()).get(gl::STENCIL_BITS).unwrap().values(), &[8.0]);
        assert!(fb.get(gl::FOG).is_none());
    }

    #[test]
    fn resize_keeps_overlap() {
        let mut fb = sample();
        let i = fb.index(2, 1);
        fb.depth[i] = 77;
        fb.resize(2, 4);
        assert_eq!(fb.pixel(1, 1), Some([11, 101, 199, 52]));
        assert_eq!(fb.pixel(0, 3), Some([0, 0, 0, 0]));
        assert_eq!(fb.pixel(2, 1), None);
        fb.resize(3, 2);
        assert_eq!(fb.depth[fb.index(2, 1)], 0, "column 2 was cut off by the narrower size");
        assert_eq!(fb.pixel(1, 0), Some([10, 100, 199, 51]));
    }

    #[test]
    fn bands_are_contiguous_rows() {
        let mut fb = Framebuffer::new(4, 5, cfg());
        let bands = fb.bands_mut(2);
        assert_eq!(bands.iter().map(|b| (b.y0, b.rows, b.color.len())).collect::<Vec<_>>(), vec![(0, 2, 8), (2, 2, 8), (4, 1, 4)]);
        assert_eq!(bands[1].row_offset(3), Some(4));
        assert_eq!(bands[1].row_offset(4), None);
    }

    #[test]
    fn export_every_format_both_orientations() {
        let fb = sample();
        let px = |x: u32, y: u32| fb.pixel(x, y).unwrap();
        for fmt in [ClientFormat::Rgba, ClientFormat::Bgra, ClientFormat::Argb, ClientFormat::Rgb, ClientFormat::Bgr, ClientFormat::Rgb565] {
            for y_up in [true, false] {
                let bpp = fmt.bytes_per_pixel();
                let rl = 4; // one padding pixel per row
                let mut out = vec![0xEEu8; rl * 2 * bpp];
                fb.export(&mut out, fmt, rl, y_up).unwrap();
                for y in 0..2u32 {
                    let my = if y_up { y } else { 1 - y } as usize;
                    for x in 0..3u32 {
                        let o = (my * rl + x as usize) * bpp;
                        let [r, g, b, a] = px(x, y);
                        let want: Vec<u8> = match fmt {
                            ClientFormat::Rgba => vec![r, g, b, a],
                            ClientFormat::Bgra => vec![b, g, r, a],
                            ClientFormat::Argb => vec![a, r, g, b],
                            ClientFormat::Rgb => vec![r, g, b],
                            ClientFormat::Bgr => vec![b, g, r],
                            ClientFormat::Rgb565 => {
                                let v = ((r as u16 >> 3) << 11) | ((g as u16 >> 2) << 5) | (b as u16 >> 3);
                                v.to_ne_bytes().to_vec()
                            }
                            ClientFormat::Wide(_) => unreachable!("8-bit layouts only (wide.rs tests the others)"),
                        };
                        assert_eq!(&out[o..o + bpp], &want[..], "{fmt:?} y_up={y_up} ({x},{y})");
                    }
                    let pad = (my * rl + 3) * bpp;
                    assert!(out[pad..pad + bpp].iter().all(|&b| b == 0xEE), "padding untouched");
                }
                // Import gives the pixels back (565 and alpha-less formats lose what they lack).
                let mut back = Framebuffer::new(3, 2, cfg());
                back.import(&out, fmt, rl, y_up).unwrap();
                for y in 0..2 {
                    for x in 0..3 {
                        let (o, n) = (px(x, y), back.pixel(x, y).unwrap());
                        match fmt {
                            ClientFormat::Rgba | ClientFormat::Bgra | ClientFormat::Argb => assert_eq!(n, o),
                            ClientFormat::Rgb | ClientFormat::Bgr => assert_eq!(n, [o[0], o[1], o[2], 255]),
                            ClientFormat::Rgb565 => {
                                let rep = |c: u8, bits: u32| {
                                    let t = (c as u32 >> (8 - bits)) << (8 - bits);
                                    (t | (t >> bits)) as u8
                                };
                                assert_eq!(n, [rep(o[0], 5), rep(o[1], 6), rep(o[2], 5), 255]);
                            }
                            ClientFormat::Wide(_) => unreachable!(),
                        }
                    }
                }
            }
        }
    }

    #[test]
    fn fast_export_matches_reference_for_every_format_and_layout() {
        let mut fb = Framebuffer::new(7, 5, cfg());
        let mut s = 0x1234_5678u32;
        for p in fb.color.iter_mut() {
            s ^= s << 13;
            s ^= s >> 17;
            s ^= s << 5;
            *p = s;
        }
        for fmt in [ClientFormat::Rgba, ClientFormat::Bgra, ClientFormat::Argb, ClientFormat::Rgb, ClientFormat::Bgr, ClientFormat::Rgb565] {
            for y_up in [true, false] {
                for rl in [7, 9] {
                    let n = rl * 5 * fmt.bytes_per_pixel();
                    let (mut a, mut b) = (vec![0xA5u8; n], vec![0xA5u8; n]);
                    fb.export(&mut a, fmt, rl, y_up).unwrap();
                    fb.export_reference(&mut b, fmt, rl, y_up).unwrap();
                    assert_eq!(a, b, "{fmt:?} y_up={y_up} row_length={rl}");
                }
            }
        }
    }

    #[test]
    fn rgb565_endpoints_exact_and_short_buffers_rejected() {
        let mut fb = Framebuffer::new(2, 1, cfg());
        fb.color[0] = pack_rgba([255, 255, 255, 255]);
        fb.color[1] = pack_rgba([255, 0, 0, 9]);
        let mut out = [0u8; 4];
        fb.export(&mut out, ClientFormat::Rgb565, 2, true).unwrap();
        assert_eq!(u16::from_ne_bytes([out[0], out[1]]), 0xffff);
        assert_eq!(u16::from_ne_bytes([out[2], out[3]]), 0xf800);
        let mut back = Framebuffer::new(2, 1, cfg());
        back.import(&out, ClientFormat::Rgb565, 2, true).unwrap();
        assert_eq!(back.pixel(1, 0), Some([255, 0, 0, 255]));
        assert_eq!(fb.export(&mut [0u8; 7], ClientFormat::Rgba, 2, true), Err(CopyError::TooShort));
        assert_eq!(fb.export(&mut [0u8; 8], ClientFormat::Rgba, 1, true), Err(CopyError::RowLength));
        assert_eq!(ClientFormat::from_osmesa(OSMESA_RGB_565, gl::UNSIGNED_SHORT_5_6_5), Some(ClientFormat::Rgb565));
        assert_eq!(ClientFormat::from_osmesa(OSMESA_RGB_565, gl::UNSIGNED_SHORT), None);
        assert_eq!(ClientFormat::from_osmesa(gl::RGBA, gl::UNSIGNED_SHORT_5_6_5), None);
    }

    #[test]
    fn quantisation_matches_mesa_readback() {
        // Values probed on Mesa 22.3.6 llvmpipe, OSMESA_RGB_565: drawing (10, 100, 200) reads
        // back (8, 101, 206, 255); clearing to (51, 102, 153) reads (49, 101, 156, 255).
        let q = ColorFormat::Rgb565.quantize();
        assert_eq!(unpack_rgba(q.apply(pack_rgba([10, 100, 200, 7]))), [8, 101, 206, 255]);
        assert_eq!(unpack_rgba(q.apply(pack_rgba([51, 102, 153, 77]))), [49, 101, 156, 255]);
        for c in 0..=255u8 {
            let v = unpack_rgba(q.apply(pack_rgba([c, c, c, 0])));
            let r5 = c as u32 >> 3;
            let g6 = c as u32 >> 2;
            assert_eq!(v, [((r5 << 3) | (r5 >> 2)) as u8, ((g6 << 2) | (g6 >> 4)) as u8, ((r5 << 3) | (r5 >> 2)) as u8, 255]);
            assert_eq!(q.apply(pack_rgba(v)), pack_rgba(v), "idempotent");
        }
        let rgb = ColorFormat::Rgb8.quantize();
        assert_eq!(unpack_rgba(rgb.apply(pack_rgba([1, 2, 3, 4]))), [1, 2, 3, 255]);
        assert_eq!(ColorFormat::Rgba8.quantize().apply(0x1234_5678), 0x1234_5678);
        let mut fb = Framebuffer::new(1, 1, cfg());
        fb.color[0] = pack_rgba([10, 100, 200, 7]);
        fb.set_color_format(ClientFormat::Rgb565.color_format());
        assert_eq!(fb.pixel(0, 0), Some([8, 101, 206, 255]));
        assert_eq!(fb.get(gl::GREEN_BITS).unwrap().values(), &[6.0]);
        assert_eq!(fb.get(gl::ALPHA_BITS).unwrap().values(), &[0.0]);
    }
}
