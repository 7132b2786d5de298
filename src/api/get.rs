//! glGet* (§6.1): the context's own pnames, then each state group in turn.
//! Every pname in GL 2.1's state tables that glemu models answers here; others give
//! GL_INVALID_ENUM.

use crate::api::attrib::MAX_ATTRIB_STACK_DEPTH;
use crate::context::Context;
use crate::error::ErrorCode;
use crate::gl_enums as gl;
use crate::state::transform::MatrixMode;
use crate::state::{Got, MAX_CLIP_PLANES, MAX_TEXTURE_UNITS};
use crate::vertex::arrays::ArrayDesc;

impl Context {
    /// glGet{Boolean,Integer,Float,Double}v: the value of `pname`, or `None` with
    /// GL_INVALID_ENUM (or INVALID_OPERATION inside glBegin/glEnd) recorded.
    pub fn get(&mut self, pname: u32) -> Option<Got> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let unit = self.st.active_texture;
        let got = self
            .get_framebuffer_state(pname)
            .or_else(|| self.get_own(pname))
            .or_else(|| self.st.enables.get(pname, unit).map(Got::bool))
            .or_else(|| self.client.arrays.is_enabled(pname).map(Got::bool))
            .or_else(|| self.st.lighting.get(pname))
            .or_else(|| self.st.point.get(pname))
            .or_else(|| self.st.line.get(pname))
            .or_else(|| self.st.polygon.get(pname))
            .or_else(|| self.st.depth.get(pname))
            .or_else(|| self.st.stencil.get(pname))
            .or_else(|| self.st.color.get(pname))
            .or_else(|| self.st.fog.get(pname))
            .or_else(|| self.st.scissor.get(pname))
            .or_else(|| self.client.pixel.get(pname));
        if got.is_none() {
            self.record(ErrorCode::InvalidEnum);
        }
        got
    }

    fn get_own(&self, pname: u32) -> Option<Got> {
        let m = &self.mats;
        let unit = self.st.active_texture;
        let mat = |x: &glam::Mat4| Got::floats(&x.to_cols_array());
        let tmat = |x: &glam::Mat4| Got::floats(&x.transpose().to_cols_array());
        let c = &self.st.current;
        let a = &self.client.arrays;
        let array = |d: &ArrayDesc, what: u32| -> Got {
            match what {
                0 => Got::int(d.size as i64),
                1 => Got::enum_(d.ty.to_gl()),
                _ => Got::int(d.stride as i64),
            }
        };
        let v = &self.st.viewport;
        let fbc = self.fb.config();
        Some(match pname {
            gl::MATRIX_MODE => Got::enum_(match self.st.transform.matrix_mode {
                MatrixMode::ModelView => gl::MODELVIEW,
                MatrixMode::Projection => gl::PROJECTION,
                MatrixMode::Texture => gl::TEXTURE,
            }),
            gl::MODELVIEW_MATRIX => mat(m.modelview.top()),
            gl::PROJECTION_MATRIX => mat(m.projection.top()),
            gl::TEXTURE_MATRIX => mat(m.texture[unit].top()),
            gl::TRANSPOSE_MODELVIEW_MATRIX => tmat(m.modelview.top()),
            gl::TRANSPOSE_PROJECTION_MATRIX => tmat(m.projection.top()),
            gl::TRANSPOSE_TEXTURE_MATRIX => tmat(m.texture[unit].top()),
            gl::MODELVIEW_STACK_DEPTH => Got::int(m.modelview.depth() as i64),
            gl::PROJECTION_STACK_DEPTH => Got::int(m.projection.depth() as i64),
            gl::TEXTURE_STACK_DEPTH => Got::int(m.texture[unit].depth() as i64),
            gl::MAX_MODELVIEW_STACK_DEPTH => Got::int(m.modelview.max as i64),
            gl::MAX_PROJECTION_STACK_DEPTH => Got::int(m.projection.max as i64),
            gl::MAX_TEXTURE_STACK_DEPTH => Got::int(m.texture[unit].max as i64),
            gl::VIEWPORT => Got::ints(&[v.x as i64, v.y as i64, v.w as i64, v.h as i64]),
            gl::DEPTH_RANGE => Got { kind: crate::state::get::Kind::Color, ..Got::floats(&[v.near as f32, v.far as f32]) },
            gl::MAX_VIEWPORT_DIMS => Got::ints(&[crate::api::misc::MAX_VIEWPORT as i64; 2]),
            gl::CURRENT_COLOR => Got::color(&c.color),
            gl::CURRENT_NORMAL => Got::color(&c.normal),
            gl::CURRENT_TEXTURE_COORDS => Got::floats(&c.tex[unit]),
            gl::EDGE_FLAG => Got::bool(c.edge_flag),
            gl::CURRENT_SECONDARY_COLOR => Got::color(&c.secondary),
            gl::CURRENT_FOG_COORD => Got::float(c.fog_coord),
            gl::CURRENT_INDEX => Got::float(c.index),
            gl::INDEX_ARRAY_TYPE => array(&a.index, 1),
            gl::INDEX_ARRAY_STRIDE => array(&a.index, 2),
            gl::INDEX_ARRAY_BUFFER_BINDING => Got::int(a.index.buffer as i64),
            gl::INDEX_BITS => Got::int(0),
            gl::CURRENT_RASTER_POSITION => Got::floats(&c.raster.window),
            gl::CURRENT_RASTER_POSITION_VALID => Got::bool(c.raster.valid),
            gl::CURRENT_RASTER_COLOR => Got::color(&c.raster.color),
            gl::CURRENT_RASTER_SECONDARY_COLOR => Got::color(&c.raster.secondary),
            gl::CURRENT_RASTER_DISTANCE => Got::float(c.raster.distance),
            gl::CURRENT_RASTER_TEXTURE_COORDS => Got::floats(&c.raster.tex[unit]),
            gl::VERTEX_ARRAY_SIZE => array(&a.vertex, 0),
            gl::VERTEX_ARRAY_TYPE => array(&a.vertex, 1),
            gl::VERTEX_ARRAY_STRIDE => array(&a.vertex, 2),
            gl::NORMAL_ARRAY_TYPE => array(&a.normal, 1),
            gl::NORMAL_ARRAY_STRIDE => array(&a.normal, 2),
            gl::COLOR_ARRAY_SIZE => array(&a.color, 0),
            gl::COLOR_ARRAY_TYPE => array(&a.color, 1),
            gl::COLOR_ARRAY_STRIDE => array(&a.color, 2),
            gl::TEXTURE_COORD_ARRAY_SIZE => array(&a.tex[a.client_active_texture], 0),
            gl::TEXTURE_COORD_ARRAY_TYPE => array(&a.tex[a.client_active_texture], 1),
            gl::TEXTURE_COORD_ARRAY_STRIDE => array(&a.tex[a.client_active_texture], 2),
            gl::EDGE_FLAG_ARRAY_STRIDE => array(&a.edge, 2),
            gl::VERTEX_ARRAY_BUFFER_BINDING => Got::int(a.vertex.buffer as i64),
            gl::NORMAL_ARRAY_BUFFER_BINDING => Got::int(a.normal.buffer as i64),
            gl::COLOR_ARRAY_BUFFER_BINDING => Got::int(a.color.buffer as i64),
            gl::TEXTURE_COORD_ARRAY_BUFFER_BINDING => Got::int(a.tex[a.client_active_texture].buffer as i64),
            gl::EDGE_FLAG_ARRAY_BUFFER_BINDING => Got::int(a.edge.buffer as i64),
            gl::ARRAY_BUFFER_BINDING => Got::int(a.array_buffer as i64),
            gl::ELEMENT_ARRAY_BUFFER_BINDING => Got::int(a.element_buffer as i64),
            gl::PIXEL_PACK_BUFFER_BINDING => Got::int(self.client.pixel.pack_buffer as i64),
            gl::PIXEL_UNPACK_BUFFER_BINDING => Got::int(self.client.pixel.unpack_buffer as i64),
            gl::SECONDARY_COLOR_ARRAY_SIZE => array(&a.secondary, 0),
            gl::SECONDARY_COLOR_ARRAY_TYPE => array(&a.secondary, 1),
            gl::SECONDARY_COLOR_ARRAY_STRIDE => array(&a.secondary, 2),
            gl::FOG_COORD_ARRAY_TYPE => array(&a.fog, 1),
            gl::FOG_COORD_ARRAY_STRIDE => array(&a.fog, 2),
            gl::SECONDARY_COLOR_ARRAY_BUFFER_BINDING => Got::int(a.secondary.buffer as i64),
            gl::FOG_COORD_ARRAY_BUFFER_BINDING => Got::int(a.fog.buffer as i64),
            gl::CLIENT_ACTIVE_TEXTURE => Got::enum_(gl::TEXTURE0 + a.client_active_texture as u32),
            gl::ACTIVE_TEXTURE => Got::enum_(gl::TEXTURE0 + unit as u32),
            gl::MAX_TEXTURE_UNITS | gl::MAX_TEXTURE_COORDS | gl::MAX_TEXTURE_IMAGE_UNITS => {
                Got::int(MAX_TEXTURE_UNITS as i64)
            }
            gl::MAX_TEXTURE_LOD_BIAS => Got::float(crate::state::texenv::MAX_TEXTURE_LOD_BIAS),
            gl::LIST_BASE => Got::int(self.st.list_base as i64),
            gl::LIST_INDEX => Got::int(self.lists.index() as i64),
            gl::LIST_MODE => Got::enum_(self.lists.mode()),
            gl::MAX_LIST_NESTING => Got::int(crate::vertex::lists::MAX_LIST_NESTING as i64),
            gl::ATTRIB_STACK_DEPTH => Got::int(self.attrib_stack.len() as i64),
            gl::CLIENT_ATTRIB_STACK_DEPTH => Got::int(self.client_attrib_stack.len() as i64),
            gl::MAX_ATTRIB_STACK_DEPTH | gl::MAX_CLIENT_ATTRIB_STACK_DEPTH => Got::int(MAX_ATTRIB_STACK_DEPTH as i64),
            gl::MAX_CLIP_PLANES => Got::int(MAX_CLIP_PLANES as i64),
            gl::MAX_DRAW_BUFFERS => Got::int(crate::api::draw_buffers::MAX_DRAW_BUFFERS as i64),
            gl::RGBA_MODE => Got::bool(true),
            gl::INDEX_MODE | gl::DOUBLEBUFFER | gl::STEREO => Got::bool(false),
            // Of the colour format (RGB 8/8/8/0, 565 5/6/5/0, 16-bit, float), as Mesa reports.
            gl::RED_BITS | gl::GREEN_BITS | gl::BLUE_BITS | gl::ALPHA_BITS => self.fb.get(pname)?,
            gl::DEPTH_BITS => Got::int(fbc.depth_bits as i64),
            gl::STENCIL_BITS => Got::int(fbc.stencil_bits as i64),
            gl::ACCUM_RED_BITS | gl::ACCUM_GREEN_BITS | gl::ACCUM_BLUE_BITS | gl::ACCUM_ALPHA_BITS => {
                Got::int(if fbc.accum_bits > 0 { self.config.accum_mode.channel_bits() as i64 } else { 0 })
            }
            gl::ACCUM_CLEAR_VALUE => Got::color(&self.st.accum_clear),
            gl::AUX_BUFFERS => Got::int(0),
            // Of the draw framebuffer (the window has none; ARB_framebuffer_object §6.1.3).
            gl::SAMPLE_BUFFERS => Got::int((self.draw_samples() > 0) as i64),
            gl::SAMPLES => Got::int(self.draw_samples() as i64),
            gl::SUBPIXEL_BITS => Got::int(8),
            gl::RENDER_MODE => Got::enum_(match self.select.mode {
                crate::select::RenderMode::Render => gl::RENDER,
                crate::select::RenderMode::Select => gl::SELECT,
                crate::select::RenderMode::Feedback => gl::FEEDBACK,
            }),
            gl::NAME_STACK_DEPTH => Got::int(self.select.names.len() as i64),
            gl::MAX_NAME_STACK_DEPTH => Got::int(crate::select::MAX_NAME_STACK_DEPTH as i64),
            gl::SELECTION_BUFFER_SIZE => Got::int(self.select.buffer.map_or(0, |(_, n)| n as i64)),
            gl::PERSPECTIVE_CORRECTION_HINT => Got::enum_(self.st.hint.perspective_correction),
            gl::POINT_SMOOTH_HINT => Got::enum_(self.st.hint.point_smooth),
            gl::LINE_SMOOTH_HINT => Got::enum_(self.st.hint.line_smooth),
            gl::POLYGON_SMOOTH_HINT => Got::enum_(self.st.hint.polygon_smooth),
            gl::FOG_HINT => Got::enum_(self.st.hint.fog),
            gl::GENERATE_MIPMAP_HINT => Got::enum_(self.st.hint.generate_mipmap),
            gl::TEXTURE_BINDING_1D => Got::int(self.st.texunits[unit].bound[crate::texture::Target::T1D.index()] as i64),
            gl::TEXTURE_BINDING_2D => Got::int(self.st.texunits[unit].bound[crate::texture::Target::T2D.index()] as i64),
            gl::TEXTURE_BINDING_CUBE_MAP => Got::int(self.st.texunits[unit].bound[crate::texture::Target::Cube.index()] as i64),
            gl::MAX_TEXTURE_SIZE | gl::MAX_CUBE_MAP_TEXTURE_SIZE => Got::int(crate::texture::object::MAX_TEXTURE_SIZE as i64),
            // glDrawRangeElements' recommended maxima (§2.8; implementation-dependent): advice only, any
            // count works; Mesa 22.3's value, probed.
            gl::MAX_ELEMENTS_VERTICES | gl::MAX_ELEMENTS_INDICES => Got::int(3000),
            _ => return None,
        })
    }

    /// glGetClipPlane: the plane in eye coordinates.
    pub fn get_clip_plane(&mut self, plane: u32) -> Option<[f64; 4]> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let i = plane.wrapping_sub(gl::CLIP_PLANE0) as usize;
        match self.st.transform.clip_planes.get(i) {
            Some(p) => Some(*p),
            None => {
                self.record(ErrorCode::InvalidEnum);
                None
            }
        }
    }
}
