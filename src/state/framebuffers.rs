//! Framebuffer and renderbuffer objects (EXT_framebuffer_object, the single-sample part of
//! ARB_framebuffer_object; GL 3.0 §4.4): the objects, their attachments, and the
//! completeness rules of ARB_framebuffer_object §4.4.4 (attachments may differ in size).
//!
//! A renderbuffer owns its pixels here while no bound framebuffer uses it; while one
//! does, the pixels are moved into the context's drawing `Framebuffer` (`api/framebuffers.rs`)
//! and moved back when that framebuffer stops being the target.
//!
//! A multisample renderbuffer (`samples` > 0) holds `samples` planes of `width × height`
//! values one after the other, plane k being sample k (see `api/framebuffers.rs`).

use crate::gl_enums as gl;
use crate::texture::Target;
use std::collections::HashMap;

/// The largest renderbuffer side (GL_MAX_RENDERBUFFER_SIZE): the same as the largest texture.
pub const MAX_RENDERBUFFER_SIZE: u32 = 4096;
/// GL_MAX_COLOR_ATTACHMENTS (EXT_framebuffer_object's minimum is 1).
pub const MAX_COLOR_ATTACHMENTS: u32 = 1;
/// GL_MAX_SAMPLES: llvmpipe's (Mesa 22.3.6), and the only count a multisample renderbuffer
/// gets ([`storage_samples`]).
pub const MAX_SAMPLES: u32 = 4;

/// The sample count storage gets for a requested `samples` (0..=MAX_SAMPLES): 0 stays
/// single-sample, every other request gets MAX_SAMPLES, as on Mesa 22.3.6 llvmpipe
/// (RENDERBUFFER_SAMPLES is 4 for 1, 2, 3 and 4); ARB_framebuffer_object §4.4.2.1 allows
/// any count not below the request.
pub fn storage_samples(samples: u32) -> u32 {
    if samples == 0 {
        0
    } else {
        MAX_SAMPLES
    }
}

/// What a renderbuffer's storage holds.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RbKind {
    /// RGBA8 storage; `alpha` false for RGB formats (alpha reads 1).
    Color { alpha: bool },
    /// `bits` of depth (16, 24 or 32).
    Depth { bits: u32 },
    /// 8 bits of stencil.
    Stencil,
    /// DEPTH24_STENCIL8.
    DepthStencil,
}

impl RbKind {
    /// The kind stored for a renderbuffer internal format (None: not renderable, INVALID_ENUM).
    /// Colour formats with other sizes are stored as 8 bits per channel (§4.4.2.1 lets the
    /// GL choose the resolution; the RENDERBUFFER_*_SIZE queries report what is kept).
    pub fn from_gl(f: u32) -> Option<RbKind> {
        Some(match f {
            gl::RGBA
            | gl::RGBA2
            | gl::RGBA4
            | gl::RGB5_A1
            | gl::RGBA8
            | gl::RGB10_A2
            | gl::RGBA12
            | gl::RGBA16 => RbKind::Color { alpha: true },
            gl::RGB
            | gl::R3_G3_B2
            | gl::RGB4
            | gl::RGB5
            | gl::RGB8
            | gl::RGB10
            | gl::RGB12
            | gl::RGB16 => RbKind::Color { alpha: false },
            gl::DEPTH_COMPONENT16 => RbKind::Depth { bits: 16 },
            gl::DEPTH_COMPONENT | gl::DEPTH_COMPONENT24 => RbKind::Depth { bits: 24 },
            gl::DEPTH_COMPONENT32 => RbKind::Depth { bits: 32 },
            gl::STENCIL_INDEX
            | gl::STENCIL_INDEX1
            | gl::STENCIL_INDEX4
            | gl::STENCIL_INDEX8
            | gl::STENCIL_INDEX16 => RbKind::Stencil,
            gl::DEPTH_STENCIL | gl::DEPTH24_STENCIL8 => RbKind::DepthStencil,
            _ => return None,
        })
    }
    /// Bits of red, green, blue, alpha, depth, stencil.
    pub fn sizes(self) -> [u32; 6] {
        match self {
            RbKind::Color { alpha } => [8, 8, 8, if alpha { 8 } else { 0 }, 0, 0],
            RbKind::Depth { bits } => [0, 0, 0, 0, bits, 0],
            RbKind::Stencil => [0, 0, 0, 0, 0, 8],
            RbKind::DepthStencil => [0, 0, 0, 0, 24, 8],
        }
    }
    pub fn has_depth(self) -> bool {
        matches!(self, RbKind::Depth { .. } | RbKind::DepthStencil)
    }
    pub fn has_stencil(self) -> bool {
        matches!(self, RbKind::Stencil | RbKind::DepthStencil)
    }
}

