//! GL_POINT_BIT, GL_LINE_BIT, GL_POLYGON_BIT (§3.3–3.5, Tables 6.11–6.13), and the
//! rasterization limits glGet reports (Mesa llvmpipe's: sizes and widths 1..255, step 0.1).

use super::Got;
use crate::gl_enums as gl;

/// Largest point size and line width (ALIASED_*_RANGE, *_SIZE_RANGE, *_WIDTH_RANGE).
pub const MAX_POINT_SIZE: f32 = crate::raster::point::MAX_SIZE;
pub const MAX_LINE_WIDTH: f32 = crate::raster::line::MAX_WIDTH;
pub const SIZE_GRANULARITY: f32 = 0.1;
/// Sub-pixel bits of the rasterizer (GL_SUBPIXEL_BITS).
pub const SUBPIXEL_BITS: i64 = crate::raster::edge::ORDER as i64;

/// GL_POINT_BIT (Table 6.12), with the point parameters of glPointParameter (§3.4).
#[derive(Clone, Debug)]
pub struct PointState {
    /// glPointSize as given (clamped to the supported range when drawing).
    pub size: f32,
    /// POINT_SIZE_MIN, POINT_SIZE_MAX: the derived size is clamped to them.
    pub min: f32,
    pub max: f32,
    /// POINT_FADE_THRESHOLD_SIZE: stored and queried; the fade applies only with
    /// multisampling (§3.4), which OSMesa buffers do not have (SAMPLE_BUFFERS = 0).
    pub fade_threshold: f32,
    /// POINT_DISTANCE_ATTENUATION (a, b, c).
    pub atten: [f32; 3],
    /// COORD_REPLACE of each texture unit (glTexEnv(POINT_SPRITE, …), point group, §3.4.1).
    pub coord_replace: [bool; super::MAX_TEXTURE_UNITS],
    /// POINT_SPRITE_COORD_ORIGIN is UPPER_LEFT (the default) rather than LOWER_LEFT.
    pub sprite_upper_left: bool,
}

impl Default for PointState {
    fn default() -> Self {
        PointState {
            size: 1.0,
            min: 0.0,
            max: MAX_POINT_SIZE,
            fade_threshold: 1.0,
            atten: [1.0, 0.0, 0.0],
            coord_replace: [false; super::MAX_TEXTURE_UNITS],
            sprite_upper_left: true,
        }
    }
}

impl PointState {
    /// Whether the size depends on the eye distance (the attenuation is not (1, 0, 0)).
    pub fn attenuated(&self) -> bool {
        self.atten != [1.0, 0.0, 0.0]
    }

    /// The size a point at eye distance `d` is drawn with (§3.4): size · √(1 / (a + b·d +
    /// c·d²)) clamped to [POINT_SIZE_MIN, POINT_SIZE_MAX], then to the supported range.
    pub fn derived_size(&self, d: f32) -> f32 {
        let [a, b, c] = self.atten;
        self.finish(self.size * (1.0 / (a + b * d + c * d * d)).sqrt())
    }

    /// The size points are drawn with when [`PointState::attenuated`] is false.
    pub fn draw_size(&self) -> f32 {
        self.finish(self.size)
    }

    /// Clamp a size to [min, max] and then to [1, MAX_POINT_SIZE]; NaN (a negative
    /// attenuation) gives the minimum.
    fn finish(&self, s: f32) -> f32 {
        let s = s.max(self.min).min(self.max);
        if s.is_nan() {
            1.0
        } else {
            s.clamp(1.0, MAX_POINT_SIZE)
        }
    }

    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::POINT_SIZE => Got::float(self.size),
            gl::POINT_SIZE_RANGE | gl::ALIASED_POINT_SIZE_RANGE => Got::floats(&[1.0, MAX_POINT_SIZE]),
            gl::POINT_SIZE_GRANULARITY => Got::float(SIZE_GRANULARITY),
            gl::POINT_SIZE_MIN => Got::float(self.min),
            gl::POINT_SIZE_MAX => Got::float(self.max),
            gl::POINT_FADE_THRESHOLD_SIZE => Got::float(self.fade_threshold),
            gl::POINT_DISTANCE_ATTENUATION => Got::floats(&self.atten),
            gl::POINT_SPRITE_COORD_ORIGIN => Got::enum_(if self.sprite_upper_left { gl::UPPER_LEFT } else { gl::LOWER_LEFT }),
            _ => return None,
        })
    }
}

