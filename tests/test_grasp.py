"""armbook.grasp: the top-down grasp rotation, the cube's four grasp directions, the key poses, BlockTask.

The rotation is checked against the model itself: with the arm at an analytic-IK answer for a
top-down pose, MuJoCo's FK must put the fingers' slide axes along the grasp's y and the tool
(from the wrist to the TCP) straight down.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from armbook.errors import ArmbookError
from armbook.grasp import (APPROACH, BLOCK_HALF, GRASP_ABOVE_CENTRE, KEY_POSES, LIFT, BlockTask, grasp_yaws, key_poses,
                           top_down_rotation)
from armbook.ik_analytic import SphericalWristIK
from armbook.models import load

YAWS = np.linspace(-math.pi, math.pi, 37)


@pytest.mark.parametrize("yaw", YAWS)
def test_top_down_rotation_is_a_rotation_pointing_the_tool_down(yaw):
    R = top_down_rotation(float(yaw))
    np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-15)
    assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-15)
    np.testing.assert_allclose(R @ [-1.0, 0.0, 0.0], [0.0, 0.0, -1.0], atol=1e-15)  # the tool, -x, points down
    np.testing.assert_allclose(R[:, 1], [math.cos(yaw), math.sin(yaw), 0.0], atol=1e-15)  # fingers close along yaw
    assert abs(R[2, 1]) < 1e-15 and abs(R[2, 2]) < 1e-15  # y and z horizontal


@pytest.mark.parametrize("yaw", [-2.5, -1.0, 0.0, 0.4, 1.3, 2.9])
def test_the_model_agrees_fingers_close_along_y_and_the_tool_points_down(yaw):
    model, data = load("arm6")
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = top_down_rotation(yaw), [-0.35, 0.1, 0.03]
    solutions = [s for s in SphericalWristIK(model).solve(T).solutions if s.within_limits]
    assert solutions
    data.qpos[:6] = solutions[0].q
    mujoco.mj_kinematics(model, data)
    site = model.site("end_effector").id
    np.testing.assert_allclose(data.site_xpos[site], T[:3, 3], atol=1e-9)
    for finger, sign in (("finger_left", 1.0), ("finger_right", -1.0)):
        axis = data.xaxis[model.joint(finger).id]
        np.testing.assert_allclose(axis, sign * T[:3, 1], atol=1e-9)  # finger_left opens towards +y
    wrist_to_tcp = data.site_xpos[site] - data.xpos[model.body("link6").id]
    np.testing.assert_allclose(wrist_to_tcp / np.linalg.norm(wrist_to_tcp), [0, 0, -1], atol=1e-9)


@pytest.mark.parametrize("yaw", np.linspace(-3.1, 3.1, 23))
def test_grasp_yaws_are_the_four_quarter_turns(yaw):
    yaws = grasp_yaws(float(yaw))
    assert yaws.shape == (4,)
    assert np.all(yaws > -math.pi) and np.all(yaws <= math.pi)
    turns = np.sort(np.mod(yaws - yaw, 2 * math.pi))
    np.testing.assert_allclose(turns, [0, math.pi / 2, math.pi, 3 * math.pi / 2], atol=1e-12)
    # the same grasp of the cube: the closing directions are ±(cos ψ, sin ψ) and ±(-sin ψ, cos ψ)
    y_axes = np.array([top_down_rotation(float(v))[:, 1] for v in yaws])
    along = np.abs(y_axes @ [math.cos(yaw), math.sin(yaw), 0.0])
    assert sorted(np.round(along, 12)) == [0.0, 0.0, 1.0, 1.0]


@pytest.mark.parametrize("yaw", [-math.pi, math.pi, -math.pi / 2, math.pi / 2, 3 * math.pi / 2, -3 * math.pi / 2])
def test_grasp_yaws_stay_in_the_documented_interval_at_the_half_turns(yaw):
    """(-π, π] as documented: a half turn is π, never -π (math.remainder returns either)."""
    yaws = grasp_yaws(yaw)
    assert np.all(yaws > -math.pi) and np.all(yaws <= math.pi), yaws


def random_task(rng: np.random.Generator, height: float = 0.0) -> BlockTask:
    return BlockTask(tuple(rng.uniform(-0.4, 0.4, 2)), rng.uniform(-3, 3), tuple(rng.uniform(-0.4, 0.4, 2)),
                     rng.uniform(-3, 3), height)


@pytest.mark.parametrize("seed", range(10))
def test_key_poses_order_heights_and_rotations(seed):
    rng = np.random.default_rng(seed)
    height = [0.0, 0.05][seed % 2]
    task = random_task(rng, height)
    gy, py = float(rng.uniform(-3, 3)), float(rng.uniform(-3, 3))
    poses = key_poses(task, gy, py)
    assert tuple(poses) == KEY_POSES == ("pre_grasp", "grasp", "lift", "carry", "pre_place", "place", "retreat")
    z_grasp = BLOCK_HALF + GRASP_ABOVE_CENTRE
    z_place = height + BLOCK_HALF + GRASP_ABOVE_CENTRE
    expected = {"pre_grasp": (task.block_xy, z_grasp + APPROACH), "grasp": (task.block_xy, z_grasp),
                "lift": (task.block_xy, z_grasp + LIFT), "carry": (task.place_xy, z_place + LIFT),
                "pre_place": (task.place_xy, z_place + APPROACH), "place": (task.place_xy, z_place),
                "retreat": (task.place_xy, z_place + APPROACH)}
    for name, T in poses.items():
        xy, z = expected[name]
        np.testing.assert_allclose(T[:3, 3], [*xy, z], atol=1e-15, err_msg=name)
        yaw = gy if name in ("pre_grasp", "grasp", "lift") else py
        np.testing.assert_allclose(T[:3, :3], top_down_rotation(yaw), atol=1e-15, err_msg=name)
        np.testing.assert_allclose(T[3], [0, 0, 0, 1])
    np.testing.assert_allclose(task.block_centre, [*task.block_xy, BLOCK_HALF])
    np.testing.assert_allclose(task.place_centre, [*task.place_xy, height + BLOCK_HALF])
    # the pad tips stop above the table: TCP height - pad half length (2.5 cm) > 0
    assert poses["grasp"][2, 3] - 0.025 > 0


def test_key_poses_take_approach_and_lift():
    task = BlockTask((-0.3, 0.1), 0.0, (-0.1, -0.3))
    poses = key_poses(task, 0.0, 0.0, approach=0.05, lift=0.2)
    assert poses["pre_grasp"][2, 3] - poses["grasp"][2, 3] == pytest.approx(0.05)
    assert poses["lift"][2, 3] - poses["grasp"][2, 3] == pytest.approx(0.2)
    assert poses["carry"][2, 3] - poses["place"][2, 3] == pytest.approx(0.2)


def test_block_task_normalises_its_numbers():
    task = BlockTask(np.array([-0.3, 0.1]), np.float32(0.5), [0.2, -0.3], 1, 0)
    assert task.block_xy == (-0.3, 0.1) and type(task.block_xy[0]) is float
    assert task.place_xy == (0.2, -0.3) and type(task.place_height) is float
    assert task.block_yaw == pytest.approx(0.5) and task.place_yaw == 1.0


BAD_TASKS = [
    ("block_xy", dict(block_xy=(math.nan, 0.1))),
    ("block_xy", dict(block_xy=(0.1,))),
    ("block_xy", dict(block_xy=(0.1, 0.2, 0.3))),
    ("block_xy", dict(block_xy="ab")),
    ("block_xy", dict(block_xy=("0.1", 0.2))),
    ("block_xy", dict(block_xy=0.3)),
    ("block_xy", dict(block_xy=(math.inf, 0.0))),
    ("place_xy", dict(place_xy=(0.1, math.nan))),
    ("place_xy", dict(place_xy=[[0.1, 0.2]])),
    ("place_xy", dict(place_xy=None)),
    ("block_yaw", dict(block_yaw=math.nan)),
    ("block_yaw", dict(block_yaw="0.3")),
    ("block_yaw", dict(block_yaw=None)),
    ("place_yaw", dict(place_yaw=math.inf)),
    ("place_yaw", dict(place_yaw=1j)),
    ("place_height", dict(place_height=-0.01)),
    ("place_height", dict(place_height=math.nan)),
    ("place_height", dict(place_height="0")),
]


@pytest.mark.parametrize("name, change", BAD_TASKS, ids=[f"{n}-{k}" for k, (n, _) in enumerate(BAD_TASKS)])
def test_block_task_refuses_bad_values(name, change):
    args = dict(block_xy=(-0.3, 0.1), block_yaw=0.2, place_xy=(0.1, -0.3), place_yaw=0.0, place_height=0.0)
    args.update(change)
    with pytest.raises(ArmbookError) as err:
        BlockTask(**args)
    assert name in str(err.value), str(err.value)


def test_key_poses_refuse_bad_arguments_naming_them():
    task = BlockTask((-0.3, 0.1), 0.0, (-0.1, -0.3))
    for name, call in [("task", lambda: key_poses((-0.3, 0.1), 0.0, 0.0)),
                       ("approach", lambda: key_poses(task, 0.0, 0.0, approach=-0.01)),
                       ("lift", lambda: key_poses(task, 0.0, 0.0, lift=math.nan))]:
        with pytest.raises(ArmbookError) as err:
            call()
        assert name in str(err.value), str(err.value)
    for name in ("grasp_yaw", "place_yaw"):  # the yaws must be named too, not as "yaw"
        with pytest.raises(ArmbookError) as err:
            key_poses(task, **{"grasp_yaw": 0.0, "place_yaw": 0.0, name: math.nan})
        assert name in str(err.value), str(err.value)
