"""ArmState, the one place where joint values enter MuJoCo: checked q, valid poses and Jacobians,
keyframes; and the solvers' fast DLS step against the readable one."""

import mujoco
import numpy as np
import pytest

from armbook.arm import ArmState
from armbook.errors import InputValueError, JointRangeError, UnknownNameError
from armbook.fk import KinematicChain
from armbook.jacobian import site_jacobian
from armbook.models import load, load_model
from armbook.singularity import dls_step, dls_step_fast

RNG = np.random.default_rng(20261216)


@pytest.fixture(scope="module")
def arm():
    return ArmState.load("arm6")


def test_the_chain_is_read_from_the_model(arm):
    assert arm.names == ("j1", "j2", "j3", "j4", "j5", "j6")
    assert arm.n == 6 and arm.lower.shape == (6,) and np.all(arm.lower < arm.upper)
    planar = ArmState.load("planar_3link", "tip")
    assert planar.names == ("j1", "j2", "j3")


def test_update_makes_poses_and_jacobians_valid(arm):
    chain = KinematicChain.from_model(arm.model, "end_effector")
    model, fresh = load("arm6")
    for q in chain.sample_q(50, RNG):
        arm.update(q)
        np.testing.assert_allclose(arm.site_transform(), chain.fk(q), atol=1e-12)
        fresh.qpos[:6] = q
        J_pos, J_rot = site_jacobian(model, fresh, "end_effector")  # recomputes from scratch
        np.testing.assert_allclose(arm.site_jacobian()[0], J_pos, atol=1e-12)
        np.testing.assert_allclose(arm.twist_jacobian(), np.vstack([J_pos, J_rot]), atol=1e-12)
        np.testing.assert_array_equal(arm.q, q)


def test_update_refuses_bad_q_and_clips_only_when_asked(arm):
    with pytest.raises(JointRangeError, match="j2"):
        arm.update([0.0, 3.0, 0.0, 0.0, 0.0, 0.0])
    with pytest.raises(InputValueError, match="expected 6"):
        arm.update(np.zeros(5))
    assert arm.update([0.0, 3.0, 0.0, 0.0, 0.0, 0.0], clip=True) == ["j2"]
    assert arm.q[1] == pytest.approx(arm.upper[1])


def test_keyframes_hold_the_chapters_poses():
    arm = ArmState.load("arm6", keyframe="hover")
    np.testing.assert_allclose(np.degrees(arm.q), [59.0, -20.0, -10.0, 0.0, -60.0, 0.0], atol=1e-12)
    assert arm.data.qpos[8:11].tolist() == [-0.35, 0.0, 0.02]  # the block keeps its place
    np.testing.assert_allclose(arm.keyframe_q("ik_start"), [0.0, -0.3, -0.2, 0.0, -1.07, 0.0])
    np.testing.assert_allclose(ArmState.load("planar_3link", "tip").keyframe_q("bent"), [0.4, -0.6, 0.3])
    with pytest.raises(UnknownNameError, match="keyframe"):
        arm.keyframe_q("no_such_pose")


def test_with_data_works_in_the_callers_data_and_checks_it(arm):
    data = mujoco.MjData(arm.model)
    other = arm.with_data(data)
    other.update(np.full(6, 0.1))
    np.testing.assert_allclose(data.qpos[:6], 0.1)
    assert arm.data is not data
    with pytest.raises(InputValueError, match="another model"):
        arm.with_data(mujoco.MjData(load_model("planar_2link")))


def test_without_a_site_the_site_methods_ask_for_one():
    panel = ArmState(load_model("arm6"), None, ["finger_left", "finger_right"])
    assert panel.names == ("finger_left", "finger_right")
    with pytest.raises(InputValueError, match="no tool site"):
        panel.site_position()
    panel.update([0.01, 0.01])
    assert panel.site_position("end_effector").shape == (3,)


def test_the_fast_dls_step_is_the_readable_one():
    for _ in range(300):
        m, n = RNG.choice([2, 3, 6]), RNG.integers(2, 8)
        J = RNG.normal(size=(m, n)) * RNG.choice([1.0, 1e-6])
        if RNG.random() < 0.3:
            J[-1] = J[0]  # rank-deficient: a singular configuration
        dx, lam = RNG.normal(size=m), float(RNG.choice([1e-3, 0.02, 1.0]))
        readable = dls_step(J, dx, lam)
        condition = np.linalg.cond(J @ J.T + lam**2 * np.eye(m))  # both solves are exact to round-off times this
        np.testing.assert_allclose(dls_step_fast(J, dx, lam), readable, rtol=0,
                                   atol=1e-14 * condition * max(1.0, np.abs(readable).max()))
    J = np.zeros((3, 4))
    np.testing.assert_array_equal(dls_step_fast(J, np.ones(3), 0.02), np.zeros(4))
