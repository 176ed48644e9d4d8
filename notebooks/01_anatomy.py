# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: -all
#     text_representation:
#       extension: .py
#       format_name: percent
#       format_version: '1.3'
#       jupytext_version: 1.19.7
#   kernelspec:
#     display_name: Python 3 (ipykernel)
#     language: python
#     name: python3
# ---

# %% [markdown]
# # 1 · Anatomy of an arm: links, joints and degrees of freedom
#
# **Learning goals.** After this chapter you can
#
# 1. read an MJCF model as a tree of bodies, joints, geoms and sites, and say what each
#    `pos`, `axis`, `range` and `size` means;
# 2. list the links and joints of the book's 6-axis arm straight from its model file;
# 3. show with numbers that the arm's three wrist axes meet in one point, and explain why that
#    splits "where is the tool" from "which way does it point";
# 4. count degrees of freedom, and tell MuJoCo's `nq` from its `nv`;
# 5. place the 6-axis arm among the common arm configurations.
#
# A robot arm is built from two kinds of parts, strung together one after the other: rigid
# **links** (连杆), and **joints** (关节) that let one link move relative to the previous one.
# This chapter takes such an arm apart, first a toy with two links, then the 6-axis arm that
# the rest of the book uses.
#
# **About the model.** `models/arm6.xml` is a teaching model built from the link parameters
# that the source chapter gives: 0.26 m from the shoulder axis to the elbow axis, a wrist
# centre 0.28 m along and 0.03 m above the elbow, and the chapter's J2 and J3 limits. It is
# *not* the manufacturer's CAD model of the industrial arm the chapter describes: its shapes
# are plain capsules, cylinders and boxes, and every value the chapter does not give (the base
# height, the other joint limits, the masses, the gripper) is a plausible choice that is
# documented next to it in the XML file.

# %%
import numpy as np

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
# Built on armbook.anatomy (this chapter's concept module)
from armbook.anatomy import (axis_angle_deg, end_effector_dof, format_body_table, format_body_tree,
                             format_dof_table, format_joint_table, qpos_slice, qvel_slice, wrist_axes_centre)
from armbook.joints import path_joints, sample_q, scalar_joints, set_q
from armbook.models import joint_id, load, load_model, site_id

ARM_JOINTS = [j.name for j in path_joints(load_model("arm6"), "end_effector")]  # j1..j6: the chain to the tool

# %% [markdown]
# ## A serial chain of links and joints
#
# An industrial arm is a **serial chain** (串联链): each joint connects exactly one link to the
# next, from a base bolted to the floor out to the tool.
#
# ```
# base ─J1─ link1 ─J2─ link2 ─J3─ link3 ─J4─ link4 ─J5─ link5 ─J6─ link6 (flange) ── tool
# ```
#
# A link is a rigid "bone": its shape and length never change. A joint adds exactly one way for
# the next link to move, described by one number, the **joint variable**. Two kinds of joint
# cover almost every arm:
#
# | MuJoCo name | textbook name | motion | joint variable | unit |
# |---|---|---|---|---|
# | `hinge` | revolute joint (旋转关节) | rotation about a fixed axis | angle $\theta$ | rad |
# | `slide` | prismatic joint (移动关节) | translation along a fixed axis | distance $d$ | m |
#
# Industrial arms are made almost entirely of revolute joints: a motor and a gearbox turning a
# link is compact, stiff and sealed. Our 6-axis arm has six hinges; its only slide joints are
# the two fingers of the gripper.
#
# ## The MJCF elements, on a toy
#
# MuJoCo describes a robot in an XML format called MJCF. Four elements are enough to build an
# arm:
#
# * `<body>` is a rigid link. Bodies nest: a body inside another is its child, and the child's
#   `pos` is the offset of its frame from the parent's frame. That offset *is* the link length.
# * `<joint>` sits inside a body and says how that body moves relative to its parent: a `name`,
#   a `type` (`hinge` or `slide`), an `axis` in the body's own frame, and a `range`.
# * `<geom>` gives a body a shape, for collisions and for drawing. Its `type` and `size`
#   together set the shape (table below).
# * `<site>` is a massless reference point that never collides: a marker you can ask MuJoCo
#   the position and orientation of, such as the tool centre point.
#
# Here is a complete model with two bodies, one joint of each kind, and one geom of each
# common type, written out on purpose so you can read it line by line.

