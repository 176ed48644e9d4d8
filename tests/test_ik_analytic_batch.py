"""The batched closed-form IK against the readable single solve: the same solutions, in the same
order, with the same flags, also for the degenerate poses it hands back to the single solve."""

import math

import numpy as np
import pytest

from armbook.errors import InputTypeError, InputValueError
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_analytic_batch import solve_batch
from armbook.models import load_model
from armbook.studies.ch07_singularities import arm_plane_geometry

MODEL = load_model("arm6")
IK = SphericalWristIK(MODEL)
CHAIN = IK.chain


def poses(Q) -> np.ndarray:
    p, R = CHAIN.fk_batch(np.asarray(Q), check_limits=False, with_rotation=True)
    T = np.zeros((len(p), 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R, p, 1.0
    return T


def assert_same(T: np.ndarray) -> None:
    batch = solve_batch(IK, T)
    for k, T_k in enumerate(T):
        single = IK.solve(T_k).solutions
        assert batch.exists[k].sum() == len(single), k
        for j, s in enumerate(single):
            np.testing.assert_allclose(batch.Q[k, j], s.q, atol=1e-12)
            assert batch.branch[k, j] == s.branch and batch.within_limits[k, j] == s.within_limits
            assert batch.fk_error[k, j] == pytest.approx(s.fk_error, abs=1e-14)
        assert not batch.exists[k, len(single):].any() and np.isnan(batch.Q[k, len(single):]).all()


def test_ordinary_poses_give_the_single_solves_answers():
    rng = np.random.default_rng(11)
    assert_same(poses(CHAIN.sample_q(400, rng)))
    assert_same(poses(rng.uniform(-math.pi, math.pi, (200, 6))))  # beyond the limits too


def test_every_batched_solution_is_verified_by_fk():
    batch = solve_batch(IK, poses(CHAIN.sample_q(300, np.random.default_rng(12))))
    assert np.nanmax(batch.fk_error) < 1e-12
    assert (batch.n_valid >= 1).all()  # FK of an in-limit q: that q is an in-limit answer


def test_degenerate_poses_are_solved_by_the_single_solve():
    geometry = arm_plane_geometry(MODEL)
    Q = CHAIN.sample_q(6, np.random.default_rng(13))
    Q[0, 4] = 0.0  # J5 = 0: wrist singularity
    Q[1, 2] = geometry.j3_on_j1_axis(Q[1, 1])  # wrist centre on the J1 axis: shoulder singularity
    Q[2, 2] = geometry.j3_outstretched  # upper arm and forearm in line: elbow boundary
    T = poses(Q)
    T[5, :3, 3] += 2.0  # out of reach: no solution at all
    batch = solve_batch(IK, T)
    assert batch.degenerate[:3].all() and not batch.degenerate[3:].any()
    assert batch.exists[5].sum() == 0
    assert_same(T)


def test_bad_input_is_refused():
    with pytest.raises(InputValueError, match=r"\(N, 4, 4\)"):
        solve_batch(IK, np.eye(4))
    T = poses(CHAIN.sample_q(3, np.random.default_rng(14)))
    T[1, :3, :3] *= 2.0
    with pytest.raises(InputValueError, match=r"T_world_tcp\[1\]"):
        solve_batch(IK, T)
    T[1, :3, :3] = np.nan
    with pytest.raises(InputValueError, match="finite"):
        solve_batch(IK, T)
    with pytest.raises(InputTypeError, match="ik"):
        solve_batch(MODEL, poses(CHAIN.sample_q(2, np.random.default_rng(15))))


def test_into_range_takes_the_same_alias_as_the_full_search():
    from armbook.joint_space import LIMIT_SLACK
    from armbook.so3 import wrap_angle

    space = IK.space

    def full_search(q):  # every alias in the order 0, +2π, -2π, +4π, -4π; the first that fits
        v = wrap_angle(q)
        cands = v[..., None] + 2 * np.pi * np.array([0.0, 1.0, -1.0, 2.0, -2.0])
        ok = (cands >= space.lower[:, None] - LIMIT_SLACK) & (cands <= space.upper[:, None] + LIMIT_SLACK)
        chosen = np.take_along_axis(cands, np.argmax(ok, axis=-1)[..., None], axis=-1)[..., 0]
        return np.where(ok.any(axis=-1), np.clip(chosen, space.lower, space.upper), v)

    rng = np.random.default_rng(16)
    for scale in (1.0, 3.0, 8.0):
        Q = rng.uniform(-scale * np.pi, scale * np.pi, (2000, 6))
        Q[::7] = np.where(rng.random((len(Q[::7]), 6)) < 0.5, space.upper + 1e-13, space.lower - 1e-13)
        np.testing.assert_array_equal(space.into_range(Q), full_search(Q))
        np.testing.assert_array_equal(space.into_range(Q[3]), full_search(Q[3]))


def test_broadcast_fk_matches_fk_batch():
    from armbook.fk_batch import _fk_broadcast

    rng = np.random.default_rng(17)
    shapes = [(40, 2, 1, 1), (40, 2, 2, 1), (40, 2, 2, 1), (40, 2, 2, 2), (40, 2, 2, 2), (40, 2, 2, 2)]
    q = [rng.uniform(-4.0, 4.0, s) for s in shapes]
    p, R = _fk_broadcast(CHAIN, q)
    Q = np.stack([np.broadcast_to(v, shapes[-1]) for v in q], axis=-1).reshape(-1, 6)
    p_ref, R_ref = CHAIN.fk_batch(Q, check_limits=False, with_rotation=True)
    np.testing.assert_array_equal(p.reshape(3, -1).T, p_ref)
    np.testing.assert_array_equal(np.moveaxis(R.reshape(3, 3, -1), 2, 0), R_ref)


def test_one_joint_into_range_takes_the_same_alias_as_the_joint_space():
    from armbook.ik_analytic_batch import _into_range

    space = IK.space
    rng = np.random.default_rng(18)
    Q = rng.uniform(-3 * np.pi, 3 * np.pi, (3000, 6))
    Q[::5] = np.where(rng.random((len(Q[::5]), 6)) < 0.5, space.upper + 1e-13, space.lower - 1e-13)
    Q[1::5] = np.where(rng.random((len(Q[1::5]), 6)) < 0.5, np.pi, -np.pi)
    expected = space.into_range(Q)
    for k in range(6):
        got = _into_range(Q[:, k].reshape(100, 30), space.lower[k], space.upper[k]).ravel()
        np.testing.assert_allclose(got, expected[:, k], rtol=0, atol=1e-15)


def test_half_turn_is_the_direct_atan2_of_the_negated_pair():
    from armbook.ik_analytic_batch import _with_half_turn
    from armbook.so3 import wrap_angle

    rng = np.random.default_rng(19)
    y, x = rng.standard_normal(5000), rng.standard_normal(5000)
    y[:4], x[:4] = [0.0, -0.0, 0.0, -0.0], [1.0, 1.0, -1.0, -1.0]  # the signed zeros on both sides
    both = _with_half_turn(np.arctan2(y, x))
    np.testing.assert_array_equal(both[:, 0], np.arctan2(y, x))
    np.testing.assert_allclose(both[:, 1], np.arctan2(-y, -x), rtol=0, atol=1e-15)
    np.testing.assert_array_equal(wrap_angle(both[:4, 1]), wrap_angle(np.arctan2(-y[:4], -x[:4])))
