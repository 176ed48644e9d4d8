"""Redundancy: the null-space projector, the two bias steps, the measured claims, self-motion."""

import math

import numpy as np
import pytest

from armbook.fk import KinematicChain
from armbook.ik import IKSolver, solve_ik
from armbook.models import load
from armbook.redundancy import CENTRE_GAIN, RecordingStep, degree_of_redundancy, dls_only, joint_centres, joint_centring_bias, limit_margin, limit_margins, naive_bias, naive_bias_step, naive_equilibrium_error, nullspace_projector, projected_bias, projected_bias_step, self_motion_step, task_rank
from armbook.self_motion import SelfMotion
from armbook.studies.ch09_redundancy import bias_study, summarise
from armbook.singularity import dls_step

LAM = 0.02


@pytest.fixture(scope="module")
def arm():
    model, _ = load("arm6")
    return model, KinematicChain.from_model(model, "end_effector"), SelfMotion(model, "end_effector")


@pytest.fixture(scope="module")
def planar():
    model, _ = load("planar_3link")
    return model, KinematicChain.from_model(model, "tip"), SelfMotion(model, "tip", plane="xz")


def random_jacobians(rng, count=200):
    """Random (m, n) matrices with m < n, a third of them rank-deficient (a product of thin factors)."""
    out = []
    for k in range(count):
        n = int(rng.integers(2, 8))
        m = int(rng.integers(1, n))
        if k % 3 == 0 and m > 1:
            r = int(rng.integers(1, m))
            J = rng.normal(size=(m, r)) @ rng.normal(size=(r, n))
        else:
            J = rng.normal(size=(m, n))
        out.append(J)
    return out


# --- the projector ------------------------------------------------------------------------------


def test_projector_properties_over_random_jacobians():
    rng = np.random.default_rng(0)
    for J in random_jacobians(rng):
        n = J.shape[1]
        N = nullspace_projector(J)
        assert N.shape == (n, n)
        assert np.abs(J @ N).max() < 1e-10 * max(1.0, np.abs(J).max())
        assert np.allclose(N @ N, N, atol=1e-10)
        assert np.array_equal(N, N.T)
        rank_J = np.linalg.matrix_rank(J)
        assert task_rank(J) == rank_J
        assert np.linalg.matrix_rank(N, tol=1e-8) == n - rank_J == degree_of_redundancy(J)
        assert math.isclose(np.trace(N), n - rank_J, abs_tol=1e-9)


def test_projector_keeps_null_vectors_and_removes_row_space():
    rng = np.random.default_rng(1)
    for J in random_jacobians(rng, 50):
        N = nullspace_projector(J)
        z = rng.normal(size=J.shape[1])
        v = N @ z
        assert np.allclose(N @ v, v, atol=1e-10)        # a null vector is kept as it is
        w = J.T @ rng.normal(size=J.shape[0])           # a row-space vector is removed
        assert np.abs(N @ w).max() < 1e-9 * max(1.0, np.abs(w).max())


def test_zero_row_does_not_change_the_projector(planar):
    _, _, task = planar
    q = np.array([0.3, -0.5, 0.8])
    J2 = task.jacobian(q)
    J3 = np.vstack([J2[0], np.zeros(3), J2[1]])  # the planar arm's 3-row J_pos has a zero y-row
    assert np.allclose(nullspace_projector(J3), nullspace_projector(J2), atol=1e-12)


def test_redundancy_counts_of_the_book_arms(arm, planar):
    rng = np.random.default_rng(2)
    for (_, _, task), expected in ((arm, 3), (planar, 1)):
        for q in rng.uniform(task.lower, task.upper, size=(30, task.n)):
            assert degree_of_redundancy(task.jacobian(q)) == expected


def test_self_motion_step_is_N_z():
    rng = np.random.default_rng(3)
    J = rng.normal(size=(2, 4))
    z = rng.normal(size=4)
    dq = self_motion_step(J, np.zeros(4), z)
    assert np.allclose(dq, nullspace_projector(J) @ z)
    assert np.abs(J @ dq).max() < 1e-12


