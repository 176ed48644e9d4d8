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
# # 2 · Pose and frames
#
# **Learning goals.** After this chapter you can
#
# 1. write one pose (位姿) as position + quaternion, as a rotation matrix with a position, and
#    as a 4x4 homogeneous transform, and convert between them without losing anything;
# 2. name the frames of an arm (world, base, joint frames, tool frame), read each one from
#    MuJoCo, and say which tool axis is the approach direction;
# 3. keep apart the three "positions" beginners mix up: joint angles, the TCP position and a
#    target position;
# 4. move a point between frames with $p_B = T_{world,B}^{-1}\, T_{world,A}\, p_A$, also when the
#    robot's base is not at the world origin, and show what it costs to forget the base.
#
# Three numbers say **where** a rigid body is (the position, m) and three say **how it is
# turned** (the orientation); together they are its **pose**. "Where is the gripper?" and
# "where must it go?" are questions about poses, and about the frame the numbers are written in.

# %%
import numpy as np

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
# Built on armbook.frames, armbook.so3, armbook.base (this chapter's concept modules)
from armbook.base import MovableBase, load_with_sites
from armbook.frames import (body_pose, change_frame, format_matrix, format_vector, invert_transform,
                            joint_frames, make_transform, site_pose, transform_point, xyz_yaw_transform)
from armbook.models import load, site_id
from armbook.so3 import mat_to_axis_angle, mat_to_quat, normalize_quat, quat_to_mat, rot_axis, rot_x, rot_y
from armbook.studies.ch02_pose_and_frames import HOVER_KEYFRAME, PICK_POS_BASE
from armbook.exercises.ch02_pose_and_frames import EXERCISE_2_1, EXERCISE_2_2, check_exercise_2_1, check_exercise_2_2

# %% [markdown]
# ## One pose, written four ways
#
# The source chapter writes a pose as a position and a quaternion (四元数):
# `position = [0.3, 0.1, 0.5]`, `orientation = [0.7071, 0, 0.7071, 0]`, in the order
# $(w, x, y, z)$ that MuJoCo and armbook use. (Mind the order: ROS messages and scipy's
# `Rotation.as_quat` put $w$ *last*, $(x, y, z, w)$.) A unit quaternion
# $(\cos\frac{\theta}{2},\, \sin\frac{\theta}{2}\,\hat a)$ is a turn by $\theta$ about the unit
# axis $\hat a$, so this one should be a quarter turn about $Y$. But the helpers refuse it:

# %%
p = np.array([0.3, 0.1, 0.5])
quat_printed = np.array([0.7071, 0.0, 0.7071, 0.0])
try:
    quat_to_mat(quat_printed)
except ValueError as err:
    print("ValueError:", err)

# %% [markdown]
# Four decimals of $\frac{1}{\sqrt 2}$ leave the norm off by about $10^{-5}$, and a quaternion
# that is not unit length also scales what it rotates; the helpers check to $10^{-6}$. Here the
# intent is clear, so normalise it, and see the pose as a rotation matrix, in axis-angle form
# (an axis and the angle turned about it), and as one 4x4 transform:

# %%
quat = normalize_quat(quat_printed)
R = quat_to_mat(quat)
axis, angle = mat_to_axis_angle(R)
T = make_transform(R, p)
print("position p [m]           ", format_vector(p))
print("quaternion (w, x, y, z)  ", format_vector(quat, 6))
print(f"axis, angle              {format_vector(axis)}, {np.degrees(angle):.4f} deg")
print("rotation matrix R\n" + format_matrix(R, indent="  "))
print("transform T = [[R, p], [0, 1]]\n" + format_matrix(T, indent="  "))
print(f"largest difference from rot_y(90 deg): {np.abs(R - rot_y(np.pi / 2)).max():.1e}")

