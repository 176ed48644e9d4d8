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
# 1. say what a singular configuration (奇异位形) is, as a picture and as a singular value that is zero;
# 2. read a Jacobian's SVD as "each direction is multiplied by 1/σ" and predict when the pseudo-inverse blows up;
# 3. pick the right "smallest singular value" for a planar arm;
# 4. write the damped least squares (阻尼最小二乘, DLS) step yourself, bound its largest step and choose λ,
#    fixed or adapted to σ_min;
# 5. explain why *nearly* singular is more dangerous than *exactly* singular;
# 6. recognise the boundary, wrist and shoulder singularities of a 6-axis arm.
#
# Stretch your arm out towards something just out of reach: however you bend your elbow, you
# get no further; one direction of hand motion is gone. A **singularity** is such a pose for a
# robot. Close to it the tool can still move that way, but only with joint motion that grows
# without bound, and an IK step that asks for it anyway makes the joints spin.

# %%
import math

import armbook  # noqa: F401  (first: it picks MuJoCo's OpenGL backend before mujoco is imported)
import mujoco
import numpy as np

# Built on armbook.singularity (this chapter's concept module)
from armbook.jacobian import motion_plane, site_jacobian
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load
from armbook.singularity import (adaptive_damping, adaptive_dls_step, dls_gain_max, dls_step, lost_direction, pinv_step,
                                 sigma_min, singular_values, switched_step)
from armbook.studies.ch07_singularities import (ADAPTIVE_THRESHOLD, SWEEP_DX, SWEEP_EPS, SWEEP_LAMBDA,
                                                format_strategy_table, format_sweep_table, near_straight_q,
                                                planar_jacobian, planar_sweep, strategy_sweep)

model, data = load("planar_3link")
joints = scalar_joints(model)

# %% [markdown]
# ## A direction that is lost
#
# The 3-link planar arm (`models/planar_3link.xml`) has three 0.3 m links and three hinges
# about $Y$: its tip moves in the $XZ$ plane. Stand it straight up, $q = 0$, and look at the
# position Jacobian $J_{pos} = \partial p / \partial q$ (m/rad):

# %%
set_q(model, data, joints, [0.0, 0.0, 0.0])
J_pos, _ = site_jacobian(model, data, "tip", joints)
print("J_pos at q = 0 (rows x, y, z; m/rad):")
print(np.round(J_pos, 4))

# %% [markdown]
# Every joint swings the tip sideways along $X$; none can push it further up along $Z$. The
# $z$-row is zero *in this pose* (the $y$-row is zero in every pose: all hinges turn about $Y$).
# Bend the arm slightly, $q = (\varepsilon, -\varepsilon, \varepsilon/2)$ with
# $\varepsilon = 0.01$ rad: the $z$-row comes back, tiny, and 1 cm along $Z$ needs a large joint step:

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
# Joint motion along the unit vector $v_i$ moves the tool along $u_i$ at the rate $\sigma_i$
# (m/rad). The pseudo-inverse (伪逆) runs it backwards,
#
# $$\Delta q = J^{+} \Delta x = \sum_i \frac{u_i \cdot \Delta x}{\sigma_i}\, v_i ,$$
#
# so each component of the wanted step is **divided by its σ**. At ε = 0.01, in the $XZ$ plane:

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
# The weak direction $u_2$ is almost exactly $Z$, out along the arm; nearly all of the 1 cm
# lies along it and is divided by a σ of about a millimetre per radian.
#
# ## Which singular value is "σ_min"?
#
# MuJoCo hands us a 3x3 position Jacobian. Its third singular value is **zero in every pose**,
# not because the arm is singular but because its $y$-row is zero by construction:

# %%
for q in ([0.3, 0.4, -0.5], near_straight_q(0.01)):
    set_q(model, data, joints, q)
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    print(f"q = {np.round(q, 3)}: singular values of the 3x3 J_pos = {np.round(singular_values(J_pos), 6)}")

