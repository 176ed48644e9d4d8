"""The troubleshooting gallery, row by row: each symptom really happens, and each fix really fixes it.

Fast versions of the cells of notebooks/10_troubleshooting.py, plus the helpers' own promises
and bad inputs.
"""

import math

import mujoco
import numpy as np
import pytest
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, orientation_error, solve_ik
from armbook.so3 import angle_difference
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_choice import select_solution
from armbook.jacobian import site_jacobian
from armbook.joints import JointRangeError, check_q, set_q
from armbook.models import UnknownNameError, load, site_id
from armbook.singularity import sigma_min
from armbook.studies.ch07_singularities import near_straight_q, planar_jacobian
from armbook.troubleshooting import NaiveRun, distinct_configurations, naive_ik
from armbook.workspace import quick_distance_test, reach_bound

Q_GOAL = np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, IKSolver(model, "end_effector"), KinematicChain.from_model(model, "end_effector")


@pytest.fixture(scope="module")
def planar():
    model, data = load("planar_3link")
    return model, data, IKSolver(model, "tip")


# --- row 1: out of reach -------------------------------------------------------------------------


def test_row1_out_of_reach_jumps_and_the_screen_and_the_solver_say_so(arm6):
    model, data, _, chain = arm6
    bound = reach_bound(model, "end_effector")
    p_shoulder, lengths = bound.p_world, bound.lengths
    target = p_shoulder + np.array([-0.9, 0.0, 0.0])
    run = naive_ik(model, data, target, site="end_effector", q0=np.zeros(6), step="pinv", iterations=20)
    # symptom: never close (the best any q can do is 0.9 m - reach), and joints jump by more than half a turn
    assert run.error.min() > 0.9 - sum(lengths) - 1e-9
    assert not run.converged and run.steps.max() > math.pi
    # fix: the screen proves it unreachable, the solver stops by itself with the reason
    verdict = quick_distance_test(target, p_shoulder, lengths)
    assert verdict.certainly_unreachable and verdict.distance == pytest.approx(0.9)
    result = solve_ik(model, None, target, q0=np.zeros(6))
    assert not result.success and result.reason == "stalled" and result.iterations < 200
    assert "beyond the reach" in result.message
    assert np.all(result.q >= chain.lower) and np.all(result.q <= chain.upper)
    assert result.residual == pytest.approx(0.9 - sum(lengths), abs=0.02)


# --- row 2: near a singularity ---------------------------------------------------------------------


def test_row2_pinv_twitches_near_a_singularity_and_dls_does_not(planar):
    model, data, _ = planar
    q0 = near_straight_q(0.001)
    J_xz, _ = planar_jacobian(model, data, q0)
    assert sigma_min(J_xz) < 1e-3
    target = data.site_xpos[site_id(model, "tip")] - np.array([0.0, 0.0, 0.01])
    pinv = naive_ik(model, data, target, site="tip", q0=q0, step="pinv", iterations=10)
    assert pinv.step_norms[0] / (2 * math.pi) > 10  # more than ten turns for one centimetre
    assert pinv.error[1] > 50 * pinv.error[0]  # and the tip is thrown far away
    dls = naive_ik(model, data, target, site="tip", q0=q0, step="dls", lam=0.02, iterations=10)
    assert dls.converged
    assert dls.step_norms.max() < 0.5
    # the DLS bound: |Δq| <= |e| / (2λ) per step
    assert np.all(dls.step_norms <= dls.error[:-1] / (2 * 0.02) + 1e-12)
    assert solve_ik(model, None, target, site="tip", q0=q0).success


# --- row 3: joint limits -----------------------------------------------------------------------------


def test_row3_without_clipping_the_answer_breaks_a_limit_and_clipping_fixes_it(planar):
    model, data, solver = planar
    target, q0 = np.array([0.4, 0.0, 0.0]), np.array([0.3, 0.3, 0.3])
    free = naive_ik(model, data, target, site="tip", q0=q0, step="dls", alpha=0.5, iterations=60)
    assert free.converged and free.outside_limits() == ["j2"]
    with pytest.raises(JointRangeError, match="j2"):
        check_q(solver.joints, free.q[-1])
    clipped = naive_ik(model, data, target, site="tip", q0=q0, step="dls", alpha=0.5, iterations=60, clip=True)
    assert clipped.converged
    assert all(not clipped.outside_limits(k) for k in range(len(clipped.q)))
    fixed = solve_ik(model, None, target, site="tip", q0=q0)
    assert fixed.success
    check_q(solver.joints, fixed.q)  # raises if outside
    assert fixed.q[1] == pytest.approx(solver.upper[1])  # J2 rests on its limit


