/*
 * osm_shadow.c -- shadow mapping with depth textures (ARB_depth_texture,
 * ARB_shadow; OpenGL 1.4) in an off-screen OSMesa buffer.
 *
 * A 256 x 256 window holds two views of one scene (a checkered floor, a box
 * and a sphere, lit by a positional light), 128 pixels wide each:
 * - left: the depth pass renders from the light into a 256 x 256
 *   DEPTH_COMPONENT24 texture attached to a framebuffer object (draw and read
 *   buffer NONE, polygon offset); the lit pass samples it on texture unit 1
 *   with EYE_LINEAR texgen of S, T, R, Q and the texture matrix
 *   bias * light projection * light view, TEXTURE_COMPARE_MODE
 *   COMPARE_R_TO_TEXTURE, LEQUAL, LINEAR filtering (percentage closer),
 *   DEPTH_TEXTURE_MODE LUMINANCE, MODULATE over the floor's checker texture on
 *   unit 0 -- the way MuJoCo draws its shadows;
 * - right: as the Red Book's shadowmap.c: the depth pass into the window's
 *   depth buffer, glCopyTexImage2D(DEPTH_COMPONENT) into the texture, NEAREST,
 *   DEPTH_TEXTURE_MODE INTENSITY, the shadowed pass with the alpha test
 *   (GEQUAL 0.99) over an ambient-only pass.
 * Checks: depth-texture queries, completeness of a depth-only framebuffer,
 * glGetTexImage of the rendered depth, the spec's errors for mismatched
 * formats.
 *
 * Usage: osm_shadow OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 * Exits 1 if a check fails.
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"
#include "check.h"

#define WIDTH  256
#define HEIGHT 256
#define SHADOW 256
#define PI 3.14159265358979323846

/* Column-major 4 x 4 matrices. */
static void identity(GLfloat *m)
{
    int i;
    for (i = 0; i < 16; i++) {
        m[i] = (i % 5 == 0) ? 1.0f : 0.0f;
    }
}

static void multiply(GLfloat *out, const GLfloat *a, const GLfloat *b)
{
    GLfloat r[16];
    int i, j, k;
    for (j = 0; j < 4; j++) {
        for (i = 0; i < 4; i++) {
            GLfloat s = 0.0f;
            for (k = 0; k < 4; k++) {
                s += a[k * 4 + i] * b[j * 4 + k];
            }
            r[j * 4 + i] = s;
        }
    }
    memcpy(out, r, sizeof r);
}

static void perspective(GLfloat *m, double fovy, double aspect, double n, double f)
{
    double t = 1.0 / tan(fovy * PI / 360.0);
    identity(m);
    m[0] = (GLfloat) (t / aspect);
    m[5] = (GLfloat) t;
    m[10] = (GLfloat) ((f + n) / (n - f));
    m[11] = -1.0f;
    m[14] = (GLfloat) (2.0 * f * n / (n - f));
    m[15] = 0.0f;
}

static void look_at(GLfloat *m, const double *eye, const double *at, const double *up)
{
    double f[3], s[3], u[3], l;
    int i;
    for (i = 0; i < 3; i++) {
        f[i] = at[i] - eye[i];
    }
    l = sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]);
    for (i = 0; i < 3; i++) {
        f[i] /= l;
    }
    s[0] = f[1] * up[2] - f[2] * up[1];
    s[1] = f[2] * up[0] - f[0] * up[2];
    s[2] = f[0] * up[1] - f[1] * up[0];
    l = sqrt(s[0] * s[0] + s[1] * s[1] + s[2] * s[2]);
    for (i = 0; i < 3; i++) {
        s[i] /= l;
    }
    u[0] = s[1] * f[2] - s[2] * f[1];
    u[1] = s[2] * f[0] - s[0] * f[2];
    u[2] = s[0] * f[1] - s[1] * f[0];
    identity(m);
    for (i = 0; i < 3; i++) {
        m[i * 4 + 0] = (GLfloat) s[i];
        m[i * 4 + 1] = (GLfloat) u[i];
        m[i * 4 + 2] = (GLfloat) -f[i];
    }
    m[12] = (GLfloat) -(s[0] * eye[0] + s[1] * eye[1] + s[2] * eye[2]);
    m[13] = (GLfloat) -(u[0] * eye[0] + u[1] * eye[1] + u[2] * eye[2]);
    m[14] = (GLfloat) (f[0] * eye[0] + f[1] * eye[1] + f[2] * eye[2]);
}

