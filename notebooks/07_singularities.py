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
# # 7 · Singularities: the pseudo-inverse vs damped least squares
#
# **Learning goals.** After this chapter you can
#
# 1. say what a singular configuration (奇异位形) is, both as a picture and as a singular value that is zero;
# 2. read a Jacobian's SVD as "each direction is multiplied by 1/σ" and predict when the
#    pseudo-inverse blows up;
# 3. pick the right "smallest singular value" for a planar arm whose Jacobian has a row that is zero by construction;
# 4. explain what damped least squares (阻尼最小二乘, DLS) does, derive its largest possible step, and
#    choose λ knowing what you trade;
# 5. explain why *nearly* singular is more dangerous than *exactly* singular, and what `rcond` does;
# 6. find and recognise the boundary, wrist and shoulder singularities of a 6-axis arm.
#
# Stretch your arm out fully towards something just out of reach. You cannot get one
# centimetre further, however you bend your elbow: in that pose one direction of hand
# motion is simply gone. A **singularity** is such a pose for a robot. At the pose itself
# the tool cannot move in some direction at all; close to it, it can, but only with joint
# motion that grows without bound as the pose approaches the singularity. An inverse
# kinematics step that blindly asks for the motion anyway makes the joints spin.

# %%
import math

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.singularity (this chapter's concept module)
from armbook.jacobian import motion_plane, site_jacobian
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load
from armbook.singularity import dls_gain_max, dls_step, lost_direction, pinv_step, sigma_min, singular_values
from armbook.studies.ch07_singularities import (SWEEP_DX, SWEEP_EPS, SWEEP_LAMBDA, format_sweep_table,
                                                near_straight_q, planar_jacobian, planar_sweep)

model, data = load("planar_3link")
joints = scalar_joints(model)

# %% [markdown]
# ## A direction that is lost
#
# The book's 3-link planar arm (`models/planar_3link.xml`) has three 0.3 m links and three
# hinges about $Y$, so its tip moves in the $XZ$ plane. Stand it straight up, $q = 0$, and
# look at the position Jacobian $J_{pos} = \partial p / \partial q$ (m/rad) that MuJoCo's
# `mj_jacSite` returns:

# %%
set_q(model, data, joints, [0.0, 0.0, 0.0])
J_pos, _ = site_jacobian(model, data, "tip", joints)
print("J_pos at q = 0 (rows x, y, z; m/rad):")
print(np.round(J_pos, 4))

# %% [markdown]
# Every column is horizontal: each joint, turned a little, swings the tip sideways along $X$,
# and none of them can push it further up along $Z$, the direction the arm points. The $z$-row
# is zero *in this pose*. (The $y$-row is zero too, but for a different reason: it is zero in
# every pose, because all three hinges turn about $Y$.) With two rows gone, the matrix has rank 1:
# of the two directions the tip moves in, one is lost.
#
# Now take the pose the chapter uses, slightly bent: $q = (\varepsilon, -\varepsilon, \varepsilon/2)$
# with $\varepsilon = 0.01$ rad. The $z$-row comes back, but tiny; asking for 1 cm along $Z$
# needs a large joint step, and the linear prediction $J \Delta q$ still delivers it exactly:

# %%
eps = 0.01
set_q(model, data, joints, near_straight_q(eps))
J_pos, _ = site_jacobian(model, data, "tip", joints)
dx = np.array(SWEEP_DX)
dq = pinv_step(J_pos, dx)
print("J_pos at eps = 0.01 rad:")
print(np.round(J_pos, 5))
print(f"pinv step for dx = {dx} m: dq = {np.round(dq, 3)} rad, |dq| = {np.linalg.norm(dq):.3f} rad")
print(f"J_pos @ dq = {np.round(J_pos @ dq, 6) + 0.0} m  (the linear model is satisfied exactly)")

# %% [markdown]
# ## The SVD view: every direction is multiplied by 1/σ
#
# The singular value decomposition writes any Jacobian as a sum of rank-one pieces,
#
# $$J = U \Sigma V^\mathsf{T} = \sum_i \sigma_i\, u_i v_i^\mathsf{T}, \qquad \sigma_1 \ge \sigma_2 \ge \dots \ge 0 .$$
#
# Read it from right to left: moving the joints along the unit combination $v_i$ moves the tool
# along the unit direction $u_i$ at the rate $\sigma_i$ (m/rad). The pseudo-inverse (伪逆) runs it
# backwards,
#
# $$\Delta q = J^{+} \Delta x = \sum_i \frac{u_i \cdot \Delta x}{\sigma_i}\, v_i ,$$
#
# so each component of the wanted step is **divided by its σ**. A singular value near zero turns
# a millimetre into radians. For the arm at ε = 0.01, using the two rows that carry motion (more on that choice below):

# %%
J, plane = planar_jacobian(model, data, near_straight_q(eps))
dx_xz = dx[[0, 2]]
U, s, Vt = np.linalg.svd(J)
print(f"motion plane: {plane}; J has shape {J.shape}")
for i in range(len(s)):
    c = U[:, i] @ dx_xz
    print(f"sigma_{i + 1} = {s[i]:.5f} m/rad  u_{i + 1} (x, z) = {np.round(U[:, i], 4)}  "
          f"u.dx = {c:+.6f} m  -> {c / s[i]:+.3f} rad along v_{i + 1} = {np.round(Vt[i], 3)}")
dq_svd = sum((U[:, i] @ dx_xz) / s[i] * Vt[i] for i in range(len(s)))
print(f"sum over directions: |dq| = {np.linalg.norm(dq_svd):.3f} rad; np.linalg.pinv gives {np.linalg.norm(pinv_step(J, dx_xz)):.3f} rad")

# %% [markdown]
# The weak direction $u_2$ is (almost exactly) $\pm Z$: straight out along the arm. Almost all of the
# 1 cm lies along it, and it is divided by a σ of about a millimetre per radian. The joint
# combination $v_2$ that would produce it bends the links against each other.
#
# ## Which singular value is "σ_min"?
#
# MuJoCo hands us a 3x3 position Jacobian. Its third singular value is **zero in every pose** (to rounding),
# not because the arm is singular but because its $y$-row is zero by construction: a planar arm
# cannot move out of its plane, and that is not news. Two very different poses:

# %%
for q in ([0.3, 0.4, -0.5], near_straight_q(0.01)):
    set_q(model, data, joints, q)
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    print(f"q = {np.round(q, 3)}: singular values of the 3x3 J_pos = {np.round(singular_values(J_pos), 6)}")

# %% [markdown]
# So the chapter's code prints `sv[1]`, the second of three, and so does this book, but by name:
# the smallest singular value of the **2x3 $XZ$ Jacobian**. The plane is read from the model
# (every hinge axis parallel to world $Y$ means the $y$-row is structurally zero), not guessed from
# a small number. Asking `sigma_min` about the 3x3 matrix without saying so is an error, because
# the answer would be 0 for every pose. The chapter's own check `sigma.min() < 1e-4` on the 3x3
# matrix would warn in every pose for the same reason.

# %%
print("motion plane read from the joint axes:", motion_plane(model, data, joints))
try:
    sigma_min(J_pos)
except ValueError as err:
    print("sigma_min(J_pos) ->", err)
print(f"sigma_min(J_pos, plane='xz') = {sigma_min(J_pos, 'xz'):.5f} m/rad (= sigma_2 of the 3x3 matrix)")

# %% [markdown]
# ## Damped least squares
#
# Damped least squares (阻尼最小二乘) does not insist on the exact step. It minimises the tracking
# error and the joint motion together,
#
# $$\Delta q = \arg\min_{\Delta q}\; \lVert J \Delta q - \Delta x \rVert^2 + \lambda^2 \lVert \Delta q \rVert^2
# \quad\Longrightarrow\quad \Delta q = J^\mathsf{T} (J J^\mathsf{T} + \lambda^2 I)^{-1} \Delta x ,$$
#
# where the damping λ has the units of σ (m/rad here). $J J^\mathsf{T} + \lambda^2 I$ is symmetric
# positive definite for every λ > 0, so the step always exists, also at an exact singularity.
# `dls_step` computes it with a linear solve, never an explicit inverse. In the SVD picture DLS
# replaces each $1/\sigma_i$ by
#
# $$\frac{\sigma_i}{\sigma_i^2 + \lambda^2} \;\approx\; \begin{cases} 1/\sigma_i & \sigma_i \gg \lambda \text{ (like pinv)}\\ \sigma_i/\lambda^2 \to 0 & \sigma_i \ll \lambda \text{ (switched off)}\end{cases}$$
#
# ## The sweep: pinv explodes, DLS stays calm
#
# The chapter's experiment: bring the 3-link arm towards straight, $q = (\varepsilon, -\varepsilon, \varepsilon/2)$,
# and ask each time for $\Delta x = (0, 0, 0.01)$ m, a centimetre further out, with λ = 0.02.
# The table is printed with the digits of the chapter's code:

# %%
rows = planar_sweep(model, data, SWEEP_EPS, dx=SWEEP_DX, lam=SWEEP_LAMBDA)
print(format_sweep_table(rows))

# %% [markdown]
# The chapter's text table rounds the same values further (2.63, 26.3, 78.9 rad for pinv; 0.205,
# 0.226, 0.092, 0.032, 0.010, 0.003 rad for DLS): they all agree. What the big numbers mean
# in turns, and how the norm is shared among the three joints:

# %%
for r in rows:
    if r.eps in (0.01, 0.001):
        set_q(model, data, joints, near_straight_q(r.eps))
        J_pos, _ = site_jacobian(model, data, "tip", joints)
        largest = np.abs(pinv_step(J_pos, dx)).max()
        print(f"eps = {r.eps}: |dq| pinv = {r.dq_pinv:.3f} rad = {r.dq_pinv_deg:.0f} deg = {r.pinv_turns:.2f} turns; "
              f"the largest single joint moves {largest:.3f} rad ({math.degrees(largest):.0f} deg)")

# %% [markdown]
# So at ε = 0.01 the pinv step is 452° as a vector norm, about 1.26 turns (the chapter calls it
# "one and a half turns", which overstates it), and at ε = 0.001 it is 12.55 turns (the chapter says "≈ 12").
# No joint could follow such a command; a real controller would saturate or the arm would jerk.
#
# DLS is calm, but not free: it delivers only part of the requested centimetre. How much of it,
# as the arm straightens:

# %%
for r in rows:
    set_q(model, data, joints, near_straight_q(r.eps))
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    reached = (J_pos @ dls_step(J_pos, dx, SWEEP_LAMBDA))[2]
    print(f"eps = {r.eps:<6}: DLS moves the tip {1000 * reached:6.3f} mm of the 10 mm asked for "
          f"({100 * reached / dx[2]:5.1f} %)")

# %% [markdown]
# That is the trade. Along a direction the arm can barely produce, DLS mostly declines to move,
# and the residual is left for the next iteration (or for the planner to notice that the
# target is at the edge of the workspace). Far from the singularity it behaves like pinv.
#
# ## The two gain curves
#
# For a step of size $|\Delta x|$ along one singular direction, the two methods give
#
# $$\lVert \Delta q \rVert_{pinv} = \frac{|\Delta x|}{\sigma}, \qquad
# \lVert \Delta q \rVert_{DLS} = \frac{\sigma\,|\Delta x|}{\sigma^2 + \lambda^2} .$$
#
# The DLS curve has a maximum: $\frac{d}{d\sigma} \frac{\sigma}{\sigma^2+\lambda^2} = \frac{\lambda^2-\sigma^2}{(\sigma^2+\lambda^2)^2} = 0$
# at $\sigma = \lambda$, where the step is $|\Delta x| / (2\lambda)$. **However close to singular the arm is,
# a DLS step is never larger than that.** For the sweep's numbers:

# %%
sigma_star, dq_max = dls_gain_max(SWEEP_LAMBDA, np.linalg.norm(dx))
print(f"lambda = {SWEEP_LAMBDA}: the DLS step peaks at sigma = {sigma_star} m/rad with |dq| = {dq_max:.3f} rad "
      f"({math.degrees(dq_max):.1f} deg)")
print(f"largest DLS step in the table: {max(r.dq_dls for r in rows):.4f} rad")

# %% [markdown]
# Now the same over a fine sweep, 200 values of ε log-spaced from $10^{-4}$ to 1, measured
# with the real Jacobians and compared with the formulas. In the formulas $|\Delta x|$ must be
# the component of the step along the lost direction, $|u_{min} \cdot \Delta x|$; using the whole
# 1 cm is noticeably off where σ_min is largest, because part of $\Delta x$ then lies along $u_1$:

# %%
from armbook.demos.singularity import SweepCurves
from armbook.singularity import dls_gain, pinv_gain

curves = SweepCurves(model, data, np.geomspace(1e-4, 1.0, 200), dx=SWEEP_DX, lam=SWEEP_LAMBDA)
rel = lambda measured, analytic: np.max(np.abs(measured - analytic) / measured)  # noqa: E731
print(f"{len(curves.sigma)} poses, sigma_min from {curves.sigma.min():.2e} to {curves.sigma.max():.3f} m/rad")
print(f"worst relative difference, measured vs analytic with |u_min . dx|: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, curves.dx_lost)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, curves.dx_lost)):.1e}")
print(f"the same with the whole |dx| = 0.01 m: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, 0.01)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, 0.01)):.1e}")
curves.view

# %% [markdown]
# On log-log axes the pinv step is a straight line of slope −1: ten times closer to singular,
# ten times larger. The DLS step rises with slope +1 while σ < λ, peaks at the star (σ = λ,
# dotted line), and joins the pinv line once σ ≫ λ. The measured curves (thick) and the
# formulas (dashed) lie on top of each other.
#
# ## Live demo: move ε and λ
#
# Drag ε (log scale) towards $10^{-4}$ and watch the two dots run apart along their curves.
# The view shows the arm, the requested 1 cm step (black arrow, drawn ten times longer) and
# the pose that one full step would command: red for pinv, blue for DLS. Change λ and the blue
# curve, the star and the dotted line move: a larger λ is calmer everywhere but starts
# refusing motion earlier (further from the singularity). In the exported HTML the two
# scrubbers below do the same without Python: ε from 1 to $10^{-4}$ at λ = 0.02, and λ from
# 0.005 to 0.1 at ε = 0.01.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.singularity import sweep_explorer

sweep = sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)
sweep.offline("eps", np.geomspace(1.0, 1e-4, 25), title="Straighten the arm: ε from 1 to 1e-4 rad (λ = 0.02)",
              hold={"lam": SWEEP_LAMBDA})
