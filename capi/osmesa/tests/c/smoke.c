/* A C program against the committed headers and the built libOSMesa.so.8: create a
 * context, clear through a direct call and through OSMesaGetProcAddress, glFinish, and
 * print what reached the client buffer. Run by tests/c_program.rs. */
#include <GL/osmesa.h>
#include <stdio.h>

typedef void (GLAPIENTRY *clear_color_fn)(GLfloat, GLfloat, GLfloat, GLfloat);

int main(void)
{
    static unsigned char buf[4 * 3 * 4];
    OSMesaContext ctx;
    clear_color_fn clear_color;
    GLint w = 0, h = 0;

    ctx = OSMesaCreateContextExt(OSMESA_RGBA, 16, 0, 0, NULL);
    if (!ctx)
        return 2;
    if (!OSMesaMakeCurrent(ctx, buf, GL_UNSIGNED_BYTE, 4, 3))
        return 3;
    printf("renderer=%s\n", (const char *)glGetString(GL_RENDERER));
    OSMesaGetIntegerv(OSMESA_WIDTH, &w);
    OSMesaGetIntegerv(OSMESA_HEIGHT, &h);
    printf("size=%dx%d\n", (int)w, (int)h);

    glClearColor(0.0f, 0.0f, 1.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFinish();
    printf("direct=%d,%d,%d,%d\n", buf[0], buf[1], buf[2], buf[3]);

    clear_color = (clear_color_fn)OSMesaGetProcAddress("glClearColor");
    if (!clear_color)
        return 4;
    clear_color(1.0f, 0.0f, 0.0f, 1.0f);
    glClear(GL_COLOR_BUFFER_BIT);
    glFlush();
    printf("proc=%d,%d,%d,%d\n", buf[44], buf[45], buf[46], buf[47]);

    glPassThrough(1.0f); /* feedback: not implemented */
    printf("unsupported=0x%x\n", glGetError());
    printf("error=0x%x\n", glGetError());
    OSMesaDestroyContext(ctx);
    glClear(GL_COLOR_BUFFER_BIT); /* no current context: a no-op */
    printf("done\n");
    return 0;
}
