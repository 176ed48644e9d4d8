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
# 2. reproduce them on purpose, and measure them;
# 3. apply the fix and show with numbers that it works;
# 4. diagnose a failing IK run from its numbers with a five-step checklist instead of by guessing.
#
# Each row shows the **symptom**, made to happen live on the book's arms (`arm6` with its
# `end_effector` site, the 3-link planar arm with its `tip`); the **cause**; and the **fix**,
# applied and measured. The broken versions use `naive_ik` from `armbook.troubleshooting`, the
# IK loop as first written, $q \leftarrow q + \alpha\,J^{+} e$ with no clipping, no step limit
# and no stall test. The fixes are what `armbook.ik.solve_ik` (chapter 8) already does.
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
# and the link lengths; `reach_bound` reads both from the model (the J2 axis, which stays put
# whatever J1 does, and the fixed distances from there to the tool). A target farther than
# their sum is certainly unreachable. Given it anyway, the solver stops and says why:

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
# possible, and the message says why no better exists.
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
# it becomes many turns of the joints, and the tip is thrown across the workspace.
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
# only as constraint forces during simulation. Only a range check such as `check_q` notices; a
# real arm would refuse the command or hit its end stop.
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
# **Symptom.** After new joint values go into `data.qpos`, `mj_jacSite` silently returns the
# Jacobian of the *old* configuration (on a brand-new `MjData`, one of all zeros, the case the
# source chapter's table names), and the loop steps in directions that belong to another pose.
#
# **Fix.** Recompute before reading: `mujoco.mj_forward(model, data)` (or `mj_kinematics` +
# `mj_comPos`, which `site_jacobian` runs by default). [Chapter 3](03_forward_kinematics.ipynb#Pitfall:-stale-results-after-changing-qpos)
# teaches this pitfall and measures it.
#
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
# A 6-axis arm has up to eight solutions for one pose (shoulder, elbow and wrist each two ways;
# chapter 8 finds them all in closed form), and for a position alone a whole family. The
# iteration goes downhill from wherever it starts and lands on whichever solution is in that
# direction.
#
# ### Fix
#
# Start from where the arm *is* (a warm start, `solve_ik`'s default when you pass it the arm's
# `MjData`). Say the arm stands in the "back" configuration and the next target is the same pose
# 2 cm higher. A cold start from zeros swings the whole arm round; the warm start moves it a
# little, to the solution the closed form calls nearest:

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
# For a position-only task the other remedy is a null-space bias towards preferred joint values;
# [chapter 9](09_redundancy.ipynb) measures both remedies on this arm.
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
# for small steps. Far from the target the full step overshoots; here it lands in a cycle of three
# configurations (the last errors above repeat in threes), and α = 0.5 does no better. The error
# cannot grow without bound, since the tool never gets farther from the target than the reach
# allows: on our arms "divergence" means an error that never settles, or a stall against a limit.
#
# ### Fix
#
# Take a fraction of the step (α between 0.1 and 0.3), or keep α and limit how far any joint may
# move in one iteration (`max_step`, 0.5 rad by default in `solve_ik`). (A deep dive at the end
# measures both on the 6-axis arm.)

# %%
capped = planar_solver.solve(low_target, q0=q_bent, alpha=1.0, max_step=0.5)
print(f"α = 1 with max_step = 0.5 rad: {capped}")
error_figure({"planar arm, max_step off": {f"α = {a}": r.history for a, r in by_alpha.items()},
              "α = 1": {"max_step off": by_alpha[1.0].history, "max_step = 0.5 rad": capped.history}},
             tol=1e-4)

