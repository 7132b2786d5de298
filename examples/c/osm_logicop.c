/*
 * osm_logicop.c -- the sixteen logical operations of glLogicOp (GL 2.1
 * section 4.1.10) on an off-screen OSMesa buffer, and their state.
 *
 * The window is 256 x 320. The background is 64 vertical stripes, 4 pixels
 * wide, each of its own RGBA bytes. Rows 0-3 hold one 64 x 64 cell per
 * operation (CLEAR ... SET in enum order, left to right, bottom to top); each
 * cell draws 16 horizontal bands, 4 pixels high, of their own RGBA bytes with
 * COLOR_LOGIC_OP enabled, so every cell combines 16 x 16 pairs of bytes with
 * the background. Row 4: XOR with blending enabled too (blending is then off,
 * 4.1.8), XOR through a colour mask of red and blue, EQUIV from a display
 * list, and a cell drawn after glPopAttrib has restored COPY with the logic
 * operation disabled. Colours are whole bytes (glColor4ub) and flat, and every
 * edge lies on integer coordinates, so every fragment's colour and coverage
 * are exact: the pixels are the operations' values themselves.
 *
 * Then 16-bit and float buffers (GL_UNSIGNED_SHORT, GL_FLOAT; 4 x 1): cleared,
 * then a quad drawn with XOR and blending ONE, ONE both enabled; the first
 * pixel's stored values go to stderr ("wide ushort: ...", "wide float: ...").
 *
 * Checks (failing makes the program return 1): LOGIC_OP_MODE and
 * COLOR_LOGIC_OP through glGet and glIsEnabled, INVALID_ENUM for a value
 * outside the sixteen, INVALID_OPERATION inside glBegin/glEnd, the attribute
 * stack (COLOR_BUFFER_BIT and ENABLE_BIT) restoring both.
 *
 * Usage: osm_logicop OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "osm_run.h"

#define WIDTH  256
#define HEIGHT 320

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "check failed: %s\n", what);
        failures++;
    }
}

static void rect(int x0, int y0, int x1, int y1)
{
    glBegin(GL_QUADS);
    glVertex2i(x0, y0);
    glVertex2i(x1, y0);
    glVertex2i(x1, y1);
    glVertex2i(x0, y1);
    glEnd();
}

/* The background: stripe i has bytes that walk through every bit. */
static void background(void)
{
    int i;
    for (i = 0; i < WIDTH / 4; i++) {
        glColor4ub((GLubyte) (i * 17), (GLubyte) (255 - i * 13), (GLubyte) (i * 53 + 5), (GLubyte) (i * 29 + 7));
        rect(i * 4, 0, i * 4 + 4, HEIGHT);
    }
}

/* One cell at (x, y): 16 bands of their own bytes. */
static void cell(int x, int y)
{
    int j;
    for (j = 0; j < 16; j++) {
        glColor4ub((GLubyte) (j * 31 + 3), (GLubyte) (j * 71), (GLubyte) (255 - j * 19), (GLubyte) (j * 37 + 100));
        rect(x, y + j * 4, x + 64, y + j * 4 + 4);
    }
}

