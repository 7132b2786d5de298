/*
 * dof.c -- depth of field with the accumulation buffer: each pass moves the
 * eye to a different point of a lens aperture while keeping the focal plane
 * (z = -FOCUS in eye space) fixed on screen, so what lies on that plane stays
 * sharp and everything nearer or farther is blurred by the averaging
 * (glAccum(GL_ACCUM, 1/n), then glAccum(GL_RETURN, 1)). Each pass is also
 * jittered by a sub-pixel offset, so the sharp plane is antialiased.
 *
 *   dof [passes]               passes 1..66, else $DOF_PASSES, else 8
 *
 * Keys: f / F move the focal plane nearer / farther, Esc quits. Five teapots
 * at depths 3.5 .. 7.5; the focus starts on the middle one (5.5).
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include "jitter.h"

#define PI_ 3.14159265358979323846
#define APERTURE 0.16

static int passes = 8;
static GLdouble focus = 5.5;

/* A glFrustum whose window moves by (pixdx, pixdy) pixels, seen from an eye
 * moved by (eyedx, eyedy) in its own plane, with the plane at distance
 * `focus` keeping its place on screen. Leaves the modelview matrix holding
 * the eye translation. */
static void lens_frustum(GLdouble left, GLdouble right, GLdouble bottom, GLdouble top,
                         GLdouble zNear, GLdouble zFar, GLdouble pixdx, GLdouble pixdy,
                         GLdouble eyedx, GLdouble eyedy, GLdouble focal)
{
    GLint viewport[4];
    GLdouble dx, dy;
    glGetIntegerv(GL_VIEWPORT, viewport);
    dx = -(pixdx * (right - left) / (GLdouble)viewport[2] + eyedx * zNear / focal);
    dy = -(pixdy * (top - bottom) / (GLdouble)viewport[3] + eyedy * zNear / focal);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(left + dx, right + dx, bottom + dy, top + dy, zNear, zFar);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslated(-eyedx, -eyedy, 0.0);
}

static void lens_perspective(GLdouble fovy, GLdouble aspect, GLdouble zNear, GLdouble zFar,
                             GLdouble pixdx, GLdouble pixdy, GLdouble eyedx, GLdouble eyedy,
                             GLdouble focal)
{
    GLdouble top = zNear * tan(fovy * PI_ / 360.0);
    GLdouble right = top * aspect;
    lens_frustum(-right, right, -top, top, zNear, zFar, pixdx, pixdy, eyedx, eyedy, focal);
}

static void teapot(GLfloat x, GLfloat y, GLfloat z, GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat diffuse[4];
    GLfloat ambient[] = { 0.1f, 0.1f, 0.1f, 1.0f };
    GLfloat specular[] = { 0.7f, 0.7f, 0.7f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT, ambient);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 40.0f);
    glPushMatrix();
    glTranslatef(x, y, z);
    glRotatef(-28.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.5);
    glPopMatrix();
}

static void scene(void)
{
    teapot(-1.13f, -0.52f, -3.5f, 0.9f, 0.3f, 0.2f);
    teapot(-0.51f, -0.27f, -4.5f, 0.9f, 0.7f, 0.2f);
    teapot(0.07f, -0.03f, -5.5f, 0.3f, 0.8f, 0.3f);
    teapot(0.69f, 0.21f, -6.5f, 0.2f, 0.5f, 0.9f);
    teapot(1.31f, 0.47f, -7.5f, 0.7f, 0.3f, 0.8f);
}

static void display(void)
{
    jitter_point pixel[JITTER_MAX], lens[JITTER_MAX];
    GLint viewport[4];
    int i;
    /* Different patterns for the pixel and the lens, so the two are not
     * correlated (the same offsets would smear along one diagonal). */
    jitter_generate(JITTER_AUTO, passes, pixel);
    jitter_generate(JITTER_HALTON, passes, lens);
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        lens_perspective(45.0, (GLdouble)viewport[2] / (GLdouble)viewport[3], 1.0, 15.0,
                         pixel[i].x, pixel[i].y, 2.0 * APERTURE * lens[i].x,
                         2.0 * APERTURE * lens[i].y, focus);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
    fprintf(stderr, "dof: %d passes, focus %.2f\n", passes, focus);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'f':
        focus -= 1.0;
        glutPostRedisplay();
        break;
    case 'F':
        focus += 1.0;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 0.0f, 3.0f, 3.0f, 0.0f };
    GLfloat model_ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
    const char *s;
    glutInit(&argc, argv);
    s = argc > 1 ? argv[1] : getenv("DOF_PASSES");
    if (s && atoi(s) >= 1 && atoi(s) <= JITTER_MAX)
        passes = atoi(s);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(320, 240);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
