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
# 1. say what the Jacobian $J = \partial x / \partial q$ is, and read one column as "the tool
#    velocity this joint produces";
# 2. get it from MuJoCo with `mj_jacSite`, check it against finite differences, and choose the
#    finite-difference step for a reason;
# 3. say how far the linear prediction $\Delta x \approx J\,\Delta q$ can be trusted;
# 4. draw the manipulability ellipse from $J J^\mathsf{T}$ and read its singular values and
#    Yoshikawa's measure;
# 5. avoid the two classic bugs: a Jacobian taken from stale kinematics, and columns picked by
#    slicing instead of by dof address.
#
# Inverse kinematics asks: which joint motion moves the tool where I want it? Forward
# kinematics cannot answer that directly, but its *derivative* can, one small step at a time.
# That derivative is the **Jacobian** (雅可比矩阵).

# %%
import armbook  # noqa: F401  (chooses the GL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.jacobian (this chapter's concept module)
from armbook.exercises.ch06_jacobian import check_exercise_3
from armbook.fk import KinematicChain
from armbook.jacobian import (linearisation_error, manipulability, numeric_jacobian, numeric_pose_jacobian,
                              site_jacobian, task_rows)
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
# 0.3 m, site `tip`) $x$ has three coordinates and $q$ three angles, so $J$ is 3x3. Read it by
# **columns**: column $k$ is $\partial x / \partial q_k$, the velocity of the tip when joint $k$
# alone turns at 1 rad/s (in m/s per rad/s, or simply m/rad). MuJoCo computes it exactly
# with `mj_jacSite`; `site_jacobian` calls it and keeps the columns of the arm's joints. Here
# it is at the chapter's configuration $q = (0.4, -0.6, 0.3)$ rad:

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
# For a hinge there is a one-line formula for the position column. Joint $k$ turns
# everything after it about its axis $a_k$ (a unit vector through the point $o_k$), so the
# tip, at $p$, moves with velocity $a_k \times (p - o_k)$: perpendicular to the lever arm,
# proportional to its length. MuJoCo stores each joint's world axis and anchor in
# `data.xaxis` and `data.xanchor`:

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
# The first joint has the longest lever (the whole arm), so its column is the longest; the
# last joint only swings the last link. At this configuration all three columns point almost
# along $+x$: the arm is nearly upright, so whichever joint turns, the tip mostly moves
# sideways. Keep that in mind for the ellipse below.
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
# Close, but not equal: the prediction is first order, and how fast it degrades is measured
# further down.
#
# ## Live demo: the columns at the tip
#
# Drag the sliders. At the tip, one arrow per joint shows its column of $J_\text{pos}$ (arrow
# colour = the colour of the link that joint turns, drawn 0.4 m per m/rad). The plot on the
# right shows the arm in the $XZ$ plane, the same arrows, and the **velocity ellipse**: every
# tip velocity $J\dot q$ that joint speeds with $\|\dot q\| = 1$ can produce (more on it
# below). The readout prints the singular values live. Things to try: stretch the arm
# straight (all joints 0) and watch the ellipse collapse into a segment; fold the elbow and
# watch it fatten. In the exported HTML, the two pre-rendered scrubbers below the demo do this
# for `j2` (with `j3` held at 0, so the arm passes through the straight pose) and for `j3`.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import planar_jacobian_demo

planar_demo = planar_jacobian_demo(q_chapter)
planar_demo.offline("j2", np.linspace(-150, 60, 22), title="Sweep j2 with j3 = 0: the ellipse collapses at j2 = 0",
                    hold={"j3": 0.0})
