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
# # 3 · Forward kinematics
#
# **Learning goals.** After this chapter you can
#
# 1. say what forward and inverse kinematics take in and give back, and why forward
#    kinematics always has exactly one answer;
# 2. compute the tip of a planar 2-link arm with trigonometry and with a product of
#    homogeneous transforms, and check both against MuJoCo;
# 3. read a Denavit–Hartenberg table, derive the real one for the book's 6-axis arm, and add
#    the two fixed transforms that place it in the world and on the tool;
# 4. recognise stale MuJoCo results (the "forgot `mj_forward`" bug) and know which MuJoCo
#    stage computes what.
#
# **Forward kinematics** (正运动学, FK) goes from the joints to the tool: given every joint
# value $q$, where is the tool, and how is it turned? The answer is a product of rigid
# transforms, one fixed offset and one joint motion per link, multiplied from the base outwards.
# A product of matrices always exists and is unique, so every joint vector within the limits
# gives **exactly one** tool pose, and computing it is cheap and never fails.
#
# **Inverse kinematics** (逆运动学, IK) goes the other way: given a tool pose you want, which
# joint values produce it? A target outside the workspace has **no** solution, a point inside a
# 2-link arm's ring has **two** (elbow up and elbow down, as chapter 4 showed), and a 6-axis arm
# with a spherical wrist, like ours, can reach one pose in up to eight ways, or in infinitely
# many at a singularity. IK needs
# choices, checks and usually iterations; later chapters build it on top of this one, because
# every IK method calls FK again and again to see how close it got.

# %%
import armbook  # noqa: F401  (sets up headless rendering before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.fk, armbook.planar, armbook.dh (this chapter's concept modules)
from armbook.dh import dh_table_from_model, fk_dh_world
from armbook.exercises.ch03_forward_kinematics import check_exercise_1
from armbook.fk import KinematicChain, fk_mujoco
from armbook.frames import make_transform, transform_point
from armbook.jacobian import site_jacobian
from armbook.models import body_id, load, site_id
from armbook.planar import fk_2link
from armbook.so3 import rot_y

# %% [markdown]
# ## One configuration, three ways
#
# The chapter's example: a planar 2-link arm with $L_1 = L_2 = 0.3$ m at
# $q = (45°, -30°)$. As everywhere in this book the arm moves in the $XZ$ plane, both hinges
# turn about $+Y$, and an angle is measured from straight up ($+Z$) towards $+X$.
#
# **1. Trigonometry.** Link 1 points at angle $q_1$; link 2 is carried by link 1, so it points
# at $q_1 + q_2$. Add the two link vectors:
#
# $$x = L_1 \sin q_1 + L_2 \sin(q_1 + q_2), \qquad z = L_1 \cos q_1 + L_2 \cos(q_1 + q_2).$$

# %%
L1 = L2 = 0.3
q = np.radians([45.0, -30.0])
tip_formula = fk_2link(q, L1, L2)
link1 = L1 * np.array([np.sin(q[0]), np.cos(q[0])])
link2 = L2 * np.array([np.sin(q[0] + q[1]), np.cos(q[0] + q[1])])
print(f"link 1 contributes (x, z) = ({link1[0]:.4f}, {link1[1]:.4f}) m")
print(f"link 2 contributes (x, z) = ({link2[0]:.4f}, {link2[1]:.4f}) m")
print(f"tip by the formula:         ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m")

# %% [markdown]
# **2. A product of homogeneous transforms.** Walk along the arm: turn by $q_1$ about $Y$, move
# $L_1$ along the link's own $+Z$, turn by $q_2$, move $L_2$. Each step is a 4×4 transform, and
# the tip is the origin of the last frame:
#
# $$T_{\text{world,tip}} = R_y(q_1)\, \mathrm{Trans}_z(L_1)\, R_y(q_2)\, \mathrm{Trans}_z(L_2).$$
#
# The order matters: the translation comes *after* the rotation, so it runs along the already
# turned link. Nothing here knows about sines of sums; the matrix product works them out.

