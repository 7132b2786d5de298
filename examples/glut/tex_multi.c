/*
 * tex_multi.c -- multitexture: an environment map laid over a base texture.
 * Texture unit 0 holds a checker, MODULATEd by the lighting, with the
 * objects' own texture coordinates (the teapot's, the quadric sphere's).
 * Unit 1 holds a cube map of a sky-and-ground environment addressed by
 * GL_REFLECTION_MAP texgen, and combines it with unit 0's result through
 * GL_COMBINE:
 *
 *   i  INTERPOLATE: previous * (1 - a) + environment * a, a = the alpha of
 *      unit 1's constant colour (0.35): a glossy coat over the checker
 *   a  ADD_SIGNED: previous + environment - 0.5, saturating: the bright sky
 *      lightens the checker, the dark ground darkens it
 *   b  the base texture alone (unit 1 disabled)
 *   Esc quits
 *
 * The cube map is computed by the program: face f's texel (s, t) shows the
 * environment in the direction the cube-map table of the GL spec assigns to
 * it. The faces use CLAMP_TO_EDGE (with REPEAT, LINEAR filtering at a face
 * edge would blend in the face's opposite edge).
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/textures.rs).
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define CHECK_SIZE 64
#define FACE_SIZE 64
#define PI 3.14159265358979323846

static GLubyte checker[CHECK_SIZE][CHECK_SIZE][3];
static GLubyte face[FACE_SIZE][FACE_SIZE][3];
static GLuint textures[2];
static GLUquadricObj *quadric;
static char mode = 'i';

static void make_checker(void)
{
    int i, j;
    for (i = 0; i < CHECK_SIZE; i++) {
        for (j = 0; j < CHECK_SIZE; j++) {
            int light = ((i / 8) + (j / 8)) & 1;
            checker[i][j][0] = light ? 230 : 150;
            checker[i][j][1] = light ? 200 : 40;
            checker[i][j][2] = light ? 160 : 30;
        }
    }
}

/* The environment in direction (x, y, z) (not necessarily unit length),
 * into 0..255. */
static void environment(double x, double y, double z, GLubyte rgb[3])
{
    double len = sqrt(x * x + y * y + z * z), c[3];
    int k;
    x /= len;
    y /= len;
    z /= len;
    if (y >= 0.0) {
        c[0] = 0.5 - 0.4 * y;
        c[1] = 0.65 - 0.3 * y;
        c[2] = 1.0 - 0.1 * y;
    } else {
        c[0] = 0.35 + 0.2 * y;
        c[1] = 0.45 + 0.25 * y;
        c[2] = 0.2 + 0.1 * y;
    }
    /* Bright bands round the horizon, a white light overhead to one side. */
    if (fabs(y) < 0.12 && fmod(atan2(z, x) + 4.0 * PI, PI / 4.0) < PI / 8.0) {
        c[0] = c[1] = c[2] = 0.95;
    }
    if (x * 0.3 + y * 0.9 + z * 0.316 > 0.96)
        c[0] = c[1] = c[2] = 1.0;
    for (k = 0; k < 3; k++) {
        double v = c[k];
        rgb[k] = (GLubyte)((v < 0.0 ? 0.0 : v > 1.0 ? 1.0 : v) * 255.0 + 0.5);
    }
}

static void make_face(int f)
{
    int i, j;
    for (i = 0; i < FACE_SIZE; i++) {
        for (j = 0; j < FACE_SIZE; j++) {
            double sc = 2.0 * (j + 0.5) / FACE_SIZE - 1.0;
            double tc = 2.0 * (i + 0.5) / FACE_SIZE - 1.0;
            double d[3];
            switch (f) {
            case 0: d[0] = 1.0; d[1] = -tc; d[2] = -sc; break;
            case 1: d[0] = -1.0; d[1] = -tc; d[2] = sc; break;
            case 2: d[0] = sc; d[1] = 1.0; d[2] = tc; break;
            case 3: d[0] = sc; d[1] = -1.0; d[2] = -tc; break;
            case 4: d[0] = sc; d[1] = -tc; d[2] = 1.0; break;
            default: d[0] = -sc; d[1] = -tc; d[2] = -1.0; break;
            }
            environment(d[0], d[1], d[2], face[i][j]);
        }
    }
}

