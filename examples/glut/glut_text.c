/*
 * glut_text.c -- bitmap text: glRasterPos2i and glutBitmapCharacter /
 * glutBitmapString with GLUT_BITMAP_8_BY_13 and GLUT_BITMAP_9_BY_15 over a
 * gluOrtho2D projection, GLUT_SINGLE | GLUT_RGB. Prints the font metrics GLUT
 * reports on stderr.
 *
 * Written for glemu's headless GLUT test. Bitmap characters are drawn with
 * glBitmap, so they appear only where the GL implements glBitmap.
 */
#include <GL/glut.h>
#if defined(FREEGLUT) && !defined(GLUT_GLEMU)
#include <GL/freeglut_ext.h> /* glutBitmapString, glutBitmapHeight, built against freeglut */
#endif
#include <stdio.h>

static void display(void)
{
    const char *p;
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1.0f, 1.0f, 0.4f);
    glRasterPos2i(10, 60);
    for (p = "Hello, GLUT!"; *p; p++)
        glutBitmapCharacter(GLUT_BITMAP_8_BY_13, *p);
    glRasterPos2i(10, 30);
    glutBitmapString(GLUT_BITMAP_9_BY_15, (const unsigned char *)"0123456789 gjpqy");
    glFlush();
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluOrtho2D(0.0, (GLdouble)w, 0.0, (GLdouble)h);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(200, 100);
    glutCreateWindow("text");
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    fprintf(stderr, "8x13 width %d height %d length %d; stroke width %d\n",
            glutBitmapWidth(GLUT_BITMAP_8_BY_13, 'W'), glutBitmapHeight(GLUT_BITMAP_8_BY_13),
            glutBitmapLength(GLUT_BITMAP_8_BY_13, (const unsigned char *)"Hello"),
            glutStrokeWidth(GLUT_STROKE_MONO_ROMAN, 'W'));
    glClearColor(0.0f, 0.0f, 0.2f, 0.0f);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
