"""DH transforms, the DH table derived from the arm6 model, and the modified (Craig) form of it."""

import math

import numpy as np
import pytest

from armbook.dh import (
    DHRow,
    DHTable,
    ModifiedDHRow,
    ModifiedDHTable,
    dh_frames_world,
    dh_table_from_model,
    dh_transform,
    fk_dh,
    fk_dh_world,
    fk_modified_dh_world,
    modified_dh_table,
    modified_dh_transform,
)
from armbook.fk import KinematicChain, fk_mujoco
from armbook.planar import fk_2link
from armbook.frames import make_transform
from armbook.so3 import rot_x, rot_z
from armbook.joints import JointRangeError
from armbook.models import load

RNG = np.random.default_rng(3)


def _trans(p):
    return make_transform(np.eye(3), p)


@pytest.fixture(scope="module")
def arm6():
    model, data = load("arm6")
    return model, data, KinematicChain.from_model(model, "end_effector"), dh_table_from_model(model, "end_effector")


def _worst_gap(model, data, chain, table, n):
    worst = 0.0
    for q in chain.sample_q(n, RNG):
        worst = max(worst, np.abs(fk_dh_world(table, q) - fk_mujoco(model, data, chain, q)).max())
    return worst


# --- dh_transform -------------------------------------------------------------------------


def test_dh_transform_is_its_definition_and_rigid():
    for a, alpha, d, theta in RNG.uniform(-3, 3, size=(200, 4)):
        T = dh_transform(a, alpha, d, theta)
        expected = make_transform(rot_z(theta), np.zeros(3)) @ _trans([0, 0, d]) @ _trans([a, 0, 0]) @ make_transform(rot_x(alpha), np.zeros(3))
        np.testing.assert_allclose(T, expected, atol=1e-14)
        R = T[:3, :3]
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-14)
        assert abs(np.linalg.det(R) - 1.0) < 1e-14
        np.testing.assert_array_equal(T[3], [0, 0, 0, 1])


def test_dh_transform_parameters_mean_what_they_say():
    # a moves along the rotated x axis, d along z, alpha turns z about x
    T = dh_transform(0.5, math.pi / 2, 0.2, math.pi / 2)
    np.testing.assert_allclose(T[:3, 3], [0.0, 0.5, 0.2], atol=1e-15)
    np.testing.assert_allclose(T[:3, 2], [1.0, 0.0, 0.0], atol=1e-15)  # new z = old x after theta, turned by alpha


@pytest.mark.parametrize("bad", [float("nan"), float("inf")])
def test_dh_transform_rejects_non_finite(bad):
    with pytest.raises(ValueError, match="alpha"):
        dh_transform(0.1, bad, 0.0, 0.0)


def test_dh_transform_rejects_non_numbers():
    with pytest.raises(TypeError, match="theta"):
        dh_transform(0.1, 0.0, 0.0, "ninety")


# --- the table of arm6 ----------------------------------------------------------------------


def test_arm6_table_matches_the_hand_derivation(arm6):
    _, _, _, table = arm6
    # (a [m], alpha [deg], d [m], theta offset [deg]) derived by hand from the XML's axes and offsets
    expected = [(0, 90, 0.22, 0), (0.26, 0, 0, 90), (0.03, -90, 0, 0), (0, 90, -0.28, 0), (0, -90, 0, 0), (0, 0, -0.115, 0)]
    got = [(r.a, math.degrees(r.alpha), r.d, math.degrees(r.theta_offset)) for r in table.rows]
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert [r.joint for r in table.rows] == ["j1", "j2", "j3", "j4", "j5", "j6"]
    np.testing.assert_allclose(table.T_world_dh0[:3, 3], [0, 0, 0.1], atol=1e-15)  # the pedestal
    assert "theta offset" in str(table) and "-0.2800" in str(table)


def test_dh_fk_equals_mujoco_for_random_configurations(arm6):
    model, data, chain, table = arm6
    assert _worst_gap(model, data, chain, table, 500) < 1e-12


def test_dh_frames_sit_on_the_joint_axes(arm6):
    model, data, chain, table = arm6
    q = chain.sample_q(1, RNG)[0]
    frames = dh_frames_world(table, q)
    assert len(frames) == 7
    np.testing.assert_allclose(frames[-1], table.T_world_dh0 @ fk_dh(table, q), atol=1e-15)
    # frame i-1's z axis is joint i's axis (same direction, through its anchor), as MuJoCo has it
    fk_mujoco(model, data, chain, q)
    for i, joint in enumerate(chain.joints):
        z, o = frames[i][:3, 2], frames[i][:3, 3]
        k = model.joint(joint.name).id
        np.testing.assert_allclose(z, data.xaxis[k], atol=1e-12)
        gap = data.xanchor[k] - o
        assert np.linalg.norm(gap - (gap @ z) * z) < 1e-12


