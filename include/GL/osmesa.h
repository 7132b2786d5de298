/*
 * GL/osmesa.h -- off-screen rendering interface of glemu.
 *
 * Written for the glemu project. It declares the OSMesa API (the interface
 * of Mesa's libOSMesa.so.8, version 11.2) so that programs written for Mesa's
 * off-screen renderer build and run unchanged against glemu: the application
 * owns a plain memory buffer, makes a context current on it, and every GL
 * call renders into that buffer. The constants have the values Mesa's
 * header gives them; they are part of the binary interface.
 *
 * Valid ISO C89 and C++98.
 */

#ifndef OSMESA_H
#define OSMESA_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* Interface version. */
#define OSMESA_MAJOR_VERSION 11
#define OSMESA_MINOR_VERSION 2
#define OSMESA_PATCH_VERSION 0

/* Pixel layouts of the colour buffer (the format argument of
 * OSMesaCreateContext*, and what OSMesaGetIntegerv(OSMESA_FORMAT) returns).
 * OSMESA_RGBA, OSMESA_RGB and OSMESA_COLOR_INDEX reuse GL names; the other
 * layouts have small private numbers. */
#define OSMESA_COLOR_INDEX           GL_COLOR_INDEX
#define OSMESA_RGBA                  GL_RGBA
#define OSMESA_BGRA                  0x1
#define OSMESA_ARGB                  0x2
#define OSMESA_RGB                   GL_RGB
#define OSMESA_BGR                   0x4
#define OSMESA_RGB_565               0x5

/* OSMesaPixelStore parameters (also readable with OSMesaGetIntegerv). */
#define OSMESA_ROW_LENGTH            0x10 /* pixels per buffer row, 0 = width */
#define OSMESA_Y_UP                  0x11 /* nonzero: row 0 is the bottom row */

/* OSMesaGetIntegerv queries about the current context. */
#define OSMESA_WIDTH                 0x20
#define OSMESA_HEIGHT                0x21
#define OSMESA_FORMAT                0x22
#define OSMESA_TYPE                  0x23
#define OSMESA_MAX_WIDTH             0x24
#define OSMESA_MAX_HEIGHT            0x25

/* Keys of the zero-terminated key/value list given to
 * OSMesaCreateContextAttribs, and the values of OSMESA_PROFILE. */
#define OSMESA_DEPTH_BITS            0x30
#define OSMESA_STENCIL_BITS          0x31
#define OSMESA_ACCUM_BITS            0x32
#define OSMESA_PROFILE               0x33
#define OSMESA_CORE_PROFILE          0x34
#define OSMESA_COMPAT_PROFILE        0x35
#define OSMESA_CONTEXT_MAJOR_VERSION 0x36
#define OSMESA_CONTEXT_MINOR_VERSION 0x37

/* An off-screen rendering context; its contents are private to the library. */
typedef struct osmesa_context *OSMesaContext;

/* What OSMesaGetProcAddress returns: cast it to the function's real type
 * before calling. (In C the parameter list is left unspecified, as in Mesa,
 * so the value converts to any function pointer type.) */
#ifdef __cplusplus
typedef void (*OSMESAproc)(void);
#else
typedef void (*OSMESAproc)();
#endif

/* Create a context for colour buffers of the given format (one of the
 * OSMESA_* layouts above), with the library's default depth and stencil
 * buffers. sharelist: a context to share display lists and textures with, or NULL.
 * Returns NULL on failure. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContext(GLenum format, OSMesaContext sharelist);

/* As OSMesaCreateContext, choosing the depth, stencil and accumulation
 * buffer sizes in bits (0 = no such buffer). */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextExt(GLenum format, GLint depthBits, GLint stencilBits,
                       GLint accumBits, OSMesaContext sharelist);

/* As above, from a list of (key, value) pairs ended by a 0 key. Keys:
 * OSMESA_FORMAT, OSMESA_DEPTH_BITS, OSMESA_STENCIL_BITS, OSMESA_ACCUM_BITS,
 * OSMESA_PROFILE, OSMESA_CONTEXT_MAJOR_VERSION, OSMESA_CONTEXT_MINOR_VERSION. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaCreateContextAttribs(const int *attribList, OSMesaContext sharelist);

/* Free a context (the application's colour buffer is not touched). */
GLAPI void GLAPIENTRY
OSMesaDestroyContext(OSMesaContext ctx);

/* Bind ctx to the application's buffer of width x height pixels of the given
 * component type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT, or
 * GL_UNSIGNED_SHORT_5_6_5 for OSMESA_RGB_565) and make it current. The
 * buffer must stay valid while it is bound. Its pixels are complete after
 * glFinish or glFlush; until then rendering may still be writing them, so
 * read or write the buffer only after one of those (or after releasing the
 * context). Returns GL_FALSE on error. */
GLAPI GLboolean GLAPIENTRY
OSMesaMakeCurrent(OSMesaContext ctx, void *buffer, GLenum type,
                  GLsizei width, GLsizei height);

/* The current context, or NULL. */
GLAPI OSMesaContext GLAPIENTRY
OSMesaGetCurrentContext(void);

/* Set OSMESA_ROW_LENGTH or OSMESA_Y_UP for the current context. */
GLAPI void GLAPIENTRY
OSMesaPixelStore(GLint pname, GLint value);

/* Read one of the OSMESA_* values above for the current context. */
GLAPI void GLAPIENTRY
OSMesaGetIntegerv(GLint pname, GLint *value);

/* Size and address of the depth buffer of context c; bytesPerValue gets the
 * size of one depth value. Returns GL_FALSE (and zeros) if there is none. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetDepthBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *bytesPerValue, void **buffer);

/* Size, format and address of the colour buffer bound to context c. */
GLAPI GLboolean GLAPIENTRY
OSMesaGetColorBuffer(OSMesaContext c, GLint *width, GLint *height,
                     GLint *format, void **buffer);

/* Address of a GL or OSMesa function by name, or NULL if unknown. */
GLAPI OSMESAproc GLAPIENTRY
OSMesaGetProcAddress(const char *funcName);

/* Enable or disable clamping of colours to [0, 1] when writing a GL_FLOAT
 * colour buffer (off by default). */
GLAPI void GLAPIENTRY
OSMesaColorClamp(GLboolean enable);

/* Enable a named post-processing filter on the context at the given level
 * (0 = off). Only effective before the context is first made current. */
GLAPI void GLAPIENTRY
OSMesaPostprocess(OSMesaContext osmesa, const char *filter,
                  unsigned enable_value);

#ifdef __cplusplus
}
#endif

#endif /* OSMESA_H */
