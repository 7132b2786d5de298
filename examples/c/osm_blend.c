/*
 * osm_blend.c -- flat-shaded 2D drawing with blending, a stencil mask, the
 * scissor box, wide lines and large points, into an off-screen OSMesa buffer.
 *
 * In window-sized glOrtho coordinates: a scissored clear; a disc and a bar
 * written only to the stencil buffer (colour writes masked off); translucent
 * overlapping quads blended over the disc only (stencil EQUAL), additive
 * quads around it (stencil NOTEQUAL); a multiplicative triangle strip; lines
 * of widths 1, 3 and 5 partly cut by a scissor box; points of sizes 1, 4 and 7.
 * Flat shading takes each primitive's colour from its provoking vertex, so
 * every vertex gets a different colour. Polygon corners lie on integer
 * coordinates (between pixel centres); line ends and point centres avoid the
 * positions where a rasterization tie would be decided by rounding.
 * After glFinish the client buffer (alpha included: blending changes it) is
 * written as a PAM (RGBA) file to the path given as argument.
 *
 * Usage: osm_blend OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "osm_run.h"

#define WIDTH  256
#define HEIGHT 256
#define PI 3.14159265358979323846

/* A quad from (x0, y0) to (x1, y1); the four vertices get colours c0..c3,
 * the last one decides under flat shading. */
static void quad(int x0, int y0, int x1, int y1, const GLfloat c[4][4])
{
    glBegin(GL_QUADS);
    glColor4fv(c[0]); glVertex2i(x0, y0);
    glColor4fv(c[1]); glVertex2i(x1, y0);
    glColor4fv(c[2]); glVertex2i(x1, y1);
    glColor4fv(c[3]); glVertex2i(x0, y1);
    glEnd();
}

static void disc(float cx, float cy, float r, int n)
{
    int i;
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(cx, cy);
    for (i = 0; i <= n; i++) {
        double a = 2.0 * PI * (double) i / n;
        glVertex2f(cx + r * (float) cos(a), cy + r * (float) sin(a));
    }
    glEnd();
}

static void stencil_mask(void)
{
    glEnable(GL_STENCIL_TEST);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    disc(140.3f, 150.6f, 72.0f, 48);
    /* A bar across the disc gets 2: it is outside both masks below. */
    glStencilFunc(GL_ALWAYS, 2, 0xff);
    glRecti(60, 140, 230, 152);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
}

static void translucent_quads(void)
{
    static const GLfloat red[4][4] = {
        { 0, 0, 0, 1 }, { 0, 1, 0, 1 }, { 0, 0, 1, 1 }, { 0.9f, 0.15f, 0.1f, 0.6f }
    };
    static const GLfloat green[4][4] = {
        { 1, 0, 0, 1 }, { 1, 0, 1, 1 }, { 0, 0, 1, 1 }, { 0.1f, 0.8f, 0.2f, 0.5f }
    };
    static const GLfloat blue[4][4] = {
        { 1, 1, 0, 1 }, { 1, 0, 0, 1 }, { 0, 1, 0, 1 }, { 0.15f, 0.25f, 0.95f, 0.45f }
    };
    static const GLfloat dim[4][4] = {
        { 1, 1, 1, 1 }, { 1, 1, 1, 1 }, { 1, 1, 1, 1 }, { 0.12f, 0.06f, 0.02f, 0.2f }
    };
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    quad(70, 90, 170, 190, red);
    quad(110, 120, 210, 220, green);
    quad(90, 60, 190, 160, blue);

    /* Outside the disc (and on the bar): additive. */
    glBlendFunc(GL_ONE, GL_ONE);
    glStencilFunc(GL_NOTEQUAL, 1, 0xff);
    quad(40, 40, 240, 240, dim);
    quad(100, 20, 250, 100, dim);
    glDisable(GL_STENCIL_TEST);
}

static void multiply_strip(void)
{
    /* Flat shading: triangle i of the strip takes the colour of vertex i + 2. */
    static const GLfloat c[8][3] = {
        { 0, 0, 0 }, { 0, 0, 0 }, { 1.0f, 0.5f, 0.5f }, { 0.5f, 1.0f, 0.5f },
        { 0.5f, 0.5f, 1.0f }, { 1.0f, 1.0f, 0.4f }, { 0.4f, 1.0f, 1.0f }, { 1.0f, 0.4f, 1.0f }
    };
    int i;
    glBlendFunc(GL_ZERO, GL_SRC_COLOR);
    glBegin(GL_TRIANGLE_STRIP);
    for (i = 0; i < 8; i++) {
        glColor3fv(c[i]);
        glVertex2i(12 + 30 * (i / 2), (i % 2) ? 236 : 200);
    }
    glEnd();
    glDisable(GL_BLEND);
}

static void lines(void)
{
    int i;
    glEnable(GL_SCISSOR_TEST);
    glScissor(8, 8, 180, 120);

    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 6; i++) {
        glColor3f(0.1f, 0.1f, 0.1f);
        glVertex2f(10.3f + 12.0f * (float) i, 20.2f);
        glColor3f(0.2f + 0.13f * (float) i, 0.1f, 0.6f);
        glVertex2f(40.6f + 15.0f * (float) i, 110.7f);
    }
    glEnd();

    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i < 7; i++) {
        glColor3f(0.9f, 0.5f - 0.06f * (float) i, 0.1f * (float) i);
        glVertex2f(20.35f + 31.0f * (float) i, (i % 2) ? 95.3f : 55.8f);
    }
    glEnd();

    glLineWidth(5.0f);
    glColor3f(0.1f, 0.7f, 0.4f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(130.3f, 18.2f);
    glVertex2f(230.7f, 40.4f);
    glVertex2f(200.2f, 123.6f);
    glEnd();
    glLineWidth(1.0f);
    glDisable(GL_SCISSOR_TEST);
}

static void points(void)
{
    int i;
    /* Size 1 and odd sizes centred on pixel centres, even sizes on pixel
     * corners: the square's edges then fall between pixel centres. */
    glPointSize(1.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 24; i++) {
        glColor3f(1.0f, 1.0f - 0.04f * (float) i, 0.0f);
        glVertex2f(10.5f + 10.0f * (float) i, 250.5f);
    }
    glEnd();

    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 12; i++) {
        glColor4f(0.1f, 0.3f + 0.05f * (float) i, 0.9f, 0.7f);
        glVertex2f(20.0f + 18.0f * (float) i, 180.0f - 3.0f * (float) i);
    }
    glEnd();
    glDisable(GL_BLEND);

    glPointSize(7.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 5; i++) {
        glColor3f(0.8f, 0.1f * (float) i, 0.3f);
        glVertex2f(200.5f + 10.0f * (float) (i % 2), 60.5f + 12.0f * (float) i);
    }
    glEnd();
    glPointSize(1.0f);
}

static void draw(void)
{
    glViewport(0, 0, WIDTH, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glShadeModel(GL_FLAT);

    glClearColor(0.92f, 0.9f, 0.84f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);

    /* glClear honours the scissor box. */
    glEnable(GL_SCISSOR_TEST);
    glScissor(16, 12, 110, 70);
    glClearColor(0.25f, 0.3f, 0.35f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glDisable(GL_SCISSOR_TEST);

    stencil_mask();
    translucent_quads();
    glEnable(GL_BLEND);
    multiply_strip();
    lines();
    points();
}

/* The picture: draw() and nothing else of its own to check. */
static int scene(void)
{
    draw();
    return 0;
}

int main(int argc, char **argv)
{
    return osm_run(argc, argv, WIDTH, HEIGHT, 24, 8, scene);
}
