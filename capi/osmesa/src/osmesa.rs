//! The OSMesa API (osmesa.h), following what Mesa's OSMesa documents and does
//! (src/gallium/frontends/osmesa/osmesa.c), with these deliberate differences:
//! - a context handle is looked up among the live contexts, never dereferenced: NULL,
//!   destroyed or garbage handles make the calls fail (NULL / GL_FALSE) instead of crashing;
//! - OSMESA_BGR works (gallium has no such format), with every component type;
//! - GL_UNSIGNED_SHORT and GL_FLOAT buffers of OSMESA_BGRA and OSMESA_ARGB hold their channels
//!   in the order the format names (gallium writes RGBA order for them), and OSMESA_RGB with
//!   GL_UNSIGNED_SHORT renders correctly (llvmpipe's R16G16B16 target does not);
//! - the client buffer's pixels are loaded into the framebuffer on OSMesaMakeCurrent, and
//!   the framebuffer is copied out after every glFlush / glFinish, on OSMesaGetColorBuffer,
//!   and when the context stops being current (another context or NULL made current,
//!   or it is destroyed), so the buffer is never stale after those calls;
//! - display-list sharing (`sharelist`) is not implemented: each context has its own lists;
//! - OSMesaPostprocess is accepted and does nothing.

#![allow(non_camel_case_types)]

use crate::boundary::{self, guard};
use crate::context::{client_format, valid_format, ClientBuffer, OsContext};
use crate::types::*;
use glemu::gl_enums as gl;
use glemu::AccumMode;
use glemu::ContextConfig;
use crate::ptr;

/// The opaque context type of osmesa.h (`typedef struct osmesa_context *OSMesaContext`).
pub enum osmesa_context {}
pub type OSMesaContext = *mut osmesa_context;
/// `void (*)(void)`; NULL is None.
pub type OSMESAproc = Option<unsafe extern "C" fn()>;

pub const OSMESA_COLOR_INDEX: GLenum = gl::COLOR_INDEX;
pub const OSMESA_RGBA: GLenum = gl::RGBA;
pub const OSMESA_BGRA: GLenum = 0x1;
pub const OSMESA_ARGB: GLenum = 0x2;
pub const OSMESA_RGB: GLenum = gl::RGB;
pub const OSMESA_BGR: GLenum = 0x4;
pub const OSMESA_RGB_565: GLenum = 0x5;
pub const OSMESA_ROW_LENGTH: GLint = 0x10;
pub const OSMESA_Y_UP: GLint = 0x11;
pub const OSMESA_WIDTH: GLint = 0x20;
pub const OSMESA_HEIGHT: GLint = 0x21;
pub const OSMESA_FORMAT: GLint = 0x22;
pub const OSMESA_TYPE: GLint = 0x23;
pub const OSMESA_MAX_WIDTH: GLint = 0x24;
pub const OSMESA_MAX_HEIGHT: GLint = 0x25;
pub const OSMESA_DEPTH_BITS: GLint = 0x30;
pub const OSMESA_STENCIL_BITS: GLint = 0x31;
pub const OSMESA_ACCUM_BITS: GLint = 0x32;
pub const OSMESA_PROFILE: GLint = 0x33;
pub const OSMESA_CORE_PROFILE: GLint = 0x34;
pub const OSMESA_COMPAT_PROFILE: GLint = 0x35;
pub const OSMESA_CONTEXT_MAJOR_VERSION: GLint = 0x36;
pub const OSMESA_CONTEXT_MINOR_VERSION: GLint = 0x37;

/// glemu's own OSMesaCreateContextAttribs key (include/GL/glemu.h): how the accumulation
/// buffer computes. Values: GLEMU_ACCUM_FLOAT (32-bit float channels, the default) or
/// GLEMU_ACCUM_MESA (Mesa's SNORM16 arithmetic, bit-exact). See `glemu::accum`.
pub const GLEMU_ACCUM_MODE: GLint = 0x7E00;
pub const GLEMU_ACCUM_FLOAT: GLint = 0x7E01;
pub const GLEMU_ACCUM_MESA: GLint = 0x7E02;

/// Largest buffer OSMesaMakeCurrent accepts (the core's largest viewport).
pub const MAX_SIZE: GLint = glemu::raw::MAX_VIEWPORT;

