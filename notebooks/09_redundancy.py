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
# # 9 · Redundancy and the null space
#
# **Learning goals.** After this chapter you can
#
# 1. count how many joints a task leaves to spare ($n - \operatorname{rank} J$) and name what they can be used for;
# 2. build the null-space projector $N = I - J^+J$ yourself and check its properties with tests that can fail;
# 3. add a secondary objective (keep the joints away from their limits) to an IK step in two ways, and
#    explain why adding it naively stops the tool short of the target, and by how much;
# 4. check the source chapter's "the tip stalls about 6.5 cm from the target" on our own arm;
# 5. move an arm through its null space with the tool held still (self-motion), and keep the tool from drifting.
#
# An arm is **redundant** (冗余) for a task when it has more degrees of freedom than the task
# constrains: a tool *position* fixes three numbers, and arm6 has six joints; the planar 3-link arm's
# tip in its plane fixes two with three joints. The same target then has infinitely many solutions,
# and we can pick one that also does something else well, such as staying away from the joint limits.

# %%
from collections import Counter

import numpy as np

# Built on armbook.redundancy, armbook.self_motion (this chapter's concept modules)
from armbook.fk import KinematicChain
from armbook.models import load
from armbook.redundancy import degree_of_redundancy, nullspace_projector
from armbook.self_motion import SelfMotion

arm, arm_data = load("arm6")
planar, planar_data = load("planar_3link")
arm_task = SelfMotion(arm, "end_effector")     # the tool position: 3 rows, 6 joints
planar_task = SelfMotion(planar, "tip", plane="xz")  # the tip in the XZ plane: 2 rows, 3 joints
rng = np.random.default_rng(0)
for label, task in [("arm6, tool position", arm_task), ("planar 3-link, tip in XZ", planar_task)]:
    Q = rng.uniform(task.lower, task.upper, size=(500, task.n))
    counts = Counter(degree_of_redundancy(task.jacobian(q)) for q in Q)
    print(f"{label:<25} n = {task.n} joints, J is {task.jacobian(Q[0]).shape}: "
          f"n - rank J over 500 random q = {dict(sorted(counts.items()))}")

# %% [markdown]
# Over 500 random configurations each, the count never changes: three spare joint directions for
# arm6, one for the planar arm. (At a singular configuration the rank drops and the count goes up;
# random samples practically never land exactly on one.)
#
# One of arm6's three is special: the tool centre point lies on the axis of J6, so turning J6 spins
# the gripper without moving that point. The J6 column of the position Jacobian is zero everywhere:

# %%
J6_column = np.array([arm_task.jacobian(q)[:, 5] for q in rng.uniform(arm_task.lower, arm_task.upper, size=(200, 6))])
print(f"largest |entry| of the J6 column of J_pos over 200 random q: below 1e-12 m/rad: {np.abs(J6_column).max() < 1e-12}")

# %% [markdown]
# ## Exercise 9.1: Spare joints
#
# For each task, how many independent joint motions leave it unchanged, $n - \operatorname{rank} J$?
#
# * (a) arm6, the tool position (3 numbers), at $q = (40, -60, 100, 30, -70, 0)$°;
# * (b) arm6, the tool position and orientation (6 numbers), at the same $q$;
# * (c) the same 6-number task at $q = (40, -60, 100, 30, 0, 0)$°, that is with $j_5 = 0$;
# * (d) the planar 3-link arm, its tip in the XZ plane (2 numbers), stretched straight up at $q = 0$.
#
# Reason first, then confirm with `degree_of_redundancy(J)` (the Jacobians are in the solution).
# The cell holds a typical first attempt; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# $n - m$ (joints minus task numbers) is right only where $J$ has full rank $m$. Two of the four
# configurations are singular: at $j_5 = 0$ two wrist axes line up, and a stretched planar arm
# can move its tip only sideways.
#
# </details>
#
# <details><summary>Solution</summary>
#
# (a) 3, (b) 0, (c) 1 (the wrist singularity: J4 and J6 turn about the same line, so the 6 × 6 $J$
# has rank 5), (d) 2 (all three columns point along $x$: rank 1).
#
# ```python
# from armbook.arm import ArmState
# arm6_state = ArmState.load("arm6")
# counts = [degree_of_redundancy(arm_task.jacobian(np.radians([40, -60, 100, 30, -70, 0])))]
# for q_deg in ([40, -60, 100, 30, -70, 0], [40, -60, 100, 30, 0, 0]):
#     arm6_state.update(np.radians(q_deg))
#     counts.append(degree_of_redundancy(arm6_state.twist_jacobian()))
# counts.append(degree_of_redundancy(planar_task.jacobian(np.zeros(3))))
# ```
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import check_exercise_9_1

