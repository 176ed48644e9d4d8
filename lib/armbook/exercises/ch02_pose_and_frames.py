"""Exercises 2.1 and 2.2 (chapter 2, pose and frames): chaining transforms, and a quaternion's order.

Both checkers recompute the answer with :mod:`armbook.frames` and :mod:`armbook.so3` and, for
a wrong answer, try the usual slips one by one and in pairs (the wrong order of a product, the
inverse where the transform was meant, a forgotten rotation or offset, a quaternion read in the
other order) to say which one the answer matches.
"""

from __future__ import annotations

import itertools

import numpy as np

from armbook._checks import finite_vector, float_array
from armbook.errors import InputValueError
from armbook.exercises import Feedback, mark
from armbook.frames import invert_transform, make_transform, transform_point, xyz_yaw_transform
from armbook.language import N_, tr
from armbook.so3 import quat_to_mat, rot_x, rot_y

#: Exercise 2.1: the base stands at (0.6, -0.4, 0.1) m turned 30° about Z; the tool, in the base frame,
#: is at (0.25, 0.15, 0.35) m pointing down (its approach axis -x along -Z) and turned 20° about it.
EXERCISE_2_1 = {
    "T_world_base": xyz_yaw_transform(0.6, -0.4, 0.1, np.radians(30.0)),
    "T_base_tool": make_transform(rot_y(-np.pi / 2) @ rot_x(np.radians(20.0)), [0.25, 0.15, 0.35]),
}

#: Exercise 2.2: a base pose as a ROS message reports it, quaternion in (x, y, z, w) order, and a
#: point given in the base frame (m).
EXERCISE_2_2 = {
    "p_world_base": (1.2, 0.5, 0.0),
    "quat_xyzw": (0.0, 0.0, 0.5, 0.8660254),
    "p_base": (0.4, -0.1, 0.3),
}

_COMPOSE_SLIPS = {
    "reversed": N_("the product is in the wrong order: T_base_tool @ T_world_base. Transforms chain when the "
                   "inner subscripts match, T_world_tool = T_world_base @ T_base_tool (base next to base)"),
    "inverted_base": N_("it uses the inverse of the base pose, T_base_world = inv(T_world_base): that takes world "
                        "coordinates into the base frame, the opposite direction"),
    "base_ignored": N_("it is T_base_tool itself, the tool in base coordinates: the base is not at the world origin, "
                       "so the base pose has to be applied"),
    "offset_not_turned": N_("the rotation is right but the tool's position was added without turning it: the "
                            "position is p_world_base + R_world_base @ p_base_tool, not p_world_base + p_base_tool"),
    "elementwise": N_("it is T_world_base * T_base_tool, the entry-by-entry product; a transform product is @"),
    "transposed": N_("it is the transpose of the answer: the position belongs in the last column, not the bottom row"),
}

_POINT_SLIPS = {
    "xyzw_as_wxyz": N_("the quaternion went into quat_to_mat in (x, y, z, w) order: ROS (and scipy's "
                       "Rotation.as_quat) put w last, MuJoCo and armbook put it first. Reorder it: "
                       "(w, x, y, z) = (q[3], q[0], q[1], q[2])"),
    "conjugate": N_("the rotation is turned the wrong way (the conjugate quaternion, or R.T instead of R)"),
    "inverse": N_("it applies the inverse transform, R.T @ (p - t): that takes a world point into the base frame, "
                  "the opposite direction"),
    "no_rotation": N_("the base's rotation is missing: p_world = t + R p_base, not t + p_base"),
    "no_translation": N_("the base's position is missing: p_world = t + R p_base, not R p_base"),
}


def _slip_line(k: int, reason: str) -> str:
    """The k-th (from 0) slip an answer matches, as a feedback line: the first one, then the alternatives."""
    if k == 0:
        return "    " + tr("it matches a usual slip: {reason}.", reason=reason)
    return "    " + tr("or: {reason}.", reason=reason)


def _both(first: str, second: str | None = None) -> str:
    """One slip's reason, or two slips' reasons joined."""
    return first if second is None else tr("{first}; and {second}", first=first, second=second)


def _transform_slip(slip: str, T_wb: np.ndarray, T_bt: np.ndarray) -> np.ndarray:
    if slip == "reversed":
        return T_bt @ T_wb
    if slip == "inverted_base":
        return invert_transform(T_wb) @ T_bt
    if slip == "base_ignored":
        return T_bt.copy()
    if slip == "elementwise":
        return T_wb * T_bt
    if slip == "transposed":
        return (T_wb @ T_bt).T
    T = T_wb @ T_bt
    T[:3, 3] = T_wb[:3, 3] + T_bt[:3, 3]  # offset_not_turned
    return T


