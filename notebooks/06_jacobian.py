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
# # 6 · The Jacobian
#
# **Learning goals.** After this chapter you can
#
# 1. read a column of the Jacobian $J = \partial x / \partial q$ as "the tool velocity this joint
#    produces", and say how far $\Delta x \approx J\,\Delta q$ can be trusted;
# 2. get $J$ from MuJoCo with `mj_jacSite`, and write a numeric one yourself to check it;
# 3. read the velocity ellipse, Yoshikawa's measure and, through $\tau = J^\mathsf{T} F$, the
#    force ellipse;
# 4. tell a world Jacobian from a tool-frame one, and pick the columns by dof address.
#
# Inverse kinematics asks: which joint motion moves the tool where I want it? Forward
# kinematics cannot answer that directly, but its *derivative* can, one small step at a time.
# That derivative is the **Jacobian** (雅可比矩阵).

# %%
import armbook  # noqa: F401  (chooses the GL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.jacobian (this chapter's concept module)
from armbook.exercises.ch06_jacobian import (check_exercise_6_1, check_exercise_6_2, check_exercise_6_3,
                                             check_exercise_6_4, compare_numeric_jacobian)
from armbook.fk import KinematicChain
from armbook.jacobian import (body_jacobian, force_ellipsoid, linearisation_error, manipulability, numeric_jacobian,
                              numeric_pose_jacobian, site_jacobian, task_rows)
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load, site_id
from armbook.so3 import so3_log
from armbook.studies.ch06_jacobian import (MACHINE_EPS, dof_columns, fd_error_sweep, first_crossing,
                                           load_with_body_first, optimal_step)

np.set_printoptions(precision=4, suppress=True)

# %% [markdown]
# ## From a small joint motion to a small tool motion
#
# Write the tool position as a function of the joints, $x = f(q)$. Move the joints a little,
# by $\Delta q$, and Taylor's theorem says the tool moves by
#
# $$\Delta x \;\approx\; J(q)\,\Delta q, \qquad J_{ik} = \frac{\partial x_i}{\partial q_k}.$$
#
# For the 3-link planar arm (`models/planar_3link.xml`, three hinges about $Y$, links of
# 0.3 m, site `tip`) $J$ is 3x3. Read it by **columns**: column $k$ is the velocity of the tip
# when joint $k$ alone turns at 1 rad/s (m/s per rad/s, or m/rad). MuJoCo computes it exactly
# with `mj_jacSite`; `site_jacobian` keeps the arm's columns, after recomputing the kinematics
# (a bare `mj_jacSite` after a change of `qpos` silently returns the old Jacobian: see
# [chapter 3](03_forward_kinematics.ipynb)). At the chapter's $q = (0.4, -0.6, 0.3)$ rad:

# %%
model, data = load("planar_3link")
joints = scalar_joints(model)
q_chapter = np.array([0.4, -0.6, 0.3])
set_q(model, data, joints, q_chapter)
J_pos, J_rot = site_jacobian(model, data, "tip", joints)
print("J_pos [m/rad] (rows x, y, z; columns j1, j2, j3):")
print(J_pos)
print("J_rot [rad/rad] (angular velocity of the tip frame per joint):")
print(J_rot)

# %% [markdown]
# Every column has a zero $y$ entry: the arm only moves in the $XZ$ plane. Every column of
# $J_\text{rot}$ is $(0, 1, 0)$: each hinge turns the tip about $+Y$ at the joint's own rate.
#
# For a hinge the position column is one line: joint $k$ turns everything after it about its
# unit axis $a_k$ through the point $o_k$, so the tip at $p$ moves with $a_k \times (p - o_k)$,
# perpendicular to the lever arm. MuJoCo stores the axes and anchors in `data.xaxis`, `data.xanchor`:

# %%
tip = site_id(model, "tip")
p_tip = data.site_xpos[tip]
for k, joint in enumerate(joints):
    j = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, joint.name)
    lever = p_tip - data.xanchor[j]
    column = np.cross(data.xaxis[j], lever)
    print(f"{joint.name}: lever arm {np.linalg.norm(lever):.4f} m, a x (p - o) = {column}, "
          f"differs from J_pos[:, {k}] by {np.abs(column - J_pos[:, k]).max():.1e}")

# %% [markdown]
# The first joint has the longest lever, so its column is the longest. All three columns point
# almost along $+x$: the arm is nearly upright, so the tip mostly moves sideways whichever
# joint turns. Keep that in mind for the ellipse below.
#
# The source chapter checks the prediction with one small motion,
# $\Delta q = (0.01, -0.02, 0.005)$ rad:

# %%
dq = np.array([0.01, -0.02, 0.005])
p_before = data.site_xpos[tip].copy()
set_q(model, data, joints, q_chapter + dq)
mujoco.mj_kinematics(model, data)
dx_true = data.site_xpos[tip] - p_before
dx_pred = J_pos @ dq
print(f"true  Δx = {dx_true} m")
print(f"J·Δq     = {dx_pred} m")
set_q(model, data, joints, q_chapter)
print(f"difference {np.linalg.norm(dx_true - dx_pred):.2e} m, "
      f"{100 * np.linalg.norm(dx_true - dx_pred) / np.linalg.norm(dx_true):.2f} % of the motion")