my_spare = [3, 0, 0, 1]  # joints minus task numbers, n - m, for (a) to (d)
print(check_exercise_9_1(my_spare))

# %% [markdown]
# ## The null space and its projector
#
# The joint motions that leave the task unchanged, $J\,\Delta q = 0$, form the **null space**
# (零空间) of $J$. The matrix
#
# $$N = I - J^+ J \qquad (n \times n)$$
#
# with $J^+$ the pseudo-inverse, takes any joint vector $z$ and keeps only its null-space part: $J^+J$
# is the projector onto the row space of $J$ (the joint motions that *do* move the tool), and $N$ is
# what is left. So, for every $z$,
#
# * $J N z = 0$: the projected motion does not move the tool (to first order);
# * $N N = N$: projecting twice changes nothing;
# * $N^\top = N$: the projection is orthogonal, $Nz$ is the null-space vector *closest* to $z$;
# * $\operatorname{rank} N = \operatorname{trace} N = n - \operatorname{rank} J$.
#
# The library's `nullspace_projector` averages its result with its transpose, so testing *its* symmetry
# proves nothing. The cell below builds $I - J^+J$ itself, nothing symmetrised, and next to it a look-alike
# with a common slip, $I - J^\top J$, and prints the largest entries of $JN$, $NN - N$ and $N - N^\top$:

# %%
for label, task in [("arm6", arm_task), ("planar 3-link", planar_task)]:
    q = rng.uniform(task.lower, task.upper)
    J = task.jacobian(q)
    N_raw = np.eye(task.n) - np.linalg.pinv(J) @ J  # I - J⁺J, computed here, not symmetrised
    look_alike = np.eye(task.n) - J.T @ J            # the slip: Jᵀ in place of J⁺
    for name, M in [("I - J⁺J", N_raw), ("I - JᵀJ", look_alike)]:
        print(f"{label:<14} {name}: max|J N| = {np.abs(J @ M).max():.0e}, max|N N - N| = {np.abs(M @ M - M).max():.0e}, "
              f"max|N - Nᵀ| = {np.abs(M - M.T).max():.0e}, trace = {np.trace(M):.3f}")

# %% [markdown]
# For $I - J^+J$ all three are round-off and the trace is the number of spare directions: it does not
# move the tool, it is a projection, and an orthogonal one (a real test here: $J^+J$ is symmetric only
# because $J^+$ is the right pseudo-inverse). The look-alike is exactly symmetric for any $J$, so symmetry
# alone shows nothing; it fails the other two tests by orders of magnitude.
#
# ## Exercise 9.2: A self-motion direction
#
# The planar 3-link arm stands at $q = (20, -50, 80)$°. Its tip task has one spare direction. Find the
# **unit** joint direction $\Delta q$ with $\Delta q_1 > 0$ that does not move the tip ($J\,\Delta q = 0$).
# The cell holds a first attempt; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Project any joint vector that has a null-space part, e.g. $z = (1, 0, 0)$, with $N$ at this $q$,
# then divide by the norm. `planar_task.jacobian` expects radians.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# q_ex = np.radians(EXERCISE_9_2["q_deg"])
# dq_self = nullspace_projector(planar_task.jacobian(q_ex)) @ np.array([1.0, 0.0, 0.0])
# dq_self /= np.linalg.norm(dq_self)          # about (0.547, -0.824, -0.148)
# ```
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import EXERCISE_9_2, check_exercise_9_2

q_ex = np.array(EXERCISE_9_2["q_deg"])  # (20, -50, 80) deg
dq_self = nullspace_projector(planar_task.jacobian(q_ex)) @ np.array([1.0, 0.0, 0.0])
dq_self /= np.linalg.norm(dq_self)
print(check_exercise_9_2(dq_self))

# %% [markdown]
# ## Two ways to add a secondary objective
#
# The source chapter's secondary objective pulls every joint towards the middle of its range:
#
# $$b = k\,(q_c - q), \qquad q_c = \tfrac12 (q_{min} + q_{max}), \qquad k = 0.05$$
#
# (`IK_CENTER_BIAS = 0.05` in the chapter's project; $b$ in rad). The IK iteration of chapter 8 takes the
# damped least-squares step $\Delta q_{DLS} = J^\top (J J^\top + \lambda^2 I)^{-1} e$ towards the target
# ($e$ = target − tool position, λ = 0.02 as the project's `IK_DAMPING`). The chapter shows the simple way to
# add the bias, and then warns that it is only a sketch:
#
# | | step | what the tool does, to first order |
# |---|---|---|
# | naive | $\Delta q = \Delta q_{DLS} + b$ | $J\Delta q = J\Delta q_{DLS} + J b$: the bias moves the tool too |
# | projected | $\Delta q = \Delta q_{DLS} + N b$ | $J\Delta q = J\Delta q_{DLS}$: the bias cannot move the tool |
#
# ## Write it yourself: N = I − J⁺J and the projected bias step
#
# Both pieces fit in a few lines of numpy: the projector from the pseudo-inverse, and the step as the
# DLS step plus the projected bias. The check runs your two functions next to the library's
# (`nullspace_projector`, `projected_bias_step`) on 60 random configurations of each arm, with a random
# error $e$ for each, and reports the largest difference or the first cases where they differ. Then
# break it on purpose: add the bias outside the projector (`dq_dls + b`) and run the cell again; the check
# says where the steps part and recognises the naive step.