# %%
TOY_XML = """
<mujoco model="toy">
  <compiler angle="radian"/>
  <worldbody>
    <geom name="pedestal" type="cylinder" pos="0 0 0.03" size="0.05 0.03"/>
    <body name="arm" pos="0 0 0.06">
      <joint name="shoulder" type="hinge" axis="0 1 0" range="-1.57 1.57"/>
      <geom name="arm_geom" type="capsule" fromto="0 0 0  0 0 0.3" size="0.025"/>
      <body name="slider" pos="0 0 0.3">
        <joint name="extend" type="slide" axis="0 0 1" range="0 0.1"/>
        <geom name="slider_geom" type="box" pos="0 0 0.05" size="0.015 0.015 0.05"/>
        <geom name="knob" type="sphere" pos="0 0 0.1" size="0.02"/>
        <site name="tip" pos="0 0 0.12" size="0.01"/>
      </body>
    </body>
  </worldbody>
</mujoco>
"""
toy = mujoco.MjModel.from_xml_string(TOY_XML)
print(format_body_tree(toy))

# %% [markdown]
# The printout is read back from the compiled model, not from the XML text, so it shows what
# MuJoCo made of each line. The pedestal belongs to `world`, the fixed root of every model.
# `arm` hangs 0.06 m above the world origin and turns about its $Y$ axis; `slider` sits 0.3 m
# up the arm and slides along its own $Z$ axis. The capsule given by `fromto` was turned into a
# centre and a half-length. What the three `size` numbers mean depends on the geom type:
#
# | geom type | shape | `size` means | typical use |
# |---|---|---|---|
# | `sphere` | ball | radius | markers, round tips |
# | `capsule` | cylinder with two half-sphere caps | radius, half-length of the cylinder part (or `fromto` for the end points) | links: the cheapest and smoothest shape for collisions |
# | `cylinder` | flat-ended cylinder | radius, half-height | bases, joint housings |
# | `box` | cuboid | three half-sizes along $x$, $y$, $z$ | tables, obstacles, fingers |
#
# Sizes are *half* sizes: the pedestal above, `size="0.05 0.03"`, is 0.06 m tall.
#
# One more trap is hidden in the first line of the model. MJCF measures angles in **degrees**
# unless the model says `<compiler angle="radian"/>`. The book's models all say so. Remove the
# line and the same `range="-1.57 1.57"` becomes ±1.57 degrees:

# %%
toy_in_degrees = mujoco.MjModel.from_xml_string(TOY_XML.replace('<compiler angle="radian"/>', ""))
for name, m in [("with angle=radian", toy), ("without it", toy_in_degrees)]:
    lo, hi = m.jnt_range[joint_id(m, "shoulder")]
    print(f"{name:>18}: shoulder range {lo:+.4f} .. {hi:+.4f} rad = {np.degrees(lo):+.2f} .. {np.degrees(hi):+.2f} deg")

# %% [markdown]
# A hinge's variable is an angle in radians and a slide's a distance in metres. Set both, run
# the kinematics, and the tip lands where the geometry says: the hinge turns the whole chain
# about the shoulder at height 0.06 m, and the slide lengthens it. The tip is
# $0.3 + d + 0.12$ m from the shoulder, so
# $p_\text{tip} = (0, 0, 0.06) + (0.42 + d)\,(\sin\theta, 0, \cos\theta)$.

# %%
toy_data = mujoco.MjData(toy)
theta, d = 0.5, 0.08  # rad, m
toy_data.qpos[:] = [theta, d]
mujoco.mj_kinematics(toy, toy_data)
p_hand = np.array([0, 0, 0.06]) + (0.42 + d) * np.array([np.sin(theta), 0, np.cos(theta)])
print(f"MuJoCo tip {toy_data.site_xpos[site_id(toy, 'tip')].round(6)} m, by hand {p_hand.round(6)} m")

# %% [markdown]
# ## Walking the real arm
#
# The 6-axis arm is the same idea with more bodies. Its tree, from the model:

# %%
arm, arm_data = load("arm6")
print(format_body_tree(arm, details=False))

# %% [markdown]
# Besides the arm, the world holds a `block` to pick up (a body of its own, hanging directly
# from `world`). The offsets of each body from its parent, and the joints, with the axis in
# the frame of the body the joint moves and the range in degrees or metres:

# %%
print(format_body_table(arm))
print()
print(format_joint_table(arm))

