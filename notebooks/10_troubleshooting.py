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
# # 10 · Troubleshooting gallery
#
# **Learning goals.** After this chapter you can
#
# 1. recognise the seven classic inverse-kinematics failures by their symptoms;
# 2. reproduce each of them on purpose, and measure it;
# 3. apply the fix and show with numbers that it works;
# 4. debug a failing IK call with a five-step checklist instead of by guessing.
#
# Every row of this gallery has the same shape: the **symptom** as you would meet it, made to
# happen live on the book's arms (the 6-axis `arm6` with its `end_effector` site, and the
# 3-link planar arm with its `tip`); the **cause**; and the **fix**, applied and measured. The
# broken versions use `naive_ik` from `armbook.troubleshooting`: the IK loop as it is usually
# first written, $q \leftarrow q + \alpha\,J^{+} e$ with no clipping, no step limit and no
# stall test. The fixes are what `armbook.ik.solve_ik` (chapter 8) already does.
#
# | Row | Symptom | Cause | Fix |
# |---|---|---|---|
# | [1](#Row-1:-no-convergence,-the-joints-jump) | no convergence, the joints jump | target outside the workspace | quick distance test first; an honest failure |
# | [2](#Row-2:-the-arm-twitches) | sudden "twitch", joints turn several times | near a singularity with a plain pseudo-inverse | damped least squares, λ = 0.02 |
# | [3](#Row-3:-joint-values-beyond-the-limits) | joint values beyond the limits | no clipping | clip after every step |
# | [4](#Row-4:-right-position,-wrong-orientation) | right position, wrong orientation | only the position Jacobian used | stack $J_{pos}$ and $J_{rot}$ (6 x 6) |
# | [5](#Row-5:-a-stale-or-all-zero-Jacobian) | a stale or all-zero Jacobian | kinematics not recomputed | `mj_forward`, or `mj_kinematics` + `mj_comPos` |
# | [6](#Row-6:-a-different-answer-from-every-start) | a different answer from every start | several solutions | warm start from the current configuration |
# | [7](#Row-7:-the-iteration-oscillates) | the iteration oscillates or diverges | step α too large | smaller α, or a joint-step limit |

# %%
import numpy as np

# Built on armbook.troubleshooting (this chapter's concept module)
from armbook.demos.troubleshooting import error_figure
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, orientation_error, solve_ik
from armbook.jacobian import site_jacobian
from armbook.joints import JointRangeError, check_q, set_q
from armbook.models import load, site_id
from armbook.troubleshooting import distinct_configurations, naive_ik
from armbook.workspace import quick_distance_test, reach_bound

import mujoco  # after armbook, which chooses the GL backend

arm, arm_data = load("arm6")
planar, planar_data = load("planar_3link")
chain = KinematicChain.from_model(arm, "end_effector")
deg = np.degrees

# %% [markdown]
# ## Row 1: no convergence, the joints jump
#
# ### Symptom
#
# Ask the 6-axis arm for a point 0.9 m in front of its shoulder and run the plain loop for 20
# iterations. The error never gets small, and the joints leap by tens to hundreds of degrees
# per step:

# %%
bound = reach_bound(arm, "end_effector")  # the shoulder (J2 axis) and the fixed lengths after it
p_shoulder, lengths = bound.p_world, bound.lengths
far_target = p_shoulder + np.array([-0.9, 0.0, 0.0])
run = naive_ik(arm, arm_data, far_target, site="end_effector", q0=np.zeros(6), step="pinv", iterations=20)
print("error per iteration (m):   ", " ".join(f"{e:.2f}" for e in run.error))
print("largest joint jump (deg):  ", " ".join(f"{s:.0f}" for s in deg(run.steps)))
print(f"smallest error met: {run.error.min():.3f} m; joints outside their limits at the end: {run.outside_limits()}")

# %%
error_figure({"plain pseudo-inverse loop, target out of reach":
              {name: deg(run.q[:, k]) for k, name in enumerate(run.joints)}},
             ylabel="joint angle [deg]", logy=False)

