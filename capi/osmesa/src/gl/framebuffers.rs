//! Framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit, ARB_framebuffer_object's
//! core names): thin adapters over `glemu::api::framebuffers`. The EXT names are the same
//! functions (EXT_framebuffer_blit makes the EXT binding accept READ/DRAW targets), except
//! glBindFramebufferEXT / glBindRenderbufferEXT, which create objects for any unused name
//! where the core names want a generated one.

use crate::boundary::with_gl;
use crate::ptr;
use crate::types::*;

/// # Safety
/// `renderbuffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenRenderbuffers(n: GLsizei, renderbuffers: *mut GLuint) {
    // SAFETY: the function's contract.
    unsafe { super::gen_names(n, renderbuffers, |c, n, o| c.gen_renderbuffers(n, o)) }
}

/// # Safety
/// `renderbuffers` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteRenderbuffers(n: GLsizei, renderbuffers: *const GLuint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { ptr::read_n(renderbuffers, n) };
        c.delete_renderbuffers(if n < 0 { n } else { names.len() as i32 }, &names);
    });
}

#[no_mangle]
pub extern "C" fn glIsRenderbuffer(renderbuffer: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_renderbuffer(renderbuffer)))
}

#[no_mangle]
pub extern "C" fn glBindRenderbuffer(target: GLenum, renderbuffer: GLuint) {
    with_gl(|c| c.bind_renderbuffer(target, renderbuffer));
}

#[no_mangle]
pub extern "C" fn glRenderbufferStorage(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    with_gl(|c| c.renderbuffer_storage(target, 0, internalformat, width, height));
}

#[no_mangle]
pub extern "C" fn glRenderbufferStorageMultisample(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    // Negative sample counts are INVALID_VALUE as counts above MAX_SAMPLES are.
    with_gl(|c| {
        c.renderbuffer_storage(
            target,
            if samples < 0 { -1 } else { samples },
            internalformat,
            width,
            height,
        )
    });
}

/// EXT_framebuffer_multisample's name for glRenderbufferStorageMultisample.
#[no_mangle]
pub extern "C" fn glRenderbufferStorageMultisampleEXT(
    target: GLenum,
    samples: GLsizei,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    glRenderbufferStorageMultisample(target, samples, internalformat, width, height)
}

/// # Safety
/// `params` is NULL (ignored) or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetRenderbufferParameteriv(
    target: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    with_gl(|c| {
        if let Some(g) = c.get_renderbuffer_parameter(target, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_ints().take(1)) };
        }
    });
}

/// # Safety
/// `framebuffers` is NULL or has room for `n` names.
#[no_mangle]
pub unsafe extern "C" fn glGenFramebuffers(n: GLsizei, framebuffers: *mut GLuint) {
    // SAFETY: the function's contract.
    unsafe { super::gen_names(n, framebuffers, |c, n, o| c.gen_framebuffers(n, o)) }
}

/// # Safety
/// `framebuffers` is NULL or holds `n` names.
#[no_mangle]
pub unsafe extern "C" fn glDeleteFramebuffers(n: GLsizei, framebuffers: *const GLuint) {
    with_gl(|c| {
        // SAFETY: the function's contract.
        let names = unsafe { ptr::read_n(framebuffers, n) };
        c.delete_framebuffers(if n < 0 { n } else { names.len() as i32 }, &names);
    });
}

#[no_mangle]
pub extern "C" fn glIsFramebuffer(framebuffer: GLuint) -> GLboolean {
    with_gl(|c| from_bool(c.is_framebuffer(framebuffer)))
}

#[no_mangle]
pub extern "C" fn glBindFramebuffer(target: GLenum, framebuffer: GLuint) {
    with_gl(|c| c.bind_framebuffer(target, framebuffer));
}

#[no_mangle]
pub extern "C" fn glCheckFramebufferStatus(target: GLenum) -> GLenum {
    with_gl(|c| c.check_framebuffer_status(target))
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture1D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_gl(|c| c.framebuffer_texture(1, target, attachment, textarget, texture, level));
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture2D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    with_gl(|c| c.framebuffer_texture(2, target, attachment, textarget, texture, level));
}

#[no_mangle]
pub extern "C" fn glFramebufferTexture3D(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    _zoffset: GLint,
) {
    with_gl(|c| c.framebuffer_texture(3, target, attachment, textarget, texture, level));
}

#[no_mangle]
pub extern "C" fn glFramebufferTextureLayer(
    target: GLenum,
    attachment: GLenum,
    texture: GLuint,
    level: GLint,
    _layer: GLint,
) {
    with_gl(|c| c.framebuffer_texture(0, target, attachment, 0, texture, level));
}

#[no_mangle]
pub extern "C" fn glFramebufferRenderbuffer(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    with_gl(|c| c.framebuffer_renderbuffer(target, attachment, renderbuffertarget, renderbuffer));
}

/// # Safety
/// `params` is NULL (ignored) or has room for one value.
#[no_mangle]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameteriv(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    with_gl(|c| {
        if let Some(g) = c.get_framebuffer_attachment_parameter(target, attachment, pname) {
            // SAFETY: the function's contract.
            unsafe { ptr::write(params, g.to_ints().take(1)) };
        }
    });
}

#[no_mangle]
pub extern "C" fn glGenerateMipmap(target: GLenum) {
    with_gl(|c| c.generate_mipmap(target));
}