def test_table_is_read_from_the_model():
    model, data = load("arm6")
    before = dh_table_from_model(model)
    model.body("link3").pos[:] = [0.04, 0.0, 0.30]  # a longer, bent upper arm
    model.body("link1").pos[:] = [0.0, 0.0, 0.15]  # a taller pedestal
    after = dh_table_from_model(model)
    assert after.rows[1].a == pytest.approx(math.hypot(0.04, 0.30), abs=1e-12)
    assert after.rows[1].theta_offset != pytest.approx(before.rows[1].theta_offset)
    assert after.T_world_dh0[2, 3] == pytest.approx(0.15, abs=1e-15)
    chain = KinematicChain.from_model(model, "end_effector")
    assert _worst_gap(model, data, chain, after, 100) < 1e-12
    assert _worst_gap(model, data, chain, before, 5) > 1e-3  # the old table no longer fits


def test_skew_wrist_offset_is_handled():
    model, data = load("arm6")
    model.body("link4").pos[:] = [-0.28, 0.02, 0.05]  # elbow-to-wrist offset out of the arm's plane
    table = dh_table_from_model(model)
    chain = KinematicChain.from_model(model, "end_effector")
    assert _worst_gap(model, data, chain, table, 100) < 1e-12


@pytest.mark.parametrize("name,site", [("planar_3link", "tip"), ("planar_2link", "tip")])
def test_planar_arms_have_parallel_axes(name, site):
    model, data = load(name)
    table = dh_table_from_model(model, site)
    assert all(abs(r.alpha) < 1e-12 for r in table.rows)
    chain = KinematicChain.from_model(model, site)
    assert _worst_gap(model, data, chain, table, 100) < 1e-12


def test_planar_2link_table_reproduces_the_formula():
    model, _ = load("planar_2link")
    table = dh_table_from_model(model, "tip")
    for q in RNG.uniform(-3, 3, size=(50, 2)):
        p = fk_dh_world(table, q)[:3, 3]
        np.testing.assert_allclose(p[[0, 2]], fk_2link(q, 0.3, 0.25), atol=1e-12)


def test_bad_joint_vectors_raise(arm6):
    _, _, _, table = arm6
    with pytest.raises(ValueError, match="6 joint values"):
        fk_dh(table, np.zeros(5))
    with pytest.raises(ValueError, match="finite"):
        fk_dh(table, [0, 0, float("nan"), 0, 0, 0])
    with pytest.raises(JointRangeError, match="j2"):
        fk_dh_world(table, [0, 2.0, 0, 0, 0, 0])


def test_a_hand_made_table_checks_its_length():
    table = DHTable((DHRow(0.3, 0.0, 0.0), DHRow(0.25, 0.0, 0.0)), np.eye(4), np.eye(4))
    np.testing.assert_allclose(fk_dh(table, [0.0, 0.0])[:3, 3], [0.55, 0, 0], atol=1e-15)
    with pytest.raises(ValueError, match="2 joint values"):
        fk_dh(table, [0.0, 0.0, 0.0])
    with pytest.raises(ValueError, match="finite"):
        fk_dh(table, [0.0, float("inf")])


def test_unknown_site_raises():
    model, _ = load("arm6")
    with pytest.raises(KeyError, match="no site named 'flange'"):
        dh_table_from_model(model, "flange")


# --- the modified (Craig) convention ----------------------------------------------------------


def test_modified_dh_transform_is_its_definition():
    for a, alpha, d, theta in RNG.uniform(-3, 3, size=(200, 4)):
        expected = (make_transform(rot_x(alpha), np.zeros(3)) @ _trans([a, 0, 0]) @ make_transform(rot_z(theta), np.zeros(3))
                    @ _trans([0, 0, d]))
        np.testing.assert_allclose(modified_dh_transform(a, alpha, d, theta), expected, atol=1e-14)


def test_the_two_orders_differ():
    # same four numbers, other order: not the same transform (unless a, alpha or theta vanish)
    assert np.abs(modified_dh_transform(0.3, 0.5, 0.2, 0.7) - dh_transform(0.3, 0.5, 0.2, 0.7)).max() > 0.1


