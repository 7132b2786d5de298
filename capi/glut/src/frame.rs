//! Writing a window's picture as PNG: where (GLEMU_GLUT_OUT) and how (rows flipped from GL's
//! bottom-up order; RGB unless the window asked for GLUT_ALPHA, then RGBA).

use crate::gl;
use crate::state::{self, mode};
use std::ffi::c_int;
use std::path::PathBuf;

/// Expands one printf-style integer conversion (`%d`, `%3d`, `%03d`, and `%%`) with `frame`.
pub fn expand_pattern(pattern: &str, frame: u32) -> String {
    let mut out = String::new();
    let mut chars = pattern.chars().peekable();
    while let Some(c) = chars.next() {
        if c != '%' {
            out.push(c);
            continue;
        }
        let mut spec = String::new();
        while let Some(&d) = chars.peek() {
            if d.is_ascii_digit() {
                spec.push(d);
                chars.next();
            } else {
                break;
            }
        }
        match chars.next() {
            Some('d') | Some('i') | Some('u') => {
                let zero = spec.starts_with('0');
                let width: usize = spec.parse().unwrap_or(0);
                if zero {
                    out.push_str(&format!("{frame:0width$}"));
                } else {
                    out.push_str(&format!("{frame:width$}"));
                }
            }
            Some('%') => out.push('%'),
            Some(other) => {
                out.push('%');
                out.push_str(&spec);
                out.push(other);
            }
            None => {
                out.push('%');
                out.push_str(&spec);
            }
        }
    }
    out
}

/// Inserts `-w<id>` before the extension (windows other than the first get their own files).
fn with_window_suffix(path: &str, id: c_int) -> String {
    if id <= 1 {
        return path.to_string();
    }
    let slash = path.rfind('/').map_or(0, |i| i + 1);
    match path[slash..].rfind('.') {
        Some(dot) => format!("{}-w{id}{}", &path[..slash + dot], &path[slash + dot..]),
        None => format!("{path}-w{id}"),
    }
}

/// The file frame `frame` of window `id` goes to.
pub fn frame_path(program: &str, id: c_int, frame: u32) -> PathBuf {
    let pattern = std::env::var("GLEMU_GLUT_OUT")
        .ok()
        .filter(|s| !s.is_empty())
        .unwrap_or_else(|| {
            let name = if program.is_empty() { "glut" } else { program };
            format!("{name}.png")
        });
    PathBuf::from(with_window_suffix(&expand_pattern(&pattern, frame), id))
}

/// Finishes rendering of window `id` (its context must be current) and writes its picture.
pub fn write(id: c_int) {
    // SAFETY: GL and OSMesa calls of the loaded libOSMesa on the current window's context; the
    // pointers passed are to live data of the sizes the calls read.
    unsafe { (gl::gl().finish)() };
    let mut s = state::lock();
    let program = s.program.clone();
    let Some(w) = s.window_mut(id) else {
        return;
    };
    let frame = w.frames_written;
    w.frames_written += 1;
    let (width, height) = (w.w.max(0) as usize, w.h.max(0) as usize);
    let alpha = w.mode & mode::ALPHA != 0;
    let channels = if alpha { 4 } else { 3 };
    let mut pixels = Vec::with_capacity(width * height * channels);
    for row in w.buf.chunks_exact(width * 4).rev().take(height) {
        for px in row.chunks_exact(4) {
            pixels.extend_from_slice(&px[..channels]);
        }
    }
    drop(s);
    let path = frame_path(&program, id, frame);
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        let _ = std::fs::create_dir_all(dir);
    }
    let color = if alpha {
        image::ExtendedColorType::Rgba8
    } else {
        image::ExtendedColorType::Rgb8
    };
    if let Err(e) = image::save_buffer(&path, &pixels, width as u32, height as u32, color) {
        eprintln!("glemu-glut: cannot write {}: {e}", path.display());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn patterns_expand() {
        assert_eq!(expand_pattern("frame-%03d.png", 7), "frame-007.png");
        assert_eq!(expand_pattern("f%d.png", 12), "f12.png");
        assert_eq!(expand_pattern("a%%b%2d", 3), "a%b 3");
        assert_eq!(expand_pattern("plain.png", 3), "plain.png");
        assert_eq!(expand_pattern("odd%s", 3), "odd%s");
    }

    #[test]
    fn window_suffix() {
        assert_eq!(with_window_suffix("out/x.png", 1), "out/x.png");
        assert_eq!(with_window_suffix("out/x.png", 2), "out/x-w2.png");
        assert_eq!(with_window_suffix("a.b/x", 3), "a.b/x-w3");
    }
}
