//! The drawing target of framebuffer objects (see `api/framebuffers.rs`, "The drawing
//! target"): assembling a framebuffer object's attachments into `Context::fb` and putting
//! them back, parking, the read target, and completeness (§4.4.4).
//!
//! Attachments of different sizes (ARB_framebuffer_object §4.4.1) make a framebuffer of
//! their intersection: an image of exactly that size moves in and out, a larger one has its
//! bottom-left part copied in and written back (pixels outside the intersection are kept).
//!
//! Texture images move too: an RGBA level, or a depth level, of exactly the framebuffer's
//! size and without a border lends its texel vector to the framebuffer and gets it back
//! when the framebuffer stops being the target — no copy, whatever the size (a 4096²
//! shadow map bound and unbound twice a frame, as MuJoCo does, used to copy 64 MiB each
//! way). A DEPTH_STENCIL level moves as it is when its stencil bits are all zero and it is
//! not the stencil attachment (its texels are then depth values already); as the stencil
//! attachment too, its stencil bytes are split off into the stencil plane and merged back.
//! While out, the level's texel vector is empty: the level is incomplete to the sampler
//! (`TextureObject::sampled_levels`), which is how a feedback loop (sampling the texture
//! being drawn into, §4.4.3: undefined results) reads; every command that reads or writes
//! texture images runs parked (`api/framebuffers.rs`), so it finds the texels at home.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::framebuffer::parts::Parts;
use crate::framebuffer::{ColorFormat, FbConfig, Framebuffer};
use crate::gl_enums as gl;
use crate::state::framebuffers::{self as fbs, Attachment, ImageInfo, RbKind};
use crate::texture::BaseFormat;
use std::sync::Arc;
use crate::state::dirty::Dirty;

pub(crate) fn empty_fb() -> Framebuffer {
    Framebuffer::new(0, 0, FbConfig::default())
}

/// The colour format a texture image of base format `b` renders with.
fn texture_color_format(b: BaseFormat) -> ColorFormat {
    if b == BaseFormat::Rgb {
        ColorFormat::Rgb8
    } else {
        ColorFormat::Rgba8
    }
}

/// A rendered RGBA8 colour as a texel of base format `b` (the components the base format
/// keeps, Table 3.20's expansion: L = R, I = R).
fn to_texel(b: BaseFormat, p: u32) -> u32 {
    let [r, g, bl, a] = p.to_le_bytes();
    u32::from_le_bytes(match b {
        BaseFormat::Alpha => [0, 0, 0, a],
        BaseFormat::Luminance => [r, r, r, 255],
        BaseFormat::LuminanceAlpha => [r, r, r, a],
        BaseFormat::Intensity => [r, r, r, r],
        BaseFormat::Rgb => [r, g, bl, 255],
        // A depth texture is never a colour attachment (incomplete, §4.4.4.1).
        BaseFormat::Rgba | BaseFormat::Depth => [r, g, bl, a],
    })
}

impl Context {
    // ----- the drawing target

    /// The window framebuffer (wherever it is).
    pub(crate) fn window_fb_mut(&mut self) -> &mut Framebuffer {
        match self.fbo.window.as_mut() {
            Some(w) => w,
            None => &mut self.fb,
        }
    }

    /// Make `Context::fb` the framebuffer `want` (0: the window; an incomplete object gives
    /// an empty placeholder), putting the current one's images back home.
    pub(crate) fn switch_target(&mut self, want: u32) {
        if self.fbo.current == want {
            return;
        }
        self.flush_deferred();
        let old = std::mem::replace(&mut self.fb, empty_fb());
        let planes = std::mem::take(&mut self.fbo.planes);
        if self.fbo.current == 0 {
            self.fbo.window = Some(old);
        } else if self.fbo.assembled {
            self.scatter(self.fbo.current, std::iter::once(old).chain(planes).collect());
        }
        self.fbo.assembled = false;
        if want == 0 {
            self.fb = self.fbo.window.take().unwrap_or_else(empty_fb);
        } else if self.fbo_status(want) == gl::FRAMEBUFFER_COMPLETE {
            let mut fbs = self.gather(want).into_iter();
            self.fb = fbs.next().unwrap_or_else(empty_fb);
            self.fbo.planes = fbs.collect();
            self.fbo.assembled = true;
        }
        self.fbo.current = want;
        self.touch(Dirty::FRAMEBUFFER);
    }

