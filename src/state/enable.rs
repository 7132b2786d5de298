//! The GL_ENABLE_BIT group: every capability glEnable/glDisable/glIsEnabled know.
//!
//! Capabilities of features glemu does not render (polygon stipple, smoothing,
//! evaluator maps, …) are not listed: glEnable of them records
//! GL_INVALID_ENUM instead of drawing a silently wrong picture.

use crate::gl_enums as gl;

pub const MAX_LIGHTS: usize = 8;
pub const MAX_CLIP_PLANES: usize = 6;
pub const MAX_TEXTURE_UNITS: usize = 4;

/// Per texture unit enables (§3.8.16, §2.11.4).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct TexUnitEnables {
    pub tex_1d: bool,
    pub tex_2d: bool,
    pub tex_cube: bool,
    /// TEXTURE_GEN_S, _T, _R, _Q.
    pub gen: [bool; 4],
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Enables {
    pub alpha_test: bool,
    pub auto_normal: bool,
    pub blend: bool,
    pub clip_plane: [bool; MAX_CLIP_PLANES],
    /// COLOR_LOGIC_OP (§4.1.10).
    pub color_logic_op: bool,
    /// INDEX_LOGIC_OP (= LOGIC_OP): colour-index logic; kept for glIsEnabled and the
    /// attribute stack, no effect in an RGBA context.
    pub index_logic_op: bool,
    pub color_material: bool,
    /// GL_COLOR_SUM (§3.9): add the secondary colour when lighting is off.
    pub color_sum: bool,
    pub cull_face: bool,
    pub depth_test: bool,
    /// LINE_STIPPLE (§3.4.2).
    pub line_stipple: bool,
    pub dither: bool,
    pub fog: bool,
    pub light: [bool; MAX_LIGHTS],
    pub lighting: bool,
    pub normalize: bool,
    pub rescale_normal: bool,
    pub polygon_offset_fill: bool,
    pub polygon_offset_line: bool,
    pub polygon_offset_point: bool,
    pub scissor_test: bool,
    pub stencil_test: bool,
    pub multisample: bool,
    pub sample_alpha_to_coverage: bool,
    pub sample_alpha_to_one: bool,
    pub sample_coverage: bool,
    pub vertex_program_point_size: bool,
    pub texture_cube_map_seamless: bool,
    /// GL_POINT_SPRITE (§3.4.1; attribute group point/enable).
    pub point_sprite: bool,
    pub tex: [TexUnitEnables; MAX_TEXTURE_UNITS],
}

impl Default for Enables {
    fn default() -> Self {
        Enables {
            alpha_test: false,
            auto_normal: false,
            blend: false,
            clip_plane: [false; MAX_CLIP_PLANES],
            color_logic_op: false,
            index_logic_op: false,
            color_material: false,
            color_sum: false,
            cull_face: false,
            depth_test: false,
            line_stipple: false,
            dither: true,
            fog: false,
            light: [false; MAX_LIGHTS],
            lighting: false,
            normalize: false,
            rescale_normal: false,
            polygon_offset_fill: false,
            polygon_offset_line: false,
            polygon_offset_point: false,
            scissor_test: false,
            stencil_test: false,
            multisample: true,
            sample_alpha_to_coverage: false,
            sample_alpha_to_one: false,
            sample_coverage: false,
            vertex_program_point_size: false,
            texture_cube_map_seamless: false,
            point_sprite: false,
            tex: [TexUnitEnables::default(); MAX_TEXTURE_UNITS],
        }
    }
}

impl Enables {
    /// The flag behind capability `cap`; `unit` is the active texture unit.
    /// `None` for a capability glemu does not know (→ GL_INVALID_ENUM).
    pub fn flag_mut(&mut self, cap: u32, unit: usize) -> Option<&mut bool> {
        let t = &mut self.tex[unit.min(MAX_TEXTURE_UNITS - 1)];
        Some(match cap {
            gl::ALPHA_TEST => &mut self.alpha_test,
            gl::AUTO_NORMAL => &mut self.auto_normal,
            gl::BLEND => &mut self.blend,
            c if (gl::CLIP_PLANE0..gl::CLIP_PLANE0 + MAX_CLIP_PLANES as u32).contains(&c) => {
                &mut self.clip_plane[(c - gl::CLIP_PLANE0) as usize]
            }
            gl::COLOR_LOGIC_OP => &mut self.color_logic_op,
            gl::INDEX_LOGIC_OP => &mut self.index_logic_op,
            gl::COLOR_MATERIAL => &mut self.color_material,
            gl::COLOR_SUM => &mut self.color_sum,
            gl::CULL_FACE => &mut self.cull_face,
            gl::DEPTH_TEST => &mut self.depth_test,
            gl::LINE_STIPPLE => &mut self.line_stipple,
            gl::DITHER => &mut self.dither,
            gl::FOG => &mut self.fog,
            c if (gl::LIGHT0..gl::LIGHT0 + MAX_LIGHTS as u32).contains(&c) => {
                &mut self.light[(c - gl::LIGHT0) as usize]
            }
            gl::LIGHTING => &mut self.lighting,
            gl::NORMALIZE => &mut self.normalize,
            gl::RESCALE_NORMAL => &mut self.rescale_normal,
            gl::POLYGON_OFFSET_FILL => &mut self.polygon_offset_fill,
            gl::POLYGON_OFFSET_LINE => &mut self.polygon_offset_line,
            gl::POLYGON_OFFSET_POINT => &mut self.polygon_offset_point,
            gl::SCISSOR_TEST => &mut self.scissor_test,
            gl::STENCIL_TEST => &mut self.stencil_test,
            gl::MULTISAMPLE => &mut self.multisample,
            gl::SAMPLE_ALPHA_TO_COVERAGE => &mut self.sample_alpha_to_coverage,
            gl::SAMPLE_ALPHA_TO_ONE => &mut self.sample_alpha_to_one,
            gl::SAMPLE_COVERAGE => &mut self.sample_coverage,
            gl::VERTEX_PROGRAM_POINT_SIZE => &mut self.vertex_program_point_size,
            gl::TEXTURE_CUBE_MAP_SEAMLESS => &mut self.texture_cube_map_seamless,
            gl::POINT_SPRITE => &mut self.point_sprite,
            gl::TEXTURE_1D => &mut t.tex_1d,
            gl::TEXTURE_2D => &mut t.tex_2d,
            gl::TEXTURE_CUBE_MAP => &mut t.tex_cube,
            gl::TEXTURE_GEN_S => &mut t.gen[0],
            gl::TEXTURE_GEN_T => &mut t.gen[1],
            gl::TEXTURE_GEN_R => &mut t.gen[2],
            gl::TEXTURE_GEN_Q => &mut t.gen[3],
            _ => return None,
        })
    }

    /// glIsEnabled: `None` for an unknown capability.
    pub fn get(&self, cap: u32, unit: usize) -> Option<bool> {
        let mut copy = *self;
        copy.flag_mut(cap, unit).map(|f| *f)
    }
}
