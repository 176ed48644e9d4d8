"""armbook.trajectory: the minimum-jerk timing, the joint line, slerp on SO(3) and the pose line.

The timing is checked by finite differences of the library's own s(τ), not by its formula;
slerp against a quaternion slerp written here from scratch (MuJoCo's mju_mat2Quat /
mju_quat2Mat for the conversions), and against its defining property: a turn about one fixed
axis at a steady rate.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np
import pytest

from armbook.errors import ArmbookError
from armbook.so3 import so3_exp
from armbook.trajectory import PEAK_SPEED_FACTOR, joint_line, minimum_jerk, pose_line, sample_times, slerp

RNG_SEEDS = range(25)


def random_rotation(rng: np.random.Generator, max_angle: float = math.pi - 1e-3) -> np.ndarray:
    """A rotation by an angle below ``max_angle`` about a random axis (built with MuJoCo, not armbook)."""
    axis = rng.normal(size=3)
    axis /= np.linalg.norm(axis)
    quat = np.zeros(4)
    mujoco.mju_axisAngle2Quat(quat, axis, rng.uniform(0.0, max_angle))
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, quat)
    return R.reshape(3, 3)


def rotation_angle(R: np.ndarray) -> float:
    """The angle of a rotation matrix from its trace (rad)."""
    return math.acos(np.clip((np.trace(R) - 1.0) / 2.0, -1.0, 1.0))


def quaternion_slerp(R_a: np.ndarray, R_b: np.ndarray, s: float) -> np.ndarray:
    """Slerp on unit quaternions (the shorter arc), converted back to a matrix: independent of armbook."""
    qa, qb = np.zeros(4), np.zeros(4)
    mujoco.mju_mat2Quat(qa, R_a.ravel())
    mujoco.mju_mat2Quat(qb, R_b.ravel())
    if qa @ qb < 0:
        qb = -qb
    omega = math.acos(np.clip(qa @ qb, -1.0, 1.0))
    if omega < 1e-12:
        q = qa
    else:
        q = (math.sin((1 - s) * omega) * qa + math.sin(s * omega) * qb) / math.sin(omega)
    q /= np.linalg.norm(q)
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, q)
    return R.reshape(3, 3)


def transform(R: np.ndarray, p) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3], T[:3, 3] = R, p
    return T


# --- minimum jerk ------------------------------------------------------------------------------


def test_minimum_jerk_starts_at_0_and_ends_at_1():
    assert minimum_jerk(0.0) == 0.0 and minimum_jerk(1.0) == pytest.approx(1.0, abs=1e-15)
    assert minimum_jerk(0.5) == pytest.approx(0.5, abs=1e-15)  # symmetric about the middle
    assert isinstance(minimum_jerk(0.3), float)
    values = minimum_jerk(np.linspace(0, 1, 11))
    assert isinstance(values, np.ndarray) and values.shape == (11,)


def test_minimum_jerk_is_monotonic_and_symmetric():
    tau = np.linspace(0.0, 1.0, 2001)
    s = minimum_jerk(tau)
    assert np.all(np.diff(s) >= 0)
    np.testing.assert_allclose(s + s[::-1], 1.0, atol=1e-14)  # s(1 - τ) = 1 - s(τ)


@pytest.mark.parametrize("end", [0.0, 1.0])
def test_minimum_jerk_is_at_rest_at_both_ends_by_finite_differences(end):
    """ds/dτ and d²s/dτ² vanish at τ = 0 and 1: one-sided differences shrink like h² and h."""
    for h in (1e-2, 1e-3):
        taus = end + (h if end == 0 else -h) * np.arange(3)
        s = minimum_jerk(taus)
        velocity = abs(s[1] - s[0]) / h
        acceleration = abs(s[2] - 2 * s[1] + s[0]) / h**2
        assert velocity < 20 * h**2, (h, velocity)  # s ≈ 10 τ³ near 0: ds/dτ ≈ 10 h²
        assert acceleration < 200 * h, (h, acceleration)


def test_minimum_jerk_derivatives_agree_with_central_differences():
    """The analytic speed 30τ²(1 - τ)² and acceleration 60τ(1 - τ)(1 - 2τ) against differences of s."""
    h = 1e-5
    tau = np.linspace(0.01, 0.99, 99)
    v_fd = (minimum_jerk(tau + h) - minimum_jerk(tau - h)) / (2 * h)
    a_fd = (minimum_jerk(tau + h) - 2 * minimum_jerk(tau) + minimum_jerk(tau - h)) / h**2
    np.testing.assert_allclose(v_fd, 30 * tau**2 * (1 - tau) ** 2, atol=1e-8)
    np.testing.assert_allclose(a_fd, 60 * tau * (1 - tau) * (1 - 2 * tau), atol=1e-4)


def test_peak_speed_is_15_over_8_of_the_average():
    tau = np.linspace(0.0, 1.0, 100_001)
    speed = np.gradient(minimum_jerk(tau), tau)
    assert PEAK_SPEED_FACTOR == 15 / 8
    assert speed.max() == pytest.approx(15 / 8, rel=1e-6)
    assert tau[np.argmax(speed)] == pytest.approx(0.5, abs=1e-4)


def test_sample_times():
    t = sample_times(2.0, 8)
    np.testing.assert_allclose(t, np.arange(9) * 0.25)
    assert sample_times(1.5, 1).tolist() == [0.0, 1.5]


# --- joint line ----------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_joint_line_is_the_straight_line_in_joint_space(seed):
    rng = np.random.default_rng(seed)
    q_a, q_b = rng.uniform(-3, 3, 6), rng.uniform(-3, 3, 6)
    s = np.sort(rng.uniform(0, 1, 7))
    Q = joint_line(q_a, q_b, s)
    assert Q.shape == (7, 6)
    for row, v in zip(Q, s):
        np.testing.assert_allclose(row, (1 - v) * q_a + v * q_b, atol=1e-14)
    np.testing.assert_allclose(joint_line(q_a, q_b, [0.0, 1.0]), [q_a, q_b], atol=1e-15)
    np.testing.assert_allclose(joint_line(q_a, q_b, 0.25), [0.75 * q_a + 0.25 * q_b], atol=1e-14)


# --- slerp ----------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_slerp_endpoints(seed):
    rng = np.random.default_rng(seed)
    R_a, R_b = random_rotation(rng), random_rotation(rng)
    np.testing.assert_allclose(slerp(R_a, R_b, 0.0), R_a, atol=1e-12)
    np.testing.assert_allclose(slerp(R_a, R_b, 1.0), R_b, atol=1e-9)


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_slerp_turns_about_one_axis_at_a_constant_rate(seed):
    """The angle of R_aᵀ R(s) is s times the whole turn, and its axis never changes."""
    rng = np.random.default_rng(seed)
    R_a = random_rotation(rng)
    R_b = R_a @ random_rotation(rng, max_angle=3.0)
    whole = rotation_angle(R_a.T @ R_b)
    axes = []
    for s in np.linspace(0.05, 1.0, 20):
        R = slerp(R_a, R_b, float(s))
        np.testing.assert_allclose(R.T @ R, np.eye(3), atol=1e-12)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-12)
        rel = R_a.T @ R
        assert rotation_angle(rel) == pytest.approx(s * whole, abs=1e-9)
        axis = np.array([rel[2, 1] - rel[1, 2], rel[0, 2] - rel[2, 0], rel[1, 0] - rel[0, 1]])
        axes.append(axis / np.linalg.norm(axis))
    np.testing.assert_allclose(axes, np.tile(axes[-1], (len(axes), 1)), atol=1e-8)


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_slerp_agrees_with_quaternion_slerp(seed):
    rng = np.random.default_rng(seed)
    R_a, R_b = random_rotation(rng), random_rotation(rng)
    for s in rng.uniform(0, 1, 5):
        np.testing.assert_allclose(slerp(R_a, R_b, float(s)), quaternion_slerp(R_a, R_b, float(s)), atol=1e-9)


def test_slerp_of_equal_rotations_stays_put():
    R = random_rotation(np.random.default_rng(7))
    for s in (0.0, 0.3, 1.0):
        np.testing.assert_allclose(slerp(R, R, s), R, atol=1e-12)


# --- pose line ------------------------------------------------------------------------------------


@pytest.mark.parametrize("seed", RNG_SEEDS)
def test_pose_line_positions_are_collinear_and_rotations_are_slerp(seed):
    rng = np.random.default_rng(seed)
    T_a = transform(random_rotation(rng), rng.uniform(-0.5, 0.5, 3))
    T_b = transform(random_rotation(rng), rng.uniform(-0.5, 0.5, 3))
    s = np.sort(rng.uniform(0, 1, 9))
    poses = pose_line(T_a, T_b, s)
    assert poses.shape == (9, 4, 4)
    p_a, p_b = T_a[:3, 3], T_b[:3, 3]
    u = (p_b - p_a) / np.linalg.norm(p_b - p_a)
    for T, v in zip(poses, s):
        r = T[:3, 3] - p_a
        assert np.linalg.norm(r - (r @ u) * u) < 1e-12  # on the line
        assert r @ u == pytest.approx(v * np.linalg.norm(p_b - p_a), abs=1e-12)  # at the fraction s
        np.testing.assert_allclose(T[:3, :3], quaternion_slerp(T_a[:3, :3], T_b[:3, :3], float(v)), atol=1e-9)
        np.testing.assert_allclose(T[3], [0, 0, 0, 1], atol=0)
    np.testing.assert_allclose(pose_line(T_a, T_b, [0.0, 1.0]), [T_a, T_b], atol=1e-9)


def test_pose_line_rotation_is_so3_exp_of_the_turn():
    R_a = random_rotation(np.random.default_rng(3))
    phi = np.array([0.3, -0.2, 0.5])
    T_a, T_b = transform(R_a, [0, 0, 0]), transform(R_a @ so3_exp(phi), [0.1, 0, 0])
    np.testing.assert_allclose(pose_line(T_a, T_b, [0.5])[0, :3, :3], R_a @ so3_exp(0.5 * phi), atol=1e-12)


# --- bad input: armbook's own errors, naming the argument -------------------------------------


R0 = np.eye(3)
T0 = np.eye(4)
Q6 = np.zeros(6)
BAD_CALLS = [
    ("tau", lambda: minimum_jerk(-0.1)),
    ("tau", lambda: minimum_jerk(1.0 + 1e-9)),
    ("tau", lambda: minimum_jerk(math.nan)),
    ("tau", lambda: minimum_jerk([0.2, math.nan])),
    ("tau", lambda: minimum_jerk([0.2, 1.5])),
    ("tau", lambda: minimum_jerk("0.5")),
    ("tau", lambda: minimum_jerk(np.zeros((2, 2)))),
    ("duration", lambda: sample_times(0.0, 4)),
    ("duration", lambda: sample_times(math.nan, 4)),
    ("n", lambda: sample_times(1.0, 0)),
    ("n", lambda: sample_times(1.0, 2.5)),
    ("q_b", lambda: joint_line(Q6, np.zeros(5), 0.5)),
    ("q_a", lambda: joint_line([0.0, math.nan], [0.0, 0.0], 0.5)),
    ("s", lambda: joint_line(Q6, Q6, -0.5)),
    ("s", lambda: joint_line(Q6, Q6, [0.1, 2.0])),
    ("s", lambda: joint_line(Q6, Q6, math.nan)),
    ("s", lambda: slerp(R0, R0, 1.5)),
    ("s", lambda: slerp(R0, R0, -1e-12)),
    ("s", lambda: slerp(R0, R0, math.nan)),
    ("s", lambda: slerp(R0, R0, [0.1, 0.2])),
    ("R_a", lambda: slerp(np.ones((3, 3)), R0, 0.5)),
    ("R_b", lambda: slerp(R0, np.eye(4), 0.5)),
    ("R_b", lambda: slerp(R0, np.full((3, 3), math.nan), 0.5)),
    ("s", lambda: pose_line(T0, T0, [0.0, 1.2])),
    ("s", lambda: pose_line(T0, T0, [math.nan])),
    ("T_a", lambda: pose_line(np.eye(3), T0, [0.5])),
    ("T_b", lambda: pose_line(T0, np.zeros((4, 4)), [0.5])),
]


@pytest.mark.parametrize("name, call", BAD_CALLS, ids=[f"{n}-{k}" for k, (n, _) in enumerate(BAD_CALLS)])
def test_bad_input_gets_armbooks_own_error_naming_the_argument(name, call):
    with pytest.raises(ArmbookError) as err:
        call()
    assert name in str(err.value), str(err.value)