def check_exercise_2_1(T_world_tool, tol: float = 1e-6) -> Feedback:
    """Check a 4x4 ``T_world_tool`` for :data:`EXERCISE_2_1` (right within ``tol`` in every entry)."""
    T = float_array("T_world_tool", T_world_tool, (4, 4))
    if not np.all(np.isfinite(T)):
        raise InputValueError("T_world_tool must be finite, got NaN or inf")
    T_wb, T_bt = EXERCISE_2_1["T_world_base"], EXERCISE_2_1["T_base_tool"]
    truth = T_wb @ T_bt
    fmt = lambda v: "(" + ", ".join(f"{round(float(x), 4) + 0.0:.4f}" for x in v) + ")"  # noqa: E731
    if np.abs(T - truth).max() <= tol:
        return Feedback([mark(True, tr("T_world_tool = T_world_base @ T_base_tool; the tool is at {position} m "
                                       "in the world, its approach axis -x along {approach}.",
                                       position=fmt(truth[:3, 3]), approach=fmt(-truth[:3, 0])))], True)
    lines = [mark(False, tr("your T_world_tool differs from T_world_base @ T_base_tool by up to {error:.3g}.",
                            error=np.abs(T - truth).max()))]
    matched = [_COMPOSE_SLIPS[s] for s in _COMPOSE_SLIPS if np.abs(T - _transform_slip(s, T_wb, T_bt)).max() <= tol]
    if matched:
        lines += [_slip_line(k, tr(m)) for k, m in enumerate(matched)]
    else:
        rotation_ok = np.abs(T[:3, :3] - truth[:3, :3]).max() <= tol
        position_ok = np.abs(T[:3, 3] - truth[:3, 3]).max() <= tol
        rotation = tr("rotation part right") if rotation_ok else tr("rotation part wrong")
        position = (tr("position {position} m right", position=fmt(T[:3, 3])) if position_ok else
                    tr("position {position} m wrong (it is {truth} m)", position=fmt(T[:3, 3]), truth=fmt(truth[:3, 3])))
        bottom_row = tr(", bottom row not [0, 0, 0, 1]") if np.abs(T[3] - [0, 0, 0, 1]).max() > tol else ""
        lines.append("    " + tr("{rotation}, {position}{bottom_row}.", rotation=rotation, position=position,
                                 bottom_row=bottom_row))
    return Feedback(lines, False)


def _point_with_slips(slips: tuple[str, ...]) -> np.ndarray:
    """The world point of :data:`EXERCISE_2_2` as computed with the given slips (m)."""
    x, y, z, w = EXERCISE_2_2["quat_xyzw"]
    quat = np.array([x, y, z, w]) if "xyzw_as_wxyz" in slips else np.array([w, x, y, z])
    R = quat_to_mat(quat / np.linalg.norm(quat))
    if "conjugate" in slips:
        R = R.T
    if "no_rotation" in slips:
        R = np.eye(3)
    t = np.zeros(3) if "no_translation" in slips else np.array(EXERCISE_2_2["p_world_base"])
    p = np.array(EXERCISE_2_2["p_base"])
    return R.T @ (p - t) if "inverse" in slips else t + R @ p


def check_exercise_2_2(p_world, tol: float = 5e-4) -> Feedback:
    """Check the world position ``p_world`` (m) of the base-frame point of :data:`EXERCISE_2_2`.

    Right within ``tol`` m in each coordinate. A wrong answer is compared with the usual slips,
    alone and in pairs, most of all the quaternion read in the wrong order.
    """
    given = finite_vector("p_world", p_world, 3, "a point (x, y, z) in m")
    x, y, z, w = EXERCISE_2_2["quat_xyzw"]
    T_world_base = make_transform(quat_to_mat(np.array([w, x, y, z]) / np.linalg.norm([w, x, y, z])),
                                  EXERCISE_2_2["p_world_base"])
    truth = transform_point(T_world_base, EXERCISE_2_2["p_base"])
    fmt = lambda v: "(" + ", ".join(f"{round(float(c), 4) + 0.0:.4f}" for c in v) + ")"  # noqa: E731
    if np.all(np.abs(given - truth) <= tol):
        return Feedback([mark(True, tr("you said p_world = {given} m: T_world_base p_base with the quaternion "
                                       "reordered to (w, x, y, z).", given=fmt(given)))], True)
    lines = [mark(False, tr("you said p_world = {given} m; the point is at {truth} m.", given=fmt(given), truth=fmt(truth)))]
    for count in (1, 2):
        found = [slips for slips in itertools.combinations(_POINT_SLIPS, count)
                 if np.all(np.abs(given - _point_with_slips(slips)) <= tol)]
        if found:
            reasons = [_both(*(tr(_POINT_SLIPS[s]) for s in slips)) for slips in found]
            lines += [_slip_line(k, r) for k, r in enumerate(reasons)]
            return Feedback(lines, False)
    if np.all(np.abs(given / 1000.0 - truth) <= tol):
        lines.append("    " + tr("it is the right point in millimetres; the exercise asks for metres."))
    else:
        lines.append("    " + tr("it matches none of the usual slips: build T_world_base from the position and the "
                                 "reordered quaternion, then apply it to p_base."))
    return Feedback(lines, False)
    if np.all(np.abs(given / 1000.0 - truth) <= tol):
        lines.append("    it is the right point in millimetres; the exercise asks for metres.")
    else:
        lines.append("    it matches none of the usual slips: build T_world_base from the position and the "
                     "reordered quaternion, then apply it to p_base.")
    return Feedback(lines, False)
