/*
 * osm_run.h -- the main() body the single-picture example programs share.
 *
 * osm_run() makes an OSMesa RGBA context with the given depth and stencil
 * bits over a width x height GL_UNSIGNED_BYTE buffer, prints GL_RENDERER and
 * GL_VERSION on stderr ("renderer: ...", "version: ..."), runs the program's
 * scene, calls glFinish, requires no GL error and writes the buffer (alpha
 * kept; rows bottom-up, as OSMESA_Y_UP 1 leaves them) as a PAM file to the
 * path given as the only argument. The scene returns 0, or nonzero when a
 * check of its own failed. Returns main()'s exit status: 0, 1 on a failure,
 * 2 for a wrong command line.
 *
 * ISO C89. A program includes this header once (it includes ppm.h).
 */

#ifndef GLEMU_EXAMPLES_OSM_RUN_H
#define GLEMU_EXAMPLES_OSM_RUN_H

#include <stdio.h>
#include <stdlib.h>
#include <GL/osmesa.h>
#include "ppm.h"

static int osm_run(int argc, char **argv, int width, int height,
                   GLint depth_bits, GLint stencil_bits, int (*scene)(void))
{
    OSMesaContext ctx;
    unsigned char *buffer;
    GLenum err;
    int status;

    if (argc != 2) {
        fprintf(stderr, "usage: %s OUT.pam\n", argv[0]);
        return 2;
    }
    ctx = OSMesaCreateContextExt(OSMESA_RGBA, depth_bits, stencil_bits, 0, NULL);
    if (ctx == NULL) {
        fprintf(stderr, "OSMesaCreateContextExt failed\n");
        return 1;
    }
    buffer = (unsigned char *) malloc((size_t) width * height * 4);
    if (buffer == NULL) {
        fprintf(stderr, "out of memory\n");
        return 1;
    }
    if (!OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, width, height)) {
        fprintf(stderr, "OSMesaMakeCurrent failed\n");
        return 1;
    }
    fprintf(stderr, "renderer: %s\n", (const char *) glGetString(GL_RENDERER));
    fprintf(stderr, "version: %s\n", (const char *) glGetString(GL_VERSION));

    status = scene();
    glFinish();
    err = glGetError();
    if (err != GL_NO_ERROR) {
        fprintf(stderr, "GL error 0x%04x\n", (unsigned) err);
        return 1;
    }
    if (status != 0) {
        return 1;
    }
    /* The client buffer is current after glFinish. */
    if (write_image(argv[1], buffer, width, height, 4, (long) width * 4, 1) != 0) {
        return 1;
    }
    OSMesaDestroyContext(ctx);
    free(buffer);
    return 0;
}

#endif
