//! The current raster position (§2.13: glRasterPos, glWindowPos) and glBitmap (§3.7).
//!
//! glRasterPos runs its position through the same per-vertex stages as a vertex
//! ([`crate::tnl::transform::TnlSetup`] on one vertex with the current attributes): modelview,
//! projection, lighting (or the current colour), texture coordinates; it is valid when the
//! clip coordinates are inside the view volume (−w ≤ x, y, z ≤ w, so w > 0) and on the
//! kept side of every enabled user clip plane, and then the viewport transform gives the
//! window position. When it is clipped only the valid bit changes (Mesa keeps the other
//! values; the spec leaves them undefined). The raster distance is the eye-space distance
//! √(xe² + ye² + ze²), as Mesa computes it.
//! glWindowPos sets the window position directly (z through glDepthRange after clamping
//! to [0, 1]), valid, with the current colour and texture coordinates and distance 0.
//!
//! glBitmap with a valid raster position (xr, yr) draws its set bits at ⌊xr − xorig + ε⌋ +
//! i, ⌊yr − yorig + ε⌋ + j, ε = 10⁻⁴ as Mesa adds (so a position a hair below an integer
//! still lands on it), through the current fragment path, then moves the raster position
//! by (xmove, ymove). Recorded divergences from Mesa 22.3.6 (tests/README.md): Mesa lights
//! the raster position with the object-space position and an unnormalised normal (glemu:
//! exactly as a vertex, eye space, NORMALIZE/RESCALE_NORMAL honoured); Mesa fogs bitmap
//! fragments with fog coordinate 0 (glemu: the raster distance, as §3.7 says); Mesa merges
//! consecutive same-colour bitmaps into one textured quad, so where they overlap a pixel
//! receives one fragment instead of one per bitmap (visible only with blending).

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::raster::bitmap::{self, BitmapImage};
use crate::raster::{var, WinVertex};
use crate::state::current::RasterPos;
use crate::tnl::{clip, slot};
use crate::vertex::VertexIn;
use std::sync::Arc;

/// Mesa's offset before taking the floor of a bitmap's corner (main/drawpix.c).
const BITMAP_EPSILON: f32 = 1e-4;

/// [0, 1], NaN → 0 (`f32::clamp` would keep NaN).
#[allow(clippy::manual_clamp)]
fn clamp01f(x: f32) -> f32 {
    x.max(0.0).min(1.0)
}

fn clamp01(c: [f32; 4]) -> [f32; 4] {
    c.map(clamp01f)
}

impl Context {
    /// glRasterPos{234}{sifd}: `v` in object coordinates.
    pub(crate) fn raster_pos(&mut self, v: [f32; 4]) -> GlResult {
        self.validate();
        let input = VertexIn { edge: true, ..self.current_vertex(v) };
        let mut out = Vec::with_capacity(1);
        // Every unit's coordinates (the draw-time setup computes only the units that
        // texture; the raster position keeps all of them, as Mesa does).
        let tex_matrices = std::array::from_fn(|u| *self.mats.texture[u].top());
        let tnl = crate::tnl::transform::TnlSetup::new(&self.st, self.mats.modelview.top(), self.mats.projection.top(), &tex_matrices, 0xF);
        tnl.run(&self.st, &[input], &mut out);
        let Some(cv) = out.first() else { return Ok(()) };
        if clip::outcode(cv) != 0 {
            self.st.current.raster.valid = false;
            return Ok(());
        }
        let d = &self.derived;
        let [x, y, z, w] = cv.clip;
        let iw = if w == 0.0 { 1.0 } else { 1.0 / w };
        let window = [
            (x * iw) * d.vp_scale[0] + d.vp_offset[0],
            (y * iw) * d.vp_scale[1] + d.vp_offset[1],
            (z * iw) * d.vp_scale[2] + d.vp_offset[2],
            w,
        ];
        let eye = *self.mats.modelview.top() * glam::Vec4::from_array(v);
        let a = &cv.attr;
        // §2.13: the lit secondary colour, or the current one (clamped) without lighting.
        let mut secondary = [0.0, 0.0, 0.0, 1.0];
        secondary[..3].copy_from_slice(&a[slot::FRONT_SPEC..slot::FRONT_SPEC + 3]);
        let mut tex = self.st.current.tex;
        for (u, t) in tex.iter_mut().enumerate() {
            t.copy_from_slice(&a[slot::TEX + 4 * u..slot::TEX + 4 * u + 4]);
        }
        let mut color = [0.0; 4];
        color.copy_from_slice(&a[slot::FRONT..slot::FRONT + 4]);
        self.st.current.raster = RasterPos {
            window,
            valid: true,
            color: clamp01(color),
            secondary,
            // §2.13: the current fog coordinate when FOG_COORD_SRC is FOG_COORD.
            distance: if self.st.fog.coord_src == crate::state::fragment::FogCoordSrc::FogCoord {
                self.st.current.fog_coord
            } else {
                eye.truncate().length()
            },
            tex,
        };
        if self.selecting() {
            self.select.hit(self.st.current.raster.window[2]);
        }
        Ok(())
    }

