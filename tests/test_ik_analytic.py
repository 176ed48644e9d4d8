"""Closed-form IK of arm6: every solution checked by FK, the generating q always found,
the solution counts, the degenerate poses, the selection strategies, and bad input."""

import math

import mujoco
import numpy as np
import pytest

from armbook.fk import fk_mujoco
from armbook.so3 import angle_difference
from armbook.ik_analytic import SphericalWristIK, analytic_ik
from armbook.ik_choice import motion_cost, select_solution
from armbook.studies.ch08_inverse_kinematics import landing_study, solution_counts
from armbook.joints import JointRangeError, check_q
from armbook.models import UnknownNameError, body_id, load, load_model

RNG_SEED = 21


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, SphericalWristIK(model, "end_effector")


def test_dimensions_come_from_the_model(arm6):
    model, _, ik = arm6
    assert ik.a == pytest.approx(0.26)
    assert ik.b == pytest.approx(math.hypot(0.28, 0.03))
    assert ik.phi == pytest.approx(math.atan2(-0.28, 0.03))
    np.testing.assert_allclose(ik.p_j1_shoulder, [0, 0, 0.22])
    np.testing.assert_allclose(ik.p_flange_tcp, [-0.115, 0, 0])
    # change the model: the solver follows (nothing typed in)
    longer = load_model("arm6")
    longer.body_pos[body_id(longer, "link4")] = [-0.33, 0.0, 0.03]
    assert SphericalWristIK(longer).b == pytest.approx(math.hypot(0.33, 0.03))


def test_every_solution_satisfies_fk_and_the_generating_q_is_found(arm6):
    model, data, ik = arm6
    chain = ik.chain
    Q = chain.sample_q(400, np.random.default_rng(RNG_SEED))
    for q in Q:
        T = chain.fk(q)
        result = ik.solve(T)
        assert 1 <= len(result.solutions) <= 8
        assert max(s.fk_error for s in result.solutions) < 1e-9
        # recomputed here, for limit-breaking solutions too
        p_fk, R_fk = chain.fk_batch(np.array([s.q for s in result.solutions]), check_limits=False, with_rotation=True)
        assert np.abs(p_fk - T[:3, 3]).max() < 1e-9 and np.abs(R_fk - T[:3, :3]).max() < 1e-9
        closest = min(np.abs(angle_difference(s.q, q)).max() for s in result.solutions)
        assert closest < 1e-9, f"q = {q} not among the solutions"
    # a spot check against MuJoCo's own kinematics
    for s in ik.solve(chain.fk(Q[0])).valid:
        assert np.abs(fk_mujoco(model, data, chain, s.q) - chain.fk(Q[0])).max() < 1e-9


def test_limit_flags_are_true(arm6):
    model, _, ik = arm6
    joints = list(ik.chain.joints)
    for q in ik.chain.sample_q(100, np.random.default_rng(22)):
        for s in ik.solve(ik.chain.fk(q)).solutions:
            if s.within_limits:
                check_q(joints, s.q)
                assert not s.limit_breaks
            else:
                with pytest.raises(JointRangeError):
                    check_q(joints, s.q)
                assert s.limit_breaks


def test_solution_counts_on_our_arm(arm6):
    model, _, _ = arm6
    counts = solution_counts(model, 300, seed=3)
    # the generating q is always valid, so at least one; wrist flips come in pairs (J4 spans
    # more than a full turn, J5's range is symmetric, J6 spans two turns), so counts are even
    assert counts.min() >= 2 and counts.max() == 8
    assert np.all(counts % 2 == 0)


def test_branch_labels_match_the_geometry(arm6):
    model, data, ik = arm6
    zero = ik.solve(ik.chain.fk(np.zeros(6)))
    assert zero.solutions[0].branch == "front, elbow up, J5 = 0"
    np.testing.assert_allclose(zero.solutions[0].q, 0, atol=1e-12)
    # elbow "up": the elbow lies above the straight line from the shoulder to the wrist centre
    shoulder = np.array([0, 0, 0.32])
    for q in ik.chain.sample_q(50, np.random.default_rng(23)):
        for s in ik.solve(ik.chain.fk(q)).solutions:
            data.qpos[:6] = s.q
            mujoco.mj_kinematics(model, data)
            elbow, wc = data.xpos[body_id(model, "link3")], data.xpos[body_id(model, "link4")]
            d = wc - shoulder
            horizontal = np.array([d[0], d[1], 0.0])
            if np.linalg.norm(horizontal) < 0.05:
                continue
            normal = np.cross(np.cross(horizontal, [0, 0, 1]), d)  # in the arm's plane, perpendicular to d
            normal *= np.sign(normal[2])
            above = (elbow - shoulder) @ normal > 0
            assert above == (s.elbow == "up"), (s.branch, s.q)
            # "front": the forearm side of the turret (-X of link1) faces the wrist centre
            facing = -np.array([math.cos(s.q[0]), math.sin(s.q[0]), 0.0]) @ horizontal > 0
            assert facing == (s.shoulder == "front")
            assert (s.wrist == "flip") == (s.q[4] > 0)