# %% [markdown]
# ## The IK debugging checklist
#
# When an IK call fails or behaves strangely, ask these five questions in order:
#
# 1. **Is the target inside the workspace?** Compare its distance from the shoulder with the sum
#    of the link lengths; an out-of-reach target can only fail ([row 1](#Row-1:-no-convergence,-the-joints-jump)).
# 2. **Is the current configuration close to singular?** Look at the smallest singular value of
#    the Jacobian: a tiny one means some tool direction costs huge joint motion ([row 2](#Row-2:-the-arm-twitches)).
# 3. **Is the step damped?** A plain pseudo-inverse explodes near a singularity; damped least
#    squares does not ([row 2](#Row-2:-the-arm-twitches)).
# 4. **Is the step size sensible?** Too large overshoots and may cycle for ever; too small only
#    crawls; a limit on each joint's move per iteration catches the worst cases ([row 7](#Row-7:-the-iteration-oscillates)).
# 5. **Are the joint limits enforced?** Clip after every step, or the answer may be one the arm
#    cannot take ([row 3](#Row-3:-joint-values-beyond-the-limits)).
#
# Two more belong on the list: a pose target needs the full 6-row Jacobian
# ([row 4](#Row-4:-right-position,-wrong-orientation)), and a Jacobian must come from kinematics
# recomputed for the current joint values ([row 5](#Row-5:-a-stale-or-all-zero-Jacobian)).
#
# ## Exercise 10.1: name the failure from its numbers
#
# Five recorded runs of the plain loop `naive_ik` (position targets, the Jacobian recomputed at
# every iterate). For each the next cell prints the settings, the target's distance from the
# shoulder against the reach, σ_min (at the start and the smallest met), the error and the
# largest joint step per iteration, and the joints outside their limits at the end. Name the
# gallery row (1 to 7) whose *cause* explains each case; a row may explain several. The stored
# answer takes each symptom at face value: change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Take each case through the checklist in order: the quick distance test first (distance against
# reach), then σ_min at the start, then whether the error settles, then the limits. A run can show
# one row's symptom and have another row's cause: an arm stretching towards a target it cannot
# reach passes close to a singularity on the way.
#
# </details>
#
# <details><summary>Solution</summary>
#
# * A: row 7. The target is within reach, σ_min stays at 0.103 m/rad, and the error alternates
#   between about 0.57 and 0.74 m without settling: the full step overshoots into a cycle.
# * B: row 1. 0.963 m from the shoulder, beyond the 0.900 m reach: the errors bounce because no
#   step can land; DLS is already in use and no α or λ helps.
# * C: row 2. σ_min = 0.00025 m/rad at the start, and the first pseudo-inverse step turns a 2 cm
#   error into more than a metre, and the loop has to find its way back. DLS fixes it.
# * D: row 3. It converges smoothly, with j2 outside its limits: clip after every step.
# * E: row 1. 0.748 m from the shoulder of arm6, beyond its 0.657 m reach; the twitches and the
#   joints beyond their limits are what a plain loop does with an impossible target.
#
# ```python
# my_diagnosis = {"A": 7, "B": 1, "C": 2, "D": 3, "E": 1}
# ```
#
# </details>

# %%
from armbook.exercises.ch10_troubleshooting import check_exercise_10_1, diagnosis_traces

for trace in diagnosis_traces().values():
    print(trace)

# %%
my_diagnosis = {"A": 1,   # it never converges: out of reach?
                "B": 7,   # the error bounces about: step too large?
                "C": 7,   # one huge jump: step too large?
                "D": 3,   # converged, j2 outside its limits
                "E": 2}   # a 855-degree jump: a singularity, so raise λ?
print(check_exercise_10_1(my_diagnosis))