# %%
from armbook.exercises.ch09_redundancy import compare_nullspace


def my_projector(J: np.ndarray) -> np.ndarray:
    # N = I - J⁺J (n x n, dimensionless)
    J_pinv = np.linalg.pinv(J)
    return np.eye(J.shape[1]) - J_pinv @ J


def my_step(J, e, q, lower, upper, k=0.05, lam=0.02) -> np.ndarray:
    # Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e + N k (q_c - q)   (rad)
    dq_dls = J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(J.shape[0]), e)
    q_centre = 0.5 * (lower + upper)
    b = k * (q_centre - q)
    return dq_dls + my_projector(J) @ b


print(compare_nullspace(my_projector, my_step))

# %% [markdown]
# In `solve_ik` both steps enter as `step=` hooks (`naive_bias`, `projected_bias`, which bind the joint
# limits, $k$ and λ); `solve_ik` multiplies whatever the hook returns by its step fraction α. At one
# configuration, how much each step moves the tool compared with the plain DLS step (the projected one
# is your `my_step`):

# %%
from armbook.redundancy import joint_centring_bias, naive_bias_step
from armbook.singularity import dls_step

lower, upper = arm_task.lower, arm_task.upper
q = np.radians([40.0, -60.0, 100.0, 30.0, -70.0, 0.0])
J, e = arm_task.jacobian(q), np.array([0.02, -0.01, 0.03])  # a 3.7 cm error to remove
b = joint_centring_bias(q, lower, upper)
for name, dq in [("naive", naive_bias_step(J, e, q, lower, upper)), ("projected", my_step(J, e, q, lower, upper))]:
    extra = J @ dq - J @ dls_step(J, e, 0.02)
    print(f"{name:<10} |J Δq - J Δq_DLS| = {np.linalg.norm(extra) * 1000:7.3f} mm per unit step "
          f"(|J b| = {np.linalg.norm(J @ b) * 1000:.3f} mm); joint step |Δq - Δq_DLS| = {np.degrees(np.linalg.norm(dq - dls_step(J, e, 0.02))):.2f} deg")

# %% [markdown]
# The naive step adds exactly $J b$ to the tool motion; the projected step adds nothing measurable,
# though it still changes the joints, by a little more than half as much as the naive one.
#
# ### Where the naive sum comes to rest
#
# With the naive step, the iteration stops moving when the two parts cancel, $\Delta q_{DLS}(e) = -b$.
# That needs $b$ to lie in the row space of $J$ (its null-space part is the motion the task does not
# resist, and it keeps going until it has died out), and then
#
# $$e^* = -(J J^\top + \lambda^2 I)\,(J^+)^\top b \;\approx\; -J b \qquad (\sigma \gg \lambda).$$
#
# The tool rests about $|J b| = k\,|J (q_c - q)|$ from the target: proportional to the gain, and
# **independent of α**, which scales both parts of the step alike. More iterations do not help: the
# error has stopped shrinking because the two parts balance.
#
# ## Exercise 9.3: Where the naive sum rests
#
# The naive iteration on arm6 ($k = 0.05$, λ = 0.02, α = 0.5) has come to rest at
# $q = (-30, -40, 120, -20, 50, 90)$°. How far from its target is the tool, in **cm**? The cell holds a
# first attempt; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# At rest $e^* \approx -J b$ with $b = k\,(q_c - q)$ in rad: the distance is a tool-space length, so $J$
# must turn the joint-space bias into metres. Does α appear in the balance?
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# rest_cm = 100 * np.linalg.norm(J_ex @ b_ex)  # about 2.48 cm; α does not enter
# ```
#
# The exact $e^*$ of the formula above (`naive_equilibrium_error`) is a little larger, because
# λ > 0; the checker accepts both.
#
# </details>

# %%
from armbook.exercises.ch09_redundancy import EXERCISE_9_3, check_exercise_9_3

