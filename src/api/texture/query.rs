//! glGetTexParameter, glGetTexLevelParameter, glGetTexImage (§6.1.3–6.1.4).

use super::{check_level, filter_to_gl, image_target, object_target, wrap_to_gl, ImageTarget};
use crate::context::Context;
use crate::error::ErrorCode;
use crate::gl_enums as gl;
use crate::state::Got;
use crate::texture::format::{self, client_format};
use crate::texture::{unpack, Level};
use std::sync::Arc;

impl Context {
    // ----- queries (not listable)

    /// glGetTexParameter{i,f}v.
    pub fn get_tex_parameter(&mut self, target: u32, pname: u32) -> Option<Got> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let t = object_target(target)?;
            let o = self.textures.get(self.bound_name(t), t).ok_or(ErrorCode::InvalidOperation)?;
            let p = &o.params;
            Ok(match pname {
                gl::TEXTURE_MIN_FILTER => Got::enum_(filter_to_gl(p.min_filter)),
                gl::TEXTURE_MAG_FILTER => Got::enum_(filter_to_gl(p.mag_filter)),
                gl::TEXTURE_WRAP_S => Got::enum_(wrap_to_gl(p.wrap[0])),
                gl::TEXTURE_WRAP_T => Got::enum_(wrap_to_gl(p.wrap[1])),
                gl::TEXTURE_WRAP_R => Got::enum_(wrap_to_gl(p.wrap[2])),
                gl::TEXTURE_BORDER_COLOR => Got::color(&p.border_color),
                gl::TEXTURE_PRIORITY => Got::color(&[p.priority]),
                gl::TEXTURE_RESIDENT => Got::bool(true),
                gl::TEXTURE_MIN_LOD => Got::float(p.min_lod),
                gl::TEXTURE_MAX_LOD => Got::float(p.max_lod),
                gl::TEXTURE_LOD_BIAS => Got::float(p.lod_bias),
                gl::TEXTURE_BASE_LEVEL => Got::int(p.base_level as i64),
                gl::TEXTURE_MAX_LEVEL => Got::int(p.max_level as i64),
                gl::GENERATE_MIPMAP => Got::bool(p.generate_mipmap),
                gl::DEPTH_TEXTURE_MODE => Got::enum_(p.depth.mode.to_gl()),
                gl::TEXTURE_COMPARE_MODE => Got::enum_(if p.depth.compare { gl::COMPARE_R_TO_TEXTURE } else { gl::NONE }),
                gl::TEXTURE_COMPARE_FUNC => Got::enum_(p.depth.func.to_gl()),
                _ => return Err(ErrorCode::InvalidEnum),
            })
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// The level a level query or glGetTexImage reads (None = not defined).
    fn query_level(&self, t: ImageTarget, level: usize) -> Option<&Arc<Level>> {
        match t {
            ImageTarget::Proxy(pt) => self.textures.proxies[pt.index()].level(0, level),
            ImageTarget::Object { target, face } => self.textures.get(self.bound_name(target), target)?.level(face, level),
        }
    }