# %% [markdown]
# The columns of $R$ are the body's own axes written in world coordinates: its $x$ axis now
# points along world $-Z$, its $z$ axis along world $+X$. The last column of $T$ is the position.
#
# Each form carries exactly three numbers of orientation (the quaternion 4 with one
# constraint, $R$ 9 with six); the redundant forms are used because they compose easily and
# nothing jumps at $\pm 180°$ the way three angles can. A deep dive after the Summary shows
# that the conversions lose nothing.
#
# ## The frames of an arm
#
# A **frame** (坐标系) is an origin plus three perpendicular axes. The arm in
# `models/arm6.xml` has these, from the floor outwards:
#
# ```
# world frame            fixed to the floor, Z up
#  └─ base frame         fixed to the robot's pedestal (body "base")
#      └─ joint frames   one per joint, each turning with its joint (bodies link1 .. link6)
#          └─ tool frame fixed to the gripper, origin at the TCP (site "end_effector")
# ```
#
# After `mj_kinematics` MuJoCo holds every body frame's pose in **world** coordinates:
# `data.xpos[i]`, `data.xmat[i]` (9 numbers) and `data.xquat[i]`; sites have `data.site_xpos`
# and `data.site_xmat`. `body_pose` and `site_pose` read them by name. The tool pointing
# straight down, above the chapter's pick point:

# %%
model, data = load("arm6")
ee = site_id(model, "end_effector")
mujoco.mj_resetDataKeyframe(model, data, model.key(HOVER_KEYFRAME).id)  # a named pose stored in the MJCF file
q = data.qpos[:6].copy()
mujoco.mj_kinematics(model, data)
base_i = model.body("base").id
print("base:  xpos", format_vector(data.xpos[base_i]), " xquat", format_vector(data.xquat[base_i], 4))
print("tool:  site_xpos", format_vector(data.site_xpos[ee]))
print("       site_xmat\n" + format_matrix(data.site_xmat[ee].reshape(3, 3), indent="         "))

# %% [markdown]
# The base frame coincides with the world frame here (the pedestal is at the origin, unturned),
# which is why the source chapter can say that $T_{world,base}$ is "usually" the identity.
#
# ### The tool frame: which axis points at the work?
#
# The tool frame's first column, its $x$ axis, is world $+Z$, although the tool points at the
# floor: arm6's tool **approaches along its own $-x$ axis** (`models/arm6.xml` says "the tool
# points along -X of this body" for `link6`, and the `end_effector` site adds no rotation).
# Computed: the direction from the wrist centre (the origin of `link6`) to the TCP, written in
# the tool frame:

# %%
T_world_tool = site_pose(model, data, "end_effector").T
wrist_to_tcp = T_world_tool[:3, :3].T @ (T_world_tool[:3, 3] - body_pose(model, data, "link6").p)
print("wrist centre -> TCP in tool coordinates:", format_vector(wrist_to_tcp / np.linalg.norm(wrist_to_tcp)))
print("approach axis -x of the tool, in the world:", format_vector(-T_world_tool[:3, 0]))
R_target_z = rot_x(np.pi)                 # "tool pointing down" for a +z-approach tool: its z along world -Z
R_target_arm6 = R_target_z @ rot_y(np.pi / 2)  # the same target for arm6: x_arm6 = -z, y the same, z_arm6 = x
print("target written for a +z tool, used on arm6: its -x points along", format_vector(-R_target_z[:, 0]))
print("converted with rot_y(90 deg):              its -x points along", format_vector(-R_target_arm6[:, 0]))

# %% [markdown]
# Many robots use **$+z$** instead: the flange frame `tool0` of ROS-Industrial and the
# mechanical-interface frame of ISO 9787 have $z$ pointing out of the flange, towards the work.
# This matters whenever you write a target orientation. "Tool pointing down" is
# $R_{world,tool}$ with its **first** column $(0, 0, 1)$ for arm6 (so that $-x$ is down), not its
# third column $(0, 0, -1)$. A target orientation copied from a $+z$ robot must be turned by the
# fixed rotation between the two conventions, $R_{arm6} = R_{+z}\, R_y(90°)$; used as it is, it
# points arm6's tool sideways, as the third line above shows. The same holds for offsets along
# the tool (scenario 2 below).
#
# ### Joint frames move with their joints
#
# A hinge turns its body, so the body's frame is the joint frame; `data.xanchor` and
# `data.xaxis` give each joint axis in world coordinates:

# %%
J = [f"j{k}" for k in range(1, 7)]
for f in joint_frames(model, data, J):
    print(f"{f.joint} turns {f.body}: frame origin {format_vector(f.pose.p)} m, axis {format_vector(f.axis)}")

# %% [markdown]
# Turn the shoulder `j2` by 30°: frames before it do not notice, its own frame turns about its
# axis without moving its origin, and every frame after it is carried along:

# %%
before = {f.joint: f.pose for f in joint_frames(model, data, J)} | {"tool": site_pose(model, data, "end_effector")}
data.qpos[1] += np.radians(30)
mujoco.mj_kinematics(model, data)
after = {f.joint: f.pose for f in joint_frames(model, data, J)} | {"tool": site_pose(model, data, "end_effector")}
for name in before:
    moved = np.linalg.norm(after[name].p - before[name].p)
    turned = np.degrees(mat_to_axis_angle(before[name].R.T @ after[name].R)[1])
    print(f"{name:>4} frame: origin moved {moved:.3f} m, turned {turned:5.1f} deg")
data.qpos[:6] = q
mujoco.mj_kinematics(model, data)

# %% [markdown]
# This is forward kinematics (正运动学): each frame is its parent's frame times a fixed offset
# times its joint's motion. The tool, for example, is the link6 frame times the fixed offset of
# the `end_effector` site inside it (`model.site_pos`, `model.site_quat`):

# %%
T_world_link6 = body_pose(model, data, "link6").T
T_link6_tool = make_transform(quat_to_mat(model.site_quat[ee]), model.site_pos[ee])
T_world_tool = site_pose(model, data, "end_effector").T
print("T_link6_tool (fixed by the model)\n" + format_matrix(T_link6_tool, indent="  "))
print(f"|T_world_link6 @ T_link6_tool - T_world_tool| = {np.abs(T_world_link6 @ T_link6_tool - T_world_tool).max():.1e}")

# %% [markdown]
# ## Three "positions" that are not the same thing
#
# The source chapter warns that beginners confuse three things that are all loosely called
# "the position". Here they are for the configuration above, with the chapter's pick point as
# the target:

# %%
p_tcp = data.site_xpos[ee]
p_target = np.array(PICK_POS_BASE)  # the base is at the origin here, so base = world coordinates
rows = [("joint angles q", "data.qpos[:6]   (encoders)", "deg", format_vector(np.degrees(data.qpos[:6]), 1)),
        ("TCP position", "data.site_xpos  (computed by FK)", "m", format_vector(p_tcp)),
        ("target position", "your choice     (the pick point)", "m", format_vector(p_target))]
print(f"{'quantity':<16} {'where it comes from':<33} {'unit':<5} value")
for row in rows:
    print(f"{row[0]:<16} {row[1]:<33} {row[2]:<5} {row[3]}")
print(f"TCP to target: {np.linalg.norm(p_target - p_tcp):.3f} m")

# %% [markdown]
# * **Joint angles** are what the robot *senses*: one number per joint (rad), read by the
#   encoders. They live in joint space, not in the room.
# * The **TCP position** is *computed* from them: three numbers in metres, in a frame. It
#   changes when $q$ changes, and when the base moves with $q$ unchanged.
# * The **target** is what you *want*. Nothing makes the TCP equal to it until an inverse
#   kinematics solver (逆运动学) finds a $q$ that does; here the gripper hovers about 0.3 m above it.
#
# Mixing them up gives errors in the wrong units (radians against metres) or in the wrong place
# (a base-frame target handed to a world-frame controller), the subject of the rest of the chapter.
#
# ## A base that is not at the origin
#
# Real robots stand on tables, rails and mobile platforms, so $T_{world,base}$ is rarely the
# identity. Where the pedestal is welded to the world is two arrays of the compiled model,
# `model.body_pos` and `model.body_quat` of the arm's **root body** (the one whose parent is
# the world); `MovableBase` writes them, and `mj_kinematics` carries the arm along, with $q$
# untouched. The arm is loaded with two extra marker sites, so that MuJoCo computes the points
# we will transform by hand: `pick` at the chapter's pick point on the base, and `tool_tip`
# 0.05 m beyond the TCP along the tool's approach axis ($-x$).

# %%
p_pick_base = np.array(PICK_POS_BASE)
p_tip_tool = np.array([-0.05, 0.0, 0.0])  # 5 cm along the tool's approach axis (-x of the tool frame)
model, data = load_with_sites("arm6", {"pick": ("base", p_pick_base),
                                       "tool_tip": ("link6", transform_point(T_link6_tool, p_tip_tool))})
data.qpos[:6] = q
base = MovableBase(model)
print(f"root body: {base.name!r}; at home T_world_base is the identity: {np.array_equal(base.T_world_base, np.eye(4))}")
base.reset(data)
T_base_tool = site_pose(model, data, "end_effector").T  # FK with the base at the origin: the robot's own view