sweep.offline("lam", np.linspace(0.005, 0.1, 20), title="Change the damping λ at ε = 0.01 rad", hold={"eps": 0.01})
sweep

# %% [markdown]
# (A note for demo authors: `Demo.offline` checks scrubber values against a control's `min`
# and `max`, and for an `ipywidgets.FloatLogSlider` those are exponents, $-4$ and $0$ here, so
# ε = 0.01 would be rejected. The demo hands `Demo.offline` a small wrapper whose range is in
# ε itself.)
#
# ## Exactly singular is quieter than nearly singular
#
# At ε = 0 the arm is straight and σ_2 is exactly zero. The pseudo-inverse then does something
# that looks like a mercy: it returns **no** motion along the lost direction. The reason is a
# convention of the SVD-based pseudo-inverse: $1/\sigma_i$ is replaced by 0 whenever
# $\sigma_i \le \text{rcond} \cdot \sigma_{max}$ (numpy's default rcond is $10^{-15}$). A hair
# away from straight, σ_2 is tiny but above the cut-off, and the step is astronomically large:

# %%
for e in (0.0, 1e-12, 1e-9, 1e-6):
    J, _ = planar_jacobian(model, data, near_straight_q(e))
    print(f"eps = {e:<6g}: sigma_2 = {singular_values(J)[-1]:.2e} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J, dx_xz)):.3g} rad, DLS = {np.linalg.norm(dls_step(J, dx_xz, SWEEP_LAMBDA)):.2g} rad")