# %% [markdown]
# Close, but not equal: the prediction is first order, so its error *relative* to the motion
# grows in proportion to $\|\Delta q\|$. Measured over many directions (the last deep dive), 1 %
# is reached after a joint step of 0.010 to 0.081 rad on this book's two arms, 10 % after one
# about ten times longer. That is why iterative IK takes small steps and recomputes $J$ each time.
#
# ## Numeric against analytic
#
# A finite difference (有限差分) needs nothing but forward kinematics. Perturb one joint at a
# time, by a small step $\varepsilon$ along the unit vector $e_k$:
#
# $$\text{forward: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q)}{\varepsilon}, \qquad
# \text{central: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q - \varepsilon e_k)}{2\varepsilon}.$$
#
# By Taylor's theorem the forward difference is off by about $\frac{\varepsilon}{2}|f''|$, the
# central one by about $\frac{\varepsilon^2}{6}|f'''|$ (the even terms cancel). Rotation columns
# need the log map, and the step must not be too small either: two deep dives after the summary.
#
# ## Write it yourself: the numeric Jacobian
#
# The central difference as you would write it: `f` is any function of the joints (here the
# tip position, m), `q` the configuration (rad), `eps` the step. The check runs it next to the
# library's `numeric_jacobian` (central, same step) on 60 random configurations of each arm.
# Then make it a forward difference, $(f(q + \varepsilon e_k) - f(q))/\varepsilon$, and run the cell
# again: the check shows where the two first differ, and by how much.

# %%
def my_jacobian(f, q, eps=1e-6):
    """Central differences: J[:, k] = (f(q + ε e_k) - f(q - ε e_k)) / (2ε), one column per joint."""
    f_q = np.asarray(f(q))
    J = np.zeros((f_q.size, q.size))
    for k in range(q.size):
        step = np.zeros(q.size)
        step[k] = eps  # ε e_k
        J[:, k] = (f(q + step) - f(q - step)) / (2 * eps)
    return J


print(compare_numeric_jacobian(my_jacobian))

# %% [markdown]
# Against MuJoCo's analytic Jacobian: your central difference and the library's forward one,
# $\varepsilon = 10^{-6}$, on the chained-transform FK of chapter 3 (`KinematicChain`, independent of
# MuJoCo's Jacobian code), at 201 configurations per arm; rotation columns by
# `numeric_pose_jacobian`:

# %%
arms = {"planar_3link": ("tip", q_chapter), "arm6": ("end_effector", load("arm6")[0].key("ready").qpos[:6].copy())}
rng = np.random.default_rng(6)
for name, (site, q_show) in arms.items():
    m_, d_ = load(name)
    chain = KinematicChain.from_model(m_, site)
    tip_p = lambda q, chain=chain: chain.fk(q)[:3, 3]  # noqa: E731
    worst = []
    for q in [q_show, *chain.sample_q(200, rng) * 0.999]:  # 0.999: keep q ± ε inside the ranges
        set_q(m_, d_, list(chain.joints), q)
        Jp, Jr = site_jacobian(m_, d_, site, list(chain.joints))
        worst.append((np.abs(numeric_jacobian(tip_p, q, 1e-6, "forward") - Jp).max(),
                      np.abs(my_jacobian(tip_p, q) - Jp).max(),
                      np.abs(numeric_pose_jacobian(chain.fk, q, 1e-6, "central")[1] - Jr).max()))
    worst = np.array(worst)
    print(f"{name:>12}, largest |numeric - mj_jacSite| over 201 q: forward {worst[:, 0].max():.1e} m/rad, "
          f"your central {worst[:, 1].max():.1e} m/rad, rotation (log map) {worst[:, 2].max():.1e} rad/rad")

# %% [markdown]
# The source chapter expects agreement "to about 1e-5" with a forward step of $10^{-6}$; the
# measured forward error is well below that, and your central difference agrees with
# `mj_jacSite` to within $2 \times 10^{-10}$ m/rad, three orders of magnitude better again.
#
# ## Exercise 6.1: a numeric Jacobian with plain MuJoCo calls
#
# This is exercise 3 of the source chapter. Compute a numeric Jacobian of the 3-link arm's tip
# at $q = (0.4, -0.6, 0.3)$ rad with plain MuJoCo calls and a forward difference, and pass the
# 3x3 result (rows $x, y, z$, columns `j1, j2, j3`) to `check_exercise_6_1`, which compares it
# with `mj_jacSite` and names the likely mistake. The step below is a first guess: change it
# and run the cell again.
#
# <details><summary>Hint</summary>
#
# The error of a forward difference grows in proportion to the step. How large is it here, and
# what does the checker say it looks like?
#
# </details>
#
# <details><summary>Solution</summary>
#
# Use a step of about $10^{-6}$: the truncation error $\frac{\varepsilon}{2}|f''|$ falls from a few
# mm/rad to below a micrometre per radian, and round-off is still negligible.
#
# ```python
# eps = 1e-6
# ```
#
# </details>

# %%
model3, data3 = load("planar_3link")
tip3 = mujoco.mj_name2id(model3, mujoco.mjtObj.mjOBJ_SITE, "tip")
q_ex = np.array([0.4, -0.6, 0.3])


def tip_position(q):
    data3.qpos[:] = q
    mujoco.mj_forward(model3, data3)
    return data3.site_xpos[tip3].copy()


eps = 1e-2  # <- the step: a first guess
J_mine = np.zeros((3, 3))
for k in range(3):
    step = np.zeros(3)
    step[k] = eps
    J_mine[:, k] = (tip_position(q_ex + step) - tip_position(q_ex)) / eps
print(check_exercise_6_1(J_mine))

# %% [markdown]
# The checker also recognises the other classic mistakes. Three deliberately wrong answers:

# %%
J_good = numeric_jacobian(tip_position, q_ex, 1e-6)
print(check_exercise_6_1(J_good * np.pi / 180), "\n")   # differentiated per degree
print(check_exercise_6_1(-J_good), "\n")                # f(q) - f(q + ε) instead of the other way
data3.qpos[:] = 0.0
mujoco.mj_forward(model3, data3)
p0_stale = data3.site_xpos[tip3].copy()
J_stale = np.zeros((3, 3))
for k in range(3):
    data3.qpos[:] = q_ex + 1e-6 * np.eye(3)[k]        # qpos changed, but no mj_forward ...
    J_stale[:, k] = (data3.site_xpos[tip3] - p0_stale) / 1e-6   # ... so site_xpos is still the old one
print(check_exercise_6_1(J_stale))

# %% [markdown]
# ## Live demo: the columns at the tip
#
# At the tip, one arrow per joint shows its column of $J_\text{pos}$ (in the colour of the link
# that joint turns, 0.4 m per m/rad). The plot shows the arm in the $XZ$ plane, the same arrows,
# and the **velocity ellipse**: every tip velocity $J\dot q$ with $\|\dot q\| = 1$ (more below).
# The Jacobian drawn is *yours*, `my_jacobian` run on the tip position at every move: break it,
# re-run both cells, and the arrows show it. Try: stretch the arm (all joints 0) and watch the
# ellipse collapse into a segment; fold the elbow and watch it fatten. In the exported HTML, the
# scrubbers do this for `j2` (with `j3` at 0, through the straight pose) and for `j3`.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import planar_jacobian_demo

planar_demo = planar_jacobian_demo(q_chapter, numeric=my_jacobian)
planar_demo.offline("j2", np.linspace(-150, 60, 22), title="Sweep j2 with j3 = 0: the ellipse collapses at j2 = 0",
                    hold={"j3": 0.0})
planar_demo.offline("j3", np.linspace(-60, 180, 25), title="Sweep j3 at the chapter's j1, j2")
planar_demo

# %% [markdown]
# ## Exercise 6.2: a column as a tip velocity
#
# The planar arm is at the chapter's $q$ (its `J_pos` is printed at the top). Joint `j1` stands
# still, `j2` turns at $+20$ °/s and `j3` at $-45$ °/s. What is the tip velocity $(x, y, z)$ in
# m/s? Store it in `v_tip` and run the check. The first attempt below forgets something:
# change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# $\dot x = J\,\dot q$ is a sum of columns, each times its joint's rate; and a column is in m/s
# **per rad/s**.
#
# </details>
#
# <details><summary>Solution</summary>
#
# Convert the rates to rad/s first: $\dot x = 0.349\,J_{:,2} - 0.785\,J_{:,3}$.
#
# ```python
# v_tip = J_pos @ np.radians([0.0, 20.0, -45.0])
# ```
#
# </details>

# %%
v_tip = J_pos @ np.array([0.0, 20.0, -45.0])  # <- a first attempt
print(check_exercise_6_2(v_tip))

# %% [markdown]
# ## The y-row is zero by construction
#
# The singular values $\sigma_1 \ge \sigma_2 \ge \dots$ of $J$ measure how much tip speed the
# joints can produce in the best, second-best, ... direction. For the full 3x3 `J_pos` of a
# planar arm one of them is always zero:

# %%
print(f"singular values of the 3x3 J_pos:      {manipulability(J_pos).sigma} m/rad")
J_xz = task_rows(J_pos, "xz")
print(f"singular values of its x, z rows (2x3): {manipulability(J_xz).sigma} m/rad")

# %% [markdown]
# That zero is **not** a singularity: no hinge about $Y$ moves the tip along $Y$, at any
# configuration. A singularity is where the arm loses a direction it normally has ($x$ or $z$
# here), so singularity tests and the ellipse use the 2x3 `task_rows(J_pos, "xz")`.
#
# ## The manipulability ellipse and Yoshikawa's measure
#
# Joint speeds of unit size, $\|\dot q\| \le 1$, map to the set of tip velocities
# $\{J\dot q\}$. With the singular value decomposition $J = U \Sigma V^\mathsf{T}$ that set is
# an ellipse (an ellipsoid in 3D) whose semi-axes are $\sigma_i u_i$: the columns $u_i$ of $U$
# give the directions, the singular values their lengths. Equivalently it is
# $\{x : x^\mathsf{T} (J J^\mathsf{T})^{-1} x \le 1\}$. A long, thin ellipse means the tip
# moves easily one way and hardly at all the other; a degenerate one (a segment) means a
# direction has been lost: a singularity (奇异位形).
#
# **Yoshikawa's manipulability measure** condenses this into one number,
# $w = \sqrt{\det(J J^\mathsf{T})} = \sigma_1 \sigma_2 \cdots$, proportional to the ellipse's
# area (volume). It is zero exactly at a singularity. For the planar arm, on the $x, z$ rows:

# %%
for label, q in [("chapter q", q_chapter), ("elbow bent", np.radians([20, -90, 60])),
                 ("stretched up", np.zeros(3)), ("nearly stretched", np.array([0.01, -0.01, 0.005]))]:
    set_q(model, data, joints, q)
    J2 = task_rows(site_jacobian(model, data, "tip", joints)[0], "xz")
    m = manipulability(J2)
    print(f"{label:>16}: σ = ({m.sigma[0]:.4f}, {m.sigma[1]:.5f}) m/rad, w = {m.w:.5f}, "
          f"√det(J Jᵀ) = {np.sqrt(max(np.linalg.det(J2 @ J2.T), 0.0)):.5f}, σ1/σ2 = {m.condition:.3g}")

