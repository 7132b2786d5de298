//! Texture objects and images (§3.8.1–3.8.5, 3.8.10–3.8.12, 6.1.3–6.1.4): glGenTextures,
//! glBindTexture, glTexImage1D/2D, glTexSubImage, glCopyTex*, glTexParameter, the
//! glGetTex* queries.
//!
//! ## Display lists
//! glTexImage / glTexSubImage unpack the client pixels when called (with the unpack state
//! of that moment) into raw RGBA8 (`texture::unpack`); the command (`Cmd::TexImage`) carries
//! them and everything else is validated when it executes, so a compiled command records
//! its errors at glCallList time. Proxy targets execute at once, never compiled (§5.4).
//! Gen/Delete/IsTexture/AreTexturesResident and the queries are not listable.
//!
//! ## Choices (probed against Mesa 22.3.6 llvmpipe where noted)
//! - MAX_TEXTURE_SIZE = MAX_CUBE_MAP_TEXTURE_SIZE = 4096, levels 0..=12 (Mesa: 16384).
//! - An undefined level reports TEXTURE_INTERNAL_FORMAT = RGBA (as Mesa; GL 2.1 says 1).
//!   A proxy too large for us reads all zeros except that same internal format.
//! - TEXTURE_DEPTH is 1 for a defined 1D/2D level, 0 otherwise (as Mesa).
//! - CopyTexImage with internalformat 1..4 is INVALID_ENUM (as Mesa).
//! - GetTexParameteriv(TEXTURE_PRIORITY) maps [0,1] to the integer range (as Mesa).
//! - Component sizes: 8 for every stored component (Mesa reports the sizes of its storage
//!   format, e.g. RGB5 → 5); see `texture::format`.
//! - Borders are kept and reported as the spec says (TEXTURE_WIDTH includes them, offsets
//!   may be −1). Mesa's gallium drivers strip borders and report the inner size instead.
//! - glGetTexImage with COLOR_INDEX is INVALID_ENUM (Mesa accepts it).
//!
//! Files: this one (command types, targets, objects, glTexParameter), `image.rs`
//! (glTexImage / glTexSubImage / glCopyTex*), `query.rs` (glGetTex*).

pub(crate) mod image;
mod query;

use crate::command::P4;
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::texture::object::{TextureObject, MAX_LEVELS};
use crate::state::fragment::CompareFunc;
use crate::texture::{DepthMode, Filter, Target, Wrap};
use crate::state::dirty::Dirty;

/// The unpacked pixels of a glTexImage / glTexSubImage command.
#[derive(Clone, Debug, PartialEq)]
pub enum Pixels {
    /// NULL data: glTexImage leaves the contents undefined (zero here).
    Null,
    /// The client memory was shorter than the unpack layout needs (INVALID_OPERATION).
    Short,
    /// Not unpacked because the arguments were already known to be invalid.
    Invalid,
    /// Raw RGBA8, width × height, Table 3.15 not yet applied.
    Data(Vec<u32>),
}

/// glTexImage1D/2D as compiled.
#[derive(Clone, Debug, PartialEq)]
pub struct TexImage {
    /// 1 or 2.
    pub dims: u8,
    pub target: u32,
    pub level: i32,
    pub internal_format: i32,
    pub width: i32,
    pub height: i32,
    pub border: i32,
    pub format: u32,
    pub ty: u32,
    pub pixels: Pixels,
}

/// glTexSubImage1D/2D as compiled.
#[derive(Clone, Debug, PartialEq)]
pub struct TexSubImage {
    pub dims: u8,
    pub target: u32,
    pub level: i32,
    pub xoffset: i32,
    pub yoffset: i32,
    pub width: i32,
    pub height: i32,
    pub format: u32,
    pub ty: u32,
    pub pixels: Pixels,
}