static const double light_pos[3] = { 1.6, 4.2, 1.4 };
static const double origin[3] = { 0.0, 0.3, 0.0 };
static const double up_y[3] = { 0.0, 1.0, 0.0 };
static const double up_z[3] = { 0.0, 0.0, -1.0 };
static const double eye_pos[3] = { -2.6, 2.4, 3.4 };
static GLfloat light_proj[16], light_view[16], eye_proj[16], eye_view[16];

static void box(GLfloat x0, GLfloat y0, GLfloat z0, GLfloat x1, GLfloat y1, GLfloat z1)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 0, 1);
    glVertex3f(x0, y0, z1); glVertex3f(x1, y0, z1); glVertex3f(x1, y1, z1); glVertex3f(x0, y1, z1);
    glNormal3f(0, 0, -1);
    glVertex3f(x1, y0, z0); glVertex3f(x0, y0, z0); glVertex3f(x0, y1, z0); glVertex3f(x1, y1, z0);
    glNormal3f(1, 0, 0);
    glVertex3f(x1, y0, z1); glVertex3f(x1, y0, z0); glVertex3f(x1, y1, z0); glVertex3f(x1, y1, z1);
    glNormal3f(-1, 0, 0);
    glVertex3f(x0, y0, z0); glVertex3f(x0, y0, z1); glVertex3f(x0, y1, z1); glVertex3f(x0, y1, z0);
    glNormal3f(0, 1, 0);
    glVertex3f(x0, y1, z1); glVertex3f(x1, y1, z1); glVertex3f(x1, y1, z0); glVertex3f(x0, y1, z0);
    glNormal3f(0, -1, 0);
    glVertex3f(x0, y0, z0); glVertex3f(x1, y0, z0); glVertex3f(x1, y0, z1); glVertex3f(x0, y0, z1);
    glEnd();
}

static void sphere(double cx, double cy, double cz, double r)
{
    int i, j;
    const int slices = 24, stacks = 12;
    for (j = 0; j < stacks; j++) {
        double a0 = PI * j / stacks - PI / 2, a1 = PI * (j + 1) / stacks - PI / 2;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= slices; i++) {
            double b = 2.0 * PI * i / slices;
            double x0 = cos(a1) * cos(b), y0 = sin(a1), z0 = cos(a1) * sin(b);
            double x1 = cos(a0) * cos(b), y1 = sin(a0), z1 = cos(a0) * sin(b);
            glNormal3d(x0, y0, z0);
            glVertex3d(cx + r * x0, cy + r * y0, cz + r * z0);
            glNormal3d(x1, y1, z1);
            glVertex3d(cx + r * x1, cy + r * y1, cz + r * z1);
        }
        glEnd();
    }
}

/* The casters: a box on legs and a sphere. The floor is drawn by floor_quad. */
static void casters(void)
{
    box(-0.9f, 0.6f, -0.5f, 0.1f, 0.9f, 0.5f);
    box(-0.8f, 0.0f, -0.4f, -0.7f, 0.6f, -0.3f);
    box(-0.1f, 0.0f, 0.3f, 0.0f, 0.6f, 0.4f);
    sphere(0.8, 0.55, 0.3, 0.45);
}

static void floor_quad(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 0); glVertex3f(-2.5f, 0.0f, 2.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 4, 0); glVertex3f(2.5f, 0.0f, 2.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 4, 4); glVertex3f(2.5f, 0.0f, -2.5f);
    glMultiTexCoord2f(GL_TEXTURE0, 0, 4); glVertex3f(-2.5f, 0.0f, -2.5f);
    glEnd();
}

static void scene(int textured)
{
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glEnable(GL_TEXTURE_2D);
    }
    floor_quad();
    if (textured) {
        glActiveTexture(GL_TEXTURE0);
        glDisable(GL_TEXTURE_2D);
    }
    casters();
}

