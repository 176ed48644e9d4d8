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
# 1. say why going from a tool pose back to joint values (inverse kinematics, 逆运动学, IK) may give
#    no answer, one, or several, and tell an honest failure from a wrong answer;
# 2. write the Jacobian iteration with damped least squares and choose its α and λ;
# 3. solve the 6-axis arm in closed form at its spherical wrist, and choose one of its solutions.
#
# Forward kinematics (FK) has exactly one answer. Inverse kinematics asks "which joint values
# put the tool *here*?", and loses that comfort:
#
# | property | what it means | what to do about it |
# |---|---|---|
# | there may be **no** answer | the target is outside the workspace, or needs a joint beyond its limit | detect it and say so |
# | there may be **several** | elbow up or down, shoulder front or back, wrist flipped or not | choose one on purpose |
# | a 6-axis arm has **up to 8** per pose | 2 x 2 x 2 of the choices above | a selection strategy |
# | a **closed form** exists only for some arms | the equations are nonlinear in q | iterate, or build the arm so that one exists |
# | **singular** poses | the Jacobian loses a direction | damp the step (chapter 7) |
#
# A general chain has no closed form and must be iterated, but most industrial 6-axis arms are
# *built* to have one: their last three axes meet in a point (a spherical wrist). So is the book's
# arm, and this chapter writes both solvers: iterative for any arm, closed-form for this class.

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
# The Jacobian (chapter 6), $\Delta x \approx J(q)\,\Delta q$ for a small step, turned around says
# which joint step removes a small error. For a large error the solver takes part of the step,
# looks again, and repeats:
#
# 1. FK: where is the tool now, $p(q)$?
# 2. error: $e = p_{target} - p(q)$ (m); if $\|e\| <$ `tol`: done;
# 3. Jacobian $J(q)$ at the current $q$ (MuJoCo's `mj_jacSite`);
# 4. damped least-squares step $\Delta q = J^\top (J J^\top + \lambda^2 I)^{-1} e$ (chapter 7);
# 5. $q \leftarrow \mathrm{clip}(q + \alpha\,\Delta q,\ q_{min},\ q_{max})$, with $\alpha\,\Delta q$ first
#    shortened if any joint would move more than `max_step` = 0.5 rad; back to 1.
#
# In `mode="pose"` the error also holds the **orientation error**, the missing rotation
# $R_{target} R(q)^\top$ as axis times an angle (rad), and $J$ gets its rotational rows. Success is decided by the FK of the returned $q$,
# and a solve that stops making progress (`stall_iter` iterations) ends with a reason.

# %%
result = solve_ik(model, None, T_goal[:3, 3], q0=np.zeros(6))
print(result)
print("error at each iteration (mm):", ", ".join(f"{e * 1000:.3g}" for e in result.history))
print(f"FK of the returned q misses the target by {np.linalg.norm(chain.fk(result.q)[:3, 3] - T_goal[:3, 3]) * 1000:.4f} mm")
print("returned q (deg):", np.round(np.degrees(result.q), 1))
print("q_goal     (deg):", np.round(np.degrees(q_goal), 1))

# %% [markdown]
# With α = 0.5 each step removes about half of the error. The solver found *a* $q$ for the
# target, but not `q_goal`: for a position alone the arm has three joints to spare. The full pose
# pins it down to one of a handful (here the one we started from):

# %%
pose_result = solve_ik(model, None, T_goal, mode="pose", q0=np.zeros(6))
print(pose_result)
print("returned q (deg):", np.round(np.degrees(pose_result.q), 1))

# %% [markdown]
# ## Write it yourself: the DLS IK loop
#
# The position-mode loop of `IKSolver`, written out, with the library's limit handling: a joint
# pressed against a limit gets no share of the step (its column of $J$ is zeroed and the step
# solved again), and J4 and J6, with more than a full turn of range, wrap by $2\pi$.
# `compare_ik_loop` runs it and `IKSolver.solve` from the same starts on 60 reachable targets.
# The cell is correct; break it (drop the damping, set `alpha=1.0`, or delete the limit block)
# and run it again to see where it differs.

# %%
from armbook.exercises.ch08_inverse_kinematics import compare_ik_loop

solver = IKSolver(model, "end_effector")
lower, upper = solver.lower, solver.upper  # the joint limits (rad)
wraps = solver.wraps                       # True for J4 and J6, whose ranges span a full turn or more


