//! GL_HINT_BIT (§5.6). Hints are recorded and returned; they never change the picture.

use crate::gl_enums as gl;

#[derive(Clone, Debug)]
pub struct HintState {
    pub perspective_correction: u32,
    pub point_smooth: u32,
    pub line_smooth: u32,
    pub polygon_smooth: u32,
    pub fog: u32,
    pub generate_mipmap: u32,
}

impl Default for HintState {
    fn default() -> Self {
        HintState {
            perspective_correction: gl::DONT_CARE,
            point_smooth: gl::DONT_CARE,
            line_smooth: gl::DONT_CARE,
            polygon_smooth: gl::DONT_CARE,
            fog: gl::DONT_CARE,
            generate_mipmap: gl::DONT_CARE,
        }
    }
}

impl HintState {
    pub fn slot(&mut self, target: u32) -> Option<&mut u32> {
        Some(match target {
            gl::PERSPECTIVE_CORRECTION_HINT => &mut self.perspective_correction,
            gl::POINT_SMOOTH_HINT => &mut self.point_smooth,
            gl::LINE_SMOOTH_HINT => &mut self.line_smooth,
            gl::POLYGON_SMOOTH_HINT => &mut self.polygon_smooth,
            gl::FOG_HINT => &mut self.fog,
            gl::GENERATE_MIPMAP_HINT => &mut self.generate_mipmap,
            _ => return None,
        })
    }
}