# %% [markdown]
# So σ_min is the smallest singular value of the **2x3 $XZ$ Jacobian** (σ_2 of the 3x3; the
# source chapter's code prints `sv[1]` for this reason). The plane is read from the joint axes,
# and `sigma_min` refuses a matrix with a zero row unless told the plane:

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
# Damped least squares does not insist on the exact step. It minimises the tracking error and
# the joint motion together,
#
# $$\Delta q = \arg\min_{\Delta q}\; \lVert J \Delta q - \Delta x \rVert^2 + \lambda^2 \lVert \Delta q \rVert^2
# \quad\Longrightarrow\quad \Delta q = J^\mathsf{T} (J J^\mathsf{T} + \lambda^2 I)^{-1} \Delta x ,$$
#
# with the damping λ in the units of σ (m/rad). For λ > 0 the step exists everywhere, also at
# a singularity. In the SVD picture DLS replaces each $1/\sigma_i$ by
#
# $$\frac{\sigma_i}{\sigma_i^2 + \lambda^2} \;\approx\; \begin{cases} 1/\sigma_i & \sigma_i \gg \lambda \text{ (like pinv)}\\ \sigma_i/\lambda^2 \to 0 & \sigma_i \ll \lambda \text{ (switched off)}\end{cases}$$
#
# ## Write it yourself: the pinv step and the DLS step
#
# Below, the pinv step is written from the SVD (divide each $u_i \cdot \Delta x$ by $\sigma_i$)
# and the DLS step as the formula, with a linear solve. `compare_steps` runs them next to the
# library's `pinv_step` and `dls_step` on 140 Jacobians, random ones with σ_min/σ_max down to
# $10^{-3}$ and the 3-link arm towards straight. Change `lam**2` to `lam` and run the cell
# again: the check shows where they differ. The sweep plot below uses these two functions.

# %%
from armbook.exercises.ch07_singularities import compare_steps


def my_pinv_step(J, dx):
    """dq = J+ dx = sum_i (u_i . dx / sigma_i) v_i (rad)."""
    U, sigma, Vt = np.linalg.svd(J, full_matrices=False)
    dq_pinv = Vt.T @ ((U.T @ dx) / sigma)
    return dq_pinv


def my_dls_step(J, dx, lam):
    """dq = J^T (J J^T + lam^2 I)^-1 dx (rad)."""
    JJt_damped = J @ J.T + lam**2 * np.eye(J.shape[0])
    dq_dls = J.T @ np.linalg.solve(JJt_damped, dx)
    return dq_dls


print(compare_steps(my_pinv_step, my_dls_step))

# %% [markdown]
# (This `my_pinv_step` divides by σ = 0 at an exact singularity; `np.linalg.pinv` drops such
# directions, see the deep dive on `rcond`.)
#
# ## The sweep: pinv explodes, DLS stays calm
#
# The source chapter's experiment: towards straight, ask each time for
# $\Delta x = (0, 0, 0.01)$ m, a centimetre further out, with λ = 0.02:

# %%
rows = planar_sweep(model, data, SWEEP_EPS, dx=SWEEP_DX, lam=SWEEP_LAMBDA)
print(format_sweep_table(rows))

# %% [markdown]
# At ε = 0.01 the pinv step is 452°, more than a full turn. DLS is calm, but not free: it
# delivers only part of the centimetre.

# %%
for r in rows:
    set_q(model, data, joints, near_straight_q(r.eps))
    J_pos, _ = site_jacobian(model, data, "tip", joints)
    reached = (J_pos @ dls_step(J_pos, dx, SWEEP_LAMBDA))[2]
    print(f"eps = {r.eps:<6}: DLS moves the tip {1000 * reached:6.3f} mm of the 10 mm asked for "
          f"({100 * reached / dx[2]:5.1f} %)")