planar_demo.offline("j3", np.linspace(-60, 180, 25), title="Sweep j3 at the chapter's j1, j2")
planar_demo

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
# That zero is **not** a singularity: the $y$-row of $J_\text{pos}$ is zero at every
# configuration, because no hinge about $Y$ can move the tip along $Y$. A singularity is a
# configuration where the arm loses a direction it normally has. For a planar arm the
# directions it has are $x$ and $z$, so every statement about singularity, the ellipse and the
# manipulability measure uses the 2x3 matrix of the $x$ and $z$ rows, `task_rows(J_pos, "xz")`.
# (Feed the 3x3 matrix to a singularity test and it reports "singular" everywhere.)
#
# ## The manipulability ellipse and Yoshikawa's measure
#
# Joint speeds of unit size, $\|\dot q\| \le 1$, map to the set of tip velocities
# $\{J\dot q\}$. With the singular value decomposition $J = U \Sigma V^\mathsf{T}$ that set is
# an ellipse (an ellipsoid in 3D) whose semi-axes are $\sigma_i u_i$: the columns $u_i$ of $U$
# give the directions, the singular values their lengths. Equivalently it is
# $\{x : x^\mathsf{T} (J J^\mathsf{T})^{-1} x \le 1\}$, and $J J^\mathsf{T} = U \Sigma^2 U^\mathsf{T}$.
# A long, thin ellipse means the tip moves easily one way and hardly at all the other; a
# degenerate one (a segment) means a direction has been lost: a singularity (奇异位形).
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
# At the chapter's configuration the ellipse is already thin (the columns were almost
# parallel), the bent elbow gives a much rounder one, and the straight arm has $\sigma_2 = 0$
# to round-off: from there no joint motion moves the tip along the arm. The numbers in the last
# two columns confirm $w = \sigma_1\sigma_2 = \sqrt{\det(JJ^\mathsf{T})}$. (Chapter 7 takes singularities
# apart; here it is enough that the ellipse shows them.)
#
# ## The same for the 6-axis arm
#
# `models/arm6.xml` has six arm hinges. Its `J_pos` is 3x6 (more joints than position
# coordinates, so many joint motions give the same tool motion), and with $J_\text{rot}$ below
# it the full Jacobian $[J_\text{pos}; J_\text{rot}]$ is 6x6. The demo draws the *position*
# ellipsoid of $J_\text{pos}$ at the TCP (site `end_effector`) as a translucent shape, with its
# three semi-axes $\sigma_i u_i$ as arrows (red = largest). The readout gives the singular values
# of $J_\text{pos}$ (m/rad) and of the 6x6 matrix. The scrubbers sweep the elbow `j3` and the
# wrist pitch `j5`.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.jacobian import arm6_jacobian_demo

arm_demo = arm6_jacobian_demo()
arm_demo.offline("j3", np.linspace(-60, 190, 26), title="Sweep the elbow j3: the position ellipsoid flattens")
arm_demo.offline("j5", np.linspace(-130, 130, 27), title="Sweep the wrist pitch j5: the 6x6 loses rank at j5 = 0")
arm_demo

# %% [markdown]
# The same sweeps as numbers, from the demo's starting pose. First the elbow. In `arm6.xml` the
# wrist centre sits 0.28 m along the forearm and 0.03 m to the side of the elbow axis, so the
# forearm lines up with the upper arm (the elbow is "stretched") at
# $q_3 = \operatorname{atan2}(0.28, 0.03)$, read from the model below. The scan then finds, on a 1° grid
# of `j3`, where the smallest singular value of each of three matrices is lowest: the position
# Jacobian of `j1`-`j3` alone (the "arm" part), the full $J_\text{pos}$ (3x6), and the 6x6
# $[J_\text{pos}; J_\text{rot}]$.

# %%
model6, data6 = load("arm6")
arm = path_joints(model6, "end_effector")  # j1..j6, the chain to the tool
home_deg = np.degrees(model6.key("ready").qpos[:6])  # the "ready" keyframe of arm6.xml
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
for col, label in enumerate(("J_pos of j1-j3 (3x3)", "J_pos (3x6)", "[J_pos; J_rot] (6x6)")):
    i = int(np.argmin(table[:, col]))
    print(f"j3 sweep, {label:>21}: lowest smallest-σ {table[i, col]:.4f} at j3 = {j3_grid[i]:.0f}°, "
          f"at the start pose (j3 = 40°) {table[100, col]:.4f}")
for v, row in zip([-10, 0, 10], scan(4, [-10, 0, 10])):
    print(f"j5 = {v:>3}°: smallest σ of J_pos {row[1]:.4f} m/rad, of [J_pos; J_rot] {row[2]:.4f}")

