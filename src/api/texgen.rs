//! glTexGen and glGetTexGen (§2.11.4), on the active texture unit.
//!
//! - `coord` not S/T/R/Q, an unknown pname or mode → INVALID_ENUM; SPHERE_MAP on R or Q and
//!   REFLECTION_MAP / NORMAL_MAP on Q → INVALID_ENUM.
//! - The scalar forms take TEXTURE_GEN_MODE only (spec and man page); OBJECT_PLANE /
//!   EYE_PLANE there → INVALID_ENUM. Mesa instead accepts them as the plane (v, 0, 0, 0).
//! - A mode given as a float is truncated to an integer enum (as Mesa: 9218.5 is SPHERE_MAP).
//! - EYE_PLANE stores p · M⁻¹ with M the modelview current when the command executes (so
//!   a display list replays it under the modelview of the call). Float32 as Mesa:
//!   p'ⱼ = p₀ m⁻¹₀ⱼ + p₁ m⁻¹₁ⱼ + p₂ m⁻¹₂ⱼ + p₃ m⁻¹₃ⱼ summed left to right; a singular M uses
//!   the identity (Mesa's matrix code does). glTexGend converts to float first.
//! - glGetTexGeniv rounds planes to the nearest integer (§6.1.2); Mesa truncates.

use crate::command::P4;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::texgen::{coord_index, TexGenMode};
use crate::state::Got;
use glam::Mat4;
use crate::state::dirty::Dirty;

/// An enum parameter given through a P4: integers as is, floats truncated (as Mesa).
pub(crate) fn enum_param(p: &P4) -> u32 {
    match *p {
        P4::I(i) => i[0] as u32,
        P4::F(f) => f[0] as i32 as u32,
    }
}

/// p · M⁻¹ for a row vector p (the eye plane glTexGen stores).
pub fn eye_plane(p: [f32; 4], modelview: &Mat4) -> [f32; 4] {
    let inv = crate::matrix::inverse(modelview).unwrap_or(Mat4::IDENTITY);
    let c = inv.to_cols_array_2d();
    c.map(|col| p[0] * col[0] + p[1] * col[1] + p[2] * col[2] + p[3] * col[3])
}

impl Context {
    /// glTexGen{i,f,d}{,v}: `vector` for the …v forms.
    pub(crate) fn tex_gen(&mut self, coord: u32, pname: u32, p: P4, vector: bool) -> GlResult {
        let i = coord_index(coord).ok_or(ErrorCode::InvalidEnum)?;
        let unit = self.st.active_texture;
        let mv = *self.mats.modelview.top();
        let c = &mut self.st.texunits[unit].gen.coords[i];
        match pname {
            gl::TEXTURE_GEN_MODE => {
                let mode = TexGenMode::from_gl(enum_param(&p)).ok_or(ErrorCode::InvalidEnum)?;
                if !mode.allowed_for(i) {
                    return Err(ErrorCode::InvalidEnum);
                }
                c.mode = mode;
            }
            gl::OBJECT_PLANE if vector => c.object_plane = p.floats(),
            gl::EYE_PLANE if vector => c.eye_plane = eye_plane(p.floats(), &mv),
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    /// glGetTexGen{i,f,d}v: `None` (with the error recorded) for a bad coord or pname, or
    /// between Begin and End.
    pub fn get_tex_gen(&mut self, coord: u32, pname: u32) -> Option<Got> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let unit = self.st.active_texture;
        let g = coord_index(coord).and_then(|i| self.st.texunits[unit].gen.get(i, pname));
        if g.is_none() {
            self.record(ErrorCode::InvalidEnum);
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::command::Cmd;
    use crate::context::ContextConfig;

    fn ctx() -> Context {
        Context::new(ContextConfig::default(), 4, 4)
    }

    fn tg(coord: u32, pname: u32, p: P4, vector: bool) -> Cmd {
        Cmd::TexGen { coord, pname, p, vector }
    }

    #[test]
    fn eye_plane_is_p_times_inverse_modelview() {
        // Mesa: (1,1,1,1) under translate(1,2,3)·scale(2,-1,1) is stored as 0.5 -1 1 -0.5.
        let m = Mat4::from_translation(glam::Vec3::new(1.0, 2.0, 3.0))
            * Mat4::from_scale(glam::Vec3::new(2.0, -1.0, 1.0));
        assert_eq!(eye_plane([1.0; 4], &m), [0.5, -1.0, 1.0, -0.5]);
        let singular = Mat4::from_scale(glam::Vec3::new(1.0, 0.0, 1.0));
        assert_eq!(eye_plane([1.0, 2.0, 3.0, 4.0], &singular), [1.0, 2.0, 3.0, 4.0]);
    }

    #[test]
    fn modes_planes_and_units() {
        let mut c = ctx();
        c.submit(Cmd::ActiveTexture(gl::TEXTURE2));
        c.submit(tg(gl::T, gl::TEXTURE_GEN_MODE, P4::F([gl::SPHERE_MAP as f32 + 0.5, 0.0, 0.0, 0.0]), false));
        c.submit(tg(gl::Q, gl::OBJECT_PLANE, P4::I([1, 2, 3, 4]), true));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        let g = c.get_tex_gen(gl::T, gl::TEXTURE_GEN_MODE).unwrap();
        assert_eq!(g.values(), &[gl::SPHERE_MAP as f64]);
        assert_eq!(c.get_tex_gen(gl::Q, gl::OBJECT_PLANE).unwrap().values(), &[1.0, 2.0, 3.0, 4.0]);
        c.submit(Cmd::ActiveTexture(gl::TEXTURE0));
        let g = c.get_tex_gen(gl::T, gl::TEXTURE_GEN_MODE).unwrap();
        assert_eq!(g.values(), &[gl::EYE_LINEAR as f64], "other units untouched");
    }
}