/* Depth from the light, into whatever depth buffer is bound. */
static void depth_pass(int x, int y, int size)
{
    glViewport(x, y, size, size);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(light_proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(light_view);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    glDisable(GL_LIGHTING);
    scene(0);
    glDisable(GL_POLYGON_OFFSET_FILL);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
}

static void camera(int x)
{
    glViewport(x, 0, WIDTH / 2, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadMatrixf(eye_proj);
    glMatrixMode(GL_MODELVIEW);
    glLoadMatrixf(eye_view);
}

static void lights(int diffuse)
{
    GLfloat pos[4], amb[4] = { 0.25f, 0.25f, 0.28f, 1.0f }, dif[4] = { 0.9f, 0.85f, 0.75f, 1.0f };
    GLfloat none[4] = { 0, 0, 0, 1 };
    pos[0] = (GLfloat) light_pos[0]; pos[1] = (GLfloat) light_pos[1];
    pos[2] = (GLfloat) light_pos[2]; pos[3] = 1.0f;
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightfv(GL_LIGHT0, GL_AMBIENT, amb);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, diffuse ? dif : none);
    glLightfv(GL_LIGHT0, GL_SPECULAR, none);
    glEnable(GL_COLOR_MATERIAL);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glColor3f(0.8f, 0.75f, 0.7f);
}

/* Texgen S, T, R, Q giving world coordinates (planes given under the camera
 * matrix), and the texture matrix that maps them into the light's depth map. */
static void shadow_lookup(GLenum unit)
{
    static const GLfloat sp[4] = { 1, 0, 0, 0 }, tp[4] = { 0, 1, 0, 0 }, rp[4] = { 0, 0, 1, 0 }, qp[4] = { 0, 0, 0, 1 };
    GLfloat bias[16], m[16];
    identity(bias);
    bias[0] = bias[5] = bias[10] = 0.5f;
    bias[12] = bias[13] = bias[14] = 0.5f;
    multiply(m, bias, light_proj);
    multiply(m, m, light_view);
    glActiveTexture(unit);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGeni(GL_Q, GL_TEXTURE_GEN_MODE, GL_EYE_LINEAR);
    glTexGenfv(GL_S, GL_EYE_PLANE, sp);
    glTexGenfv(GL_T, GL_EYE_PLANE, tp);
    glTexGenfv(GL_R, GL_EYE_PLANE, rp);
    glTexGenfv(GL_Q, GL_EYE_PLANE, qp);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_GEN_Q);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(m);
    glMatrixMode(GL_MODELVIEW);
    glEnable(GL_TEXTURE_2D);
}

static void shadow_lookup_off(GLenum unit)
{
    glActiveTexture(unit);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glDisable(GL_TEXTURE_GEN_Q);
    glDisable(GL_TEXTURE_2D);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glActiveTexture(GL_TEXTURE0);
}

static void depth_params(GLenum filter, GLenum mode)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, filter);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_R_TO_TEXTURE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    glTexParameteri(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, mode);
}

