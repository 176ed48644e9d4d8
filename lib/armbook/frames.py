"""Poses and frames: positions, orientations and 4x4 homogeneous transforms.

Naming: ``T_a_b`` is the pose of frame b expressed in frame a, so that a point given in b,
``p_b``, is ``p_a = T_a_b @ [p_b, 1]``; transforms chain as ``T_a_c = T_a_b @ T_b_c``.
``R_a_b`` is the rotation part (3x3), ``p_a_b`` the translation (m). Quaternions are
(w, x, y, z), MuJoCo's order.

Every helper checks its input: a wrong shape, NaN/inf, a quaternion that is not unit length,
a matrix that is not a rotation (RᵀR = I, det R = +1, to 1e-6) or a transform whose bottom
row is not [0, 0, 0, 1] raises ValueError naming the argument and the problem.

The second half is about *where the arm stands*: :func:`root_body` finds the arm's root
body (the child of the world on the path to the tool site), :class:`MovableBase` places it
anywhere at run time, and :func:`change_frame` carries a point from one frame to another.
"""

from __future__ import annotations

import math
import numbers
from collections.abc import Mapping
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import finite_vector
from armbook.models import UnknownNameError, body_id, joint_id, model_path, names, site_id

#: How far RᵀR may be from I (and a quaternion's norm from 1) before the input is rejected.
ROTATION_TOLERANCE = 1e-6


def _array(name: str, value, shape: tuple[int, int]) -> np.ndarray:
    try:
        M = np.asarray(value, dtype=float)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a {shape[0]}x{shape[1]} matrix of numbers, got {value!r}") from None
    if M.shape != shape:
        raise ValueError(f"{name} must have shape {shape}, got {M.shape}")
    return M


def _matrix(name: str, value, shape: tuple[int, int]) -> np.ndarray:
    M = _array(name, value, shape)
    if not np.all(np.isfinite(M)):
        raise ValueError(f"{name} must be finite, got NaN or inf")
    return M


def _rotation_problem(rows: list[list[float]]) -> str | None:
    """What keeps the 3x3 ``rows`` from being a rotation, or None. Plain floats: a few µs, not 10."""
    (a, b, c), (d, e, f), (g, h, i) = (r[:3] for r in rows[:3])
    err = max(abs(a * a + b * b + c * c - 1.0), abs(d * d + e * e + f * f - 1.0), abs(g * g + h * h + i * i - 1.0),
              abs(a * d + b * e + c * f), abs(a * g + b * h + c * i), abs(d * g + e * h + f * i))
    if not err <= ROTATION_TOLERANCE:  # also catches NaN
        if not all(math.isfinite(x) for x in (a, b, c, d, e, f, g, h, i)):
            return "must be finite, got NaN or inf"
        return f"must be a rotation matrix (orthonormal, det = +1); R Rᵀ differs from I by {err:.3g}"
    if a * (e * i - f * h) - b * (d * i - f * g) + c * (d * h - e * g) < 0:
        return "must be a rotation matrix, but its determinant is -1 (a reflection)"
    return None


def check_rotation(R, name: str = "R") -> np.ndarray:
    """``R`` as a (3, 3) float array, or ValueError unless it is a rotation matrix.

    A rotation has orthonormal rows and columns (R Rᵀ = I, checked to :data:`ROTATION_TOLERANCE`)
    and det R = +1 (det -1 would be a mirror image, not a turn).
    """
    R = _array(name, R, (3, 3))
    problem = _rotation_problem(R.tolist())
    if problem:
        raise ValueError(f"{name} {problem}")
    return R


def check_transform(T, name: str = "T") -> np.ndarray:
    """``T`` as a (4, 4) float array, or ValueError unless it is a rigid transform [[R, p], [0, 1]]."""
    T = _array(name, T, (4, 4))
    rows = T.tolist()
    if not all(math.isfinite(x) for row in rows for x in row):
        raise ValueError(f"{name} must be finite, got NaN or inf")
    w, x, y, z = rows[3]
    if max(abs(w), abs(x), abs(y), abs(z - 1.0)) > 1e-9:
        raise ValueError(f"{name} must be a homogeneous transform with bottom row [0, 0, 0, 1], got {T[3]}")
    problem = _rotation_problem(rows)
    if problem:
        raise ValueError(f"{name}[:3, :3] {problem}")
    return T