def test_wrist_singularity(arm6):
    _, _, ik = arm6
    q = np.array([0.3, -0.5, 0.7, 0.4, 0.0, 0.5])  # J5 = 0: only q4 + q6 matters
    result = ik.solve(ik.chain.fk(q))
    assert "wrist singularity" in result.degenerate and "J5 = 0" in result.reason
    # J5 = 0 only in this arm branch (front, elbow up): one representative there instead of two
    # wrist solutions; the other three arm branches need J5 != 0 for the same pose
    assert len(result.solutions) == 7
    assert [s.wrist for s in result.solutions].count("J5 = 0") == 1
    for s in result.solutions:
        assert s.fk_error < 1e-9
    front_up = result.solutions[0]
    assert front_up.branch == "front, elbow up, J5 = 0"
    assert angle_difference(front_up.q[3] + front_up.q[5], q[3] + q[5]) == pytest.approx(0, abs=1e-9)
    hinted = ik.solve(ik.chain.fk(q), q_hint=q)
    np.testing.assert_allclose(angle_difference(hinted.solutions[0].q, q), 0, atol=1e-9)


@pytest.mark.parametrize("q2", [0.0, 0.3, -0.4])
def test_shoulder_singularity(arm6, q2):
    _, _, ik = arm6
    # the elbow bent so that the wrist centre lies right above the J1 axis (q2 = 0: arm straight up)
    q3 = math.asin(-ik.a * math.sin(q2) / ik.b) - q2 - ik.phi
    q = np.array([0.0, q2, q3, 0.3, 0.8, -0.2])
    T = ik.chain.fk(q)
    np.testing.assert_allclose(ik.wrist_centre(T)[:2], 0, atol=1e-12)
    result = ik.solve(T)
    assert "shoulder singularity" in result.degenerate and "J1 axis" in result.reason
    assert result.solutions and all(s.fk_error < 1e-9 for s in result.solutions)
    assert {s.shoulder for s in result.solutions} == {"front"}
    assert ("elbow boundary" in result.degenerate) == (q2 == 0.0)
    assert min(np.abs(angle_difference(s.q, q)).max() for s in result.solutions) < 1e-9
    hinted = ik.solve(T, q_hint=[1.0, 0, 0, 0, 0, 0])
    assert all(s.q[0] == pytest.approx(1.0) and s.fk_error < 1e-9 for s in hinted.solutions)


def test_elbow_boundary(arm6):
    _, _, ik = arm6
    q = np.array([0.2, -0.6, -ik.phi, 0.1, 0.6, 0.2])  # upper arm and forearm in one line: fully stretched
    result = ik.solve(ik.chain.fk(q))
    assert "elbow boundary" in result.degenerate
    assert all(s.fk_error < 1e-9 for s in result.solutions)
    assert len({(s.shoulder, s.elbow) for s in result.solutions}) == 2  # one elbow per shoulder


def test_unreachable_poses_give_no_solution_and_a_reason(arm6):
    _, _, ik = arm6
    # far away, and a wrist centre at the shoulder itself (closer than |a - b|)
    for p in ([-1.0, 0.0, 0.4], [-0.115, 0.0, 0.32], [0.3, 0.6, 1.2]):
        T = np.eye(4)
        T[:3, 3] = p
        result = ik.solve(T)
        assert not result.reachable and result.solutions == [] and result.valid == []
        assert "no solution" in result.reason and "from the shoulder" in result.reason


def test_a_moved_base(arm6):
    model = load_model("arm6")
    data = mujoco.MjData(model)
    base = body_id(model, "base")
    model.body_pos[base] = [0.4, -0.2, 0.3]
    model.body_quat[base] = [math.cos(0.4), 0.0, 0.0, math.sin(0.4)]  # turned 0.8 rad about Z
    ik = SphericalWristIK(model)
    q = np.array([0.5, -0.7, 0.9, -0.3, -0.6, 1.0])
    T = fk_mujoco(model, data, ik.chain, q)
    result = ik.solve(T)
    assert min(np.abs(angle_difference(s.q, q)).max() for s in result.solutions) < 1e-9
    for s in result.valid:
        assert np.abs(fk_mujoco(model, data, ik.chain, s.q) - T).max() < 1e-9


def test_bad_input(arm6):
    model, _, ik = arm6
    with pytest.raises(ValueError, match="shape"):
        ik.solve(np.eye(3))
    T = np.eye(4)
    T[0, 3] = np.nan
    with pytest.raises(ValueError, match="finite"):
        ik.solve(T)
    T = np.eye(4)
    T[:3, :3] *= 1.1
    with pytest.raises(ValueError, match="rotation"):
        ik.solve(T)
    with pytest.raises(ValueError, match="q_hint"):
        ik.solve(np.eye(4), q_hint=[0, 0])
    with pytest.raises(UnknownNameError, match="wrist"):
        analytic_ik(model, np.eye(4), site="wrist")
    planar, _ = load("planar_3link")
    with pytest.raises(ValueError, match="spherical wrist"):
        SphericalWristIK(planar, "tip")


