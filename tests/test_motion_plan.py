"""armbook.motion_plan: key configurations by analytic IK, straight tool lines, joint moves, refusals.

Every answer is checked against MuJoCo itself (``mujoco.mj_kinematics`` on a fresh MjData, site
``end_effector``), never against the planner's own FK; the tasks are seeded random ones over the
reachable table area (see ``tests/test_pick_place.py``).
"""

from __future__ import annotations

import math
import re

import mujoco
import numpy as np
import pytest
from test_pick_place import random_task

from armbook.arm import ArmState
from armbook.errors import ArmbookError
from armbook.grasp import BlockTask, key_poses
from armbook.ik_analytic import SphericalWristIK
from armbook.models import load_model
from armbook.motion_plan import (JOINT_SPEED, LINKED, MAX_WAYPOINT_JUMP, SIGMA_MIN_SAFE, TOOL_SPEED, Plan,
                                 PickPlacePlanner, path_profile)
from armbook.physics import Simulation

SEEDS = range(10)
#: Which key poses each straight-line segment joins.
LINES = {"approach": ("pre_grasp", "grasp"), "lift": ("grasp", "lift"), "lower": ("carry", "pre_place"),
         "place": ("pre_place", "place"), "retreat": ("place", "retreat")}


@pytest.fixture(scope="module")
def arm():
    return ArmState.load("arm6", keyframe="home")


@pytest.fixture(scope="module")
def planner(arm):
    return PickPlacePlanner(arm)


@pytest.fixture(scope="module")
def plans(planner, arm):
    return {seed: planner.plan(random_task(seed), arm.q) for seed in SEEDS}


class FreshFK:
    """MuJoCo's own FK of the TCP on a fresh model and MjData: no state shared with the planner."""

    def __init__(self) -> None:
        self.model = load_model("arm6")
        self.data = mujoco.MjData(self.model)
        self.site = self.model.site("end_effector").id
        self.adr = [self.model.joint(f"j{k}").qposadr[0] for k in range(1, 7)]

    def __call__(self, q) -> np.ndarray:
        self.data.qpos[self.adr] = q
        mujoco.mj_kinematics(self.model, self.data)
        T = np.eye(4)
        T[:3, :3] = self.data.site_xmat[self.site].reshape(3, 3)
        T[:3, 3] = self.data.site_xpos[self.site]
        return T


FK = FreshFK()


def wrapped(a: np.ndarray) -> np.ndarray:
    return np.remainder(a + math.pi, 2 * math.pi) - math.pi


@pytest.mark.parametrize("seed", SEEDS)
def test_seeded_reachable_tasks_are_planned(plans, seed):
    plan = plans[seed]
    assert plan.ok, f"{plan.task}: {plan.message}"
    assert re.match(r"planned: \d+ segments, \d+\.\d s; grasp on the .+ branch, place on the .+ branch", plan.message)


@pytest.mark.parametrize("seed", SEEDS)
def test_every_key_configuration_reproduces_its_key_pose_by_mujoco_fk(plans, seed):
    plan = plans[seed]
    poses = key_poses(plan.task, plan.grasp_yaw, plan.place_yaw)
    assert set(plan.key_q) == set(poses)
    for name, q in plan.key_q.items():
        np.testing.assert_allclose(FK(q), poses[name], atol=1e-9, err_msg=name)


@pytest.mark.parametrize("seed", SEEDS)
def test_every_planned_sample_is_within_the_joint_limits(plans, arm, seed):
    t, q, g, names = plans[seed].samples()
    assert np.all(q >= arm.lower) and np.all(q <= arm.upper), (q.min(axis=0), q.max(axis=0))
    assert np.all((g >= 0.0) & (g <= 0.03))  # the fingers' ctrlrange
    assert np.all(np.diff(t) > 0) and t[0] == 0.0 and len(names) == len(t)


@pytest.mark.parametrize("seed", SEEDS)
def test_line_segments_keep_the_tcp_on_the_straight_line(plans, seed):
    """At every waypoint MuJoCo's FK puts the TCP within 1 mm of the segment between the key poses."""
    plan = plans[seed]
    poses = key_poses(plan.task, plan.grasp_yaw, plan.place_yaw)
    lines = [s for s in plan.segments if s.kind == "line"]
    assert sorted(s.name for s in lines) == sorted(LINES)
    for seg in lines:
        a, b = (poses[n][:3, 3] for n in LINES[seg.name])
        u = (b - a) / np.linalg.norm(b - a)
        for q in seg.q:
            T = FK(q)
            along = np.clip((T[:3, 3] - a) @ u, 0.0, np.linalg.norm(b - a))
            assert np.linalg.norm(T[:3, 3] - (a + along * u)) <= 1e-3, seg.name
            # the tool stays pointing down while it moves on the line (slerp between two top-down poses)
            assert T[2, 0] == pytest.approx(1.0, abs=1e-3), seg.name
        np.testing.assert_allclose(FK(seg.q[0])[:3, 3], a, atol=1e-4, err_msg=seg.name)
        np.testing.assert_allclose(FK(seg.q[-1])[:3, 3], b, atol=1e-4, err_msg=seg.name)


