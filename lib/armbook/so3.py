"""Rotations, SO(3): the rotation matrices, their exponential and log maps, and angle wrapping.

Every other module turns, compares and wraps angles with these functions, and only these:

    R = exp([φ]×) = I + sin θ K + (1 - cos θ) K²    (Rodrigues; φ = θ a, K = [a]×)   rot_axis
    φ = log(R)                                      (θ in [0, π])                     so3_log
    φ = log(R_to R_fromᵀ)                           (the turn between two frames)     rotation_difference
    θ wrapped into [-π, π)                                                            wrap_angle

A rotation matrix must be orthonormal with det R = +1 (checked to :data:`ROTATION_TOLERANCE`);
quaternions are (w, x, y, z), MuJoCo's order, and MuJoCo's own ``mju_*`` routines do the
conversions. Angles in rad.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from armbook._checks import finite_number, finite_vector, float_array
from armbook.errors import InputValueError

#: How far RᵀR may be from I (and a quaternion's norm from 1) before the input is rejected.
ROTATION_TOLERANCE = 1e-6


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
    R = float_array(name, R, (3, 3))
    problem = _rotation_problem(R.tolist())
    if problem:
        raise InputValueError(f"{name} {problem}")
    return R


def rot_x(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +X: R = [[1,0,0],[0,c,-s],[0,s,c]]."""
    theta = finite_number("theta", theta, "rad")
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])


def rot_y(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +Y: R = [[c,0,s],[0,1,0],[-s,0,c]]."""
    theta = finite_number("theta", theta, "rad")
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])


def rot_z(theta: float) -> np.ndarray:
    """Rotation by ``theta`` rad about +Z: R = [[c,-s,0],[s,c,0],[0,0,1]]."""
    theta = finite_number("theta", theta, "rad")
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
    theta = finite_number("theta", theta, "rad")
    n = np.linalg.norm(a)
    if n < 1e-12:
        raise InputValueError("axis must be a non-zero vector")
    K = skew(a / n)
    return np.eye(3) + np.sin(theta) * K + (1.0 - np.cos(theta)) * (K @ K)


def so3_exp(phi) -> np.ndarray:
    """The rotation exp([φ]×) of a rotation vector φ = θ a (rad): :func:`rot_axis` (a, θ), I for φ = 0."""
    phi = finite_vector("phi", phi, 3)
    theta = float(np.linalg.norm(phi))
    return np.eye(3) if theta == 0.0 else rot_axis(phi / theta, theta)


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
    theta = float_array("theta", theta)
    if not np.all(np.isfinite(theta)):
        raise InputValueError(f"theta must be finite, got {theta}")
    wrapped = (theta + math.pi) % (2.0 * math.pi) - math.pi
    return float(wrapped) if wrapped.ndim == 0 else wrapped


def angle_difference(q_a, q_b) -> np.ndarray:
    """q_a - q_b per joint, wrapped into [-π, π): how far apart two angle vectors are modulo 2π."""
    q_a, q_b = float_array("q_a", q_a), float_array("q_b", q_b)
    for name, q in (("q_a", q_a), ("q_b", q_b)):
        if not np.all(np.isfinite(q)):
            raise InputValueError(f"{name} must be finite, got {q}")
    if q_a.shape != q_b.shape:
        raise InputValueError(f"q_a and q_b must have the same shape, got {q_a.shape} and {q_b.shape}")
    return wrap_angle(q_a - q_b)

# --- quaternions ----------------------------------------------------------------------------


def normalize_quat(quat) -> np.ndarray:
    """``quat`` (w, x, y, z) divided by its norm, e.g. for a quaternion printed with 4 decimals.

    Raises ValueError for a (near) zero quaternion, which has no direction to keep.
    """
    q = finite_vector("quat", quat, 4)
    n = float(np.linalg.norm(q))
    if n < 1e-9:
        raise InputValueError("quat must be non-zero to be normalised")
    return q / n


def quat_to_mat(quat) -> np.ndarray:
    """3x3 rotation matrix of a unit quaternion (w, x, y, z)."""
    q = finite_vector("quat", quat, 4)
    n = np.linalg.norm(q)
    if abs(n - 1.0) > ROTATION_TOLERANCE:
        raise InputValueError(f"quat must be a unit quaternion (w, x, y, z), its norm is {n:.6g} "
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