# --- row 4: orientation -------------------------------------------------------------------------------


def test_row4_position_only_gets_the_orientation_wrong_and_pose_mode_fixes_it(arm6):
    model, _, _, chain = arm6
    T_goal = chain.fk(Q_GOAL)
    position_only = solve_ik(model, None, T_goal[:3, 3], q0=np.zeros(6))
    assert position_only.success
    wrong = np.linalg.norm(orientation_error(T_goal[:3, :3], chain.fk(position_only.q)[:3, :3]))
    assert wrong > math.radians(20)
    pose = solve_ik(model, None, T_goal, q0=np.zeros(6), mode="pose")
    assert pose.success
    T = chain.fk(pose.q)
    assert np.linalg.norm(orientation_error(T_goal[:3, :3], T[:3, :3])) < 1e-3
    assert np.linalg.norm(T[:3, 3] - T_goal[:3, 3]) < 1e-4


# --- row 5: stale Jacobian ----------------------------------------------------------------------------


def _jac(model, data):
    return np.vstack(site_jacobian(model, data, "end_effector", recompute=False))


def test_row5_stale_or_zero_jacobian_and_recomputing_fixes_it(arm6):
    model, _, solver, _ = arm6
    q_new = np.radians([10.0, -20.0, 30.0, 40.0, -50.0, 60.0])
    states = {"used": load("arm6")[1], "brand new": mujoco.MjData(model), "forwarded": mujoco.MjData(model)}
    before = {name: _jac(model, d) for name, d in states.items()}
    for d in states.values():
        d.qpos[:6] = q_new
    mujoco.mj_forward(model, states["forwarded"])
    after = {name: _jac(model, d) for name, d in states.items()}
    J_true = after["forwarded"]
    assert np.array_equal(after["used"], before["used"])  # stale: exactly the old configuration's
    assert np.abs(after["used"] - J_true).max() > 0.1
    assert not after["brand new"].any()  # all zeros only on a brand-new MjData
    for name in ("used", "brand new"):  # the library's site_jacobian recomputes first
        J = np.vstack(site_jacobian(model, states[name], "end_effector", solver.joints))
        np.testing.assert_allclose(J, J_true, atol=1e-12)


# --- row 6: several solutions ---------------------------------------------------------------------------


def test_row6_different_starts_give_different_correct_answers_and_a_warm_start_the_nearest(arm6):
    model, data, solver, chain = arm6
    T_goal = chain.fk(Q_GOAL)
    answers = [solver.solve(T_goal, q0=q0, mode="pose", tol=1e-8, tol_rot=1e-8)
               for q0 in chain.sample_q(8, np.random.default_rng(3))]
    converged = [r.q for r in answers if r.success]
    assert all(np.abs(chain.fk(q) - T_goal).max() < 1e-6 for q in converged)
    assert len(distinct_configurations(converged)) >= 3
    analytic = SphericalWristIK(model, "end_effector")
    q_now = next(s.q for s in analytic.solve(T_goal).solutions if s.branch.startswith("back, elbow up"))
    T_next = T_goal.copy()
    T_next[2, 3] += 0.02
    cold = solve_ik(model, None, T_next, q0=np.zeros(6), mode="pose", tol=1e-8, tol_rot=1e-8)
    set_q(model, data, solver.joints, q_now)
    warm = solve_ik(model, data, T_next, mode="pose", tol=1e-8, tol_rot=1e-8)
    assert cold.success and warm.success
    assert np.abs(angle_difference(cold.q, q_now)).max() > math.radians(90)
    assert np.abs(angle_difference(warm.q, q_now)).max() < math.radians(15)
    nearest = select_solution(analytic.solve(T_next), q_now, "nearest")
    assert np.abs(angle_difference(warm.q, nearest.q)).max() < 1e-6


# --- row 7: step size -------------------------------------------------------------------------------------


def test_row7_full_step_oscillates_and_smaller_alpha_or_a_step_limit_converge(planar):
    _, _, solver = planar
    target, q0 = np.array([0.65, 0.0, -0.35]), np.array([0.3, 0.3, 0.3])
    full = solver.solve(target, q0=q0, alpha=1.0, max_step=None)
    assert not full.success and full.reason == "stalled"
    tail = full.history[-9:]
    np.testing.assert_allclose(tail[3:], tail[:-3], atol=1e-6)  # a cycle of three configurations
    assert tail.min() > 0.5
    for alpha in (0.3, 0.2):
        assert solver.solve(target, q0=q0, alpha=alpha, max_step=None).success
    assert solver.solve(target, q0=q0, alpha=1.0, max_step=0.5).success


