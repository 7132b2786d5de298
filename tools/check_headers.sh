#!/bin/sh
# Compile a small program that includes include/GL/gl.h, include/GL/osmesa.h and
# include/GL/glemu_glx.h
# with every available compiler in strict mode:
#   C:   gcc, clang   -std=c89    -pedantic -Wall -Wextra -Werror
#   C++: g++, clang++ -std=c++98  -pedantic -Wall -Wextra -Werror
# gcc, clang and g++ are required; clang++ is used when present.
# Exits non-zero if any compiler is missing (among the required) or fails.
set -u

ROOT=$(cd "$(dirname "$0")/.." && pwd)
INC="$ROOT/include"
TMP=$(mktemp -d "${TMPDIR:-/tmp}/glemu-check-headers.XXXXXX") || exit 1
trap 'rm -rf "$TMP"' EXIT INT TERM

cat > "$TMP/t.c" <<'SRC'
#include <GL/gl.h>
#include <GL/osmesa.h>
#include <GL/glemu_glx.h>
#include <GL/gl.h> /* the include guard must make a second inclusion harmless */
#include <GL/glemu_glx.h>

/* Compile-time checks: a negative array size is an error. */
typedef char check_glenum_size[sizeof(GLenum) == 4 ? 1 : -1];
typedef char check_glboolean_size[sizeof(GLboolean) == 1 ? 1 : -1];
typedef char check_glsizeiptr_size[sizeof(GLsizeiptr) == sizeof(void *) ? 1 : -1];
typedef char check_glintptr_size[sizeof(GLintptr) == sizeof(void *) ? 1 : -1];
typedef char check_values[(GL_TRIANGLES == 0x0004 && GL_TEXTURE_CUBE_MAP == 0x8513 &&
                           GL_TEXTURE_CUBE_MAP_EXT == GL_TEXTURE_CUBE_MAP &&
                           GL_TEXTURE_CUBE_MAP_ARB == GL_TEXTURE_CUBE_MAP &&
                           OSMESA_RGBA == GL_RGBA && OSMESA_BGRA == 0x1 &&
                           OSMESA_MAJOR_VERSION == 11) ? 1 : -1];

int main(void)
{
    /* Take the address of a few declared functions so their prototypes are used. */
    void (GLAPIENTRY *tex)(GLenum, GLint, GLint, GLsizei, GLsizei, GLint, GLenum,
                           GLenum, const void *) = glTexImage2D;
    OSMesaContext (GLAPIENTRY *create)(GLenum, OSMesaContext) = OSMesaCreateContext;
    GLboolean (GLAPIENTRY *make)(OSMesaContext, void *, GLenum, GLsizei, GLsizei) = OSMesaMakeCurrent;
    void (GLAPIENTRY *shader)(GLuint, GLsizei, const GLchar *const *, const GLint *) = glShaderSource;
    void (GLAPIENTRY *mt)(GLenum, GLfloat, GLfloat) = glMultiTexCoord2fARB;
    OSMESAproc p = 0;
    GLEMUglxproc (GLAPIENTRY *glx)(const GLubyte *) = glXGetProcAddressARB;
    (void)glx;
    (void)tex; (void)create; (void)make; (void)shader; (void)mt; (void)p;
    return 0;
}
SRC
cp "$TMP/t.c" "$TMP/t.cpp"

FLAGS="-pedantic -Wall -Wextra -Werror -I$INC"
status=0

run() {
    # $1 = compiler, $2 = standard flag, $3 = source; $4 = "optional" to skip if absent
    if ! command -v "$1" >/dev/null 2>&1; then
        if [ "${4:-}" = optional ]; then
            echo "skip: $1 not installed"
            return
        fi
        echo "FAIL: $1 not installed"
        status=1
        return
    fi
    # shellcheck disable=SC2086
    if "$1" $2 $FLAGS -c "$3" -o "$TMP/out.o"; then
        echo "ok:   $1 $2"
    else
        echo "FAIL: $1 $2 $FLAGS"
        status=1
    fi
}

run gcc     -std=c89    "$TMP/t.c"
run clang   -std=c89    "$TMP/t.c"
run g++     -std=c++98  "$TMP/t.cpp"
run clang++ -std=c++98  "$TMP/t.cpp" optional

exit $status
