"""The iterative IK solver: its promises checked over many seeded targets, and every bad input."""

import math
import subprocess
import sys

import mujoco
import numpy as np
import pytest
from armbook.fk import KinematicChain
from armbook.so3 import rot_axis
from armbook.ik import IKSolver, orientation_error, solve_ik
from armbook.joints import path_joints
from armbook.singularity import dls_step
from armbook.joints import JointRangeError
from armbook.models import UnknownNameError, load

SHOULDER = np.array([0.0, 0.0, 0.32])  # the J2 axis point of arm6 (on the J1 axis)


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, IKSolver(model, "end_effector"), KinematicChain.from_model(model, "end_effector")


def _assert_sane(result, chain):
    assert np.all(np.isfinite(result.q)), result
    assert np.all(result.q >= chain.lower) and np.all(result.q <= chain.upper), result.q
    assert np.isfinite(result.residual)
    assert len(result.history) == result.iterations + 1
    assert result.message and result.reason in ("converged", "stalled", "max_iter")
    assert result.success == (result.reason == "converged")


def test_position_mode_over_many_reachable_targets(arm6):
    model, data, solver, chain = arm6
    Q = chain.sample_q(300, np.random.default_rng(11))
    successes = 0
    for q in Q:
        p_target = chain.fk(q)[:3, 3]
        result = solver.solve(p_target, q0=np.zeros(6))
        _assert_sane(result, chain)
        if result.success:
            successes += 1
            # confirmed independently: FK of the returned q (chained transforms, not MuJoCo)
            assert np.linalg.norm(chain.fk(result.q)[:3, 3] - p_target) < 1e-4
    # measured: 298/300 (99.3 %) from q = 0 with the defaults
    assert successes / len(Q) >= 0.95, f"success rate {successes / len(Q):.1%}"


def test_pose_mode_over_many_reachable_targets(arm6):
    model, data, solver, chain = arm6
    Q = chain.sample_q(150, np.random.default_rng(12))
    successes = 0
    for q in Q:
        T = chain.fk(q)
        result = solver.solve(T, q0=np.zeros(6), mode="pose")
        _assert_sane(result, chain)
        assert len(result.history_rot) == len(result.history)
        if result.success:
            successes += 1
            T_fk = chain.fk(result.q)
            assert np.linalg.norm(T_fk[:3, 3] - T[:3, 3]) < 1e-4
            assert np.linalg.norm(orientation_error(T[:3, :3], T_fk[:3, :3])) < 1e-3
    # measured: 137/150 (91 %) from q = 0 (a local method stopped by joint limits fails the rest honestly)
    assert successes / len(Q) >= 0.8, f"success rate {successes / len(Q):.1%}"


def test_random_starts_stay_within_limits(arm6):
    model, data, solver, chain = arm6
    rng = np.random.default_rng(13)
    for q_true, q_start in zip(chain.sample_q(60, rng), chain.sample_q(60, rng)):
        result = solver.solve(chain.fk(q_true), q0=q_start, mode="pose", max_iter=80)
        _assert_sane(result, chain)


