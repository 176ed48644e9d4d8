"""The batched iterative IK (armbook.ik_batch) and the batched Jacobian it is built on.

The batch must reach the same verdict as the single solve (armbook.ik.IKSolver) target by
target, every answer it calls a success must be confirmed by MuJoCo's FK, and every answer must
keep the joint limits. The two iterate the same way but compute FK differently (the chain's
arithmetic vs MuJoCo's), so their iterates agree to round-off; a verdict may differ only where
that round-off decides it (a target whose final error lies within a hair of the tolerance, or
a trajectory that stalls), and the tests allow at most 1 such target in 100.
"""

import math

import mujoco
import numpy as np
import pytest
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.fk import KinematicChain
from armbook.ik import IKSolver
from armbook.ik_batch import solve_batch
from armbook.jacobian_batch import jacobian_batch
from armbook.models import load


@pytest.fixture(scope="module")
def arm6():
    model, _ = load("arm6")
    return model, KinematicChain.from_model(model, "end_effector"), IKSolver(model, "end_effector")


def mujoco_errors(model, site, Q, targets, mode):
    """(position error, orientation error) per row of Q by MuJoCo's mj_kinematics (independent of the chain)."""
    arm = ArmState(model, site)
    out = []
    for q, T in zip(Q, targets):
        arm.update_unchecked(q)
        p = arm.data.site_xpos[arm.site_id]
        if mode == "position":
            out.append((float(np.linalg.norm(p - T)), 0.0))
            continue
        R = T[:3, :3] @ arm.data.site_xmat[arm.site_id].reshape(3, 3).T
        out.append((float(np.linalg.norm(p - T[:3, 3])), math.acos(max(-1.0, min(1.0, (np.trace(R) - 1) / 2)))))
    return np.array(out)


@pytest.mark.parametrize("name, site", [("arm6", "end_effector"), ("planar_3link", "tip")])
def test_jacobian_batch_matches_mj_jacsite(name, site):
    model, _ = load(name)
    chain, arm = KinematicChain.from_model(model, site), ArmState(model, site)
    Q = chain.sample_q(40, np.random.default_rng(4))
    p, R, J = jacobian_batch(chain, Q)
    p3, R3, J3 = jacobian_batch(chain, Q, rotation=False)
    assert R3 is None and J3.shape == (40, 3, chain.n)
    np.testing.assert_array_equal(J3, J[:, :3])
    for k, q in enumerate(Q):
        arm.update_unchecked(q)
        np.testing.assert_allclose(J[k], arm.twist_jacobian(), atol=1e-13)
        np.testing.assert_allclose(p[k], arm.site_position(), atol=1e-13)
        np.testing.assert_allclose(R[k], arm.site_rotation(), atol=1e-13)


@pytest.mark.parametrize("mode, n, alpha", [("position", 300, 0.5), ("position", 300, 1.0), ("pose", 150, 0.5),
                                            ("pose", 150, 1.0)])
def test_same_verdicts_as_the_single_solve_and_confirmed_by_mujoco(arm6, mode, n, alpha):
    model, chain, solver = arm6
    rng = np.random.default_rng({"position": 31, "pose": 32}[mode] + int(10 * alpha))
    poses = np.array([chain.fk(q) for q in chain.sample_q(n, rng)])
    targets = poses[:, :3, 3] if mode == "position" else poses
    batch = solve_batch(chain, targets, q0=np.zeros(6), mode=mode, alpha=alpha)
    single = [solver.solve(t, q0=np.zeros(6), mode=mode, alpha=alpha) for t in targets]
    verdicts = np.array([r.success for r in single])
    differ = np.flatnonzero(verdicts != batch.success)
    assert differ.size <= n // 100, (differ, [single[i].message for i in differ])
    same = verdicts == batch.success
    # where both succeed from the same start, they iterated to the same answer (round-off apart)
    both = np.flatnonzero(same & verdicts)
    assert np.max(np.abs(batch.Q[both] - np.array([single[i].q for i in both]))) < 1e-6
    assert np.all(batch.iterations[both] == np.array([single[i].iterations for i in both]))
    # every answer inside the limits; every success confirmed by MuJoCo's FK
    assert np.all(batch.Q >= chain.lower) and np.all(batch.Q <= chain.upper)
    errors = mujoco_errors(model, "end_effector", batch.Q, targets, mode)
    ok = (errors[:, 0] < 1e-4) & ((errors[:, 1] < 1e-3) if mode == "pose" else True)
    np.testing.assert_array_equal(ok[batch.success], True)
    np.testing.assert_allclose(batch.residual, errors[:, 0], atol=1e-12)
    assert batch.n_success / n >= (0.95 if mode == "position" else 0.8)
    assert set(batch.reason[batch.success]) == {"converged"}
    assert np.all(batch.success == (batch.reason == "converged"))


