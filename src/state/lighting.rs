//! GL_LIGHTING_BIT (§2.14, Table 6.11–6.13): shade model, lights, light model, materials,
//! colour material. The enables (LIGHTING, LIGHTi, COLOR_MATERIAL, NORMALIZE, RESCALE_NORMAL)
//! live in `State::enables`.
//!
//! Light positions and spot directions are stored in eye coordinates, as transformed by the
//! modelview matrix current when glLight was called (§2.14.1).

use super::{Got, MAX_LIGHTS};
use crate::gl_enums as gl;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ShadeModel {
    Flat,
    Smooth,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorControl {
    SingleColor,
    SeparateSpecular,
}

/// Which material(s) a glMaterial / glColorMaterial call addresses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Faces {
    Front,
    Back,
    FrontAndBack,
}

impl Faces {
    pub fn from_gl(face: u32) -> Option<Faces> {
        Some(match face {
            gl::FRONT => Faces::Front,
            gl::BACK => Faces::Back,
            gl::FRONT_AND_BACK => Faces::FrontAndBack,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            Faces::Front => gl::FRONT,
            Faces::Back => gl::BACK,
            Faces::FrontAndBack => gl::FRONT_AND_BACK,
        }
    }
    /// Whether material `side` (0 front, 1 back) is addressed.
    pub fn has(self, side: usize) -> bool {
        match self {
            Faces::Front => side == 0,
            Faces::Back => side == 1,
            Faces::FrontAndBack => true,
        }
    }
}

/// glColorMaterial's mode: which material colour tracks the current colour.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ColorMaterialMode {
    Ambient,
    Diffuse,
    Specular,
    Emission,
    AmbientAndDiffuse,
}

/// Bits of a material-colour set (colour material tracking).
pub const MAT_AMBIENT: u8 = 1;
pub const MAT_DIFFUSE: u8 = 2;
pub const MAT_SPECULAR: u8 = 4;
pub const MAT_EMISSION: u8 = 8;

