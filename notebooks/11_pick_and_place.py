# ---
# jupyter:
#   jupytext:
#     cell_metadata_filter: -all
#     formats: ipynb,py:percent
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
# # 11 · Pick and place
#
# **Learning goals.** After this chapter you can
#
# 1. derive the key poses of a pick and place (pre-grasp, grasp, lift, carry, pre-place, place,
#    retreat) from where the block is and where it must go;
# 2. choose one inverse-kinematics answer for each key pose, and explain why poses joined by a
#    straight line must share one arm branch;
# 3. build a path from straight tool lines (position on a line, rotation by slerp) and joint-space
#    moves, timed so that it starts and stops gently;
# 4. read a planned path through its joint angles, tool speed, σ_min and distance to the limits;
# 5. run the plan on MuJoCo's physics, where servos, contacts and friction do the work, and tell
#    a good run from a bad one by its measured numbers.
#
# Everything so far was kinematics: joint values written into `qpos` and the poses read back.
# This chapter puts the pieces together on a task that needs all of them. The scene is the one you
# met in chapter 1: arm6 with its two-finger gripper and a 4 cm block on the table. The arm will
# plan with chapter 8's solvers, steer clear of chapter 7's singularities, use chapter 9's
# null-space bias where it can, and then *do* the task on physics: the fingers squeeze the block,
# friction carries it, gravity puts it down. Nothing is teleported.

# %%
import math

import numpy as np

# Built on armbook.grasp, armbook.trajectory, armbook.motion_plan, armbook.physics (this chapter's concept modules)
from armbook.arm import ArmState
from armbook.grasp import BLOCK_HALF, GRASP_ABOVE_CENTRE, BlockTask, grasp_yaws, key_poses, top_down_rotation
from armbook.motion_plan import SIGMA_MIN_SAFE, PickPlacePlanner, path_profile
from armbook.physics import GRASP_SETTINGS, Simulation, hold_interval
from armbook.trajectory import PEAK_SPEED_FACTOR, minimum_jerk, pose_line

sim = Simulation.load()          # arm6 with the contact settings a grasp needs (see below)
model = sim.model
arm = ArmState(model)            # the chain j1..j6 to the site end_effector, with its own MjData
arm.go_to_keyframe("home")       # the pose of chapter 1's explorer; the arm starts every task here
planner = PickPlacePlanner(arm)  # closed-form IK, the DLS solver and the limits of this arm
print(f"nq = {model.nq}, nv = {model.nv}, nu = {model.nu} (actuators: "
      f"{', '.join(model.actuator(k).name for k in range(model.nu))})")

# %% [markdown]
# The state has fifteen numbers: six arm joints, two finger slides and the block's free joint
# (three for its position, four for its quaternion), with one velocity fewer for the quaternion.
# Eight position servos drive the arm and the fingers. A position servo pushes its joint towards a
# commanded value `ctrl` with a spring of stiffness `kp`; the arm's links are gravity-compensated
# (`gravcomp="1"`), so a servo holds a pose without sagging. We never write `qpos` during a run:
# we only set `ctrl` and let `mj_step` move the world.

# %% [markdown]
# ## Key poses from the block's pose
#
# The tool of arm6 points along $-x$ of its TCP frame, and the fingers close along $\pm y$. To grasp
# a block from above, the tool points straight down and the fingers face two sides of the block:
#
# $$R_{world,tcp}(\psi) = \begin{bmatrix} 0 & \cos\psi & -\sin\psi \\ 0 & \sin\psi & \cos\psi \\ 1 & 0 & 0 \end{bmatrix},$$
#
# with $\psi$ the block's yaw. The columns are the TCP's axes in world coordinates: $x$ points up
# (so the tool, $-x$, points down), $y$ is the closing direction, and $z = x \times y$. A cube looks
# the same every quarter turn, so $\psi$, $\psi \pm 90°$ and $\psi + 180°$ grip it equally well;
# for the arm they are four different tool rolls, and the planner may pick the one its joints like best.
#
# The key poses stack up above the block and above the place target:

