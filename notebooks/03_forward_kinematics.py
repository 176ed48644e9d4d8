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
# 1. say what forward and inverse kinematics take and give, and why FK has exactly one answer;
# 2. compute a planar 2-link tip by trigonometry and by transforms, and check it with MuJoCo;
# 3. read a Denavit–Hartenberg table (standard or modified) and the two fixed transforms
#    around it, and write the 6-axis arm's FK as a product of transforms yourself;
# 4. recognise stale MuJoCo results (the "forgot `mj_forward`" bug) and know the fix.
#
# **Forward kinematics** (正运动学, FK) goes from the joints to the tool: given every joint
# value $q$, where is the tool, and how is it turned? The answer is a product of rigid
# transforms, one fixed offset and one joint motion per link, multiplied from the base outwards.
# A product of matrices always exists and is unique, so every joint vector gives **exactly
# one** tool pose, cheaply and without fail.
#
# **Inverse kinematics** (逆运动学, IK) goes the other way: which joint values give a wanted
# tool pose? There may be **no** answer (outside the workspace), **two** for a point inside a
# 2-link arm's ring (elbow up and elbow down; chapter 4 draws both), up to eight for our 6-axis
# arm, or infinitely many at a singularity. Later chapters build IK on top of this one: every
# IK method calls FK again and again to see how close it got.

# %%
import armbook  # noqa: F401  (sets up headless rendering before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.fk, armbook.planar, armbook.dh (this chapter's concept modules)
from armbook.dh import (
    ModifiedDHRow,
    ModifiedDHTable,
    dh_table_from_model,
    fk_dh_world,
    fk_modified_dh_world,
    modified_dh_table,
)
from armbook.exercises.ch03_forward_kinematics import (
    EXERCISE_3_2,
    EXERCISE_3_3,
    check_exercise_3_1,
    check_exercise_3_2,
    check_exercise_3_3,
    compare_fk,
)
from armbook.fk import KinematicChain, fk_mujoco
from armbook.frames import invert_transform, make_transform, transform_point  # noqa: F401  (invert_transform: for Exercise 3.3)
from armbook.jacobian import site_jacobian
from armbook.models import body_id, load, site_id
from armbook.planar import fk_2link
from armbook.so3 import rot_x, rot_y, rot_z

# %% [markdown]
# ## One configuration, three ways
#
# The example: a planar 2-link arm with $L_1 = L_2 = 0.3$ m at $q = (45°, -30°)$. As
# everywhere in this book it moves in the $XZ$ plane, both hinges turn about $+Y$, and angles
# are measured from straight up ($+Z$) towards $+X$.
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
# The translation comes *after* the rotation, so it runs along the turned link; the matrix
# product works out the sines of sums by itself.

# %%
def turn(angle):
    return make_transform(rot_y(angle), np.zeros(3))


def along_z(length):
    return make_transform(np.eye(3), [0.0, 0.0, length])


T_world_tip = turn(q[0]) @ along_z(L1) @ turn(q[1]) @ along_z(L2)
tip_transforms = transform_point(T_world_tip, np.zeros(3))[[0, 2]]
print(f"tip by transforms:  ({tip_transforms[0]:.4f}, {tip_transforms[1]:.4f}) m")

# %% [markdown]
# **3. MuJoCo.** The book's `planar_2link` model has a 0.25 m forearm, so we use `planar_3link`,
# whose first two links are 0.3 m each (printed below). The origin of its body `link2` is the
# end of the second link, where the third joint sits: the tip of our 2-link arm, whatever $q_3$
# is (the cell checks that too).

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
# The source chapter rounds each contribution to 4 decimals before adding; that moves x by 1e-4 m:
rounded_parts = link1.round(4) + link2.round(4)
print(f"sum of the rounded contributions: ({rounded_parts[0]:.4f}, {rounded_parts[1]:.4f}) m")
print(f"exact sum, then rounded:          ({tip_formula[0]:.4f}, {tip_formula[1]:.4f}) m")

# %% [markdown]
# ## Live demo: the two link vectors
#
# Move `q1` and `q2`. The blue arrow is link 1's contribution, the green one link 2's; the tip
# is their sum, computed in the readout by the formula and by the transforms. Move `q1` alone:
# link 2's arrow turns too, because its direction is $q_1 + q_2$.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import two_link_fk

