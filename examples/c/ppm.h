/*
 * ppm.h -- the picture writer shared by the example programs.
 *
 * write_image() stores 8-bit pixels as a binary Netpbm file: PPM ("P6") for
 * 3 components per pixel, PAM ("P7", TUPLTYPE RGB_ALPHA) for 4, so the alpha
 * channel a program rendered is kept. The source components must be in the
 * order R, G, B (, A); row_bytes is the distance between two source rows
 * (at least width * channels), and bottom_up says that the first source row
 * is the bottom row of the picture, as it is in an OSMesa buffer by default
 * (OSMESA_Y_UP = 1). The file is always written top row first.
 *
 * ISO C89. Every program includes this header once and calls write_image().
 */

#ifndef GLEMU_EXAMPLES_PPM_H
#define GLEMU_EXAMPLES_PPM_H

#include <stdio.h>

/* Returns 0 on success, -1 (after printing why on stderr) on failure. */
static int write_image(const char *path, const unsigned char *pixels,
                       int width, int height, int channels, long row_bytes,
                       int bottom_up)
{
    FILE *f;
    int y, ok;

    if ((channels != 3 && channels != 4) || width <= 0 || height <= 0 ||
        row_bytes < (long) width * channels) {
        fprintf(stderr, "write_image: bad layout %dx%d, %d channels, %ld bytes per row\n",
                width, height, channels, row_bytes);
        return -1;
    }
    f = fopen(path, "wb");
    if (f == NULL) {
        perror(path);
        return -1;
    }
    if (channels == 3) {
        fprintf(f, "P6\n%d %d\n255\n", width, height);
    } else {
        fprintf(f, "P7\nWIDTH %d\nHEIGHT %d\nDEPTH 4\nMAXVAL 255\n", width, height);
        fprintf(f, "TUPLTYPE RGB_ALPHA\nENDHDR\n");
    }
    ok = 1;
    for (y = 0; y < height && ok; y++) {
        int src = bottom_up ? height - 1 - y : y;
        const unsigned char *row = pixels + (long) src * row_bytes;
        size_t n = (size_t) width * (size_t) channels;
        ok = fwrite(row, 1, n, f) == n;
    }
    if (fclose(f) != 0) {
        ok = 0;
    }
    if (!ok) {
        perror(path);
        return -1;
    }
    return 0;
}

#endif /* GLEMU_EXAMPLES_PPM_H */
