"""Render through PyOpenGL's osmesa platform, as a PyOpenGL program does headless.

    PYOPENGL_PLATFORM=osmesa python pyopengl_osmesa.py OUT [fonts]

PyOpenGL loads libOSMesa.so and takes every gl* function from it; GLUT's font handles are
the data symbols of libglut.so. Draws a lit smooth triangle, a textured quad and a blended
one into a 64x64 RGBA buffer, writes glReadPixels' bytes to OUT, and prints the renderer on
stderr; with "fonts", also the width of 'A' in GLUT_BITMAP_9_BY_15 (freeglut refuses that
before glutInit, which needs a display; a headless GLUT answers).

Written for glemu's tests (capi/glut/tests/pyopengl.rs).
"""
import ctypes
import os
import sys

os.environ["PYOPENGL_PLATFORM"] = "osmesa"
from OpenGL import GL, GLUT, osmesa  # noqa: E402

W = H = 64
ctx = osmesa.OSMesaCreateContextExt(osmesa.OSMESA_RGBA, 24, 0, 0, None)
buf = (ctypes.c_ubyte * (W * H * 4))()
if not osmesa.OSMesaMakeCurrent(ctx, buf, GL.GL_UNSIGNED_BYTE, W, H):
    sys.exit("OSMesaMakeCurrent failed")
sys.stderr.write("renderer: %s\n" % GL.glGetString(GL.GL_RENDERER).decode())
sys.stderr.write("version: %s\n" % GL.glGetString(GL.GL_VERSION).decode())

GL.glClearColor(0.1, 0.2, 0.3, 1.0)
GL.glClear(GL.GL_COLOR_BUFFER_BIT | GL.GL_DEPTH_BUFFER_BIT)
GL.glEnable(GL.GL_DEPTH_TEST)
GL.glEnable(GL.GL_LIGHTING)
GL.glEnable(GL.GL_LIGHT0)
GL.glLightfv(GL.GL_LIGHT0, GL.GL_POSITION, (0.5, 1.0, 2.0, 0.0))
GL.glMaterialfv(GL.GL_FRONT, GL.GL_DIFFUSE, (0.8, 0.5, 0.2, 1.0))
GL.glBegin(GL.GL_TRIANGLES)
GL.glNormal3f(0.3, 0.4, 0.85)
GL.glVertex3f(-0.9, -0.9, 0.0)
GL.glNormal3f(-0.3, 0.2, 0.9)
GL.glVertex3f(0.9, -0.8, 0.2)
GL.glNormal3f(0.0, -0.5, 0.8)
GL.glVertex3f(0.0, 0.9, -0.3)
GL.glEnd()
GL.glDisable(GL.GL_LIGHTING)

texels = bytes((17 * i) % 256 for i in range(4 * 4 * 3))
tex = GL.glGenTextures(1)
GL.glBindTexture(GL.GL_TEXTURE_2D, tex)
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MIN_FILTER, GL.GL_LINEAR)
GL.glTexParameteri(GL.GL_TEXTURE_2D, GL.GL_TEXTURE_MAG_FILTER, GL.GL_LINEAR)
GL.glTexImage2D(GL.GL_TEXTURE_2D, 0, GL.GL_RGB, 4, 4, 0, GL.GL_RGB, GL.GL_UNSIGNED_BYTE, texels)
GL.glEnable(GL.GL_TEXTURE_2D)
GL.glBegin(GL.GL_QUADS)
for s, t, x, y in ((0, 0, 0.2, 0.2), (1, 0, 0.95, 0.2), (1, 1, 0.95, 0.95), (0, 1, 0.2, 0.95)):
    GL.glTexCoord2f(s, t)
    GL.glVertex3f(x, y, -0.5)
GL.glEnd()
GL.glDisable(GL.GL_TEXTURE_2D)

GL.glEnable(GL.GL_BLEND)
GL.glBlendFunc(GL.GL_SRC_ALPHA, GL.GL_ONE_MINUS_SRC_ALPHA)
GL.glColor4f(0.2, 0.9, 0.4, 0.5)
GL.glRectf(-0.95, 0.3, -0.2, 0.95)
GL.glFinish()

pixels = GL.glReadPixels(0, 0, W, H, GL.GL_RGBA, GL.GL_UNSIGNED_BYTE)
with open(sys.argv[1], "wb") as f:
    f.write(bytes(pixels))
if sys.argv[2:] == ["fonts"] and GLUT.GLUT_BITMAP_9_BY_15 is not None:
    sys.stderr.write("font 9x15 width of A: %d\n" % GLUT.glutBitmapWidth(GLUT.GLUT_BITMAP_9_BY_15, ord("A")))
err = GL.glGetError()
sys.stderr.write("error: 0x%x\n" % err)
osmesa.OSMesaDestroyContext(ctx)
