/*
 * glut_keys.c -- interaction in the textbook style: GLUT_DOUBLE | GLUT_RGB |
 * GLUT_DEPTH, a teapot turned by the keyboard ('r' / 'R' about x), the arrow
 * keys (about y), the mouse (left button: next colour) and a timer (the
 * light moves), glutSwapBuffers at the end of display. No window size is set,
 * so -geometry (or GLUT's default 300x300) decides it.
 *
 * Written for glemu's headless GLUT test; on stderr it reports what glutGet
 * says about the window and every event it receives.
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static GLfloat spin_x = 0.0f, spin_y = 0.0f, light_angle = 0.0f;
static int colour = 0;

static void display(void)
{
    static const GLfloat colours[3][4] = {
        { 0.8f, 0.3f, 0.2f, 1.0f }, { 0.2f, 0.7f, 0.3f, 1.0f }, { 0.3f, 0.4f, 0.9f, 1.0f }
    };
    GLfloat light[4];
    light[0] = 3.0f;
    light[1] = 2.0f + light_angle / 45.0f;
    light[2] = 3.0f;
    light[3] = 0.0f;

    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, colours[colour % 3]);
    glPushMatrix();
    glRotatef(spin_x, 1.0f, 0.0f, 0.0f);
    glRotatef(spin_y, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(1.0);
    glPopMatrix();
    glutSwapBuffers();
}

static void reshape(int w, int h)
{
    fprintf(stderr, "reshape %d %d\n", w, h);
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 2.0, 5.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    fprintf(stderr, "key %d at %d %d modifiers %d\n", key, x, y, glutGetModifiers());
    switch (key) {
    case 'r':
        spin_x += 30.0f;
        glutPostRedisplay();
        break;
    case 'R':
        spin_x -= 30.0f;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    default:
        break;
    }
}

static void special(int key, int x, int y)
{
    fprintf(stderr, "special %d at %d %d modifiers %d\n", key, x, y, glutGetModifiers());
    if (key == GLUT_KEY_LEFT)
        spin_y -= 40.0f;
    else if (key == GLUT_KEY_RIGHT)
        spin_y += 40.0f;
    glutPostRedisplay();
}

static void mouse(int button, int state, int x, int y)
{
    fprintf(stderr, "mouse %d %d at %d %d\n", button, state, x, y);
    if (button == GLUT_LEFT_BUTTON && state == GLUT_DOWN) {
        colour++;
        glutPostRedisplay();
    }
}

static void timer(int value)
{
    fprintf(stderr, "timer %d at %d ms\n", value, glutGet(GLUT_ELAPSED_TIME));
    light_angle += 45.0f;
    glutPostRedisplay();
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
    glutCreateWindow("keys");
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    fprintf(stderr, "window %d x %d, double %d, rgba %d, depth %d, args left %d\n",
            glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT),
            glutGet(GLUT_WINDOW_DOUBLEBUFFER), glutGet(GLUT_WINDOW_RGBA),
            glutGet(GLUT_WINDOW_DEPTH_SIZE), argc);
    fprintf(stderr, "extension GL_ARB_multitexture %d, bogus %d\n",
            glutExtensionSupported("GL_ARB_multitexture"),
            glutExtensionSupported("GL_bogus_nothing"));
    glClearColor(0.05f, 0.05f, 0.05f, 1.0f);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutKeyboardFunc(keyboard);
    glutSpecialFunc(special);
    glutMouseFunc(mouse);
    glutTimerFunc(1000, timer, 7);
    glutMainLoop();
    return 0;
}