/// The buffer sizes asked for → the core's configuration, as Mesa 22.3.6's OSMesa
/// chooses its depth/stencil format (probed for depth 0–64 × stencil 0, 1, 8): with any
/// stencil, a depth request > 0 gives 24 bits (Z24_S8) and 0 gives stencil alone; without
/// stencil, ≥ 24 gives 24 bits, 16–23 gives 16, and 1–15 no depth buffer at all. Any
/// stencil → 8 bits; any accumulation → a 16-bit one (Mesa's storage whatever is asked;
/// its arithmetic is `mode`, else the GLEMU_ACCUM environment variable, else float).
/// Negative sizes fail, as in Mesa.
fn config(depth: GLint, stencil: GLint, accum: GLint, mode: Option<AccumMode>) -> Option<ContextConfig> {
    if depth < 0 || stencil < 0 || accum < 0 {
        return None;
    }
    let depth_bits = match (depth, stencil > 0) {
        (0, _) => 0,
        (_, true) | (24.., false) => 24,
        (16..=23, false) => 16,
        _ => 0,
    };
    Some(ContextConfig {
        depth_bits,
        stencil_bits: if stencil > 0 { 8 } else { 0 },
        accum_bits: if accum > 0 { 16 } else { 0 },
        accum_mode: mode.or_else(AccumMode::from_env).unwrap_or_default(),
    })
}

fn create(format: GLenum, cfg: Option<ContextConfig>) -> OSMesaContext {
    match cfg {
        Some(cfg) if valid_format(format) => boundary::register(OsContext::new(format, cfg)),
        _ => std::ptr::null_mut(),
    }
}

/// A context for `format` with a 24-bit depth and an 8-bit stencil buffer (Mesa's defaults).
#[no_mangle]
pub extern "C" fn OSMesaCreateContext(format: GLenum, sharelist: OSMesaContext) -> OSMesaContext {
    OSMesaCreateContextExt(format, 24, 8, 0, sharelist)
}

#[no_mangle]
pub extern "C" fn OSMesaCreateContextExt(
    format: GLenum,
    depth_bits: GLint,
    stencil_bits: GLint,
    accum_bits: GLint,
    _sharelist: OSMesaContext,
) -> OSMesaContext {
    guard(|| create(format, config(depth_bits, stencil_bits, accum_bits, None)))
}

/// # Safety
/// `attrib_list` is NULL (all defaults) or a list of (key, value) `int` pairs ended by a
/// 0 key. Defaults as Mesa: RGBA, no depth, stencil or accumulation buffer, compatibility
/// profile version 1.0. A core profile, a version above 2.1 or an unknown key → NULL.
/// glemu's own key GLEMU_ACCUM_MODE takes GLEMU_ACCUM_FLOAT or GLEMU_ACCUM_MESA (another
/// value → NULL) and overrides the GLEMU_ACCUM environment variable.
#[no_mangle]
pub unsafe extern "C" fn OSMesaCreateContextAttribs(attrib_list: *const c_int, _sharelist: OSMesaContext) -> OSMesaContext {
    guard(|| {
        let (mut format, mut depth, mut stencil, mut accum) = (OSMESA_RGBA, 0, 0, 0);
        let (mut major, mut minor) = (1, 0);
        let mut mode = None;
        let mut i = 0;
        // SAFETY: the list is NULL or 0-terminated pairs; a key other than 0 has a value after it.
        while let Some(key) = unsafe { ptr::read_at(attrib_list, i) } {
            if key == 0 {
                break;
            }
            // SAFETY: as above.
            let value = unsafe { ptr::read_at(attrib_list, i + 1) }.unwrap_or(0);
            match key {
                OSMESA_FORMAT => format = value as GLenum,
                OSMESA_DEPTH_BITS => depth = value,
                OSMESA_STENCIL_BITS => stencil = value,
                OSMESA_ACCUM_BITS => accum = value,
                OSMESA_PROFILE if value == OSMESA_COMPAT_PROFILE => {}
                OSMESA_PROFILE => return std::ptr::null_mut(),
                OSMESA_CONTEXT_MAJOR_VERSION if value >= 1 => major = value,
                OSMESA_CONTEXT_MINOR_VERSION if value >= 0 => minor = value,
                GLEMU_ACCUM_MODE if value == GLEMU_ACCUM_FLOAT => mode = Some(AccumMode::Float),
                GLEMU_ACCUM_MODE if value == GLEMU_ACCUM_MESA => mode = Some(AccumMode::Mesa),
                _ => return std::ptr::null_mut(),
            }
            i += 2;
        }
        if (major, minor) > (2, 1) {
            return std::ptr::null_mut();
        }
        create(format, config(depth, stencil, accum, mode))
    })
}

/// Free a context. If it is current on this thread it is released first; later GL calls
/// are no-ops, on this thread and on any other where it was still current. The
/// application's buffer is not freed, nor touched (osmesa.h; as Mesa): programs free it
/// before destroying the context (Mesa's osdemo16 and osdemo32 do), so what was drawn after
/// the last glFinish / glFlush is not copied to it.
#[no_mangle]
pub extern "C" fn OSMesaDestroyContext(ctx: OSMesaContext) {
    guard(|| {
        let Some(c) = boundary::unregister(ctx) else { return };
        if boundary::current().is_some_and(|cur| std::sync::Arc::ptr_eq(&cur, &c)) {
            boundary::set_current(None);
        }
        // Other threads where it is still current: their calls become no-ops, and the
        // application may free the buffer.
        let mut b = c.lock();
        b.abandon_color();
        b.destroyed = true;
        b.buffer = None;
    })
}