# %% [markdown]
# That is the trade: along a direction the arm can barely produce, DLS mostly declines to move
# and leaves the residual for the next iteration. Far from the singularity it behaves like pinv.
#
# ## Exercise 7.1: the pinv step at ε = 0.005
#
# This is exercise 4 of the source chapter: how large does the pinv step get near straight?
# At **ε = 0.005 rad**, for $\Delta x = (0, 0, 0.01)$ m, compute (1) σ_min in m/rad, (2)
# $\lVert \Delta q \rVert$ with pinv and (3) with DLS, λ = 0.02 (rad, 1 % tolerance). The cell
# holds a first attempt with two classic mistakes; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Which of the three singular values of the 3x3 `J_pos` is zero in every pose? And look at the
# damping term: the formula adds λ², not λ.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# my_sigma_min = sigma_min(J_pos, "xz")          # = np.linalg.svd(J_pos, compute_uv=False)[1]
# my_dq_pinv = np.linalg.norm(np.linalg.pinv(J_pos) @ dx)
# my_dq_dls = np.linalg.norm(J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam**2 * np.eye(3), dx))
# ```
#
# Half the ε of the table's 0.01 row halves σ_min and doubles the pinv step.
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_1

set_q(model, data, joints, near_straight_q(0.005))
J_pos, _ = site_jacobian(model, data, "tip", joints)
lam = 0.02
my_sigma_min = np.linalg.svd(J_pos, compute_uv=False).min()
my_dq_pinv = np.linalg.norm(np.linalg.pinv(J_pos) @ dx)
my_dq_dls = np.linalg.norm(J_pos.T @ np.linalg.solve(J_pos @ J_pos.T + lam * np.eye(3), dx))
print(check_exercise_7_1(my_sigma_min, my_dq_pinv, my_dq_dls))

# %% [markdown]
# ## The two gain curves
#
# For a step of size $|\Delta x|$ along one singular direction, the two methods give
#
# $$\lVert \Delta q \rVert_{pinv} = \frac{|\Delta x|}{\sigma}, \qquad
# \lVert \Delta q \rVert_{DLS} = \frac{\sigma\,|\Delta x|}{\sigma^2 + \lambda^2} .$$
#
# Since $\frac{d}{d\sigma} \frac{\sigma}{\sigma^2+\lambda^2} = \frac{\lambda^2-\sigma^2}{(\sigma^2+\lambda^2)^2}$,
# the DLS curve peaks at $\sigma = \lambda$ with $|\Delta x| / (2\lambda)$: **a DLS step is never larger.**

# %%
sigma_star, dq_max = dls_gain_max(SWEEP_LAMBDA, np.linalg.norm(dx))
print(f"lambda = {SWEEP_LAMBDA}: the DLS step peaks at sigma = {sigma_star} m/rad with |dq| = {dq_max:.3f} rad "
      f"({math.degrees(dq_max):.1f} deg)")
print(f"largest DLS step in the table: {max(r.dq_dls for r in rows):.4f} rad")

# %% [markdown]
# Over 200 values of ε, measured with **your** `my_pinv_step` and `my_dls_step` (thick) and
# from the formulas (dashed):

# %%
from armbook.demos.singularity import SweepCurves

curves = SweepCurves(model, data, np.geomspace(1e-4, 1.0, 200), dx=SWEEP_DX, lam=SWEEP_LAMBDA,
                     pinv=my_pinv_step, dls=my_dls_step)
print(f"{len(curves.sigma)} poses, sigma_min from {curves.sigma.min():.2e} to {curves.sigma.max():.3f} m/rad; "
      f"largest DLS step {curves.dls.max():.4f} rad")
curves.view

# %% [markdown]
# The pinv step is a line of slope −1; the DLS step rises with slope +1 while σ < λ, peaks at
# the star (σ = λ) and joins the pinv line once σ ≫ λ.
#
# ## Exercise 7.2: a damping that caps the step
#
# A controller sends tool steps of 5 mm, and no joint step may ever exceed 2°, however close to
# singular the arm comes. What is the **smallest** λ (m/rad) that guarantees it? Change the
# placeholder and run the cell again.
#
# <details><summary>Hint</summary>
#
# The largest DLS step over all σ is $|\Delta x|/(2\lambda)$, in radians. Set it equal to the cap.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $\lambda = |\Delta x| / (2\,\Delta q_{max}) = 0.005 / (2 \cdot 0.0349) \approx 0.0716$ m/rad:
#
# ```python
# my_lam = 0.005 / (2 * math.radians(2.0))
# ```
#
# A larger λ also keeps the cap, but damps more than needed; the source chapter's usual range
# is 0.01 to 0.1.
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_2