# %% [markdown]
# ### Cause
#
# The target is outside the workspace. No configuration reaches it, so every step aims at
# something impossible; the arm stretches towards it, which is a singular pose (row 2), and
# the pseudo-inverse flings the joints about.
#
# ### Fix
#
# Screen the target before solving. The quick distance test of chapter 4 needs a base point
# and the link lengths; `reach_bound` reads both from the model: the J2 axis (it stays put
# whatever J1 does) and the fixed distances from there along the chain to the tool. A target
# farther than their sum is certainly unreachable. The solver, given the target anyway, stops
# by itself and says why:

# %%
print("shoulder (J2 anchor):", p_shoulder, "m; link lengths from the model:", np.round(lengths, 4), "m")
print("quick test:", quick_distance_test(far_target, p_shoulder, lengths))
result = solve_ik(arm, None, far_target, q0=np.zeros(6))
print(f"solve_ik: success {result.success}, reason {result.reason!r} after {result.iterations} iterations")
print(result.message)
print("returned q inside the limits:", bool(np.all((result.q >= chain.lower) & (result.q <= chain.upper))))
verdict = quick_distance_test(far_target, p_shoulder, lengths)
print(f"best attempt {result.residual:.4f} m from the target; no configuration can come closer than "
      f"{verdict.distance - verdict.total_length:.4f} m")

# %% [markdown]
# The best attempt is the arm stretched towards the target, close to the smallest miss
# possible, and the message says why no better exists. Only the joints that move the tool in
# the arm's vertical plane took part in the jumping (J2, J3, J5 in the plot): the target lies in
# that plane.
#
# ## Row 2: the arm twitches
#
# ### Symptom
#
# The planar arm stands almost straight up, $q = (\varepsilon, -\varepsilon, \varepsilon/2)$ with
# ε = 0.001 rad, and is asked to pull its tip in by one centimetre, a perfectly reachable target.
# The plain pseudo-inverse loop:

# %%
from armbook.singularity import sigma_min
from armbook.studies.ch07_singularities import near_straight_q, planar_jacobian

q_straight = near_straight_q(0.001)
J_xz, plane = planar_jacobian(planar, planar_data, q_straight)
tip_now = planar_data.site_xpos[site_id(planar, "tip")].copy()
pull_in = tip_now - np.array([0.0, 0.0, 0.01])
print(f"σ_min of the {plane} Jacobian at the start: {sigma_min(J_xz):.5f} m/rad")
pinv_run = naive_ik(planar, planar_data, pull_in, site="tip", q0=q_straight, step="pinv", iterations=10)
print("step sizes |Δq| (rad): ", " ".join(f"{s:.3f}" for s in pinv_run.step_norms))
print(f"first step: {pinv_run.step_norms[0]:.1f} rad = {pinv_run.step_norms[0] / (2 * np.pi):.1f} turns")
print("error (m):             ", " ".join(f"{e:.3f}" for e in pinv_run.error))

# %% [markdown]
# ### Cause
#
# Near a singularity a direction of tool motion is almost lost: the Jacobian stretches it by a
# tiny singular value σ, and the pseudo-inverse divides by σ (chapter 7). One centimetre along
# that direction becomes a joint step of many turns, the tip is thrown across the workspace, and
# the loop has to recover from there.
#
# ### Fix
#
# Damped least squares, $\Delta q = J^\top (J J^\top + \lambda^2 I)^{-1} e$ with λ = 0.02 m/rad, never
# scales a direction by more than $1/(2\lambda)$. The same loop, only the step changed, and then the
# book's solver (DLS with λ = 0.02 by default):

# %%
dls_run = naive_ik(planar, planar_data, pull_in, site="tip", q0=q_straight, step="dls", lam=0.02, iterations=10)
print("step sizes |Δq| (rad): ", " ".join(f"{s:.3f}" for s in dls_run.step_norms))
print("error (m):             ", " ".join(f"{e:.1e}" for e in dls_run.error))
print(f"DLS: converged {dls_run.converged} after {dls_run.iterations} steps, largest step {dls_run.step_norms.max():.3f} rad")
print("solve_ik:", solve_ik(planar, None, pull_in, site="tip", q0=q_straight))

# %% [markdown]
# The first DLS steps are small, because DLS declines to move much along the nearly lost
# direction; as the arm bends, σ grows and the steps become ordinary ones.
#
# ## Row 3: joint values beyond the limits
#
# ### Symptom
#
# The planar arm's J2 may bend only to 67° (`range="-2.7 1.17"` in the model). A plain DLS
# loop towards the point (0.4, 0, 0) m converges nicely, and returns a J2 far beyond that:

# %%
target_low = np.array([0.4, 0.0, 0.0])
q_start = np.array([0.3, 0.3, 0.3])
free_run = naive_ik(planar, planar_data, target_low, site="tip", q0=q_start, step="dls", alpha=0.5, iterations=60)
print(f"converged {free_run.converged} after {free_run.iterations} steps: q = {deg(free_run.q[-1]).round(1)} deg")
print("limits (deg):", [f"[{lo:.0f}, {hi:.0f}]" for lo, hi in zip(deg(free_run.lower), deg(free_run.upper))])
planar_data.qpos[:3] = free_run.q[-1]
mujoco.mj_kinematics(planar, planar_data)  # MuJoCo computes the pose of any qpos, in range or not
print(f"MuJoCo puts the tip {np.linalg.norm(planar_data.site_xpos[site_id(planar, 'tip')] - target_low):.1e} m "
      "from the target, without a warning")
try:
    check_q(IKSolver(planar, "tip").joints, free_run.q[-1])
except JointRangeError as err:
    print("check_q:", err)

# %% [markdown]
# ### Cause
#
# Nothing in the loop knows about the limits, and MuJoCo does not complain either: kinematics
# (`mj_kinematics`, `mj_forward`) computes the pose of any `qpos` you give it, and the limits act
# only as constraint forces during simulation. Only a check against the ranges, such as
# `check_q`, notices. A real controller would refuse the command, or the arm would hit its end stop.
#
# ### Fix
#
# Clip after every step, $q \leftarrow \mathrm{clip}(q + \alpha\Delta q, q_{min}, q_{max})$, so that the
# iteration only ever visits allowed configurations and finds an answer among them. `naive_ik`
# with `clip=True` does just that; `solve_ik` clips too, and also hands the share of a joint
# held at its limit to the other joints:

# %%
clipped_run = naive_ik(planar, planar_data, target_low, site="tip", q0=q_start, step="dls", alpha=0.5,
                       iterations=60, clip=True)
print(f"clipped loop: converged {clipped_run.converged} after {clipped_run.iterations} steps, "
      f"q = {deg(clipped_run.q[-1]).round(1)} deg, outside limits: {clipped_run.outside_limits()}")
fixed = solve_ik(planar, None, target_low, site="tip", q0=q_start)
print(f"solve_ik: {fixed}; q = {deg(fixed.q).round(1)} deg")
check_q(IKSolver(planar, "tip").joints, fixed.q)
print("check_q accepts it: J2 rests on its limit and J3 bends further instead")

# %% [markdown]
# ## Row 4: right position, wrong orientation
#
# ### Symptom
#
# The target is a full pose: the TCP pose of $q_{goal} = (20, -35, 40, 10, -60, 15)°$, the example
# of chapter 8. Solving with the 3-row position Jacobian alone reaches the point, but the tool
# points somewhere else:

# %%
q_goal = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_goal = chain.fk(q_goal)
position_only = solve_ik(arm, None, T_goal[:3, 3], q0=np.zeros(6))
T_reached = chain.fk(position_only.q)
print(position_only)
print(f"orientation error: {deg(np.linalg.norm(orientation_error(T_goal[:3, :3], T_reached[:3, :3]))):.1f} deg")
print("tool axis wanted: ", (-T_goal[:3, 0]).round(3), " reached:", (-T_reached[:3, 0]).round(3))

# %% [markdown]
# ### Cause
#
# Three position equations cannot pin down six joints: for a point alone the arm has three
# joints to spare, and the loop stops at whichever of the infinitely many answers it meets
# first. Orientation was never part of the question.
#
# ### Fix
#
# Add the orientation error (the rotation still missing, $R_{target} R(q)^\top$ as an axis times an
# angle) to the error vector and the three rotational rows $J_{rot}$ (MuJoCo's `jacr`) to the
# Jacobian, giving the 6 x 6 Jacobian: `mode="pose"`.