# %% [markdown]
# Exactly singular, nothing happens (the target direction is unreachable, and pinv gives up on
# it). Nearly singular, pinv commands close to $10^{11}$ rad for a centimetre. A real arm is never
# *exactly* anywhere: sensor noise and rounding keep it "nearly", which is why the chapter
# calls near-singularity the dangerous case.
#
# A larger `rcond` moves the cut-off. Below, $\lVert\Delta q\rVert_{pinv}$ against ε for
# several values: each curve follows the $1/\sigma$ line until $\sigma_{min}$ falls below
# rcond·σ_max, then **jumps** down to almost nothing.

# %%
from armbook.plots import FigureView

eps_fine = np.geomspace(1e-16, 1.0, 400)
jacobians = [planar_jacobian(model, data, near_straight_q(e))[0] for e in eps_fine]
sigma_max = singular_values(jacobians[0])[0]
rcond_plot = FigureView(figsize=(5.2, 3.4))
ax = rcond_plot.ax
for k, rcond in enumerate((1e-15, 1e-9, 1e-4, 1e-2)):
    norms = np.array([np.linalg.norm(pinv_step(J, dx_xz, rcond=rcond)) for J in jacobians])
    cut = np.flatnonzero(np.array([singular_values(J)[-1] for J in jacobians]) > rcond * sigma_max)[0]
    ax.plot(eps_fine, np.maximum(norms, 1e-30), lw=1.8, color=f"C{k}", label=f"rcond = {rcond:g}")
    print(f"rcond = {rcond:<6g}: cut below eps = {eps_fine[cut]:.1e} rad; last step before the cut "
          f"{norms[cut]:.3g} rad (|dx|/(rcond sigma_max) = {0.01 / (rcond * sigma_max):.3g}), "
          f"first after it {norms[cut - 1]:.2g} rad")
