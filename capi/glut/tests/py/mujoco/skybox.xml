<!-- Skybox: a builtin gradient skybox texture (MuJoCo uploads it as a cube map and draws a
     large textured sphere around the camera with texgen), seen above the horizon of a flat
     ground. No shadows, no multisampling (capi/glut/tests/mujoco.rs). -->
<mujoco model="skybox">
  <visual>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <asset>
    <texture type="skybox" builtin="gradient" rgb1=".4 .6 .9" rgb2=".05 .05 .1" width="256" height="1536"/>
    <texture name="grid" type="2d" builtin="checker" rgb1=".3 .3 .3" rgb2=".4 .4 .4" width="64" height="64" mark="edge" markrgb=".8 .8 .8"/>
    <material name="grid" texture="grid" texrepeat="8 8"/>
  </asset>
  <worldbody>
    <light pos="0 0 4" dir="0 0 -1" castshadow="false"/>
    <camera name="cam" pos="0 -4 .8" zaxis="0 -4 .3" fovy="60"/>
    <geom type="plane" size="10 10 .1" material="grid"/>
    <geom type="ellipsoid" pos="0 0 .5" size=".6 .3 .4" rgba=".9 .5 .2 1"/>
  </worldbody>
</mujoco>