    /// glWindowPos{23}{sifd}: window coordinates directly (GL 1.4, §2.13).
    pub(crate) fn window_pos(&mut self, p: [f32; 3]) -> GlResult {
        let vp = &self.st.viewport;
        let (n, f) = (vp.near as f32, vp.far as f32);
        let z = clamp01f(p[2]) * (f - n) + n;
        let cur = &self.st.current;
        self.st.current.raster = RasterPos {
            window: [p[0], p[1], z, 1.0],
            valid: true,
            color: clamp01(cur.color),
            secondary: [0.0, 0.0, 0.0, 1.0],
            distance: 0.0,
            tex: cur.tex,
        };
        if self.selecting() {
            self.select.hit(z);
        }
        Ok(())
    }

    /// The number of client bytes glBitmap reads for a `width` × `height` bitmap under the
    /// current GL_UNPACK_* state (0 when nothing is read).
    pub fn bitmap_size(&self, width: i32, height: i32) -> usize {
        bitmap::client_size(&self.client.pixel.unpack, width, height)
    }

    /// glBitmap. `data` holds the client's bytes (at least [`Context::bitmap_size`] of them
    /// to draw anything; `None` or too short draws nothing but still moves the raster
    /// position). The bits are unpacked now, so a display list keeps them as they are.
    #[allow(clippy::too_many_arguments)]
    pub fn bitmap(&mut self, width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, data: Option<&[u8]>) {
        let bits = data.and_then(|d| bitmap::unpack(&self.client.pixel.unpack, width, height, d)).unwrap_or_default();
        let img = BitmapImage { width, height, orig: [xorig, yorig], advance: [xmove, ymove], bits };
        self.submit(crate::Cmd::Bitmap(Arc::new(img)));
    }

