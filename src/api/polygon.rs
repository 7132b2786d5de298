//! glCullFace, glFrontFace, glPolygonMode, glPolygonOffset, glLineWidth, glPointSize
//! (§3.3–3.5). Sizes are stored as given; the rasterizer clamps them to what it supports.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::polygon::{CullFaceMode, FrontFace, PolygonFill};
use crate::state::dirty::Dirty;

impl Context {
    /// glCullFace.
    pub(crate) fn cull_face(&mut self, m: u32) -> GlResult {
        let m = CullFaceMode::from_gl(m).ok_or(ErrorCode::InvalidEnum)?;
        self.st.polygon.cull_face_mode = m;
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glFrontFace.
    pub(crate) fn front_face(&mut self, m: u32) -> GlResult {
        let m = FrontFace::from_gl(m).ok_or(ErrorCode::InvalidEnum)?;
        self.st.polygon.front_face = m;
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glPolygonMode.
    pub(crate) fn polygon_mode(&mut self, face: u32, mode: u32) -> GlResult {
        let mode = PolygonFill::from_gl(mode).ok_or(ErrorCode::InvalidEnum)?;
        let (front, back) = match face {
            gl::FRONT => (true, false),
            gl::BACK => (false, true),
            gl::FRONT_AND_BACK => (true, true),
            _ => return Err(ErrorCode::InvalidEnum),
        };
        if front {
            self.st.polygon.front_mode = mode;
        }
        if back {
            self.st.polygon.back_mode = mode;
        }
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glPolygonOffset.
    pub(crate) fn polygon_offset(&mut self, factor: f32, units: f32) -> GlResult {
        self.st.polygon.offset_factor = factor;
        self.st.polygon.offset_units = units;
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glLineWidth: GL_INVALID_VALUE for width ≤ 0.
    pub(crate) fn line_width(&mut self, w: f32) -> GlResult {
        if w <= 0.0 {
            return Err(ErrorCode::InvalidValue);
        }
        self.st.line.width = w;
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glLineStipple: the factor clamped to [1, 256] (§3.4.2).
    pub(crate) fn line_stipple(&mut self, factor: i32, pattern: u16) -> GlResult {
        self.st.line.stipple_factor = factor.clamp(1, 256);
        self.st.line.stipple_pattern = pattern;
        self.touch(Dirty::RASTER);
        Ok(())
    }

    /// glPointSize: GL_INVALID_VALUE for size ≤ 0.
    /// glPointParameter{f,i}[v] (§3.4): POINT_SIZE_MIN, POINT_SIZE_MAX and
    /// POINT_FADE_THRESHOLD_SIZE (negative → INVALID_VALUE), POINT_DISTANCE_ATTENUATION
    /// (three values: the …v forms only, `vector`), POINT_SPRITE_COORD_ORIGIN (LOWER_LEFT or
    /// UPPER_LEFT, else INVALID_VALUE as Mesa; GL 2.0 §3.4).
    pub(crate) fn point_parameter(&mut self, pname: u32, p: crate::command::P4, vector: bool) -> GlResult {
        let v = p.floats();
        let pt = &mut self.st.point;
        match pname {
            gl::POINT_SIZE_MIN | gl::POINT_SIZE_MAX | gl::POINT_FADE_THRESHOLD_SIZE => {
                if v[0].is_nan() || v[0] < 0.0 {
                    return Err(ErrorCode::InvalidValue);
                }
                match pname {
                    gl::POINT_SIZE_MIN => pt.min = v[0],
                    gl::POINT_SIZE_MAX => pt.max = v[0],
                    _ => pt.fade_threshold = v[0],
                }
            }
            gl::POINT_DISTANCE_ATTENUATION if vector => pt.atten = [v[0], v[1], v[2]],
            gl::POINT_SPRITE_COORD_ORIGIN => {
                pt.sprite_upper_left = match crate::api::texgen::enum_param(&p) {
                    gl::UPPER_LEFT => true,
                    gl::LOWER_LEFT => false,
                    _ => return Err(ErrorCode::InvalidValue),
                }
            }
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::RASTER);
        Ok(())
    }

    pub(crate) fn point_size(&mut self, s: f32) -> GlResult {
        if s <= 0.0 {
            return Err(ErrorCode::InvalidValue);
        }
        self.st.point.size = s;
        self.touch(Dirty::RASTER);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::context::{Context, ContextConfig};
    use crate::gl_enums as gl;
    use crate::state::polygon::{CullFaceMode, FrontFace, PolygonFill};
    use crate::Cmd;

    fn ctx() -> Context {
        Context::new(ContextConfig::default(), 4, 4)
    }

    #[test]
    fn errors_and_state() {
        let mut c = ctx();
        c.execute(Cmd::CullFace(gl::LEFT));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.execute(Cmd::CullFace(gl::FRONT_AND_BACK));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!(c.st.polygon.cull_face_mode, CullFaceMode::FrontAndBack);

        c.execute(Cmd::FrontFace(gl::FRONT));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.execute(Cmd::FrontFace(gl::CW));
        assert_eq!(c.st.polygon.front_face, FrontFace::Cw);

        c.execute(Cmd::PolygonMode(gl::FRONT, 0x1234));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.execute(Cmd::PolygonMode(gl::LEFT, gl::LINE));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.execute(Cmd::PolygonMode(gl::FRONT, gl::LINE));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!((c.st.polygon.front_mode, c.st.polygon.back_mode), (PolygonFill::Line, PolygonFill::Fill));

        for bad in [0.0, -1.0] {
            c.execute(Cmd::LineWidth(bad));
            assert_eq!(c.get_error(), gl::INVALID_VALUE);
            c.execute(Cmd::PointSize(bad));
            assert_eq!(c.get_error(), gl::INVALID_VALUE);
        }
        assert_eq!((c.st.line.width, c.st.point.size), (1.0, 1.0));
        c.execute(Cmd::PointSize(1000.0));
        c.execute(Cmd::LineWidth(2.5));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        assert_eq!((c.st.line.width, c.st.point.size), (2.5, 1000.0));

        c.dirty = crate::state::dirty::Dirty::NONE;
        c.execute(Cmd::PolygonOffset(1.0, 2.0));
        assert_eq!(c.dirty, crate::state::dirty::Dirty::RASTER);
        assert_eq!((c.st.polygon.offset_factor, c.st.polygon.offset_units), (1.0, 2.0));
    }
}