# %%
J_pos, J_rot = site_jacobian(arm, arm_data, "end_effector", IKSolver(arm).joints)
print("position rows", J_pos.shape, "+ rotational rows", J_rot.shape, "=", np.vstack([J_pos, J_rot]).shape)
pose_result = solve_ik(arm, None, T_goal, q0=np.zeros(6), mode="pose")
T_pose = chain.fk(pose_result.q)
print(pose_result)
print(f"orientation error: {deg(np.linalg.norm(orientation_error(T_goal[:3, :3], T_pose[:3, :3]))):.3f} deg; "
      f"position error {np.linalg.norm(T_pose[:3, 3] - T_goal[:3, 3]) * 1000:.3f} mm")

# %% [markdown]
# ## Row 5: a stale or all-zero Jacobian
#
# ### Symptom
#
# Set new joint values and ask MuJoCo for the Jacobian straight away, with plain `mujoco` calls,
# first on an `MjData` that was computed once before (every `load` runs `mj_forward` at q = 0),
# then on a brand-new one:

# %%
q_new = np.radians([10.0, -20.0, 30.0, 40.0, -50.0, 60.0])


def jac_site(model, data):  # mj_jacSite as MuJoCo gives it: nothing recomputed
    return np.vstack(site_jacobian(model, data, "end_effector", recompute=False))


model, used = load("arm6")
J_at_zero = jac_site(model, used)
used.qpos[:6] = q_new
J_stale = jac_site(model, used)
reference = mujoco.MjData(model)
reference.qpos[:6] = q_new
mujoco.mj_forward(model, reference)
J_true = jac_site(model, reference)
brand_new = mujoco.MjData(model)
brand_new.qpos[:6] = q_new
print(f"used MjData:  differs from the true Jacobian by up to {np.abs(J_stale - J_true).max():.3f}, "
      f"from the q = 0 one by {np.abs(J_stale - J_at_zero).max():.1e}")
print(f"brand-new MjData: all zeros? {not jac_site(model, brand_new).any()}")

# %% [markdown]
# ### Cause
#
# `mj_jacSite` computes nothing from `qpos`. It combines what earlier stages stored in `data`: the
# site position (`mj_kinematics`) and each dof's motion axis with the subtree centres of mass
# (`mj_comPos`). On an `MjData` that went through the pipeline once, forgetting the update gives
# the Jacobian of the **old** configuration, silently; only a brand-new `MjData` gives the
# all-zero matrix that the source chapter's table describes (chapters 3 and 6 measured the same).
#
# ### Fix
#
# Recompute before reading: `mujoco.mj_forward(model, data)`, or the minimal pair of
# `mj_kinematics` and `mj_comPos`, which is what `site_jacobian` runs by default (`recompute=True`):

# %%
for label, d in (("used", used), ("brand-new", brand_new)):
    J = np.vstack(site_jacobian(model, d, "end_effector", IKSolver(model).joints))
    print(f"site_jacobian on the {label} MjData: differs from mj_forward's by {np.abs(J - J_true).max():.1e}")

# %% [markdown]
# ## Row 6: a different answer from every start
#
# ### Symptom
#
# The same target pose, $T_{goal}$ of row 4, solved in pose mode from eight random starts. Every
# answer that converges is correct (its forward kinematics reproduce the target), and yet they are
# not the same joint values:

# %%
solver = IKSolver(arm, "end_effector")
starts = chain.sample_q(8, np.random.default_rng(3))
answers = [solver.solve(T_goal, q0=q0, mode="pose", tol=1e-8, tol_rot=1e-8) for q0 in starts]
converged = [r.q for r in answers if r.success]
print(f"{len(converged)} of {len(starts)} starts converged; "
      f"largest FK error of those: {max(np.abs(chain.fk(q) - T_goal).max() for q in converged):.1e}")
for q in distinct_configurations(converged):
    print("  q =", deg(q).round(1), "deg")

# %% [markdown]
# ### Cause
#
# A 6-axis arm has up to eight solutions for one pose (shoulder front or back, elbow up or down,
# wrist flipped or not; chapter 8 finds them all in closed form), and for a position alone a
# whole family. The iteration goes downhill from wherever it starts and lands on whichever
# solution is in that direction.
#
# ### Fix
#
# Start from where the arm *is* (a warm start, what `solve_ik` does by default when you pass it
# the arm's `MjData`). Say the arm currently stands in the "back" configuration and the next
# target is the same pose 2 cm higher. A cold start from zeros swings the whole arm round; the
# warm start moves it a little, and picks the solution the closed form calls nearest:

# %%
from armbook.so3 import angle_difference
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution

analytic = SphericalWristIK(arm, "end_effector")
q_now = next(s.q for s in analytic.solve(T_goal).solutions if s.branch.startswith("back, elbow up"))
T_next = T_goal.copy()
T_next[2, 3] += 0.02
cold = solve_ik(arm, None, T_next, q0=np.zeros(6), mode="pose", tol=1e-8, tol_rot=1e-8)
set_q(arm, arm_data, solver.joints, q_now)  # the arm stands at q_now ...
warm = solve_ik(arm, arm_data, T_next, mode="pose", tol=1e-8, tol_rot=1e-8)  # ... and no q0: start there
nearest = select_solution(analytic.solve(T_next), q_now, "nearest")
for label, r in (("cold start", cold), ("warm start", warm)):
    move = np.abs(angle_difference(r.q, q_now))
    print(f"{label}: {r.reason}, largest joint move from the current q {deg(move.max()):6.1f} deg")
print(f"warm start = closed-form '{nearest.branch}' (nearest to the current q): "
      f"{np.abs(angle_difference(warm.q, nearest.q)).max() < 1e-6}")

# %% [markdown]
# For a position-only task, where the extra joints leave a whole family of answers, the other
# remedy is a null-space bias: a step term that pulls towards preferred joint values without
# moving the tool (`solve_ik`'s `step` argument takes such a step). [Chapter 9](09_redundancy.ipynb)
# measures both remedies on this arm.
#
# ## Row 7: the iteration oscillates
#
# ### Symptom
#
# The planar arm, bent upwards at $q = (0.3, 0.3, 0.3)$ rad, is sent to the point (0.65, 0, −0.35) m
# below and in front of it, which it can reach. The solver with its joint-step limit switched off
# (`max_step=None`) and the full step α = 1 never gets there:

# %%
planar_solver = IKSolver(planar, "tip")
low_target = np.array([0.65, 0.0, -0.35])
q_bent = np.array([0.3, 0.3, 0.3])
by_alpha = {a: planar_solver.solve(low_target, q0=q_bent, alpha=a, max_step=None) for a in (1.0, 0.5, 0.3, 0.2)}
for a, r in by_alpha.items():
    print(f"α = {a}: {r.reason:<9} after {r.iterations:2d} iterations, error {r.residual:.1e} m")
print("α = 1, last errors (m):", " ".join(f"{e:.3f}" for e in by_alpha[1.0].history[-9:]))

# %% [markdown]
# ### Cause
#
# The step $\Delta q$ solves the *linearised* problem, $\Delta x \approx J\,\Delta q$, which holds only
# for small steps. Far from the target, with the arm turning through large angles, the full step
# overshoots; here it lands in a cycle of three configurations that repeat for ever (the last
# errors above repeat in threes), and α = 0.5 does no better. On our arms a too-large step shows
# up as such a cycle, never as an error that grows without bound: the tool cannot get farther
# from the target than the arm's reach allows, so "divergence" means an error that never settles.
#
# ### Fix
#
# Take a fraction of the step (α between 0.1 and 0.3), or keep α and limit how far any joint may
# move in one iteration (`max_step`, 0.5 rad by default in `solve_ik`):

# %%
capped = planar_solver.solve(low_target, q0=q_bent, alpha=1.0, max_step=0.5)
print(f"α = 1 with max_step = 0.5 rad: {capped}")
error_figure({"planar arm, max_step off": {f"α = {a}": r.history for a, r in by_alpha.items()},
              "α = 1": {"max_step off": by_alpha[1.0].history, "max_step = 0.5 rad": capped.history}},
             tol=1e-4)

# %% [markdown]
# On the 6-axis arm the same thing happens less often, and with the default step limit hardly at
# all. Over 100 random reachable targets from q = 0 (chapter 8 measures this over more):

# %%
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(100, np.random.default_rng(10))]
for a, cap in ((1.0, None), (0.2, None), (1.0, 0.5)):
    reached = np.mean([solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap).success for p in targets])
    print(f"arm6, α = {a}, max_step = {cap}: {reached:.0%} reached")

