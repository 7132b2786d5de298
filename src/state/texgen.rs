//! Texture coordinate generation state of one texture unit (§2.11.4, Table 6.29): for each
//! of s, t, r, q the mode, the object plane and the eye plane. (The TEXTURE_GEN_x enables
//! are in `enable.rs`.)
//!
//! Planes are f32, as Mesa stores them; glTexGend converts to float first. The eye plane is
//! stored as given by glTexGen(EYE_PLANE) times the inverse modelview of that moment
//! (`api::texgen` does the transform). Defaults: mode EYE_LINEAR (Table 6.29; Mesa agrees),
//! planes S (1,0,0,0), T (0,1,0,0), R and Q zero, both for the object and the eye plane.

use crate::gl_enums as gl;
use crate::state::Got;

/// TEXTURE_GEN_MODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TexGenMode {
    ObjectLinear,
    EyeLinear,
    SphereMap,
    ReflectionMap,
    NormalMap,
}

impl TexGenMode {
    pub fn from_gl(e: u32) -> Option<TexGenMode> {
        Some(match e {
            gl::OBJECT_LINEAR => TexGenMode::ObjectLinear,
            gl::EYE_LINEAR => TexGenMode::EyeLinear,
            gl::SPHERE_MAP => TexGenMode::SphereMap,
            gl::REFLECTION_MAP => TexGenMode::ReflectionMap,
            gl::NORMAL_MAP => TexGenMode::NormalMap,
            _ => return None,
        })
    }
    pub fn to_gl(self) -> u32 {
        match self {
            TexGenMode::ObjectLinear => gl::OBJECT_LINEAR,
            TexGenMode::EyeLinear => gl::EYE_LINEAR,
            TexGenMode::SphereMap => gl::SPHERE_MAP,
            TexGenMode::ReflectionMap => gl::REFLECTION_MAP,
            TexGenMode::NormalMap => gl::NORMAL_MAP,
        }
    }
    /// Whether coordinate `i` (0 = s … 3 = q) may use this mode: SPHERE_MAP only on s and
    /// t, REFLECTION_MAP and NORMAL_MAP not on q (§2.11.4).
    pub fn allowed_for(self, i: usize) -> bool {
        match self {
            TexGenMode::ObjectLinear | TexGenMode::EyeLinear => true,
            TexGenMode::SphereMap => i < 2,
            TexGenMode::ReflectionMap | TexGenMode::NormalMap => i < 3,
        }
    }
    /// Whether the mode reads the eye-space normal.
    pub fn needs_normal(self) -> bool {
        matches!(self, TexGenMode::SphereMap | TexGenMode::ReflectionMap | TexGenMode::NormalMap)
    }
}

/// The index (0 = s … 3 = q) of glTexGen's `coord`, or `None` (INVALID_ENUM).
pub fn coord_index(coord: u32) -> Option<usize> {
    match coord {
        gl::S => Some(0),
        gl::T => Some(1),
        gl::R => Some(2),
        gl::Q => Some(3),
        _ => None,
    }
}

/// Generation state of one coordinate.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TexGenCoord {
    pub mode: TexGenMode,
    pub object_plane: [f32; 4],
    /// Already multiplied by the inverse modelview current at glTexGen time.
    pub eye_plane: [f32; 4],
}

/// s, t, r, q of one unit.
#[derive(Clone, Debug, PartialEq)]
pub struct TexGenState {
    pub coords: [TexGenCoord; 4],
}

impl Default for TexGenState {
    fn default() -> Self {
        let plane = |i: usize| {
            let mut p = [0.0; 4];
            if i < 2 {
                p[i] = 1.0;
            }
            p
        };
        TexGenState {
            coords: std::array::from_fn(|i| TexGenCoord {
                mode: TexGenMode::EyeLinear,
                object_plane: plane(i),
                eye_plane: plane(i),
            }),
        }
    }
}

impl TexGenState {
    /// glGetTexGen of coordinate `i` (0..4): `None` for a pname it does not know.
    pub fn get(&self, i: usize, pname: u32) -> Option<Got> {
        let c = self.coords.get(i)?;
        Some(match pname {
            gl::TEXTURE_GEN_MODE => Got::enum_(c.mode.to_gl()),
            gl::OBJECT_PLANE => Got::floats(&c.object_plane),
            gl::EYE_PLANE => Got::floats(&c.eye_plane),
            _ => return None,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_per_table_6_29() {
        let g = TexGenState::default();
        assert_eq!(g.get(0, gl::TEXTURE_GEN_MODE).unwrap().values(), &[gl::EYE_LINEAR as f64]);
        assert_eq!(g.get(0, gl::OBJECT_PLANE).unwrap().values(), &[1.0, 0.0, 0.0, 0.0]);
        assert_eq!(g.get(1, gl::EYE_PLANE).unwrap().values(), &[0.0, 1.0, 0.0, 0.0]);
        assert_eq!(g.get(2, gl::EYE_PLANE).unwrap().values(), &[0.0; 4]);
        assert_eq!(g.get(3, gl::OBJECT_PLANE).unwrap().values(), &[0.0; 4]);
        assert!(g.get(0, gl::TEXTURE_ENV_MODE).is_none());
        assert!(g.get(4, gl::TEXTURE_GEN_MODE).is_none());
    }

    #[test]
    fn modes_allowed_per_coordinate() {
        assert!(TexGenMode::SphereMap.allowed_for(1));
        assert!(!TexGenMode::SphereMap.allowed_for(2));
        assert!(TexGenMode::NormalMap.allowed_for(2));
        assert!(!TexGenMode::ReflectionMap.allowed_for(3));
        assert!(TexGenMode::ObjectLinear.allowed_for(3));
        for m in [gl::OBJECT_LINEAR, gl::EYE_LINEAR, gl::SPHERE_MAP, gl::REFLECTION_MAP, gl::NORMAL_MAP] {
            assert_eq!(TexGenMode::from_gl(m).unwrap().to_gl(), m);
        }
        assert_eq!(TexGenMode::from_gl(gl::ADD), None);
    }
}
