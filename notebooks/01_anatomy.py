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
# 1. read an MJCF model as a tree of bodies, joints, geoms and sites (`pos`, `axis`, `range`,
#    `size`), and list the links and joints of the book's 6-axis arm from its model file;
# 2. say which joints move a given body;
# 3. show that the arm's three wrist axes meet in one point, and why that splits "where is the
#    tool" from "which way does it point";
# 4. look parts up by name without MuJoCo's silent `-1`;
# 5. count degrees of freedom, and tell MuJoCo's `nq` from its `nv`.
#
# An arm is rigid **links** (连杆) joined by **joints** (关节). This chapter takes one apart: a
# toy first, then the 6-axis arm of the whole book, `models/arm6.xml`, a teaching model built
# from the source chapter's link parameters (not a manufacturer's CAD model; every other value
# is a plausible choice documented in the XML file).

# %%
import numpy as np

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
# Built on armbook.anatomy (this chapter's concept module)
from armbook.anatomy import (axis_angle_deg, end_effector_dof, format_body_table, format_body_tree,
                             format_dof_table, format_joint_table, qpos_slice, qvel_slice, wrist_axes_centre)
from armbook.joints import path_joints, sample_q, scalar_joints, set_q
from armbook.models import check_id, joint_id, load, load_model, site_id
from armbook.exercises.ch01_anatomy import EXERCISE_1_2_XML, check_exercise_1_1, check_exercise_1_2

ARM_JOINTS = [j.name for j in path_joints(load_model("arm6"), "end_effector")]  # j1..j6: the chain to the tool

# %% [markdown]
# ## A serial chain of links and joints
#
# An industrial arm is a **serial chain** (串联链): each joint connects one link to the next,
# from the base out to the tool.
#
# ```
# base ─J1─ link1 ─J2─ link2 ─J3─ link3 ─J4─ link4 ─J5─ link5 ─J6─ link6 (flange) ── tool
# ```
#
# A link is rigid; a joint adds one way for the next link to move, described by one number,
# the **joint variable**. Two kinds of joint cover almost every arm:
#
# | MuJoCo name | textbook name | motion | joint variable | unit |
# |---|---|---|---|---|
# | `hinge` | revolute joint (旋转关节) | rotation about a fixed axis | angle $\theta$ | rad |
# | `slide` | prismatic joint (移动关节) | translation along a fixed axis | distance $d$ | m |
#
# Our arm has six hinges; its only slides are the gripper's fingers.
#
# ## The MJCF elements, on a toy
#
# MuJoCo describes a robot in an XML format, MJCF. Four elements build an arm:
#
# * `<body>` is a rigid link. Bodies nest, and a child's `pos` is the offset of its frame from
#   the parent's frame: that offset *is* the link length.
# * `<joint>` inside a body says how the body moves relative to its parent: a `name`, a `type`
#   (`hinge` or `slide`), an `axis` in the body's own frame, and a `range`.
# * `<geom>` gives a body a shape (for collisions and drawing), set by its `type` and `size`.
# * `<site>` is a massless, non-colliding marker, such as the tool centre point.
#
# A complete model with two bodies, one joint of each kind and one geom of each common type:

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
# The printout is read back from the compiled model, so it shows what MuJoCo made of each line.
# The pedestal belongs to `world`, the fixed root of every model. `arm` hangs 0.06 m above the
# world origin and turns about its $Y$ axis; `slider` sits 0.3 m up the arm and slides along its
# own $Z$ axis. What the three `size` numbers mean depends on the geom type:
#
# | geom type | shape | `size` means |
# |---|---|---|
# | `sphere` | ball | radius |
# | `capsule` | cylinder with half-sphere caps (the usual link shape) | radius, half-length of the cylinder part (or `fromto` for the end points) |
# | `cylinder` | flat-ended cylinder | radius, half-height |
# | `box` | cuboid | three half-sizes along $x$, $y$, $z$ |
#
# Sizes are *half* sizes: the pedestal above, `size="0.05 0.03"`, is 0.06 m tall.
#
# A trap hides in the first line: MJCF measures angles in **degrees** unless the model says
# `<compiler angle="radian"/>` (the book's models all do). Without it, `range="-1.57 1.57"` is
# ±1.57 degrees:

# %%
toy_in_degrees = mujoco.MjModel.from_xml_string(TOY_XML.replace('<compiler angle="radian"/>', ""))
for name, m in [("with angle=radian", toy), ("without it", toy_in_degrees)]:
    lo, hi = m.jnt_range[joint_id(m, "shoulder")]
    print(f"{name:>18}: shoulder range {lo:+.4f} .. {hi:+.4f} rad = {np.degrees(lo):+.2f} .. {np.degrees(hi):+.2f} deg")

