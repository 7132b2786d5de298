//! glTexImage / glTexSubImage / glCopyTex*: validation, unpacked pixels → levels,
//! GENERATE_MIPMAP (see the parent module's notes on display lists).

use super::{check_level, image_target, CopyTex, ImageTarget, Pixels, TexImage, TexSubImage};
use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::gl_enums as gl;
use crate::texture::format::{self, client_format, ClientFormat};
use crate::texture::object::{TextureObject, MAX_LEVELS, MAX_TEXTURE_SIZE};
use crate::texture::{depth_bits_of, has_stencil_of, mipmap, unpack, BaseFormat, Level, Target, DS_DEPTH_MASK};
use std::sync::Arc;
use crate::state::dirty::Dirty;


/// The size checks of glTexImage / glCopyTexImage: Err for an invalid value, Ok(false) when
/// the image is valid but larger than we support at that level (a proxy reads zeros then;
/// a real target gets INVALID_VALUE).
fn check_size(t: ImageTarget, level: usize, w: i32, h: i32, border: i32) -> GlResult<bool> {
    if border != 0 && border != 1 {
        return Err(ErrorCode::InvalidValue);
    }
    let cube = matches!(t, ImageTarget::Object { target: Target::Cube, .. } | ImageTarget::Proxy(Target::Cube));
    if w < 2 * border || h < 2 * border || w < 0 || h < 0 {
        return Err(ErrorCode::InvalidValue);
    }
    if cube && w != h {
        return Err(ErrorCode::InvalidValue);
    }
    let max = (MAX_TEXTURE_SIZE >> level) as i64 + 2 * border as i64;
    Ok(w as i64 <= max && h as i64 <= max)
}

impl TexImage {
    /// Every check that needs no context state, in Mesa's order; Ok(fits) as `check_size`.
    fn validate(&self) -> GlResult<(ImageTarget, usize, crate::texture::BaseFormat, bool)> {
        let t = image_target(self.target, self.dims, true)?;
        let level = check_level(self.level)?;
        let base = format::base_format(self.internal_format)?;
        let fits = check_size(t, level, self.width, self.height, self.border)?;
        let cf = client_format(self.format, self.ty)?;
        format::check_depth_match(base, &cf)?;
        check_depth_target(t, base)?;
        Ok((t, level, base, fits))
    }
}

/// §3.8.1: depth textures are 1D and 2D (and their proxies) only in GL 2.1; a cube map
/// target is INVALID_OPERATION. (Mesa 22.3 takes depth cube maps, as GL 3.0 does.)
fn check_depth_target(t: ImageTarget, base: BaseFormat) -> GlResult {
    let cube = matches!(t, ImageTarget::Object { target: Target::Cube, .. } | ImageTarget::Proxy(Target::Cube));
    if cube && base.is_depth() {
        return Err(ErrorCode::InvalidOperation);
    }
    Ok(())
}

/// How unpacked client pixels become stored texels of a level: raw RGBA8 through Table
/// 3.15, depths (f32 bits) to stored integers, DEPTH_STENCIL elements (`ds_data`) to a
/// level's depth (and stencil). DEPTH_COMPONENT data written into part of a DEPTH_STENCIL
/// level keeps the stencil indices there (§3.8.1 leaves them undefined; llvmpipe writes
/// garbage, probed); a whole new level starts at stencil 0.
#[derive(Clone, Copy, Debug)]
struct Store {
    base: BaseFormat,
    /// Depth bits of a depth level.
    bits: u32,
    /// A DEPTH_STENCIL level.
    stencil: bool,
    /// The client data is DEPTH_STENCIL.
    ds_data: bool,
}

impl Store {
    fn new(base: BaseFormat, internal_format: i32, cf: Option<&ClientFormat>) -> Store {
        let stencil = base.is_depth() && has_stencil_of(internal_format);
        Store { base, bits: depth_bits_of(internal_format), stencil, ds_data: cf.is_some_and(|c| c.is_depth_stencil()) }
    }