# %% [markdown]
# At the chapter's $q$ the ellipse is thin (the columns were almost parallel), the bent elbow
# gives a rounder one, and the straight arm has $\sigma_2 = 0$ to round-off: no joint motion moves
# the tip along the arm (chapter 7 takes singularities apart).
#
# ## The same for the 6-axis arm
#
# `models/arm6.xml` has six arm hinges: its `J_pos` is 3x6, and $[J_\text{pos}; J_\text{rot}]$ is
# 6x6. The demo draws the *position* ellipsoid at the TCP (site `end_effector`) with its
# semi-axes $\sigma_i u_i$ as arrows (red = largest), and reads out the singular values of
# $J_\text{pos}$ (m/rad) and of the 6x6. The scrubbers sweep the elbow `j3` and the wrist `j5`.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import arm6_jacobian_demo

arm_demo = arm6_jacobian_demo()
arm_demo.offline("j3", np.linspace(-60, 190, 26), title="Sweep the elbow j3: the position ellipsoid flattens")
arm_demo.offline("j5", np.linspace(-130, 130, 27), title="Sweep the wrist pitch j5: the 6x6 loses rank at j5 = 0")
arm_demo

# %% [markdown]
# In the `j3` sweep the 6x6 loses rank at the stretched elbow, and in the `j5` sweep at
# `j5 = 0`, while the position ellipsoid only flattens; a deep dive after the summary measures
# where, and why.
#
# ## Statics: joint torques $\tau = J^\mathsf{T} F$ and the force ellipse
#
# Which joint torques hold a force $F$ (N) that the tip applies? For any small $\Delta q$ the
# motors' work $\tau^\mathsf{T}\Delta q$ equals the work at the tip, $F^\mathsf{T} J\,\Delta q$, so
#
# $$\tau = J^\mathsf{T} F \qquad (\text{N·m} = \text{m/rad} \times \text{N}),$$
#
# `joint_torques(J, F)` (gravity and friction aside). The forces that torques with
# $\|\tau\| \le 1$ hold are $\{F : F^\mathsf{T} J J^\mathsf{T} F \le 1\}$: an ellipse with the *same*
# directions $u_i$ but the **inverse** semi-axes $u_i / \sigma_i$ (`force_ellipsoid`). Where the
# tip moves fast it pushes weakly; along a direction lost at a singularity the structure, not the
# motors, carries any force. The axes, and a check that the outline needs exactly $\|J^\mathsf{T} F\| = 1$:

# %%
from armbook.demos.jacobian import velocity_force_figure

for label, q in [("chapter q", q_chapter), ("elbow bent", np.radians([20, -90, 60]))]:
    set_q(model, data, joints, q)
    J2 = task_rows(site_jacobian(model, data, "tip", joints)[0], "xz")
    m, fe = manipulability(J2), force_ellipsoid(J2)
    outline = fe.axes @ np.vstack([np.cos(np.linspace(0, 2 * np.pi, 50)), np.sin(np.linspace(0, 2 * np.pi, 50))])
    print(f"{label:>10}: velocity semi-axes σ = ({m.sigma[0]:.4f}, {m.sigma[1]:.4f}) m/s per rad/s, "
          f"force semi-axes 1/σ = ({fe.radii[0]:.3f}, {fe.radii[1]:.3f}) N per N·m; "
          f"‖Jᵀ F‖ on the force outline: {np.linalg.norm(J2.T @ outline, axis=0).min():.6f} to "
          f"{np.linalg.norm(J2.T @ outline, axis=0).max():.6f}")
set_q(model, data, joints, q_chapter)
velocity_force_figure(J2, "planar arm with the elbow bent, q = (20°, -90°, 60°)")

# %% [markdown]
# ## Exercise 6.3: joint torques for a tip force
#
# At the chapter's $q$ the tip must push on a part with $F = (15, 0, -20)$ N (world $x, y, z$).
# Which torques $\tau$ (N·m) must `j1`, `j2`, `j3` apply? Store them in `tau`. The first attempt
# below multiplies the wrong way: change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# $J$ maps joint motion to tip motion. Forces travel the other way, from the tip to the joints:
# which matrix maps a 3-vector of tip force to one torque per joint?
#
# </details>
#
# <details><summary>Solution</summary>
#
# $\tau = J^\mathsf{T} F$: torque $k$ is column $k$ of $J$ (the lever of joint $k$) dotted with $F$.
#
# ```python
# tau = J_pos.T @ np.array([15.0, 0.0, -20.0])
# ```
#
# </details>

# %%
F = np.array([15.0, 0.0, -20.0])
tau = J_pos @ F  # <- a first attempt
print(check_exercise_6_3(tau))

# %% [markdown]
# ## Exercise 6.4: the weakest direction
#
# Still at the chapter's $q$: in which unit direction $(x, z)$ can the tip move *least* fast for
# $\|\dot q\| \le 1$, and what is the largest force (N) along that direction that torques with
# $\|\tau\| \le 1$ N·m can hold? Store them in `weak_dir` and `F_max`. The first attempt below
# picks the direction of the shortest column and the speed along it: change both and run again.
#
# <details><summary>Hint</summary>
#
# The velocity ellipse's short axis is $u_2$ of the SVD of the $x, z$ rows; the force ellipse has
# the same axes with the inverse lengths.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# U, sigma, _ = np.linalg.svd(J_xz)
# weak_dir, F_max = U[:, 1], 1 / sigma[1]
# ```
#
# </details>