# %% [markdown]
# Set both joint variables (radians, metres), run the kinematics, and the tip lands where the
# geometry says: it is $0.3 + d + 0.12$ m from the shoulder, so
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
# The `block` to pick up hangs directly from `world`. Each body's offset from its parent, and
# each joint with its axis in its body's frame:

# %%
print(format_body_table(arm))
print()
print(format_joint_table(arm))

# %% [markdown]
# Three things to notice:
#
# * The "link lengths" are the `pos` offsets: the upper arm is `link3.pos`, 0.26 m up from the
#   shoulder axis; the forearm is `link4.pos` $= (-0.28, 0, 0.03)$, so the chapter's "0.28 m" is
#   only its part along the forearm (the last column gives the full 0.2816 m).
# * `link5` and `link6` have offset zero: J4, J5 and J6 share one origin, the wrist centre.
# * The finger joints are slides that open in opposite directions, along $\pm Y$ of `link6`
#   (the tool points along $-X$ of `link6`).
#
# ## Names and ids: MuJoCo's silent `-1`
#
# MuJoCo's arrays are indexed by **id**; `mujoco.mj_name2id(model, kind, name)` turns a name
# into one, with two pitfalls. For a name it does not know it returns **-1**, and NumPy reads
# index -1 as "the last one", silently. And `kind` (`mjOBJ_BODY`, `mjOBJ_JOINT`,
# `mjOBJ_SITE`, ...) must match the name: each kind has its own names and ids, so `finger_left`
# is a body *and* a joint, with different ids. Both mistakes give numbers, not errors:

# %%
tcp_as_body = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_BODY, "end_effector")  # a site, asked for as a body
print(f"mj_name2id(mjOBJ_BODY, 'end_effector') = {tcp_as_body}: xpos[{tcp_as_body}] = {arm_data.xpos[tcp_as_body]} m, "
      f"which is the last body, {arm.body(arm.nbody - 1).name!r}")
j_finger = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_JOINT, "finger_left")
b_finger = mujoco.mj_name2id(arm, mujoco.mjtObj.mjOBJ_BODY, "finger_left")
print(f"'finger_left' is joint {j_finger} and body {b_finger}; xpos[{j_finger}] is the position of body "
      f"{arm.body(j_finger).name!r}, not of the finger")
for lookup in (lambda: site_id(arm, "end_efector"), lambda: check_id(arm, "body", tcp_as_body)):
    try:
        lookup()
    except (KeyError, ValueError) as err:
        print(f"armbook refuses: {type(err).__name__}: {err}")

# %% [markdown]
# armbook's `site_id`, `joint_id` and `body_id` (in `armbook.models`) fix the kind and raise,
# listing the names that exist, where `mj_name2id` returns -1; `check_id` refuses an id outside
# $0 \ldots n-1$.
#
# ## Exercise 1.1: which joints move a body?
#
# A joint moves its own body and everything below it in the tree. From the tables above:
# which joints move the body `finger_right`? What type is the joint `finger_right`, and what
# is its axis in its body's frame? The answer
# below is a typical first attempt: read what the checker says, then change it and run the
# cell again.
#
# <details><summary>Hint</summary>
#
# Walk the tree from `finger_right` up to `world` and collect the joints of every body you
# pass. The axis is the `axis` column of the joint table, which is in the body's own frame.
#
# </details>
#
# <details><summary>Solution</summary>
#
# `finger_right` hangs from `link6`, which hangs from `link5`, ..., `link1`, `base`, `world`:
# it is moved by `j1` to `j6` and by its own joint. `finger_left` is a sibling, not an
# ancestor, so it does not move `finger_right`. The joint is a slide (range in metres) with
# axis $(0, -1, 0)$: it opens towards $-Y$, opposite to `finger_left`.
#
# ```python
# my_joints = ["j1", "j2", "j3", "j4", "j5", "j6", "finger_right"]
# my_type, my_axis = "slide", (0, -1, 0)
# ```
#
# </details>

# %%
my_joints = ["finger_left", "finger_right"]  # the gripper's two joints
my_type, my_axis = "slide", (0, 1, 0)
print(check_exercise_1_1(my_joints, my_type, my_axis))

