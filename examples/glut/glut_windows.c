/*
 * glut_windows.c -- several windows with their own callbacks and display
 * modes, glutSetWindow / glutGetWindow, glutDestroyWindow, an idle callback
 * that resizes the first window (glutReshapeWindow), redisplays the second
 * and then leaves the main loop
 * (freeglut's glutLeaveMainLoop with GLUT_ACTION_GLUTMAINLOOP_RETURNS, so
 * glutMainLoop returns), visibility callbacks and menus (accepted).
 *
 * Written for glemu's headless GLUT test; it reports on stderr.
 */
#include <GL/glut.h>
#include <stdio.h>

static int win1, win2, idle_calls;

static void display1(void)
{
    fprintf(stderr, "display1 in window %d\n", glutGetWindow());
    glClearColor(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
}

static void display2(void)
{
    fprintf(stderr, "display2 in window %d\n", glutGetWindow());
    glClearColor(0.0f, idle_calls >= 3 ? 0.5f : 1.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glutSwapBuffers();
}

static void visibility(int state)
{
    fprintf(stderr, "visibility %d of window %d\n", state, glutGetWindow());
}

static void reshape1(int w, int h)
{
    fprintf(stderr, "reshape1 %d %d\n", w, h);
    glViewport(0, 0, w, h);
}

static void idle(void)
{
    idle_calls++;
    if (idle_calls == 2) {
        glutSetWindow(win1);
        glutReshapeWindow(80, 60);
    }
    if (idle_calls == 3) {
        glutSetWindow(win2);
        glutPostRedisplay();
    }
    if (idle_calls == 5)
        glutLeaveMainLoop();
}

static void menu(int value)
{
    (void)value;
}

int main(int argc, char **argv)
{
    int win3;
    glutInit(&argc, argv);
    glutSetOption(GLUT_ACTION_ON_WINDOW_CLOSE, GLUT_ACTION_GLUTMAINLOOP_RETURNS);

    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB);
    glutInitWindowSize(64, 48);
    win1 = glutCreateWindow("one");
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glutDisplayFunc(display1);
    glutReshapeFunc(reshape1);
    glutVisibilityFunc(visibility);
    glutCreateMenu(menu);
    glutAddMenuEntry("first", 1);
    glutAddMenuEntry("second", 2);
    glutAttachMenu(GLUT_RIGHT_BUTTON);
    fprintf(stderr, "menu items %d\n", glutGet(GLUT_MENU_NUM_ITEMS));

    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB);
    glutInitWindowSize(32, 32);
    win2 = glutCreateWindow("two");
    glutDisplayFunc(display2);
    glutVisibilityFunc(visibility);

    win3 = glutCreateWindow("three");
    glutDisplayFunc(display1);
    glutDestroyWindow(win3);
    fprintf(stderr, "windows %d %d %d, current after destroy %d\n", win1, win2, win3, glutGetWindow());
    glutSetWindow(win1);
    fprintf(stderr, "current %d, size %d x %d, double %d\n", glutGetWindow(),
            glutGet(GLUT_WINDOW_WIDTH), glutGet(GLUT_WINDOW_HEIGHT), glutGet(GLUT_WINDOW_DOUBLEBUFFER));

    glutIdleFunc(idle);
    glutMainLoop();
    fprintf(stderr, "main loop returned after %d idle calls\n", idle_calls);
    return 0;
}
