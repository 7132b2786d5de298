/*
 * capture.c -- an LD_PRELOAD library for the freeglut reference runs of
 * glemu's GLUT test: it wraps glFlush (single-buffered programs) and
 * glutSwapBuffers (double-buffered ones), reads the frame back with
 * glReadPixels, writes it to $CAPTURE_OUT as a binary PPM (rows top to
 * bottom), and ends the process -- freeglut's main loop never returns.
 *
 * Written for the glemu project.
 */
#define _GNU_SOURCE
#include <GL/gl.h>
#include <dlfcn.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>

static void capture(void)
{
    GLint vp[4];
    int w, h, y;
    unsigned char *rgb;
    const char *path = getenv("CAPTURE_OUT");
    FILE *f;
    glFinish();
    glGetIntegerv(GL_VIEWPORT, vp);
    w = vp[2];
    h = vp[3];
    rgb = malloc((size_t)w * h * 3);
    if (!rgb || !path)
        _exit(3);
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, w, h, GL_RGB, GL_UNSIGNED_BYTE, rgb);
    f = fopen(path, "wb");
    if (!f)
        _exit(4);
    fprintf(f, "P6\n%d %d\n255\n", w, h);
    for (y = h - 1; y >= 0; y--)
        fwrite(rgb + (size_t)y * w * 3, 3, (size_t)w, f);
    fclose(f);
    fprintf(stderr, "captured %dx%d\n", w, h);
    _exit(0);
}

void glFlush(void)
{
    capture();
}

void glutSwapBuffers(void)
{
    capture();
}
