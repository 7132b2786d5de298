/*
 * osm_stipple.c -- line stipple (GL 2.1 section 3.4.2) on an off-screen
 * OSMesa buffer: dashed lines, strips, loops, wide and smooth-shaded lines,
 * polygon edges drawn as lines, lines in perspective, and their state.
 *
 * The 256 x 256 window (three dark panels behind some groups) shows: GL_LINES with patterns and repeat factors 1,
 * 2, 3, 7 and 256 in every direction (the counter starts again at each
 * segment); a line strip and a line loop (the counter runs on across their
 * segments); lines of widths 3 and 5; smooth-shaded lines whose colour runs
 * on across the dashes; glPolygonMode LINE over triangles, a triangle fan, a
 * quad, a quad strip and a polygon, one edge hidden by glEdgeFlag, and a
 * polygon cut by the window's left edge and by the near plane; lines in a
 * frustum with the depth test; lines from glDrawElements and from a display
 * list that sets its own pattern. Endpoints avoid the positions where
 * rounding would decide a tie, colours the values halfway between two bytes,
 * and the perspective lines stay inside their viewport.
 *
 * Checks (failing makes the program return 1): LINE_STIPPLE_PATTERN and
 * LINE_STIPPLE_REPEAT (the factor clamped to [1, 256]), glIsEnabled,
 * GL_LINE_BIT and GL_ENABLE_BIT on the attribute stack, glLineStipple inside
 * glBegin/glEnd (INVALID_OPERATION) and compiled into a display list.
 *
 * Usage: osm_stipple OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "osm_run.h"

#define WIDTH  256
#define HEIGHT 256

static int failures = 0;

static void check(int ok, const char *what)
{
    if (!ok) {
        fprintf(stderr, "check failed: %s\n", what);
        failures++;
    }
}

static GLint geti(GLenum pname)
{
    GLint v = -1;
    glGetIntegerv(pname, &v);
    return v;
}

static void ortho(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, WIDTH, 0, HEIGHT, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void line(float x0, float y0, float x1, float y1)
{
    glVertex2f(x0, y0);
    glVertex2f(x1, y1);
}

static void dashes(void)
{
    static const GLushort patterns[5] = { 0x0F0F, 0x3F07, 0xAAAA, 0x1C47, 0x8001 };
    static const GLint factors[5] = { 1, 2, 3, 7, 256 };
    int k;
    glColor3f(1.0f, 0.3f, 0.2f);
    for (k = 0; k < 5; k++) {
        glLineStipple(factors[k], patterns[k]);
        glBegin(GL_LINES);
        line(3.3f, 3.2f + 5.0f * (float) k, 120.6f, 3.2f + 5.0f * (float) k);  /* x major, right */
        line(120.4f, 28.7f + 3.0f * (float) k, 3.7f, 31.1f + 3.0f * (float) k); /* x major, left */
        line(3.2f + 4.0f * (float) k, 45.3f, 9.9f + 4.0f * (float) k, 120.8f); /* y major, up */
        line(60.6f + 5.0f * (float) k, 121.4f, 30.3f + 5.0f * (float) k, 46.2f); /* y major, down */
        line(70.2f, 46.7f + 6.0f * (float) k, 125.1f, 101.6f + 3.0f * (float) k); /* diagonal */
        glEnd();
    }
}

static void strips(void)
{
    glLineStipple(2, 0x33FF);
    glColor3f(0.3f, 1.0f, 0.3f);
    glBegin(GL_LINE_STRIP);
    glVertex2f(132.3f, 4.2f);
    glVertex2f(190.1f, 20.3f);
    glVertex2f(170.6f, 60.2f);
    glVertex2f(140.4f, 40.9f);
    glEnd();
    glLineStipple(3, 0x0F3F);
    glColor3f(0.3f, 0.6f, 1.0f);
    glBegin(GL_LINE_LOOP);
    glVertex2f(200.3f, 5.1f);
    glVertex2f(252.7f, 15.4f);
    glVertex2f(230.2f, 58.8f);
    glVertex2f(205.6f, 40.3f);
    glEnd();
}

