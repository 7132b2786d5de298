//! glBlitFramebuffer (EXT_framebuffer_blit; GL 3.0 §4.3.3): copy a rectangle of the read
//! framebuffer into a rectangle of the draw framebuffer, scaled and possibly flipped.
//!
//! Each destination pixel centre (x + ½, y + ½) maps linearly back into the source
//! rectangle; NEAREST takes the source pixel containing that point, LINEAR the bilinear
//! mix of the four nearest source pixel centres, clamped to the read buffer's edge. Only
//! the pixel ownership and scissor tests apply (§4.3.3): no blending, masks or other
//! fragment operations. The source is copied out first, so overlapping rectangles of one
//! framebuffer read what was there before the blit.
//!
//! Multisample framebuffers (ARB_framebuffer_object §4.3.3): from a multisample read
//! framebuffer into a single-sample one the samples are resolved first — colour the mean
//! of the samples, each unorm8 value taken as v·(1/255) in f32, summed in sample order,
//! times ¼, times 255 rounded to nearest even (Mesa 22.3.6 llvmpipe's resolve, exact on
//! 6 000 probed sample sets), depth and stencil sample 0's (as llvmpipe); into a
//! multisample draw framebuffer each sample gets the copy (of the same sample when both
//! are multisample). Either way the rectangles must have the same size (a flip is allowed,
//! as Mesa) and, for colour, the two framebuffers the same colour format, else
//! INVALID_OPERATION.
//!
//! An 8-bit source blitted NEAREST into an 8-bit destination copies the packed pixels
//! (`Source::color8`): unorm8 → float → unorm8 is the identity, so the copy is the float
//! path's result, and a 1:1 rectangle is copied row by row.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::framebuffer::{pack_rgba, wide, Framebuffer};
use crate::gl_enums as gl;

/// A copy of the read framebuffer's buffers that the blit reads.
struct Source {
    w: i64,
    h: i64,
    color: Vec<[f32; 4]>,
    /// The packed RGBA8 pixels instead of `color`, for an 8-bit source copied NEAREST into
    /// an 8-bit destination (module note).
    color8: Vec<u32>,
    depth: Vec<u32>,
    depth_bits: u32,
    stencil: Vec<u8>,
    stencil_bits: u32,
}

/// The resolved value of one unorm8 channel's samples (see the module note).
pub fn resolve_unorm8(samples: impl Iterator<Item = u8>, n: usize) -> u8 {
    let sum = samples.fold(0.0f32, |s, v| s + v as f32 * (1.0 / 255.0));
    ((sum * (1.0 / n as f32)).clamp(0.0, 1.0) * 255.0).round_ties_even() as u8
}

impl Source {
    /// The resolve of sample planes `fb`, `rest` (see the module note).
    fn resolved(
        fb: &Framebuffer,
        rest: &[Framebuffer],
        color: bool,
        depth: bool,
        stencil: bool,
        packed: bool,
    ) -> Source {
        let mut s = Source::of(fb, false, depth, stencil, packed);
        if color {
            let n = rest.len() + 1;
            let resolved = (0..fb.color.len()).map(|i| {
                let px = |p: &Framebuffer| crate::framebuffer::unpack_rgba(p.color[i]);
                let ch = |c: usize| resolve_unorm8(std::iter::once(fb).chain(rest).map(|p| px(p)[c]), n);
                pack_rgba([ch(0), ch(1), ch(2), ch(3)])
            });
            if packed {
                s.color8 = resolved.collect();
            } else {
                s.color = resolved.map(wide::from_rgba8).collect();
            }
        }
        s
    }

    /// `packed`: the blit copies RGBA8 pixels as they are (module note), so an 8-bit
    /// source's colour goes to `color8`.
    fn of(fb: &Framebuffer, color: bool, depth: bool, stencil: bool, packed: bool) -> Source {
        let (mut color8, mut float) = (Vec::new(), Vec::new());
        if color && fb.wide.is_empty() && packed {
            color8 = fb.color.to_vec();
        } else if color && fb.wide.is_empty() {
            float = fb.color.iter().map(|p| wide::from_rgba8(*p)).collect();
        } else if color {
            float = fb.wide.clone();
        }
        Source {
            w: fb.width() as i64,
            h: fb.height() as i64,
            color: float,
            color8,
            depth: if depth { fb.depth.clone() } else { Vec::new() },
            depth_bits: fb.depth_bits(),
            stencil: if stencil {
                fb.stencil.clone()
            } else {
                Vec::new()
            },
            stencil_bits: fb.stencil_bits(),
        }
    }
}