# %%
shortest = J_xz[:, 2]  # j3's column, the shortest
weak_dir = shortest / np.linalg.norm(shortest)  # <- a first attempt
F_max = manipulability(J_xz).sigma[1]           # <- a first attempt
print(check_exercise_6_4(weak_dir, F_max))

# %% [markdown]
# ## World or tool frame: two ways to write the same Jacobian
#
# `mj_jacSite` writes both halves in **world** coordinates: column $k$ is the site's velocity
# $v$ and angular velocity $\omega$ along the world's $x, y, z$. Often the tool's own axes are
# more useful (how fast does the tool advance along its approach axis, arm6's own $-x$?). In the
# site frame the two vectors are $R^\mathsf{T} v$ and $R^\mathsf{T}\omega$, $R = R_\text{world,site}$:
#
# $$J_\text{body} = \begin{bmatrix} R^\mathsf{T} & 0 \\ 0 & R^\mathsf{T}\end{bmatrix} J_\text{world}$$
#
# (`body_jacobian`: only the axes change, the point stays the site; Lynch and Park's *space
# Jacobian* also moves the point to the world origin, so it is a different matrix). The check is
# a finite difference in the site frame: the displacement seen from the frame at $q$,
# $R^\mathsf{T}(p(q + \varepsilon e_k) - p(q - \varepsilon e_k))/2\varepsilon$, and the rotation multiplied
# from the *right*, $\log(R(q)^\mathsf{T} R(q \pm \varepsilon e_k))$:

# %%
model6, data6 = load("arm6")
arm = path_joints(model6, "end_effector")  # j1..j6, the chain to the tool
home_deg = np.degrees(model6.key("ready").qpos[:6])  # the "ready" keyframe of arm6.xml
chain6 = KinematicChain.from_model(model6, "end_effector")
q6 = np.radians(home_deg)
set_q(model6, data6, arm, q6)
Jp6, Jr6 = site_jacobian(model6, data6, "end_effector", arm)
T0 = chain6.fk(q6)
Jp_body, Jr_body = body_jacobian(Jp6, Jr6, T0[:3, :3])
R0 = T0[:3, :3]
Np_body = numeric_jacobian(lambda q: R0.T @ chain6.fk(q)[:3, 3], q6, 1e-6, "central")          # seen from the frame at q6
Nr_body = numeric_jacobian(lambda q: so3_log(R0.T @ chain6.fk(q)[:3, :3]), q6, 1e-6, "central")  # rotation from the right
print("J_pos in the tool frame [m/rad] (rows: tool x, y, z):")
print(Jp_body)
print(f"largest difference from the site-frame finite difference: position {np.abs(Jp_body - Np_body).max():.1e} m/rad, "
      f"rotation {np.abs(Jr_body - Nr_body).max():.1e} rad/rad")
print(f"world and tool J_pos differ by up to {np.abs(Jp6 - Jp_body).max():.3f} m/rad; "
      f"singular values equal: {np.allclose(manipulability(Jp6).sigma, manipulability(Jp_body).sigma)}")

# %% [markdown]
# Row 1 is the speed along the tool's own $x$, so $-J_\text{body}[0, k]$ is how fast joint $k$
# advances the tool along its approach. The entries change; the singular values do not.
#
# ## Pitfall: slicing `jacp[:, :6]`
#
# `mj_jacSite` fills a $3 \times n_v$ matrix, one column per dof of the **whole model**: for
# `arm6.xml` $n_v = 14$ (six hinges, two finger slides, six dofs of the free block). The source
# chapter takes `jacp[:, :6]` as the arm's Jacobian, which works only because the arm comes
# first in the XML (MuJoCo numbers dofs in body order). `load_with_body_first` moves the block's
# `<body>` before the arm (every pose stays the same):

# %%
model_a, data_a = load("arm6")
model_b, data_b = load_with_body_first("arm6", "block")
for label, m_ in (("arm6.xml", model_a), ("block first", model_b)):
    rows = dof_columns(m_)
    print(f"{label:>12}: nv = {m_.nv}; dofs 0-5 belong to {sorted({r[1] for r in rows[:6]})}, "
          f"j1 is dof {next(r[0] for r in rows if r[1] == 'j1')}")
arm_names = [j.name for j in arm]
q_arm = np.radians(home_deg)
for label, m_, d_ in (("arm6.xml", model_a, data_a), ("block first", model_b, data_b)):
    set_q(m_, d_, scalar_joints(m_, arm_names), q_arm)
    mujoco.mj_forward(m_, d_)
    jacp = np.zeros((3, m_.nv))
    mujoco.mj_jacSite(m_, d_, jacp, None, mujoco.mj_name2id(m_, mujoco.mjtObj.mjOBJ_SITE, "end_effector"))
    by_address, _ = site_jacobian(m_, d_, "end_effector", arm_names)
    print(f"{label:>12}: |jacp[:, :6] - J by dof address| = {np.abs(jacp[:, :6] - by_address).max():.3f}, "
          f"largest entry of jacp[:, :6] = {np.abs(jacp[:, :6]).max():.3f}")

