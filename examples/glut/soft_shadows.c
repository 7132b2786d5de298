/*
 * soft_shadows.c -- soft shadows from an area light: the point light of
 * shadows.c is moved over a square panel, one pass per sample of a jitter
 * pattern, each pass a complete picture with its own projected, stenciled
 * shadows (shadow_scene.h), averaged with glAccum(GL_ACCUM, 1/n) and written
 * with glAccum(GL_RETURN, 1). Where every sample of the panel is hidden the
 * shadow is full (the umbra); where only some are, partial (the penumbra).
 *
 *   soft_shadows [passes]      passes 1..66, else $SOFT_PASSES, else 16
 *
 * Keys: + / - widen / narrow the light panel, Esc quits.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include "jitter.h"
#include "shadow_scene.h"

static const GLfloat centre[3] = { 1.61f, 1.53f, 3.47f };
static GLfloat panel = 0.6f; /* side of the square light, world units */
static int passes = 16;

static void display(void)
{
    jitter_point samples[JITTER_MAX];
    int i;
    jitter_generate(JITTER_AUTO, passes, samples);
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        /* The panel faces the scene: it spans x and y at the centre's depth. */
        GLfloat light[4];
        light[0] = centre[0] + panel * samples[i].x;
        light[1] = centre[1] + panel * samples[i].y;
        light[2] = centre[2];
        light[3] = 1.0f;
        draw_shadowed_scene(light);
        glAccum(GL_ACCUM, 1.0f / passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
    fprintf(stderr, "soft_shadows: %d passes, panel %.2f\n", passes, panel);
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
    case '+':
        panel *= 1.5f;
        glutPostRedisplay();
        break;
    case '-':
        panel /= 1.5f;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    const char *s;
    glutInit(&argc, argv);
    s = argc > 1 ? argv[1] : getenv("SOFT_PASSES");
    if (s && atoi(s) >= 1 && atoi(s) <= JITTER_MAX)
        passes = atoi(s);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH | GLUT_STENCIL);
    glutInitWindowSize(320, 280);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    shadow_init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
