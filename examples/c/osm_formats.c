/*
 * osm_formats.c -- one small scene rendered once per OSMesa colour-buffer
 * layout, each buffer converted back to RGB by this program.
 *
 * For each of OSMESA_RGBA, OSMESA_BGRA, OSMESA_ARGB, OSMESA_RGB, OSMESA_BGR a
 * context is created, made current on a malloc'ed buffer and the same scene
 * is drawn. Three layouts also change the buffer's geometry:
 *   - BGRA uses OSMesaPixelStore(OSMESA_Y_UP, 0): row 0 is the top row;
 *   - ARGB uses OSMESA_ROW_LENGTH = width + 13 and BGR uses width + 7, so
 *     their rows are longer than the picture (BGR's 381 bytes, not a
 *     multiple of 4); the padding is pre-filled and must come back untouched.
 * After glFinish each client buffer is read according to its layout, and the
 * five panels are written side by side (left to right in the order above)
 * as a PPM file to the path given as argument. If the library honours every
 * layout the five panels are identical.
 *
 * A layout the library refuses (context creation or OSMesaMakeCurrent fails)
 * is reported on stderr as "unsupported: NAME" and its panel left black;
 * that alone is not an error. (Mesa 22's gallium OSMesa has no BGR at all.)
 * The program checks what OSMesaGetIntegerv and OSMesaGetColorBuffer report
 * about each buffer, and exits with status 1 if anything is wrong.
 *
 * Usage: osm_formats OUT.ppm
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/osmesa.h>
#include "ppm.h"

#define W 120
#define H 90
#define PANELS 5
#define PAD_BYTE 0xA5

struct layout {
    const char *name;
    GLenum format;
    int bpp;           /* bytes per pixel */
    int r, g, b;       /* byte offsets of the colour components in a pixel */
    int y_up;          /* value given to OSMESA_Y_UP */
    int row_length;    /* value given to OSMESA_ROW_LENGTH (0: leave the default) */
};

static const struct layout layouts[PANELS] = {
    { "RGBA", OSMESA_RGBA, 4, 0, 1, 2, 1, 0 },
    { "BGRA", OSMESA_BGRA, 4, 2, 1, 0, 0, 0 },
    { "ARGB", OSMESA_ARGB, 4, 1, 2, 3, 1, W + 13 },
    { "RGB",  OSMESA_RGB,  3, 0, 1, 2, 1, 0 },
    { "BGR",  OSMESA_BGR,  3, 2, 1, 0, 1, W + 7 }
};

/* An asymmetric scene, so a flipped or shifted panel shows: a smooth
 * triangle near the top left, a quad in front of part of it, a line strip
 * and a row of points. Nothing intersects in depth. */
static void draw(void)
{
    int i;
    glViewport(0, 0, W, H);
    glClearColor(0.1f, 0.2f, 0.3f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, W, 0.0, H, -10.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.1f, 0.1f); glVertex3f(6.0f, 84.0f, -1.0f);
    glColor3f(0.1f, 1.0f, 0.2f); glVertex3f(14.0f, 30.0f, -1.0f);
    glColor3f(0.2f, 0.3f, 1.0f); glVertex3f(78.0f, 70.0f, -1.0f);
    glEnd();

    glBegin(GL_QUADS);
    glColor3f(0.95f, 0.85f, 0.3f); glVertex3f(40.0f, 20.0f, 1.0f);
    glColor3f(0.9f, 0.4f, 0.1f);   glVertex3f(100.0f, 12.0f, 1.0f);
    glColor3f(0.6f, 0.2f, 0.5f);   glVertex3f(110.0f, 56.0f, 1.0f);
    glColor3f(1.0f, 1.0f, 1.0f);   glVertex3f(52.0f, 62.0f, 1.0f);
    glEnd();

    glColor3f(0.2f, 0.9f, 0.9f);
    glBegin(GL_LINE_STRIP);
    glVertex3f(4.3f, 6.4f, 2.0f);
    glVertex3f(30.7f, 18.2f, 2.0f);
    glVertex3f(60.2f, 4.6f, 2.0f);
    glVertex3f(116.6f, 84.3f, 2.0f);
    glEnd();

    glPointSize(3.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glColor3f(1.0f, 0.1f * (float) i, 0.8f);
        glVertex3f(84.5f + 4.0f * (float) i, 80.5f - 2.0f * (float) i, 3.0f);
    }
    glEnd();
}

