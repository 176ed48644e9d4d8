<!--
  arm6.xml - a compact six-axis industrial arm with a parallel gripper and a block.

  This is a teaching model built from the link parameters used in the book's
  kinematics chapter. It is NOT the manufacturer's CAD model: the shapes are
  simple capsules, cylinders and boxes, and every value the chapter does not
  give (base height, J1/J4/J5/J6 limits, flange length, masses, inertias,
  gripper size) is a plausible choice documented next to the value below.

  Units: metres, kilograms, radians (compiler angle="radian").
  World frame: Z up; the arm stands at the origin and its "front" (the way the
  forearm points at the zero pose) is world -X.

  Zero pose (all q = 0): the upper arm stands vertical and the forearm points
  horizontally along -X, a little above the elbow axis.
    J2 axis (shoulder) ........ world (0, 0, 0.32)
    J3 axis (elbow) ........... world (0, 0, 0.58)          0.26 m above J2
    wrist centre (J4,J5,J6) ... world (-0.28, 0, 0.61)      elbow + (-0.28, 0, 0.03)
    flange face ............... world (-0.35, 0, 0.61)      0.07 m beyond the wrist centre
    TCP site "end_effector" ... world (-0.395, 0, 0.61)     between the finger pads

  Kinematic tree (body : joint, axis in the body frame):
    base         : (fixed to the world)   pedestal
    link1        : j1 hinge +Z            turret (base rotation)
    link2        : j2 hinge +Y            upper arm (shoulder pitch)
    link3        : j3 hinge +Y            elbow housing + inner forearm
    link4        : j4 hinge +X            outer forearm (forearm roll), origin = wrist centre
    link5        : j5 hinge +Y            wrist housing (wrist pitch), origin = wrist centre
    link6        : j6 hinge +X            flange + gripper palm (tool roll), origin = wrist centre
    finger_left  : finger_left  slide +Y  (opens towards +Y of link6)
    finger_right : finger_right slide -Y  (opens towards -Y of link6)
    block        : block_free free joint  the 4 cm cube to pick up
  J4, J5 and J6 all pass through the wrist centre (a spherical wrist).
  Body and joint names live in separate MuJoCo namespaces, so each finger body
  shares its name with its slide joint.

  Sizes of the state: nq = 6 hinges + 2 slides + 7 (free joint) = 15,
                      nv = 6 + 2 + 6 = 14.
  Arm bodies use gravcomp="1" (gravity compensation) so the arm holds a pose in
  simulation; position actuators are provided for all eight joints (nu = 8).

  Rendering is kept cheap for CPU (software/EGL) rendering: no shadow maps, no
  multisampling, no reflections, no skybox, only primitive shapes.