def _far_targets(rng, n):
    d = rng.normal(size=(n, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    return SHOULDER + d * rng.uniform(0.75, 1.5, size=(n, 1))


def test_unreachable_targets_fail_honestly(arm6):
    model, data, solver, chain = arm6
    rng = np.random.default_rng(14)
    # far away (beyond the 0.657 m reach from the shoulder), and inside the turret next to the
    # shoulder: sampling 2e6 configurations never brings the TCP closer than 0.041 m to it.
    near = SHOULDER + rng.uniform(-1, 1, size=(40, 3)) * 0.015
    for k, p in enumerate(np.vstack([_far_targets(rng, 60), near])):
        result = solver.solve(p, q0=np.zeros(6), max_iter=150)
        _assert_sane(result, chain)
        assert not result.success
        assert result.residual > 1e-3
        assert np.linalg.norm(chain.fk(result.q)[:3, 3] - p) == pytest.approx(result.residual, abs=1e-9)
        if k < 60:
            assert "beyond the reach" in result.message, result.message


def test_failure_message_names_the_reach(arm6):
    model, data, solver, chain = arm6
    result = solve_ik(model, None, SHOULDER + [-0.9, 0, 0])
    assert not result.success and result.reason == "stalled"
    assert "0.900 m from the shoulder" in result.message and "0.657 m" in result.message
    assert str(result) == result.message


def test_data_is_the_workspace_and_warm_start(arm6):
    model, _, solver, chain = arm6
    data = mujoco.MjData(model)
    p_target = chain.fk(np.array([0.4, -0.6, 0.5, 0.2, -0.8, 0.1]))[:3, 3]
    first = solve_ik(model, data, p_target)
    assert first.success
    sid = model.site("end_effector").id
    np.testing.assert_allclose(data.qpos[:6], first.q)
    assert np.linalg.norm(data.site_xpos[sid] - p_target) < 1e-4
    again = solve_ik(model, data, p_target)  # q0 defaults to data's current q
    assert again.success and again.iterations == 0
    np.testing.assert_array_equal(again.q, first.q)


def test_joints_subset_and_path_joints(arm6):
    model, data, solver, chain = arm6
    assert [j.name for j in path_joints(model, "end_effector")] == ["j1", "j2", "j3", "j4", "j5", "j6"]
    p_target = chain.fk(np.array([0.3, -0.5, 0.4, 0.0, 0.0, 0.0]))[:3, 3]
    result = solve_ik(model, None, p_target, joints=["j1", "j2", "j3"], q0=np.zeros(3))
    assert result.success and result.q.shape == (3,) and result.joints == ("j1", "j2", "j3")


def test_wrapping_joints_continue_past_a_full_turn(arm6):
    model, data, solver, chain = arm6
    q_true = np.array([0.2, -0.4, 0.6, 0.3, -0.9, -6.0])  # J6 near -344 deg
    start = q_true.copy()
    start[5] = 6.2  # the same tool roll is 0.28 rad "beyond" +360 deg: it must go round via the wrap
    result = solver.solve(chain.fk(q_true), q0=start, mode="pose")
    assert result.success, result
    assert -2 * math.pi <= result.q[5] <= 2 * math.pi


def test_max_step_limits_every_joint_move(arm6):
    model, data, solver, chain = arm6
    p_target = chain.fk(np.array([1.5, -1.2, 1.0, 0.0, -0.5, 0.0]))[:3, 3]
    result = solver.solve(p_target, q0=np.zeros(6), max_step=0.1, max_iter=3, stall_iter=50)
    assert result.iterations == 3
    assert np.abs(result.q).max() <= 0.3 + 1e-12  # three steps of at most 0.1 rad per joint


def test_custom_step_hook(arm6):
    model, data, solver, chain = arm6
    p_target = chain.fk(np.array([0.3, -0.5, 0.4, 0.2, -0.7, 0.0]))[:3, 3]
    result = solver.solve(p_target, q0=np.zeros(6), step=lambda J, e, q: np.linalg.pinv(J) @ e)
    assert result.success
    with pytest.raises(ValueError, match="step must be a finite vector"):
        solver.solve(p_target, q0=np.zeros(6), step=lambda J, e, q: np.full(6, np.nan))


def test_dls_step_against_pseudo_inverse():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(3, 6))
    e = rng.normal(size=3)
    np.testing.assert_allclose(dls_step(J, e, 1e-8), np.linalg.pinv(J) @ e, atol=1e-9)
    # near a singularity the pseudo-inverse explodes, DLS does not: |Δq| <= |e| / (2 λ)
    J_sing = np.array([[1.0, 1.0, 0.0], [0.0, 1e-7, 0.0]])
    e2 = np.array([0.0, 0.01])
    assert np.linalg.norm(np.linalg.pinv(J_sing) @ e2) > 1e4
    assert np.linalg.norm(dls_step(J_sing, e2, 0.02)) <= 0.01 / (2 * 0.02) + 1e-12


def test_orientation_error_is_axis_times_angle():
    axis = np.array([1.0, 2.0, -0.5]) / np.linalg.norm([1.0, 2.0, -0.5])
    R_current = rot_axis([0, 0, 1], 0.7)
    for angle in (1e-9, 0.3, 2.0, math.pi - 1e-6):
        R_target = rot_axis(axis, angle) @ R_current
        np.testing.assert_allclose(orientation_error(R_target, R_current), axis * angle, atol=1e-9)
    with pytest.raises(ValueError, match="rotation"):
        orientation_error(np.eye(3) * 2, np.eye(3))


@pytest.mark.parametrize("kwargs,match", [
    (dict(tol=0), "tol"), (dict(tol=-1e-3), "tol"), (dict(tol_rot=0), "tol_rot"),
    (dict(max_iter=0), "max_iter"), (dict(max_iter=2.5), "max_iter"), (dict(stall_iter=0), "stall_iter"),
    (dict(lam=0), "lam"), (dict(lam=-0.1), "lam"), (dict(lam=float("nan")), "lam"),
    (dict(alpha=0), "alpha"), (dict(alpha=1.5), "alpha"), (dict(mode="velocity"), "mode"),
    (dict(max_step=0), "max_step"), (dict(max_step=-1), "max_step"),
])
def test_bad_parameters(arm6, kwargs, match):
    model, data, solver, chain = arm6
    with pytest.raises(ValueError, match=match):
        solve_ik(model, None, [-0.3, 0.0, 0.4], **kwargs)


def test_bad_targets_sites_and_starts(arm6):
    model, data, solver, chain = arm6
    with pytest.raises(ValueError, match="finite"):
        solve_ik(model, None, [np.nan, 0.0, 0.4])
    with pytest.raises(ValueError, match="shape"):
        solve_ik(model, None, [0.1, 0.2])
    with pytest.raises(ValueError, match="mode='pose'"):
        solve_ik(model, None, np.eye(4))
    with pytest.raises(ValueError, match="shape"):
        solve_ik(model, None, [-0.3, 0.0, 0.4], mode="pose")
    T_bad = np.eye(4)
    T_bad[0, 0] = 3.0
    with pytest.raises(ValueError, match="rotation"):
        solve_ik(model, None, T_bad, mode="pose")
    with pytest.raises(UnknownNameError, match="tool_tip"):
        solve_ik(model, None, [-0.3, 0.0, 0.4], site="tool_tip")
    with pytest.raises(UnknownNameError):
        solve_ik(model, None, [-0.3, 0.0, 0.4], joints=["j1", "elbow"])
    with pytest.raises(JointRangeError, match="j2"):
        solve_ik(model, None, [-0.3, 0.0, 0.4], q0=[0, 2.0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match="expected 6"):
        solve_ik(model, None, [-0.3, 0.0, 0.4], q0=[0, 0, 0])
    other_model, other_data = load("planar_2link")
    with pytest.raises(ValueError, match="another model"):
        solve_ik(model, other_data, [-0.3, 0.0, 0.4])


def test_benchmark_runs(repo):
    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "ik_solvers.py"), "--n", "5"],
                         check=True, capture_output=True, text=True, timeout=300).stdout
    for label in ("iterative, position", "iterative, pose", "analytic, all solutions"):
        assert label in out
    assert "95th percentile" in out and "5/5" in out


def test_other_arms_planar_3link():
    model, data = load("planar_3link")
    chain = KinematicChain.from_model(model, "tip")
    solver = IKSolver(model, "tip")
    assert solver.reach.joint == "j1" and solver.reach.radius == pytest.approx(0.9)
    reached = 0
    Q = chain.sample_q(50, np.random.default_rng(15))
    for q in Q:
        p_target = chain.fk(q)[:3, 3]
        result = solver.solve(p_target, q0=np.full(3, 0.1))
        _assert_sane(result, chain)
        reached += result.success
        if result.success:
            assert np.linalg.norm(chain.fk(result.q)[:3, 3] - p_target) < 1e-4
    # measured: 36/50 from this nearly straight (nearly singular) start; 19/50 without max_step
    assert reached >= 32, reached
    far = solver.solve([1.2, 0.0, 0.3], q0=np.full(3, 0.1))
    assert not far.success and "beyond the reach of 0.900 m" in far.message
