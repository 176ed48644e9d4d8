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
# # 5 · The workspace of the 6-axis arm
#
# **Learning goals.** After this chapter you can
#
# 1. name the four things that make a real arm's workspace more than a ring: joint limits,
#    link offsets, self-collision and orientation;
# 2. map a 6-axis workspace by pushing millions of joint configurations through batched
#    forward kinematics, and read slices of the point cloud;
# 3. say how tight the quick distance test is for this arm, and from which point to apply it;
# 4. say why "no sample landed here" is not "unreachable", and what the floor and the tool's
#    orientation take away.
#
# Chapter 4 ended with a ring: two links in a plane reach exactly the annulus
# $|L_1 - L_2| \le r \le L_1 + L_2$. The source chapter then warns that a real 6-axis arm is
# not so tidy. Its workspace is drawn as a "deformed potato" (变形的土豆) with holes inside,
# where joint limits forbid some angles, and a ragged, saw-toothed outer edge, where different
# combinations of limits meet. This chapter measures whether our arm looks like that.
#
# The arm is `models/arm6.xml`, built from the source chapter's parameters (a 0.26 m upper arm,
# a wrist centre at $(-0.28, 0, 0.03)$ m from the elbow, and the J2 and J3 limits below); it is
# **not** the manufacturer's CAD model. The values the chapter does not give (pedestal height,
# the other limits, the tool length) are plausible choices, documented in the model file.

# %%
import numpy as np

import armbook  # noqa: F401  (chooses the GL backend before mujoco is imported)
# Built on armbook.workspace6 (this chapter's concept module)
from armbook.exercises.ch05_workspace_6axis import check_exercise_5_1, check_exercise_5_2
from armbook.fk import KinematicChain, fk_mujoco
from armbook.models import load
from armbook.studies.ch05_workspace_6axis import angle_to_radial_deg, collision_flags
from armbook.workspace import quick_distance_test, reach_bound
from armbook.workspace6 import expected_in_limit_fraction, reach_statistics, sample_workspace

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
for j in chain.joints:
    print(f"{j.name}: {np.degrees(j.lower):7.1f} .. {np.degrees(j.upper):6.1f} deg")

# %% [markdown]
# ## Why the workspace is not a ring
#
# Four things separate a real arm from chapter 4's two sticks:
#
# * **Joint limits.** No joint turns freely. On this arm J2 (the shoulder) goes from
#   $-155°$ to $+67°$ and J3 (the elbow) from $-63°$ to $+193°$, the chapter's values. Cables,
#   motors and the arm's own shape set such limits.
# * **Link offsets.** The links are not a straight chain of sticks: the wrist centre sits
#   3 cm off the forearm's line, and a 0.115 m tool hangs beyond it. "The sum of the link
#   lengths" has to be read off the geometry.
# * **Self-collision.** The arm can fold into itself or its pedestal, and it stands on a floor.
# * **Orientation.** Reaching a *position* is not the same as reaching it with the tool pointing
#   the way a task needs.
#
# Start with the geometry, read from the model. The shoulder (the J2 axis) is 0.32 m above the
# floor and J1 passes through it, so every distance below is measured from this point.

# %%
bound = reach_bound(model, "end_effector")  # the shoulder and the fixed distances after it, read from the model
p_shoulder = bound.p_world
upper_arm, forearm, tool = bound.lengths
reach_radius = bound.radius
print(f"shoulder (J2 axis) at {p_shoulder} m")
print(f"upper arm {upper_arm:.3f} m + forearm |(-0.28, 0, 0.03)| = {forearm:.4f} m + tool {tool:.3f} m "
      f"= {reach_radius:.4f} m")

# %% [markdown]
# That sum, 0.6566 m, is the radius of the quick distance test's sphere around the shoulder:
# no configuration can put the tool farther away.
#
# ## Sampling the workspace, fairly
#
# There is no formula for this arm's workspace, so we map it: draw joint configurations at
# random, compute the tool position of each with chapter 3's forward kinematics in its batched
# form (`KinematicChain.fk_batch`, millions of configurations in seconds), and look at the cloud.
#
# We want two clouds, the real arm with its joint limits and the same arm with every hinge free
# to turn all the way round, sampled *equally densely in joint space* so that they can be
# compared. So we draw every hinge uniform over a full turn and call a configuration "in
# limits" when each angle, shifted by whole turns into its joint's range, fits inside it. The
# in-limit configurations are then uniform over the ranges, and their tool positions are a
# subset of the no-limit cloud. The share that fits is the product of each joint's share of a
# full turn (a joint that can turn a full turn or more accepts every angle): about 31 %, so
# 3.3 million draws give just over a million in-limit ones.

