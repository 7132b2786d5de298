/*
 * aa_frustum.c -- full-scene antialiasing with the accumulation buffer by
 * jittering the perspective frustum (the accPerspective idea): each pass
 * shifts the near-plane window by a fraction of a pixel, the passes are
 * averaged with glAccum(GL_ACCUM, 1/n), and glAccum(GL_RETURN, 1) writes the
 * result.
 *
 *   aa_frustum [passes]        passes 1..66, else $AA_PASSES, else 8
 *
 * Keys: space cycles the jitter pattern (auto, grid, R2, Halton; a pattern
 * that does not exist for n, the grid for non-square n, falls back to auto),
 * Esc quits. The scene is the accpersp one: a torus, a cube, a sphere and an
 * octahedron, flat shaded, lit by a positional light.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "jitter.h"

#define PI_ 3.14159265358979323846

static const char *pattern_names[] = { "auto", "grid", "r2", "halton" };
static int passes = 8;
static int pattern = JITTER_AUTO;

/* glFrustum(left..top, zNear, zFar) with the window moved by (pixdx, pixdy)
 * pixels of the current viewport. */
static void jittered_frustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                             GLdouble zNear, GLdouble zFar, GLdouble pixdx, GLdouble pixdy)
{
    GLint viewport[4];
    GLdouble dx, dy;
    glGetIntegerv(GL_VIEWPORT, viewport);
    dx = -pixdx * (right - left) / (GLdouble)viewport[2];
    dy = -pixdy * (top - bottom) / (GLdouble)viewport[3];
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, zNear, zFar);
}

/* gluPerspective's frustum, jittered. */
static void jittered_perspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar,
                                 GLdouble pixdx, GLdouble pixdy)
{
    GLdouble top = zNear * tan(fovy * PI_ / 360.0);
    GLdouble right = top * aspect;
    jittered_frustum(-right, right, -top, top, zNear, zFar, pixdx, pixdy);
}

static void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat ambient[4], diffuse[4];
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    ambient[0] = 0.0f; ambient[1] = 0.1f * g; ambient[2] = 0.1f * b; ambient[3] = 1.0f;
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 50.0f);
}

static void scene(void)
{
    glPushMatrix();
    glTranslatef(0.0131f, -0.0217f, -5.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);

    glPushMatrix();
    glTranslatef(-0.8f, 0.35f, 0.0f);
    glRotatef(100.0f, 1.0f, 0.0f, 0.0f);
    material(0.7f, 0.7f, 0.0f);
    glutSolidTorus(0.275, 0.85, 16, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.75f, -0.5f, 0.0f);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glRotatef(45.0f, 1.0f, 0.0f, 0.0f);
    material(0.0f, 0.7f, 0.7f);
    glutSolidCube(1.5);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.75f, 0.6f, 0.0f);
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    material(0.7f, 0.0f, 0.7f);
    glutSolidSphere(1.0, 16, 16);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.7f, -0.9f, 0.25f);
    material(0.7f, 0.4f, 0.4f);
    glutSolidOctahedron();
    glPopMatrix();

    glPopMatrix();
}

static void display(void)
{
    jitter_point jitter[JITTER_MAX];
    GLint viewport[4];
    int i, kind = pattern;
    if (!jitter_generate(kind, passes, jitter))
        jitter_generate(kind = JITTER_AUTO, passes, jitter);
    fprintf(stderr, "aa_frustum: %d passes, pattern %s\n", passes, pattern_names[kind]);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        jittered_perspective(50.0, (GLdouble)viewport[2] / (GLdouble)viewport[3], 1.0, 15.0,
                             jitter[i].x, jitter[i].y);
        glMatrixMode(GL_MODELVIEW);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case ' ':
        pattern = (pattern + 1) % 4;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

static int passes_argument(int argc, char **argv, int fallback)
{
    const char *s = argc > 1 ? argv[1] : getenv("AA_PASSES");
    int n = s ? atoi(s) : fallback;
    return (n >= 1 && n <= JITTER_MAX) ? n : fallback;
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 0.0f, 0.0f, 10.0f, 1.0f };
    GLfloat model_ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
    glutInit(&argc, argv);
    passes = passes_argument(argc, argv, 8);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutInitWindowPosition(100, 100);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
