/*
 * osm_arrays.c -- client vertex arrays, glInterleavedArrays and a display
 * list, drawn into an off-screen OSMesa buffer.
 *
 * - A ground grid: interleaved colour + position (GL_C3F_V3F), one shared
 *   vertex per grid point, drawn unlit as GL_QUADS by glDrawElements with
 *   GL_UNSIGNED_INT indices.
 * - A sphere: separate vertex, normal and colour arrays (colours as
 *   GL_UNSIGNED_BYTE, tracked by GL_COLOR_MATERIAL), one triangle strip per
 *   stack drawn by glDrawElements with GL_UNSIGNED_SHORT indices.
 * - An octahedron: interleaved normal + position (GL_N3F_V3F) compiled into a
 *   display list with glDrawArrays (the list keeps the vertices it read at
 *   compile time), then called six times around the sphere with different
 *   transforms and colours.
 * One positional light, glFrustum, depth test. After glFinish the client
 * buffer is written as a PAM (RGBA) file to the path given as argument.
 *
 * Usage: osm_arrays OUT.pam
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

/* Ground: GRID x GRID quads on y = -1.3, x and z in [-4, 4]. */
#define GRID 10
static GLfloat ground[(GRID + 1) * (GRID + 1)][6]; /* r g b x y z */
static GLuint ground_index[GRID * GRID * 4];

/* Sphere: SLICES around, STACKS strips. */
#define SLICES 20
#define STACKS 12
static GLfloat sphere_pos[(STACKS + 1) * (SLICES + 1)][3];
static GLubyte sphere_col[(STACKS + 1) * (SLICES + 1)][4];
static GLushort sphere_index[STACKS][2 * (SLICES + 1)];

/* Octahedron: 8 faces, 3 vertices each, nx ny nz x y z. */
static GLfloat octa[24][6];

static void make_ground(void)
{
    int i, j, n = 0;
    for (i = 0; i <= GRID; i++) {
        for (j = 0; j <= GRID; j++) {
            GLfloat *v = ground[i * (GRID + 1) + j];
            float s = (float) i / GRID, t = (float) j / GRID;
            v[0] = 0.2f + 0.5f * s;
            v[1] = 0.35f + 0.3f * t * (1.0f - s);
            v[2] = 0.25f + 0.4f * (1.0f - t);
            if ((i + j) % 2 == 0) {
                v[0] *= 0.6f; v[1] *= 0.6f; v[2] *= 0.6f;
            }
            v[3] = -4.0f + 8.0f * s;
            v[4] = -1.3f;
            v[5] = -4.0f + 8.0f * t;
        }
    }
    for (i = 0; i < GRID; i++) {
        for (j = 0; j < GRID; j++) {
            GLuint a = (GLuint) (i * (GRID + 1) + j);
            ground_index[n++] = a;
            ground_index[n++] = a + 1;
            ground_index[n++] = a + GRID + 2;
            ground_index[n++] = a + GRID + 1;
        }
    }
}

static void make_sphere(void)
{
    int i, j;
    for (i = 0; i <= STACKS; i++) {
        double lat = PI * (-0.5 + (double) i / STACKS);
        for (j = 0; j <= SLICES; j++) {
            double lon = 2.0 * PI * (double) j / SLICES;
            int k = i * (SLICES + 1) + j;
            sphere_pos[k][0] = (GLfloat) (cos(lat) * cos(lon));
            sphere_pos[k][1] = (GLfloat) sin(lat);
            sphere_pos[k][2] = (GLfloat) (cos(lat) * sin(lon));
            sphere_col[k][0] = (GLubyte) (128 + 127 * cos(lon));
            sphere_col[k][1] = (GLubyte) (40 + 200 * (double) i / STACKS);
            sphere_col[k][2] = (GLubyte) (128 + 127 * sin(lon));
            sphere_col[k][3] = 255;
        }
    }
    for (i = 0; i < STACKS; i++) {
        for (j = 0; j <= SLICES; j++) {
            sphere_index[i][2 * j] = (GLushort) ((i + 1) * (SLICES + 1) + j);
            sphere_index[i][2 * j + 1] = (GLushort) (i * (SLICES + 1) + j);
        }
    }
}

static void make_octahedron(void)
{
    int f, k, n = 0;
    float inv = (float) (1.0 / sqrt(3.0));
    for (f = 0; f < 8; f++) {
        float sx = (f & 1) ? -1.0f : 1.0f;
        float sy = (f & 2) ? -1.0f : 1.0f;
        float sz = (f & 4) ? -1.0f : 1.0f;
        /* Corners on the three axes, ordered counter-clockwise from outside. */
        float c[3][3];
        c[0][0] = sx; c[0][1] = 0; c[0][2] = 0;
        c[1][0] = 0; c[1][1] = sy; c[1][2] = 0;
        c[2][0] = 0; c[2][1] = 0; c[2][2] = sz;
        for (k = 0; k < 3; k++) {
            int src = (sx * sy * sz > 0) ? k : 2 - k;
            octa[n][0] = sx * inv;
            octa[n][1] = sy * inv;
            octa[n][2] = sz * inv;
            octa[n][3] = c[src][0];
            octa[n][4] = c[src][1];
            octa[n][5] = c[src][2];
            n++;
        }
    }
}

