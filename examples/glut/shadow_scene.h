/*
 * shadow_scene.h -- projected planar shadows, shared by shadows.c (one point
 * light) and soft_shadows.c (the light jittered over an area, accumulated).
 *
 * The shadow matrix. A point light L = (lx, ly, lz, lw) (lw = 0: directional)
 * and a plane P = (a, b, c, d), the points p with n.p + D = 0 for n = (a, b, c)
 * and D = d. The ray from L through a point v meets the plane at
 *     v' = (P.L) v - (P.v) L          (homogeneous coordinates)
 * since P.v' = (P.L)(P.v) - (P.v)(P.L) = 0, and v' lies on the line through L
 * and v. As a matrix, M = (P.L) I - L P^T: drawing the scene with M multiplied
 * onto the modelview flattens it onto the plane as seen from L. Points on the
 * plane stay put (P.v = 0) and w' = P.L - lw (P.v) stays positive for every
 * point on the light's side of the plane and below the light.
 *
 * Each pixel darkens once: the planes are drawn first, each writing its own
 * stencil value where it is visible; the shadow of each plane is then drawn
 * with the stencil test EQUAL to that value and the stencil op ZERO on pass,
 * so the first shadow fragment of a pixel blends (black, alpha SHADOW_ALPHA)
 * and clears the stencil, and the teapot's overlapping triangles and the
 * overlapping shadows of different objects cannot darken it again. The
 * shadows are drawn without the depth test (they lie in the plane, where a
 * depth test would fight it), then the objects are drawn lit, with depth.
 *
 * Written for glemu's headless GLUT tests (capi/glut/tests/effects.rs).
 */
#ifndef GLEMU_EXAMPLES_SHADOW_SCENE_H
#define GLEMU_EXAMPLES_SHADOW_SCENE_H

#include <GL/glut.h>
#include <math.h>

/* Alpha 0.4 = 102/255: the shadow keeps 153/255 = 0.6 of the plane's colour
 * exactly, and k * 0.6 is never a rounding tie (k * 3/5 ends in .0 .2 .4 .6
 * .8). */
#define SHADOW_ALPHA 0.4f

typedef struct {
    GLfloat plane[4];   /* a, b, c, d with (a, b, c) of unit length */
    GLfloat origin[3];  /* a point of the plane, the quad's centre */
    GLfloat half[2];    /* the quad's half sizes along its two tangents */
    GLfloat color[4];
} shadow_plane;

/* A floor tilted a little in x and z, and a wall leaning back. */
static shadow_plane planes[2] = {
    { { 0.08f, 1.0f, 0.13f, 0.0f }, { 0.03f, -1.05f, 0.0f }, { 2.6f, 2.3f },
      { 0.75f, 0.72f, 0.62f, 1.0f } },
    { { 0.06f, 0.12f, 1.0f, 0.0f }, { 0.0f, 0.4f, -1.75f }, { 2.6f, 1.6f },
      { 0.55f, 0.65f, 0.8f, 1.0f } }
};

/* M = (P.L) I - L P^T, column-major for glMultMatrixf. */
static void shadow_matrix(GLfloat m[16], const GLfloat plane[4], const GLfloat light[4])
{
    GLfloat dot = plane[0] * light[0] + plane[1] * light[1] + plane[2] * light[2] +
                  plane[3] * light[3];
    int row, col;
    for (col = 0; col < 4; col++)
        for (row = 0; row < 4; row++)
            m[col * 4 + row] = (row == col ? dot : 0.0f) - light[row] * plane[col];
}

static void cross3(GLfloat out[3], const GLfloat a[3], const GLfloat b[3])
{
    out[0] = a[1] * b[2] - a[2] * b[1];
    out[1] = a[2] * b[0] - a[0] * b[2];
    out[2] = a[0] * b[1] - a[1] * b[0];
}

static void normalize3(GLfloat v[3])
{
    GLfloat l = (GLfloat)sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    v[0] /= l;
    v[1] /= l;
    v[2] /= l;
}

/* Normalises each plane's normal and sets d so that the origin lies on it. */
static void setup_planes(void)
{
    int k;
    for (k = 0; k < 2; k++) {
        GLfloat *p = planes[k].plane, *o = planes[k].origin;
        normalize3(p);
        p[3] = -(p[0] * o[0] + p[1] * o[1] + p[2] * o[2]);
    }
}

/* The plane's quad, subdivided into a grid so that the positional light's
 * per-vertex lighting varies across it. */
