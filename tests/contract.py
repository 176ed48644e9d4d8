"""The input contract, as data: one valid call of every public function of the computational
modules, and the bad values each argument is tried with.

Used by ``tests/test_input_contract.py`` (every bad input must give one of armbook's own errors
naming the argument, or an honest result) and by ``python tests/contract.py`` (a report that
counts clear errors, unclear crashes, silent garbage and hangs per module, for any version of
the library on ``PYTHONPATH``).
"""

from __future__ import annotations

import dataclasses
import math
import signal
import sys
import traceback
from collections import Counter, defaultdict
from collections.abc import Callable
from pathlib import Path

import numpy as np

import armbook  # noqa: F401  (GL backend before mujoco)
import mujoco

#: Seconds a single call may take before it counts as a hang.
HANG_SECONDS = 3


class Hang(Exception):
    pass


@dataclasses.dataclass(frozen=True)
class Call:
    """One valid call: ``function(*args, **kwargs)``; ``names`` are the parameter names of ``args``."""

    label: str
    function: Callable
    args: tuple
    names: tuple[str, ...]
    kwargs: dict = dataclasses.field(default_factory=dict)
    #: Other words a message may use for a parameter (e.g. "λ" for lam).
    aliases: dict = dataclasses.field(default_factory=dict)
    #: Bad values (by label) a parameter may take because they mean something (data=None: "a private one").
    accepts: dict = dataclasses.field(default_factory=dict)
    #: The function's documented result is infinite for some valid inputs (pinv's gain at σ = 0).
    infinite_ok: bool = False

    @property
    def module(self) -> str:
        return self.label.split(".")[0]