T_world_base = xyz_yaw_transform(0.30, -0.20, 0.0, np.radians(40))
base.place(T_world_base, data)
print("T_world_base (moved 0.30 m in x, -0.20 m in y, turned 40 deg about Z)\n" + format_matrix(T_world_base, indent="  "))
print(f"MuJoCo's base frame afterwards: position error {np.abs(body_pose(model, data, 'base').p - T_world_base[:3, 3]).max():.1e} m, "
      f"rotation error {np.abs(body_pose(model, data, 'base').R - T_world_base[:3, :3]).max():.1e}")
print("q is unchanged:", np.array_equal(data.qpos[:6], q), "; the TCP in the world moved to", format_vector(data.site_xpos[site_id(model, 'end_effector')]))

# %% [markdown]
# The three scenarios of the source chapter now have something to get wrong.
#
# ### Scenario 1: a world point in base coordinates
#
# MuJoCo (or a camera) reports world positions; the controller thinks in its base frame:
# $p_{base} = T_{world,base}^{-1}\, p_{world}$. Check it on the TCP, whose base coordinates are
# what forward kinematics gives with the base at the origin.

# %%
ee = site_id(model, "end_effector")
p_world = data.site_xpos[ee]
p_base = transform_point(invert_transform(T_world_base), p_world)
print("TCP in world coordinates         ", format_vector(p_world), "m")
print("TCP in base coordinates          ", format_vector(p_base), "m")
print(f"agreement with FK at the origin:  {np.linalg.norm(p_base - T_base_tool[:3, 3]):.1e} m")
print(f"error if the base is ignored:     {np.linalg.norm(p_world - T_base_tool[:3, 3]):.3f} m")

# %% [markdown]
# ### Scenario 2: an offset in the tool frame, in world coordinates
#
# A tool tip 5 cm along the approach axis is a fixed point in the tool frame,
# $p_{tool} = (-0.05, 0, 0)$ m for this gripper, and $p_{world} = T_{world,tool}\, p_{tool}$;
# MuJoCo's `tool_tip` site is the check. Two ways to get it wrong: adding the offset in world
# axes, and copying the source chapter's $(0, 0, 0.05)$, written for a $+z$-approach tool:

# %%
T_world_tool = site_pose(model, data, "end_effector").T
p_tip_world = transform_point(T_world_tool, p_tip_tool)
p_tip_mujoco = data.site_xpos[site_id(model, "tool_tip")]
print("tool tip in world coordinates    ", format_vector(p_tip_world), "m")
print(f"agreement with MuJoCo's site:     {np.linalg.norm(p_tip_world - p_tip_mujoco):.1e} m")
print(f"error if the offset is added in world axes:   {np.linalg.norm(T_world_tool[:3, 3] + p_tip_tool - p_tip_mujoco):.3f} m")
print(f"error with the chapter's offset (0, 0, 0.05): {np.linalg.norm(transform_point(T_world_tool, [0, 0, 0.05]) - p_tip_mujoco):.3f} m")

# %% [markdown]
# Both mistakes move the tip 5 cm at right angles to the correct direction, so both miss by
# $\sqrt{0.05^2 + 0.05^2} \approx 0.071$ m: the approach axis is world $-Z$ here, not world
# $-X$, and the tool's $z$ axis is horizontal, so "(0, 0, 0.05)" lands beside the TCP.
#
# ### Scenario 3: a pick point from the base frame to the world
#
# Pick points are usually taught in the base frame, so that they stay valid when the robot
# moves with its workcell. To compare one with what MuJoCo reports, bring it into the world:
# $p_{world} = T_{world,base}\, p_{base}$, here for the source chapter's
# $p_{base} = (-0.18, -0.30, 0.02)$ m:

# %%
p_pick_world = transform_point(T_world_base, p_pick_base)
p_pick_mujoco = data.site_xpos[site_id(model, "pick")]
print(f"pick point: {format_vector(p_pick_base)} m in base coordinates, {np.hypot(*p_pick_base[:2]):.3f} m from the J1 axis")
print("pick point in world coordinates  ", format_vector(p_pick_world), "m")
print(f"agreement with MuJoCo's site:     {np.linalg.norm(p_pick_world - p_pick_mujoco):.1e} m")
print(f"error if the base is ignored:     {np.linalg.norm(p_pick_base - p_pick_mujoco):.3f} m")

