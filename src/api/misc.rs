//! Viewport, depth range, clip planes, hints, buffers, strings, flush/finish.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::{MAX_CLIP_PLANES, MAX_TEXTURE_UNITS};
use crate::state::dirty::Dirty;

/// Largest viewport and framebuffer dimension (GL_MAX_VIEWPORT_DIMS, OSMESA_MAX_WIDTH).
pub const MAX_VIEWPORT: i32 = 16384;

impl Context {
    pub(crate) fn viewport(&mut self, x: i32, y: i32, w: i32, h: i32) -> GlResult {
        if w < 0 || h < 0 {
            return Err(ErrorCode::InvalidValue);
        }
        let v = &mut self.st.viewport;
        v.x = x;
        v.y = y;
        v.w = w.min(MAX_VIEWPORT);
        v.h = h.min(MAX_VIEWPORT);
        self.touch(Dirty::VIEWPORT);
        Ok(())
    }

    pub(crate) fn depth_range(&mut self, n: f64, f: f64) -> GlResult {
        let clamp = |v: f64| if v.is_nan() { 0.0 } else { v.clamp(0.0, 1.0) };
        self.st.viewport.near = clamp(n);
        self.st.viewport.far = clamp(f);
        self.touch(Dirty::VIEWPORT);
        Ok(())
    }

    /// glClipPlane: the plane is stored in eye coordinates, p · M⁻¹ (§2.12).
    pub(crate) fn clip_plane(&mut self, plane: u32, eq: [f64; 4]) -> GlResult {
        let i = plane.wrapping_sub(gl::CLIP_PLANE0) as usize;
        if i >= MAX_CLIP_PLANES {
            return Err(ErrorCode::InvalidEnum);
        }
        let inv = crate::matrix::inverse(self.mats.modelview.top()).unwrap_or(glam::Mat4::ZERO);
        let inv = inv.as_dmat4();
        // Row vector times matrix: e_j = Σ_i p_i · inv[j][i] (column j, row i).
        let cols = inv.to_cols_array_2d();
        let mut e = [0.0; 4];
        for (j, col) in cols.iter().enumerate() {
            e[j] = (0..4).map(|i| eq[i] * col[i]).sum();
        }
        self.st.transform.clip_planes[i] = e;
        self.touch(Dirty::TRANSFORM);
        Ok(())
    }

    pub(crate) fn hint(&mut self, target: u32, mode: u32) -> GlResult {
        if !matches!(mode, gl::FASTEST | gl::NICEST | gl::DONT_CARE) {
            return Err(ErrorCode::InvalidEnum);
        }
        *self.st.hint.slot(target).ok_or(ErrorCode::InvalidEnum)? = mode;
        Ok(())
    }

    /// glDrawBuffer: a single-buffered OSMesa context draws to FRONT (= FRONT_LEFT);
    /// buffers that do not exist give INVALID_OPERATION (§4.2.1).
    pub(crate) fn draw_buffer(&mut self, b: u32) -> GlResult {
        if self.fbo.table.draw != 0 {
            return self.fbo_draw_buffer(b);
        }
        self.st.color.set_draw_buffer(check_buffer(b)?);
        self.touch(Dirty::COLOR_BUFFER);
        Ok(())
    }

    pub(crate) fn read_buffer(&mut self, b: u32) -> GlResult {
        if self.fbo.table.read != 0 {
            return self.fbo_read_buffer(b);
        }
        if b == gl::NONE {
            return Err(ErrorCode::InvalidOperation);
        }
        self.st.color.set_read_buffer(check_buffer(b)?);
        Ok(())
    }

    pub(crate) fn active_texture(&mut self, t: u32) -> GlResult {
        let u = t.wrapping_sub(gl::TEXTURE0) as usize;
        if u >= MAX_TEXTURE_UNITS {
            return Err(ErrorCode::InvalidEnum);
        }
        self.st.active_texture = u;
        Ok(())
    }

    /// glClientActiveTexture.
    pub fn client_active_texture(&mut self, t: u32) {
        let u = t.wrapping_sub(gl::TEXTURE0) as usize;
        if u >= MAX_TEXTURE_UNITS {
            return self.record(ErrorCode::InvalidEnum);
        }
        self.client.arrays.client_active_texture = u;
    }