def calls() -> list[Call]:
    """The registry: built fresh each time (some calls change their models)."""
    from armbook import (anatomy, dh, fk, frames, ik, ik_analytic, ik_analytic_batch, ik_batch, ik_choice, jacobian,
                         jacobian_batch, joints, models, planar,
                         redundancy, self_motion, singularity, so3, troubleshooting, workspace, workspace6)
    from armbook.arm import ArmState
    from armbook.base import MovableBase, root_body

    arm6, data6 = models.load("arm6")
    p3, data3 = models.load("planar_3link")
    chain = fk.KinematicChain.from_model(arm6, "end_effector")
    chain3 = fk.KinematicChain.from_model(p3, "tip")
    q6 = np.array([0.1, -0.4, 0.6, 0.2, -0.7, 0.3])
    q3 = np.array([0.4, -0.6, 0.3])
    T = chain.fk(q6)
    R = T[:3, :3]
    J3 = jacobian.site_jacobian(p3, data3, "tip")[0]
    J6 = np.vstack(jacobian.site_jacobian(arm6, data6, "end_effector"))
    lower3, upper3 = chain3.lower, chain3.upper
    ik6 = ik_analytic.SphericalWristIK(arm6)
    result6 = ik6.solve(T)
    solver = ik.IKSolver(arm6)
    state = ArmState(arm6)
    motion = self_motion.SelfMotion(p3, "tip", plane="xz")
    P = chain.fk_batch(chain.sample_q(200, np.random.default_rng(1)))
    grid = workspace6.density_grid(P, ("x", "z"), 10, ((-1, 1), (-1, 1)))
    occ = workspace6.occupancy(P, 0.05)
    f3 = lambda q: chain3.fk_batch(np.atleast_2d(q), check_limits=False)[0]  # noqa: E731
    from armbook import grasp, motion_plan, physics, trajectory
    home_arm = ArmState.load("arm6", keyframe="home")
    planner = motion_plan.PickPlacePlanner(home_arm)
    block_task = grasp.BlockTask((-0.35, 0.1), 0.3, (-0.1, -0.38))
    pick_plan = planner.plan(block_task)
    lam = {"lam": ("λ", "damping")}
    registry = [
        # so3
        Call("so3.check_rotation", so3.check_rotation, (R,), ("R",)),
        Call("so3.rot_x", so3.rot_x, (0.3,), ("theta",)),
        Call("so3.rot_z", so3.rot_z, (0.3,), ("theta",)),
        Call("so3.skew", so3.skew, ([1.0, 2.0, 3.0],), ("w",)),
        Call("so3.rot_axis", so3.rot_axis, ([0.0, 0.0, 1.0], 0.3), ("axis", "theta")),
        Call("so3.so3_exp", so3.so3_exp, ([0.1, 0.2, 0.3],), ("phi",)),
        Call("so3.so3_log", so3.so3_log, (R,), ("R",)),
        Call("so3.rotation_difference", so3.rotation_difference, (R, np.eye(3)), ("R_to", "R_from")),
        Call("so3.mat_to_axis_angle", so3.mat_to_axis_angle, (R,), ("R",)),
        Call("so3.wrap_angle", so3.wrap_angle, (4.0,), ("theta",)),
        Call("so3.angle_difference", so3.angle_difference, (q3, q3 + 7), ("q_a", "q_b")),
        Call("so3.normalize_quat", so3.normalize_quat, ([1.0, 0.0, 0.0, 1.0],), ("quat",)),
        Call("so3.quat_to_mat", so3.quat_to_mat, ([1.0, 0.0, 0.0, 0.0],), ("quat",)),
        Call("so3.mat_to_quat", so3.mat_to_quat, (R,), ("R",)),
        # frames
        Call("frames.check_transform", frames.check_transform, (T,), ("T",)),
        Call("frames.make_transform", frames.make_transform, (R, [1.0, 2.0, 3.0]), ("R", "p")),
        Call("frames.invert_transform", frames.invert_transform, (T,), ("T",)),
        Call("frames.transform_point", frames.transform_point, (T, [0.1, 0.2, 0.3]), ("T", "p")),
        Call("frames.xyz_yaw_transform", frames.xyz_yaw_transform, (0.1, 0.2, 0.3, 0.4), ("x", "y", "z", "yaw")),
        Call("frames.change_frame", frames.change_frame, ([0.1, 0.0, 0.0], T, np.eye(4)), ("p_A", "T_world_A", "T_world_B")),
        Call("frames.format_vector", frames.format_vector, ([1.0, 2.0],), ("v",)),
        Call("frames.format_matrix", frames.format_matrix, (R,), ("M",)),
        Call("frames.Pose", frames.Pose, ([0.1, 0.2, 0.3], R), ("p", "R")),
        Call("frames.Pose.from_T", frames.Pose.from_T, (T,), ("T",)),
        Call("frames.Pose.from_quat", frames.Pose.from_quat, ([0.1, 0.2, 0.3], [1.0, 0, 0, 0]), ("p", "quat")),
        Call("frames.site_pose", frames.site_pose, (arm6, data6, "end_effector"), ("model", "data", "name")),
        Call("frames.body_pose", frames.body_pose, (arm6, data6, "link3"), ("model", "data", "name")),
        Call("frames.joint_frames", frames.joint_frames, (arm6, data6, ["j1", "j2"]), ("model", "data", "joint_names")),
        # base
        Call("base.root_body", root_body, (arm6, "end_effector"), ("model", "site")),
        Call("base.MovableBase", MovableBase, (models.load_model("arm6"),), ("model",)),
        Call("base.MovableBase.place", MovableBase(models.load_model("arm6")).place, (np.eye(4),), ("T_world_base",)),
        # models
        Call("models.load", models.load, ("arm6",), ("name",)),
        Call("models.model_path", models.model_path, ("arm6",), ("name",)),
        Call("models.names", models.names, (arm6, "joint"), ("model", "kind")),
        Call("models.name_to_id", models.name_to_id, (arm6, "site", "end_effector"), ("model", "kind", "name")),
        Call("models.site_id", models.site_id, (arm6, "end_effector"), ("model", "name")),
        Call("models.check_data", models.check_data, (arm6, data6), ("model", "data")),
        Call("models.check_id", getattr(models, "check_id", None), (arm6, "joint", 2), ("model", "kind", "i")),
        # joints
        Call("joints.scalar_joints", joints.scalar_joints, (arm6, ["j1", "j2"]), ("model", "joint_names"),
             accepts={"joint_names": ("None",)}),  # None: every hinge and slide
        Call("joints.path_joints", joints.path_joints, (arm6, "end_effector"), ("model", "site")),
        Call("joints.sample_q", joints.sample_q, (list(chain.joints), 5, np.random.default_rng(0)), ("joints", "n", "rng")),
        Call("joints.joint_by_id", joints.joint_by_id, (arm6, 1), ("model", "i")),
        Call("joints.check_q", joints.check_q, (list(chain.joints), q6), ("joints", "q")),
        Call("joints.set_q", joints.set_q, (arm6, data6, list(chain.joints), q6), ("model", "data", "joints", "q")),
        Call("joints.get_q", joints.get_q, (data6, list(chain.joints)), ("data", "joints")),
        # arm
        Call("arm.ArmState", ArmState, (arm6, "end_effector"), ("model", "site"), accepts={"site": ("None",)}),
        Call("arm.ArmState.update", state.update, (q6,), ("q",)),
        Call("arm.ArmState.keyframe_q", state.keyframe_q, ("home",), ("name",)),
        Call("arm.ArmState.site_position", state.site_position, ("end_effector",), ("site",),
             accepts={"site": ("None",)}),  # None: the chain's own site
        # planar and workspace
        Call("planar.planar_chain_points", planar.planar_chain_points, (q3, [0.3, 0.3, 0.3]), ("q", "lengths")),
        Call("planar.fk_2link", planar.fk_2link, ([0.3, 0.2], 0.3, 0.25), ("q", "L1", "L2")),
        Call("planar.ik_2link", planar.ik_2link, ([0.3, 0.2], 0.3, 0.25), ("p_target", "L1", "L2")),
        Call("workspace.annulus_radii", workspace.annulus_radii, (0.3, 0.25), ("L1", "L2")),
        Call("workspace.annulus_radii_chain", workspace.annulus_radii_chain, ([0.3, 0.45, 0.1],), ("lengths",)),
        Call("workspace.reach_report", workspace.reach_report, ([0.3, 0.2], 0.3, 0.25), ("p", "L1", "L2")),
        Call("workspace.quick_distance_test", workspace.quick_distance_test, ([0.3, 0.2], [0.0, 0.0], [0.3, 0.25]),
             ("p_target", "p_base", "link_lengths"), aliases={"link_lengths": ("link length",)}),
        Call("workspace.raster_2link", workspace.raster_2link, (20,), ("n_steps",), {"turns": 3}),
        Call("workspace.reach_bound", workspace.reach_bound, (arm6, "end_effector"), ("model", "site")),
        # fk and dh
        Call("fk.KinematicChain.from_model", fk.KinematicChain.from_model, (arm6, "end_effector"), ("model", "site")),
        Call("fk.KinematicChain.fk", chain.fk, (q6,), ("q",)),
        Call("fk.KinematicChain.fk_batch", chain.fk_batch, (np.array([q6, q6]),), ("Q",)),
        Call("fk.KinematicChain.sample_q", chain.sample_q, (3, np.random.default_rng(0)), ("n", "rng")),
        Call("fk.fk_mujoco", fk.fk_mujoco, (arm6, data6, chain, q6), ("model", "data", "chain", "q")),
        Call("dh.dh_transform", dh.dh_transform, (0.1, 0.2, 0.3, 0.4), ("a", "alpha", "d", "theta")),
        Call("dh.dh_table_from_model", dh.dh_table_from_model, (arm6,), ("model",)),
        Call("dh.fk_dh_world", dh.fk_dh_world, (dh.dh_table_from_model(arm6), q6), ("table", "q")),
        Call("dh.modified_dh_transform", dh.modified_dh_transform, (0.1, 0.2, 0.3, 0.4),
             ("a_prev", "alpha_prev", "d", "theta")),
        Call("dh.modified_dh_table", dh.modified_dh_table, (dh.dh_table_from_model(arm6),), ("table",)),
        Call("dh.fk_modified_dh_world", dh.fk_modified_dh_world,
             (dh.modified_dh_table(dh.dh_table_from_model(arm6)), q6), ("table", "q")),
        # jacobian
        Call("jacobian.site_jacobian", jacobian.site_jacobian, (p3, data3, "tip"), ("model", "data", "site")),
        Call("jacobian.motion_plane", jacobian.motion_plane, (p3, data3), ("model", "data"), {"tol": 1e-12}),
        Call("jacobian.task_rows", jacobian.task_rows, (J3, "xz"), ("J_pos", "plane"), {"tol": 1e-9}),
        Call("jacobian.numeric_jacobian", jacobian.numeric_jacobian, (f3, q3), ("f", "q"), {"eps": 1e-6}),
        Call("jacobian.numeric_pose_jacobian", jacobian.numeric_pose_jacobian, (chain3.fk, q3), ("fk", "q")),
        Call("jacobian.manipulability", jacobian.manipulability, (J6,), ("J",)),
        Call("jacobian.joint_torques", jacobian.joint_torques, (np.ones((3, 2)), [1.0, 0.0, 2.0]), ("J", "F")),
        Call("jacobian.force_ellipsoid", jacobian.force_ellipsoid, (np.array([[1.0, 0.2, 0.0], [0.0, 1.0, 0.3]]),),
             ("J",), infinite_ok=True),
        Call("jacobian.body_jacobian", jacobian.body_jacobian, (np.ones((3, 2)), np.ones((3, 2)), np.eye(3)),
             ("J_pos", "J_rot", "R_world_site")),
        Call("jacobian.ellipse_outline", jacobian.ellipse_outline, (J3[[0, 2]],), ("J2",), {"n": 20}),
        Call("jacobian.linearisation_error", jacobian.linearisation_error, (f3, J3, q3, [1.0, 0.0, 0.0], [0.1]),
             ("fk_p", "J", "q", "direction", "norms")),
        # singularity
        Call("singularity.singular_values", singularity.singular_values, (J6,), ("J",)),
        Call("singularity.sigma_min", singularity.sigma_min, (J3,), ("J",), {"plane": "xz"}),
        Call("singularity.lost_direction", singularity.lost_direction, (J6,), ("J",)),
        Call("singularity.pinv_step", singularity.pinv_step, (J3, [0.0, 0.0, 0.01]), ("J", "dx"), {"rcond": 1e-15}),
        Call("singularity.dls_step", singularity.dls_step, (J3, [0.0, 0.0, 0.01], 0.02), ("J", "dx", "lam"), aliases=lam),
        Call("singularity.pinv_gain", singularity.pinv_gain, ([0.1, 0.2],), ("sigma",), {"dx_norm": 0.01},
             infinite_ok=True),  # |Δx|/0 = inf, as documented
        Call("singularity.dls_gain", singularity.dls_gain, ([0.1, 0.2], 0.02), ("sigma", "lam"), {"dx_norm": 0.01},
             aliases=lam),
        Call("singularity.dls_gain_max", singularity.dls_gain_max, (0.02,), ("lam",), aliases=lam),
        Call("singularity.adaptive_damping", singularity.adaptive_damping, (0.01, 0.04, 0.02),
             ("sigma_min", "threshold", "lam_max")),
        Call("singularity.adaptive_dls_step", singularity.adaptive_dls_step,
             (np.array([[1.0, 0.5, 0.2], [0.0, 0.1, 0.05]]), [0.01, 0.02], 0.04, 0.02), ("J", "dx", "threshold", "lam_max")),
        Call("singularity.switched_step", singularity.switched_step,
             (np.array([[1.0, 0.5, 0.2], [0.0, 0.1, 0.05]]), [0.01, 0.02], 0.04, 0.02), ("J", "dx", "threshold", "lam")),
        Call("singularity.step_norms", singularity.step_norms, (J3, [0.0, 0.0, 0.01], 0.02), ("J", "dx", "lam"),
             aliases=lam),
        Call("singularity.twist_jacobian", singularity.twist_jacobian, (arm6, data6), ("model", "data")),
        Call("singularity.shift_reference", singularity.shift_reference, (J6, [0.0, 0.0, 0.1]), ("J6", "r")),
        Call("singularity.check_rcond", singularity.check_rcond, (1e-10,), ("rcond",)),
        # ik
        Call("ik.orientation_error", ik.orientation_error, (R, np.eye(3)), ("R_target", "R_current")),
        Call("ik.IKSolver", ik.IKSolver, (arm6, "end_effector"), ("model", "site")),
        Call("ik.IKSolver.solve", solver.solve, (T[:3, 3],), ("target",), {"q0": np.zeros(6), "max_iter": 30},
             accepts={"q0": ("None",)}),
        Call("ik.solve_ik", ik.solve_ik, (arm6, None, T[:3, 3]), ("model", "data", "target"),
             {"q0": np.zeros(6), "max_iter": 30}, accepts={"data": ("None",), "q0": ("None",)}),
        Call("ik_batch.solve_batch", ik_batch.solve_batch, (chain, T[None, :3, 3]), ("chain", "targets"),
             {"q0": np.zeros(6), "max_iter": 30}, accepts={"q0": ("None",)}),
        Call("jacobian_batch.jacobian_batch", jacobian_batch.jacobian_batch, (chain, q6[None]), ("chain", "Q")),
        # analytic ik, joint space, choice
        Call("ik_analytic.SphericalWristIK", ik_analytic.SphericalWristIK, (arm6,), ("model",)),
        Call("ik_analytic.SphericalWristIK.solve", ik6.solve, (T,), ("T_world_tcp",)),
        Call("ik_analytic.SphericalWristIK.wrist_centre", ik6.wrist_centre, (T,), ("T_world_tcp",)),
        Call("ik_analytic.SphericalWristIK.arm_solutions", ik6.arm_solutions, ([0.3, 0.1, 0.4], 0.0),
             ("p_j1_wc", "q1_hint")),
        Call("ik_analytic.SphericalWristIK.wrist_solutions", ik6.wrist_solutions, (R, 0.0), ("M", "q4_hint")),
        Call("ik_analytic.analytic_ik", ik_analytic.analytic_ik, (arm6, T), ("model", "T_world_tcp")),
        Call("ik_analytic_batch.solve_batch", ik_analytic_batch.solve_batch, (ik6, T[None]), ("ik", "T_world_tcp")),
        Call("joint_space.JointSpace.within", ik6.space.within, (q6,), ("q",)),
        Call("joint_space.JointSpace.into_range", ik6.space.into_range, (q6,), ("q",)),
        Call("joint_space.JointSpace.nearest_alias", ik6.space.nearest_alias, (q6, q6), ("q", "q_ref")),
        Call("ik_choice.select_solution", ik_choice.select_solution, (result6, q6), ("solutions", "q_current")),
        Call("ik_choice.motion_cost", ik_choice.motion_cost, (q6, q6 + 0.1), ("q_from", "q_to")),
        # redundancy and self-motion
        Call("redundancy.nullspace_projector", redundancy.nullspace_projector, (J3,), ("J",)),
        Call("redundancy.task_rank", redundancy.task_rank, (J3,), ("J",)),
        Call("redundancy.degree_of_redundancy", redundancy.degree_of_redundancy, (J3,), ("J",)),
        Call("redundancy.self_motion_step", redundancy.self_motion_step, (J3, q3, [1.0, 0.0, 0.0]), ("J", "q", "z")),
        Call("redundancy.joint_centres", redundancy.joint_centres, (lower3, upper3), ("lower", "upper")),
        Call("redundancy.joint_centring_bias", redundancy.joint_centring_bias, (q3, lower3, upper3),
             ("q", "lower", "upper"), {"gain": 0.05}),
        Call("redundancy.limit_margins", redundancy.limit_margins, (q3, lower3, upper3), ("q", "lower", "upper")),
        Call("redundancy.naive_bias_step", redundancy.naive_bias_step, (J3, [0.0, 0.0, 0.01], q3, lower3, upper3),
             ("J", "e", "q", "lower", "upper")),
        Call("redundancy.projected_bias_step", redundancy.projected_bias_step,
             (J3, [0.0, 0.0, 0.01], q3, lower3, upper3), ("J", "e", "q", "lower", "upper")),
        Call("redundancy.projected_bias", redundancy.projected_bias, (lower3, upper3), ("lower", "upper"),
             {"gain": 0.05, "lam": 0.02}, aliases=lam),
        Call("redundancy.naive_equilibrium_error", redundancy.naive_equilibrium_error, (J3, q3, lower3, upper3),
             ("J", "q", "lower", "upper")),
        Call("self_motion.SelfMotion", self_motion.SelfMotion, (p3, "tip"), ("model", "site"), {"plane": "xz"},
             accepts={"plane": ("None",)}),  # None: a 3-D task
        Call("self_motion.SelfMotion.tip", motion.tip, (q3,), ("q",)),
        Call("self_motion.SelfMotion.correct", motion.correct, (q3, motion.tip(q3)), ("q", "p_hold"),
             {"iterations": 1}),
        Call("self_motion.SelfMotion.path", motion.path, (q3, [1.0, 0.0, 0.0]), ("q_start", "z"),
             {"h": 0.05, "s_max": 0.2}),
        Call("self_motion.SelfMotion.settle", motion.settle, (q3,), ("q_start",), {"steps": 3}),
        # workspace6
        Call("workspace6.wrap_into_limits", workspace6.wrap_into_limits, (np.array([q6]), chain.lower, chain.upper),
             ("Q", "lower", "upper")),
        Call("workspace6.sample_workspace", workspace6.sample_workspace, (chain, 100, 1), ("chain", "n", "seed")),
        Call("workspace6.radial_distance", workspace6.radial_distance, (P, [0.0, 0.0, 0.32]), ("p_world", "p_base")),
        Call("workspace6.reach_statistics", workspace6.reach_statistics, (P, [0.0, 0.0, 0.32]), ("p_world", "p_base"),
             {"radius": 0.66}, accepts={"radius": ("None",)}),  # None: no sphere test
        Call("workspace6.slice_mask", workspace6.slice_mask, (P, "y", 0.0, 0.05), ("p_world", "axis", "value",
                                                                                   "half_width")),
        Call("workspace6.density_grid", workspace6.density_grid, (P,), ("p_world",), {"bins": 10}),
        Call("workspace6.probability_density", workspace6.probability_density, (grid, 200, 0.02),
             ("grid", "n_total", "half_width")),
        Call("workspace6.occupancy", workspace6.occupancy, (P, 0.05), ("p_world", "voxel")),
        Call("workspace6.hole_report", workspace6.hole_report, (occ, occ), ("limited", "unlimited"), {"min_count": 1}),
        # anatomy
        Call("anatomy.joint_kind", anatomy.joint_kind, (arm6, 1), ("model", "j")),
        Call("anatomy.geom_kind", anatomy.geom_kind, (arm6, 1), ("model", "g")),
        Call("anatomy.geom_size_text", anatomy.geom_size_text, ("box", [0.1, 0.2, 0.3]), ("kind", "size"),
             accepts={"kind": ("a string",)}),  # another geom type: its size numbers as they are
        Call("anatomy.joint_text", anatomy.joint_text, (arm6, 1), ("model", "j")),
        Call("anatomy.qpos_slice", anatomy.qpos_slice, (arm6, "j2"), ("model", "joint_name"),
             aliases={"joint_name": ("joint name", "joint named")}),
        Call("anatomy.joint_axes_world", anatomy.joint_axes_world, (arm6, data6, ["j4", "j5"]),
             ("model", "data", "joint_names")),
        Call("anatomy.closest_point_to_lines", anatomy.closest_point_to_lines, (np.eye(3), np.eye(3)),
             ("points", "directions")),
        Call("anatomy.axis_angle_deg", anatomy.axis_angle_deg, ([1.0, 0, 0], [0, 1.0, 0]), ("u", "v")),
        Call("anatomy.end_effector_dof", anatomy.end_effector_dof, (arm6, data6, "end_effector"),
             ("model", "data", "site_name"), {"tol": 1e-9}, aliases={"site_name": ("site name", "site named")}),
        # troubleshooting
        Call("troubleshooting.naive_ik", troubleshooting.naive_ik, (arm6, data6, T[:3, 3]), ("model", "data", "target"),
             {"site": "end_effector", "q0": np.zeros(6), "iterations": 5}),
        Call("troubleshooting.distinct_configurations", troubleshooting.distinct_configurations, (np.array([q6, q6]),),
             ("Q",), {"tol": 1e-3}),
        # trajectory (the capstone's timing and paths)
        Call("trajectory.minimum_jerk", trajectory.minimum_jerk, (0.3,), ("tau",)),
        Call("trajectory.sample_times", trajectory.sample_times, (2.0, 10), ("duration", "n")),
        Call("trajectory.joint_line", trajectory.joint_line, (q6, q6 + 0.1, [0.0, 0.5, 1.0]), ("q_a", "q_b", "s")),
        Call("trajectory.slerp", trajectory.slerp, (R, np.eye(3), 0.5), ("R_a", "R_b", "s")),
        Call("trajectory.pose_line", trajectory.pose_line, (T, np.eye(4), [0.0, 0.5, 1.0]), ("T_a", "T_b", "s")),
        # grasp
        Call("grasp.top_down_rotation", grasp.top_down_rotation, (0.3,), ("yaw",)),
        Call("grasp.grasp_yaws", grasp.grasp_yaws, (0.3,), ("block_yaw",)),
        Call("grasp.BlockTask", grasp.BlockTask, ((-0.35, 0.1), 0.3, (-0.1, -0.38)), ("block_xy", "block_yaw", "place_xy"),
             {"place_yaw": 0.2, "place_height": 0.0}),
        Call("grasp.key_poses", grasp.key_poses, (block_task, 0.3, 0.2), ("task", "grasp_yaw", "place_yaw"),
             {"approach": 0.08, "lift": 0.12}),
        # motion_plan
        Call("motion_plan.PickPlacePlanner", motion_plan.PickPlacePlanner, (home_arm,), ("arm",)),
        Call("motion_plan.PickPlacePlanner.plan", planner.plan, (block_task,), ("task",), {"q_start": home_arm.q},
             accepts={"q_start": ("None",)}),  # None: the planner's arm's q
        Call("motion_plan.path_profile", motion_plan.path_profile, (planner, pick_plan), ("planner", "plan")),
        # physics
        Call("physics.apply_grasp_settings", physics.apply_grasp_settings, (models.load_model("arm6"),), ("model",)),
        Call("physics.Simulation", physics.Simulation, (models.load_model("arm6"),), ("model",), {"grasp_settings": True},
             accepts={"grasp_settings": ("True",)}),  # a flag: True is a valid value
        Call("physics.hold_interval", physics.hold_interval, (pick_plan,), ("plan",)),
        # Simulation.run: every bad value is refused before the first mj_step, so each call stays quick
        Call("physics.Simulation.run", physics.Simulation(models.load_model("arm6")).run, (pick_plan,), ("plan",),
             {"q_start": home_arm.q}, accepts={"q_start": ("None",)}),  # None: the plan's first q
        # arm: the free joint and whole-qpos writes of the capstone
        Call("arm.ArmState.set_free_joint", state.set_free_joint, ("block_free", [-0.3, 0.1, 0.02], [1.0, 0.0, 0.0, 0.0]),
             ("name", "p_world", "quat")),
        Call("arm.ArmState.load_qpos", state.load_qpos, (arm6.qpos0.copy(),), ("qpos",)),
    ]
    return [c for c in registry if c.function is not None]


