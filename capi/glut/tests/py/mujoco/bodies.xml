<!-- A few hundred bodies: 320 free bodies (each a box with a sphere on its side) in an 8x8x5
     stack falling onto a textured floor and each other, rendered the way a MuJoCo model is by
     default: one shadow-casting light with MuJoCo's default shadow map size, the default 4x
     multisampled offscreen framebuffer (resolved with glBlitFramebuffer), a reflective floor
     and the skybox (capi/glut/tests/mujoco.rs). -->
<mujoco model="bodies">
  <option timestep=".005"/>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1=".3 .5 .7" rgb2="0 0 0" width="256" height="1536"/>
    <texture name="checker" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .2 .3" width="128" height="128"/>
    <material name="floor" texture="checker" texrepeat="5 5" reflectance=".2"/>
  </asset>
  <worldbody>
    <light pos="1 -1 6" dir="-.2 .2 -1" castshadow="true" cutoff="60"/>
    <camera name="cam" pos="0 -5.5 4" zaxis="0 -5.5 3.6" fovy="50"/>
    <geom type="plane" size="5 5 .1" material="floor"/>
    <replicate count="5" offset="0 0 .45">
      <replicate count="8" offset=".45 0 0">
        <replicate count="8" offset="0 .45 0">
          <body pos="-1.6 -1.6 .4">
            <freejoint/>
            <geom type="box" size=".08 .08 .08" rgba=".8 .3 .2 1"/>
            <geom type="sphere" pos=".13 0 0" size=".06" rgba=".2 .6 .8 1"/>
          </body>
        </replicate>
      </replicate>
    </replicate>
  </worldbody>
</mujoco>