def _build(R: np.ndarray, p: np.ndarray) -> np.ndarray:
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = p
    return T


# --- rotations ------------------------------------------------------------------------------


def _angle(theta, name: str = "theta") -> float:
    """``theta`` as a finite real number (rad), or a clear error naming it."""
    if isinstance(theta, np.ndarray) and theta.ndim == 0:
        theta = theta[()]
    if isinstance(theta, bool) or not isinstance(theta, numbers.Real):  # no str, None, complex
        raise TypeError(f"{name} must be a real number of radians, got {theta!r}")
    value = float(theta)
    if not math.isfinite(value):
        raise ValueError(f"{name} must be finite, got {value}")
    return value


def rot_x(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +X: R = [[1,0,0],[0,c,-s],[0,s,c]]."""
    theta = _angle(theta)
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +Y: R = [[c,0,s],[0,1,0],[-s,0,c]]."""
    theta = _angle(theta)
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +Z: R = [[c,-s,0],[s,c,0],[0,0,1]]."""
    theta = _angle(theta)
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def skew(w) -> np.ndarray:
    """The cross-product matrix [w]×, so that [w]× v = w × v (for any units of w)."""
    x, y, z = finite_vector("w", w, 3)
    return np.array([[0.0, -z, y], [z, 0.0, -x], [-y, x, 0.0]])


def rot_axis(axis, theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about the unit vector ``axis``: the exponential map of SO(3),
    R = exp([θ a]×) = I + sin(θ) K + (1 - cos(θ)) K² with K = [a]× (Rodrigues)."""
    a = finite_vector("axis", axis, 3)
    theta = _angle(theta)
    n = np.linalg.norm(a)
    if n < 1e-12:
        raise ValueError("axis must be a non-zero vector")
    K = skew(a / n)
    return np.eye(3) + np.sin(theta) * K + (1.0 - np.cos(theta)) * (K @ K)


def so3_log(R, *, checked: bool = True) -> np.ndarray:
    """The rotation vector φ = θ a (rad, θ in [0, π]) with R = exp([φ]×): the log map of SO(3).

    Through the unit quaternion (w, v) = (cos θ/2, sin θ/2 · a) of R, with w >= 0:
    θ = 2 atan2(|v|, w) and φ = θ v / |v|. atan2 of the two halves keeps full precision over
    the whole range: for tiny angles (where arccos of the trace loses half the digits) and at
    θ = π (where sin θ in R - Rᵀ vanishes). ``checked=False`` skips the rotation check, for a
    solver's inner loop whose matrices come from MuJoCo.
    """
    if checked:
        R = check_rotation(R)
    quat = np.empty(4)
    mujoco.mju_mat2Quat(quat, np.ascontiguousarray(R, dtype=float).ravel())
    if quat[0] < 0:
        quat = -quat
    s = math.sqrt(quat[1] ** 2 + quat[2] ** 2 + quat[3] ** 2)
    if s < 1e-15:
        return 2.0 * quat[1:]  # θ / sin(θ/2) -> 2
    return quat[1:] * (2.0 * math.atan2(s, quat[0]) / s)


def rotation_difference(R_to, R_from) -> np.ndarray:
    """The world-frame rotation vector (rad) that turns orientation ``R_from`` into ``R_to``.

    R_to = exp([φ]×) R_from, so φ = log(R_to R_fromᵀ). Divided by a time step it is the
    average angular velocity in the world frame, the quantity MuJoCo's ``jacr`` columns give.
    """
    return so3_log(check_rotation(R_to, "R_to") @ check_rotation(R_from, "R_from").T, checked=False)


def mat_to_axis_angle(R) -> tuple[np.ndarray, float]:
    """The unit axis and the angle θ in [0, π] rad with ``rot_axis(axis, θ) == R``.

    For θ = 0 every axis works; +Z is returned. ``axis * θ`` is the rotation vector, three
    numbers for an orientation (:func:`so3_log`).
    """
    phi = so3_log(R)
    angle = float(np.linalg.norm(phi))
    axis = phi / angle if angle > 1e-15 else np.array([0.0, 0.0, 1.0])
    return axis, angle


def wrap_angle(theta):
    """``theta`` (rad, a number or an array) moved by whole turns into [-π, π)."""
    wrapped = (np.asarray(theta, dtype=float) + math.pi) % (2.0 * math.pi) - math.pi
    return float(wrapped) if wrapped.ndim == 0 else wrapped


def angle_difference(q_a, q_b) -> np.ndarray:
    """q_a - q_b per joint, wrapped into [-π, π): how far apart two angle vectors are modulo 2π."""
    return wrap_angle(np.asarray(q_a, float) - np.asarray(q_b, float))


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
    x, y, z, yaw = finite_vector("(x, y, z, yaw)", [x, y, z, yaw], 4)
    return _build(rot_z(yaw), np.array([x, y, z]))


def change_frame(p_A, T_world_A, T_world_B) -> np.ndarray:
    """A point given in frame A, expressed in frame B: p_B = T_world_B⁻¹ · T_world_A · p_A (m).

    Read right to left: A's coordinates become world coordinates (T_world_A), and world
    coordinates become B's (T_world_B⁻¹ = T_B_world).
    """
    return transform_point(invert_transform(T_world_B), transform_point(T_world_A, p_A))


def format_vector(v, digits: int = 3) -> str:
    """``v`` as "(a, b, c)" with ``digits`` decimals and no "-0.000" (for printed tables)."""
    v = finite_vector("v", v)
    return "(" + ", ".join(f"{x + 0.0:.{digits}f}" for x in np.round(v, digits)) + ")"


def format_matrix(M, digits: int = 3, indent: str = "") -> str:
    """A matrix as rows of aligned numbers with ``digits`` decimals and no "-0.000"."""
    M = np.asarray(M, dtype=float)
    if M.ndim != 2:
        raise ValueError(f"M must be a 2-D matrix, got shape {M.shape}")
    w = digits + 4
    return "\n".join(indent + "[" + " ".join(f"{x + 0.0:{w}.{digits}f}" for x in np.round(row, digits)) + "]" for row in M)


# --- quaternions ----------------------------------------------------------------------------


def normalize_quat(quat) -> np.ndarray:
    """``quat`` (w, x, y, z) divided by its norm, e.g. for a quaternion printed with 4 decimals.

    Raises ValueError for a (near) zero quaternion, which has no direction to keep.
    """
    q = finite_vector("quat", quat, 4)
    n = float(np.linalg.norm(q))
    if n < 1e-9:
        raise ValueError("quat must be non-zero to be normalised")
    return q / n


def quat_to_mat(quat) -> np.ndarray:
    """3x3 rotation matrix of a unit quaternion (w, x, y, z)."""
    q = finite_vector("quat", quat, 4)
    n = np.linalg.norm(q)
    if abs(n - 1.0) > ROTATION_TOLERANCE:
        raise ValueError(f"quat must be a unit quaternion (w, x, y, z), its norm is {n:.6g} "
                         "(normalize_quat(quat) rescales it if that is what you mean)")
    R = np.zeros(9)
    mujoco.mju_quat2Mat(R, q / n)
    return R.reshape(3, 3)


def mat_to_quat(R) -> np.ndarray:
    """Unit quaternion (w, x, y, z) of a 3x3 rotation matrix, with w >= 0."""
    R = check_rotation(R)
    q = np.zeros(4)
    mujoco.mju_mat2Quat(q, R.ravel())
    return q if q[0] >= 0 else -q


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
    return Pose(data.site_xpos[i].copy(), data.site_xmat[i].reshape(3, 3).copy())


def body_pose(model: mujoco.MjModel, data: mujoco.MjData, name: str) -> Pose:
    """World pose of body ``name``'s frame as MuJoCo last computed it."""
    i = body_id(model, name)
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
    if isinstance(joint_names, str):
        raise TypeError("joint_names must be a list of names, not a single string")
    body_names = names(model, "body")
    frames = []
    for name in joint_names:
        j = joint_id(model, name)
        b = int(model.jnt_bodyid[j])
        frames.append(JointFrame(name, body_names[b], body_pose(model, data, body_names[b]),
                                 data.xanchor[j].copy(), data.xaxis[j].copy()))
    return frames


# --- where the arm stands -------------------------------------------------------------------


def root_body(model: mujoco.MjModel, site: str = "end_effector") -> int:
    """Id of the arm's root body: on the path from the world to ``site``, the body whose parent is the world."""
    b = int(model.site_bodyid[site_id(model, site)])
    if b == 0:
        raise ValueError(f"site {site!r} is fixed to the world itself; it belongs to no arm")
    while int(model.body_parentid[b]) != 0:
        b = int(model.body_parentid[b])
    return b


class MovableBase:
    """Put the arm's root body at any pose T_world_base at run time.

    In the MJCF file the root body (``base`` in arm6) is welded to the world at a fixed
    offset: ``model.body_pos``/``model.body_quat`` of that body, relative to its parent, the
    world. Writing those two fields and running ``mj_kinematics`` carries the whole arm
    along rigidly; nothing is recompiled, and the joint values q are untouched. The base
    frame is the root body's frame, so after :meth:`place` (and ``mj_kinematics``) MuJoCo's
    ``data.xpos``/``data.xmat`` of that body equal :attr:`T_world_base`.

    If the root body carries joints itself (the planar models' first link does), the base
    frame is the *mounting* frame: where that body sits with its own joints at zero. A root
    body on a free joint is rejected, since MuJoCo then takes its pose from ``qpos``.

    The model is changed in place: use a model of your own, and :meth:`reset` to put the
    base back where the file has it.
    """

    def __init__(self, model: mujoco.MjModel, site: str = "end_effector") -> None:
        self.model = model
        self.body = root_body(model, site)
        self.name = names(model, "body")[self.body]
        first, count = int(model.body_jntadr[self.body]), int(model.body_jntnum[self.body])
        if any(int(model.jnt_type[j]) == int(mujoco.mjtJoint.mjJNT_FREE) for j in range(first, first + count)):
            raise ValueError(f"the root body {self.name!r} has a free joint: its pose is in qpos, "
                             "so move it there instead of through body_pos/body_quat")
        self.T_home = self.T_world_base

    @property
    def T_world_base(self) -> np.ndarray:
        """The base pose the model holds now (4x4, m), read from body_pos/body_quat."""
        quat = normalize_quat(self.model.body_quat[self.body])
        return make_transform(quat_to_mat(quat), self.model.body_pos[self.body])

    def place(self, T_world_base, data: mujoco.MjData | None = None) -> None:
        """Move the base to ``T_world_base``; with ``data``, also recompute its kinematics."""
        T = check_transform(T_world_base, "T_world_base")
        self.model.body_pos[self.body] = T[:3, 3]
        self.model.body_quat[self.body] = mat_to_quat(T[:3, :3])
        if data is not None:
            mujoco.mj_kinematics(self.model, data)

    def reset(self, data: mujoco.MjData | None = None) -> None:
        """Put the base back at the pose the MJCF file gives it."""
        self.place(self.T_home, data)


def load_with_sites(name: str, sites: Mapping[str, tuple[str, object]]) -> tuple[mujoco.MjModel, mujoco.MjData]:
    """Load ``models/<name>.xml`` with extra marker sites, so that MuJoCo itself computes their poses.

    ``sites`` maps a new site name to (body name, position in that body's frame, m). The
    sites are added through ``mujoco.MjSpec`` at load time (the file is not changed), in the
    hidden site group 5 so that they are not drawn. Returns (model, data) after mj_forward.
    """
    spec = mujoco.MjSpec.from_file(str(model_path(name)))
    for site_name, (body_name, pos) in sites.items():
        body = spec.body(body_name) if isinstance(body_name, str) else None
        if body is None:
            raise UnknownNameError(f"the model has no body named {body_name!r}; its bodies are: "
                                   f"{', '.join(b.name for b in spec.bodies if b.name)}")
        if not isinstance(site_name, str) or not site_name or spec.site(site_name) is not None:
            raise ValueError(f"site name {site_name!r} must be a new, non-empty name")
        body.add_site(name=site_name, pos=finite_vector(f"position of site {site_name!r}", pos, 3), group=5)
    model = spec.compile()
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    return model, data
