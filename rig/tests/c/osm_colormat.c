/* osm_colormat.c: when does glEnable(GL_COLOR_MATERIAL) make the tracked material parameter
 * the current colour (GL 2.1 §2.14.3)? Each case starts a fresh context with one white light
 * along +Z and no ambient, runs a short command sequence, then prints GL_DIFFUSE of the front
 * material (glGetMaterialfv) and the red, green, blue of a lit quad facing the light (its
 * colour is the diffuse material's). Cases: "name: diffuse r g b; pixel r g b".
 * rig/tests/color_material.rs runs it on Mesa and on glemu. */
#include <GL/osmesa.h>
#include <GL/gl.h>
#include <stdio.h>
#include <string.h>

#define SIZE 8
static unsigned char buffer[SIZE * SIZE * 4];
static const GLfloat grey[4] = { 0.5f, 0.5f, 0.5f, 1.0f };

static void quad(void)
{
    glBegin(GL_QUADS);
    glNormal3f(0.0f, 0.0f, 1.0f);
    glVertex2f(-1.0f, -1.0f);
    glVertex2f(1.0f, -1.0f);
    glVertex2f(1.0f, 1.0f);
    glVertex2f(-1.0f, 1.0f);
    glEnd();
}

static OSMesaContext begin(void)
{
    static const GLfloat light_dir[4] = { 0.0f, 0.0f, 1.0f, 0.0f };
    static const GLfloat no_ambient[4] = { 0.0f, 0.0f, 0.0f, 1.0f };
    OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, NULL);
    if (!ctx || !OSMesaMakeCurrent(ctx, buffer, GL_UNSIGNED_BYTE, SIZE, SIZE))
        return NULL;
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, no_ambient);
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir);
    glEnable(GL_LIGHTING);
    glEnable(GL_LIGHT0);
    return ctx;
}

static void report(const char *name, OSMesaContext ctx)
{
    GLfloat m[4];
    const unsigned char *p = buffer + ((SIZE / 2) * SIZE + SIZE / 2) * 4;
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    glClear(GL_COLOR_BUFFER_BIT);
    quad();
    glFinish();
    printf("%s: diffuse %.3f %.3f %.3f; pixel %d %d %d; error 0x%x\n", name, m[0], m[1], m[2], p[0], p[1], p[2], glGetError());
    OSMesaDestroyContext(ctx);
}

int main(void)
{
    GLfloat m[4];
    OSMesaContext ctx = begin();
    if (!ctx)
        return 1;
    fprintf(stderr, "renderer: %s\n", (const char *)glGetString(GL_RENDERER));
    OSMesaDestroyContext(ctx);

    /* The Red Book's colormat.c order: material, glColorMaterial, enable; current colour white. */
    ctx = begin();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("material_then_enable", ctx);

    /* The same with a query between: a glGet must not change what is drawn (§6.1). */
    ctx = begin();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glGetMaterialfv(GL_FRONT, GL_DIFFUSE, m);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("material_query_then_enable", ctx);

    /* The same with a primitive drawn between. */
    ctx = begin();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    quad();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("material_draw_then_enable", ctx);

    /* A green current colour set before the material, then after it. */
    ctx = begin();
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("green_material_then_enable", ctx);

    ctx = begin();
    glMaterialfv(GL_FRONT, GL_DIFFUSE, grey);
    glColor4f(0.0f, 1.0f, 0.0f, 1.0f);
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    report("material_green_then_enable", ctx);

    /* Enabled first: glColor is tracked; disabling keeps the last tracked value. */
    ctx = begin();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    report("enabled_then_colour", ctx);

    ctx = begin();
    glColorMaterial(GL_FRONT, GL_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glColor4f(0.25f, 0.5f, 0.75f, 1.0f);
    glDisable(GL_COLOR_MATERIAL);
    glColor4f(1.0f, 0.0f, 0.0f, 1.0f);
    report("tracked_then_disabled", ctx);
    return 0;
}
