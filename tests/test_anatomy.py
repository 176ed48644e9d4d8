"""Chapter 1's anatomy helpers: lines meeting in a point, state sizes, the wrist, the explorer."""

import math
import re
import subprocess
import sys

import mujoco
import numpy as np
import pytest

from armbook.anatomy import axis_angle_deg, body_tree, closest_point_to_lines, dof_table, end_effector_dof, format_body_tree, geom_size_text, joint_axes_world, joint_table, qpos_slice, qvel_slice, wrist_axes_centre
from armbook.joints import path_joints, sample_q
from armbook.joints import scalar_joints, set_q
from armbook.models import UnknownNameError, available_models, body_id, joint_id, load, site_id

ARM_JOINTS = [j.name for j in path_joints(load("arm6")[0], "end_effector")]  # j1..j6

RNG = np.random.default_rng(20261201)


def random_rotation(rng) -> np.ndarray:
    Q, R = np.linalg.qr(rng.normal(size=(3, 3)))
    Q = Q * np.sign(np.diag(R))
    return Q if np.linalg.det(Q) > 0 else -Q


# --- closest_point_to_lines -------------------------------------------------------------------


def test_lines_through_a_known_point():
    for _ in range(200):
        x_true = RNG.uniform(-1, 1, 3)
        n = int(RNG.integers(2, 6))
        directions = RNG.normal(size=(n, 3)) * RNG.uniform(0.1, 10, (n, 1))  # any lengths
        points = x_true + RNG.uniform(-2, 2, (n, 1)) * directions  # a different point on each line
        x, distances = closest_point_to_lines(points, directions)
        assert np.allclose(x, x_true, atol=1e-9)
        assert distances.shape == (n,) and distances.max() < 1e-9


def test_skew_lines_with_known_distance():
    # Line 1: the x axis; line 2: parallel to y at height h. Closest point midway, h/2 from each.
    for _ in range(100):
        h = RNG.uniform(0.01, 2.0)
        R, t = random_rotation(RNG), RNG.uniform(-1, 1, 3)
        points = np.array([[RNG.uniform(-1, 1), 0, 0], [0, RNG.uniform(-1, 1), h]]) @ R.T + t
        directions = np.array([[1.0, 0, 0], [0, 1.0, 0]]) @ R.T
        x, distances = closest_point_to_lines(points, directions)
        assert np.allclose(x, R @ [0, 0, h / 2] + t, atol=1e-12)
        assert np.allclose(distances, [h / 2, h / 2], atol=1e-12)


def test_least_squares_point_beats_its_neighbours():
    points, directions = RNG.normal(size=(4, 3)), RNG.normal(size=(4, 3))
    x, distances = closest_point_to_lines(points, directions)

    def cost(y):  # sum of squared distances from y to the lines
        return sum(np.linalg.norm(np.cross(y - p, d / np.linalg.norm(d))) ** 2 for p, d in zip(points, directions))

    assert math.isclose(cost(x), float(np.sum(distances ** 2)), rel_tol=1e-9)
    for _ in range(50):
        assert cost(x + RNG.normal(scale=1e-3, size=3)) > cost(x)


def test_parallel_lines_are_an_error():
    with pytest.raises(ValueError, match="parallel"):
        closest_point_to_lines([[0, 0, 0], [0, 1, 0]], [[1, 0, 0], [-2, 0, 0]])
    with pytest.raises(ValueError, match="parallel"):
        closest_point_to_lines([[0, 0, 0], [0, 1, 0], [0, 0, 1]], [[1, 0, 0], [1, 1e-9, 0], [3, 0, 0]])
    with pytest.raises(ValueError, match="parallel"):  # the same line twice
        closest_point_to_lines([[0, 0, 0], [1, 0, 0]], [[1, 0, 0], [1, 0, 0]])


@pytest.mark.parametrize("points, directions, message", [
    ([[0, 0, 0]], [[1, 0, 0]], "at least 2"),
    ([[0, 0], [1, 1]], [[1, 0], [0, 1]], r"shape \(n, 3\)"),
    ([0, 0, 0], [1, 0, 0], r"shape \(n, 3\)"),
    ([[0, 0, 0], [1, 1, 1]], [[1, 0, 0]], "same shape"),
    ([[0, 0, 0], [1, np.nan, 1]], [[1, 0, 0], [0, 1, 0]], "finite"),
    ([[0, 0, 0], [1, 1, 1]], [[1, 0, 0], [0, np.inf, 0]], "finite"),
    ([[0, 0, 0], [1, 1, 1]], [[1, 0, 0], [0, 0, 0]], "direction 1 is the zero vector"),
])
def test_bad_lines(points, directions, message):
    with pytest.raises(ValueError, match=message):
        closest_point_to_lines(points, directions)