# %%
samples = sample_workspace(chain, 3_300_000, seed=5)
print(f"{samples.n:,} configurations without limits, {samples.n_limited:,} of them inside every joint range")
print(f"in-limit fraction {samples.n_limited / samples.n:.4f} "
      f"(expected from the ranges: {expected_in_limit_fraction(chain):.4f})")

# %% [markdown]
# The in-limit configurations go through the batched FK once more, with the tool orientation
# as well (needed below). Two checks keep the numbers honest: the two FK passes agree, and so
# does MuJoCo's own `mj_kinematics` on 200 random in-limit samples.

# %%
q_limited = samples.q_limited
p_limited, R_limited = chain.fk_batch(q_limited, with_rotation=True)
print(f"largest difference between the two FK passes: {np.abs(p_limited - samples.p_limited).max() < 1e-12} "
      "(below 1e-12 m)")
rng = np.random.default_rng(55)
worst = max(np.abs(fk_mujoco(model, data, chain, q_limited[k])[:3, 3] - p_limited[k]).max()
            for k in rng.choice(len(q_limited), 200, replace=False))
print(f"batched FK vs mj_kinematics on 200 samples: worst error below 1e-12 m: {worst < 1e-12}")

# %% [markdown]
# ## Reach: the quick distance sphere is tight
#
# How far from the shoulder does the tool get, with and without limits?

# %%
stats_limited = reach_statistics(p_limited, p_shoulder, radius=reach_radius)
stats_free = reach_statistics(samples.p_world, p_shoulder, radius=reach_radius)
print("with limits:   ", stats_limited)
print("without limits:", stats_free)
print(f"sampled maximum reach falls {1e6 * (reach_radius - stats_limited.r_max):.0f} µm short of the bound "
      f"(with limits) and {1e6 * (reach_radius - stats_free.r_max):.0f} µm (without)")

# %% [markdown]
# Every sample lies inside the sphere (the fraction is exactly 1, as it must be), and the
# farthest come within a few micrometres of its surface: the bound is attained. Stretch the
# arm: turn the elbow until the forearm's offset vector points straight up,
# $q_3 = \operatorname{atan2}(0.28, 0.03)$, and tilt the wrist by the small remaining angle so
# that the tool continues the line, $q_5 = 90° - q_3$. J2 = 0 and both angles are in range:

# %%
q3 = np.arctan2(-model.body("link4").pos[0], model.body("link4").pos[2])
q_stretched = np.array([0.0, 0.0, q3, 0.0, np.pi / 2 - q3, 0.0])
p_top = chain.fk(q_stretched)[:3, 3]
print(f"q3 = {np.degrees(q3):.2f} deg, q5 = {np.degrees(np.pi / 2 - q3):.2f} deg -> tool at {p_top.round(4)} m")
print(f"distance from the shoulder {np.linalg.norm(p_top - p_shoulder):.6f} m = bound {reach_radius:.6f} m")

# %% [markdown]
# So, measured from the shoulder, the quick distance test is as tight as a sphere can be. The
# point you measure from matters, though. The source chapter writes the test with the *base*
# position. Measured from the floor under the arm, the links add up to 0.32 m more and the test
# becomes much weaker: a point on the floor 0.9 m away passes it, while the arm cannot even
# reach 0.6 m along the floor.

# %%
p_floor_point = np.array([-0.9, 0.0, 0.0])
base = np.zeros(3)
print("from the floor origin:", quick_distance_test(p_floor_point, base, [p_shoulder[2], upper_arm, forearm, tool]))
print("from the shoulder:    ", quick_distance_test(p_floor_point, p_shoulder, [upper_arm, forearm, tool]))
on_floor = np.abs(p_limited[:, 2]) < 0.01
print(f"farthest in-limit sample within 1 cm of the floor: {np.hypot(*p_limited[on_floor, :2].T).max():.3f} m "
      f"from the J1 axis (the sphere allows {np.sqrt(reach_radius**2 - (p_shoulder[2] - 0.01)**2):.3f} m at z = 1 cm)")

