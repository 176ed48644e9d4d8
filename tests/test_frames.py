"""Poses, frames and the movable base: the helpers against MuJoCo and against each other."""

import math

import mujoco
import numpy as np
import pytest

from armbook.base import MovableBase, load_with_sites, root_body
from armbook.frames import Pose, body_pose, change_frame, check_transform, format_matrix, format_vector, invert_transform, joint_frames, make_transform, site_pose, transform_point, xyz_yaw_transform
from armbook.so3 import angle_difference, mat_to_axis_angle, mat_to_quat, normalize_quat, quat_to_mat, rot_axis, rot_x, rot_y, rot_z, rotation_difference, skew, so3_log, wrap_angle
from armbook.models import UnknownNameError, load, site_id

RNG_SEED = 20240602


def random_rotation(rng) -> np.ndarray:
    return quat_to_mat(normalize_quat(rng.normal(size=4)))


def random_transform(rng, reach: float = 1.0) -> np.ndarray:
    return make_transform(random_rotation(rng), rng.uniform(-reach, reach, 3))


def random_q(model, rng) -> np.ndarray:
    lo, hi = model.jnt_range[:6].T
    return rng.uniform(lo, hi)


@pytest.fixture
def arm():
    model, data = load("arm6")  # a fresh model per test: MovableBase changes the model in place
    return model, data


# --- rotations ------------------------------------------------------------------------------


@pytest.mark.parametrize("rot", [rot_x, rot_y, rot_z, lambda t: rot_axis([0.3, -1.2, 0.7], t)])
def test_rotations_are_orthonormal_with_det_one(rot):
    for theta in np.random.default_rng(RNG_SEED).uniform(-10, 10, 50):
        R = rot(theta)
        assert np.allclose(R @ R.T, np.eye(3), atol=1e-14)
        assert np.linalg.det(R) == pytest.approx(1.0, abs=1e-14)


def test_rotations_turn_the_right_way():
    # a quarter turn about Z takes +X to +Y; about X takes +Y to +Z; about Y takes +Z to +X
    assert np.allclose(rot_z(np.pi / 2) @ [1, 0, 0], [0, 1, 0], atol=1e-15)
    assert np.allclose(rot_x(np.pi / 2) @ [0, 1, 0], [0, 0, 1], atol=1e-15)
    assert np.allclose(rot_y(np.pi / 2) @ [0, 0, 1], [1, 0, 0], atol=1e-15)


def test_rot_axis_matches_the_coordinate_rotations_and_mujoco():
    rng = np.random.default_rng(RNG_SEED)
    for theta in rng.uniform(-7, 7, 20):
        for axis, rot in (([1, 0, 0], rot_x), ([0, 1, 0], rot_y), ([0, 0, 1], rot_z)):
            assert np.allclose(rot_axis(axis, theta), rot(theta), atol=1e-15)
        axis = rng.normal(size=3)
        quat, R_mujoco = np.zeros(4), np.zeros(9)
        mujoco.mju_axisAngle2Quat(quat, axis / np.linalg.norm(axis), theta)
        mujoco.mju_quat2Mat(R_mujoco, quat)
        assert np.allclose(rot_axis(axis * 3.0, theta), R_mujoco.reshape(3, 3), atol=1e-14)  # axis need not be unit


def test_axis_angle_round_trip():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(200):
        axis = rng.normal(size=3)
        axis /= np.linalg.norm(axis)
        theta = rng.uniform(1e-6, np.pi)
        got_axis, got_theta = mat_to_axis_angle(rot_axis(axis, theta))
        assert got_theta == pytest.approx(theta, abs=1e-9)
        assert np.allclose(rot_axis(got_axis, got_theta), rot_axis(axis, theta), atol=1e-12)
    axis, theta = mat_to_axis_angle(np.eye(3))
    assert theta == 0.0 and np.allclose(axis, [0, 0, 1])


# --- transforms -----------------------------------------------------------------------------


def test_inverse_transform_is_the_inverse():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(200):
        T = random_transform(rng, reach=5.0)
        assert np.allclose(invert_transform(T) @ T, np.eye(4), atol=1e-14)
        assert np.allclose(T @ invert_transform(T), np.eye(4), atol=1e-14)
        assert np.allclose(invert_transform(T), np.linalg.inv(T), atol=1e-12)