# %%
def turn(angle):
    return make_transform(rot_y(angle), np.zeros(3))


def along_z(length):
    return make_transform(np.eye(3), [0.0, 0.0, length])


T_world_tip = turn(q[0]) @ along_z(L1) @ turn(q[1]) @ along_z(L2)
tip_transforms = transform_point(T_world_tip, np.zeros(3))[[0, 2]]
print(f"tip by transforms:  ({tip_transforms[0]:.4f}, {tip_transforms[1]:.4f}) m")

# %% [markdown]
# **3. MuJoCo.** The book's 2-link model, `planar_2link`, has a 0.25 m forearm, so it is not
# this arm. Rather than edit a model, we use `planar_3link`, whose first two links are exactly
# 0.3 m each (read from the file below) and turn about $+Y$ like ours. The origin of its body
# `link2` is where the third joint sits: the end of the second link. That point does not depend
# on the third joint at all, so it *is* the tip of our 2-link arm, whatever $q_3$ is (the cell
# checks that too).

# %%
model3, data3 = load("planar_3link")
print("link offsets in the model:", model3.body("link1").pos, model3.body("link2").pos, "m")
end_of_link2 = body_id(model3, "link2")
for q3 in (0.0, 1.0):
    data3.qpos[:] = [q[0], q[1], q3]
    mujoco.mj_kinematics(model3, data3)
    tip_mujoco = data3.xpos[end_of_link2][[0, 2]]
    print(f"q3 = {q3}: tip by MuJoCo ({tip_mujoco[0]:.4f}, {tip_mujoco[1]:.4f}) m")

# %%
results = np.array([tip_formula, tip_transforms, tip_mujoco])
print(f"(x, z) = ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m by all three methods")
print(f"largest disagreement between them: {np.abs(results - results[0]).max():.1e} m")

# %% [markdown]
# All three agree to the last bit of double precision. The chapter's hand calculation adds the
# contributions after rounding each to 4 decimals, which moves $x$ by one unit in the last
# place; rounding at the end gives the notebook's value:

# %%
rounded_parts = link1.round(4) + link2.round(4)
print(f"sum of the rounded contributions: ({rounded_parts[0]:.4f}, {rounded_parts[1]:.4f}) m")
print(f"exact sum, then rounded:          ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m")

# %% [markdown]
# ## Live demo: the two link vectors
#
# Move `q1` and `q2`. The blue arrow is link 1's contribution, the green one link 2's; the tip
# is their sum. The readout computes the tip both by the formula and by the product of
# transforms, every time. Watch link 2's arrow when you move `q1` alone: it turns too, because
# its direction is $q_1 + q_2$. The two scrubbers below the demo work without Python.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import two_link_fk

two_link = two_link_fk(L1, L2, q_deg=(45.0, -30.0))
two_link.offline("q1", np.linspace(-90, 90, 25), title="Turn the shoulder q1 (q2 = -30°)")
two_link.offline("q2", np.linspace(-150, 150, 25), title="Bend the elbow q2 (q1 = 45°)")
two_link

