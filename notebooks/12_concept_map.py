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
# # 12 · Concept map and glossary
#
# **Learning goals.** After this chapter you can
#
# 1. state the eleven core ideas of arm kinematics, each in one line;
# 2. say for each where the book teaches it and which `armbook` function does it;
# 3. follow how the ideas build on one another, from links and joints to redundancy;
# 4. look up any term of the book, with its Chinese name for reading the source material.
#
# This chapter is a map, not a lesson: every row points back to the chapter that teaches the
# idea. The tables are not typed into this page; they are rendered from the data in
# `armbook.glossary`, and a check at the end confirms that every link leads to a chapter that
# really uses the term and that every function named really exists.

# %%
from IPython.display import Markdown

# Built on armbook.glossary (this chapter's concept module)
from armbook.glossary import CONCEPTS, GLOSSARY, check_entries, markdown_table

# %% [markdown]
# ## The concept map
#
# The eleven concepts of the source chapter's table, with what each one is in MuJoCo.
# The chapter number links to the chapter that teaches it.

# %%
Markdown(markdown_table(CONCEPTS))

# %% [markdown]
# ## The whole map in one run
#
# The same eleven ideas as code, on the book's 6-axis arm, one line of output each (pose and TCP share one):

# %%
import numpy as np

from armbook.fk import KinematicChain
from armbook.frames import site_pose
from armbook.ik import IKSolver, solve_ik
from armbook.jacobian import site_jacobian
from armbook.joints import set_q
from armbook.models import load
from armbook.redundancy import degree_of_redundancy
from armbook.singularity import singular_values
from armbook.workspace import reach_bound

model, data = load("arm6")
chain = KinematicChain.from_model(model, "end_effector")
joints = IKSolver(model, "end_effector").joints
print("link:        bodies from the world to the TCP:", [link.body for link in chain.links])
print("joint:       " + ", ".join(f"{j.name} ({j.kind})" for j in joints))
print(f"DOF:         model.nv = {model.nv} in the whole model, {len(joints)} of them move the TCP")
q = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])
T_world_tcp = chain.fk(q)
print("FK:          q =", np.degrees(q).round(1), "deg -> TCP at", T_world_tcp[:3, 3].round(4), "m")
set_q(model, data, joints, q)
J_pos, J_rot = site_jacobian(model, data, "end_effector", joints)  # recomputes the kinematics first
print("pose / TCP:  MuJoCo's end_effector site pose equals the FK transform:",
      np.allclose(site_pose(model, data, "end_effector").T, T_world_tcp, atol=1e-12))
bound = reach_bound(model, "end_effector")
print("workspace:  ", bound.quick_test(bound.p_world + [0.9, 0, 0]))
J = np.vstack([J_pos, J_rot])
print("Jacobian:    6 x 6, singular values", singular_values(J).round(3))
set_q(model, data, joints, np.zeros(6))
J_zero = np.vstack(site_jacobian(model, data, "end_effector", joints))
print("singularity: at q = 0 (J5 = 0, wrist singular) the smallest singular value is below 1e-12:",
      bool(singular_values(J_zero)[-1] < 1e-12))
print("IK:         ", solve_ik(model, None, T_world_tcp, q0=np.zeros(6), mode="pose"))
print(f"redundancy:  joint directions to spare for a position task: {degree_of_redundancy(J_pos)}, "
      f"for the full pose: {degree_of_redundancy(J)}")

# %% [markdown]
# ## How the concepts connect
#
# Read the map from top to bottom, each idea resting on the ones before it:
#
# * **Links** joined by **joints** make the arm; each hinge or slide adds one **degree of
#   freedom** (chapter 1).
# * A **pose** is a position with an orientation; the pose that matters is the **TCP**'s, the
#   point of the tool (chapter 2).
# * **Forward kinematics** turns joint values into the TCP pose, one answer every time
#   (chapter 3). Running it over every allowed joint value sweeps out the **workspace**
#   (chapters 4 and 5).
# * The derivative of forward kinematics is the **Jacobian** (chapter 6). Where it loses a
#   direction the arm is at a **singularity** (chapter 7).
# * **Inverse kinematics** runs forward kinematics backwards: with a closed form where the arm's
#   shape allows one, otherwise by Jacobian steps, damped near singularities (chapter 8), and
#   debugged with the gallery of chapter 10. Chapter 11 puts them all to work on one task, a
#   pick and place run on MuJoCo's physics.
# * When the arm has more joints than the task needs, IK has a family of answers: that is
#   **redundancy**, and the spare joint motions form the Jacobian's null space (chapter 9).
#
# ## Glossary
#
# The other terms of the book, in the order the chapters introduce them:

# %%
Markdown(markdown_table(GLOSSARY))

# %% [markdown]
# ## Every link and function, checked
#
# `check_entries` goes through both tables: the chapter file exists and uses the term (or one
# of its usual spellings), and the `armbook` object named imports. A renamed function or chapter
# shows up here as a problem, not as a dead link.

# %%
print(check_entries(CONCEPTS + GLOSSARY))

# %% [markdown]
# ## Further reading
#
# The source chapter closes with four directions for further reading. Here they are with what
# each is good for once you have finished this book:
#
# * **B. Siciliano, L. Sciavicco, L. Villani, G. Oriolo, *Robotics: Modelling, Planning and
#   Control* (Springer, 2009).** The classic engineering textbook. Chapter 2 is kinematics (DH
#   frames, the standard convention this book uses in chapter 3), chapter 3 differential
#   kinematics and statics, with kinematic singularities in section 3.3 and the inverse
#   kinematics algorithms of our chapters 7 and 8. Read it for the derivations behind chapters
#   3 to 8, and for the closed-form solutions of many arm classes.
# * **K. M. Lynch, F. C. Park, *Modern Robotics: Mechanics, Planning, and Control* (Cambridge
#   University Press, 2017; free preprint and videos on the authors' site).** The same
#   material through screw theory and the exponential map, the view behind `armbook.so3`.
#   Chapter 5, velocity kinematics and statics, is the companion to our chapters 6 and 7: space
#   and body Jacobians, manipulability and force ellipsoids, singularities.
# * **A note on the damped least-squares method.** The source chapter points to a short
#   lecture note on DLS. The method itself goes back to C. W. Wampler (1986) and to Y. Nakamura
#   and H. Hanafusa (1986); S. R. Buss, *Introduction to Inverse Kinematics with Jacobian
#   Transpose, Pseudoinverse and Damped Least Squares methods* (2004), is a readable survey that
#   compares the steps of our chapter 7 and discusses how to choose λ.
# * **The MuJoCo documentation** (mujoco.readthedocs.io): the *Modeling* chapter for MJCF
#   (bodies, joints, sites, keyframes: chapter 1), and the *Computation* and *API* chapters for
#   what `mj_kinematics`, `mj_jacSite` and friends compute (chapters 3 and 6).
#
# Two more that this book leans on: J. J. Craig, *Introduction to Robotics: Mechanics and
# Control* (Pearson, 4th ed. 2017), where the modified DH convention of chapter 3 comes from; and
# the IK libraries that `benchmarks/compare.py` measures armbook against (dm_control's
# `inverse_kinematics`, mink, ikpy), whose source code is short enough to read after chapter 8.
#
# Web addresses move; search for the titles.

# %% [markdown]
# ## Check yourself
#
# 1. The arm6 model has six arm joints, yet `model.nv` is larger. What else counts?
# 2. Which two concepts of the map are inverses of each other, and which one always has exactly
#    one answer?
# 3. How does the Jacobian connect forward kinematics to singularities?
# 4. The 6-axis arm is asked for a position only. How many joint directions are left over, and
#    what is the name for that?
# 5. What is the Chinese term you would search for to find the source material on damped least
#    squares?
#
# <details><summary>Answers</summary>
#
# 1. Every degree of freedom of the whole model: the two finger slides of the gripper and the
#    six of the free-floating block.
# 2. Forward and inverse kinematics. Forward kinematics always has exactly one answer; inverse
#    kinematics may have none, several or infinitely many.
# 3. It is the derivative of forward kinematics, $J = \partial x / \partial q$; a singularity is a
#    configuration where $J$ loses rank, so some tool direction cannot be produced.
# 4. Three (six joints, three position numbers): redundancy; those joint motions form the null
#    space of the position Jacobian.
# 5. 阻尼最小二乘.
#
# </details>
#
# ## Summary
#
# * Eleven concepts carry the book: link, joint, DOF, pose, TCP, workspace, FK, IK, Jacobian,
#   singularity and redundancy; each has one line here, a chapter and a function.
# * They build on each other: joints give degrees of freedom, FK maps them to a pose, its
#   derivative is the Jacobian, whose rank loss is a singularity, and IK inverts FK with it.
# * The glossary collects the other terms of the book with their Chinese names.
# * Both tables are data in `armbook.glossary`, rendered here and checked on every run, so their
#   links and function names cannot go stale unnoticed.
