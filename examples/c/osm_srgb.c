/*
 * osm_srgb.c -- sRGB textures (OpenGL 2.1 section 3.8.15, EXT_texture_sRGB)
 * in an off-screen OSMesa buffer.
 *
 * The 256 x 256 window holds one row of four 64 x 64 panels per base
 * format: SRGB8, SRGB8_ALPHA8 (blended over a grey ramp), SLUMINANCE8,
 * SLUMINANCE8_ALPHA8 (blended). Their texels' red, green and blue (or
 * luminance) are decoded from sRGB to linear before filtering; alpha is not.
 *   panel 0: a 16 x 16 texture holding every 8-bit value once, NEAREST, 4x4
 *            pixels a texel, REPLACE;
 *   panel 1: a 4 x 4 dark texture (values 0..60) magnified LINEAR, REPLACE:
 *            where a decoded 8-bit copy could round differently from float;
 *   panel 2: a 64 x 64 texture of bars, glGenerateMipmap (linear-space
 *            averages), drawn minified LINEAR_MIPMAP_LINEAR;
 *   panel 3: a texture changed by glTexSubImage2D and filled by
 *            GENERATE_MIPMAP, MODULATE with a smooth colour, LINEAR_MIPMAP_NEAREST.
 * The generic forms (SRGB, SRGB_ALPHA, SLUMINANCE,
 * COMPRESSED_SLUMINANCE_ALPHA) draw panel 3's texture of their rows.
 * COMPRESSED_SRGB and COMPRESSED_SRGB_ALPHA are only loaded (an implementation
 * may compress them: Mesa does, glemu stores them uncompressed).
 * Checked in the program (on any implementation): glGetTexImage returns the
 * stored (encoded) values, glTexSubImage stores as given, glCopyTexImage2D /
 * glCopyTexSubImage2D copy without encoding, drawing into an sRGB texture
 * through a framebuffer object stores the colour as written (GL 2.1 has no
 * FRAMEBUFFER_SRGB), the border colour is not decoded, component sizes, a
 * proxy, and a NEAREST texel within 1 of the formula of section 3.8.15.
 *
 * Usage: osm_srgb OUT.pam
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
#define P      64

/* Section 3.8.15, as an 8-bit value. */
static double to_linear(int c)
{
    double x = c / 255.0;
    return 255.0 * (x <= 0.04045 ? x / 12.92 : pow((x + 0.055) / 1.055, 2.4));
}

/* A textured quad covering the panel (col, row), texture coordinates 0..1. */
static void panel_quad(int col, int row, float inset)
{
    float x0 = (float) (col * P) + inset, y0 = (float) (row * P) + inset;
    float x1 = (float) ((col + 1) * P) - inset, y1 = (float) ((row + 1) * P) - inset;
    glBegin(GL_QUADS);
    glColor4f(1.0f, 0.9f, 0.6f, 1.0f); glTexCoord2f(0.0f, 0.0f); glVertex2f(x0, y0);
    glColor4f(0.5f, 1.0f, 0.8f, 1.0f); glTexCoord2f(1.0f, 0.0f); glVertex2f(x1, y0);
    glColor4f(0.9f, 0.7f, 1.0f, 1.0f); glTexCoord2f(1.0f, 1.0f); glVertex2f(x1, y1);
    glColor4f(1.0f, 1.0f, 1.0f, 1.0f); glTexCoord2f(0.0f, 1.0f); glVertex2f(x0, y1);
    glEnd();
}

static void filters(GLenum min, GLenum mag)
{
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, (GLint) min);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, (GLint) mag);
}

