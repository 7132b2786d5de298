/*
 * trail.c -- a decaying trail kept in the accumulation buffer across frames.
 * Every frame:
 *   glAccum(GL_MULT, DECAY)     what was on screen fades ...
 *   glAccum(GL_ADD, -FADE)      ... and a little more, so old trail reaches 0
 *   glAccum(GL_RETURN, 1)       the faded trail becomes the background
 *   draw the objects anew       at their current place, full brightness
 *   glAccum(GL_LOAD, 1)         the whole frame is the next frame's history
 * LOAD takes the colour buffer's [0, 1] each frame, so values stay within
 * [-FADE, 1] and a 16-bit signed accumulation buffer never overflows; a pixel
 * the objects left k frames ago holds DECAY^k c - FADE (1 - DECAY^k) / (1 -
 * DECAY) until RETURN clamps it to 0. The first frame starts the history from
 * the cleared screen.
 *
 *   trail                      the animation advances one step per frame (idle)
 *
 * Keys: space restarts the trail, Esc quits. A ball on a Lissajous path and a
 * spinning cube circling the middle.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define DECAY 0.75f
#define FADE 0.0123f

static int frame = 0;

static void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat diffuse[4];
    GLfloat specular[] = { 0.5f, 0.5f, 0.5f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 25.0f);
}

static void objects(int f)
{
    GLfloat t = 0.23f * (GLfloat)f + 0.017f;
    glPushMatrix();
    glTranslatef(1.6f * (GLfloat)sin(1.3 * t), 1.1f * (GLfloat)sin(2.1 * t + 0.4), 0.0f);
    material(1.0f, 0.55f, 0.15f);
    glutSolidSphere(0.33, 20, 12);
    glPopMatrix();

    glPushMatrix();
    glRotatef(-25.0f * (GLfloat)f + 3.1f, 0.0f, 0.0f, 1.0f);
    glTranslatef(1.07f, 0.0f, 0.0f);
    glRotatef(31.0f * (GLfloat)f, 1.0f, 1.0f, 0.0f);
    material(0.25f, 0.6f, 1.0f);
    glutSolidCube(0.45);
    glPopMatrix();
}

static void display(void)
{
    if (frame == 0) {
        glClear(GL_COLOR_BUFFER_BIT);
        glAccum(GL_LOAD, 1.0f);
    }
    glAccum(GL_MULT, DECAY);
    glAccum(GL_ADD, -FADE);
    glAccum(GL_RETURN, 1.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    objects(frame);
    glAccum(GL_LOAD, 1.0f);
    glFlush();
    fprintf(stderr, "trail: frame %d\n", frame);
}

static void idle(void)
{
    frame++;
    glutPostRedisplay();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.5f);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case ' ':
        frame = 0;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 0.5f, 1.0f, 2.0f, 0.0f };
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(300, 240);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutIdleFunc(idle);
    glutMainLoop();
    return 0;
}