# %% [markdown]
# Use the point where the first axes meet (here the shoulder, since J1 and J2 intersect) as
# the test's centre, and the links beyond it as its lengths.
#
# ## Slices through the cloud
#
# A million points are hard to look at, so we cut thin slabs out of the cloud and count the
# points in 2 cm cells: first the vertical plane through the arm, $|y| < 2$ cm, then the
# horizontal one at the shoulder height, $|z - 0.32| < 2$ cm. Colour is the tool position's
# probability density (how often a random configuration lands in a cell, per volume; empty
# cells are white). The dashed circle is the quick distance sphere, the grey line the floor,
# the cross the shoulder.

# %%
from armbook.demos.workspace6 import slice_pair_figure

slice_pair_figure(p_limited, samples.p_world, ("x", "z"), 0.0, 0.02, p_shoulder, reach_radius)

# %%
slice_pair_figure(p_limited, samples.p_world, ("x", "y"), p_shoulder[2], 0.02, p_shoulder, reach_radius)

# %% [markdown]
# What the slices show:
#
# * **Both clouds fill almost the whole sphere.** The density varies a lot, but that is the
#   sampling, not reachability: points pile up along the vertical J1 axis, and without limits
#   the folded arm piles them up around the shoulder. Isolated white specks inside the limited
#   cloud are cells no sample happened to hit.
# * **A small hole at the shoulder** with limits (white, around the cross): the elbow cannot
#   fold back far enough. This is the chapter's inner hole, a few centimetres across.
# * **A notch behind the arm** (at $+x$, best seen in the horizontal slice): J1 stops at
#   $\pm 170°$, so the arm can reach into the 20° gap behind it only by leaning back, and J2
#   allows only $+67°$ of that.
#
# Is a white cell a hole or a gap in the sampling? The deep dives after the Summary measure
# it: with 3 million more samples most such cells fill in (**"no sample landed here" is not
# "unreachable"**), and the limits remove 0.24 % of the ball. Only 1.6 % of the directions
# fall more than 1 cm short of the sphere, and the source chapter's potato shows at the wrist
# centre, not at the tool.

# %% [markdown]
# ## Orientation: reachable, but not every way
#
# Near the edge of the workspace the arm must be almost stretched, so the tool cannot point
# anywhere it likes. Measure the angle between the tool axis ($-x$ of the tool frame) and the
# direction straight away from the shoulder, in shells of distance:

# %%
tool_axis = -R_limited[:, :, 0]
angle = angle_to_radial_deg(p_limited, tool_axis, p_shoulder)
r_limited = np.linalg.norm(p_limited - p_shoulder, axis=1)
for lo, hi in [(0.1, 0.3), (0.3, 0.5), (0.5, 0.6), (0.6, 0.64), (0.64, 0.65), (0.65, reach_radius)]:
    shell = (r_limited >= lo) & (r_limited < hi)
    print(f"r in [{lo:.2f}, {hi:.3f}) m: {shell.sum():7,} samples, tool within {angle[shell].max():5.1f} deg "
          "of pointing straight outwards")

# %% [markdown]
# In the middle of the workspace the tool can point in almost any direction (angles up to
# about 180°, i.e. even back at the shoulder). In the outermost centimetre it must point within
# about 18° of straight outwards. The part of the workspace reachable in *every* orientation,
# the dexterous workspace (灵活工作空间), is much smaller than the reachable one: a target near
# the edge may be reachable in position and still fail IK with the orientation a task asks for.
#
# ## Self-collision and the floor
#
# None of the samples above checked for collisions. MuJoCo can: set each configuration,
# run its collision detection, and see which geometries touch. That is much slower than the
# batched FK, so we check only the first 20,000 in-limit samples.

# %%
flags = collision_flags(model, data, chain, q_limited[:20_000])
print(f"touching the floor: {flags.floor.mean():.1%}; touching itself or its pedestal: {flags.self_contact.mean():.1%}; "
      f"collision-free: {flags.free.mean():.1%}")
