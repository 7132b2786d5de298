/*
 * GL/glemu_glx.h -- the GLX entry points glemu's libGL.so.1 exports.
 *
 * Written for the glemu project. The Linux OpenGL ABI has libGL.so.1 export
 * glXGetProcAddressARB (and GLX 1.4's glXGetProcAddress), and loaders such as
 * glad's take every gl* function through it:
 *
 *   void *lib = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
 *   PFN... get = dlsym(lib, "glXGetProcAddressARB");
 *   glClear = (PFNGLCLEARPROC) get((const GLubyte *) "glClear");
 *
 * glemu has no X display and no other GLX function: contexts are OSMesa
 * contexts (GL/osmesa.h). Both functions return what OSMesaGetProcAddress
 * returns for the name (NULL for a name glemu does not export, and for NULL).
 *
 * Valid ISO C89 and C++98.
 */

#ifndef GLEMU_GLX_H
#define GLEMU_GLX_H

#include <GL/gl.h>

#ifdef __cplusplus
extern "C" {
#endif

/* A function pointer of any type, cast to its real type before the call. */
typedef void (*GLEMUglxproc)(void);

GLAPI GLEMUglxproc GLAPIENTRY glXGetProcAddressARB(const GLubyte *procName);
GLAPI GLEMUglxproc GLAPIENTRY glXGetProcAddress(const GLubyte *procName);

#ifdef __cplusplus
}
#endif

#endif /* GLEMU_GLX_H */