# %%
task = BlockTask(block_xy=(-0.30, 0.15), block_yaw=math.radians(20.0), place_xy=(-0.10, -0.38))
poses = key_poses(task, grasp_yaw=task.block_yaw, place_yaw=0.0)
for name, T in poses.items():
    tool = -T[:3, 0] + 0.0  # the direction the tool points (+ 0.0: no "-0")
    print(f"{name:<10} TCP at ({T[0, 3]:+.3f}, {T[1, 3]:+.3f}, {T[2, 3]:.3f}) m, tool pointing ({tool[0]:+.0f}, {tool[1]:+.0f}, {tool[2]:+.0f})")
print(f"the four grasp yaws for a block at 20 deg: {np.round(np.degrees(grasp_yaws(task.block_yaw)), 1)} deg")

# %% [markdown]
# The grasp height is not the block's centre. The TCP sits between the finger pads, half a pad
# length above their tips, so the planner grasps the block a little above its centre, and the tips
# stop just short of the table (exercise 11.1 asks you to work out how far). Approach and lift are
# vertical: the gripper comes down over the block open, and leaves straight up with it.
#
# ## One configuration for each key pose
#
# Chapter 8's closed form gives every answer for a pose of this spherical-wrist arm. For the
# pre-grasp pose:

# %%
answers = planner.ik.solve(poses["pre_grasp"])
print(answers)

# %% [markdown]
# The planner keeps only answers that chapter 8's rule allows: **within the joint limits**,
# **away from singularities** (σ_min of the 6 × 6 Jacobian of chapter 7 at least `SIGMA_MIN_SAFE`),
# and **nearest** to the configuration the arm comes from.
#
# One more rule comes from the path itself. Pre-grasp, grasp and lift are joined by straight
# lines, and so are carry, pre-place, place and retreat. A straight line of the tool is followed by
# small continuous joint changes; it cannot take the arm from "elbow up" to "elbow down" on the way,
# since every configuration between them is a different tool pose (the branches meet only at a
# singularity). So the poses of one such group must all be solved on **one branch**. The planner
# tries every branch, and each of the four grasp yaws, and keeps the combination that moves the
# joints least:

# %%
plan = planner.plan(task)
print(plan.message)
print(f"σ_min must be at least {SIGMA_MIN_SAFE}; grasp yaw {math.degrees(plan.grasp_yaw):.0f} deg, "
      f"place yaw {math.degrees(plan.place_yaw):.0f} deg")
for name, q in plan.key_q.items():
    print(f"  {name:<10} q = {np.round(np.degrees(q), 1)} deg, σ_min = {planner.sigma_min_at(q):.3f}")

# %% [markdown]
# ## Straight lines and one long move
#
# Between the key configurations the planner builds two kinds of motion.
#
# **Straight lines** for the approach, the lift and the descent, where the tool must not swing
# sideways into the block. The position runs along the line, $p(s) = p_a + s\,(p_b - p_a)$, and the
# rotation turns about one fixed axis at a steady rate, the *slerp* on SO(3),
#
# $$R(s) = R_a \exp\!\big(s \log(R_a^\top R_b)\big),$$
#
# built from the SO(3) log and exp of chapter 2. Each line is cut into waypoints, and chapter 8's
# DLS solver tracks them one after the other, each solve starting from the previous answer, with
# chapter 9's projected centring bias added to every step: $\Delta q = \Delta q_{DLS} + N b$.
#
# **A joint-space move** for the long carry from above the block to above the target:
# $q(s) = q_a + s\,(q_b - q_a)$, every joint arriving at once. The tool's own path is then a curve,
# which is fine high above the table, and the move needs no IK at all.
#
# Both are timed by the **minimum-jerk** profile $s(\tau) = 10\tau^3 - 15\tau^4 + 6\tau^5$,
# $\tau = t/D$: it starts and ends at rest with zero acceleration, so the servos are never asked for
# a sudden jump, and the block in the gripper is not shaken loose. Its peak speed is 15/8 of the
# average, which sets each segment's duration from a speed limit:

# %%
tau = np.linspace(0.0, 1.0, 5)
print("s(τ) at τ = 0, 0.25, 0.5, 0.75, 1:", np.round(minimum_jerk(tau), 4))
print(f"peak speed / average speed = {PEAK_SPEED_FACTOR}")
for seg in plan.segments:
    print(f"  {seg.name:<13} {seg.kind:<6} {seg.t[0]:5.2f} .. {seg.t[-1]:5.2f} s")

# %% [markdown]
# What does the centring bias do on these lines? Chapter 9 projected the bias onto the null space
# of the task, $N = I - J^+J$, so that it moves the joints without moving the tool. Here the task is
# the whole pose, six numbers, and arm6 has six joints: away from singularities $J$ is square and
# invertible, and its null space is empty. Measured along every waypoint of the plan:

# %%
from armbook.studies.ch11_pick_and_place import nullspace_bias

b_max, nb_max = nullspace_bias(planner, plan)
print(f"largest |b| = {b_max:.3f} rad, largest |N b| = {nb_max:.1e} rad")

# %% [markdown]
# The bias is there, but its projection is zero up to round-off: a 6-D pose on six joints leaves
# no spare motion to centre the joints with. The source chapter's project adds the same bias
# (`IK_CENTER_BIAS = 0.05`) for this arm; measured, it cannot act. It would, if the task were the
# position alone (three spare joints) or the arm had a seventh joint. What keeps the joints away
# from their limits here is the choice of branch and of grasp yaw.

# %% [markdown]
# ## The path, plotted
#
# Before anything moves, the plan can be read. Four panels along time: the joint angles, the tool's
# speed, σ_min (chapter 7's distance from a singularity) and the limit margin, the closest joint's
# distance to a limit as a fraction of its range (0 at a limit, 0.5 in the middle).

# %%
from armbook.demos.pick_place import path_plots

profile = path_profile(planner, plan)
print(f"peak tool speed {profile.tool_speed.max():.2f} m/s, smallest σ_min {profile.sigma_min.min():.3f}, "
      f"smallest limit margin {profile.limit_margin.min():.2f}")
path_plots(profile)

# %% [markdown]
# The tool is fastest in the two joint-space moves and slow on the straight lines, where it creeps
# down onto the block and onto the target. σ_min stays clear of zero all the way: no singularity is
# crossed, so no DLS step ever had to trade accuracy for a bounded step.
#
# ## Running it on physics
#
# Now the plan becomes commands. At every physics step of 2 ms the six arm servos get the planned
# $q$ and the two finger servos the planned opening; `mj_step` does the rest. A position servo lags
# a little behind a moving command, and the fingers stop where the block stops them, so what
# happens is measured, not assumed: where the block ends, how far it tilts, and how far it slips
# in the gripper while it is held (its centre seen from the TCP frame, against where it sat when
# the fingers had closed).
#
# Two contact settings keep the grasp steady at this time step on a CPU: elliptic friction cones
# with `impratio` 10, which stop the block from creeping through the fingers, and a stiffer contact
# (`solref` 0.004 s instead of MuJoCo's 0.02 s) on the pads and the block. A deep dive below
# compares them with the defaults.

# %%
print("contact settings:", GRASP_SETTINGS)
result = sim.run(plan, arm.q)
print(result.message)
print(f"simulated {result.sim_seconds:.1f} s at {1000 * result.wall_seconds / result.sim_seconds:.1f} ms per simulated second")

# %% [markdown]
# Where does the placement error come from? Compare the TCP with its plan, and the block with the
# TCP, at the moment the fingers start to open:

# %%
t_closed, t_open = hold_interval(plan)
k_closed, k_open = np.searchsorted(result.t, [t_closed, t_open])
p_place_tcp = key_poses(task, plan.grasp_yaw, plan.place_yaw)["place"][:3, 3]
print(f"TCP from its planned place pose:     {1000 * np.linalg.norm(result.p_tcp[k_open] - p_place_tcp):.1f} mm")
print(f"block from its target, as it opens:  {1000 * np.linalg.norm(result.p_block[k_open] - task.place_centre):.1f} mm")
print(f"block moved in the gripper meanwhile: {1000 * result.max_slip:.1f} mm at most")

