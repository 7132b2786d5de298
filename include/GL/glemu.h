/*
 * GL/glemu.h -- glemu's own additions to the OSMesa interface.
 *
 * Written for the glemu project. Programs that only use OSMesa and GL never
 * need this header; it names the extra OSMesaCreateContextAttribs key that
 * chooses how the accumulation buffer computes:
 *
 *   GLEMU_ACCUM_FLOAT  32-bit float per channel (the default): no wrapping,
 *                      no truncation, values beyond [-1, 1] kept until
 *                      glAccum(GL_RETURN) clamps them.
 *   GLEMU_ACCUM_MESA   the arithmetic of Mesa's 16-bit signed normalized
 *                      accumulation buffer, bit for bit (truncation on
 *                      GL_LOAD / GL_ACCUM, wrapping on overflow).
 *
 *   int attribs[] = { OSMESA_FORMAT, OSMESA_RGBA, OSMESA_ACCUM_BITS, 16,
 *                     GLEMU_ACCUM_MODE, GLEMU_ACCUM_MESA, 0 };
 *   OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, NULL);
 *
 * Without the key, the environment variable GLEMU_ACCUM=mesa or
 * GLEMU_ACCUM=float (read when a context is created) chooses; otherwise float.
 * Another value for the key makes OSMesaCreateContextAttribs return NULL.
 * Mesa's own libOSMesa rejects the key (NULL), so test for NULL and retry
 * without it when a program may run on either.
 *
 * Valid ISO C89 and C++98.
 */

#ifndef GLEMU_H
#define GLEMU_H

#include <GL/osmesa.h>

#define GLEMU_ACCUM_MODE   0x7E00
#define GLEMU_ACCUM_FLOAT  0x7E01
#define GLEMU_ACCUM_MESA   0x7E02

#endif /* GLEMU_H */
