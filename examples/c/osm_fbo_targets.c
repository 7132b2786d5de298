/*
 * osm_fbo_targets.c -- what a framebuffer object can render into besides a
 * 2D texture's level 0 and a renderbuffer, and a multisample depth and
 * stencil resolve (ARB_framebuffer_object; GL 3.0 §4.4).
 *
 * The 256 x 192 window, cleared dark grey, gets four 112 x 80 panels:
 * - bottom left: a 1D texture (64 texels) rendered into through
 *   glFramebufferTexture1D (a smooth-shaded line across it), then drawn
 *   stretched on a quad;
 * - bottom right: a cube map whose +X and -Z faces (32 x 32) were rendered
 *   into through glFramebufferTexture2D with the face targets (a different
 *   smooth-shaded triangle on each), the other faces cleared to flat colours,
 *   drawn on two quads with explicit (s, t, r) pointing into each face;
 * - top left: a 64 x 64 texture with a mipmap chain whose levels 1 and 2
 *   were rendered into (a triangle each on a clear of its own colour), drawn
 *   minified so NEAREST_MIPMAP_NEAREST picks level 1 on one quad and level 2
 *   on another, and read back with glGetTexImage;
 * - top right: a 4-sample framebuffer with RGBA8 and DEPTH24_STENCIL8
 *   renderbuffers: two triangles crossing in depth with the stencil counting
 *   the layers; depth and stencil resolved by glBlitFramebuffer into a
 *   single-sample framebuffer, where a quad at a middle depth, drawn only
 *   where the resolved stencil is 2 and only where it passes the resolved
 *   depth, marks what the resolve kept; blitted into the window.
 * Checks: completeness of each target, the attachment queries (texture level,
 * cube face), and that nothing reached the window while a framebuffer object
 * was bound.
 *
 * Usage: osm_fbo_targets OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 * Exits 1 if a check fails.
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#define GL_GLEXT_PROTOTYPES 1
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"
#include "check.h"

#define WIDTH 256
#define HEIGHT 192
#define PANEL_W 112
#define PANEL_H 80
#define MARGIN 8
#define MS 80

static void ortho_unit(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void triangle(float r, float g, float b, float z0, float z1)
{
    glBegin(GL_TRIANGLES);
    glColor3f(r, g, b);
    glVertex3f(-0.9f, -0.8f, z0);
    glColor3f(g, b, r);
    glVertex3f(0.85f, -0.3f, z1);
    glColor3f(b, r, g);
    glVertex3f(-0.2f, 0.9f, z1);
    glEnd();
}

static GLuint framebuffer(void)
{
    GLuint f;
    glGenFramebuffers(1, &f);
    glBindFramebuffer(GL_FRAMEBUFFER, f);
    return f;
}

static void window_panel(int col, int row)
{
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(MARGIN + col * (PANEL_W + 2 * MARGIN), MARGIN + row * (PANEL_H + 2 * MARGIN), PANEL_W, PANEL_H);
    ortho_unit();
}

static void one_d(void)
{
    GLuint tex, fbo;
    GLint v;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_1D, tex);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA8, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_1D, 0);
    fbo = framebuffer();
    glFramebufferTexture1D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_1D, tex, 0);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "a 1D texture is a complete colour attachment");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    check(v == GL_TEXTURE, "the attachment is a texture");
    glViewport(0, 0, 64, 1);
    ortho_unit();
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.2f, 0.0f);
    glVertex2f(-0.8f, 0.0f);
    glColor3f(0.0f, 0.6f, 1.0f);
    glVertex2f(0.7f, 0.0f);
    glEnd();

    window_panel(0, 0);
    glBindTexture(GL_TEXTURE_1D, tex);
    glEnable(GL_TEXTURE_1D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glBegin(GL_QUADS);
    glTexCoord1f(0.0f); glVertex2f(-1.0f, -1.0f);
    glTexCoord1f(1.0f); glVertex2f(1.0f, -1.0f);
    glTexCoord1f(1.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord1f(0.0f); glVertex2f(-1.0f, 1.0f);
    glEnd();
    glDisable(GL_TEXTURE_1D);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
}

static void cube(void)
{
    static const float flat[6][3] = {
        { 0, 0, 0 }, { 0.9f, 0.9f, 0.2f }, { 0.2f, 0.9f, 0.9f }, { 0.9f, 0.2f, 0.9f }, { 0.5f, 0.5f, 0.5f }, { 0, 0, 0 }
    };
    GLuint tex, fbo;
    GLint v;
    int face;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    for (face = 0; face < 6; face++)
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, 0, GL_RGBA8, 32, 32, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_CUBE_MAP, 0);
    fbo = framebuffer();
    glViewport(0, 0, 32, 32);
    ortho_unit();
    for (face = 0; face < 6; face++) {
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_CUBE_MAP_POSITIVE_X + face, tex, 0);
        check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "a cube face is a complete colour attachment");
        glClearColor(flat[face][0], flat[face][1], flat[face][2], 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (face == 0)
            triangle(1.0f, 0.3f, 0.1f, 0.0f, 0.0f);
        if (face == 5)
            triangle(0.1f, 0.4f, 1.0f, 0.0f, 0.0f);
    }
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_CUBE_MAP_FACE, &v);
    check(v == GL_TEXTURE_CUBE_MAP_NEGATIVE_Z, "the attachment query names the face");

    window_panel(1, 0);
    glBindTexture(GL_TEXTURE_CUBE_MAP, tex);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    /* Left half: +X (major axis x = 1, s = -z, t = -y); right half: -Z (s = -x, t = -y). */
    glBegin(GL_QUADS);
    glTexCoord3f(1.0f, 0.9f, 0.9f); glVertex2f(-1.0f, -1.0f);
    glTexCoord3f(1.0f, 0.9f, -0.9f); glVertex2f(-0.02f, -1.0f);
    glTexCoord3f(1.0f, -0.9f, -0.9f); glVertex2f(-0.02f, 1.0f);
    glTexCoord3f(1.0f, -0.9f, 0.9f); glVertex2f(-1.0f, 1.0f);
    glTexCoord3f(0.9f, 0.9f, -1.0f); glVertex2f(0.02f, -1.0f);
    glTexCoord3f(-0.9f, 0.9f, -1.0f); glVertex2f(1.0f, -1.0f);
    glTexCoord3f(-0.9f, -0.9f, -1.0f); glVertex2f(1.0f, 1.0f);
    glTexCoord3f(0.9f, -0.9f, -1.0f); glVertex2f(0.02f, 1.0f);
    glEnd();
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
}