# --- the bias and the two steps -------------------------------------------------------------------


def test_centring_bias_and_margins():
    lower, upper = np.array([-1.0, 0.0, -3.0]), np.array([1.0, 2.0, 1.0])
    assert np.allclose(joint_centres(lower, upper), [0.0, 1.0, -1.0])
    q = np.array([0.5, 2.0, -3.0])
    assert np.allclose(joint_centring_bias(q, lower, upper, 0.1), 0.1 * (np.array([0.0, 1.0, -1.0]) - q))
    assert np.allclose(joint_centring_bias(q, lower, upper, 0.1, normalise=True), [-0.05, -0.1, 0.1])
    assert np.allclose(limit_margins(q, lower, upper), [0.25, 0.0, 0.0])
    assert limit_margin(joint_centres(lower, upper), lower, upper) == 0.5
    assert limit_margin(q, lower, upper) == 0.0
    assert np.allclose(joint_centring_bias(joint_centres(lower, upper), lower, upper), 0.0)


def test_projected_step_keeps_the_task_velocity_and_naive_changes_it(arm):
    _, chain, task = arm
    rng = np.random.default_rng(4)
    lower, upper = task.lower, task.upper
    for q in chain.sample_q(40, rng):
        J = task.jacobian(q)
        e = rng.normal(scale=0.03, size=3)
        dq_dls = dls_step(J, e, LAM)
        dq_proj = projected_bias_step(J, e, q, lower, upper, lam=LAM)
        dq_naive = naive_bias_step(J, e, q, lower, upper, lam=LAM)
        b = joint_centring_bias(q, lower, upper, CENTRE_GAIN)
        assert np.allclose(J @ dq_proj, J @ dq_dls, atol=1e-12)
        assert np.allclose(J @ dq_naive, J @ dq_dls + J @ b, atol=1e-12)
        if np.linalg.norm(J @ b) > 1e-3:
            assert np.linalg.norm(J @ dq_naive - J @ dq_dls) > 1e-3
        # the projected step's extra joint motion is b's null-space part: orthogonal to the row space
        assert np.abs((dq_proj - dq_dls) @ (J.T @ e)) < 1e-12


def test_hooks_match_the_step_functions(arm):
    _, chain, task = arm
    q = chain.sample_q(1, np.random.default_rng(5))[0]
    J, e = task.jacobian(q), np.array([0.01, 0.02, -0.01])
    lo, hi = task.lower, task.upper
    assert np.allclose(naive_bias(lo, hi, lam=LAM)(J, e, q), naive_bias_step(J, e, q, lo, hi, lam=LAM))
    assert np.allclose(projected_bias(lo, hi, lam=LAM)(J, e, q), projected_bias_step(J, e, q, lo, hi, lam=LAM))
    assert np.allclose(dls_only(LAM)(J, e, q), dls_step(J, e, LAM))
    b = joint_centring_bias(q, lo, hi)
    assert np.allclose(naive_bias(lo, hi, lam=LAM, alpha=0.5)(J, e, q), dls_step(J, e, LAM) + 2 * b)


def test_hooks_plug_into_solve_ik(arm):
    model, chain, task = arm
    target = chain.fk(np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0]))[:3, 3]
    plain = solve_ik(model, None, target, q0=np.zeros(6))
    proj = solve_ik(model, None, target, q0=np.zeros(6), step=projected_bias(task.lower, task.upper))
    naive = solve_ik(model, None, target, q0=np.zeros(6), step=naive_bias(task.lower, task.upper))
    assert plain.success and proj.success and not naive.success
    assert abs(proj.iterations - plain.iterations) <= 2
    assert naive.residual > 0.01


# --- the measured claims --------------------------------------------------------------------------

SETTINGS = dict(q0=np.zeros(6), lam=LAM, alpha=0.5, max_iter=300, stall_iter=300)