free_tool = p_limited[:20_000][flags.free]
print(f"collision-free tool heights: {free_tool[:, 2].min():.3f} .. {free_tool[:, 2].max():.3f} m")
cap = reach_radius - p_shoulder[2]
ball_volume = 4 / 3 * np.pi * reach_radius**3
print(f"the ball below the floor: {np.pi * cap**2 * (3 * reach_radius - cap) / 3 / ball_volume:.1%} of its volume")

# %% [markdown]
# Collisions cost far more than the joint limits: about a fifth of all in-limit configurations
# put some link into the floor, the pedestal or another link, and the floor alone cuts off
# the ball's bottom sixth.

# %% [markdown]
# ## Live demo: slice through the workspace
#
# The demo maps all the in-limit samples there are: the million above and 3 million more drawn
# directly inside the joint ranges.

# %%
q_confirm = chain.sample_q(3_000_000, np.random.default_rng(50))  # uniform within the joint ranges
p_confirm = chain.fk_batch(q_confirm)
q_limited_all, p_limited_all = np.vstack([q_limited, q_confirm]), np.vstack([p_limited, p_confirm])
print(f"{len(p_limited_all):,} in-limit samples for the maps")

# %% [markdown]
# Move `slice at` to slide the slab through the cloud; `plane` chooses a vertical (XZ) or
# horizontal (XY) slab; `arm` shows the density with limits, without limits, or the
# comparison: grey where both arms reach, red where only the arm without limits does (at
# least 5 samples, none with limits), orange the same with too few samples to be sure, blue
# where only the limited arm does (sampling noise). On the right, the real arm in the sampled
# pose that reaches farthest within the slab (the red star and red ball). The two scrubbers,
# pre-rendered for the HTML book, sweep the vertical slab in $y$ and the horizontal one in $z$.

# %%
# NBVAL_IGNORE_OUTPUT
# why: a live widget (nbval cannot compare widget views)
from armbook.demos.workspace6 import slice_explorer

explorer = slice_explorer(p_limited_all, q_limited_all, samples.p_world, p_shoulder, reach_radius, half_width=0.02,
                          min_count=5, mode="compare")
explorer.offline("slice", np.linspace(-0.60, 0.60, 21), title="Slide the vertical (XZ) slab through y")
explorer.controls["plane"].value = "xy"
explorer.offline("slice", np.linspace(-0.30, 0.90, 21), title="Slide the horizontal (XY) slab through z")
explorer.controls["plane"].value = "xz"
explorer

# %% [markdown]
# ## Exercise 5.1: the reach of a longer arm
#
# A longer variant of arm6 keeps the 0.26 m upper arm and the shoulder 0.32 m above the floor,
# but its wrist centre sits at $(-0.32, 0, 0.04)$ m from the elbow and its tool reaches 0.14 m
# beyond the wrist centre. Give (a) the radius $R$ of its quick distance sphere around the
# shoulder and (b) the height $z_{top}$ above the floor of the highest point its tool can reach
# (the stretched pose is inside the ranges, as above), both in metres. The first attempt below
# added up the numbers it could see; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# The distances after the shoulder are the upper arm, the *length* of the elbow-to-wrist
# offset vector, and the tool. The sphere is centred at the shoulder, not at the floor.
#
# </details>
#
# <details><summary>Solution</summary>
#
# $R = 0.26 + \sqrt{0.32^2 + 0.04^2} + 0.14 = 0.26 + 0.3225 + 0.14 = 0.7225$ m, and stretched
# straight up the tool is at $z_{top} = 0.32 + R = 1.0425$ m (the checker prints both sums):
#
# ```python
# my_reach = (0.7225, 1.0425)
# ```
#
# </details>

# %%
my_reach = (0.26 + 0.32 + 0.14, 0.32 + 0.26 + 0.32 + 0.14)
print(check_exercise_5_1(my_reach))

