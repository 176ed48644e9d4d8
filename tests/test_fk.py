"""Forward kinematics: chained transforms and the batched FK against MuJoCo itself."""

import math

import mujoco
import numpy as np
import pytest

from armbook.fk import KinematicChain, fk_mujoco
from armbook.joints import JointRangeError
from armbook.models import UnknownNameError, load

RNG = np.random.default_rng(7)


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, KinematicChain.from_model(model, "end_effector")


def test_chain_reads_the_six_arm_joints(arm6):
    _, _, chain = arm6
    assert [j.name for j in chain.joints] == ["j1", "j2", "j3", "j4", "j5", "j6"]
    assert chain.n == 6


@pytest.mark.parametrize("name,site", [("arm6", "end_effector"), ("planar_3link", "tip"), ("planar_2link", "tip")])
def test_chained_transforms_equal_mujoco(name, site):
    model, data = load(name)
    chain = KinematicChain.from_model(model, site)
    worst = 0.0
    for q in chain.sample_q(300, RNG):
        worst = max(worst, np.abs(chain.fk(q) - fk_mujoco(model, data, chain, q)).max())
    assert worst < 1e-12


@pytest.mark.parametrize("name,site", [("arm6", "end_effector"), ("planar_3link", "tip")])
def test_batched_fk_equals_mj_kinematics(name, site):
    model, data = load(name)
    chain = KinematicChain.from_model(model, site)
    Q = chain.sample_q(20_000, RNG)  # more than one block
    p_world, R_world_site = chain.fk_batch(Q, with_rotation=True)
    assert p_world.shape == (20_000, 3) and R_world_site.shape == (20_000, 3, 3)
    for k in RNG.choice(len(Q), 200, replace=False):
        T = fk_mujoco(model, data, chain, Q[k])
        assert np.abs(T[:3, 3] - p_world[k]).max() < 1e-12
        assert np.abs(T[:3, :3] - R_world_site[k]).max() < 1e-12
    np.testing.assert_array_equal(chain.fk_batch(Q), p_world)


def test_no_limit_sampling_and_batch(arm6):
    model, data, chain = arm6
    Q = chain.sample_q(2000, RNG, limits=False)
    assert (Q[:, 1] < chain.lower[1]).any()  # J2 below its limit: outside the real arm's range
    with pytest.raises(ValueError, match="j2"):
        chain.fk_batch(Q)
    p = chain.fk_batch(Q, check_limits=False)
    data.qpos[:6] = Q[0]
    mujoco.mj_kinematics(model, data)
    assert np.abs(p[0] - data.site_xpos[model.site("end_effector").id]).max() < 1e-12


SLIDER_XML = """
<mujoco><worldbody>
  <body name="turret" pos="0.1 0.2 0.3" quat="0.9238795 0 0 0.3826834">
    <joint name="spin" type="hinge" axis="0 0 1" pos="0.05 0 0" range="-3 3"/>
    <geom size="0.05"/>
    <body name="carriage" pos="0.2 0 0" euler="0.3 0.2 0.1">
      <joint name="rail" type="slide" axis="1 1 0" range="0 0.5"/>
      <geom size="0.02"/>
      <body name="tilt" pos="0 0 0.1"><joint name="tilt" type="hinge" axis="0.3 0.4 0.5" range="-2 2" ref="0.2"/>
        <geom size="0.02"/><site name="tool" pos="0.1 0.02 0.03" euler="0.1 0.2 0.3"/></body>
    </body>
  </body>
</worldbody></mujoco>
"""


def test_slides_general_axes_anchors_and_ref_angles():
    """A chain with a rotated base, an off-origin hinge anchor, a slide on a skew axis and a joint ref."""
    model = mujoco.MjModel.from_xml_string(SLIDER_XML)
    data = mujoco.MjData(model)
    chain = KinematicChain.from_model(model, "tool")
    assert [j.kind for j in chain.joints] == ["hinge", "slide", "hinge"]
    Q = chain.sample_q(500, RNG)
    p_world, R_world_site = chain.fk_batch(Q, with_rotation=True)
    for q, p, R in zip(Q, p_world, R_world_site):
        T = fk_mujoco(model, data, chain, q)
        assert np.abs(T - chain.fk(q)).max() < 1e-12
        assert np.abs(T[:3, 3] - p).max() < 1e-12 and np.abs(T[:3, :3] - R).max() < 1e-12


@pytest.mark.parametrize("name, site", [("arm6", "end_effector"), ("planar_3link", "tip"), ("planar_2link", "tip"),
                                        ("slider", "tool")])
def test_fast_fk_gives_the_readable_loops_bits(name, site):
    """KinematicChain.fk's default fast path against its readable loop (fast=False), to the last bit."""
    model = mujoco.MjModel.from_xml_string(SLIDER_XML) if name == "slider" else load(name)[0]
    chain = KinematicChain.from_model(model, site)
    for q in chain.sample_q(400, np.random.default_rng(17)):
        np.testing.assert_array_equal(chain.fk(q), chain.fk(q, fast=False))
    with pytest.raises(TypeError, match="fast"):
        chain.fk(chain.sample_q(1, RNG)[0], fast=1)


def test_bad_input(arm6):
    _, _, chain = arm6
    with pytest.raises(ValueError, match="expected 6"):
        chain.fk([0.0] * 5)
    with pytest.raises(ValueError, match="j3"):
        chain.fk([0, 0, math.nan, 0, 0, 0])
    with pytest.raises(JointRangeError, match="j2"):
        chain.fk([0, 2.0, 0, 0, 0, 0])
    with pytest.raises(ValueError, match=r"shape \(N, 6\)"):
        chain.fk_batch(np.zeros((4, 5)))
    with pytest.raises(ValueError, match="NaN"):
        chain.fk_batch(np.full((2, 6), math.nan))
    with pytest.raises(ValueError, match="whole number >= 1"):
        chain.sample_q(0, RNG)
    model, _, _ = arm6
    with pytest.raises(UnknownNameError, match="tool_tip"):
        KinematicChain.from_model(model, "tool_tip")


def test_a_chain_through_a_free_joint_is_refused():
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><body name='b'><freejoint/><geom size='0.1'/><site name='s'/></body></worldbody></mujoco>")
    with pytest.raises(ValueError, match="free joint"):
        KinematicChain.from_model(model, "s")
