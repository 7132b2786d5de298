/*
 * shadows.c -- projected planar shadows: the scene is flattened onto each of
 * two planes (a tilted floor and a wall, both general planes n.p + D = 0) by
 * the shadow matrix of a point light, and blended in black through the
 * stencil buffer so every shadowed pixel darkens exactly once. The matrix and
 * the stencil scheme are explained in shadow_scene.h.
 *
 *   shadows
 *
 * Keys: l / L move the light left / right, Esc quits.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include "shadow_scene.h"

static GLfloat light[4] = { 1.61f, 1.53f, 3.47f, 1.0f };

static void display(void)
{
    draw_shadowed_scene(light);
    glFlush();
    fprintf(stderr, "shadows: light at %.2f %.2f %.2f\n", light[0], light[1], light[2]);
}

static void reshape(int w, int h)
{
    shadow_camera(w, h);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'l':
        light[0] -= 0.5f;
        glutPostRedisplay();
        break;
    case 'L':
        light[0] += 0.5f;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    GLint stencil_bits;
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 280);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glGetIntegerv(GL_STENCIL_BITS, &stencil_bits);
    fprintf(stderr, "stencil bits %d\n", (int)stencil_bits);
    shadow_init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