-->
<mujoco model="arm6">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" gravity="0 0 -9.81"/>

  <visual>
    <quality shadowsize="0" offsamples="0"/>
    <headlight ambient="0.35 0.35 0.35" diffuse="0.45 0.45 0.45" specular="0.1 0.1 0.1"/>
    <global offwidth="640" offheight="480"/>
  </visual>

  <default>
    <joint type="hinge" limited="true" damping="0.5" armature="0.01"/>
    <geom condim="3" friction="1 0.005 0.0001"/>
    <position kp="60" forcelimited="false"/>
    <default class="finger">
      <joint type="slide" damping="2" armature="0.001"/>
      <geom type="box" condim="4" friction="1.5 0.01 0.001" material="finger"/>
      <position kp="200"/>
    </default>
  </default>

  <asset>
    <texture name="floor_tex" type="2d" builtin="checker" width="256" height="256"
             rgb1="0.82 0.83 0.85" rgb2="0.74 0.75 0.77"/>
    <material name="floor"  texture="floor_tex" texrepeat="6 6" reflectance="0"/>
    <material name="wall"   rgba="0.93 0.94 0.96 1"/>
    <material name="base"   rgba="0.25 0.25 0.27 1"/>  <!-- dark grey -->
    <material name="link1"  rgba="0.95 0.55 0.10 1"/>  <!-- orange -->
    <material name="link2"  rgba="0.20 0.45 0.90 1"/>  <!-- blue -->
    <material name="link3"  rgba="0.20 0.72 0.30 1"/>  <!-- green -->
    <material name="link4"  rgba="0.62 0.36 0.82 1"/>  <!-- purple -->
    <material name="link5"  rgba="0.96 0.80 0.15 1"/>  <!-- yellow -->
    <material name="link6"  rgba="0.25 0.80 0.85 1"/>  <!-- cyan -->
    <material name="finger" rgba="0.12 0.12 0.12 1"/>  <!-- near black -->
    <material name="block"  rgba="0.85 0.25 0.25 1"/>  <!-- red -->
  </asset>

  <worldbody>
    <light name="key" pos="-0.6 -0.8 2.0" dir="0.3 0.4 -1" directional="true"
           castshadow="false" diffuse="0.55 0.55 0.55"/>

    <!-- Side view: looks along +Y, image right = +X, image up = +Z (same convention
         as the planar models), so the arm reaches to the left of the picture. It frames
         x in about [-0.98, 0.68] and z in about [-0.15, 1.09]: the arm in any pose, with a
         margin above its highest reach (1.0 m). -->
    <camera name="side" pos="-0.15 -1.5 0.47" xyaxes="1 0 0 0 0 1" fovy="45"/>
    <!-- Oblique view from the front-left, above the shoulder height. -->
    <camera name="iso" pos="-1.15 -1.05 1.0"
            xyaxes="0.7071 -0.7071 0 0.2495 0.2495 0.9357" fovy="45"/>

    <geom name="floor" type="plane" size="2 2 0.05" material="floor"/>
    <!-- Two plain backdrop walls behind the arm (visual only: they never collide),
         so that the cameras see a light background instead of black. -->
    <geom name="wall_back" type="plane" pos="0 1.4 1.0" zaxis="0 -1 0" size="2 2 0.05"
          material="wall" contype="0" conaffinity="0"/>
    <geom name="wall_side" type="plane" pos="1.4 0 1.0" zaxis="-1 0 0" size="2 2 0.05"
          material="wall" contype="0" conaffinity="0"/>

    <!-- Fixed pedestal: 0.10 m tall (chosen), radius 0.09 m. -->
    <body name="base" pos="0 0 0">
      <inertial pos="0 0 0.05" mass="3.0" diaginertia="0.0086 0.0086 0.0122"/>
      <geom name="base_geom" type="cylinder" fromto="0 0 0 0 0 0.10" size="0.09" material="base"/>

      <!-- Turret on top of the pedestal. J1 is the vertical axis through the origin.
           J1 range +-170 deg (chosen; typical for this class of arm). -->
      <body name="link1" pos="0 0 0.10" gravcomp="1">
        <joint name="j1" axis="0 0 1" range="-2.96706 2.96706"/>
        <inertial pos="0 0 0.10" mass="1.2" diaginertia="0.0063 0.0063 0.0029"/>  <!-- 1.2 kg (chosen) -->
        <geom name="link1_geom" type="cylinder" fromto="0 0 0 0 0 0.22" size="0.07" material="link1"/>

        <!-- Shoulder. J2 axis 0.22 m above the turret base, i.e. 0.32 m above the
             floor (chosen for a compact arm); no horizontal J1-J2 offset (chosen).
             J2 range -155 .. +67 deg (from the chapter). -->
        <body name="link2" pos="0 0 0.22" gravcomp="1">
          <joint name="j2" axis="0 1 0" range="-2.70526 1.16937"/>
          <inertial pos="0 0 0.13" mass="1.0" diaginertia="0.0080 0.0080 0.0010"/>  <!-- 1.0 kg (chosen) -->
          <geom name="link2_hub" type="cylinder" size="0.055 0.05" zaxis="0 1 0" material="link2"/>
          <geom name="link2_geom" type="capsule" fromto="0 0 0 0 0 0.26" size="0.04" material="link2"/>

          <!-- Elbow. J3 axis 0.26 m above J2 along the upper arm (from the chapter).
               J3 range -63 .. +193 deg (from the chapter). -->
          <body name="link3" pos="0 0 0.26" gravcomp="1">
            <joint name="j3" axis="0 1 0" range="-1.09956 3.36849"/>
            <inertial pos="-0.03 0 0.03" mass="0.7" diaginertia="0.0006 0.0031 0.0031"/>  <!-- 0.7 kg (chosen) -->
            <geom name="link3_hub" type="cylinder" size="0.05 0.05" zaxis="0 1 0" material="link3"/>
            <geom name="link3_motor" type="cylinder" fromto="0 0 0.03 0.07 0 0.03" size="0.035" material="link3"/>
            <geom name="link3_geom" type="capsule" fromto="0 0 0.03 -0.12 0 0.03" size="0.038" material="link3"/>

            <!-- Wrist centre: (-0.28, 0, 0.03) from the elbow axis in the link3 frame
                 (from the chapter). J4 rolls about the forearm direction (+X here).
                 J4 range +-190 deg (chosen). -->
            <body name="link4" pos="-0.28 0 0.03" gravcomp="1">
              <joint name="j4" axis="1 0 0" range="-3.31613 3.31613"/>
              <inertial pos="0.10 0 0" mass="0.35" diaginertia="0.00018 0.00066 0.00066"/>  <!-- 0.35 kg (chosen) -->
              <geom name="link4_geom" type="capsule" fromto="0.16 0 0 0.05 0 0" size="0.032" material="link4"/>

              <!-- Wrist pitch J5 through the wrist centre. Range +-135 deg (chosen). -->
              <body name="link5" pos="0 0 0" gravcomp="1">
                <joint name="j5" axis="0 1 0" range="-2.35619 2.35619"/>
                <inertial pos="0 0 0" mass="0.25" diaginertia="0.00018 0.00015 0.00018"/>  <!-- 0.25 kg (chosen) -->
                <geom name="link5_geom" type="cylinder" size="0.035 0.035" zaxis="0 1 0" material="link5"/>

                <!-- Tool roll J6 through the wrist centre. Range +-360 deg (chosen).
                     The tool points along -X of this body. Flange face 0.07 m from
                     the wrist centre (chosen); the gripper palm is bolted to it. -->
                <body name="link6" pos="0 0 0" gravcomp="1">
                  <joint name="j6" axis="1 0 0" range="-6.28319 6.28319"/>
                  <inertial pos="-0.07 0 0" mass="0.25" diaginertia="0.00020 0.00009 0.00022"/>  <!-- flange + palm, 0.25 kg (chosen) -->
                  <geom name="link6_neck" type="cylinder" fromto="-0.03 0 0 -0.05 0 0" size="0.024" material="link6"/>
                  <geom name="link6_flange" type="cylinder" fromto="-0.05 0 0 -0.07 0 0" size="0.034" material="link6"/>
                  <geom name="gripper_palm" type="box" pos="-0.08 0 0" size="0.01 0.045 0.018" material="link6"/>

                  <!-- Tool centre point: midway between the finger pads, 0.045 m beyond
                       the flange face (0.115 m from the wrist centre). -->
                  <site name="end_effector" pos="-0.115 0 0" size="0.006" rgba="1 0.1 0.1 1"/>

                  <!-- Two fingers, each 5 cm long (x), 1.2 cm thick (y), 2.4 cm tall (z).
                       They slide perpendicular to the tool direction, along +-Y of link6:
                       q = 0 closed (inner faces touch at y = 0), q = 0.03 fully open
                       (6 cm gap, enough for the 4 cm block). 0.03 kg each (chosen). -->
                  <body name="finger_left" pos="-0.115 0.006 0" gravcomp="1">
                    <joint name="finger_left" class="finger" axis="0 1 0" range="0 0.03"/>
                    <inertial pos="0 0 0" mass="0.03" diaginertia="2e-6 8e-6 7e-6"/>
                    <geom name="finger_left_pad" class="finger" size="0.025 0.006 0.012"/>
                  </body>
                  <body name="finger_right" pos="-0.115 -0.006 0" gravcomp="1">
                    <joint name="finger_right" class="finger" axis="0 -1 0" range="0 0.03"/>
                    <inertial pos="0 0 0" mass="0.03" diaginertia="2e-6 8e-6 7e-6"/>
                    <geom name="finger_right_pad" class="finger" size="0.025 0.006 0.012"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>

    <!-- A 4 cm cube resting on the floor in front of the arm (the arm's front is -X),
         0.35 m from the J1 axis: reachable from above with the tool pointing down. -->
    <body name="block" pos="-0.35 0 0.02">
      <freejoint name="block_free"/>
      <geom name="block_geom" type="box" size="0.02 0.02 0.02" mass="0.05" material="block"
            condim="4" friction="1.5 0.01 0.001"/>
    </body>
  </worldbody>

  <contact>
    <!-- The three wrist bodies share one centre; links that are not parent and child
         still overlap there, so their mutual contacts are switched off. -->
    <exclude body1="link4" body2="link6"/>
    <exclude body1="link5" body2="finger_left"/>
    <exclude body1="link5" body2="finger_right"/>
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>

  <keyframe>
    <!-- Named poses the chapters start from: q of j1..j6 (rad), then the fingers (m) and the
         block's free joint (position m, quaternion w x y z); ctrl holds the servos there. -->
    <!-- Chapter 1's explorer starts here: shoulder and wrist bent, the tool pointing down and out. -->
    <key name="home" qpos="0 -0.3490658503988659 0.17453292519943295 0 -0.6981317007977318 0 0 0 -0.35 0 0.02 1.0 0 0 0" ctrl="0 -0.3490658503988659 0.17453292519943295 0 -0.6981317007977318 0 0 0"/>
    <!-- Chapter 2: hovering near the pick point (-0.18, -0.30, 0.02) m in the base frame. -->
    <key name="hover" qpos="1.0297442586766545 -0.3490658503988659 -0.17453292519943295 0 -1.0471975511965976 0 0 0 -0.35 0 0.02 1.0 0 0 0" ctrl="1.0297442586766545 -0.3490658503988659 -0.17453292519943295 0 -1.0471975511965976 0 0 0"/>
    <!-- Chapter 6: elbow bent, clear of every singularity, for the Jacobian's columns. -->
    <key name="ready" qpos="0 -0.3490658503988659 0.6981317007977318 0 -0.8726646259971648 0 0 0 -0.35 0 0.02 1.0 0 0 0" ctrl="0 -0.3490658503988659 0.6981317007977318 0 -0.8726646259971648 0 0 0"/>
    <!-- Chapter 8: where the iterative solver's demos start. -->
    <key name="ik_start" qpos="0 -0.3 -0.2 0 -1.07 0 0 0 -0.35 0 0.02 1.0 0 0 0" ctrl="0 -0.3 -0.2 0 -1.07 0 0 0"/>
  </keyframe>

  <actuator>
    <!-- Joint position servos; the control ranges equal the joint ranges. -->
    <position name="j1" joint="j1" ctrlrange="-2.96706 2.96706"/>
    <position name="j2" joint="j2" ctrlrange="-2.70526 1.16937"/>
    <position name="j3" joint="j3" ctrlrange="-1.09956 3.36849"/>
    <position name="j4" joint="j4" ctrlrange="-3.31613 3.31613" kp="20"/>
    <position name="j5" joint="j5" ctrlrange="-2.35619 2.35619" kp="20"/>
    <position name="j6" joint="j6" ctrlrange="-6.28319 6.28319" kp="10"/>
    <position name="finger_left" joint="finger_left" class="finger" ctrlrange="0 0.03"/>
    <position name="finger_right" joint="finger_right" class="finger" ctrlrange="0 0.03"/>
  </actuator>
</mujoco>