# %% [markdown]
# ## The 6-axis arm: the same product, six times
#
# For `arm6` we cannot draw a plane, but the recipe is the same. Walk from the world to the tool
# site `end_effector`; for each body multiply its fixed offset from its parent (from the MJCF
# file) and then its joint's rotation about its axis:
#
# $$T_{\text{world,tool}}(q) = \prod_{k=1}^{6} \big[\, T(p_k)\, \mathrm{Rot}(\hat a_k, q_k) \,\big]\; T_{\text{link6,tool}} .$$
#
# `armbook.fk.KinematicChain.from_model` reads exactly those offsets and axes from the model, and
# its `fk(q)` multiplies them out. MuJoCo's own `mj_kinematics` does the same recursion inside;
# `armbook.fk.fk_mujoco` asks it. Before comparing them over many configurations, a third,
# classical way.
#
# ## Denavit–Hartenberg parameters
#
# **DH parameters** (DH 参数) describe each link with four numbers instead of a full offset and
# axis. Frame $i-1$ is attached so that its $z$ axis *is* joint $i$'s axis; then one standard
# transform carries frame $i-1$ to frame $i$:
#
# $$T_{i-1,i} = \mathrm{Rot}_z(\theta_i)\; \mathrm{Trans}_z(d_i)\; \mathrm{Trans}_x(a_i)\; \mathrm{Rot}_x(\alpha_i)$$
#
# | parameter | meaning | for a hinge |
# |---|---|---|
# | $a_i$ | distance between axes $z_{i-1}$ and $z_i$, along their common normal $x_i$ | fixed |
# | $\alpha_i$ | angle from $z_{i-1}$ to $z_i$, about $x_i$ | fixed |
# | $d_i$ | offset along $z_{i-1}$ from frame $i-1$'s origin to the common normal | fixed |
# | $\theta_i$ | angle from $x_{i-1}$ to $x_i$, about $z_{i-1}$ | $q_i$ + a fixed offset |
#
# The chapter shows a "typical" 6-axis table with $\alpha = 90°, 0, 0, -90°, 90°, 0$. That is
# only the *shape* of such a table: the real numbers depend on where each axis is, which way
# it points, and on choices (where frame 0 sits, which way an $x$ axis points when two axes
# intersect). Our arm's axes are J1 about $Z$, J2 and J3 about $Y$, J4 about $X$, J5 about $Y$,
# J6 about $X$, and `armbook.dh.dh_table_from_model` derives the table from the model's joint
# axes at $q = 0$ with the textbook recipe (every number below is read from `arm6.xml`):

# %%
model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
table = dh_table_from_model(model, "end_effector")
print(table)

# %% [markdown]
# Row by row, against the model file:
#
# * **J1 → J2**: the vertical J1 axis and the horizontal J2 axis meet at right angles, so
#   $a_1 = 0$, $\alpha_1 = 90°$, and $d_1$ is the turret height from the top of the pedestal up
#   to the shoulder axis.
# * **J2 → J3**: parallel axes (both about $Y$). $a_2$ is the upper-arm length. Its common normal
#   runs straight up while $x_1$ points forward, hence the $\theta$ offset of 90°.
# * **J3 → J4**: the pitch axis J3 and the roll axis J4 do not meet: J4 runs 0.03 m above the
#   elbow axis (the `link4` offset in the file), which becomes $a_3$, and the axes are
#   perpendicular, $\alpha_3 = -90°$. This row is where our arm departs from the "typical" shape.
# * **J4 → J5**: the forearm. J4 points along $+X$ while the forearm reaches towards $-X$, so the
#   wrist centre lies *behind* frame 3's origin along $z_3$: $d_4$ is minus the forearm length.
# * **J5, J6**: a spherical wrist, all three wrist axes through one point ($a = d = 0$).
#   Frame 6 is placed on the tool point, again along $-X$, so $d_6$ is minus the distance from
#   the wrist centre to the tool centre point.
#
# A DH table says nothing about where the robot stands or what tool it holds. Two fixed
# transforms complete it: $T_{\text{world},0}$ (the pedestal: frame 0 sits on the J1 axis at the
# top of the 0.1 m pedestal, turned so that $x_0$ points to the arm's front, $-X$) and
# $T_{6,\text{tool}}$ (only a rotation here, because frame 6 already sits on the site):
#
# $$T_{\text{world,tool}}(q) = T_{\text{world},0}\; T_{0,1}(q_1) \cdots T_{5,6}(q_6)\; T_{6,\text{tool}} .$$

# %%
print("T_world_dh0 =\n", table.T_world_dh0.round(4) + 0.0)
print("T_dh6_tool =\n", table.T_dhn_site.round(4) + 0.0)

# %% [markdown]
# ### Three ways, 2000 configurations
#
# Now the claim "they agree" as a measurement: 2000 seeded random joint vectors within the
# joint limits, the pose computed by (1) the chained transforms read from the model, (2) the
# DH table with its two fixed transforms, and (3) MuJoCo. Positions are compared in metres,
# rotations by the largest entry of the difference of the two rotation matrices.

