//! Texture objects (§3.8.12) and their completeness (§3.8.10).
//!
//! ## Names
//! glGenTextures reserves names (never one in use or reserved); an object exists from its
//! first glBindTexture, which fixes its target (rebinding to another target is
//! INVALID_OPERATION). glIsTexture is TRUE only for existing objects. Name 0 is a default
//! object per target, never deleted. Each proxy target has its own image state (levels
//! without texels) in `proxies`.
//!
//! ## Completeness
//! Levels are `faces[face][level]` (1 or 6 faces, `MAX_LEVELS` levels). With a non-mipmap
//! minification filter only the base level must exist (with nonzero size, and for cube
//! maps the six base images square and alike: "cube complete"). With a mipmap filter, levels
//! base..=q, q = min(base + ⌊log2 max(w_b, h_b)⌋, max_level), must exist with the base's
//! internal format and border and sizes halving (floor, at least 1), on every face.

use super::{Level, LevelRef, Params, Target};
use std::collections::HashMap;

/// log2(MAX_TEXTURE_SIZE) + 1: levels 0..=12.
pub const MAX_LEVELS: usize = 13;
/// MAX_TEXTURE_SIZE and MAX_CUBE_MAP_TEXTURE_SIZE.
pub const MAX_TEXTURE_SIZE: u32 = 4096;

#[derive(Clone, Debug, PartialEq)]
pub struct TextureObject {
    pub target: Target,
    pub params: Params,
    /// `faces[face][level]`; one face unless the target is a cube map.
    pub faces: Vec<Vec<Option<LevelRef>>>,
    /// Decoded copies of sRGB levels for samplers (srgb.rs).
    pub linear: super::srgb::LinearCache,
}

impl TextureObject {
    pub fn new(target: Target) -> TextureObject {
        TextureObject { target, params: Params::default(), faces: vec![vec![None; MAX_LEVELS]; target.faces()], linear: Default::default() }
    }

    pub fn level(&self, face: usize, level: usize) -> Option<&LevelRef> {
        self.faces.get(face)?.get(level)?.as_ref()
    }

    /// The base level of every face, if all exist with nonzero size and (cube maps) are
    /// square and alike.
    fn base_levels(&self) -> Option<Vec<&LevelRef>> {
        let b = self.params.base_level as usize;
        let levels: Vec<&LevelRef> = (0..self.faces.len()).map(|f| self.level(f, b)).collect::<Option<_>>()?;
        let first = levels[0];
        if first.inner_width() == 0 || first.inner_height() == 0 || first.texels.is_empty() {
            return None;
        }
        if self.target == Target::Cube {
            let alike = |l: &Level| {
                l.width == first.width && l.height == first.height && l.border == first.border && l.internal_format == first.internal_format
            };
            if first.width != first.height || !levels.iter().all(|l| alike(l)) {
                return None;
            }
        }
        Some(levels)
    }

    /// The levels a sampler uses, per face: base_level..=q for mipmap filters, else the
    /// base level alone; None when the texture is incomplete (texturing is then disabled
    /// on the unit, §3.8.16).
    pub fn sampled_levels(&self) -> Option<Vec<Vec<LevelRef>>> {
        let base = self.base_levels()?;
        if !self.params.min_filter.is_mipmap() {
            return Some(base.into_iter().map(|l| vec![l.clone()]).collect());
        }
        let b = self.params.base_level as usize;
        if self.params.max_level < self.params.base_level {
            return None;
        }
        let first = base[0];
        let (w0, h0) = (first.inner_width(), first.inner_height());
        let p = b + (31 - w0.max(h0).max(1).leading_zeros()) as usize;
        let q = p.min(self.params.max_level as usize);
        let mut out = Vec::with_capacity(self.faces.len());
        for f in 0..self.faces.len() {
            let mut chain = Vec::with_capacity(q - b + 1);
            for (k, lv) in (b..=q).enumerate() {
                let l = self.level(f, lv)?;
                let want_w = (w0 >> k).max(1);
                let want_h = (h0 >> k).max(1);
                let ok = l.internal_format == first.internal_format
                    && l.border == first.border
                    && l.inner_width() == want_w
                    && l.inner_height() == want_h
                    && !l.texels.is_empty();
                if !ok {
                    return None;
                }
                chain.push(l.clone());
            }
            out.push(chain);
        }
        Some(out)
    }

    pub fn is_complete(&self) -> bool {
        self.sampled_levels().is_some()
    }
}

/// All texture objects of a context (shared state in GL; one context here).
#[derive(Clone, Debug)]
pub struct TextureTable {
    /// Named objects: `None` = reserved by glGenTextures, not yet bound.
    objects: HashMap<u32, Option<TextureObject>>,
    /// The default objects (name 0) per `Target::index`.
    defaults: [TextureObject; 3],
    /// The proxy targets' image state (one face each; texels never stored).
    pub proxies: [TextureObject; 3],
    next_name: u32,
}

impl Default for TextureTable {
    fn default() -> Self {
        let one_face = |t| TextureObject { faces: vec![vec![None; MAX_LEVELS]], ..TextureObject::new(t) };
        TextureTable {
            objects: HashMap::new(),
            defaults: Target::ALL.map(TextureObject::new),
            proxies: Target::ALL.map(one_face),
            next_name: 1,
        }
    }
}

/// Why a bind failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct WrongTarget;