@pytest.mark.parametrize("seed", SEEDS)
def test_linked_key_poses_share_one_branch(plans, seed):
    """Each linked group's key configurations are all analytic answers of one branch, the plan's."""
    plan = plans[seed]
    ik = SphericalWristIK(load_model("arm6"))
    poses = key_poses(plan.task, plan.grasp_yaw, plan.place_yaw)
    assert len(plan.branches) == 2
    for group, branch in zip(LINKED, plan.branches):
        for name in group:
            solutions = ik.solve(poses[name]).solutions
            match = min(solutions, key=lambda s: np.abs(wrapped(s.q - plan.key_q[name])).max())
            assert np.abs(wrapped(match.q - plan.key_q[name])).max() < 1e-6, name
            assert match.branch == branch, (name, match.branch, branch)


@pytest.mark.parametrize("seed", SEEDS)
def test_no_jump_between_consecutive_samples(plans, seed):
    """Line waypoints: at most MAX_WAYPOINT_JUMP apart; joint moves: never faster than JOINT_SPEED."""
    plan = plans[seed]
    for seg in plan.segments:
        steps = np.abs(np.diff(seg.q, axis=0))
        if seg.kind in ("line", "grip"):
            assert steps.max() <= MAX_WAYPOINT_JUMP, (seg.name, steps.max())
        if seg.kind == "grip":
            assert steps.max() == 0.0, seg.name  # the arm holds still while the gripper moves
        if seg.kind == "joint":
            speed = steps / np.diff(seg.t)[:, None]
            assert speed.max() <= JOINT_SPEED * (1 + 1e-9), (seg.name, speed.max())
    # the joined samples: consecutive segments meet where the one before ended
    for a, b in zip(plan.segments, plan.segments[1:]):
        np.testing.assert_allclose(b.q[0], a.q[-1], atol=1e-12, err_msg=f"{a.name} -> {b.name}")
        assert b.t[0] == pytest.approx(a.t[-1], abs=1e-12)


@pytest.mark.parametrize("seed", SEEDS[:4])
def test_path_profile_against_mujoco_fk(plans, planner, seed):
    plan = plans[seed]
    profile = path_profile(planner, plan)
    t, q, _, names = plan.samples()
    assert profile.segment == names and profile.q.shape == (len(t), 6)
    p = np.array([FK(qk)[:3, 3] for qk in q])
    np.testing.assert_allclose(profile.tool_speed, np.linalg.norm(np.gradient(p, t, axis=0), axis=1), atol=1e-9)
    on_lines = np.array([n in LINES for n in names])
    assert profile.tool_speed[on_lines].max() <= 1.05 * TOOL_SPEED
    for name, qk in plan.key_q.items():
        k = int(np.argmin(np.abs(q - qk).max(axis=1)))
        assert profile.sigma_min[k] >= SIGMA_MIN_SAFE, name
    assert np.all(profile.limit_margin > 0) and np.all(profile.limit_margin <= 0.5)


