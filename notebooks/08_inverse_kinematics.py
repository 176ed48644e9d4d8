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
# # 8 · Inverse kinematics
#
# **Learning goals.** After this chapter you can
#
# 1. say why going from a tool pose back to joint values (inverse kinematics, 逆运动学, IK) is harder than
#    forward kinematics: there may be no answer, one, or several;
# 2. write the Jacobian iteration with damped least squares, read its convergence plot, and choose the
#    step size α and the damping λ;
# 3. tell an honest failure ("out of reach", "stuck at a joint limit") from a wrong answer;
# 4. solve the 6-axis arm in closed form by splitting position from orientation at the spherical wrist;
# 5. choose one of several solutions (nearest, within limits, least motion);
# 6. check two claims by measurement: that the iterative solver lands on the solution nearest its start,
#    and that a 6-axis arm has up to 8 solutions.
#
# Forward kinematics (FK) always has exactly one answer: give the joints values, multiply the
# transforms, and the tool is somewhere. Inverse kinematics asks the opposite question, "which
# joint values put the tool *here*?", and every comfortable property of FK is lost:
#
# | property | what it means | what to do about it |
# |---|---|---|
# | there may be **no** answer | the target is outside the workspace, or needs a joint beyond its limit | detect it and say so |
# | there may be **several** | elbow up or down, shoulder front or back, wrist flipped or not | choose one on purpose |
# | a 6-axis arm has **up to 8** per pose | 2 x 2 x 2 of the choices above | a selection strategy |
# | most arms have **no closed form** | the equations are nonlinear in q | iterate, and watch convergence |
# | **singular** poses | the Jacobian loses a direction | damp the step (chapter 7) |
#
# This chapter builds both kinds of solver for the book's arm: a general iterative one that
# works for any arm, and a closed-form one that works because of how this arm is built.

# %%
import numpy as np

# Built on armbook.ik, armbook.ik_analytic, armbook.ik_choice (this chapter's concept modules)
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, solve_ik
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution
from armbook.models import load

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
q_goal = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_goal = chain.fk(q_goal)  # a pose we know to be reachable: FK of an in-limit q
print("target position p =", np.round(T_goal[:3, 3], 4), "m")

# %% [markdown]
# ## The Jacobian iteration
#
# Chapter 6 gave the Jacobian, $\Delta x \approx J(q)\,\Delta q$: for a *small* joint step the tool
# moves by $J\Delta q$. Turned around, it says which joint step should remove a small error.
# For a large error the linear model is wrong, so the solver takes a part of the step, looks
# again, and repeats:
#
# 1. FK: where is the tool now, $p(q)$ (and $R(q)$)?
# 2. error: $e = p_{target} - p(q)$ (m);
# 3. if $\|e\| <$ `tol`: done;
# 4. Jacobian $J(q)$ at the current $q$ (MuJoCo's `mj_jacSite`, through `site_jacobian`);
# 5. damped least-squares step $\Delta q = J^\top (J J^\top + \lambda^2 I)^{-1} e$ (chapter 7);
# 6. $q \leftarrow \mathrm{clip}(q + \alpha\,\Delta q,\ q_{min},\ q_{max})$, with $\alpha\,\Delta q$ first shortened
#    (same direction) if any joint would move more than `max_step` = 0.5 rad;
# 7. back to 1, until converged, stalled, or out of iterations.
#
# In `mode="pose"` the error also has an orientation part, the rotation still missing from the
# current tool frame to the target frame, $R_{target} R(q)^\top$, written as an axis times an
# angle (rad); the Jacobian gets the three rotational rows and becomes $6 \times 6$.
#
# A few details make the loop trustworthy. Success is decided by the FK of the very $q$ that is
# returned, never by a prediction. And the loop stops by itself when it stops making progress
# (`stall_iter` iterations without the error shrinking by 1 %), so a hopeless target ends
# quickly with a reason instead of running to `max_iter`. A joint pressed against a limit is
# taken out of the step, so that the other joints do its share, and J4 and J6, whose ranges span
# more than a full turn, continue from the other end of their range instead of stopping at it.