/// Source coordinate of destination pixel `d` (its centre), along one axis.
fn map(d: i64, d0: i32, d1: i32, s0: i32, s1: i32) -> f64 {
    s0 as f64 + (d as f64 + 0.5 - d0 as f64) * (s1 as f64 - s0 as f64) / (d1 as f64 - d0 as f64)
}

impl Context {
    /// glBlitFramebuffer(src rect, dst rect, mask, filter).
    #[allow(clippy::too_many_arguments)]
    pub fn blit_framebuffer(&mut self, src: [i32; 4], dst: [i32; 4], mask: u32, filter: u32) {
        if let Err(e) = self.try_blit(src, dst, mask, filter) {
            self.record(e);
        }
    }

    fn try_blit(&mut self, src: [i32; 4], dst: [i32; 4], mask: u32, filter: u32) -> GlResult {
        if self.in_begin() {
            return Err(ErrorCode::InvalidOperation);
        }
        if mask & !(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT) != 0 {
            return Err(ErrorCode::InvalidValue);
        }
        let linear = match filter {
            gl::NEAREST => false,
            gl::LINEAR => true,
            _ => return Err(ErrorCode::InvalidEnum),
        };
        if linear && mask & (gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT) != 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        self.check_draw_framebuffer()?;
        self.check_read_framebuffer(false)?;
        self.flush_deferred();
        // A buffer missing from either framebuffer is not copied (§4.3.3); depth and
        // stencil formats must match where both exist.
        let read_none = self.st.color.read_buffer == gl::NONE;
        let (dd, ds) = (self.fb.depth_bits(), self.fb.stencil_bits());
        let draw_color = self.st.color.draw_buffer != gl::NONE;
        let draw_samples = self.draw_samples();
        let draw_format = self.fb.color_format();
        let packed = !linear && !draw_format.is_wide();
        let read_samples = self.fbo_samples(self.fbo.table.read);
        if (draw_samples > 0 || read_samples > 0)
            && ((src[2] as i64 - src[0] as i64).abs() != (dst[2] as i64 - dst[0] as i64).abs()
                || (src[3] as i64 - src[1] as i64).abs() != (dst[3] as i64 - dst[1] as i64).abs()
                || (draw_samples > 0 && read_samples > 0 && draw_samples != read_samples))
        {
            return Err(ErrorCode::InvalidOperation);
        }
        let sources = self.with_read_target(|c| {
            let fb = &c.fb;
            if (mask & gl::DEPTH_BUFFER_BIT != 0
                && fb.has_depth()
                && dd > 0
                && fb.depth_bits() != dd)
                || (mask & gl::STENCIL_BUFFER_BIT != 0
                    && fb.has_stencil()
                    && ds > 0
                    && fb.stencil_bits() != ds)
                || (read_samples + draw_samples > 0
                    && mask & gl::COLOR_BUFFER_BIT != 0
                    && fb.color_format() != draw_format)
            {
                return Err(ErrorCode::InvalidOperation);
            }
            let (color, depth, stencil) = (
                mask & gl::COLOR_BUFFER_BIT != 0 && !read_none && draw_color,
                mask & gl::DEPTH_BUFFER_BIT != 0 && dd > 0,
                mask & gl::STENCIL_BUFFER_BIT != 0 && ds > 0,
            );
            Ok(if read_samples > 0 && draw_samples > 0 {
                std::iter::once(&c.fb)
                    .chain(&c.fbo.planes)
                    .map(|p| Source::of(p, color, depth, stencil, packed))
                    .collect()
            } else if read_samples > 0 {
                vec![Source::resolved(fb, &c.fbo.planes, color, depth, stencil, packed)]
            } else {
                vec![Source::of(fb, color, depth, stencil, packed)]
            })
        })?;
        if sources[0].w == 0 || sources[0].h == 0 {
            return Ok(());
        }
        let scissor = self.st.enables.scissor_test.then(|| self.st.scissor.rect());
        let scissor = scissor.map(|r| (r.x0 as i64, r.y0 as i64, r.x1 as i64, r.y1 as i64));
        blit_into(&mut self.fb, &sources[0], src, dst, scissor, linear);
        for (k, p) in self.fbo.planes.iter_mut().enumerate() {
            blit_into(
                p,
                &sources[(k + 1).min(sources.len() - 1)],
                src,
                dst,
                scissor,
                linear,
            );
        }
        Ok(())
    }
}