# %% [markdown]
# More than half a metre off: grabbing air instead of the block. The error grows with the base
# offset and with the point's distance from the base, since a rotation swings far points
# further: a 40° turn alone moves the pick point, 0.35 m from the axis, by
# $2 \cdot 0.35 \sin 20° \approx 0.24$ m:

# %%
for label, T in [("moved only", xyz_yaw_transform(0.30, -0.20)), ("turned only", xyz_yaw_transform(0, 0, 0, np.radians(40))),
                 ("moved and turned", T_world_base)]:
    print(f"{label:>17}: ignoring the base misplaces the pick point by {np.linalg.norm(transform_point(T, p_pick_base) - p_pick_base):.3f} m")

# %% [markdown]
# ## The general rule
#
# All three scenarios are one rule. A point known in frame A goes to the world with
# $T_{world,A}$, and from the world into frame B with $T_{world,B}^{-1} = T_{B,world}$:
#
# $$p_B = T_{world,B}^{-1}\; T_{world,A}\; p_A = T_{B,A}\, p_A .$$
#
# Read the subscripts: neighbouring indices cancel ($T_{B,world}\,T_{world,A} = T_{B,A}$), which
# is a quick check that a chain of transforms is in the right order. Scenario 1 is A = world,
# scenario 3 is B = world, scenario 2 is A = tool, B = world. (The source chapter's mnemonic
# writes the product the other way round; a deep dive after the Summary shows why that fails.)

# %% [markdown]
# ## Exercise 2.1: chain two transforms
#
# A base stands at $(0.6, -0.4, 0.1)$ m, turned 30° about $Z$ (`EXERCISE_2_1["T_world_base"]`).
# In its own frame the tool is at $(0.25, 0.15, 0.35)$ m, pointing down
# (`EXERCISE_2_1["T_base_tool"]`). Compute $T_{world,tool}$, the tool's pose in the world. The
# stored answer is a typical first attempt: read what the checker says, then change it and run
# the cell again.
#
# <details><summary>Hint</summary>
#
# Write the subscripts out: which product makes the neighbouring indices cancel and leaves
# `world` on the left and `tool` on the right?
#
# </details>
#
# <details><summary>Solution</summary>
#
# $T_{world,tool} = T_{world,base}\, T_{base,tool}$: the inner subscripts (base, base) cancel.
# The reversed product has no meaning (the base pose applied in tool coordinates); its entries
# are off by up to 0.5.
#
# ```python
# my_T_world_tool = EXERCISE_2_1["T_world_base"] @ EXERCISE_2_1["T_base_tool"]
# ```
#
# </details>

# %%
my_T_world_tool = EXERCISE_2_1["T_base_tool"] @ EXERCISE_2_1["T_world_base"]
print(check_exercise_2_1(my_T_world_tool))

# %% [markdown]
# ## Live demo: move and turn the base
#
# The sliders move the base in $x$ and $y$, turn it about $Z$, and turn joint `j1`. Long thin
# arrows are the world frame, thick arrows the base frame, short ones the tool frame ($x$ red,
# $y$ green, $z$ blue); the yellow ball is the pick point, defined in the base frame, and the
# red cube is the block, fixed in the world. In the readout the pick point's base coordinates
# never change; its world coordinates do.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.frames import base_frames_explorer

explorer = base_frames_explorer()
explorer.offline("yaw", np.linspace(-180, 180, 25), title="Turn the base about Z (pick point fixed in the base frame)")
explorer.offline("x", np.linspace(-0.4, 0.4, 21), title="Slide the base along world X")
explorer

# %% [markdown]
# ## Exercise 2.2: a base pose from a ROS message
#
# A localisation node reports the robot's base pose as ROS does: position
# `EXERCISE_2_2["p_world_base"]` $= (1.2, 0.5, 0)$ m and orientation
# `EXERCISE_2_2["quat_xyzw"]` $= (0, 0, 0.5, 0.8660254)$, in $(x, y, z, w)$ order. A point sits
# at `EXERCISE_2_2["p_base"]` $= (0.4, -0.1, 0.3)$ m in the base frame. Where is it in the world
# (m)? The stored answer is a typical first attempt: read what the checker says, then change
# it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Which order does `quat_to_mat` expect? Which turn is $(0, 0, \sin 30°, \cos 30°)$?
#
# </details>
#
# <details><summary>Solution</summary>
#
# armbook (like MuJoCo) wants $(w, x, y, z)$, so reorder first: $(0.8660254, 0, 0, 0.5)$, a
# turn of 60° about $Z$. Then $p_{world} = T_{world,base}\, p_{base} \approx (1.4866, 0.7964, 0.3)$ m.
# Passed in the wrong order, the same four numbers are silently read as a half turn about an
# axis tilted towards $Z$.
#
# ```python
# x, y, z, w = ros["quat_xyzw"]
# T_world_base_ros = make_transform(quat_to_mat([w, x, y, z]), ros["p_world_base"])
# my_p_world = transform_point(T_world_base_ros, ros["p_base"])
# ```
#
# </details>

