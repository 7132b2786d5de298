/*
 * glut_shapes.c -- one GLUT shape, lit, seen at an angle: `glut_shapes NAME`
 * with NAME one of sphere, cube, cone, torus, teapot, octahedron,
 * tetrahedron, dodecahedron, icosahedron, rhombic, cylinder (prefix "wire_" for the
 * wire versions). GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH, glFrustum projection,
 * two lights, smooth shading.
 *
 * Written for glemu's headless GLUT test: the same program over glemu and
 * over Mesa shows whether both draw freeglut's tessellation alike.
 */
#include <GL/glut.h>
#if defined(FREEGLUT) && !defined(GLUT_GLEMU)
#include <GL/freeglut_ext.h> /* the rhombic dodecahedron, built against freeglut */
#endif
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *shape = "teapot";
static int wire = 0;

static void init(void)
{
    GLfloat diffuse[] = { 0.7f, 0.7f, 0.8f, 1.0f };
    GLfloat specular[] = { 0.6f, 0.6f, 0.6f, 1.0f };
    GLfloat shininess[] = { 30.0f };
    GLfloat light0[] = { 2.0f, 3.0f, 4.0f, 0.0f };
    GLfloat light1_pos[] = { -3.0f, -1.0f, 2.0f, 1.0f };
    GLfloat light1_col[] = { 0.3f, 0.3f, 0.6f, 1.0f };

    glClearColor(0.0f, 0.0f, 0.0f, 0.0f);
    glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SHININESS, shininess);
    glLightfv(GL_LIGHT0, GL_POSITION, light0);
    glLightfv(GL_LIGHT1, GL_POSITION, light1_pos);
    glLightfv(GL_LIGHT1, GL_DIFFUSE, light1_col);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHT1);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_NORMALIZE);
}

static int is(const char *name)
{
    return strcmp(shape, name) == 0;
}

static void draw(void)
{
    if (is("sphere"))
        wire ? glutWireSphere(1.2, 16, 16) : glutSolidSphere(1.2, 16, 16);
    else if (is("cube"))
        wire ? glutWireCube(1.6) : glutSolidCube(1.6);
    else if (is("cone"))
        wire ? glutWireCone(1.0, 2.0, 16, 8) : glutSolidCone(1.0, 2.0, 16, 8);
    else if (is("torus"))
        wire ? glutWireTorus(0.35, 0.9, 16, 24) : glutSolidTorus(0.35, 0.9, 16, 24);
    else if (is("teapot"))
        wire ? glutWireTeapot(1.0) : glutSolidTeapot(1.0);
    else if (is("octahedron"))
        wire ? glutWireOctahedron() : glutSolidOctahedron();
    else if (is("tetrahedron"))
        wire ? glutWireTetrahedron() : glutSolidTetrahedron();
    else if (is("dodecahedron")) {
        glScalef(0.7f, 0.7f, 0.7f);
        wire ? glutWireDodecahedron() : glutSolidDodecahedron();
    } else if (is("icosahedron"))
        wire ? glutWireIcosahedron() : glutSolidIcosahedron();
    else if (is("cylinder"))
        wire ? glutWireCylinder(0.8, 1.8, 16, 4) : glutSolidCylinder(0.8, 1.8, 16, 4);
    else if (is("rhombic"))
        wire ? glutWireRhombicDodecahedron() : glutSolidRhombicDodecahedron();
    else {
        fprintf(stderr, "unknown shape %s\n", shape);
        exit(2);
    }
}

static void display(void)
{
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glPushMatrix();
    glRotatef(25.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-35.0f, 0.0f, 1.0f, 0.0f);
    if (is("cone") || is("cylinder"))
        glTranslatef(0.0f, 0.0f, -1.0f);
    draw();
    glPopMatrix();
    glFlush();
}

static void reshape(int w, int h)
{
    GLdouble aspect = (GLdouble)w / (GLdouble)h;
    glViewport(0, 0, w, h);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.5 * aspect, 0.5 * aspect, -0.5, 0.5, 1.5, 20.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, 0.0f, -5.0f);
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    if (argc > 1) {
        shape = argv[1];
        if (strncmp(shape, "wire_", 5) == 0) {
            wire = 1;
            shape += 5;
        }
    }
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("shapes");
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    init();
    glutDisplayFunc(display);
    glutReshapeFunc(reshape);
    glutMainLoop();
    return 0;
}
