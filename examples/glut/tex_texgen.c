/*
 * tex_texgen.c -- linear texture-coordinate generation in the classic style:
 * a lit teapot striped by a 1D texture whose coordinate s is a plane
 * equation evaluated at each vertex.
 *
 *   o  GL_OBJECT_LINEAR: s = plane . (object coordinates); the stripes are
 *      painted on the teapot and turn with it
 *   e  GL_EYE_LINEAR: s = plane . (eye coordinates); the plane is fixed to
 *      the viewer and the teapot moves through the stripes
 *   p  switches between the two planes: s = 1.5 x (stripes across x) and a
 *      slanted plane s = 1.0 x + 0.8 y + 0.6 z
 *   Esc quits
 *
 * The eye plane is given while the modelview is the identity, so it is
 * defined in eye coordinates as written (GL transforms an EYE_PLANE by the
 * inverse of the modelview current when glTexGen is called).
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/textures.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define STRIPE_WIDTH 32

static GLubyte stripe[STRIPE_WIDTH][3];
static GLenum mode = GL_OBJECT_LINEAR;
static int slanted = 0;
static const GLfloat plane_x[] = { 1.5f, 0.0f, 0.0f, 0.0f };
static const GLfloat plane_slanted[] = { 1.0f, 0.8f, 0.6f, 0.1f };

static void make_stripes(void)
{
    int j;
    for (j = 0; j < STRIPE_WIDTH; j++) {
        if (j < 6) {
            stripe[j][0] = 40; stripe[j][1] = 60; stripe[j][2] = 200;
        } else if (j >= 16 && j < 20) {
            stripe[j][0] = 240; stripe[j][1] = 130; stripe[j][2] = 30;
        } else {
            stripe[j][0] = 245; stripe[j][1] = 235; stripe[j][2] = 200;
        }
    }
}

static void init(void)
{
    GLfloat diffuse[] = { 0.9f, 0.9f, 0.9f, 1.0f };
    GLfloat specular[] = { 0.5f, 0.5f, 0.5f, 1.0f };
    GLfloat shininess[] = { 30.0f };
    GLfloat light_position[] = { 1.0f, 1.5f, 2.0f, 0.0f };
    GLfloat ambient[] = { 0.35f, 0.35f, 0.35f, 1.0f };

    glClearColor(0.1f, 0.12f, 0.15f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    make_stripes();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_REPEAT);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage1D(GL_TEXTURE_1D, 0, GL_RGB, STRIPE_WIDTH, 0, GL_RGB, GL_UNSIGNED_BYTE,
                 stripe);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_1D);
    glEnable(GL_TEXTURE_GEN_S);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
}

static void set_texgen(void)
{
    const GLfloat *plane = slanted ? plane_slanted : plane_x;
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    if (mode == GL_OBJECT_LINEAR) {
        glTexGenfv(GL_S, GL_OBJECT_PLANE, plane);
    } else {
        glMatrixMode(GL_MODELVIEW);
        glPushMatrix();
        glLoadIdentity();
        glTexGenfv(GL_S, GL_EYE_PLANE, plane);
        glPopMatrix();
    }
}

static void display(void)
{
    set_texgen();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glTranslatef(0.011f, -0.17f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(10.0f, 0.0f, 0.0f, 1.0f);
    glutSolidTeapot(1.4);
    glPopMatrix();
    glFlush();
    fprintf(stderr, "tex_texgen: %s, %s plane\n",
            mode == GL_OBJECT_LINEAR ? "object linear" : "eye linear",
            slanted ? "slanted" : "x");
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 1.2, 7.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'o':
        mode = GL_OBJECT_LINEAR;
        glutPostRedisplay();
        break;
    case 'e':
        mode = GL_EYE_LINEAR;
        glutPostRedisplay();
        break;
    case 'p':
        slanted = !slanted;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(300, 260);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
