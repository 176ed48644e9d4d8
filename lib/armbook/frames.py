"""Poses and frames: 4x4 homogeneous transforms, and the poses MuJoCo computes.

Naming: ``T_a_b`` is the pose of frame b expressed in frame a, so that a point given in b,
``p_b``, is ``p_a = T_a_b @ [p_b, 1]``; transforms chain as ``T_a_c = T_a_b @ T_b_c``.
``R_a_b`` is the rotation part (3x3, see :mod:`armbook.so3`), ``p_a_b`` the translation (m).

Every helper checks its input: a wrong shape, NaN/inf, a matrix that is not a rotation or a
transform whose bottom row is not [0, 0, 0, 1] raises ValueError naming the argument.
Where the arm itself stands (its base) is :mod:`armbook.base`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook.joints import names_list
from armbook._checks import finite_number, finite_vector, float_array
from armbook.errors import InputValueError
from armbook.models import body_id, check_data, joint_id, names, site_id
from armbook.so3 import (
    _rotation_problem,
    check_rotation,
    mat_to_quat,
    quat_to_mat,
    rot_z,
)


def check_transform(T, name: str = "T") -> np.ndarray:
    """``T`` as a (4, 4) float array, or ValueError unless it is a rigid transform [[R, p], [0, 1]]."""
    T = float_array(name, T, (4, 4))
    rows = T.tolist()
    if not all(math.isfinite(x) for row in rows for x in row):
        raise InputValueError(f"{name} must be finite, got NaN or inf")
    w, x, y, z = rows[3]
    if max(abs(w), abs(x), abs(y), abs(z - 1.0)) > 1e-9:
        raise InputValueError(f"{name} must be a homogeneous transform with bottom row [0, 0, 0, 1], got {T[3]}")
    problem = _rotation_problem(rows)
    if problem:
        raise InputValueError(f"{name}[:3, :3] {problem}")
    return T


def _build(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


# --- transforms -----------------------------------------------------------------------------


def make_transform(R, p) -> np.ndarray:
    """The 4x4 homogeneous transform [[R, p], [0, 1]] from a 3x3 rotation and a 3-vector (m)."""
    return _build(check_rotation(R), finite_vector("p", p, 3))


def invert_transform(T) -> np.ndarray:
    """T⁻¹ = [[Rᵀ, -Rᵀ p], [0, 1]]: the exact inverse of a rigid transform (no general matrix inverse)."""
    T = check_transform(T)
    R, p = T[:3, :3], T[:3, 3]
    return _build(R.T, -R.T @ p)


def transform_point(T, p) -> np.ndarray:
    """Apply a transform to a point: T @ [p, 1], dropping the homogeneous 1 (m)."""
    T = check_transform(T)
    return T[:3, :3] @ finite_vector("p", p, 3) + T[:3, 3]


def xyz_yaw_transform(x: float, y: float, z: float = 0.0, yaw: float = 0.0) -> np.ndarray:
    """T = [[Rz(yaw), (x, y, z)], [0, 1]]: a frame moved by (x, y, z) m and turned by ``yaw`` rad about +Z."""
    x, y, z = (finite_number(n, v, "m") for n, v in (("x", x), ("y", y), ("z", z)))
    yaw = finite_number("yaw", yaw, "rad")
    return _build(rot_z(yaw), np.array([x, y, z]))


def change_frame(p_A, T_world_A, T_world_B) -> np.ndarray:
    """A point given in frame A, expressed in frame B: p_B = T_world_B⁻¹ · T_world_A · p_A (m).

    Read right to left: A's coordinates become world coordinates (T_world_A), and world
    coordinates become B's (T_world_B⁻¹ = T_B_world).
    """
    p_A = finite_vector("p_A", p_A, 3)
    T_world_A, T_world_B = check_transform(T_world_A, "T_world_A"), check_transform(T_world_B, "T_world_B")
    return transform_point(invert_transform(T_world_B), transform_point(T_world_A, p_A))


def format_vector(v, digits: int = 3) -> str:
    """``v`` as "(a, b, c)" with ``digits`` decimals and no "-0.000" (for printed tables)."""
    v = finite_vector("v", v)
    return "(" + ", ".join(f"{x + 0.0:.{digits}f}" for x in np.round(v, digits)) + ")"


def format_matrix(M, digits: int = 3, indent: str = "") -> str:
    """A matrix as rows of aligned numbers with ``digits`` decimals and no "-0.000"."""
    M = float_array("M", M)
    if M.ndim != 2:
        raise InputValueError(f"M must be a 2-D matrix, got shape {M.shape}")
    w = digits + 4
    return "\n".join(indent + "[" + " ".join(f"{x + 0.0:{w}.{digits}f}" for x in np.round(row, digits)) + "]" for row in M)


# --- poses ----------------------------------------------------------------------------------


@dataclass(frozen=True)
class Pose:
    """A pose: position ``p`` (m), rotation matrix ``R`` and quaternion ``quat`` (w, x, y, z).

    Both arrays are checked (``R`` must be a rotation) and stored read-only.
    """

    p: np.ndarray
    R: np.ndarray

    def __post_init__(self) -> None:
        p = finite_vector("p", self.p, 3).copy()
        R = check_rotation(self.R).copy()
        p.setflags(write=False)
        R.setflags(write=False)
        object.__setattr__(self, "p", p)
        object.__setattr__(self, "R", R)

    @classmethod
    def from_T(cls, T) -> "Pose":
        """The pose of a 4x4 rigid transform."""
        T = check_transform(T)
        return cls(T[:3, 3], T[:3, :3])

    @classmethod
    def from_quat(cls, p, quat) -> "Pose":
        """The pose of a position (m) and a unit quaternion (w, x, y, z)."""
        return cls(p, quat_to_mat(quat))

    @property
    def quat(self) -> np.ndarray:
        return mat_to_quat(self.R)

    @property
    def T(self) -> np.ndarray:
        """The pose as a 4x4 homogeneous transform."""
        return make_transform(self.R, self.p)


def site_pose(model: mujoco.MjModel, data: mujoco.MjData, name: str) -> Pose:
    """World pose of site ``name`` as MuJoCo last computed it (call mj_kinematics/mj_forward first)."""
    i = site_id(model, name)
    check_data(model, data)
    return Pose(data.site_xpos[i].copy(), data.site_xmat[i].reshape(3, 3).copy())


def body_pose(model: mujoco.MjModel, data: mujoco.MjData, name: str) -> Pose:
    """World pose of body ``name``'s frame as MuJoCo last computed it."""
    i = body_id(model, name)
    check_data(model, data)
    return Pose(data.xpos[i].copy(), data.xmat[i].reshape(3, 3).copy())


@dataclass(frozen=True)
class JointFrame:
    """The frame that moves with a joint: the pose of the joint's body, and the joint axis.

    MuJoCo gives a joint no frame of its own; the joint turns (or slides) its *body*, so the
    body frame is the joint frame. ``anchor`` (m) and ``axis`` (unit) are world coordinates
    (``data.xanchor``, ``data.xaxis``).
    """

    joint: str
    body: str
    pose: Pose
    anchor: np.ndarray
    axis: np.ndarray


def joint_frames(model: mujoco.MjModel, data: mujoco.MjData, joint_names: list[str]) -> list[JointFrame]:
    """The world pose of each named joint's frame, as MuJoCo last computed it."""
    joint_names = names_list("joint_names", joint_names)
    check_data(model, data)
    body_names = names(model, "body")
    frames = []
    for name in joint_names:
        j = joint_id(model, name)
        b = int(model.jnt_bodyid[j])
        frames.append(JointFrame(name, body_names[b], body_pose(model, data, body_names[b]),
                                 data.xanchor[j].copy(), data.xaxis[j].copy()))
    return frames