impl TextureTable {
    /// `n` unused names (glGenTextures), reserved until deleted.
    pub fn gen(&mut self, n: usize) -> Vec<u32> {
        let mut out = Vec::with_capacity(n.min(1 << 16));
        while out.len() < n {
            let name = self.next_name;
            self.next_name = self.next_name.checked_add(1).unwrap_or(1);
            if name != 0 && !self.objects.contains_key(&name) {
                self.objects.insert(name, None);
                out.push(name);
            }
            if self.objects.len() as u64 >= u32::MAX as u64 - 1 {
                break;
            }
        }
        out
    }

    /// glBindTexture's object side: create `name` for `target` on first bind.
    pub fn bind(&mut self, name: u32, target: Target) -> Result<(), WrongTarget> {
        if name == 0 {
            return Ok(());
        }
        let slot = self.objects.entry(name).or_insert(None);
        match slot {
            Some(o) if o.target != target => Err(WrongTarget),
            Some(_) => Ok(()),
            None => {
                *slot = Some(TextureObject::new(target));
                Ok(())
            }
        }
    }

    /// Delete `name` (0 and unknown names are ignored); true if an object or a reserved
    /// name was removed.
    pub fn delete(&mut self, name: u32) -> bool {
        name != 0 && self.objects.remove(&name).is_some()
    }

    /// glIsTexture.
    pub fn is_texture(&self, name: u32) -> bool {
        matches!(self.objects.get(&name), Some(Some(_)))
    }

    /// The object `name` bound to `target` (the default object for 0); None if there is
    /// no such object or it has another target.
    pub fn get(&self, name: u32, target: Target) -> Option<&TextureObject> {
        if name == 0 {
            return Some(&self.defaults[target.index()]);
        }
        self.objects.get(&name)?.as_ref().filter(|o| o.target == target)
    }

    pub fn get_mut(&mut self, name: u32, target: Target) -> Option<&mut TextureObject> {
        if name == 0 {
            return Some(&mut self.defaults[target.index()]);
        }
        self.objects.get_mut(&name)?.as_mut().filter(|o| o.target == target)
    }

    /// Any existing object by name (glPrioritizeTextures, glAreTexturesResident).
    pub fn get_any_mut(&mut self, name: u32) -> Option<&mut TextureObject> {
        self.objects.get_mut(&name)?.as_mut()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::gl_enums as gl;
    use crate::texture::{BaseFormat, Filter};
    use std::sync::Arc;

    fn lv(w: u32, h: u32) -> Option<LevelRef> {
        Some(Arc::new(Level {
            width: w,
            height: h,
            border: 0,
            internal_format: gl::RGBA as i32,
            base: BaseFormat::Rgba,
            texels: vec![0; (w * h) as usize],
        }))
    }

    #[test]
    fn names() {
        let mut t = TextureTable::default();
        let a = t.gen(3);
        assert_eq!(a, vec![1, 2, 3]);
        assert!(!t.is_texture(1), "reserved, not yet an object");
        assert_eq!(t.bind(7, Target::T2D), Ok(()));
        assert!(t.is_texture(7));
        assert_eq!(t.bind(7, Target::T1D), Err(WrongTarget));
        assert!(t.gen(5).iter().all(|n| *n != 7 && *n > 3));
        assert!(t.delete(7));
        assert!(!t.delete(7));
        assert!(!t.delete(0));
        assert!(t.get(0, Target::Cube).is_some());
    }

    #[test]
    fn completeness() {
        let mut o = TextureObject::new(Target::T2D);
        assert!(!o.is_complete());
        o.faces[0][0] = lv(4, 2);
        o.params.min_filter = Filter::Linear;
        assert_eq!(o.sampled_levels().map(|v| v[0].len()), Some(1));
        o.params.min_filter = Filter::LinearMipmapLinear;
        assert!(!o.is_complete());
        o.faces[0][1] = lv(2, 1);
        assert!(!o.is_complete());
        o.faces[0][2] = lv(1, 1);
        assert_eq!(o.sampled_levels().map(|v| v[0].len()), Some(3));
        o.faces[0][2] = lv(1, 2);
        assert!(!o.is_complete(), "wrong size");
        o.params.max_level = 1;
        assert_eq!(o.sampled_levels().map(|v| v[0].len()), Some(2), "q = max_level");
        o.params.base_level = 1;
        assert_eq!(o.sampled_levels().map(|v| v[0].len()), Some(1));
        o.params.base_level = 2;
        assert!(!o.is_complete(), "base > max");
    }

    #[test]
    fn cube_completeness() {
        let mut o = TextureObject::new(Target::Cube);
        o.params.min_filter = Filter::Nearest;
        for f in 0..5 {
            o.faces[f][0] = lv(2, 2);
        }
        assert!(!o.is_complete());
        o.faces[5][0] = lv(4, 4);
        assert!(!o.is_complete(), "faces differ");
        o.faces[5][0] = lv(2, 2);
        assert!(o.is_complete());
        o.params.min_filter = Filter::NearestMipmapNearest;
        assert!(!o.is_complete());
        for f in 0..6 {
            o.faces[f][1] = lv(1, 1);
        }
        assert_eq!(o.sampled_levels().map(|v| (v.len(), v[3].len())), Some((6, 2)));
        let mut r = TextureObject::new(Target::Cube);
        r.params.min_filter = Filter::Nearest;
        for f in 0..6 {
            r.faces[f][0] = lv(4, 2);
        }
        assert!(!r.is_complete(), "not square");
    }
}
