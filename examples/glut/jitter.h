/*
 * jitter.h -- sub-pixel sample positions for multi-pass effects (antialiasing
 * by a jittered projection, depth of field, soft shadows), generated at run
 * time rather than tabulated.
 *
 *   jitter_point p[JITTER_MAX];
 *   int n = jitter_generate(JITTER_AUTO, 8, p);    returns n, or 0 if n is out of range
 *
 * Offsets are in pixels around the pixel centre: each point lies within about
 * half a pixel of (0, 0) and the mean of every set is (0, 0) to float
 * precision, so the averaged picture is not shifted. n runs from 1 to
 * JITTER_MAX (66).
 *
 * Patterns:
 * - JITTER_GRID (n = k*k only): the k x k square grid rotated by atan(1/k),
 *   point (i, j) at x = (i + k j + 1/2)/n, y = (k (k-1-i) + j + 1/2)/n, minus
 *   1/2. Steps are (1, -k)/n and (k, 1)/n: a square lattice, and every row
 *   and every column of an n x n subgrid holds exactly one sample ("n-rooks"),
 *   so near-horizontal and near-vertical edges get n distinct coverage levels
 *   (an axis-aligned k x k grid gives only k). k = 2 is the familiar
 *   4-sample rotated grid.
 * - JITTER_R2: the R2 sequence (Roberts), x_i = frac(1/2 + i/g),
 *   y_i = frac(1/2 + i/g^2) for i = 1..n, g the plastic number 1.3247...
 *   (g^3 = g + 1); then shifted by minus the set's mean. Any n.
 * - JITTER_HALTON: Halton points, radical inverses in bases 2 and 3 of
 *   i = 1..n, shifted by minus their mean. Any n.
 * - JITTER_AUTO: the grid when n is a perfect square >= 4, else R2.
 *
 * Quality, computed by tools/jitter_quality.c (which includes this file and
 * prints these rows for every n; capi/glut/tests/effects.rs checks that the
 * rows below are what it prints). Columns:
 *   dstar  exact star discrepancy of the points wrapped into the unit pixel
 *          (sup over boxes [0,x)x[0,y) of |fraction of points in it - area|);
 *          for comparison, n random points give the order of 1/sqrt(n).
 *   mind   smallest distance between two points (torus metric, pixel
 *          wraps) times sqrt(n); 1.0 would be a square grid, 1.07 the best
 *          (hexagonal) packing.
 *   gap    largest gap between consecutive x (or y) values, wrapped, times
 *          n; 1.0 means evenly spaced projections (n distinct edge levels).
 *   ext    largest |x| or |y| of the set, in pixels.
 *
 * JITTER_TABLE pattern  n  dstar   mind   gap    ext
 * JITTER_TABLE grid     4  0.2969  0.707  1.000  0.375
 * JITTER_TABLE grid     9  0.1574  0.745  1.000  0.444
 * JITTER_TABLE grid    16  0.1064  0.791  1.000  0.469
 * JITTER_TABLE grid    25  0.0780  0.825  1.000  0.480
 * JITTER_TABLE grid    36  0.0615  0.850  1.000  0.486
 * JITTER_TABLE grid    49  0.0503  0.869  1.000  0.490
 * JITTER_TABLE grid    64  0.0425  0.884  1.000  0.492
 * JITTER_TABLE r2       2  0.5113  0.700  1.510  0.285
 * JITTER_TABLE r2       3  0.4346  0.858  1.529  0.422
 * JITTER_TABLE r2       5  0.3008  0.626  1.452  0.400
 * JITTER_TABLE r2       6  0.2879  0.665  1.743  0.456
 * JITTER_TABLE r2       8  0.2507  0.768  1.961  0.480
 * JITTER_TABLE r2      12  0.1766  0.841  2.707  0.465
 * JITTER_TABLE r2      32  0.1052  0.798  4.098  0.454
 * JITTER_TABLE r2      66  0.0688  0.633  3.349  0.513
 * JITTER_TABLE halton   8  0.1910  0.473  1.778  0.430
 * JITTER_TABLE halton  32  0.0723  0.548  1.580  0.484
 * JITTER_TABLE halton  66  0.0410  0.394  2.444  0.495
 *
 * Over n = 2..66 R2 keeps its points further apart than Halton (mean mind
 * 0.69 against 0.48: no two samples clump) and Halton has the lower star
 * discrepancy (mean 0.11 against 0.14); for antialiasing clumps show more than
 * discrepancy, hence R2 for JITTER_AUTO. The rotated grid is the best of the
 * three where it exists: dstar from 1.2/n (n = 4) to 2.7/n (n = 64),
 * evenly spaced projections. A few
 * R2/Halton points lie up to 0.03 px outside the pixel after the mean shift;
 * that is harmless (a box filter a little wider than the pixel).
 *
 * Written for glemu; C89, no dependencies beyond <math.h>.
 */
#ifndef GLEMU_EXAMPLES_JITTER_H
#define GLEMU_EXAMPLES_JITTER_H

#include <math.h>

#define JITTER_MAX 66

typedef struct {
    float x, y;
} jitter_point;

enum { JITTER_AUTO, JITTER_GRID, JITTER_R2, JITTER_HALTON };

/* The radical inverse of i in base b: its digits mirrored after the point. */
static double jitter_radical_inverse_(unsigned i, unsigned b)
{
    double r = 0.0, f = 1.0 / b;
    while (i > 0) {
        r += f * (double)(i % b);
        i /= b;
        f /= b;
    }
    return r;
}

/* k if n = k*k for some k >= 1, else 0. */
static int jitter_square_root_(int n)
{
    int k = 1;
    while (k * k < n)
        k++;
    return k * k == n ? k : 0;
}

/* Fills p[0..n) with pattern `kind`; returns n, or 0 when n is outside
 * 1..JITTER_MAX, the kind is unknown, or the grid is asked for a non-square n. */
static int jitter_generate(int kind, int n, jitter_point *p)
{
    double g = 1.32471795724474602596, mx = 0.0, my = 0.0;
    int i, j, k;
    if (n < 1 || n > JITTER_MAX)
        return 0;
    k = jitter_square_root_(n);
    if (kind == JITTER_AUTO)
        kind = (k >= 2) ? JITTER_GRID : JITTER_R2;
    if (kind == JITTER_GRID) {
        if (k == 0)
            return 0;
        for (i = 0; i < k; i++) {
            for (j = 0; j < k; j++) {
                p[i * k + j].x = (float)((i + k * j + 0.5) / n - 0.5);
                p[i * k + j].y = (float)((k * (k - 1 - i) + j + 0.5) / n - 0.5);
            }
        }
        return n;
    }
    if (kind != JITTER_R2 && kind != JITTER_HALTON)
        return 0;
    {
        double xs[JITTER_MAX], ys[JITTER_MAX];
        for (i = 0; i < n; i++) {
            if (kind == JITTER_R2) {
                double t1 = 0.5 + (i + 1) / g, t2 = 0.5 + (i + 1) / (g * g);
                xs[i] = t1 - floor(t1);
                ys[i] = t2 - floor(t2);
            } else {
                xs[i] = jitter_radical_inverse_((unsigned)i + 1, 2);
                ys[i] = jitter_radical_inverse_((unsigned)i + 1, 3);
            }
            mx += xs[i];
            my += ys[i];
        }
        mx /= n;
        my /= n;
        for (i = 0; i < n; i++) {
            p[i].x = (float)(xs[i] - mx);
            p[i].y = (float)(ys[i] - my);
        }
    }
    return n;
}

#endif
