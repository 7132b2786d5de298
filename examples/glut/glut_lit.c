/*
 * glut_lit.c -- a lit sphere in the textbook style: GLUT_SINGLE | GLUT_RGB |
 * GLUT_DEPTH, a reshape callback with gluPerspective and gluLookAt, glFlush
 * at the end of display, Escape quits.
 *
 * Written for glemu's headless GLUT test. Run with the argument "exit", the
 * display callback calls exit(0) right after glFlush (a program that ends
 * itself must still leave its frame).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int exit_in_display = 0;

static void init(void)
{
    GLfloat specular[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat shininess[] = { 40.0f };
    GLfloat diffuse[] = { 0.8f, 0.45f, 0.2f, 1.0f };
    GLfloat light_position[] = { 1.0f, 1.5f, 2.0f, 0.0f };
    GLfloat model_ambient[] = { 0.15f, 0.15f, 0.2f, 1.0f };

    glClearColor(0.1f, 0.1f, 0.15f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(-0.6f, 0.0f, 0.0f);
    glutSolidSphere(1.0, 24, 18);
    glPopMatrix();
    glPushMatrix();
    glTranslatef(1.3f, 0.6f, -1.0f);
    glutSolidSphere(0.5, 12, 8);
    glPopMatrix();
    glFlush();
    if (exit_in_display)
        exit(0);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.0, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    if (key == 27)
        exit(0);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    exit_in_display = argc > 1 && strcmp(argv[1], "exit") == 0;
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(250, 250);
    glutInitWindowPosition(100, 100);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
