/*
 * osm_lit.c -- a lit, smooth-shaded scene drawn with glBegin/glEnd into an
 * off-screen OSMesa buffer.
 *
 * A sphere tessellated into quad strips, a torus, and a cube with one normal
 * per face, each with its own material, lit by one positional light under a
 * perspective projection (glFrustum) with depth testing. After glFinish the
 * application's own colour buffer holds the picture; it is written as a PAM
 * (RGBA) file to the path given as the only argument.
 *
 * Usage: osm_lit OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "osm_run.h"

#define WIDTH  256
#define HEIGHT 256
#define PI 3.14159265358979323846

/* Unit sphere around the origin: `stacks` quad strips from the south pole
 * to the north pole, `slices` quads around; normals point outwards. */
static void sphere(int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double lat0 = PI * (-0.5 + (double) i / stacks);
        double lat1 = PI * (-0.5 + (double) (i + 1) / stacks);
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= slices; j++) {
            double lon = 2.0 * PI * (double) j / slices;
            float x = (float) cos(lon), y = (float) sin(lon);
            float x1 = x * (float) cos(lat1), y1 = y * (float) cos(lat1);
            float x0 = x * (float) cos(lat0), y0 = y * (float) cos(lat0);
            float z1 = (float) sin(lat1), z0 = (float) sin(lat0);
            glNormal3f(x1, y1, z1);
            glVertex3f(x1, y1, z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(x0, y0, z0);
        }
        glEnd();
    }
}

/* Torus around the z axis: tube radius r, ring radius R. */
static void torus(float r, float R, int sides, int rings)
{
    int i, j, k;
    for (i = 0; i < rings; i++) {
        glBegin(GL_QUAD_STRIP);
        for (j = 0; j <= sides; j++) {
            double v = 2.0 * PI * (double) j / sides;
            for (k = 1; k >= 0; k--) {
                double u = 2.0 * PI * (double) (i + k) / rings;
                float cu = (float) cos(u), su = (float) sin(u);
                float cv = (float) cos(v), sv = (float) sin(v);
                glNormal3f(cu * cv, su * cv, sv);
                glVertex3f(cu * (R + r * cv), su * (R + r * cv), r * sv);
            }
        }
        glEnd();
    }
}

/* Axis-aligned cube of edge 2s centred on the origin, one normal per face,
 * every face counter-clockwise seen from outside. */
static void cube(float s)
{
    static const float n[6][3] = {
        { 1, 0, 0 }, { -1, 0, 0 }, { 0, 1, 0 }, { 0, -1, 0 }, { 0, 0, 1 }, { 0, 0, -1 }
    };
    static const int v[6][4][3] = {
        { { 1, -1, -1 }, { 1, 1, -1 }, { 1, 1, 1 }, { 1, -1, 1 } },
        { { -1, -1, -1 }, { -1, -1, 1 }, { -1, 1, 1 }, { -1, 1, -1 } },
        { { -1, 1, -1 }, { -1, 1, 1 }, { 1, 1, 1 }, { 1, 1, -1 } },
        { { -1, -1, -1 }, { 1, -1, -1 }, { 1, -1, 1 }, { -1, -1, 1 } },
        { { -1, -1, 1 }, { 1, -1, 1 }, { 1, 1, 1 }, { -1, 1, 1 } },
        { { -1, -1, -1 }, { -1, 1, -1 }, { 1, 1, -1 }, { 1, -1, -1 } }
    };
    int f, k;
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        glNormal3fv(n[f]);
        for (k = 0; k < 4; k++) {
            glVertex3f(s * v[f][k][0], s * v[f][k][1], s * v[f][k][2]);
        }
    }
    glEnd();
}

static void material(float r, float g, float b, float spec, float shininess)
{
    GLfloat diffuse[4];
    GLfloat specular[4];
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    specular[0] = specular[1] = specular[2] = spec; specular[3] = 1.0f;
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
}

static void draw(void)
{
    static const GLfloat light_pos[4] = { 2.5f, 3.0f, 3.0f, 1.0f };
    static const GLfloat light_diffuse[4] = { 1.0f, 0.95f, 0.85f, 1.0f };
    static const GLfloat light_specular[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const GLfloat light_ambient[4] = { 0.05f, 0.05f, 0.08f, 1.0f };
    static const GLfloat model_ambient[4] = { 0.2f, 0.2f, 0.2f, 1.0f };

    glViewport(0, 0, WIDTH, HEIGHT);
    glClearColor(0.12f, 0.14f, 0.2f, 1.0f);
    glClearDepth(1.0);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.9, 0.9, -0.9, 0.9, 2.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();

    /* The light is placed in eye coordinates (identity modelview). */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, light_diffuse);
    glLightfv(GL_LIGHT0, GL_SPECULAR, light_specular);
    glLightfv(GL_LIGHT0, GL_AMBIENT, light_ambient);
    glLightf(GL_LIGHT0, GL_CONSTANT_ATTENUATION, 0.8f);
    glLightf(GL_LIGHT0, GL_LINEAR_ATTENUATION, 0.02f);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, model_ambient);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_LESS);
    glShadeModel(GL_SMOOTH);

    glTranslatef(0.0f, 0.0f, -7.0f);
    glRotatef(20.0f, 1.0f, 0.0f, 0.0f);

    /* Sphere, left. */
    glPushMatrix();
    glTranslatef(-1.35f, 0.6f, 0.0f);
    glRotatef(-90.0f, 1.0f, 0.0f, 0.0f);
    material(0.8f, 0.2f, 0.15f, 0.7f, 40.0f);
    sphere(24, 16);
    glPopMatrix();

    /* Torus, right, tilted; it passes through the sphere's neighbourhood. */
    glPushMatrix();
    glTranslatef(1.2f, 0.5f, -0.3f);
    glRotatef(35.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(25.0f, 0.0f, 1.0f, 0.0f);
    material(0.25f, 0.6f, 0.85f, 0.5f, 20.0f);
    torus(0.3f, 0.85f, 16, 28);
    glPopMatrix();

    /* Cube, front and low, scaled: GL_NORMALIZE keeps its normals unit. */
    glEnable(GL_NORMALIZE);
    glPushMatrix();
    glTranslatef(0.0f, -1.2f, 0.8f);
    glRotatef(35.0f, 0.0f, 1.0f, 0.0f);
    glRotatef(15.0f, 1.0f, 0.0f, 1.0f);
    glScalef(1.3f, 0.8f, 1.0f);
    material(0.85f, 0.75f, 0.3f, 0.3f, 8.0f);
    cube(0.6f);
    glPopMatrix();
    glDisable(GL_NORMALIZE);
}

/* The picture: draw() and nothing else of its own to check. */
static int scene(void)
{
    draw();
    return 0;
}

int main(int argc, char **argv)
{
    return osm_run(argc, argv, WIDTH, HEIGHT, 24, 8, scene);
}