ax.plot(eps_fine, [np.linalg.norm(dls_step(J, dx_xz, SWEEP_LAMBDA)) for J in jacobians], "k--", lw=1.2,
        label="DLS, λ = 0.02")
ax.set(xscale="log", yscale="log", ylim=(1e-10, 1e15), xlabel="ε [rad]", ylabel="‖Δq‖ [rad]",
       title="pinv with a cut-off: a jump, not a limit")
ax.grid(True, lw=0.3)
ax.legend(fontsize=7, loc="upper right")
rcond_plot

# %% [markdown]
# Two lessons. First, `rcond` does cap the pinv step, roughly at $|\Delta x| / (\text{rcond}\cdot\sigma_{max})$,
# but by switching a direction off abruptly: an arbitrarily small pose change across the cut-off flips the
# command from "large" to "nothing", which is a jerk of its own. Second, DLS (dashed) needs no cut-off:
# its gain goes smoothly to zero, and it never exceeds the peak computed above.
#
# ## Three singularities of the 6-axis arm
#
# The 6-axis arm (`models/arm6.xml`) has the three classic singular configurations of an
# industrial arm with a spherical wrist. For the full 6x6 Jacobian $[J_{pos}; J_{rot}]$ of the
# `end_effector` site (m/rad and rad/rad in one matrix) a zero singular value means a lost
# direction of the tool's **twist**, which mixes translation and rotation.
#
# **Boundary (outstretched, 边界奇异).** The upper arm and the forearm in line. "In line" is
# not $J_3 = 0$: the wrist centre sits at $(-0.28, 0, 0.03)$ m from the elbow axis, so at $J_3 = 0$ the
# forearm is almost perpendicular to the upper arm. The angle of each link, measured from $+Z$
# towards $+X$ as a hinge about $+Y$ turns it, is read from the model:

# %%
from armbook.singularity import shift_reference, twist_jacobian
from armbook.studies.ch07_singularities import arm6_sigma, arm6_singular_poses, arm_plane_geometry

arm, arm_data = load("arm6")
arm_joints = path_joints(arm, "end_effector")  # j1..j6
geometry = arm_plane_geometry(arm)
j3_range = [math.degrees(v) for v in (arm_joints[2].lower, arm_joints[2].upper)]
print(f"upper arm J2 -> J3: {geometry.upper_length:.3f} m at {math.degrees(geometry.upper_angle):.2f} deg")
print(f"forearm   J3 -> wrist centre: {geometry.fore_length:.4f} m at {math.degrees(geometry.fore_angle):.2f} deg "
      "(atan2(-0.28, 0.03))")
print(f"in line (outstretched): J3 = {math.degrees(geometry.j3_outstretched):.2f} deg; "
      f"folded back: J3 = {math.degrees(geometry.j3_folded):.2f} deg; J3 range [{j3_range[0]:.0f}, {j3_range[1]:.0f}] deg")
j3_scan = np.radians(np.linspace(j3_range[0], j3_range[1], 25601))
reach = [np.linalg.norm(geometry.wrist_centre_xz(0.0, j3)) for j3 in j3_scan]
print(f"check: the wrist centre is farthest from the shoulder ({max(reach):.4f} m = "
      f"{geometry.upper_length:.3f} + {geometry.fore_length:.4f}) at J3 = {math.degrees(j3_scan[np.argmax(reach)]):.2f} deg")

# %% [markdown]
# So the outstretched pose is $J_3 = \operatorname{atan2}(0.28, 0.03) \approx 83.9°$, and the folded
# boundary singularity lies outside the elbow's range: this arm cannot fold its forearm onto its
# upper arm.
#
# **Wrist (腕部奇异).** $J_5 = 0$: the $J_4$ and $J_6$ axes are the same line, and turning
# one forward and the other back does nothing.
#
# **Shoulder (肩部奇异).** The wrist centre on the $J_1$ axis. Then $J_1$ spins the wrist centre
# in place. Such a pose is found by solving $L_u \sin(J_2 + \alpha_u) + L_f \sin(J_2 + J_3 + \alpha_f) = 0$
# for $J_3$ at a chosen $J_2$ (0.6 rad here), inside the joint limits.
#
# Each pose is also kept clear of the other two (the boundary pose leans forward so that its
# wrist centre is off the $J_1$ axis, and all three keep $J_5 \ne 0$ except the wrist one). The
# six singular values at each pose, and how σ_min grows as one joint moves away:

# %%
poses = arm6_singular_poses(arm)
for kind, pose in poses.items():
    sigma = arm6_sigma(arm, arm_data, pose.q)
    wc = arm_data.xpos[arm.body("link4").id].copy()
    away = []
    for offset_deg in (1.0, 5.0, 10.0):
        q = pose.q.copy()
        q[pose.joint] += math.radians(offset_deg)
        away.append(f"{offset_deg:g} deg: {arm6_sigma(arm, arm_data, q)[-1]:.4f}")
    print(f"{kind:>8}: q = {np.round(np.degrees(pose.q), 2)} deg")
    print(f"          {pose.why}; wrist centre {np.round(wc, 4) + 0.0} m")
    print(f"          sigma = {np.array2string(sigma, precision=3, suppress_small=True)}, "
          f"sigma_min below 1e-15: {sigma[-1] < 1e-15}")
    print(f"          moving j{pose.joint + 1} away -> sigma_min at {', '.join(away)}")

# %% [markdown]
# In every case σ_6 is zero to rounding (below $10^{-15}$, the last digits are noise) and grows roughly in proportion to the
# distance from the pose. The other five change only gently: a singularity costs one direction,
# not the arm's general ability to move.
#
# **What is lost.** The left singular vector $u_{min}$ is the twist the tool can no longer produce;
# the right one $v_{min}$ is a joint motion that does nothing at all. Expressed at the TCP the twist
# mixes a translation with a small rotation; referred to the wrist centre (same body, so
# $v' = v + \omega \times r$, `shift_reference`) two of the three become pure translations:

# %%
show = lambda v: np.round(v, 3) + 0.0  # noqa: E731  (+ 0.0 turns a noise-level -0.0 into 0.0)
for kind, pose in poses.items():
    set_q(arm, arm_data, arm_joints, pose.q)
    J6 = twist_jacobian(arm, arm_data)
    r = arm_data.xpos[arm.body("link4").id] - arm_data.site_xpos[arm.site("end_effector").id]
    _, u_tcp, v_min = lost_direction(J6)
    s_wc, u_wc, _ = lost_direction(shift_reference(J6, r))
    print(f"{kind:>8}: u_min at the TCP  (v; w) = {show(u_tcp)}")
    print(f"          u_min at the wrist centre = {show(u_wc)} (sigma_min still below 1e-15: {s_wc < 1e-15})")
    print(f"          v_min (j1..j6) = {show(v_min)}")
set_q(arm, arm_data, arm_joints, poses["boundary"].q)
mujoco.mj_kinematics(arm, arm_data)
line = arm_data.xpos[arm.body("link4").id] - arm_data.xpos[arm.body("link2").id]
print(f"boundary: the shoulder -> wrist centre line is {show(line / np.linalg.norm(line))}")
set_q(arm, arm_data, arm_joints, poses["wrist"].q)
mujoco.mj_kinematics(arm, arm_data)
n = np.cross(arm_data.xaxis[arm.joint("j4").id], arm_data.xaxis[arm.joint("j5").id])
r = arm_data.xpos[arm.body("link4").id] - arm_data.site_xpos[arm.site("end_effector").id]
_, u_wrist, _ = lost_direction(shift_reference(twist_jacobian(arm, arm_data), r))
print(f"wrist: J4 axis x J5 axis = {show(n / np.linalg.norm(n))}; angular part of u_min at the "
      f"wrist centre, normalised = {show(u_wrist[3:] / np.linalg.norm(u_wrist[3:]))}")

# %% [markdown]
# * **Boundary:** the lost twist is a translation along the line from the shoulder to the wrist
#   centre (compare the two printed directions; the sign of a singular vector is arbitrary): the arm cannot get longer. $v_{min}$ bends the
#   elbow ($J_3$) while $J_2$ and $J_5$ compensate, a motion that to first order moves nothing.
# * **Wrist:** $v_{min}$ is $J_4$ and $J_6$ turning equally and oppositely ($\pm 0.707$). Referred to
#   the wrist centre, the lost twist's angular part is the rotation about $J_4 \times J_5$, the one
#   axis the wrist cannot turn about; the arm joints could produce that rotation only together with a
#   translation of the wrist centre, hence the mixed vector.
# * **Shoulder:** the wrist centre cannot move sideways, out of the arm's vertical plane ($\pm Y$ here):
#   $J_1$, the only joint that could push it there, just spins it in place. $v_{min}$ is $J_1$
#   with $J_4$ and $J_6$ undoing the orientation change.
#
# ## Live demos: drive the arm through each singularity
#
# The slider turns one joint through the singular pose (offset 0). The plot shows the six
# singular values on a log scale, σ_6 in red diving towards zero at the singular pose; the
# view draws the lost direction at the TCP: red arrow its linear part, blue arrow the axis of
# its angular part (0.3 m for a unit twist), with the lines that align drawn in yellow and
# green. The readout prints $u_{min}$ and $v_{min}$.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.singularity import arm6_singularity_explorer