def test_transform_point_is_the_homogeneous_product():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(100):
        T, p = random_transform(rng), rng.uniform(-2, 2, 3)
        assert np.allclose(transform_point(T, p), (T @ np.append(p, 1.0))[:3], atol=1e-15)
    T = make_transform(rot_z(np.pi / 2), [1.0, 0.0, 0.0])  # the Check-yourself example of the chapter
    assert np.allclose(transform_point(T, [0.5, 0, 0]), [1.0, 0.5, 0.0], atol=1e-15)


def test_xyz_yaw_transform():
    T = xyz_yaw_transform(0.3, -0.2, 0.1, 0.7)
    assert np.allclose(T[:3, :3], rot_z(0.7)) and np.allclose(T[:3, 3], [0.3, -0.2, 0.1])
    assert np.array_equal(T[3], [0, 0, 0, 1])


def test_change_frame_is_the_general_rule():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(100):
        T_world_A, T_world_B, p_A = random_transform(rng), random_transform(rng), rng.uniform(-1, 1, 3)
        p_B = change_frame(p_A, T_world_A, T_world_B)
        expected = (np.linalg.inv(T_world_B) @ T_world_A @ np.append(p_A, 1.0))[:3]
        assert np.allclose(p_B, expected, atol=1e-13)
        assert np.allclose(change_frame(p_B, T_world_B, T_world_A), p_A, atol=1e-13)  # and back
        # both frames describe the same world point
        assert np.allclose(transform_point(T_world_B, p_B), transform_point(T_world_A, p_A), atol=1e-13)


# --- quaternions ----------------------------------------------------------------------------


def test_quat_matrix_round_trips_including_half_turns():
    rng = np.random.default_rng(RNG_SEED)
    rotations = [random_rotation(rng) for _ in range(300)]
    for axis in rng.normal(size=(100, 3)):  # at and near 180 deg, where w = 0
        for theta in (np.pi, np.pi - 1e-9, np.pi - 1e-6):
            rotations.append(rot_axis(axis, theta))
    for R in rotations:
        q = mat_to_quat(R)
        assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-14) and q[0] >= 0
        assert np.allclose(quat_to_mat(q), R, atol=1e-14)
        q2 = mat_to_quat(quat_to_mat(q))
        assert min(np.abs(q2 - q).max(), np.abs(q2 + q).max()) < 1e-14  # q and -q are one rotation


def test_quaternion_convention_is_w_first():
    half = np.sqrt(0.5)
    assert np.allclose(quat_to_mat([half, 0, 0, half]), rot_z(np.pi / 2), atol=1e-15)
    assert np.allclose(mat_to_quat(rot_x(np.pi / 2)), [half, half, 0, 0], atol=1e-15)


def test_normalize_quat():
    q = normalize_quat([0.7071, 0, 0.7071, 0])
    assert np.linalg.norm(q) == pytest.approx(1.0, abs=1e-15)
    assert np.allclose(quat_to_mat(q), rot_y(np.pi / 2), atol=1e-4)


# --- poses from MuJoCo ----------------------------------------------------------------------


def test_site_and_body_poses_equal_mujoco_data(arm):
    model, data = arm
    rng = np.random.default_rng(RNG_SEED)
    ee = site_id(model, "end_effector")
    for _ in range(20):
        data.qpos[:6] = random_q(model, rng)
        mujoco.mj_kinematics(model, data)
        pose = site_pose(model, data, "end_effector")
        assert np.array_equal(pose.p, data.site_xpos[ee])
        assert np.array_equal(pose.R, data.site_xmat[ee].reshape(3, 3))
        assert np.allclose(pose.T[:3, :3], pose.R) and np.allclose(pose.T[:3, 3], pose.p)
        for name in ("link2", "link6"):
            b = model.body(name).id
            bp = body_pose(model, data, name)
            assert np.array_equal(bp.p, data.xpos[b]) and np.array_equal(bp.R, data.xmat[b].reshape(3, 3))
            assert min(np.abs(bp.quat - data.xquat[b]).max(), np.abs(bp.quat + data.xquat[b]).max()) < 1e-12