    /// Run `f` with every image home and the window as the target, then make the draw
    /// framebuffer (as bound after `f`) the target again.
    pub(crate) fn with_parked<R>(&mut self, f: impl FnOnce(&mut Context) -> R) -> R {
        self.switch_target(0);
        let r = f(self);
        let d = self.fbo.table.draw;
        self.switch_target(d);
        r
    }

    /// Run `f` with the read framebuffer as `Context::fb`, then go back to the target before
    /// (which is the window inside [`Context::with_parked`]).
    pub(crate) fn with_read_target<R>(&mut self, f: impl FnOnce(&mut Context) -> R) -> R {
        let (prev, r) = (self.fbo.current, self.fbo.table.read);
        self.switch_target(r);
        let out = f(self);
        self.switch_target(prev);
        out
    }

    /// INVALID_FRAMEBUFFER_OPERATION unless the draw framebuffer is complete (§4.4.4.4).
    pub(crate) fn check_draw_framebuffer(&self) -> GlResult {
        if self.fbo.table.draw == 0
            || (self.fbo.current == self.fbo.table.draw && self.fbo.assembled)
        {
            Ok(())
        } else {
            Err(ErrorCode::InvalidFramebufferOperation)
        }
    }

    /// INVALID_FRAMEBUFFER_OPERATION unless the read framebuffer is complete; for colour
    /// reads (`color`) INVALID_OPERATION when its read buffer is NONE (§4.3.2).
    pub(crate) fn check_read_framebuffer(&self, color: bool) -> GlResult {
        let r = self.fbo.table.read;
        if r == 0 {
            return Ok(());
        }
        if self.fbo_status(r) != gl::FRAMEBUFFER_COMPLETE {
            return Err(ErrorCode::InvalidFramebufferOperation);
        }
        if color
            && self
                .fbo
                .table
                .framebuffer(r)
                .is_some_and(|f| f.read_buffer == gl::NONE)
        {
            return Err(ErrorCode::InvalidOperation);
        }
        Ok(())
    }

    /// [`Context::check_read_framebuffer`] for glReadPixels and glCopyTex*: they are also
    /// INVALID_OPERATION from a multisample read framebuffer (ARB_framebuffer_object §4.3.2,
    /// §3.8.2; resolve with glBlitFramebuffer first).
    pub(crate) fn check_pixel_read(&self, color: bool) -> GlResult {
        self.check_read_framebuffer(color)?;
        if self.fbo_samples(self.fbo.table.read) > 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        Ok(())
    }

    /// SAMPLES of the draw framebuffer as assembled (0: single-sample, the window, or
    /// incomplete).
    pub(crate) fn draw_samples(&self) -> u32 {
        if self.fbo.planes.is_empty() || self.fbo.current != self.fbo.table.draw {
            0
        } else {
            self.fbo.planes.len() as u32 + 1
        }
    }

    /// SAMPLES of framebuffer object `name` (0 for the window, a single-sample or an
    /// incomplete one): its first image's.
    pub(crate) fn fbo_samples(&self, name: u32) -> u32 {
        let Some(f) = self.fbo.table.framebuffer(name) else { return 0 };
        if self.fbo_status(name) != gl::FRAMEBUFFER_COMPLETE {
            return 0;
        }
        [f.color, f.depth, f.stencil].into_iter().find_map(|a| self.image_info(a)).map_or(0, |i| i.samples)
    }

    /// What completeness needs to know about an attached image.
    fn image_info(&self, a: Attachment) -> Option<ImageInfo> {
        match a {
            Attachment::None => None,
            Attachment::Renderbuffer(n) => {
                let rb = self.fbo.table.renderbuffer(n)?;
                let k = rb.kind?;
                Some(ImageInfo {
                    width: rb.width,
                    height: rb.height,
                    color: matches!(k, RbKind::Color { .. }),
                    depth: k.has_depth(),
                    stencil: k.has_stencil(),
                    samples: rb.samples,
                })
            }
            Attachment::Texture {
                name,
                target,
                face,
                level,
            } => {
                let l = self.textures.get(name, target)?.level(face, level)?;
                // Every colour base format of Table 3.15 is colour-renderable, DEPTH_COMPONENT
                // depth-renderable (ARB_framebuffer_object §4.4.4).
                let depth = l.base.is_depth();
                Some(ImageInfo {
                    width: l.inner_width(),
                    height: l.inner_height(),
                    color: !depth,
                    depth,
                    // DEPTH_STENCIL is stencil-renderable too.
                    stencil: l.has_stencil(),
                    samples: 0,
                })
            }
        }
    }