    /// The texel replacing `old` for unpacked pixel `p`.
    fn texel(&self, old: u32, p: u32) -> u32 {
        if !self.base.is_depth() {
            return unpack::to_base(p, self.base);
        }
        if self.ds_data {
            return unpack::ds_texel(p, self.stencil, self.bits);
        }
        let d = unpack::depth_from_f32(p, self.bits);
        if self.stencil {
            d | (old & !DS_DEPTH_MASK)
        } else {
            d
        }
    }
}

/// Unpacked pixels → stored texels of a new level.
fn to_level(raw: &[u32], store: Store) -> GlResult<Vec<u32>> {
    let mut v = Vec::new();
    v.try_reserve_exact(raw.len()).map_err(|_| ErrorCode::OutOfMemory)?;
    v.extend(raw.iter().map(|&p| store.texel(0, p)));
    Ok(v)
}

/// A level's stored height: 1 for 1D images (no border rows).
fn stored_height(dims: u8, h: i32) -> u32 {
    if dims == 1 {
        1
    } else {
        h as u32
    }
}

/// GENERATE_MIPMAP: rebuild levels base+1..=q of `face` from the base level.
pub(crate) fn regenerate(obj: &mut TextureObject, face: usize) {
    let b = obj.params.base_level as usize;
    let Some(base) = obj.level(face, b).cloned() else { return };
    let max = obj.params.max_level as usize;
    for (k, l) in mipmap::generate(&base).into_iter().enumerate() {
        let lv = b + 1 + k;
        if lv > max || lv >= MAX_LEVELS {
            break;
        }
        obj.faces[face][lv] = Some(Arc::new(l));
    }
}

impl Context {
    pub(crate) fn exec_tex_image(&mut self, img: &TexImage) -> GlResult {
        let (t, level, base, fits) = img.validate()?;
        let height = stored_height(img.dims, img.height);
        let header = |texels| Level {
            width: img.width as u32,
            height,
            border: img.border as u32,
            internal_format: img.internal_format,
            base,
            texels,
        };
        match t {
            ImageTarget::Proxy(pt) => {
                let slot = &mut self.textures.proxies[pt.index()].faces[0][level];
                *slot = if fits { Some(Arc::new(header(Vec::new()))) } else { None };
                Ok(())
            }
            ImageTarget::Object { target, face } => {
                if !fits {
                    return Err(ErrorCode::InvalidValue);
                }
                let n = img.width as usize * height as usize;
                let store = Store::new(base, img.internal_format, client_format(img.format, img.ty).ok().as_ref());
                let texels = match &img.pixels {
                    Pixels::Short => return Err(ErrorCode::InvalidOperation),
                    Pixels::Invalid => return Err(ErrorCode::InvalidOperation),
                    Pixels::Data(raw) if raw.len() == n => to_level(raw, store)?,
                    Pixels::Data(_) => return Err(ErrorCode::InvalidOperation),
                    Pixels::Null => {
                        let mut v = Vec::new();
                        v.try_reserve_exact(n).map_err(|_| ErrorCode::OutOfMemory)?;
                        v.resize(n, if base.is_depth() { 0 } else { unpack::to_base(0, base) });
                        v
                    }
                };
                self.put_level(target, face, level, header(texels))
            }
        }
    }