# %% [markdown]
# The servos bring the TCP close to its plan; most of the error is the block itself, which sat
# slightly off the TCP when the fingers closed and crept a little while it was swung round. The
# slip limit of 5 mm is the chapter's line between a held block and a lost one.
#
# ## The panel
#
# Move the block and the target. Each change plans the task again and runs it on physics (about
# half a second); the time slider shows the recorded run at any instant, the play button steps
# through it, and the plots follow with a cursor. A task the arm cannot do is refused with the
# reason, before anything moves.

# %%
from armbook.demos.pick_place import pick_place_panel

pick_place_panel(task)

# %% [markdown]
# ## Honest failures
#
# A planner that only works on good inputs is not finished. Three ways the task can go wrong, each
# caught and said with its numbers.
#
# **Out of reach.** A block 0.65 m out from the base: the wrist centre would have to be further from
# the shoulder than upper arm and forearm together.

# %%
far = BlockTask(block_xy=(-0.65, 0.20), block_yaw=0.0, place_xy=(-0.10, -0.38))
print(planner.plan(far).message)

# %% [markdown]
# **Behind the arm.** J1 turns ±170°, so the arm's front cannot face the last 20° behind it. There
# only the "back" branch could reach, leaning over backwards, and it needs more of J2 than J2 has:

# %%
behind = BlockTask(block_xy=(0.35, 0.01), block_yaw=0.0, place_xy=(-0.10, -0.38))
print(planner.plan(behind).message)

# %% [markdown]
# **A grasp that slips.** The plan is fine, but the fingers are slippery: with the friction of the
# pads and the block lowered from 1.5 to 0.05, the squeeze of the fingers no longer holds the weight
# while the arm lifts.

# %%
slippery = Simulation.load()
for geom in GRASP_SETTINGS["geoms"]:
    slippery.model.geom(geom).friction[0] = 0.05
print(slippery.run(plan, arm.q).message)

# %% [markdown]
# ## Exercise 11.1: the grasp height
#
# The block sits on the table and the gripper comes straight down over it. At what world height
# $z$ (m) must the TCP stop so that the tips of the finger pads end 5 mm above the table? Read the
# pad's size from the model (`model.geom("finger_left_pad").size`: half sizes in m, the first one along
# the tool) instead of the XML comment, and give $z$ in metres. The cell holds a typical first attempt;
# change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# The TCP site sits between the two pads, halfway along them, so the tips reach half a pad
# length beyond the TCP. The block's own height does not enter: the fingers hang down beside the
# block, so the tips are measured from the table.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# pad = model.geom("finger_left_pad")
# my_z = 0.005 + pad.size[0]      # clearance + half the pad length along the tool
# ```
#
# gives $z$ = 0.005 + 0.025 = 0.030 m, 10 mm above the block's centre (0.020 m). It is the height
# `key_poses(task, ...)["grasp"]` uses: `GRASP_ABOVE_CENTRE` = 0.01 m above the centre is the
# same statement.
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import check_exercise_11_1

my_z = BLOCK_HALF  # grasp the block at its middle
print(check_exercise_11_1(my_z))