def my_ik(arm, p_target, q0, alpha=0.5, lam=0.02, tol=1e-4, max_iter=200, max_step=0.5):
    """Position IK by DLS iteration; returns (q in rad, converged, iterations)."""
    def dls(J, e):                                          # Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e
        return J.T @ np.linalg.solve(J @ J.T + lam**2 * np.eye(len(e)), e)
    q = np.array(q0, dtype=float)
    for k in range(max_iter + 1):
        arm.update(q)                                       # 1. FK at the current q
        error = p_target - arm.site_position()              # 2. what is still missing (m)
        if np.linalg.norm(error) < tol:
            return q, True, k
        if k == max_iter:
            return q, False, k
        J_pos = arm.site_jacobian()[0]                      # 3. the 3 x 6 position Jacobian
        dq = dls(J_pos, error)                              # 4. the DLS step
        for _ in range(2):                                  #    joints pressed against a limit get no share
            held = ~wraps & (((q <= lower) & (dq < 0)) | ((q >= upper) & (dq > 0)))
            if not held.any():
                break
            J_pos[:, held] = 0.0
            dq = dls(J_pos, error)
            dq[held] = 0.0
        dq = alpha * dq
        dq *= min(1.0, max_step / np.abs(dq).max())         # 5. no joint moves more than max_step
        q = q + dq
        q[wraps & (q > upper)] -= 2 * np.pi                 #    J4 and J6 wrap by a full turn,
        q[wraps & (q < lower)] += 2 * np.pi
        q = np.clip(q, lower, upper)                        #    the other joints stop at their limits


print(compare_ik_loop(my_ik))

# %% [markdown]
# ## Step size α and damping λ
#
# One setting changed at a time, from the same start. Left: α, for the target above. Right: λ,
# for a target near the edge of the workspace, where the Jacobian is almost singular.

# %%
from armbook.demos.ik import convergence_figure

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
# * **α** sets the rate: each step removes about a fraction α of the error. The advice α = 0.1 to
#   0.6 is for bad cases, where a large step overshoots; `max_step` catches most (a deep dive).
# * **λ** costs speed where the Jacobian is small: DLS scales a direction with singular value σ by
#   σ / (σ² + λ²) instead of 1/σ. Near the edge the outward σ is small, so a large λ crawls; a
#   small λ lets steps grow near an exact singularity (chapter 7). λ = 0.02 is a compromise.
#
# ## When there is no answer
#
# A target 0.9 m in front of the shoulder is beyond reach. The solver neither raises nor
# pretends: it returns its best attempt, `success=False`, and a sentence that says why:

# %%
shoulder = solver.reach.p_world
far = solver.solve(shoulder + np.array([-0.9, 0.0, 0.0]), q0=np.zeros(6))
print("success:", far.success, "| reason:", far.reason, "| iterations:", far.iterations)
print(far.message)
print("q within the limits:", bool(np.all((far.q >= chain.lower) & (far.q <= chain.upper))),
      "| finite:", bool(np.all(np.isfinite(far.q))))
print(f"the shoulder (J2 axis) is at {shoulder} m; the reach from it is {solver.reach.radius:.4f} m = "
      + " + ".join(f"{length:.4f}" for length in solver.reach.lengths) + " m")

# %% [markdown]
# "Beyond the reach" is a proof: the distance from the shoulder (the J2 axis, which stays put
# whatever J1 does) exceeds upper arm + forearm + tool. Inside that bound the solver can only say
# what it saw. This target is reachable as a position, but with the tool pointing straight back
# at the robot; position-only succeeds, the full pose stalls:

# %%
from armbook.frames import make_transform
from armbook.so3 import rot_z

T_back = make_transform(rot_z(np.pi), [-0.45, 0.0, 0.35])  # TCP frame turned half a turn: the tool points along +X
print("position only:", solver.solve(T_back[:3, 3], q0=np.zeros(6)))
print("full pose:    ", solver.solve(T_back, q0=np.zeros(6), mode="pose"))