    /// Execute a glBitmap command.
    pub(crate) fn draw_bitmap(&mut self, img: &BitmapImage) -> GlResult {
        if img.width < 0 || img.height < 0 {
            return Err(ErrorCode::InvalidValue);
        }
        self.check_draw_framebuffer()?;
        let r = &self.st.current.raster;
        if !r.valid {
            return Ok(());
        }
        if self.selecting() {
            // A hit at the raster position; nothing drawn, the position still moves.
            let z = r.window[2];
            self.select.hit(z);
        } else if img.drawable() {
            let x0 = (r.window[0] - img.orig[0] + BITMAP_EPSILON).floor();
            let y0 = (r.window[1] - img.orig[1] + BITMAP_EPSILON).floor();
            let mut wv = WinVertex { z: clamp01f(r.window[2]), inv_w: 1.0, ..WinVertex::default() };
            wv.var[var::COLOR..var::COLOR + 4].copy_from_slice(&r.color);
            wv.var[var::SPEC..var::SPEC + 4].copy_from_slice(&r.secondary);
            wv.var[var::FOG] = r.distance;
            for (u, t) in r.tex.iter().enumerate().take((crate::raster::MAX_VARYINGS - var::TEX) / 4) {
                wv.var[var::TEX + 4 * u..var::TEX + 4 * u + 4].copy_from_slice(t);
            }
            if x0.is_finite() && y0.is_finite() {
                // Beyond ±2^40 nothing can land in a framebuffer; the clamp keeps the
                // integer arithmetic of the rasterizer in range.
                let (x0, y0) = (x0.clamp(-1e12, 1e12) as i64, y0.clamp(-1e12, 1e12) as i64);
                self.draw_spans(|d, sink| {
                    let planes = crate::raster::point::point_planes(&wv, d.n_var);
                    bitmap::rasterize_bitmap(img, x0, y0, &planes, &d.clip_rect, sink);
                });
            }
        }
        let r = &mut self.st.current.raster;
        r.window[0] += img.advance[0];
        r.window[1] += img.advance[1];
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::gl_enums as gl;
    use crate::{Cmd, Context, ContextConfig};

    fn ctx() -> Context {
        let mut c = Context::new(ContextConfig::default(), 32, 32);
        c.set_render_threads(1);
        c.submit(Cmd::MatrixMode(gl::PROJECTION));
        c.submit(Cmd::Ortho([0.0, 32.0, 0.0, 32.0, -1.0, 1.0]));
        c.submit(Cmd::MatrixMode(gl::MODELVIEW));
        c
    }

    fn floats(c: &mut Context, pname: u32) -> Vec<f32> {
        c.get(pname).unwrap().to_floats().collect()
    }

    fn lit(c: &mut Context) -> Vec<(u32, u32)> {
        let fb = c.framebuffer();
        let mut v = Vec::new();
        for y in 0..32 {
            for x in 0..32 {
                if fb.pixel(x, y).unwrap()[..3] != [0, 0, 0] {
                    v.push((x, y));
                }
            }
        }
        v
    }

    #[test]
    fn raster_pos_is_transformed_like_a_vertex() {
        let mut c = ctx();
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), [0.0, 0.0, 0.0, 1.0]);
        c.submit(Cmd::Color([0.2, 0.4, 0.6, 0.8]));
        c.submit(Cmd::TexCoord(gl::TEXTURE0, [1.0, 2.0, 3.0, 4.0]));
        c.submit(Cmd::Translate([1.0, 2.0, 0.0]));
        c.submit(Cmd::RasterPos([3.25, 4.75, 0.5, 1.0]));
        // Ortho z: window z = 0.5 − 0.5·z_eye.
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), [4.25, 6.75, 0.25, 1.0]);
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(true));
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_COLOR), [0.2, 0.4, 0.6, 0.8]);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_TEXTURE_COORDS), [1.0, 2.0, 3.0, 4.0]);
        let d = floats(&mut c, gl::CURRENT_RASTER_DISTANCE)[0];
        assert!((d - (4.25f32 * 4.25 + 6.75 * 6.75 + 0.25).sqrt()).abs() < 1e-5, "{d}");
        // w = 2: window position of (x/w, y/w); the reported w is the clip w.
        c.submit(Cmd::LoadIdentity);
        c.submit(Cmd::RasterPos([10.0, 10.0, 0.0, 2.0]));
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), [5.0, 5.0, 0.5, 2.0]);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn clipped_raster_pos_is_invalid_and_keeps_the_rest() {
        let mut c = ctx();
        c.submit(Cmd::RasterPos([7.0, 8.0, 0.0, 1.0]));
        for p in [[-1.0, 5.0, 0.0, 1.0], [5.0, 33.0, 0.0, 1.0], [5.0, 5.0, 2.0, 1.0], [1.0, 1.0, 0.0, -1.0], [f32::NAN, 1.0, 0.0, 1.0]] {
            c.submit(Cmd::RasterPos([7.0, 8.0, 0.0, 1.0]));
            c.submit(Cmd::RasterPos(p));
            assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(false), "{p:?}");
            assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), [7.0, 8.0, 0.5, 1.0]);
        }
        // On the boundary is inside.
        c.submit(Cmd::RasterPos([32.0, 0.0, 0.0, 1.0]));
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(true));
        // A user clip plane x ≥ 10 (eye space).
        c.submit(Cmd::ClipPlane(gl::CLIP_PLANE0, [1.0, 0.0, 0.0, -10.0]));
        c.submit(Cmd::Enable(gl::CLIP_PLANE0));
        c.submit(Cmd::RasterPos([9.0, 1.0, 0.0, 1.0]));
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(false));
        c.submit(Cmd::RasterPos([11.0, 1.0, 0.0, 1.0]));
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(true));
        // An invalid position draws nothing and glBitmap does not move it.
        c.submit(Cmd::RasterPos([9.0, 1.0, 0.0, 1.0]));
        c.bitmap(1, 1, 0.0, 0.0, 3.0, 3.0, Some(&[0x80]));
        assert!(lit(&mut c).is_empty());
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), [11.0, 1.0, 0.5, 1.0]);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn window_pos_sets_window_coordinates() {
        let mut c = ctx();
        c.submit(Cmd::DepthRange(0.2, 0.6));
        c.submit(Cmd::Color([0.5, 0.25, 1.0, 1.0]));
        c.submit(Cmd::WindowPos([-5.0, 3.5, 0.5]));
        let p = floats(&mut c, gl::CURRENT_RASTER_POSITION);
        assert_eq!(p[..2], [-5.0, 3.5]);
        assert!((p[2] - 0.4).abs() < 1e-6 && p[3] == 1.0, "{p:?}");
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(true));
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_COLOR), [0.5, 0.25, 1.0, 1.0]);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_DISTANCE), [0.0]);
        c.submit(Cmd::WindowPos([1.0, 2.0, 7.0]));
        assert!((floats(&mut c, gl::CURRENT_RASTER_POSITION)[2] - 0.6).abs() < 1e-6, "z clamped to 1");
        // Outside the window is still valid: a bitmap there draws its visible part.
        c.submit(Cmd::DepthRange(0.0, 1.0));
        c.submit(Cmd::WindowPos([-3.0, 5.0, 0.0]));
        c.bitmap(4, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xf0, 0, 0, 0]));
        assert_eq!(lit(&mut c), vec![(0, 5)]);
    }

    #[test]
    fn bitmap_draws_at_the_floor_and_advances() {
        let mut c = ctx();
        c.submit(Cmd::RasterPos([10.99995, 5.0, 0.0, 1.0]));
        c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80]));
        assert_eq!(lit(&mut c), vec![(11, 5)], "Mesa's epsilon");
        c.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT));
        c.submit(Cmd::RasterPos([10.5, 5.5, 0.0, 1.0]));
        c.bitmap(1, 1, 0.0, 0.0, 2.25, 0.0, Some(&[0x80]));
        c.bitmap(1, 1, 0.5, 0.0, 0.0, 0.0, Some(&[0x80]));
        assert_eq!(lit(&mut c), vec![(10, 5), (12, 5)]);
        // glBitmap(0, 0, …, NULL) only moves.
        c.bitmap(0, 0, 0.0, 0.0, -4.0, 2.5, None);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[..2], [8.75, 8.0]);
        // Data missing for a non-empty bitmap: nothing drawn, still moved.
        c.bitmap(8, 8, 0.0, 0.0, 1.0, 0.0, None);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[0], 9.75);
        assert_eq!(lit(&mut c).len(), 2);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn unpack_alignment_and_lsb_first() {
        let mut c = ctx();
        // 3 × 2 with the default alignment 4: the second row starts at byte 4.
        c.submit(Cmd::RasterPos([2.0, 2.0, 0.0, 1.0]));
        assert_eq!(c.bitmap_size(3, 2), 5);
        c.bitmap(3, 2, 0.0, 0.0, 0.0, 0.0, Some(&[0b1010_0000, 0xff, 0xff, 0xff, 0b0100_0000]));
        assert_eq!(lit(&mut c), vec![(2, 2), (4, 2), (3, 3)]);
        c.submit(Cmd::Clear(gl::COLOR_BUFFER_BIT));
        c.pixel_store(gl::UNPACK_LSB_FIRST, 1.0);
        c.pixel_store(gl::UNPACK_ALIGNMENT, 1.0);
        assert_eq!(c.bitmap_size(3, 2), 2);
        c.bitmap(3, 2, 0.0, 0.0, 0.0, 0.0, Some(&[0b0000_0101, 0b0000_0010]));
        assert_eq!(lit(&mut c), vec![(2, 2), (4, 2), (3, 3)]);
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn errors_lists_and_push_pop() {
        let mut c = ctx();
        c.bitmap(-1, 1, 0.0, 0.0, 1.0, 0.0, None);
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[0], 0.0, "an error does not move");
        c.submit(Cmd::Begin(gl::POINTS));
        c.bitmap(1, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0x80]));
        assert_eq!(c.get_error(), gl::INVALID_OPERATION);
        c.submit(Cmd::RasterPos([1.0, 1.0, 0.0, 1.0]));
        assert_eq!(c.get_error(), gl::INVALID_OPERATION);
        c.submit(Cmd::End);
        // The bits are copied (and unpacked) at compile time.
        let mut data = [0b1010_0000u8, 0, 0, 0];
        c.new_list(1, gl::COMPILE);
        c.bitmap(3, 1, 0.0, 0.0, 4.0, 0.0, Some(&data));
        c.end_list();
        data[0] = 0xff;
        c.pixel_store(gl::UNPACK_LSB_FIRST, 1.0);
        let _ = data;
        c.submit(Cmd::RasterPos([2.5, 8.5, 0.0, 1.0]));
        c.submit(Cmd::CallList(1));
        c.submit(Cmd::CallList(1));
        assert_eq!(lit(&mut c), vec![(2, 8), (4, 8), (6, 8), (8, 8)]);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[0], 10.5);
        // GL_CURRENT_BIT saves the raster position.
        c.submit(Cmd::RasterPos([7.0, 7.0, 0.0, 1.0]));
        c.submit(Cmd::PushAttrib(gl::CURRENT_BIT));
        c.submit(Cmd::RasterPos([-9.0, 9.0, 0.0, 1.0]));
        c.submit(Cmd::PopAttrib);
        assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION)[..2], [7.0, 7.0]);
        assert_eq!(c.get(gl::CURRENT_RASTER_POSITION_VALID).unwrap().to_bools().next(), Some(true));
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn lit_raster_colour_and_depth_test() {
        let mut c = ctx();
        c.submit(Cmd::Enable(gl::LIGHTING));
        c.submit(Cmd::Enable(gl::LIGHT0));
        c.submit(Cmd::Normal([0.0, 0.0, 1.0]));
        c.submit(Cmd::RasterPos([4.0, 4.0, 0.0, 1.0]));
        // Default light along +z onto a +z normal: ambient 0.2·0.2 + diffuse 0.8·1.
        let col = floats(&mut c, gl::CURRENT_RASTER_COLOR);
        assert!((col[0] - 0.84).abs() < 1e-6 && col[3] == 1.0, "{col:?}");
        c.submit(Cmd::Disable(gl::LIGHTING));
        // Depth: a nearer bitmap wins where they overlap.
        c.submit(Cmd::Enable(gl::DEPTH_TEST));
        c.submit(Cmd::Clear(gl::DEPTH_BUFFER_BIT));
        c.submit(Cmd::Color([1.0, 0.0, 0.0, 1.0]));
        c.submit(Cmd::RasterPos([2.5, 2.5, 0.0, 1.0]));
        c.bitmap(3, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xe0, 0, 0, 0]));
        c.submit(Cmd::Color([0.0, 1.0, 0.0, 1.0]));
        c.submit(Cmd::RasterPos([3.5, 2.5, 0.2, 1.0]));
        c.bitmap(3, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xe0, 0, 0, 0]));
        c.submit(Cmd::Color([0.0, 0.0, 1.0, 1.0]));
        c.submit(Cmd::RasterPos([1.5, 2.5, -0.2, 1.0]));
        c.bitmap(3, 1, 0.0, 0.0, 0.0, 0.0, Some(&[0xe0, 0, 0, 0]));
        let fb = c.framebuffer();
        let row: Vec<_> = (1..7).map(|x| fb.pixel(x, 2).unwrap()).collect();
        assert_eq!(row, [[0, 0, 255, 255], [255, 0, 0, 255], [0, 255, 0, 255], [0, 255, 0, 255], [0, 255, 0, 255], [0, 0, 0, 0]]);
    }
}
