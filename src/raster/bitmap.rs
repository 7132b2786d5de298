//! Bitmaps (§3.7): unpacking the client's bits (§3.6.1 with type BITMAP) and turning the set
//! bits into spans of fragments at the raster position.
//!
//! Unpacking follows Table 3.1 for bitmaps: a row is `l` = GL_UNPACK_ROW_LENGTH (or the
//! width) bits, padded to a multiple of 8·GL_UNPACK_ALIGNMENT bits, so `k = a⌈l / 8a⌉` bytes;
//! GL_UNPACK_SKIP_ROWS skips whole rows, GL_UNPACK_SKIP_PIXELS that many bits at the start of
//! each row; GL_UNPACK_LSB_FIRST says bit 0 of a byte is its leftmost pixel (otherwise bit 7).
//! GL_UNPACK_SWAP_BYTES does not apply to bitmaps. The result, [`BitmapImage`], is the
//! canonical form: tight rows of ⌈w/8⌉ bytes, most significant bit leftmost, bottom row first.
//! It is made when the command is specified, so a display list holds the bits as they were
//! unpacked at compile time (§5.4).
//!
//! Fragments: bit (i, j) set produces the fragment at (x₀ + i, y₀ + j), x₀ = ⌊xr − xorig⌋,
//! y₀ = ⌊yr − yorig⌋ (the caller computes them); every fragment carries the same planes
//! (the raster position's depth, colour, fog distance, texture coordinates). Runs of set bits
//! in a row become one span each.

use super::{ClipRect, Planes, SpanSink};
use crate::state::fragment::PixelStoreModes;

/// One glBitmap command in canonical form.
#[derive(Clone, Debug, PartialEq)]
pub struct BitmapImage {
    pub width: i32,
    pub height: i32,
    /// xorig, yorig.
    pub orig: [f32; 2],
    /// xmove, ymove.
    pub advance: [f32; 2],
    /// Rows of ⌈width/8⌉ bytes, bottom row first, MSB leftmost; empty when there is nothing
    /// to draw (no data given, or width or height ≤ 0).
    pub bits: Vec<u8>,
}

impl BitmapImage {
    /// Bytes per row of [`BitmapImage::bits`].
    pub fn stride(&self) -> usize {
        (self.width.max(0) as usize).div_ceil(8)
    }

    /// Whether bit (i, j) is set (i from the left, j from the bottom).
    pub fn bit(&self, i: usize, j: usize) -> bool {
        let b = self.bits[j * self.stride() + i / 8];
        b & (0x80 >> (i % 8)) != 0
    }

    /// Whether the image has bits to draw.
    pub fn drawable(&self) -> bool {
        self.width > 0 && self.height > 0 && !self.bits.is_empty()
    }
}

/// Bytes per client row (`k` of Table 3.1 for bitmaps) and the byte offset of the first
/// row, for a bitmap `w` pixels wide under `m`.
fn client_layout(m: &PixelStoreModes, w: usize) -> (usize, usize) {
    let l = if m.row_length > 0 { m.row_length as usize } else { w };
    let a = m.alignment.max(1) as usize;
    let k = a * l.div_ceil(8 * a);
    (k, m.skip_rows.max(0) as usize * k)
}

/// The number of client bytes a `w` × `h` bitmap occupies under `m` (0 when empty): up to
/// the last byte holding a bit of the last row.
pub fn client_size(m: &PixelStoreModes, w: i32, h: i32) -> usize {
    if w <= 0 || h <= 0 {
        return 0;
    }
    let (w, h) = (w as usize, h as usize);
    let (k, start) = client_layout(m, w);
    let skip = m.skip_pixels.max(0) as usize;
    start + (h - 1) * k + (skip + w).div_ceil(8)
}

/// Unpack `data` (the client's bytes under `m`) into canonical rows; `None` when `data` is
/// shorter than [`client_size`].
pub fn unpack(m: &PixelStoreModes, w: i32, h: i32, data: &[u8]) -> Option<Vec<u8>> {
    if w <= 0 || h <= 0 || data.len() < client_size(m, w, h) {
        return None;
    }
    let (w, h) = (w as usize, h as usize);
    let (k, start) = client_layout(m, w);
    let skip = m.skip_pixels.max(0) as usize;
    let stride = w.div_ceil(8);
    let mut out = vec![0u8; stride * h];
    for j in 0..h {
        let row = &data[start + j * k..];
        for i in 0..w {
            let bit = skip + i;
            let byte = row[bit / 8];
            let set = if m.lsb_first { byte >> (bit % 8) & 1 } else { byte >> (7 - bit % 8) & 1 };
            if set != 0 {
                out[j * stride + i / 8] |= 0x80 >> (i % 8);
            }
        }
    }
    Some(out)
}

