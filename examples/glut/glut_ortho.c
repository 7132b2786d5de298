/*
 * glut_ortho.c -- 2D drawing with gluOrtho2D: filled polygons (glBegin /
 * glEnd, glRectf), smooth-shaded triangles and a line of stroke text
 * (glutStrokeCharacter), GLUT_SINGLE | GLUT_RGB.
 *
 * Written for glemu's headless GLUT test.
 */
#include <GL/glut.h>
#include <stdio.h>

static void display(void)
{
    const char *text = "GLUT 3.7";
    const char *p;

    glClear(GL_COLOR_BUFFER_BIT);

    glColor3f(0.2f, 0.3f, 0.7f);
    glRectf(10.0f, 10.0f, 150.0f, 90.0f);

    glBegin(GL_TRIANGLES);
    glColor3f(1.0f, 0.0f, 0.0f);
    glVertex2f(170.0f, 10.0f);
    glColor3f(0.0f, 1.0f, 0.0f);
    glVertex2f(310.0f, 20.0f);
    glColor3f(0.0f, 0.0f, 1.0f);
    glVertex2f(230.0f, 110.0f);
    glEnd();

    glColor3f(0.9f, 0.8f, 0.1f);
    glBegin(GL_QUADS);
    glVertex2f(20.0f, 120.0f);
    glVertex2f(90.0f, 110.0f);
    glVertex2f(120.0f, 180.0f);
    glVertex2f(30.0f, 170.0f);
    glEnd();

    glColor3f(1.0f, 1.0f, 1.0f);
    glPushMatrix();
    glTranslatef(140.0f, 140.0f, 0.0f);
    glScalef(0.2f, 0.2f, 1.0f);
    for (p = text; *p; p++)
        glutStrokeCharacter(GLUT_STROKE_ROMAN, *p);
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, 320.0, 0.0, 200.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(320, 200);
    glutCreateWindow("ortho");
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glShadeModel(GL_SMOOTH);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