    /// glCheckFramebufferStatus's answer for framebuffer `name` (0: the window, complete,
    /// as Mesa's OSMesa reports it).
    pub(crate) fn fbo_status(&self, name: u32) -> u32 {
        match self.fbo.table.framebuffer(name) {
            _ if name == 0 => gl::FRAMEBUFFER_COMPLETE,
            None => gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
            Some(f) => fbs::status(f, |a| self.image_info(a)),
        }
    }

    /// Move framebuffer `name`'s images into `Framebuffer`s (it is complete) of their
    /// intersection's size: one, or one per sample of a multisample framebuffer.
    fn gather(&mut self, name: u32) -> Vec<Framebuffer> {
        let Some(f) = self.fbo.table.framebuffer(name).cloned() else { return vec![empty_fb()] };
        let infos: Vec<ImageInfo> = [f.color, f.depth, f.stencil].into_iter().filter_map(|a| self.image_info(a)).collect();
        let Some((w, h)) = infos.iter().map(|i| (i.width, i.height)).reduce(|a, b| (a.0.min(b.0), a.1.min(b.1))) else { return vec![empty_fb()] };
        let np = infos.first().map_or(1, |i| i.samples.max(1)) as usize;
        (0..np).map(|k| self.gather_plane(&f, k, np, w, h)).collect()
    }