# %% [markdown]
# ## Live demo: drive the arm
#
# One slider per arm joint (degrees), plus `gripper` for both fingers. The readout shows the
# pose of the **TCP** (tool centre point, the `end_effector` site) in the world frame: its
# position, and its orientation as a quaternion $(w, x, y, z)$ and as a rotation matrix. The
# thin lines are the wrist axes: move J5 through zero and watch the J4 and J6 lines merge.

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
# The last three axes, J4 (forearm roll), J5 (wrist pitch) and J6 (tool roll), are built to
# pass through one point, the **wrist centre** (腕心), like a human wrist. Test it as a claim
# about lines: MuJoCo reports each hinge axis in the world as an anchor (`data.xanchor`) and a
# direction (`data.xaxis`), and `wrist_axes_centre` finds the point closest to the three lines
# (least squares) and how far each line passes from it. Five random configurations:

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
# The axes miss a common point by about $10^{-16}$ m, double precision's rounding: they meet,
# and the point stays 0.2816 m from the J3 anchor (it is the origin of `link4`).
#
# **Why this matters.** J4 to J6 rotate the wrist *about* the wrist centre, so its position
# depends on J1 to J3 only, while J4 to J6 still turn the tool to (almost) any orientation.
# Inverse kinematics therefore splits in two (chapter 8): place the wrist centre with J1 to J3,
# then orient the tool with J4 to J6. At J5 = 0 the J4 and J6 axes coincide and the arm loses
# a direction of motion: the wrist singularity of chapter 7. A deep dive after the Summary
# measures both claims.
#
# ## Degrees of freedom (自由度)
#
# The **degrees of freedom** (DOF) of an arm are the number of independent ways it can move;
# for a serial arm, the number of joints that move the tool. The source chapter's table:
#
# | robot | DOF | what it can do |
# |---|---|---|
# | 2-axis planar arm | 2 | put its tip at a point of its plane, with no control of the tip's direction |
# | 3-axis planar arm (the arm part of a SCARA) | 3 | a point in the plane plus one rotation about the plane's normal |
# | 6-axis industrial arm | 6 | any position and any orientation of the tool, within its workspace |
# | 7-axis collaborative arm | 7 | the same six, plus one redundant DOF: the elbow can move while the tool stays still |
#
# ("A point of its plane" means a point of the workspace ring of [chapter 4](04_workspace.ipynb);
# a real SCARA has 4 joints, for $x$, $y$, $z$ and one rotation.)
#
# **Why six?** Placing a rigid body takes six numbers: three for the position and three for
# the orientation (roll, pitch, yaw, say). Fewer joints cannot set all six; more leave joints
# to spare. "Any" has fine print, which [chapter 4](04_workspace.ipynb) works out for a 2-link
# arm: the target must be inside the workspace, within the joint limits, and away from
# singular configurations like the straight wrist.
#
# The **end effector** (末端执行器) is the part that does the work (a gripper, a suction cup, a
# torch); the **TCP** is the point the task is about. Measured: in how many independent
# directions each model's TCP can move at a random configuration (the rank of its Jacobian):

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
# MuJoCo keeps a model's whole configuration in `data.qpos` (length `model.nq`) and its
# velocity in `data.qvel` (length `model.nv`). A hinge or slide has one of each; the block, a
# free body (`freejoint`), does not:

# %%
print(format_dof_table(arm))

# %% [markdown]
# A free body has six degrees of freedom, so its velocity takes six numbers: a linear velocity
# (m/s) and an angular velocity (rad/s). Its position takes seven: its centre (3) and its
# orientation as a **unit quaternion** $(w, x, y, z)$ (4), whose constraint
# $w^2 + x^2 + y^2 + z^2 = 1$ takes the extra number back. (A quaternion is used because every
# set of three angles breaks down somewhere, the same gimbal problem as the straight wrist.) A
# `ball` joint is the rotational half of this: 4 numbers in `qpos`, 3 in `qvel`. So for the arm,
# nq = 6 + 2 + 7 = 15 and nv = 6 + 2 + 6 = 14. The block's part of `qpos`:

# %%
block = arm_data.qpos[qpos_slice(arm, "block_free")]
p_block, quat_block = block[:3], block[3:]
print(f"block position {p_block} m, quaternion (w, x, y, z) {quat_block}, norm {np.linalg.norm(quat_block):.15f}")

# %% [markdown]
# A model to practise on, with a ball-joint shoulder, a three-finger gripper and a free parcel:

# %%
print(EXERCISE_1_2_XML)