static void draw(void)
{
    static const GLenum ops[16] = {
        GL_CLEAR, GL_AND, GL_AND_REVERSE, GL_COPY, GL_AND_INVERTED, GL_NOOP,
        GL_XOR, GL_OR, GL_NOR, GL_EQUIV, GL_INVERT, GL_OR_REVERSE,
        GL_COPY_INVERTED, GL_OR_INVERTED, GL_NAND, GL_SET
    };
    GLint v;
    GLuint list;
    int k;

    glViewport(0, 0, WIDTH, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 0);
    glClear(GL_COLOR_BUFFER_BIT);

    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    check(v == GL_COPY, "initial LOGIC_OP_MODE is COPY");
    check(!glIsEnabled(GL_COLOR_LOGIC_OP), "COLOR_LOGIC_OP initially disabled");
    glLogicOp(0x1510);
    check(glGetError() == GL_INVALID_ENUM, "glLogicOp(0x1510) is INVALID_ENUM");
    glBegin(GL_TRIANGLES);
    glLogicOp(GL_XOR);
    glEnd();
    check(glGetError() == GL_INVALID_OPERATION, "glLogicOp inside glBegin/glEnd");
    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    check(v == GL_COPY, "an invalid glLogicOp changes nothing");

    background();

    glEnable(GL_COLOR_LOGIC_OP);
    check(glIsEnabled(GL_COLOR_LOGIC_OP), "COLOR_LOGIC_OP enabled");
    for (k = 0; k < 16; k++) {
        glLogicOp(ops[k]);
        glGetIntegerv(GL_LOGIC_OP_MODE, &v);
        check(v == (GLint) ops[k], "LOGIC_OP_MODE follows glLogicOp");
        cell((k % 4) * 64, (k / 4) * 64);
    }

    /* Row 4: XOR over blending, XOR through a colour mask, EQUIV from a list. */
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glLogicOp(GL_XOR);
    cell(0, 256);
    glDisable(GL_BLEND);
    glColorMask(GL_TRUE, GL_FALSE, GL_TRUE, GL_FALSE);
    cell(64, 256);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLogicOp(GL_EQUIV);
    cell(128, 256);
    glEndList();
    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    check(v == GL_XOR, "GL_COMPILE does not execute glLogicOp");
    glCallList(list);
    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    check(v == GL_EQUIV, "glCallList executes glLogicOp");

    /* The attribute stack: pushed with the operation off and COPY, popped after INVERT. */
    glDisable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_COPY);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_INVERT);
    glPopAttrib();
    glGetIntegerv(GL_LOGIC_OP_MODE, &v);
    check(v == GL_COPY && !glIsEnabled(GL_COLOR_LOGIC_OP), "COLOR_BUFFER_BIT restores the mode and the enable");
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_COLOR_LOGIC_OP);
    glPopAttrib();
    check(!glIsEnabled(GL_COLOR_LOGIC_OP), "ENABLE_BIT restores COLOR_LOGIC_OP");
    cell(192, 256);
    glDeleteLists(list, 1);
}

/* XOR over a cleared 16-bit or float buffer, blending enabled as well. */
static int wide(GLenum type)
{
    static GLushort u[4 * 4];
    static GLfloat f[4 * 4];
    void *buf = type == GL_FLOAT ? (void *) f : (void *) u;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (ctx == NULL || !OSMesaMakeCurrent(ctx, buf, type, 4, 1)) {
        fprintf(stderr, "no RGBA context with type 0x%x\n", (unsigned) type);
        return 1;
    }
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, 4, 0, 1, -1, 1);
    glClearColor(0.3f, 0.6f, 0.9f, 0.2f);
    glClear(GL_COLOR_BUFFER_BIT);
    glEnable(GL_BLEND);
    glBlendFunc(GL_ONE, GL_ONE);
    glEnable(GL_COLOR_LOGIC_OP);
    glLogicOp(GL_XOR);
    glColor4f(0.7f, 0.2f, 0.5f, 1.0f);
    rect(0, 0, 4, 1);
    glFinish();
    if (type == GL_FLOAT)
        fprintf(stderr, "wide float: %.6f %.6f %.6f %.6f\n", f[0], f[1], f[2], f[3]);
    else
        fprintf(stderr, "wide ushort: %u %u %u %u\n", u[0], u[1], u[2], u[3]);
    OSMesaDestroyContext(ctx);
    return glGetError() != GL_NO_ERROR;
}

/* The picture and its checks. */
static int scene(void)
{
    draw();
    return failures;
}

int main(int argc, char **argv)
{
    int status = osm_run(argc, argv, WIDTH, HEIGHT, 0, 0, scene);
    if (status != 0) {
        return status;
    }
    return wide(GL_UNSIGNED_SHORT) | wide(GL_FLOAT);
}