# %% [markdown]
# Three things to notice:
#
# * The "link lengths" are the `pos` offsets. The upper arm is `link3.pos`, 0.26 m straight up
#   from the shoulder axis. The forearm offset is `link4.pos` $= (-0.28, 0, 0.03)$: the chapter
#   quotes "0.28 m" for it, but that is only the part along the forearm; the elbow-to-wrist
#   distance is $\sqrt{0.28^2 + 0.03^2}$, printed in the last column.
# * `link5` and `link6` have offset zero: the bodies of J5 and J6 share their origin with
#   `link4`. That shared point is the wrist centre (next section).
# * The two finger joints are slides that open in opposite directions, along $\pm Y$ of
#   `link6`, each from 0 to 0.03 m. (The chapter's own model slides its fingers along $Z$; in
#   our `link6` frame the tool points along $-X$, so the fingers move along $Y$.)
#
# ## Live demo: drive the arm
#
# The sliders below are made from the model: one per arm joint (degrees), plus a single
# `gripper` slider that moves both fingers together, so that the gripper opens symmetrically
# about the tool centre point. The readout shows the pose of the **TCP** (tool centre point,
# the `end_effector` site between the finger pads) in the world frame: its position, its
# orientation as a quaternion $(w, x, y, z)$, and the same orientation as a $3\times 3$
# rotation matrix whose columns are the TCP's $x$, $y$, $z$ axes. The thin lines are the three
# wrist axes, drawn through their joint anchors. In the exported HTML the three pre-rendered
# scrubbers sweep J1, J5 (through zero: watch the J4 and J6 lines merge and the angle between
# them in the readout drop to 0°) and the gripper (the TCP does not move).

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.anatomy import arm_explorer

explorer = arm_explorer()
explorer.offline("j1", np.linspace(-150, 150, 25), title="Sweep J1 (base rotation) from -150 to 150 deg")
explorer.offline("j5", np.linspace(-60, 60, 25), title="Sweep J5 (wrist pitch) through 0: J4 and J6 line up")
explorer.offline("gripper", np.linspace(0.0, 0.03, 21), title="Open the gripper from 0 to 0.03 m per finger")
explorer

# %% [markdown]
# ## The spherical wrist (球面腕)
#
# Hold your forearm still and move your hand: it can pitch up and down, swing left and right,
# and roll, all about one point in the wrist. Industrial arms copy this. The last three axes,
# J4 (forearm roll), J5 (wrist pitch) and J6 (tool roll), are built to pass through a single
# point, the **wrist centre** (腕心). Such a wrist is called spherical because turning J4, J5
# and J6 moves everything beyond the wrist over spheres around that point.
#
# The claim is about lines in space, so test it as one. At any configuration MuJoCo reports each
# hinge's axis in the world as an anchor point (`data.xanchor`) and a direction
# (`data.xaxis`). `wrist_axes_centre` finds the point with the smallest summed squared distance to
# the three lines (a 3×3 least-squares system) and how far each line passes from it. Five
# seeded random configurations inside the joint limits:

# %%
arm_joints = scalar_joints(arm, ARM_JOINTS)
j3 = joint_id(arm, "j3")
rng = np.random.default_rng(1)
for q in sample_q(arm_joints, 5, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    centre, distances = wrist_axes_centre(arm, arm_data)
    print("q =", " ".join(f"{v:6.1f}" for v in np.degrees(q)), "deg")
    print(f"   closest point {centre.round(4)} m, worst axis distance {distances.max():.1e} m, "
          f"distance to the J3 anchor {np.linalg.norm(centre - arm_data.xanchor[j3]):.4f} m")

# %% [markdown]
# And the worst case over many more:

# %%
worst, to_j3 = 0.0, []
for q in sample_q(arm_joints, 2000, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    centre, distances = wrist_axes_centre(arm, arm_data)
    worst = max(worst, distances.max())
    to_j3.append(np.linalg.norm(centre - arm_data.xanchor[j3]))
print(f"2000 configurations: worst distance of a wrist axis from the common point {worst:.1e} m")
print(f"distance from that point to the J3 anchor: {min(to_j3):.6f} .. {max(to_j3):.6f} m "
      f"(sqrt(0.28^2 + 0.03^2) = {np.hypot(0.28, 0.03):.6f} m)")

# %% [markdown]
# The three axes miss a common point by about $10^{-16}$ m, the rounding error of double
# precision: they do meet. The point stays 0.2816 m from the elbow anchor in every pose,
# because it is fixed in `link3`: it is the origin of `link4`.
#
# ### Why this matters: position and orientation come apart
#
# Turning J4, J5 or J6 rotates the wrist *about* the wrist centre, so the wrist centre itself
# does not move: its position depends on J1, J2 and J3 only. The orientation of the tool
# depends on all six joints, but once J1 to J3 are fixed, J4 to J6 can still turn the tool to
# (almost) any orientation without moving the wrist centre. Check both halves: keep J1 to J3
# and randomise the wrist, then the other way round.

# %%
tcp = site_id(arm, "end_effector")
q_fixed = sample_q(arm_joints, 1, rng)[0]
for label, free in [("J4-J6 random, J1-J3 fixed", slice(3, 6)), ("J1-J3 random, J4-J6 fixed", slice(0, 3))]:
    centres, tool_dirs, radii = [], [], []
    for q_random in sample_q(arm_joints, 300, rng):
        q = q_fixed.copy()
        q[free] = q_random[free]
        set_q(arm, arm_data, arm_joints, q)
        mujoco.mj_kinematics(arm, arm_data)
        centres.append(wrist_axes_centre(arm, arm_data)[0])
        radii.append(np.linalg.norm(arm_data.site_xpos[tcp] - centres[-1]))
        tool_dirs.append(-arm_data.site_xmat[tcp].reshape(3, 3)[:, 0])  # the tool points along -x of the TCP
    spread = np.ptp(np.array(centres), axis=0).max()
    widest = max(axis_angle_deg(tool_dirs[0], u) for u in tool_dirs)
    print(f"{label}:\n   wrist centre moves {spread:.1e} m, tool turns up to {widest:.0f} deg from its first direction, "
          f"TCP-to-centre distance {min(radii):.4f} .. {max(radii):.4f} m")

# %% [markdown]
# With J1 to J3 fixed the wrist centre stays put (to rounding) while the tool swings through a
# wide range of directions, and the TCP stays 0.115 m from the centre, on a sphere. With the
# wrist joints fixed and J1 to J3 random the centre travels across the workspace.
#
# This is what makes 6-axis arms solvable in closed form (Pieper's method, a later chapter):
# from a desired TCP pose, step back from the TCP to the wrist centre along the tool, solve
# J1 to J3 to put the wrist centre there, then solve J4 to J6 for the remaining rotation.
# The step back needs only the TCP's pose and its fixed offset in `link6`,
# $p_\text{centre} = p_\text{TCP} - R_\text{world,TCP}\, p_\text{link6,TCP}$:

# %%
p_link6_tcp = arm.site_pos[tcp]
errors = []
for q in sample_q(arm_joints, 300, rng):
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    R_world_tcp = arm_data.site_xmat[tcp].reshape(3, 3)
    p_centre = arm_data.site_xpos[tcp] - R_world_tcp @ p_link6_tcp
    errors.append(np.linalg.norm(p_centre - wrist_axes_centre(arm, arm_data)[0]))
print(f"TCP offset in link6: {p_link6_tcp} m; wrist centre from the TCP pose, worst error {max(errors):.1e} m")

# %% [markdown]
# ### A preview of the wrist singularity
#
# J4 and J6 both roll about the $X$ axis of their own bodies, and J5 sits between them. When
# J5 is zero, nothing tilts the J6 axis away from the J4 axis: the two lines coincide. Then
# turning J4 by some angle and J6 back by the same angle leaves the tool exactly where it was,
# and one direction of motion is lost. MuJoCo's Jacobian (introduced in a later chapter) counts
# the independent directions in which the TCP can move at a configuration; with the wrist
# straight it finds one fewer:

# %%
j4, j6 = joint_id(arm, "j4"), joint_id(arm, "j6")
q = sample_q(arm_joints, 1, rng)[0]
for j5_deg in (0.0, 30.0):
    q[4] = np.radians(j5_deg)
    set_q(arm, arm_data, arm_joints, q)
    mujoco.mj_kinematics(arm, arm_data)
    angle = axis_angle_deg(arm_data.xaxis[j4], arm_data.xaxis[j6])
    dof = end_effector_dof(arm, arm_data, "end_effector", ARM_JOINTS)
    print(f"J5 = {j5_deg:4.1f} deg: angle between the J4 and J6 axes {angle:.1f} deg, "
          f"independent TCP motions {dof} of 6")

# %% [markdown]
# The angle between the J4 and J6 axes is exactly the J5 angle. The singularity chapter comes
# back to what losing a direction does to an inverse-kinematics solver.
#
# ## Degrees of freedom (自由度)
#
# The **degrees of freedom** (DOF) of an arm are the number of independent ways it can move;
# for a serial arm that is the number of joints that move the tool. The source chapter's table,
# with two corrections in the notes:
#
# | robot | DOF | what it can do |
# |---|---|---|
# | 2-axis planar arm | 2 | put its tip at a point of its plane, with no control of the tip's direction |
# | 3-axis planar arm (the arm part of a SCARA) | 3 | a point in the plane plus one rotation about the plane's normal |
# | 6-axis industrial arm | 6 | any position and any orientation of the tool, within its workspace |
# | 7-axis collaborative arm | 7 | the same six, plus one redundant DOF: the elbow can move while the tool stays still |
#
# Notes: "any point of its plane" means any point of the workspace ring from
# [chapter 4](04_workspace.ipynb), not the whole plane; and a real SCARA has 4 joints, two
# parallel revolute joints, a vertical slide and a tool roll, for $x$, $y$, $z$ and one rotation
# (the chapter's table calls it 3-axis).
#
# **Why six?** Placing a rigid body in space takes six numbers: three for the position
# $(x, y, z)$ and three for the orientation (for example roll, pitch and yaw). An arm with
# fewer than six joints cannot set all six independently; an arm with more has joints to spare.
# "Any" needs the fine print the 2-link chapter taught: the target must be inside the
# workspace, reachable within the joint limits, and away from singular configurations like the
# straight wrist above.
#
# The **end effector** (末端执行器) is the part at the end that does the work: a gripper, a
# suction cup, a welding torch. The point that a task is about is the **TCP** (tool centre
# point). For our arm it is the `end_effector` site, midway between the finger pads,
# 0.115 m from the wrist centre along the tool.
#
# The same counting, measured: the number of independent directions in which each model's TCP
# can move at a random configuration (the rank of its Jacobian).

# %%
for name, site, joint_names in [("planar_2link", "tip", None), ("planar_3link", "tip", None),
                                ("arm6", "end_effector", ARM_JOINTS)]:
    model, data = load(name)
    joints = scalar_joints(model, joint_names)
    set_q(model, data, joints, sample_q(joints, 1, rng)[0])
    print(f"{name:<13} {len(joints)} joints: its TCP can move in "
          f"{end_effector_dof(model, data, site, joint_names)} independent directions (of 6)")

# %% [markdown]
# ## Counting the state: nq and nv
#
# MuJoCo stores the configuration of a whole model in one vector `data.qpos` of length
# `model.nq`, and its velocity in `data.qvel` of length `model.nv`. For hinges and slides the
# two agree: one angle or distance, one rate. The block on the floor is different. It is a free
# body (a `freejoint`), and the table of what each joint owns shows the mismatch:

# %%
print(format_dof_table(arm))

# %% [markdown]
# A free body has six degrees of freedom, three translations and three rotations, so its
# velocity takes six numbers: a linear velocity (m/s) and an angular velocity (rad/s). Its
# position takes seven: the position of its centre (3) and its orientation as a **unit
# quaternion** $(w, x, y, z)$ (4). Four numbers for three rotational DOF are one too many, and
# the constraint $w^2 + x^2 + y^2 + z^2 = 1$ takes the extra one back. A quaternion is used
# because every set of three angles has orientations where it breaks down (the same gimbal
# problem as the straight wrist). Its rate of change is not four free numbers either: it is set
# by the angular velocity, with three. So for the arm, nq = 6 + 2 + 7 = 15 and nv = 6 + 2 + 6 = 14.
#
# The block's part of `qpos`, and the norm of its quaternion:

# %%
block = arm_data.qpos[qpos_slice(arm, "block_free")]
p_block, quat_block = block[:3], block[3:]
print(f"block position {p_block} m, quaternion (w, x, y, z) {quat_block}, norm {np.linalg.norm(quat_block):.15f}")

# %% [markdown]
# Spin the block for one second at 1 rad/s about the world $Z$ axis. MuJoCo's
# `mj_integratePos` turns the 14 velocities into a change of the 15 positions; the six block
# velocities become a new quaternion, $(\cos\tfrac12, 0, 0, \sin\tfrac12)$ for a 1 rad turn,
# still of norm 1:

# %%
qvel = np.zeros(arm.nv)
qvel[qvel_slice(arm, "block_free")] = [0, 0, 0, 0, 0, 1.0]  # linear (m/s), then angular (rad/s)
qpos = arm_data.qpos.copy()
mujoco.mj_integratePos(arm, qpos, qvel, 1.0)
quat = qpos[qpos_slice(arm, "block_free")][3:]
print(f"after 1 s: quaternion {quat.round(6)}, expected {np.round([np.cos(0.5), 0, 0, np.sin(0.5)], 6)}, "
      f"norm {np.linalg.norm(quat):.15f}")
print(f"nq = {arm.nq} position numbers, nv = {arm.nv} velocities")

# %% [markdown]
# ## Common arm configurations
#
# Our arm is one of several standard designs. Each trades reach, speed, stiffness and
# simplicity differently:
#
# | configuration | joints | strengths | weaknesses | typical jobs |
# |---|---|---|---|---|
# | articulated (关节型) | 6 revolute, spherical wrist | reaches around things, sets any tool orientation, small footprint | workspace hard to picture, singularities inside it | welding, painting, machine tending; **our arm6** |
# | SCARA | 2 parallel revolute + vertical slide + tool roll | fast, stiff vertically, gives a little sideways | cannot tilt the tool | assembly, pick and place on a table |
# | delta (parallel, 并联) | 3 arms from a fixed base to one light platform | very fast and accurate, the motors do not ride along | light payloads, small dome-shaped workspace | sorting food, packaging |
# | gantry / Cartesian (直角坐标) | 3 perpendicular slides | simple, accurate, kinematics are just $x, y, z$ | a large frame around the workspace | 3D printers, CNC machines, warehouse pickers |
# | collaborative (协作臂) | 6 or 7 revolute with joint torque sensing | safe to work next to people, easy to teach by hand | slower, lighter payloads | lab automation, assembly next to people |
#
# (The source chapter lists collaborative arms as "usually 7-axis". Some are: the Franka arm has
# 7 joints. The Universal Robots arms it also names have 6.)
#
# ## Check yourself
#
# 1. Where in an MJCF file do you read the length of a link, and how long is the arm's
#    elbow-to-wrist link?
# 2. How tall is `<geom type="cylinder" size="0.05 0.03"/>`?
# 3. Why does the wrist centre not move when J4, J5 or J6 turn, and what does that buy an IK
#    solver?
# 4. What goes wrong at J5 = 0?
# 5. A model has 7 hinges and two free bodies. What are `nq` and `nv`?
# 6. Why do pick-and-place cells often use a SCARA instead of a 6-axis arm?
#
# <details><summary>Answers</summary>
#
# 1. In the child body's `pos`, the offset of its frame in the parent's frame. For `link4` it is
#    $(-0.28, 0, 0.03)$ m, so the elbow-to-wrist distance is 0.2816 m.
# 2. 0.06 m: the second size number of a cylinder is its half-height.
# 3. All three axes pass through it, and a rotation about an axis leaves the points on the axis
#    fixed. So the wrist centre depends on J1 to J3 only: an IK solver can place it first
#    (three equations, three unknowns) and then orient the tool with J4 to J6.
# 4. The J4 and J6 axes coincide, so J4 and J6 produce the same motion and the TCP can move in
#    only 5 independent directions; J4 + J6 is determined but not the split between them.
# 5. nq = 7 + 2 × 7 = 21 and nv = 7 + 2 × 6 = 19.
# 6. Placing parts on a table needs only $x$, $y$, $z$ and a turn about the vertical, four DOF;
#    a SCARA does exactly that, faster and stiffer, with fewer motors.
#
# </details>
#
# ## Summary
#
# * An arm is a serial chain of rigid links joined by joints; a hinge (revolute) joint has an
#   angle in radians, a slide (prismatic) joint a distance in metres.
# * In MJCF a `body` is a link whose `pos` is its offset from the parent (the link length), a
#   `joint` gives it a type, an axis in the body frame and a range, a `geom` gives it a shape
#   (sizes are radii and half-sizes), and a `site` marks a point such as the TCP. Angles are in
#   degrees unless the compiler says radians.
# * The arm's J4, J5 and J6 axes meet in one point, to about $10^{-16}$ m in every pose: the
#   wrist centre depends on J1 to J3 only, which splits IK into position and orientation. At
#   J5 = 0 the J4 and J6 axes line up and the arm loses a direction of motion.
# * Six DOF are what a rigid body's pose needs: three for position and three for orientation.
# * MuJoCo's `nq` counts position numbers and `nv` velocities: for arm6, 15 and 14, because the
#   free block stores its orientation as a unit quaternion (4 numbers) but rotates with an
#   angular velocity (3).
