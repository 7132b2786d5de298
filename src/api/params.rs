//! How many values a parameter name takes (GL 2.1 §2.14.2 Table 2.10, §3.8.4 Table 3.18,
//! §3.8.13 Table 3.20, §2.11.4, §3.10 fog, §3.4 point parameters).
//!
//! The vector entry points (glLightfv, glMaterialiv, glFogfv, glTexParameterfv, glTexEnvfv,
//! glTexGendv, glPointParameterfv and the matching glGet*v queries) receive a bare pointer;
//! the C layer must know how many values to read or write before it can turn that pointer
//! into a slice. That is a GL fact, so it lives here. `None` means the pname is not one the
//! command accepts: the C layer then reads nothing and the command itself records
//! GL_INVALID_ENUM.
//!
//! The scalar forms (glLightf, glFogi, …) are given one value; like Mesa they pass it as
//! the first of four (the rest zero) and the command decides.

use crate::command::Cmd;
use crate::context::Context;
use crate::error::ErrorCode;
use crate::gl_enums as gl;

/// glLight*v / glGetLight*v (Table 2.10).
pub fn light(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::POSITION => 4,
        gl::SPOT_DIRECTION => 3,
        gl::SPOT_EXPONENT
        | gl::SPOT_CUTOFF
        | gl::CONSTANT_ATTENUATION
        | gl::LINEAR_ATTENUATION
        | gl::QUADRATIC_ATTENUATION => 1,
        _ => return None,
    })
}

/// glMaterial*v / glGetMaterial*v (Table 2.10).
pub fn material(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::AMBIENT | gl::DIFFUSE | gl::SPECULAR | gl::EMISSION | gl::AMBIENT_AND_DIFFUSE => 4,
        gl::COLOR_INDEXES => 3,
        gl::SHININESS => 1,
        _ => return None,
    })
}

/// glLightModel*v (Table 2.10).
pub fn light_model(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::LIGHT_MODEL_AMBIENT => 4,
        gl::LIGHT_MODEL_LOCAL_VIEWER | gl::LIGHT_MODEL_TWO_SIDE | gl::LIGHT_MODEL_COLOR_CONTROL => 1,
        _ => return None,
    })
}

/// glFog*v (§3.10).
pub fn fog(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::FOG_COLOR => 4,
        gl::FOG_MODE | gl::FOG_DENSITY | gl::FOG_START | gl::FOG_END | gl::FOG_INDEX | gl::FOG_COORD_SRC => 1,
        _ => return None,
    })
}

/// glTexParameter*v / glGetTexParameter*v (Table 3.18; TEXTURE_RESIDENT is query-only).
pub fn tex_parameter(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::TEXTURE_BORDER_COLOR => 4,
        gl::TEXTURE_MIN_FILTER
        | gl::TEXTURE_MAG_FILTER
        | gl::TEXTURE_WRAP_S
        | gl::TEXTURE_WRAP_T
        | gl::TEXTURE_WRAP_R
        | gl::TEXTURE_MIN_LOD
        | gl::TEXTURE_MAX_LOD
        | gl::TEXTURE_BASE_LEVEL
        | gl::TEXTURE_MAX_LEVEL
        | gl::TEXTURE_PRIORITY
        | gl::TEXTURE_RESIDENT
        | gl::TEXTURE_LOD_BIAS
        | gl::GENERATE_MIPMAP
        | gl::DEPTH_TEXTURE_MODE
        | gl::TEXTURE_COMPARE_MODE
        | gl::TEXTURE_COMPARE_FUNC
        | gl::TEXTURE_MAX_ANISOTROPY_EXT => 1,
        _ => return None,
    })
}

/// glTexEnv*v / glGetTexEnv*v (Table 3.20; the LOD bias of TEXTURE_FILTER_CONTROL and
/// COORD_REPLACE of POINT_SPRITE are single values too).
pub fn tex_env(target: u32, pname: u32) -> Option<usize> {
    match target {
        gl::TEXTURE_ENV => Some(match pname {
            gl::TEXTURE_ENV_COLOR => 4,
            gl::TEXTURE_ENV_MODE
            | gl::COMBINE_RGB
            | gl::COMBINE_ALPHA
            | gl::SRC0_RGB
            | gl::SRC1_RGB
            | gl::SRC2_RGB
            | gl::SRC0_ALPHA
            | gl::SRC1_ALPHA
            | gl::SRC2_ALPHA
            | gl::OPERAND0_RGB
            | gl::OPERAND1_RGB
            | gl::OPERAND2_RGB
            | gl::OPERAND0_ALPHA
            | gl::OPERAND1_ALPHA
            | gl::OPERAND2_ALPHA
            | gl::RGB_SCALE
            | gl::ALPHA_SCALE => 1,
            _ => return None,
        }),
        gl::TEXTURE_FILTER_CONTROL => (pname == gl::TEXTURE_LOD_BIAS).then_some(1),
        gl::POINT_SPRITE => (pname == gl::COORD_REPLACE).then_some(1),
        _ => None,
    }
}

/// glTexGen*v / glGetTexGen*v (§2.11.4).
pub fn tex_gen(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::OBJECT_PLANE | gl::EYE_PLANE => 4,
        gl::TEXTURE_GEN_MODE => 1,
        _ => return None,
    })
}

