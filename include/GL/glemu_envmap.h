/*
 * GL/glemu_envmap.h -- glemu's environment-map tools, beyond GL.
 *
 * Written for the glemu project. Plain functions over caller-provided float
 * RGBA images; they need no GL context and touch no GL state. Link with
 * glemu's libOSMesa.so (Mesa's library does not have them).
 *
 * Images: 4 floats (R, G, B, A) per texel, tightly packed, row by row, the
 * first row at t = 0 -- exactly what glTexImage2D(..., GL_RGBA, GL_FLOAT, p)
 * reads with the default unpack modes, and what glGetTexImage writes.
 *
 * Cube maps: faces[0..5] in GL's order +X, -X, +Y, -Y, +Z, -Z
 * (GL_TEXTURE_CUBE_MAP_POSITIVE_X + i), each face_size x face_size, oriented
 * as GL reads them (GL 2.1 Table 3.19).
 *
 * Sphere map: GL's GL_SPHERE_MAP parameterisation (a mirrored ball seen by a
 * viewer looking down -z): direction r at m = 2 sqrt(rx^2 + ry^2 + (rz+1)^2),
 * s = rx/m + 1/2, t = ry/m + 1/2. Texels outside the disc hold the -z value.
 *
 * Latitude/longitude map: s = 1/2 + atan2(rx, -rz) / (2 pi) (longitude from
 * -z towards +x), t = 1/2 + asin(ry) / pi (-y is the first row).
 *
 * Dual paraboloid: front image for rz >= 0 at s = (rx/(1+rz) + 1)/2,
 * t = (ry/(1+rz) + 1)/2; back image for rz < 0 at s = (rx/(1-rz) + 1)/2,
 * t = (ry/(1-rz) + 1)/2 (not mirrored: rim directions share (s, t)).
 *
 * Resampling filter: each output texel is the mean of supersample x
 * supersample samples at sub-texel centres, each a bilinear lookup of the
 * source towards the direction the output shows there (cube maps: bilinear
 * within a face, taps beyond an edge from the adjacent face). supersample is
 * 1 (bilinear at the texel centre) to 16.
 *
 * Return values: GLEMU_ENVMAP_OK (0), or a negative code; on error nothing is
 * written. Input and output arrays may overlap (results are computed before
 * any output is written). Sizes are limited to GLEMU_ENVMAP_MAX_SIZE per side,
 * and the work of one call so that none runs for more than a few minutes:
 * a conversion to at most 2^32 output texels x supersample^2 (else
 * GLEMU_ENVMAP_TOO_LARGE).
 *
 * Valid ISO C89 and C++98.
 */

#ifndef GLEMU_ENVMAP_H
#define GLEMU_ENVMAP_H