/// glCopyTexImage1D/2D (`sub` false) and glCopyTexSubImage1D/2D (`sub` true).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CopyTex {
    /// 1 or 2: glCopyTexImage1D/2D's dimensions.
    pub dims: u8,
    /// A glCopyTexSubImage (into an existing image) rather than glCopyTexImage.
    pub sub: bool,
    /// The texture target (or cube face).
    pub target: u32,
    /// The mipmap level.
    pub level: i32,
    /// CopyTexImage only.
    pub internal_format: i32,
    /// The border width (glCopyTexImage).
    pub border: i32,
    /// CopyTexSubImage only.
    pub xoffset: i32,
    /// The y offset into the image (glCopyTexSubImage2D).
    pub yoffset: i32,
    /// Window x of the rectangle read.
    pub x: i32,
    /// Window y of the rectangle read.
    pub y: i32,
    /// Width of the rectangle read.
    pub width: i32,
    /// Height of the rectangle read.
    pub height: i32,
}

/// Where an image command writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageTarget {
    Object { target: Target, face: usize },
    Proxy(Target),
}

/// The target of an image command of `dims` dimensions; proxies only if `proxy_ok`.
pub fn image_target(target: u32, dims: u8, proxy_ok: bool) -> GlResult<ImageTarget> {
    use ImageTarget::*;
    let t = match (dims, target) {
        (1, gl::TEXTURE_1D) => Object { target: Target::T1D, face: 0 },
        (1, gl::PROXY_TEXTURE_1D) => Proxy(Target::T1D),
        (2, gl::TEXTURE_2D) => Object { target: Target::T2D, face: 0 },
        (2, gl::PROXY_TEXTURE_2D) => Proxy(Target::T2D),
        (2, gl::PROXY_TEXTURE_CUBE_MAP) => Proxy(Target::Cube),
        (2, t) if (gl::TEXTURE_CUBE_MAP_POSITIVE_X..=gl::TEXTURE_CUBE_MAP_NEGATIVE_Z).contains(&t) => {
            Object { target: Target::Cube, face: (t - gl::TEXTURE_CUBE_MAP_POSITIVE_X) as usize }
        }
        _ => return Err(ErrorCode::InvalidEnum),
    };
    if matches!(t, Proxy(_)) && !proxy_ok {
        return Err(ErrorCode::InvalidEnum);
    }
    Ok(t)
}

/// The target of glBindTexture / glTexParameter / glGetTexParameter.
pub fn object_target(target: u32) -> GlResult<Target> {
    match target {
        gl::TEXTURE_1D => Ok(Target::T1D),
        gl::TEXTURE_2D => Ok(Target::T2D),
        gl::TEXTURE_CUBE_MAP => Ok(Target::Cube),
        _ => Err(ErrorCode::InvalidEnum),
    }
}

pub fn filter_from_gl(e: u32) -> Option<Filter> {
    Some(match e {
        gl::NEAREST => Filter::Nearest,
        gl::LINEAR => Filter::Linear,
        gl::NEAREST_MIPMAP_NEAREST => Filter::NearestMipmapNearest,
        gl::LINEAR_MIPMAP_NEAREST => Filter::LinearMipmapNearest,
        gl::NEAREST_MIPMAP_LINEAR => Filter::NearestMipmapLinear,
        gl::LINEAR_MIPMAP_LINEAR => Filter::LinearMipmapLinear,
        _ => return None,
    })
}

pub fn filter_to_gl(f: Filter) -> u32 {
    match f {
        Filter::Nearest => gl::NEAREST,
        Filter::Linear => gl::LINEAR,
        Filter::NearestMipmapNearest => gl::NEAREST_MIPMAP_NEAREST,
        Filter::LinearMipmapNearest => gl::LINEAR_MIPMAP_NEAREST,
        Filter::NearestMipmapLinear => gl::NEAREST_MIPMAP_LINEAR,
        Filter::LinearMipmapLinear => gl::LINEAR_MIPMAP_LINEAR,
    }
}