my_lam = 0.005 / (2 * 2.0)
print(check_exercise_7_2(my_lam))

# %% [markdown]
# ## Live demo: move ε and λ
#
# Drag ε towards $10^{-4}$ and watch the two dots run apart. The view shows the requested 1 cm
# step (black arrow, ten times longer) and the pose one full step would command: red pinv,
# blue DLS. A larger λ is calmer but refuses motion further from the singularity.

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
# ## Switching to DLS, and damping that adapts to σ_min
#
# A fixed λ costs accuracy also far from any singularity, where pinv would be exact. Two
# remedies use σ_min:
#
# * **switch** (`switched_step`): pinv while σ_min ≥ σ₀, DLS below. The step jumps at σ₀.
# * **adapt** (`adaptive_damping`): no damping above σ₀, and below it a damping that grows
#   smoothly as σ_min falls (the σ_min form of Nakamura and Hanafusa's rule, 1986, as in
#   Chiaverini, Siciliano and Egeland, 1994):
#
# $$\lambda^2 = \begin{cases}\lambda_{max}^2 \left(1 - (\sigma_{min}/\sigma_0)^2\right) & \sigma_{min} < \sigma_0\\ 0 & \text{otherwise.}\end{cases}$$
#
# With σ₀ = 0.04 and λ_max = 0.02 m/rad on the sweep (plus ε = 1 and 0.5), the step size and
# the linear task error $\lVert J\Delta q - \Delta x \rVert$:

# %%
print("the rule's lambda at sigma_min = 0, 0.02, 0.04 m/rad:",
      ", ".join(f"{adaptive_damping(s, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA):.4f}" for s in (0.0, 0.02, 0.04)), "m/rad")
strategies = strategy_sweep(model, data, lam=SWEEP_LAMBDA, threshold=ADAPTIVE_THRESHOLD, lam_max=SWEEP_LAMBDA)
print(format_strategy_table(strategies))
print(f"pinv's task error is at most {max(r.error['pinv'] for r in strategies):.1e} m in every row")
steppers = {"pinv": lambda J: pinv_step(J, dx_xz), "fixed DLS": lambda J: dls_step(J, dx_xz, SWEEP_LAMBDA),
            "switch": lambda J: switched_step(J, dx_xz, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA),
            "adaptive": lambda J: adaptive_dls_step(J, dx_xz, ADAPTIVE_THRESHOLD, SWEEP_LAMBDA)}
print(f"over the {len(curves.J)} poses of the sweep plot (neighbours 5 % apart in eps):")
for name, step in steppers.items():
    norms = np.array([np.linalg.norm(step(J)) for J in curves.J])
    print(f"  {name:>9}: largest |dq| {norms.max():7.3f} rad; largest change between neighbouring poses "
          f"{100 * np.max(np.abs(np.diff(norms)) / norms[1:]):3.0f} %")

# %% [markdown]
# Above σ₀ (ε = 1 and 0.5) the adaptive step *is* the pinv step, while the fixed λ gives up
# 0.243 and 0.904 mm; for ε ≤ 0.01 both damped steps are the same. The hard switch jumps by
# 16 % between neighbouring poses (the smooth ones by 5 %); the adaptive step's largest size,
# 0.288 rad, stays near fixed DLS's 0.249 rad. Adapting costs one SVD per step.
#
# ## Exercise 7.3: the adaptive λ at ε = 0.2
#
# At ε = 0.2 rad, with σ₀ = 0.04 and λ_max = 0.02 m/rad: what λ does the rule give, and how
# large ($\lVert \Delta q \rVert$, rad) is the adaptive step for $\Delta x = (0, 0, 0.01)$ m?
# Change the first attempt and run the cell again.
#
# <details><summary>Hint</summary>
#
# σ_min is the in-plane one (`planar_jacobian`). The rule gives λ², not λ. Then take the DLS step
# with that λ.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# J, _ = planar_jacobian(model, data, near_straight_q(0.2))
# s = singular_values(J)[-1]                                # 0.0253 m/rad, below sigma_0
# my_lam = 0.02 * math.sqrt(1 - (s / 0.04) ** 2)            # = adaptive_damping(s, 0.04, 0.02)
# my_dq = np.linalg.norm(dls_step(J, dx_xz, my_lam))
# ```
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_3