    /// Plane `k` of `np` of framebuffer object `f`'s images, `w × h`.
    fn gather_plane(&mut self, f: &fbs::FramebufferObject, k: usize, np: usize, w: u32, h: u32) -> Framebuffer {
        let mut p = Parts { width: w, height: h, ..Default::default() };
        let (w, h) = (w as usize, h as usize);
        match f.color {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    p.format = if rb.kind == Some(RbKind::Color { alpha: false }) { ColorFormat::Rgb8 } else { ColorFormat::Rgba8 };
                    p.color = take_plane(&mut rb.color, k, np, rb.width as usize, rb.height as usize, w, h);
                }
            }
            Attachment::Texture { name, target, face, level } => {
                if let Some(l) = self.textures.get(name, target).and_then(|o| o.level(face, level)) {
                    p.format = texture_color_format(l.base);
                    // An RGBA texel is the colour buffer's value (`to_texel`): moved.
                    let movable = np == 1 && l.base == BaseFormat::Rgba && fits(l, w, h);
                    p.color = if movable { self.take_texels(name, target, face, level) } else { read_texels(l, w, h, |t| t) };
                }
            }
            Attachment::None => {}
        }
        let mut stencil_done = false;
        match f.depth {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    p.depth_bits = rb.kind.map_or(0, |k| k.sizes()[4]);
                    p.depth = take_plane(&mut rb.depth, k, np, rb.width as usize, rb.height as usize, w, h);
                }
            }
            Attachment::Texture { name, target, face, level } => {
                // A depth texture's texels are the depth buffer's values already (a
                // DEPTH_STENCIL texel's low 24 bits).
                if let Some(l) = self.textures.get(name, target).and_then(|o| o.level(face, level)) {
                    p.depth_bits = l.depth_bits();
                    let mask = l.depth_mask();
                    let both = f.stencil == f.depth;
                    let movable = np == 1 && fits(l, w, h) && (mask == u32::MAX || both || stencil_clear(&l.texels, mask));
                    if movable {
                        let mut v = self.take_texels(name, target, face, level);
                        if mask != u32::MAX && both {
                            p.stencil_bits = 8;
                            p.stencil = v.iter().map(|&t| (t >> 24) as u8).collect();
                            v.iter_mut().for_each(|t| *t &= mask);
                            stencil_done = true;
                        }
                        p.depth = v;
                    } else {
                        p.depth = read_texels(l, w, h, |t| t & mask);
                    }
                }
            }
            Attachment::None => {}
        }
        match f.stencil {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    p.stencil_bits = 8;
                    p.stencil = take_plane(&mut rb.stencil, k, np, rb.width as usize, rb.height as usize, w, h);
                }
            }
            Attachment::Texture { .. } if stencil_done => {}
            Attachment::Texture { name, target, face, level } => {
                // Only a DEPTH_STENCIL texture is stencil-renderable (`image_info`).
                if let Some(l) = self.textures.get(name, target).and_then(|o| o.level(face, level)) {
                    p.stencil_bits = 8;
                    p.stencil = read_texels(l, w, h, |t| (t >> 24) as u8);
                }
            }
            Attachment::None => {}
        }
        Framebuffer::from_parts(p)
    }

    /// Put the images of `fbs` (assembled from framebuffer `name` by [`Context::gather`])
    /// back home.
    fn scatter(&mut self, name: u32, fbs: Vec<Framebuffer>) {
        let Some(f) = self.fbo.table.framebuffer(name).cloned() else { return };
        let np = fbs.len();
        for (k, fb) in fbs.into_iter().enumerate() {
            self.scatter_plane(&f, k, np, fb);
        }
    }

    fn scatter_plane(&mut self, f: &fbs::FramebufferObject, k: usize, np: usize, fb: Framebuffer) {
        let p = fb.into_parts();
        let (w, h) = (p.width as usize, p.height as usize);
        match f.color {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    put_plane(&mut rb.color, k, np, rb.width as usize, rb.height as usize, p.color, w, h);
                }
            }
            Attachment::Texture { name, target, face, level } => {
                if let Err(c) = self.put_texels(name, target, face, level, w, h, p.color) {
                    self.write_texels(name, target, face, level, w, h, &c, |base, _, _, c| to_texel(base, c))
                }
            }
            Attachment::None => {}
        }
        match f.depth {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    put_plane(&mut rb.depth, k, np, rb.width as usize, rb.height as usize, p.depth, w, h);
                }
            }
            Attachment::Texture { name, target, face, level } => {
                if let Err(d) = self.put_texels(name, target, face, level, w, h, p.depth) {
                    self.write_texels(name, target, face, level, w, h, &d, |_, mask, old, d| (old & !mask) | (d & mask))
                }
            }
            Attachment::None => {}
        }
        match f.stencil {
            Attachment::Renderbuffer(n) => {
                if let Some(rb) = self.fbo.table.renderbuffer_mut(n) {
                    put_plane(&mut rb.stencil, k, np, rb.width as usize, rb.height as usize, p.stencil, w, h);
                }
            }
            Attachment::Texture { name, target, face, level } => {
                self.write_texels(name, target, face, level, w, h, &p.stencil, |_, mask, old, s| (old & mask) | (s as u32) << 24)
            }
            Attachment::None => {}
        }
    }

    /// The texel vector of a level [`fits`] to move into a framebuffer (module note), taken
    /// out of the level. The derived state goes first: its samplers may hold the level, and
    /// a shared level would be copied to be taken.
    fn take_texels(&mut self, name: u32, target: crate::texture::Target, face: usize, level: usize) -> Vec<u32> {
        self.derived.fragment = None;
        let Some(slot) = self.textures.get_mut(name, target).and_then(|o| o.faces.get_mut(face)?.get_mut(level)?.as_mut()) else { return Vec::new() };
        std::mem::take(&mut Arc::make_mut(slot).texels)
    }

    /// Give a moved-out texel vector back to its level: `Err(v)` when the level's texels
    /// were not taken (they were copied, so `v` is to be written back) or the level
    /// changed size meanwhile.
    #[allow(clippy::too_many_arguments)]
    fn put_texels(&mut self, name: u32, target: crate::texture::Target, face: usize, level: usize, w: usize, h: usize, v: Vec<u32>) -> Result<(), Vec<u32>> {
        let Some(slot) = self.textures.get_mut(name, target).and_then(|o| o.faces.get_mut(face)?.get_mut(level)?.as_mut()) else { return Err(v) };
        if !slot.texels.is_empty() || !fits(slot, w, h) || v.len() != w * h {
            return Err(v);
        }
        Arc::make_mut(slot).texels = v;
        self.touch(Dirty::TEXTURE);
        Ok(())
    }

    /// Write the bottom-left `w × h` inner texels of a texture level attached to a
    /// framebuffer, each `put(base, depth mask, old texel, value)`; nothing when the level is gone or
    /// smaller (it changed while the framebuffer was bound elsewhere).
    #[allow(clippy::too_many_arguments)]
    fn write_texels<T: Copy>(&mut self, name: u32, target: crate::texture::Target, face: usize, level: usize, w: usize, h: usize, v: &[T], put: impl Fn(BaseFormat, u32, u32, T) -> u32) {
        let Some(slot) = self.textures.get_mut(name, target).and_then(|o| o.faces.get_mut(face)?.get_mut(level)?.as_mut()) else { return };
        // A level whose texels are out in a framebuffer (module note) is not written.
        if v.len() != w * h || w > slot.inner_width() as usize || h > slot.inner_height() as usize || slot.texels.len() < slot.width as usize * slot.height as usize {
            return;
        }
        let l = Arc::make_mut(slot);
        let (b, sw, base, mask) = (l.border as usize, l.width as usize, l.base, l.depth_mask());
        let vb = if l.height <= 1 { 0 } else { b };
        for y in 0..h {
            let row = &mut l.texels[(y + vb) * sw + b..][..w];
            for (t, &x) in row.iter_mut().zip(&v[y * w..(y + 1) * w]) {
                *t = put(base, mask, *t, x);
            }
        }
    }
}

