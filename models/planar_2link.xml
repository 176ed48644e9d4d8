<!--
  planar_2link.xml - a two-link planar arm (upper arm 0.3 m, forearm 0.25 m).

  World frame: Z points up. Both hinges turn about +Y, so the arm moves in the
  XZ plane. With q = (0, 0) the arm points straight up and the "tip" site is at
  (0, 0, 0.55). Forward kinematics:
    x = 0.3 sin(q1) + 0.25 sin(q1 + q2)
    z = 0.3 cos(q1) + 0.25 cos(q1 + q2)
  Both joints are limited to (almost) a full turn, so the reachable workspace is
  the annulus 0.05 m <= r <= 0.55 m around the shoulder.

  Angles in radians. No floor; cheap rendering (no shadows, no multisampling).
-->
<mujoco model="planar_2link">
  <compiler angle="radian" autolimits="true"/>
  <option gravity="0 0 -9.81"/>

  <visual>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.5 0.5 0.5" specular="0.1 0.1 0.1"/>
    <global offwidth="640" offheight="480"/>
  </visual>

  <default>
    <joint type="hinge" axis="0 1 0" limited="true" damping="0.05"/>
    <geom type="capsule" size="0.035" contype="0" conaffinity="0"/>
  </default>

  <asset>
    <material name="pedestal" rgba="0.30 0.30 0.32 1"/>
    <material name="upper"    rgba="0.20 0.45 0.90 1"/>  <!-- blue -->
    <material name="fore"     rgba="0.20 0.75 0.30 1"/>  <!-- green -->
    <!-- A 10 cm grid on the backdrop gives the picture a scale: each square is 0.1 m. -->
    <texture name="grid" type="2d" builtin="checker" width="64" height="64" rgb1="0.95 0.96 0.97"
             rgb2="0.95 0.96 0.97" mark="edge" markrgb="0.72 0.75 0.80"/>
    <material name="backdrop" texture="grid" texrepeat="30 30" rgba="1 1 1 1"/>
    <material name="hub"      rgba="0.35 0.35 0.38 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0 -2 2" dir="0 1 -1" directional="true" castshadow="false"
           diffuse="0.6 0.6 0.6"/>
    <!-- Looks along +Y: image right = +X, image up = +Z; frames the 0.55 m reach circle. -->
    <camera name="side" pos="0 -1.55 0" xyaxes="1 0 0 0 0 1" fovy="45"/>

    <!-- Plain light backdrop behind the XZ plane (visual only, nothing collides here). -->
    <geom name="backdrop" type="plane" pos="0 0.4 0" zaxis="0 -1 0" size="3 3 0.1" material="backdrop"/>

    <geom name="pedestal" type="cylinder" pos="0 0 -0.035" size="0.05 0.03" material="pedestal"/>

    <body name="upper_arm" pos="0 0 0">
      <joint name="shoulder" range="-3.14159 3.14159"/>
      <inertial pos="0 0 0.15" mass="0.4" diaginertia="0.003 0.003 0.0002"/>
      <geom name="shoulder_hub" type="cylinder" size="0.04 0.03" zaxis="0 1 0" material="hub"/>
      <geom name="upper_arm_geom" fromto="0 0 0 0 0 0.3" material="upper"/>

      <body name="forearm" pos="0 0 0.3">
        <joint name="elbow" range="-3.14159 3.14159"/>
        <inertial pos="0 0 0.125" mass="0.3" diaginertia="0.0016 0.0016 0.0001"/>
        <geom name="elbow_hub" type="cylinder" size="0.035 0.03" zaxis="0 1 0" material="hub"/>
        <geom name="forearm_geom" fromto="0 0 0 0 0 0.25" material="fore"/>
        <site name="tip" pos="0 0 0.25" size="0.03" rgba="0.9 0.1 0.1 1"/>
      </body>
    </body>
  </worldbody>
</mujoco>
