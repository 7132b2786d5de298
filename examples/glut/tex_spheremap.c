/*
 * tex_spheremap.c -- sphere mapping in the classic style: a lit sphere and a
 * lit torus reflecting an environment through GL_SPHERE_MAP texgen, the
 * texture MODULATEd by the lighting.
 *
 * The sphere map is computed by the program. A sphere map is the picture of
 * a mirrored ball seen from far along -z: texel (s, t) shows the ball's
 * point with normal n = (2s - 1, 2t - 1, sqrt(1 - x^2 - y^2)), which
 * reflects the view direction (0, 0, -1) into r = (2 nz nx, 2 nz ny,
 * 2 nz^2 - 1); the texel takes the colour of the environment in direction r.
 * The environment is a sky (a gradient, with a warm sun) above a checkered
 * ground. Texels outside the ball's disc repeat its rim.
 *
 *   l  toggles lighting (off: MODULATE by white, the bare sphere map)
 *   Esc quits
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/textures.rs).
 */
#include <GL/glut.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#define MAP_SIZE 128

static GLubyte sphere_map[MAP_SIZE][MAP_SIZE][3];
static int lit = 1;

/* The colour of the environment in direction (x, y, z), components 0..1. */
static void environment(double x, double y, double z, double rgb[3])
{
    double sun = 0.0, d;
    if (y > 0.0) {
        rgb[0] = 0.55 - 0.4 * y;
        rgb[1] = 0.7 - 0.35 * y;
        rgb[2] = 0.95;
    } else {
        /* The ground plane y = -1, in checks of one unit. */
        double gx = x / -y, gz = z / -y;
        double fade = -y < 0.05 ? -y / 0.05 : 1.0;
        int check = ((int)floor(gx) + (int)floor(gz)) & 1;
        double c = check ? 0.75 : 0.25;
        rgb[0] = 0.5 + (0.9 * c - 0.5) * fade;
        rgb[1] = 0.5 + (0.7 * c - 0.5) * fade;
        rgb[2] = 0.5 + (0.4 * c - 0.5) * fade;
    }
    /* A sun up and to the right of the viewer. */
    d = (x * 0.48 + y * 0.64 + z * 0.6);
    if (d > 0.93)
        sun = (d - 0.93) / 0.07;
    rgb[0] += sun;
    rgb[1] += 0.8 * sun;
    rgb[2] += 0.3 * sun;
}

static void make_sphere_map(void)
{
    int i, j, k;
    for (i = 0; i < MAP_SIZE; i++) {
        for (j = 0; j < MAP_SIZE; j++) {
            double nx = 2.0 * (j + 0.5) / MAP_SIZE - 1.0;
            double ny = 2.0 * (i + 0.5) / MAP_SIZE - 1.0;
            double rr = nx * nx + ny * ny, nz, rgb[3];
            if (rr > 0.998) {
                double s = sqrt(0.998 / rr);
                nx *= s;
                ny *= s;
                rr = 0.998;
            }
            nz = sqrt(1.0 - rr);
            environment(2.0 * nz * nx, 2.0 * nz * ny, 2.0 * nz * nz - 1.0, rgb);
            for (k = 0; k < 3; k++) {
                double c = rgb[k] < 0.0 ? 0.0 : rgb[k] > 1.0 ? 1.0 : rgb[k];
                sphere_map[i][j][k] = (GLubyte)(c * 255.0 + 0.5);
            }
        }
    }
}

static void init(void)
{
    GLfloat diffuse[] = { 1.0f, 1.0f, 1.0f, 1.0f };
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    GLfloat shininess[] = { 50.0f };
    GLfloat light_position[] = { -1.0f, 1.0f, 1.5f, 0.0f };
    GLfloat ambient[] = { 0.3f, 0.3f, 0.3f, 1.0f };

    glClearColor(0.2f, 0.2f, 0.25f, 0.0f);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    make_sphere_map();
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGB, MAP_SIZE, MAP_SIZE, 0, GL_RGB,
                 GL_UNSIGNED_BYTE, sphere_map);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_SPHERE_MAP);
    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_2D);

    glMaterialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
}

static void display(void)
{
    if (lit)
        glEnable(GL_LIGHTING);
    else
        glDisable(GL_LIGHTING);
    glColor3f(1.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glPushMatrix();
    glTranslatef(-0.73f, 0.21f, 0.0f);
    glutSolidSphere(1.1, 40, 30);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(1.33f, -0.52f, 0.6f);
    glRotatef(-55.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTorus(0.22, 0.6, 24, 48);
    glPopMatrix();

    glFlush();
    fprintf(stderr, "tex_spheremap: lighting %s\n", lit ? "on" : "off");
}

static void reshape(int w, int h)
{
    glViewport(0, 0, (GLsizei)w, (GLsizei)h);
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
    case 'l':
        lit = !lit;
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