/// Write source `s`'s rectangle `src` into `fb`'s rectangle `dst` (within `scissor`).
fn blit_into(
    fb: &mut Framebuffer,
    s: &Source,
    src: [i32; 4],
    dst: [i32; 4],
    scissor: Option<(i64, i64, i64, i64)>,
    linear: bool,
) {
    if dst[0] == dst[2] || dst[1] == dst[3] || s.w == 0 || s.h == 0 {
        return;
    }
    let fw = fb.width() as i64;
    let fh = fb.height() as i64;
    let (mut x0, mut x1) = (dst[0].min(dst[2]) as i64, dst[0].max(dst[2]) as i64);
    let (mut y0, mut y1) = (dst[1].min(dst[3]) as i64, dst[1].max(dst[3]) as i64);
    (x0, y0, x1, y1) = (x0.max(0), y0.max(0), x1.min(fw), y1.min(fh));
    if let Some(r) = scissor {
        (x0, y0, x1, y1) = (x0.max(r.0), y0.max(r.1), x1.min(r.2), y1.min(r.3));
    }
    let store = fb
        .color_format()
        .is_wide()
        .then(|| wide::Store::new(fb.color_format(), fb.color_clamp));
    let q = fb.color_format().quantize();
    if !s.color8.is_empty() && store.is_none() && !linear {
        return blit_packed(fb, s, src, dst, (x0, y0, x1, y1), q);
    }
    let texel =
        |x: i64, y: i64| s.color[(y.clamp(0, s.h - 1) * s.w + x.clamp(0, s.w - 1)) as usize];
    for y in y0..y1 {
        let sy = map(y, dst[1], dst[3], src[1], src[3]);
        for x in x0..x1 {
            let sx = map(x, dst[0], dst[2], src[0], src[2]);
            let (nx, ny) = (sx.floor() as i64, sy.floor() as i64);
            let inside = nx >= 0 && ny >= 0 && nx < s.w && ny < s.h;
            let di = (y * fw + x) as usize;
            let si = (ny * s.w + nx) as usize;
            if !s.color.is_empty() && (inside || linear) {
                let v = if linear {
                    let (u, v) = (sx - 0.5, sy - 0.5);
                    let (i, j) = (u.floor() as i64, v.floor() as i64);
                    let (a, b) = ((u - i as f64) as f32, (v - j as f64) as f32);
                    let (t00, t10, t01, t11) = (
                        texel(i, j),
                        texel(i + 1, j),
                        texel(i, j + 1),
                        texel(i + 1, j + 1),
                    );
                    std::array::from_fn(|k| {
                        let bot = t00[k] + (t10[k] - t00[k]) * a;
                        let top = t01[k] + (t11[k] - t01[k]) * a;
                        bot + (top - bot) * b
                    })
                } else {
                    s.color[si]
                };
                match &store {
                    Some(st) => fb.wide[di] = st.apply(v),
                    None => {
                        fb.color[di] = q.apply(pack_rgba(
                            v.map(|c| (c.clamp(0.0, 1.0) * 255.0 + 0.5) as u8),
                        ))
                    }
                }
            }
            if inside && !s.depth.is_empty() && s.depth_bits == fb.depth_bits() {
                fb.depth[di] = s.depth[si];
            }
            if inside && !s.stencil.is_empty() && s.stencil_bits == fb.stencil_bits() {
                fb.stencil[di] = s.stencil[si];
            }
        }
    }
}