# %% [markdown]
# Three things show. At the stretched elbow the **6x6** matrix is singular, to the printed
# precision: the classic elbow singularity of a 6-axis arm, where the wrist centre can no longer
# move along the line to the shoulder. The position Jacobian of `j1`-`j3` alone comes close to
# losing a direction too, at a slightly different angle because the TCP is not the wrist centre.
# But the full $J_\text{pos}$ (3x6) stays well away from zero: the wrist joints can still swing the
# TCP, which sits 0.115 m beyond the wrist centre, along the lost direction, so the position
# ellipsoid flattens without collapsing. At `j5 = 0` the 6x6 matrix is singular again while
# $J_\text{pos}$ does not notice: the axes of `j4` and `j6` line up, the two joints produce the same
# rotation, and an orientation direction is lost, which a position ellipsoid cannot show. (The
# singular values of the 6x6 matrix mix m/rad and rad/rad; their size depends on the length
# unit, only the zero does not.)
#
# ## Numeric against analytic
#
# A finite difference (有限差分) needs nothing but forward kinematics:
#
# $$\text{forward: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q)}{\varepsilon}, \qquad
# \text{central: } J_{:,k} \approx \frac{f(q + \varepsilon e_k) - f(q - \varepsilon e_k)}{2\varepsilon}.$$
#
# By Taylor's theorem the forward difference is off by about $\frac{\varepsilon}{2}|f''|$, the
# central one by about $\frac{\varepsilon^2}{6}|f'''|$ (the even terms cancel).
#
# **The rotation part needs care.** Orientations are rotation matrices, and
# $R(q+\varepsilon e_k) - R(q)$ is not a rotation and not an angular velocity. The quantity
# `mj_jacSite` returns in `jacr` is the world-frame angular velocity $\omega$, and the rotation
# that carries $R(q)$ to $R(q+\varepsilon e_k)$ is $\Delta R = R(q+\varepsilon e_k)\,R(q)^\mathsf{T}$
# (world frame, so it multiplies from the left). Its **log map** gives the rotation vector
# $\varphi = \theta\,a$ (angle times axis; `so3_log`), and $\varphi / \varepsilon$ is the average angular
# velocity over the step:
#
# $$J_{\text{rot}\,:,k} \approx \frac{\log\!\big(R(q+\varepsilon e_k)\,R(q)^\mathsf{T}\big)^\vee}{\varepsilon}.$$
#
# `numeric_pose_jacobian` does this for position and rotation, from the chained-transform FK
# of chapter 5 (`KinematicChain`), independent of MuJoCo's Jacobian code. Compared with
# `mj_jacSite` (via `site_jacobian`) at one configuration per arm, and as the worst case over
# 200 random in-limit configurations:

# %%
arms = {"planar_3link": ("tip", q_chapter), "arm6": ("end_effector", np.radians(home_deg))}
rng = np.random.default_rng(6)
for name, (site, q_show) in arms.items():
    m_, d_ = load(name)
    chain = KinematicChain.from_model(m_, site)
    qs = [q_show, *chain.sample_q(200, rng) * 0.999]  # 0.999: keep q ± ε inside the ranges
    for method in ("forward", "central"):
        worst = []
        for q in qs:
            set_q(m_, d_, list(chain.joints), q)
            Jp, Jr = site_jacobian(m_, d_, site, list(chain.joints))
            Np, Nr = numeric_pose_jacobian(chain.fk, q, eps=1e-6, method=method)
            worst.append((np.abs(Np - Jp).max(), np.abs(Nr - Jr).max()))
        worst = np.array(worst)
        print(f"{name:>12} {method:>7}, ε = 1e-6: at the shown q  pos {worst[0, 0]:.1e} m/rad, "
              f"rot {worst[0, 1]:.1e} rad/rad;  worst of 200: pos {worst[:, 0].max():.1e}, rot {worst[:, 1].max():.1e}")

