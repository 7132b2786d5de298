/*
 * osm_occlusion.c -- occlusion queries (GL 1.5, section 4.1.7): how many
 * samples of each group of primitives pass the depth and stencil tests.
 *
 * A perspective scene with a depth buffer: an occluding wall, then groups of
 * primitives each drawn inside a GL_SAMPLES_PASSED query: overlapping
 * triangles partly behind the wall (depth test LESS); the same with the
 * depth test off (every fragment counts, overlaps twice); a box tested with
 * colour and depth writes off (the usual visibility test); a hidden box (0);
 * a stencil-masked group; four full-screen layers (enough fragments for the
 * band renderer's helper threads); wide lines and big points; a bitmap;
 * primitives from a display list, and a query begun and ended inside one.
 * A query name is reused (its result restarts), and one result is read while
 * another query is active. The lines-and-points query and the availability
 * reads use the GL_ARB_occlusion_query names.
 *
 * Usage: osm_occlusion OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ..."), then one
 * line "samples NAME: COUNT" per query and "counter bits: N".
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#define GL_GLEXT_PROTOTYPES 1
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "osm_run.h"

#define WIDTH  256
#define HEIGHT 256

static void quad(float x0, float y0, float x1, float y1, float z)
{
    glBegin(GL_QUADS);
    glVertex3f(x0, y0, z);
    glVertex3f(x1, y0, z);
    glVertex3f(x1, y1, z);
    glVertex3f(x0, y1, z);
    glEnd();
}

static void box(float cx, float cy, float cz, float h)
{
    quad(cx - h, cy - h, cx + h, cy + h, cz + h);
    glBegin(GL_QUADS);
    glVertex3f(cx - h, cy + h, cz + h);
    glVertex3f(cx + h, cy + h, cz + h);
    glVertex3f(cx + h, cy + h, cz - h);
    glVertex3f(cx - h, cy + h, cz - h);
    glVertex3f(cx + h, cy - h, cz + h);
    glVertex3f(cx + h, cy - h, cz - h);
    glVertex3f(cx + h, cy + h, cz - h);
    glVertex3f(cx + h, cy + h, cz + h);
    glEnd();
}

static void triangles(void)
{
    int i;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 6; i++) {
        float x = -1.7f + 0.61f * (float) i, z = -4.2f - 0.45f * (float) (i % 3);
        glColor3f(0.2f + 0.13f * (float) i, 0.7f - 0.1f * (float) i, 0.4f);
        glVertex3f(x, -1.1f, z);
        glVertex3f(x + 1.13f, -0.93f, z + 0.71f);
        glVertex3f(x + 0.37f, 0.96f, z - 0.52f);
    }
    glEnd();
}

static const char *names[] = {
    "triangles", "no_depth_test", "box_masked", "hidden_box", "stencil",
    "layers", "lines_points", "bitmap", "list", "in_list", "reused"
};
#define NQ 11

static GLuint q[NQ];

static void report(int i)
{
    GLuint n = 0, avail = 0;
    GLint ni = -1;
    glGetQueryObjectuiv(q[i], GL_QUERY_RESULT, &n);
    glGetQueryObjectiv(q[i], GL_QUERY_RESULT, &ni);
    glGetQueryObjectuivARB(q[i], GL_QUERY_RESULT_AVAILABLE_ARB, &avail);
    fprintf(stderr, "samples %s: %u (as int %d, available %u)\n", names[i], n, ni, avail);
}

static void draw(void)
{
    static const GLubyte bits[32] = {
        0xff, 0x0f, 0xf0, 0xff, 0x81, 0x81, 0xc3, 0xc3, 0x3c, 0x3c, 0xff, 0x00, 0x55, 0xaa, 0x55, 0xaa,
        0xff, 0x0f, 0xf0, 0xff, 0x81, 0x81, 0xc3, 0xc3, 0x3c, 0x3c, 0xff, 0x00, 0x55, 0xaa, 0x55, 0xaa
    };
    GLuint list;
    GLint cur = -1, bits_ = 0;
    int i;

    glViewport(0, 0, WIDTH, HEIGHT);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5, 0.5, -0.5, 0.5, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glClearColor(0.1f, 0.12f, 0.15f, 1.0f);
    glClearStencil(0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glGenQueries(NQ, q);

    /* The wall, not counted. */
    glColor3f(0.5f, 0.5f, 0.55f);
    quad(-0.93f, -0.61f, 0.37f, 0.52f, -4.5f);

    glBeginQuery(GL_SAMPLES_PASSED, q[0]);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    fprintf(stderr, "current query: %d\n", cur == (GLint) q[0]);
    triangles();
    glEndQuery(GL_SAMPLES_PASSED);

    glDisable(GL_DEPTH_TEST);
    glBeginQuery(GL_SAMPLES_PASSED, q[1]);
    glPushMatrix();
    glTranslatef(0.2f, 1.6f, -1.0f);
    triangles();
    glPopMatrix();
    glEndQuery(GL_SAMPLES_PASSED);
    glEnable(GL_DEPTH_TEST);

    /* The usual visibility test: nothing written. One result is read while
     * this query is active. */
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDepthMask(GL_FALSE);
    glBeginQuery(GL_SAMPLES_PASSED, q[2]);
    box(0.31f, 0.17f, -6.3f, 0.83f);
    report(0);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_SAMPLES_PASSED, q[3]);
    box(-0.3f, -0.1f, -7.0f, 0.3f);
    glEndQuery(GL_SAMPLES_PASSED);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glDepthMask(GL_TRUE);

    /* Stencil: a mask written by a fan, then fragments where it is 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilFunc(GL_ALWAYS, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLE_FAN);
    glVertex3f(0.9f, -0.9f, -3.0f);
    glVertex3f(1.4f, -0.8f, -3.0f);
    glVertex3f(1.2f, 0.2f, -3.0f);
    glVertex3f(0.4f, 0.3f, -3.0f);
    glEnd();
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glEnable(GL_DEPTH_TEST);
    glStencilFunc(GL_EQUAL, 1, 0xff);
    glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    glBeginQuery(GL_SAMPLES_PASSED, q[4]);
    glColor3f(0.9f, 0.3f, 0.2f);
    quad(0.3f, -1.2f, 1.6f, 0.1f, -3.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    glDisable(GL_STENCIL_TEST);

    /* Four full-screen layers, front to back and back to front. */
    glBeginQuery(GL_SAMPLES_PASSED, q[5]);
    for (i = 0; i < 4; i++) {
        float z = (i % 2) ? -12.0f + (float) i : -19.0f + (float) i;
        glColor4f(0.1f * (float) i, 0.2f, 0.3f, 1.0f);
        quad(-20.0f, -20.0f, 20.0f, 20.0f, z);
    }
    glEndQuery(GL_SAMPLES_PASSED);

    glBeginQueryARB(GL_SAMPLES_PASSED_ARB, q[6]);
    glLineWidth(3.0f);
    glColor3f(1.0f, 1.0f, 0.3f);
    glBegin(GL_LINES);
    glVertex3f(-1.3f, 0.83f, -3.1f);
    glVertex3f(1.1f, 1.17f, -5.2f);
    glVertex3f(-1.2f, -1.3f, -4.1f);
    glVertex3f(0.7f, 1.1f, -4.4f);
    glEnd();
    glPointSize(5.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 9; i++) {
        glVertex3f(-1.2f + 0.3f * (float) i, 0.1f * (float) i - 0.4f, -4.1f - 0.15f * (float) i);
    }
    glEnd();
    glEndQueryARB(GL_SAMPLES_PASSED_ARB);
    glLineWidth(1.0f);
    glPointSize(1.0f);

    glBeginQuery(GL_SAMPLES_PASSED, q[7]);
    glRasterPos3f(-0.35f, 0.2f, -2.0f);
    glBitmap(16, 16, 0.0f, 0.0f, 5.0f, 0.0f, bits);
    glBitmap(16, 16, 0.0f, 0.0f, 5.0f, 0.0f, bits);
    glEndQuery(GL_SAMPLES_PASSED);

    /* Primitives from a list; then a list with the query inside. */
    list = glGenLists(2);
    glNewList(list, GL_COMPILE);
    glPushMatrix();
    glTranslatef(0.4f, -1.3f, 0.5f);
    triangles();
    glPopMatrix();
    glEndList();
    glNewList(list + 1, GL_COMPILE);
    glBeginQuery(GL_SAMPLES_PASSED, q[9]);
    box(-0.9f, -0.2f, -3.0f, 0.4f);
    glEndQuery(GL_SAMPLES_PASSED);
    glEndList();
    glBeginQuery(GL_SAMPLES_PASSED, q[8]);
    glCallList(list);
    glEndQuery(GL_SAMPLES_PASSED);
    glCallList(list + 1);
    glDeleteLists(list, 2);

    /* A reused name: the first result is replaced. */
    glBeginQuery(GL_SAMPLES_PASSED, q[10]);
    quad(-2.0f, -2.0f, 2.0f, 2.0f, -2.5f);
    glEndQuery(GL_SAMPLES_PASSED);
    glBeginQuery(GL_SAMPLES_PASSED, q[10]);
    glColor3f(0.2f, 0.9f, 0.6f);
    quad(-0.45f, -0.23f, 0.13f, 0.29f, -2.4f);
    glEndQuery(GL_SAMPLES_PASSED);

    for (i = 1; i < NQ; i++) {
        report(i);
    }
    glGetQueryiv(GL_SAMPLES_PASSED, GL_QUERY_COUNTER_BITS, &bits_);
    fprintf(stderr, "counter bits: %d\n", bits_);
    glGetQueryiv(GL_SAMPLES_PASSED, GL_CURRENT_QUERY, &cur);
    fprintf(stderr, "current query after: %d\n", cur);
    fprintf(stderr, "is query: %d %d\n", glIsQuery(q[0]), glIsQuery(q[NQ - 1] + 100));
    glDeleteQueries(NQ, q);
    fprintf(stderr, "is query after delete: %d\n", glIsQuery(q[0]));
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