# %% [markdown]
# ## Exercise 5.2: how many draws fit the limits?
#
# A cheaper variant of the arm has the ranges J1 $\pm 150°$, J2 $-90°..+90°$, J3 $-60°..+180°$,
# J4 $\pm 200°$, J5 $\pm 120°$ and J6 $\pm 360°$. Drawing every hinge uniform over a full turn,
# as this chapter does, which share of the draws (a fraction between 0 and 1) fits all six
# ranges? The checker also counts it on 200,000 draws. The first attempt below divided every
# span by 360°; change it and run the cell again.
#
# <details><summary>Hint</summary>
#
# The joints are drawn independently, so the shares multiply. What is the share of a joint
# whose range is more than a full turn?
#
# </details>
#
# <details><summary>Solution</summary>
#
# A joint that can turn a full turn or more accepts every angle: its factor is 1, not
# span / 360°. So the share is $\frac{300}{360} \cdot \frac{180}{360} \cdot \frac{240}{360}
# \cdot 1 \cdot \frac{240}{360} \cdot 1 = 0.1852$ (`expected_in_limit_fraction`):
#
# ```python
# my_share = 300 / 360 * 180 / 360 * 240 / 360 * 1 * 240 / 360 * 1
# ```
#
# </details>

# %%
my_share = 300 / 360 * 180 / 360 * 240 / 360 * 400 / 360 * 240 / 360 * 720 / 360
print(check_exercise_5_2(my_share))

# %% [markdown]
# ## Check yourself
#
# 1. Why must the sampled maximum reach never exceed the quick distance bound, and why does it
#    come so close to it on this arm?
# 2. A 2 cm cell of the slice is white although the cells around it are full. Is it a hole?
#    How would you find out?
# 3. Why is the quick distance test from the floor under the arm much weaker than from the
#    shoulder?
# 4. A target 0.60 m from the shoulder passes the quick distance test. Give two reasons why an
#    IK solve for it could still fail on this arm.
# 5. Which costs this arm more of its workspace, its joint limits or collisions with the floor?
#
# <details><summary>Answers</summary>
#
# 1. The bound is the triangle inequality: the tool can never be farther than all link lengths
#    laid end to end. It is nearly reached because the stretched pose (J3 ≈ 84°, J5 ≈ 6°) is
#    inside the limits, and because reach drops only quadratically near a stretched pose, so
#    many random samples land close to it.
# 2. Probably not: "no sample landed here" is not "unreachable". Draw more configurations
#    inside the joint ranges and see whether they hit it (the first deep dive does this for
#    every such cell: most of them fill in).
# 3. The sphere around the floor point must also hold the 0.32 m pedestal, so its radius grows
#    to 0.977 m, and it contains floor points 0.9 m away that the arm cannot reach; from the
#    shoulder the sphere is the real outer boundary.
# 4. It may lie in the groove behind the arm (J1's gap), or below the floor; the arm may collide
#    with itself there; or it may be reachable in position but not with the orientation asked
#    for (near the edge the tool must point almost straight outwards).
# 5. Collisions: about a fifth of in-limit configurations touch the floor, the pedestal or
#    another link, and the floor cuts away about a sixth of the ball; the limits remove well
#    under one percent of the tool point's volume (first deep dive).
#
# </details>
#
# ## Summary
#
# * A 6-axis workspace has no closed form; map it by sampling configurations and running them
#   through batched FK, then slice the cloud.
# * Compare workspaces only when they are sampled equally densely in joint space, and treat
#   thinly sampled cells as "unknown", not as holes: "never sampled" is not "unreachable".
# * For this arm (built from the source chapter's parameters, not the manufacturer's CAD), the
#   quick distance sphere around the shoulder, radius 0.2600 + 0.2816 + 0.115 = 0.6566 m, is
#   the true outer boundary almost everywhere; measured from the floor it is a much weaker test.
# * The joint limits cost the tool point little: a small hole at the shoulder, a groove behind
#   the arm, a flattened bottom. Collisions with the floor and the orientation the tool must
#   take near the edge restrict the arm far more.
# * "Deformed potato with holes and a ragged edge" is a fair warning in general; on this arm
#   the tool's potato is a sphere with a few dents, cut by the floor, and the real potato is
#   the wrist centre's (last deep dive).

# %% [markdown]
# ## Deep dive: voxels, and telling a hole from a sampling gap
#
# *How the chapter's claims about holes were measured: voxel counts, their biases, and a second
# look with more samples. The rest of the book does not depend on it.*
#
# Put the whole cloud into 2 cm cubes (voxels) and count which cubes each arm reaches. Two
# cautions. A voxel estimate of volume is biased both ways: cubes on the edge count fully
# although they are only partly inside, and thinly sampled cubes near the edge may be missed.
# And the two clouds are not equally large. The arm without limits is a perfect check: it can
# point its stretched arm anywhere, so its workspace is the whole solid ball, whose volume and
# voxel count we know exactly.

