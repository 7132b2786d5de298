/*
 * osm_deep.c -- OSMesa with 16-bit and float colour buffers.
 *
 *   osm_deep FORMAT TYPE OUT
 *
 * FORMAT is RGBA, BGRA, ARGB, RGB or BGR; TYPE is u16 or f32. Draws a 64x64
 * scene that exercises what such buffers hold beyond 8 bits: a lit,
 * smooth-shaded strip, alpha blending, additive blending past 1.0, a clear
 * colour outside [0, 1], a textured quad, a colour mask and glAccum. Writes
 * to OUT the client buffer as OSMesa left it after glFinish, followed by
 * glReadPixels(GL_RGBA, GL_FLOAT) of the whole buffer. Prints "renderer:" and
 * "version:" on stderr; exits 3 when OSMesaMakeCurrent refuses the buffer.
 *
 * Written for glemu's tests (rig/tests/deep_buffers.rs).
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <math.h>

#define W 64
#define H 64

static void strip(void)
{
    int i;
    glBegin(GL_QUAD_STRIP);
    for (i = 0; i <= 16; i++) {
        float a = (float)i / 16.0f * 3.14159265f;
        float c = (float)cos(a), s = (float)sin(a);
        glNormal3f(c, 0.3f, s);
        glVertex3f(-0.9f + 1.8f * (float)i / 16.0f, 0.35f, 0.0f);
        glVertex3f(-0.9f + 1.8f * (float)i / 16.0f, 0.95f, -0.2f);
    }
    glEnd();
}

static void scene(void)
{
    static GLubyte tex[4 * 4 * 4];
    GLfloat pos[] = { 0.5f, 1.0f, 2.0f, 0.0f };
    GLfloat diffuse[] = { 0.7f, 0.45f, 0.25f, 0.8f };
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    GLfloat shininess[] = { 24.0f };
    GLuint t;
    int i;

    for (i = 0; i < 16; i++) {
        tex[4 * i + 0] = (GLubyte)(17 * i);
        tex[4 * i + 1] = (GLubyte)(255 - 13 * i);
        tex[4 * i + 2] = (GLubyte)((i & 1) ? 220 : 40);
        tex[4 * i + 3] = 255;
    }

    glClearColor(0.2f, 0.3f, 0.4f, 0.5f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* A strip cleared outside [0, 1]: float buffers keep it, 16-bit ones clamp. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, 12, H);
    glClearColor(1.5f, -0.25f, 0.7f, 2.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -2.0, 2.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* Lit, smooth, with specular highlights: values between the 8-bit steps. */
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    strip();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);

    /* Alpha blending of smooth colours. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_TRIANGLES);
    glColor4f(1.0f, 0.1f, 0.0f, 0.3f); glVertex2f(-0.95f, -0.95f);
    glColor4f(0.0f, 0.9f, 0.2f, 0.9f); glVertex2f(0.6f, -0.95f);
    glColor4f(0.1f, 0.2f, 1.0f, 0.6f); glVertex2f(-0.2f, 0.6f);
    glEnd();

    /* Additive blending over the out-of-range strip and the background. */
    glBlendFunc(GL_ONE, GL_ONE);
    glColor4f(0.6f, 0.35f, 0.6f, 0.6f);
    glRecti(-1, -1, 0, 0);
    glDisable(GL_BLEND);

    /* A textured quad (bilinear, MODULATE). */
    glGenTextures(1, &t);
    glBindTexture(GL_TEXTURE_2D, t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 4, 4, 0, GL_RGBA, GL_UNSIGNED_BYTE, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor4f(0.9f, 0.8f, 0.7f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(0.2f, -0.9f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(0.9f, -0.9f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(0.9f, -0.2f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(0.2f, -0.2f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* Green and alpha masked off. */
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    glColor4f(0.05f, 0.95f, 0.33f, 0.0f);
    glRectf(0.5f, 0.0f, 0.95f, 0.3f);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);

    /* Accumulation over the lower middle: load half, add a smooth quad, return. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(16, 4, 32, 20);
    glAccum(GL_LOAD, 0.5f);
    glBegin(GL_QUADS);
    glColor3f(0.9f, 0.2f, 0.1f); glVertex2f(-1.0f, -1.0f);
    glColor3f(0.2f, 0.9f, 0.3f); glVertex2f(1.0f, -1.0f);
    glColor3f(0.1f, 0.3f, 0.9f); glVertex2f(1.0f, 1.0f);
    glColor3f(0.7f, 0.7f, 0.2f); glVertex2f(-1.0f, 1.0f);
    glEnd();
    glAccum(GL_ACCUM, 0.5f);
    glAccum(GL_RETURN, 1.0f);
    glDisable(GL_SCISSOR_TEST);
}

int main(int argc, char **argv)
{
    GLenum format, type;
    OSMesaContext ctx;
    size_t chans, size, bpp;
    void *buf;
    float *back;
    FILE *f;
    GLenum err;

    if (argc != 4) {
        fprintf(stderr, "usage: osm_deep FORMAT TYPE OUT\n");
        return 2;
    }
    if (!strcmp(argv[1], "RGBA")) format = OSMESA_RGBA;
    else if (!strcmp(argv[1], "BGRA")) format = OSMESA_BGRA;
    else if (!strcmp(argv[1], "ARGB")) format = OSMESA_ARGB;
    else if (!strcmp(argv[1], "RGB")) format = OSMESA_RGB;
    else if (!strcmp(argv[1], "BGR")) format = OSMESA_BGR;
    else return 2;
    chans = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    if (!strcmp(argv[2], "u16")) { type = GL_UNSIGNED_SHORT; size = 2; }
    else if (!strcmp(argv[2], "f32")) { type = GL_FLOAT; size = 4; }
    else return 2;
    bpp = chans * size;

    ctx = OSMesaCreateContextExt(format, 24, 8, 16, NULL);
    if (ctx == NULL) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    buf = calloc(W * H, bpp);
    back = (float *)calloc(W * H * 4, sizeof(float));
    if (buf == NULL || back == NULL)
        return 1;
    if (!OSMesaMakeCurrent(ctx, buf, type, W, H)) {
        fprintf(stderr, "unsupported\n");
        return 3;
    }
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *)glGetString(GL_VERSION));
    scene();
    glFinish();
    glReadPixels(0, 0, W, H, GL_RGBA, GL_FLOAT, back);
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%x\n", (unsigned)err);
        return 1;
    }
    f = fopen(argv[3], "wb");
    if (f == NULL)
        return 1;
    fwrite(buf, bpp, W * H, f);
    fwrite(back, sizeof(float) * 4, W * H, f);
    fclose(f);
    OSMesaDestroyContext(ctx);
    free(buf);
    free(back);
    return 0;
}