/// glPointParameter*v (§3.4).
pub fn point_parameter(pname: u32) -> Option<usize> {
    Some(match pname {
        gl::POINT_DISTANCE_ATTENUATION => 3,
        gl::POINT_SIZE_MIN | gl::POINT_SIZE_MAX | gl::POINT_FADE_THRESHOLD_SIZE | gl::POINT_SPRITE_COORD_ORIGIN => 1,
        _ => return None,
    })
}

/// glCallLists: bytes per list name of `ty` (§5.4), None for a type it does not take.
pub fn list_name_bytes(ty: u32) -> Option<usize> {
    Some(match ty {
        gl::BYTE | gl::UNSIGNED_BYTE => 1,
        gl::SHORT | gl::UNSIGNED_SHORT | gl::_2_BYTES => 2,
        gl::_3_BYTES => 3,
        gl::INT | gl::UNSIGNED_INT | gl::FLOAT | gl::_4_BYTES => 4,
        _ => return None,
    })
}

/// The list names in `data` as glCallLists reads them (§5.4): integers of `ty` in native
/// byte order, FLOAT truncated to an integer, 2/3/4_BYTES big-endian byte sequences.
/// Signed names wrap to u32 (the list base is added, wrapping, when the lists are called).
/// At most `n` names; fewer when `data` is short.
pub fn list_names(ty: u32, data: &[u8], n: usize) -> Vec<u32> {
    let Some(size) = list_name_bytes(ty) else { return Vec::new() };
    data.chunks_exact(size)
        .take(n)
        .map(|b| match ty {
            gl::BYTE => b[0] as i8 as i32 as u32,
            gl::UNSIGNED_BYTE => b[0] as u32,
            gl::SHORT => i16::from_ne_bytes([b[0], b[1]]) as i32 as u32,
            gl::UNSIGNED_SHORT => u16::from_ne_bytes([b[0], b[1]]) as u32,
            gl::INT => i32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as u32,
            gl::UNSIGNED_INT => u32::from_ne_bytes([b[0], b[1], b[2], b[3]]),
            gl::FLOAT => f32::from_ne_bytes([b[0], b[1], b[2], b[3]]) as i64 as u32,
            _ => b.iter().fold(0u32, |acc, &x| (acc << 8) | x as u32),
        })
        .collect()
}

impl Context {
    /// glCallLists(n, type, lists) with the name bytes the C layer read (n × the size of
    /// `ty`; fewer if the pointer was NULL). Negative `n` → INVALID_VALUE, a bad type →
    /// INVALID_ENUM (also while compiling a list, as Mesa), else Cmd::CallLists.
    pub fn call_lists_typed(&mut self, n: i32, ty: u32, data: &[u8]) {
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        if list_name_bytes(ty).is_none() {
            return self.record(ErrorCode::InvalidEnum);
        }
        let names = list_names(ty, data, n as usize);
        if !names.is_empty() {
            self.submit(Cmd::CallLists(names));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn vector_and_scalar_pnames() {
        assert_eq!(light(gl::POSITION), Some(4));
        assert_eq!(light(gl::SPOT_DIRECTION), Some(3));
        assert_eq!(light(gl::SPOT_CUTOFF), Some(1));
        assert_eq!(light(gl::SHININESS), None);
        assert_eq!(material(gl::AMBIENT_AND_DIFFUSE), Some(4));
        assert_eq!(material(gl::COLOR_INDEXES), Some(3));
        assert_eq!(material(gl::POSITION), None);
        assert_eq!(light_model(gl::LIGHT_MODEL_AMBIENT), Some(4));
        assert_eq!(fog(gl::FOG_COLOR), Some(4));
        assert_eq!(fog(gl::FOG_DENSITY), Some(1));
        assert_eq!(tex_parameter(gl::TEXTURE_BORDER_COLOR), Some(4));
        assert_eq!(tex_parameter(gl::TEXTURE_WRAP_S), Some(1));
        assert_eq!(tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_COLOR), Some(4));
        assert_eq!(tex_env(gl::TEXTURE_FILTER_CONTROL, gl::TEXTURE_ENV_COLOR), None);
        assert_eq!(tex_gen(gl::EYE_PLANE), Some(4));
        assert_eq!(point_parameter(gl::POINT_DISTANCE_ATTENUATION), Some(3));
    }

    #[test]
    fn call_lists_name_types() {
        let b = [1u8, 2, 3, 4, 0xff, 0xfe, 0xfd, 0xfc];
        assert_eq!(list_names(gl::UNSIGNED_BYTE, &b, 3), vec![1, 2, 3]);
        assert_eq!(list_names(gl::BYTE, &b[4..], 1), vec![u32::MAX]);
        assert_eq!(list_names(gl::_2_BYTES, &b, 2), vec![0x0102, 0x0304]);
        assert_eq!(list_names(gl::_3_BYTES, &b, 9), vec![0x010203, 0x04fffe]);
        assert_eq!(list_names(gl::_4_BYTES, &b, 1), vec![0x01020304]);
        assert_eq!(list_names(gl::UNSIGNED_SHORT, &258u16.to_ne_bytes(), 1), vec![258]);
        assert_eq!(list_names(gl::FLOAT, &7.9f32.to_ne_bytes(), 1), vec![7]);
        assert_eq!(list_names(gl::INT, &(-2i32).to_ne_bytes(), 1), vec![(-2i32) as u32]);
        assert_eq!(list_name_bytes(gl::DOUBLE), None);
    }
}