two_link = two_link_fk(L1, L2, q_deg=(45.0, -30.0))
two_link.offline("q1", np.linspace(-90, 90, 25), title="Turn the shoulder q1 (q2 = -30°)")
two_link.offline("q2", np.linspace(-150, 150, 25), title="Bend the elbow q2 (q1 = 45°)")
two_link


# %% [markdown]
# ## Exercise 3.1: the 2-link tip by hand
#
# This is exercise 2 of the source chapter. A planar 2-link arm has $L_1 = L_2 = 0.3$ m; where
# is its tip $(x, z)$ at $q = (45°, -30°)$? Work it out on paper without looking above: the end
# of link 1, then link 2's contribution, then the sum. The cell holds a typical first attempt,
# and the checker says what went wrong: put in your answer (m) and run the cell again.
#
# <details><summary>Hint</summary>
#
# Link 2 is carried by link 1: in the world it points at $q_1 + q_2$, not at $q_2$. Angles are
# measured from $+Z$ towards $+X$, so $x$ takes the sine and $z$ the cosine.
#
# </details>
#
# <details><summary>Solution</summary>
#
# Link 1: $0.3\,(\sin 45°, \cos 45°) = (0.2121, 0.2121)$ m. Link 2 points at $45° - 30° = 15°$:
# $0.3\,(\sin 15°, \cos 15°) = (0.0776, 0.2898)$ m. The tip is the sum, $(0.2898, 0.5019)$ m
# (adding the rounded parts gives $x = 0.2897$, as the source chapter writes; both are accepted).
#
# ```python
# my_answer = fk_2link(np.radians([45.0, -30.0]), 0.3, 0.3)
# ```
#
# </details>

# %%
my_answer = (0.0621, 0.4719)
print(check_exercise_3_1(my_answer))

# %% [markdown]
# ## The 6-axis arm: the same product, six times
#
# For `arm6` the recipe is the same. Walk from the world to the tool site `end_effector`; for
# each body multiply its fixed offset from its parent (from the MJCF file), then its joint's
# rotation about its axis:
#
# $$T_{\text{world,tool}}(q) = \prod_{k=1}^{6} \big[\, T(p_k)\, \mathrm{Rot}(\hat a_k, q_k) \,\big]\; T_{\text{link6,tool}} .$$
#
# `armbook.fk.KinematicChain.from_model` reads those offsets and axes from the model, and its
# `fk(q)` multiplies them out; MuJoCo's `mj_kinematics` does the same recursion inside, and
# `armbook.fk.fk_mujoco` asks it. A third, classical way follows.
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
# The source chapter shows a "typical" 6-axis table with $\alpha = 90°, 0, 0, -90°, 90°, 0$:
# only the *shape* of one. The real numbers depend on where each axis is, which way it points,
# and on choices (where frame 0 sits, which way an $x$ axis points when two axes intersect).
# `armbook.dh.dh_table_from_model` derives our arm's table from the joint axes in `arm6.xml`
# at $q = 0$ (J1 about $Z$, J2 and J3 about $Y$, J4 about $X$, J5 about $Y$, J6 about $X$):

# %%
model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
table = dh_table_from_model(model, "end_effector")
print(table)
print("link offsets in arm6.xml: link3", model.body("link3").pos, "m, link4", model.body("link4").pos, "m")

