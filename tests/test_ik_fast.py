"""The fast path of the iterative IK (armbook.ik_fast) against the readable loop in armbook.ik.

Both run from the same starts on the same targets; the fast path must give the same iterates:
the same error at every iteration (history), the same stopping reason, iteration count and
answer q, to the last bit, in position and in pose mode.
"""

import numpy as np
import pytest
from armbook.fk import KinematicChain
from armbook.ik import IKSolver, solve_ik
from armbook.models import load

#: (α, λ, max_step): the library defaults, the full step chapter 8's deep dive recommends, and
#: a heavily damped step without a joint-speed cap.
SETTINGS = [dict(alpha=0.5, lam=0.02, max_step=0.5), dict(alpha=1.0, lam=0.02, max_step=0.5),
            dict(alpha=0.8, lam=0.1, max_step=None)]


@pytest.fixture(scope="module")
def arm6():
    model, _ = load("arm6")
    return model, IKSolver(model, "end_effector"), KinematicChain.from_model(model, "end_effector")


def cases(chain, n_reach=30, n_far=8, n_limit=7):
    """45 (target pose, start): reachable targets from q = 0, far targets (stall or max_iter), and
    starts with joints on their limits (the clamping, wrapping and clipping branches)."""
    rng = np.random.default_rng(1616)
    out = [(chain.fk(q), np.zeros(6)) for q in chain.sample_q(n_reach, rng)]
    for _ in range(n_far):
        T = np.eye(4)
        d = rng.standard_normal(3)
        T[:3, 3] = np.array([0.0, 0.0, 0.32]) + 0.9 * d / np.linalg.norm(d)
        out.append((T, np.zeros(6)))
    for q in chain.sample_q(n_limit, rng):
        q0 = q.copy()
        on = rng.random(6) < 0.5
        q0[on] = np.where(rng.random(on.sum()) < 0.5, chain.lower[on], chain.upper[on])
        out.append((chain.fk(chain.sample_q(1, rng)[0]), q0))
    return out


def assert_same(fast, slow):
    assert fast.reason == slow.reason and fast.iterations == slow.iterations and fast.success == slow.success
    np.testing.assert_array_equal(fast.q, slow.q)
    np.testing.assert_array_equal(fast.history, slow.history)
    assert fast.residual == slow.residual and fast.residual_rot == slow.residual_rot
    if slow.history_rot is not None:
        np.testing.assert_array_equal(fast.history_rot, slow.history_rot)
    assert fast.message == slow.message


@pytest.mark.parametrize("mode", ["position", "pose"])
@pytest.mark.parametrize("setting", SETTINGS, ids=lambda s: "alpha={alpha},lam={lam},max_step={max_step}".format(**s))
def test_fast_path_gives_the_readable_loops_iterates(arm6, mode, setting):
    model, solver, chain = arm6
    reasons = set()
    held = 0
    for T, q0 in cases(chain):
        target = T[:3, 3] if mode == "position" else T
        fast = solver.solve(target, q0=q0, mode=mode, **setting)
        slow = solver.solve(target, q0=q0, mode=mode, fast=False, **setting)
        assert_same(fast, slow)
        reasons.add(slow.reason)
        held += bool(np.any((slow.q <= chain.lower) | (slow.q >= chain.upper)))
    assert {"converged", "stalled"} <= reasons or {"converged", "max_iter"} <= reasons, reasons
    assert held, "no case ended on a joint limit: the limit branches were not exercised"


def test_fast_path_with_data_warm_start_and_other_arm():
    model, data = load("planar_3link")
    chain = KinematicChain.from_model(model, "tip")
    for q in chain.sample_q(20, np.random.default_rng(3)):
        p = chain.fk(q)[:3, 3]
        data.qpos[:3] = 0.1
        fast = solve_ik(model, data, p, site="tip", alpha=1.0)
        q_fast = data.qpos[:3].copy()
        data.qpos[:3] = 0.1
        slow = IKSolver(model, "tip").solve(p, data, alpha=1.0, fast=False)
        assert_same(fast, slow)
        np.testing.assert_array_equal(q_fast, data.qpos[:3])  # the answer is left in data by both


def test_custom_step_is_called_with_the_jacobian(arm6):
    model, solver, chain = arm6
    seen = []

    def step(J, e, q):
        seen.append(J.shape)
        return np.linalg.pinv(J) @ e

    T = chain.fk(np.array([0.3, -0.2, 0.4, 0.1, 0.5, -0.2]))
    solver.solve(T[:3, 3], q0=np.zeros(6), step=step, max_iter=5)
    assert seen and seen[0] == (3, 6)


def hooks(chain):
    """Chapter 9's step hooks (armbook.redundancy), one recording the iterates it is called with."""
    from armbook.redundancy import RecordingStep, dls_only, naive_bias, projected_bias
    lo, hi = chain.lower, chain.upper
    return {"dls_only": lambda: dls_only(0.02), "naive": lambda: naive_bias(lo, hi),
            "naive, bias outside alpha": lambda: naive_bias(lo, hi, alpha=0.5),
            "naive k=0.2": lambda: naive_bias(lo, hi, gain=0.2), "projected": lambda: projected_bias(lo, hi),
            "recorded projected": lambda: RecordingStep(projected_bias(lo, hi))}


@pytest.mark.parametrize("mode", ["position", "pose"])
@pytest.mark.parametrize("name", list(hooks(KinematicChain.from_model(load("arm6")[0], "end_effector"))))
def test_fast_path_with_a_step_hook_gives_the_readable_loops_iterates(arm6, mode, name):
    model, solver, chain = arm6
    make = hooks(chain)[name]
    for T, q0 in cases(chain, n_reach=12, n_far=3, n_limit=5):
        target = T[:3, 3] if mode == "position" else T
        fast_hook, slow_hook = make(), make()
        fast = solver.solve(target, q0=q0, mode=mode, step=fast_hook, max_iter=120, stall_iter=40)
        slow = solver.solve(target, q0=q0, mode=mode, step=slow_hook, max_iter=120, stall_iter=40, fast=False)
        assert_same(fast, slow)
        if hasattr(slow_hook, "qs"):  # the hook saw the same iterates, and kept arrays of its own
            assert len(fast_hook.qs) == len(slow_hook.qs)
            for a, b in zip(fast_hook.qs, slow_hook.qs):
                np.testing.assert_array_equal(a, b)


def test_a_hook_may_keep_the_arrays_it_is_given(arm6):
    model, solver, chain = arm6
    kept = []

    def step(J, e, q):
        kept.append((J, e, q))
        return np.linalg.pinv(J) @ e

    T = chain.fk(np.array([0.3, -0.2, 0.4, 0.1, 0.5, -0.2]))
    solver.solve(T[:3, 3], q0=np.zeros(6), step=step, max_iter=5)
    assert len(kept) >= 2
    assert not any(np.shares_memory(a[i], b[i]) for a, b in zip(kept, kept[1:]) for i in range(3))
    assert not np.array_equal(kept[0][1], kept[1][1])


def test_fast_must_be_a_bool(arm6):
    import armbook.errors
    with pytest.raises(armbook.errors.InputTypeError, match="fast"):
        arm6[1].solve([0.3, 0.0, 0.5], fast="yes")
