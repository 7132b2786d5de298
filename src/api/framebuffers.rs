//! Framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit, EXT_framebuffer_multisample,
//! ARB_framebuffer_object; GL 3.0 §4.4): the gl*Framebuffer* commands, their errors, and how
//! a framebuffer object becomes the drawing target (the gl*Renderbuffer* commands are
//! renderbuffers.rs).
//!
//! ## The drawing target
//! Every drawing, clearing and reading path works on `Context::fb`. While a framebuffer
//! object is bound for drawing its attachments are assembled into that `Framebuffer`
//! (`framebuffer/parts.rs`) and the window framebuffer (the OSMesa buffer) waits in
//! [`FboState::window`]: renderbuffer pixels move in and out, and so does a texture image
//! of the framebuffer's size (others are copied in and written back; `fbo_target.rs`), so
//! sampling the texture after the framebuffer stops being the target sees what was drawn
//! (render-to-texture). [`Context::switch_target`]
//! does the exchange, always after rendering what the deferred queue holds.
//!
//! Any command that changes an object a bound framebuffer may use (attachments, storage,
//! texture images, deletion) runs *parked* ([`Context::with_parked`]): the window is the
//! target while it runs, every image is home, and the draw framebuffer is assembled again
//! (or found incomplete) afterwards. Commands that read (glReadPixels, glCopyTex*,
//! glBlitFramebuffer) switch to the read framebuffer for the read ([`Context::with_read_target`]).
//!
//! ## Multisampling
//! A multisample renderbuffer (glRenderbufferStorageMultisample, samples 1..=MAX_SAMPLES = 4,
//! every request stored as 4 samples as llvmpipe does) keeps one plane per sample, and a
//! framebuffer of such images is assembled as one single-sample `Framebuffer` per sample:
//! plane 0 in `Context::fb`, the others in [`FboState::planes`] (`fbo_target.rs`). Every
//! command that writes the draw framebuffer acts on each plane: clears, masks, scissor,
//! the depth and stencil tests and blending per plane; primitives are rasterized once per
//! plane, with GL_MULTISAMPLE enabled moved so that sample k's position (llvmpipe's
//! standard 4-sample pattern, [`SAMPLE_POSITIONS`]) lands on the pixel centre: coverage and
//! depth are those of the sample, while colours, texture coordinates and fog are still
//! evaluated at the pixel centre (the planes are moved back, `raster/triangle.rs`), which
//! is what llvmpipe's shade-once multisampling computes. Lines and points are then
//! rectangles and squares (§3.4.4, §3.3.3). With GL_MULTISAMPLE disabled each plane gets
//! the single-sample rasterization (§3.2.1: all samples take the fragment's values).
//! glBlitFramebuffer resolves (the average of the samples, rounded as llvmpipe, `blit.rs`);
//! glReadPixels and glCopyTex* from a multisample read framebuffer are INVALID_OPERATION
//! (ARB_framebuffer_object §4.3.2). The window (the OSMesa buffer) stays single-sample.
//!
//! What ARB_framebuffer_object adds to EXT is here too:
//! attachments of different sizes (their intersection, `fbo_target.rs`), glReadPixels of
//! DEPTH_STENCIL / UNSIGNED_INT_24_8, INVALID_OPERATION from binding a name never generated
//! (the EXT entry points keep EXT's rule: the bind creates it), glAccum refused while the draw
//! and read framebuffers differ, the TEXTURE_*_TYPE queries. glDrawPixels and glCopyPixels,
//! whose DEPTH_STENCIL forms ARB also defines, do not exist in glemu at all.
//!
//! None of these commands is compiled into a display list (ARB_framebuffer_object, "Additions
//! to Chapter 5"): they execute at once, and inside glBegin/glEnd they are INVALID_OPERATION.

use crate::context::Context;
use crate::error::{ErrorCode, GlResult};
use crate::framebuffer::Framebuffer;
use crate::gl_enums as gl;
use crate::state::framebuffers::{
    self as fbs, Attachment, FramebufferTable, Point,
};
use crate::state::Got;
use crate::texture::{BaseFormat, Target};
use crate::state::dirty::Dirty;