/// GL_LINE_BIT.
#[derive(Clone, Debug)]
pub struct LineState {
    /// glLineWidth as given (clamped to the supported range when drawing).
    pub width: f32,
    /// glLineStipple pattern and repeat factor (§3.4.2; `raster/stipple.rs`).
    pub stipple_pattern: u16,
    pub stipple_factor: i32,
}

impl Default for LineState {
    fn default() -> Self {
        LineState { width: 1.0, stipple_pattern: 0xFFFF, stipple_factor: 1 }
    }
}

impl LineState {
    /// The width lines are drawn with.
    pub fn draw_width(&self) -> f32 {
        if self.width.is_nan() {
            1.0
        } else {
            self.width.clamp(1.0, MAX_LINE_WIDTH)
        }
    }

    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::LINE_WIDTH => Got::float(self.width),
            gl::LINE_WIDTH_RANGE | gl::ALIASED_LINE_WIDTH_RANGE => Got::floats(&[1.0, MAX_LINE_WIDTH]),
            gl::LINE_WIDTH_GRANULARITY => Got::float(SIZE_GRANULARITY),
            gl::LINE_STIPPLE_PATTERN => Got::int(self.stipple_pattern as i64),
            gl::LINE_STIPPLE_REPEAT => Got::int(self.stipple_factor as i64),
            _ => return None,
        })
    }
}

/// glCullFace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CullFaceMode {
    Front,
    Back,
    FrontAndBack,
}

impl CullFaceMode {
    pub fn from_gl(m: u32) -> Option<CullFaceMode> {
        Some(match m {
            gl::FRONT => CullFaceMode::Front,
            gl::BACK => CullFaceMode::Back,
            gl::FRONT_AND_BACK => CullFaceMode::FrontAndBack,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            CullFaceMode::Front => gl::FRONT,
            CullFaceMode::Back => gl::BACK,
            CullFaceMode::FrontAndBack => gl::FRONT_AND_BACK,
        }
    }
    /// Whether a polygon of this facing is culled.
    pub fn culls(self, front_facing: bool) -> bool {
        match self {
            CullFaceMode::Front => front_facing,
            CullFaceMode::Back => !front_facing,
            CullFaceMode::FrontAndBack => true,
        }
    }
}

/// glFrontFace.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FrontFace {
    Ccw,
    Cw,
}

impl FrontFace {
    pub fn from_gl(m: u32) -> Option<FrontFace> {
        Some(match m {
            gl::CCW => FrontFace::Ccw,
            gl::CW => FrontFace::Cw,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            FrontFace::Ccw => gl::CCW,
            FrontFace::Cw => gl::CW,
        }
    }
    /// Whether a polygon of signed window area `area` (> 0 counter-clockwise, as
    /// `raster::triangle::snapped_area` gives it) is front facing (§2.14.1: a ≤ 0 is back
    /// facing under CCW).
    pub fn is_front(self, area: f64) -> bool {
        match self {
            FrontFace::Ccw => area > 0.0,
            FrontFace::Cw => area < 0.0,
        }
    }
}

/// glPolygonMode: how a polygon face is rasterized.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PolygonFill {
    Point,
    Line,
    Fill,
}