# %%
result = solve_ik(model, None, T_goal[:3, 3], q0=np.zeros(6))
print(result)
print("success:", result.success, "| reason:", result.reason)
print("error at each iteration (mm):", ", ".join(f"{e * 1000:.3g}" for e in result.history))
print(f"FK of the returned q misses the target by {np.linalg.norm(chain.fk(result.q)[:3, 3] - T_goal[:3, 3]) * 1000:.4f} mm")
print("returned q (deg):", np.round(np.degrees(result.q), 1))
print("q_goal     (deg):", np.round(np.degrees(q_goal), 1))

# %% [markdown]
# The error shrinks by roughly the same factor every iteration (a straight line on a log
# scale, plotted below), because with α = 0.5 each step removes about half of what is left. The solver found *a* $q$ that
# puts the tool at the target, but not `q_goal`: for a position alone the 6-axis arm has three
# joints to spare, and there is a whole family of answers. Asking for the full pose pins it down
# to one of a handful of answers (how many, we count later), here the one we started from:

# %%
pose_result = solve_ik(model, None, T_goal, mode="pose", q0=np.zeros(6))
print(pose_result)
print("returned q (deg):", np.round(np.degrees(pose_result.q), 1))

# %% [markdown]
# ## Step size α and damping λ
#
# The same target, the same start, and one setting changed at a time. Each curve is the
# position error (log scale) per iteration; the legend gives the number of iterations. The left
# panel varies α for the target above. The right panel varies λ for a target near the edge of
# the workspace, where the arm is almost stretched and the Jacobian almost singular, so that
# the damping matters.

# %%
from armbook.demos.ik import convergence_figure

solver = IKSolver(model, "end_effector")
analytic = SphericalWristIK(model, "end_effector")
q_stretched = np.array([0.3, -1.0, -analytic.phi + 0.05, 0.0, 0.1, 0.0])  # elbow 0.05 rad short of straight
p_edge = chain.fk(q_stretched)[:3, 3]
print(f"edge target: {solver.reach.distance(p_edge):.4f} m from the shoulder "
      f"(the reach from there is at most {solver.reach.radius:.4f} m)")
by_alpha = {f"α = {a}": solver.solve(T_goal[:3, 3], q0=np.zeros(6), alpha=a) for a in (0.1, 0.3, 0.5, 0.8, 1.0)}
by_lam = {f"λ = {lam}": solver.solve(p_edge, q0=np.zeros(6), lam=lam) for lam in (0.005, 0.02, 0.1, 0.3)}
for label, r in {**by_alpha, **by_lam}.items():
    print(f"{label:<10} {r.reason:<9} after {r.iterations:3d} iterations, error {r.residual * 1000:8.4f} mm")
convergence_figure({"step size α (λ = 0.02)": by_alpha, "damping λ (α = 0.5), target near the edge": by_lam}, tol=1e-4)

# %% [markdown]
# What the curves say:
#
# * **α** sets the rate. Each step removes about a fraction α of the error, so α = 0.1 needs many
#   more iterations than α = 0.5, and for this easy target the full step α = 1 is fastest.
#   The chapter's advice (α between 0.1 and 0.6) is about the bad cases: a large step overshoots
#   where the linear model is poor (large errors, strong curvature, near singular poses). Our
#   solver also caps every joint's move per iteration (`max_step`), which catches most of those
#   overshoots; the cell after this list measures α with and without that cap.
# * **λ** costs speed where the Jacobian is small. DLS scales a direction with singular value σ by
#   σ / (σ² + λ²) instead of 1/σ: the same when σ ≫ λ, much less when σ is comparable to λ. Near the
#   edge of the workspace the outward σ is small, so a large λ crawls and runs out of
#   iterations, while a small λ converges. A small λ is not free either: near an *exact*
#   singularity it lets the steps grow large, which is what the damping is there to prevent
#   (chapter 7). The book's default λ = 0.02 is a compromise.

# %%
targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(300, np.random.default_rng(1))]
print(f"{len(targets)} random reachable targets, position mode, from q = 0:")
for cap in (0.5, None):
    for a in (0.3, 0.5, 1.0):
        runs = [solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap) for p in targets]
        print(f"  max_step = {str(cap):<4}  α = {a}: {np.mean([r.success for r in runs]):6.1%} reached, "
              f"median {np.median([r.iterations for r in runs]):3.0f} iterations")