#ifdef __cplusplus
extern "C" {
#endif

#define GLEMU_ENVMAP_OK             0
#define GLEMU_ENVMAP_NULL_POINTER (-1) /* a NULL or misaligned pointer */
#define GLEMU_ENVMAP_BAD_SIZE     (-2) /* a size <= 0 */
#define GLEMU_ENVMAP_TOO_LARGE    (-3) /* a size above the limit, or too much work */
#define GLEMU_ENVMAP_BAD_VALUE    (-4) /* supersample outside 1..16, exponent NaN or < 0 */
#define GLEMU_ENVMAP_INTERNAL     (-5) /* a bug in glemu, caught */
#define GLEMU_ENVMAP_NO_CONTEXT   (-6) /* glemuCaptureCube without a current context */

#define GLEMU_ENVMAP_MAX_SIZE      16384
#define GLEMU_ENVMAP_MAX_SUPERSAMPLE 16

#define GLEMU_ENVMAP_API extern

/* Cube map (six face_size^2 faces) -> out_size^2 sphere map in out. */
GLEMU_ENVMAP_API int glemuCubeToSphere(int face_size, const float *const faces[6],
                                       int out_size, int supersample, float *out);

/* in_size^2 sphere map -> cube map of six face_size^2 faces. */
GLEMU_ENVMAP_API int glemuSphereToCube(int in_size, const float *sphere,
                                       int face_size, int supersample, float *const faces[6]);

/* Cube map -> out_width x out_height latitude/longitude map in out. */
GLEMU_ENVMAP_API int glemuCubeToLatLong(int face_size, const float *const faces[6],
                                        int out_width, int out_height, int supersample, float *out);

/* in_width x in_height latitude/longitude map -> cube map. */
GLEMU_ENVMAP_API int glemuLatLongToCube(int in_width, int in_height, const float *latlong,
                                        int face_size, int supersample, float *const faces[6]);

/* Cube map -> two out_size^2 paraboloid images, front (rz >= 0) and back. */
GLEMU_ENVMAP_API int glemuCubeToParaboloid(int face_size, const float *const faces[6],
                                           int out_size, int supersample, float *front, float *back);

/* Two in_size^2 paraboloid images -> cube map. */
GLEMU_ENVMAP_API int glemuParaboloidToCube(int in_size, const float *front, const float *back,
                                           int face_size, int supersample, float *const faces[6]);

/* Diffuse irradiance cube map (look up with GL_NORMAL_MAP texgen) by brute
 * force: for each output texel direction n, the sum over every input texel of
 * L * max(0, n . w) * (texel solid angle), divided by pi (a constant
 * environment stays itself). Cost: 6 out_size^2 x 6 face_size^2; at most 2^36
 * texel pairs (else GLEMU_ENVMAP_TOO_LARGE). Use a small out_size (16-32). */
GLEMU_ENVMAP_API int glemuIrradianceBruteForce(int face_size, const float *const faces[6],
                                               int out_size, float *const out[6]);

/* The same map from 9 spherical-harmonic coefficients (Ramamoorthi and
 * Hanrahan 2001). coeffs, when not NULL, receives the 9 RGBA coefficients
 * L_lm (36 floats) in the order (0,0) (1,-1) (1,0) (1,1) (2,-2) (2,-1) (2,0)
 * (2,1) (2,2). It differs from the brute force by at most 3/(32 pi) times the
 * environment's integral. */
GLEMU_ENVMAP_API int glemuIrradianceSH9(int face_size, const float *const faces[6],
                                        int out_size, float *const out[6], float *coeffs);

/* Glossy prefiltered cube map (look up with GL_REFLECTION_MAP): per output
 * direction r, sum L max(0, r . w)^exponent dw / sum max(0, r . w)^exponent dw
 * (a Phong lobe; a constant environment stays itself). exponent >= 0, may be
 * +infinity (mirror). At most 2^34 texel pairs. */
GLEMU_ENVMAP_API int glemuGlossy(int face_size, const float *const faces[6],
                                 int out_size, float exponent, float *const out[6]);

/* Make a cube map from the scene (the lecture's "texture creation from scene"): with a
 * current OSMesa context whose buffer is at least face_size x face_size, for each face
 * +X, -X, +Y, -Y, +Z, -Z in turn set the viewport to face_size^2, the projection to
 * glFrustum(-znear, znear, -znear, znear, znear, zfar) (90 degrees) and the modelview to
 * the face's view from center[3] (window x along the face's s, window y along t, as
 * Table 3.19 orients it), call draw(user), and read the face back as RGBA floats into
 * faces[f] (face_size^2 * 4 floats, first row t = 0, ready for glTexImage2D). draw should
 * clear what it needs and may push/multiply/pop the modelview but not replace it; it may
 * call any gl* function. The viewport, matrix mode, both matrices and the pack pixel-store
 * state are restored afterwards. Returns 0, or -1 (NULL center, draw or faces), -2 (size
 * <= 0), -3 (size above 16384 or above the current buffer), -4 (znear <= 0 or zfar <=
 * znear or not finite), GLEMU_ENVMAP_NO_CONTEXT (no current context). */
GLEMU_ENVMAP_API int glemuCaptureCube(const float center[3], int face_size, float znear,
                                      float zfar, void (*draw)(void *user), void *user,
                                      float *const faces[6]);

#ifdef __cplusplus
}
#endif

#endif /* GLEMU_ENVMAP_H */