#: Bad values of the wrong type: accepting one is never right (unless a Call says it means something).
WRONG_TYPE = ("None", "a string", "True", "a complex number", "a complex vector", "an object", "data of another model")


def bad_values() -> list[tuple[str, object]]:
    """What each argument is tried with: the wrong types and values a careless call passes."""
    other_model = mujoco.MjModel.from_xml_string("<mujoco><worldbody><body><joint/><geom size='.1'/>"
                                                 "</body></worldbody></mujoco>")
    return [
        ("None", None), ("a string", "abc"), ("True", True), ("a complex number", 1 + 2j), ("NaN", math.nan),
        ("inf", math.inf), ("-1", -1), ("0", 0), ("1e300", 1e300), ("an empty list", []),
        ("NaN vector", [math.nan] * 3), ("a complex vector", np.array([1 + 1j, 0, 0])),
        ("a 2x2 matrix", np.zeros((2, 2))), ("an object", object()), ("data of another model", mujoco.MjData(other_model)),
    ]


def _numbers(value, depth: int = 0):
    """Every number inside a returned value (arrays, dataclasses, tuples, dicts), for the finiteness check."""
    if depth > 4:
        return
    if isinstance(value, (bool, str, bytes)) or value is None:
        return
    if isinstance(value, (int, float, np.number)):
        yield complex(value) if isinstance(value, (complex, np.complexfloating)) else value
    elif isinstance(value, np.ndarray):
        if value.dtype.kind in "fc":
            yield from value.ravel()[:10_000]
    elif dataclasses.is_dataclass(value) and not isinstance(value, type):
        for f in dataclasses.fields(value):
            yield from _numbers(getattr(value, f.name), depth + 1)
    elif isinstance(value, (list, tuple)):
        for v in value[:50]:
            yield from _numbers(v, depth + 1)
    elif isinstance(value, dict):
        for v in list(value.values())[:50]:
            yield from _numbers(v, depth + 1)


