//! The OSMesa client buffer's layouts ([`ClientFormat`]) and the copies between the colour
//! buffer and the application's memory (`Framebuffer::export` / `import`): one tight loop per
//! row with the layout fixed at compile time for the 8-bit layouts, `wide.rs` for the 16-bit
//! and float ones.

use super::{pack_rgba, unpack_rgba, wide, ColorFormat, Framebuffer, WideFormat};
use crate::gl_enums as gl;
/// The client buffer formats of OSMesaCreateContext / OSMesaMakeCurrent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClientFormat {
    /// R, G, B, A bytes (OSMESA_RGBA).
    Rgba,
    /// B, G, R, A bytes (OSMESA_BGRA).
    Bgra,
    /// A, R, G, B bytes (OSMESA_ARGB).
    Argb,
    /// R, G, B bytes (OSMESA_RGB).
    Rgb,
    /// B, G, R bytes (OSMESA_BGR).
    Bgr,
    /// GL_UNSIGNED_SHORT_5_6_5: native-endian u16, red in the high 5 bits.
    Rgb565,
    /// GL_UNSIGNED_SHORT or GL_FLOAT channels (`wide.rs`).
    Wide(WideFormat),
}

/// OSMESA_BGRA, OSMESA_ARGB, OSMESA_BGR, OSMESA_RGB_565 (osmesa.h); OSMESA_RGBA / RGB are
/// GL_RGBA / GL_RGB.
pub const OSMESA_BGRA: u32 = 0x1;
pub const OSMESA_ARGB: u32 = 0x2;
pub const OSMESA_BGR: u32 = 0x4;
pub const OSMESA_RGB_565: u32 = 0x5;

impl ClientFormat {
    /// From OSMesaMakeCurrent's `format` (OSMesaCreateContext's) and `type`.
    pub fn from_osmesa(format: u32, ty: u32) -> Option<ClientFormat> {
        Some(match (format, ty) {
            (gl::RGBA, gl::UNSIGNED_BYTE) => ClientFormat::Rgba,
            (OSMESA_BGRA, gl::UNSIGNED_BYTE) => ClientFormat::Bgra,
            (OSMESA_ARGB, gl::UNSIGNED_BYTE) => ClientFormat::Argb,
            (gl::RGB, gl::UNSIGNED_BYTE) => ClientFormat::Rgb,
            (OSMESA_BGR, gl::UNSIGNED_BYTE) => ClientFormat::Bgr,
            (OSMESA_RGB_565, gl::UNSIGNED_SHORT_5_6_5) => ClientFormat::Rgb565,
            _ => ClientFormat::Wide(WideFormat::from_osmesa(format, ty)?),
        })
    }
    /// The colour format a context rendering to this client format has (as Mesa's).
    pub fn color_format(self) -> ColorFormat {
        match self {
            ClientFormat::Rgba | ClientFormat::Bgra | ClientFormat::Argb => ColorFormat::Rgba8,
            ClientFormat::Rgb | ClientFormat::Bgr => ColorFormat::Rgb8,
            ClientFormat::Rgb565 => ColorFormat::Rgb565,
            ClientFormat::Wide(w) => w.color_format(),
        }
    }
    /// Bytes per pixel in client memory.
    pub fn bytes_per_pixel(self) -> usize {
        match self {
            ClientFormat::Rgba | ClientFormat::Bgra | ClientFormat::Argb => 4,
            ClientFormat::Rgb | ClientFormat::Bgr => 3,
            ClientFormat::Rgb565 => 2,
            ClientFormat::Wide(w) => w.bytes_per_pixel(),
        }
    }
    fn encode(self, [r, g, b, a]: [u8; 4], out: &mut [u8]) {
        match self {
            ClientFormat::Rgba => out.copy_from_slice(&[r, g, b, a]),
            ClientFormat::Bgra => out.copy_from_slice(&[b, g, r, a]),
            ClientFormat::Argb => out.copy_from_slice(&[a, r, g, b]),
            ClientFormat::Rgb => out.copy_from_slice(&[r, g, b]),
            ClientFormat::Bgr => out.copy_from_slice(&[b, g, r]),
            ClientFormat::Rgb565 => {
                // The top 5/6/5 bits, as Mesa packs unorm8 into B5G6R5.
                let (r, g, b) = (r as u32 >> 3, g as u32 >> 2, b as u32 >> 3);
                let v = (r << 11) | (g << 5) | b;
                out.copy_from_slice(&(v as u16).to_ne_bytes());
            }
            ClientFormat::Wide(w) => w.encode([r, g, b, a].map(crate::convert::ubyte_to_float), out),
        }
    }
    fn decode(self, p: &[u8]) -> [u8; 4] {
        match self {
            ClientFormat::Rgba => [p[0], p[1], p[2], p[3]],
            ClientFormat::Bgra => [p[2], p[1], p[0], p[3]],
            ClientFormat::Argb => [p[1], p[2], p[3], p[0]],
            ClientFormat::Rgb => [p[0], p[1], p[2], 255],
            ClientFormat::Bgr => [p[2], p[1], p[0], 255],
            ClientFormat::Rgb565 => {
                let v = u16::from_ne_bytes([p[0], p[1]]) as u32;
                // Bit replication, as Mesa reads B5G6R5 back.
                let (r, g, b) = (v >> 11, (v >> 5) & 63, v & 31);
                [((r << 3) | (r >> 2)) as u8, ((g << 2) | (g >> 4)) as u8, ((b << 3) | (b >> 2)) as u8, 255]
            }
            ClientFormat::Wide(w) => crate::fragment::convert::unorm8x4(w.decode(p)),
        }
    }
}