/// A renderbuffer object (§4.4.2.1). `color`, `depth`, `stencil` hold `width × height`
/// values when the kind has them (empty otherwise, and while lent to the drawing target).
#[derive(Clone, Debug)]
pub struct Renderbuffer {
    pub width: u32,
    pub height: u32,
    /// The internalformat as given (RENDERBUFFER_INTERNAL_FORMAT; RGBA initially).
    pub internal_format: u32,
    /// None until storage is allocated with a nonzero size (no image: attachment incomplete).
    pub kind: Option<RbKind>,
    /// RENDERBUFFER_SAMPLES: 0, or the number of planes the vectors hold.
    pub samples: u32,
    pub color: Vec<u32>,
    pub depth: Vec<u32>,
    pub stencil: Vec<u8>,
}

impl Default for Renderbuffer {
    fn default() -> Self {
        Renderbuffer {
            width: 0,
            height: 0,
            internal_format: gl::RGBA,
            kind: None,
            samples: 0,
            color: Vec::new(),
            depth: Vec::new(),
            stencil: Vec::new(),
        }
    }
}

impl Renderbuffer {
    /// New storage of `samples` planes (0: one; contents undefined by the spec, zero here).
    pub fn allocate(&mut self, internal_format: u32, kind: RbKind, w: u32, h: u32, samples: u32) {
        let n = w as usize * h as usize * samples.max(1) as usize;
        self.samples = samples;
        self.width = w;
        self.height = h;
        self.internal_format = internal_format;
        self.kind = Some(kind);
        let alpha_one = if matches!(kind, RbKind::Color { alpha: false }) {
            0xff00_0000
        } else {
            0
        };
        self.color = if matches!(kind, RbKind::Color { .. }) {
            vec![alpha_one; n]
        } else {
            Vec::new()
        };
        self.depth = if kind.has_depth() {
            vec![0; n]
        } else {
            Vec::new()
        };
        self.stencil = if kind.has_stencil() {
            vec![0; n]
        } else {
            Vec::new()
        };
    }
}

/// One attachment point's content (§4.4.2).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Attachment {
    #[default]
    None,
    Renderbuffer(u32),
    /// A texture image: object name, its target, the face (0 unless a cube map) and level.
    Texture {
        name: u32,
        target: Target,
        face: usize,
        level: usize,
    },
}

impl Attachment {
    /// FRAMEBUFFER_ATTACHMENT_OBJECT_NAME.
    pub fn name(self) -> u32 {
        match self {
            Attachment::None => 0,
            Attachment::Renderbuffer(n) | Attachment::Texture { name: n, .. } => n,
        }
    }
}

/// The attachment points: COLOR_ATTACHMENT0, DEPTH_ATTACHMENT, STENCIL_ATTACHMENT.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Point {
    Color0,
    Depth,
    Stencil,
}

impl Point {
    /// The attachment point of a GLenum: Ok(None) for DEPTH_STENCIL_ATTACHMENT (both), Err
    /// for a COLOR_ATTACHMENTi past MAX_COLOR_ATTACHMENTS (INVALID_OPERATION as Mesa, see
    /// tests/README.md) and for non-attachments (INVALID_ENUM).
    pub fn from_gl(a: u32) -> Result<Option<Point>, crate::error::ErrorCode> {
        use crate::error::ErrorCode;
        match a {
            gl::COLOR_ATTACHMENT0 => Ok(Some(Point::Color0)),
            gl::DEPTH_ATTACHMENT => Ok(Some(Point::Depth)),
            gl::STENCIL_ATTACHMENT => Ok(Some(Point::Stencil)),
            gl::DEPTH_STENCIL_ATTACHMENT => Ok(None),
            _ if (gl::COLOR_ATTACHMENT1..=gl::COLOR_ATTACHMENT15).contains(&a) => {
                Err(ErrorCode::InvalidOperation)
            }
            _ => Err(ErrorCode::InvalidEnum),
        }
    }
}

/// A framebuffer object (§4.4.1): its attachments and its draw and read buffers.
#[derive(Clone, Debug)]
pub struct FramebufferObject {
    pub color: Attachment,
    pub depth: Attachment,
    pub stencil: Attachment,
    /// DRAW_BUFFER and READ_BUFFER of this framebuffer (COLOR_ATTACHMENT0 initially).
    pub draw_buffer: u32,
    pub read_buffer: u32,
}