# %% [markdown]
# The source chapter expects agreement "to about 1e-5" with a forward step of 1e-6; the measured
# position error is well below that, and the central difference is three to four orders of
# magnitude better again.
#
# The rotation errors are tiny for *both* methods, and that is not luck. Moving joint $k$ alone
# turns everything after it about one fixed world axis: $R(q + \varepsilon e_k) = \text{Rot}(a_k^\text{world}, \varepsilon)\,R(q)$
# exactly. So $\log(R(q+\varepsilon e_k) R(q)^\mathsf{T}) = \varepsilon\, a_k^\text{world}$ with no truncation error at
# all, and what is left is round-off. The log map matters: the shortcut of taking only the skew
# part of $\Delta R$, $\tfrac12(\Delta R - \Delta R^\mathsf{T})^\vee = \sin\varepsilon\; a$, has a relative error
# $1 - \sin\varepsilon/\varepsilon \approx \varepsilon^2/6$. With a large step, on the 6-axis arm:

# %%
chain6 = KinematicChain.from_model(model6, "end_effector")
q6 = np.radians(home_deg)
set_q(model6, data6, arm, q6)
_, Jr6 = site_jacobian(model6, data6, "end_effector", arm)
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
# ## Choosing the step ε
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
# explained above: it only shows round-off.
#
# **Why the chapter's $\varepsilon = 10^{-6}$ is a sensible forward step.** It is not the
# optimum, about a hundred times larger, and its error is truncation, a few tenths of a
# micrometre per radian here. But it sits on the gentle side of the valley. The optimum
# $\sqrt u$ assumes $f$ is computed to full precision and that $|f|$ and $|f''|$ are of order 1;
# an FK that loses a few digits (a long chain, float32 somewhere, a simulator's tolerance) moves
# the round-off branch up and the optimum to the left, and a step right at the old optimum then
# lands on the steep round-off side. At $10^{-6}$ the round-off term is still far below the
# truncation term, so the answer is predictable, and accurate enough for any IK step.
#
# ## How far does $\Delta x \approx J\,\Delta q$ go?
#
# The linear prediction is exact only in the limit. Take one fixed random direction in joint
# space, step along it by $\|\Delta q\|$ from $10^{-4}$ to 1 rad, and compare $J\Delta q$ with the
# true FK displacement, for both arms:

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
    others = np.array(others)
    print(f"{'':>12}  30 other random directions: 1 % at {np.nanmin(others[:, 0]):.3f} to {np.nanmax(others[:, 0]):.3f} rad, "
          f"10 % at {np.nanmin(others[:, 1]):.3f} to {np.nanmax(others[:, 1]):.3f} rad "
          f"({np.isnan(others[:, 1]).sum()} never reach 10 % within 1 rad)")
linearisation_figure(norms, lin_errors)

# %% [markdown]
# The relative error grows in proportion to $\|\Delta q\|$ (slope 1), because the first
# neglected term is quadratic: $\Delta x = J\Delta q + O(\|\Delta q\|^2)$, so the error *relative* to
# the motion is $O(\|\Delta q\|)$. Where it breaks down depends on the direction (the printed
# ranges over other directions), but the order of magnitude is the same for both arms: 1 % is
# reached after a joint step of one to a few degrees, and, with slope 1, 10 % after a step about
# ten times longer. Beyond that $J\Delta q$ is a rough direction at best. This is why iterative IK
# takes many small steps, or scales each step by a factor $\alpha < 1$, and recomputes $J$ every
# time.
#
# ## Pitfall 1: a Jacobian from stale kinematics
#
# `mj_jacSite` computes nothing from `qpos`. It combines quantities that earlier pipeline
# stages have stored in `data`: the site position (from `mj_kinematics`) and each dof's motion
# axis and the subtree centres of mass (from `mj_comPos`). The function's documentation, the
# one-line description in the API reference that is also the docstring of `mujoco.mj_jacSite`
# in MuJoCo 4.0.1, says only "Compute site end-effector Jacobian", with no word on what must
# run first (print `mujoco.mj_jacSite.__doc__` to see it). So here is the experiment, with plain
# MuJoCo calls on the 6-axis arm: change `qpos`, then take the Jacobian after doing nothing,
# after `mj_kinematics` only, after `mj_kinematics` + `mj_comPos`, and after the full
# `mj_forward`.