@pytest.fixture(scope="module")
def study(arm):
    model, chain, _ = arm
    targets = [chain.fk(q)[:3, 3] for q in chain.sample_q(40, np.random.default_rng(9))]
    return targets, bias_study(model, targets, **SETTINGS)


def test_projected_reaches_what_the_plain_solver_reaches(study):
    _, runs = study
    # measured in the notebook: 99.5 % of 200 targets for both (the same target missed)
    assert runs["projected"].success_rate >= 0.95
    assert runs["projected"].success_rate >= runs["no bias"].success_rate
    assert np.all(runs["projected"].success >= runs["no bias"].success)


def test_naive_stalls_centimetres_away(study):
    _, runs = study
    naive = runs["naive"]
    assert naive.success_rate == 0.0
    median, _, worst = summarise(naive.final)
    # measured in the notebook over 200 targets: median 3.5 cm, p90 5.7 cm, max 7.9 cm
    assert 0.02 < median < 0.05 and worst < 0.12
    assert np.all(naive.final > 10 * runs["projected"].final[runs["projected"].success].max())


def test_naive_rests_where_the_fixed_point_says(arm, study):
    model, _, task = arm
    targets, _ = study
    solver = IKSolver(model, "end_effector")
    for target in targets[:3]:
        recorder = RecordingStep(naive_bias(task.lower, task.upper, lam=LAM))
        result = solver.solve(target, step=recorder, **SETTINGS)
        q_rest = recorder.qs[-1]
        predicted = np.linalg.norm(naive_equilibrium_error(task.jacobian(q_rest), q_rest, task.lower, task.upper, lam=LAM))
        assert result.history[-1] == pytest.approx(predicted, rel=1e-3)


def test_naive_resting_distance_scales_with_gain_not_alpha(arm, study):
    model, _, _ = arm
    targets, runs = study
    base = np.median(runs["naive"].final[:10])
    double = bias_study(model, targets[:10], variants=("naive",), **{**SETTINGS, "gain": 2 * CENTRE_GAIN})["naive"]
    other_alpha = bias_study(model, targets[:10], variants=("naive",), **{**SETTINGS, "alpha": 1.0})["naive"]
    assert np.median(double.final) == pytest.approx(2 * base, rel=0.15)
    assert np.median(other_alpha.final) == pytest.approx(base, rel=0.02)


def test_recording_step_sees_every_iterate(arm):
    model, chain, task = arm
    target = chain.fk(np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0]))[:3, 3]
    recorder = RecordingStep(dls_only(LAM))
    result = solve_ik(model, None, target, q0=np.zeros(6), step=recorder)
    assert result.success
    assert len(recorder.qs) == result.iterations
    assert np.array_equal(recorder.qs[0], np.zeros(6))


# --- self-motion ----------------------------------------------------------------------------------


def test_self_motion_drift_small_with_correction(planar):
    _, _, task = planar
    q0 = np.array([0.2, -1.4, 1.9])
    fixed = task.path(q0, np.array([1.0, 0.0, 0.0]), h=0.02, s_max=2.0)
    pure = task.path(q0, np.array([1.0, 0.0, 0.0]), h=0.02, s_max=2.0, correct=False)
    assert fixed.drift.max() < 1e-7
    assert pure.drift.max() > 1e-3
    assert np.allclose([np.linalg.norm(task.tip(q) - fixed.p_hold) for q in fixed.Q], fixed.drift)
    # the path really moves the joints: 2 rad each way
    assert fixed.s[0] == pytest.approx(-2.0) and fixed.s[-1] == pytest.approx(2.0)
    assert np.linalg.norm(fixed.Q[-1] - fixed.Q[0]) > 1.0
    assert np.all(np.abs(np.diff(fixed.s) - 0.02) < 1e-12)


