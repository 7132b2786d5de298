/*
 * aa_ortho.c -- full-scene antialiasing of an orthographic view (the accanti
 * idea): each pass translates the scene by a sub-pixel offset in front of a
 * fixed glOrtho(-2.25, 2.25, ...) volume, glAccum(GL_ACCUM, 1/n) sums the
 * passes, glAccum(GL_RETURN, 1) writes the average.
 *
 *   aa_ortho [passes]          passes 1..66, else $AA_PASSES, else 16
 *
 * Keys: space cycles the jitter pattern (auto, grid, R2, Halton), Esc quits.
 * A teapot, an icosahedron, a cone and a dodecahedron, smooth shaded, lit by a
 * directional and a positional light.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include "jitter.h"

#define HALF 2.25

static const char *pattern_names[] = { "auto", "grid", "r2", "halton" };
static int passes = 16;
static int pattern = JITTER_AUTO;

static void material(GLfloat r, GLfloat g, GLfloat b, GLfloat shininess)
{
    GLfloat diffuse[4];
    GLfloat ambient[] = { 0.15f, 0.15f, 0.15f, 1.0f };
    GLfloat specular[] = { 0.8f, 0.8f, 0.8f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, shininess);
}

static void scene(void)
{
    glPushMatrix();
    glTranslatef(-0.93f, 0.87f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    material(0.8f, 0.5f, 0.1f, 40.0f);
    glutSolidTeapot(0.75);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.02f, 0.91f, 0.0f);
    glRotatef(17.0f, 0.3f, 1.0f, 0.1f);
    material(0.2f, 0.7f, 0.3f, 20.0f);
    glutSolidIcosahedron();
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.97f, -1.13f, 0.0f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    material(0.3f, 0.4f, 0.9f, 60.0f);
    glutSolidCone(0.7, 1.3, 20, 6);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.03f, -1.07f, 0.0f);
    glRotatef(33.0f, 1.0f, 0.4f, 0.0f);
    glScalef(0.45f, 0.45f, 0.45f);
    material(0.8f, 0.2f, 0.3f, 30.0f);
    glutSolidDodecahedron();
    glPopMatrix();
}

static void display(void)
{
    jitter_point jitter[JITTER_MAX];
    GLint viewport[4];
    int i, kind = pattern;
    if (!jitter_generate(kind, passes, jitter))
        jitter_generate(kind = JITTER_AUTO, passes, jitter);
    fprintf(stderr, "aa_ortho: %d passes, pattern %s\n", passes, pattern_names[kind]);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glPushMatrix();
        /* One pixel is 2 HALF / viewport size in object units. */
        glTranslatef(jitter[i].x * 2.0f * (GLfloat)HALF / viewport[2],
                     jitter[i].y * 2.0f * (GLfloat)HALF / viewport[3], 0.0f);
        scene();
        glPopMatrix();
        glAccum(GL_ACCUM, 1.0f / passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    if (w <= h)
        glOrtho(-HALF, HALF, -HALF * h / w, HALF * h / w, -10.0, 10.0);
    else
        glOrtho(-HALF * w / h, HALF * w / h, -HALF, HALF, -10.0, 10.0);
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
    GLfloat sun[] = { -0.4f, 0.6f, 1.0f, 0.0f };
    GLfloat lamp[] = { 2.0f, -1.0f, 3.0f, 1.0f };
    GLfloat lamp_color[] = { 0.5f, 0.45f, 0.4f, 1.0f };
    glutInit(&argc, argv);
    passes = passes_argument(argc, argv, 16);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glLightfv(GL_LIGHT0, GL_POSITION, sun);
    glLightfv(GL_LIGHT1, GL_POSITION, lamp);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, lamp_color);
    glLightfv(GL_LIGHT1, GL_SPECULAR, lamp_color);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.12f, 0.12f, 0.18f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