# %% [markdown]
# ## Exercise 10.2: repair the call, or say it cannot be repaired
#
# The planar arm starts at $q_0$ = (0.2, 0.3, 0.9) rad and is sent to two targets, P and Q, by the
# solver with its step limit off: `run_settings(label, alpha, lam)` calls
# `planar_solver.solve(target, q0=q0, alpha=alpha, lam=lam, max_step=None)`. With α = 1 both
# fail (next cell). For each target choose α in (0, 1] and, if you like, λ (m/rad, default 0.02)
# that make the call converge, or answer `None` if no setting can; the checker runs them. The
# stored answer is a typical first try: change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Screen both targets with the quick distance test before tuning anything (`reach_bound(planar,
# "tip")` gives the shoulder and the lengths). For a reachable target, shrink α until the call
# converges; λ only damps the steps.
#
# </details>
#
# <details><summary>Solution</summary>
#
# P passes the quick test and converges with a smaller step, α = 0.2 for instance; larger steps
# throw the arm against the limits of j2 and j3, where it stalls. Q lies beyond the reach, so no
# setting gets closer than about 2 cm (the gap between its distance and the reach): the answer is
# `None`, and the fix is to screen such targets before solving.
#
# ```python
# bound = reach_bound(planar, "tip")
# for label in ("P", "Q"):
#     print(label, quick_distance_test(EXERCISE_10_2[label], bound.p_world, bound.lengths))
# my_settings = {"P": {"alpha": 0.2}, "Q": None}
# ```
#
# </details>

# %%
from armbook.exercises.ch10_troubleshooting import EXERCISE_10_2, check_exercise_10_2, run_settings

for label in ("P", "Q"):
    r = run_settings(label, alpha=1.0)
    print(f"{label} = {EXERCISE_10_2[label]} m, α = 1: {r.reason} after {r.iterations} iterations, {r.residual:.3f} m away")

# %%
my_settings = {"P": {"alpha": 0.5, "lam": 0.1},   # half the step, five times the damping
               "Q": {"alpha": 0.5, "lam": 0.1}}   # or None, if no setting can converge
print(check_exercise_10_2(my_settings))

# %% [markdown]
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
#    `mj_comPos`) after every change. A stale Jacobian looks perfectly normal (chapter 3).
# 6. Small steps from a start near one solution stay in its basin. A large move of the target, a
#    joint limit in the way or a singularity between start and goal can send it elsewhere.
#
# </details>
#
# ## Summary
#
# * An unreachable target makes a plain loop jump about; screen it with the quick distance test.
# * Near a singularity the pseudo-inverse commands whole turns; damped least squares (λ = 0.02)
#   keeps every step bounded.
# * A loop that does not clip returns joint values the arm cannot take; clip after every step.
# * Position-only IK leaves the orientation to chance; the full pose needs the 6 x 6 Jacobian.
# * Recompute the kinematics after every change of `qpos`, or the Jacobian is stale (chapter 3).
# * Several solutions are normal; a warm start from the current configuration picks the nearby one.
# * A full step can overshoot into a cycle; a smaller α or a per-joint step limit cures it.
# * Read a failing run's numbers in the checklist's order: a symptom of one row (a twitch, a
#   bouncing error) can have the cause of another (a target out of reach).

# %% [markdown]
# ## Deep dive: the step size on the 6-axis arm
#
# *How often the full step fails on arm6, with and without the step limit; row 7 shows the failure on the planar arm, and nothing later depends on this measurement.*
#
# Over 100 random reachable targets from q = 0 (chapter 8 measures this over more):

# %%
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(100, np.random.default_rng(10))]
reached = {}
for a, cap in ((1.0, None), (0.2, None), (1.0, 0.5)):
    reached[a, cap] = sum(solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap).success for p in targets)
    print(f"arm6, α = {a}, max_step = {cap}: {reached[a, cap]} of {len(targets)} reached")
full_capped, small = reached[1.0, 0.5], reached[0.2, None]
verdict = (f"as many of these targets as α = 0.2 without it ({small})" if full_capped == small else
           f"{abs(full_capped - small)} {'more' if full_capped > small else 'fewer'} of these targets than "
           f"α = 0.2 without it ({full_capped} against {small})")
print(f"with solve_ik's default step limit, α = 1 reached {verdict}")

# %% [markdown]
# On these targets the full step fails only with the step limit switched off (the first line
# against the third), which is why row 7 shows the failure on the planar arm. The last line,
# worded from the counts, compares the full step under the default limit with the small step
# α = 0.2 without one.