# %% [markdown]
# With the cap, the step size hardly changes *whether* a target is reached, only how fast;
# without it, the full step α = 1 loses targets that the smaller steps still reach.
#
# ## When there is no answer
#
# A target 0.9 m in front of the shoulder is beyond the arm's reach. The solver does not throw an
# exception and does not pretend: it returns its best attempt, `success=False`, and a sentence
# that says what happened and why:

# %%
shoulder = solver.reach.p_world
far = solver.solve(shoulder + np.array([-0.9, 0.0, 0.0]), q0=np.zeros(6))
print("success:", far.success, "| reason:", far.reason, "| iterations:", far.iterations)
print(far.message)
print("q within the limits:", bool(np.all((far.q >= chain.lower) & (far.q <= chain.upper))),
      "| finite:", bool(np.all(np.isfinite(far.q))))

# %% [markdown]
# "Beyond the reach" is a proof: the distance from the shoulder (the J2 axis, which stays put
# whatever J1 does) is larger than the sum of the fixed distances along the chain from there to
# the tool. Inside that bound the solver can only say what it saw. Here is a target that *is*
# reachable as a position, with a demanded orientation: the tool pointing straight back at the
# robot. Position-only succeeds; the full pose stalls:

# %%
from armbook.frames import make_transform
from armbook.so3 import rot_z

T_back = make_transform(rot_z(np.pi), [-0.45, 0.0, 0.35])  # TCP frame turned half a turn: the tool points along +X
print("position only:", solver.solve(T_back[:3, 3], q0=np.zeros(6)))
print("full pose:    ", solver.solve(T_back, q0=np.zeros(6), mode="pose"))

# %% [markdown]
# The message cannot prove that the pose is impossible, and it says so ("may lie where the
# joint limits cut the workspace, or another start may reach it"). The closed-form solver of
# the next sections can: it finds the wrist centre that this pose needs, and that point is out of
# the arm's reach (its message comes later in this chapter).
#
# The troubleshooting table of the source chapter, and where each remedy lives in `solve_ik`:
#
# | symptom | usual cause | in this solver |
# |---|---|---|
# | no convergence, joints jumping about | target outside the workspace | stall detection; the message compares the distance with the reach |
# | sudden "twitch", joints spinning | near a singularity with a plain pseudo-inverse | DLS step, λ = 0.02 by default |
# | joint values beyond the limits | no clipping | clipping after every step; J4/J6 wrap by 2π |
# | position right, orientation wrong | only the position Jacobian was used | `mode="pose"` stacks $J_{pos}$ and $J_{rot}$ |
# | a stale Jacobian (all zeros on a brand-new `MjData`) | kinematics not recomputed after changing qpos | `site_jacobian` runs `mj_kinematics` and `mj_comPos` first |
# | a different answer every run | several solutions; the start decides | warm start from the current q (the default with `data`) |
# | overshoot, divergence | step size too large | α = 0.5 by default; try smaller |
# | joint commands too large | a big error met near a singular start | `max_step` limits every joint's move per iteration |
#
# ## Live demo: the arm follows the target
#
# Move the target with the `x`, `y`, `z` sliders. Each move runs `solve_ik` in position mode,
# warm-started from the arm's current configuration, and draws the answer in place: the sphere
# is green when the target is reached and red when not; the plot is that solve's convergence;
# the readout gives iterations, residual and the solver's sentence. Because each solve starts
# where the last one ended, the arm moves smoothly and needs only a few iterations per move.
# The pre-rendered scrubber below (for the HTML book) moves the target along x at fixed y and z,
# from beyond the arm's reach in front of it towards the base.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.ik import follow_target

follower = follow_target(start=(-0.35, 0.15, 0.30))
follower.offline("x", np.linspace(-0.72, -0.06, 23), title="Move the target along x (y = 0.15 m, z = 0.30 m)",
                 hold={"y": 0.15, "z": 0.30})
follower