impl Default for FramebufferObject {
    fn default() -> Self {
        FramebufferObject {
            color: Attachment::None,
            depth: Attachment::None,
            stencil: Attachment::None,
            draw_buffer: gl::COLOR_ATTACHMENT0,
            read_buffer: gl::COLOR_ATTACHMENT0,
        }
    }
}

impl FramebufferObject {
    pub fn get(&self, p: Point) -> Attachment {
        match p {
            Point::Color0 => self.color,
            Point::Depth => self.depth,
            Point::Stencil => self.stencil,
        }
    }
    pub fn slot(&mut self, p: Point) -> &mut Attachment {
        match p {
            Point::Color0 => &mut self.color,
            Point::Depth => &mut self.depth,
            Point::Stencil => &mut self.stencil,
        }
    }
}

/// What the completeness rules need to know about one attached image.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ImageInfo {
    pub width: u32,
    pub height: u32,
    /// Colour-, depth- and stencil-renderable.
    pub color: bool,
    pub depth: bool,
    pub stencil: bool,
    /// RENDERBUFFER_SAMPLES (0 for textures).
    pub samples: u32,
}

/// glCheckFramebufferStatus of a framebuffer object (ARB_framebuffer_object §4.4.4.2): `image` describes each attachment (None: the attached object has no image, e.g.
/// a texture level that was never specified or a renderbuffer of size zero).
pub fn status(fbo: &FramebufferObject, image: impl Fn(Attachment) -> Option<ImageInfo>) -> u32 {
    let mut any = false;
    let mut samples = None;
    let mut mixed = false;
    for (p, a) in [
        (Point::Color0, fbo.color),
        (Point::Depth, fbo.depth),
        (Point::Stencil, fbo.stencil),
    ] {
        if a == Attachment::None {
            continue;
        }
        // Attachment completeness (§4.4.4.1): an image, nonzero size, a format fit for the point.
        let Some(i) = image(a) else {
            return gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        };
        let fits = match p {
            Point::Color0 => i.color,
            Point::Depth => i.depth,
            Point::Stencil => i.stencil,
        };
        if i.width == 0 || i.height == 0 || !fits {
            return gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT;
        }
        // Sizes may differ (ARB_framebuffer_object §4.4.4.2 drops EXT's
        // INCOMPLETE_DIMENSIONS): the framebuffer is their intersection.
        any = true;
        mixed |= samples.is_some_and(|s| s != i.samples);
        samples = Some(i.samples);
    }
    if !any {
        return gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT;
    }
    if fbo.draw_buffer != gl::NONE && fbo.color == Attachment::None {
        return gl::FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER;
    }
    if fbo.read_buffer != gl::NONE && fbo.color == Attachment::None {
        return gl::FRAMEBUFFER_INCOMPLETE_READ_BUFFER;
    }
    // Every image must have the same RENDERBUFFER_SAMPLES (ARB_framebuffer_object §4.4.4.2;
    // a texture has 0).
    if mixed {
        return gl::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE;
    }
    gl::FRAMEBUFFER_COMPLETE
}

/// Renderbuffer and framebuffer objects and their bindings.
#[derive(Debug, Default)]
pub struct FramebufferTable {
    /// Named renderbuffers: None = reserved by glGenRenderbuffers, not yet bound.
    pub renderbuffers: HashMap<u32, Option<Renderbuffer>>,
    pub framebuffers: HashMap<u32, Option<FramebufferObject>>,
    next_rb: u32,
    next_fb: u32,
    /// RENDERBUFFER_BINDING.
    pub renderbuffer: u32,
    /// DRAW_FRAMEBUFFER_BINDING and READ_FRAMEBUFFER_BINDING (0: the window).
    pub draw: u32,
    pub read: u32,
    /// The window's DRAW_BUFFER / READ_BUFFER while a framebuffer object is bound there.
    pub window_draw_buffer: u32,
    pub window_read_buffer: u32,
}

/// `n` fresh names not in `map`, reserved (glGenRenderbuffers / glGenFramebuffers).
fn gen_names<T>(map: &mut HashMap<u32, Option<T>>, next: &mut u32, n: usize) -> Vec<u32> {
    let mut out = Vec::with_capacity(n.min(1 << 16));
    while out.len() < n && (map.len() as u64) < u32::MAX as u64 - 1 {
        let name = (*next).max(1);
        *next = name.checked_add(1).unwrap_or(1);
        if let std::collections::hash_map::Entry::Vacant(e) = map.entry(name) {
            e.insert(None);
            out.push(name);
        }
    }
    out
}

