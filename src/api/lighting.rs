//! Lighting commands (§2.14): glMaterial, glLight, glLightModel, glColorMaterial,
//! glShadeModel, and the glGetLight / glGetMaterial queries.

use crate::command::P4;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::state::lighting::{
    ColorControl, ColorMaterialMode, Faces, ShadeModel, MAT_AMBIENT, MAT_DIFFUSE, MAT_EMISSION,
    MAT_SPECULAR,
};
use crate::state::{Got, MAX_LIGHTS};
use glam::{Vec3, Vec4};
use crate::state::dirty::Dirty;

fn light_index(l: u32) -> GlResult<usize> {
    let i = l.wrapping_sub(gl::LIGHT0) as usize;
    if i < MAX_LIGHTS {
        Ok(i)
    } else {
        Err(ErrorCode::InvalidEnum)
    }
}

impl Context {
    /// glMaterial. Allowed between Begin and End; takes effect immediately.
    pub(crate) fn material(&mut self, face: u32, pname: u32, p: P4) -> GlResult {
        let faces = Faces::from_gl(face).ok_or(ErrorCode::InvalidEnum)?;
        let bits = match pname {
            gl::AMBIENT => MAT_AMBIENT,
            gl::DIFFUSE => MAT_DIFFUSE,
            gl::SPECULAR => MAT_SPECULAR,
            gl::EMISSION => MAT_EMISSION,
            gl::AMBIENT_AND_DIFFUSE => MAT_AMBIENT | MAT_DIFFUSE,
            gl::SHININESS => {
                let s = p.floats()[0];
                if !(0.0..=128.0).contains(&s) {
                    return Err(ErrorCode::InvalidValue);
                }
                for side in 0..2 {
                    if faces.has(side) {
                        self.st.lighting.materials[side].shininess = s;
                    }
                }
                self.touch(Dirty::LIGHTING);
                return Ok(());
            }
            // Colour-index lighting is not supported: accepted and ignored.
            gl::COLOR_INDEXES => return Ok(()),
            _ => return Err(ErrorCode::InvalidEnum),
        };
        let c = p.colors();
        for side in 0..2 {
            if faces.has(side) {
                // As Mesa: colours tracked by an enabled COLOR_MATERIAL are not changed.
                let tracked = if self.st.enables.color_material {
                    self.st.lighting.color_material_bits(side)
                } else {
                    0
                };
                self.st.lighting.materials[side].set_colors(bits & !tracked, c);
            }
        }
        self.touch(Dirty::LIGHTING);
        Ok(())
    }

    /// glLight. POSITION is transformed by the current modelview, SPOT_DIRECTION by its
    /// upper 3×3 (§2.14.2).
    pub(crate) fn light(&mut self, l: u32, pname: u32, p: P4) -> GlResult {
        let i = light_index(l)?;
        let mv = *self.mats.modelview.top();
        let f = p.floats();
        let light = &mut self.st.lighting.lights[i];
        match pname {
            gl::AMBIENT => light.ambient = p.colors(),
            gl::DIFFUSE => light.diffuse = p.colors(),
            gl::SPECULAR => light.specular = p.colors(),
            gl::POSITION => light.position = (mv * Vec4::from_array(f)).to_array(),
            gl::SPOT_DIRECTION => {
                light.spot_direction = mv.transform_vector3(Vec3::new(f[0], f[1], f[2])).to_array()
            }
            gl::SPOT_EXPONENT => {
                if !(0.0..=128.0).contains(&f[0]) {
                    return Err(ErrorCode::InvalidValue);
                }
                light.spot_exponent = f[0];
            }
            gl::SPOT_CUTOFF => {
                if !((0.0..=90.0).contains(&f[0]) || f[0] == 180.0) {
                    return Err(ErrorCode::InvalidValue);
                }
                light.spot_cutoff = f[0];
            }
            gl::CONSTANT_ATTENUATION | gl::LINEAR_ATTENUATION | gl::QUADRATIC_ATTENUATION => {
                if !(f[0] >= 0.0) {
                    return Err(ErrorCode::InvalidValue);
                }
                light.attenuation[(pname - gl::CONSTANT_ATTENUATION) as usize] = f[0];
            }
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::LIGHTING);
        Ok(())
    }