# %% [markdown]
# Row by row, against the model file:
#
# * **J1 → J2**: the vertical J1 and the horizontal J2 axis meet at right angles: $a_1 = 0$,
#   $\alpha_1 = 90°$, and $d_1$ is the height from the top of the pedestal to the shoulder axis.
# * **J2 → J3**: parallel axes (both about $Y$). $a_2$ is the upper-arm length. Its common normal
#   runs straight up while $x_1$ points forward, hence the $\theta$ offset of 90°.
# * **J3 → J4**: the pitch axis J3 and the roll axis J4 do not meet: J4 runs 0.03 m above the
#   elbow axis (the `link4` offset), which becomes $a_3$, and they are perpendicular,
#   $\alpha_3 = -90°$. Here our arm departs from the "typical" shape.
# * **J4 → J5**: the forearm. J4 points along $+X$ while the forearm reaches towards $-X$, so the
#   wrist centre lies *behind* frame 3's origin along $z_3$: $d_4$ is minus the forearm length.
# * **J5, J6**: a spherical wrist, all three axes through one point ($a = d = 0$). Frame 6 sits
#   on the tool point, again along $-X$: $d_6$ is minus the wrist-to-tool distance.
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
# ## Exercise 3.2: two DH rows of a changed arm
#
# A variant of `arm6` has a longer forearm whose roll axis sits higher: its body `link4` sits
# at the offset printed below; nothing else changes. Write rows 3 (J3 → J4) and 4 (J4 → J5) of
# its DH table as $[a\ (\text{m}), \alpha\ (°), d\ (\text{m}), \theta\ \text{offset}\ (°)]$.
# The cell holds a typical first attempt, and the checker says what is wrong in each entry:
# change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Read the J3 → J4 and J4 → J5 bullets above again with the new offset: the height of J4 above
# the elbow axis is the distance between two perpendicular axes that do not meet; the length
# of the forearm is measured along J4's own axis, which points the other way.
#
# </details>
#
# <details><summary>Solution</summary>
#
# The rise of 0.05 m is $a_3$, with $\alpha_3 = -90°$ as before; the forearm of 0.32 m lies along
# $z_3 = +X$ but reaches towards $-X$, so $d_4 = -0.32$ m; $d_3$, $a_4$ and both offsets stay 0.
# To see it computed, change the model and derive the table:
#
# ```python
# variant, _ = load("arm6")
# variant.body("link4").pos[:] = EXERCISE_3_2["pos"]
# print(dh_table_from_model(variant))
# my_rows = [[0.05, -90.0, 0.0, 0.0], [0.0, 90.0, -0.32, 0.0]]
# ```
#
# </details>

# %%
print("link4 in link3: arm6", model.body("link4").pos, "m; the variant", np.array(EXERCISE_3_2["pos"]), "m")
my_rows = [[0.05, -90.0, 0.0, 0.0],  # row 3: a3, alpha3, d3, theta3 offset
           [0.0, 90.0, 0.32, 0.0]]   # row 4: a4, alpha4, d4, theta4 offset
print(check_exercise_3_2(my_rows))

# %% [markdown]
# ## The modified (Craig) DH convention
#
# Craig's textbook and many datasheets use the *modified* DH convention: frame $i$ sits on
# joint $i$'s own axis, and each row multiplies the $x$ part first:
#
# $$T^{\text{mod}}_{i-1,i} = \mathrm{Rot}_x(\alpha_{i-1})\; \mathrm{Trans}_x(a_{i-1})\; \mathrm{Rot}_z(\theta_i)\; \mathrm{Trans}_z(d_i).$$
#
# Cut the standard product between each row's $z$ part and $x$ part and regroup: modified row
# $i$ takes $d_i, \theta_i$ from standard row $i$ and $a_{i-1}, \alpha_{i-1}$ from row $i-1$
# ($a_0 = \alpha_0 = 0$); the last row's $x$ part joins the tool transform. In
# `armbook.dh.modified_dh_table`, for our arm:

# %%
mod_table = modified_dh_table(table)
print("standard:\n" + str(table))
print("modified (Craig):\n" + str(mod_table))
Q_check = chain.sample_q(200, np.random.default_rng(5))
gap_mod = max(np.abs(fk_modified_dh_world(mod_table, q) - fk_mujoco(model, data, chain, q)).max() for q in Q_check)
print(f"modified DH vs MuJoCo over {len(Q_check)} q: largest difference {gap_mod:.0e}")
misread = ModifiedDHTable(tuple(ModifiedDHRow(r.a, r.alpha, r.d, r.theta_offset, r.joint) for r in table.rows),
                          table.T_world_dh0, table.T_dhn_site, table.joints)
gap_misread = np.linalg.norm(fk_modified_dh_world(misread, np.zeros(6))[:3, 3] - chain.fk(np.zeros(6))[:3, 3])
print(f"the standard rows read as modified ones: the tool at q = 0 is {gap_misread:.3f} m off")

# %% [markdown]
# The $\alpha$ and $a$ columns move one row down ($a_6 = \alpha_6 = 0$, so the tool transform
# stays), and both give the same tool pose. Read in the wrong convention, the same numbers
# describe another arm (the last line): check which one a datasheet uses.
#
# ## Write it yourself: FK as a product of transforms
#
# All of FK for `arm6` in a dozen lines: start at the pedestal, multiply one standard DH
# transform per joint, finish with the tool transform. `compare_fk` checks it against MuJoCo at
# $q = 0$ and 199 random configurations within the limits. Break it and run the cell again
# (swap two factors of `T_i`, or drop `table.T_world_dh0`): the check shows where yours
# differs, and the demo below reports the tool from your function.