def test_axis_angle():
    assert axis_angle_deg([1, 0, 0], [2, 0, 0]) == 0.0
    assert math.isclose(axis_angle_deg([1, 0, 0], [0, 0, 3]), 90.0)
    assert math.isclose(axis_angle_deg([1, 0, 0], [-1, 0, 0]), 180.0)
    assert math.isclose(axis_angle_deg([1, 0, 0], [math.cos(1e-7), math.sin(1e-7), 0]), math.degrees(1e-7), rel_tol=1e-6)
    for bad in ([0, 0, 0], [1, 0], [np.nan, 0, 1]):
        with pytest.raises(ValueError):
            axis_angle_deg([1, 0, 0], bad)


# --- the model tables -------------------------------------------------------------------------


@pytest.mark.parametrize("name", available_models())
def test_dof_table_sums_to_nq_and_nv(name):
    model, _ = load(name)
    rows = dof_table(model)
    assert len(rows) == model.njnt
    assert sum(r.qpos_width for r in rows) == model.nq
    assert sum(r.qvel_width for r in rows) == model.nv
    # The rows tile qpos and qvel without gaps or overlaps.
    assert [r.qpos_adr for r in rows] == list(np.cumsum([0] + [r.qpos_width for r in rows[:-1]]))
    assert [r.dof_adr for r in rows] == list(np.cumsum([0] + [r.qvel_width for r in rows[:-1]]))


def test_arm6_state_sizes_and_the_free_joint():
    model, data = load("arm6")
    assert (model.nq, model.nv) == (15, 14)
    free = [r for r in dof_table(model) if r.kind == "free"]
    assert [(r.name, r.qpos_width, r.qvel_width) for r in free] == [("block_free", 7, 6)]
    block = data.qpos[qpos_slice(model, "block_free")]
    assert np.allclose(block[:3], model.body("block").pos) and math.isclose(np.linalg.norm(block[3:]), 1.0)
    assert qvel_slice(model, "block_free") == slice(8, 14)
    assert qpos_slice(model, "j3") == slice(2, 3)
    with pytest.raises(UnknownNameError, match="no joint named 'j7'"):
        qpos_slice(model, "j7")


def test_body_tree_matches_mujoco():
    model, _ = load("arm6")
    rows = body_tree(model)
    assert rows[0].name == "world" and rows[0].parent is None and rows[0].depth == 0
    by_name = {r.name: r for r in rows}
    chain = ["base", "link1", "link2", "link3", "link4", "link5", "link6"]
    for parent, child in zip(["world"] + chain, chain):
        assert by_name[child].parent == parent and by_name[child].depth == by_name[parent].depth + 1
    assert np.allclose(by_name["link4"].pos, [-0.28, 0, 0.03])
    assert by_name["link6"].sites == ("end_effector",)
    assert by_name["block"].joints == ("block_free",) and by_name["block"].parent == "world"
    assert sum(len(r.geoms) for r in rows) == model.ngeom


def test_joint_table_reads_axes_and_ranges():
    model, _ = load("arm6")
    rows = {r.name: r for r in joint_table(model)}
    assert rows["j1"].kind == "hinge" and np.allclose(rows["j1"].axis, [0, 0, 1])
    assert rows["j2"].range_text == "-155.0 .. 67.0 deg"
    assert rows["finger_right"].kind == "slide" and np.allclose(rows["finger_right"].axis, [0, -1, 0])
    assert rows["finger_left"].range_text == "0.000 .. 0.030 m"
    assert rows["block_free"].axis is None and rows["block_free"].range_text == "unlimited"


def test_toy_tree_text_and_geom_sizes():
    toy = mujoco.MjModel.from_xml_string("""
    <mujoco><worldbody><body name="a" pos="0 0 0.1"><joint name="h" axis="0 1 0" range="-1 1"/>
      <geom type="capsule" fromto="0 0 0 0 0 0.3" size="0.02"/><site name="s" pos="0 0 0.3"/></body>
    </worldbody></mujoco>""")
    text = format_body_tree(toy)
    assert "body a  pos (0.000, 0.000, 0.100) in world" in text
    assert "radius 0.020, half-length 0.150" in text and "site  s" in text and "-1.0 .. 1.0 deg" in text  # MJCF angles default to degrees
    assert geom_size_text("box", [0.1, 0.2, 0.3]) == "half-sizes 0.100 x 0.200 x 0.300"
    with pytest.raises(ValueError, match="3 numbers"):
        geom_size_text("sphere", [0.1])