# %% [markdown]
# ## The closed form for arm6: position and orientation apart
#
# For the general arm there is only the iteration. The book's arm is not general: the axes of
# J4, J5 and J6 meet in one point, the **wrist centre** (a spherical wrist, chapter 1). Turning
# the wrist joints spins the tool *about* that point but never moves it, so the problem splits
# in two (Pieper's method):
#
# **1. Where must the wrist centre be?** The tool centre point (TCP) sits at a fixed offset
# $p_{flange,tcp}$ from the wrist centre, in the flange frame. Given the target pose, subtract it:
#
# $$p_{wc} = p_{tcp} - R_{world,flange}\; p_{flange,tcp}, \qquad R_{world,flange} = R_{world,tcp} R_{flange,tcp}^\top .$$
#
# **2. J1, J2, J3 put the wrist centre there.** J1 turns the arm's vertical plane to face the
# wrist centre, in two ways: forearm towards it ("front"), or half a turn round, leaning back over
# the top ("back"). In that plane the shoulder (J2), the elbow (J3) and the wrist centre form a
# triangle with sides $a$ (upper arm) and $b$ (forearm). The forearm is not straight along the J3
# frame's axis: the wrist centre sits at $(-0.28, 0, 0.03)$ m from the elbow in the J3 frame, so
# $b = \sqrt{0.28^2 + 0.03^2}$ and the offset points at the angle $\varphi = \operatorname{atan2}(-0.28, 0.03)$.
# With $(u, w)$ the wrist centre seen from the shoulder in the arm's plane and $r^2 = u^2 + w^2$,
# the law of cosines gives the triangle's elbow angle $\theta_2 = q_3 + \varphi$ two ways (elbow up, elbow down):
#
# $$\cos\theta_2 = \frac{r^2 - a^2 - b^2}{2ab}, \qquad
#   q_2 = \operatorname{atan2}(u, w) - \operatorname{atan2}(b\sin\theta_2,\ a + b\cos\theta_2), \qquad
#   q_3 = \theta_2 - \varphi .$$
#
# **3. J4, J5, J6 supply the orientation.** With the first three joints known, so is $R_{world,3}$,
# and the wrist must make up the rest: $R_x(q_4)\,R_y(q_5)\,R_x(q_6) = R_{world,3}^\top R_{world,flange}$.
# The $(0,0)$ entry of that product is $\cos q_5$, so $q_5 = \pm\arccos(\cdot)$ (wrist "no flip" with
# $q_5 < 0$, "flip" with $q_5 > 0$: our naming; vendors differ), and $q_4, q_6$ follow from the
# first column and the rest (`SphericalWristIK.wrist_solutions`).
#
# 2 x 2 x 2 = 8 candidates. Every length and offset is read from the model file, not typed in:

# %%
print(f"shoulder (J2 axis) in the J1 frame: {analytic.p_j1_shoulder} m; J1 frame origin in the world: {analytic.T_world_j1[:3, 3]} m")
print(f"a (J2 to J3) = {analytic.a:.4f} m;  b (J3 to wrist centre) = {analytic.b:.4f} m;  φ = {np.degrees(analytic.phi):.2f} deg")
print(f"TCP in the flange frame: {analytic.p_flange_tcp} m  (0.115 m along the tool axis, -X of link6)")
goal = analytic.solve(T_goal)
print(goal)
print(f"largest FK error over all solutions: {max(s.fk_error for s in goal.solutions):.1e}")
print("q_goal is solution", [k for k, s in enumerate(goal.solutions) if np.abs(s.q - q_goal).max() < 1e-9])

# %% [markdown]
# Every candidate is run through forward kinematics (`KinematicChain.fk_batch`) and reproduces
# the target to rounding error, and `q_goal` is among them. Angles are first moved by ±2π into a
# joint's range where that is possible (J6 has ±360°), and the solutions that still break a limit
# are flagged, not dropped: whether a solution is *allowed* is a separate question from whether
# it *solves the equations*.
#
# ## Live demo: the solutions one by one
#
# Step through the solutions with the `solution` slider. The arm is drawn in each (also in the
# ones that break a limit; the table marks the offending joints in red); the orange sphere and
# arrow mark the target position and the tool direction. The scrubber below steps through all
# of them without a kernel. Each wrist-flip pair (solutions 0 and 1, 2 and 3, ...) looks the
# same in the picture: the flip turns J4 and J6 by half a turn each, and the model's wrist and
# gripper shapes are symmetric under a half turn. Only the joint values in the table differ; on
# a real arm the cables and motors would show it.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.ik import solution_browser