static void draw(GLuint octa_list)
{
    static const GLfloat light_pos[4] = { -3.0f, 4.0f, 3.0f, 1.0f };
    static const GLfloat white[4] = { 1.0f, 1.0f, 1.0f, 1.0f };
    static const GLfloat spec[4] = { 0.6f, 0.6f, 0.6f, 1.0f };
    static const GLfloat tints[6][3] = {
        { 1.0f, 0.3f, 0.2f }, { 0.9f, 0.8f, 0.2f }, { 0.3f, 0.9f, 0.3f },
        { 0.2f, 0.8f, 0.9f }, { 0.35f, 0.4f, 1.0f }, { 0.9f, 0.3f, 0.9f }
    };
    int i;

    glViewport(0, 0, WIDTH, HEIGHT);
    glClearColor(0.05f, 0.05f, 0.1f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);

    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-1.0, 1.0, -1.0, 1.0, 2.5, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -8.0f);
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-20.0f, 0.0f, 1.0f, 0.0f);

    /* The light is given in world coordinates (after the view transform). */
    glLightfv(GL_LIGHT0, GL_POSITION, light_pos);
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glEnable(GL_LIGHT0);
    glMaterialfv(GL_FRONT, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT, GL_SHININESS, 30.0f);
    glColorMaterial(GL_FRONT, GL_AMBIENT_AND_DIFFUSE);

    /* Ground, unlit. glInterleavedArrays enables the colour and vertex
     * arrays and disables the others. */
    glDisable(GL_LIGHTING);
    glInterleavedArrays(GL_C3F_V3F, 0, ground);
    glDrawElements(GL_QUADS, GRID * GRID * 4, GL_UNSIGNED_INT, ground_index);

    /* Sphere from separate arrays; on the unit sphere the position is the normal. */
    glEnable(GL_LIGHTING);
    glEnable(GL_COLOR_MATERIAL);
    glEnableClientState(GL_VERTEX_ARRAY);
    glEnableClientState(GL_NORMAL_ARRAY);
    glEnableClientState(GL_COLOR_ARRAY);
    glVertexPointer(3, GL_FLOAT, 0, sphere_pos);
    glNormalPointer(GL_FLOAT, 0, sphere_pos);
    glColorPointer(4, GL_UNSIGNED_BYTE, 0, sphere_col);
    for (i = 0; i < STACKS; i++) {
        glDrawElements(GL_TRIANGLE_STRIP, 2 * (SLICES + 1), GL_UNSIGNED_SHORT, sphere_index[i]);
    }
    glDisableClientState(GL_COLOR_ARRAY);
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    /* Six octahedra from the display list, each with its own transform and
     * colour (the colour feeds the material through GL_COLOR_MATERIAL). */
    for (i = 0; i < 6; i++) {
        float a = 60.0f * (float) i;
        float s = 0.3f + 0.05f * (float) i;
        glPushMatrix();
        glRotatef(a, 0.0f, 1.0f, 0.0f);
        glTranslatef(2.2f, -0.6f + 0.3f * (float) (i % 3), 0.0f);
        glRotatef(20.0f * (float) i, 1.0f, 0.0f, 1.0f);
        glScalef(s, s * 1.4f, s);
        glColor3fv(tints[i]);
        glCallList(octa_list);
        glPopMatrix();
    }
    glDisable(GL_COLOR_MATERIAL);
}

/* The arrays, the display list compiled from the octahedron's arrays, then the picture. */
static int scene(void)
{
    GLuint list;

    make_ground();
    make_sphere();
    make_octahedron();

    /* The list is compiled from the octahedron's arrays; GL_NORMALIZE inside
     * it keeps the lighting right under the scaled transforms it is called with. */
    glInterleavedArrays(GL_N3F_V3F, 0, octa);
    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glEnable(GL_NORMALIZE);
    glDrawArrays(GL_TRIANGLES, 0, 24);
    glDisable(GL_NORMALIZE);
    glEndList();
    glDisableClientState(GL_NORMAL_ARRAY);
    glDisableClientState(GL_VERTEX_ARRAY);

    draw(list);
    glDeleteLists(list, 1);
    return 0;
}

int main(int argc, char **argv)
{
    return osm_run(argc, argv, WIDTH, HEIGHT, 24, 8, scene);
}