# %%
Q = chain.sample_q(2000, np.random.default_rng(3))
worst = {"chain": [0.0, 0.0], "DH": [0.0, 0.0]}
for q6 in Q:
    T_mujoco = fk_mujoco(model, data, chain, q6)
    for name, T in (("chain", chain.fk(q6)), ("DH", fk_dh_world(table, q6))):
        worst[name][0] = max(worst[name][0], np.abs(T[:3, 3] - T_mujoco[:3, 3]).max())
        worst[name][1] = max(worst[name][1], np.abs(T[:3, :3] - T_mujoco[:3, :3]).max())
for name, (dp, dR) in worst.items():
    print(f"{name:>5} vs MuJoCo over {len(Q)} q: worst position {dp:.0e} m, worst rotation entry {dR:.0e}")
print("all within 1e-12:", max(max(v) for v in worst.values()) < 1e-12)

# %% [markdown]
# Round-off level, for both. At run time the three share no code: a walk over the model's
# bodies, a table of 24 numbers (derived once, from the axes at $q = 0$), and MuJoCo's C
# implementation. Agreement at 2000 other configurations is the real test of the derived table. The tests in `tests/test_dh.py` also move
# bodies in the model and check that the table follows.
#
# ## Live demo: DH frames riding on the arm
#
# The arm is drawn see-through so that the DH frames inside it show: each red arrow is an
# $x_i$ axis, each blue arrow a $z_i$ axis (the axis of the next joint). Turn a joint and watch
# which frames move: joint $i$ carries frames $i$ to 6 and leaves frames 0 to $i-1$ where they
# are. The readout compares the tool position from the DH product with MuJoCo's.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import arm6_dh_frames

frames_demo = arm6_dh_frames()
frames_demo.offline("j2", np.linspace(-50, 50, 21), title="Shoulder j2: frames 2 to 6 move, 0 and 1 stay")
frames_demo.offline("j4", np.linspace(-180, 180, 25), title="Forearm roll j4: only the wrist frames turn")
frames_demo

# %% [markdown]
# ## Pitfall: forgot `mj_forward`
#
# MuJoCo keeps the joint values (`data.qpos`) and everything computed from them (`site_xpos`,
# `xpos`, the quantities Jacobians are made from) in the same `MjData`, and it recomputes the
# second only when asked. Writing `qpos` changes nothing else. The cells below use plain
# `mujoco` calls on purpose, so that the mistake is the one you would make in your own code.
#
# **A stale position.** `load` ran `mj_forward` at $q = 0$. Set new joint values and read the
# tool position before and after recomputing:

# %%
model, data = load("arm6")
ee = site_id(model, "end_effector")
q_new = np.array([0.5, -0.4, 0.9, 0.3, -0.6, 0.2])
p_at_load = data.site_xpos[ee].copy()
data.qpos[:6] = q_new
p_read_now = data.site_xpos[ee].copy()  # qpos changed, nothing recomputed
mujoco.mj_forward(model, data)
p_true = data.site_xpos[ee].copy()
print("tool at load time (q = 0):         ", p_at_load.round(4))
print("read right after setting qpos:     ", p_read_now.round(4))
print("after mj_forward (the real answer):", p_true.round(4))

# %% [markdown]
# The second line is the first line again: no error, no warning, just the old answer.
#
# **A stale Jacobian.** `mj_jacSite` does not look at `qpos` either; it assembles the Jacobian
# from quantities stored in `data` by earlier stages. `site_jacobian(..., recompute=False)` is
# `mj_jacSite` exactly as MuJoCo gives it, with the columns of the arm's six joints:

# %%
model, data = load("arm6")  # forwarded at q = 0
J_pos_at_load, _ = site_jacobian(model, data, "end_effector", recompute=False)
data.qpos[:6] = q_new
J_pos_stale, _ = site_jacobian(model, data, "end_effector", recompute=False)
mujoco.mj_forward(model, data)
J_pos_fresh, _ = site_jacobian(model, data, "end_effector", recompute=False)
print(f"stale vs fresh Jacobian: largest difference {np.abs(J_pos_stale - J_pos_fresh).max():.4f} m/rad")
print(f"stale vs the one at q = 0: largest difference {np.abs(J_pos_stale - J_pos_at_load).max():.1e} m/rad")