impl FramebufferTable {
    pub fn gen_renderbuffers(&mut self, n: usize) -> Vec<u32> {
        gen_names(&mut self.renderbuffers, &mut self.next_rb, n)
    }
    pub fn gen_framebuffers(&mut self, n: usize) -> Vec<u32> {
        gen_names(&mut self.framebuffers, &mut self.next_fb, n)
    }
    pub fn renderbuffer(&self, name: u32) -> Option<&Renderbuffer> {
        self.renderbuffers.get(&name)?.as_ref()
    }
    pub fn renderbuffer_mut(&mut self, name: u32) -> Option<&mut Renderbuffer> {
        self.renderbuffers.get_mut(&name)?.as_mut()
    }
    pub fn framebuffer(&self, name: u32) -> Option<&FramebufferObject> {
        self.framebuffers.get(&name)?.as_ref()
    }
    pub fn framebuffer_mut(&mut self, name: u32) -> Option<&mut FramebufferObject> {
        self.framebuffers.get_mut(&name)?.as_mut()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn img(w: u32, h: u32, color: bool, depth: bool, stencil: bool) -> Option<ImageInfo> {
        Some(ImageInfo {
            width: w,
            height: h,
            color,
            depth,
            stencil,
            samples: 0,
        })
    }

    #[test]
    fn sample_counts_must_agree() {
        let mut f = FramebufferObject::default();
        f.color = Attachment::Renderbuffer(1);
        f.depth = Attachment::Renderbuffer(2);
        let with = |c: u32, d: u32| {
            move |a: Attachment| {
                let s = if a.name() == 1 { c } else { d };
                img(4, 4, a.name() == 1, a.name() == 2, false).map(|i| ImageInfo { samples: s, ..i })
            }
        };
        assert_eq!(status(&f, with(4, 4)), gl::FRAMEBUFFER_COMPLETE);
        assert_eq!(status(&f, with(4, 0)), gl::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
        assert_eq!(status(&f, with(0, 4)), gl::FRAMEBUFFER_INCOMPLETE_MULTISAMPLE);
        assert_eq!((0..=4).map(storage_samples).collect::<Vec<_>>(), vec![0, 4, 4, 4, 4]);
    }

    #[test]
    fn completeness_rules_in_order() {
        let mut f = FramebufferObject::default();
        assert_eq!(
            status(&f, |_| None),
            gl::FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT
        );
        f.color = Attachment::Renderbuffer(1);
        assert_eq!(status(&f, |_| None), gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT);
        assert_eq!(
            status(&f, |_| img(4, 4, false, true, false)),
            gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        );
        assert_eq!(
            status(&f, |_| img(0, 4, true, false, false)),
            gl::FRAMEBUFFER_INCOMPLETE_ATTACHMENT
        );
        assert_eq!(
            status(&f, |_| img(4, 4, true, false, false)),
            gl::FRAMEBUFFER_COMPLETE
        );
        f.depth = Attachment::Renderbuffer(2);
        let by_name = |a: Attachment| {
            if a.name() == 1 {
                img(4, 4, true, false, false)
            } else {
                img(4, 2, false, true, true)
            }
        };
        assert_eq!(status(&f, by_name), gl::FRAMEBUFFER_COMPLETE, "sizes may differ");
        f.color = Attachment::None;
        assert_eq!(
            status(&f, |_| img(4, 4, false, true, true)),
            gl::FRAMEBUFFER_INCOMPLETE_DRAW_BUFFER
        );
        f.draw_buffer = gl::NONE;
        assert_eq!(
            status(&f, |_| img(4, 4, false, true, true)),
            gl::FRAMEBUFFER_INCOMPLETE_READ_BUFFER
        );
        f.read_buffer = gl::NONE;
        assert_eq!(
            status(&f, |_| img(4, 4, false, true, true)),
            gl::FRAMEBUFFER_COMPLETE
        );
    }

    #[test]
    fn formats_and_names() {
        assert_eq!(
            RbKind::from_gl(gl::DEPTH24_STENCIL8),
            Some(RbKind::DepthStencil)
        );
        assert_eq!(
            RbKind::from_gl(gl::RGB8).map(|k| k.sizes()),
            Some([8, 8, 8, 0, 0, 0])
        );
        assert_eq!(RbKind::from_gl(gl::LUMINANCE), None);
        let mut t = FramebufferTable::default();
        assert_eq!(t.gen_renderbuffers(3), vec![1, 2, 3]);
        assert_eq!(t.gen_framebuffers(1), vec![1]);
        assert!(t.renderbuffer(1).is_none(), "reserved, not created");
    }
}