static void init(void)
{
    GLfloat specular[] = { 0.5f, 0.5f, 0.5f, 1.0f };
    GLfloat shininess[] = { 40.0f };
    GLfloat light_position[] = { 1.0f, 1.5f, 2.0f, 0.0f };
    GLfloat coat[] = { 1.0f, 1.0f, 1.0f, 0.35f };
    GLfloat ambient[] = { 0.35f, 0.35f, 0.35f, 1.0f };
    int f;

    glClearColor(0.12f, 0.12f, 0.16f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glGenTextures(2, textures);

    /* Unit 0: the base checker, lit. */
    glActiveTexture(GL_TEXTURE0);
    make_checker();
    glBindTexture(GL_TEXTURE_2D, textures[0]);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, CHECK_SIZE, CHECK_SIZE, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, checker);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glEnable(GL_TEXTURE_2D);

    /* Unit 1: the environment, by reflection vectors. */
    glActiveTexture(GL_TEXTURE1);
    glBindTexture(GL_TEXTURE_CUBE_MAP, textures[1]);
    for (f = 0; f < 6; f++) {
        make_face(f);
        glTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, FACE_SIZE, FACE_SIZE,
                     0, GL_RGB, GL_UNSIGNED_BYTE, face);
    }
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glTexEnvfv(GL_TEXTURE_ENV, GL_TEXTURE_ENV_COLOR, coat);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_COMBINE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND1_RGB, GL_SRC_COLOR);
    glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_ALPHA, GL_REPLACE);
    glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_ALPHA, GL_PREVIOUS);
    glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND0_ALPHA, GL_SRC_ALPHA);
    glActiveTexture(GL_TEXTURE0);

    quadric = gluNewQuadric();
    gluQuadricNormals(quadric, GLU_SMOOTH);
    gluQuadricTexture(quadric, GL_TRUE);
}

/* Unit 1's combiner for the current mode. */
static void set_combiner(void)
{
    glActiveTexture(GL_TEXTURE1);
    if (mode == 'b') {
        glDisable(GL_TEXTURE_CUBE_MAP);
    } else {
        glEnable(GL_TEXTURE_CUBE_MAP);
        if (mode == 'i') {
            /* previous * (1 - a) + texture * a, a = the constant's alpha */
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_INTERPOLATE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_TEXTURE);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_PREVIOUS);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE2_RGB, GL_CONSTANT);
            glTexEnvi(GL_TEXTURE_ENV, GL_OPERAND2_RGB, GL_SRC_ALPHA);
        } else {
            /* previous + texture - 0.5, clamped to [0, 1] */
            glTexEnvi(GL_TEXTURE_ENV, GL_COMBINE_RGB, GL_ADD_SIGNED);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE0_RGB, GL_PREVIOUS);
            glTexEnvi(GL_TEXTURE_ENV, GL_SOURCE1_RGB, GL_TEXTURE);
        }
    }
    glActiveTexture(GL_TEXTURE0);
}

static void display(void)
{
    set_combiner();
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glTranslatef(-0.71f, 0.23f, 0.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTeapot(0.85);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.31f, -0.57f, 0.5f);
    glRotatef(-70.0f, 1.0f, 0.0f, 0.0f);
    gluSphere(quadric, 0.75, 32, 24);
    glPopMatrix();

    glFlush();
    fprintf(stderr, "tex_multi: %s\n",
            mode == 'i' ? "interpolate" : mode == 'a' ? "add signed" : "base only");
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(40.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.0, 0.6, 6.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'i':
    case 'a':
    case 'b':
        mode = (char)key;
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
    glutInitWindowSize(320, 260);
    glutCreateWindow(argv[0]);
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutReshapeFunc(reshape);
    glutDisplayFunc(display);
    glutKeyboardFunc(keyboard);
    glutMainLoop();
    return 0;
}