# %%
ros = EXERCISE_2_2  # the base pose as the ROS message gives it, and the point in the base frame
T_world_base_ros = make_transform(quat_to_mat(ros["quat_xyzw"]), ros["p_world_base"])
my_p_world = transform_point(T_world_base_ros, ros["p_base"])
print(check_exercise_2_2(my_p_world))

# %% [markdown]
# ## Check yourself
#
# 1. A quaternion is printed as $(0.7071, 0.7071, 0, 0)$. What orientation is it, and why does
#    `quat_to_mat` reject it as written?
# 2. Which three MuJoCo arrays give you the pose of a body, and which two the pose of a site?
#    In which frame are they?
# 3. The base stands at $(1, 0, 0)$ m, turned 90° about $Z$. A point has base coordinates
#    $(0.5, 0, 0)$ m. What are its world coordinates?
# 4. You know $T_{world,camera}$ and an object's position $p_{camera}$ in the camera frame. Write
#    the object's position in the base frame.
# 5. The robot's encoders report the same $q$ before and after the robot was bolted to a new
#    table. Which of $q$, the TCP's world position and the TCP's base position changed?
#
# <details><summary>Answers</summary>
#
# 1. A quarter turn (90°) about $X$: $\cos 45° = \sin 45° \approx 0.7071$. Its norm is
#    0.99999, not 1 to the $10^{-6}$ the helpers demand; normalise it first.
# 2. Bodies: `data.xpos`, `data.xmat` (or `data.xquat`); sites: `data.site_xpos`,
#    `data.site_xmat`. All in the world frame, valid after `mj_kinematics`/`mj_forward`.
# 3. The base's $x$ axis points along world $+Y$, so $p_{world} = (1, 0, 0) + (0, 0.5, 0) = (1, 0.5, 0)$ m.
# 4. $p_{base} = T_{world,base}^{-1}\, T_{world,camera}\, p_{camera}$.
# 5. Only the TCP's world position. $q$ is what the encoders measure, and the TCP's base
#    position is a function of $q$ alone.
#
# </details>
#
# ## Summary
#
# * A pose is six independent numbers, stored as position + unit quaternion, as $(R, p)$, or
#   as $T = [[R, p], [0, 1]]$. MuJoCo's quaternions are $(w, x, y, z)$; ROS and scipy write
#   $(x, y, z, w)$.
# * An arm's frames run world → base → joint frames → tool (TCP); MuJoCo reports them all in
#   world coordinates (`data.xpos/xmat/xquat`, `data.site_xpos/site_xmat`).
# * arm6's tool approaches along its own $-x$ axis, where `tool0`/ISO 9787 tools use $+z$: a
#   target orientation or tool offset written for one convention must be converted for the other.
# * Joint angles (sensed, rad), the TCP position (computed, m, in some frame) and a target
#   (wanted, m, in some frame) are three different things.
# * $T_{a,b}$ is frame b's pose in frame a; transforms chain when neighbouring subscripts match,
#   and $p_B = T_{world,B}^{-1}\, T_{world,A}\, p_A$ moves any point between frames. Forgetting
#   the moved base put the pick point more than half a metre off.

# %% [markdown]
# ## Deep dive: conversions that lose nothing
#
# *How exactly the pose forms convert into each other, near the awkward half turn too; the rest
# of the book does not depend on this section.*
#
# Converting back and forth must lose nothing. Over a thousand random orientations, plus a
# hundred within $10^{-9}$ rad of a half turn (where a quaternion's $w$ is zero and a careless
# conversion divides by it):