# %%
def Rot_z(angle):
    return make_transform(rot_z(angle), np.zeros(3))


def Rot_x(angle):
    return make_transform(rot_x(angle), np.zeros(3))


def Trans(x, y, z):
    return make_transform(np.eye(3), [x, y, z])


def my_fk(q):
    """T_world_tool(q) = T_world_dh0 · Π_i Rot_z(θ_i) Trans_z(d_i) Trans_x(a_i) Rot_x(α_i) · T_dh6_tool (m, rad)."""
    T_world_tool = table.T_world_dh0
    for row, q_i in zip(table.rows, q):
        theta_i = q_i + row.theta_offset
        T_i = Rot_z(theta_i) @ Trans(0, 0, row.d) @ Trans(row.a, 0, 0) @ Rot_x(row.alpha)
        T_world_tool = T_world_tool @ T_i
    return T_world_tool @ table.T_dhn_site


print(compare_fk(my_fk))

# %% [markdown]
# ## Live demo: DH frames riding on the arm
#
# The see-through arm shows its DH frames: red arrows are $x_i$ axes, blue ones $z_i$ axes (the
# axis of the next joint). Joint $i$ carries frames $i$ to 6 and leaves frames 0 to $i-1$
# where they are. The readout compares the tool from your `my_fk` with MuJoCo's.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.fk import arm6_dh_frames

frames_demo = arm6_dh_frames(fk=my_fk)
frames_demo.offline("j2", np.linspace(-50, 50, 21), title="Shoulder j2: frames 2 to 6 move, 0 and 1 stay")
frames_demo.offline("j4", np.linspace(-180, 180, 25), title="Forearm roll j4: only the wrist frames turn")
frames_demo

# %% [markdown]
# ## Exercise 3.3: the tool in the DH base frame
#
# A calibration program works in DH frame 0, not in the world: it needs the tool pose
# $T_{\text{dh0,tool}}$ at the joint values below. Build it from `chain.fk(q)`
# ($T_{\text{world,tool}}$) and `table.T_world_dh0`. The cell holds a typical first attempt;
# change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Chain the frame names: $T_{\text{dh0,tool}} = T_{\text{dh0},?}\; T_{?,\text{tool}}$, where the
# inner names must be the same. Which of the two matrices you have is $T_{\text{dh0,world}}$?
# `invert_transform` gives the inverse of a rigid transform.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $T_{\text{dh0,tool}} = T_{\text{dh0,world}}\; T_{\text{world,tool}}
# = T_{\text{world,dh0}}^{-1}\; T_{\text{world,tool}}$. The DH product without the pedestal gives
# the same matrix: `fk_dh(table, q_ex) @ table.T_dhn_site`.
#
# ```python
# my_T_dh0_tool = invert_transform(table.T_world_dh0) @ chain.fk(q_ex)
# ```
#
# </details>

# %%
q_ex = np.radians(EXERCISE_3_3["q_deg"])
print("q =", EXERCISE_3_3["q_deg"], "deg")
my_T_dh0_tool = table.T_world_dh0 @ chain.fk(q_ex)
print(check_exercise_3_3(my_T_dh0_tool))

