/* osm_index.c: the colour-index commands in an RGBA context (GL 2.1 sections 2.7, 2.8,
 * 4.2.2, 4.2.3), line by line, for rig/tests/color_index.rs to compare between Mesa and
 * glemu: CURRENT_INDEX after each glIndex form, INDEX_CLEAR_VALUE, INDEX_WRITEMASK, the
 * limits an RGBA context reports, the commands inside glBegin/glEnd, the attribute stacks,
 * display lists, glIndexPointer's errors and state, and that drawing with an index array and
 * clearing with an index mask of 0 change nothing an RGBA buffer shows. ISO C89. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>

static unsigned char pixels[8 * 8 * 4];

static void err(const char *what)
{
    printf("%s: error 0x%x\n", what, glGetError());
}

static void get(const char *what, GLenum pname)
{
    GLint i[4] = { -7, -7, -7, -7 };
    GLfloat f[4] = { -7, -7, -7, -7 };
    glGetIntegerv(pname, i);
    glGetFloatv(pname, f);
    printf("%s: int %d float %.9g error 0x%x\n", what, i[0], f[0], glGetError());
}

int main(void)
{
    static GLfloat indices[4] = { 1, 2, 3, 4 };
    static GLfloat quad[8] = { -1, -1, 1, -1, 1, 1, -1, 1 };
    GLfloat f = 2.5f;
    GLdouble d = 6.25;
    GLint i = 7;
    GLshort s = -300;
    GLubyte ub = 250;
    GLvoid *p;
    GLuint list;
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, pixels, GL_UNSIGNED_BYTE, 8, 8))
        return 1;
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));

    get("CURRENT_INDEX initial", GL_CURRENT_INDEX);
    get("INDEX_CLEAR_VALUE initial", GL_INDEX_CLEAR_VALUE);
    get("INDEX_WRITEMASK initial", GL_INDEX_WRITEMASK);
    get("INDEX_BITS", GL_INDEX_BITS);
    get("INDEX_MODE", GL_INDEX_MODE);
    get("RGBA_MODE", GL_RGBA_MODE);
    glIndexf(3.7f);
    get("glIndexf(3.7)", GL_CURRENT_INDEX);
    glIndexi(-5);
    get("glIndexi(-5)", GL_CURRENT_INDEX);
    glIndexd(1e10);
    get("glIndexd(1e10)", GL_CURRENT_INDEX);
    glIndexs(300);
    get("glIndexs(300)", GL_CURRENT_INDEX);
    glIndexub(200);
    get("glIndexub(200)", GL_CURRENT_INDEX);
    glIndexfv(&f);
    get("glIndexfv(2.5)", GL_CURRENT_INDEX);
    glIndexdv(&d);
    get("glIndexdv(6.25)", GL_CURRENT_INDEX);
    glIndexiv(&i);
    get("glIndexiv(7)", GL_CURRENT_INDEX);
    glIndexsv(&s);
    get("glIndexsv(-300)", GL_CURRENT_INDEX);
    glIndexubv(&ub);
    get("glIndexubv(250)", GL_CURRENT_INDEX);
    glClearIndex(4.25f);
    get("glClearIndex(4.25)", GL_INDEX_CLEAR_VALUE);
    glClearIndex(-3.5f);
    get("glClearIndex(-3.5)", GL_INDEX_CLEAR_VALUE);
    glIndexMask(0xF0F0u);
    get("glIndexMask(0xF0F0)", GL_INDEX_WRITEMASK);
    glIndexMask(0xFFFFFFFFu);
    get("glIndexMask(~0)", GL_INDEX_WRITEMASK);

    glBegin(GL_POINTS);
    glIndexf(9);
    glEnd();
    err("glIndexf inside glBegin/glEnd");
    get("CURRENT_INDEX after glBegin/glEnd", GL_CURRENT_INDEX);
    glBegin(GL_POINTS);
    glClearIndex(1);
    glEnd();
    err("glClearIndex inside glBegin/glEnd");
    glBegin(GL_POINTS);
    glIndexMask(1);
    glEnd();
    err("glIndexMask inside glBegin/glEnd");

    glPushAttrib(GL_CURRENT_BIT | GL_COLOR_BUFFER_BIT);
    glIndexf(11);
    glClearIndex(12);
    glIndexMask(13);
    glPopAttrib();
    get("CURRENT_INDEX after glPopAttrib", GL_CURRENT_INDEX);
    get("negative INDEX_CLEAR_VALUE after glPopAttrib", GL_INDEX_CLEAR_VALUE);
    get("INDEX_WRITEMASK after glPopAttrib", GL_INDEX_WRITEMASK);
    glClearIndex(5);
    glPushAttrib(GL_COLOR_BUFFER_BIT);
    glClearIndex(6);
    glPopAttrib();
    get("INDEX_CLEAR_VALUE 5 after glPopAttrib", GL_INDEX_CLEAR_VALUE);

    list = glGenLists(1);
    glNewList(list, GL_COMPILE);
    glIndexf(21);
    glClearIndex(22);
    glIndexMask(23);
    glEndList();
    get("CURRENT_INDEX after compiling", GL_CURRENT_INDEX);
    glCallList(list);
    get("CURRENT_INDEX from a list", GL_CURRENT_INDEX);
    get("INDEX_CLEAR_VALUE from a list", GL_INDEX_CLEAR_VALUE);
    get("INDEX_WRITEMASK from a list", GL_INDEX_WRITEMASK);
    glDeleteLists(list, 1);

    glIndexPointer(GL_FLOAT, 0, indices);
    err("glIndexPointer(FLOAT)");
    glIndexPointer(GL_UNSIGNED_BYTE, 0, indices);
    err("glIndexPointer(UNSIGNED_BYTE)");
    glIndexPointer(GL_INT, -1, indices);
    err("glIndexPointer stride -1");
    glIndexPointer(GL_UNSIGNED_INT, 0, indices);
    err("glIndexPointer(UNSIGNED_INT)");
    glIndexPointer(GL_SHORT, 8, indices);
    err("glIndexPointer(SHORT, 8)");
    get("INDEX_ARRAY_TYPE", GL_INDEX_ARRAY_TYPE);
    get("INDEX_ARRAY_STRIDE", GL_INDEX_ARRAY_STRIDE);
    get("INDEX_ARRAY_BUFFER_BINDING", GL_INDEX_ARRAY_BUFFER_BINDING);
    glGetPointerv(GL_INDEX_ARRAY_POINTER, &p);
    printf("INDEX_ARRAY_POINTER is the array: %d\n", p == (GLvoid *) indices);
    glEnableClientState(GL_INDEX_ARRAY);
    err("glEnableClientState(INDEX_ARRAY)");
    printf("glIsEnabled(INDEX_ARRAY): %d\n", glIsEnabled(GL_INDEX_ARRAY));
    glPushClientAttrib(GL_CLIENT_VERTEX_ARRAY_BIT);
    glDisableClientState(GL_INDEX_ARRAY);
    glIndexPointer(GL_FLOAT, 0, indices);
    glPopClientAttrib();
    printf("INDEX_ARRAY after glPopClientAttrib: %d\n", glIsEnabled(GL_INDEX_ARRAY));
    get("INDEX_ARRAY_TYPE after glPopClientAttrib", GL_INDEX_ARRAY_TYPE);

    glClearColor(0, 0, 1, 1);
    glClear(GL_COLOR_BUFFER_BIT);
    glColor3f(1, 0, 0);
    glEnableClientState(GL_VERTEX_ARRAY);
    glVertexPointer(2, GL_FLOAT, 0, quad);
    glIndexPointer(GL_FLOAT, 0, indices);
    glDrawArrays(GL_QUADS, 0, 4);
    glFinish();
    printf("drawn with an index array: %d %d %d, error 0x%x\n", pixels[0], pixels[1], pixels[2], glGetError());
    glIndexMask(0);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("cleared with index mask 0: %d %d %d\n", pixels[0], pixels[1], pixels[2]);
    glInterleavedArrays(GL_V2F, 0, quad);
    printf("INDEX_ARRAY after glInterleavedArrays: %d\n", glIsEnabled(GL_INDEX_ARRAY));
    OSMesaDestroyContext(ctx);
    return 0;
}
