/*
 * motion_blur.c -- motion blur with the accumulation buffer: the shutter is
 * open for one frame time, the scene is drawn at k instants spread over it
 * (objects moved per pass), and glAccum(GL_ACCUM, 1/k) averages the k
 * pictures; glAccum(GL_RETURN, 1) writes the blur.
 *
 *   motion_blur [k]            k 1..64, else $BLUR_PASSES, else 12
 *
 * A teapot slides to the right, a torus tumbles and a sphere
 * falls; a still cube shows what stays sharp. Keys: space advances time by a
 * frame, Esc quits.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

static int passes = 12;
static int frame = 0;

static void material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat diffuse[4];
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
}

/* The scene at time t (in frames). */
static void scene(GLfloat t)
{
    glPushMatrix();
    glTranslatef(-1.63f + 0.55f * t, 0.83f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    material(0.9f, 0.6f, 0.2f);
    glutSolidTeapot(0.55);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(-0.87f, -0.93f, 0.0f);
    glRotatef(-60.0f + 35.0f * t, 1.0f, 0.2f, 0.0f);
    material(0.3f, 0.8f, 0.4f);
    glutSolidTorus(0.2, 0.6, 12, 10);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.13f, 1.21f - 0.4f * t * t, 0.0f);
    material(0.3f, 0.4f, 0.9f);
    glutSolidSphere(0.4, 20, 14);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.93f, -1.07f, 0.0f);
    glRotatef(30.0f, 1.0f, 1.0f, 0.0f);
    material(0.8f, 0.25f, 0.3f);
    glutSolidCube(0.8);
    glPopMatrix();
}

static void display(void)
{
    int i;
    glClear(GL_ACCUM_BUFFER_BIT);
    for (i = 0; i < passes; i++) {
        /* Instants at the middle of k equal slices of the shutter time. */
        GLfloat t = (GLfloat)frame + ((GLfloat)i + 0.5f) / (GLfloat)passes;
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        scene(t);
        glAccum(GL_ACCUM, 1.0f / passes);
    }
    glAccum(GL_RETURN, 1.0f);
    glFlush();
    fprintf(stderr, "motion_blur: frame %d, %d passes\n", frame, passes);
}

static void reshape(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.0, 6.5, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case ' ':
        frame++;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    GLfloat light_position[] = { 1.0f, 2.0f, 3.0f, 0.0f };
    const char *s;
    glutInit(&argc, argv);
    s = argc > 1 ? argv[1] : getenv("BLUR_PASSES");
    if (s && atoi(s) >= 1 && atoi(s) <= 64)
        passes = atoi(s);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_ACCUM | GLUT_DEPTH);
    glutInitWindowSize(300, 300);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.05f, 0.05f, 0.11f, 0.0f);
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
