/*
 * check.h -- the in-program checks shared by the example programs.
 *
 * check() prints "check ok: what" or "check FAILED: what" on stderr and counts
 * failures; expect_error() reads glGetError() and checks it is the error the
 * spec gives. A program exits non-zero when failures is not 0, so the tests
 * see a wrong error or query on glemu and on Mesa alike.
 *
 * ISO C89. Include it once, after the GL headers.
 */

#ifndef GLEMU_EXAMPLES_CHECK_H
#define GLEMU_EXAMPLES_CHECK_H

#include <stdio.h>

static int failures = 0;

static void check(int ok, const char *what)
{
    fprintf(stderr, "check %s: %s\n", ok ? "ok" : "FAILED", what);
    if (!ok) {
        failures++;
    }
}

static void expect_error(GLenum want, const char *what)
{
    GLenum got = glGetError();
    if (got != want) {
        fprintf(stderr, "  %s: got 0x%04x, want 0x%04x\n", what, (unsigned) got, (unsigned) want);
    }
    check(got == want, what);
}

#endif