static void mip_levels(void)
{
    static unsigned char level1[32 * 32 * 4];
    GLuint tex, fbo;
    GLint v;
    int level, i, red = 0;
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    for (level = 0; level <= 6; level++)
        glTexImage2D(GL_TEXTURE_2D, level, GL_RGBA8, 64 >> level, 64 >> level, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST_MIPMAP_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glBindTexture(GL_TEXTURE_2D, 0);
    fbo = framebuffer();
    ortho_unit();
    for (level = 0; level <= 6; level++) {
        int s = 64 >> level;
        glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, level);
        check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "a mipmap level is a complete colour attachment");
        glViewport(0, 0, s, s);
        glClearColor(level == 1 ? 0.8f : 0.2f, level == 2 ? 0.8f : 0.2f, level >= 3 ? 0.8f : 0.2f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT);
        if (level == 1 || level == 2)
            triangle(1.0f, 1.0f, level == 1 ? 0.0f : 1.0f, 0.0f, 0.0f);
    }
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_FRAMEBUFFER_ATTACHMENT_TEXTURE_LEVEL, &v);
    check(v == 6, "the attachment query names the level");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glBindTexture(GL_TEXTURE_2D, tex);
    glGetTexImage(GL_TEXTURE_2D, 1, GL_RGBA, GL_UNSIGNED_BYTE, level1);
    for (i = 0; i < 32 * 32; i++)
        if (level1[4 * i] == 204 && level1[4 * i + 1] == 51 && level1[4 * i + 2] == 51)
            red++;
    check(red > 100 && red < 32 * 32 - 100, "glGetTexImage of level 1: its clear colour around the triangle");

    window_panel(0, 1);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    /* 64 texels over 32 pixels: level 1; over 16 pixels: level 2. */
    glViewport(2 * MARGIN, 3 * MARGIN + PANEL_H + 8, 32, 32);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
    glViewport(8 * MARGIN, 3 * MARGIN + PANEL_H + 8, 16, 16);
    glBegin(GL_QUADS);
    glTexCoord2f(0, 0); glVertex2f(-1, -1);
    glTexCoord2f(1, 0); glVertex2f(1, -1);
    glTexCoord2f(1, 1); glVertex2f(1, 1);
    glTexCoord2f(0, 1); glVertex2f(-1, 1);
    glEnd();
    glDisable(GL_TEXTURE_2D);
    glDeleteFramebuffers(1, &fbo);
    glDeleteTextures(1, &tex);
}