# %% [markdown]
# ## Pitfall: stale results after changing qpos
#
# MuJoCo keeps the joint values (`data.qpos`) and everything computed from them (`xpos`,
# `site_xpos`, `site_xmat`, what Jacobians are made from) in the same `MjData`, and recomputes
# the second only when you run a computation stage. Writing `qpos` changes nothing else: you
# read the previous configuration's results, with no error and no warning. The source chapter
# calls forgetting `mj_forward` one of the most common beginner bugs. The cells use plain
# `mujoco` calls, so that the mistake is the one you would make in your own code.
#
# **A stale position.** `load` ran `mj_forward` at $q = 0$; set new joint values and read the
# tool before and after recomputing:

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
# The second line is the first again: the old answer.
#
# **A stale Jacobian.** `mj_jacSite` does not read `qpos` either, only what earlier stages
# stored in `data`. `site_jacobian(..., recompute=False)` is plain `mj_jacSite` (the arm's six
# columns):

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
# **The rule.** After every change of `qpos`, call `mujoco.mj_forward(model, data)` before you
# read positions, orientations or Jacobians; in a tight loop, `mj_kinematics` then `mj_comPos`
# is enough (measured in the last deep dive). The book's helpers (`ArmState.update`,
# `fk_mujoco`, `site_jacobian` with its default `recompute=True`) do it for you.
#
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
# 6. A paper gives a DH table without saying which convention. Why does it matter?
# 7. You change `data.qpos` on an `MjData` that was computed before and call `mj_jacSite`.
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
# 6. In the standard convention $a_i, \alpha_i$ belong to the same row as $d_i, \theta_i$; in
#    the modified one they sit one row lower, and the factors are multiplied in another order.
#    The same numbers read the other way describe a different arm.
# 7. No: you get the stale Jacobian of the previous configuration. Zeros only come from a fresh
#    `MjData`. Run `mj_kinematics` then `mj_comPos` (or simply `mj_forward`) first.
#
# </details>
#
# ## Summary
#
# * FK maps joint values to one tool pose, always and uniquely; IK inverts that map and may find
#   zero, one or many answers.
# * The 2-link tip by trigonometry, by transforms and by MuJoCo agree; link 2 points at
#   $q_1 + q_2$.
# * A DH table gives each link $(a, \alpha, d, \theta)$; our arm's real table, derived from the
#   model, needs two fixed transforms (world → frame 0, frame 6 → tool). The modified (Craig)
#   convention has $a, \alpha$ one row lower and the factors in the other order.
# * FK of the 6-axis arm is a dozen lines of matrix products, and yours agrees with MuJoCo.
# * MuJoCo never recomputes on its own: after changing `qpos`, positions and Jacobians stay
#   stale until `mj_forward` (minimum for a Jacobian: `mj_kinematics` + `mj_comPos`).

# %% [markdown]
# ## Deep dive: three FKs, 2000 configurations
#
# *A measurement behind the claim that the library's FKs agree; the rest of the book does not
# depend on it.*
#
# 2000 seeded random joint vectors within the joint limits, and the pose at each computed by
# (1) the chained transforms read from the model, (2) the DH table with its two fixed
# transforms, and (3) MuJoCo. Positions are compared in metres, rotations by the largest entry
# of the difference of the two rotation matrices.

# %%
model, data = load("arm6")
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
# implementation. Agreement at 2000 other configurations is the real test of the derived table.

# %% [markdown]
# ## Deep dive: when is a Jacobian all zeros, and which stages does it need?
#
# *For readers who write their own tight loops on MuJoCo; the rest of the book does not depend
# on it.*
#
# The source chapter's troubleshooting table says "`mj_jacSite` returns all zeros → you forgot
# `mj_forward`". Test it on an `MjData` that has never been through any computation:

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
# is, forgetting the update gives a **stale**, non-zero Jacobian (the pitfall above), which is
# harder to notice.
#
# **What is the minimum?** `mj_jacSite` reads three things: the site position `site_xpos`
# (from `mj_kinematics`), and `cdof` (each joint's motion axis as a 6-D vector) with
# `subtree_com` (the reference point those are expressed about), both from `mj_comPos`. The
# MuJoCo programming guide only says that the position-dependent stages must have run for the
# current state, and that to be safe one calls `mj_forward` first. Measure each recipe on a
# fresh `MjData` against `mj_forward`, plus the mixed case of an `MjData` computed at $q = 0$
# whose `qpos` then changed and only `mj_kinematics` was rerun (that is what a view update does):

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
# What MuJoCo does, measured (the version is printed above):
#
# * `mj_kinematics` alone is **not** enough. On a fresh `MjData` it leaves `cdof` at zero, so the
#   Jacobian is still all zeros; on a used one it mixes new positions with old axes and gives a
#   Jacobian that is neither the old nor the new one.
# * `mj_comPos` alone is not enough either: it builds `cdof` from the joint axes and anchors
#   that `mj_kinematics` computes, which are still zero.
# * `mj_kinematics` followed by `mj_comPos` gives the same Jacobian as `mj_forward`, exactly:
#   that pair is the minimum. `mj_forward` does much more (velocities, forces, contacts), so
#   it is the safe default and the pair is the fast path inside a tight IK loop.