def test_modified_table_of_arm6_shifts_a_and_alpha_one_row_down(arm6):
    _, _, _, table = arm6
    mod = modified_dh_table(table)
    assert [r.joint for r in mod.rows] == [r.joint for r in table.rows]
    assert (mod.rows[0].a_prev, mod.rows[0].alpha_prev) == (0.0, 0.0)
    for i in range(1, 6):
        assert (mod.rows[i].a_prev, mod.rows[i].alpha_prev) == (table.rows[i - 1].a, table.rows[i - 1].alpha)
    assert [(r.d, r.theta_offset) for r in mod.rows] == [(r.d, r.theta_offset) for r in table.rows]
    expected = [(0, 0, 0.22, 0), (90, 0, 0, 90), (0, 0.26, 0, 0), (-90, 0.03, -0.28, 0), (90, 0, 0, 0), (-90, 0, -0.115, 0)]
    got = [(math.degrees(r.alpha_prev), r.a_prev, r.d, math.degrees(r.theta_offset)) for r in mod.rows]
    np.testing.assert_allclose(got, expected, atol=1e-12)
    assert "alpha_(i-1)" in str(mod) and "-0.1150" in str(mod)


def test_modified_dh_equals_standard_dh_and_mujoco(arm6):
    model, data, chain, table = arm6
    mod = modified_dh_table(table)
    for q in chain.sample_q(300, RNG):
        T_mujoco = fk_mujoco(model, data, chain, q)
        np.testing.assert_allclose(fk_modified_dh_world(mod, q), T_mujoco, atol=1e-12)
        np.testing.assert_allclose(fk_modified_dh_world(mod, q), fk_dh_world(table, q), atol=1e-12)


def test_modified_frame_i_sits_on_joint_i(arm6):
    # Craig's placement: z_i of modified frame i is joint i's own axis
    model, data, chain, table = arm6
    mod = modified_dh_table(table)
    q = chain.sample_q(1, RNG)[0]
    fk_mujoco(model, data, chain, q)
    T = mod.T_world_dh0
    for row, value, joint in zip(mod.rows, q, chain.joints):
        T = T @ row.transform(value)
        k = model.joint(joint.name).id
        np.testing.assert_allclose(T[:3, 2], data.xaxis[k], atol=1e-12)
        gap = data.xanchor[k] - T[:3, 3]
        assert np.linalg.norm(gap - (gap @ T[:3, 2]) * T[:3, 2]) < 1e-12


def test_a_last_row_with_a_and_alpha_moves_into_the_tool_transform():
    table = DHTable((DHRow(0.3, 0.0, 0.0), DHRow(0.25, 0.4, 0.1)), np.eye(4), np.eye(4))
    mod = modified_dh_table(table)
    np.testing.assert_allclose(mod.T_dhn_site, _trans([0.25, 0, 0]) @ make_transform(rot_x(0.4), np.zeros(3)), atol=1e-15)
    for q in RNG.uniform(-3, 3, size=(20, 2)):
        np.testing.assert_allclose(fk_modified_dh_world(mod, q), fk_dh(table, q), atol=1e-14)


def test_the_planar_arm_in_the_modified_convention():
    model, data = load("planar_3link")
    chain = KinematicChain.from_model(model, "tip")
    mod = modified_dh_table(dh_table_from_model(model, "tip"))
    for q in chain.sample_q(50, RNG):
        np.testing.assert_allclose(fk_modified_dh_world(mod, q), fk_mujoco(model, data, chain, q), atol=1e-12)


def test_standard_rows_read_as_modified_give_another_arm(arm6):
    _, _, chain, table = arm6
    misread = ModifiedDHTable(tuple(ModifiedDHRow(r.a, r.alpha, r.d, r.theta_offset) for r in table.rows),
                              table.T_world_dh0, table.T_dhn_site, table.joints)
    assert np.linalg.norm(fk_modified_dh_world(misread, np.zeros(6))[:3, 3] - chain.fk(np.zeros(6))[:3, 3]) > 0.1


def test_modified_dh_rejects_bad_input(arm6):
    _, _, _, table = arm6
    mod = modified_dh_table(table)
    with pytest.raises(ValueError, match="alpha_prev"):
        modified_dh_transform(0.1, float("nan"), 0.0, 0.0)
    with pytest.raises(TypeError, match="a_prev"):
        modified_dh_transform("0.1", 0.0, 0.0, 0.0)
    with pytest.raises(TypeError, match="table"):
        modified_dh_table(mod)
    with pytest.raises(TypeError, match="table"):
        fk_modified_dh_world(table, np.zeros(6))
    with pytest.raises(ValueError, match="6 joint values"):
        fk_modified_dh_world(mod, np.zeros(5))
    with pytest.raises(JointRangeError, match="j2"):
        fk_modified_dh_world(mod, [0, 2.0, 0, 0, 0, 0])
