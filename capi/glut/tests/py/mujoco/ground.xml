<!-- Textured ground: MuJoCo's builtin checker texture on a plane (2-D texture, texrepeat;
     MuJoCo mipmaps it and samples LINEAR_MIPMAP_LINEAR, as glGetTexParameter shows) seen at
     a grazing angle, and a builtin gradient cube map (also LINEAR_MIPMAP_LINEAR) on a box. No
     shadows, no multisampling: this scene is about textures (capi/glut/tests/mujoco.rs). -->
<mujoco model="ground">
  <visual>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient=".3 .3 .3" diffuse=".6 .6 .6"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1=".85 .8 .7" rgb2=".15 .25 .4" width="128" height="128"/>
    <material name="floor" texture="checker" texrepeat="6 6"/>
    <texture name="grad" type="cube" builtin="gradient" rgb1=".9 .3 .1" rgb2=".1 .1 .6" width="64" height="64"/>
    <material name="grad" texture="grad"/>
  </asset>
  <worldbody>
    <light pos="1 -1 3" dir="-.3 .3 -1" castshadow="false"/>
    <camera name="cam" pos="0 -3.2 1.1" zaxis="0 -3.2 1.3" fovy="50"/>
    <geom type="plane" size="4 4 .1" material="floor"/>
    <geom type="box" pos="-.6 0 .3" size=".3 .3 .3" euler="0 0 30" material="grad"/>
    <geom type="sphere" pos=".6 .2 .35" size=".35" rgba=".3 .8 .4 1"/>
    <geom type="capsule" pos="0 .9 .25" size=".15 .5" euler="0 90 20" rgba=".8 .7 .2 1"/>
  </worldbody>
</mujoco>