# %% [markdown]
# The message cannot prove this pose impossible, and says so; the closed form below can.
# (Chapter 10 reproduces the common IK failures; a deep dive maps the source chapter's
# troubleshooting table onto this solver.)
#
# ## Exercise 8.1: what the reach bound proves
#
# For each of the five targets below (world frame, m), does the reach bound *prove* that no
# configuration of arm6 gets there? Use the shoulder and the reach printed two cells above, and
# answer with five booleans (`True`: proved unreachable). The cell holds a typical first attempt;
# change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# The bound is a sphere about the shoulder (the J2 axis), not about the base: J1 turns the arm
# about a vertical axis through the shoulder, so that point never moves. Its radius is the whole
# chain from there: upper arm, forearm *and* the tool. A target inside the sphere is not proved
# reachable; the bound simply says nothing about it.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# my_answer = [bool(solver.reach.distance(p) > solver.reach.radius) for p in EXERCISE_8_1["targets"]]
# ```
#
# gives `[True, False, True, False, False]`: the first and third targets are farther than
# 0.6566 m from the shoulder at (0, 0, 0.32) m. The second is farther than that from the *base*,
# and the second and fourth are farther than upper arm plus forearm ($a + b$) from the shoulder,
# but both lie inside the bound.
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import EXERCISE_8_1, check_exercise_8_1

print("targets (m):", EXERCISE_8_1["targets"])
my_answer = [bool(np.linalg.norm(p) > 0.6566) for p in EXERCISE_8_1["targets"]]
print(check_exercise_8_1(my_answer))

# %% [markdown]
# ## Live demo: the arm follows the target
#
# Move the target with the sliders. Each move runs `solve_ik` warm-started from the current
# configuration, so the arm moves smoothly. The sphere is green when the target is reached, red
# when not; the plot shows that solve's convergence.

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
# The axes of arm6's J4, J5 and J6 meet in one point, the **wrist centre** (a spherical wrist,
# chapter 1). The wrist joints spin the tool *about* that point but never move it, so the problem
# splits in two (Pieper's method):
#
# **1. Where must the wrist centre be?** The tool centre point (TCP) sits $d_6$ from it along the
# tool's approach axis $\hat a$: $p_{wc} = p_{tcp} - d_6\,\hat a$. arm6's tool approaches along its
# **own −x axis**, $\hat a = -R_{world,tcp}\,(1, 0, 0)^\top$ (many robots use +z).
#
# **2. J1, J2, J3 put the wrist centre there.** With the wrist centre at $(x, y, z)$ in the J1
# frame, J1 turns the arm's vertical plane to face it, $q_1 = \operatorname{atan2}(-y, -x)$ ("front":
# the arm's front is link 1's −x), or half a turn round, leaning back ("back"). From the shoulder
# at $(s_x, 0, s_z)$ the wrist centre is at $u = x\cos q_1 + y \sin q_1 - s_x$, $w = z - s_z$ in that
# plane: a triangle with sides $a$ (upper arm) and $b$ (forearm). The forearm is bent: the wrist centre sits
# at $(-0.28, 0, 0.03)$ m from the elbow in the J3 frame, so $b = \sqrt{0.28^2 + 0.03^2}$ and the
# triangle's elbow angle is $\theta_2 = q_3 + \varphi$ with $\varphi = \operatorname{atan2}(-0.28, 0.03)$. The law
# of cosines, with $r^2 = u^2 + w^2$, gives it two ways (elbow up, elbow down):
#
# $$\cos\theta_2 = \frac{r^2 - a^2 - b^2}{2ab}, \qquad
#   q_2 = \operatorname{atan2}(u, w) - \operatorname{atan2}(b\sin\theta_2,\ a + b\cos\theta_2), \qquad
#   q_3 = \theta_2 - \varphi .$$
#
# **3. J4, J5, J6 supply the orientation.** With $R_{world,3}$ known, the wrist makes up the rest:
# $R_x(q_4)\,R_y(q_5)\,R_x(q_6) = R_{world,3}^\top R_{world,flange}$. The $(0,0)$ entry is $\cos q_5$, so
# $q_5 = \pm\arccos(\cdot)$ (wrist "no flip" for $q_5 < 0$, "flip" for $q_5 > 0$: our naming), and
# $q_4, q_6$ follow. The two wrist solutions are partners, $(q_4 + \pi, -q_5, q_6 + \pi)$.
#
# 2 x 2 x 2 = 8 candidates. Every length and offset is read from the model file:

# %%
print(f"shoulder (J2 axis) in the J1 frame: {analytic.p_j1_shoulder} m; J1 frame origin in the world: {analytic.T_world_j1[:3, 3]} m")
print(f"a (J2 to J3) = {analytic.a:.4f} m;  b (J3 to wrist centre) = {analytic.b:.4f} m;  φ = {np.degrees(analytic.phi):.2f} deg")
print(f"TCP in the flange frame: {analytic.p_flange_tcp} m  (d6 = {np.linalg.norm(analytic.p_flange_tcp):.3f} m along the tool axis, -X of link6)")
goal = analytic.solve(T_goal)
print(goal)
print(f"largest FK error over all solutions: {max(s.fk_error for s in goal.solutions):.1e}")
print("q_goal is solution", [k for k, s in enumerate(goal.solutions) if np.abs(s.q - q_goal).max() < 1e-9])

# %% [markdown]
# Every candidate reproduces the target under FK. Angles are moved by ±2π into a joint's range
# where possible; solutions that still break a limit are flagged, not dropped.
#
# ## Write it yourself: the wrist centre and the triangle
#
# Steps 1 and 2 as code: `my_wrist_centre` (TCP pose to $p_{wc}$) and `my_arm_angles` (the wrist
# centre in the J1 frame to the four branches $(q_1, q_2, q_3)$: front, back, each with
# $\theta_2 = \pm\arccos$), compared with the library on 200 random poses (angles modulo 2π). The
# cell is correct; break it (approach along +x, forget `s_z`, drop φ) and run it again.

# %%
from armbook.exercises.ch08_inverse_kinematics import compare_arm_angles, compare_wrist_centre

d6 = np.linalg.norm(analytic.p_flange_tcp)                  # TCP to wrist centre (m)
s_x, s_z = analytic.p_j1_shoulder[0], analytic.p_j1_shoulder[2]   # the shoulder in the J1 frame (m)
a, b, phi = analytic.a, analytic.b, analytic.phi             # upper arm, forearm (m), forearm offset angle (rad)


def my_wrist_centre(T_world_tcp):
    """p_wc = p_tcp - d6 · a, with a the tool's approach axis (arm6: the TCP frame's -x), m."""
    approach = -T_world_tcp[:3, 0]
    return T_world_tcp[:3, 3] - d6 * approach


def my_arm_angles(p_wc):
    """(q1, q2, q3) in rad for a wrist centre p_wc in the J1 frame: 4 rows, front/back x elbow ±."""
    x, y, z = p_wc
    q1_front = np.arctan2(-y, -x)                            # the arm's front (-x of link 1) faces p_wc
    rows = []
    for q1 in (q1_front, q1_front + np.pi):                  # front, back
        u = np.cos(q1) * x + np.sin(q1) * y - s_x            # p_wc in the arm's plane, from the shoulder
        w = z - s_z
        cos_theta2 = (u**2 + w**2 - a**2 - b**2) / (2 * a * b)    # law of cosines
        for theta2 in (np.arccos(cos_theta2), -np.arccos(cos_theta2)):
            q2 = np.arctan2(u, w) - np.arctan2(b * np.sin(theta2), a + b * np.cos(theta2))
            rows.append([q1, q2, theta2 - phi])
    return np.array(rows)


print(compare_wrist_centre(my_wrist_centre))
print(compare_arm_angles(my_arm_angles))

# %% [markdown]
# ## Live demo: the solutions one by one
#
# The slider draws the arm in each solution (limit breaks in red in the table); the orange
# sphere and arrow mark the target. Each wrist-flip pair (0 and 1, 2 and 3, ...) looks the same:
# the flip turns J4 and J6 by half a turn, and the wrist shapes are symmetric under it.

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
# * **wrist singularity** (J5 = 0, as at the zero pose): J4 and J6 turn about one line, so only
#   $q_4 + q_6$ is fixed; one split is returned (J4 from `q_hint`), and the reason says so.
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
# The last one is the "tool pointing back" pose: its wrist centre would lie $d_6$ beyond the TCP,
# out of the arm's reach. The iteration could only report that it was stuck; the closed form proves it.
#
# ## Choosing one solution
#
# Of the source chapter's four strategies, `select_solution` implements the three about joint
# values ("no collision" needs a collision check):
#
# * **nearest**: the smallest $\|q - q_{current}\|$, the smoothest move;
# * **within limits**: the first valid solution in a fixed branch order, a preferred configuration;
# * **least motion** (the source's "least energy"): the smallest $\sqrt{\sum_k w_k\,\Delta q_k^2}$, $w_k$
#   the mass joint $k$ swings (kg), so base joints count more. The cost is then in √kg·rad (only
#   the weights' ratios matter), and it is a *proxy* for effort, not an energy, which would need
#   each joint's inertia and the speed of the move.
#
# Nearest and least motion take only valid solutions, each angle at its nearest 2π alias (J6 at
# +300° and at −60° is the same tool roll but a very different move):

