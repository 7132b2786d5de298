/*
 * tex_dynamic.c -- a dynamic cube map: each frame the scene is rendered six
 * times from the centre of a mirror sphere, one 90-degree view per cube face,
 * into the corner of the back buffer, and each view is copied into its face
 * with glCopyTexImage2D; then the scene is drawn from the camera with the
 * sphere reflecting it through GL_REFLECTION_MAP texgen.
 *
 * Face orientation (the cube-map table of the GL spec): a face's s axis runs
 * along window x and t = 0 is the bottom row glCopyTexImage2D reads, so each
 * view looks along the face's axis with the "up" vector below:
 *   +X, -X, +Z, -Z: up = -y;   +Y: up = +z;   -Y: up = -z.
 * Reflection vectors come out in eye coordinates; the texture matrix turns
 * them back into world coordinates (the inverse of the camera's rotation),
 * because the faces were rendered along world axes.
 *
 *   o  moves the objects round the sphere by 30 degrees
 *   Esc quits
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/textures.rs).
 */
#include <GL/glut.h>
#include <stdio.h>
#include <stdlib.h>

#define FACE_SIZE 128

static float orbit = 0.0f;
static int win_w = 1, win_h = 1;

static const GLfloat views[6][6] = {
    /* direction, up */
    { 1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f },
    { -1.0f, 0.0f, 0.0f, 0.0f, -1.0f, 0.0f },
    { 0.0f, 1.0f, 0.0f, 0.0f, 0.0f, 1.0f },
    { 0.0f, -1.0f, 0.0f, 0.0f, 0.0f, -1.0f },
    { 0.0f, 0.0f, 1.0f, 0.0f, -1.0f, 0.0f },
    { 0.0f, 0.0f, -1.0f, 0.0f, -1.0f, 0.0f }
};

static void init(void)
{
    GLfloat specular[] = { 0.4f, 0.4f, 0.4f, 1.0f };
    GLfloat shininess[] = { 20.0f };
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT, GL_SHININESS, shininess);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);

    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_CUBE_MAP, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    glTexGeni(GL_S, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_T, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexGeni(GL_R, GL_TEXTURE_GEN_MODE, GL_REFLECTION_MAP);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_REPLACE);
}

/* The surroundings of the mirror, in world coordinates; the modelview holds
 * the view. The light is given here so it stays fixed in the world. */
static void draw_scene(void)
{
    GLfloat light_position[] = { 2.0f, 4.0f, 3.0f, 0.0f };
    int i, j;

    glLightfv(GL_LIGHT0, GL_POSITION, light_position);
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);

    /* A checkered floor below the sphere. */
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    for (i = -5; i < 5; i++) {
        for (j = -5; j < 5; j++) {
            if ((i + j) & 1)
                glColor3f(0.85f, 0.85f, 0.8f);
            else
                glColor3f(0.3f, 0.35f, 0.45f);
            glVertex3f((GLfloat)i, -1.3f, (GLfloat)j);
            glVertex3f((GLfloat)i, -1.3f, (GLfloat)(j + 1));
            glVertex3f((GLfloat)(i + 1), -1.3f, (GLfloat)(j + 1));
            glVertex3f((GLfloat)(i + 1), -1.3f, (GLfloat)j);
        }
    }
    glEnd();

    glPushMatrix();
    glRotatef(orbit, 0.0f, 1.0f, 0.0f);

    glColor3f(0.9f, 0.2f, 0.15f);
    glPushMatrix();
    glTranslatef(2.1f, -0.7f, -1.9f);
    glRotatef(30.0f, 0.0f, 1.0f, 0.0f);
    glutSolidCube(1.2);
    glPopMatrix();

    glColor3f(0.2f, 0.8f, 0.25f);
    glPushMatrix();
    glTranslatef(-2.1f, -0.5f, -1.8f);
    glutSolidSphere(0.8, 24, 16);
    glPopMatrix();

    glColor3f(0.25f, 0.35f, 0.95f);
    glPushMatrix();
    glTranslatef(-2.0f, -0.6f, 2.0f);
    glRotatef(40.0f, 0.0f, 1.0f, 0.0f);
    glutSolidTorus(0.2, 0.5, 16, 32);
    glPopMatrix();

    glColor3f(0.95f, 0.8f, 0.2f);
    glPushMatrix();
    glTranslatef(2.0f, -1.3f, 2.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    glutSolidCone(0.5, 1.3, 20, 4);
    glPopMatrix();

    glPopMatrix();
    glDisable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
}

static void make_cube_map(void)
{
    int f;
    glViewport(0, 0, FACE_SIZE, FACE_SIZE);
    glMatrixMode(GL_PROJECTION);
    glPushMatrix();
    glLoadIdentity();
    gluPerspective(90.0, 1.0, 0.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    for (f = 0; f < 6; f++) {
        glClearColor(0.45f, 0.55f, 0.75f, 0.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
        glLoadIdentity();
        gluLookAt(0.0, 0.0, 0.0, views[f][0], views[f][1], views[f][2],
                  views[f][3], views[f][4], views[f][5]);
        draw_scene();
        glCopyTexImage2D(GL_TEXTURE_CUBE_MAP_POSITIVE_X + f, 0, GL_RGB, 0, 0,
                         FACE_SIZE, FACE_SIZE, 0);
    }
    glMatrixMode(GL_PROJECTION);
    glPopMatrix();
    glMatrixMode(GL_MODELVIEW);
    glViewport(0, 0, (GLsizei)win_w, (GLsizei)win_h);
}

static void display(void)
{
    GLfloat m[16], inv[16];
    int i, j;

    make_cube_map();

    glLoadIdentity();
    gluLookAt(0.013, 2.2, 7.0, 0.0, -0.4, 0.0, 0.0, 1.0, 0.0);

    glClearColor(0.1f, 0.1f, 0.12f, 0.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    draw_scene();

    /* The camera's rotation, inverted (transposed) for the texture matrix. */
    glGetFloatv(GL_MODELVIEW_MATRIX, m);
    for (i = 0; i < 4; i++)
        for (j = 0; j < 4; j++)
            inv[i * 4 + j] = (i < 3 && j < 3) ? m[j * 4 + i] : (i == j ? 1.0f : 0.0f);
    glMatrixMode(GL_TEXTURE);
    glLoadMatrixf(inv);
    glMatrixMode(GL_MODELVIEW);

    glEnable(GL_TEXTURE_GEN_S);
    glEnable(GL_TEXTURE_GEN_T);
    glEnable(GL_TEXTURE_GEN_R);
    glEnable(GL_TEXTURE_CUBE_MAP);
    glutSolidSphere(1.0, 48, 32);
    glDisable(GL_TEXTURE_CUBE_MAP);
    glDisable(GL_TEXTURE_GEN_S);
    glDisable(GL_TEXTURE_GEN_T);
    glDisable(GL_TEXTURE_GEN_R);
    glMatrixMode(GL_TEXTURE);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    glutSwapBuffers();
    fprintf(stderr, "tex_dynamic: objects at %.0f degrees\n", orbit);
}

static void reshape(int w, int h)
{
    win_w = w;
    win_h = h > 0 ? h : 1;
    glViewport(0, 0, (GLsizei)win_w, (GLsizei)win_h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(45.0, (GLdouble)win_w / (GLdouble)win_h, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
}

static void keyboard(unsigned char key, int x, int y)
{
    (void)x;
    (void)y;
    switch (key) {
    case 'o':
        orbit += 30.0f;
        glutPostRedisplay();
        break;
    case 27:
        exit(0);
    }
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH);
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