# %%
m_, d_ = load("arm6")  # mj_forward has run at q = 0
q_new = np.radians([10, -20, 30, 40, -50, 60])
ref = mujoco.MjData(m_)
ref.qpos[:6] = q_new
mujoco.mj_forward(m_, ref)
jacp_ref, jacr_ref = site_jacobian(m_, ref, "end_effector", recompute=False)  # mj_jacSite as MuJoCo gives it


def jac_error(d):
    jacp, jacr = site_jacobian(m_, d, "end_effector", recompute=False)
    return np.abs(jacp - jacp_ref).max(), np.abs(jacr - jacr_ref).max()


d_.qpos[:6] = q_new
print("nothing after the qpos change:   jacp error %.3f, jacr error %.3f" % jac_error(d_))
mujoco.mj_kinematics(m_, d_)
print("after mj_kinematics only:        jacp error %.3f, jacr error %.3f" % jac_error(d_))
mujoco.mj_comPos(m_, d_)
print("after mj_kinematics + mj_comPos: jacp error %.1e, jacr error %.1e" % jac_error(d_))
fresh = mujoco.MjData(m_)
fresh.qpos[:6] = q_new
jacp_fresh, jacr_fresh = site_jacobian(m_, fresh, "end_effector", recompute=False)
print(f"fresh MjData, nothing run:       largest |entry| of jacp {np.abs(jacp_fresh).max():.1f}, "
      f"of jacr {np.abs(jacr_fresh).max():.1f}")

# %% [markdown]
# Four findings:
#
# * With nothing recomputed you get the Jacobian of the *old* configuration, with no warning.
# * `mj_kinematics` alone is not enough, and here even worse: the site position is new but the
#   dof axes are old, a Jacobian of no configuration at all.
# * `mj_kinematics` followed by `mj_comPos` gives exactly (to the last bit) what `mj_forward`
#   gives. That pair is all `site_jacobian` runs, and it is much cheaper than the full forward
#   pass (which also does collisions, actuation, constraints).
# * On a fresh `MjData` that has never been through the pipeline, the matrix is all zeros. That is
#   the source chapter's troubleshooting row "mj_jacSite returns all zeros: forgot mj_forward";
#   after the *first* forward pass, forgetting it gives the quieter wrong answers above.
#
# ## Pitfall 2: slicing `jacp[:, :6]`
#
# `mj_jacSite` fills a $3 \times n_v$ matrix: one column per degree of freedom of the **whole
# model**. `arm6.xml` has $n_v = 14$: the six arm hinges, the two finger slides, and the six
# dofs of the free-floating block. The source chapter takes `jacp[:, :6]` as the arm's
# Jacobian. That works here only because the arm's bodies come first in the XML, and MuJoCo
# numbers dofs in the order the bodies appear. To see it break, `load_with_body_first` loads the
# same XML with the block's `<body>` element moved before the arm (nothing else changes, so
# every pose is identical):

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
# In the reordered model `jacp[:, :6]` is the block's columns, and they are all zero (moving
# the block does not move the TCP): an IK step built on it would not move the arm at all,
# and a pseudo-inverse of it would be all zeros too, with nothing to signal the mistake. The robust
# rule: select columns by each joint's **dof address**, `model.jnt_dofadr[joint_id]`, which is
# what `site_jacobian` does. The same goes for `qpos` (by `jnt_qposadr`), since a free joint
# has 7 position numbers but 6 dofs.
#
# ## Exercise 3
#
# Compute a numeric Jacobian of the 3-link arm's tip at $q = (0.4, -0.6, 0.3)$ rad yourself,
# with plain MuJoCo calls and a forward difference, and pass the 3x3 result (rows $x, y, z$,
# columns `j1, j2, j3`) to `check_exercise_3`. It compares with `mj_jacSite`, prints the
# largest error, and names the likely mistake if there is one: a wrong shape, degrees instead of
# radians, a step too large, a stale state (no `mj_forward`), or a sign. The code below runs,
# but its step is a first guess; the checker says what is wrong with it. Fix it and run again.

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
print(check_exercise_3(J_mine))

