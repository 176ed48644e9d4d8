"""Planar arms in closed form: the 2-link arm's forward and inverse kinematics, by hand.

The book's planar arms move in the world XZ plane (Z up) with every hinge about +Y, as the
MuJoCo models do. A joint angle is measured from +Z towards +X, so for a 2-link arm

    x = L1 sin(q1) + L2 sin(q1 + q2)                                    (forward)
    z = L1 cos(q1) + L2 cos(q1 + q2)

    cos(q2) = (r² - L1² - L2²) / (2 L1 L2),      r = |p|                (inverse)
    q1 = atan2(x, z) - atan2(L2 sin(q2), L1 + L2 cos(q2))

with two inverse answers, q2 > 0 and q2 < 0 (the two elbow configurations), which meet at the
workspace boundaries, and none when the target lies outside the annulus
(:func:`armbook.workspace.reach_report`). Angles in rad, lengths and positions in m.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from armbook.errors import InputValueError
from armbook.language import N_
from armbook._checks import finite_vector, float_array, positive_length
from armbook.so3 import wrap_angle
from armbook.workspace import reach_report


def planar_chain_points(q, lengths) -> np.ndarray:
    """Positions (x, z) of the base, every joint and the tip of a planar chain, shape (n+1, 2).

    Point k+1 = point k + L_k (sin θ_k, cos θ_k), with θ_k = q_1 + ... + q_k (rad, m).
    """
    lengths = finite_vector("lengths", np.atleast_1d(float_array("lengths", lengths)))
    if np.any(lengths <= 0):
        raise InputValueError(f"lengths must be link lengths > 0 m, got {lengths}")
    q = finite_vector("q", q, len(lengths), f"the {len(lengths)} link lengths")
    theta = np.cumsum(q)
    steps = lengths[:, None] * np.column_stack([np.sin(theta), np.cos(theta)])
    return np.vstack([np.zeros(2), np.cumsum(steps, axis=0)])


def fk_2link(q, L1: float, L2: float) -> np.ndarray:
    """Tip position (x, z) in m of a planar 2-link arm at joint angles ``q`` = (q1, q2) in rad."""
    return planar_chain_points(q, [positive_length("L1", L1), positive_length("L2", L2)])[-1]


@dataclass
class TwoLinkIK:
    """All closed-form solutions for one target: ``solutions`` maps a name to q (rad)."""

    target: np.ndarray
    reachable: bool
    reason: str
    solutions: dict[str, np.ndarray] = field(default_factory=dict)


def ik_2link(p_target, L1: float, L2: float) -> TwoLinkIK:
    """Both elbow solutions that put the 2-link tip at ``p_target`` = (x, z) in m.

    An unreachable target is not an error: the result has ``reachable=False``, no
    solutions, and a ``reason`` that gives the distance and the annulus it missed.
    """
    p = finite_vector("p_target", p_target, 2)
    L1, L2 = positive_length("L1", L1), positive_length("L2", L2)
    report = reach_report(p, L1, L2)
    if not report.reachable:
        return TwoLinkIK(p, False, report.reason)
    x, z = p
    r2 = x * x + z * z
    cos_q2 = float(np.clip((r2 - L1 * L1 - L2 * L2) / (2 * L1 * L2), -1.0, 1.0))
    solutions = {}
    for name, sign in ((N_("elbow A (q2 >= 0)"), 1.0), (N_("elbow B (q2 <= 0)"), -1.0)):
        q2 = sign * math.acos(cos_q2)
        q1 = math.atan2(x, z) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
        q1 = wrap_angle(q1)
        solutions[name] = np.array([q1, q2])
    return TwoLinkIK(p, True, report.reason, solutions)