# %% [markdown]
# ## Exercise 11.2: a branch that clears the cable tray
#
# A cable tray hangs over the work area. Its underside is 0.33 m above the table; with the 5 cm
# radius of the elbow housing, the elbow point (the J3 axis) and the wrist centre must stay at or
# below the tray's **clearance**, 0.28 m (the cell prints it). The arm must reach the pre-grasp pose
# above a block at (-0.30, -0.20) m. The analytic solver of chapter 8 lists its eight solutions;
# which one can the arm take under the tray? Give its index in `result.solutions`.
#
# <details><summary>Hint</summary>
#
# Two tests per solution: `s.within_limits`, and the elbow's height. For the height, put the
# solution into an `ArmState` of its own (`probe.update(s.q)`) and read the J3 row of
# `probe.joint_anchors()` (z is its last entry). Why is the wrist centre at the same height for all eight?
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# probe = ArmState(model)  # a second arm state: the chapter's `arm` stays at home
# j3 = probe.names.index("j3")
#
# def elbow_height(s):
#     probe.update(s.q)
#     return probe.joint_anchors()[j3, 2]
#
# my_answer = next(k for k, s in enumerate(result.solutions)
#                  if s.within_limits and elbow_height(s) <= clearance)
# ```
#
# gives solution 2 (front, elbow down, no flip); its twin 3 (flip) is right as well. Both
# elbow-up solutions of either shoulder (0, 1, 4, 5) put the elbow at 0.47 m, 0.19 m above the
# clearance; the back, elbow-down solutions 6 and 7 keep the elbow low (0.09 m) but break J2's
# limit. The wrist centre (0.225 m) is the same for all eight: the pose alone fixes it, 0.115 m
# above the TCP along the tool.
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import check_exercise_11_2, exercise_11_2_pose, exercise_11_2_tray

result = planner.ik.solve(exercise_11_2_pose())  # chapter 8's closed form, as above
print(result)
clearance = exercise_11_2_tray()["clearance"]
print(f"the tray's clearance: {clearance:.2f} m")

my_answer = next(k for k, s in enumerate(result.solutions) if s.within_limits)  # the first one the arm can take
print(check_exercise_11_2(my_answer))

# %% [markdown]
# ## Exercise 11.3: a raised platform
#
# The block starts where the model puts it, (-0.35, 0) m, and must go onto a platform 20 cm high
# whose top is centred at (0, -0.40) m. Write the `BlockTask` for it and say which elbow ("up" or
# "down") the place configuration must use. On the table, this place could be reached with either
# elbow; on the platform, can it still? Plan it with `PickPlacePlanner` and look at the analytic
# solutions of the carry, pre-place and place poses (`key_poses`).
#
# <details><summary>Hint</summary>
#
# `place_height` is the height of the surface the block stands on: `BlockTask` adds the half block
# itself (`task.place_centre`). The place, the pre-place above it, the carry pose and the retreat
# are joined by straight lines, so the planner needs **one** branch that works for all of them.
#
# </details>
#
# <details><summary>Solution</summary>
#
# ```python
# my_task = BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"],
#                     place_height=e["platform_height"])          # 0.20 m, the platform's top
# my_elbow = "up"
# print(planner.plan(my_task).message)                            # place on the front, elbow up, no flip branch
# ```
#
# On the platform the elbow-down solutions of the carry and pre-place poses need J5 at −140° and
# −137°, outside its ±135° (the back shoulder's also break J2). The place pose alone would still
# allow elbow down (J5 = −128°), but the straight descent cannot switch branches on the way. On
# the table both elbows work and the planner takes elbow up because it moves the joints least; the
# platform takes the other choice away.
#
# </details>

# %%
from armbook.exercises.ch11_pick_and_place import EXERCISE_11_3, check_exercise_11_3

e = EXERCISE_11_3
my_task = BlockTask(e["block_xy"], e["block_yaw"], e["place_xy"], e["place_yaw"],
                    place_height=e["platform_height"] + BLOCK_HALF)  # where the block's centre ends up
my_elbow = "down"  # a raised target: the elbow has to change
print(check_exercise_11_3(my_task, my_elbow))