int main(int argc, char **argv)
{
    static const GLenum sized[4] = { GL_SRGB8, GL_SRGB8_ALPHA8, GL_SLUMINANCE8, GL_SLUMINANCE8_ALPHA8 };
    static const GLenum generic[4] = { GL_SRGB, GL_SRGB_ALPHA, GL_SLUMINANCE, GL_COMPRESSED_SLUMINANCE_ALPHA };
    static GLubyte all[16 * 16 * 4], dark[4 * 4 * 4], bars[64 * 64 * 4], back[64 * 64 * 4];
    unsigned char *buffer;
    OSMesaContext ctx;
    GLuint tex[4 * 4 + 2], fbo;
    GLint v;
    GLubyte px[16];
    int i, x, y, row, ok;
    float bc[4] = { 0.5f, 0.2f, 0.05f, 0.5f };

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    buffer = (unsigned char *) malloc(WIDTH * HEIGHT * 4);
    if (buffer == NULL) {
        return 1;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 0, NULL);
    if (ctx == NULL || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "no context\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_EXT_texture_sRGB") != NULL,
          "GL_EXT_texture_sRGB advertised");

    for (i = 0; i < 256; i++) {
        all[4 * i + 0] = (GLubyte) i;
        all[4 * i + 1] = (GLubyte) (255 - i);
        all[4 * i + 2] = (GLubyte) ((i * 7) & 255);
        all[4 * i + 3] = (GLubyte) ((i * 3 + 40) & 255);
    }
    for (i = 0; i < 16; i++) {
        dark[4 * i + 0] = (GLubyte) (i * 4);
        dark[4 * i + 1] = (GLubyte) (60 - i * 4);
        dark[4 * i + 2] = (GLubyte) ((i * 23) % 61);
        dark[4 * i + 3] = (GLubyte) (255 - i * 13);
    }
    for (y = 0; y < 64; y++) {
        for (x = 0; x < 64; x++) {
            GLubyte *p = bars + 4 * (y * 64 + x);
            int on = ((x / 3) + (y / 5)) & 1;
            p[0] = (GLubyte) (on ? 250 : 10);
            p[1] = (GLubyte) (on ? 30 + 3 * y : 200 - 2 * x);
            p[2] = (GLubyte) (on ? 4 * x : 60);
            p[3] = (GLubyte) (on ? 255 : 64 + 2 * y);
        }
    }

    glViewport(0, 0, WIDTH, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    /* A grey ramp behind everything, so blended panels show their alpha. */
    glBegin(GL_QUADS);
    glColor3f(0.1f, 0.1f, 0.1f); glVertex2f(0.0f, 0.0f); glVertex2f((float) WIDTH, 0.0f);
    glColor3f(0.7f, 0.6f, 0.5f); glVertex2f((float) WIDTH, (float) HEIGHT); glVertex2f(0.0f, (float) HEIGHT);
    glEnd();
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glEnable(GL_TEXTURE_2D);
    glGenTextures(4 * 4 + 2, tex);

    for (row = 0; row < 4; row++) {
        GLenum f = sized[row];
        int has_alpha = row == 1 || row == 3;
        if (has_alpha) {
            glEnable(GL_BLEND);
        } else {
            glDisable(GL_BLEND);
        }
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);

        /* Panel 0: every value, NEAREST. */
        glBindTexture(GL_TEXTURE_2D, tex[4 * row]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint) f, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
        expect_error(GL_NO_ERROR, "glTexImage2D of an sRGB format");
        filters(GL_NEAREST, GL_NEAREST);
        panel_quad(0, row, 0.0f);
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
        check(v == (GLint) f, "TEXTURE_INTERNAL_FORMAT is the format given");
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, row < 2 ? GL_TEXTURE_RED_SIZE : GL_TEXTURE_LUMINANCE_SIZE, &v);
        check(v == 8, "8-bit components");
        glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v);
        check(v == (has_alpha ? 8 : 0), "alpha size");
        memset(back, 0, sizeof back);
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        ok = 1;
        for (i = 0; i < 256; i++) {
            int want_g = row < 2 ? 255 - i : (row == 2 ? i : i);
            if (back[4 * i] != i || (row < 2 && back[4 * i + 1] != want_g)) {
                ok = 0;
            }
            if (back[4 * i + 3] != (has_alpha ? all[4 * i + 3] : 255)) {
                ok = 0;
            }
        }
        check(ok, "glGetTexImage returns the encoded values as stored");

        /* Panel 1: dark texels magnified LINEAR. */
        glBindTexture(GL_TEXTURE_2D, tex[4 * row + 1]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint) f, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, dark);
        filters(GL_LINEAR, GL_LINEAR);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
        panel_quad(1, row, 0.0f);

        /* Panel 2: glGenerateMipmap, minified. */
        glBindTexture(GL_TEXTURE_2D, tex[4 * row + 2]);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint) f, 64, 64, 0, GL_RGBA, GL_UNSIGNED_BYTE, bars);
        glGenerateMipmap(GL_TEXTURE_2D);
        expect_error(GL_NO_ERROR, "glGenerateMipmap of an sRGB texture");
        filters(GL_LINEAR_MIPMAP_LINEAR, GL_LINEAR);
        panel_quad(2, row, 0.0f);
        glBegin(GL_QUADS);
        glColor3f(1.0f, 1.0f, 1.0f);
        glTexCoord2f(0.0f, 0.0f); glVertex2f(2.0f * P + 4.0f, row * P + 4.0f);
        glTexCoord2f(1.0f, 0.0f); glVertex2f(2.0f * P + 27.0f, row * P + 4.0f);
        glTexCoord2f(1.0f, 1.0f); glVertex2f(2.0f * P + 27.0f, row * P + 27.0f);
        glTexCoord2f(0.0f, 1.0f); glVertex2f(2.0f * P + 4.0f, row * P + 27.0f);
        glEnd();

        /* Panel 3: the generic format, glTexSubImage2D, GENERATE_MIPMAP, MODULATE. */
        glBindTexture(GL_TEXTURE_2D, tex[4 * row + 3]);
        glTexParameteri(GL_TEXTURE_2D, GL_GENERATE_MIPMAP, GL_TRUE);
        glTexImage2D(GL_TEXTURE_2D, 0, (GLint) generic[row], 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
        glTexSubImage2D(GL_TEXTURE_2D, 0, 4, 4, 4, 4, GL_RGBA, GL_UNSIGNED_BYTE, dark);
        expect_error(GL_NO_ERROR, "generic sRGB format, glTexSubImage2D");
        glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
        check(back[4 * (5 * 16 + 6)] == dark[4 * (1 * 4 + 2)] && back[4 * (3 * 16 + 3)] == all[4 * (3 * 16 + 3)],
              "glTexSubImage2D stores the values as given");
        filters(GL_LINEAR_MIPMAP_NEAREST, GL_NEAREST);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
        /* 64 pixels for 16 texels: magnified, no pixel centre on a texel edge;
         * 8 and 4 pixels: levels 1 and 2 exactly (lambda 1 and 2). */
        panel_quad(3, row, 0.0f);
        panel_quad(3, row, 28.0f);
        panel_quad(3, row, 30.0f);
        glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    }
    glDisable(GL_BLEND);
    glFinish();

    /* A NEAREST texel of panel 0 (SRGB8 row, texel (5, 7) = value 117) against the formula. */
    glReadPixels(5 * 4 + 1, 7 * 4 + 1, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    fprintf(stderr, "  value 117 -> %d (formula %.3f)\n", px[0], to_linear(117));
    check(fabs(px[0] - to_linear(117)) <= 1.0 && fabs(px[1] - to_linear(255 - 117)) <= 1.0,
          "a NEAREST texel is decoded (within 1 of section 3.8.15)");

    /* The border colour is not decoded. */
    glBindTexture(GL_TEXTURE_2D, tex[16]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8, 2, 2, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
    glTexParameterfv(GL_TEXTURE_2D, GL_TEXTURE_BORDER_COLOR, bc);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_BORDER);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_BORDER);
    filters(GL_NEAREST, GL_NEAREST);
    glScissor(0, 0, 2, 2);
    glEnable(GL_SCISSOR_TEST);
    glBegin(GL_QUADS);
    glTexCoord2f(5.0f, 5.0f);
    glVertex2f(0.0f, 0.0f); glVertex2f(2.0f, 0.0f); glVertex2f(2.0f, 2.0f); glVertex2f(0.0f, 2.0f);
    glEnd();
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    check(px[0] == 128 && px[1] == 51 && px[2] == 13 && px[3] == 255, "the border colour is not decoded");
    glDisable(GL_SCISSOR_TEST);
    glDisable(GL_TEXTURE_2D);

    /* Copies take the framebuffer's values unconverted. */
    glReadPixels(200, 100, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 4);
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 200, 100, 4, 4, 0);
    expect_error(GL_NO_ERROR, "glCopyTexImage2D into SRGB8_ALPHA8");
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    check(memcmp(back, px + 4, 4) == 0, "glCopyTexImage2D copies without encoding");
    glReadPixels(10, 10, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px + 8);
    glCopyTexSubImage2D(GL_TEXTURE_2D, 0, 1, 1, 10, 10, 1, 1);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    check(memcmp(back + 4 * 5, px + 8, 4) == 0, "glCopyTexSubImage2D copies without encoding");

    /* Rendering into an sRGB texture stores the colour as written. */
    glBindTexture(GL_TEXTURE_2D, tex[17]);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_SRGB8_ALPHA8, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, NULL);
    filters(GL_NEAREST, GL_NEAREST);
    glGenFramebuffers(1, &fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, tex[17], 0);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "an SRGB8_ALPHA8 texture is colour-renderable");
    glViewport(0, 0, 4, 4);
    glClearColor(0.5f, 0.25f, 0.1f, 0.7f);
    glClear(GL_COLOR_BUFFER_BIT);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetTexImage(GL_TEXTURE_2D, 0, GL_RGBA, GL_UNSIGNED_BYTE, back);
    /* Unencoded: 0.5, 0.25, 0.1, 0.7 of 255 (within the clear's rounding); encoded 0.5 would be 188. */
    check(abs(back[0] - 128) <= 1 && abs(back[1] - 64) <= 1 && abs(back[2] - 26) <= 1 && abs(back[3] - 178) <= 1,
          "a clear into the texture stores the colour as written");
    glDeleteFramebuffers(1, &fbo);

    /* The compressed generic forms are accepted (not drawn: Mesa compresses them lossily). */
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_SRGB, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_COMPRESSED_SRGB_ALPHA, 16, 16, 0, GL_RGBA, GL_UNSIGNED_BYTE, all);
    expect_error(GL_NO_ERROR, "COMPRESSED_SRGB and COMPRESSED_SRGB_ALPHA accepted");
    glGetTexLevelParameteriv(GL_TEXTURE_2D, 0, GL_TEXTURE_ALPHA_SIZE, &v);
    check(v > 0, "COMPRESSED_SRGB_ALPHA keeps alpha");

    /* A proxy. */
    glTexImage2D(GL_PROXY_TEXTURE_2D, 0, GL_SLUMINANCE, 8, 8, 0, GL_LUMINANCE, GL_UNSIGNED_BYTE, NULL);
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_WIDTH, &v);
    check(v == 8, "a proxy SLUMINANCE image fits");
    glGetTexLevelParameteriv(GL_PROXY_TEXTURE_2D, 0, GL_TEXTURE_INTERNAL_FORMAT, &v);
    check(v == GL_SLUMINANCE, "the proxy's internal format");
    expect_error(GL_NO_ERROR, "no error left");

    glViewport(0, 0, WIDTH, HEIGHT);
    glFinish();
    if (failures > 0) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }
    if (write_image(argv[1], buffer, WIDTH, HEIGHT, 4, (long) WIDTH * 4, 1) != 0) {
        return 1;
    }
    glDeleteTextures(4 * 4 + 2, tex);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