browser = solution_browser(T_goal)
browser.offline("solution", range(len(goal.solutions)), title="The analytic solutions for the target pose")
browser

# %% [markdown]
# ## Degenerate poses, handled honestly
#
# Three kinds of pose break the count of 8, and the solver says which:
#
# * **wrist singularity** (J5 = 0): J4 and J6 then turn about the same line, so only $q_4 + q_6$ is
#   fixed: infinitely many splits. One representative is returned (J4 from `q_hint`), and the
#   reason says so. The zero pose is one.
# * **shoulder singularity**: the wrist centre on the J1 axis; any J1 works.
# * **out of reach**: no triangle closes; no solutions, and the reason gives the distances.

# %%
zero_pose = analytic.solve(chain.fk(np.zeros(6)))
print(zero_pose.reason, "\n")
q2 = 0.3  # lean the upper arm forward and bend the elbow so that the wrist centre is right above J1
q3 = np.arcsin(-analytic.a * np.sin(q2) / analytic.b) - q2 - analytic.phi
overhead = analytic.solve(chain.fk(np.array([0.0, q2, q3, 0.3, 0.8, -0.2])))
print(overhead.reason, "\n")
print(analytic.solve(T_back).reason)

# %% [markdown]
# The last one is the "tool pointing back at the robot" pose from before: its wrist centre would
# have to lie 0.115 m beyond the TCP, away from the robot, and that is farther from the shoulder than
# upper arm and forearm reach. The iterative solver could only report that it was stuck; the
# closed form proves it.
#
# ## Choosing one solution
#
# Which of the valid solutions should the robot use? The source chapter lists four strategies;
# three of them are about joint values and are implemented in `select_solution` (the fourth,
# "no collision", needs a collision check and is left out):
#
# * **nearest**: the smallest $\|q - q_{current}\|$: the smoothest move from where the arm is;
# * **within limits**: drop every solution that breaks a limit; taken alone, as here, it picks the
#   first valid one in a fixed branch order (front, elbow up, no flip first), like a robot's
#   preferred configuration;
# * **least motion**: the smallest *weighted* motion $\sqrt{\sum_k w_k\,\Delta q_k^2}$, where the
#   weights are the mass each joint has to swing (read from the model), so the big base joints
#   count more than the wrist ("energy").
#
# Nearest and least motion only consider solutions within the limits, and compare each angle
# with its nearest 2π alias (J6 at +300° and at −60° is the same tool roll but a very different
# move). For one example:

# %%
from armbook.studies.ch08_inverse_kinematics import compare_strategies

q_current = np.radians([-30.0, -20.0, 60.0, 90.0, -30.0, 200.0])
print("weights (kg swung per joint):", np.round(analytic.space.weights, 2))
for strategy in ("nearest", "within_limits", "least_motion"):
    s = select_solution(goal, q_current, strategy)
    print(f"{strategy:<14} -> {s.branch:<26} |Δq| = {np.linalg.norm(s.q - q_current):5.2f} rad, "
          f"largest joint move {np.degrees(np.abs(s.q - q_current).max()):6.1f} deg")

# %% [markdown]
# And over 500 random situations (the arm at a random in-limit configuration, the next target
# the FK of another one):

# %%
rng = np.random.default_rng(8)
Q_current, Q_next = chain.sample_q(500, rng), chain.sample_q(500, rng)
results = [analytic.solve(chain.fk(q)) for q in Q_next]
print(f"{'strategy':<14} {'mean |Δq|':>10} {'mean weighted':>14} {'mean largest move':>18} {'same as nearest':>16}")
for st in compare_strategies(results, Q_current):
    print(f"{st.strategy:<14} {st.mean_motion:8.2f} rad {st.mean_weighted:10.2f} rad {np.degrees(st.mean_largest):14.1f} deg "
          f"{st.agrees_with_nearest:15.0%}")

