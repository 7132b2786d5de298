"""Render MuJoCo scenes headless through MUJOCO_GL=osmesa, as a MuJoCo user does.

    python mujoco_render.py OUTDIR SCENE[:WxH] ...

For each scene (capi/glut/tests/py/mujoco/SCENE.xml) this loads the model, makes MuJoCo's own
OSMesa GLContext (mujoco.GLContext: PyOpenGL's osmesa platform, which loads libOSMesa.so from
the library path; libmujoco finds OSMesaGetProcAddress in it and loads every GL function
through it), builds an MjrContext with the offscreen framebuffer, and renders FRAMES frames
from the model's camera "cam", stepping the physics between frames. Each frame is
mjv_updateScene + mjr_render (+ mjr_overlay text for the "text" scene) + mjr_readPixels; its
RGB bytes (bottom row first, as GL reads them) go to OUTDIR/SCENE-<frame>.rgb. On stderr:
"renderer: <GL_RENDERER>", "version: <GL_VERSION>", one "time SCENE FRAME SECONDS" line per
frame (the render and read back, after the GL work finished) and "error SCENE 0x<glGetError>".

Environment: GLEMU_MUJOCO_BASIC=1 sets every model's shadowsize and offsamples to 0 before
the MjrContext is made (no depth textures, no multisampled renderbuffers); FRAMES (default 2)
and STEPS (physics steps between frames, default 60).

Written for glemu's tests (capi/glut/tests/mujoco.rs).
"""
import os
import sys
import time

os.environ["MUJOCO_GL"] = "osmesa"
os.environ["PYOPENGL_PLATFORM"] = "osmesa"
import mujoco  # noqa: E402
import numpy as np  # noqa: E402
from OpenGL import GL  # noqa: E402

HERE = os.path.join(os.path.dirname(os.path.abspath(__file__)), "mujoco")
BASIC = os.environ.get("GLEMU_MUJOCO_BASIC") == "1"
FRAMES = int(os.environ.get("FRAMES", "2"))
STEPS = int(os.environ.get("STEPS", "60"))


def overlay(rect, con):
    """mjr_text, then mjr_overlay in MuJoCo's three fonts in three corners (the "text" scene)."""
    mujoco.mjr_text(mujoco.mjtFont.mjFONT_NORMAL, "mjr_text at (0.4, 0.6)", con, 0.4, 0.6,
                    1.0, 0.9, 0.2)
    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_NORMAL, mujoco.mjtGridPos.mjGRID_TOPLEFT, rect,
                       "glemu\nMuJoCo\nOSMesa", "normal\nfont\ntext", con)
    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_SHADOW, mujoco.mjtGridPos.mjGRID_BOTTOMRIGHT, rect,
                       "Shadow font", "0.125", con)
    mujoco.mjr_overlay(mujoco.mjtFont.mjFONT_BIG, mujoco.mjtGridPos.mjGRID_BOTTOMLEFT, rect,
                       "BIG 42", "", con)


def render_scene(out_dir, name, width, height):
    model = mujoco.MjModel.from_xml_path(os.path.join(HERE, name + ".xml"))
    if BASIC:
        model.vis.quality.shadowsize = 0
        model.vis.quality.offsamples = 0
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    gl = mujoco.GLContext(width, height)
    gl.make_current()
    sys.stderr.write("renderer: %s\n" % GL.glGetString(GL.GL_RENDERER).decode())
    sys.stderr.write("version: %s\n" % GL.glGetString(GL.GL_VERSION).decode())
    # MuJoCo chooses its depth mapping and shadow polygon offset by this extension.
    exts = GL.glGetString(GL.GL_EXTENSIONS).decode().split()
    sys.stderr.write("clip_control: %s\n" % ("GL_ARB_clip_control" in exts))
    con = mujoco.MjrContext(model, mujoco.mjtFontScale.mjFONTSCALE_150)
    mujoco.mjr_setBuffer(mujoco.mjtFramebuffer.mjFB_OFFSCREEN, con)
    scn = mujoco.MjvScene(model, maxgeom=2000)
    scn.flags[mujoco.mjtRndFlag.mjRND_FOG] = name == "fog"
    opt = mujoco.MjvOption()
    cam = mujoco.MjvCamera()
    cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
    cam.fixedcamid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "cam")
    rect = mujoco.MjrRect(0, 0, width, height)
    rgb = np.zeros((height, width, 3), dtype=np.uint8)
    for frame in range(FRAMES):
        if frame:
            for _ in range(STEPS):
                mujoco.mj_step(model, data)
        mujoco.mjv_updateScene(model, data, opt, None, cam, mujoco.mjtCatBit.mjCAT_ALL, scn)
        start = time.perf_counter()
        mujoco.mjr_render(rect, scn, con)
        if name == "text":
            overlay(rect, con)
        mujoco.mjr_readPixels(rgb, None, rect, con)
        sys.stderr.write("time %s %d %.6f\n" % (name, frame, time.perf_counter() - start))
        with open(os.path.join(out_dir, "%s-%d.rgb" % (name, frame)), "wb") as f:
            f.write(rgb.tobytes())
    sys.stderr.write("error %s 0x%x\n" % (name, GL.glGetError()))
    con.free()
    gl.free()


def main():
    out_dir = sys.argv[1]
    for arg in sys.argv[2:]:
        name, _, size = arg.partition(":")
        width, height = (int(v) for v in (size or "320x240").split("x"))
        render_scene(out_dir, name, width, height)


if __name__ == "__main__":
    main()
