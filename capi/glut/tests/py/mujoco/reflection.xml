<!-- Reflections: a floor material with reflectance; MuJoCo marks the floor in the stencil
     buffer, draws the scene mirrored through the floor plane (a reflected modelview, glFrontFace
     swapped, a clip plane) where the stencil is set, then blends the floor over it. No
     shadows, no multisampling: stencil, clip planes and blending (capi/glut/tests/mujoco.rs). -->
<mujoco model="reflection">
  <visual>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1=".2 .3 .4" rgb2=".1 .15 .2" width="64" height="64"/>
    <material name="mirror" texture="checker" texrepeat="3 3" reflectance=".4"/>
  </asset>
  <worldbody>
    <light pos="0 -1 3" dir="0 .3 -1" castshadow="false"/>
    <camera name="cam" pos="0 -3 1.4" zaxis="0 -3 1.6" fovy="50"/>
    <geom type="plane" size="2.5 2.5 .1" material="mirror"/>
    <body pos="0 0 .6">
      <freejoint/>
      <geom type="box" size=".2 .3 .25" euler="30 20 0" rgba=".9 .4 .1 1"/>
    </body>
    <geom type="sphere" pos="-.8 .4 .45" size=".25" rgba=".3 .8 .4 1"/>
    <geom type="capsule" pos=".8 .4 .5" size=".1 .3" euler="40 0 0" rgba=".6 .3 .9 1"/>
  </worldbody>
</mujoco>