# %% [markdown]
# The stale Jacobian is exactly the Jacobian of the old configuration, not zeros. An IK loop fed
# with it steps in a wrong direction and converges slowly or not at all.
#
# **When is the Jacobian all zeros?** The chapter's troubleshooting table says "`mj_jacSite`
# returns all zeros → you forgot `mj_forward`". Test it on an `MjData` that has never been
# through any computation:

# %%
fresh = mujoco.MjData(model)
fresh.qpos[:6] = q_new
for field in ("site_xpos", "xpos", "xanchor", "xaxis", "cdof", "subtree_com"):
    print(f"fresh MjData: largest |{field}| = {np.abs(getattr(fresh, field)).max()}")
J_pos, J_rot = site_jacobian(model, fresh, "end_effector", recompute=False)
print("mj_jacSite on it: all zeros?", not J_pos.any() and not J_rot.any())

# %% [markdown]
# So the claim holds in one situation: a brand-new `MjData` whose position stages never ran.
# On an `MjData` that was computed once before, as every `MjData` from `armbook.models.load`
# is, forgetting the update gives a **stale**, non-zero Jacobian (the cell before), which is
# harder to notice.
#
# **What is the minimum?** `mj_jacSite` reads three things: the site position `site_xpos`
# (from `mj_kinematics`), and `cdof` (each joint's motion axis as a 6-D vector) with
# `subtree_com` (the reference point those are expressed about), both from `mj_comPos`. The
# MuJoCo programming guide only says that the position-dependent stages must have run for the
# current state, and that to be safe one calls `mj_forward` first. Measure each recipe on a fresh `MjData` against
# `mj_forward`, plus the mixed case of an `MjData` computed at $q = 0$ whose `qpos` then
# changed and only `mj_kinematics` was rerun (that is what a view update does):

# %%
print("MuJoCo", mujoco.__version__)
mujoco.mj_forward(model, fresh)
J_ref = np.hstack(site_jacobian(model, fresh, "end_effector", recompute=False))
recipes = {
    "nothing": [],
    "mj_kinematics only": [mujoco.mj_kinematics],
    "mj_comPos only": [mujoco.mj_comPos],
    "mj_kinematics + mj_comPos": [mujoco.mj_kinematics, mujoco.mj_comPos],
    "mj_forward": [mujoco.mj_forward],
}
for name, stages in recipes.items():
    d = mujoco.MjData(model)
    d.qpos[:6] = q_new
    for stage in stages:
        stage(model, d)
    J = np.hstack(site_jacobian(model, d, "end_effector", recompute=False))
    print(f"fresh, {name:<26}: all zeros {str(not J.any()):<5}  error vs mj_forward {np.abs(J - J_ref).max():.1e}")
model, used = load("arm6")  # computed at q = 0
J_old = np.hstack(site_jacobian(model, used, "end_effector", recompute=False))
used.qpos[:6] = q_new
mujoco.mj_kinematics(model, used)
J = np.hstack(site_jacobian(model, used, "end_effector", recompute=False))
print(f"used at q = 0, then mj_kinematics only: all zeros {str(not J.any()):<5}  error vs mj_forward "
      f"{np.abs(J - J_ref).max():.1e}, vs the q = 0 Jacobian {np.abs(J - J_old).max():.1e}")

