//! Fonts: one small vector font written here (printable ASCII), drawn as GL_LINE_STRIPs for the
//! stroke fonts and rasterised from the same strokes into bitmap cells for the bitmap fonts.
//!
//! Handles: the small integers freeglut's header uses (`(void*)0x0000` … `(void*)0x0008`), and
//! the addresses of the data symbols `glutStrokeRoman`, `glutBitmap8By13`, … that freeglut's
//! header takes on Linux (exported here too, so programs built against that header work).
//!
//! Metrics: both stroke fonts are monospaced here (advance 104.76, height 152.381 — freeglut's
//! Mono Roman); strokes span 0…100 above the baseline, −33 below. Bitmap fonts come in two
//! cells: 8×13 (GLUT_BITMAP_8_BY_13, and the 10- and 12-point Times/Helvetica, advance 8,
//! height 14, origin 3 rows below the baseline, as freeglut's 8×13) and 9×15 (the others:
//! advance 9, height 16, origin 4). Bitmap characters are drawn with glBitmap at the current
//! raster position, as in freeglut (on glemu and on Mesa alike; tests/programs.rs compares
//! the two).

use crate::boundary::guard;
use crate::gl::{self, *};
use std::ffi::{c_int, c_uchar, c_void};

/// Strokes of each glyph from ' ' to '~': strokes separated by `;`, points as two characters,
/// x in 0–8 and y in 0–G (base 17: A=10 … G=16); baseline y=4, capitals reach y=G,
/// x-height y=C, descenders reach y=0.
const GLYPHS: [&str; 95] = [
    "",
    "4G 48;45 44",
    "2G 2D;6G 6D",
    "2G 24;6G 64;0D 8D;09 89",
    "8E 2E 0C 2A 6A 88 76 06;4G 42",
    "8G 04;1G 2F 1E 0F 1G;75 86 75 64 75",
    "84 0C 0E 2G 4G 4E 08 06 24 44 88",
    "4G 4D",
    "6G 4E 46 62",
    "2G 4E 46 22",
    "4E 48;1D 79;7D 19",
    "4E 46;1A 7A",
    "45 43 22",
    "1A 7A",
    "44 45",
    "8G 04",
    "24 06 0E 2G 6G 8E 86 64 24;06 8E",
    "2E 4G 44;24 64",
    "0E 2G 6G 8E 8C 04 84",
    "0E 2G 6G 8E 8C 6A 3A;6A 88 86 64 24 06",
    "64 6G 07 87",
    "8G 0G 0B 6B 89 86 64 24 06",
    "7G 3G 0C 06 24 64 86 89 6B 2B 09",
    "0G 8G 34",
    "2A 0C 0E 2G 6G 8E 8C 6A 2A 08 06 24 64 86 88 6A",
    "89 6A 2A 0C 0E 2G 6G 8E 88 54 14",
    "4C 4B;45 44",
    "4C 4B;45 43 22",
    "8F 0A 85",
    "1C 7C;18 78",
    "0F 8A 05",
    "0E 2G 6G 8E 8C 4A 47;45 44",
    "6A 49 2A 2C 4D 6C 69 89 8C 6G 2G 0E 06 24 74",
    "04 4G 84;28 68",
    "04 0G 6G 8E 8C 6A 0A;6A 88 86 64 04",
    "8E 6G 2G 0E 06 24 64 86",
    "04 0G 5G 8D 87 54 04",
    "84 04 0G 8G;0A 6A",
    "04 0G 8G;0A 6A",
    "8E 6G 2G 0E 06 24 64 86 89 59",
    "04 0G;84 8G;0A 8A",
    "24 64;2G 6G;44 4G",
    "8G 86 64 24 06",
    "04 0G;8G 09;2B 84",
    "0G 04 84",
    "04 0G 4A 8G 84",
    "04 0G 84 8G",
    "24 06 0E 2G 6G 8E 86 64 24",
    "04 0G 6G 8E 8C 6A 0A",
    "24 06 0E 2G 6G 8E 86 64 24;58 83",
    "04 0G 6G 8E 8C 6A 0A;4A 84",
    "8E 6G 2G 0E 0C 2A 6A 88 86 64 24 06",
    "0G 8G;4G 44",
    "0G 06 24 64 86 8G",
    "0G 44 8G",
    "0G 24 4A 64 8G",
    "0G 84;8G 04",
    "0G 4A 8G;4A 44",
    "0G 8G 04 84",
    "6G 3G 32 62",
    "0G 84",
    "2G 5G 52 22",
    "1D 4G 7D",
    "02 82",
    "3G 5E",
    "2C 6C 8A 84;88 28 06 24 64 86",
    "0G 04;0A 2C 6C 8A 86 64 24 06",
    "8A 6C 2C 0A 06 24 64 86",
    "8G 84;8A 6C 2C 0A 06 24 64 86",
    "08 88 8A 6C 2C 0A 06 24 74",
    "7G 5G 4F 44;1C 7C",
    "8C 81 60 20;8A 6C 2C 0A 07 25 65 87",
    "0G 04;0A 2C 6C 8A 84",
    "4C 44;4F 4E",
    "5C 51 30 10;5F 5E",
    "0G 04;7C 07;2A 84",
    "3G 4F 45 54 74",
    "04 0C;0A 2C 3C 4A 44;4A 5C 7C 8A 84",
    "04 0C;0A 2C 6C 8A 84",
    "24 06 0A 2C 6C 8A 86 64 24",
    "0C 00;0A 2C 6C 8A 86 64 24 06",
    "8C 80;8A 6C 2C 0A 06 24 64 86",
    "0C 04;0A 2C 6C 8A",
    "8A 6C 2C 0A 28 68 86 64 24 06",
    "3F 35 54 74;0C 6C",
    "0C 06 24 64 86;8C 84",
    "0C 44 8C",
    "0C 24 48 64 8C",
    "0C 84;8C 04",
    "0C 46;8C 30 10",
    "0C 8C 04 84",
    "6G 5G 4F 4B 3A 49 45 54 64",
    "4G 40",
    "2G 3G 4F 4B 5A 49 45 34 24",
    "0D 2E 6C 8D",
];

