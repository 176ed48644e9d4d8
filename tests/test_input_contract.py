"""The input contract: every bad input to a public function gets armbook's own clear error, naming
the argument, or an honest result; never a crash from deep inside numpy or MuJoCo, never NaN,
inf or a complex number handed back, never a hang.

Two kinds of test, over the registry in ``tests/contract.py`` (one valid call of every public
function of the computational modules):

* every argument of every call, replaced in turn by each of a fixed list of bad values (None,
  text, True, complex numbers, NaN, inf, -1, 0, 1e300, empty and wrongly shaped arrays, objects,
  the data of another model);
* Hypothesis: generated bad values of every kind, and generated valid inputs whose results are
  checked against independent references (FK against MuJoCo, the log map against the exp map,
  IK answers by FK).
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from contract import bad_values, calls, try_call
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from hypothesis.extra import numpy as hnp

import armbook.errors
from armbook.fk import KinematicChain, fk_mujoco
from armbook.ik import solve_ik
from armbook.ik_analytic import SphericalWristIK
from armbook.jacobian import numeric_jacobian, site_jacobian
from armbook.models import load
from armbook.so3 import quat_to_mat, so3_exp, so3_log

#: A warning is an error that only reaches a log: here it fails the call like any other crash.
pytestmark = [pytest.mark.filterwarnings("error::RuntimeWarning"),
              pytest.mark.filterwarnings("error::numpy.exceptions.ComplexWarning")]

CALLS = calls()
ARMBOOK_ERRORS = {name for name, obj in vars(armbook.errors).items()
                  if isinstance(obj, type) and issubclass(obj, armbook.errors.ArmbookError)}
SETTINGS = settings(max_examples=300, derandomize=True, database=None, deadline=None,
                    suppress_health_check=[HealthCheck.too_slow])


def positions(call):
    return list(range(len(call.args))) + list(call.kwargs)


def judge(call, position, label, bad) -> str | None:
    """None if the call handled the bad value honestly, else what went wrong."""
    outcome, detail = try_call(call, position, label, bad)
    if outcome == "clear" and detail.split(":")[0] not in ARMBOOK_ERRORS:
        return f"{call.label}({position}={label}): a clear message, but a {detail.split(':')[0]}, not armbook's own"
    if outcome not in ("clear", "ok"):
        return f"{call.label}({position}={label}): {outcome}: {detail}"
    return None


@pytest.mark.parametrize("call", CALLS, ids=lambda c: c.label)
def test_every_argument_refuses_every_bad_value_clearly(call):
    failures = [why for position in positions(call) for label, bad in bad_values()
                if (why := judge(call, position, label, bad))]
    assert not failures, "\n".join(failures)


def test_the_registry_covers_every_computational_module():
    modules = {c.module for c in CALLS}
    assert modules >= {"so3", "frames", "base", "models", "joints", "arm", "planar", "workspace", "fk", "dh",
                       "jacobian", "singularity", "ik", "ik_analytic", "joint_space", "ik_choice", "redundancy",
                       "self_motion", "workspace6", "anatomy", "troubleshooting"}
    assert len(CALLS) >= 135


BAD = st.one_of(
    st.none(), st.booleans(), st.text(max_size=5), st.complex_numbers(allow_nan=True),
    st.floats(allow_nan=True, allow_infinity=True), st.integers(-10**6, 10**6),
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=7),
    hnp.arrays(np.float64, hnp.array_shapes(max_dims=3, max_side=4), elements=st.floats(allow_nan=True)),
    hnp.arrays(np.complex128, hnp.array_shapes(max_dims=2, max_side=4)),
)


@SETTINGS
@given(data=st.data())
def test_generated_bad_values_get_a_clear_error_or_an_honest_result(data):
    call = data.draw(st.sampled_from(CALLS), label="call")
    position = data.draw(st.sampled_from(positions(call)), label="argument")
    bad = data.draw(BAD, label="value")
    label = {type(None): "None", bool: "True", str: "a string", complex: "a complex number"}.get(type(bad), "generated")
    why = judge(call, position, label, bad)
    assert why is None, why


# --- generated valid inputs, checked against independent references ----------------------------

ARM6, DATA6 = load("arm6")
CHAIN = KinematicChain.from_model(ARM6, "end_effector")
ANALYTIC = SphericalWristIK(ARM6)


def in_limits(chain: KinematicChain):
    return st.tuples(*[st.floats(float(lo), float(hi)) for lo, hi in zip(chain.lower, chain.upper)]).map(np.array)


@SETTINGS
@given(q=in_limits(CHAIN))
def test_fk_agrees_with_mujoco_and_with_the_batched_form(q):
    T = CHAIN.fk(q)
    np.testing.assert_allclose(T, fk_mujoco(ARM6, DATA6, CHAIN, q), atol=1e-12)
    np.testing.assert_allclose(CHAIN.fk_batch(q[None])[0], T[:3, 3], atol=1e-12)


@SETTINGS
@given(phi=hnp.arrays(np.float64, 3, elements=st.floats(-1.8, 1.8)))
def test_the_log_map_inverts_the_exp_map(phi):
    if np.linalg.norm(phi) >= math.pi - 1e-6:  # beyond π the log returns the shorter turn
        phi = phi * (3.0 / np.linalg.norm(phi))
    np.testing.assert_allclose(so3_log(so3_exp(phi)), phi, atol=1e-12)


@SETTINGS
@given(quat=hnp.arrays(np.float64, 4, elements=st.floats(-1, 1)).filter(lambda v: np.linalg.norm(v) > 1e-3))
def test_the_exp_map_inverts_the_log_map(quat):
    R = quat_to_mat(quat / np.linalg.norm(quat))
    np.testing.assert_allclose(so3_exp(so3_log(R)), R, atol=1e-12)


@settings(SETTINGS, max_examples=60)
@given(q=in_limits(CHAIN))
def test_the_jacobian_agrees_with_central_differences(q):
    q = np.clip(q, CHAIN.lower + 1e-5, CHAIN.upper - 1e-5)
    DATA6.qpos[:6] = q
    J_pos, _ = site_jacobian(ARM6, DATA6, "end_effector")
    J_fd = numeric_jacobian(lambda x: CHAIN.fk_batch(x[None], check_limits=False)[0], q, 1e-6, "central")
    np.testing.assert_allclose(J_pos, J_fd, atol=1e-8)


@settings(SETTINGS, max_examples=60)
@given(q_true=in_limits(CHAIN), q0=in_limits(CHAIN))
def test_an_iterative_answer_is_never_a_false_success(q_true, q0):
    result = solve_ik(ARM6, None, CHAIN.fk(q_true)[:3, 3], q0=q0)
    assert np.all(np.isfinite(result.q))
    assert np.all(result.q >= CHAIN.lower) and np.all(result.q <= CHAIN.upper)
    error = np.linalg.norm(CHAIN.fk(result.q)[:3, 3] - CHAIN.fk(q_true)[:3, 3])
    assert error == pytest.approx(result.residual, abs=1e-12)
    if result.success:
        assert error < 1e-4


@settings(SETTINGS, max_examples=100)
@given(q=in_limits(CHAIN))
def test_every_analytic_solution_is_verified_by_fk_and_one_keeps_the_limits(q):
    T = CHAIN.fk(q)
    result = ANALYTIC.solve(T)
    assert result.valid, result.reason  # q itself is an in-limit solution
    for s in result.solutions:
        np.testing.assert_allclose(CHAIN.fk_batch(s.q[None], check_limits=False, with_rotation=True)[1][0],
                                   T[:3, :3], atol=1e-9)
        assert s.within_limits == bool(np.all((s.q >= CHAIN.lower - 1e-12) & (s.q <= CHAIN.upper + 1e-12)))