def test_tool_frame_is_link6_times_the_fixed_site_offset(arm):
    model, data = arm
    data.qpos[:6] = random_q(model, np.random.default_rng(RNG_SEED))
    mujoco.mj_kinematics(model, data)
    ee = site_id(model, "end_effector")
    T_link6_tool = make_transform(quat_to_mat(model.site_quat[ee]), model.site_pos[ee])
    T = body_pose(model, data, "link6").T @ T_link6_tool
    assert np.allclose(T, site_pose(model, data, "end_effector").T, atol=1e-14)


def test_pose_is_read_only_and_converts():
    pose = Pose.from_quat([0.1, 0.2, 0.3], normalize_quat([1, 2, 3, 4]))
    assert np.allclose(Pose.from_T(pose.T).R, pose.R) and np.allclose(Pose.from_T(pose.T).p, pose.p)
    with pytest.raises(ValueError):
        pose.p[0] = 1.0  # read-only array
    with pytest.raises(AttributeError):
        pose.p = np.zeros(3)  # frozen dataclass


def test_joint_frames_follow_mujoco(arm):
    model, data = arm
    data.qpos[:6] = random_q(model, np.random.default_rng(RNG_SEED))
    mujoco.mj_kinematics(model, data)
    frames = joint_frames(model, data, ["j1", "j4"])
    assert [f.body for f in frames] == ["link1", "link4"]
    j4 = model.joint("j4").id
    assert np.array_equal(frames[1].anchor, data.xanchor[j4]) and np.array_equal(frames[1].axis, data.xaxis[j4])
    # a hinge about the body's +X axis: the world axis is the first column of the body's rotation
    assert np.allclose(frames[1].axis, frames[1].pose.R[:, 0], atol=1e-14)


# --- the movable base -----------------------------------------------------------------------


def test_root_body_is_found_from_the_tool_site(arm):
    model, _ = arm
    assert model.body(root_body(model, "end_effector")).name == "base"
    planar, _ = load("planar_3link")
    assert planar.body(root_body(planar, "tip")).name == "base"


def test_moving_the_base_carries_the_tool(arm):
    """For random bases and q: T_world_tool = T_world_base @ T_base_tool(q, base at the origin)."""
    model, data = arm
    base = MovableBase(model)
    assert np.allclose(base.T_home, np.eye(4))
    rng = np.random.default_rng(RNG_SEED)
    b = base.body
    for _ in range(100):
        q = random_q(model, rng)
        data.qpos[:6] = q
        base.reset(data)
        T_base_tool = site_pose(model, data, "end_effector").T
        T_world_base = random_transform(rng)
        base.place(T_world_base, data)
        assert np.allclose(site_pose(model, data, "end_effector").T, T_world_base @ T_base_tool, atol=1e-14)
        assert np.allclose(base.T_world_base, T_world_base, atol=1e-15)
        assert np.allclose(data.xpos[b], T_world_base[:3, 3], atol=1e-15)
        assert np.allclose(data.xmat[b].reshape(3, 3), T_world_base[:3, :3], atol=1e-15)
        assert np.array_equal(data.qpos[:6], q)
    base.reset(data)
    assert np.array_equal(base.T_world_base, np.eye(4))


def test_ignoring_a_moved_base_is_wrong_by_the_base_offset(arm):
    model, data = arm
    base = MovableBase(model)
    base.place(xyz_yaw_transform(0.3, -0.2), data)  # a pure shift: the error is exactly the shift
    p_pick_base = np.array([-0.18, -0.30, 0.02])
    p_world = transform_point(base.T_world_base, p_pick_base)
    assert np.linalg.norm(p_world - p_pick_base) == pytest.approx(math.hypot(0.3, 0.2), abs=1e-12)


def test_movable_base_works_for_a_root_body_with_a_joint():
    model, data = load("planar_3link")
    base = MovableBase(model, "tip")
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(20):
        data.qpos[:3] = rng.uniform(-1, 1, 3)
        base.reset(data)
        T_base_tip = site_pose(model, data, "tip").T
        T_world_base = random_transform(rng)
        base.place(T_world_base, data)
        assert np.allclose(site_pose(model, data, "tip").T, T_world_base @ T_base_tip, atol=1e-14)


