/*
 * jitter_quality.c -- prints the quality of every jitter pattern of
 * examples/glut/jitter.h, for n = 2..JITTER_MAX: exact star discrepancy, the
 * smallest (toroidal) distance, the largest projection gap and the extent
 * (columns explained in jitter.h), one "JITTER_TABLE" row per pattern and n,
 * then the largest |mean| of any set.
 *
 *   cc -O2 -I examples/glut tools/jitter_quality.c -lm -o jq && ./jq
 *
 * capi/glut/tests/effects.rs builds and runs it and checks that the rows
 * quoted in jitter.h are among these.
 */
#include <stdio.h>
#include <stdlib.h>
#include "jitter.h"

static double wrap01(double v)
{
    return v - floor(v);
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

/* Exact star discrepancy in 2D: the supremum is reached at boxes whose
 * corners take coordinates of the points (or 1); closed boxes give the excess
 * of points, open boxes the shortfall. */
static double star_discrepancy(const double *x, const double *y, int n)
{
    double best = 0.0;
    int a, b, i;
    for (a = 0; a <= n; a++) {
        double bx = a < n ? x[a] : 1.0;
        for (b = 0; b <= n; b++) {
            double by = b < n ? y[b] : 1.0, vol = bx * by;
            int open = 0, closed = 0;
            for (i = 0; i < n; i++) {
                open += x[i] < bx && y[i] < by;
                closed += x[i] <= bx && y[i] <= by;
            }
            if ((double)closed / n - vol > best)
                best = (double)closed / n - vol;
            if (vol - (double)open / n > best)
                best = vol - (double)open / n;
        }
    }
    return best;
}

static double min_torus_distance(const double *x, const double *y, int n)
{
    double best = 2.0;
    int i, j;
    for (i = 0; i < n; i++) {
        for (j = i + 1; j < n; j++) {
            double dx = fabs(x[i] - x[j]), dy = fabs(y[i] - y[j]), d;
            if (dx > 0.5)
                dx = 1.0 - dx;
            if (dy > 0.5)
                dy = 1.0 - dy;
            d = sqrt(dx * dx + dy * dy);
            if (d < best)
                best = d;
        }
    }
    return best;
}

static double max_gap(const double *v, int n)
{
    double s[JITTER_MAX], gap;
    int i;
    for (i = 0; i < n; i++)
        s[i] = v[i];
    qsort(s, (size_t)n, sizeof s[0], cmp_double);
    gap = 1.0 - s[n - 1] + s[0];
    for (i = 1; i < n; i++)
        if (s[i] - s[i - 1] > gap)
            gap = s[i] - s[i - 1];
    return gap;
}

int main(void)
{
    static const char *names[] = { "auto", "grid", "r2", "halton" };
    jitter_point p[JITTER_MAX];
    double x[JITTER_MAX], y[JITTER_MAX], worst_mean = 0.0;
    int kind, n, i;
    for (kind = JITTER_GRID; kind <= JITTER_HALTON; kind++) {
        for (n = 2; n <= JITTER_MAX; n++) {
            double mx = 0.0, my = 0.0, ext = 0.0, gap, mind;
            if (jitter_generate(kind, n, p) != n)
                continue;
            for (i = 0; i < n; i++) {
                mx += p[i].x;
                my += p[i].y;
                if (fabs(p[i].x) > ext)
                    ext = fabs(p[i].x);
                if (fabs(p[i].y) > ext)
                    ext = fabs(p[i].y);
                x[i] = wrap01(p[i].x + 0.5);
                y[i] = wrap01(p[i].y + 0.5);
            }
            mx = fabs(mx / n);
            my = fabs(my / n);
            if (mx > worst_mean)
                worst_mean = mx;
            if (my > worst_mean)
                worst_mean = my;
            gap = max_gap(x, n);
            if (max_gap(y, n) > gap)
                gap = max_gap(y, n);
            mind = min_torus_distance(x, y, n) * sqrt((double)n);
            printf("JITTER_TABLE %-6s %3d  %.4f  %.3f  %.3f  %.3f\n", names[kind], n,
                   star_discrepancy(x, y, n), mind, gap * n, ext);
        }
    }
    printf("max |mean| %.3e\n", worst_mean);
    return 0;
}