# %% [markdown]
# ## Check yourself
#
# 1. Why does the planner solve the pre-grasp, the grasp and the lift on one arm branch?
# 2. The carry is a joint-space move, the approach a straight line. Why not the other way round?
# 3. Why is the minimum-jerk profile a better timing than a constant speed for a servo-driven arm
#    that holds a block?
# 4. The centring bias is added to every tracking step, yet it changes nothing. Why, and when
#    would it start to matter?
# 5. The plan is exact, yet the block ends a few millimetres off. Where does the error come from?
# 6. What does a refused plan tell you that a failed run does not?
#
# <details><summary>Answers</summary>
#
# 1. They are joined by straight tool lines, which the joints follow continuously; two branches
#    meet only at a singularity, so a line cannot switch branch on the way.
# 2. The approach must not swing the fingers into the block, so the tool's path matters there; high
#    above the table only the ends matter, and a joint-space move needs no IK and never meets a
#    singularity between two good configurations by surprise of the tool path.
# 3. It starts and stops with zero speed and acceleration: no jump in the command, so the servos do
#    not jerk, and the inertial forces on the held block stay small.
# 4. The task is the full pose (6 rows) on 6 joints: away from singularities $J$ is invertible and
#    $N = I - J^+J = 0$. With a position-only task, or a seventh joint, $N$ would keep some spare
#    motion for the bias.
# 5. From the servos: a position servo needs a small offset from its command to push, and it lags
#    behind a moving command; the contact is soft, too. The plan itself is exact to the IK tolerance.
# 6. Which key pose is impossible and why (reach, a joint limit, a singularity), before anything
#    moved; a failed run only shows that something went wrong on the way (a slip, a collision).
#
# </details>
#
# ## Summary
#
# * A pick and place is seven key poses stacked above the block and the target; a top-down grasp
#   points the tool down and turns the fingers to the block's faces (four equivalent yaws for a cube).
# * Each key pose gets one closed-form answer: within the limits, away from singularities, nearest
#   to where the arm comes from; poses joined by straight lines share one branch.
# * Straight lines (position on a line, rotation by slerp) are tracked by DLS waypoint by waypoint;
#   the long carry is a joint-space move. Minimum-jerk timing starts and stops every segment gently.
# * On six joints a full-pose task leaves no null space: the projected centring bias measures zero.
# * On physics the servos, contacts and friction do the work; the run is judged by measured numbers
#   (placement error, tilt, slip in the gripper, joint ranges), and every failure is said with them.

# %% [markdown]
# ## Deep dive: how reliable is it?
#
# *Many seeded tasks over the table area, planned and run on physics; the rest of the book does not
# depend on it.*
#
# The block and the target are drawn uniformly over a ring around the base, at any direction the
# arm's front can face (J1's range less a 2° margin; beyond it lies the corner behind the arm that
# the second failure above showed), with random yaws:

# %%
from armbook.studies.ch11_pick_and_place import TABLE_RING, run_tasks, summarise, table_tasks, table_turn

runs = run_tasks(table_tasks(20, seed=0))
print(f"ring {TABLE_RING[0]}..{TABLE_RING[1]} m, up to {math.degrees(table_turn()):.0f} deg round from the front")
for key, value in summarise(runs).items():
    print(f"  {key:<34} {value:.1f}" if isinstance(value, float) else f"  {key:<34} {value}")
for run in runs:
    if not run.result.ok:
        print("  not placed:", run.result.message)

# %% [markdown]
# ## Deep dive: why these contact settings?
#
# *The same task under MuJoCo's default contact settings and three variations; nothing later
# depends on it.*
#
# The grasp is held by friction alone, so the contact model decides how much the block creeps
# through the fingers while the arm swings it round. The largest slip in the gripper, per setting:

# %%
from armbook.studies.ch11_pick_and_place import contact_study

study = contact_study(task)
for name, run in study:
    print(f"  {name:<52} slip {run.max_slip * 1000:4.1f} mm, placed {run.placement_error * 1000:4.1f} mm off, "
          f"{'ok' if run.ok else 'FAILED'}")
print(f"MuJoCo's default solref slips {study[1][1].max_slip / study[0][1].max_slip:.1f} times as far as the chapter's settings")

# %% [markdown]
# With MuJoCo's default `solref` the contact is soft: the pads sink into the block and the block
# creeps while the arm accelerates, up to about the slip limit. The stiffer contact is what keeps it
# in place; neither the noslip solver nor a halved time step does that on their own, and the
# pyramidal cone slips about as little as the elliptic one in this task.