/// Framebuffer objects and the drawing target's bookkeeping.
#[derive(Debug, Default)]
pub struct FboState {
    pub table: FramebufferTable,
    /// The window framebuffer while `Context::fb` holds something else.
    pub window: Option<Framebuffer>,
    /// What `Context::fb` is: 0 the window, n framebuffer object n.
    pub current: u32,
    /// `current` is an object whose (complete) attachments are in `Context::fb`; false for
    /// the window and for an incomplete object (then `fb` is an empty placeholder).
    pub assembled: bool,
    /// Samples 1.. of an assembled multisample framebuffer (sample 0 is `Context::fb`);
    /// empty otherwise.
    pub planes: Vec<Framebuffer>,
}

/// llvmpipe's 4-sample positions within a pixel (glGetMultisamplefv(GL_SAMPLE_POSITION) on
/// Mesa 22.3.6), sample k being plane k.
pub const SAMPLE_POSITIONS: [[f32; 2]; 4] = [[0.375, 0.125], [0.875, 0.375], [0.125, 0.625], [0.625, 0.875]];

/// Which bindings a framebuffer target names.
fn fb_target(t: u32) -> GlResult<(bool, bool)> {
    match t {
        gl::FRAMEBUFFER => Ok((true, true)),
        gl::DRAW_FRAMEBUFFER => Ok((true, false)),
        gl::READ_FRAMEBUFFER => Ok((false, true)),
        _ => Err(ErrorCode::InvalidEnum),
    }
}

impl Context {
    /// Detach every attachment `f` picks from the bound draw and read framebuffers.
    pub(crate) fn detach_from_bound(&mut self, f: impl Fn(Attachment) -> bool) {
        for fb in [self.fbo.table.draw, self.fbo.table.read] {
            if let Some(o) = self.fbo.table.framebuffer_mut(fb) {
                for p in [Point::Color0, Point::Depth, Point::Stencil] {
                    if f(o.get(p)) {
                        *o.slot(p) = Attachment::None;
                    }
                }
            }
        }
    }


    /// glGenFramebuffers: `out.len()` unused names (n < 0 → INVALID_VALUE).
    pub fn gen_framebuffers(&mut self, n: i32, out: &mut [u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        let names = self.fbo.table.gen_framebuffers((n as usize).min(out.len()));
        out[..names.len()].copy_from_slice(&names);
    }

    /// glDeleteFramebuffers: a bound framebuffer's bindings revert to the window (§4.4.1).
    pub fn delete_framebuffers(&mut self, n: i32, names: &[u32]) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        if n < 0 {
            return self.record(ErrorCode::InvalidValue);
        }
        for &name in names.iter().take(n as usize) {
            if name == 0 || !self.fbo.table.framebuffers.contains_key(&name) {
                continue;
            }
            let (d, r) = (self.fbo.table.draw == name, self.fbo.table.read == name);
            if d || r {
                self.bind_framebuffer_inner(d, r, 0);
            }
            self.with_parked(|c| c.fbo.table.framebuffers.remove(&name));
        }
    }