# %% [markdown]
# In the reordered model `jacp[:, :6]` is the block's columns, all zero: an IK step built on it
# would not move the arm, with nothing to signal the mistake. Select columns by each joint's
# **dof address**, `model.jnt_dofadr[joint_id]`, as `site_jacobian` does (and `qpos` by
# `jnt_qposadr`: a free joint has 7 position numbers but 6 dofs).
#
# ## Check yourself
#
# 1. What is column 2 of an arm's Jacobian, in words, and in what unit?
# 2. Why does the 3x3 `J_pos` of the planar arm always have a zero singular value, and why is
#    that no cause for alarm?
# 3. A forward difference with $\varepsilon = 10^{-4}$ has an error $E$. Roughly what is it with
#    $\varepsilon = 10^{-5}$? And a central difference at $10^{-4}$?
# 4. The velocity ellipse is long along $x$ and short along $z$. Along which direction can the
#    arm push hardest?
# 5. Do the world and the tool-frame Jacobian have the same singular values? The same entries?
# 6. A conveyor belt's slide joint comes before the arm in the model. What goes wrong with
#    `jacp[:, :6]`?
#
# <details><summary>Answers</summary>
#
# 1. The velocity of the tool when joint 2 alone moves at unit speed (all other joints still):
#    m/s per rad/s, i.e. m/rad for a hinge (m/m for a slide). For the rotation part, rad/rad.
# 2. The arm only moves in the $XZ$ plane, so the $y$-row is identically zero; a zero singular
#    value that is there at *every* configuration is a property of the coordinates, not a lost
#    direction. Use the $x, z$ rows (`task_rows`) for singularity tests and the ellipse.
# 3. Truncation error scales like $\varepsilon$: about $E/10$ (round-off is still negligible there).
#    A central difference is second order, error $\sim\varepsilon^2$: at $10^{-4}$ it is several orders of
#    magnitude below $E$.
# 4. Along $z$: the force ellipse has the same axes with inverse lengths $1/\sigma_i$, so the
#    short velocity axis is the long force axis. From $\tau = J^\mathsf{T}F$, a force along a
#    direction the joints barely move the tip in needs little torque.
# 5. The same singular values (they differ by a rotation, which keeps lengths), but different
#    entries: the rows are the world's axes in one and the tool's in the other.
# 6. The slide joint's dof comes first, so `jacp[:, :6]` holds the belt and five of the arm's six
#    columns. Pick the columns by each joint's dof address (`model.jnt_dofadr`), as
#    `site_jacobian` does.
#
# </details>
#
# ## Summary
#
# * $J = \partial x / \partial q$, $\Delta x \approx J\,\Delta q$; column $k$ is the tool velocity of
#   joint $k$ alone, $a_k \times (p - o_k)$ for a hinge. Its relative error grows with $\|\Delta q\|$.
# * `mj_jacSite` gives it exactly, in world coordinates, over **all** $n_v$ dofs: pick the arm's
#   columns by dof address, after fresh kinematics.
# * Finite differences check it: forward error $\sim\varepsilon$, central $\sim\varepsilon^2$.
# * The singular values give the velocity ellipse ($\sigma_i u_i$) and $w = \sqrt{\det(JJ^\mathsf{T})}$,
#   zero at a singularity (planar arm: the in-plane rows). The transpose gives statics,
#   $\tau = J^\mathsf{T}F$, and the force ellipse ($u_i/\sigma_i$).
# * $J_\text{body} = \operatorname{diag}(R^\mathsf{T}, R^\mathsf{T})\,J_\text{world}$: the same
#   velocities along the tool's axes.

# %% [markdown]
# ## Deep dive: rotation columns through the log map
#
# *What this is for: how a finite difference handles orientations, and why it is exact for a
# serial chain; the rest of the book does not depend on it.*
#
# Orientations are rotation matrices, and $R(q+\varepsilon e_k) - R(q)$ is not a rotation and not
# an angular velocity. The quantity `mj_jacSite` returns in `jacr` is the world-frame angular
# velocity $\omega$, and the rotation that carries $R(q)$ to $R(q+\varepsilon e_k)$ is
# $\Delta R = R(q+\varepsilon e_k)\,R(q)^\mathsf{T}$ (world frame, so it multiplies from the left).
# Its **log map** gives the rotation vector $\varphi = \theta\,a$ (angle times axis; `so3_log`),
# and $\varphi / \varepsilon$ is the average angular velocity over the step:
#
# $$J_{\text{rot}\,:,k} \approx \frac{\log\!\big(R(q+\varepsilon e_k)\,R(q)^\mathsf{T}\big)^\vee}{\varepsilon}.$$
#
# `numeric_pose_jacobian` does this. Its rotation errors above were tiny, and that is not luck:
# moving joint $k$ alone turns everything after it about one fixed world axis,
# $R(q + \varepsilon e_k) = \text{Rot}(a_k^\text{world}, \varepsilon)\,R(q)$ exactly, so the log is exactly
# $\varepsilon\, a_k^\text{world}$ and only round-off is left. The shortcut of taking only the skew
# part of $\Delta R$, $\tfrac12(\Delta R - \Delta R^\mathsf{T})^\vee = \sin\varepsilon\; a$, has a relative
# error $1 - \sin\varepsilon/\varepsilon \approx \varepsilon^2/6$. With a large step, on the 6-axis arm:

# %%
R0 = chain6.fk(q6)[:3, :3]
for eps in (1e-1, 1e-2):
    log_cols, skew_cols = [], []
    for k in range(6):
        dR = chain6.fk(q6 + eps * np.eye(6)[k])[:3, :3] @ R0.T
        log_cols.append(so3_log(dR) / eps)
        skew_cols.append(0.5 * np.array([dR[2, 1] - dR[1, 2], dR[0, 2] - dR[2, 0], dR[1, 0] - dR[0, 1]]) / eps)
    print(f"ε = {eps:g}: log map error {np.abs(np.array(log_cols).T - Jr6).max():.1e}, "
          f"skew-part-only error {np.abs(np.array(skew_cols).T - Jr6).max():.1e}  (ε²/6 = {eps**2 / 6:.1e})")