static void wide_and_smooth(void)
{
    glLineStipple(1, 0x1C47);
    glColor3f(1.0f, 1.0f, 0.2f);
    glLineWidth(3.0f);
    glBegin(GL_LINES);
    line(132.5f, 70.5f, 250.5f, 80.5f);
    glEnd();
    glLineWidth(5.0f);
    glLineStipple(2, 0x00FF);
    glBegin(GL_LINES);
    line(135.3f, 90.2f, 180.1f, 126.7f);
    glEnd();
    glLineWidth(1.0f);
    glShadeModel(GL_SMOOTH);
    glLineStipple(4, 0x0F0F);
    glBegin(GL_LINES);
    glColor3f(1.0f, 0.0f, 1.0f);
    glVertex2f(190.1f, 90.2f);
    glColor3f(0.0f, 1.0f, 1.0f);
    glVertex2f(252.8f, 124.6f);
    glEnd();
    glShadeModel(GL_FLAT);
}

static void polygon_edges(void)
{
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    glLineStipple(1, 0x5555);
    glColor3f(1.0f, 1.0f, 1.0f);
    glBegin(GL_TRIANGLES);
    glVertex2f(5.2f, 135.3f);
    glVertex2f(40.1f, 140.7f);
    glVertex2f(20.4f, 175.9f);
    glVertex2f(45.3f, 135.8f);
    glEdgeFlag(GL_FALSE);
    glVertex2f(60.6f, 170.1f);
    glEdgeFlag(GL_TRUE);
    glVertex2f(28.9f, 180.4f);
    glEnd();
    glLineStipple(1, 0x0F3F);
    glColor3f(1.0f, 0.5f, 0.0f);
    glBegin(GL_TRIANGLE_FAN);
    glVertex2f(95.3f, 160.2f);
    glVertex2f(125.7f, 140.1f);
    glVertex2f(124.2f, 175.6f);
    glVertex2f(100.4f, 185.9f);
    glVertex2f(72.1f, 170.3f);
    glEnd();
    glColor3f(0.0f, 1.0f, 0.5f);
    glBegin(GL_QUADS);
    glVertex2f(135.3f, 135.2f);
    glVertex2f(185.7f, 138.1f);
    glVertex2f(180.2f, 180.6f);
    glVertex2f(138.4f, 175.9f);
    glEnd();
    glLineStipple(2, 0x3F07);
    glColor3f(0.5f, 0.5f, 1.0f);
    glBegin(GL_QUAD_STRIP);
    glVertex2f(195.3f, 135.2f);
    glVertex2f(197.7f, 185.1f);
    glVertex2f(220.2f, 133.6f);
    glVertex2f(218.4f, 183.9f);
    glVertex2f(250.1f, 140.3f);
    glVertex2f(247.2f, 175.8f);
    glEnd();
    glColor3f(1.0f, 0.3f, 0.6f);
    glBegin(GL_POLYGON);
    glVertex2f(10.3f, 195.2f);
    glVertex2f(60.7f, 200.1f);
    glVertex2f(64.2f, 230.6f);
    glVertex2f(40.4f, 250.9f);
    glVertex2f(12.1f, 235.3f);
    glEnd();
    /* Cut by the window's left edge (x < 0 is outside the view volume). */
    glColor3f(0.8f, 0.8f, 0.2f);
    glBegin(GL_TRIANGLES);
    glVertex2f(-30.3f, 200.4f);
    glVertex2f(30.6f, 205.2f);
    glVertex2f(-10.2f, 250.7f);
    glEnd();
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
}

