"""Issue 13's acceptance test: the whole pick and place, planned and run on MuJoCo's physics.

Twenty seeded tasks over the reachable table area: block and place target each at 0.28 to
0.45 m from the J1 axis, at any azimuth J1 can face, with random yaws. In every run the block
must end within 5 mm of its target and within 5 deg of upright, stay in the gripper from the
lift to the release (slip at most 5 mm), and no joint may leave its range. Low friction must
fail honestly, with the slip and when it happened.

The reachable area: arm6's front branch faces -X of link1, so a block at azimuth θ (from +X)
needs q1 = θ - π, and J1's range (±170°) leaves a 10° wedge about +X that only the back branch
could reach, which breaks J2's limit there (tests/test_motion_plan.py checks that refusal). The
area sampled here is the chapter's (``table_tasks``): every azimuth outside that wedge, with a
2° margin, J1's limit read from the model.
"""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from armbook.arm import ArmState
from armbook.grasp import BlockTask
from armbook.models import name_to_id
from armbook.motion_plan import PickPlacePlanner
from armbook.physics import JOINT_SLACK, SLIP_LIMIT, Simulation, hold_interval
from armbook.studies.ch11_pick_and_place import TABLE_RING, table_tasks, table_turn

SEED = 2026
N_RUNS = 20
TASKS = table_tasks(N_RUNS, SEED)  # the chapter's own definition of the area (armbook.studies.ch11_pick_and_place)


def random_task(seed: int) -> BlockTask:
    """Seeded task number ``seed`` of the reachable table area."""
    return TASKS[seed]


@pytest.fixture(scope="module")
def arm():
    return ArmState.load("arm6", keyframe="home")


@pytest.fixture(scope="module")
def planner(arm):
    return PickPlacePlanner(arm)


@pytest.fixture(scope="module")
def sim():
    return Simulation.load()


@pytest.mark.parametrize("seed", range(N_RUNS))
def test_pick_and_place_on_physics(seed, arm, planner, sim):
    task = random_task(seed)
    plan = planner.plan(task, arm.q)
    assert plan.ok, f"task {seed} ({task}) inside the reachable area was refused: {plan.message}"
    result = sim.run(plan, arm.q)
    assert result.ok, f"task {seed} ({task}): {result.message}"
    # the verdict's numbers, checked again here from the recording itself
    p_final = result.p_block[-1]
    assert np.linalg.norm(p_final - task.place_centre) <= 0.005, p_final
    assert result.placement_error <= 0.005
    assert result.tilt <= math.radians(5)
    assert result.max_slip <= SLIP_LIMIT == 0.005
    assert result.joint_excess <= JOINT_SLACK
    q_arm = result.qpos[:, arm.qpos_adr]
    assert np.all(q_arm >= arm.lower - JOINT_SLACK) and np.all(q_arm <= arm.upper + JOINT_SLACK)
    # the block was really carried: it started at its start and was lifted by the gripper in between
    np.testing.assert_allclose(result.p_block[0], task.block_centre, atol=1e-9)
    held_from, held_to = hold_interval(plan)
    held = (result.t >= held_from) & (result.t <= held_to)
    assert held.any() and result.p_block[held, 2].max() > task.block_centre[2] + 0.08
    assert (result.held == held).all() and np.all(result.slip[~held] == 0.0)
    assert result.sim_seconds == pytest.approx(result.t[-1]) and result.sim_seconds >= plan.duration


def test_low_friction_slips_and_says_so(arm, planner):
    sim = Simulation.load()
    for geom in ("finger_left_pad", "finger_right_pad", "block_geom"):
        sim.model.geom_friction[name_to_id(sim.model, "geom", geom), 0] = 0.05
    plan = planner.plan(random_task(0), arm.q)
    assert plan.ok, plan.message
    result = sim.run(plan, arm.q)
    assert not result.ok
    found = re.search(r"the block slipped (\d+\.\d) mm in the gripper by t = (\d+\.\d\d) s \((.+?)\); "
                      r"the limit is 5\.0 mm", result.message)
    assert found, result.message
    slipped, when = float(found[1]), float(found[2])
    assert slipped >= 5.0 and result.max_slip > SLIP_LIMIT  # the first frame past 5 mm, printed to 0.1 mm
    held_from, held_to = hold_interval(plan)
    assert held_from <= when <= held_to
    # the first recorded frame past the limit is the one named
    k = int(np.argmax(result.slip > SLIP_LIMIT))
    assert when == pytest.approx(result.t[k], abs=0.005) and slipped == pytest.approx(1e3 * result.slip[k], abs=0.05)
    assert result.message.startswith("failed: ") and result.problems
    # and the block did not get to its target: the failure is real, not a miscount
    assert result.placement_error > 0.005


def test_the_sampled_area_is_what_it_says():
    tasks = table_tasks(250, SEED + 1)
    xy = np.array([p for task in tasks for p in (task.block_xy, task.place_xy)])
    r = np.hypot(xy[:, 0], xy[:, 1])
    theta = np.abs(np.arctan2(xy[:, 1], xy[:, 0]))  # 0 at +X, behind the arm
    assert r.min() >= TABLE_RING[0] and r.max() <= TABLE_RING[1]
    assert math.degrees(table_turn()) == pytest.approx(168.0, abs=0.01)  # J1's ±170° less the 2° margin
    assert theta.min() >= math.pi - table_turn() - 1e-12
    assert theta.min() < math.radians(14) and theta.max() > math.radians(175)  # both edges are sampled


def test_the_benchmark_runs(repo):
    """Smoke run of benchmarks/pick_place.py (two tasks), as the other benchmarks are run by their tests."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "pick_place.py"), "--n", "2"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert "2 of 2 planned, 2 of 2 placed" in out, out
    for row in ("planning (plan)", "simulation (run)", "whole task"):
        assert re.search(rf"{re.escape(row)}\s+median\s+\d+\.\d+ s\s+min\s+\d+\.\d+ s\s+max\s+\d+\.\d+ s", out), out
    assert re.search(r"simulated-to-wall time ratio median\s+\d+\.\dx", out), out
    assert re.search(r"load average \(1, 5, 15 min\): before \d+\.\d\d", out), out


def test_a_raised_place_target_without_a_platform_fails_honestly(arm, planner, sim):
    """arm6.xml has no platform: a place_height of 5 cm is planned, and the run says the block fell short."""
    base = random_task(1)
    task = BlockTask(base.block_xy, base.block_yaw, base.place_xy, base.place_yaw, place_height=0.05)
    plan = planner.plan(task, arm.q)
    assert plan.ok, plan.message
    result = sim.run(plan, arm.q)
    assert not result.ok
    found = re.search(r"the block ended (\d+\.\d) mm from its place target \(allowed 5\.0 mm\)", result.message)
    assert found and float(found[1]) == pytest.approx(50.0, abs=3.0), result.message