# %% [markdown]
# ## Deep dive: choosing the finite-difference step
#
# *What this is for: why $\varepsilon = 10^{-6}$ and not $10^{-12}$, measured; the rest of the book
# does not depend on it.*
#
# A smaller step cuts the truncation error, but the two values $f(q+\varepsilon e_k)$ and
# $f(q)$ agree in more and more leading digits, and their difference keeps only the rest.
# Each is rounded to about $u|f|$, with $u$ the machine epsilon, so the difference carries a
# round-off error of order $u|f|/\varepsilon$, which *grows* as $\varepsilon$ shrinks. The total error
# of the forward difference is roughly
#
# $$E(\varepsilon) \approx \tfrac{1}{2}|f''|\,\varepsilon + \frac{2u|f|}{\varepsilon}
# \quad\Rightarrow\quad \varepsilon^* \approx \sqrt{u} \text{ for } |f| \sim |f''| \sim 1,$$
#
# and for the central difference $\tfrac{1}{6}|f'''|\,\varepsilon^2 + u|f|/\varepsilon$, best near
# $\varepsilon^* \approx \sqrt[3]{u}$. With float64:

# %%
print(f"machine epsilon u = {MACHINE_EPS:.3e}")
print(f"forward: optimal step ~ sqrt(u) = {optimal_step('forward'):.2e}, "
      f"central: optimal step ~ cbrt(u) = {optimal_step('central'):.2e}")

# %% [markdown]
# The measurement: the largest error of the planar arm's $J_\text{pos}$ at the chapter's $q$,
# for 45 steps from $10^{-1}$ down to $10^{-12}$, forward and central, plus the forward
# difference of the rotation part (log map) for contrast.

# %%
from armbook.demos.jacobian import fd_error_figure

chain3 = KinematicChain.from_model(model, "tip")
set_q(model, data, joints, q_chapter)
J_pos, J_rot = site_jacobian(model, data, "tip", joints)
eps_values = np.logspace(-1, -12, 45)
tip_of = lambda q: chain3.fk(q)[:3, 3]  # noqa: E731
errors = {method: fd_error_sweep(tip_of, q_chapter, J_pos, eps_values, method) for method in ("forward", "central")}
errors["rotation, forward (log map)"] = np.array(
    [np.abs(numeric_pose_jacobian(chain3.fk, q_chapter, e, "forward")[1] - J_rot).max() for e in eps_values])
for method in ("forward", "central"):
    i = int(np.argmin(errors[method]))
    print(f"{method:>7}: smallest error {errors[method][i]:.1e} m/rad at ε = {eps_values[i]:.1e}; "
          f"at ε = 1e-6: {errors[method][np.argmin(abs(eps_values - 1e-6))]:.1e}")
for lo, hi in ((1e-1, 1e-3), (1e-10, 1e-12)):
    sel = (eps_values <= lo) & (eps_values >= hi)
    slopes = [np.polyfit(np.log(eps_values[sel]), np.log(errors[m][sel]), 1)[0] for m in ("forward", "central")]
    print(f"fitted log-log slope for ε in [{hi:.0e}, {lo:.0e}]: forward {slopes[0]:.2f}, central {slopes[1]:.2f}")
fd_error_figure(eps_values, {f"{k} (position)" if k in ("forward", "central") else k: v for k, v in errors.items()})

# %% [markdown]
# Read the plot from left (large steps) to right (small). On the left the errors fall along
# the truncation slopes, 1 for forward and 2 for central, as the fits confirm; on the right
# they climb back along the round-off slope $-1$ and get noisy. The minima sit near the
# predicted $\sqrt u$ and $\sqrt[3]u$. The rotation curve has no truncation branch at all, as
# the first deep dive explained: it only shows round-off.
#
# **Why $\varepsilon = 10^{-6}$ is a sensible forward step.** It is not the optimum, about a
# hundred times larger, and its error is truncation, a few tenths of a micrometre per radian
# here. But it sits on the gentle side of the valley. The optimum $\sqrt u$ assumes $f$ is
# computed to full precision and that $|f|$ and $|f''|$ are of order 1; an FK that loses a few
# digits (a long chain, float32 somewhere, a simulator's tolerance) moves the round-off branch
# up and the optimum to the left, and a step right at the old optimum then lands on the steep
# round-off side. At $10^{-6}$ the round-off term is still far below the truncation term, so the
# answer is predictable, and accurate enough for any IK step.

# %% [markdown]
# ## Deep dive: how far does $\Delta x \approx J\,\Delta q$ go?
#
# *What this is for: the measurement behind "1 % after a few hundredths of a radian"; the rest
# of the book does not depend on it.*
#
# The linear prediction is exact only in the limit. Take one fixed random direction in joint
# space, step along it by $\|\Delta q\|$ from $10^{-4}$ to 1 rad, and compare $J\Delta q$ with the
# true FK displacement, for both arms (and the same for 30 other directions):

# %%
from armbook.demos.jacobian import linearisation_figure

