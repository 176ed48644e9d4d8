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
# # 4 · The workspace of a 2-link arm
#
# **Learning goals.** After this chapter you can
#
# 1. say which points a planar 2-link arm can reach, and prove it with two radii;
# 2. find both elbow configurations that reach a point, or say why there are none;
# 3. use the quick distance test for any arm, and state what it cannot tell you;
# 4. watch a real MuJoCo arm fill its own workspace.
#
# The **workspace** (工作空间) of an arm is the set of every position its tool can reach.
# For most arms it is a complicated shape. For the simplest arm that still teaches something,
# two links in a plane, it is a ring, and everything about it follows from two numbers.

# %%
import numpy as np

# Built on armbook.workspace, armbook.planar (this chapter's concept modules)
from armbook.exercises.ch04_workspace import check_exercise_4_1, check_exercise_4_2, check_exercise_4_3
from armbook.planar import fk_2link, ik_2link
from armbook.workspace import annulus_radii, quick_distance_test, reach_report

# %% [markdown]
# ## Two radii decide everything
#
# Take a shoulder at the origin, an upper link of length $L_1$ and a forearm of length $L_2$,
# both turning about the $Y$ axis so that the tip moves in the $XZ$ plane ($Z$ up). Whatever
# the joint angles, the tip is at distance $r = \sqrt{x^2 + z^2}$ from the shoulder, and the
# triangle shoulder–elbow–tip says
#
# $$|L_1 - L_2| \;\le\; r \;\le\; L_1 + L_2 .$$
#
# The upper bound is the arm stretched straight; the lower bound is the arm folded back on
# itself. Every distance in between is some elbow angle, and the shoulder can swing that
# distance to any direction. So the workspace is exactly an **annulus** (圆环): a disc of
# radius $L_1 + L_2$ with a hole of radius $|L_1 - L_2|$. With the chapter's arm,
# $L_1 = 0.3$ m and $L_2 = 0.25$ m:

# %%
L1, L2 = 0.3, 0.25
r_min, r_max = annulus_radii(L1, L2)
print(f"inner radius |L1 - L2| = {r_min:.3f} m, outer radius L1 + L2 = {r_max:.3f} m")

# %% [markdown]
# The chapter's four example points, tested against those radii. The origin is the
# interesting one: the shoulder itself is *not* reachable, because the forearm is shorter
# than the upper link and cannot fold the tip all the way back.

# %%
for p in [(0.4, 0.2), (0.6, 0.0), (0.1, 0.05), (0.0, 0.0)]:
    report = reach_report(p, L1, L2)
    print(f"{str(p):>12}: {'reachable  ' if report else 'unreachable'}  {report.reason}")

# %% [markdown]
# ## Two elbows for every inner point
#
# Inside the ring a point is reached in two ways, mirror images across the line from the
# shoulder to the point: elbow on one side ($q_2 > 0$) or on the other ($q_2 < 0$). The law
# of cosines gives $q_2$, then $q_1$ follows (see `armbook.ik.ik_2link`). Each answer is checked
# by running it forwards through `fk_2link`:

# %%
target = np.array([0.4, 0.2])
result = ik_2link(target, L1, L2)
for name, q in result.solutions.items():
    error = np.linalg.norm(fk_2link(q, L1, L2) - target)
    print(f"{name}: q = {np.degrees(q).round(2)} deg, FK error {error:.1e} m")

# %% [markdown]
# Outside the ring there is nothing to return, and the helper says so instead of inventing
# angles:

# %%
print(ik_2link((0.6, 0.0), L1, L2))

# %% [markdown]
# ## Live demo: move the point, change the links
#
# Drag `x` and `z` to move the star; it turns green inside the ring and red outside. When it
# is reachable the arm is drawn reaching it in both elbow configurations (solid and dashed).
# Change `L1` and `L2` and watch the ring: equal links close the hole completely, very unequal
# links make it large. In the exported HTML (no Python running), the two pre-rendered
# scrubbers below the demo do the same for a point moving along a line and for a growing
# forearm.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace import annulus_explorer

explorer = annulus_explorer(L1, L2, point=(0.4, 0.2))
explorer.offline("x", np.linspace(-0.9, 0.9, 37), title="Move the point along z = 0.02 m", hold={"z": 0.02})
explorer.offline("L2", np.linspace(0.05, 0.5, 19), title="Grow the forearm L2 (point fixed)")
explorer

# %% [markdown]
# (The first scrubber moves the point along the line $z = 0.02$ m, so it passes through the
# hole around the shoulder as well as beyond the outer circle.)
#
# ## The same ring from a real MuJoCo arm
#
# The file `models/planar_2link.xml` describes this arm for MuJoCo: two hinges about $Y$,
# links of 0.3 m and 0.25 m, and a `tip` site at the end. The sliders below are made from the
# model itself (the joint names and ranges come from the MJCF file; hinges are shown in
# degrees). Every tip position the arm visits is added to the trace on the right; the
# `explore` slider sweeps both joints along a raster so you can watch the ring fill in.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace import mujoco_tip_trace