J, _ = planar_jacobian(model, data, near_straight_q(0.2))
s = singular_values(J)[-1]
my_lam = 0.02**2 * (1 - (s / 0.04) ** 2)
my_dq = np.linalg.norm(dls_step(J, dx_xz, 0.02))
print(check_exercise_7_3(my_lam, my_dq))

# %% [markdown]
# ## Exactly singular is quieter than nearly singular
#
# At ε = 0, σ_2 is exactly zero and `np.linalg.pinv` returns **no** motion along the lost
# direction: it treats every $\sigma_i \le \text{rcond} \cdot \sigma_{max}$ as zero. A hair away,
# σ_2 is above that cut-off, and the step is astronomically large:

# %%
for e in (0.0, 1e-12, 1e-9, 1e-6):
    J, _ = planar_jacobian(model, data, near_straight_q(e))
    print(f"eps = {e:<6g}: sigma_2 = {singular_values(J)[-1]:.2e} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J, dx_xz)):.3g} rad, DLS = {np.linalg.norm(dls_step(J, dx_xz, SWEEP_LAMBDA)):.2g} rad")

# %% [markdown]
# Nearly singular, pinv commands close to $10^{11}$ rad for a centimetre. A real arm is never
# *exactly* singular, noise keeps it "nearly": the dangerous case.
#
# ## Three singularities of the 6-axis arm
#
# The 6-axis arm (`models/arm6.xml`) has the three classic singularities of an arm with a
# spherical wrist; a zero singular value of its 6x6 $[J_{pos}; J_{rot}]$ is a lost **twist**.
#
# * **Boundary (边界奇异):** upper arm and forearm in line. *Not* $J_3 = 0$: the wrist centre
#   sits at $(-0.28, 0, 0.03)$ m from the elbow axis, so they line up at $J_3 = \operatorname{atan2}(0.28, 0.03)$.
# * **Wrist (腕部奇异):** $J_5 = 0$: the $J_4$ and $J_6$ axes coincide.
# * **Shoulder (肩部奇异):** the wrist centre on the $J_1$ axis, which then spins it in place.
#
# The poses come from the arm's geometry (see the deep dive). The six singular values at each,
# and σ_min as one joint moves away:

# %%
from armbook.studies.ch07_singularities import arm6_sigma, arm6_singular_poses

arm, arm_data = load("arm6")
arm_joints = path_joints(arm, "end_effector")  # j1..j6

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
# σ_6 is zero to rounding and grows roughly in proportion to the distance from the pose; the
# other five change gently. A singularity costs one direction.
#
# ## Live demos: drive the arm through each singularity
#
# The slider turns one joint through the singular pose. The plot shows the six singular
# values, σ_6 in red; the view draws the lost twist at the TCP (red: linear part, blue: axis of
# the angular part). The readout prints it, $u_{min}$, and $v_{min}$, the joint motion that does nothing.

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
# ## Exercise 7.4: name the singularity
#
# The first cell below lists five arm6 poses: for each, is it a `"boundary"`, `"wrist"` or
# `"shoulder"` singularity, or `"none"`? Compute what you need there; the second cell holds a
# first attempt that judges by the joint values alone. Change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# `arm6_sigma(arm, arm_data, q)[-1]` tells singular from not. Then: is $J_5 = 0$? Is the forearm
# in line with the upper arm ($J_3 \approx 83.9°$, not 0)? Is the wrist centre (body `link4`,
# `arm_data.xpos`) on the $J_1$ axis, the vertical line through the base?
#
# </details>
#
# <details><summary>Solution</summary>
#
# `["none", "shoulder", "wrist", "boundary", "none"]`. Pose 1 has $J_3 = 0$, which for this arm is
# not outstretched; pose 2 has its wrist centre on the $J_1$ axis (whatever $J_1$ is); pose 5 has
# $J_4 = J_6 = 0$, which is not the wrist singularity ($J_5 = 0$ is).
#
# </details>