def test_movable_base_rejects_a_free_root_body():
    model = mujoco.MjModel.from_xml_string(
        "<mujoco><worldbody><body name='float'><freejoint/><geom size='0.1'/><site name='s'/></body></worldbody></mujoco>")
    with pytest.raises(ValueError, match="free joint"):
        MovableBase(model, "s")


def test_marker_sites_are_computed_by_mujoco():
    model, data = load_with_sites("arm6", {"pick": ("base", [-0.18, -0.30, 0.02]), "tip": ("link6", [-0.165, 0, 0])})
    base = MovableBase(model)
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(20):
        data.qpos[:6] = random_q(model, rng)
        T_world_base = random_transform(rng)
        base.place(T_world_base, data)
        assert np.allclose(data.site_xpos[site_id(model, "pick")], transform_point(T_world_base, [-0.18, -0.30, 0.02]),
                           atol=1e-15)
        T_world_tool = site_pose(model, data, "end_effector").T
        assert np.allclose(data.site_xpos[site_id(model, "tip")], transform_point(T_world_tool, [-0.05, 0, 0]), atol=1e-15)


# --- bad input ------------------------------------------------------------------------------

NOT_A_ROTATION = [np.diag([1.0, 1.0, -1.0]), 2 * np.eye(3), np.array([[1.0, 0.1, 0], [0, 1, 0], [0, 0, 1]])]


@pytest.mark.parametrize("call, message", [
    (lambda: make_transform(np.eye(2), np.zeros(3)), "shape"),
    (lambda: make_transform(np.eye(3), np.zeros(4)), "shape"),
    (lambda: make_transform(np.full((3, 3), np.nan), np.zeros(3)), "finite"),
    (lambda: make_transform(np.eye(3), [0, np.nan, 0]), "finite"),
    (lambda: invert_transform(np.eye(3)), "shape"),
    (lambda: invert_transform(np.diag([1.0, 1.0, 1.0, 2.0])), "bottom row"),
    (lambda: transform_point(np.eye(4), [1.0, 2.0]), "shape"),
    (lambda: transform_point(np.diag([2.0, 1, 1, 1]), [1.0, 2.0, 3.0]), "rotation"),
    (lambda: quat_to_mat([1.0, 0, 0]), "shape"),
    (lambda: quat_to_mat([0.7071, 0, 0.7071, 0]), "unit quaternion"),
    (lambda: quat_to_mat([np.nan, 0, 0, 1]), "finite"),
    (lambda: normalize_quat([0, 0, 0, 0]), "non-zero"),
    (lambda: rot_axis([0, 0, 0], 1.0), "non-zero"),
    (lambda: rot_axis([0, np.nan, 1], 1.0), "finite"),
    (lambda: rot_axis([0, 1], 1.0), "shape"),
    (lambda: xyz_yaw_transform(0, 0, 0, np.nan), "finite"),
    (lambda: change_frame([0, 0], np.eye(4), np.eye(4)), "shape"),
    (lambda: Pose(np.zeros(3), 2 * np.eye(3)), "rotation"),
    (lambda: Pose(np.zeros(2), np.eye(3)), "shape"),
    (lambda: check_transform("not a matrix"), "matrix"),
    (lambda: format_matrix([1.0, 2.0]), "2-D"),
])
def test_bad_input_raises_a_clear_error(call, message):
    with pytest.raises((ValueError, TypeError), match=message):
        call()


@pytest.mark.parametrize("R", NOT_A_ROTATION, ids=["reflection", "scaled", "sheared"])
def test_non_rotations_are_rejected(R):
    for call in (lambda: mat_to_quat(R), lambda: make_transform(R, np.zeros(3)), lambda: mat_to_axis_angle(R),
                 lambda: invert_transform(np.block([[R, np.zeros((3, 1))], [np.zeros((1, 3)), np.ones((1, 1))]]))):
        with pytest.raises(ValueError, match="rotation matrix"):
            call()


