/*
 * glut_glad.c -- a GLUT program that reaches GL only through function
 * pointers taken the way glad-generated loaders take them: dlopen
 * "libGL.so.1", dlsym "glXGetProcAddressARB", then every entry point
 * through it (falling back to dlsym of the name, as glad does), and the
 * version parsed from glGetString(GL_VERSION).
 *
 * Written for glemu's headless GLUT test. A libGL.so.1 without
 * glXGetProcAddressARB (Mesa's libOSMesa standing in for libGL, as the test
 * runs it over Mesa) makes a real glad loader fail; this program then says
 * "loader: dlsym" on stderr and takes every name by dlsym, so the same
 * picture can be drawn as the reference. On a libGL.so.1 that has it, it
 * says "loader: glXGetProcAddressARB".
 *
 * It draws a lit, smooth-shaded sphere-ish fan of quads, a textured quad
 * whose texture unit 1 is chosen through glActiveTexture (GL 1.3, only
 * reachable through the loader), two bars through glMultiDrawArraysEXT
 * (taken, as glad takes extension functions, only when GL_EXTENSIONS names
 * GL_EXT_multi_draw_arrays) and a coloured triangle.
 */
#include <GL/glut.h>
#include <dlfcn.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef void (*anyproc)(void);
typedef anyproc (*getproc_t)(const GLubyte *);

static void *libgl;
static getproc_t getproc;
static int version_major, version_minor;

typedef void (GLAPIENTRY *clear_color_t)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (GLAPIENTRY *enum_t)(GLenum);
typedef void (GLAPIENTRY *void_t)(void);
typedef void (GLAPIENTRY *bitfield_t)(GLbitfield);
typedef void (GLAPIENTRY *float3_t)(GLfloat, GLfloat, GLfloat);
typedef void (GLAPIENTRY *float2_t)(GLfloat, GLfloat);
typedef void (GLAPIENTRY *float4_t)(GLfloat, GLfloat, GLfloat, GLfloat);
typedef void (GLAPIENTRY *frustum_t)(GLdouble, GLdouble, GLdouble, GLdouble, GLdouble, GLdouble);
typedef void (GLAPIENTRY *lightfv_t)(GLenum, GLenum, const GLfloat *);
typedef const GLubyte *(GLAPIENTRY *get_string_t)(GLenum);
typedef void (GLAPIENTRY *gen_t)(GLsizei, GLuint *);
typedef void (GLAPIENTRY *bind_t)(GLenum, GLuint);
typedef void (GLAPIENTRY *tex_image_t)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum, GLenum, const void *);
typedef void (GLAPIENTRY *tex_parami_t)(GLenum, GLenum, GLint);
typedef void (GLAPIENTRY *multi_tc2_t)(GLenum, GLfloat, GLfloat);
typedef GLenum (GLAPIENTRY *get_error_t)(void);
typedef void (GLAPIENTRY *client_state_t)(GLenum);
typedef void (GLAPIENTRY *vertex_pointer_t)(GLint, GLenum, GLsizei, const void *);
typedef void (GLAPIENTRY *multi_draw_t)(GLenum, const GLint *, const GLsizei *, GLsizei);

static struct {
    clear_color_t ClearColor;
    bitfield_t Clear;
    enum_t Enable, Disable, MatrixMode, Begin, ShadeModel, ActiveTexture;
    void_t End, LoadIdentity, PushMatrix, PopMatrix, Flush;
    float3_t Normal3f, Vertex3f, Color3f;
    float4_t Rotatef;
    float2_t Vertex2f;
    float3_t Translatef;
    frustum_t Frustum;
    lightfv_t Lightfv, Materialfv;
    get_string_t GetString;
    gen_t GenTextures;
    bind_t BindTexture;
    tex_image_t TexImage2D;
    tex_parami_t TexParameteri;
    multi_tc2_t MultiTexCoord2f;
    get_error_t GetError;
    client_state_t EnableClientState, DisableClientState;
    vertex_pointer_t VertexPointer;
    multi_draw_t MultiDrawArraysEXT;
} gl;

/* glad's get_proc: the loader first, then the library's own symbol. */
static anyproc get_proc(const char *name)
{
    anyproc p = NULL;
    void *sym;
    if (getproc != NULL)
        p = getproc((const GLubyte *)name);
    if (p == NULL) {
        sym = dlsym(libgl, name);
        memcpy(&p, &sym, sizeof p);
    }
    if (p == NULL) {
        fprintf(stderr, "no entry point %s\n", name);
        exit(1);
    }
    return p;
}