# %% [markdown]
# The fixed preferred configuration costs much more motion than either adaptive strategy:
# it ignores where the arm is. Nearest and least motion usually agree; when they differ, least
# motion accepts a little more total joint travel to move the heavy joints less.
#
# ## Against the iterative solver
#
# The source chapter says the iterative solver "naturally tends to the nearest solution",
# because it starts from the current configuration. That is easy to measure: take 200 seeded
# reachable poses, start the iterative solver (pose mode) from a random in-limit
# configuration, and compare its answer with the analytic solution nearest that start.

# %%
from armbook.studies.ch08_inverse_kinematics import landing_study

study = landing_study(model, n=200, seed=8)
print(f"{study.n} targets from random starts:")
print(f"  converged to the analytic solution nearest the start: {study.nearest:3d} ({study.fraction_nearest:.0%})")
print(f"  converged to another analytic solution:               {study.other:3d}")
print(f"  did not converge:                                     {study.failed:3d}"
      f"  (with a joint at its limit: {study.failed_at_limit})")
print(f"  converged to no analytic solution:                    {study.unmatched:3d}")
print(f"  of those that converged, nearest: {study.fraction_nearest_of_converged:.0%}")

# %% [markdown]
# The claim holds only in part. When the iterative solver converges, it always lands on one of
# the analytic solutions (the "no analytic solution" row), but often not on the nearest one,
# and many random starts do not converge at all. The iteration follows the error downhill
# *in the tool's space*, and the path it takes through joint space is not the shortest one;
# on the way a joint limit often stops it. Starting near the wanted solution (a warm start
# from the previous pose, as in the live demo) is what makes "nearest" come true in practice.
#
# Speed: the closed form computes *all* solutions of a pose, each checked by FK, with a fixed
# amount of arithmetic; the iteration needs a dozen or more Jacobian steps for *one*. A quick
# timing (the benchmark `benchmarks/ik_solvers.py` does this properly over 1,000 poses, with
# medians and 95th percentiles):

# %%
# NBVAL_IGNORE_OUTPUT
# why: a timing measurement, which varies from machine to machine and run to run
# (nbval 0.11 obeys only a bare marker line; the line above is the one with the reason)
import time

poses = [chain.fk(q) for q in chain.sample_q(100, np.random.default_rng(2))]
t0 = time.perf_counter()
for T in poses:
    solver.solve(T, q0=np.zeros(6), mode="pose")
t_iterative = (time.perf_counter() - t0) / len(poses)
t0 = time.perf_counter()
for T in poses:
    analytic.solve(T)
t_analytic = (time.perf_counter() - t0) / len(poses)
print(f"iterative (pose, one solution): {t_iterative * 1e3:.2f} ms per pose")
print(f"analytic (all solutions):       {t_analytic * 1e3:.2f} ms per pose  ({t_iterative / t_analytic:.1f}x faster)")

# %% [markdown]
# ## How many solutions does our arm really have?
#
# "Up to 8" counts the branches of the equations. How many of them the *real* arm can use
# depends on its joint limits. Over 1,000 seeded reachable poses (FK of random in-limit
# configurations, so each has at least one valid solution):

# %%
from armbook.demos.ik import count_histogram_figure
from armbook.studies.ch08_inverse_kinematics import solution_counts

counts = solution_counts(model, n=1000, seed=4)
histogram = np.bincount(counts, minlength=9)
print("solutions within the limits -> number of poses:")
for k, c in enumerate(histogram):
    print(f"  {k}: {c:4d}")
print(f"most: {counts.max()}, fewest: {counts.min()}, mean: {counts.mean():.2f}; odd counts: {int((counts % 2).sum())}")
count_histogram_figure(counts)

# %% [markdown]
# All eight occur, but only for a minority of the poses, and the counts are always even. The wrist flip
# explains the pairs: a solution and its flipped-wrist partner $(q_4 + \pi, -q_5, q_6 + \pi)$ share
# J1..J3, J4's range is larger than a full turn, J5's range is symmetric and J6 has two full turns.
# So the partner is within the limits exactly when the solution is, and limits always remove
# solutions in pairs. Which joints do the removing:

# %%
broken = {name: 0 for name in analytic.space.names}
j2_back_over = 0
for q in chain.sample_q(1000, np.random.default_rng(4)):
    for s in analytic.solve(chain.fk(q)).solutions:
        for name in s.limit_breaks:
            broken[name] += 1
        j2_back_over += s.shoulder == "back" and s.q[1] > analytic.space.upper[1]
