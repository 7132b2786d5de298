/*
 * osm_fbo.c -- framebuffer objects (EXT_framebuffer_object, EXT_framebuffer_blit;
 * the core names of OpenGL 3.0) in an off-screen OSMesa buffer.
 *
 * The 256 x 256 window is cleared dark grey and gets four 120 x 120 panels
 * with an 8-pixel margin, drawn from two framebuffer objects:
 * - a 64 x 64 RGBA texture attached to a framebuffer object with a
 *   DEPTH_COMPONENT24 renderbuffer: two smooth-shaded triangles crossing in
 *   depth are rendered into it, then glGenerateMipmap builds its levels;
 *   bottom left: the texture magnified on a quad (LINEAR), with a minified
 *   copy (LINEAR_MIPMAP_NEAREST) in its corner;
 * - a 100 x 70 framebuffer object with an RGBA8 colour and a DEPTH24_STENCIL8
 *   renderbuffer: a stencil mask (a disc, colour writes off), then a
 *   smooth-shaded quad where the stencil is 1 and a depth-tested triangle
 *   everywhere; read back with glReadPixels (checked, colour and packed
 *   DEPTH_STENCIL), then blitted into the
 *   window scaled: top left NEAREST, top right LINEAR flipped vertically;
 * - bottom right: 63 x 63 pixels of the texture's framebuffer blitted NEAREST,
 *   flipped in x.
 * The window's margins must keep the clear colour (a bound framebuffer
 * object never draws into the window). A few of the spec's errors and
 * queries are checked: completeness values, INVALID_FRAMEBUFFER_OPERATION
 * from a clear with an incomplete framebuffer, a bad blit mask.
 *
 * Usage: osm_fbo OUT.pam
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
#define PANEL  120
#define MARGIN 8
#define TEX    64
#define RB_W   100
#define RB_H   70
#define PI 3.14159265358979323846

/* An orthographic projection of [0, w] x [0, h] over the whole viewport. */
static void ortho(int x, int y, int w, int h)
{
    glViewport(x, y, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, (double) w, 0.0, (double) h, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

/* Two triangles crossing in depth, into the texture's framebuffer. */
static void draw_texture_scene(void)
{
    ortho(0, 0, TEX, TEX);
    glClearColor(0.1f, 0.2f, 0.6f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.2f, 0.1f); glVertex3f(4.0f, 6.0f, -0.8f);
    glColor3f(1.0f, 0.9f, 0.1f); glVertex3f(60.0f, 14.0f, 0.8f);
    glColor3f(0.9f, 0.3f, 0.8f); glVertex3f(30.0f, 58.0f, 0.0f);
    glColor3f(0.1f, 0.9f, 0.3f); glVertex3f(6.0f, 50.0f, 0.8f);
    glColor3f(0.2f, 1.0f, 1.0f); glVertex3f(58.0f, 40.0f, -0.8f);
    glColor3f(0.9f, 0.9f, 0.9f); glVertex3f(20.0f, 4.0f, 0.0f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

/* The stencil-masked scene of the renderbuffer framebuffer. */
static void draw_renderbuffer_scene(void)
{
    int i;
    ortho(0, 0, RB_W, RB_H);
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClearStencil(0);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    /* A disc into the stencil buffer only. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glBegin(GL_POLYGON);
    for (i = 0; i < 40; i++) {
        double a = 2.0 * PI * i / 40.0;
        glVertex2f((GLfloat) (50.0 + 30.0 * cos(a)), (GLfloat) (35.0 + 30.0 * sin(a)));
    }
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    /* A smooth quad where the stencil is 1. */
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBegin(GL_QUADS);
    glColor3f(1.0f, 0.0f, 0.0f); glVertex3f(0.0f, 0.0f, 0.5f);
    glColor3f(0.0f, 1.0f, 0.0f); glVertex3f((GLfloat) RB_W, 0.0f, 0.5f);
    glColor3f(0.0f, 0.0f, 1.0f); glVertex3f((GLfloat) RB_W, (GLfloat) RB_H, 0.5f);
    glColor3f(1.0f, 1.0f, 0.0f); glVertex3f(0.0f, (GLfloat) RB_H, 0.5f);
    glEnd();
    glDisable(GL_STENCIL_TEST);
    /* A triangle everywhere, behind the quad (depth 0.5) on its left half. */
    glEnable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 1.0f, 1.0f); glVertex3f(5.0f, 30.0f, 0.9f);
    glColor3f(0.2f, 0.8f, 0.9f); glVertex3f(95.0f, 10.0f, -0.9f);
    glColor3f(0.6f, 0.3f, 0.1f); glVertex3f(95.0f, 65.0f, -0.9f);
    glEnd();
    glDisable(GL_DEPTH_TEST);
}

int main(int argc, char **argv)
{
    unsigned char *buffer;
    OSMesaContext ctx;
    GLuint tex, fbo_tex, rb_depth, fbo_rb, rb_color, rb_ds, fbo_bad;
    GLint v;
    GLuint ds;
    GLubyte px[4], row[RB_W * 4];
    GLenum err;
    int x, y, margins_ok;

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    buffer = (unsigned char *) malloc(WIDTH * HEIGHT * 4);
    if (buffer == NULL) {
        return 1;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (ctx == NULL) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_EXT_framebuffer_object") != NULL,
          "GL_EXT_framebuffer_object advertised");
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_ARB_framebuffer_object") != NULL,
          "GL_ARB_framebuffer_object advertised");
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "the window is complete");

    glClearColor(0.25f, 0.25f, 0.25f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);

    /* An incomplete framebuffer object: no attachment. */
    glGenFramebuffers(1, &fbo_bad);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_bad);
    check(glIsFramebuffer(fbo_bad), "a bound name is a framebuffer");
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_INCOMPLETE_MISSING_ATTACHMENT,
          "no attachment: INCOMPLETE_MISSING_ATTACHMENT");
    glClear(GL_COLOR_BUFFER_BIT);
    expect_error(GL_INVALID_FRAMEBUFFER_OPERATION, "clearing an incomplete framebuffer");

    /* Render to a texture. */
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glBindTexture(GL_TEXTURE_2D, 0);
    glGenFramebuffers(1, &fbo_tex);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_tex);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex, 0);
    glGenRenderbuffers(1, &rb_depth);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_depth);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, TEX, TEX);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_depth);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "texture + depth complete");
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0,
                                          GL_FRAMEBUFFER_ATTACHMENT_OBJECT_TYPE, &v);
    check(v == GL_TEXTURE, "colour attachment type TEXTURE");
    glGetIntegerv(GL_DEPTH_BITS, &v);
    check(v == 24, "24 depth bits");
    draw_texture_scene();
    expect_error(GL_NO_ERROR, "rendering into the texture");

    /* A renderbuffer framebuffer with depth and stencil in one renderbuffer. */
    glGenFramebuffers(1, &fbo_rb);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo_rb);
    glGenRenderbuffers(1, &rb_color);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_color);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_RGBA8, RB_W, RB_H);
    glGenRenderbuffers(1, &rb_ds);
    glBindRenderbuffer(GL_RENDERBUFFER, rb_ds);
    glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, RB_W, RB_H);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_STENCIL_SIZE, &v);
    check(v == 8, "DEPTH24_STENCIL8 has 8 stencil bits");
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb_ds);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, rb_ds);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "RGBA8 + DEPTH24_STENCIL8 complete");
    draw_renderbuffer_scene();
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 0 && px[1] == 0 && px[2] == 0, "outside the stencil disc: the clear colour");
    glReadPixels(0, 35, RB_W, 1, GL_RGBA, GL_UNSIGNED_BYTE, row);
    check(row[50 * 4 + 3] == 255 && (row[50 * 4] > 0 || row[50 * 4 + 1] > 0), "inside the disc: drawn");
    glReadPixels(50, 35, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &ds);
    check((ds & 0xff) == 1 && (ds >> 8) < 0xffffff, "DEPTH_STENCIL readback: stencil 1, depth drawn");
    glReadPixels(1, 1, 1, 1, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, &ds);
    check(ds == 0xffffff00u, "DEPTH_STENCIL readback outside the disc: cleared depth, stencil 0");
    expect_error(GL_NO_ERROR, "rendering into the renderbuffers");

    /* Back to the window: texture the bottom-left panel. */
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetIntegerv(GL_FRAMEBUFFER_BINDING, &v);
    check(v == 0, "window bound");
    glBindTexture(GL_TEXTURE_2D, tex);
    glGenerateMipmap(GL_TEXTURE_2D);
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 6, GL_TEXTURE_WIDTH, &v);
    check(v == 1, "glGenerateMipmap made the 1x1 level");
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    ortho(MARGIN, MARGIN, PANEL, PANEL);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(0.0f, 0.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f((GLfloat) PANEL, 0.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f((GLfloat) PANEL, (GLfloat) PANEL);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(0.0f, (GLfloat) PANEL);
    glEnd();
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_NEAREST);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(84.0f, 84.0f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(116.0f, 84.0f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(116.0f, 116.0f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(84.0f, 116.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* Blits into the window. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_rb);
    glBlitFramebuffer(0, 0, RB_W, RB_H, MARGIN, 2 * MARGIN + PANEL, MARGIN + PANEL, 2 * MARGIN + 2 * PANEL,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBlitFramebuffer(0, 0, RB_W, RB_H, 2 * MARGIN + PANEL, 2 * MARGIN + 2 * PANEL, 2 * MARGIN + 2 * PANEL,
                      2 * MARGIN + PANEL, GL_COLOR_BUFFER_BIT, GL_LINEAR);
    expect_error(GL_NO_ERROR, "scaled blits");
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_COLOR_BUFFER_BIT | 0x10, GL_NEAREST);
    expect_error(GL_INVALID_VALUE, "a blit mask with an unknown bit");
    glBlitFramebuffer(0, 0, 1, 1, 0, 0, 1, 1, GL_DEPTH_BUFFER_BIT, GL_LINEAR);
    expect_error(GL_INVALID_OPERATION, "a LINEAR depth blit");
    /* 63 source pixels onto 120: no destination pixel centre maps exactly onto a
     * source pixel edge, where NEAREST may pick either side (100 -> 120 and 70 -> 120
     * above have no such ties either). */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, fbo_tex);
    glBlitFramebuffer(0, 0, TEX - 1, TEX - 1, 2 * MARGIN + 2 * PANEL, MARGIN, 2 * MARGIN + PANEL, MARGIN + PANEL,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    expect_error(GL_NO_ERROR, "a flipped blit from the texture's framebuffer");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);

    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x\n", (unsigned) err);
        return 1;
    }
    /* The margins (never drawn) keep the window's clear colour. */
    margins_ok = 1;
    for (y = 0; y < HEIGHT; y++) {
        for (x = 0; x < MARGIN; x++) {
            const unsigned char *p = buffer + 4 * (y * WIDTH + x);
            if (p[0] != 64 || p[1] != 64 || p[2] != 64) {
                margins_ok = 0;
            }
        }
    }
    check(margins_ok, "the window's margin keeps its clear colour");
    if (failures > 0) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }

    /* The client buffer is current after glFinish; rows are bottom-up. */
    if (write_image(argv[1], buffer, WIDTH, HEIGHT, 4, (long) WIDTH * 4, 1) != 0) {
        return 1;
    }
    glDeleteFramebuffers(1, &fbo_bad);
    glDeleteFramebuffers(1, &fbo_tex);
    glDeleteFramebuffers(1, &fbo_rb);
    glDeleteRenderbuffers(1, &rb_depth);
    glDeleteRenderbuffers(1, &rb_color);
    glDeleteRenderbuffers(1, &rb_ds);
    glDeleteTextures(1, &tex);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