boundary_demo = arm6_singularity_explorer("boundary")
boundary_demo.offline("offset", np.linspace(-20, 20, 17), title="Boundary: move J3 through the outstretched pose")
boundary_demo

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
wrist_demo = arm6_singularity_explorer("wrist")
wrist_demo.offline("offset", np.linspace(-20, 20, 17), title="Wrist: move J5 through 0 (J4 and J6 aligned)")
wrist_demo

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
shoulder_demo = arm6_singularity_explorer("shoulder")
shoulder_demo.offline("offset", np.linspace(-20, 20, 17), title="Shoulder: move J2 so the wrist centre crosses the J1 axis")
shoulder_demo

# %% [markdown]
# ## Is `compute_uv=False` "several times faster"?
#
# Only σ is needed to test for a singularity, and `np.linalg.svd(J, compute_uv=False)` skips
# the matrices $U$ and $V$. The chapter says this makes it several times faster. The cell
# below times both on the sizes of this chapter. Timings vary from run to run (the machine is
# shared), so its output is not compared by the tests, and `benchmarks/singularity_sweep.py`
# makes the same measurement more carefully.

# %%
# NBVAL_IGNORE_OUTPUT
# why: timing measurement, varies from run to run
import timeit

ratios = {}
for shape in ((2, 3), (3, 3), (3, 6), (6, 6)):
    M = np.random.default_rng(0).standard_normal(shape)
    full, values = [], []
    for _ in range(15):  # alternate the two, keep the fastest run of each (the least disturbed)
        full.append(timeit.timeit(lambda: np.linalg.svd(M), number=300))
        values.append(timeit.timeit(lambda: np.linalg.svd(M, compute_uv=False), number=300))
    ratios[shape] = min(full) / min(values)
print(", ".join(f"{a}x{b}: {r:.1f}x" for (a, b), r in ratios.items()), "(time with U, V / time without)")
worst, best = min(ratios.values()), max(ratios.values())
if worst >= 3:
    verdict = "several times faster (3x or more) on every size"
elif worst > 1 and best < 3:
    verdict = "faster on every size, but by less than 3x: not 'several times'"
else:
    verdict = f"mixed: from {worst:.1f}x to {best:.1f}x"
print("verdict:", verdict)

# %% [markdown]
# On our runs (here and in the benchmark) skipping $U$ and $V$ helped, but by less than a
# factor of 3 at every size: for matrices this small much of the time is the fixed cost of the
# call itself, which both variants pay. It is a sound habit, and "several times" overstates it
# at these sizes. It also matters little in absolute terms: the SVD of a 6x6 matrix takes
# microseconds, less than one Jacobian-plus-DLS step of the arm (the benchmark prints both).
#
# ## When things go wrong
#
# | Symptom | Likely cause | What to do |
# |---|---|---|
# | The arm suddenly jerks; joints are told to turn by whole turns | near a singularity with a plain pseudo-inverse | use DLS (λ around 0.02 m/rad for this arm), and/or limit the step size |
# | A σ_min check warns in every pose of a planar arm | the 3x3 $J_{pos}$ has a zero row by construction | take σ_min of the rows of the motion plane (`sigma_min(J, plane="xz")`) |
# | DLS converges, but stops short of the target | the target is at the workspace boundary; DLS damps the lost direction | check reachability first; the residual is the honest answer |
# | `det(J Jᵀ) ≈ 0` as a singularity test is hard to threshold | the determinant is the product of all $\sigma_i^2$ and scales with the units | test σ_min or σ_min/σ_max instead |
# | pinv is fine at the singular pose but wild near it | the rcond cut-off zeroes exact directions only | damp instead of cutting off |
#
# ## Exercise 4
#
# The chapter's exercise asks you to stretch an arm until its joints are almost 0 and see how
# large the pseudo-inverse step gets. Make it concrete: the 3-link arm at
# $q = (\varepsilon, -\varepsilon, \varepsilon/2)$ with **ε = 0.005 rad** (between two rows of the table), asked
# for $\Delta x = (0, 0, 0.01)$ m. Compute
#
# 1. σ_min of the arm (in m/rad),
# 2. $\lVert \Delta q \rVert$ with the pseudo-inverse (rad),
# 3. $\lVert \Delta q \rVert$ with DLS, λ = 0.02 (rad).
#
# The cell below is a first attempt with two classic mistakes in it; the checker names them.
# Fix the two lines and run it again. (Tolerance: 1 %.)