# %%
q_current = np.radians([-30.0, -20.0, 60.0, 90.0, -30.0, 200.0])
print("weights (kg swung per joint):", np.round(analytic.space.weights, 2))
for strategy in ("nearest", "within_limits", "least_motion"):
    s = select_solution(goal, q_current, strategy)
    print(f"{strategy:<14} -> {s.branch:<26} |Δq| = {np.linalg.norm(s.q - q_current):5.2f} rad, "
          f"largest joint move {np.degrees(np.abs(s.q - q_current).max()):6.1f} deg")

# %% [markdown]
# ## Exercise 8.2: the nearest solution the arm can take
#
# The arm stands at $q_{now} = (-100, 45, -10, -95, -35, 340)°$ and must reach the goal pose
# (`goal.solutions`, listed above). Which solution should "nearest" take? Work it out with numpy,
# without `select_solution`, and give its index. The cell holds a typical first attempt; change it
# and run the cell again.
#
# <details><summary>Hint</summary>
#
# Two rules from the list above: only solutions within the limits count, and J6's range of ±360°
# holds two copies of most angles: compare with the one nearer to $q_{current}$ (`s.space.nearest_alias(s.q, q_current)` gives it).
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# def distance(s):
#     return np.linalg.norm(s.space.nearest_alias(s.q, q_now) - q_now)
# my_answer = min((k for k, s in enumerate(goal.solutions) if s.within_limits),
#                 key=lambda k: distance(goal.solutions[k]))
# ```
#
# gives solution 1 (front, elbow up, flip): its J6 of −165° is also reachable as +195°, close to the
# current 340°. `select_solution(goal, q_now, "nearest")` picks the same branch.
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import check_exercise_8_2

q_now = np.radians([-100.0, 45.0, -10.0, -95.0, -35.0, 340.0])
my_answer = min(range(len(goal.solutions)), key=lambda k: np.linalg.norm(goal.solutions[k].q - q_now))
print(check_exercise_8_2(my_answer))

# %% [markdown]
# ## Exercise 8.3: restarts
#
# From a random start a pose-mode solve often stalls at a joint limit; a common remedy is to
# **restart** from another random configuration. `exercise_8_3_setup()` gives 200 poses and five
# sets of starts (`starts[k][i]`: start k of target i). How many targets does `solver.solve(T,
# q0=..., mode="pose")` reach with at most 1, 2, 3 and 5 starts? And how many poses have an
# analytic solution within the limits (the best restarts could do)? The cell holds a first
# attempt, restarts still missing; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# Attempt k of target i must start from `starts[k][i]`. Record for each target the first start
# that reached it; "at most n starts" counts the targets whose first success came at start n or
# earlier. The second question counts poses, not solutions.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# first_success = np.zeros(len(targets), dtype=int)  # the start (1, 2, ...) that first reached each target; 0: none
# for i, T in enumerate(targets):
#     for k in range(len(starts)):
#         if solver.solve(T, q0=starts[k][i], mode="pose").success:
#             first_success[i] = k + 1
#             break
# reached = {n: int(((first_success > 0) & (first_success <= n)).sum()) for n in (1, 2, 3, 5)}
# valid_poses = sum(bool(analytic.solve(T).valid) for T in targets)
# ```
#
# The counts grow with each restart and approach, but do not reach, the 200 poses that the
# analytic solver shows to have a solution within the limits (every target is the FK of an
# in-limit configuration).
#
# </details>

# %%
from armbook.exercises.ch08_inverse_kinematics import check_exercise_8_3, exercise_8_3_setup

targets, starts = exercise_8_3_setup()
n_first = sum(solver.solve(T, q0=starts[0][i], mode="pose").success for i, T in enumerate(targets))
reached = {1: n_first, 2: n_first, 3: n_first, 5: n_first}  # TODO: the restarts
valid_poses = sum(len(analytic.solve(T).valid) for T in targets)
print("reached:", reached, "| poses with a solution within the limits:", valid_poses)
print(check_exercise_8_3(reached, valid_poses))