impl PolygonFill {
    pub fn from_gl(m: u32) -> Option<PolygonFill> {
        Some(match m {
            gl::POINT => PolygonFill::Point,
            gl::LINE => PolygonFill::Line,
            gl::FILL => PolygonFill::Fill,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            PolygonFill::Point => gl::POINT,
            PolygonFill::Line => gl::LINE,
            PolygonFill::Fill => gl::FILL,
        }
    }
}

/// GL_POLYGON_BIT (the enables CULL_FACE and POLYGON_OFFSET_* are in `Enables`).
#[derive(Clone, Debug)]
pub struct PolygonState {
    pub cull_face_mode: CullFaceMode,
    pub front_face: FrontFace,
    pub front_mode: PolygonFill,
    pub back_mode: PolygonFill,
    pub offset_factor: f32,
    pub offset_units: f32,
}

impl Default for PolygonState {
    fn default() -> Self {
        PolygonState {
            cull_face_mode: CullFaceMode::Back,
            front_face: FrontFace::Ccw,
            front_mode: PolygonFill::Fill,
            back_mode: PolygonFill::Fill,
            offset_factor: 0.0,
            offset_units: 0.0,
        }
    }
}

impl PolygonState {
    /// The polygon mode of a face.
    pub fn mode(&self, front_facing: bool) -> PolygonFill {
        if front_facing {
            self.front_mode
        } else {
            self.back_mode
        }
    }

    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::CULL_FACE_MODE => Got::enum_(self.cull_face_mode.to_gl()),
            gl::FRONT_FACE => Got::enum_(self.front_face.to_gl()),
            gl::POLYGON_MODE => {
                Got::ints(&[self.front_mode.to_gl() as i64, self.back_mode.to_gl() as i64])
            }
            gl::POLYGON_OFFSET_FACTOR => Got::float(self.offset_factor),
            gl::POLYGON_OFFSET_UNITS => Got::float(self.offset_units),
            gl::SUBPIXEL_BITS => Got::int(SUBPIXEL_BITS),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_values_and_queries() {
        let p = PolygonState::default();
        assert_eq!(p.get(gl::CULL_FACE_MODE).unwrap().values(), &[gl::BACK as f64]);
        assert_eq!(p.get(gl::FRONT_FACE).unwrap().values(), &[gl::CCW as f64]);
        assert_eq!(p.get(gl::POLYGON_MODE).unwrap().values(), &[gl::FILL as f64, gl::FILL as f64]);
        assert_eq!(p.get(gl::POLYGON_OFFSET_UNITS).unwrap().values(), &[0.0]);
        let l = LineState::default();
        assert_eq!(l.get(gl::LINE_WIDTH).unwrap().values(), &[1.0]);
        assert_eq!(l.get(gl::ALIASED_LINE_WIDTH_RANGE).unwrap().values(), &[1.0, 255.0]);
        assert_eq!(l.get(gl::LINE_STIPPLE_PATTERN).unwrap().values(), &[65535.0]);
        let s = PointState::default();
        assert_eq!(s.get(gl::POINT_SIZE).unwrap().values(), &[1.0]);
        assert_eq!(s.get(gl::POINT_SIZE_RANGE).unwrap().values(), &[1.0, 255.0]);
        assert!((s.get(gl::POINT_SIZE_GRANULARITY).unwrap().values()[0] - 0.1).abs() < 1e-7);
        assert!(s.get(gl::LINE_WIDTH).is_none());
    }

    #[test]
    fn facing_and_culling() {
        assert!(FrontFace::Ccw.is_front(2.0));
        assert!(!FrontFace::Ccw.is_front(-2.0));
        assert!(FrontFace::Cw.is_front(-2.0));
        assert!(CullFaceMode::Back.culls(false));
        assert!(!CullFaceMode::Back.culls(true));
        assert!(CullFaceMode::FrontAndBack.culls(true));
    }

    #[test]
    fn draw_sizes_are_clamped() {
        assert_eq!(PointState { size: 1000.0, ..Default::default() }.draw_size(), 255.0);
        assert_eq!(PointState { size: 0.3, ..Default::default() }.draw_size(), 1.0);
    }

    /// §3.4: size · √(1 / (a + b·d + c·d²)), clamped to [min, max] and the supported range.
    #[test]
    fn derived_point_sizes() {
        let p = PointState { size: 8.0, atten: [0.0, 0.0, 1.0 / 16.0], ..Default::default() };
        assert!(p.attenuated() && !PointState::default().attenuated());
        assert_eq!(p.derived_size(4.0), 8.0);
        assert_eq!(p.derived_size(8.0), 4.0);
        assert_eq!(p.derived_size(0.0), 255.0, "1/0: the largest size");
        let q = PointState { min: 5.0, max: 6.0, ..p.clone() };
        assert_eq!((q.derived_size(4.0), q.derived_size(8.0)), (6.0, 5.0));
        let n = PointState { atten: [-1.0, 0.0, 0.0], ..p };
        assert_eq!(n.derived_size(3.0), 1.0, "negative attenuation: NaN, drawn at the minimum");
        assert_eq!(LineState { width: f32::NAN, ..Default::default() }.draw_width(), 1.0);
    }
}