#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glBlitFramebuffer(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    with_gl(|c| {
        c.blit_framebuffer(
            [src_x0, src_y0, src_x1, src_y1],
            [dst_x0, dst_y0, dst_x1, dst_y1],
            mask,
            filter,
        )
    });
}

// ----- the EXT spellings: the same functions

#[no_mangle]
pub extern "C" fn glIsRenderbufferEXT(renderbuffer: GLuint) -> GLboolean {
    glIsRenderbuffer(renderbuffer)
}
#[no_mangle]
pub extern "C" fn glBindRenderbufferEXT(target: GLenum, renderbuffer: GLuint) {
    // EXT_framebuffer_object: any unused name creates a renderbuffer.
    with_gl(|c| c.bind_renderbuffer_ext(target, renderbuffer));
}
/// # Safety
/// As glDeleteRenderbuffers.
#[no_mangle]
pub unsafe extern "C" fn glDeleteRenderbuffersEXT(n: GLsizei, renderbuffers: *const GLuint) {
    // SAFETY: the same contract.
    unsafe { glDeleteRenderbuffers(n, renderbuffers) }
}
/// # Safety
/// As glGenRenderbuffers.
#[no_mangle]
pub unsafe extern "C" fn glGenRenderbuffersEXT(n: GLsizei, renderbuffers: *mut GLuint) {
    // SAFETY: the same contract.
    unsafe { glGenRenderbuffers(n, renderbuffers) }
}
#[no_mangle]
pub extern "C" fn glRenderbufferStorageEXT(
    target: GLenum,
    internalformat: GLenum,
    width: GLsizei,
    height: GLsizei,
) {
    glRenderbufferStorage(target, internalformat, width, height)
}
/// # Safety
/// As glGetRenderbufferParameteriv.
#[no_mangle]
pub unsafe extern "C" fn glGetRenderbufferParameterivEXT(
    target: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: the same contract.
    unsafe { glGetRenderbufferParameteriv(target, pname, params) }
}
#[no_mangle]
pub extern "C" fn glIsFramebufferEXT(framebuffer: GLuint) -> GLboolean {
    glIsFramebuffer(framebuffer)
}
#[no_mangle]
pub extern "C" fn glBindFramebufferEXT(target: GLenum, framebuffer: GLuint) {
    // EXT_framebuffer_object: any unused name creates a framebuffer.
    with_gl(|c| c.bind_framebuffer_ext(target, framebuffer));
}
/// # Safety
/// As glDeleteFramebuffers.
#[no_mangle]
pub unsafe extern "C" fn glDeleteFramebuffersEXT(n: GLsizei, framebuffers: *const GLuint) {
    // SAFETY: the same contract.
    unsafe { glDeleteFramebuffers(n, framebuffers) }
}
/// # Safety
/// As glGenFramebuffers.
#[no_mangle]
pub unsafe extern "C" fn glGenFramebuffersEXT(n: GLsizei, framebuffers: *mut GLuint) {
    // SAFETY: the same contract.
    unsafe { glGenFramebuffers(n, framebuffers) }
}
#[no_mangle]
pub extern "C" fn glCheckFramebufferStatusEXT(target: GLenum) -> GLenum {
    glCheckFramebufferStatus(target)
}
#[no_mangle]
pub extern "C" fn glFramebufferTexture1DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture1D(target, attachment, textarget, texture, level)
}
#[no_mangle]
pub extern "C" fn glFramebufferTexture2DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
) {
    glFramebufferTexture2D(target, attachment, textarget, texture, level)
}
#[no_mangle]
pub extern "C" fn glFramebufferTexture3DEXT(
    target: GLenum,
    attachment: GLenum,
    textarget: GLenum,
    texture: GLuint,
    level: GLint,
    zoffset: GLint,
) {
    glFramebufferTexture3D(target, attachment, textarget, texture, level, zoffset)
}
#[no_mangle]
pub extern "C" fn glFramebufferRenderbufferEXT(
    target: GLenum,
    attachment: GLenum,
    renderbuffertarget: GLenum,
    renderbuffer: GLuint,
) {
    glFramebufferRenderbuffer(target, attachment, renderbuffertarget, renderbuffer)
}
/// # Safety
/// As glGetFramebufferAttachmentParameteriv.
#[no_mangle]
pub unsafe extern "C" fn glGetFramebufferAttachmentParameterivEXT(
    target: GLenum,
    attachment: GLenum,
    pname: GLenum,
    params: *mut GLint,
) {
    // SAFETY: the same contract.
    unsafe { glGetFramebufferAttachmentParameteriv(target, attachment, pname, params) }
}
#[no_mangle]
pub extern "C" fn glGenerateMipmapEXT(target: GLenum) {
    glGenerateMipmap(target)
}
#[no_mangle]
#[allow(clippy::too_many_arguments)]
pub extern "C" fn glBlitFramebufferEXT(
    src_x0: GLint,
    src_y0: GLint,
    src_x1: GLint,
    src_y1: GLint,
    dst_x0: GLint,
    dst_y0: GLint,
    dst_x1: GLint,
    dst_y1: GLint,
    mask: GLbitfield,
    filter: GLenum,
) {
    glBlitFramebuffer(
        src_x0, src_y0, src_x1, src_y1, dst_x0, dst_y0, dst_x1, dst_y1, mask, filter,
    )
}
