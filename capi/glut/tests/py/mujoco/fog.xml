<!-- Fog: linear GL fog from MuJoCo's map fogstart/fogend (times the model extent) in the
     colour rgba/fog, over a long row of boxes receding from the camera; the script turns the
     scene's mjRND_FOG flag on. No shadows, no multisampling (capi/glut/tests/mujoco.rs). -->
<mujoco model="fog">
  <visual>
    <quality shadowsize="0" offsamples="0"/>
    <map fogstart=".3" fogend="1.2"/>
    <rgba fog=".6 .65 .7 1"/>
  </visual>
  <asset>
    <texture name="checker" type="2d" builtin="checker" rgb1=".6 .5 .4" rgb2=".3 .25 .2" width="64" height="64"/>
    <material name="floor" texture="checker" texrepeat="10 10"/>
  </asset>
  <worldbody>
    <light pos="0 0 5" dir="0 0 -1" castshadow="false"/>
    <camera name="cam" pos="0 -6 1" zaxis="0 -3 .8" fovy="50"/>
    <geom type="plane" size="8 8 .1" material="floor"/>
    <replicate count="8" offset="0 1.6 0">
      <geom type="box" pos="-.9 -4 .3" size=".3 .3 .3" rgba=".2 .4 .9 1"/>
      <geom type="sphere" pos=".9 -4 .3" size=".3" rgba=".9 .3 .2 1"/>
    </replicate>
  </worldbody>
</mujoco>
