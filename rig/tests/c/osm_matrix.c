/*
 * osm_matrix.c -- which client buffers OSMesaMakeCurrent takes, and what the
 * OSMesa queries and the buffer say of each.
 *
 *   osm_matrix
 *
 * For every format (OSMESA_COLOR_INDEX, RGBA, BGRA, ARGB, RGB, BGR, RGB_565)
 * and type (GL_UNSIGNED_BYTE, GL_UNSIGNED_SHORT, GL_FLOAT,
 * GL_UNSIGNED_SHORT_5_6_5, GL_UNSIGNED_INT, GL_BYTE, GL_HALF_FLOAT) prints one
 * line: whether OSMesaCreateContextExt and OSMesaMakeCurrent succeed and, when
 * they do, OSMesaGetIntegerv's answers, OSMesaGetColorBuffer's, the colour
 * bits, the bytes of the first pixel in memory after a clear, and which row
 * of memory a clear of the bottom window row to white reaches with OSMESA_Y_UP
 * 1 and 0 (Mesa copies its whole colour buffer to the client buffer at
 * glFinish, so the rows are told apart by colour, not by being written).
 * Then one line per format × type for OSMESA_ROW_LENGTH 7 on a 5-pixel-wide
 * window. Prints "renderer:" on stderr.
 *
 * Written for glemu's tests (rig/tests/osmesa_matrix.rs).
 */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#define W 5
#define H 3
#define STRIDE 7
#define MAXBPP 16

#ifndef GL_HALF_FLOAT
#define GL_HALF_FLOAT 0x140B
#endif

static const struct { GLenum v; const char *name; } formats[] = {
    { OSMESA_COLOR_INDEX, "COLOR_INDEX" }, { OSMESA_RGBA, "RGBA" }, { OSMESA_BGRA, "BGRA" },
    { OSMESA_ARGB, "ARGB" }, { OSMESA_RGB, "RGB" }, { OSMESA_BGR, "BGR" },
    { OSMESA_RGB_565, "RGB_565" },
};
static const struct { GLenum v; const char *name; } types[] = {
    { GL_UNSIGNED_BYTE, "UNSIGNED_BYTE" }, { GL_UNSIGNED_SHORT, "UNSIGNED_SHORT" },
    { GL_FLOAT, "FLOAT" }, { GL_UNSIGNED_SHORT_5_6_5, "UNSIGNED_SHORT_5_6_5" },
    { GL_UNSIGNED_INT, "UNSIGNED_INT" }, { GL_BYTE, "BYTE" }, { GL_HALF_FLOAT, "HALF_FLOAT" },
};

static unsigned char buf[STRIDE * H * MAXBPP];

/* Which of the H memory rows (the first row in memory is 1) no longer hold the
 * colour `before` (bpp bytes) in their first pixel. */
static void rows_changed(int bpp, const unsigned char *before, char *out)
{
    int y;
    for (y = 0; y < H; y++)
        out[y] = memcmp(buf + y * W * bpp, before, (size_t)bpp) ? (char)('1' + y) : '-';
    out[H] = 0;
}

