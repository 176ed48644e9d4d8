<!--
  planar_3link.xml - the three-link planar teaching arm.

  World frame: Z points up. All three hinges turn about the world +Y axis, so the
  arm moves in the XZ plane. Each link is 0.3 m long; with q = (0, 0, 0) the arm
  stands straight up and the "tip" site is at (0, 0, 0.9).

  Bodies / joints (parent -> child):
    base  (hinge j1, at the origin)       carries link segment 1
    link1 (hinge j2, 0.3 m above base)    carries link segment 2
    link2 (hinge j3, 0.3 m above link1)   carries link segment 3 and site "tip"

  Forward kinematics with this sign convention (rotation about +Y takes +Z to +X):
    x = 0.3 (sin q1 + sin(q1+q2) + sin(q1+q2+q3))
    z = 0.3 (cos q1 + cos(q1+q2) + cos(q1+q2+q3))

  All angles in radians. No floor: the arm may point downwards.
  Rendering is kept cheap: no shadows, no multisampling, no textures.
-->
<mujoco model="planar_3link">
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
    <material name="seg1"     rgba="0.95 0.55 0.10 1"/>  <!-- orange -->
    <material name="seg2"     rgba="0.20 0.45 0.90 1"/>  <!-- blue -->
    <material name="seg3"     rgba="0.20 0.75 0.30 1"/>  <!-- green -->
    <!-- A 10 cm grid on the backdrop gives the picture a scale: each square is 0.1 m. -->
    <texture name="grid" type="2d" builtin="checker" width="64" height="64" rgb1="0.95 0.96 0.97"
             rgb2="0.95 0.96 0.97" mark="edge" markrgb="0.72 0.75 0.80"/>
    <material name="backdrop" texture="grid" texrepeat="30 30" rgba="1 1 1 1"/>
    <material name="hub"      rgba="0.35 0.35 0.38 1"/>  <!-- joint markers -->
    <material name="tipmark"  rgba="0.90 0.10 0.10 1"/>
  </asset>

  <worldbody>
    <light name="key" pos="0 -2 2" dir="0 1 -1" directional="true" castshadow="false"
           diffuse="0.6 0.6 0.6"/>
    <!-- Looks along +Y at the XZ plane: image right = +X, image up = +Z.
         Frames the full reach circle (radius 0.9 m) around the origin. -->
    <camera name="side" pos="0 -2.45 0" xyaxes="1 0 0 0 0 1" fovy="45"/>

    <!-- Static pedestal under the first joint (a short cylinder). -->
    <!-- Plain light backdrop behind the XZ plane (visual only, nothing collides here). -->
    <geom name="backdrop" type="plane" pos="0 0.4 0" zaxis="0 -1 0" size="3 3 0.1" material="backdrop"/>

    <geom name="pedestal" type="cylinder" pos="0 0 -0.035" size="0.06 0.03" material="pedestal"/>

    <body name="base" pos="0 0 0">
      <joint name="j1" range="-3.14 3.14"/>
      <inertial pos="0 0 0.15" mass="0.5" diaginertia="0.004 0.004 0.0002"/>
      <geom name="j1_hub" type="cylinder" size="0.04 0.03" zaxis="0 1 0" material="hub"/>
      <geom name="link1_geom" fromto="0 0 0 0 0 0.3" material="seg1"/>

      <body name="link1" pos="0 0 0.3">
        <joint name="j2" range="-2.7 1.17"/>
        <inertial pos="0 0 0.15" mass="0.4" diaginertia="0.003 0.003 0.0002"/>
        <geom name="j2_hub" type="cylinder" size="0.035 0.03" zaxis="0 1 0" material="hub"/>
        <geom name="link2_geom" fromto="0 0 0 0 0 0.3" material="seg2"/>

        <body name="link2" pos="0 0 0.3">
          <joint name="j3" range="-1.1 3.36"/>
          <inertial pos="0 0 0.15" mass="0.3" diaginertia="0.0025 0.0025 0.0001"/>
          <geom name="j3_hub" type="cylinder" size="0.03 0.03" zaxis="0 1 0" material="hub"/>
          <geom name="link3_geom" fromto="0 0 0 0 0 0.3" material="seg3"/>
          <site name="tip" pos="0 0 0.3" size="0.03" rgba="0.9 0.1 0.1 1"/>
        </body>
      </body>
    </body>
  </worldbody>
  <keyframe>
    <!-- Named poses the chapters use: q of j1, j2, j3 (rad). -->
    <!-- Chapters 6 and 7: a bent pose away from every singularity. -->
    <key name="bent" qpos="0.4 -0.6 0.3"/>
    <!-- Chapter 9: folded back, where the self-motion has room in both directions. -->
    <key name="folded" qpos="0.2 -1.4 1.9"/>
  </keyframe>
</mujoco>