def garbage(value) -> str | None:
    """Why a returned value is silent garbage (NaN, inf or a complex number inside), or None."""
    for x in _numbers(value):
        if isinstance(x, complex) or np.iscomplexobj(x):
            return "a complex number in the result"
        if not math.isfinite(float(x)):
            return "NaN or inf in the result"
    return None


def _alarm(signum, frame):
    raise Hang()


def try_call(call: Call, position, label: str, bad) -> tuple[str, str]:
    """(outcome, detail) of ``call`` with one argument (index or keyword) replaced by ``bad``.

    outcome: "clear" (an error raised by armbook whose message names the argument), "crash" (any
    other exception), "garbage" (a result with NaN, inf or complex numbers in it, or a value of
    the wrong type accepted, see :data:`WRONG_TYPE`), "hang", or "ok" (a value of the right type
    accepted, e.g. 0 for an angle, with a finite result).
    """
    args, kwargs = list(call.args), dict(call.kwargs)
    if isinstance(position, int):
        args[position] = bad
        name = call.names[position]
    else:
        kwargs[position] = bad
        name = position
    old = signal.signal(signal.SIGALRM, _alarm)
    signal.alarm(HANG_SECONDS)
    try:
        result = call.function(*args, **kwargs)
    except Hang:
        return "hang", f"more than {HANG_SECONDS} s"
    except Exception as err:  # noqa: BLE001  (classifying is the point)
        frames = traceback.extract_tb(err.__traceback__)
        raised_by_armbook = bool(frames) and "/armbook/" in frames[-1].filename.replace("\\", "\\\\").replace("\\\\", "/")
        message = str(err)
        named = name in message or any(a in message for a in call.aliases.get(name, ()))
        if raised_by_armbook and named:
            return "clear", f"{type(err).__name__}: {message[:120]}"
        return "crash", f"{type(err).__name__} from {frames[-1].filename.rsplit('/', 1)[-1] if frames else '?'}: " \
                        f"{message[:120]}"
    finally:
        signal.alarm(0)
        signal.signal(signal.SIGALRM, old)
    why = garbage(result)
    if why and not (call.infinite_ok and why.startswith("NaN or inf") and not any(
            isinstance(x, float) and math.isnan(x) for x in _numbers(result))):
        return "garbage", why
    if label in WRONG_TYPE and label not in call.accepts.get(name, ()):
        return "garbage", f"accepted {label} for {name}"
    return "ok", ""