# %%
from armbook.studies.ch05_workspace_6axis import ball_voxel_count
from armbook.workspace6 import hole_report, occupancy

voxel = 0.02
occ_limited = occupancy(p_limited, voxel)
occ_free = occupancy(samples.p_world, voxel)
ball_cells = ball_voxel_count(p_shoulder, reach_radius, voxel)
print(f"ball of radius {reach_radius:.4f} m: {ball_volume:.3f} m³; it touches {ball_cells:,} voxels "
      f"({ball_cells * voxel**3:.3f} m³)")
print(f"without limits: {occ_free.n_cells:,} voxels, {occ_free.volume:.3f} m³ "
      f"({occ_free.n_cells / ball_cells:.1%} of the ball's voxels found)")
print(f"with limits:    {occ_limited.n_cells:,} voxels, {occ_limited.volume:.3f} m³")
print(f"voxel volume lost to the limits: {1 - occ_limited.volume / occ_free.volume:.1%}")

# %% [markdown]
# By this count the limits cost 3.6 % of the volume. That overstates it: the limited
# cloud has about a third as many points, so it misses more of the thinly sampled edge cubes. (The opposite mistake is as easy: give both arms the *same number* of samples,
# and the real arm, sampled about three times more densely per radian, seems to fill more
# cubes than the arm without limits, which is impossible.)

# %%
occ_same_count = occupancy(samples.p_world[: samples.n_limited], voxel)
print(f"{samples.n_limited:,} samples each: with limits {occ_limited.n_cells:,} voxels, "
      f"without limits {occ_same_count.n_cells:,} voxels")

# %% [markdown]
# Back to the fair comparison. A voxel is a *candidate* hole when the no-limit arm lands in it
# at least `min_count` times and the limited arm never does (`hole_report`). Is a candidate a
# real hole, or a place the real arm reaches only in rare poses? Look harder: the 3,000,000
# configurations drawn directly inside the joint ranges for the demo miss a real hole too.

# %%
occ_limited_all = occupancy(p_limited_all, voxel)
for min_count in (1, 5, 20):
    candidates = hole_report(occ_limited, occ_free, min_count)
    confirmed = hole_report(occ_limited_all, occ_free, min_count)
    print(f"voxels reached >= {min_count:2d} times without limits: {candidates.n_considered:7,}; "
          f"candidate holes {candidates.n_holes:5,}; still empty after the extra samples {confirmed.n_holes:5,}")

# %% [markdown]
# Most candidates were not holes at all: the real arm does reach them, only rarely, so the
# first million samples missed them. This is the general lesson of sampled workspaces:
# "no sample landed here" is not "unreachable". What survives the second look, counted among
# the voxels the free arm enters at least 5 times:

# %%
holes = hole_report(occ_limited_all, occ_free, 5)
centres = occ_free.centres(holes.hole_codes)
d = centres - p_shoulder
r_holes = np.linalg.norm(d, axis=1)
elevation_deg = np.degrees(np.arcsin(d[:, 2] / r_holes))
azimuth_deg = np.degrees(np.arctan2(d[:, 1], d[:, 0]))
regions = {"around the shoulder (r < 0.1 m)": r_holes < 0.1}
regions["at the bottom (more than 60 deg below the shoulder)"] = (r_holes >= 0.1) & (elevation_deg < -60)
regions["behind the arm, in J1's gap (azimuth within 15 deg of +x)"] = ((r_holes >= 0.1) & (elevation_deg >= -60)
                                                                      & (np.abs(azimuth_deg) < 15))
regions["anywhere else"] = ~np.any(list(regions.values()), axis=0)
for name, mask in regions.items():
    print(f"{mask.sum():4d} voxels {name}")
print(f"total {holes.n_holes} voxels = {holes.volume_holes:.4f} m³ = {holes.volume_holes / ball_volume:.2%} of the ball")

# %% [markdown]
# The same comparison as maps, with all the in-limit samples, in the demo's colours: grey
# where both arms reach, red where only the arm without limits does (at least 5 samples in the
# cell, none with limits), light orange where only it does with too few samples to be sure,
# blue where only the limited arm does (sampling noise at the edge of the no-limit cloud,
# which now has fewer points than the limited one).