#define LOAD(field, name) do { anyproc p_ = get_proc(name); memcpy(&gl.field, &p_, sizeof p_); } while (0)

static void load(void)
{
    void *sym;
    const char *v, *ext;
    libgl = dlopen("libGL.so.1", RTLD_NOW | RTLD_GLOBAL);
    if (libgl == NULL) {
        fprintf(stderr, "dlopen libGL.so.1: %s\n", dlerror());
        exit(1);
    }
    sym = dlsym(libgl, "glXGetProcAddressARB");
    memcpy(&getproc, &sym, sizeof getproc);
    fprintf(stderr, "loader: %s\n", getproc != NULL ? "glXGetProcAddressARB" : "dlsym");
    LOAD(GetString, "glGetString");
    v = (const char *)gl.GetString(GL_VERSION);
    if (v == NULL || sscanf(v, "%d.%d", &version_major, &version_minor) != 2) {
        fprintf(stderr, "no GL version\n");
        exit(1);
    }
    fprintf(stderr, "version: %d.%d\n", version_major, version_minor);
    if (version_major < 1 || (version_major == 1 && version_minor < 3)) {
        fprintf(stderr, "GL 1.3 needed\n");
        exit(1);
    }
    LOAD(ClearColor, "glClearColor");
    LOAD(Clear, "glClear");
    LOAD(Enable, "glEnable");
    LOAD(Disable, "glDisable");
    LOAD(MatrixMode, "glMatrixMode");
    LOAD(Begin, "glBegin");
    LOAD(End, "glEnd");
    LOAD(ShadeModel, "glShadeModel");
    LOAD(ActiveTexture, "glActiveTexture");
    LOAD(LoadIdentity, "glLoadIdentity");
    LOAD(PushMatrix, "glPushMatrix");
    LOAD(PopMatrix, "glPopMatrix");
    LOAD(Flush, "glFlush");
    LOAD(Normal3f, "glNormal3f");
    LOAD(Vertex3f, "glVertex3f");
    LOAD(Vertex2f, "glVertex2f");
    LOAD(Color3f, "glColor3f");
    LOAD(Rotatef, "glRotatef");
    LOAD(Translatef, "glTranslatef");
    LOAD(Frustum, "glFrustum");
    LOAD(Lightfv, "glLightfv");
    LOAD(Materialfv, "glMaterialfv");
    LOAD(GenTextures, "glGenTextures");
    LOAD(BindTexture, "glBindTexture");
    LOAD(TexImage2D, "glTexImage2D");
    LOAD(TexParameteri, "glTexParameteri");
    LOAD(MultiTexCoord2f, "glMultiTexCoord2f");
    LOAD(GetError, "glGetError");
    LOAD(EnableClientState, "glEnableClientState");
    LOAD(DisableClientState, "glDisableClientState");
    LOAD(VertexPointer, "glVertexPointer");
    /* As glad does: an extension's functions are taken only when GL_EXTENSIONS names it. */
    ext = (const char *)gl.GetString(GL_EXTENSIONS);
    if (ext == NULL || strstr(ext, "GL_EXT_multi_draw_arrays") == NULL) {
        fprintf(stderr, "GL_EXT_multi_draw_arrays missing\n");
        exit(1);
    }
    LOAD(MultiDrawArraysEXT, "glMultiDrawArraysEXT");
}

static void init(void)
{
    static GLubyte texels[8 * 8 * 3];
    GLfloat pos[] = { 1.0f, 2.0f, 3.0f, 0.0f };
    GLfloat diffuse[] = { 0.9f, 0.6f, 0.3f, 1.0f };
    GLuint tex;
    int i, j;
    for (j = 0; j < 8; j++)
        for (i = 0; i < 8; i++) {
            GLubyte *t = texels + 3 * (8 * j + i);
            int on = (i + j) & 1;
            t[0] = (GLubyte)(on ? 230 : 30);
            t[1] = (GLubyte)(40 + 25 * i);
            t[2] = (GLubyte)(on ? 60 : 200);
        }
    gl.ClearColor(0.1f, 0.12f, 0.2f, 1.0f);
    gl.Enable(GL_DEPTH_TEST);
    gl.ShadeModel(GL_SMOOTH);
    gl.Lightfv(GL_LIGHT0, GL_POSITION, pos);
    gl.Materialfv(GL_FRONT, GL_DIFFUSE, diffuse);
    gl.ActiveTexture(GL_TEXTURE1);
    gl.GenTextures(1, &tex);
    gl.BindTexture(GL_TEXTURE_2D, tex);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.TexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.TexImage2D(GL_TEXTURE_2D, 0, GL_RGB, 8, 8, 0, GL_RGB, GL_UNSIGNED_BYTE, texels);
    gl.ActiveTexture(GL_TEXTURE0);
}