# --- choosing a solution --------------------------------------------------------------------


def _brute_force(result, q_current, weights):
    best, best_cost = None, math.inf
    for s in result.valid:
        # every 2π alias of every joint that stays inside the limits
        choices = [[v + 2 * math.pi * m for m in range(-3, 4)
                    if s.space.lower[k] - 1e-12 <= v + 2 * math.pi * m <= s.space.upper[k] + 1e-12]
                   for k, v in enumerate(s.q)]
        q = np.array([min(c, key=lambda v, k=k: abs(v - q_current[k])) for k, c in enumerate(choices)])
        cost = motion_cost(q_current, q, weights)
        if cost < best_cost:
            best, best_cost = s.branch, cost
    return best, best_cost


def test_select_solution_strategies(arm6):
    _, _, ik = arm6
    rng = np.random.default_rng(24)
    weights = ik.space.weights
    for q_target, q_current in zip(ik.chain.sample_q(80, rng), ik.chain.sample_q(80, rng)):
        result = ik.solve(ik.chain.fk(q_target))
        nearest = select_solution(result, q_current, "nearest")
        branch, cost = _brute_force(result, q_current, None)
        assert nearest.branch == branch and motion_cost(q_current, nearest.q) == pytest.approx(cost)
        assert nearest.within_limits and nearest.fk_error < 1e-9
        assert np.abs(ik.chain.fk(nearest.q) - result.target).max() < 1e-9  # the alias is the same pose
        least = select_solution(result, q_current, "least_motion")
        branch, cost = _brute_force(result, q_current, weights)
        assert least.branch == branch and motion_cost(q_current, least.q, weights) == pytest.approx(cost)
        assert select_solution(result, q_current, "within_limits") is result.valid[0]


def test_select_solution_edge_cases(arm6):
    _, _, ik = arm6
    result = ik.solve(ik.chain.fk(np.array([0.3, -0.5, 0.6, 0.4, -0.9, 0.2])))
    with pytest.raises(ValueError, match="unknown strategy"):
        select_solution(result, np.zeros(6), "fastest")
    with pytest.raises(ValueError, match="q_current"):
        select_solution(result, np.zeros(5))
    with pytest.raises(ValueError, match="weights"):
        select_solution(result, np.zeros(6), "least_motion", weights=[1, 1, 1, 1, 1, -1])
    far = np.eye(4)
    far[:3, 3] = [2.0, 0, 0]
    assert select_solution(ik.solve(far), np.zeros(6)) is None
    breaking = [s for s in result.solutions if not s.within_limits]
    assert select_solution(breaking, np.zeros(6)) is None
    assert select_solution(breaking, np.zeros(6), allow_limit_breaks=True) is not None


def test_j6_aliases(arm6):
    _, _, ik = arm6
    q = ik.space.nearest_alias([0, 0, 0, 0, 0, -1.0], [0, 0, 0, 0, 0, 5.0])
    assert q[5] == pytest.approx(-1.0 + 2 * math.pi)  # +309 deg is nearer to +286 deg than -57 deg
    q = ik.space.into_range([0, 0, 0, 0, 0, 7.0])
    assert q[5] == pytest.approx(7.0 - 2 * math.pi)


def test_landing_study_small(arm6):
    model, _, _ = arm6
    study = landing_study(model, 12, seed=5)
    assert study.n == 12 and study.nearest + study.other + study.failed + study.unmatched == 12
    assert study.unmatched == 0


def test_compare_strategies_weights_are_dimensionless(arm6):
    """The weighted motion uses the least-motion weights divided by their mean: in rad, not √kg·rad."""
    from armbook.studies.ch08_inverse_kinematics import compare_strategies

    ik = arm6[2]
    rng = np.random.default_rng(11)
    Q_current, Q_next = ik.chain.sample_q(20, rng), ik.chain.sample_q(20, rng)
    results = [ik.solve(ik.chain.fk(q)) for q in Q_next]
    stats = {st.strategy: st for st in compare_strategies(results, Q_current)}
    w = ik.space.weights / ik.space.weights.mean()
    picks = [select_solution(r, q, "nearest") for r, q in zip(results, Q_current)]
    expected = np.mean([np.sqrt(np.sum(w * (p.q - q) ** 2)) for p, q in zip(picks, Q_current)])
    assert stats["nearest"].mean_weighted == pytest.approx(expected, rel=1e-12)
    assert ik.space.weights.mean() > 1.0  # with the raw weights in kg the figure would be larger
    raw = np.mean([np.sqrt(np.sum(ik.space.weights * (p.q - q) ** 2)) for p, q in zip(picks, Q_current)])
    assert raw > stats["nearest"].mean_weighted