def report(out=sys.stdout) -> Counter:
    """Try every argument of every call with every bad value; print the counts per module."""
    per_module: dict[str, Counter] = defaultdict(Counter)
    examples: dict[str, list[str]] = defaultdict(list)
    for call in calls():
        positions = list(range(len(call.args))) + list(call.kwargs)
        for position in positions:
            for label, bad in bad_values():
                outcome, detail = try_call(call, position, label, bad)
                per_module[call.module][outcome] += 1
                if outcome in ("crash", "garbage", "hang") and len(examples[call.module]) < 400:
                    examples[call.module].append(f"{call.label}({position}={label}): {outcome}: {detail}")
    total = Counter()
    print(f"{'module':<18}{'calls':>7}{'clear':>7}{'ok':>6}{'crash':>7}{'garbage':>9}{'hang':>6}", file=out)
    for module in sorted(per_module):
        c = per_module[module]
        total += c
        print(f"{module:<18}{sum(c.values()):>7}{c['clear']:>7}{c['ok']:>6}{c['crash']:>7}{c['garbage']:>9}"
              f"{c['hang']:>6}", file=out)
    print(f"{'all':<18}{sum(total.values()):>7}{total['clear']:>7}{total['ok']:>6}{total['crash']:>7}"
          f"{total['garbage']:>9}{total['hang']:>6}", file=out)
    if "-v" in sys.argv:
        for module in sorted(examples):
            for line in examples[module]:
                print("  " + line, file=out)
    return total


if __name__ == "__main__":
    sys.path.insert(0, str(Path(__file__).parent))
    report()