    /// glGetTexLevelParameter{i,f}v.
    pub fn get_tex_level_parameter(&mut self, target: u32, level: i32, pname: u32) -> Option<Got> {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let dims = if matches!(target, gl::TEXTURE_1D | gl::PROXY_TEXTURE_1D) { 1 } else { 2 };
            let t = image_target(target, dims, true)?;
            let level = check_level(level)?;
            let l = self.query_level(t, level);
            let sz = l.map(|l| format::level_sizes(l)).unwrap_or_default();
            let v = |f: fn(&Level) -> i64| Got::int(l.map_or(0, |l| f(l)));
            Ok(match pname {
                gl::TEXTURE_WIDTH => v(|l| l.width as i64),
                gl::TEXTURE_HEIGHT => v(|l| l.height as i64),
                gl::TEXTURE_DEPTH => v(|_| 1),
                gl::TEXTURE_BORDER => v(|l| l.border as i64),
                gl::TEXTURE_INTERNAL_FORMAT => Got::int(l.map_or(gl::RGBA as i64, |l| l.internal_format as i64)),
                gl::TEXTURE_RED_SIZE => Got::int(sz.red as i64),
                gl::TEXTURE_GREEN_SIZE => Got::int(sz.green as i64),
                gl::TEXTURE_BLUE_SIZE => Got::int(sz.blue as i64),
                gl::TEXTURE_ALPHA_SIZE => Got::int(sz.alpha as i64),
                gl::TEXTURE_LUMINANCE_SIZE => Got::int(sz.luminance as i64),
                gl::TEXTURE_INTENSITY_SIZE => Got::int(sz.intensity as i64),
                gl::TEXTURE_DEPTH_SIZE => Got::int(sz.depth as i64),
                gl::TEXTURE_STENCIL_SIZE => v(|l| if l.has_stencil() { 8 } else { 0 }),
                // ARB_framebuffer_object's component types: unsigned normalized where the
                // component exists, NONE where it does not.
                gl::TEXTURE_RED_TYPE..=gl::TEXTURE_DEPTH_TYPE => {
                    let bits = [sz.red, sz.green, sz.blue, sz.alpha, sz.luminance, sz.intensity, sz.depth][(pname - gl::TEXTURE_RED_TYPE) as usize];
                    Got::enum_(if bits > 0 { gl::UNSIGNED_NORMALIZED } else { gl::NONE })
                }
                gl::TEXTURE_COMPRESSED => Got::bool(false),
                gl::TEXTURE_COMPRESSED_IMAGE_SIZE => return Err(ErrorCode::InvalidOperation),
                _ => return Err(ErrorCode::InvalidEnum),
            })
        })();
        r.map_err(|e| self.record(e)).ok()
    }

    /// The bytes glGetTexImage writes for the level under the pack state (0 when the level
    /// is undefined or the arguments are invalid).
    pub fn tex_image_pack_size(&self, target: u32, level: i32, format: u32, ty: u32) -> usize {
        let (Ok(t), Ok(cf), Ok(level)) = (image_target(target, if target == gl::TEXTURE_1D { 1 } else { 2 }, false), client_format(format, ty), check_level(level)) else {
            return 0;
        };
        let Some(l) = self.query_level(t, level) else { return 0 };
        unpack::layout(&self.client.pixel.pack, l.width as i32, l.height as i32, &cf).map_or(0, |x| x.total)
    }

    /// glGetTexImage into `out` by the pack state. Too short `out` is INVALID_OPERATION.
    pub fn get_tex_image(&mut self, target: u32, level: i32, format: u32, ty: u32, out: &mut [u8]) {
        // A texture image drawn into through a bound framebuffer is written back first.
        self.switch_target(0);
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let dims = if target == gl::TEXTURE_1D { 1 } else { 2 };
            let t = image_target(target, dims, false)?;
            let level = check_level(level)?;
            let cf = client_format(format, ty)?;
            let Some(l) = self.query_level(t, level).cloned() else { return Ok(()) };
            let lay = unpack::layout(&self.client.pixel.pack, l.width as i32, l.height as i32, &cf).ok_or(ErrorCode::InvalidOperation)?;
            format::check_depth_match(l.base, &cf)?;
            if out.len() < lay.total {
                return Err(ErrorCode::InvalidOperation);
            }
            let (w, h, m) = (l.width as usize, l.height as usize, &self.client.pixel.pack);
            if l.base.is_depth() {
                unpack::pack_depth(&l.texels, w, h, l.depth_bits(), l.has_stencil(), &cf, m, out);
            } else {
                unpack::pack(&l.texels, w, h, l.base, &cf, m, out);
            }
            Ok(())
        })();
        let d = self.fbo.table.draw;
        self.switch_target(d);
        if let Err(e) = r {
            self.record(e);
        }
    }
}