    /// Store a new image at `level` of `face` of the bound `target` object (and regenerate
    /// the mipmaps below it when GENERATE_MIPMAP asks).
    fn put_level(&mut self, target: Target, face: usize, level: usize, l: Level) -> GlResult {
        let o = self.bound_mut(target)?;
        o.faces[face][level] = Some(Arc::new(l));
        if o.params.generate_mipmap && level == o.params.base_level as usize {
            regenerate(o, face);
        }
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    /// The base format and internal format of a defined level of the bound object.
    fn level_format(&mut self, target: Target, face: usize, level: usize) -> GlResult<(BaseFormat, i32)> {
        let l = self.bound_mut(target)?.level(face, level).ok_or(ErrorCode::InvalidOperation)?;
        Ok((l.base, l.internal_format))
    }

    /// Check a sub-rectangle against the level: (level, stored x0, stored y0).
    #[allow(clippy::too_many_arguments)]
    fn sub_region(&mut self, target: Target, face: usize, level: usize, xo: i32, yo: i32, w: i32, h: i32, dims: u8) -> GlResult<(usize, usize)> {
        let o = self.bound_mut(target)?;
        let l = o.level(face, level).ok_or(ErrorCode::InvalidOperation)?;
        let b = l.border as i64;
        let (lw, lh) = (l.width as i64, l.height as i64);
        let (xo, w) = (xo as i64, w as i64);
        if w < 0 || h < 0 || xo < -b || xo + w > lw - b {
            return Err(ErrorCode::InvalidValue);
        }
        if dims == 1 {
            return Ok(((xo + b) as usize, 0));
        }
        let (yo, h) = (yo as i64, h as i64);
        if yo < -b || yo + h > lh - b {
            return Err(ErrorCode::InvalidValue);
        }
        Ok(((xo + b) as usize, (yo + b) as usize))
    }

    /// Write texels, each `conv(old texel, raw)`, into a defined level (TexSubImage,
    /// CopyTexSubImage).
    #[allow(clippy::too_many_arguments)]
    fn write_sub(&mut self, target: Target, face: usize, level: usize, x0: usize, y0: usize, w: usize, h: usize, raw: &[u32], conv: impl Fn(u32, u32) -> u32) -> GlResult {
        let o = self.bound_mut(target)?;
        let slot = o.faces[face][level].as_mut().ok_or(ErrorCode::InvalidOperation)?;
        // Copies only when a queued draw still holds this level.
        // Texels lent to the read framebuffer (copying from a framebuffer into a texture
        // it has attached: a feedback loop, undefined, §4.4.3) are not there to write.
        if slot.texels.len() < slot.width as usize * slot.height as usize {
            return Ok(());
        }
        let l = Arc::make_mut(slot);
        let lw = l.width as usize;
        for j in 0..h {
            for i in 0..w {
                let t = &mut l.texels[(y0 + j) * lw + x0 + i];
                *t = conv(*t, raw[j * w + i]);
            }
        }
        if o.params.generate_mipmap && level == o.params.base_level as usize {
            regenerate(o, face);
        }
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    pub(crate) fn exec_tex_sub_image(&mut self, s: &TexSubImage) -> GlResult {
        let ImageTarget::Object { target, face } = image_target(s.target, s.dims, false)? else { unreachable!() };
        let level = check_level(s.level)?;
        let cf = client_format(s.format, s.ty)?;
        let h = if s.dims == 1 { 1 } else { s.height };
        let (x0, y0) = self.sub_region(target, face, level, s.xoffset, s.yoffset, s.width, h, s.dims)?;
        let (base, ifmt) = self.level_format(target, face, level)?;
        format::check_depth_match(base, &cf)?;
        let raw = match &s.pixels {
            Pixels::Data(raw) => raw,
            Pixels::Null => return Ok(()),
            _ => return Err(ErrorCode::InvalidOperation),
        };
        if raw.len() != s.width as usize * h as usize {
            return Err(ErrorCode::InvalidOperation);
        }
        let store = Store::new(base, ifmt, Some(&cf));
        self.write_sub(target, face, level, x0, y0, s.width as usize, h as usize, raw, |old, p| store.texel(old, p))
    }

    /// The depth buffer rectangle at window (x, y) of the read framebuffer, bottom row first,
    /// as stored values of `bits` bits (`stencil`: DEPTH_STENCIL texels, the stencil index
    /// in the top 8 bits); pixels outside the framebuffer read 0. INVALID_OPERATION without
    /// a depth buffer (§3.8.2), or without a stencil buffer for DEPTH_STENCIL
    /// (EXT_packed_depth_stencil).
    fn read_depth_rect(&mut self, x: i32, y: i32, w: usize, h: usize, bits: u32, stencil: bool) -> GlResult<Vec<u32>> {
        self.check_read_framebuffer(false)?;
        self.with_read_target(|c| {
            if !c.fb.has_depth() || (stencil && !c.fb.has_stencil()) {
                return Err(ErrorCode::InvalidOperation);
            }
            let mut v = Vec::new();
            v.try_reserve_exact(w * h).map_err(|_| ErrorCode::OutOfMemory)?;
            let (fw, fh, fb_bits) = (c.fb.width() as i64, c.fb.height() as i64, c.fb.depth_bits());
            for j in 0..h as i64 {
                for i in 0..w as i64 {
                    let (px, py) = (x as i64 + i, y as i64 + j);
                    let inside = px >= 0 && py >= 0 && px < fw && py < fh;
                    let at = (py * fw + px) as usize;
                    let d = if inside { c.fb.depth.get(at).copied().unwrap_or(0) } else { 0 };
                    let s = if inside && stencil { c.fb.stencil.get(at).copied().unwrap_or(0) as u32 } else { 0 };
                    v.push(unpack::convert_depth(d, fb_bits, bits) | s << 24);
                }
            }
            Ok(v)
        })
    }

    /// The colour buffer rectangle at window (x, y) as RGBA8, bottom row first; pixels
    /// outside the framebuffer read 0. The deferred queue was flushed (CopyTex* need the framebuffer).
    fn read_color_rect(&mut self, x: i32, y: i32, w: usize, h: usize) -> GlResult<Vec<u32>> {
        self.check_pixel_read(true)?;
        self.with_read_target(|c| c.read_color_rect_from_target(x, y, w, h))
    }

    /// [`Self::read_color_rect`] once the read framebuffer is `self.fb`.
    fn read_color_rect_from_target(&self, x: i32, y: i32, w: usize, h: usize) -> GlResult<Vec<u32>> {
        let mut v = Vec::new();
        v.try_reserve_exact(w * h).map_err(|_| ErrorCode::OutOfMemory)?;
        let (fw, fh) = (self.fb.width() as i64, self.fb.height() as i64);
        for j in 0..h as i64 {
            for i in 0..w as i64 {
                let (px, py) = (x as i64 + i, y as i64 + j);
                let inside = px >= 0 && py >= 0 && px < fw && py < fh;
                // A 16-bit or float buffer's colour converts as fragment colours do
                // (textures hold 8 bits per channel).
                let i = (py * fw + px) as usize;
                v.push(match self.fb.wide.get(i) {
                    _ if !inside => 0,
                    Some(w) => crate::framebuffer::wide::to_rgba8(*w),
                    None => self.fb.color[i],
                });
            }
        }
        Ok(v)
    }

    pub(crate) fn exec_copy_tex(&mut self, c: &CopyTex) -> GlResult {
        let ImageTarget::Object { target, face } = image_target(c.target, c.dims, false)? else { unreachable!() };
        let level = check_level(c.level)?;
        let h = if c.dims == 1 { 1 } else { c.height };
        if c.sub {
            let (x0, y0) = self.sub_region(target, face, level, c.xoffset, c.yoffset, c.width, h, c.dims)?;
            let (base, ifmt) = self.level_format(target, face, level)?;
            let (w, hh) = (c.width as usize, h as usize);
            if base.is_depth() {
                let raw = self.read_depth_rect(c.x, c.y, w, hh, depth_bits_of(ifmt), has_stencil_of(ifmt))?;
                return self.write_sub(target, face, level, x0, y0, w, hh, &raw, |_, v| v);
            }
            let raw = self.read_color_rect(c.x, c.y, w, hh)?;
            let store = Store::new(base, ifmt, None);
            return self.write_sub(target, face, level, x0, y0, w, hh, &raw, |old, p| store.texel(old, p));
        }
        if (1..=4).contains(&c.internal_format) {
            return Err(ErrorCode::InvalidEnum);
        }
        let base = format::base_format(c.internal_format)?;
        check_depth_target(ImageTarget::Object { target, face }, base)?;
        let h2 = if c.dims == 1 { 2 * c.border } else { c.height };
        if !check_size(ImageTarget::Object { target, face }, level, c.width, h2, c.border)? {
            return Err(ErrorCode::InvalidValue);
        }
        if base.is_depth() {
            // Depth values move as integers (no float round trip that could lose one step).
            let bits = depth_bits_of(c.internal_format);
            let border = c.border.max(0) as u32;
            let texels = self.read_depth_rect(c.x, c.y, c.width as usize, h as usize, bits, has_stencil_of(c.internal_format))?;
            let l = Level { width: c.width as u32, height: stored_height(c.dims, h2.max(1)), border, internal_format: c.internal_format, base, texels };
            return self.put_level(target, face, level, l);
        }
        let raw = self.read_color_rect(c.x, c.y, c.width as usize, h as usize)?;
        let img = TexImage {
            dims: c.dims,
            target: c.target,
            level: c.level,
            internal_format: c.internal_format,
            width: c.width,
            height: h2.max(1),
            border: c.border,
            format: gl::RGBA,
            ty: gl::UNSIGNED_BYTE,
            pixels: Pixels::Data(raw),
        };
        self.exec_tex_image(&img)
    }

    // ----- API entry points that build commands

    /// Unpack client pixels for an image command; `Invalid` when the format/type is bad.
    fn unpack_pixels(&self, w: i32, h: i32, format: u32, ty: u32, data: Option<&[u8]>) -> Pixels {
        let Ok(cf) = client_format(format, ty) else { return Pixels::Invalid };
        match data {
            None => Pixels::Null,
            Some(d) => match unpack::unpack(d, w, h, &cf, &self.client.pixel.unpack) {
                Some(v) => Pixels::Data(v),
                None => Pixels::Short,
            },
        }
    }

    /// The bytes of client memory glTexImage / glTexSubImage read for a `width` × `height`
    /// image (height 1 for 1D) under the current unpack state; None for a bad format/type,
    /// negative sizes or overflow (the C layer then passes an empty slice).
    pub fn tex_image_unpack_size(&self, width: i32, height: i32, format: u32, ty: u32) -> Option<usize> {
        unpack::required_len(&self.client.pixel.unpack, width, height, format, ty)
    }

    /// glTexImage1D (`height` ignored: pass 1) and glTexImage2D. `data` None is a NULL
    /// pointer; otherwise it must hold [`Context::tex_image_unpack_size`] bytes.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_image(&mut self, dims: u8, target: u32, level: i32, internal_format: i32, width: i32, height: i32, border: i32, format: u32, ty: u32, data: Option<&[u8]>) {
        let height = if dims == 1 { 2 * border.clamp(0, 1) } else { height };
        let mut img = TexImage { dims, target, level, internal_format, width, height, border, format, ty, pixels: Pixels::Invalid };
        // Unpack only what could be stored (this also bounds the allocation).
        let ok = matches!(img.validate(), Ok((ImageTarget::Object { .. }, _, _, true)));
        if ok {
            let rows = if dims == 1 { 1 } else { height };
            img.pixels = self.unpack_pixels(width, rows, format, ty, data);
        }
        let proxy = matches!(image_target(target, dims, true), Ok(ImageTarget::Proxy(_)));
        let cmd = crate::Cmd::TexImage(Arc::new(img));
        if proxy {
            self.execute(cmd);
        } else {
            self.submit(cmd);
        }
    }

    /// glTexSubImage1D (yoffset 0, height 1) and glTexSubImage2D.
    #[allow(clippy::too_many_arguments)]
    pub fn tex_sub_image(&mut self, dims: u8, target: u32, level: i32, xoffset: i32, yoffset: i32, width: i32, height: i32, format: u32, ty: u32, data: Option<&[u8]>) {
        let height = if dims == 1 { 1 } else { height };
        // Larger than any level can be: not unpacked (the command then fails its checks).
        let limit = MAX_TEXTURE_SIZE as i32 + 2;
        let small = (0..=limit).contains(&width) && (0..=limit).contains(&height);
        let pixels = if small { self.unpack_pixels(width, height, format, ty, data) } else { Pixels::Invalid };
        let s = TexSubImage { dims, target, level, xoffset, yoffset, width, height, format, ty, pixels };
        self.submit(crate::Cmd::TexSubImage(Arc::new(s)));
    }

}
