"""Joint information from the model, and the checks on a joint vector."""

import math

import numpy as np
import pytest

from armbook.joints import JointRangeError, check_q, get_q, scalar_joints, set_q
from armbook.models import UnknownNameError, load


@pytest.fixture
def arm():
    return load("planar_3link")


def test_joint_info_comes_from_the_model(arm):
    model, _ = arm
    joints = scalar_joints(model)
    assert [j.name for j in joints] == ["j1", "j2", "j3"]
    for j, i in zip(joints, range(3)):
        assert j.kind == "hinge" and j.unit == "rad" and j.limited
        assert (j.lower, j.upper) == tuple(model.jnt_range[i])


def test_named_subset_and_unknown_joint(arm):
    model, _ = arm
    assert [j.name for j in scalar_joints(model, ["j3", "j1"])] == ["j3", "j1"]
    with pytest.raises(UnknownNameError, match="j9"):
        scalar_joints(model, ["j1", "j9"])
    with pytest.raises(TypeError):
        scalar_joints(model, "j1")


def test_set_and_get_roundtrip(arm):
    model, data = arm
    joints = scalar_joints(model)
    q = np.array([0.4, -0.6, 0.3])
    assert set_q(model, data, joints, q) == []
    np.testing.assert_array_equal(get_q(data, joints), q)


@pytest.mark.parametrize("q", [[0.1, 0.2], [0.1, 0.2, 0.3, 0.4], [[0.1, 0.2, 0.3]]])
def test_wrong_length(arm, q):
    model, data = arm
    with pytest.raises(ValueError, match="expected 3 joint values"):
        set_q(model, data, scalar_joints(model), q)


def test_nan_names_the_joint(arm):
    model, data = arm
    with pytest.raises(ValueError, match="j2"):
        set_q(model, data, scalar_joints(model), [0.0, math.nan, 0.0])


def test_out_of_range_is_an_error_unless_clipping_is_asked_for(arm):
    model, data = arm
    joints = scalar_joints(model)
    q = [0.0, 2.0, -2.0]  # j2 upper is 1.17, j3 lower is -1.1
    with pytest.raises(JointRangeError, match=r"j2 = 114\.6 deg outside"):
        check_q(joints, q)
    clipped_q, clipped = check_q(joints, q, clip=True)
    assert clipped == ["j2", "j3"]
    np.testing.assert_allclose(clipped_q, [0.0, 1.17, -1.1])
    assert set_q(model, data, joints, q, clip=True) == ["j2", "j3"]


def test_unlimited_hinge_has_no_range_error():
    from armbook.joints import Joint
    free_spin = Joint("spin", "hinge", 0, 0, -math.pi, math.pi, limited=False)
    q, clipped = check_q([free_spin], [10.0])
    assert q[0] == 10.0 and clipped == []


def test_a_joint_named_twice_is_refused():
    """Two values for one joint once gave a false IK success (the tool 6.6 cm off the target)."""
    from armbook.ik import IKSolver

    model, _ = load("arm6")
    with pytest.raises(ValueError, match="'j1' more than once"):
        scalar_joints(model, ["j1", "j1", "j2", "j3", "j4", "j5"])
    with pytest.raises(ValueError, match="'j1' more than once"):
        IKSolver(model, joints=["j1", "j1", "j2", "j3", "j4", "j5"])