tracer = mujoco_tip_trace("planar_2link")
tracer.offline("explore", np.linspace(0, 399, 41), title="Sweep the joints: the tip trace fills the ring")
tracer

# %% [markdown]
# The trace is a picture; the same claim as numbers: sample many random joint configurations,
# ask MuJoCo where the `tip` site is, and compare the smallest and largest distance with the
# two radii.

# %%
import mujoco

from armbook.models import load, site_id

model, data = load("planar_2link")
tip = site_id(model, "tip")
rng = np.random.default_rng(4)
tips = []
for q in rng.uniform(-np.pi, np.pi, size=(20_000, 2)):
    data.qpos[:2] = q
    mujoco.mj_kinematics(model, data)
    tips.append(data.site_xpos[tip].copy())
tips = np.array(tips)
radii = np.hypot(tips[:, 0], tips[:, 2])
print(f"MuJoCo tip distance over {len(radii)} random q: min {radii.min():.6f} m, max {radii.max():.6f} m")
print(f"annulus from the link lengths:            [{r_min:.6f}, {r_max:.6f}] m")
print(f"gap left: {radii.min() - r_min:.1e} m to the inner circle, {r_max - radii.max():.1e} m to the outer one")
print(f"largest |y| of the tip (it should stay in the XZ plane): {np.abs(tips[:, 1]).max():.1e} m")

# %% [markdown]
# Every sample lies inside the ring, and the samples reach both circles almost exactly, even
# though the stretched and the folded arm are single configurations ($q_2 = 0$ and
# $q_2 = \pm\pi$). The reason is the shape of $r(q_2)$: by the law of cosines
# $r^2 = L_1^2 + L_2^2 + 2 L_1 L_2 \cos q_2$, and the cosine is flat at its extremes, so a
# sample that misses the stretched pose by $\delta$ loses only about
# $\frac{L_1 L_2}{2 (L_1 + L_2)}\,\delta^2$ of reach:

# %%
for delta in (0.1, 0.01, 0.001):
    lost = r_max - np.hypot(*fk_2link([0.0, delta], L1, L2))
    print(f"q2 = {delta:<6} rad short of stretched: {lost:.2e} m of reach lost "
          f"(estimate {L1 * L2 / (2 * r_max) * delta**2:.2e} m)")

# %% [markdown]
# The edge of this workspace is easy to find by sampling. That is not true of every arm: where
# joint limits cut the workspace, its edges come from limit corners, and the 6-axis chapter
# needs many more samples to map them.
#
# ## The quick distance test, and what it cannot tell you
#
# For any serial arm there is a fast first check: if the target is farther from the base than
# all links laid end to end, no configuration can reach it. For our arm:

# %%
base = np.zeros(2)
for p in [(0.6, 0.0), (0.4, 0.2), (0.02, 0.0)]:
    print(f"{str(p):>12}: {quick_distance_test(p, base, [L1, L2])}")

# %% [markdown]
# The test only ever proves *un*reachability. Passing it means "not ruled out", nothing more:
#
# * the point $(0.02, 0)$ passes, yet it lies in the hole, which the test ignores;
# * joint limits cut pieces out of the ring (a real elbow cannot fold back a full half turn),
#   so points inside the ring can still be out of reach;
# * links can collide with each other or with the base;
# * for a 6-axis arm, offsets between the joints make "the sum of the link lengths" only an
#   upper bound, and reaching a *position* says nothing about reaching it with a given
#   *orientation*.
#
# So use it as a screen before an inverse-kinematics solve, never as a proof that the solve
# must succeed.
#
# ## Exercise 4.1: which points can it reach?
#
# This is exercise 1 of the source chapter. A 2-link arm has $L_1 = 0.3$ m and
# $L_2 = 0.25$ m. Which of the points $(0.4, 0.2)$, $(0.6, 0)$ and $(0.1, 0.05)$ can it reach?
# Write your answers as `True` (reachable) or `False`, in that order, and run the check. The
# answers below are a first guess that is not entirely right; the checker explains which one
# and why. Change them and run the cell again.
#
# <details><summary>Hint</summary>
#
# Compute $r = \sqrt{x^2 + z^2}$ for each point and compare it with the two radii
# $|L_1 - L_2| = 0.05$ m and $L_1 + L_2 = 0.55$ m.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $r = 0.447$, $0.600$ and $0.112$ m. Only the second lies outside $[0.05, 0.55]$ m:
#
# ```python
# my_answers = [True, False, True]
# ```
#
# </details>