# %% [markdown]
# ## Check yourself
#
# 1. A position-only solve returned a $q$ different from the one that produced the target. Is
#    that a bug?
# 2. What does the damping λ trade, and where do you see it in the convergence plot?
# 3. Why does a spherical wrist make a closed-form solution possible?
# 4. What is special about a pose with $q_5 = 0$, and what does the analytic solver return there?
# 5. A solution and its flipped-wrist partner $(q_4 + \pi, -q_5, q_6 + \pi)$: on arm6 (J4 ±190°,
#    J5 ±135°, J6 ±360°), why is one within the limits exactly when the other is?
# 6. The iterative solver failed on a target that passes the reach test. Name two possible reasons,
#    and a way to find out which.
#
# <details><summary>Answers</summary>
#
# 1. No. A position is 3 numbers and the arm has 6 joints: a 3-dimensional family of
#    configurations reaches it. The solver returns the one its iteration runs into from the start.
# 2. Stability against speed: a larger λ bounds the step near singular poses (never more than
#    1/(2λ) per unit error) but slows convergence wherever a singular value is comparable to λ, as
#    the right panel shows near the edge of the workspace.
# 3. The wrist joints turn the tool about a fixed point, so that point's position depends on
#    J1..J3 only. That gives a 3-joint position problem (a triangle) and then a 3-joint
#    orientation problem (Euler angles), each solvable in closed form.
# 4. J4 and J6 turn about the same line (wrist singularity): only $q_4 + q_6$ is determined. The
#    solver returns one representative split (J4 from `q_hint`) and says so in its reason.
# 5. They share J1..J3. J5's range is symmetric, so $-q_5$ is in it when $q_5$ is; J4's range is
#    wider than a full turn and J6's is two full turns, so $q_4 + \pi$ and $q_6 + \pi$ always have an
#    alias in range. So limits remove solutions in pairs, and the counts are even.
# 6. The pose may need a joint beyond its limit (in every branch, or in the branch the iteration
#    heads for), the orientation may be unreachable at that position, or the iteration was stopped
#    by a limit on the way. The analytic solver answers the first two: it lists the solutions and
#    the limits each breaks; restarting from another q tests the third.
#
# </details>
#
# ## Summary
#
# * IK can have no solution, one, or several, and a good solver reports which.
# * The Jacobian iteration (FK, error, Jacobian, DLS step, limits) works for any arm; α sets the
#   rate, λ buys stability near singularities, success is confirmed by FK.
# * A spherical wrist, as on most industrial arms, splits IK into a wrist-centre triangle and a
#   wrist Euler-angle problem: up to 8 closed-form solutions, degenerate poses flagged.
# * Choosing among solutions is a decision of its own: nearest, within limits, least motion.

# %% [markdown]
# ## Deep dive: the source chapter's troubleshooting table, in this solver
#
# *Where each of the usual remedies lives in `solve_ik` (chapter 10 reproduces the failures live); the rest of the book does not depend on it.*
#
# | symptom | usual cause | in this solver |
# |---|---|---|
# | no convergence, joints jumping about | target outside the workspace | stall detection; the message compares the distance with the reach |
# | sudden "twitch", joints spinning | near a singularity with a plain pseudo-inverse | DLS step, λ = 0.02 by default |
# | joint values beyond the limits | no clipping | clipping after every step; J4/J6 wrap by 2π |
# | position right, orientation wrong | only the position Jacobian was used | `mode="pose"` stacks $J_{pos}$ and $J_{rot}$ |
# | a stale Jacobian | kinematics not recomputed after changing qpos (chapter 3) | the arm state recomputes before every Jacobian |
# | a different answer every run | several solutions; the start decides | warm start from the current q (the default with `data`) |
# | overshoot, divergence | step size too large | α = 0.5 by default; try smaller |
# | joint commands too large | a big error met near a singular start | `max_step` limits every joint's move per iteration |

# %% [markdown]
# ## Deep dive: the step size with and without the joint-speed cap
#
# *A measurement behind the advice on α in "Step size α and damping λ"; the rest of the book does not depend on it.*
#
# 150 random reachable targets, position mode, from q = 0, for three step sizes, once with the
# default cap of 0.5 rad per joint and iteration and once without it:

# %%
alpha_targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(150, np.random.default_rng(1))]
print(f"{len(alpha_targets)} random reachable targets, position mode, from q = 0:")
for cap in (0.5, None):
    for a in (0.3, 0.5, 1.0):
        runs = [solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap) for p in alpha_targets]
        print(f"  max_step = {str(cap):<4}  α = {a}: {np.mean([r.success for r in runs]):6.1%} reached, "
              f"median {np.median([r.iterations for r in runs]):3.0f} iterations")

# %% [markdown]
# With the cap, the step size changes how fast a target is reached more than *whether* it is;
# without it, the full step α = 1 loses targets that the smaller steps still reach.
#
# ## Deep dive: the selection strategies over 500 situations
#
# *How much joint motion each selection strategy asks for on average; the rest of the book does not depend on it.*
#
# The arm at a random in-limit configuration, the next target the FK of another one, 500 times.
# "Weighted" is the least-motion cost with the weights divided by their mean (so they are
# dimensionless and the cost is in rad, comparable with $\|\Delta q\|$):

# %%
from armbook.studies.ch08_inverse_kinematics import compare_strategies

rng = np.random.default_rng(8)
Q_current, Q_next = chain.sample_q(500, rng), chain.sample_q(500, rng)
results = [analytic.solve(chain.fk(q)) for q in Q_next]
print("relative weights w_k / mean(w):", np.round(analytic.space.weights / analytic.space.weights.mean(), 2))
print(f"{'strategy':<14} {'mean |Δq|':>10} {'mean weighted':>14} {'mean largest move':>18} {'same as nearest':>16}")
for st in compare_strategies(results, Q_current):
    print(f"{st.strategy:<14} {st.mean_motion:8.2f} rad {st.mean_weighted:10.2f} rad {np.degrees(st.mean_largest):14.1f} deg "
          f"{st.agrees_with_nearest:15.0%}")

# %% [markdown]
# The fixed preferred configuration costs much more motion than either adaptive strategy: it
# ignores where the arm is. Nearest and least motion usually agree; when they differ, least
# motion accepts a little more total joint travel to move the heavy joints less.
#
# ## Deep dive: where does the iterative solver land?
#
# *A test of the source chapter's claim that the iterative solver "naturally tends to the nearest solution"; the rest of the book does not depend on it.*
#
# The claim rests on the iteration starting from the current configuration. Take 200 seeded
# reachable poses, start the iterative solver (pose mode) from a random in-limit configuration,
# and compare its answer with the analytic solution nearest that start:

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
# the analytic solutions (the "no analytic solution" row), but often not on the nearest one, and
# many random starts do not converge at all. The iteration follows the error downhill *in the
# tool's space*, and its path through joint space is not the shortest one; on the way a joint
# limit often stops it. Starting near the wanted solution (a warm start from the previous pose,
# as in the live demo) is what makes "nearest" come true in practice.
#
# ## Deep dive: how much faster is the closed form?
#
# *What the speed claim for the closed form means on this machine, in Python; the rest of the book does not depend on it.*
#
# The source chapter says the analytic solution is "orders of magnitude faster" than iteration.
# Here is what is compared: the same 100 reachable poses; the iterative solver (pose mode, from
# q = 0, defaults) returns *one* solution after a number of Jacobian steps; `SphericalWristIK.solve`
# returns *all* (up to 8) solutions, each verified by FK; `solve_batch` does the same for all 100
# poses in one vectorised call. Each time is per pose, and the summary is the median (a few
# failing iterative solves run to the stall limit and take several times longer than the rest,
# which pulls a mean up; the mean is printed too, to show it).

# %%
# NBVAL_IGNORE_OUTPUT
# why: a timing measurement, which varies from machine to machine and run to run
# (nbval 0.11 obeys only a bare marker line; the line above is the one with the reason)
import time

from armbook.ik_analytic_batch import solve_batch

poses = [chain.fk(q) for q in chain.sample_q(100, np.random.default_rng(2))]
solver.solve(poses[0], q0=np.zeros(6), mode="pose"), analytic.solve(poses[0])  # warm-up
t_iterative, t_analytic, iterative_runs = [], [], []
for T in poses:
    t0 = time.perf_counter()
    iterative_runs.append(solver.solve(T, q0=np.zeros(6), mode="pose"))
    t_iterative.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    analytic.solve(T)
    t_analytic.append(time.perf_counter() - t0)