def test_uncorrected_drift_is_second_order_per_step_first_order_per_path(planar):
    _, _, task = planar
    q0 = np.array([0.2, -1.4, 1.9])
    p0 = task.tip(q0)
    d = task.projector(q0) @ np.array([1.0, 0.0, 0.0])
    d /= np.linalg.norm(d)
    one = [np.linalg.norm(task.tip(q0 + h * d) - p0) for h in (0.1, 0.05)]
    assert one[0] / one[1] == pytest.approx(4.0, rel=0.1)
    path = [task.path(q0, np.array([1.0, 0.0, 0.0]), h=h, s_max=1.0, correct=False, both_ways=False).drift[-1]
            for h in (0.04, 0.02)]
    assert path[0] / path[1] == pytest.approx(2.0, rel=0.1)


def test_self_motion_stops_at_a_joint_limit(planar):
    _, _, task = planar
    path = task.path(np.array([0.2, -1.4, 1.9]), np.array([1.0, 0.0, 0.0]), h=0.05, s_max=20.0)
    assert all("reaches its limit" in stop for stop in path.stops)
    assert np.all((path.Q >= task.lower) & (path.Q <= task.upper))
    assert path.at(0.0) == pytest.approx(np.array([0.2, -1.4, 1.9]))


def test_arm6_self_motion_holds_the_tool(arm):
    _, _, task = arm
    path = task.path(np.radians([10.0, -30.0, 40.0, 10.0, -50.0, 0.0]), np.eye(6)[0], h=0.02, s_max=1.0)
    assert path.drift.max() < 1e-7
    assert path.Q.shape == (101, 6)


@pytest.mark.parametrize("which", ["planar", "arm"])
def test_settle_fast_path_gives_the_readable_loops_q(planar, arm, which):
    """settle's fast loop against its readable one, to the last bit: random starts, starts on a
    joint limit (the held-joint and shortened-step branches), with and without the correction."""
    _, chain, task = planar if which == "planar" else arm
    rng = np.random.default_rng(16)
    starts = list(chain.sample_q(4, rng))
    for q in chain.sample_q(4, rng):
        on = rng.random(task.n) < 0.5
        q[on] = np.where(rng.random(on.sum()) < 0.5, task.lower[on], task.upper[on])
        starts.append(q)
    for q in starts:
        for kw in (dict(), dict(correct=False), dict(normalise=True), dict(gain=0.3)):
            fast, slow = task.settle(q, steps=60, **kw), task.settle(q, steps=60, fast=False, **kw)
            np.testing.assert_array_equal(fast, slow)


def test_settle_fast_must_be_a_bool(planar):
    import armbook.errors
    with pytest.raises(armbook.errors.InputTypeError, match="fast"):
        planar[2].settle(np.zeros(3), fast=1)


def test_settle_centres_in_the_null_space_and_holds_the_tip(planar):
    _, chain, task = planar
    rng = np.random.default_rng(6)
    for q in chain.sample_q(5, rng):
        p = task.tip(q)
        q_settled = task.settle(q, steps=150)
        assert np.linalg.norm(task.tip(q_settled) - p) < 1e-6
        b = joint_centring_bias(q_settled, task.lower, task.upper)
        N = task.projector(q_settled)
        at_limit = (np.isclose(q_settled, task.lower) | np.isclose(q_settled, task.upper)).any()
        if not at_limit:
            assert np.linalg.norm(N @ b) < 1e-3  # no null-space pull left: a stationary point on the self-motion
        cost = lambda x: np.sum((x - joint_centres(task.lower, task.upper)) ** 2)  # noqa: E731
        assert cost(q_settled) <= cost(q) + 1e-9


def test_chain_points_of_the_planar_arm(planar):
    _, _, task = planar
    q = np.array([0.3, -0.4, 0.5])
    pts = task.chain_points(q)
    assert pts.shape == (4, 2)
    assert np.allclose(pts[0], 0.0)
    assert np.allclose(np.linalg.norm(np.diff(pts, axis=0), axis=1), 0.3)
    assert np.allclose(pts[-1], task.tip(q))


# --- bad input -------------------------------------------------------------------------------------