    /// glLightModel.
    pub(crate) fn light_model(&mut self, pname: u32, p: P4) -> GlResult {
        let m = &mut self.st.lighting.model;
        let f = p.floats();
        match pname {
            gl::LIGHT_MODEL_AMBIENT => m.ambient = p.colors(),
            gl::LIGHT_MODEL_LOCAL_VIEWER => m.local_viewer = f[0] != 0.0,
            gl::LIGHT_MODEL_TWO_SIDE => m.two_side = f[0] != 0.0,
            gl::LIGHT_MODEL_COLOR_CONTROL => {
                let e = match p {
                    P4::I(i) => i[0] as u32,
                    P4::F(v) => v[0] as u32,
                };
                m.color_control = match e {
                    gl::SINGLE_COLOR => ColorControl::SingleColor,
                    gl::SEPARATE_SPECULAR_COLOR => ColorControl::SeparateSpecular,
                    _ => return Err(ErrorCode::InvalidEnum),
                };
            }
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::LIGHTING);
        Ok(())
    }

    /// glColorMaterial. While COLOR_MATERIAL is enabled the newly tracked colours take the
    /// current colour at once (as Mesa does).
    pub(crate) fn color_material(&mut self, face: u32, mode: u32) -> GlResult {
        let faces = Faces::from_gl(face).ok_or(ErrorCode::InvalidEnum)?;
        let mode = ColorMaterialMode::from_gl(mode).ok_or(ErrorCode::InvalidEnum)?;
        self.st.lighting.color_material_face = faces;
        self.st.lighting.color_material_mode = mode;
        self.update_color_material();
        self.touch(Dirty::LIGHTING);
        Ok(())
    }

    /// If COLOR_MATERIAL is enabled, copy the current colour into the tracked material
    /// colours (§2.14.3). To be called after glColor outside Begin/End, at glEnd and at
    /// glEnable(COLOR_MATERIAL), so the material keeps the last colour once disabled.
    pub(crate) fn update_color_material(&mut self) {
        if self.st.enables.color_material {
            let c = self.st.current.color;
            self.st.lighting.track_color(c);
            self.touch(Dirty::LIGHTING);
        }
    }

    /// glShadeModel.
    pub(crate) fn shade_model(&mut self, m: u32) -> GlResult {
        self.st.lighting.shade_model = match m {
            gl::FLAT => ShadeModel::Flat,
            gl::SMOOTH => ShadeModel::Smooth,
            _ => return Err(ErrorCode::InvalidEnum),
        };
        self.touch(Dirty::LIGHTING);
        Ok(())
    }

    /// glGetLight*: `None` (with the error recorded) for a bad light or pname, or between
    /// Begin and End.
    pub fn get_light(&mut self, light: u32, pname: u32) -> Option<Got> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let r = light_index(light)
            .and_then(|i| self.st.lighting.get_light(i, pname).ok_or(ErrorCode::InvalidEnum));
        match r {
            Ok(g) => Some(g),
            Err(e) => {
                self.record(e);
                None
            }
        }
    }

    /// glGetMaterial*: `face` is FRONT or BACK.
    pub fn get_material(&mut self, face: u32, pname: u32) -> Option<Got> {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return None;
        }
        let g = self.st.lighting.get_material(face, pname);
        if g.is_none() {
            self.record(ErrorCode::InvalidEnum);
        }
        g
    }
}

#[cfg(test)]
mod tests {
    use crate::command::{Cmd, P4};
    use crate::context::{Context, ContextConfig};
    use crate::gl_enums as gl;

    fn ctx() -> Context {
        Context::new(ContextConfig::default(), 4, 4)
    }

