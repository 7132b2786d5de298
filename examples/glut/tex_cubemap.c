/*
 * tex_cubemap.c -- cube-map texgen in the classic style: a teapot and a torus
 * whose texture coordinates are generated from their normals, looked up in a
 * cube map made by the program (each face a 4 x 4 checker of its own colour
 * and white, so which face a lookup lands on shows at a glance).
 *
 *   n  GL_NORMAL_MAP: (s, t, r) = the eye-space normal; the checker sticks
 *      to the view, not to the objects
 *   r  GL_REFLECTION_MAP: (s, t, r) = the eye-space reflection vector; the
 *      objects look like mirrors in a checkered room
 *   Esc quits
 *
 * The faces use CLAMP_TO_EDGE: with the default REPEAT, LINEAR filtering at a
 * face edge would blend in the face's opposite edge (the letter of the spec;
 * some implementations always clamp cube maps instead).
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/textures.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define FACE_SIZE 32

static GLenum mode = GL_REFLECTION_MAP;
static GLubyte face[FACE_SIZE][FACE_SIZE][3];

/* One colour per face, in GL's order +X, -X, +Y, -Y, +Z, -Z. */
static const GLubyte face_colour[6][3] = {
    { 220, 40, 40 }, { 40, 200, 60 }, { 50, 80, 230 },
    { 230, 210, 40 }, { 200, 60, 210 }, { 40, 200, 210 }
};

static void make_face(int f)
{
    int i, j, k;
    for (i = 0; i < FACE_SIZE; i++) {
        for (j = 0; j < FACE_SIZE; j++) {
            int white = ((i / (FACE_SIZE / 4)) + (j / (FACE_SIZE / 4))) % 2;
            for (k = 0; k < 3; k++)
                face[i][j][k] = white ? 235 : face_colour[f][k];
        }
    }
}

static void init(void)
{
    int f;
    glClearColor(0.15f, 0.15f, 0.2f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (f = 0; f < 6; f++) {
        make_face(f);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, FACE_SIZE, FACE_SIZE,
                     0, GL_RGB, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
}

static void display(void)
{
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, mode);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, mode);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glTranslatef(-0.62f, 0.33f, 0.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.8);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.03f, -0.71f, 0.4f);
    glRotatef(60.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(20.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTorus(0.25, 0.6, 24, 40);
    glPopMatrix();

    glFlush();
    fprintf(stderr, "tex_cubemap: %s\n",
            mode == GL_NORMAL_MAP ? "normal map" : "reflection map");
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.013, 0.4, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'n':
        mode = GL_NORMAL_MAP;
        glutPostRedisplay();
        break;
    case 'r':
        mode = GL_REFLECTION_MAP;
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
    glutInitWindowSize(320, 280);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