def test_unknown_names_raise(arm):
    model, data = arm
    with pytest.raises(UnknownNameError, match="end_effector"):  # the message lists the sites that exist
        site_pose(model, data, "gripper")
    with pytest.raises(UnknownNameError, match="link6"):
        body_pose(model, data, "link7")
    with pytest.raises(UnknownNameError):
        joint_frames(model, data, ["j7"])
    with pytest.raises(TypeError):
        joint_frames(model, data, "j1")
    with pytest.raises(UnknownNameError):
        root_body(model, "tool")
    with pytest.raises(UnknownNameError, match="link6"):
        load_with_sites("arm6", {"tip": ("link7", [0, 0, 0])})
    with pytest.raises(ValueError, match="new"):
        load_with_sites("arm6", {"end_effector": ("link6", [0, 0, 0])})
    with pytest.raises(ValueError, match="finite"):
        load_with_sites("arm6", {"tip": ("link6", [0, np.nan, 0])})


def test_movable_base_rejects_a_non_rigid_pose(arm):
    model, data = arm
    base = MovableBase(model)
    with pytest.raises(ValueError, match="T_world_base"):
        base.place(np.diag([2.0, 2.0, 2.0, 1.0]), data)
    assert np.array_equal(base.T_world_base, np.eye(4))  # nothing was written


def test_format_helpers():
    assert format_vector([-1e-9, 0.5, -2]) == "(0.000, 0.500, -2.000)"
    assert "-0.000" not in format_matrix(-1e-9 * np.ones((2, 2)))


# --- the demo -------------------------------------------------------------------------------


def test_so3_log_inverts_the_exponential_to_1e_14_over_the_whole_range():
    """One log map for the book: full precision for tiny angles, just below π and at π."""
    rng = np.random.default_rng(3)
    thetas = [0.0, 1e-12, 1e-9, 1e-7, 1e-4, 0.5, 2.0, math.pi - 1e-3, math.pi - 1e-4, math.pi - 1e-5,
              math.pi - 1e-7, math.pi]
    worst = 0.0
    for theta in thetas:
        for _ in range(20):
            axis = rng.normal(size=3)
            axis /= np.linalg.norm(axis)
            phi = so3_log(rot_axis(axis, theta))
            if theta == math.pi and phi @ axis < 0:  # ±axis are the same half turn
                phi = -phi
            worst = max(worst, float(np.abs(phi - theta * axis).max()))
    assert worst < 1e-14
    assert abs(np.linalg.norm(so3_log(rot_axis([0, 0, 1], 1e-7))) / 1e-7 - 1) < 1e-12


def test_so3_log_refuses_what_is_not_a_rotation():
    with pytest.raises(ValueError, match="shape"):
        so3_log(np.eye(2))
    with pytest.raises(ValueError, match="rotation"):
        so3_log(2 * np.eye(3))  # once returned zeros
    with pytest.raises(ValueError, match="R_to"):
        rotation_difference(np.full((3, 3), np.nan), np.eye(3))
    assert np.allclose(rotation_difference(rot_axis([1, 0, 0], 0.3), np.eye(3)), [0.3, 0, 0])


def test_skew_is_the_cross_product_and_wrap_angle_lands_in_minus_pi_to_pi():
    rng = np.random.default_rng(4)
    w, v = rng.normal(size=3), rng.normal(size=3)
    assert np.allclose(skew(w) @ v, np.cross(w, v), atol=1e-15)
    assert wrap_angle(math.pi) == -math.pi and wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    q = rng.uniform(-20, 20, size=1000)
    wrapped = wrap_angle(q)
    assert np.all((wrapped >= -math.pi) & (wrapped < math.pi))
    assert np.allclose(np.cos(wrapped), np.cos(q)) and np.allclose(np.sin(wrapped), np.sin(q))
    assert np.allclose(angle_difference([0.1, 3.0], [6.2, -3.0]), [0.1 - 6.2 + 2 * math.pi, 6.0 - 2 * math.pi])


@pytest.mark.parametrize("bad", [float("nan"), float("inf"), 1 + 2j, np.complex128(0.5), "0.3", None])
def test_rotations_refuse_angles_that_are_not_finite_real_numbers(bad):
    for make in (rot_x, rot_y, rot_z, lambda t: rot_axis([0, 0, 1], t)):
        with pytest.raises((ValueError, TypeError), match="theta"):
            make(bad)