/// [`blit_into`] of an 8-bit source, NEAREST, into an 8-bit destination: packed pixels
/// copied (module note), depth and stencil as the general path copies them; `r` is the
/// destination rectangle already clipped to the framebuffer and the scissor.
fn blit_packed(fb: &mut Framebuffer, s: &Source, src: [i32; 4], dst: [i32; 4], r: (i64, i64, i64, i64), q: crate::framebuffer::Quantize) {
    let (x0, y0, x1, y1) = r;
    if x0 >= x1 || y0 >= y1 {
        return;
    }
    let fw = fb.width() as i64;
    let depth = !s.depth.is_empty() && s.depth_bits == fb.depth_bits();
    let stencil = !s.stencil.is_empty() && s.stencil_bits == fb.stencil_bits();
    // Source column of every destination column (the same for every row); None outside.
    let cols: Vec<Option<usize>> = (x0..x1)
        .map(|x| {
            let nx = map(x, dst[0], dst[2], src[0], src[2]).floor() as i64;
            (0..s.w).contains(&nx).then_some(nx as usize)
        })
        .collect();
    // A run of consecutive source columns that fills the row: copied as slices.
    let run = cols[0].filter(|&c0| cols.iter().enumerate().all(|(i, c)| *c == Some(c0 + i)));
    for y in y0..y1 {
        let ny = map(y, dst[1], dst[3], src[1], src[3]).floor() as i64;
        if !(0..s.h).contains(&ny) {
            continue;
        }
        let (srow, drow) = ((ny * s.w) as usize, (y * fw + x0) as usize);
        let n = (x1 - x0) as usize;
        if let Some(c0) = run {
            let (d, sr) = (&mut fb.color[drow..drow + n], &s.color8[srow + c0..srow + c0 + n]);
            d.iter_mut().zip(sr).for_each(|(d, &v)| *d = q.apply(v));
            if depth {
                fb.depth[drow..drow + n].copy_from_slice(&s.depth[srow + c0..srow + c0 + n]);
            }
            if stencil {
                fb.stencil[drow..drow + n].copy_from_slice(&s.stencil[srow + c0..srow + c0 + n]);
            }
            continue;
        }
        for (i, c) in cols.iter().enumerate() {
            let Some(c) = c else { continue };
            let (di, si) = (drow + i, srow + c);
            fb.color[di] = q.apply(s.color8[si]);
            if depth {
                fb.depth[di] = s.depth[si];
            }
            if stencil {
                fb.stencil[di] = s.stencil[si];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::framebuffer::FbConfig;

    /// The packed NEAREST copy gives the float path's bytes: 1:1, flipped, scaled up and
    /// down, partly outside the source and the destination, with a scissor, into RGBA8 and
    /// RGB8 (whose alpha the quantization forces), depth and stencil alongside.
    #[test]
    fn packed_copy_is_the_float_path() {
        let (w, h) = (13u32, 9u32);
        let mut src = Framebuffer::new(w, h, FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
        let mut seed = 0x1234_5678u32;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 17;
            seed ^= seed << 5;
            seed
        };
        for i in 0..(w * h) as usize {
            src.color[i] = next();
            src.depth[i] = next() & 0xFF_FFFF;
            src.stencil[i] = next() as u8;
        }
        let rects: [([i32; 4], [i32; 4]); 6] = [
            ([0, 0, 13, 9], [0, 0, 13, 9]),
            ([0, 0, 13, 9], [13, 9, 0, 0]),
            ([2, 1, 7, 6], [0, 0, 15, 11]),
            ([0, 0, 13, 9], [1, 2, 6, 5]),
            ([-3, -2, 10, 12], [4, -1, 17, 12]),
            ([5, 0, 1, 9], [0, 0, 8, 3]),
        ];
        for format in [crate::framebuffer::ColorFormat::Rgba8, crate::framebuffer::ColorFormat::Rgb8] {
            for (sr, dr) in rects {
                for scissor in [None, Some((1, 1, 9, 7))] {
                    let mut a = Framebuffer::new(15, 11, FbConfig { depth_bits: 24, stencil_bits: 8, accum_bits: 0 });
                    a.set_color_format(format);
                    let mut b = a.clone();
                    blit_into(&mut a, &Source::of(&src, true, true, true, true), sr, dr, scissor, false);
                    blit_into(&mut b, &Source::of(&src, true, true, true, false), sr, dr, scissor, false);
                    assert!(!Source::of(&src, true, true, true, true).color8.is_empty());
                    assert_eq!(&a.color[..], &b.color[..], "{format:?} {sr:?} → {dr:?} {scissor:?}");
                    assert_eq!((&a.depth, &a.stencil), (&b.depth, &b.stencil), "{sr:?} → {dr:?}");
                    assert!(a.color.iter().any(|&p| p != 0), "something was copied");
                }
            }
        }
    }
}
