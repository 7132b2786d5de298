/*
 * osm_vbo.c -- buffer objects (OpenGL 1.5) and pixel buffer objects
 * (OpenGL 2.1), drawn into an off-screen OSMesa buffer.
 *
 * Four 128 x 128 panels show one lit sphere with per-vertex colours
 * (GL_COLOR_MATERIAL), each drawn a different way:
 * - bottom left: client arrays (separate position, normal, colour arrays)
 *   and glDrawElements with client indices;
 * - bottom right: one interleaved vertex buffer (position, normal, ubyte
 *   colour at offsets within a 28-byte vertex) and an element buffer, drawn
 *   by glDrawRangeElements with offsets into it, compiled into a display list
 *   whose buffers are then overwritten before the list is called (the list
 *   keeps what the buffers held when it was compiled);
 * - top left: buffers filled through glMapBuffer (GL_N3F_V3F, used by
 *   glInterleavedArrays) and glBufferSubData (colours), drawn by glDrawArrays
 *   for half the strips and glArrayElement for the other half;
 * - top right: the bottom-right panel read back into a pixel pack buffer,
 *   compared with a client glReadPixels, then used as a pixel unpack buffer
 *   for glTexImage2D (a patch replaced by glTexSubImage2D from an offset in a
 *   second unpack buffer) on a tilted quad, and a glBitmap from an unpack
 *   buffer on top.
 * Every way of drawing is first drawn into the bottom-left viewport and
 * read back: the bytes must equal the client-array draw's. A few of the
 * spec's errors are provoked and checked (mapping twice, unmapping an
 * unmapped buffer, an out-of-range glBufferSubData, packing past the end of
 * a pack buffer); the error of drawing from a mapped buffer is printed.
 *
 * Usage: osm_vbo OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 * Exits 1 if a check fails.
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"
#include "check.h"

#define WIDTH  256
#define HEIGHT 256
#define PANEL  128
#define PI 3.14159265358979323846

#define SLICES 24
#define STACKS 14
#define NVERT ((STACKS + 1) * (SLICES + 1))
#define STRIP (2 * (SLICES + 1))

/* An offset into the bound buffer object, in place of a pointer. */
#define OFFSET(n) ((const GLvoid *) (size_t) (n))
#define PACK_OFFSET(n) ((GLvoid *) (size_t) (n))

typedef struct {
    GLfloat pos[3];
    GLfloat nrm[3];
    GLubyte col[4];
} Vertex;

static GLfloat sphere_pos[NVERT][3];
static GLubyte sphere_col[NVERT][4];
static GLushort sphere_index[STACKS][STRIP];
static Vertex interleaved[NVERT];

static void make_sphere(void)
{
    int i, j;
    for (i = 0; i <= STACKS; i++) {
        double lat = PI * (-0.5 + (double) i / STACKS);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * (double) j / SLICES;
            int k = i * (SLICES + 1) + j;
            sphere_pos[k][0] = (GLfloat) (cos(lat) * cos(lon));
            sphere_pos[k][1] = (GLfloat) sin(lat);
            sphere_pos[k][2] = (GLfloat) (cos(lat) * sin(lon));
            sphere_col[k][0] = (GLubyte) (140 + 110 * sin(3.0 * lon));
            sphere_col[k][1] = (GLubyte) (60 + 180 * (double) i / STACKS);
            sphere_col[k][2] = (GLubyte) (140 + 110 * cos(2.0 * lon));
            sphere_col[k][3] = 255;
            memcpy(interleaved[k].pos, sphere_pos[k], sizeof interleaved[k].pos);
            memcpy(interleaved[k].nrm, sphere_pos[k], sizeof interleaved[k].nrm);
            memcpy(interleaved[k].col, sphere_col[k], sizeof interleaved[k].col);
        }
    }
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j <= SLICES; j++) {
            sphere_index[i][2 * j] = (GLushort) ((i + 1) * (SLICES + 1) + j);
            sphere_index[i][2 * j + 1] = (GLushort) (i * (SLICES + 1) + j);
        }
    }
}

/* Viewport, matrices and light of the panel whose lower left corner is (x, y). */
static void panel(int x, int y)
{
    static const GLfloat light_pos[4] = { -2.0f, 3.0f, 4.0f, 1.0f };
    static const GLfloat white[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const GLfloat spec[4] = { 0.5f, 0.5f, 0.5f, 1.0f };

    glViewport(x, y, PANEL, PANEL);
    glScissor(x, y, PANEL, PANEL);
    glEnable(GL_SCISSOR_TEST);
    glClearColor(0.08f, 0.08f, 0.12f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);
    glEnable(GL_DEPTH_TEST);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 2.0, 10.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -4.5f);
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 24.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
}

