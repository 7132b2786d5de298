/*
 * osm_msaa.c -- multisample framebuffer objects (ARB_framebuffer_object,
 * EXT_framebuffer_multisample) as MuJoCo's offscreen renderer uses them.
 *
 * A 256 x 256 framebuffer object with 4-sample RGBA8 colour and
 * DEPTH24_STENCIL8 renderbuffers is drawn like a MuJoCo frame: a perspective
 * camera over a checkered, lit and textured floor (LINEAR), a lit sphere and
 * a rotated lit box (depth-tested, smooth shaded), a fan of thin triangles
 * whose edges run at every angle, lines of width 1 and 3, points of size 4,
 * one triangle drawn with GL_MULTISAMPLE disabled, and an overlay with
 * blending. It is resolved with glBlitFramebuffer into a single-sample RGBA8
 * framebuffer object and read back with glReadPixels: that picture is the
 * output.
 *
 * In-program checks (on every implementation): GL_MAX_SAMPLES >= 4,
 * RENDERBUFFER_SAMPLES of a 2-sample request >= 2, SAMPLE_BUFFERS = 1 and
 * SAMPLES = RENDERBUFFER_SAMPLES for the multisample framebuffer and 0 for the
 * window, FRAMEBUFFER_INCOMPLETE_MULTISAMPLE for mixed sample counts,
 * INVALID_OPERATION from glReadPixels and glCopyTexImage2D of a multisample
 * read framebuffer and from a scaled resolve, an error for samples above
 * MAX_SAMPLES, and resolved pixels that mix the two colours on an edge
 * (antialiasing happened).
 *
 * Usage: osm_msaa OUT.pam
 * Prints GL_RENDERER and GL_VERSION on stderr ("renderer: ...").
 * Exits 1 if a check fails.
 *
 * Written for the glemu project; ISO C89, no GLU or GLUT.
 */

#define GL_GLEXT_PROTOTYPES 1
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <GL/osmesa.h>
#include <GL/gl.h>
#include "ppm.h"
#include "check.h"

#define WIDTH  256
#define HEIGHT 256
#define TEX    64
#define PI 3.14159265358979323846

/* A renderbuffer of `samples` samples (0: glRenderbufferStorage). */
static GLuint renderbuffer(GLsizei samples, GLenum format)
{
    GLuint rb;
    glGenRenderbuffers(1, &rb);
    glBindRenderbuffer(GL_RENDERBUFFER, rb);
    if (samples > 0) {
        glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, format, WIDTH, HEIGHT);
    } else {
        glRenderbufferStorage(GL_RENDERBUFFER, format, WIDTH, HEIGHT);
    }
    return rb;
}

static void frustum(void)
{
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-0.6, 0.6, -0.6, 0.6, 1.0, 30.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glTranslatef(0.0f, -0.6f, -5.0f);
    glRotatef(28.0f, 1.0f, 0.0f, 0.0f);
    glRotatef(-17.0f, 0.0f, 1.0f, 0.0f);
}

static void lights(void)
{
    GLfloat pos[4] = { 2.0f, 5.0f, 4.0f, 0.0f };
    GLfloat amb[4] = { 0.15f, 0.15f, 0.15f, 1.0f };
    GLfloat spec[4] = { 0.6f, 0.6f, 0.6f, 1.0f };
    glLightfv(GL_LIGHT0, GL_POSITION, pos);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 30.0f);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glEnable(GL_NORMALIZE);
}

static void floor_quad(GLuint tex)
{
    glBindTexture(GL_TEXTURE_2D, tex);
    glEnable(GL_TEXTURE_2D);
    glTexEnvi(GL_TEXTURE_ENV, GL_TEXTURE_ENV_MODE, GL_MODULATE);
    glColor3f(0.9f, 0.9f, 1.0f);
    glNormal3f(0.0f, 1.0f, 0.0f);
    glBegin(GL_QUADS);
    glTexCoord2f(0.0f, 0.0f); glVertex3f(-3.0f, -1.0f, 3.0f);
    glTexCoord2f(3.0f, 0.0f); glVertex3f(3.0f, -1.0f, 3.0f);
    glTexCoord2f(3.0f, 3.0f); glVertex3f(3.0f, -1.0f, -3.0f);
    glTexCoord2f(0.0f, 3.0f); glVertex3f(-3.0f, -1.0f, -3.0f);
    glEnd();
    glDisable(GL_TEXTURE_2D);
}