# %%
from armbook.exercises.ch07_singularities import check_exercise_7_4, exercise_7_4_poses

for k, (q, _) in enumerate(exercise_7_4_poses(), 1):
    print(f"pose {k}: q = {np.round(np.degrees(q), 2) + 0.0} deg")

# %%
my_kinds = ["boundary", "none", "wrist", "boundary", "wrist"]
print(check_exercise_7_4(my_kinds))

# %% [markdown]
# ## When things go wrong
#
# | Symptom | Likely cause | What to do |
# |---|---|---|
# | Joints are told to turn by whole turns | plain pseudo-inverse near a singularity | DLS (λ ≈ 0.02 m/rad here) |
# | A σ_min check warns in every pose of a planar arm | the 3x3 $J_{pos}$ has a zero row | `sigma_min(J, plane="xz")` |
# | DLS stops short of the target | the target is at the workspace boundary | check reachability first |
# | DLS is a little off far from singularities | a fixed λ damps every direction | `adaptive_damping` |
# | `det(J Jᵀ) ≈ 0` is hard to threshold | it is the product of all $\sigma_i^2$ and has units | test σ_min or σ_min/σ_max |
#
# ## Check yourself
#
# 1. Why is the third singular value of the planar arm's 3x3 position Jacobian always 0, and why
#    does that not mean the arm is always singular?
# 2. At σ = λ/10, is the DLS step larger or smaller than at σ = λ? And at σ = 10λ?
# 3. What is the largest joint step DLS with λ = 0.05 m/rad can command for a 1 cm tool step?
# 4. At the exact singularity `np.linalg.pinv` returns no motion along the lost direction. Why is
#    that no comfort in practice?
# 5. What does adaptive damping do at σ_min ≥ σ₀, and why is that better than a fixed λ there?
# 6. Which joint combination does nothing at the wrist singularity of a spherical wrist?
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
# 5. It uses λ = 0, the exact pinv step: no task error where the arm is well conditioned, and
#    damping only inside the singular region.
# 6. $J_4$ and $J_6$ turning by equal and opposite angles (their axes coincide at $J_5 = 0$).
#
# </details>
#
# ## Summary
#
# * At a singularity some σ_i is 0; near it, that direction needs joint motion of order 1/σ_i.
# * The pseudo-inverse divides each component by its σ and explodes nearly singular, the dangerous case.
# * For a planar arm, σ_min is the smallest singular value of the in-plane rows.
# * DLS, $\Delta q = J^\mathsf{T}(JJ^\mathsf{T} + \lambda^2 I)^{-1}\Delta x$, replaces 1/σ by σ/(σ²+λ²):
#   exact far from singularities, switched off close to them, never above $|\Delta x|/(2\lambda)$.
# * Damping adapted to σ_min is exact outside σ_min < σ₀ and grows smoothly inside; a hard switch jumps.
# * A spherical-wrist arm has boundary (outstretched), wrist ($J_5 = 0$) and shoulder (wrist
#   centre on the $J_1$ axis) singularities.

# %% [markdown]
# ## Deep dive: the sweep's numbers, checked
#
# *The source chapter's figures against this book's, and the measured steps against the gain
# formulas; the rest of the book does not depend on it.*
#
# The source chapter's table rounds the sweep further (2.63, 26.3, 78.9 rad for pinv; 0.205,
# 0.226, 0.092, 0.032, 0.010, 0.003 rad for DLS): the values agree. In turns, and per joint:

# %%
for r in rows:
    if r.eps in (0.01, 0.001):
        set_q(model, data, joints, near_straight_q(r.eps))
        J_pos, _ = site_jacobian(model, data, "tip", joints)
        largest = np.abs(pinv_step(J_pos, dx)).max()
        print(f"eps = {r.eps}: |dq| pinv = {r.dq_pinv:.3f} rad = {r.dq_pinv_deg:.0f} deg = {r.pinv_turns:.2f} turns; "
              f"the largest single joint moves {largest:.3f} rad ({math.degrees(largest):.0f} deg)")

