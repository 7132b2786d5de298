<!-- Text overlay: the script draws mjr_overlay text in MuJoCo's three fonts (normal, shadow,
     big) over a simple scene. MuJoCo builds its fonts as display lists of glBitmap calls and
     draws them with glRasterPos/glCallLists over blended mjr_rectangle backgrounds. No
     shadows, no multisampling (capi/glut/tests/mujoco.rs). -->
<mujoco model="text">
  <visual>
    <quality shadowsize="0" offsamples="0"/>
  </visual>
  <worldbody>
    <light pos="0 0 3" dir="0 0 -1" castshadow="false"/>
    <camera name="cam" pos="0 -2.5 1.2" zaxis="0 -2.5 1.4" fovy="50"/>
    <geom type="plane" size="2 2 .1" rgba=".3 .35 .4 1"/>
    <geom type="box" pos="0 0 .3" size=".3 .3 .3" rgba=".8 .5 .2 1"/>
  </worldbody>
</mujoco>