# %% [markdown]
# ## Exercise 1.2: count the state of a model
#
# Without compiling the model above, count its `nq`, its `nv`, and the degrees of freedom that
# move the tool site `tcp`. The stored answer is a typical first attempt: read what the checker
# says, then change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Make a table of the joints with their `qpos` and `qvel` widths (hinge and slide 1 and 1,
# ball 4 and 3, free 7 and 6) and sum the columns. For the tool, keep only the joints of the
# bodies on the way from `world` down to the body that holds `tcp`, counted by velocity.
#
# </details>
#
# <details><summary>Solution</summary>
#
# | joint | type | qpos | qvel | moves `tcp` |
# |---|---|---|---|---|
# | waist, elbow, wrist | hinge | 3 × 1 | 3 × 1 | yes, 3 |
# | shoulder | ball | 4 | 3 | yes, 3 |
# | finger_a, finger_b, finger_c | slide | 3 × 1 | 3 × 1 | no (they move the fingers) |
# | parcel_free | free | 7 | 6 | no (another branch) |
#
# So nq = 3 + 4 + 3 + 7 = 17, nv = 3 + 3 + 3 + 6 = 15, and the tool has 3 + 3 = 6 degrees of
# freedom. Check with `m = mujoco.MjModel.from_xml_string(EXERCISE_1_2_XML); m.nq, m.nv`.
#
# ```python
# my_nq, my_nv, my_tool_dof = 17, 15, 6
# ```
#
# </details>

# %%
my_nq, my_nv, my_tool_dof = 15, 15, 9  # "one number per degree of freedom", fingers included
print(check_exercise_1_2(my_nq, my_nv, my_tool_dof))

# %% [markdown]
# ## Check yourself
#
# 1. Where in an MJCF file do you read the length of a link, and how long is the arm's
#    elbow-to-wrist link?
# 2. How tall is `<geom type="cylinder" size="0.05 0.03"/>`?
# 3. Why does the wrist centre not move when J4, J5 or J6 turn, and what does that buy an IK
#    solver?
# 4. What goes wrong at J5 = 0?
# 5. A model has 7 hinges and two free bodies. What are `nq` and `nv`?
# 6. You look up a site with `mj_name2id(model, mjOBJ_BODY, name)`. What can go wrong?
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
# 6. The kind is wrong: it finds a body of that name if there is one (a different object), or
#    returns -1, and indexing with -1 silently reads the last body. Use `site_id(model, name)`.
#
# </details>
#
# ## Summary
#
# * An arm is a serial chain of links and joints: a hinge has an angle (rad), a slide a
#   distance (m).
# * In MJCF a `body`'s `pos` is its offset from the parent (the link length), a `joint` has a
#   type, an axis in the body frame and a range, a `geom` a shape (sizes are radii and
#   half-sizes), a `site` marks a point such as the TCP. Angles are degrees unless the compiler
#   says radians.
# * A joint moves its body and everything below it. Look names up with armbook's `site_id`,
#   `joint_id`, `body_id`: `mj_name2id` returns -1 for a missing name (read as the last element)
#   and needs the matching `mjtObj` kind.
# * The arm's J4, J5 and J6 axes meet in one point (to about $10^{-16}$ m): the wrist centre
#   depends on J1 to J3 only, which splits IK into position and orientation.
# * Six DOF place a rigid body. MuJoCo's `nq` counts position numbers and `nv` velocities: for
#   arm6 15 and 14, because the free block's orientation is a unit quaternion (4 numbers) but
#   its angular velocity has 3.

# %% [markdown]
# ## Deep dive: the spherical wrist, measured
#
# *For readers who want the numbers behind "the wrist axes meet" and "position and orientation
# come apart"; the rest of the book does not depend on this section.*
#
# The worst case over many more configurations than the five above:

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
# Now check both halves of the split: keep J1 to J3 and randomise the wrist, then the other way
# round.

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
# wrist joints fixed and J1 to J3 random the centre travels across the workspace. The step back
# from the TCP pose to the wrist centre, against the least-squares point of the three axes:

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
# **The wrist singularity, previewed.** J4 and J6 both roll about the $X$ axis of their own
# bodies, with J5 between them. At J5 = 0 nothing tilts the J6 axis away from the J4 axis:
# turning J4 by some angle and J6 back by the same angle leaves the tool where it was. The rank
# of the Jacobian (chapter 6) counts the independent directions in which the TCP can move:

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
# The angle between the J4 and J6 axes is exactly the J5 angle, and with the wrist straight the
# TCP has one direction fewer. Chapter 7 comes back to what that does to an IK solver.

# %% [markdown]
# ## Deep dive: a quaternion joint in motion
#
# *For readers curious how MuJoCo turns 14 velocities into a change of 15 positions; the rest
# of the book does not depend on this section.*
#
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
# ## Deep dive: the common arm configurations
#
# *Where the book's arm sits among the standard designs, for orientation; the rest of the book
# does not depend on this section.*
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
