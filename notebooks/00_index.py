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
# # armbook: robot-arm kinematics you can move
#
# This book teaches the core ideas of a robot arm by letting you move one. Every chapter is a
# notebook: read a short explanation, run the cells, drag the sliders, and watch a real
# [MuJoCo](https://mujoco.org) model and live plots respond. The numbers the text talks about
# are computed in front of you, so you can change a line and see what happens. It is also a
# workbook: in the algorithm chapters you write the algorithm yourself in a cell and the book
# checks it against its own, and every chapter ends its core with exercises that tell you what
# is wrong with an answer, not only that it is wrong.
#
# The arms are a 2-link and a 3-link planar teaching arm and a compact 6-axis industrial arm with
# a spherical wrist and a two-finger gripper. The 6-axis arm is modelled on the parameters of the
# source chapter this book grew from, not on any manufacturer's CAD data.
#
# ## Before you start
#
# You need no robotics. You do need:
#
# * **Python and NumPy**: arrays, indexing, `@` for matrix products, writing a small function;
# * **trigonometry in radians**: sine and cosine of a sum, the law of cosines;
# * **linear algebra at first-course level**: matrix times vector, inverse and transpose,
#   rank; the singular value decomposition is explained where it is needed (chapter 7);
# * **a little calculus**: a derivative as a rate of change, for the Jacobian (chapter 6).
#
# To run the book: `./book lab` in a clone of the repository (it installs everything the first
# time). The HTML version (`./book html`) can be read without Python, with pre-rendered demos.
#
# ## The path through the book
#
# The chapters build on one another in this order; each arrow is a dependency:
#
# ```
#  1 Anatomy --> 2 Pose and frames --> 3 Forward kinematics --> 4 Workspace (2-link) --> 5 Workspace (6-axis)
#                                               |
#                                               v
#                                     6 Jacobian --> 7 Singularities --> 8 Inverse kinematics --> 9 Redundancy
#                                                                                  |
#                                                                                  v
#                                                                      10 Troubleshooting --> 11 Pick and place
#                                                                                                     |
#                                                                                                     v
#                                                                                              12 Concept map
# ```
#
# In a hurry, the shortest path to a working IK solver is 1, 2, 3, 6, 7, 8 and then 10; chapters
# 4 and 5 (the workspace) and 9 (redundancy) can come later. Every chapter has the same shape:
# learning goals, the core, exercises, *Check yourself* questions with folded answers, a
# summary, and then optional **deep dives** (measurements, method and step-size studies) that
# nothing later depends on.
#
# | # | Chapter | What you learn | Try this first |
# |---|---------|----------------|----------------|
# | 1 | [Anatomy of an arm](01_anatomy.ipynb) | links and joints, hinge and slide, the MJCF elements body / joint / geom / site, the spherical wrist, degrees of freedom (nq vs nv) | drag one joint slider and name the body that moves |
# | 2 | [Pose and frames](02_pose_and_frames.ipynb) | position plus orientation, quaternions and 4x4 transforms, world / base / joint / tool frames, a base that is not at the origin | move the base and watch the world pose change while the base-frame pose stays |
# | 3 | [Forward kinematics](03_forward_kinematics.ipynb) | from joint angles to the tool by trigonometry, chained transforms, DH tables (standard and modified), MuJoCo; the stale-results pitfall | write FK as a product of transforms and let the book check it |
# | 4 | [The workspace of a 2-link arm](04_workspace.ipynb) | which points an arm can reach: the annulus, both elbow solutions, the quick distance test | move the point through the hole of the ring |
# | 5 | [The workspace of the 6-axis arm](05_workspace_6axis.ipynb) | a million sampled configurations: slices, densities, what the joint limits cut away | step through the slices and find where the limits cut |
# | 6 | [The Jacobian](06_jacobian.ipynb) | what each column means, numeric vs analytic, the velocity and force ellipses, world vs local Jacobians | write the numeric Jacobian yourself |
# | 7 | [Singularities](07_singularities.ipynb) | why the pseudo-inverse explodes near a singularity and damped least squares does not; adaptive damping; the three singularity types | write the pinv and DLS steps, then stretch the arm |
# | 8 | [Inverse kinematics](08_inverse_kinematics.ipynb) | the iterative DLS solver, honest failures, the analytic solver with all 8 solutions, choosing among them | write the IK loop (about 15 lines) and run it |
# | 9 | [Redundancy and the null space](09_redundancy.ipynb) | spare degrees of freedom, the null-space projector, a joint-centring bias done right, self-motion | write N = I − J⁺J and check that the tip does not move |
# | 10 | [Troubleshooting gallery](10_troubleshooting.ipynb) | the common IK failures, each reproduced and then fixed | diagnose a failing run from its numbers |
# | 11 | [Pick and place](11_pick_and_place.ipynb) | every idea at work on one task: key poses, one IK answer per pose, straight lines and joint moves, then the task run on physics with servos, contacts and friction | move the block and watch the arm re-plan |
# | 12 | [Concept map and glossary](12_concept_map.ipynb) | every concept with its chapter and its `armbook` function; English and Chinese terms; further reading | look up a term you met |
#
# ## Time and practice, chapter by chapter
#
# The table below is read from the chapters themselves when this page runs: the words of each
# chapter's core (hints, solutions and deep dives not counted), its exercises and its deep dives.
# The times rest on two assumptions, a reading speed for technical text read with its cells run
# and a time per exercise (both printed under the table); take them as a guide, not a promise.

# %%
from IPython.display import Markdown

from armbook.outline import book_outline, learning_map_table

Markdown(learning_map_table(book_outline()))

# %% [markdown]
# ## How to use the book
#
# * **Run a chapter first.** In JupyterLab choose *Run → Run All Cells*; the demos appear as the
#   cells finish. Then read, drag, and change code as you like.
# * **Sliders come from the robot model.** A joint slider carries the joint's name and its limits
#   from the MJCF file; hinge angles are shown in degrees, slide joints in metres. Moving a slider
#   updates the picture in place: nothing is reloaded.
# * **Every demo also works without Python.** Below each live demo is a pre-rendered version: a
#   scrubber whose own slider steps through stored frames. That is what you see in the exported
#   HTML book (`./book html`), which needs no kernel and no network: it opens from a folder or a
#   USB stick, with its equations typeset by a MathJax that ships inside the book.
# * **No GPU needed.** Rendering runs on the CPU with shadows, reflections and multisampling
#   switched off. If no OpenGL is available at all, the views fall back to a plain line drawing of
#   the arm and say so once.
# * **The code is part of the text.** Each notebook calls a small helper package, `armbook`
#   (in `lib/armbook/`), one module per concept: `workspace`, `fk`, `jacobian`, `singularity`,
#   `ik`, `redundancy`, ... Their docstrings state the equations and the units.