q_rest_ex = np.radians(EXERCISE_9_3["q_deg"])
J_ex, b_ex = arm_task.jacobian(q_rest_ex), joint_centring_bias(q_rest_ex, lower, upper)
rest_cm = 100 * np.linalg.norm(b_ex)  # the size of the bias, in "cm"
print(check_exercise_9_3(rest_cm))

# %% [markdown]
# ## Measured on arm6: one target
#
# The settings for everything on arm6 below: position mode, start $q_0 = 0$, λ = 0.02, α = 0.5,
# $k$ = 0.05, tolerance 0.1 mm, at most 300 iterations, and `stall_iter = 300`, which switches
# the stall test off so that the naive iteration runs on to its resting point. `RecordingStep` wraps a
# hook and keeps every iterate, because `solve_ik` returns its *best* configuration, not its last.

# %%
from armbook.ik import IKSolver
from armbook.redundancy import RecordingStep, dls_only, limit_margin, naive_bias, naive_equilibrium_error, projected_bias

SETTINGS = dict(q0=np.zeros(6), lam=0.02, alpha=0.5, max_iter=300, stall_iter=300)
solver = IKSolver(arm, "end_effector")
chain = KinematicChain.from_model(arm, "end_effector")
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(200, np.random.default_rng(9))]  # FK of in-limit q: reachable
target = targets[0]
hooks = {"no bias": dls_only(0.02), "naive": naive_bias(lower, upper), "projected": projected_bias(lower, upper)}
runs, iterates = {}, {}
for name, hook in hooks.items():
    recorder = RecordingStep(hook)
    runs[name], iterates[name] = solver.solve(target, step=recorder, **SETTINGS), recorder.qs
    r = runs[name]
    print(f"{name:<10} {r.reason:<9} after {r.iterations:3d} iterations: returned q is {r.residual * 100:6.3f} cm from the target, "
          f"last iterate {r.history[-1] * 100:6.3f} cm; smallest limit margin {limit_margin(r.q, lower, upper):.3f}")
q_rest = iterates["naive"][-1]
predicted = np.linalg.norm(naive_equilibrium_error(arm_task.jacobian(q_rest), q_rest, lower, upper))
print(f"resting distance predicted from the last naive iterate, |e*| = {predicted * 100:.3f} cm")

# %%
from armbook.demos.redundancy import iteration_figure

iteration_figure(runs, {name: [limit_margin(q, lower, upper) for q in qs] for name, qs in iterates.items()},
                 equilibrium=predicted)

# %% [markdown]
# On the left, the plain DLS iteration and the projected one lie on top of each other: the null-space
# term does not disturb the task. The naive iteration first heads for the target too, then levels off
# where the prediction says, about 7 cm away for this target, and stays there. The right panel is the
# secondary objective, the smallest limit margin of each iterate (0 when a joint is at a limit, 0.5 when
# every joint is centred); the naive bias holds a better margin only by giving up the task.
#
# ## Measured on arm6: 200 targets
#
# The same settings for 200 seeded reachable targets (FK of random in-limit configurations; the first
# of them was the target above), all from $q_0 = 0$. "last" is the distance at the last iteration,
# where the naive iteration rests; "returned" is the distance of the configuration `solve_ik` returns,
# the best it met on the way.

# %%
from armbook.studies.ch09_redundancy import bias_study, summarise

CHAPTER_STALL = 0.065  # m: "the tip stalls about 6.5 cm from the target"
study = bias_study(arm, targets, **SETTINGS)
print(f"{'variant':<10} {'reached':>8} | {'last: median   p90    max':>27} | {'returned: median   p90    max':>30} | iterations")
for name, v in study.items():
    last, best = summarise(v.final), summarise(v.residual)
    print(f"{name:<10} {v.success_rate:8.1%} | {last[0] * 100:11.2f} {last[1] * 100:6.2f} {last[2] * 100:6.2f} cm | "
          f"{best[0] * 100:14.2f} {best[1] * 100:6.2f} {best[2] * 100:6.2f} cm | median {np.median(v.iterations):.0f}")
print("targets missed:", {name: np.flatnonzero(~v.success).tolist() if v.success_rate > 0.5 else "all" for name, v in study.items()})
naive_last = study["naive"].final
print(f"naive: {np.mean(naive_last >= CHAPTER_STALL):.1%} of the targets rest 6.5 cm or more from the target "
      f"(6.5 cm is the {np.mean(naive_last < CHAPTER_STALL):.0%} point of the distribution)")

# %%
from armbook.demos.redundancy import distance_distribution_figure

distance_distribution_figure({name: v.final for name, v in study.items()}, chapter_value=CHAPTER_STALL)