norms = np.logspace(-4, 0, 41)
directions = np.random.default_rng(6)
lin_errors = {}
for name, (site, q0) in arms.items():
    m_, d_ = load(name)
    chain = KinematicChain.from_model(m_, site)
    set_q(m_, d_, list(chain.joints), q0)
    Jp, _ = site_jacobian(m_, d_, site, list(chain.joints))
    fk_p = lambda q, chain=chain: chain.fk(q)[:3, 3]  # noqa: E731  (raises if a step leaves the joint ranges)
    lin_errors[name] = err = linearisation_error(fk_p, Jp, q0, directions.normal(size=chain.n), norms)
    slope = np.polyfit(np.log(norms[:21]), np.log(err[:21]), 1)[0]
    t1, t10 = first_crossing(norms, err, 0.01), first_crossing(norms, err, 0.10)
    print(f"{name:>12}: relative error {err[0]:.1e} at |Δq| = 1e-4, {err[-1]:.2f} at 1 rad; slope {slope:.2f}; "
          f"1 % reached at |Δq| = {t1:.3f} rad ({np.degrees(t1):.1f}°), 10 % at {t10:.3f} rad ({np.degrees(t10):.1f}°)")
    others = []
    for _ in range(30):
        e = linearisation_error(fk_p, Jp, q0, directions.normal(size=chain.n), norms)
        others.append([first_crossing(norms, e, 0.01), first_crossing(norms, e, 0.10)])
    lo, hi = np.nanmin(np.array(others), axis=0), np.nanmax(np.array(others), axis=0)
    print(f"{'':>12}  30 other random directions: 1 % at {lo[0]:.3f} to {hi[0]:.3f} rad "
          f"({np.degrees(lo[0]):.2f}° to {np.degrees(hi[0]):.2f}°), 10 % at {lo[1]:.3f} to {hi[1]:.3f} rad "
          f"({np.isnan(np.array(others)[:, 1]).sum()} never reach 10 % within 1 rad)")
linearisation_figure(norms, lin_errors)

# %% [markdown]
# The relative error grows in proportion to $\|\Delta q\|$ (slope 1), because the first
# neglected term is quadratic: $\Delta x = J\Delta q + O(\|\Delta q\|^2)$, so the error *relative* to
# the motion is $O(\|\Delta q\|)$. Where it breaks down depends on the direction: over the 30 other
# directions, 1 % is reached after a joint step of 0.010 to 0.035 rad (0.55° to 2.00°) on the
# planar arm and 0.016 to 0.081 rad (0.94° to 4.65°) on the 6-axis arm, and, with slope 1, 10 % after a step about
# ten times longer. Beyond that $J\Delta q$ is a rough direction at best. This is why iterative IK
# takes many small steps, or scales each step by a factor $\alpha < 1$, and recomputes $J$ every
# time.

# %% [markdown]
# ## Deep dive: where the 6-axis arm loses a direction
#
# *What this is for: the demo's two sweeps as numbers, and why the position ellipsoid misses
# what the 6x6 shows; chapter 7 covers singularities in full and does not depend on it.*
#
# The sweeps start from the demo's pose. The wrist centre sits 0.28 m along
# the forearm and 0.03 m beside the elbow axis, so the elbow is "stretched" at
# $q_3 = \operatorname{atan2}(0.28, 0.03)$. On a 1° grid of `j3`: where is the smallest singular
# value lowest, for `J_pos` of `j1`-`j3` alone, for `J_pos` (3x6), and for the 6x6?

# %%
wrist_x, _, wrist_z = model6.body("link4").pos
print(f"stretched elbow at q3 = atan2({-wrist_x:.2f}, {wrist_z:.2f}) = {np.degrees(np.arctan2(-wrist_x, wrist_z)):.1f}°")


def smallest_sigmas(q_deg):
    """Smallest σ of J_pos[:, j1..j3], of J_pos and of [J_pos; J_rot] at q (degrees)."""
    set_q(model6, data6, arm, np.radians(q_deg))
    Jp, Jr = site_jacobian(model6, data6, "end_effector", arm)
    return [manipulability(J).sigma[-1] for J in (Jp[:, :3], Jp, np.vstack([Jp, Jr]))]


def scan(index, values):
    table = []
    for v in values:
        q_deg = home_deg.copy()
        q_deg[index] = v
        table.append(smallest_sigmas(q_deg))
    return np.array(table)


j3_grid = np.arange(-60.0, 191.0)
table = scan(2, j3_grid)
lowest_at = {}
for col, label in enumerate(("J_pos of j1-j3 (3x3)", "J_pos (3x6)", "[J_pos; J_rot] (6x6)")):
    i = int(np.argmin(table[:, col]))
    lowest_at[col] = j3_grid[i]
    print(f"j3 sweep, {label:>21}: lowest smallest-σ {table[i, col]:.4f} at j3 = {j3_grid[i]:.0f}°, "
          f"at the start pose (j3 = 40°) {table[100, col]:.4f}")
print(f"the arm part and the 6x6 reach their lowest {abs(lowest_at[0] - lowest_at[2]):.0f}° apart")
for v, row in zip([-10, 0, 10], scan(4, [-10, 0, 10])):
    print(f"j5 = {v:>3}°: smallest σ of J_pos {row[1]:.4f} m/rad, of [J_pos; J_rot] {row[2]:.4f}")

# %% [markdown]
# At the stretched elbow the **6x6** matrix is singular (to the printed precision): the elbow
# singularity, where the wrist centre can no longer move along the line to the shoulder. `J_pos`
# of `j1`-`j3` alone nearly loses a direction too, but 15° further on (99° against 84°), because
# it moves the TCP, 0.115 m beyond the wrist centre, not the wrist centre. The full 3x6 `J_pos`
# stays well away from zero: the wrist joints can still swing the TCP along the lost direction.
# At `j5 = 0` the 6x6 is singular again while `J_pos` does not notice: the axes of `j4` and `j6`
# line up and an orientation direction is lost. (The 6x6 mixes m/rad and rad/rad, so only its
# zero, not the size of its singular values, is independent of the length unit.)