pub fn wrap_from_gl(e: u32) -> Option<Wrap> {
    Some(match e {
        gl::REPEAT => Wrap::Repeat,
        gl::CLAMP => Wrap::Clamp,
        gl::CLAMP_TO_EDGE => Wrap::ClampToEdge,
        gl::CLAMP_TO_BORDER => Wrap::ClampToBorder,
        gl::MIRRORED_REPEAT => Wrap::MirroredRepeat,
        _ => return None,
    })
}

pub fn wrap_to_gl(w: Wrap) -> u32 {
    match w {
        Wrap::Repeat => gl::REPEAT,
        Wrap::Clamp => gl::CLAMP,
        Wrap::ClampToEdge => gl::CLAMP_TO_EDGE,
        Wrap::ClampToBorder => gl::CLAMP_TO_BORDER,
        Wrap::MirroredRepeat => gl::MIRRORED_REPEAT,
    }
}

fn check_level(level: i32) -> GlResult<usize> {
    if level < 0 || level as usize >= MAX_LEVELS {
        return Err(ErrorCode::InvalidValue);
    }
    Ok(level as usize)
}
impl Context {
    /// The name bound to `t` on the active unit.
    fn bound_name(&self, t: Target) -> u32 {
        self.st.texunits[self.st.active_texture].bound[t.index()]
    }

    /// The object bound to `t` on texture unit `unit` (the default object for name 0).
    pub fn bound_texture(&self, unit: usize, t: Target) -> Option<&TextureObject> {
        let name = self.st.texunits.get(unit)?.bound[t.index()];
        self.textures.get(name, t)
    }

    fn bound_mut(&mut self, t: Target) -> GlResult<&mut TextureObject> {
        let name = self.bound_name(t);
        self.textures.get_mut(name, t).ok_or(ErrorCode::InvalidOperation)
    }

    // ----- objects (not listable)