/// Send the fragments of `img` with its lower-left pixel at (x0, y0) to `sink`, inside
/// `clip`, all with `planes`.
pub fn rasterize_bitmap(img: &BitmapImage, x0: i64, y0: i64, planes: &Planes, clip: &ClipRect, sink: &mut dyn SpanSink) {
    if !img.drawable() {
        return;
    }
    let (w, h) = (img.width as i64, img.height as i64);
    // Rows and columns of the image inside the clip rectangle.
    let (j0, j1) = ((clip.y0 as i64 - y0).max(0), (clip.y1 as i64 - y0).min(h));
    let (i0, i1) = ((clip.x0 as i64 - x0).max(0), (clip.x1 as i64 - x0).min(w));
    if j0 >= j1 || i0 >= i1 {
        return;
    }
    sink.primitive(planes);
    for j in j0..j1 {
        let y = (y0 + j) as i32;
        let mut i = i0;
        while i < i1 {
            if !img.bit(i as usize, j as usize) {
                i += 1;
                continue;
            }
            let start = i;
            while i < i1 && img.bit(i as usize, j as usize) {
                i += 1;
            }
            sink.span(planes, y, (x0 + start) as i32, (x0 + i) as i32);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn modes() -> PixelStoreModes {
        PixelStoreModes { alignment: 1, ..Default::default() }
    }

    #[test]
    fn alignment_pads_rows() {
        // 3 × 2, alignment 4: rows of 4 bytes; only the first byte of each carries bits.
        let m = PixelStoreModes::default();
        assert_eq!(client_size(&m, 3, 2), 5);
        let data = [0b1010_0000, 0xff, 0xff, 0xff, 0b0100_0000];
        assert_eq!(unpack(&m, 3, 2, &data), Some(vec![0b1010_0000, 0b0100_0000]));
        assert_eq!(unpack(&m, 3, 2, &data[..4]), None, "too short");
        // Alignment 1: rows are consecutive bytes; 12 bits wide → 2 bytes a row.
        let m1 = modes();
        assert_eq!(client_size(&m1, 12, 3), 6);
        let m2 = PixelStoreModes { alignment: 2, ..Default::default() };
        assert_eq!(client_size(&m2, 17, 2), 4 + 3);
        let m8 = PixelStoreModes { alignment: 8, ..Default::default() };
        assert_eq!(client_size(&m8, 65, 2), 16 + 9);
    }

    #[test]
    fn lsb_first_and_skips() {
        let m = PixelStoreModes { lsb_first: true, ..modes() };
        // LSB first: bits 0 and 2 of the byte are pixels 0 and 2.
        assert_eq!(unpack(&m, 3, 1, &[0b0000_0101]), Some(vec![0b1010_0000]));
        // Skip 6 pixels (MSB first): pixels come from bits 6.. of the row, across bytes.
        let m = PixelStoreModes { skip_pixels: 6, ..modes() };
        assert_eq!(client_size(&m, 4, 1), 2);
        assert_eq!(unpack(&m, 4, 1, &[0b0000_0010, 0b1000_0000]), Some(vec![0b1010_0000]));
        // Skip rows and a row length wider than the image.
        let m = PixelStoreModes { skip_rows: 1, row_length: 16, ..modes() };
        assert_eq!(client_size(&m, 8, 1), 3);
        assert_eq!(unpack(&m, 8, 1, &[0xff, 0xff, 0b1100_0011]), Some(vec![0b1100_0011]));
    }

    #[derive(Default)]
    struct Spans(Vec<(i32, i32, i32)>);
    impl SpanSink for Spans {
        fn span(&mut self, _: &Planes, y: i32, x0: i32, x1: i32) {
            self.0.push((y, x0, x1));
        }
    }

    #[test]
    fn runs_of_bits_become_clipped_spans() {
        let img = BitmapImage { width: 10, height: 2, orig: [0.0; 2], advance: [0.0; 2], bits: vec![0b1110_0110, 0b1100_0000, 0, 0b0100_0000] };
        let clip = ClipRect { x0: 0, y0: 0, x1: 100, y1: 100 };
        let mut s = Spans::default();
        rasterize_bitmap(&img, 5, 7, &Planes::default(), &clip, &mut s);
        assert_eq!(s.0, vec![(7, 5, 8), (7, 10, 12), (7, 13, 15), (8, 14, 15)]);
        let mut s = Spans::default();
        rasterize_bitmap(&img, -2, 99, &Planes::default(), &clip, &mut s);
        assert_eq!(s.0, vec![(99, 0, 1), (99, 3, 5), (99, 6, 8)], "clipped left and top");
        let mut s = Spans::default();
        rasterize_bitmap(&img, i64::from(i32::MAX), 0, &Planes::default(), &clip, &mut s);
        assert!(s.0.is_empty());
    }
}