def test_bad_input_is_rejected(arm):
    _, _, task = arm
    lo, hi = task.lower, task.upper
    J, e, q = np.ones((3, 6)), np.zeros(3), np.zeros(6)
    with pytest.raises(ValueError, match="finite"):
        nullspace_projector(np.array([[1.0, np.nan]]))
    with pytest.raises(ValueError, match="2-D"):
        nullspace_projector(np.ones(3))
    with pytest.raises(ValueError, match="2-D"):
        nullspace_projector(np.ones((0, 3)))
    with pytest.raises(TypeError):
        nullspace_projector("J")
    with pytest.raises(ValueError, match="rcond"):
        nullspace_projector(J, rcond=1.5)
    with pytest.raises(ValueError, match="shape"):
        self_motion_step(J, q, np.zeros(5))
    with pytest.raises(ValueError, match=r"e must have shape \(3,\)"):
        naive_bias_step(J, np.zeros(2), q, lo, hi)
    with pytest.raises(ValueError, match="q must have shape"):
        projected_bias_step(J, e, np.zeros(5), lo, hi)
    with pytest.raises(ValueError, match="finite"):
        projected_bias_step(J, e, np.full(6, np.nan), lo, hi)
    with pytest.raises(ValueError, match="columns"):
        projected_bias_step(np.ones((3, 5)), e, np.zeros(5), lo, hi)
    with pytest.raises(ValueError, match="gain"):
        joint_centring_bias(q, lo, hi, gain=-0.1)
    with pytest.raises(ValueError, match="gain"):
        naive_bias(lo, hi, gain=float("nan"))
    with pytest.raises(TypeError, match="gain"):
        projected_bias(lo, hi, gain="big")
    with pytest.raises(ValueError, match="upper limit must exceed"):
        joint_centres([0.0, 1.0], [1.0, 1.0])
    with pytest.raises(ValueError, match="same length"):
        limit_margin(q, lo, hi[:5])
    with pytest.raises(ValueError, match="finite"):
        joint_centring_bias(q, np.full(6, -np.inf), hi)
    with pytest.raises(ValueError, match="alpha"):
        naive_bias(lo, hi, alpha=0.0)
    with pytest.raises(TypeError, match="callable"):
        RecordingStep(None)
    with pytest.raises(ValueError, match="unknown variant"):
        bias_study(task.model, [np.zeros(3)], variants=("sideways",))
    with pytest.raises(ValueError, match="non-zero"):
        task.path(np.zeros(6), np.zeros(6))
    with pytest.raises(ValueError, match="out of range"):
        task.path(np.full(6, 10.0), np.eye(6)[0])
    with pytest.raises(ValueError, match="h must be"):
        task.path(np.zeros(6), np.eye(6)[0], h=0.0)
    with pytest.raises(ValueError, match="plane"):
        SelfMotion(task.model, "end_effector", plane="xq")
    with pytest.raises(ValueError, match="shape"):
        task.tip(np.zeros(3))


def test_self_motion_takes_a_projector_of_its_own(planar):
    model, _, task = planar
    q0 = model.key("folded").qpos.copy()
    own = SelfMotion(model, "tip", plane="xz", projector=lambda J: np.eye(J.shape[1]) - np.linalg.pinv(J) @ J)
    assert np.allclose(own.projector(q0), task.projector(q0), atol=1e-12)
    reference = task.path(q0, np.eye(3)[0], h=0.05, s_max=1.0, correct=False)
    same = own.path(q0, np.eye(3)[0], h=0.05, s_max=1.0, correct=False)
    assert np.allclose(same.Q, reference.Q, atol=1e-10)
    wrong = SelfMotion(model, "tip", plane="xz", projector=lambda J: np.eye(J.shape[1]) - J.T @ J)
    drifted = wrong.path(q0, np.eye(3)[0], h=0.05, s_max=1.0, correct=False)
    assert drifted.drift.max() > 10 * reference.drift.max()  # a wrong projector moves the tip: the demo shows it
    with pytest.raises(TypeError, match="projector"):
        SelfMotion(model, "tip", plane="xz", projector="N")