# %% [markdown]
# What this says about the chapter's claim, on *our* arm:
#
# * **The naive sum never reaches a target** (0 of 200). It rests a few centimetres away: a median of
#   about 3.5 cm and a 90th percentile under 6 cm, with the worst target near 8 cm. The chapter's 6.5 cm
#   is within that range but near its upper end: only 4 % of our targets rest farther than that.
# * **The projected sum reaches every target that the plain solver reaches**, in the same number of
#   iterations; the one target it misses is the one the plain solver misses too.
#
# The deep dives after the Summary measure how the resting distance depends on the gain and on how the
# update is written, how far the projected bias really moves the joints from their limits, the planar
# arm's single spare joint, and the source chapter's advice for "a different IK answer every time".
#
# ## Self-motion: moving the joints, not the tool
#
# **Self-motion** (自运动) is joint motion in the null space: the arm changes shape while the tool stays
# put. The obvious way to compute it is to integrate $\dot q = N(q)\,z$ in small steps,
#
# $$q_{k+1} = q_k + h\, d_k, \qquad d_k = \frac{N(q_k)\, d_{k-1}}{\|N(q_k)\, d_{k-1}\|},$$
#
# with $d_0$ from a chosen direction $z$ ($s = kh$ is the joint travel in rad). But $J d_k = 0$ holds only
# to first order:
#
# $$p(q + h d) = p(q) + h\,\underbrace{J d}_{=0} + \tfrac{h^2}{2}\, d^\top \nabla^2 p\; d + O(h^3),$$
#
# so each step moves the tip by about $\tfrac{h^2}{2}\kappa$, with $\kappa$ the curvature of $p(q)$ along
# $d$ (m/rad²), and the $s/h$ steps of a path add up to about $s\,h\,\kappa/2$, first order in $h$.
# The cure is one position-IK (Newton) step after every null-space step,
# $q \leftarrow q + J^+\,(p_{hold} - p(q))$, which leaves a remainder of the order of the square of the
# (already small) error. `SelfMotion.path` does both, with and without the correction:

# %%
from armbook.studies.ch09_redundancy import SELF_MOTION_DIRECTION

q_start = planar.key("folded").qpos.copy()  # the model's "folded" keyframe
p_hold = planar_task.tip(q_start)
print(f"planar 3-link from q = {q_start} rad, tip held at ({p_hold[0]:.3f}, {p_hold[1]:.3f}) m")
d = planar_task.projector(q_start) @ SELF_MOTION_DIRECTION
d /= np.linalg.norm(d)
for h in (0.2, 0.1, 0.05):
    print(f"  one step of h = {h:<4} rad along N z: tip moves {np.linalg.norm(planar_task.tip(q_start + h * d) - p_hold) * 1000:7.4f} mm")
for h in (0.1, 0.05, 0.02, 0.01):
    pure = planar_task.path(q_start, SELF_MOTION_DIRECTION, h=h, s_max=2 * np.pi, correct=False)
    fixed = planar_task.path(q_start, SELF_MOTION_DIRECTION, h=h, s_max=2 * np.pi, correct=True)
    print(f"  path with h = {h:<4} rad over s in [{pure.s[0]:5.2f}, {pure.s[-1]:4.2f}]: largest drift {pure.drift.max() * 1000:6.2f} mm "
          f"with N z steps alone, {fixed.drift.max():.0e} m with the correction")
print(f"  the corrected path with h = 0.01 ends at s = {fixed.s[0]:.2f} ({fixed.stops[0]}) and s = {fixed.s[-1]:.2f} ({fixed.stops[1]})")

# %% [markdown]
# One step: halving $h$ quarters the tip's motion (second order). A whole path: halving $h$ halves the drift
# (first order), from about 2 cm down to a few millimetres, while the corrected path stays at micrometres
# for the coarsest step and at nanometres or below for the small ones. The paths end where a joint reaches
# its limit: j2 one way and j3 the other. The same on arm6, whose null space for the tool position has
# three dimensions, following the direction that starts as J1 alone, for 3 rad each way:

# %%
q_arm = np.radians([10.0, -30.0, 40.0, 10.0, -50.0, 0.0])
for correct in (False, True):
    path = arm_task.path(q_arm, np.eye(6)[0], h=0.02, s_max=3.0, correct=correct)
    print(f"arm6, h = 0.02 rad, s in [{path.s[0]:.1f}, {path.s[-1]:.1f}] rad, correction {'on ' if correct else 'off'}: "
          f"largest drift {path.drift.max():.0e} m")