t0 = time.perf_counter()
batch = solve_batch(analytic, np.array(poses))
t_batch = (time.perf_counter() - t0) / len(poses)
med_it, med_an = np.median(t_iterative), np.median(t_analytic)
ok = np.array([r.success for r in iterative_runs])
print(f"iterative, pose mode, one solution: median {med_it * 1e3:.3f} ms (mean {np.mean(t_iterative) * 1e3:.3f} ms), "
      f"median {np.median([r.iterations for r in iterative_runs]):.0f} iterations, {ok.mean():.0%} converged")
print(f"   converged solves: median {np.median(np.array(t_iterative)[ok]) * 1e3:.3f} ms; "
      f"failed: median {np.median(np.array(t_iterative)[~ok]) * 1e3:.3f} ms")
print(f"analytic, all solutions, one call per pose: median {med_an * 1e3:.3f} ms "
      f"-> {med_it / med_an:.1f}x faster by the medians ({np.mean(t_iterative) / np.mean(t_analytic):.1f}x by the means)")
print(f"analytic, batched ({len(poses)} poses in one call): {t_batch * 1e3:.4f} ms per pose -> {med_it / t_batch:.0f}x faster")

# %% [markdown]
# What holds of "orders of magnitude"? Per call, in this book's Python, the closed form is only a
# little faster than one iterative solve (which runs on a fast path, `armbook.ik_fast`: the same
# iterates without the allocations), although it does far less arithmetic (a
# fixed handful of square roots and arctangents per branch, against a dozen or more iterations of
# FK, Jacobian and linear solve): at these sizes both are dominated by Python's cost per call and
# per small array operation, not by the arithmetic. Only when that overhead is shared over many
# poses (the batched call) does the gap grow to an order of magnitude or more. The claim describes
# the arithmetic, which compiled code would show; in Python it holds only for the batched solver.
#
# `benchmarks/RESULTS.md` times the same single-call comparison (1,000 other poses, median per
# solve, the solvers taking turns in blocks) and finds the same: one closed-form call for all
# eight solutions costs about as much as one iterative pose solve with α = 0.5, and more than one
# with α = 1. Here the two solvers take turns on each pose and the medians are compared, as in the
# benchmark; the ratio still moves with the machine's load.
#
# ## Deep dive: how many solutions does arm6 really have?
#
# *How the joint limits thin out the 8 branches; the rest of the book does not depend on it.*
#
# "Up to 8" counts the branches of the equations. How many of them the *real* arm can use
# depends on its joint limits. Over 1,000 seeded reachable poses (FK of random in-limit
# configurations, so each has at least one valid solution):

# %%
from armbook.demos.ik import count_histogram_figure

census = [analytic.solve(chain.fk(q)) for q in chain.sample_q(1000, np.random.default_rng(4))]
counts = np.array([len(r.valid) for r in census])
histogram = np.bincount(counts, minlength=9)
print("solutions within the limits -> number of poses:")
for k, c in enumerate(histogram):
    print(f"  {k}: {c:4d}")
print(f"most: {counts.max()}, fewest: {counts.min()}, mean: {counts.mean():.2f}; odd counts: {int((counts % 2).sum())}")
count_histogram_figure(counts)

# %% [markdown]
# All eight occur, but only for a minority of the poses, and the counts are always even: the
# wrist-flip partners are within the limits together (Check yourself, question 5). Which joints
# do the removing:

# %%
broken = {name: 0 for name in analytic.space.names}
j2_back_over = 0
for r in census:
    for s in r.solutions:
        for name in s.limit_breaks:
            broken[name] += 1
        j2_back_over += s.shoulder == "back" and s.q[1] > analytic.space.upper[1]
print("joint limits (deg):", {n: (round(np.degrees(lo)), round(np.degrees(hi)))
                              for n, lo, hi in zip(analytic.space.names, analytic.space.lower, analytic.space.upper)})
print("solutions (of all 8 branches, 1,000 poses) that break each joint's limit:", broken)
print(f"of the J2 breaks, 'back' branches leaning back past J2's upper limit: {j2_back_over}")

# %% [markdown]
# J2 does most of it: a "back" branch leans the upper arm back over the top, and J2 may lean back
# only 67° (forward 155°). J3, J5 and J1 (±170°: no turret facing straight back) take the rest;
# J4 and J6, with more than a full turn each, never cost a solution.