    /// glGetString.
    pub fn get_string(&mut self, name: u32) -> Option<&'static str> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        match name {
            gl::VENDOR => Some("glemu"),
            gl::RENDERER => Some("glemu (CPU, fixed function)"),
            // The highest version whose every entry point is here: GL 2.0 adds the shading
            // language (glCreateShader …), which is not, so 1.5 — MuJoCo's minimum. GL 2.0
            // and 2.1 features that work are named in GL_EXTENSIONS (ARB_point_sprite,
            // ARB_pixel_buffer_object, EXT_texture_sRGB, …). The GL 1.0–1.3 entry points still
            // missing (evaluators, selection and feedback, pixel rectangles, 3D and compressed
            // textures, the imaging subset; README.md) are the next issue's.
            gl::VERSION => Some(concat!("1.5 glemu ", env!("CARGO_PKG_VERSION"))),
            gl::EXTENSIONS => Some(EXTENSIONS),
            gl::SHADING_LANGUAGE_VERSION => None.or_else(|| {
                self.record(ErrorCode::InvalidEnum);
                None
            }),
            _ => {
                self.record(ErrorCode::InvalidEnum);
                None
            }
        }
    }

    /// glFlush / glFinish: every command's effect is visible to whatever reads the
    /// framebuffer next (deferred spans are rendered first, see `fragment::deferred`), so
    /// both only check they are not inside glBegin/glEnd; the C layer then copies to the
    /// client buffer ([`Context::export_color`], which renders pending spans with the copy).
    pub fn finish(&mut self) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        true
    }
}

/// Extensions whose enums, entry points and behaviour glemu implements: each one's every
/// command is exported (under the extension's own names) and each is checked by
/// capi/osmesa/tests/extensions.rs. Not offered: EXT_polygon_offset (glPolygonOffsetEXT's bias
/// is not glPolygonOffset's units; Mesa 22.3 does not offer it), ARB_draw_buffers (it requires a
/// fragment program or shader), and whatever needs entry points still missing (EXT_texture3D,
/// ARB_texture_compression, ARB_multisample, EXT_packed_depth_stencil's pixel paths, …).
pub const EXTENSIONS: &str = "GL_ARB_multitexture GL_ARB_transpose_matrix GL_ARB_window_pos \
GL_ARB_texture_cube_map GL_EXT_texture_cube_map GL_ARB_seamless_cube_map \
GL_ARB_texture_env_add GL_EXT_texture_env_add GL_ARB_texture_env_combine \
GL_EXT_texture_env_combine GL_ARB_texture_env_dot3 GL_ARB_texture_env_crossbar \
GL_ARB_texture_border_clamp GL_SGIS_texture_border_clamp GL_SGIS_texture_edge_clamp \
GL_EXT_texture_edge_clamp GL_ARB_texture_mirrored_repeat GL_IBM_texture_mirrored_repeat \
GL_SGIS_texture_lod GL_EXT_texture_lod_bias GL_SGIS_generate_mipmap GL_NV_texgen_reflection \
GL_EXT_texture_object GL_EXT_subtexture GL_EXT_blend_color GL_EXT_blend_minmax \
GL_EXT_blend_subtract GL_EXT_blend_func_separate GL_EXT_blend_equation_separate \
GL_NV_blend_square GL_EXT_separate_specular_color GL_EXT_rescale_normal GL_EXT_bgra \
GL_EXT_stencil_wrap GL_EXT_draw_range_elements GL_ARB_vertex_buffer_object \
GL_ARB_pixel_buffer_object GL_EXT_secondary_color GL_EXT_fog_coord GL_ARB_point_parameters \
GL_EXT_point_parameters GL_ARB_occlusion_query GL_ARB_point_sprite GL_EXT_multi_draw_arrays \
GL_ARB_framebuffer_object GL_EXT_framebuffer_object GL_EXT_framebuffer_blit \
GL_EXT_framebuffer_multisample GL_ARB_depth_texture GL_ARB_shadow GL_EXT_shadow_funcs \
GL_EXT_texture_sRGB GL_ARB_texture_non_power_of_two";


pub(crate) fn check_buffer(b: u32) -> GlResult<u32> {
    match b {
        gl::NONE | gl::FRONT | gl::FRONT_LEFT | gl::LEFT | gl::FRONT_AND_BACK => Ok(b),
        gl::BACK | gl::BACK_LEFT | gl::RIGHT | gl::FRONT_RIGHT | gl::BACK_RIGHT | gl::AUX0
        | gl::AUX1 | gl::AUX2 | gl::AUX3 => Err(ErrorCode::InvalidOperation),
        // A framebuffer object's buffers, with the window bound (§4.2.1).
        _ if (gl::COLOR_ATTACHMENT0..=gl::COLOR_ATTACHMENT15).contains(&b) => Err(ErrorCode::InvalidOperation),
        _ => Err(ErrorCode::InvalidEnum),
    }
}