static void display(void)
{
    int i;
    gl.Clear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    gl.MatrixMode(GL_PROJECTION);
    gl.LoadIdentity();
    gl.Frustum(-1.0, 1.0, -1.0, 1.0, 2.0, 20.0);
    gl.MatrixMode(GL_MODELVIEW);
    gl.LoadIdentity();
    gl.Translatef(0.0f, 0.0f, -6.0f);

    /* A lit ring of quads. */
    gl.Enable(GL_LIGHTING);
    gl.Enable(GL_LIGHT0);
    gl.PushMatrix();
    gl.Translatef(-1.2f, 0.8f, 0.0f);
    gl.Rotatef(30.0f, 1.0f, 0.0f, 0.0f);
    gl.Begin(GL_QUAD_STRIP);
    for (i = 0; i <= 24; i++) {
        float a = (float)i / 24.0f * 6.2831853f;
        float c = (float)cos(a), s = (float)sin(a);
        gl.Normal3f(c, s, 0.3f);
        gl.Vertex3f(c, s, 0.3f);
        gl.Vertex3f(0.6f * c, 0.6f * s, -0.3f);
    }
    gl.End();
    gl.PopMatrix();
    gl.Disable(GL_LIGHTING);

    /* A quad textured on unit 1 only. */
    gl.ActiveTexture(GL_TEXTURE1);
    gl.Enable(GL_TEXTURE_2D);
    gl.Begin(GL_QUADS);
    gl.Color3f(1.0f, 1.0f, 1.0f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 0.0f, 0.0f); gl.Vertex3f(0.2f, -1.8f, 0.0f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 1.0f, 0.0f); gl.Vertex3f(1.8f, -1.8f, 0.0f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 1.0f, 1.0f); gl.Vertex3f(1.8f, -0.2f, 0.0f);
    gl.MultiTexCoord2f(GL_TEXTURE1, 0.0f, 1.0f); gl.Vertex3f(0.2f, -0.2f, 0.0f);
    gl.End();
    gl.Disable(GL_TEXTURE_2D);
    gl.ActiveTexture(GL_TEXTURE0);

    /* Two bars through the extension's glMultiDrawArraysEXT. */
    {
        static const GLfloat bars[] = {
            1.2f, 1.2f, 0.4f, 1.8f, 1.2f, 0.4f, 1.8f, 1.5f, 0.4f, 1.2f, 1.5f, 0.4f,
            1.2f, 1.7f, 0.4f, 1.8f, 1.7f, 0.4f, 1.8f, 1.9f, 0.4f, 1.2f, 1.9f, 0.4f
        };
        static const GLint first[] = { 0, 4 };
        static const GLsizei count[] = { 4, 4 };
        gl.Color3f(0.9f, 0.9f, 0.2f);
        gl.EnableClientState(GL_VERTEX_ARRAY);
        gl.VertexPointer(3, GL_FLOAT, 0, bars);
        gl.MultiDrawArraysEXT(GL_QUADS, first, count, 2);
        gl.DisableClientState(GL_VERTEX_ARRAY);
    }

    /* A smooth triangle. */
    gl.Begin(GL_TRIANGLES);
    gl.Color3f(1.0f, 0.0f, 0.0f); gl.Vertex3f(-1.8f, -1.8f, 0.5f);
    gl.Color3f(0.0f, 1.0f, 0.0f); gl.Vertex3f(-0.2f, -1.8f, 0.5f);
    gl.Color3f(0.0f, 0.0f, 1.0f); gl.Vertex3f(-1.0f, -0.2f, 0.5f);
    gl.End();
    gl.Flush();
    fprintf(stderr, "error: 0x%x\n", (unsigned)gl.GetError());
}

int main(int argc, char **argv)
{
    glutInit(&argc, argv);
    glutInitDisplayMode(GLUT_SINGLE | GLUT_RGB | GLUT_DEPTH);
    glutInitWindowSize(200, 200);
    glutCreateWindow("glut_glad");
    load();
    fprintf(stderr, "renderer: %s\n", (const char *)gl.GetString(GL_RENDERER));
    init();
    glutDisplayFunc(display);
    glutMainLoop();
    return 0;
}