# %%
my_answers = [True, True, True]
print(check_exercise_4_1(my_answers))

# %% [markdown]
# ## Exercise 4.2: both elbows, in degrees
#
# The same arm ($L_1 = 0.3$ m, $L_2 = 0.25$ m) should put its tip at $(x, z) = (0.2, 0.35)$ m.
# Find both elbow solutions $(q_1, q_2)$ **in degrees**, with the book's convention that an
# angle is measured from $+Z$ towards $+X$. Work them out with the law of cosines (a calculator
# or `np.arccos` and `np.arctan2` are fine; `ik_2link` is not). The first attempt below found
# one elbow and then simply flipped the sign of $q_2$ for the other: the checker says what that
# misses. Change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# $\cos q_2 = (r^2 - L_1^2 - L_2^2) / (2 L_1 L_2)$ gives $\pm q_2$. For *each* sign,
# $q_1 = \operatorname{atan2}(x, z) - \operatorname{atan2}(L_2 \sin q_2,\; L_1 + L_2 \cos q_2)$:
# the correction term changes sign with $q_2$, so the two $q_1$ differ.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $r^2 = 0.1625$ m², $\cos q_2 = 0.0667$, $q_2 = \pm 86.18°$; $\operatorname{atan2}(0.2, 0.35) = 29.74°$
# and the correction is $\pm 38.23°$ (the checker prints these steps):
#
# ```python
# x, z, L1, L2 = 0.2, 0.35, 0.3, 0.25
# q2 = np.arccos((x**2 + z**2 - L1**2 - L2**2) / (2 * L1 * L2))
# my_elbows = [np.degrees([np.arctan2(x, z) - np.arctan2(L2 * np.sin(s * q2), L1 + L2 * np.cos(s * q2)), s * q2])
#              for s in (1, -1)]          # about (-8.48, 86.18) and (67.97, -86.18)
# ```
#
# </details>

# %%
my_elbows = [(-8.5, 86.2), (-8.5, -86.2)]
print(check_exercise_4_2(my_elbows))

# %% [markdown]
# ## Exercise 4.3: the ring of a 3-link arm
#
# Add a third link: a planar arm with $L_1 = 0.3$ m, $L_2 = 0.45$ m and $L_3 = 0.1$ m, every
# hinge free to turn all the way round. What are the inner and outer radius
# $(r_{min}, r_{max})$ of its workspace, in metres? Does it have a hole at all? The first
# attempt below reused the 2-link formula for the hole; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# The outer radius is the stretched arm. For the inner one, ask when the tip can come all the
# way back to the shoulder: the links must be able to form a closed polygon, which fails only
# when one link is longer than all the others together.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $r_{max} = 0.3 + 0.45 + 0.1 = 0.85$ m. The 0.45 m link is longer than the other two together
# (0.4 m), so the tip cannot reach the shoulder: $r_{min} = 0.45 - 0.4 = 0.05$ m. In general
# $r_{min} = \max(0,\; L_{longest} - \text{sum of the others})$ (`annulus_radii_chain`).
#
# ```python
# my_ring = (0.05, 0.85)
# ```
#
# </details>

# %%
my_ring = (0.15, 0.85)
print(check_exercise_4_3(my_ring))

# %% [markdown]
# ## Check yourself
#
# 1. Why is the workspace of a 2-link arm with $L_1 = L_2$ a full disc?
# 2. How many elbow solutions reach a point *on* the outer circle, and why?
# 3. A target passes the quick distance test. Name two reasons why an IK solver may still fail.
# 4. Why do random joint samples rarely land exactly on the outer circle?
#
# <details><summary>Answers</summary>
#
# 1. The hole has radius $|L_1 - L_2| = 0$: folding the arm brings the tip back to the shoulder.
# 2. One: the outer circle needs the stretched arm, $q_2 = 0$, and there the two elbows
#    ($q_2 > 0$ and $q_2 < 0$) merge into a single configuration.
# 3. The target may be in the inner hole, cut off by joint limits, blocked by a collision, or
#    reachable in position but not in the required orientation.
# 4. The outer circle needs $q_2 = 0$ exactly: a set of measure zero in joint space.
#
# </details>
#
# ## Summary
#
# * The workspace is the set of reachable tool positions; for a planar 2-link arm it is the
#   annulus $|L_1 - L_2| \le r \le L_1 + L_2$.
# * Inside the annulus there are two solutions (the two elbows); on its edges they merge into
#   one; outside there are none, and a good helper says so instead of returning garbage.
# * MuJoCo's model of the same arm agrees: its tip never leaves the ring.
# * "Farther than all links end to end" proves a target unreachable; being closer proves
#   nothing. Real arms add joint limits, collisions and orientation, which later chapters
#   bring in with the 6-axis arm.