static void end_panel(void)
{
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_COLOR_ARRAY);
}

/* Way 1: client arrays. */
static void draw_client(void)
{
    int i;
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, sphere_pos);
    glNormalPointer(GL_FLOAT, 0, sphere_pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, sphere_col);
    for (i = 0; i < STACKS; i++) {
        glDrawElements(GL_TRIANGLE_STRIP, STRIP, GL_UNSIGNED_SHORT, sphere_index[i]);
    }
}

/* Way 2: an interleaved vertex buffer and an element buffer. */
static void draw_buffers(GLuint vbo, GLuint ibo)
{
    int i;
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), OFFSET(offsetof(Vertex, pos)));
    glNormalPointer(GL_FLOAT, sizeof(Vertex), OFFSET(offsetof(Vertex, nrm)));
    glColorPointer(4, GL_UNSIGNED_BYTE, sizeof(Vertex), OFFSET(offsetof(Vertex, col)));
    /* Unbinding ARRAY_BUFFER now changes nothing: each array keeps its buffer. */
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    for (i = 0; i < STACKS; i++) {
        glDrawRangeElements(GL_TRIANGLE_STRIP, (GLuint) (i * (SLICES + 1)),
                            (GLuint) ((i + 2) * (SLICES + 1) - 1), STRIP, GL_UNSIGNED_SHORT,
                            OFFSET(sizeof sphere_index[0] * (size_t) i));
    }
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
}

/* Way 3: buffers filled by glMapBuffer and glBufferSubData; strips as vertices. */
static void fill_mapped(GLuint nv_buf, GLuint col_buf)
{
    GLfloat *nv;
    GLubyte cols[STACKS * STRIP][4];
    int i, j;

    glBindBuffer(GL_ARRAY_BUFFER, nv_buf);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr) (STACKS * STRIP * 6 * sizeof(GLfloat)), NULL, GL_STATIC_DRAW);
    nv = (GLfloat *) glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY);
    check(nv != NULL, "glMapBuffer gives a pointer");
    if (nv == NULL) {
        return;
    }
    check(glMapBuffer(GL_ARRAY_BUFFER, GL_WRITE_ONLY) == NULL, "mapping a mapped buffer fails");
    expect_error(GL_INVALID_OPERATION, "glMapBuffer on a mapped buffer");
    glBufferSubData(GL_ARRAY_BUFFER, 0, 4, nv);
    expect_error(GL_INVALID_OPERATION, "glBufferSubData on a mapped buffer");
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j < STRIP; j++) {
            int k = sphere_index[i][j];
            GLfloat *v = nv + 6 * (i * STRIP + j);
            memcpy(v, sphere_pos[k], 3 * sizeof(GLfloat));
            memcpy(v + 3, sphere_pos[k], 3 * sizeof(GLfloat));
            memcpy(cols[i * STRIP + j], sphere_col[k], 4);
        }
    }
    check(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_TRUE, "glUnmapBuffer returns GL_TRUE");
    check(glUnmapBuffer(GL_ARRAY_BUFFER) == GL_FALSE, "unmapping an unmapped buffer fails");
    expect_error(GL_INVALID_OPERATION, "glUnmapBuffer on an unmapped buffer");

    glBindBuffer(GL_ARRAY_BUFFER, col_buf);
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr) sizeof cols, NULL, GL_DYNAMIC_DRAW);
    glBufferSubData(GL_ARRAY_BUFFER, 0, (GLsizeiptr) sizeof cols / 2, cols);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr) sizeof cols / 2, (GLsizeiptr) sizeof cols / 2,
                    (const GLubyte *) cols + sizeof cols / 2);
    glBufferSubData(GL_ARRAY_BUFFER, (GLintptr) sizeof cols - 2, 4, cols);
    expect_error(GL_INVALID_VALUE, "glBufferSubData past the end");
    glBindBuffer(GL_ARRAY_BUFFER, 0);
}

static void draw_mapped(GLuint nv_buf, GLuint col_buf)
{
    int i, j;
    glBindBuffer(GL_ARRAY_BUFFER, nv_buf);
    glInterleavedArrays(GL_N3F_V3F, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, col_buf);
    glEnableClientState(GL_COLOR_ARRAY);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, OFFSET(0));
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    for (i = 0; i < STACKS; i++) {
        if (i % 2 == 0) {
            glDrawArrays(GL_TRIANGLE_STRIP, i * STRIP, STRIP);
        } else {
            glBegin(GL_TRIANGLE_STRIP);
            for (j = 0; j < STRIP; j++) {
                glArrayElement(i * STRIP + j);
            }
            glEnd();
        }
    }
}