    #[test]
    fn light_position_uses_current_modelview() {
        let mut c = ctx();
        c.submit(Cmd::Translate([1.0, 2.0, 3.0]));
        c.submit(Cmd::Light(gl::LIGHT1, gl::POSITION, P4::F([0.0, 0.0, 0.0, 1.0])));
        c.submit(Cmd::Light(gl::LIGHT1, gl::SPOT_DIRECTION, P4::F([0.0, 0.0, -1.0, 0.0])));
        let p: Vec<f32> = c.get_light(gl::LIGHT1, gl::POSITION).unwrap().to_floats().collect();
        assert_eq!(p, vec![1.0, 2.0, 3.0, 1.0]);
        let d: Vec<f32> =
            c.get_light(gl::LIGHT1, gl::SPOT_DIRECTION).unwrap().to_floats().collect();
        assert_eq!(d, vec![0.0, 0.0, -1.0], "directions ignore the translation");
        assert_eq!(c.get_error(), gl::NO_ERROR);
    }

    #[test]
    fn validation_errors() {
        let mut c = ctx();
        c.submit(Cmd::Light(gl::LIGHT0, gl::SPOT_CUTOFF, P4::F([91.0, 0.0, 0.0, 0.0])));
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.submit(Cmd::Light(gl::LIGHT0, gl::SPOT_CUTOFF, P4::F([180.0, 0.0, 0.0, 0.0])));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        c.submit(Cmd::Light(gl::LIGHT0 + 8, gl::AMBIENT, P4::F([0.0; 4])));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.submit(Cmd::Material(gl::FRONT, gl::SHININESS, P4::F([129.0, 0.0, 0.0, 0.0])));
        assert_eq!(c.get_error(), gl::INVALID_VALUE);
        c.submit(Cmd::Material(gl::FRONT_AND_BACK, gl::COLOR_INDEXES, P4::F([1.0; 4])));
        assert_eq!(c.get_error(), gl::NO_ERROR);
        c.submit(Cmd::Material(gl::LEFT, gl::AMBIENT, P4::F([1.0; 4])));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        c.submit(Cmd::ShadeModel(gl::LINE));
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
        assert!(c.get_material(gl::FRONT_AND_BACK, gl::AMBIENT).is_none());
        assert_eq!(c.get_error(), gl::INVALID_ENUM);
    }

    #[test]
    fn integer_colors_map_to_unit_range() {
        let mut c = ctx();
        c.submit(Cmd::Material(
            gl::BACK,
            gl::AMBIENT_AND_DIFFUSE,
            P4::I([i32::MAX, 0, i32::MAX, i32::MAX]),
        ));
        let d: Vec<f32> = c.get_material(gl::BACK, gl::DIFFUSE).unwrap().to_floats().collect();
        assert_eq!(d[0], 1.0);
        assert!(d[1].abs() < 1e-9);
        let f: Vec<f32> = c.get_material(gl::FRONT, gl::DIFFUSE).unwrap().to_floats().collect();
        assert_eq!(f, vec![0.8, 0.8, 0.8, 1.0], "front untouched");
    }

    #[test]
    fn color_material_tracks_and_blocks_material() {
        let mut c = ctx();
        c.submit(Cmd::Color([0.5, 0.25, 0.0, 1.0]));
        c.submit(Cmd::Enable(gl::COLOR_MATERIAL));
        c.submit(Cmd::ColorMaterial(gl::FRONT, gl::DIFFUSE));
        let d: Vec<f32> = c.get_material(gl::FRONT, gl::DIFFUSE).unwrap().to_floats().collect();
        assert_eq!(d, vec![0.5, 0.25, 0.0, 1.0]);
        c.submit(Cmd::Material(gl::FRONT, gl::DIFFUSE, P4::F([1.0; 4])));
        let d: Vec<f32> = c.get_material(gl::FRONT, gl::DIFFUSE).unwrap().to_floats().collect();
        assert_eq!(d, vec![0.5, 0.25, 0.0, 1.0], "tracked colour ignores glMaterial");
    }
}
