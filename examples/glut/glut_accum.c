/*
 * glut_accum.c -- full-scene antialiasing with the accumulation buffer, in
 * the style of the Red Book's accpersp: GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM |
 * GLUT_DEPTH, eight passes each drawn with a perspective frustum shifted by a
 * sub-pixel jitter, glAccum(GL_ACCUM, 1/8) per pass, then glAccum(GL_RETURN).
 * The jitter offsets are a rotated 8-sample grid chosen here.
 *
 * Written for glemu's headless GLUT test.
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>

#define PASSES 8
#define PI_ 3.14159265358979323846

static const GLfloat jitter[PASSES][2] = {
    { -0.375f, -0.125f }, { -0.125f, 0.375f }, { 0.125f, -0.375f }, { 0.375f, 0.125f },
    { -0.250f, 0.250f }, { 0.250f, -0.250f }, { -0.0625f, -0.0625f }, { 0.0625f, 0.0625f }
};

/* A glFrustum for gluPerspective(fovy, aspect, n, f), shifted by (pixdx,
 * pixdy) pixels of the current viewport. */
static void jittered_perspective(GLdouble fovy, GLdouble aspect, GLdouble n, GLdouble f,
                                 GLdouble pixdx, GLdouble pixdy)
{
    GLint viewport[4];
    GLdouble top = n * tan(fovy * PI_ / 360.0);
    GLdouble right = top * aspect;
    GLdouble dx, dy;
    glGetIntegerv(GL_VIEWPORT, viewport);
    dx = -pixdx * 2.0 * right / (GLdouble)viewport[2];
    dy = -pixdy * 2.0 * top / (GLdouble)viewport[3];
    glFrustum(-right + dx, right + dx, -top + dy, top + dy, n, f);
}

static void scene(void)
{
    GLfloat red[] = { 0.8f, 0.2f, 0.2f, 1.0f };
    GLfloat gold[] = { 0.8f, 0.6f, 0.1f, 1.0f };
    GLfloat blue[] = { 0.2f, 0.3f, 0.9f, 1.0f };

    glPushMatrix();
    glRotatef(30.0f, 1.0f, 0.0f, 0.0f);
    glPushMatrix();
    glTranslatef(-0.8f, 0.35f, 0.0f);
    glRotatef(100.0f, 1.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, gold);
    glutSolidTorus(0.275, 0.85, 16, 16);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.75f, -0.5f, 0.0f);
    glRotatef(45.0f, 0.0f, 0.0f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, red);
    glutSolidCube(1.2);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(0.6f, 0.9f, -1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, blue);
    glutSolidSphere(0.7, 16, 16);
    glPopMatrix();
    glPopMatrix();
}

static void display(void)
{
    GLint viewport[4];
    int pass;
    glGetIntegerv(GL_VIEWPORT, viewport);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (pass = 0; pass < PASSES; pass++) {
        glMatrixMode(GL_PROJECTION);
        glLoadIdentity();
        jittered_perspective(45.0, (GLdouble)viewport[2] / (GLdouble)viewport[3], 1.0, 15.0,
                             jitter[pass][0], jitter[pass][1]);
        glMatrixMode(GL_MODELVIEW);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene();
        glAccum(GL_ACCUM, 1.0f / PASSES);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 0.0f, 0.0f, 10.0f, 1.0f };
    GLfloat ambient[] = { 0.2f, 0.2f, 0.2f, 1.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    fprintf(stderr, "accum bits %d\n", glutGet(GLUT_WINDOW_ACCUM_RED_SIZE));
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_FLAT);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearAccum(0.0f, 0.0f, 0.0f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
