//! The EXT and ARB spellings of core entry points: GL 1.1's (GL_EXT_texture_object,
//! GL_EXT_subtexture), 1.2's (GL_EXT_draw_range_elements), 1.3's (GL_ARB_transpose_matrix),
//! 1.4's and 1.5's (GL_EXT_secondary_color, GL_EXT_fog_coord, GL_EXT_multi_draw_arrays,
//! GL_ARB_point_parameters, GL_EXT_point_parameters, GL_ARB_window_pos,
//! GL_EXT_blend_func_separate, GL_ARB_occlusion_query), 2.0's (GL_EXT_blend_equation_separate,
//! glDrawBuffersARB of ARB_draw_buffers): each is the core function, called with the same
//! arguments (the extensions' semantics are the core's).

use crate::types::*;

/// `fn alias = core(args…)`: an export with the same signature that calls the core export;
/// `unsafe fn` for the ones taking pointers (the same contract as the core function).
macro_rules! alias {
    ($(fn $alias:ident = $core:ident($($a:ident: $t:ty),*) $(-> $r:ty)?;)*) => { $(
        /// As the core function of the same name without the suffix.
        #[no_mangle]
        pub extern "C" fn $alias($($a: $t),*) $(-> $r)? {
            crate::$core($($a),*)
        }
    )* };
    ($(unsafe fn $alias:ident = $core:ident($($a:ident: $t:ty),*) $(-> $r:ty)?;)*) => { $(
        /// As the core function of the same name without the suffix.
        ///
        /// # Safety
        /// The core function's contract.
        #[no_mangle]
        pub unsafe extern "C" fn $alias($($a: $t),*) $(-> $r)? {
            // SAFETY: the same contract as the core function.
            unsafe { crate::$core($($a),*) }
        }
    )* };
}

// GL_EXT_secondary_color
alias! {
    fn glSecondaryColor3bEXT = glSecondaryColor3b(red: GLbyte, green: GLbyte, blue: GLbyte);
    fn glSecondaryColor3dEXT = glSecondaryColor3d(red: GLdouble, green: GLdouble, blue: GLdouble);
    fn glSecondaryColor3fEXT = glSecondaryColor3f(red: GLfloat, green: GLfloat, blue: GLfloat);
    fn glSecondaryColor3iEXT = glSecondaryColor3i(red: GLint, green: GLint, blue: GLint);
    fn glSecondaryColor3sEXT = glSecondaryColor3s(red: GLshort, green: GLshort, blue: GLshort);
    fn glSecondaryColor3ubEXT = glSecondaryColor3ub(red: GLubyte, green: GLubyte, blue: GLubyte);
    fn glSecondaryColor3uiEXT = glSecondaryColor3ui(red: GLuint, green: GLuint, blue: GLuint);
    fn glSecondaryColor3usEXT = glSecondaryColor3us(red: GLushort, green: GLushort, blue: GLushort);
}
alias! {
    unsafe fn glSecondaryColor3bvEXT = glSecondaryColor3bv(v: *const GLbyte);
    unsafe fn glSecondaryColor3dvEXT = glSecondaryColor3dv(v: *const GLdouble);
    unsafe fn glSecondaryColor3fvEXT = glSecondaryColor3fv(v: *const GLfloat);
    unsafe fn glSecondaryColor3ivEXT = glSecondaryColor3iv(v: *const GLint);
    unsafe fn glSecondaryColor3svEXT = glSecondaryColor3sv(v: *const GLshort);
    unsafe fn glSecondaryColor3ubvEXT = glSecondaryColor3ubv(v: *const GLubyte);
    unsafe fn glSecondaryColor3uivEXT = glSecondaryColor3uiv(v: *const GLuint);
    unsafe fn glSecondaryColor3usvEXT = glSecondaryColor3usv(v: *const GLushort);
}
alias! {
    // The pointer is stored, not read, by the core function.
    fn glSecondaryColorPointerEXT = glSecondaryColorPointer(size: GLint, ty: GLenum, stride: GLsizei, pointer: *const c_void);
}
// GL_EXT_fog_coord
alias! {
    fn glFogCoordfEXT = glFogCoordf(coord: GLfloat);
    fn glFogCoorddEXT = glFogCoordd(coord: GLdouble);
}
alias! {
    unsafe fn glFogCoordfvEXT = glFogCoordfv(coord: *const GLfloat);
    unsafe fn glFogCoorddvEXT = glFogCoorddv(coord: *const GLdouble);
}
alias! {
    fn glFogCoordPointerEXT = glFogCoordPointer(ty: GLenum, stride: GLsizei, pointer: *const c_void);
}
// GL_EXT_multi_draw_arrays
alias! {
    unsafe fn glMultiDrawArraysEXT = glMultiDrawArrays(mode: GLenum, first: *const GLint, count: *const GLsizei, primcount: GLsizei);
    unsafe fn glMultiDrawElementsEXT = glMultiDrawElements(mode: GLenum, count: *const GLsizei, ty: GLenum, indices: *const *const c_void, primcount: GLsizei);
}
// GL_ARB_point_parameters
alias! {
    fn glPointParameterfARB = glPointParameterf(pname: GLenum, param: GLfloat);
}
alias! {
    unsafe fn glPointParameterfvARB = glPointParameterfv(pname: GLenum, params: *const GLfloat);
}
// GL_EXT_point_parameters
alias! {
    fn glPointParameterfEXT = glPointParameterf(pname: GLenum, param: GLfloat);
}
alias! {
    unsafe fn glPointParameterfvEXT = glPointParameterfv(pname: GLenum, params: *const GLfloat);
}
// GL_ARB_occlusion_query
alias! {
    fn glIsQueryARB = glIsQuery(id: GLuint) -> GLboolean;
    fn glBeginQueryARB = glBeginQuery(target: GLenum, id: GLuint);
    fn glEndQueryARB = glEndQuery(target: GLenum);
}
alias! {
    unsafe fn glGenQueriesARB = glGenQueries(n: GLsizei, ids: *mut GLuint);
    unsafe fn glDeleteQueriesARB = glDeleteQueries(n: GLsizei, ids: *const GLuint);
    unsafe fn glGetQueryivARB = glGetQueryiv(target: GLenum, pname: GLenum, params: *mut GLint);
    unsafe fn glGetQueryObjectivARB = glGetQueryObjectiv(id: GLuint, pname: GLenum, params: *mut GLint);
    unsafe fn glGetQueryObjectuivARB = glGetQueryObjectuiv(id: GLuint, pname: GLenum, params: *mut GLuint);
}