def test_command_interpolates_the_samples(plans):
    plan = plans[0]
    t, q, g, _ = plan.samples()
    for k in (0, 5, len(t) // 2, len(t) - 1):
        q_k, g_k = plan.command(float(t[k]))
        np.testing.assert_allclose(q_k, q[k], atol=1e-12)
        assert g_k == pytest.approx(g[k])
    q_end, _ = plan.command(plan.duration + 10.0)
    np.testing.assert_allclose(q_end, q[-1])


# --- refusals, with the numbers, before any motion -----------------------------------------------

REACH = re.compile(r"^refused before any motion: pre-grasp: no solution: the wrist centre is (\d+\.\d+) m from the "
                   r"shoulder \(J2 axis\), but upper arm \((\d+\.\d+) m\) and forearm \((\d+\.\d+) m\) only reach "
                   r"distances from (\d+\.\d+) to (\d+\.\d+) m$")
LIMIT = re.compile(r"^refused before any motion: (grasp|pre-grasp|lift): every solution breaks a joint limit; the "
                   r"closest \((.+)\) needs (j\d) = (-?\d+\.\d) deg, outside its range (-?\d+\.\d) \.\. (-?\d+\.\d) deg$")


@pytest.mark.parametrize("block_xy", [(-0.9, 0.0), (0.0, 0.85), (0.6, -0.6)])
def test_a_block_out_of_reach_is_refused_with_the_distances(planner, arm, block_xy):
    plan = planner.plan(BlockTask(block_xy, 0.2, (-0.1, -0.38)), arm.q)
    assert not plan.ok and not plan.segments and not plan.key_q
    found = REACH.match(plan.message)
    assert found, plan.message
    distance, a, b, low, high = map(float, found.groups())
    assert low == pytest.approx(abs(a - b), abs=1e-3) and high == pytest.approx(a + b, abs=1e-3)
    assert distance > high
    # the distance is the wrist centre's from the shoulder: about the block's distance from the J1 axis
    assert abs(distance - math.hypot(*block_xy)) < 0.1


@pytest.mark.parametrize("place_xy", [(-0.9, 0.0), (0.1, 0.9)])
def test_a_place_target_out_of_reach_is_refused(planner, arm, place_xy):
    plan = planner.plan(BlockTask((-0.35, 0.1), 0.2, place_xy), arm.q)
    assert not plan.ok and not plan.segments
    assert plan.message.startswith("refused before any motion: carry: no solution: the wrist centre is "), plan.message
    assert "only reach distances from" in plan.message


@pytest.mark.parametrize("block_xy", [(0.35, 0.01), (0.3, -0.02), (0.42, 0.0)])
def test_a_block_behind_the_arm_is_refused_with_the_joint_and_its_range(planner, arm, block_xy):
    plan = planner.plan(BlockTask(block_xy, 0.0, (-0.1, -0.38)), arm.q)
    assert not plan.ok and not plan.segments
    found = LIMIT.match(plan.message)
    assert found, plan.message
    _, branch, joint, value, low, high = found.groups()
    value, low, high = float(value), float(low), float(high)
    assert not (low <= value <= high)
    k = arm.names.index(joint)
    assert low == pytest.approx(math.degrees(arm.lower[k]), abs=0.05)
    assert high == pytest.approx(math.degrees(arm.upper[k]), abs=0.05)


@pytest.mark.parametrize("block_xy", [(-0.9, 0.0), (0.35, 0.01)])
def test_a_refused_plan_is_not_run(planner, arm, block_xy):
    plan = planner.plan(BlockTask(block_xy, 0.0, (-0.1, -0.38)), arm.q)
    sim = Simulation.load()
    sim.data.time = 1.25
    qpos_before = sim.data.qpos.copy()
    result = sim.run(plan, arm.q)
    assert not result.ok and result.message == plan.message
    assert len(result.t) == 0 and result.sim_seconds == 0.0 and result.problems == (plan.message,)
    assert sim.data.time == 1.25  # not a single mj_step
    np.testing.assert_array_equal(sim.data.qpos, qpos_before)


def test_planning_moves_nothing(arm):
    planner = PickPlacePlanner(arm)
    qpos = arm.data.qpos.copy()
    plan = planner.plan(random_task(0))
    assert plan.ok
    np.testing.assert_array_equal(arm.data.qpos, qpos)
    np.testing.assert_allclose(plan.segments[0].q[0], arm.q)  # starts from the planner's arm by default


def test_plan_refuses_bad_arguments(planner):
    task = random_task(0)
    for name, call in [("task", lambda: planner.plan((-0.35, 0.1))),
                       ("q_start", lambda: planner.plan(task, np.zeros(5))),
                       ("q_start", lambda: planner.plan(task, [math.nan] * 6)),
                       ("arm", lambda: PickPlacePlanner(load_model("arm6")))]:
        with pytest.raises(ArmbookError) as err:
            call()
        assert name in str(err.value), str(err.value)


def test_path_profile_of_a_refused_plan_is_refused(planner):
    plan = planner.plan(BlockTask((-0.9, 0.0), 0.0, (-0.1, -0.38)))
    with pytest.raises(ArmbookError, match="the plan failed"):
        path_profile(planner, plan)
    assert isinstance(plan, Plan) and plan.duration == 0.0


def _key_configurations_afresh(planner, task, q_start):
    """The readable search: every yaw pair's seven poses solved afresh, every σ_min recomputed."""
    from armbook.grasp import KEY_POSES, grasp_yaws
    best, failure = None, None
    for grasp_yaw in grasp_yaws(task.block_yaw):
        for place_yaw in grasp_yaws(task.place_yaw):
            poses = key_poses(task, grasp_yaw, place_yaw)
            results = {name: planner.ik.solve(T, q_hint=q_start) for name, T in poses.items()}
            first = planner._linked_group(results, LINKED[0], q_start)
            if isinstance(first, str):
                failure = failure or first
                continue
            second = planner._linked_group(results, LINKED[1], first[2][-1])
            if isinstance(second, str):
                failure = failure or second
                continue
            cost = first[0] + second[0]
            if best is None or cost < best[0]:
                key_q = dict(zip(LINKED[0] + LINKED[1], first[2] + second[2]))
                best = (cost, {n: key_q[n] for n in KEY_POSES}, (first[1], second[1]), grasp_yaw, place_yaw, poses)
    return best if best is not None else failure


@pytest.mark.parametrize("seed", SEEDS)
def test_key_configurations_solve_each_pose_once_with_the_same_answer(planner, arm, seed):
    task = random_task(seed)
    tasks = [task, BlockTask((0.05, 0.0), 0.3, (-0.35, 0.05), 0.0), BlockTask((-0.9, 0.0), 0.3, (-0.35, 0.05), 0.0)]
    for t in tasks if seed == 0 else [task]:
        fast, slow = planner.key_configurations(t, arm.q), _key_configurations_afresh(planner, t, arm.q)
        assert planner._usable_memo is None
        if isinstance(slow, str):
            assert fast == slow
            continue
        assert fast[0] == slow[0] and fast[2:5] == slow[2:5]
        for name in slow[1]:
            np.testing.assert_array_equal(fast[1][name], slow[1][name])
            np.testing.assert_array_equal(fast[5][name], slow[5][name])