/// Why a client-buffer copy did not happen.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CopyError {
    /// `row_length` (in pixels) is smaller than the framebuffer width.
    RowLength,
    /// The client buffer is shorter than `row_length × height` pixels.
    TooShort,
}

impl Framebuffer {
    /// The byte stride of a client buffer of `len` bytes, `row_length` pixels per row,
    /// checked to hold this framebuffer's rows.
    pub fn client_rows(&self, len: usize, fmt: ClientFormat, row_length: usize) -> Result<usize, CopyError> {
        self.client_stride(len, fmt.bytes_per_pixel(), row_length)
    }

    /// [`Self::client_rows`] for pixels of `bpp` bytes.
    pub fn client_stride(&self, len: usize, bpp: usize, row_length: usize) -> Result<usize, CopyError> {
        if row_length < self.w as usize {
            return Err(CopyError::RowLength);
        }
        let stride = row_length * bpp;
        // The last row only needs `width` pixels.
        let need = match self.h as usize {
            0 => 0,
            h => (h - 1) * stride + self.w as usize * bpp,
        };
        if len < need {
            return Err(CopyError::TooShort);
        }
        Ok(stride)
    }

    /// Copy the colour buffer into a client buffer of `fmt`, `row_length` pixels per row.
    /// With `y_up` (the OSMesa default) memory row 0 is the bottom row; otherwise the top.
    ///
    /// Speed: one tight loop per row with the format fixed at compile time (each pixel a
    /// fixed-size store, no per-pixel format test); when rows are contiguous on both sides
    /// (`y_up`, `row_length` = width) the whole buffer is one loop. [`Self::export_reference`]
    /// is the per-pixel version the tests compare it with.
    pub fn export(&self, out: &mut [u8], fmt: ClientFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        if let ClientFormat::Wide(w) = fmt {
            return self.export_wide(out, w, row_length, y_up);
        }
        if self.format.is_wide() {
            return self.export_reference(out, fmt, row_length, y_up);
        }
        let stride = self.client_rows(out.len(), fmt, row_length)?;
        export_block(&self.color, self.w as usize, out, fmt, stride, y_up);
        Ok(())
    }

    /// The per-pixel reference for [`Self::export`] (same result, one format test per pixel).
    pub fn export_reference(&self, out: &mut [u8], fmt: ClientFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        let stride = self.client_rows(out.len(), fmt, row_length)?;
        let bpp = fmt.bytes_per_pixel();
        let (w, h) = (self.w as usize, self.h as usize);
        for y in 0..h {
            let my = if y_up { y } else { h - 1 - y };
            let dst = &mut out[my * stride..my * stride + w * bpp];
            for (x, d) in dst.chunks_exact_mut(bpp).enumerate() {
                fmt.encode(self.pixel(x as u32, y as u32).unwrap_or_default(), d);
            }
        }
        Ok(())
    }
}

