//! An OSMesa context: the GL context behind a mutex, and the application's colour buffer
//! it is bound to.
//!
//! A client buffer of RGBA bytes, rows of its width, bottom row first (the defaults) and
//! 4-byte aligned *is* the colour buffer: glemu renders into it, as Mesa does
//! (`glemu::color_store`), and glFinish only renders what is pending. Any other buffer
//! (RGB, BGRA, 565, OSMESA_ROW_LENGTH or OSMESA_Y_UP changed, unaligned) is copied into
//! glemu's own framebuffer when the context is made current (so rendering starts from the
//! buffer's pixels, as classic Mesa did) and copied out after every glFlush / glFinish,
//! when the context is released or another one is made current, and on
//! OSMesaGetColorBuffer. Gallium OSMesa copies out on flush only; the client buffer
//! here is never older than the last of those calls.

use glemu::raw::{ClientColor, ClientFormat};
use glemu::gl_enums as gl;
use glemu::{Context, ContextConfig};
use std::sync::Mutex;

/// The OSMESA_* layouts (osmesa.h) a context can be created for, and the component types
/// OSMesaMakeCurrent then takes: GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or GL_FLOAT for RGBA,
/// BGRA, ARGB, RGB and BGR; GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565.
pub fn client_format(format: u32, ty: u32) -> Option<ClientFormat> {
    ClientFormat::from_osmesa(format, ty)
}

/// Whether OSMesaCreateContext* takes `format`: a layout glemu renders to (with either
/// component type), or OSMESA_COLOR_INDEX, which Mesa 22.3 also takes and then refuses every
/// buffer for at OSMesaMakeCurrent (probed: rig/tests/osmesa_matrix.rs); glemu does the same.
pub fn valid_format(format: u32) -> bool {
    format == gl::COLOR_INDEX || client_format(format, gl::UNSIGNED_BYTE).or(client_format(format, gl::UNSIGNED_SHORT_5_6_5)).is_some()
}

/// The application's buffer given to OSMesaMakeCurrent.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ClientBuffer {
    /// Address of the first byte (never NULL).
    pub addr: usize,
    pub format: ClientFormat,
    /// GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT or GL_UNSIGNED_SHORT_5_6_5.
    pub ty: u32,
    pub width: u32,
    pub height: u32,
}

/// Everything the mutex guards: the GL context and its binding.
pub struct Bound {
    pub gl: Context,
    pub buffer: Option<ClientBuffer>,
    /// OSMESA_ROW_LENGTH: pixels per row of the client buffer, 0 = its width.
    pub row_length: i32,
    /// OSMESA_Y_UP.
    pub y_up: bool,
    /// Set by OSMesaDestroyContext: a thread where the context is still current keeps
    /// the object alive, but its calls do nothing and the buffer is never touched again.
    pub destroyed: bool,
    /// Whether the buffer is the colour buffer (rendered into directly, module note).
    pub direct: bool,
    /// The depth buffer in Mesa's layout, once OSMesaGetDepthBuffer asked for a copy
    /// (`export_depth`).
    pub depth_export: Option<DepthExport>,
}

/// A copy of the depth buffer in Mesa's layout (OSMesaGetDepthBuffer).
pub enum DepthExport {
    /// 16-bit depth values.
    D16(Vec<u16>),
    /// Z24_S8: depth in the low 24 bits, stencil in the top 8.
    D24S8(Vec<u32>),
}

// SAFETY: `glemu::Context` is not `Send` only because display lists are shared inside it
// through `Rc`. Every access to the Context goes through the `Mutex` in `OsContext`, and
// no `Rc` clone outlives the locked call that made it (the core never hands one out), so
// two threads never touch a reference count at the same time. The client buffer is an
// address the application promised stays valid while bound, from any thread.
// If the core switches `Rc` to `Arc`, this impl can go.
unsafe impl Send for Bound {}

pub struct OsContext {
    /// The OSMESA_* layout it was created for (checked by `valid_format`).
    pub format: u32,
    pub bound: Mutex<Bound>,
}

impl OsContext {
    pub fn new(format: u32, config: ContextConfig) -> OsContext {
        OsContext {
            format,
            bound: Mutex::new(Bound { gl: Context::new(config, 0, 0), buffer: None, row_length: 0, y_up: true, destroyed: false, direct: false, depth_export: None }),
        }
    }
}

impl Bound {
    /// The bound buffer and its extent: (buffer, row length in pixels, bytes spanned =
    /// stride × (height − 1) + width × bytes per pixel). None without a buffer, or when
    /// OSMESA_ROW_LENGTH is shorter than the width (rows would overlap; the buffer is then
    /// left alone), or when the span would not fit the address space.
    fn extent(&self) -> Option<(ClientBuffer, usize, usize)> {
        let b = self.buffer?;
        let row = match self.row_length {
            r if r <= 0 => b.width as usize,
            r if (r as usize) < b.width as usize => return None,
            r => r as usize,
        };
        let bpp = b.format.bytes_per_pixel();
        let stride = row.checked_mul(bpp)?;
        let len = stride.checked_mul(b.height.saturating_sub(1) as usize)?.checked_add(b.width as usize * bpp)?;
        (len <= isize::MAX as usize && b.addr.checked_add(len).is_some()).then_some((b, row, len))
    }

