//! glBlitFramebuffer (EXT_framebuffer_blit; GL 3.0 §4.3.3): copy a rectangle of the read
//! framebuffer into a rectangle of the draw framebuffer, scaled and possibly flipped.
//!
//! Each destination pixel centre (x + ½, y + ½) maps linearly back into the source
//! rectangle; NEAREST takes the source pixel containing that point, LINEAR the bilinear
//! mix of the four nearest source pixel centres, clamped to the read buffer's edge. Only
//! the pixel ownership and scissor tests apply (§4.3.3): no blending, masks or other
//! fragment operations. The source is copied out first, so overlapping rectangles of one
//! framebuffer read what was there before the blit.

use crate::context::Context;
use crate::error::{GlError, GlResult};
use crate::framebuffer::{pack_rgba, wide, Framebuffer};
use crate::gl_enums as gl;

/// A copy of the read framebuffer's buffers that the blit reads.
struct Source {
    w: i64,
    h: i64,
    color: Vec<[f32; 4]>,
    depth: Vec<u32>,
    depth_bits: u32,
    stencil: Vec<u8>,
    stencil_bits: u32,
}

impl Source {
    fn of(fb: &Framebuffer, color: bool, depth: bool, stencil: bool) -> Source {
        let color = if !color {
            Vec::new()
        } else if fb.wide.is_empty() {
            fb.color.iter().map(|p| wide::from_rgba8(*p)).collect()
        } else {
            fb.wide.clone()
        };
        Source {
            w: fb.width() as i64,
            h: fb.height() as i64,
            color,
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
            return Err(GlError::InvalidOperation);
        }
        if mask & !(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT) != 0 {
            return Err(GlError::InvalidValue);
        }
        let linear = match filter {
            gl::NEAREST => false,
            gl::LINEAR => true,
            _ => return Err(GlError::InvalidEnum),
        };
        if linear && mask & (gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT) != 0 {
            return Err(GlError::InvalidOperation);
        }
        self.check_draw_framebuffer()?;
        self.check_read_framebuffer(false)?;
        self.flush_deferred();
        // A buffer missing from either framebuffer is not copied (§4.3.3); depth and
        // stencil formats must match where both exist.
        let read_none = self.st.color.read_buffer == gl::NONE;
        let (dd, ds) = (self.fb.depth_bits(), self.fb.stencil_bits());
        let draw_color = self.st.color.draw_buffer != gl::NONE;
        let s = self.with_read_target(|c| {
            let fb = &c.fb;
            if (mask & gl::DEPTH_BUFFER_BIT != 0
                && fb.has_depth()
                && dd > 0
                && fb.depth_bits() != dd)
                || (mask & gl::STENCIL_BUFFER_BIT != 0
                    && fb.has_stencil()
                    && ds > 0
                    && fb.stencil_bits() != ds)
            {
                return Err(GlError::InvalidOperation);
            }
            Ok(Source::of(
                fb,
                mask & gl::COLOR_BUFFER_BIT != 0 && !read_none && draw_color,
                mask & gl::DEPTH_BUFFER_BIT != 0 && dd > 0,
                mask & gl::STENCIL_BUFFER_BIT != 0 && ds > 0,
            ))
        })?;
        if dst[0] == dst[2] || dst[1] == dst[3] || s.w == 0 || s.h == 0 {
            return Ok(());
        }
        let fw = self.fb.width() as i64;
        let fh = self.fb.height() as i64;
        let (mut x0, mut x1) = (dst[0].min(dst[2]) as i64, dst[0].max(dst[2]) as i64);
        let (mut y0, mut y1) = (dst[1].min(dst[3]) as i64, dst[1].max(dst[3]) as i64);
        (x0, y0, x1, y1) = (x0.max(0), y0.max(0), x1.min(fw), y1.min(fh));
        if self.st.enables.scissor_test {
            let r = self.st.scissor.rect();
            (x0, y0, x1, y1) = (
                x0.max(r.x0 as i64),
                y0.max(r.y0 as i64),
                x1.min(r.x1 as i64),
                y1.min(r.y1 as i64),
            );
        }
        let store = self
            .fb
            .color_format()
            .is_wide()
            .then(|| wide::Store::new(self.fb.color_format(), self.fb.color_clamp));
        let q = self.fb.color_format().quantize();
        let fb = &mut self.fb;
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
        Ok(())
    }
}