/// Strokes of character `c` in grid units (x 0–8, y 0–16, baseline 4); empty for
/// characters outside printable ASCII.
pub fn strokes(c: c_int) -> Vec<Vec<(f32, f32)>> {
    let Some(spec) = (32..=126).contains(&c).then(|| GLYPHS[(c - 32) as usize]) else {
        return Vec::new();
    };
    spec.split(';')
        .filter(|s| !s.is_empty())
        .map(|stroke| {
            stroke
                .split_whitespace()
                .map(|p| {
                    let mut ch = p.chars();
                    let x = ch.next().and_then(|d| d.to_digit(17)).unwrap_or(0);
                    let y = ch.next().and_then(|d| d.to_digit(17)).unwrap_or(0);
                    (x as f32, y as f32)
                })
                .collect()
        })
        .collect()
}

// Handles ------------------------------------------------------------------------------------

#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Font {
    Stroke,
    Bitmap(Cell),
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell {
    pub width: i32,
    pub height: i32,
    pub yorig: i32,
}

pub const CELL_8X13: Cell = Cell {
    width: 8,
    height: 14,
    yorig: 3,
};
pub const CELL_9X15: Cell = Cell {
    width: 9,
    height: 16,
    yorig: 4,
};

/// A font handle's data symbol (freeglut's Linux header passes their addresses).
#[repr(C)]
pub struct FontSymbol(usize);