# %% [markdown]
# The checker also recognises the other classic mistakes. Three deliberately wrong answers:

# %%
J_good = numeric_jacobian(tip_position, q_ex, 1e-6)
print(check_exercise_3(J_good * np.pi / 180), "\n")   # differentiated per degree
print(check_exercise_3(-J_good), "\n")                # f(q) - f(q + ε) instead of the other way
data3.qpos[:] = 0.0
mujoco.mj_forward(model3, data3)
p0_stale = data3.site_xpos[tip3].copy()
J_stale = np.zeros((3, 3))
for k in range(3):
    data3.qpos[:] = q_ex + 1e-6 * np.eye(3)[k]        # qpos changed, but no mj_forward ...
    J_stale[:, k] = (data3.site_xpos[tip3] - p0_stale) / 1e-6   # ... so site_xpos is still the old one
print(check_exercise_3(J_stale))

# %% [markdown]
# ## Check yourself
#
# 1. What is column 2 of the Jacobian of an arm, in words, and in what unit?
# 2. Why does the 3x3 `J_pos` of the planar 3-link arm always have a zero singular value, and
#    why is that no cause for alarm?
# 3. A forward difference with $\varepsilon = 10^{-4}$ has an error $E$. Roughly what will it be
#    with $\varepsilon = 10^{-5}$? And how does a central difference at $\varepsilon = 10^{-4}$ compare?
# 4. Why is a step of $10^{-12}$ worse than one of $10^{-8}$?
# 5. You set `data.qpos`, call `mj_kinematics`, then `mj_jacSite`. What is wrong, and what is
#    the cheapest correct sequence?
# 6. A model defines a conveyor belt with a slide joint before the arm. What goes wrong with
#    `jacp[:, :6]`, and what do you use instead?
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
#    magnitude below $E$ (compare the two curves in the plot at $10^{-4}$).
# 4. Round-off: $f(q+\varepsilon e_k)$ and $f(q)$ then share about 12 leading digits, and their
#    difference, divided by $10^{-12}$, amplifies the rounding error of each by $10^{12}$; the
#    error grows like $u/\varepsilon$.
# 5. `mj_jacSite` also needs the dof axes and subtree centres of mass from `mj_comPos`; after
#    `mj_kinematics` alone the result mixes the new site position with old axes. Run
#    `mj_kinematics` then `mj_comPos` (or `mj_forward`) before `mj_jacSite`.
# 6. The slide joint's dof comes first, so `jacp[:, :6]` holds the belt and five of the arm's six
#    columns. Pick the columns by each joint's dof address (`model.jnt_dofadr`), as
#    `site_jacobian` does.
#
# </details>
#
# ## Summary
#
# * The Jacobian $J = \partial x / \partial q$ maps small joint motions to small tool motions,
#   $\Delta x \approx J\,\Delta q$; column $k$ is the tool velocity produced by joint $k$ alone, for a
#   hinge $a_k \times (p - o_k)$.
# * MuJoCo's `mj_jacSite` gives it exactly (`jacp` for position, `jacr` for the angular
#   velocity), over **all** $n_v$ dofs of the model: select the arm's columns by dof address.
# * It needs fresh kinematics: `mj_kinematics` **and** `mj_comPos` (or `mj_forward`) after every
#   change of `qpos`; otherwise the answer is silently stale, or all zero on a fresh `MjData`.
# * Finite differences check it: forward error $\sim\varepsilon$, central $\sim\varepsilon^2$, round-off
#   $\sim u/\varepsilon$; the best steps are near $\sqrt u$ and $\sqrt[3]u$, and $10^{-6}$ is a robust forward
#   step. Orientations are differenced through the log map of $R(q+\varepsilon e_k)R(q)^\mathsf{T}$.
# * The linear prediction's relative error grows in proportion to $\|\Delta q\|$: fine for small
#   steps, wrong by 10 % somewhere around a few tenths of a radian.
# * The singular values of $J$ give the manipulability ellipse (semi-axes $\sigma_i u_i$) and
#   Yoshikawa's $w = \sqrt{\det(JJ^\mathsf{T})}$, which is zero at a singularity; for a planar arm use
#   the two in-plane rows.