def test_unreachable_targets_fail_and_keep_the_limits(arm6):
    model, chain, solver = arm6
    rng = np.random.default_rng(5)
    d = rng.standard_normal((40, 3))
    far = np.array([0.0, 0.0, 0.32]) + 0.9 * d / np.linalg.norm(d, axis=1, keepdims=True)
    batch = solve_batch(chain, far, q0=np.zeros(6))
    assert not batch.success.any() and set(batch.reason) <= {"stalled", "max_iter"}
    assert np.all(batch.Q >= chain.lower) and np.all(batch.Q <= chain.upper)
    for k in range(0, 40, 8):  # the best configuration met, as the single solve reports it
        single = solver.solve(far[k], q0=np.zeros(6))
        assert single.reason == batch.reason[k] and abs(single.residual - batch.residual[k]) < 1e-9


def test_starts_on_limits_per_target_starts_and_other_arm():
    model, _ = load("planar_3link")
    chain, solver = KinematicChain.from_model(model, "tip"), IKSolver(model, "tip")
    rng = np.random.default_rng(6)
    Q = chain.sample_q(60, rng)
    starts = chain.sample_q(60, rng)
    starts[::3, 1] = chain.upper[1]  # some starts on a limit: the clamping branch
    starts[1::3, 0] = chain.lower[0]
    targets = np.array([chain.fk(q)[:3, 3] for q in Q])
    batch = solve_batch(chain, targets, q0=starts, alpha=1.0)
    single = np.array([solver.solve(t, q0=s, alpha=1.0).success for t, s in zip(targets, starts)])
    assert np.sum(single != batch.success) <= 1
    errors = mujoco_errors(model, "tip", batch.Q, targets, "position")
    assert np.all(errors[batch.success, 0] < 1e-4)


def test_bad_input(arm6):
    model, chain, _ = arm6
    T = chain.fk(np.zeros(6))
    with pytest.raises(InputValueError, match="targets"):
        solve_batch(chain, np.zeros((2, 4)))
    with pytest.raises(InputValueError, match="mode='pose'"):
        solve_batch(chain, T[None])
    with pytest.raises(InputValueError, match="targets"):
        solve_batch(chain, np.array([[np.nan, 0.0, 0.0]]))
    with pytest.raises(InputValueError, match=r"targets\[0\]"):
        solve_batch(chain, (2 * T)[None], mode="pose")
    with pytest.raises(InputValueError, match="q0"):
        solve_batch(chain, T[None, :3, 3], q0=np.full(6, 4.0))
    with pytest.raises(InputValueError, match="q0"):
        solve_batch(chain, T[None, :3, 3], q0=np.zeros(5))
    with pytest.raises(InputValueError, match="alpha"):
        solve_batch(chain, T[None, :3, 3], alpha=1.5)
    with pytest.raises(InputValueError, match="mode"):
        solve_batch(chain, T[None, :3, 3], mode="orientation")
    with pytest.raises(InputTypeError, match="chain"):
        solve_batch(model, T[None, :3, 3])
    with pytest.raises(InputValueError, match="Q"):
        jacobian_batch(chain, np.zeros((3, 5)))