# %% [markdown]
# At ε = 0.01 the pinv step is 1.26 turns as a vector norm (the source chapter says "one and a
# half turns", which overstates it), and at ε = 0.001 it is 12.55 turns (it says "≈ 12").
#
# Its exercise is worded for the **2-link** arm, but its answers (σ ≈ 0.0013, 7.89 rad) are
# those of the 3-link arm at ε = 0.01. The 2-link arm (`planar_2link.xml`, links 0.3 and
# 0.25 m) gives similar but different figures:

# %%
arm2, data2 = load("planar_2link")
for q in ([0.01, -0.01], [0.01, 0.0]):
    J2, _ = planar_jacobian(arm2, data2, q)
    print(f"2-link at q = {q}: sigma_min = {singular_values(J2)[-1]:.5f} m/rad, |dq| pinv = "
          f"{np.linalg.norm(pinv_step(J2, dx_xz)):.3f} rad, DLS = {np.linalg.norm(dls_step(J2, dx_xz, 0.02)):.4f} rad")

# %% [markdown]
# The gain formulas hold for the component of Δx along the lost direction, $|u_{min} \cdot \Delta x|$;
# using the whole 1 cm is noticeably off where σ_min is largest, because part of Δx then lies
# along $u_1$. On the sweep plot's 200 poses:

# %%
from armbook.singularity import dls_gain, pinv_gain

rel = lambda measured, analytic: np.max(np.abs(measured - analytic) / measured)  # noqa: E731
print(f"worst relative difference, measured vs analytic with |u_min . dx|: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, curves.dx_lost)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, curves.dx_lost)):.1e}")
print(f"the same with the whole |dx| = 0.01 m: "
      f"pinv {rel(curves.pinv, pinv_gain(curves.sigma, 0.01)):.1e}, "
      f"DLS {rel(curves.dls, dls_gain(curves.sigma, SWEEP_LAMBDA, 0.01)):.1e}")

# %% [markdown]
# ## Deep dive: the rcond cut-off
#
# *What `rcond` in `np.linalg.pinv` does near a singularity, and why it is no substitute for
# damping; the rest of the book does not depend on it.*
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
# `rcond` does cap the pinv step, roughly at $|\Delta x| / (\text{rcond}\cdot\sigma_{max})$, but by
# switching a direction off abruptly: an arbitrarily small pose change across the cut-off flips the
# command from "large" to "nothing", a jerk of its own. DLS (dashed) needs no cut-off: its gain
# goes smoothly to zero and never exceeds $|\Delta x|/(2\lambda)$.
#
# ## Deep dive: arm6's singular poses from its geometry
#
# *How the three singular poses are computed, and what exactly is lost at each; the rest of the
# book does not depend on it.*
#
# The angle of each link, measured from $+Z$ towards $+X$ as a hinge about $+Y$ turns it, is
# read from the model:

# %%
from armbook.singularity import shift_reference, twist_jacobian
from armbook.studies.ch07_singularities import arm_plane_geometry

geometry = arm_plane_geometry(arm)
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
# boundary singularity lies outside the elbow's range. The shoulder pose solves
# $L_u \sin(J_2 + \alpha_u) + L_f \sin(J_2 + J_3 + \alpha_f) = 0$ for $J_3$ at $J_2 = 0.6$ rad.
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

# %% [markdown]
# ## Deep dive: is `compute_uv=False` "several times faster"?
#
# *A timing check of a claim in the source chapter; the rest of the book does not depend on it.*
#
# Only σ is needed to test for a singularity, and `np.linalg.svd(J, compute_uv=False)` skips
# $U$ and $V$. The source chapter says this makes it several times faster. The cell below times
# both on this chapter's sizes; timings vary from run to run, so its output is not compared by
# the tests, and `benchmarks/singularity_sweep.py` makes the same measurement more carefully.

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
# call, which both variants pay. It is a sound habit, and "several times" overstates it at
# these sizes. The SVD of a 6x6 matrix takes microseconds, less than one Jacobian-plus-DLS step
# of the arm (the benchmark prints both).