static void draw_plane(const shadow_plane *s)
{
    GLfloat u[3], v[3], up[3] = { 0.0f, 1.0f, 0.0f }, side[3] = { 1.0f, 0.0f, 0.0f };
    int i, j, n = 12;
    cross3(u, fabs(s->plane[1]) > 0.9 ? side : up, s->plane);
    normalize3(u);
    cross3(v, s->plane, u);
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, s->color);
    glNormal3fv(s->plane);
    for (j = 0; j < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= n; i++) {
            int e;
            GLfloat a = s->half[0] * (2.0f * i / n - 1.0f);
            for (e = 1; e >= 0; e--) {
                GLfloat b = s->half[1] * (2.0f * (j + e) / n - 1.0f);
                glVertex3f(s->origin[0] + a * u[0] + b * v[0],
                           s->origin[1] + a * u[1] + b * v[1],
                           s->origin[2] + a * u[2] + b * v[2]);
            }
        }
        glEnd();
    }
}

static void object_material(GLfloat r, GLfloat g, GLfloat b)
{
    GLfloat diffuse[4];
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    diffuse[0] = r; diffuse[1] = g; diffuse[2] = b; diffuse[3] = 1.0f;
    glMaterialfv(GL_FRONT, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT, GL_SPECULAR, specular);
    glMaterialf(GL_FRONT, GL_SHININESS, 35.0f);
}

static void shadow_objects(void)
{
    GLfloat none[] = { 0.0f, 0.0f, 0.0f, 1.0f };
    glPushMatrix();
    glTranslatef(-0.63f, -0.31f, 0.21f);
    glRotatef(-30.0f, 0.0f, 1.0f, 0.0f);
    object_material(0.9f, 0.55f, 0.2f);
    glutSolidTeapot(0.6);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.91f, 0.55f, -0.61f);
    glRotatef(60.0f, 1.0f, 0.3f, 0.0f);
    object_material(0.3f, 0.75f, 0.35f);
    glutSolidTorus(0.15, 0.42, 14, 24);
    glPopMatrix();

    glPushMatrix();
    glTranslatef(0.43f, -0.57f, 0.87f);
    object_material(0.3f, 0.4f, 0.9f);
    glutSolidSphere(0.33, 20, 14);
    glPopMatrix();
    glMaterialfv(GL_FRONT, GL_SPECULAR, none);
}

/* One complete picture lit by, and shadowed from, the point `light` (world
 * coordinates; the modelview holds the camera). Clears what it uses. */
static void draw_shadowed_scene(const GLfloat light[4])
{
    GLfloat m[16];
    int k;
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glLightfv(GL_LIGHT0, GL_POSITION, light);
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);

    /* The planes, each marking its visible pixels with stencil value k + 1. */
    glEnable(GL_STENCIL_TEST);
    glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    for (k = 0; k < 2; k++) {
        glStencilFunc(GL_ALWAYS, k + 1, 0xff);
        draw_plane(&planes[k]);
    }

    /* The shadows: black, blended once per pixel of their own plane. */
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.0f, 0.0f, 0.0f, SHADOW_ALPHA);
    glStencilOp(GL_KEEP, GL_KEEP, GL_ZERO);
    for (k = 0; k < 2; k++) {
        glStencilFunc(GL_EQUAL, k + 1, 0xff);
        shadow_matrix(m, planes[k].plane, light);
        glPushMatrix();
        glMultMatrixf(m);
        shadow_objects();
        glPopMatrix();
    }
    glDisable(GL_BLEND);
    glDisable(GL_STENCIL_TEST);

    /* The objects themselves. */
    glEnable(GL_LIGHTING);
    glEnable(GL_DEPTH_TEST);
    shadow_objects();
}

/* The camera: modelview = look from (0.3, 1.6, 5.2) at (0, -0.2, 0). */
static void shadow_camera(int w, int h)
{
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    gluPerspective(42.0, (GLdouble)w / (GLdouble)h, 1.0, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    gluLookAt(0.3, 1.6, 5.2, 0.0, -0.2, 0.0, 0.0, 1.0, 0.0);
}

/* The state both programs share. */
static void shadow_init(void)
{
    GLfloat ambient[] = { 0.25f, 0.25f, 0.25f, 1.0f };
    setup_planes();
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, ambient);
    glEnable(GL_LIGHT0);
    glEnable(GL_NORMALIZE);
    glShadeModel(GL_SMOOTH);
    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glClearStencil(0);
}

#endif