/// Export rows of colour (`color`: whole rows of `w` pixels, bottom row first) into `out`,
/// the client memory of exactly those rows: with `y_up` its first memory row is the bottom
/// row, otherwise the top one; rows are `stride` bytes apart (the last may be cut after its
/// `w` pixels). [`Framebuffer::export`] is this over the whole buffer; deferred rendering
/// (`fragment::deferred`) calls it band by band while each band is in the cache.
pub fn export_block(color: &[u32], w: usize, out: &mut [u8], fmt: ClientFormat, stride: usize, y_up: bool) {
    let h = color.len().checked_div(w).unwrap_or(0);
    match fmt {
        ClientFormat::Rgba => export_as::<4>(color, w, h, out, stride, y_up, |p| p.to_le_bytes()),
        ClientFormat::Bgra => export_as::<4>(color, w, h, out, stride, y_up, |p| {
            // [r, g, b, a] → [b, g, r, a]: swap bytes 0 and 2.
            ((p & 0xff00_ff00) | ((p >> 16) & 0xff) | ((p & 0xff) << 16)).to_le_bytes()
        }),
        ClientFormat::Argb => export_as::<4>(color, w, h, out, stride, y_up, |p| p.rotate_left(8).to_le_bytes()),
        ClientFormat::Rgb => export_as::<3>(color, w, h, out, stride, y_up, |p| {
            let [r, g, b, _] = p.to_le_bytes();
            [r, g, b]
        }),
        ClientFormat::Bgr => export_as::<3>(color, w, h, out, stride, y_up, |p| {
            let [r, g, b, _] = p.to_le_bytes();
            [b, g, r]
        }),
        ClientFormat::Rgb565 => export_as::<2>(color, w, h, out, stride, y_up, |p| {
            let mut o = [0u8; 2];
            ClientFormat::Rgb565.encode(unpack_rgba(p), &mut o);
            o
        }),
        // RGBA8 colour into a wide client buffer: per pixel (wide buffers are not deferred,
        // so their own colour never comes this way).
        ClientFormat::Wide(f) => {
            let bpp = f.bytes_per_pixel();
            for y in 0..h {
                let my = if y_up { y } else { h - 1 - y };
                let dst = &mut out[my * stride..my * stride + w * bpp];
                for (p, d) in color[y * w..(y + 1) * w].iter().zip(dst.chunks_exact_mut(bpp)) {
                    f.encode(wide::from_rgba8(*p), d);
                }
            }
        }
    }
}

#[inline(always)]
fn export_as<const BPP: usize>(color: &[u32], w: usize, h: usize, out: &mut [u8], stride: usize, y_up: bool, enc: impl Fn(u32) -> [u8; BPP]) {
    let convert = |src: &[u32], dst: &mut [u8]| {
        for (p, d) in src.iter().zip(dst.chunks_exact_mut(BPP)) {
            let d: &mut [u8; BPP] = d.try_into().unwrap();
            *d = enc(*p);
        }
    };
    if y_up && stride == w * BPP {
        convert(&color[..w * h], &mut out[..w * h * BPP]);
        return;
    }
    for y in 0..h {
        let my = if y_up { y } else { h - 1 - y };
        convert(&color[y * w..(y + 1) * w], &mut out[my * stride..my * stride + w * BPP]);
    }
}

impl Framebuffer {
    /// Copy a client buffer into the colour buffer (formats without alpha give alpha 255),
    /// quantised to the colour format.
    pub fn import(&mut self, src: &[u8], fmt: ClientFormat, row_length: usize, y_up: bool) -> Result<(), CopyError> {
        if let ClientFormat::Wide(w) = fmt {
            return self.import_wide(src, w, row_length, y_up);
        }
        let stride = self.client_rows(src.len(), fmt, row_length)?;
        let bpp = fmt.bytes_per_pixel();
        let (w, h) = (self.w as usize, self.h as usize);
        if self.format.is_wide() {
            let store = wide::Store::new(self.format, false);
            for y in 0..h {
                let my = if y_up { y } else { h - 1 - y };
                for (x, sp) in src[my * stride..my * stride + w * bpp].chunks_exact(bpp).enumerate() {
                    self.wide[y * w + x] = store.apply(fmt.decode(sp).map(crate::convert::ubyte_to_float));
                }
            }
            return Ok(());
        }
        for y in 0..h {
            let my = if y_up { y } else { h - 1 - y };
            let s = &src[my * stride..my * stride + w * bpp];
            let d = &mut self.color[y * w..(y + 1) * w];
            let q = self.format.quantize();
            for (p, sp) in d.iter_mut().zip(s.chunks_exact(bpp)) {
                *p = q.apply(pack_rgba(fmt.decode(sp)));
            }
        }
        Ok(())
    }
}