static void sphere(float cx, float cy, float cz, float r, int slices, int stacks)
{
    int i, j;
    for (i = 0; i < stacks; i++) {
        double a0 = PI * (-0.5 + (double) i / stacks), a1 = PI * (-0.5 + (double) (i + 1) / stacks);
        glBegin(GL_TRIANGLE_STRIP);
        for (j = 0; j <= slices; j++) {
            double b = 2.0 * PI * j / slices;
            float x0 = (float) (cos(a0) * cos(b)), y0 = (float) sin(a0), z0 = (float) (cos(a0) * sin(b));
            float x1 = (float) (cos(a1) * cos(b)), y1 = (float) sin(a1), z1 = (float) (cos(a1) * sin(b));
            glNormal3f(x1, y1, z1);
            glVertex3f(cx + r * x1, cy + r * y1, cz + r * z1);
            glNormal3f(x0, y0, z0);
            glVertex3f(cx + r * x0, cy + r * y0, cz + r * z0);
        }
        glEnd();
    }
}

static void box(void)
{
    static const float n[6][3] = { {1,0,0}, {-1,0,0}, {0,1,0}, {0,-1,0}, {0,0,1}, {0,0,-1} };
    int f, k;
    glPushMatrix();
    glTranslatef(1.2f, -0.45f, 0.3f);
    glRotatef(37.0f, 0.3f, 1.0f, 0.2f);
    glColor3f(0.85f, 0.45f, 0.2f);
    glBegin(GL_QUADS);
    for (f = 0; f < 6; f++) {
        float u[3], v[3];
        int a = f / 2;
        for (k = 0; k < 3; k++) {
            u[k] = (k == (a + 1) % 3) ? 0.5f : 0.0f;
            v[k] = (k == (a + 2) % 3) ? 0.5f : 0.0f;
        }
        glNormal3fv(n[f]);
        for (k = 0; k < 4; k++) {
            float su = (k == 0 || k == 3) ? -1.0f : 1.0f, sv = (k < 2) ? -1.0f : 1.0f;
            if (n[f][a] < 0) {
                su = -su;
            }
            glVertex3f(0.5f * n[f][0] + su * u[0] + sv * v[0],
                       0.5f * n[f][1] + su * u[1] + sv * v[1],
                       0.5f * n[f][2] + su * u[2] + sv * v[2]);
        }
    }
    glEnd();
    glPopMatrix();
}

/* Window-space overlay: a fan of thin triangles, lines, points, blending. */
static void overlay(void)
{
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0.0, WIDTH, 0.0, HEIGHT, -1.0, 1.0);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_DEPTH_TEST);
    glBegin(GL_TRIANGLES);
    for (i = 0; i < 24; i++) {
        double a = 2.0 * PI * i / 24.0 + 0.05, b = a + 0.07;
        glColor3f((float) (0.5 + 0.5 * cos(a)), (float) (0.5 + 0.5 * sin(a)), 0.3f);
        glVertex2f(208.0f, 208.0f);
        glColor3f(1.0f, 1.0f, 1.0f);
        glVertex2f((float) (208.0 + 44.0 * cos(a)), (float) (208.0 + 44.0 * sin(a)));
        glVertex2f((float) (208.0 + 44.0 * cos(b)), (float) (208.0 + 44.0 * sin(b)));
    }
    glEnd();
    glLineWidth(1.0f);
    glBegin(GL_LINES);
    for (i = 0; i < 12; i++) {
        double a = PI * i / 12.0 + 0.013;
        glColor3f(1.0f, 1.0f, 0.2f);
        glVertex2f((float) (48.0 - 40.0 * cos(a)), (float) (208.0 - 40.0 * sin(a)));
        glColor3f(0.2f, 1.0f, 1.0f);
        glVertex2f((float) (48.0 + 40.0 * cos(a)), (float) (208.0 + 40.0 * sin(a)));
    }
    glEnd();
    glLineWidth(3.0f);
    glBegin(GL_LINE_STRIP);
    for (i = 0; i <= 16; i++) {
        glColor3f(1.0f, 0.3f, (float) i / 16.0f);
        glVertex2f(100.0f + 6.3f * i, 240.0f - 4.0f * (float) ((i * i) % 7));
    }
    glEnd();
    glLineWidth(1.0f);
    glPointSize(4.0f);
    glBegin(GL_POINTS);
    for (i = 0; i < 8; i++) {
        glColor3f(0.2f + 0.1f * i, 0.9f, 0.4f);
        glVertex2f(20.3f + 13.37f * i, 20.6f + 3.1f * i);
    }
    glEnd();
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glColor4f(0.1f, 0.2f, 0.9f, 0.5f);
    glBegin(GL_TRIANGLES);
    glVertex2f(150.3f, 10.2f);
    glVertex2f(245.7f, 30.9f);
    glVertex2f(170.1f, 90.4f);
    glEnd();
    glDisable(GL_BLEND);
    /* Multisampling off: the single-sample rasterization in every sample. */
    glDisable(GL_MULTISAMPLE);
    glColor3f(0.9f, 0.1f, 0.6f);
    glBegin(GL_TRIANGLES);
    glVertex2f(100.2f, 120.3f);
    glVertex2f(140.9f, 131.7f);
    glVertex2f(112.4f, 160.6f);
    glEnd();
    glEnable(GL_MULTISAMPLE);
}