# %% [markdown]
# So on the 6-axis arm the full step fails only with the step limit switched off, which is why
# this row shows the failure on the planar arm; with `solve_ik`'s default limit, α = 1 reached as
# many of these targets as α = 0.2.

# %% [markdown]
# ## The IK debugging checklist
#
# When an IK call fails or behaves strangely, go through these five questions in order; each
# links to the row above that shows it.
#
# 1. **Is the target inside the workspace?** Compare its distance from the base with the sum of
#    the link lengths before solving; an out-of-reach target can only fail ([row 1](#Row-1:-no-convergence,-the-joints-jump)).
# 2. **Is the current configuration close to singular?** Look at the smallest singular value of
#    the Jacobian: a tiny one means some tool direction costs huge joint motion ([row 2](#Row-2:-the-arm-twitches)).
# 3. **Is the step damped?** A plain pseudo-inverse explodes near a singularity; damped least
#    squares does not ([row 2](#Row-2:-the-arm-twitches)).
# 4. **Is the step size sensible?** Too large overshoots and may cycle for ever; too small only
#    crawls; a limit on each joint's move per iteration catches the worst cases ([row 7](#Row-7:-the-iteration-oscillates)).
# 5. **Are the joint limits enforced?** Clip after every step, or the answer may be one the arm
#    cannot take ([row 3](#Row-3:-joint-values-beyond-the-limits)).
#
# Two more belong on the list for this book's arm: a pose target needs the full 6-row Jacobian
# ([row 4](#Row-4:-right-position,-wrong-orientation)), and any Jacobian must come from kinematics
# recomputed for the current joint values ([row 5](#Row-5:-a-stale-or-all-zero-Jacobian)).
#
# ## Check yourself
#
# 1. A target passes the quick distance test and the solver still fails. Is the test wrong?
# 2. Why does the pseudo-inverse twitch *near* a singularity but stay quiet *at* it?
# 3. MuJoCo accepted a `qpos` beyond a joint's range without an error. Why, and where would it
#    show up?
# 4. A position-only solve put the tool at the right point with the gripper upside down. What
#    changes in the Jacobian and in the error when you switch to `mode="pose"`?
# 5. Your IK loop converges slowly and in strange directions, though the Jacobian is not zero.
#    What is the first thing to check?
# 6. Why does a warm start usually give the "nearest" solution, and when does it not?
#
# <details><summary>Answers</summary>
#
# 1. No: the test can only prove unreachability. Passing it leaves joint limits, the inner hole,
#    collisions and orientation, any of which can still make the target unreachable.
# 2. At the exact singularity σ is 0 and `np.linalg.pinv` cuts that direction to no motion; just
#    next to it σ is tiny but above the cut-off, and the step is $|\Delta x|/\sigma$.
# 3. Kinematics ignores limits; they act only as constraint forces when MuJoCo simulates. The
#    real arm would refuse the command or hit its end stop.
# 4. The Jacobian gets the three rotational rows (3 x 6 becomes 6 x 6), and the error gets the
#    missing rotation, axis times angle, next to the position error.
# 5. That the Jacobian is computed for the current `qpos`: `mj_forward` (or `mj_kinematics` and
#    `mj_comPos`) after every change. A stale Jacobian looks perfectly normal.
# 6. Small steps from a start near one solution stay in its basin. A large move of the target, a
#    joint limit in the way or a singularity between start and goal can send it elsewhere.
#
# </details>
#
# ## Summary
#
# * An unreachable target makes a plain loop jump about; screen it with the quick distance test
#   (link lengths read from the model) and let the solver fail with a reason.
# * Near a singularity the pseudo-inverse commands whole turns; damped least squares (λ = 0.02)
#   keeps every step bounded.
# * A loop that does not clip returns joint values the arm cannot take; clip after every step.
# * Position-only IK leaves the orientation to chance; the full pose needs the 6 x 6 Jacobian.
# * `mj_jacSite` reads stored stages: recompute (`mj_forward`, or `mj_kinematics` + `mj_comPos`)
#   after every change of `qpos`, or the Jacobian is stale (or, on a brand-new `MjData`, zero).
# * Several solutions are normal; a warm start from the current configuration picks the nearby one.
# * A full step can overshoot into a cycle; a smaller α or a per-joint step limit cures it.