# %%
from armbook.demos.workspace6 import difference_figure

difference_figure(p_limited_all, samples.p_world, [(("x", "z"), 0.0), (("x", "y"), p_shoulder[2])], 0.02,
                  p_shoulder, reach_radius, min_count=5)

# %% [markdown]
# Three places, all small: the hole around the shoulder, the bottom of the ball straight
# under the shoulder, where J2's $-155°$ limit keeps the upper arm from pointing straight
# down, and the outer edge behind the arm. The edge is thinly sampled by both clouds, so it
# shows mostly in orange; the next deep dive looks at it directly.

# %% [markdown]
# ## Deep dive: is the boundary ragged?
#
# *Where the outer edge of the tool's workspace departs from the sphere, direction by direction.
# The rest of the book does not depend on it.*
#
# For each direction from the shoulder (2,592 cells of equal solid angle), take the farthest
# sample (all 4 million in-limit ones, and the 3.3 million without limits) and see how far it
# falls short of the sphere. Without limits the shortfall is only sampling noise; with limits
# it shows where the outer edge is dented.

# %%
from armbook.studies.ch05_workspace_6axis import reach_by_direction

by_direction_limited = reach_by_direction(p_limited_all, p_shoulder, n_elevation=36, n_azimuth=72)
by_direction_free = reach_by_direction(samples.p_world, p_shoulder, n_elevation=36, n_azimuth=72)
for name, reach in (("with limits", by_direction_limited), ("without limits", by_direction_free)):
    short_mm = 1000 * (reach_radius - reach.r_max)
    print(f"{name:>14}: {np.mean(short_mm > 10):.1%} of directions fall > 1 cm short, "
          f"deepest {short_mm.max():.0f} mm, median {np.median(short_mm):.1f} mm")
i, j = np.unravel_index(np.argmax(reach_radius - by_direction_limited.r_max), by_direction_limited.r_max.shape)
azimuth = np.degrees(by_direction_limited.azimuth_edges[j:j + 2].mean())
elevation = np.degrees(np.arcsin(by_direction_limited.sin_elevation_edges[i:i + 2].mean()))
print(f"deepest dent at azimuth {azimuth:.1f} deg, elevation {elevation:.1f} deg from the shoulder")
bottom_row = 1000 * (reach_radius - by_direction_limited.r_max[0])
print(f"directions more than {-np.degrees(np.arcsin(by_direction_limited.sin_elevation_edges[1])):.0f} deg below "
      f"the shoulder: median shortfall {np.median(bottom_row):.0f} mm with limits, "
      f"{np.median(1000 * (reach_radius - by_direction_free.r_max[0])):.0f} mm without")

# %%
from armbook.demos.workspace6 import direction_figure

direction_figure(by_direction_limited, by_direction_free, reach_radius)

# %% [markdown]
# The answer is: hardly. The outer boundary of this arm's tool point is the smooth sphere
# almost everywhere. The limits dent it in two places only: a narrow vertical groove behind
# the arm (azimuth near 0°, J1's gap), up to about 5 cm deep, and a shallow flattening at the
# very bottom (J2's $-155°$). Those dents are where the boundary is formed by limit corners rather than
# by the stretched arm, which is what the chapter's saw-tooth means; on this arm they are
# few, because the stretched arm is inside the limits in nearly every direction.

# %% [markdown]
# ## Deep dive: the wrist centre, where the potato is
#
# *The workspace of the wrist centre instead of the tool, and why the tool hides its holes. The
# rest of the book does not depend on it.*
#
# The tool hides a lot. The wrist centre, where J4, J5 and J6 meet (the origin of body
# `link4`), depends on J1 to J3 only. There is no site at the wrist centre. The tool's body
# `link6` has its origin there too, so we take the chain to the tool site and end it at its
# body's origin instead (`body_origin_chain`). Two checks: MuJoCo's position of `link4`, and
# the tool position moved back by the tool offset in the tool frame,
# $p_{wc} = p_{tool} - R_{world,tool}\,p_{link6,tool}$ (`body_point_from_site`).

# %%
from armbook.studies.ch05_workspace_6axis import body_origin_chain, body_point_from_site