impl ColorMaterialMode {
    pub fn from_gl(mode: u32) -> Option<ColorMaterialMode> {
        Some(match mode {
            gl::AMBIENT => ColorMaterialMode::Ambient,
            gl::DIFFUSE => ColorMaterialMode::Diffuse,
            gl::SPECULAR => ColorMaterialMode::Specular,
            gl::EMISSION => ColorMaterialMode::Emission,
            gl::AMBIENT_AND_DIFFUSE => ColorMaterialMode::AmbientAndDiffuse,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            ColorMaterialMode::Ambient => gl::AMBIENT,
            ColorMaterialMode::Diffuse => gl::DIFFUSE,
            ColorMaterialMode::Specular => gl::SPECULAR,
            ColorMaterialMode::Emission => gl::EMISSION,
            ColorMaterialMode::AmbientAndDiffuse => gl::AMBIENT_AND_DIFFUSE,
        }
    }
    /// The MAT_* bits this mode replaces.
    pub fn bits(self) -> u8 {
        match self {
            ColorMaterialMode::Ambient => MAT_AMBIENT,
            ColorMaterialMode::Diffuse => MAT_DIFFUSE,
            ColorMaterialMode::Specular => MAT_SPECULAR,
            ColorMaterialMode::Emission => MAT_EMISSION,
            ColorMaterialMode::AmbientAndDiffuse => MAT_AMBIENT | MAT_DIFFUSE,
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    /// Eye coordinates (transformed by the modelview at glLight time).
    pub position: [f32; 4],
    /// Eye coordinates (transformed by the modelview's upper 3×3 at glLight time).
    pub spot_direction: [f32; 3],
    pub spot_exponent: f32,
    pub spot_cutoff: f32,
    /// Constant, linear, quadratic.
    pub attenuation: [f32; 3],
}

impl Light {
    fn initial(i: usize) -> Light {
        let c = if i == 0 { [1.0; 4] } else { [0.0, 0.0, 0.0, 1.0] };
        Light {
            ambient: [0.0, 0.0, 0.0, 1.0],
            diffuse: c,
            specular: c,
            position: [0.0, 0.0, 1.0, 0.0],
            spot_direction: [0.0, 0.0, -1.0],
            spot_exponent: 0.0,
            spot_cutoff: 180.0,
            attenuation: [1.0, 0.0, 0.0],
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Material {
    pub ambient: [f32; 4],
    pub diffuse: [f32; 4],
    pub specular: [f32; 4],
    pub emission: [f32; 4],
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Material {
            ambient: [0.2, 0.2, 0.2, 1.0],
            diffuse: [0.8, 0.8, 0.8, 1.0],
            specular: [0.0, 0.0, 0.0, 1.0],
            emission: [0.0, 0.0, 0.0, 1.0],
            shininess: 0.0,
        }
    }
}

impl Material {
    /// Replace the colours named by `bits` (MAT_*) with `c`.
    pub fn set_colors(&mut self, bits: u8, c: [f32; 4]) {
        if bits & MAT_AMBIENT != 0 {
            self.ambient = c;
        }
        if bits & MAT_DIFFUSE != 0 {
            self.diffuse = c;
        }
        if bits & MAT_SPECULAR != 0 {
            self.specular = c;
        }
        if bits & MAT_EMISSION != 0 {
            self.emission = c;
        }
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LightModel {
    pub ambient: [f32; 4],
    pub local_viewer: bool,
    pub two_side: bool,
    pub color_control: ColorControl,
}

impl Default for LightModel {
    fn default() -> Self {
        LightModel {
            ambient: [0.2, 0.2, 0.2, 1.0],
            local_viewer: false,
            two_side: false,
            color_control: ColorControl::SingleColor,
        }
    }
}

#[derive(Clone, Debug)]
pub struct LightingState {
    pub shade_model: ShadeModel,
    pub lights: [Light; MAX_LIGHTS],
    pub model: LightModel,
    /// Front (0) and back (1) materials.
    pub materials: [Material; 2],
    pub color_material_face: Faces,
    pub color_material_mode: ColorMaterialMode,
}

impl Default for LightingState {
    fn default() -> Self {
        LightingState {
            shade_model: ShadeModel::Smooth,
            lights: std::array::from_fn(Light::initial),
            model: LightModel::default(),
            materials: [Material::default(); 2],
            color_material_face: Faces::FrontAndBack,
            color_material_mode: ColorMaterialMode::AmbientAndDiffuse,
        }
    }
}

impl LightingState {
    /// The MAT_* bits colour material replaces on `side` (0 front, 1 back), whether or not
    /// COLOR_MATERIAL is enabled.
    pub fn color_material_bits(&self, side: usize) -> u8 {
        if self.color_material_face.has(side) {
            self.color_material_mode.bits()
        } else {
            0
        }
    }

    /// While COLOR_MATERIAL is enabled the tracked material colours follow the current colour
    /// (§2.14.3); they keep the last value when it is disabled. Callers: glColor outside
    /// Begin/End, glEnd, glEnable(COLOR_MATERIAL), glColorMaterial.
    pub fn track_color(&mut self, color: [f32; 4]) {
        for side in 0..2 {
            let bits = self.color_material_bits(side);
            self.materials[side].set_colors(bits, color);
        }
    }

    pub fn get(&self, pname: u32) -> Option<Got> {
        Some(match pname {
            gl::SHADE_MODEL => Got::enum_(match self.shade_model {
                ShadeModel::Flat => gl::FLAT,
                ShadeModel::Smooth => gl::SMOOTH,
            }),
            gl::LIGHT_MODEL_AMBIENT => Got::color(&self.model.ambient),
            gl::LIGHT_MODEL_LOCAL_VIEWER => Got::bool(self.model.local_viewer),
            gl::LIGHT_MODEL_TWO_SIDE => Got::bool(self.model.two_side),
            gl::LIGHT_MODEL_COLOR_CONTROL => Got::enum_(match self.model.color_control {
                ColorControl::SingleColor => gl::SINGLE_COLOR,
                ColorControl::SeparateSpecular => gl::SEPARATE_SPECULAR_COLOR,
            }),
            gl::COLOR_MATERIAL_FACE => Got::enum_(self.color_material_face.to_gl()),
            gl::COLOR_MATERIAL_PARAMETER => Got::enum_(self.color_material_mode.to_gl()),
            gl::MAX_LIGHTS => Got::int(MAX_LIGHTS as i64),
            _ => return None,
        })
    }

    /// glGetLight: `light` is the index (0..MAX_LIGHTS); `None` for a bad index or pname.
    pub fn get_light(&self, light: usize, pname: u32) -> Option<Got> {
        let l = self.lights.get(light)?;
        Some(match pname {
            gl::AMBIENT => Got::color(&l.ambient),
            gl::DIFFUSE => Got::color(&l.diffuse),
            gl::SPECULAR => Got::color(&l.specular),
            gl::POSITION => Got::floats(&l.position),
            gl::SPOT_DIRECTION => Got::floats(&l.spot_direction),
            gl::SPOT_EXPONENT => Got::float(l.spot_exponent),
            gl::SPOT_CUTOFF => Got::float(l.spot_cutoff),
            gl::CONSTANT_ATTENUATION => Got::float(l.attenuation[0]),
            gl::LINEAR_ATTENUATION => Got::float(l.attenuation[1]),
            gl::QUADRATIC_ATTENUATION => Got::float(l.attenuation[2]),
            _ => return None,
        })
    }

    /// glGetMaterial: `face` is FRONT or BACK; `None` for anything else.
    pub fn get_material(&self, face: u32, pname: u32) -> Option<Got> {
        let m = match face {
            gl::FRONT => &self.materials[0],
            gl::BACK => &self.materials[1],
            _ => return None,
        };
        Some(match pname {
            gl::AMBIENT => Got::color(&m.ambient),
            gl::DIFFUSE => Got::color(&m.diffuse),
            gl::SPECULAR => Got::color(&m.specular),
            gl::EMISSION => Got::color(&m.emission),
            gl::SHININESS => Got::float(m.shininess),
            // Colour-index lighting is not supported; the initial values are reported.
            gl::COLOR_INDEXES => Got::floats(&[0.0, 1.0, 1.0]),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn initial_values() {
        let s = LightingState::default();
        assert_eq!(s.lights[0].diffuse, [1.0; 4]);
        assert_eq!(s.lights[1].diffuse, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(s.get(gl::SHADE_MODEL).unwrap().values(), &[gl::SMOOTH as f64]);
        assert_eq!(s.get_light(0, gl::SPOT_CUTOFF).unwrap().values(), &[180.0]);
        assert_eq!(
            s.get_material(gl::BACK, gl::DIFFUSE).unwrap().to_floats().collect::<Vec<_>>(),
            vec![0.8, 0.8, 0.8, 1.0]
        );
        assert!(s.get_material(gl::FRONT_AND_BACK, gl::DIFFUSE).is_none());
        assert!(s.get_light(8, gl::AMBIENT).is_none());
    }

    #[test]
    fn track_color_follows_face_and_mode() {
        let mut s = LightingState::default();
        s.color_material_face = Faces::Back;
        s.color_material_mode = ColorMaterialMode::Emission;
        s.track_color([0.5, 0.25, 0.125, 1.0]);
        assert_eq!(s.materials[1].emission, [0.5, 0.25, 0.125, 1.0]);
        assert_eq!(s.materials[0].emission, [0.0, 0.0, 0.0, 1.0]);
        assert_eq!(s.materials[1].ambient, [0.2, 0.2, 0.2, 1.0]);
    }
}