// GL_ARB_draw_buffers (exported, not named in GL_EXTENSIONS: include/GL/gl.h says why)
alias! {
    unsafe fn glDrawBuffersARB = glDrawBuffers(n: GLsizei, bufs: *const GLenum);
}

// GL_EXT_texture_object
alias! {
    fn glBindTextureEXT = glBindTexture(target: GLenum, texture: GLuint);
    fn glIsTextureEXT = glIsTexture(texture: GLuint) -> GLboolean;
}
alias! {
    unsafe fn glGenTexturesEXT = glGenTextures(n: GLsizei, textures: *mut GLuint);
    unsafe fn glDeleteTexturesEXT = glDeleteTextures(n: GLsizei, textures: *const GLuint);
    unsafe fn glAreTexturesResidentEXT = glAreTexturesResident(n: GLsizei, textures: *const GLuint, residences: *mut GLboolean) -> GLboolean;
    unsafe fn glPrioritizeTexturesEXT = glPrioritizeTextures(n: GLsizei, textures: *const GLuint, priorities: *const GLclampf);
}
// GL_EXT_subtexture
alias! {
    unsafe fn glTexSubImage1DEXT = glTexSubImage1D(target: GLenum, level: GLint, xoffset: GLint, width: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void);
    unsafe fn glTexSubImage2DEXT = glTexSubImage2D(target: GLenum, level: GLint, xoffset: GLint, yoffset: GLint, width: GLsizei, height: GLsizei, format: GLenum, ty: GLenum, pixels: *const c_void);
}
// GL_EXT_draw_range_elements
alias! {
    unsafe fn glDrawRangeElementsEXT = glDrawRangeElements(mode: GLenum, start: GLuint, end: GLuint, count: GLsizei, ty: GLenum, indices: *const c_void);
}
// GL_ARB_transpose_matrix
alias! {
    unsafe fn glLoadTransposeMatrixfARB = glLoadTransposeMatrixf(m: *const GLfloat);
    unsafe fn glLoadTransposeMatrixdARB = glLoadTransposeMatrixd(m: *const GLdouble);
    unsafe fn glMultTransposeMatrixfARB = glMultTransposeMatrixf(m: *const GLfloat);
    unsafe fn glMultTransposeMatrixdARB = glMultTransposeMatrixd(m: *const GLdouble);
}
// GL_ARB_window_pos
alias! {
    fn glWindowPos2dARB = glWindowPos2d(x: GLdouble, y: GLdouble);
    fn glWindowPos2fARB = glWindowPos2f(x: GLfloat, y: GLfloat);
    fn glWindowPos2iARB = glWindowPos2i(x: GLint, y: GLint);
    fn glWindowPos2sARB = glWindowPos2s(x: GLshort, y: GLshort);
    fn glWindowPos3dARB = glWindowPos3d(x: GLdouble, y: GLdouble, z: GLdouble);
    fn glWindowPos3fARB = glWindowPos3f(x: GLfloat, y: GLfloat, z: GLfloat);
    fn glWindowPos3iARB = glWindowPos3i(x: GLint, y: GLint, z: GLint);
    fn glWindowPos3sARB = glWindowPos3s(x: GLshort, y: GLshort, z: GLshort);
}
alias! {
    unsafe fn glWindowPos2dvARB = glWindowPos2dv(v: *const GLdouble);
    unsafe fn glWindowPos2fvARB = glWindowPos2fv(v: *const GLfloat);
    unsafe fn glWindowPos2ivARB = glWindowPos2iv(v: *const GLint);
    unsafe fn glWindowPos2svARB = glWindowPos2sv(v: *const GLshort);
    unsafe fn glWindowPos3dvARB = glWindowPos3dv(v: *const GLdouble);
    unsafe fn glWindowPos3fvARB = glWindowPos3fv(v: *const GLfloat);
    unsafe fn glWindowPos3ivARB = glWindowPos3iv(v: *const GLint);
    unsafe fn glWindowPos3svARB = glWindowPos3sv(v: *const GLshort);
}
// GL_EXT_blend_func_separate, GL_EXT_blend_equation_separate
alias! {
    fn glBlendFuncSeparateEXT = glBlendFuncSeparate(src_rgb: GLenum, dst_rgb: GLenum, src_a: GLenum, dst_a: GLenum);
    fn glBlendEquationSeparateEXT = glBlendEquationSeparate(mode_rgb: GLenum, mode_alpha: GLenum);
}