# %% [markdown]
# What MuJoCo 4.0.1 does, measured:
#
# * `mj_kinematics` alone is **not** enough. On a fresh `MjData` it leaves `cdof` at zero, so the
#   Jacobian is still all zeros; on a used one it mixes new positions with old axes and gives a
#   Jacobian that is neither the old nor the new one.
# * `mj_comPos` alone is not enough either: it builds `cdof` from the joint axes and anchors
#   that `mj_kinematics` computes, which are still zero.
# * `mj_kinematics` followed by `mj_comPos` gives the same Jacobian as `mj_forward`, exactly:
#   that pair is the minimum. `mj_forward` does much more (velocities, forces, contacts), so
#   it is the safe default and the pair is the fast path inside a tight IK loop.
#
# So the fix for the troubleshooting row is: after every change of `qpos`, run `mj_forward`
# (or at least `mj_kinematics` and `mj_comPos`) before reading positions or Jacobians.
#
# ## Exercise 1
#
# A planar 2-link arm has $L_1 = L_2 = 0.3$ m. With the joints at $q = (45°, -30°)$, where is
# the tip $(x, z)$? Work it out on paper: first the end of link 1, then link 2's contribution
# (which angle does link 2 point at?), then add them. Type your answer in metres and run the
# check. The answer filled in below is a typical first attempt; the checker says what went
# wrong. Then put in your own.

# %%
my_answer = (0.0621, 0.4719)
print(check_exercise_1(my_answer))

# %% [markdown]
# ## Check yourself
#
# 1. Why does forward kinematics always have exactly one answer, while inverse kinematics may
#    have none or several?
# 2. In the 2-link formula, why does link 2 use the angle $q_1 + q_2$ and not $q_2$?
# 3. In $T = R_y(q_1)\,\mathrm{Trans}_z(L_1)\cdots$, what goes wrong if you swap the first two
#    factors?
# 4. A DH row has $a_i = 0$ and $\alpha_i = 90°$. What does it tell you about joints $i$ and
#    $i+1$?
# 5. Why are $d_4$ and $d_6$ negative in our arm's table?
# 6. You change `data.qpos` on an `MjData` that was computed before and call `mj_jacSite`.
#    Do you get zeros? What is the cheapest correct fix?
#
# <details><summary>Answers</summary>
#
# 1. FK is a product of matrices, each fully determined by one joint value; a product always
#    exists and is unique. IK asks which inputs give a wanted output, and a map can miss a
#    target (outside the workspace) or hit it from several inputs (elbow up/down, wrist flips).
# 2. Link 2 is mounted on link 1: when the shoulder turns, the forearm turns with it. Its
#    direction in the world is the shoulder angle plus the elbow angle.
# 3. $\mathrm{Trans}_z(L_1)\,R_y(q_1)$ first moves straight up by $L_1$ and only then turns:
#    the elbow always ends up at $(0, L_1)$ whatever $q_1$ is. The translation must follow the
#    rotation so that it runs along the turned link.
# 4. Their axes intersect ($a_i = 0$: no distance along the common normal) at right angles
#    ($\alpha_i = 90°$), like our J1 and J2, or the wrist axes.
# 5. J4 and J6 turn about $+X$ of their links while the forearm and the tool reach towards
#    $-X$, so the next frame lies in the negative $z$ direction of the previous one. DH allows
#    negative offsets; flipping an axis instead would flip the sign of the joint angle.
# 6. No: you get the stale Jacobian of the previous configuration. Zeros only come from a fresh
#    `MjData`. Run `mj_kinematics` then `mj_comPos` (or simply `mj_forward`) first.
#
# </details>
#
# ## Summary
#
# * FK maps joint values to one tool pose, always and uniquely; IK inverts that map and may find
#   zero, one or many answers.
# * The planar 2-link tip by trigonometry, by a product of transforms and by MuJoCo agree to
#   round-off; link 2's direction is $q_1 + q_2$.
# * A DH table describes each link with $(a, \alpha, d, \theta)$; the real table of our arm,
#   derived from the model, differs from the chapter's generic shape, and it needs two fixed
#   transforms (world → frame 0, frame 6 → tool). Chained transforms, DH and MuJoCo agree to
#   round-off over 2000 random configurations.
# * MuJoCo never recomputes on its own: after changing `qpos`, positions and Jacobians stay
#   stale until `mj_forward` (minimum for a Jacobian: `mj_kinematics` + `mj_comPos`). An
#   all-zero Jacobian means a fresh `MjData` that was never computed.