# %%
rng = np.random.default_rng(2)
rotations = [quat_to_mat(normalize_quat(v)) for v in rng.normal(size=(1000, 4))]
rotations += [rot_axis(a, np.pi - 1e-9 * rng.uniform()) for a in rng.normal(size=(100, 3))]
mat_quat_mat = max(np.abs(quat_to_mat(mat_to_quat(R)) - R).max() for R in rotations)
quat_mat_quat = max(min(np.abs(mat_to_quat(quat_to_mat(q)) - s * q).max() for s in (1, -1))
                    for q in map(mat_to_quat, rotations))
inverse = max(np.abs(invert_transform(make_transform(R, v)) @ make_transform(R, v) - np.eye(4)).max()
              for R, v in zip(rotations, rng.uniform(-1, 1, size=(len(rotations), 3))))
print(f"{len(rotations)} rotations: R -> quat -> R error {mat_quat_mat:.1e}, quat -> R -> quat error {quat_mat_quat:.1e}, "
      f"T^-1 T - I error {inverse:.1e}")
print("q and -q give the same matrix:", np.allclose(quat_to_mat(quat), quat_to_mat(-quat), atol=1e-15))

# %% [markdown]
# The quaternion comparison allows a sign flip: $q$ and $-q$ are the same orientation (a turn
# by $\theta$ about $\hat a$ equals a turn by $360° - \theta$ about $-\hat a$), so `mat_to_quat`
# picks the one with $w \ge 0$, and at exactly a half turn either sign is right.

# %% [markdown]
# ## Deep dive: the source chapter's mnemonic
#
# *Why the source chapter's memory aid for changing frames fails with this book's subscripts;
# the rest of the book does not depend on this section.*
#
# The source chapter writes the rule as $T_{world,B}\, T_{world,A}^{-1}\, p_A$ ("target frame's
# transform times the inverse of the source frame's"), where $T_{world,X}$ is the pose of frame
# X in the world as in its own scenario 1. Try both on the tool tip expressed in the base frame,
# where MuJoCo's numbers give the right answer:

# %%
p_tip_base_truth = transform_point(invert_transform(T_world_base), p_tip_mujoco)
p_tip_base = change_frame(p_tip_tool, T_world_tool, T_world_base)
p_mnemonic = transform_point(T_world_base @ invert_transform(T_world_tool), p_tip_tool)
print("tool tip in base coordinates      ", format_vector(p_tip_base), "m")
print(f"rule p_B = T_world_B^-1 T_world_A p_A: error {np.linalg.norm(p_tip_base - p_tip_base_truth):.1e} m")
print(f"the chapter's mnemonic as written:     error {np.linalg.norm(p_mnemonic - p_tip_base_truth):.3f} m")

# %% [markdown]
# The mnemonic as printed only works if its $T$s mean the opposite (world-in-frame instead of
# frame-in-world), which contradicts the chapter's own scenario 1. With the subscript
# convention of this book there is nothing to memorise: write the frames, cancel neighbours.

# %% [markdown]
# ## Deep dive: many random bases
#
# *A test that the chain of transforms is exactly what MuJoCo computes, for any base; the rest
# of the book does not depend on this section.*
#
# One base pose could agree by luck. The claim is general: for any base pose and any $q$, the
# tool's world pose is the base pose times the tool pose that forward kinematics gives with the
# base at the origin, $T_{world,tool} = T_{world,base}\, T_{base,tool}(q)$. Test it on 300 random
# bases (any orientation, within 1 m of the origin) and random joint values within the limits:

# %%
rng = np.random.default_rng(7)
lo, hi = model.jnt_range[:6].T
worst_p = worst_R = 0.0
for _ in range(300):
    data.qpos[:6] = rng.uniform(lo, hi)
    base.reset(data)
    T_base_tool = site_pose(model, data, "end_effector").T
    T_world_base = make_transform(quat_to_mat(normalize_quat(rng.normal(size=4))), rng.uniform(-1, 1, 3))
    base.place(T_world_base, data)
    error = np.abs(T_world_base @ T_base_tool - site_pose(model, data, "end_effector").T)
    worst_p, worst_R = max(worst_p, error[:3, 3].max()), max(worst_R, error[:3, :3].max())
print(f"largest difference from MuJoCo over 300 bases: position {worst_p:.1e} m, rotation matrix entries {worst_R:.1e}")

# %% [markdown]
# The differences are a few units of the last digit of a float64 (about $2 \cdot 10^{-16}$ for
# numbers near 1): the chain of transforms *is* what MuJoCo computes, up to rounding.