wrist_chain = body_origin_chain(chain)
p_wrist_free = wrist_chain.fk_batch(samples.q, check_limits=False)
p_wrist = p_wrist_free[samples.in_limits]
fk_mujoco(model, data, chain, q_limited[0])
print(f"wrist centre equals MuJoCo's link4 position: {np.abs(data.xpos[model.body('link4').id] - p_wrist[0]).max() < 1e-12}")
print(f"... and the tool position minus the tool offset: "
      f"{np.abs(body_point_from_site(chain, p_limited, R_limited) - p_wrist).max() < 1e-12}")
wrist_limited = reach_statistics(p_wrist, p_shoulder)
wrist_free = reach_statistics(p_wrist_free, p_shoulder)
print("wrist centre with limits:   ", wrist_limited)
print("wrist centre without limits:", wrist_free)

# %% [markdown]
# Without limits the wrist centre fills a shell from $|0.26 - 0.2816| = 0.022$ m (elbow fully
# folded) to $0.26 + 0.2816 = 0.542$ m. With limits the elbow cannot fold (that would need
# $q_3 \approx -96°$, below J3's $-63°$), so the wrist centre never comes closer than the elbow
# at its limit allows. The triangle shoulder–elbow–wrist at $q_3 = -63°$ gives that distance:

# %%
def wrist_distance(q3):
    """|p_wc - p_shoulder| as a function of the elbow angle q3 (rad), J1 = J2 = 0."""
    c, s = np.cos(q3), np.sin(q3)
    x, _, z = model.body("link4").pos
    return np.hypot(c * x + s * z, upper_arm - s * x + c * z)


q3_folded = np.arctan2(-model.body("link4").pos[0], model.body("link4").pos[2]) - np.pi
print(f"fully folded elbow: q3 = {np.degrees(q3_folded):.1f} deg, wrist distance {wrist_distance(q3_folded):.4f} m")
print(f"wrist distance at J3's limits: {wrist_distance(chain.lower[2]):.4f} m (at -63 deg), "
      f"{wrist_distance(chain.upper[2]):.4f} m (at +193 deg)")
print(f"tool's closest approach expected = {wrist_distance(chain.lower[2]):.4f} - {tool:.3f} = "
      f"{wrist_distance(chain.lower[2]) - tool:.4f} m; sampled {stats_limited.r_min:.4f} m")

# %%
from armbook.demos.workspace6 import wrist_figure

wrist_figure(p_wrist, p_wrist_free, 0.02, p_shoulder,
             {"inner, with limits": wrist_distance(chain.lower[2]), "outer": upper_arm + forearm})

# %% [markdown]
# Here is the chapter's deformed potato. In the vertical plane through the arm, the wrist
# centre's workspace with limits has a hole of 0.156 m radius around the shoulder, and a large
# bite with a ragged edge behind and below the shoulder: that plane runs through J1's gap, where
# the arm can only lean back (J2 up to $+67°$) and bend its elbow. The same voxel count as for
# the tool, with the extra samples as the second look:

# %%
occ_wrist_free = occupancy(p_wrist_free, voxel)
occ_wrist_all = occupancy(np.vstack([p_wrist, wrist_chain.fk_batch(q_confirm)]), voxel)
wrist_holes = hole_report(occ_wrist_all, occ_wrist_free, 5)
inner_ball = 4 / 3 * np.pi * (wrist_distance(chain.lower[2]) ** 3 - wrist_distance(q3_folded) ** 3)
print(f"wrist centre without limits: {occ_wrist_free.volume:.3f} m³ of voxels; confirmed holes "
      f"{wrist_holes.volume_holes:.4f} m³ ({wrist_holes.fraction_lost:.1%})")
print(f"of which the inner ball between {wrist_distance(q3_folded):.3f} and {wrist_distance(chain.lower[2]):.3f} m "
      f"accounts for about {inner_ball:.4f} m³")

# %% [markdown]
# So the limits take about 4 % of the wrist centre's workspace: a little more than half of it
# is the inner hole, the rest the bite behind the arm. The tool point hides almost all of it: the 0.115 m tool can
# turn back towards the shoulder (J5 reaches $\pm 135°$) and sideways out of J1's gap, so the
# tool fills the wrist's holes back in. What remains is the hole of about 4 cm at the shoulder,
# as the difference of the two radii predicts, and the shallow dents at the edge.