macro_rules! font_symbols {
    ($($name:ident = $id:expr;)*) => {
        $( #[no_mangle] pub static $name: FontSymbol = FontSymbol(MARKER | $id); )*
        fn symbol_id(p: usize) -> Option<usize> {
            $( if p == &$name as *const FontSymbol as usize { return Some($id); } )*
            None
        }
    };
}

/// Marks the symbols' contents, so a copy of one (a copy relocation in the program) is
/// recognised by what it holds.
const MARKER: usize = 0x474C_5554_0000;

font_symbols! {
    glutStrokeRoman = 0;
    glutStrokeMonoRoman = 1;
    glutBitmap9By15 = 2;
    glutBitmap8By13 = 3;
    glutBitmapTimesRoman10 = 4;
    glutBitmapTimesRoman24 = 5;
    glutBitmapHelvetica10 = 6;
    glutBitmapHelvetica12 = 7;
    glutBitmapHelvetica18 = 8;
}

pub fn font(handle: *const c_void) -> Option<Font> {
    let p = handle as usize;
    let id = if p <= 8 {
        p
    } else if let Some(id) = symbol_id(p) {
        id
    } else if p.is_multiple_of(std::mem::align_of::<usize>()) {
        // A copy of one of our symbols holds MARKER | id.
        // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
        // pointers passed are to live data of the sizes the calls read.
        let v = unsafe { *(handle as *const usize) };
        if v & !0xF != MARKER {
            return None;
        }
        v & 0xF
    } else {
        return None;
    };
    Some(match id {
        0 | 1 => Font::Stroke,
        3 | 4 | 6 | 7 => Font::Bitmap(CELL_8X13),
        2 | 5 | 8 => Font::Bitmap(CELL_9X15),
        _ => return None,
    })
}

// Stroke fonts -------------------------------------------------------------------------------

pub const STROKE_ADVANCE: f32 = 104.76;
pub const STROKE_HEIGHT: f32 = 152.381;
const STROKE_UNIT: f32 = 100.0 / 12.0;
const STROKE_LEFT: f32 = 19.0;

fn stroke_xy((x, y): (f32, f32)) -> (f32, f32) {
    (STROKE_LEFT + x * STROKE_UNIT, (y - 4.0) * STROKE_UNIT)
}

fn stroke_char(c: c_int) {
    let g = gl::gl();
    for s in strokes(c) {
        // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
        // pointers passed are to live data of the sizes the calls read.
        unsafe {
            (g.begin)(GL_LINE_STRIP);
            for p in s {
                let (x, y) = stroke_xy(p);
                (g.vertex2f)(x, y);
            }
            (g.end)();
        }
    }
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe { (g.translatef)(STROKE_ADVANCE, 0.0, 0.0) };
}

// Bitmap fonts -------------------------------------------------------------------------------

/// The glyph rasterised into `cell`: one byte per row of up to 8 pixels (most significant
/// bit leftmost), a second byte for a 9th column, bottom row first (glBitmap's layout).
pub fn bitmap(c: c_int, cell: Cell) -> Vec<u8> {
    let bytes_per_row = ((cell.width + 7) / 8) as usize;
    let mut bits = vec![0u8; bytes_per_row * cell.height as usize];
    let sx = (cell.width - 2) as f32 / 8.0;
    let sy = (cell.height - cell.yorig - 2) as f32 / 12.0;
    let to_px = |(x, y): (f32, f32)| (0.5 + x * sx, cell.yorig as f32 + 0.5 + (y - 4.0) * sy);
    let mut set = |px: f32, py: f32| {
        let (col, row) = (px.floor() as i32, py.floor() as i32);
        if (0..cell.width).contains(&col) && (0..cell.height).contains(&row) {
            let i = row as usize * bytes_per_row + col as usize / 8;
            bits[i] |= 0x80 >> (col % 8);
        }
    };
    for s in strokes(c) {
        for w in s.windows(2) {
            let (a, b) = (to_px(w[0]), to_px(w[1]));
            let steps = ((b.0 - a.0).abs().max((b.1 - a.1).abs()) * 2.0)
                .ceil()
                .max(1.0) as i32;
            for k in 0..=steps {
                let t = k as f32 / steps as f32;
                set(a.0 + (b.0 - a.0) * t, a.1 + (b.1 - a.1) * t);
            }
        }
        if s.len() == 1 {
            let p = to_px(s[0]);
            set(p.0, p.1);
        }
    }
    bits
}

fn bitmap_char(c: c_int, cell: Cell) {
    let g = gl::gl();
    let bits = bitmap(c, cell);
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe {
        (g.push_client_attrib)(GL_CLIENT_PIXEL_STORE_BIT);
        (g.pixel_storei)(GL_UNPACK_SWAP_BYTES, 0);
        (g.pixel_storei)(GL_UNPACK_LSB_FIRST, 0);
        (g.pixel_storei)(GL_UNPACK_ROW_LENGTH, 0);
        (g.pixel_storei)(GL_UNPACK_SKIP_ROWS, 0);
        (g.pixel_storei)(GL_UNPACK_SKIP_PIXELS, 0);
        (g.pixel_storei)(GL_UNPACK_ALIGNMENT, 1);
        (g.bitmap)(
            cell.width,
            cell.height,
            0.0,
            cell.yorig as f32,
            cell.width as f32,
            0.0,
            bits.as_ptr(),
        );
        (g.pop_client_attrib)();
    }
}

// Exports -----------------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn glutBitmapCharacter(font_handle: *mut c_void, character: c_int) {
    guard(|| {
        if let Some(Font::Bitmap(cell)) = font(font_handle) {
            if (1..256).contains(&character) {
                bitmap_char(character, cell);
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapWidth(font_handle: *mut c_void, character: c_int) -> c_int {
    guard(|| match font(font_handle) {
        Some(Font::Bitmap(cell)) if (1..256).contains(&character) => cell.width,
        _ => 0,
    })
}

#[no_mangle]
pub extern "C" fn glutBitmapHeight(font_handle: *mut c_void) -> c_int {
    guard(|| match font(font_handle) {
        Some(Font::Bitmap(cell)) => cell.height,
        _ => 0,
    })
}

unsafe fn c_bytes<'a>(s: *const c_uchar) -> &'a [u8] {
    // SAFETY: the callers' contract: NULL or a NUL-terminated string.
    unsafe { glemu_ffi::ptr::cstr(s as *const std::ffi::c_char) }.map_or(&[], |c| c.to_bytes())
}

/// Widest line of `s` (lines split at '\n', as freeglut measures).
fn longest_line(s: &[u8], width: impl Fn(u8) -> f32) -> f32 {
    s.split(|&b| b == b'\n')
        .map(|line| line.iter().map(|&b| width(b)).sum::<f32>())
        .fold(0.0, f32::max)
}

/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapLength(
    font_handle: *mut c_void,
    string: *const c_uchar,
) -> c_int {
    guard(|| match font(font_handle) {
        // SAFETY: the function's contract: `string` is NULL or a NUL-terminated string.
        Some(Font::Bitmap(cell)) => longest_line(unsafe { c_bytes(string) }, |_| cell.width as f32) as c_int,
        _ => 0,
    })
}

/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutBitmapString(font_handle: *mut c_void, string: *const c_uchar) {
    guard(|| {
        let Some(Font::Bitmap(cell)) = font(font_handle) else {
            return;
        };
        let mut x = 0;
        // SAFETY: the function's contract: `string` is NULL or a NUL-terminated string.
        for &b in unsafe { c_bytes(string) } {
            if b == b'\n' {
                // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's
                // context; the pointers passed are to live data of the sizes the calls read.
                unsafe {
                    (gl::gl().bitmap)(
                        0,
                        0,
                        0.0,
                        0.0,
                        -(x as f32),
                        -(cell.height as f32),
                        std::ptr::null(),
                    )
                };
                x = 0;
            } else {
                bitmap_char(b as c_int, cell);
                x += cell.width;
            }
        }
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeCharacter(font_handle: *mut c_void, character: c_int) {
    guard(|| {
        if font(font_handle) == Some(Font::Stroke) && (1..256).contains(&character) {
            stroke_char(character);
        }
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidth(font_handle: *mut c_void, character: c_int) -> c_int {
    guard(|| match font(font_handle) {
        Some(Font::Stroke) if (1..256).contains(&character) => (STROKE_ADVANCE + 0.5) as c_int,
        _ => 0,
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeWidthf(font_handle: *mut c_void, character: c_int) -> f32 {
    guard(|| match font(font_handle) {
        Some(Font::Stroke) if (1..256).contains(&character) => STROKE_ADVANCE,
        _ => 0.0,
    })
}

#[no_mangle]
pub extern "C" fn glutStrokeHeight(font_handle: *mut c_void) -> f32 {
    guard(|| {
        if font(font_handle) == Some(Font::Stroke) {
            STROKE_HEIGHT
        } else {
            0.0
        }
    })
}

/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLength(
    font_handle: *mut c_void,
    string: *const c_uchar,
) -> c_int {
    guard(|| match font(font_handle) {
        // SAFETY: the function's contract: `string` is NULL or a NUL-terminated string.
        Some(Font::Stroke) => (longest_line(unsafe { c_bytes(string) }, |_| STROKE_ADVANCE) + 0.5) as c_int,
        _ => 0,
    })
}

/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeLengthf(
    font_handle: *mut c_void,
    string: *const c_uchar,
) -> f32 {
    guard(|| match font(font_handle) {
        // SAFETY: the function's contract: `string` is NULL or a NUL-terminated string.
        Some(Font::Stroke) => longest_line(unsafe { c_bytes(string) }, |_| STROKE_ADVANCE),
        _ => 0.0,
    })
}

/// # Safety
/// `string` is NULL or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn glutStrokeString(font_handle: *mut c_void, string: *const c_uchar) {
    guard(|| {
        if font(font_handle) != Some(Font::Stroke) {
            return;
        }
        let mut x = 0.0;
        // SAFETY: the function's contract: `string` is NULL or a NUL-terminated string.
        for &b in unsafe { c_bytes(string) } {
            if b == b'\n' {
                // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's
                // context; the pointers passed are to live data of the sizes the calls read.
                unsafe { (gl::gl().translatef)(-x, -STROKE_HEIGHT, 0.0) };
                x = 0.0;
            } else {
                stroke_char(b as c_int);
                x += STROKE_ADVANCE;
            }
        }
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_printable_glyph_parses_within_the_grid() {
        for c in 33..=126 {
            let s = strokes(c);
            assert!(!s.is_empty(), "glyph {:?} has no strokes", c as u8 as char);
            for p in s.iter().flatten() {
                assert!(
                    (0.0..=8.0).contains(&p.0) && (0.0..=16.0).contains(&p.1),
                    "{:?}",
                    c as u8 as char
                );
            }
        }
        assert!(strokes(32).is_empty());
        assert!(strokes(200).is_empty());
    }

    #[test]
    fn handles_resolve() {
        assert_eq!(font(std::ptr::null()), Some(Font::Stroke));
        assert_eq!(font(3 as *const c_void), Some(Font::Bitmap(CELL_8X13)));
        assert_eq!(font(2 as *const c_void), Some(Font::Bitmap(CELL_9X15)));
        assert_eq!(font(9 as *const c_void), None);
        let sym = &glutBitmap8By13 as *const FontSymbol as *const c_void;
        assert_eq!(font(sym), Some(Font::Bitmap(CELL_8X13)));
        let copy = FontSymbol(MARKER | 1);
        assert_eq!(
            font(&copy as *const FontSymbol as *const c_void),
            Some(Font::Stroke)
        );
    }

    #[test]
    fn bitmaps_have_ink_inside_the_cell() {
        let a = bitmap(b'A' as c_int, CELL_8X13);
        assert_eq!(a.len(), 14);
        assert!(a.iter().map(|b| b.count_ones()).sum::<u32>() > 10);
        assert_eq!(
            a[0] | a[1] | a[2],
            0,
            "capitals stand on the baseline (row 3)"
        );
        let g = bitmap(b'g' as c_int, CELL_9X15);
        assert_eq!(g.len(), 32);
        assert!(
            g[..8].iter().any(|&b| b != 0),
            "descender below the baseline"
        );
        assert_eq!(glutBitmapWidth(3 as *mut c_void, b'x' as c_int), 8);
        assert_eq!(
            // SAFETY: a NUL-terminated string literal.
            unsafe { glutBitmapLength(3 as *mut c_void, c"ab\nxyz".as_ptr() as *const c_uchar) },
            24
        );
        assert_eq!(glutStrokeWidth(std::ptr::null_mut(), b'M' as c_int), 105);
    }
}