/* Checks what the library reports about the current context. */
static int check_queries(OSMesaContext ctx, const struct layout *l, void *buffer)
{
    GLint v, w, h, fmt;
    void *cb;
    int ok = 1;

    OSMesaGetIntegerv(OSMESA_WIDTH, &v);
    ok &= v == W;
    OSMesaGetIntegerv(OSMESA_HEIGHT, &v);
    ok &= v == H;
    OSMesaGetIntegerv(OSMESA_FORMAT, &v);
    ok &= v == (GLint) l->format;
    OSMesaGetIntegerv(OSMESA_TYPE, &v);
    ok &= v == GL_UNSIGNED_BYTE;
    OSMesaGetIntegerv(OSMESA_Y_UP, &v);
    ok &= (v != 0) == (l->y_up != 0);
    if (!OSMesaGetColorBuffer(ctx, &w, &h, &fmt, &cb)) {
        ok = 0;
    } else {
        ok &= w == W && h == H && fmt == (GLint) l->format && cb == buffer;
    }
    if (!ok) {
        fprintf(stderr, "%s: OSMesaGetIntegerv/OSMesaGetColorBuffer report a different buffer\n",
                l->name);
    }
    return ok;
}

/* Renders the scene into a new buffer of layout l and stores it as RGB in
 * panel p of out (rows top first, PANELS * W pixels per row; out starts
 * zeroed, so an unsupported layout leaves a black panel). Returns 0 on error. */
static int render_panel(const struct layout *l, int p, unsigned char *out)
{
    OSMesaContext ctx;
    unsigned char *buffer;
    int row_pixels = l->row_length ? l->row_length : W;
    long row_bytes = (long) row_pixels * l->bpp;
    int x, y, ok = 1;

    ctx = OSMesaCreateContextExt(l->format, 24, 8, 0, NULL);
    if (ctx == NULL) {
        fprintf(stderr, "unsupported: %s (OSMesaCreateContextExt failed)\n", l->name);
        return 1;
    }
    buffer = (unsigned char *) malloc((size_t) row_bytes * H);
    if (buffer == NULL) {
        fprintf(stderr, "out of memory\n");
        return 0;
    }
    memset(buffer, PAD_BYTE, (size_t) row_bytes * H);
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, W, H)) {
        fprintf(stderr, "unsupported: %s (OSMesaMakeCurrent failed)\n", l->name);
        OSMesaDestroyContext(ctx);
        free(buffer);
        return 1;
    }
    if (p == 0) {
        /* The first layout (RGBA) is supported everywhere. */
        fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
        fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    }
    /* OSMesaPixelStore applies to the current context. */
    OSMesaPixelStore(OSMESA_Y_UP, l->y_up);
    if (l->row_length) {
        OSMesaPixelStore(OSMESA_ROW_LENGTH, l->row_length);
    }
    ok &= check_queries(ctx, l, buffer);

    draw();
    glFinish();
    if (glGetError() != GL_NO_ERROR) {
        fprintf(stderr, "%s: GL error\n", l->name);
        ok = 0;
    }

    for (y = 0; y < H; y++) {
        int src_row = l->y_up ? H - 1 - y : y;
        const unsigned char *row = buffer + src_row * row_bytes;
        unsigned char *dst = out + ((long) y * PANELS * W + (long) p * W) * 3;
        for (x = 0; x < W; x++) {
            const unsigned char *px = row + x * l->bpp;
            dst[3 * x] = px[l->r];
            dst[3 * x + 1] = px[l->g];
            dst[3 * x + 2] = px[l->b];
        }
        for (x = W * l->bpp; x < row_bytes; x++) {
            if (row[x] != PAD_BYTE) {
                fprintf(stderr, "%s: padding byte %d of row %d was overwritten\n",
                        l->name, x, src_row);
                ok = 0;
                break;
            }
        }
    }
    OSMesaDestroyContext(ctx);
    free(buffer);
    return ok;
}

int main(int argc, char **argv)
{
    unsigned char *out;
    int p, ok = 1;

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.ppm\n", argv[0]);
        return 2;
    }
    out = (unsigned char *) calloc((size_t) PANELS * W * H, 3);
    if (out == NULL) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    for (p = 0; p < PANELS; p++) {
        ok &= render_panel(&layouts[p], p, out);
    }
    if (write_image(argv[1], out, PANELS * W, H, 3, (long) PANELS * W * 3, 0) != 0) {
        return 1;
    }
    free(out);
    return ok ? 0 : 1;
}