/// Whether no texel has bits outside `mask` (a DEPTH_STENCIL level whose stencil bytes are
/// all zero): OR-folded a block at a time, so it vectorises and reads at memory speed.
fn stencil_clear(texels: &[u32], mask: u32) -> bool {
    texels.chunks(4096).all(|c| c.iter().fold(0, |a, &t| a | t) & !mask == 0)
}

/// A level whose texel vector is exactly a `w × h` framebuffer image: no border, its size.
fn fits(l: &crate::texture::Level, w: usize, h: usize) -> bool {
    l.border == 0 && l.width as usize == w && l.height as usize == h
}

/// The bottom-left `w × h` inner texels of a texture level, each through `f`.
fn read_texels<T>(l: &crate::texture::Level, w: usize, h: usize, f: impl Fn(u32) -> T) -> Vec<T> {
    let (b, sw) = (l.border as usize, l.width as usize);
    let vb = if l.height <= 1 { 0 } else { b };
    // Zeros for a level whose texels are out in another image (module note).
    (0..h).flat_map(|y| (0..w).map(move |x| (y + vb) * sw + b + x)).map(|i| f(l.texels.get(i).copied().unwrap_or(0))).collect::<Vec<T>>()
}

/// Plane `k` of the `np` planes of `sw × sh` values in `v`, its bottom-left `w × h` part:
/// [`take_region`] of a single-sample image, a copy of one plane of a multisample one.
fn take_plane<T: Copy>(v: &mut Vec<T>, k: usize, np: usize, sw: usize, sh: usize, w: usize, h: usize) -> Vec<T> {
    if np == 1 {
        return take_region(v, sw, sh, w, h);
    }
    let n = sw * sh;
    match v.get_mut(k * n..(k + 1) * n) {
        Some(plane) => {
            let mut part = plane.to_vec();
            take_region(&mut part, sw, sh, w, h)
        }
        None => Vec::new(),
    }
}

/// Put back what [`take_plane`] took.
#[allow(clippy::too_many_arguments)]
fn put_plane<T: Copy>(v: &mut Vec<T>, k: usize, np: usize, sw: usize, sh: usize, part: Vec<T>, w: usize, h: usize) {
    if np == 1 {
        return put_region(v, sw, sh, part, w, h);
    }
    let n = sw * sh;
    if let Some(plane) = v.get_mut(k * n..(k + 1) * n) {
        if part.len() != w * h || w > sw || h > sh {
            return;
        }
        for y in 0..h {
            plane[y * sw..][..w].copy_from_slice(&part[y * w..][..w]);
        }
    }
}

/// The bottom-left `w × h` part of an image of `sw × sh` values: the whole vector moved out
/// when it is that size, otherwise a copy (the image keeps its pixels).
fn take_region<T: Copy>(v: &mut Vec<T>, sw: usize, sh: usize, w: usize, h: usize) -> Vec<T> {
    if (sw, sh) == (w, h) || v.len() != sw * sh {
        return std::mem::take(v);
    }
    (0..h.min(sh)).flat_map(|y| v[y * sw..][..w.min(sw)].iter().copied()).collect()
}

/// Put back what [`take_region`] took.
fn put_region<T: Copy>(v: &mut Vec<T>, sw: usize, sh: usize, part: Vec<T>, w: usize, h: usize) {
    if v.is_empty() {
        *v = part;
        return;
    }
    if part.len() != w * h || w > sw || h > sh {
        return;
    }
    for y in 0..h {
        v[y * sw..][..w].copy_from_slice(&part[y * w..][..w]);
    }
}
