<!-- Shadows from two lights: MuJoCo renders a depth map per shadow-casting light into a
     depth texture attached to its shadow framebuffer (GL_DEPTH_COMPONENT texture, compare mode
     COMPARE_R_TO_TEXTURE, texgen EYE_LINEAR and the texture matrix), then one lit pass per
     light with additive blending. MuJoCo's default shadow map size; no multisampling, so the
     scene needs depth textures only (capi/glut/tests/mujoco.rs). -->
<mujoco model="shadows">
  <visual>
    <quality offsamples="0"/>
    <headlight ambient=".15 .15 .15" diffuse="0 0 0" specular="0 0 0"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1=".7 .7 .7" rgb2=".5 .5 .5" width="64" height="64"/>
    <material name="floor" texture="checker" texrepeat="4 4"/>
  </asset>
  <worldbody>
    <light name="key" pos="1.5 -1 3" dir="-.5 .3 -1" diffuse=".6 .55 .5" castshadow="true" cutoff="50"/>
    <light name="fill" pos="-2 -.5 2.5" dir=".7 .2 -1" diffuse=".35 .4 .5" castshadow="true" cutoff="55"/>
    <camera name="cam" pos="0 -3.5 2.2" zaxis="0 -3.5 2.6" fovy="45"/>
    <geom type="plane" size="3 3 .1" material="floor"/>
    <geom type="box" pos="-.5 .2 .35" size=".25 .25 .35" euler="0 0 20" rgba=".8 .3 .2 1"/>
    <geom type="sphere" pos=".5 -.1 .3" size=".3" rgba=".2 .5 .8 1"/>
    <geom type="cylinder" pos="0 .8 .4" size=".15 .4" rgba=".9 .8 .3 1"/>
  </worldbody>
</mujoco>