/* Clears the bottom window row only (scissored) to white; returns after glFinish. */
static void clear_bottom_row(void)
{
    glEnable(GL_SCISSOR_TEST);
    glScissor(0, 0, W, 1);
    glClearColor(1, 1, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glFinish();
}

static int bytes_per_pixel(GLenum format, GLenum type)
{
    int channels = (format == OSMESA_RGB || format == OSMESA_BGR) ? 3 : 4;
    if (format == OSMESA_RGB_565)
        return 2;
    switch (type) {
    case GL_UNSIGNED_SHORT: case GL_HALF_FLOAT: return 2 * channels;
    case GL_FLOAT: case GL_UNSIGNED_INT: return 4 * channels;
    default: return channels;
    }
}

int main(void)
{
    unsigned f, t;
    int i, printed_renderer = 0;
    for (f = 0; f < sizeof formats / sizeof formats[0]; f++) {
        for (t = 0; t < sizeof types / sizeof types[0]; t++) {
            GLenum format = formats[f].v, type = types[t].v;
            OSMesaContext ctx = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
            GLint q[8], bits[4], cw = -1, ch = -1, cf = -1;
            void *cb = NULL;
            char rows_up[H + 1], rows_down[H + 1];
            unsigned char before[MAXBPP];
            int bpp = bytes_per_pixel(format, type);
            printf("%s %s:", formats[f].name, types[t].name);
            if (!ctx) {
                printf(" create refused\n");
                continue;
            }
            memset(buf, 0xEE, sizeof buf);
            if (!OSMesaMakeCurrent(ctx, buf, type, W, H)) {
                printf(" make-current refused\n");
                OSMesaDestroyContext(ctx);
                continue;
            }
            if (!printed_renderer) {
                fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
                printed_renderer = 1;
            }
            OSMesaGetIntegerv(OSMESA_WIDTH, &q[0]);
            OSMesaGetIntegerv(OSMESA_HEIGHT, &q[1]);
            OSMesaGetIntegerv(OSMESA_FORMAT, &q[2]);
            OSMesaGetIntegerv(OSMESA_TYPE, &q[3]);
            OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &q[4]);
            OSMesaGetIntegerv(OSMESA_Y_UP, &q[5]);
            printf(" size %dx%d format 0x%x type 0x%x row-length %d y-up %d;", q[0], q[1], q[2], q[3], q[4], q[5]);
            if (OSMesaGetColorBuffer(ctx, &cw, &ch, &cf, &cb))
                printf(" color-buffer %dx%d format 0x%x at-client-buffer %d;", cw, ch, cf, cb == (void *)buf);
            else
                printf(" color-buffer refused;");
            glGetIntegerv(GL_RED_BITS, &bits[0]);
            glGetIntegerv(GL_GREEN_BITS, &bits[1]);
            glGetIntegerv(GL_BLUE_BITS, &bits[2]);
            glGetIntegerv(GL_ALPHA_BITS, &bits[3]);
            printf(" bits %d %d %d %d;", bits[0], bits[1], bits[2], bits[3]);
            glClearColor(1.0f, 0.5f, 0.25f, 0.75f);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            printf(" first pixel");
            for (i = 0; i < bpp; i++)
                printf(" %02x", buf[i]);
            memcpy(before, buf, (size_t)bpp);
            clear_bottom_row();
            rows_changed(bpp, before, rows_up);
            OSMesaPixelStore(OSMESA_Y_UP, 0);
            glClearColor(1.0f, 0.5f, 0.25f, 0.75f);
            glClear(GL_COLOR_BUFFER_BIT);
            clear_bottom_row();
            rows_changed(bpp, before, rows_down);
            printf("; bottom row at memory rows y-up 1: %s, y-up 0: %s; error 0x%x\n", rows_up, rows_down, glGetError());
            OSMesaDestroyContext(ctx);
        }
    }
    /* OSMESA_ROW_LENGTH: a 5-pixel window in rows of 7 pixels. */
    for (f = 1; f < sizeof formats / sizeof formats[0]; f++) {
        for (t = 0; t < 3; t++) {
            GLenum format = formats[f].v, type = types[t].v;
            OSMesaContext ctx = OSMesaCreateContextExt(format, 24, 8, 0, NULL);
            int bpp = bytes_per_pixel(format, type), y, x, row_ok = 1, pad_ok = 1;
            GLint rl = -1;
            if (!ctx)
                continue;
            memset(buf, 0xEE, sizeof buf);
            if (!OSMesaMakeCurrent(ctx, buf, type, W, H)) {
                OSMesaDestroyContext(ctx);
                continue;
            }
            OSMesaPixelStore(OSMESA_ROW_LENGTH, STRIDE);
            OSMesaGetIntegerv(OSMESA_ROW_LENGTH, &rl);
            glClearColor(1, 1, 1, 1);
            glClear(GL_COLOR_BUFFER_BIT);
            glFinish();
            for (y = 0; y < H; y++)
                for (x = 0; x < STRIDE * bpp; x++) {
                    unsigned char b = buf[(y * STRIDE) * bpp + x];
                    if (x < W * bpp && b == 0xEE)
                        row_ok = 0;
                    if (x >= W * bpp && b != 0xEE)
                        pad_ok = 0;
                }
            printf("row-length %s %s: query %d, every window pixel written %d, padding untouched %d; error 0x%x\n", formats[f].name,
                   types[t].name, rl, row_ok, pad_ok, glGetError());
            OSMesaDestroyContext(ctx);
        }
    }
    return 0;
}