int main(int argc, char **argv)
{
    static unsigned char window[WIDTH * HEIGHT * 4], picture[WIDTH * HEIGHT * 4];
    static unsigned char texels[TEX * TEX * 4];
    OSMesaContext ctx;
    GLuint ms_fbo, rs_fbo, ms_color, ms_ds, rs_color, rb2, rb0, mixed_fbo, tex;
    GLint v, max_samples, samples, i, mixed_pixels;
    GLubyte px[4];

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, NULL);
    if (ctx == NULL || !OSMesaMakeCurrent(ctx, window, GL_UNSIGNED_BYTE, WIDTH, HEIGHT)) {
        fprintf(stderr, "OSMesa context failed\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));
    check(strstr((const char *) glGetString(GL_EXTENSIONS), "GL_EXT_framebuffer_multisample") != NULL,
          "GL_EXT_framebuffer_multisample advertised");
    glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
    check(max_samples >= 4, "GL_MAX_SAMPLES >= 4");
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v);
    check(v == 0, "the window has no sample buffers");

    /* Sample counts: a request gets at least what it asks for; above the maximum fails. */
    rb2 = renderbuffer(2, GL_RGBA8);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &v);
    check(v >= 2 && v <= max_samples, "RENDERBUFFER_SAMPLES of a 2-sample request");
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, max_samples + 1, GL_RGBA8, 8, 8);
    check(glGetError() != GL_NO_ERROR, "samples above GL_MAX_SAMPLES is an error");
    rb0 = renderbuffer(0, GL_DEPTH_COMPONENT24);
    glGenFramebuffers(1, &mixed_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, mixed_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rb2);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, rb0);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_INCOMPLETE_MULTISAMPLE,
          "mixed sample counts: FRAMEBUFFER_INCOMPLETE_MULTISAMPLE");

    /* MuJoCo's pair: 4-sample colour and depth-stencil, and a single-sample resolve target. */
    ms_color = renderbuffer(4, GL_RGBA8);
    glGetRenderbufferParameteriv(GL_RENDERBUFFER, GL_RENDERBUFFER_SAMPLES, &samples);
    ms_ds = renderbuffer(4, GL_DEPTH24_STENCIL8);
    glGenFramebuffers(1, &ms_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, ms_color);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, ms_ds);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_STENCIL_ATTACHMENT, GL_RENDERBUFFER, ms_ds);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "multisample framebuffer complete");
    glGetIntegerv(GL_SAMPLE_BUFFERS, &v);
    check(v == 1, "SAMPLE_BUFFERS = 1 with the multisample framebuffer bound");
    glGetIntegerv(GL_SAMPLES, &v);
    check(v == samples && v >= 4, "SAMPLES = RENDERBUFFER_SAMPLES");
    check(glIsEnabled(GL_MULTISAMPLE), "GL_MULTISAMPLE enabled initially");

    rs_color = renderbuffer(0, GL_RGBA8);
    glGenFramebuffers(1, &rs_fbo);
    glBindFramebuffer(GL_FRAMEBUFFER, rs_fbo);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, rs_color);
    check(glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE, "resolve framebuffer complete");

    /* A checker texture for the floor. */
    for (i = 0; i < TEX * TEX; i++) {
        int c = (((i % TEX) / 8 + (i / TEX) / 8) & 1) ? 230 : 70;
        texels[4 * i] = (unsigned char) c;
        texels[4 * i + 1] = (unsigned char) (c - 20);
        texels[4 * i + 2] = (unsigned char) (255 - c);
        texels[4 * i + 3] = 255;
    }
    glGenTextures(1, &tex);
    glBindTexture(GL_TEXTURE_2D, tex);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, TEX, TEX, 0, GL_RGBA, GL_UNSIGNED_BYTE, texels);

    /* The frame. */
    glBindFramebuffer(GL_FRAMEBUFFER, ms_fbo);
    glViewport(0, 0, WIDTH, HEIGHT);
    glClearColor(0.12f, 0.16f, 0.24f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT | GL_STENCIL_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    frustum();
    lights();
    floor_quad(tex);
    glColor3f(0.3f, 0.7f, 0.35f);
    sphere(-0.6f, -0.2f, -0.4f, 0.8f, 28, 14);
    box();
    glDisable(GL_LIGHTING);
    overlay();
    check(glGetError() == GL_NO_ERROR, "no error drawing into the multisample framebuffer");

    /* Reads of a multisample framebuffer must be resolved first. */
    glBindFramebuffer(GL_READ_FRAMEBUFFER, ms_fbo);
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, px);
    expect_error(GL_INVALID_OPERATION, "glReadPixels from a multisample framebuffer");
    glCopyTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA, 0, 0, 8, 8, 0);
    expect_error(GL_INVALID_OPERATION, "glCopyTexImage2D from a multisample framebuffer");
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, rs_fbo);
    glBlitFramebuffer(0, 0, WIDTH, HEIGHT, 0, 0, WIDTH / 2, HEIGHT / 2, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    expect_error(GL_INVALID_OPERATION, "a scaled resolve");

    /* The resolve, then the readback MuJoCo does. */
    glBlitFramebuffer(0, 0, WIDTH, HEIGHT, 0, 0, WIDTH, HEIGHT, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    expect_error(GL_NO_ERROR, "the resolve");
    glBindFramebuffer(GL_READ_FRAMEBUFFER, rs_fbo);
    glReadPixels(0, 0, WIDTH, HEIGHT, GL_RGBA, GL_UNSIGNED_BYTE, picture);
    expect_error(GL_NO_ERROR, "glReadPixels of the resolved picture");

    /* Antialiasing happened: the fan's edges over white have values between its colours. */
    {
        /* The fan's corner of the picture. */
        int x, y, partial = 0;
        for (y = 170; y < 250; y++) {
            for (x = 164; x < 252; x++) {
                unsigned char *p = picture + 4 * (y * WIDTH + x);
                /* Between the fan's white and the background's blue: partly covered. */
                if (p[0] > 60 && p[0] < 200 && p[1] > 60 && p[1] < 200 && p[2] > 0x50 && p[2] < 200) {
                    partial++;
                }
            }
        }
        mixed_pixels = partial;
    }
    fprintf(stderr, "partly covered fan pixels: %d\n", (int) mixed_pixels);
    check(mixed_pixels > 100, "resolved edges mix colours");

    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glDeleteFramebuffers(1, &ms_fbo);
    glDeleteFramebuffers(1, &rs_fbo);
    glDeleteFramebuffers(1, &mixed_fbo);
    glDeleteRenderbuffers(1, &ms_color);
    glDeleteRenderbuffers(1, &ms_ds);
    glDeleteRenderbuffers(1, &rs_color);
    glDeleteRenderbuffers(1, &rb2);
    glDeleteRenderbuffers(1, &rb0);
    glDeleteTextures(1, &tex);
    if (write_image(argv[1], picture, WIDTH, HEIGHT, 4, WIDTH * 4, 1) != 0) {
        return 1;
    }
    OSMesaDestroyContext(ctx);
    return failures ? 1 : 0;
}