/// Copy the pixels of this thread's current context (if any) to its client buffer.
fn export_current() {
    if let Some(cur) = boundary::current() {
        cur.lock().export();
    }
}

/// Bind `ctx` to the application's `buffer` of `width` × `height` pixels and make it
/// current on this thread. NULL `ctx` releases the current context (GL_TRUE).
/// GL_FALSE for an unknown context, a NULL buffer, a size outside 1 ..= 16384, or a
/// `type` the context's format does not take (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT or
/// GL_FLOAT; GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565). 16-bit and float buffers are
/// rendered at their precision (glemu::framebuffer::wide).
///
/// # Safety
/// `buffer` holds `height` rows of OSMESA_ROW_LENGTH (default `width`) pixels of the
/// context's format, stays valid while bound, and is read or written by the application
/// only when no rendering is in progress: after glFinish / glFlush / OSMesaGetColorBuffer
/// or the context's release, until the next GL call on the context (an RGBA buffer is the
/// colour buffer itself, which background rendering writes between calls).
#[no_mangle]
pub unsafe extern "C" fn OSMesaMakeCurrent(
    ctx: OSMesaContext,
    buffer: *mut c_void,
    ty: GLenum,
    width: GLsizei,
    height: GLsizei,
) -> GLboolean {
    guard(|| {
        if ctx.is_null() {
            export_current();
            boundary::set_current(None);
            return GL_TRUE;
        }
        let Some(c) = boundary::lookup(ctx) else { return GL_FALSE };
        if buffer.is_null() || !(1..=MAX_SIZE).contains(&width) || !(1..=MAX_SIZE).contains(&height) {
            return GL_FALSE;
        }
        let Some(format) = client_format(c.format, ty) else { return GL_FALSE };
        export_current();
        {
            let mut b = c.lock();
            let new = ClientBuffer { addr: buffer as usize, format, ty, width: width as u32, height: height as u32 };
            // Made current again on the buffer it renders into: nothing to do (apps call
            // this every frame). Otherwise the old buffer is not read again (it may be gone:
            // everything pending went into it when its context was released).
            if !(b.direct && b.buffer == Some(new)) {
                b.unbind_color(false);
                b.buffer = Some(new);
                b.gl.resize(width as u32, height as u32);
                b.gl.set_color_format(format.color_format());
                b.bind_color();
            }
        }
        boundary::set_current(Some(c));
        GL_TRUE
    })
}

/// This thread's current context, or NULL (also when another thread destroyed it).
#[no_mangle]
pub extern "C" fn OSMesaGetCurrentContext() -> OSMesaContext {
    guard(|| match boundary::current() {
        Some(c) if !c.lock().destroyed => c.handle(),
        _ => std::ptr::null_mut(),
    })
}

/// OSMESA_ROW_LENGTH (≥ 0; negative values are ignored) or OSMESA_Y_UP of the current
/// context; other names and no current context are ignored.
#[no_mangle]
pub extern "C" fn OSMesaPixelStore(pname: GLint, value: GLint) {
    boundary::with_bound(|b| {
        match pname {
            OSMESA_ROW_LENGTH if value >= 0 => b.row_length = value,
            OSMESA_Y_UP => b.y_up = value != 0,
            _ => {}
        }
        b.layout_changed();
    })
}

/// # Safety
/// `value` is NULL (nothing is written) or has room for one GLint. Without a current
/// context the buffer values read 0 (Mesa crashes on some); unknown names write nothing.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetIntegerv(pname: GLint, value: *mut GLint) {
    if value.is_null() {
        return;
    }
    let v = guard(|| {
        if matches!(pname, OSMESA_MAX_WIDTH | OSMESA_MAX_HEIGHT) {
            return Some(MAX_SIZE);
        }
        if !matches!(pname, OSMESA_WIDTH | OSMESA_HEIGHT | OSMESA_FORMAT | OSMESA_TYPE | OSMESA_ROW_LENGTH | OSMESA_Y_UP) {
            return None;
        }
        let Some(c) = boundary::current() else { return Some(0) };
        let b = c.lock();
        let buf = b.buffer;
        Some(match pname {
            OSMESA_WIDTH => buf.map_or(0, |x| x.width as GLint),
            OSMESA_HEIGHT => buf.map_or(0, |x| x.height as GLint),
            OSMESA_FORMAT => c.format as GLint,
            OSMESA_TYPE => buf.map_or(0, |x| x.ty as GLint),
            OSMESA_ROW_LENGTH => b.row_length,
            _ => b.y_up as GLint,
        })
    });
    if let Some(v) = v {
        // SAFETY: room for one GLint by contract.
        unsafe { ptr::write_one(value, v) };
    }
}