    /// glGenTextures: fills `out` (at most `n` names). n < 0 is INVALID_VALUE.
    pub fn gen_textures(&mut self, n: i32, out: &mut [u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let names = self.textures.gen((n as usize).min(out.len()));
        out[..names.len()].copy_from_slice(&names);
    }

    /// glDeleteTextures: deleted objects bound on any unit revert to the default object.
    pub fn delete_textures(&mut self, n: i32, names: &[u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        // Deleted textures are detached from the bound framebuffers (§4.4.2.3); parked so
        // that no image of theirs is out.
        self.switch_target(0);
        for &name in names.iter().take(n as usize) {
            if name != 0 && self.textures.is_texture(name) {
                self.detach_from_bound(|a| matches!(a, crate::state::framebuffers::Attachment::Texture { name: t, .. } if t == name));
            }
            if self.textures.delete(name) {
                for u in self.st.texunits.iter_mut() {
                    for b in u.bound.iter_mut() {
                        if *b == name {
                            *b = 0;
                        }
                    }
                }
                self.touch(Dirty::TEXTURE);
            }
        }
        let d = self.fbo.table.draw;
        self.switch_target(d);
    }

    /// glIsTexture.
    pub fn is_texture(&mut self, name: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.textures.is_texture(name)
    }

    /// glAreTexturesResident: every texture is resident (TRUE, `residences` untouched);
    /// 0 or an unknown name is INVALID_VALUE.
    pub fn are_textures_resident(&mut self, n: i32, names: &[u32]) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        if n < 0 {
            self.record(ErrorCode::InvalidValue);
            return false;
        }
        if names.iter().take(n as usize).any(|&t| !self.textures.is_texture(t)) {
            self.record(ErrorCode::InvalidValue);
            return false;
        }
        true
    }

    /// glPrioritizeTextures: n < 0 is INVALID_VALUE; otherwise a listable command with the
    /// (name, priority) pairs (names without a priority, or the reverse, are dropped).
    pub fn prioritize(&mut self, n: i32, names: &[u32], priorities: &[f32]) {
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let pairs = names.iter().copied().zip(priorities.iter().copied()).take(n as usize).collect();
        self.submit(crate::Cmd::PrioritizeTextures(pairs));
    }

    // ----- listable commands (executed through Cmd)

    pub(crate) fn bind_texture(&mut self, target: u32, name: u32) -> GlResult {
        let t = object_target(target)?;
        self.textures.bind(name, t).map_err(|_| ErrorCode::InvalidOperation)?;
        let unit = self.st.active_texture;
        self.st.texunits[unit].bound[t.index()] = name;
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    pub(crate) fn prioritize_textures(&mut self, p: &[(u32, f32)]) -> GlResult {
        for &(name, prio) in p {
            if let Some(o) = self.textures.get_any_mut(name) {
                o.params.priority = if prio.is_nan() { 0.0 } else { prio.clamp(0.0, 1.0) };
            }
        }
        Ok(())
    }

    /// glTexParameter: `vector` for the fv/iv forms (only they may set BORDER_COLOR).
    pub(crate) fn tex_parameter(&mut self, target: u32, pname: u32, p: P4, vector: bool) -> GlResult {
        let t = object_target(target)?;
        let f = p.floats()[0];
        // Enum and integer values given as floats are rounded (as Mesa: LINEAR + 0.7 is
        // INVALID_ENUM); NaN → 0.
        let i: i64 = match p {
            P4::I(v) => v[0] as i64,
            P4::F(v) => v[0].round() as i64,
        };
        let e = i as u32;
        let o = self.bound_mut(t)?;
        let prm = &mut o.params;
        match pname {
            gl::TEXTURE_MIN_FILTER => prm.min_filter = filter_from_gl(e).ok_or(ErrorCode::InvalidEnum)?,
            gl::TEXTURE_MAG_FILTER => {
                prm.mag_filter = match e {
                    gl::NEAREST => Filter::Nearest,
                    gl::LINEAR => Filter::Linear,
                    _ => return Err(ErrorCode::InvalidEnum),
                }
            }
            gl::TEXTURE_WRAP_S | gl::TEXTURE_WRAP_T | gl::TEXTURE_WRAP_R => {
                let k = match pname {
                    gl::TEXTURE_WRAP_S => 0,
                    gl::TEXTURE_WRAP_T => 1,
                    _ => 2,
                };
                prm.wrap[k] = wrap_from_gl(e).ok_or(ErrorCode::InvalidEnum)?;
            }
            gl::TEXTURE_BORDER_COLOR if vector => {
                prm.border_color = p.colors().map(|c| if c.is_nan() { 0.0 } else { c.clamp(0.0, 1.0) });
            }
            gl::TEXTURE_PRIORITY => prm.priority = if f.is_nan() { 0.0 } else { f.clamp(0.0, 1.0) },
            gl::TEXTURE_MIN_LOD => prm.min_lod = f,
            gl::TEXTURE_MAX_LOD => prm.max_lod = f,
            gl::TEXTURE_LOD_BIAS => prm.lod_bias = f,
            gl::TEXTURE_BASE_LEVEL | gl::TEXTURE_MAX_LEVEL => {
                if i < 0 {
                    return Err(ErrorCode::InvalidValue);
                }
                let v = i.min(u32::MAX as i64) as u32;
                if pname == gl::TEXTURE_BASE_LEVEL {
                    prm.base_level = v;
                } else {
                    prm.max_level = v;
                }
            }
            gl::GENERATE_MIPMAP => prm.generate_mipmap = f != 0.0,
            // GL 2.1 takes LUMINANCE, INTENSITY and ALPHA (Mesa also takes GL 3.0's RED).
            gl::DEPTH_TEXTURE_MODE => prm.depth.mode = DepthMode::from_gl(e).ok_or(ErrorCode::InvalidEnum)?,
            gl::TEXTURE_COMPARE_MODE => {
                prm.depth.compare = match e {
                    gl::NONE => false,
                    gl::COMPARE_R_TO_TEXTURE => true,
                    _ => return Err(ErrorCode::InvalidEnum),
                }
            }
            gl::TEXTURE_COMPARE_FUNC => prm.depth.func = CompareFunc::from_gl(e).ok_or(ErrorCode::InvalidEnum)?,
            _ => return Err(ErrorCode::InvalidEnum),
        }
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

}
