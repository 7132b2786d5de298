/* osm_select.c: selection (GL 2.1 section 5.2) line by line, for rig/tests/selection.rs to
 * compare between Mesa and glemu. Each line is "key: value"; hit records print as
 * [n<names> z<min>..<max> <names>]. The cases: state queries and the errors of
 * glSelectBuffer, glRenderMode and the name stack; hits of triangles (inside, spanning the
 * depth range, zero-area, outside, clipped by the near plane, culled), points and lines
 * (inside, clipped in x, outside in x), the raster position and glBitmap, glRect, glPolygonMode
 * LINE, quads at the near and far planes; overflow; name-stack commands in a display list; an empty name stack; glDepthRange, the
 * scissor and depth tests (which do not apply); a pick region made of a projection scaled
 * about one pixel; glClear and glAccum (nothing written in selection mode); the raster
 * position moved by glBitmap. ISO C89. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

static unsigned char pixels[64 * 64 * 4];
static GLuint sel[256];

static void err(const char *what)
{
    printf("%s: error 0x%x\n", what, glGetError());
}

static void hits(const char *what, GLint n)
{
    GLenum e = glGetError();
    int h, k = 0;
    GLuint j;
    printf("%s: %d hits", what, n);
    for (h = 0; h < n && k < 256; h++) {
        printf(" [n%u z%u..%u", sel[k], sel[k + 1], sel[k + 2]);
        for (j = 0; j < sel[k]; j++)
            printf(" %u", sel[k + 3 + j]);
        printf("]");
        k += 3 + (int) sel[k];
    }
    printf(", error 0x%x\n", e);
}

static void mode(const char *what, GLenum m)
{
    GLint r = glRenderMode(m), v;
    GLenum e = glGetError();
    glGetIntegerv(GL_RENDER_MODE, &v);
    printf("%s: returns %d, error 0x%x, mode 0x%x\n", what, r, e, v);
}

static void tri(float z0, float z1, float z2)
{
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, z0);
    glVertex3f(0.5f, -0.5f, z1);
    glVertex3f(0.0f, 0.5f, z2);
    glEnd();
}

static void quad(float z)
{
    glBegin(GL_QUADS);
    glVertex3f(-0.5f, -0.5f, z);
    glVertex3f(0.5f, -0.5f, z);
    glVertex3f(0.5f, 0.5f, z);
    glVertex3f(-0.5f, 0.5f, z);
    glEnd();
}

int main(void)
{
    GLint v, i;
    GLfloat rp[4];
    GLvoid *p;
    GLubyte bits = 0xff;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 0, 16, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 64, 64))
        return 1;
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));

    glGetIntegerv(GL_MAX_NAME_STACK_DEPTH, &v);
    printf("MAX_NAME_STACK_DEPTH: %d\n", v);
    glGetIntegerv(GL_RENDER_MODE, &v);
    printf("RENDER_MODE: 0x%x\n", v);
    glPushName(3);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("name stack outside selection: depth %d, error 0x%x\n", v, glGetError());
    glLoadName(3);
    glPopName();
    glInitNames();
    err("name commands outside selection");
    mode("SELECT before glSelectBuffer", GL_SELECT);
    mode("then RENDER", GL_RENDER);
    glSelectBuffer(-1, sel);
    err("glSelectBuffer(-1)");
    glRenderMode(0x1234);
    err("glRenderMode(0x1234)");
    mode("FEEDBACK before glFeedbackBuffer", GL_FEEDBACK);
    mode("then RENDER again", GL_RENDER);

    glSelectBuffer(256, sel);
    mode("enter SELECT", GL_SELECT);
    glSelectBuffer(256, sel);
    err("glSelectBuffer in SELECT");
    glLoadName(1);
    err("glLoadName on an empty stack");
    glPopName();
    err("glPopName on an empty stack");
    glInitNames();
    glPushName(1);
    tri(0, 0, 0);
    glLoadName(2);
    tri(-1, 0, 1);
    glLoadName(3);
    tri(-0.5f, -0.25f, 0.25f);
    glLoadName(4);
    glBegin(GL_TRIANGLES);
    glVertex3f(0, 0, 0.2f);
    glVertex3f(0, 0, 0.2f);
    glVertex3f(0, 0, 0.2f);
    glEnd();
    glLoadName(5);
    glBegin(GL_TRIANGLES);
    glVertex3f(3, 3, 0);
    glVertex3f(4, 3, 0);
    glVertex3f(3, 4, 0);
    glEnd();
    glLoadName(6);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -2);
    glVertex3f(0.5f, -0.5f, 0.5f);
    glVertex3f(0, 0.5f, 0.5f);
    glEnd();
    glLoadName(7);
    glEnable(GL_CULL_FACE);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.1f);
    glVertex3f(0, 0.5f, 0.1f);
    glVertex3f(0.5f, -0.5f, 0.1f);
    glEnd();
    glDisable(GL_CULL_FACE);
    glLoadName(8);
    glBegin(GL_POINTS);
    glVertex3f(0.2f, 0.2f, 0.6f);
    glVertex3f(1.5f, 0.2f, 0.1f);
    glEnd();
    glLoadName(9);
    glBegin(GL_LINES);
    glVertex3f(-2, 0, -0.5f);
    glVertex3f(2, 0, 0.5f);
    glVertex3f(1.5f, -1, 0);
    glVertex3f(1.5f, 1, 0);
    glEnd();
    glLoadName(10);
    glBegin(GL_POINTS);
    glVertex3f(1.5f, 0.2f, 0.1f);
    glEnd();
    glBegin(GL_LINES);
    glVertex3f(1.5f, -1, 0);
    glVertex3f(1.5f, 1, 0);
    glEnd();
    glLoadName(11);
    glRasterPos3f(0, 0, 0.3f);
    glLoadName(12);
    glRasterPos3f(0, 0, 0.4f);
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
    glLoadName(13);
    glRasterPos3f(5, 0, 0.3f);
    glBitmap(0, 0, 0, 0, 0, 0, NULL);
    glLoadName(14);
    glPushName(20);
    glPushName(21);
    glRectf(-0.1f, -0.1f, 0.1f, 0.1f);
    glPopName();
    glPopName();
    glLoadName(15);
    glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
    tri(0.9f, 0.9f, 0.9f);
    glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    glLoadName(16);
    quad(-1);
    glLoadName(17);
    quad(1);
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("NAME_STACK_DEPTH in SELECT: %d\n", v);
    hits("hits", glRenderMode(GL_RENDER));
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("NAME_STACK_DEPTH after: %d\n", v);

    glSelectBuffer(5, sel);
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    tri(0, 0, 0);
    glLoadName(2);
    tri(0, 0, 0);
    glLoadName(3);
    v = glRenderMode(GL_RENDER);
    printf("overflow: returns %d, buffer %u %u %u %u %u\n", v, sel[0], sel[1], sel[2], sel[3], sel[4]);

    glSelectBuffer(256, sel);
    glRenderMode(GL_SELECT);
    tri(0, 0, 0);
    for (i = 0; i < 70; i++)
        glPushName((GLuint) i);
    err("70 glPushName");
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("NAME_STACK_DEPTH after 70: %d\n", v);
    hits("empty stack", glRenderMode(GL_RENDER));

    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(1);
    glDepthRange(0.25, 0.75);
    tri(-1, 0, 1);
    glDepthRange(0, 1);
    glLoadName(2);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, 0.999f);
    glVertex3f(0.5f, -0.5f, 0.999f);
    glVertex3f(0, 0.5f, 0.9999f);
    glEnd();
    glLoadName(3);
    glBegin(GL_TRIANGLES);
    glVertex3f(-0.5f, -0.5f, -0.999999f);
    glVertex3f(0.5f, -0.5f, 0.123456f);
    glVertex3f(0, 0.5f, 0.654321f);
    glEnd();
    glLoadName(4);
    glScissor(0, 0, 1, 1);
    glEnable(GL_SCISSOR_TEST);
    tri(0, 0, 0);
    glDisable(GL_SCISSOR_TEST);
    glLoadName(5);
    glEnable(GL_DEPTH_TEST);
    glDepthFunc(GL_NEVER);
    tri(0, 0, 0);
    glDisable(GL_DEPTH_TEST);
    hits("depth range, scissor, depth test", glRenderMode(GL_RENDER));

    /* Name-stack commands compiled into a display list run when it is called. */
    glRenderMode(GL_SELECT);
    glInitNames();
    glNewList(1, GL_COMPILE);
    glPushName(30);
    tri(0.5f, 0.5f, 0.5f);
    glLoadName(31);
    tri(-0.5f, -0.5f, -0.5f);
    glPopName();
    glEndList();
    glGetIntegerv(GL_NAME_STACK_DEPTH, &v);
    printf("NAME_STACK_DEPTH after compiling: %d\n", v);
    glCallList(1);
    glDeleteLists(1, 1);
    hits("display list", glRenderMode(GL_RENDER));

    /* A pick region: the projection scaled about pixel (40, 32) so it fills the volume. */
    glRenderMode(GL_SELECT);
    glInitNames();
    glPushName(0);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glTranslatef((64 - 2 * 40.0f) / 2.0f, (64 - 2 * 32.0f) / 2.0f, 0);
    glScalef(64 / 2.0f, 64 / 2.0f, 1);
    glMatrixMode(GL_MODELVIEW);
    for (i = 0; i < 8; i++) {
        glLoadName((GLuint) (100 + i));
        glRectf(-1.0f + 0.25f * (float) i, -0.2f, -0.75f + 0.25f * (float) i, 0.2f);
    }
    hits("pick region", glRenderMode(GL_RENDER));
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glMatrixMode(GL_MODELVIEW);

    glGetIntegerv(GL_SELECTION_BUFFER_SIZE, &v);
    printf("SELECTION_BUFFER_SIZE: %d\n", v);
    glGetPointerv(GL_SELECTION_BUFFER_POINTER, &p);
    printf("SELECTION_BUFFER_POINTER is the buffer: %d\n", p == (GLvoid *) sel);
    glBegin(GL_TRIANGLES);
    v = glRenderMode(GL_SELECT);
    glEnd();
    printf("glRenderMode inside glBegin: returns %d, error 0x%x\n", v, glGetError());

    glClearColor(1, 0, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glClearAccum(0, 0, 1, 1);
    glClear(GL_ACCUM_BUFFER_BIT);
    glRenderMode(GL_SELECT);
    glClearColor(0, 1, 0, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glAccum(GL_RETURN, 1.0f);
    glRectf(-1, -1, 1, 1);
    glRasterPos2f(0, 0);
    glBitmap(8, 1, 0, 0, 2, 0, &bits);
    glRenderMode(GL_RENDER);
    glGetFloatv(GL_CURRENT_RASTER_POSITION, rp);
    glFinish();
    printf("pixel after SELECT: %d %d %d %d; raster position %g %g; error 0x%x\n", pixels[0], pixels[1], pixels[2], pixels[3], rp[0], rp[1], glGetError());
    OSMesaDestroyContext(ctx);
    return 0;
}