int main(int argc, char **argv)
{
    unsigned char *buffer;
    OSMesaContext ctx;
    GLuint checker, shadow_fbo_tex, shadow_copy_tex, fbo;
    GLubyte texels[8 * 8 * 4];
    GLfloat *depth;
    GLint v;
    int i, j, lit, shadowed;
    double lo, hi;
    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    buffer = (unsigned char *) malloc(WIDTH * HEIGHT * 4);
    depth = (GLfloat *) malloc(SHADOW * SHADOW * sizeof(GLfloat));
    if (buffer == NULL || depth == NULL) {
        return 1;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (ctx == NULL || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_ARB_depth_texture") != NULL, "GL_ARB_depth_texture advertised");
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_ARB_shadow") != NULL, "GL_ARB_shadow advertised");

    perspective(light_proj, 50.0, 1.0, 2.0, 8.0);
    look_at(light_view, light_pos, origin, up_z);
    perspective(eye_proj, 45.0, 0.5, 1.0, 12.0);
    look_at(eye_view, eye_pos, origin, up_y);

    /* A checker texture for the floor, on unit 0. */
    for (j = 0; j < 8; j++) {
        for (i = 0; i < 8; i++) {
            GLubyte c = ((i + j) & 1) ? 230 : 120;
            texels[4 * (j * 8 + i) + 0] = c;
            texels[4 * (j * 8 + i) + 1] = (GLubyte) (c - 20);
            texels[4 * (j * 8 + i) + 2] = (GLubyte) (c - 60);
            texels[4 * (j * 8 + i) + 3] = 255;
        }
    }
    glGenTextures(1, &checker);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, checker);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 8, 8, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);

    /* Errors of GL 1.4 §3.8.1 for depth formats. */
    glActiveTexture(GL_TEXTURE1);
    glGenTextures(1, &shadow_fbo_tex);
    glBindTexture(GL_TEXTURE_2D, shadow_fbo_tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, SHADOW, SHADOW, 0, GL_RGBA, GL_FLOAT, NULL);
    expect_error(GL_INVALID_OPERATION, "depth internal format with RGBA data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, SHADOW, SHADOW, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    expect_error(GL_INVALID_OPERATION, "RGBA internal format with depth data");
    glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT24, SHADOW, SHADOW, 0, GL_DEPTH_COMPONENT, GL_FLOAT, NULL);
    expect_error(GL_NO_ERROR, "a DEPTH_COMPONENT24 texture");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    check(v == 24, "TEXTURE_DEPTH_SIZE 24");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_DEPTH_TEXTURE_MODE, &v);
    check(v == GL_LUMINANCE, "DEPTH_TEXTURE_MODE starts LUMINANCE");
    glGetTexParameteriv(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, &v);
    check(v == GL_NONE, "TEXTURE_COMPARE_MODE starts NONE");
    depth_params(GL_LINEAR, GL_LUMINANCE);

    glClearColor(0.15f, 0.17f, 0.22f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    /* Left: the depth pass into a depth-only framebuffer object. */
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, shadow_fbo_tex, 0);
    /* ARB_framebuffer_object §4.4.4.2 makes this INCOMPLETE_DRAW_BUFFER (glemu);
     * Mesa applies the later rule without that check (COMPLETE). */
    fprintf(stderr, "depth only, draw buffer COLOR_ATTACHMENT0: status 0x%04x\n",
            (unsigned) glCheckFramebufferStatus(GL_FRAMEBUFFER));
    glDrawBuffer(GL_NONE);
    glReadBuffer(GL_NONE);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "depth only, buffers NONE: complete");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    check(v == GL_TEXTURE, "the depth attachment is a texture");
    glGetIntegerv(GL_DEPTH_BITS, &v);
    check(v == 24, "DEPTH_BITS 24 in the framebuffer object");
    depth_pass(0, 0, SHADOW);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    expect_error(GL_NO_ERROR, "the depth pass");

    /* The rendered depths: the floor's far corners and the casters nearer. */
    glGetTexImage(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, GL_FLOAT, depth);
    lo = 1.0; hi = 0.0;
    for (i = 0; i < SHADOW * SHADOW; i++) {
        if (depth[i] < lo) lo = depth[i];
        if (depth[i] > hi) hi = depth[i];
    }
    fprintf(stderr, "depth map range %.4f .. %.4f\n", lo, hi);
    check(lo > 0.3 && lo < 0.9 && hi <= 1.0 && hi > lo + 0.05, "the depth map holds the scene");

    camera(0);
    lights(1);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, checker);
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_2D, shadow_fbo_tex);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    shadow_lookup(GL_TEXTURE1);
    glEnable(GL_DEPTH_TEST);
    scene(1);
    shadow_lookup_off(GL_TEXTURE1);

    /* Right: the Red Book's way, through the window's depth buffer. */
    glDisable(GL_LIGHTING);
    glEnable(GL_SCISSOR_TEST);
    glScissor(WIDTH / 2, 0, WIDTH / 2, HEIGHT);
    depth_pass(WIDTH / 2, 0, HEIGHT / 2);
    glActiveTexture(GL_TEXTURE1);
    glGenTextures(1, &shadow_copy_tex);
    glBindTexture(GL_TEXTURE_2D, shadow_copy_tex);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT, WIDTH / 2, 0, HEIGHT / 2, HEIGHT / 2, 0);
    expect_error(GL_NO_ERROR, "glCopyTexImage2D of the depth buffer");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_DEPTH_SIZE, &v);
    check(v == 24, "the copy keeps 24 bits");
    depth_params(GL_NEAREST, GL_INTENSITY);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    camera(WIDTH / 2);
    /* Ambient everywhere, then the lit colour where the comparison passes. */
    lights(0);
    scene(1);
    lights(1);
    glDepthFunc(GL_LEQUAL);
    glActiveTexture(GL_TEXTURE1);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    shadow_lookup(GL_TEXTURE1);
    glAlphaFunc(GL_GEQUAL, 0.99f);
    glEnable(GL_ALPHA_TEST);
    scene(1);
    glDisable(GL_ALPHA_TEST);
    shadow_lookup_off(GL_TEXTURE1);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
    expect_error(GL_NO_ERROR, "the lit passes");

    /* Some floor pixels are in shadow and some are lit on both sides. */
    lit = shadowed = 0;
    for (i = 0; i < WIDTH * HEIGHT; i++) {
        int s = buffer[4 * i] + buffer[4 * i + 1] + buffer[4 * i + 2];
        if (s > 450) lit++;
        if (s > 60 && s < 200) shadowed++;
    }
    fprintf(stderr, "lit %d shadowed %d\n", lit, shadowed);
    check(lit > 2000 && shadowed > 2000, "lit and shadowed pixels");

    if (failures > 0) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }
    if (write_image(argv[1], buffer, WIDTH, HEIGHT, 4, (long) WIDTH * 4, 1) != 0) {
        return 1;
    }
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &checker);
    glDeleteTextures(1, &shadow_fbo_tex);
    glDeleteTextures(1, &shadow_copy_tex);
    OSMesaDestroyContext(ctx);
    free(depth);
    free(buffer);
    return 0;
}