static void perspective(void)
{
    static const GLfloat pts[8][3] = {
        { -1.2f, -0.9f, -2.5f }, { 1.1f, -0.7f, -6.0f }, { -0.9f, 0.8f, -3.0f }, { 0.9f, 0.6f, -2.2f },
        { -1.0f, 0.1f, -4.0f }, { 0.7f, 0.2f, -1.6f }, { 0.0f, -0.5f, -1.2f }, { 0.1f, 1.0f, -7.5f }
    };
    static const GLubyte order[8] = { 0, 1, 2, 3, 4, 5, 6, 7 };
    glViewport(70, 190, 60, 60);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 8.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glEnable(GL_DEPTH_TEST);
    glLineStipple(1, 0x3333);
    glColor3f(0.8f, 0.6f, 0.4f);
    glBegin(GL_LINES);
    glVertex3fv(pts[0]);
    glVertex3fv(pts[1]);
    glVertex3fv(pts[2]);
    glVertex3fv(pts[3]);
    glEnd();
    /* Reaching in front of the near plane: clipped, then stippled from the cut. */
    glBegin(GL_LINES);
    glVertex3f(-0.4f, 0.3f, -0.5f);
    glVertex3f(0.45f, -0.35f, -5.0f);
    glEnd();
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, pts);
    glLineStipple(2, 0x0F0F);
    glColor3f(0.4f, 0.8f, 1.0f);
    glDrawElements(GL_LINES, 4, GL_UNSIGNED_BYTE, order + 4);
    glDisableClientState(GL_VERTEX_ARRAY);
    glDisable(GL_DEPTH_TEST);
    glViewport(0, 0, WIDTH, HEIGHT);
    ortho();
}

static void state(void)
{
    GLuint list;
    check(geti(GL_LINE_STIPPLE_PATTERN) == 0xFFFF && geti(GL_LINE_STIPPLE_REPEAT) == 1, "initial pattern and repeat");
    check(!glIsEnabled(GL_LINE_STIPPLE), "LINE_STIPPLE initially disabled");
    glLineStipple(0, 0x1234);
    check(geti(GL_LINE_STIPPLE_REPEAT) == 1 && geti(GL_LINE_STIPPLE_PATTERN) == 0x1234, "factor 0 clamps to 1");
    glLineStipple(300, 0xABCD);
    check(geti(GL_LINE_STIPPLE_REPEAT) == 256, "factor 300 clamps to 256");
    glBegin(GL_LINES);
    glLineStipple(5, 0x1111);
    glEnd();
    check(glGetError() == GL_INVALID_OPERATION, "glLineStipple inside glBegin/glEnd");
    check(geti(GL_LINE_STIPPLE_PATTERN) == 0xABCD, "an invalid call changes nothing");
    glPushAttrib(GL_LINE_BIT);
    glLineStipple(9, 0x0101);
    glEnable(GL_LINE_STIPPLE);
    glPopAttrib();
    check(geti(GL_LINE_STIPPLE_REPEAT) == 256 && !glIsEnabled(GL_LINE_STIPPLE), "GL_LINE_BIT restores pattern, repeat and enable");
    glPushAttrib(GL_ENABLE_BIT);
    glEnable(GL_LINE_STIPPLE);
    glPopAttrib();
    check(!glIsEnabled(GL_LINE_STIPPLE), "GL_ENABLE_BIT restores LINE_STIPPLE");
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glLineStipple(1, 0xF0F0);
    glColor3f(0.6f, 1.0f, 0.6f);
    glBegin(GL_LINES);
    line(190.2f, 200.3f, 252.7f, 251.1f);
    line(190.6f, 250.4f, 250.3f, 195.2f);
    glEnd();
    glEndList();
    check(geti(GL_LINE_STIPPLE_PATTERN) == 0xABCD, "GL_COMPILE does not execute glLineStipple");
    glEnable(GL_LINE_STIPPLE);
    glCallList(list);
    check(geti(GL_LINE_STIPPLE_PATTERN) == 0xF0F0, "glCallList executes glLineStipple");
    glDeleteLists(list, 1);
}

/* The picture and its checks. */
static int scene(void)
{
    ortho();
    glShadeModel(GL_FLAT);
    glClearColor(0, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    /* Dark panels behind the line groups (dashes over them show their gaps). */
    glColor3f(0.1f, 0.1f, 0.2f);
    glRectf(128.0f, 0.0f, 256.0f, 64.0f);
    glRectf(0.0f, 128.0f, 128.0f, 192.0f);
    glRectf(128.0f, 192.0f, 256.0f, 256.0f);
    state();
    dashes();
    strips();
    wide_and_smooth();
    polygon_edges();
    perspective();
    return failures;
}

int main(int argc, char **argv)
{
    return osm_run(argc, argv, WIDTH, HEIGHT, 24, 0, scene);
}