# --- the helpers ---------------------------------------------------------------------------------------------


def test_naive_ik_matches_the_book_loop_on_an_easy_target(planar):
    model, data, solver = planar
    target = np.array([0.3, 0.0, 0.6])
    run = naive_ik(model, data, target, site="tip", q0=[0.3, 0.3, 0.3], step="dls", alpha=0.5, iterations=100)
    assert isinstance(run, NaiveRun) and run.converged
    assert len(run.q) == len(run.error) == run.iterations + 1
    assert run.joints == ("j1", "j2", "j3")
    np.testing.assert_allclose(run.q[0], [0.3, 0.3, 0.3])
    # the recorded error is the error of the recorded q (FK by MuJoCo)
    set_q(model, data, solver.joints, run.q[-1], clip=True)
    mujoco.mj_kinematics(model, data)
    assert np.linalg.norm(data.site_xpos[site_id(model, "tip")] - target) == pytest.approx(run.error[-1], abs=1e-12)
    assert np.all(np.diff(run.error) < 0)  # monotone on an easy target
    np.testing.assert_allclose(run.steps, np.abs(np.diff(run.q, axis=0)).max(axis=1))


def test_naive_ik_bad_input(planar):
    model, data, _ = planar
    ok = {"site": "tip", "q0": [0.1, 0.2, 0.3]}
    with pytest.raises(ValueError, match="step"):
        naive_ik(model, data, [0.3, 0, 0.6], **ok, step="newton")
    for bad in (0, -1, 2.5, True):
        with pytest.raises(ValueError, match="iterations"):
            naive_ik(model, data, [0.3, 0, 0.6], **ok, iterations=bad)
    for bad in (0.0, -0.5, float("nan")):
        with pytest.raises(ValueError, match="alpha"):
            naive_ik(model, data, [0.3, 0, 0.6], **ok, alpha=bad)
    with pytest.raises(ValueError, match="tol"):
        naive_ik(model, data, [0.3, 0, 0.6], **ok, tol=0.0)
    with pytest.raises(ValueError, match="q0"):
        naive_ik(model, data, [0.3, 0, 0.6], site="tip", q0=[0.1, 0.2])
    with pytest.raises(ValueError, match="target"):
        naive_ik(model, data, [0.3, np.nan, 0.6], **ok)
    with pytest.raises(ValueError, match="target"):
        naive_ik(model, data, [0.3, 0.6], **ok)
    with pytest.raises(ValueError, match="damping"):
        naive_ik(model, data, [0.3, 0, 0.6], **ok, step="dls", lam=0.0)
    with pytest.raises(UnknownNameError):
        naive_ik(model, data, [0.3, 0, 0.6], site="nope", q0=[0.1, 0.2, 0.3])


def test_distinct_configurations_compares_modulo_two_pi():
    a = np.array([0.1, -0.2, 3.0])
    same = a + np.array([2 * np.pi, 0.0, -2 * np.pi])
    other = a + np.array([0.0, 0.01, 0.0])
    kept = distinct_configurations([a, same, other, a + 1e-5])
    assert len(kept) == 2
    np.testing.assert_allclose(kept[0], a)
    np.testing.assert_allclose(kept[1], other)
    assert len(distinct_configurations([a, other], tol=0.1)) == 1
    with pytest.raises(ValueError):
        distinct_configurations([[np.nan, 0.0]])
    with pytest.raises(ValueError):
        distinct_configurations(np.zeros((0, 3)))
    with pytest.raises(ValueError):
        distinct_configurations([a], tol=0.0)


def test_row7_deep_dive_on_arm6_the_step_limit_rescues_the_full_step(arm6):
    """The deep dive's counts: the full step misses targets only without the step limit, and with
    the limit it reaches at least as many as α = 0.2 without one."""
    _, _, solver, chain = arm6
    targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(100, np.random.default_rng(10))]
    reached = {(a, cap): sum(solver.solve(p, q0=np.zeros(6), alpha=a, max_step=cap).success for p in targets)
               for a, cap in ((1.0, None), (0.2, None), (1.0, 0.5))}
    assert reached[1.0, None] < len(targets) == reached[1.0, 0.5]
    assert reached[1.0, 0.5] >= reached[0.2, None]
