"""DH transforms and the DH table derived from the arm6 model; the exercise-2 self-check."""

import math

import numpy as np
import pytest

from armbook.dh import DHRow, DHTable, dh_frames_world, dh_table_from_model, dh_transform, fk_dh, fk_dh_world
from armbook.exercises.ch03_forward_kinematics import EXERCISE_1, check_exercise_1
from armbook.fk import KinematicChain, fk_mujoco
from armbook.planar import fk_2link
from armbook.frames import make_transform
from armbook.so3 import rot_x, rot_z
from armbook.joints import JointRangeError
from armbook.models import load

RNG = np.random.default_rng(3)


def _trans(p):
    return make_transform(np.eye(3), p)


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, KinematicChain.from_model(model, "end_effector"), dh_table_from_model(model, "end_effector")


def _worst_gap(model, data, chain, table, n):
    worst = 0.0
    for q in chain.sample_q(n, RNG):
        worst = max(worst, np.abs(fk_dh_world(table, q) - fk_mujoco(model, data, chain, q)).max())
    return worst


# --- dh_transform -------------------------------------------------------------------------


def test_dh_transform_is_its_definition_and_rigid():
    for a, alpha, d, theta in RNG.uniform(-3, 3, size=(200, 4)):
        T = dh_transform(a, alpha, d, theta)
        expected = make_transform(rot_z(theta), np.zeros(3)) @ _trans([0, 0, d]) @ _trans([a, 0, 0]) @ make_transform(rot_x(alpha), np.zeros(3))
        np.testing.assert_allclose(T, expected, atol=1e-14)
        R = T[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-14)
        assert abs(np.linalg.det(R) - 1.0) < 1e-14
        np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_dh_transform_parameters_mean_what_they_say():
    # a moves along the rotated x axis, d along z, alpha turns z about x
    T = dh_transform(0.5, math.pi / 2, 0.2, math.pi / 2)
    np.testing.assert_allclose(T[:3, 3], [0.0, 0.5, 0.2], atol=1e-15)
    np.testing.assert_allclose(T[:3, 2], [1.0, 0.0, 0.0], atol=1e-15)  # new z = old x after theta, turned by alpha


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_dh_transform_rejects_non_finite(bad):
    with pytest.raises(ValueError, match="alpha"):
        dh_transform(0.1, bad, 0.0, 0.0)


def test_dh_transform_rejects_non_numbers():
    with pytest.raises(TypeError, match="theta"):
        dh_transform(0.1, 0.0, 0.0, "ninety")


# --- the table of arm6 ----------------------------------------------------------------------


def test_arm6_table_matches_the_hand_derivation(arm6):
    _, _, _, table = arm6
    # (a [m], alpha [deg], d [m], theta offset [deg]) derived by hand from the XML's axes and offsets
    expected = [(0, 90, 0.22, 0), (0.26, 0, 0, 90), (0.03, -90, 0, 0), (0, 90, -0.28, 0), (0, -90, 0, 0), (0, 0, -0.115, 0)]
    got = [(r.a, math.degrees(r.alpha), r.d, math.degrees(r.theta_offset)) for r in table.rows]
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert [r.joint for r in table.rows] == ["j1", "j2", "j3", "j4", "j5", "j6"]
    np.testing.assert_allclose(table.T_world_dh0[:3, 3], [0, 0, 0.1], atol=1e-15)  # the pedestal
    assert "theta offset" in str(table) and "-0.2800" in str(table)


def test_dh_fk_equals_mujoco_for_random_configurations(arm6):
    model, data, chain, table = arm6
    assert _worst_gap(model, data, chain, table, 500) < 1e-12


def test_dh_frames_sit_on_the_joint_axes(arm6):
    model, data, chain, table = arm6
    q = chain.sample_q(1, RNG)[0]
    frames = dh_frames_world(table, q)
    assert len(frames) == 7
    np.testing.assert_allclose(frames[-1], table.T_world_dh0 @ fk_dh(table, q), atol=1e-15)
    # frame i-1's z axis is joint i's axis (same direction, through its anchor), as MuJoCo has it
    fk_mujoco(model, data, chain, q)
    for i, joint in enumerate(chain.joints):
        z, o = frames[i][:3, 2], frames[i][:3, 3]
        k = model.joint(joint.name).id
        np.testing.assert_allclose(z, data.xaxis[k], atol=1e-12)
        gap = data.xanchor[k] - o
        assert np.linalg.norm(gap - (gap @ z) * z) < 1e-12