# %% [markdown]
# ## Live demo: self-motion of the planar arm
#
# Drag `s` to move the arm along its null space from the start (grey); the tip stays on the orange
# sphere (the star in the drawing). The path is integrated with **your** `my_projector`, so an edit there
# shows up here. j2 moves on a circle about the base, j3 on a circle about the tip. The right plot is the
# tip's drift, with the correction (green) and with $N z$ steps alone (red, also the red cross). The
# pre-rendered scrubber below the demo moves `s` over the whole path.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.redundancy import self_motion_explorer

explorer = self_motion_explorer(projector=my_projector)
s_slider = explorer.controls["s"]
explorer.offline("s", np.linspace(s_slider.min, s_slider.max, 25), title="Self-motion of the planar 3-link arm (tip held)")
explorer

# %% [markdown]
# ## Check yourself
#
# 1. A 7-axis arm is asked for a full tool pose (position and orientation). How many redundant degrees of
#    freedom does it have? And arm6 asked for a position and the tool's pointing direction (but not the roll
#    about it)?
# 2. Why does running the naive iteration for more iterations, or with a different α, not bring the tool
#    to the target?
# 3. $J N = 0$ exactly. Why does integrating $q \leftarrow q + hNz$ still move the tip, and why does one
#    position-IK step after each null-space step fix it?
# 4. At the configuration above, the projected step changed the joints by 2.68° against the naive 4.71°.
#    Which part of $b$ did the projection remove, and why exactly that part?
# 5. The J6 column of arm6's position Jacobian is zero everywhere. What does that say about J6 and the
#    null space of the position task?
#
# <details><summary>Answers</summary>
#
# 1. 7 − 6 = 1. A pointing direction is 2 numbers (a unit vector), so position + direction is 5: 6 − 5 = 1,
#    and that spare direction is the roll about the tool axis.
# 2. The iteration is not slow, it is in balance: it stops where the DLS step exactly cancels the bias,
#    $\Delta q_{DLS}(e^*) = -b$, i.e. with the tool about $|J b|$ from the target. α scales both terms, so it changes
#    how fast the balance is reached, not where it is.
# 3. $J$ is the first derivative only: a straight step of length $h$ along the null space leaves the curved set of
#    configurations that hold the tip, by about $\tfrac{h^2}{2}\kappa$ per step, and the steps add up. The Newton
#    step $J^+(p_{hold} - p)$ removes that error to first order, leaving only a remainder of the order of its square.
# 4. The row-space part $J^+J\,b$, the only part of $b$ that moves the tool ($J\,Nb = 0$, $J\,J^+Jb = Jb$). Because
#    the split is orthogonal, $|b|^2 = |Nb|^2 + |J^+Jb|^2$: what is left is the null-space part, closest to $b$.
# 5. J6 does not move the tool point at all (the point lies on J6's axis), so the unit vector along J6 is in the null
#    space at every configuration: one of arm6's three spare directions for a position task is always the tool roll.
#
# </details>
#
# ## Summary
#
# * A task done with $n$ joints leaves $n - \operatorname{rank} J$ redundant directions: 3 for arm6's tool
#   position, 1 for the planar 3-link arm's tip in its plane, more at a singular configuration. Among the
#   infinitely many solutions, a secondary objective picks one.
# * $N = I - J^+J$ projects onto the null space: $JN = 0$, $N^2 = N$, $N^\top = N$, rank $n - \operatorname{rank}J$.
#   Symmetry alone proves nothing ($I - J^\top J$ is symmetric too); $JN = 0$ and $NN = N$ are the tests that can fail.
# * Adding the centring bias $b = k(q_c - q)$ to the DLS step **naively** makes it fight the task: the tool rests
#   about $|Jb|$ from the target, independent of α. On arm6 with $k = 0.05$ that is a median of about 3.5 cm over
#   200 targets (worst about 8 cm), no target reached; the chapter's 6.5 cm lies near the top of our range.
# * The **projected** bias $N b$ leaves the task step untouched and reaches every target the plain solver reaches.
# * Self-motion by $q \leftarrow q + hNz$ drifts, by $O(h^2)$ per step and $O(h)$ over a path, because $J$ is only
#   the first derivative; one position-IK correction per step keeps the tool still to nanometres.
#
# ## Deep dive: the gain, α, and the chapter's 6.5 cm
#
# *How the naive resting distance depends on the gain, the step fraction and how the update is written;
# the rest of the book does not depend on it.*
#
# The resting distance is $k\,|J(q_c - q)|$, so doubling $k$ should double it and α should not change it.
# A small table on the first 100 targets:

# %%
print(f"{'naive variant':<42} {'last: median':>13} {'p90':>6} {'max':>6}")
rows = [(f"k = {k}, α = 0.5", dict(gain=k)) for k in (0.02, 0.05, 0.1, 0.2)]
rows += [(f"k = 0.05, α = {a}", dict(alpha=a)) for a in (0.2, 1.0)]
rows += [("k = 0.05, α = 0.5, bias outside α (q += αΔq + b)", dict(naive_alpha=0.5))]
for label, changes in rows:
    settings = {**SETTINGS, **changes}
    v = bias_study(arm, targets[:100], variants=("naive",), **settings)["naive"]
    med, p90, mx = summarise(v.final)
    print(f"{label:<42} {med * 100:10.2f} cm {p90 * 100:6.2f} {mx * 100:6.2f}")

# %% [markdown]
# Doubling $k$ doubles the resting distance; changing α leaves it where it is. The last row is
# suggestive: if the update is written $q \leftarrow q + \alpha\,\Delta q_{DLS} + b$, with the bias
# outside the step fraction, the balance is at $|Jb|/\alpha$, twice as far for α = 0.5 (the same as
# $k = 0.1$), and the *median* on our arm becomes 6.6 cm, the chapter's figure. The source does not say
# how its update was written, nor over which targets it measured, so this is a possible explanation, not a
# finding.
#
# ## Deep dive: how far from the limits?
#
# *Whether the projected bias actually moves the joints away from their limits in a normal solve, and
# two ways to get more of it; the rest of the book does not depend on it.*
#
# The measure is `limit_margin`: for each joint the distance to the nearer limit as a fraction of its
# range, then the smallest over the joints (0 at a limit, 0.5 when every joint is centred). For the 200
# answers above, and for the projected answers after `SelfMotion.settle`, which goes on applying
# $q \leftarrow q + N(q)\,b(q)$ for 100 more steps, each followed by a correction that holds the tool:

# %%
reached = study["projected"].success
settled_q = [arm_task.settle(r.q, steps=100) for r, ok in zip(study["projected"].results, reached) if ok]
margins = {name: v.margin for name, v in study.items()}
margins["projected, then settled"] = np.array([limit_margin(q, lower, upper) for q in settled_q])
print(f"{'variant':<24} {'median':>7} {'10 %':>6} {'min':>6}   (smallest limit margin of the answer)")
for name, m in margins.items():
    print(f"{name:<24} {np.median(m):7.3f} {np.percentile(m, 10):6.3f} {np.min(m):6.3f}")
answers = [r.q for r, ok in zip(study["projected"].results, reached) if ok]
drift = max(np.linalg.norm(arm_task.tip(q) - arm_task.tip(q_ik)) for q, q_ik in zip(settled_q, answers))
print(f"settling holds the tool: it moves by less than 1e-9 m from where the IK answer put it: {drift < 1e-9}")

# %%
from armbook.demos.redundancy import margin_figure

margin_figure(margins)

# %% [markdown]
# The projected bias keeps the task exact, but within a normal solve it barely moves the joints away
# from the limits: the median margin goes from 0.146 to 0.148. The reason is time. Each iteration removes
# only a fraction $\alpha k = 0.025$ of the null-space part of the offset from the centre (a time
# constant of 40 iterations), and the solve stops after about 15, when the *task* has converged. Settling
# helps, but on arm6 less than one might hope: the median margin rises to 0.163 and the 10th percentile
# from 0.048 to 0.064, and answers with a joint at a limit remain. The bias minimises the squared distance
# from the centres *summed* over the joints, not the worst joint's margin, and a joint that the task itself
# needs near its limit stays there. A larger gain is the other way to give the objective more effect per
# iteration; it leaves the task alone, so the success rate cannot suffer:

# %%
for k in (0.05, 0.2, 0.5):
    v = bias_study(arm, targets, variants=("projected",), **{**SETTINGS, "gain": k})["projected"]
    print(f"projected, k = {k:<4}: reached {v.success_rate:6.1%}, median {np.median(v.iterations):.0f} iterations, "
          f"margin median {np.median(v.margin):.3f}, 10 % {np.percentile(v.margin, 10):.3f}")

# %% [markdown]
# Even $k = 0.5$, ten times the chapter's gain, reaches the same targets in the same number of iterations,
# and improves the margins about as much as settling does in the median (0.162 against 0.163), a little less
# in the tail (0.059 against 0.064).
#
# ## Deep dive: the planar 3-link arm's one spare joint
#
# *The three variants on the planar arm, where one spare joint makes the effect easy to see; the rest of
# the book does not depend on it.*
#
# 40 seeded targets for the planar arm's tip, from the start $q_0 = (0.5, -1.0, 1.0)$ rad, the same λ, α,
# $k$ and iteration limits:

# %%
from armbook.demos.redundancy import planar_configurations_figure