# --- the spherical wrist -------------------------------------------------------------------------


def test_wrist_axes_meet_in_the_wrist_centre_for_random_q():
    model, data = load("arm6")
    arm = scalar_joints(model, ARM_JOINTS)
    link3, link4, tcp = body_id(model, "link3"), body_id(model, "link4"), site_id(model, "end_effector")
    for q in sample_q(arm, 200, RNG):
        set_q(model, data, arm, q)
        mujoco.mj_kinematics(model, data)
        x, distances = wrist_axes_centre(model, data)
        assert distances.max() < 1e-12
        assert np.allclose(x, data.xpos[link4], atol=1e-12)  # the wrist centre is link4's origin
        assert math.isclose(np.linalg.norm(x - data.xanchor[joint_id(model, "j3")]), math.hypot(0.28, 0.03), rel_tol=1e-12)
        assert math.isclose(np.linalg.norm(data.site_xpos[tcp] - x), 0.115, rel_tol=1e-12)  # the TCP sphere
        assert np.allclose(data.xpos[link3], data.xanchor[joint_id(model, "j3")])


def test_wrist_centre_depends_on_j1_to_j3_only():
    model, data = load("arm6")
    arm = scalar_joints(model, ARM_JOINTS)
    q = sample_q(arm, 1, RNG)[0]
    centres = []
    for q_wrist in sample_q(arm, 20, RNG)[:, 3:]:
        set_q(model, data, arm, np.concatenate([q[:3], q_wrist]))
        mujoco.mj_kinematics(model, data)
        centres.append(wrist_axes_centre(model, data)[0])
    assert np.ptp(np.array(centres), axis=0).max() < 1e-12


def test_j5_zero_aligns_j4_and_j6_and_drops_a_dof():
    model, data = load("arm6")
    arm = scalar_joints(model, ARM_JOINTS)
    j4, j6 = joint_id(model, "j4"), joint_id(model, "j6")
    for q in sample_q(arm, 20, RNG):
        for j5_deg in (0.0, 30.0, -75.0):
            q[4] = math.radians(j5_deg)
            set_q(model, data, arm, q)
            mujoco.mj_kinematics(model, data)
            assert math.isclose(axis_angle_deg(data.xaxis[j4], data.xaxis[j6]), abs(j5_deg), abs_tol=1e-6)
            assert end_effector_dof(model, data, "end_effector", ARM_JOINTS) == (5 if j5_deg == 0 else 6)


def test_end_effector_dof_of_the_planar_arms():
    for name, expected in (("planar_2link", 2), ("planar_3link", 3)):
        model, data = load(name)
        data.qpos[:] = RNG.uniform(-1, 1, model.nq)
        assert end_effector_dof(model, data, "tip") == expected


def test_joint_axes_world_bad_input():
    model, data = load("arm6")
    anchors, axes = joint_axes_world(model, data, ["j1", "finger_left"])
    assert anchors.shape == axes.shape == (2, 3) and np.allclose(np.linalg.norm(axes, axis=1), 1)
    with pytest.raises(UnknownNameError, match="no joint named 'j9'"):
        joint_axes_world(model, data, ["j4", "j9"])
    with pytest.raises(ValueError, match="free joint"):
        joint_axes_world(model, data, ["block_free"])
    with pytest.raises(TypeError, match="list of names"):
        joint_axes_world(model, data, "j4")
    with pytest.raises(ValueError, match="empty"):
        joint_axes_world(model, data, [])


def test_sample_q_stays_in_range():
    model, _ = load("arm6")
    arm = scalar_joints(model, ARM_JOINTS)
    q = sample_q(arm, 500, RNG)
    assert q.shape == (500, 6)
    assert np.all(q >= [j.lower for j in arm]) and np.all(q <= [j.upper for j in arm])
    with pytest.raises(ValueError, match="whole number >= 1"):
        sample_q(arm, 0, RNG)


# --- the explorer ----------------------------------------------------------------------------


# --- the benchmark -----------------------------------------------------------------------------


def test_explorer_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "explorer_update.py"), "--n", "3"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    assert re.search(r"median \d+\.\d+ ms", out) and "3 slider moves" in out