def test_table_is_read_from_the_model():
    model, data = load("arm6")
    before = dh_table_from_model(model)
    model.body("link3").pos[:] = [0.04, 0.0, 0.30]  # a longer, bent upper arm
    model.body("link1").pos[:] = [0.0, 0.0, 0.15]  # a taller pedestal
    after = dh_table_from_model(model)
    assert after.rows[1].a == pytest.approx(math.hypot(0.04, 0.30), abs=1e-12)
    assert after.rows[1].theta_offset != pytest.approx(before.rows[1].theta_offset)
    assert after.T_world_dh0[2, 3] == pytest.approx(0.15, abs=1e-15)
    chain = KinematicChain.from_model(model, "end_effector")
    assert _worst_gap(model, data, chain, after, 100) < 1e-12
    assert _worst_gap(model, data, chain, before, 5) > 1e-3  # the old table no longer fits


def test_skew_wrist_offset_is_handled():
    model, data = load("arm6")
    model.body("link4").pos[:] = [-0.28, 0.02, 0.05]  # elbow-to-wrist offset out of the arm's plane
    table = dh_table_from_model(model)
    chain = KinematicChain.from_model(model, "end_effector")
    assert _worst_gap(model, data, chain, table, 100) < 1e-12


@pytest.mark.parametrize("name,site", [("planar_3link", "tip"), ("planar_2link", "tip")])
def test_planar_arms_have_parallel_axes(name, site):
    model, data = load(name)
    table = dh_table_from_model(model, site)
    assert all(abs(r.alpha) < 1e-12 for r in table.rows)
    chain = KinematicChain.from_model(model, site)
    assert _worst_gap(model, data, chain, table, 100) < 1e-12


def test_planar_2link_table_reproduces_the_formula():
    model, _ = load("planar_2link")
    table = dh_table_from_model(model, "tip")
    for q in RNG.uniform(-3, 3, size=(50, 2)):
        p = fk_dh_world(table, q)[:3, 3]
        np.testing.assert_allclose(p[[0, 2]], fk_2link(q, 0.3, 0.25), atol=1e-12)


def test_bad_joint_vectors_raise(arm6):
    _, _, _, table = arm6
    with pytest.raises(ValueError, match="6 joint values"):
        fk_dh(table, np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        fk_dh(table, [0, 0, float("nan"), 0, 0, 0])
    with pytest.raises(JointRangeError, match="j2"):
        fk_dh_world(table, [0, 2.0, 0, 0, 0, 0])


def test_a_hand_made_table_checks_its_length():
    table = DHTable((DHRow(0.3, 0.0, 0.0), DHRow(0.25, 0.0, 0.0)), np.eye(4), np.eye(4))
    np.testing.assert_allclose(fk_dh(table, [0.0, 0.0])[:3, 3], [0.55, 0, 0], atol=1e-15)
    with pytest.raises(ValueError, match="2 joint values"):
        fk_dh(table, [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        fk_dh(table, [0.0, float("inf")])


def test_unknown_site_raises():
    model, _ = load("arm6")
    with pytest.raises(KeyError, match="no site named 'flange'"):
        dh_table_from_model(model, "flange")


# --- exercise 2 -------------------------------------------------------------------------------


def test_exercise_2_right_answers():
    truth = fk_2link(np.radians(EXERCISE_1["q_deg"]), EXERCISE_1["L1"], EXERCISE_1["L2"])
    for answer in (truth, truth.round(4), truth.round(3), (0.2897, 0.5019)):  # the last: rounded parts added
        feedback = check_exercise_1(answer)
        assert feedback.all_correct, str(feedback)
        assert "(0.2121, 0.2121)" in str(feedback) and "(0.0776, 0.2898)" in str(feedback)


@pytest.mark.parametrize("answer,words", [
    ((0.0621, 0.4719), ["q2 alone"]),
    ((0.5019, 0.2898), ["sin and cos are swapped"]),
    ((0.4504, -0.0703), ["as degrees"]),
    ((0.5517, 0.2039), ["2 common slips", "as degrees", "q2 alone"]),
    ((0.2121, 0.2121), ["end of link 1 only"]),
    ((289.78, 501.86), ["millimetres"]),
    ((0.1, 0.1), ["none of the usual slips"]),
])
def test_exercise_2_wrong_answers_say_why(answer, words):
    feedback = check_exercise_1(answer)
    assert not feedback.all_correct
    text = str(feedback)
    assert "WRONG" in text and "(0.2898, 0.5019)" in text
    for w in words:
        assert w in text


def test_exercise_2_tolerance():
    assert not check_exercise_1((0.2898 + 0.002, 0.5019)).all_correct
    assert check_exercise_1((0.2898 + 0.002, 0.5019), tol=0.005).all_correct


@pytest.mark.parametrize("bad", [(0.29,), (0.29, 0.5, 0.0), (float("nan"), 0.5), "0.29, 0.50"])
def test_exercise_2_bad_answers_raise(bad):
    with pytest.raises((ValueError, TypeError)):
        check_exercise_1(bad)


def test_exercise_2_bad_tolerance_raises():
    with pytest.raises(ValueError, match="tol"):
        check_exercise_1((0.29, 0.5), tol=0.0)
