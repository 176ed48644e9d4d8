"""Paths in time: how a tool pose or a joint vector moves from A to B.

A motion is a geometric path with a timing along it. The timing here is the **minimum-jerk**
profile, the smoothest way to cover a path of length 1 in time D starting and ending at rest:

    s(τ) = 10 τ³ - 15 τ⁴ + 6 τ⁵,     τ = t / D ∈ [0, 1]

(s, ds/dt and d²s/dt² are 0 at both ends; the peak speed is 15/8 times the average).

Two geometric paths:

* **joint space**: q(s) = q_a + s (q_b - q_a), every joint turning at once (the tool's own
  path is then a curve, not a line);
* **task space**: a straight line for the position, p(s) = p_a + s (p_b - p_a), and the
  rotation turned about one fixed axis at a steady rate, which is the *slerp* on SO(3):

      R(s) = R_a exp(s log(R_aᵀ R_b))

  composed from :func:`armbook.so3.so3_log` and :func:`armbook.so3.so3_exp`.

Units: t and D in s, positions in m, angles in rad; s and τ are dimensionless.
"""

from __future__ import annotations

import numpy as np

from armbook._checks import finite_number, finite_vector, positive_number, whole_number
from armbook.errors import InputValueError
from armbook.frames import check_transform, make_transform
from armbook.so3 import check_rotation, so3_exp, so3_log

#: Peak speed of the minimum-jerk profile over its average speed: max ds/dτ = 15/8.
PEAK_SPEED_FACTOR = 15.0 / 8.0


def minimum_jerk(tau):
    """s(τ) = 10τ³ - 15τ⁴ + 6τ⁵ for τ in [0, 1]: a float for a number, an array for a vector;
    τ outside [0, 1] is refused."""
    v = _unit_interval("tau", tau, "t / D")
    s = v**3 * (10.0 - 15.0 * v + 6.0 * v**2)
    return float(s[0]) if np.ndim(tau) == 0 else s


def sample_times(duration: float, n: int) -> np.ndarray:
    """n + 1 times 0, D/n, ..., D (s) at which a path of duration D is sampled."""
    duration, n = positive_number("duration", duration, "s"), whole_number("n", n)
    return np.linspace(0.0, duration, n + 1)


def joint_line(q_a, q_b, s) -> np.ndarray:
    """q(s) = q_a + s (q_b - q_a): one row per value of s (rad / m)."""
    q_a = finite_vector("q_a", q_a)
    q_b = finite_vector("q_b", q_b, q_a.size, "q_a's joints")
    s = _unit_interval("s", s, "the fraction of the path")
    return q_a + np.outer(s, q_b - q_a)


def slerp(R_a, R_b, s: float) -> np.ndarray:
    """R(s) = R_a exp(s log(R_aᵀ R_b)): the rotation a fraction s of the way from R_a to R_b,
    turning about one fixed axis (3x3)."""
    R_a, R_b = check_rotation(R_a, "R_a"), check_rotation(R_b, "R_b")
    if np.ndim(s) != 0:
        raise InputValueError("slerp takes one fraction s (a number in [0, 1]); pose_line takes many")
    s = float(_unit_interval("s", s, "the fraction of the path")[0])
    return R_a @ so3_exp(s * so3_log(R_a.T @ R_b, checked=False))


def pose_line(T_a, T_b, s) -> np.ndarray:
    """The straight-line pose path: p(s) = p_a + s (p_b - p_a), R(s) = slerp(R_a, R_b, s).

    One 4x4 pose per value of s, shape (len(s), 4, 4) (m).
    """
    T_a, T_b = check_transform(T_a, "T_a"), check_transform(T_b, "T_b")
    s = _unit_interval("s", s, "the fraction of the path")
    phi = so3_log(T_a[:3, :3].T @ T_b[:3, :3], checked=False)  # the whole turn, rad
    return np.array([make_transform(T_a[:3, :3] @ so3_exp(v * phi), T_a[:3, 3] + v * (T_b[:3, 3] - T_a[:3, 3]))
                     for v in s])


def _unit_interval(name: str, value, meaning: str) -> np.ndarray:
    """``value`` (a number or a vector) as a 1-D float array, refused unless every entry lies in [0, 1]."""
    v = np.array([finite_number(name, value)]) if np.ndim(value) == 0 else finite_vector(name, value)
    if v.size and (v.min() < 0 or v.max() > 1):
        raise InputValueError(f"{name} must lie in [0, 1] ({meaning}), got values from {v.min():.3g} to {v.max():.3g}")
    return v