static void read_panel(int x, int y, GLubyte *out)
{
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(x, y, PANEL, PANEL, GL_RGBA, GL_UNSIGNED_BYTE, out);
}

int main(int argc, char **argv)
{
    static GLubyte want[PANEL * PANEL * 4], got[PANEL * PANEL * 4];
    static GLubyte patch[32 * 32 * 4 + 64];
    static const GLubyte bits[16 * 2] = {
        0xFF, 0xFF, 0x80, 0x01, 0xBF, 0xFD, 0xA0, 0x05, 0xAF, 0xF5, 0xA8, 0x15, 0xAB, 0xD5, 0xAA, 0x55,
        0xAA, 0x55, 0xAB, 0xD5, 0xA8, 0x15, 0xAF, 0xF5, 0xA0, 0x05, 0xBF, 0xFD, 0x80, 0x01, 0xFF, 0xFF
    };
    OSMesaContext ctx;
    unsigned char *buffer;
    GLuint bufs[6], vbo, ibo, nv_buf, col_buf, pbo, patch_buf, tex, list;
    GLint size = 0, mapped = 1;
    GLvoid *mp = NULL;
    const GLubyte *packed;
    GLenum err;
    int i;

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (ctx == NULL) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    buffer = (unsigned char *) malloc((size_t) WIDTH * HEIGHT * 4);
    if (buffer == NULL) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    make_sphere();

    glGenBuffers(6, bufs);
    vbo = bufs[0]; ibo = bufs[1]; nv_buf = bufs[2]; col_buf = bufs[3]; pbo = bufs[4]; patch_buf = bufs[5];
    check(!glIsBuffer(vbo), "a generated name is not a buffer until bound");
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    check(glIsBuffer(vbo), "a bound name is a buffer");
    glBufferData(GL_ARRAY_BUFFER, (GLsizeiptr) sizeof interleaved, interleaved, GL_STATIC_DRAW);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_SIZE, &size);
    check(size == (GLint) sizeof interleaved, "GL_BUFFER_SIZE");
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, (GLsizeiptr) sizeof sphere_index, sphere_index, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    fill_mapped(nv_buf, col_buf);

    /* Each way into the bottom-left viewport, compared with the client arrays. */
    panel(0, 0);
    draw_client();
    end_panel();
    read_panel(0, 0, want);
    panel(0, 0);
    draw_buffers(vbo, ibo);
    end_panel();
    read_panel(0, 0, got);
    check(memcmp(want, got, sizeof want) == 0, "buffer draws equal client-array draws");
    panel(0, 0);
    draw_mapped(nv_buf, col_buf);
    end_panel();
    read_panel(0, 0, got);
    check(memcmp(want, got, sizeof want) == 0, "mapped-buffer draws equal client-array draws");

    /* A display list compiled from the buffers, which then change: the list
     * keeps the vertices the buffers held when it was compiled. */
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    draw_buffers(vbo, ibo);
    glEndList();
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    glBufferData(GL_ARRAY_BUFFER, 64, NULL, GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ibo);
    glBufferSubData(GL_ELEMENT_ARRAY_BUFFER, 0, 64, interleaved);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, 0);
    glBindBuffer(GL_ARRAY_BUFFER, 0);
    panel(0, 0);
    glCallList(list);
    end_panel();
    read_panel(0, 0, got);
    check(memcmp(want, got, sizeof want) == 0, "the list keeps the buffers' contents at compile time");

    /* Drawing from a mapped buffer is an error and draws nothing. */
    glBindBuffer(GL_ARRAY_BUFFER, vbo);
    mp = glMapBuffer(GL_ARRAY_BUFFER, GL_READ_ONLY);
    glGetBufferParameteriv(GL_ARRAY_BUFFER, GL_BUFFER_MAPPED, &mapped);
    check(mapped == GL_TRUE, "GL_BUFFER_MAPPED");
    glGetBufferPointerv(GL_ARRAY_BUFFER, GL_BUFFER_MAP_POINTER, &mp);
    check(mp != NULL, "GL_BUFFER_MAP_POINTER");
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, sizeof(Vertex), OFFSET(0));
    glDrawArrays(GL_POINTS, 0, NVERT);
    /* ARB_vertex_buffer_object makes this INVALID_OPERATION; Mesa's llvmpipe
     * allows it (it can read a mapped buffer). Reported, not checked. */
    fprintf(stderr, "drawing from a mapped buffer: error 0x%04x\n", (unsigned) glGetError());
    glDisableClientState(GL_VERTEX_ARRAY);
    glUnmapBuffer(GL_ARRAY_BUFFER);
    glBindBuffer(GL_ARRAY_BUFFER, 0);

    /* The final picture. */
    glClearColor(0.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    panel(0, 0);
    draw_client();
    end_panel();

    /* Bottom right: the display list. */
    panel(PANEL, 0);
    glCallList(list);
    end_panel();
    read_panel(PANEL, 0, got);

    /* Top left: the mapped buffers. */
    panel(0, PANEL);
    draw_mapped(nv_buf, col_buf);
    end_panel();

    /* Top right: read the bottom-right panel into a pack buffer. */
    glBindBuffer(GL_PIXEL_PACK_BUFFER, pbo);
    glBufferData(GL_PIXEL_PACK_BUFFER, (GLsizeiptr) sizeof want + 16, NULL, GL_STREAM_READ);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(PANEL, 0, PANEL, PANEL, GL_RGBA, GL_UNSIGNED_BYTE, PACK_OFFSET(16));
    glReadPixels(PANEL, 0, PANEL, PANEL, GL_RGBA, GL_UNSIGNED_BYTE, PACK_OFFSET(17));
    expect_error(GL_INVALID_OPERATION, "packing past the end of a pack buffer");
    packed = (const GLubyte *) glMapBuffer(GL_PIXEL_PACK_BUFFER, GL_READ_ONLY);
    check(packed != NULL && memcmp(packed + 16, got, sizeof got) == 0, "the pack buffer holds glReadPixels' bytes");
    glUnmapBuffer(GL_PIXEL_PACK_BUFFER);
    glGetBufferSubData(GL_PIXEL_PACK_BUFFER, 16, (GLsizeiptr) sizeof want, want);
    check(memcmp(want, got, sizeof want) == 0, "glGetBufferSubData of the pack buffer");
    glBindBuffer(GL_PIXEL_PACK_BUFFER, 0);

    /* ... and texture from it as an unpack buffer; a checker patch from another. */
    for (i = 0; i < 32 * 32; i++) {
        GLubyte on = (GLubyte) ((((i % 32) / 4 + (i / 32) / 4) % 2) ? 255 : 40);
        patch[64 + 4 * i] = on;
        patch[64 + 4 * i + 1] = (GLubyte) (255 - on);
        patch[64 + 4 * i + 2] = 90;
        patch[64 + 4 * i + 3] = 255;
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, pbo);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, PANEL, PANEL, 0, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(16));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, patch_buf);
    glBufferData(GL_PIXEL_UNPACK_BUFFER, (GLsizeiptr) sizeof patch, patch, GL_STATIC_DRAW);
    glTexSubImage2D(GL_TEXTURE_2D, 0, 80, 16, 32, 32, GL_RGBA, GL_UNSIGNED_BYTE, OFFSET(64));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);

    glViewport(PANEL, PANEL, PANEL, PANEL);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(-1.0, 1.0, -1.0, 1.0, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glRotatef(12.0f, 0.0f, 0.0f, 1.0f);
    glEnable(GL_TEXTURE_2D);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex2f(-0.8f, -0.8f);
    glTexCoord2f(1.0f, 0.0f); glVertex2f(0.8f, -0.8f);
    glTexCoord2f(1.0f, 1.0f); glVertex2f(0.8f, 0.8f);
    glTexCoord2f(0.0f, 1.0f); glVertex2f(-0.8f, 0.8f);
    glEnd();
    glDisable(GL_TEXTURE_2D);

    /* A bitmap from an unpack buffer (offset 8), in the panel's corner. */
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, patch_buf);
    glBufferSubData(GL_PIXEL_UNPACK_BUFFER, 8, (GLsizeiptr) sizeof bits, bits);
    glLoadIdentity();
    glColor3f(1.0f, 0.9f, 0.2f);
    glRasterPos2f(-0.95f, -0.95f);
    glBitmap(16, 16, 0.0f, 0.0f, 20.0f, 0.0f, (const GLubyte *) OFFSET(8));
    glBitmap(16, 16, 0.0f, 0.0f, 20.0f, 0.0f, (const GLubyte *) OFFSET(8));
    glBindBuffer(GL_PIXEL_UNPACK_BUFFER, 0);

    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x\n", (unsigned) err);
        return 1;
    }
    if (failures > 0) {
        fprintf(stderr, "%d checks failed\n", failures);
        return 1;
    }

    /* The client buffer is current after glFinish; rows are bottom-up. */
    if (write_image(argv[1], buffer, WIDTH, HEIGHT, 4, (long) WIDTH * 4, 1) != 0) {
        return 1;
    }
    glDeleteTextures(1, &tex);
    glDeleteLists(list, 1);
    glDeleteBuffers(6, bufs);
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}