    /// Bring the client buffer up to date: render what is pending (into it, when it is the
    /// colour buffer; otherwise copy the framebuffer's colour into it).
    /// Bring the depth copy up to date (`create`: make it when there is none yet) and
    /// give its bytes per value and address; None when the layout needs no copy.
    pub fn export_depth(&mut self, create: bool) -> Option<(i32, *mut std::ffi::c_void)> {
        if self.depth_export.is_none() && !create {
            return None;
        }
        let fb = self.gl.framebuffer();
        let (d, s, bits) = (&fb.depth, &fb.stencil, fb.depth_bits());
        // Refilled in place when the kind stays, so an address handed out stays valid.
        let prev = self.depth_export.take();
        let e = if bits == 16 {
            let mut v = match prev {
                Some(DepthExport::D16(v)) => v,
                _ => Vec::new(),
            };
            v.clear();
            v.extend(d.iter().map(|&z| z as u16));
            DepthExport::D16(v)
        } else if bits == 24 && s.len() == d.len() && !d.is_empty() {
            let mut v = match prev {
                Some(DepthExport::D24S8(v)) => v,
                _ => Vec::new(),
            };
            v.clear();
            v.extend(d.iter().zip(s).map(|(&z, &st)| z | (st as u32) << 24));
            DepthExport::D24S8(v)
        } else {
            return None;
        };
        let out = match &e {
            DepthExport::D16(v) => (2, v.as_ptr() as *mut std::ffi::c_void),
            DepthExport::D24S8(v) => (4, v.as_ptr() as *mut std::ffi::c_void),
        };
        self.depth_export = Some(e);
        Some(out)
    }

    pub fn export(&mut self) {
        // The depth copy OSMesaGetDepthBuffer handed out, if any: refilled in place (its
        // address stays the same while the size does).
        let _ = self.export_depth(false);
        if self.direct {
            self.gl.render_pending();
            return;
        }
        let Some((b, row, len)) = self.extent() else { return };
        // SAFETY: OSMesaMakeCurrent's contract: the buffer holds `height` rows of
        // `row length` pixels of the context's format and stays valid, and is not accessed
        // by the application while rendering may be in progress (GL calls and after them
        // until glFinish / glFlush), while bound. `extent` spans exactly those bytes and is
        // checked not to wrap.
        let dst = unsafe { crate::ptr::bytes_mut(b.addr as *mut u8, len) };
        let _ = self.gl.export_color(dst, b.format, row, self.y_up);
    }

    /// Make the bound buffer the colour buffer when its layout is the framebuffer's (module
    /// note), otherwise copy it into the framebuffer's colour.
    pub fn bind_color(&mut self) {
        if let Some((b, _, _)) = self.extent().filter(|_| self.direct_layout()) {
            let n = b.width as usize * b.height as usize;
            // SAFETY: OSMesaMakeCurrent's contract (see `export`): `extent` checked that the
            // buffer spans width × height pixels of 4 bytes; `ClientColor::new` checks the
            // alignment. The binding ends (`unbind_color`) before the buffer may go.
            if let Some(c) = unsafe { ClientColor::new(b.addr as *mut u32, n) } {
                if self.gl.attach_client_color(c) {
                    self.direct = true;
                    return;
                }
            }
        }
        self.import();
    }

    /// Stop rendering into the buffer (before another buffer is bound, the layout changes
    /// or the context goes): `keep` copies its pixels into glemu's framebuffer (only while
    /// the buffer is still valid); otherwise it is not read again.
    pub fn unbind_color(&mut self, keep: bool) {
        if self.direct {
            self.gl.detach_client_color(keep);
            self.direct = false;
        }
    }

    /// Stop rendering into the buffer without writing it again (OSMesaDestroyContext: the
    /// application may have freed it already).
    pub fn abandon_color(&mut self) {
        if self.direct {
            self.gl.abandon_client_color();
            self.direct = false;
        }
    }

    /// After OSMESA_ROW_LENGTH or OSMESA_Y_UP changed: a buffer whose layout no longer is
    /// the framebuffer's goes back to being copied (with its pixels).
    pub fn layout_changed(&mut self) {
        if self.direct && !self.direct_layout() {
            self.unbind_color(true);
        }
    }

    /// Whether the buffer's layout is the framebuffer's: RGBA bytes (little-endian), rows
    /// of exactly its width, bottom row first.
    fn direct_layout(&self) -> bool {
        let Some(b) = self.buffer else { return false };
        cfg!(target_endian = "little") && b.format == ClientFormat::Rgba && b.ty == gl::UNSIGNED_BYTE && (self.row_length <= 0 || self.row_length as u32 == b.width) && self.y_up
    }

    /// Copy the client buffer into the framebuffer's colour.
    pub fn import(&mut self) {
        let Some((b, row, len)) = self.extent() else { return };
        // SAFETY: as in `export`; only read here.
        let src = unsafe { crate::ptr::bytes(b.addr as *const u8, len) };
        let _ = self.gl.framebuffer_mut().import(src, b.format, row, self.y_up);
    }
}