/// # Safety
/// Each output pointer is NULL (skipped) or has room for its value.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetColorBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    format: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let got = guard(|| {
        let ctx = boundary::lookup(c)?;
        let mut b = ctx.lock();
        let buf = b.buffer?;
        b.export();
        Some((buf.width as GLint, buf.height as GLint, ctx.format as GLint, buf.addr as *mut c_void))
    });
    let (w, h, f, p) = got.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    // SAFETY: the function's contract; NULLs are skipped by `write`.
    unsafe {
        crate::ptr::write(width, [w]);
        crate::ptr::write(height, [h]);
        crate::ptr::write(format, [f]);
        crate::ptr::write(buffer, [p]);
    }
    crate::types::from_bool(got.is_some())
}

/// The depth buffer of context `c`, laid out as Mesa's: a 24-bit depth buffer is one
/// 32-bit value per pixel (`bytesPerValue` = 4), the depth in the low 24 bits and, with a
/// stencil buffer, the stencil index in the top 8 (Z24_S8); a 16-bit one is 16-bit values
/// (2). Row 0 at the bottom. A 24-bit buffer without stencil is glemu's own storage; the
/// other two are a copy made by this call and brought up to date at every glFinish /
/// glFlush (`Bound::export`), as the colour buffer of a copied layout is. The pointer stays
/// valid until the context is resized, made current with another buffer, or destroyed.
/// GL_FALSE (and zeros) without a depth buffer or a bound buffer.
///
/// # Safety
/// Each output pointer is NULL (skipped) or has room for its value.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetDepthBuffer(
    c: OSMesaContext,
    width: *mut GLint,
    height: *mut GLint,
    bytes_per_value: *mut GLint,
    buffer: *mut *mut c_void,
) -> GLboolean {
    let got = guard(|| {
        let ctx = boundary::lookup(c)?;
        let mut b = ctx.lock();
        b.buffer?;
        let fb = b.gl.framebuffer();
        if !fb.has_depth() || fb.depth.is_empty() {
            return None;
        }
        let (w, h) = (fb.width() as GLint, fb.height() as GLint);
        if fb.depth_bits() == 24 && !fb.has_stencil() {
            return Some((w, h, 4, fb.depth.as_ptr() as *mut c_void));
        }
        let (bpv, p) = b.export_depth(true)?;
        Some((w, h, bpv, p))
    });
    let (w, h, n, p) = got.unwrap_or((0, 0, 0, std::ptr::null_mut()));
    // SAFETY: the function's contract; NULLs are skipped by `write`.
    unsafe {
        crate::ptr::write(width, [w]);
        crate::ptr::write(height, [h]);
        crate::ptr::write(bytes_per_value, [n]);
        crate::ptr::write(buffer, [p]);
    }
    crate::types::from_bool(got.is_some())
}

/// The address of any exported gl* or OSMesa* function by name; NULL for other names.
///
/// # Safety
/// `func_name` is NULL (→ NULL) or a NUL-terminated string.
#[no_mangle]
pub unsafe extern "C" fn OSMesaGetProcAddress(func_name: *const c_char) -> OSMESAproc {
    // SAFETY: the function's contract.
    let Some(name) = (unsafe { ptr::cstr(func_name) }) else { return None };
    guard(|| {
        let p = crate::procs::lookup(name.to_bytes())?;
        // SAFETY: `p` is the address of an `extern "C"` function; the caller casts it
        // to that function's real type before calling, as with Mesa.
        Some(unsafe { std::mem::transmute::<*const (), unsafe extern "C" fn()>(p) })
    })
}

/// Whether the current context's float colour buffer clamps colours to [0, 1] (GL_TRUE) or
/// keeps them as blending and clears give them (GL_FALSE, the default), as Mesa's
/// OSMesaColorClamp sets CLAMP_FRAGMENT_COLOR to TRUE or FIXED_ONLY. 8- and 16-bit buffers
/// always clamp. Without a current context it does nothing.
#[no_mangle]
pub extern "C" fn OSMesaColorClamp(enable: GLboolean) {
    boundary::with_bound(|b| b.gl.set_color_clamp(enable != 0))
}

/// Accepted; no post-processing filters exist in glemu.
#[no_mangle]
pub extern "C" fn OSMesaPostprocess(_osmesa: OSMesaContext, _filter: *const c_char, _enable_value: c_uint) {}