planar_chain = KinematicChain.from_model(planar, "tip")
planar_targets = [planar_chain.fk(q)[:3, 3] for q in planar_chain.sample_q(40, np.random.default_rng(3))]
PLANAR_SETTINGS = {**SETTINGS, "q0": np.array([0.5, -1.0, 1.0])}
planar_study = bias_study(planar, planar_targets, site="tip", **PLANAR_SETTINGS)
p_lower, p_upper = planar_task.lower, planar_task.upper
for name, v in planar_study.items():
    last = summarise(v.final)
    print(f"{name:<10} reached {v.success_rate:6.1%}; last distance median {last[0] * 100:5.2f} cm, max {last[2] * 100:5.2f} cm; "
          f"margin median {np.median(v.margin):.3f}, min {np.min(v.margin):.3f}; missed: "
          f"{np.flatnonzero(~v.success).tolist() if v.success_rate > 0.5 else 'all'}")
settled_planar = [planar_task.settle(r.q, steps=100) for r in planar_study["projected"].results]
print(f"projected, then settled: margin median {np.median([limit_margin(q, p_lower, p_upper) for q in settled_planar]):.3f}, "
      f"min {np.min([limit_margin(q, p_lower, p_upper) for q in settled_planar]):.3f}")
show = [1, 2, 25]
print("naive resting distance for the targets drawn below:",
      ", ".join(f"target {i}: {planar_study['naive'].final[i] * 100:.1f} cm" for i in show))
planar_configurations_figure(
    planar_task, [planar_targets[i] for i in show],
    [{**{name: v.results[i].q for name, v in planar_study.items()}, "projected, then settled": settled_planar[i]} for i in show],
    q0=PLANAR_SETTINGS["q0"])

# %% [markdown]
# The grey shadow is the start. In the first two panels the plain and the projected answers are close (the
# projected one has moved a little along its one free direction), the naive one stops short of the star, and
# the settled one has swung the arm along its self-motion until the joints are as central as the task
# allows, with the tip still on the star. "As central" in the bias's own sense, the summed squared offset
# from the centres: in the first panel settling centres j1 and j3 and gives up a little of j2's margin, so
# the smallest margin drops from 0.12 to 0.10; in the second it nearly doubles. The third panel is target
# 25, below the base, the one the plain iteration misses: it swings j1 the other way round and ends with j1
# and j2 at their limits (dotted grey), while the projected bias keeps the joints off the limits and gets
# there. Over the 40 targets the projected bias raises the median margin from 0.128 to 0.162, and settling
# to 0.216: with one spare joint and narrow, lopsided ranges for j2 and j3, the effect is larger than on arm6.
#
# ## Deep dive: "a different answer every time"
#
# *The source chapter's advice for an IK that returns a different solution each time, tested on both arms;
# the rest of the book does not depend on it.*
#
# The advice: add a start bias (iterate from the current configuration) or a null-space bias. For a redundant
# task the two act on different things. The start picks the *family* of solutions the iteration falls into;
# within a family, the solutions are joined by self-motion, and a null-space bias that is allowed to settle
# picks one member: the one its objective prefers. Eight random starts for one target of each arm:

# %%
for label, model, task, p_target in [("planar 3-link", planar, planar_task, np.array([0.35, 0.0, 0.45])),
                                     ("arm6", arm, arm_task, np.array([-0.35, 0.15, 0.30]))]:
    ik = IKSolver(model, task.site)
    starts = np.random.default_rng(1).uniform(task.lower, task.upper, size=(8, task.n))
    answers = [r.q for r in (ik.solve(p_target, q0=q0) for q0 in starts) if r.success]
    settled_answers = [task.settle(q, steps=1000) for q in answers]  # 1,000 steps: settled to 1e-3 deg
    distinct = lambda qs: sorted({tuple(np.round(np.degrees(q), 0) + 0.0) for q in qs})  # noqa: E731  (+ 0.0: no -0)
    print(f"{label:<14} {len(answers)} of 8 starts reach the target: {len(distinct(answers))} different answers; "
          f"after settling with the centring bias: {len(distinct(settled_answers))}")
    for q in distinct(settled_answers):
        print(f"    settled: q = {np.array(q)} deg, smallest limit margin {limit_margin(np.radians(q), task.lower, task.upper):.2f}")

# %% [markdown]
# The planar arm's seven answers all collapse onto one configuration: its self-motion for this target is a
# single connected curve within the limits, and the centring objective has one best point on it. arm6's
# eight answers collapse onto four. Some of them differ by the base turned round (J1) or by the elbow, and
# self-motion cannot take the arm from one such family to another; others may be separate local optima of
# the objective. Settling removes most of the arbitrariness but not all: the start still decides which of
# the few answers you get, so for repeatable answers keep the warm start as well.