# %%
from armbook.exercises.ch07_singularities import check_exercise_4

set_q(model, data, joints, near_straight_q(0.005))
J_pos, _ = site_jacobian(model, data, "tip", joints)
lam = 0.02
my_sigma_min = np.linalg.svd(J_pos, compute_uv=False).min()
my_dq_pinv = np.linalg.norm(np.linalg.pinv(J_pos) @ dx)
my_dq_dls = np.linalg.norm(J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam * np.eye(3), dx))
print(check_exercise_4(my_sigma_min, my_dq_pinv, my_dq_dls))

# %% [markdown]
# The chapter's exercise is worded for the **2-link** arm, but the numbers in its answer (σ ≈ 0.0013,
# 7.89 rad) are those of the 3-link arm at ε = 0.01. The 2-link arm (`planar_2link.xml`, links 0.3
# and 0.25 m) gives similar but different figures; its singularity depends on the elbow alone:

# %%
arm2, data2 = load("planar_2link")
for q in ([0.01, -0.01], [0.01, 0.0]):
    J2, _ = planar_jacobian(arm2, data2, q)
    print(f"2-link at q = {q}: sigma_min = {singular_values(J2)[-1]:.5f} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J2, dx_xz)):.3f} rad, DLS = {np.linalg.norm(dls_step(J2, dx_xz, 0.02)):.4f} rad")

# %% [markdown]
# ## Check yourself
#
# 1. Why is the third singular value of the planar arm's 3x3 position Jacobian always 0, and why
#    does that not mean the arm is always singular?
# 2. At σ = λ/10, is the DLS step larger or smaller than at σ = λ? And at σ = 10λ?
# 3. What is the largest joint step DLS with λ = 0.05 m/rad can command for a 1 cm tool step?
# 4. At the exact singularity `np.linalg.pinv` returns no motion along the lost direction. Why is
#    that no comfort in practice?
# 5. Which joint combination does nothing at the wrist singularity of a spherical wrist?
# 6. Why is "in line" not $J_3 = 0$ for the 6-axis arm?
#
# <details><summary>Answers</summary>
#
# 1. All hinges turn about $Y$, so no joint can move the tip along $Y$: the $y$-row is zero by
#    construction. Singularity is about losing a direction *within* the plane, so σ_min is the
#    smallest singular value of the 2x3 $XZ$ Jacobian (σ_2 of the 3x3).
# 2. Smaller in both cases: $\sigma/(\sigma^2+\lambda^2)$ peaks at σ = λ. At λ/10 and at 10λ it is
#    $\frac{10}{101\lambda}$, about a fifth of the peak $\frac{1}{2\lambda}$.
# 3. $|\Delta x|/(2\lambda) = 0.01/0.1 = 0.1$ rad.
# 4. A real arm is never exactly singular; a hair away, σ is tiny but above the rcond cut-off and
#    the step is enormous. The cut-off also makes the command jump as σ crosses it.
# 5. $J_4$ and $J_6$ turning by equal and opposite angles (their axes coincide at $J_5 = 0$).
# 6. The wrist centre is offset $(-0.28, 0, 0.03)$ m from the elbow axis, so the forearm direction is
#    at atan2(−0.28, 0.03) ≈ −83.9° in the elbow's frame; it lines up with the upper arm at $J_3 ≈ 83.9°$.
#
# </details>
#
# ## Summary
#
# * A singularity is a pose where the Jacobian loses a direction: some singular value σ_i is 0.
#   Near it, producing that direction needs joint motion of order 1/σ_i.
# * The pseudo-inverse divides each component of the wanted step by its σ; it explodes near a
#   singularity and, by the SVD convention, returns nothing for a direction whose σ is below
#   rcond·σ_max. Nearly singular is the dangerous case.
# * For a planar arm, "σ_min" is the smallest singular value of the in-plane rows; the out-of-plane
#   row is zero by construction and its zero singular value means nothing.
# * Damped least squares, $\Delta q = J^\mathsf{T}(JJ^\mathsf{T} + \lambda^2 I)^{-1}\Delta x$, replaces 1/σ by
#   σ/(σ²+λ²): exact far from singularities, switched off close to them, and never larger than
#   $|\Delta x|/(2\lambda)$. The price is that it does not deliver the lost direction.
# * A 6-axis arm with a spherical wrist has boundary (arm outstretched), wrist ($J_5 = 0$) and
#   shoulder (wrist centre on the $J_1$ axis) singularities; all three are inside this arm's limits,
#   the folded boundary is not.