    /// glIsFramebuffer.
    pub fn is_framebuffer(&mut self, name: u32) -> bool {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return false;
        }
        self.fbo.table.framebuffer(name).is_some()
    }

    /// glBindFramebuffer (ARB_framebuffer_object §4.4.1): a name not from glGenFramebuffers
    /// (or deleted) is INVALID_OPERATION; each framebuffer keeps its own draw and read buffer.
    pub fn bind_framebuffer(&mut self, target: u32, name: u32) {
        self.bind_framebuffer_as(target, name, false);
    }

    /// glBindFramebufferEXT (EXT_framebuffer_object): any unused name creates an object.
    pub fn bind_framebuffer_ext(&mut self, target: u32, name: u32) {
        self.bind_framebuffer_as(target, name, true);
    }

    fn bind_framebuffer_as(&mut self, target: u32, name: u32, any_name: bool) {
        if self.in_begin() {
            return self.record(ErrorCode::InvalidOperation);
        }
        let (draw, read) = match fb_target(target) {
            Ok(t) => t,
            Err(e) => return self.record(e),
        };
        if name != 0 {
            if !any_name && !self.fbo.table.framebuffers.contains_key(&name) {
                return self.record(ErrorCode::InvalidOperation);
            }
            self.fbo.table.framebuffers.entry(name).or_insert(None).get_or_insert_with(Default::default);
        }
        self.bind_framebuffer_inner(draw, read, name);
    }

    fn bind_framebuffer_inner(&mut self, draw: bool, read: bool, name: u32) {
        self.with_parked(|c| {
            let t = &mut c.fbo.table;
            if draw && t.draw != name {
                // DRAW_BUFFER belongs to the framebuffer (§4.2.1): keep the old one's, load the new one's.
                let cur = c.st.color.draw_buffer;
                match t.framebuffer_mut(t.draw) {
                    Some(f) => f.draw_buffer = cur,
                    None => t.window_draw_buffer = cur,
                }
                let next = t
                    .framebuffer(name)
                    .map_or(t.window_draw_buffer, |f| f.draw_buffer);
                c.st.color.set_draw_buffer(next);
                t.draw = name;
            }
            if read && t.read != name {
                let cur = c.st.color.read_buffer;
                match t.framebuffer_mut(t.read) {
                    Some(f) => f.read_buffer = cur,
                    None => t.window_read_buffer = cur,
                }
                let next = t
                    .framebuffer(name)
                    .map_or(t.window_read_buffer, |f| f.read_buffer);
                c.st.color.set_read_buffer(next);
                t.read = name;
            }
        });
    }

    /// glDrawBuffer with a framebuffer object bound: NONE or COLOR_ATTACHMENT0 (§4.2.1).
    pub(crate) fn fbo_draw_buffer(&mut self, b: u32) -> GlResult {
        check_attachment_buffer(b)?;
        self.st.color.set_draw_buffer(b);
        let d = self.fbo.table.draw;
        self.set_buffer_of(d, |f| &mut f.draw_buffer, b);
        Ok(())
    }

    /// Set framebuffer `name`'s draw or read buffer (`field`) to `b`. The images of the
    /// drawing target depend only on the attachments and on completeness, so when the
    /// change leaves the completeness as it was the assembled target stays as it is; only
    /// a change of status (INCOMPLETE_DRAW_BUFFER / _READ_BUFFER, §4.4.4) runs parked.
    fn set_buffer_of(&mut self, name: u32, field: fn(&mut fbs::FramebufferObject) -> &mut u32, b: u32) {
        let before = self.fbo_status(name);
        let Some(f) = self.fbo.table.framebuffer_mut(name) else { return };
        let old = std::mem::replace(field(f), b);
        if self.fbo_status(name) == before {
            self.touch(Dirty::FRAMEBUFFER);
            return;
        }
        if let Some(f) = self.fbo.table.framebuffer_mut(name) {
            *field(f) = old;
        }
        self.with_parked(|c| {
            if let Some(f) = c.fbo.table.framebuffer_mut(name) {
                *field(f) = b;
            }
        });
    }

    /// glReadBuffer with a framebuffer object bound for reading.
    pub(crate) fn fbo_read_buffer(&mut self, b: u32) -> GlResult {
        check_attachment_buffer(b)?;
        self.st.color.set_read_buffer(b);
        let r = self.fbo.table.read;
        self.set_buffer_of(r, |f| &mut f.read_buffer, b);
        Ok(())
    }

    /// glCheckFramebufferStatus (0 with an error recorded).
    pub fn check_framebuffer_status(&mut self, target: u32) -> u32 {
        if self.in_begin() {
            self.record(ErrorCode::InvalidOperation);
            return 0;
        }
        match fb_target(target) {
            Ok((true, _)) => self.fbo_status(self.fbo.table.draw),
            Ok(_) => self.fbo_status(self.fbo.table.read),
            Err(e) => {
                self.record(e);
                0
            }
        }
    }

    /// The framebuffer object bound to `target` for an attachment command (INVALID_OPERATION
    /// when it is the window).
    fn attach_target(&self, target: u32) -> GlResult<u32> {
        if self.in_begin() {
            return Err(ErrorCode::InvalidOperation);
        }
        let (draw, _) = fb_target(target)?;
        let name = if draw {
            self.fbo.table.draw
        } else {
            self.fbo.table.read
        };
        if name == 0 {
            return Err(ErrorCode::InvalidOperation);
        }
        Ok(name)
    }

    fn set_attachment(&mut self, fb: u32, point: Option<Point>, a: Attachment) {
        self.with_parked(|c| {
            if let Some(f) = c.fbo.table.framebuffer_mut(fb) {
                match point {
                    Some(p) => *f.slot(p) = a,
                    None => {
                        f.depth = a;
                        f.stencil = a;
                    }
                }
            }
        });
    }

    /// glFramebufferRenderbuffer.
    pub fn framebuffer_renderbuffer(
        &mut self,
        target: u32,
        attachment: u32,
        rb_target: u32,
        rb: u32,
    ) {
        let r = (|| {
            let fb = self.attach_target(target)?;
            let p = Point::from_gl(attachment)?;
            if rb_target != gl::RENDERBUFFER {
                return Err(ErrorCode::InvalidEnum);
            }
            if rb != 0 && self.fbo.table.renderbuffer(rb).is_none() {
                return Err(ErrorCode::InvalidOperation);
            }
            Ok((fb, p))
        })();
        match r {
            Ok((fb, p)) => self.set_attachment(
                fb,
                p,
                if rb == 0 {
                    Attachment::None
                } else {
                    Attachment::Renderbuffer(rb)
                },
            ),
            Err(e) => self.record(e),
        }
    }

    /// glFramebufferTexture1D / 2D (`dims`), and 3D (`dims` 3: there are no 3D textures, so
    /// only texture 0 — detaching — is accepted) and glFramebufferTextureLayer (`dims` 0, same).
    pub fn framebuffer_texture(
        &mut self,
        dims: u8,
        target: u32,
        attachment: u32,
        textarget: u32,
        texture: u32,
        level: i32,
    ) {
        let r = (|| {
            let fb = self.attach_target(target)?;
            let p = Point::from_gl(attachment)?;
            if texture == 0 {
                return Ok((fb, p, Attachment::None));
            }
            if dims == 3 || dims == 0 {
                // No 3D or array texture exists: `texture` cannot name one.
                return Err(ErrorCode::InvalidOperation);
            }
            let crate::api::texture::ImageTarget::Object { target: t, face } =
                crate::api::texture::image_target(textarget, dims, false)?
            else {
                return Err(ErrorCode::InvalidEnum);
            };
            if self.textures.get(texture, t).is_none() {
                return Err(ErrorCode::InvalidOperation);
            }
            if level < 0 || level as usize >= crate::texture::object::MAX_LEVELS {
                return Err(ErrorCode::InvalidValue);
            }
            Ok((
                fb,
                p,
                Attachment::Texture {
                    name: texture,
                    target: t,
                    face,
                    level: level as usize,
                },
            ))
        })();
        match r {
            Ok((fb, p, a)) => self.set_attachment(fb, p, a),
            Err(e) => self.record(e),
        }
    }

    /// glGetFramebufferAttachmentParameteriv (§6.1.17).
    pub fn get_framebuffer_attachment_parameter(
        &mut self,
        target: u32,
        attachment: u32,
        pname: u32,
    ) -> Option<Got> {
        let r = self.attachment_parameter(target, attachment, pname);
        r.map_err(|e| self.record(e)).ok()
    }

    fn attachment_parameter(&self, target: u32, attachment: u32, pname: u32) -> GlResult<Got> {
        if self.in_begin() {
            return Err(ErrorCode::InvalidOperation);
        }
        let (draw, _) = fb_target(target)?;
        let name = if draw {
            self.fbo.table.draw
        } else {
            self.fbo.table.read
        };
        let Some(f) = self.fbo.table.framebuffer(name) else {
            return self.window_attachment_parameter(attachment, pname);
        };
        let a = match Point::from_gl(attachment)? {
            Some(p) => f.get(p),
            None if f.depth != f.stencil => return Err(ErrorCode::InvalidOperation),
            None => f.depth,
        };
        let sizes = match a {
            Attachment::None => {
                return match pname {
                    gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => Ok(Got::enum_(gl::NONE)),
                    gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => Ok(Got::int(0)),
                    _ => Err(ErrorCode::InvalidEnum),
                }
            }
            Attachment::Renderbuffer(n) => self
                .fbo
                .table
                .renderbuffer(n)
                .and_then(|r| r.kind)
                .map_or([0; 6], |k| k.sizes()),
            Attachment::Texture { .. } => match self.image_base(a) {
                Some(BaseFormat::Depth) => {
                    let (d, s) = self.image_depth_stencil_bits(a);
                    [0, 0, 0, 0, d, s]
                }
                Some(BaseFormat::Rgb) => [8, 8, 8, 0, 0, 0],
                Some(BaseFormat::Alpha) => [0, 0, 0, 8, 0, 0],
                Some(BaseFormat::Luminance) => [8, 0, 0, 0, 0, 0],
                Some(BaseFormat::LuminanceAlpha) => [8, 0, 0, 8, 0, 0],
                Some(BaseFormat::Intensity) => [8, 0, 0, 0, 0, 0],
                Some(BaseFormat::Rgba) => [8, 8, 8, 8, 0, 0],
                None => [0; 6],
            },
        };
        let tex = |what: u32| -> GlResult<Got> {
            let Attachment::Texture {
                target,
                face,
                level,
                ..
            } = a
            else {
                return Err(ErrorCode::InvalidEnum);
            };
            Ok(match what {
                gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL => Got::int(level as i64),
                gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE => {
                    Got::enum_(if target == Target::Cube {
                        gl::TEXTURE_CUBE_MAP_POSITIVE_X + face as u32
                    } else {
                        0
                    })
                }
                _ => Got::int(0),
            })
        };
        Ok(match pname {
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => {
                Got::enum_(if matches!(a, Attachment::Renderbuffer(_)) {
                    gl::RENDERBUFFER
                } else {
                    gl::TEXTURE
                })
            }
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => Got::int(a.name() as i64),
            gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL
            | gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE
            | gl::FRAMEBUFFER_ATTACHMENT_TEXTURE_LAYER => tex(pname)?,
            gl::FRAMEBUFFER_ATTACHMENT_RED_SIZE..=gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => {
                Got::int(sizes[(pname - gl::FRAMEBUFFER_ATTACHMENT_RED_SIZE) as usize] as i64)
            }
            gl::FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => {
                Got::enum_(if sizes[5] > 0 && sizes[4] == 0 {
                    gl::INDEX
                } else {
                    gl::UNSIGNED_NORMALIZED
                })
            }
            gl::FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => Got::enum_(gl::LINEAR),
            _ => return Err(ErrorCode::InvalidEnum),
        })
    }

    fn image_base(&self, a: Attachment) -> Option<BaseFormat> {
        let Attachment::Texture {
            name,
            target,
            face,
            level,
        } = a
        else {
            return None;
        };
        Some(self.textures.get(name, target)?.level(face, level)?.base)
    }

    /// The depth and stencil bits of an attached texture level.
    fn image_depth_stencil_bits(&self, a: Attachment) -> (u32, u32) {
        let Attachment::Texture { name, target, face, level } = a else { return (0, 0) };
        self.textures.get(name, target).and_then(|o| o.level(face, level)).map_or((0, 0), |l| (l.depth_bits(), if l.has_stencil() { 8 } else { 0 }))
    }

    /// The window's attachments (ARB_framebuffer_object §6.1.17): FRAMEBUFFER_DEFAULT for
    /// the colour buffer and for a depth or stencil buffer that exists, NONE otherwise.
    fn window_attachment_parameter(&self, attachment: u32, pname: u32) -> GlResult<Got> {
        let w = self.fbo.window.as_ref().unwrap_or(&self.fb);
        let bits = w.color_format().bits();
        let sizes = match attachment {
            gl::FRONT | gl::FRONT_LEFT | gl::BACK | gl::BACK_LEFT => {
                [bits[0], bits[1], bits[2], bits[3], 0, 0]
            }
            gl::DEPTH => [0, 0, 0, 0, w.depth_bits(), 0],
            gl::STENCIL => [0, 0, 0, 0, 0, w.stencil_bits()],
            _ if (gl::COLOR_ATTACHMENT0..=gl::COLOR_ATTACHMENT15).contains(&attachment)
                || matches!(
                    attachment,
                    gl::DEPTH_ATTACHMENT | gl::STENCIL_ATTACHMENT | gl::DEPTH_STENCIL_ATTACHMENT
                ) =>
            {
                return Err(ErrorCode::InvalidOperation)
            }
            _ => return Err(ErrorCode::InvalidEnum),
        };
        if sizes == [0; 6] {
            return match pname {
                gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => Ok(Got::enum_(gl::NONE)),
                gl::FRAMEBUFFER_ATTACHMENT_OBJECT_NAME => Ok(Got::int(0)),
                _ => Err(ErrorCode::InvalidEnum),
            };
        }
        Ok(match pname {
            gl::FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE => Got::enum_(gl::FRAMEBUFFER_DEFAULT),
            gl::FRAMEBUFFER_ATTACHMENT_RED_SIZE..=gl::FRAMEBUFFER_ATTACHMENT_STENCIL_SIZE => {
                Got::int(sizes[(pname - gl::FRAMEBUFFER_ATTACHMENT_RED_SIZE) as usize] as i64)
            }
            gl::FRAMEBUFFER_ATTACHMENT_COMPONENT_TYPE => Got::enum_(if attachment == gl::STENCIL {
                gl::INDEX
            } else {
                gl::UNSIGNED_NORMALIZED
            }),
            gl::FRAMEBUFFER_ATTACHMENT_COLOR_ENCODING => Got::enum_(gl::LINEAR),
            _ => return Err(ErrorCode::InvalidEnum),
        })
    }

    /// glGenerateMipmap (§3.8.8): levels base+1 … of the texture bound to `target` on the
    /// active unit, by the same box filter as GENERATE_MIPMAP (`texture/mipmap.rs`).
    pub fn generate_mipmap(&mut self, target: u32) {
        let r = (|| {
            if self.in_begin() {
                return Err(ErrorCode::InvalidOperation);
            }
            let t = crate::api::texture::object_target(target)?;
            let name = self.st.texunits[self.st.active_texture].bound[t.index()];
            let o = self
                .textures
                .get(name, t)
                .ok_or(ErrorCode::InvalidOperation)?;
            let b = o.params.base_level as usize;
            if t == Target::Cube {
                // Cube complete (§3.8.10): six square base images of one size and format.
                let first = o.level(0, b).ok_or(ErrorCode::InvalidOperation)?;
                let same = (0..6).all(|f| {
                    o.level(f, b).is_some_and(|l| {
                        l.width == first.width
                            && l.height == first.height
                            && l.width == l.height
                            && l.internal_format == first.internal_format
                    })
                });
                if !same {
                    return Err(ErrorCode::InvalidOperation);
                }
            }
            Ok((t, name))
        })();
        match r {
            Ok((t, name)) => self.with_parked(|c| {
                if let Some(o) = c.textures.get_mut(name, t) {
                    for face in 0..t.faces() {
                        crate::api::texture::image::regenerate(o, face);
                    }
                }
                c.touch(Dirty::TEXTURE);
            }),
            Err(e) => self.record(e),
        }
    }

    /// glGet of the framebuffer-object pnames.
    pub(crate) fn get_framebuffer_state(&self, pname: u32) -> Option<Got> {
        let t = &self.fbo.table;
        Some(match pname {
            gl::DRAW_FRAMEBUFFER_BINDING => Got::int(t.draw as i64),
            gl::READ_FRAMEBUFFER_BINDING => Got::int(t.read as i64),
            gl::RENDERBUFFER_BINDING => Got::int(t.renderbuffer as i64),
            gl::MAX_RENDERBUFFER_SIZE => Got::int(fbs::MAX_RENDERBUFFER_SIZE as i64),
            gl::MAX_COLOR_ATTACHMENTS => Got::int(fbs::MAX_COLOR_ATTACHMENTS as i64),
            gl::MAX_SAMPLES => Got::int(fbs::MAX_SAMPLES as i64),
            // An incomplete framebuffer object has no buffers to size (as Mesa reports).
            gl::RED_BITS
            | gl::GREEN_BITS
            | gl::BLUE_BITS
            | gl::ALPHA_BITS
            | gl::DEPTH_BITS
            | gl::STENCIL_BITS
                if self.check_draw_framebuffer().is_err() =>
            {
                Got::int(0)
            }
            _ => return None,
        })
    }
}

/// A draw or read buffer of a framebuffer object: NONE or COLOR_ATTACHMENT0; other colour
/// attachments are past MAX_COLOR_ATTACHMENTS (INVALID_VALUE), the window's buffers
/// INVALID_OPERATION, anything else INVALID_ENUM (§4.2.1).
fn check_attachment_buffer(b: u32) -> GlResult {
    match b {
        gl::NONE | gl::COLOR_ATTACHMENT0 => Ok(()),
        _ if (gl::COLOR_ATTACHMENT1..=gl::COLOR_ATTACHMENT15).contains(&b) => {
            Err(ErrorCode::InvalidValue)
        }
        gl::FRONT
        | gl::FRONT_LEFT
        | gl::FRONT_RIGHT
        | gl::BACK
        | gl::BACK_LEFT
        | gl::BACK_RIGHT
        | gl::LEFT
        | gl::RIGHT
        | gl::FRONT_AND_BACK
        | gl::AUX0
        | gl::AUX1
        | gl::AUX2
        | gl::AUX3 => Err(ErrorCode::InvalidOperation),
        _ => Err(ErrorCode::InvalidEnum),
    }
}
