"""The closed-form IK of :mod:`armbook.ik_analytic` for many poses at once.

The same two sub-problems (the wrist centre and the shoulder-elbow triangle, then the X-Y-X
wrist), written with whole-array operations over N poses and their 2 x 2 x 2 = 8 candidate
branches, so that a thousand poses cost about as much as a few single solves. It is a fast path:
:meth:`armbook.ik_analytic.SphericalWristIK.solve` is the readable version, the one the chapter
shows, and the tests check that both return the same solutions in the same order. The poses
where a branch degenerates (shoulder or wrist singularity, elbow boundary) are handed to that
readable solve, row by row, so their special handling exists once.

Every candidate is verified by the batched FK, as in the single solve. Angles in rad, lengths in m.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from armbook._checks import float_array, instance
from armbook.errors import InputValueError
from armbook.ik_analytic import _BRANCH_ORDER, ELBOW_COS_SLACK, SHOULDER_SINGULAR, WRIST_SINGULAR, SphericalWristIK
from armbook.so3 import ROTATION_TOLERANCE, wrap_angle

#: Branch labels of the 8 candidates, in the order the single solve generates them
#: (shoulder front/back, then elbow +θ2/-θ2, then wrist sign +/-).
_SHOULDERS, _WRISTS = ("front", "back"), ("no flip", "flip")


@dataclass(frozen=True)
class AnalyticBatch:
    """All closed-form solutions for N poses: up to 8 per pose, in the single solve's order.

    ``Q`` (N, 8, 6) rad; ``exists`` (N, 8): which of the 8 slots hold a solution (the rest are
    NaN); ``within_limits`` (N, 8); ``fk_error`` (N, 8): the largest entry of |FK(q) - T|;
    ``branch`` (N, 8) labels like "front, elbow up, no flip" ("" for an empty slot);
    ``degenerate`` (N,): the poses solved by the single solve because a branch degenerates.
    """

    Q: np.ndarray
    exists: np.ndarray
    within_limits: np.ndarray
    fk_error: np.ndarray
    branch: np.ndarray
    degenerate: np.ndarray

    @property
    def n_valid(self) -> np.ndarray:
        """Per pose, how many solutions keep every joint limit."""
        return self.within_limits.sum(axis=1)


def _poses(T) -> np.ndarray:
    T = float_array("T_world_tcp", T)
    if T.ndim != 3 or T.shape[1:] != (4, 4) or T.shape[0] == 0:
        raise InputValueError(f"T_world_tcp must have shape (N, 4, 4), got {T.shape}")
    if not np.all(np.isfinite(T)):
        raise InputValueError("T_world_tcp must be finite; it contains NaN or inf")
    bottom = np.abs(T[:, 3] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=1)
    R = T[:, :3, :3]
    orthonormal = np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)).max(axis=(1, 2)) <= ROTATION_TOLERANCE
    bad = np.flatnonzero((bottom > 1e-9) | ~orthonormal | (np.linalg.det(R) < 0))
    if bad.size:
        raise InputValueError(f"T_world_tcp[{bad[0]}] is not a rigid transform ({bad.size} of {T.shape[0]} are not)")
    return T


def solve_batch(ik: SphericalWristIK, T_world_tcp) -> AnalyticBatch:
    """Every closed-form solution for each of the N TCP poses ``T_world_tcp`` (N, 4, 4), verified by FK."""
    instance("ik", ik, SphericalWristIK, " (SphericalWristIK(model))")
    T = _poses(T_world_tcp)
    N = T.shape[0]
    R_world_flange = T[:, :3, :3] @ ik.R_flange_tcp.T
    p_world_wc = T[:, :3, 3] - R_world_flange @ ik.p_flange_tcp
    R_j1_world, p_j1_world = ik.T_j1_world[:3, :3], ik.T_j1_world[:3, 3]
    p_j1_wc = p_world_wc @ R_j1_world.T + p_j1_world
    R_j1_flange = R_j1_world @ R_world_flange
    x, y, z = p_j1_wc.T

    # the arm: J1 (front, back), then the triangle's elbow (+θ2, -θ2), shape (N, 2, 2)
    q1_front = np.arctan2(-y, -x)
    q1 = np.stack([q1_front, wrap_angle(q1_front + np.pi)], axis=1)[:, :, None]
    s_x, s_z, a, b = ik.p_j1_shoulder[0], ik.p_j1_shoulder[2], ik.a, ik.b
    u = np.cos(q1) * x[:, None, None] + np.sin(q1) * y[:, None, None] - s_x
    w = (z - s_z)[:, None, None]
    c = (u * u + w * w - a * a - b * b) / (2 * a * b)
    reachable = np.abs(c) <= 1 + ELBOW_COS_SLACK
    theta2_abs = np.arccos(np.clip(c, -1.0, 1.0))
    theta2 = theta2_abs * np.array([1.0, -1.0])  # (N, 2, 2)
    theta1 = np.arctan2(u, w) - np.arctan2(b * np.sin(theta2), a + b * np.cos(theta2))
    q2, q3 = theta1 - ik.psi, theta2 - ik.phi + ik.psi
    up = np.where(np.abs(u) > 1e-12, u * np.sin(theta2) > 0, theta2 < 0)
    q1 = np.broadcast_to(q1, q2.shape)

    # the wrist: Rx(q4) Ry(q5) Rx(q6) = M = (Rz(q1) Ry(q2 + q3))ᵀ R_j1_flange, shape (N, 2, 2, 2)
    c1, s1, c23, s23 = np.cos(q1), np.sin(q1), np.cos(q2 + q3), np.sin(q2 + q3)
    R_j1_link3 = np.stack([np.stack([c1 * c23, -s1, c1 * s23], -1), np.stack([s1 * c23, c1, s1 * s23], -1),
                           np.stack([-s23, np.zeros_like(s23), c23], -1)], -2)  # Rz(q1) Ry(q2 + q3)
    M = np.swapaxes(R_j1_link3, -1, -2) @ R_j1_flange[:, None, None]
    s5 = np.hypot(M[..., 0, 1], M[..., 0, 2])
    sign = np.array([1.0, -1.0])
    q5 = np.arctan2(sign * s5[..., None], M[..., 0, 0][..., None])
    q4 = np.arctan2(sign * M[..., 1, 0][..., None], -sign * M[..., 2, 0][..., None])
    # q6 from what is left, Rx(q6) = Ry(q5)ᵀ Rx(q4)ᵀ M: its (2,1) and (1,1) entries
    c4, s4, c5, s5_ = np.cos(q4), np.sin(q4), np.cos(q5), np.sin(q5)
    M_ = M[..., None, :, :]
    row1 = c4[..., None] * M_[..., 1, :] + s4[..., None] * M_[..., 2, :]  # (Rx(q4)ᵀ M) row 1
    row0, row2 = M_[..., 0, :], -s4[..., None] * M_[..., 1, :] + c4[..., None] * M_[..., 2, :]
    N21 = s5_ * row0[..., 1] + c5 * row2[..., 1]
    q6 = np.arctan2(N21, row1[..., 1])

    # the 8 candidates per pose, in the single solve's generation order, then sorted by branch
    shape = (N, 2, 2, 2)
    Q = np.stack([np.broadcast_to(v[..., None], shape) for v in (q1, q2, q3)] + [q4, q5, q6], axis=-1).reshape(N, 8, 6)
    exists = np.broadcast_to(reachable[..., None], shape).reshape(N, 8)
    key = (np.array([0, 4])[:, None, None] + np.where(up, 0, 2)[..., None] + np.where(q5 > 0, 1, 0)).reshape(N, 8)
    order = np.argsort(np.where(exists, key, 99), axis=1, kind="stable")
    Q, exists, key = (np.take_along_axis(v, order[..., None] if v.ndim == 3 else order, axis=1) for v in (Q, exists, key))
    Q = ik.space.into_range(Q.reshape(-1, 6) + ik.q_ref).reshape(N, 8, 6)

    p_fk, R_fk = ik.chain.fk_batch(Q.reshape(-1, 6), check_limits=False, with_rotation=True)
    fk_error = np.maximum(np.abs(p_fk.reshape(N, 8, 3) - T[:, None, :3, 3]).max(axis=2),
                          np.abs(R_fk.reshape(N, 8, 3, 3) - T[:, None, :3, :3]).max(axis=(2, 3)))
    within = ik.space.within(Q.reshape(-1, 6)).all(axis=1).reshape(N, 8) & exists
    labels = np.array([f"{sh}, elbow {el}, {wr}" for sh in _SHOULDERS for el in ("up", "down") for wr in _WRISTS])
    branch = np.where(exists, labels[_KEY_TO_LABEL[key]], "")
    Q = np.where(exists[..., None], Q, np.nan)
    fk_error = np.where(exists, fk_error, np.nan)

    # poses where a branch degenerates: the readable solve, row by row
    degenerate = (np.hypot(x, y) < SHOULDER_SINGULAR) | (s5 < WRIST_SINGULAR).any(axis=(1, 2)) | (
        reachable & ((theta2_abs < 1e-9) | (np.pi - theta2_abs < 1e-9))).any(axis=(1, 2))
    for k in np.flatnonzero(degenerate):
        solutions = ik.solve(T[k]).solutions
        Q[k], exists[k], within[k], fk_error[k], branch[k] = np.nan, False, False, np.nan, ""
        for j, s in enumerate(solutions):
            Q[k, j], exists[k, j], within[k, j], fk_error[k, j], branch[k, j] = (s.q, True, s.within_limits,
                                                                                  s.fk_error, s.branch)
    return AnalyticBatch(Q, exists, within, fk_error, branch, degenerate)


#: Sort key of a branch (front 0 / back 4, up 0 / down 2, no flip 0 / flip 1) -> its index in the labels
#: (the order shoulder, elbow, wrist of the labels); 99, an empty slot, -> 0.
_KEY_TO_LABEL = np.zeros(100, dtype=int)
for _i, (_sh, _el, _wr) in enumerate((sh, el, wr) for sh in _SHOULDERS for el in ("up", "down") for wr in _WRISTS):
    _KEY_TO_LABEL[_BRANCH_ORDER[_sh] + _BRANCH_ORDER[_el] + _BRANCH_ORDER[_wr]] = _i