print("solutions (of all 8 branches, 1,000 poses) that break each joint's limit:", broken)
print(f"of the J2 breaks, 'back' branches leaning back past J2's upper limit: {j2_back_over}")

# %% [markdown]
# J2 does most of it: a "back" branch leans the upper arm back over the top, and J2 may lean
# back only 67° (forward 155°). J3, J5 (±135°) and J1 (±170°: no turret facing straight back) take
# the rest; J4 and J6, with more than a full turn each, never cost a solution.
#
# ## Exercise
#
# Pose-mode solves from random starts often stall at a joint limit (the study above). A common
# remedy is to **restart**: if a solve fails, try again from another random configuration. Write
# the loop for the 200 targets of `landing_study` (the targets are `chain.fk(q)` for
# `chain.sample_q(200, np.random.default_rng(8))`) and measure how many targets are reached with
# at most 1, 2, 3 and 5 starts. Then use the analytic solver instead: how many of the 200 poses have
# at least one solution within the limits? (That is the rate a perfect restart strategy could reach.)
#
# ## Check yourself
#
# 1. Why does FK always have exactly one answer and IK not?
# 2. A position-only solve returned a $q$ different from the one that produced the target. Is
#    that a bug?
# 3. What does the damping λ trade, and where do you see it in the convergence plot?
# 4. Why does a spherical wrist make a closed-form solution possible?
# 5. What is special about a pose with $q_5 = 0$, and what does the analytic solver return there?
# 6. Why are the solution counts on our arm always even?
# 7. The iterative solver failed on a target that passes the reach test. Name two possible reasons,
#    and a way to find out which.
#
# <details><summary>Answers</summary>
#
# 1. FK evaluates a function of q: one input, one output. IK inverts it, and the function is
#    neither onto (some poses are unreachable) nor one-to-one (several q give the same pose).
# 2. No. A position is 3 numbers and the arm has 6 joints: a 3-dimensional family of
#    configurations reaches it. The solver returns the one its iteration runs into from the start.
# 3. Stability against speed: a larger λ bounds the step near singular poses (never more than
#    1/(2λ) per unit error) but slows convergence wherever a singular value is comparable to λ, as
#    the right panel shows near the edge of the workspace.
# 4. The wrist joints turn the tool about a fixed point, so that point's position depends on
#    J1..J3 only. That gives a 3-joint position problem (a triangle) and then a 3-joint
#    orientation problem (Euler angles), each solvable in closed form.
# 5. J4 and J6 turn about the same line (wrist singularity): only $q_4 + q_6$ is determined. The
#    solver returns one representative split (J4 from `q_hint`) and says so in its reason.
# 6. Each solution has a flipped-wrist partner $(q_4 + \pi, -q_5, q_6 + \pi)$, and our joint ranges
#    always contain it (J4 > 360°, J5 symmetric, J6 ±360°).
# 7. The pose may need a joint beyond its limit (in every branch, or in the branch the iteration
#    heads for), the orientation may be unreachable at that position, or the iteration was stopped
#    by a limit on the way. The analytic solver answers the first two: it lists the solutions and
#    the limits each breaks; restarting from another q tests the third.
#
# </details>
#
# ## Summary
#
# * IK goes from a pose to joint values; it can have no solution, one, or several, and a
#   good solver reports which.
# * The Jacobian iteration (FK, error, Jacobian, DLS step, clip) works for any arm. α sets the
#   rate, λ buys stability near singularities at the cost of speed there; success is confirmed
#   by the FK of the returned q; a stalled solve ends with a reason, never with NaN or a q
#   outside the limits.
# * For arm6 the spherical wrist splits IK into a wrist-centre triangle (J1..J3, law of cosines
#   with the forearm's offset) and a wrist Euler-angle problem (J4..J6): up to 8 solutions,
#   each checked by FK, with degenerate poses and limit breaks flagged.
# * Choosing among solutions is a decision of its own: nearest, within limits, least motion.
# * Measured on our arm: the iterative solver lands on the nearest analytic solution in only
#   part of the cases, and the joint limits leave 2, 4, 6 or 8 usable solutions per pose,
#   always an even number.