static void multisample_resolve(void)
{
    GLuint ms, ss, rb[4];
    GLint samples = 0;
    glGenRenderbuffers(4, rb);
    ms = framebuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, rb[0]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_RGBA8, MS, MS);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[0]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[1]);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, 4, GL_DEPTH24_STENCIL8, MS, MS);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[1]);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "4-sample colour + depth/stencil complete");
    glGetIntegerv(GL_SAMPLES, &samples);
    check(samples == 4, "GL_SAMPLES 4");
    glViewport(0, 0, MS, MS);
    ortho_unit();
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 0, 0xff);
    glStencilOp(GL_KEEP, GL_INCR, GL_INCR);
    triangle(0.9f, 0.3f, 0.1f, -0.6f, 0.6f);
    glRotatef(180.0f, 0.0f, 0.0f, 1.0f);
    triangle(0.1f, 0.5f, 0.9f, 0.6f, -0.6f);
    glLoadIdentity();

    ss = framebuffer();
    glBindRenderbuffer(GL_RENDERBUFFER, rb[2]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, MS, MS);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb[2]);
    glBindRenderbuffer(GL_RENDERBUFFER, rb[3]);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, MS, MS);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb[3]);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb[3]);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "single-sample colour + depth/stencil complete");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, ss);
    glBlitFramebuffer(0, 0, MS, MS, 0, 0, MS, MS, GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT, GL_NEAREST);
    expect_error(GL_NO_ERROR, "resolving colour, depth and stencil");
    glBindFramebuffer(GL_FRAMEBUFFER, ss);
    /* Where both triangles overlap (stencil 2), a quad at z -0.3 passes only where the
     * resolved depth is farther. */
    glStencilFunc(GL_EQUAL, 2, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glVertex3f(-1.0f, -1.0f, -0.3f);
    glVertex3f(1.0f, -1.0f, -0.3f);
    glVertex3f(1.0f, 1.0f, -0.3f);
    glVertex3f(-1.0f, 1.0f, -0.3f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    glDisable(GL_DEPTH_TEST);

    glBindFramebuffer(GL_READ_FRAMEBUFFER, ss);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, MS, MS, 3 * MARGIN + PANEL_W, 3 * MARGIN + PANEL_H, 3 * MARGIN + PANEL_W + MS, 3 * MARGIN + PANEL_H + MS,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    expect_error(GL_NO_ERROR, "the resolved picture into the window");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &ms);
    glDeleteFramebuffers(1, &ss);
    glDeleteRenderbuffers(4, rb);
}

int main(int argc, char **argv)
{
    OSMesaContext ctx;
    unsigned char *buffer;
    GLenum err;
    int x, corner_ok;
    if (argc != 2) {
        fprintf(stderr, "usage: osm_fbo_targets OUT.pam\n");
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    buffer = (unsigned char *) malloc(WIDTH * HEIGHT * 4);
    if (!ctx || !buffer || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "no OSMesa context\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    one_d();
    cube();
    mip_levels();
    multisample_resolve();
    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x\n", (unsigned) err);
        return 1;
    }
    /* The bottom row's first pixels are margin: never drawn. */
    corner_ok = 1;
    for (x = 0; x < MARGIN; x++)
        if (buffer[4 * x] != 64 || buffer[4 * x + 1] != 64 || buffer[4 * x + 2] != 64)
            corner_ok = 0;
    check(corner_ok, "the window's margin keeps its clear colour");
    if (failures > 0) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }
    if (write_image(argv[1], buffer, WIDTH, HEIGHT, 4, (long) WIDTH * 4, 1) != 0)
        return 1;
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
