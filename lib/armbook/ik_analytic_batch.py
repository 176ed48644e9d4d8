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
from armbook.fk_batch import _fk_broadcast
from armbook.joint_space import LIMIT_SLACK
from armbook.so3 import ROTATION_TOLERANCE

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
    r = T[:, :3, :3].reshape(-1, 9).T  # r[3 i + k] = R[:, i, k]: R Rᵀ - I and det R entry by entry
    err = np.zeros(T.shape[0])
    for i in range(3):
        for j in range(i, 3):
            g = r[3 * i] * r[3 * j] + r[3 * i + 1] * r[3 * j + 1] + r[3 * i + 2] * r[3 * j + 2] - (i == j)
            np.maximum(err, np.abs(g), out=err)
    det = r[0] * (r[4] * r[8] - r[5] * r[7]) - r[1] * (r[3] * r[8] - r[5] * r[6]) + r[2] * (r[3] * r[7] - r[4] * r[6])
    bad = np.flatnonzero((bottom > 1e-9) | (err > ROTATION_TOLERANCE) | (det < 0))
    if bad.size:
        raise InputValueError(f"T_world_tcp[{bad[0]}] is not a rigid transform ({bad.size} of {T.shape[0]} are not)")
    return T


@np.errstate(divide="ignore", invalid="ignore")  # the ratios of a degenerate pose; it is solved again below
def solve_batch(ik: SphericalWristIK, T_world_tcp) -> AnalyticBatch:
    """Every closed-form solution for each of the N TCP poses ``T_world_tcp`` (N, 4, 4), verified by FK.

    Arrays are laid out (N, shoulder, elbow, wrist) = (N, 2, 2, 2), each joint with only the
    axes it depends on (J1 (N, 2, 1, 1), J2 and J3 (N, 2, 2, 1)), matrices component first.
    """
    instance("ik", ik, SphericalWristIK, " (SphericalWristIK(model))")
    T = _poses(T_world_tcp)
    N = T.shape[0]
    R_world_flange = (T[:, :3, :3].reshape(-1, 3) @ ik.R_flange_tcp.T).reshape(N, 3, 3)
    p_world_wc = T[:, :3, 3] - (R_world_flange.reshape(-1, 3) @ ik.p_flange_tcp).reshape(N, 3)
    R_j1_world, p_j1_world = ik.T_j1_world[:3, :3], ik.T_j1_world[:3, 3]
    x, y, z = (R_j1_world @ p_world_wc.T) + p_j1_world[:, None]  # the wrist centre in the J1 frame
    F = np.tensordot(R_j1_world, R_world_flange, axes=(1, 1)).transpose(0, 2, 1)  # R_j1_flange (3, 3, N)

    q1, c1, s1, q2, q3, reachable, theta2_abs, up, rho = _arm(ik, x, y, z)
    q4, q5, q6, s5 = _wrist(F, c1, s1, q2, q3)

    # into the joint ranges, then FK of all 8 candidates (each joint computed once per value)
    q = [_into_range(v.reshape(v.shape + (1,) * (4 - v.ndim)) + ik.q_ref[k], ik.space.lower[k], ik.space.upper[k])
         for k, v in enumerate((q1, q2, q3, q4, q5, q6))]
    p_fk, R_fk = _fk_broadcast(ik.chain, q)
    shape = (N, 2, 2, 2)
    dp = np.subtract(p_fk, T[:, :3, 3].T.reshape(3, N, 1, 1, 1))  # |FK - T|, largest entry, in place
    dR = np.subtract(R_fk, T[:, :3, :3].transpose(1, 2, 0).reshape(3, 3, N, 1, 1, 1))
    fk_error = np.maximum(np.abs(dp, out=dp).max(axis=0), np.abs(dR, out=dR).max(axis=(0, 1)))
    del p_fk, R_fk, dp, dR
    within = np.ones(shape, dtype=bool)
    for k, v in enumerate(q):
        within &= (v >= ik.space.lower[k] - LIMIT_SLACK) & (v <= ik.space.upper[k] + LIMIT_SLACK)

    # the single solve's order: sort the 8 slots of each pose by branch, empty slots last
    exists = np.broadcast_to(reachable[..., None, None], shape).reshape(N, 8)
    key = (np.array([0, 4])[:, None, None] + np.where(up, 0, 2)[..., None] + (q5 > 0)).reshape(N, 8)
    key = np.where(exists, key, 99)
    take = (np.argsort(key, axis=1, kind="stable") + 8 * np.arange(N)[:, None]).ravel()
    Q = np.empty(shape + (6,))
    for k, v in enumerate(q):
        Q[..., k] = v
    Q = Q.reshape(-1, 6)[take].reshape(N, 8, 6)
    key, exists = key.ravel()[take].reshape(N, 8), exists.ravel()[take].reshape(N, 8)
    within = within.ravel()[take].reshape(N, 8) & exists
    fk_error = np.where(exists, fk_error.ravel()[take].reshape(N, 8), np.nan)
    branch = _LABEL_OF_KEY[key]
    Q[~exists] = np.nan

    # poses where a branch degenerates: the readable solve, row by row
    degenerate = (rho < SHOULDER_SINGULAR) | (s5 < WRIST_SINGULAR).any(axis=(1, 2)) | (
        reachable & ((theta2_abs < 1e-9) | (np.pi - theta2_abs < 1e-9))).any(axis=1)
    for k in np.flatnonzero(degenerate):
        solutions = ik.solve(T[k]).solutions
        Q[k], exists[k], within[k], fk_error[k], branch[k] = np.nan, False, False, np.nan, ""
        for j, s in enumerate(solutions):
            Q[k, j], exists[k, j], within[k, j], fk_error[k, j], branch[k, j] = (s.q, True, s.within_limits,
                                                                                  s.fk_error, s.branch)
    return AnalyticBatch(Q, exists, within, fk_error, branch, degenerate)


def _arm(ik: SphericalWristIK, x, y, z):
    """J1, J2, J3 for the wrist centres (x, y, z) in the J1 frame (N,): q1 (N, 2), c1, s1 its cos and
    sin, q2 and q3 (N, 2, 2), reachable (N, 2), |θ2| (N, 2), elbow up (N, 2, 2), ρ (N,)."""
    N = x.shape[0]
    # J1 (front, back) (N, 2), then the triangle's elbow (+θ2, -θ2) (N, 2, 2)
    q1 = np.empty((N, 2))
    q1[:, 0] = np.arctan2(-y, -x)
    q1[:, 1] = (q1[:, 0] + np.pi + np.pi) % (2 * np.pi) - np.pi  # wrap_angle(front + π)
    rho = np.hypot(x, y)  # cos and sin of q1 as ratios (ρ = 0 is a degenerate pose, solved again below)
    c1, s1 = np.empty((N, 2)), np.empty((N, 2))
    np.divide(-x, rho, out=c1[:, 0])
    np.divide(-y, rho, out=s1[:, 0])
    np.negative(c1[:, 0], out=c1[:, 1])
    np.negative(s1[:, 0], out=s1[:, 1])
    s_x, s_z, a, b = ik.p_j1_shoulder[0], ik.p_j1_shoulder[2], ik.a, ik.b
    u = c1 * x[:, None] + s1 * y[:, None] - s_x
    w = (z - s_z)[:, None]
    c = (u * u + w * w - a * a - b * b) / (2 * a * b)
    reachable = np.abs(c) <= 1 + ELBOW_COS_SLACK
    cos_t2 = np.clip(c, -1.0, 1.0)
    theta2_abs = np.arccos(cos_t2)
    sin_t2 = np.sqrt((1.0 - cos_t2) * (1.0 + cos_t2))
    beta = np.arctan2(b * sin_t2, a + b * cos_t2)  # for -θ2 it is -beta
    elbow = np.array([1.0, -1.0])
    theta2 = theta2_abs[..., None] * elbow
    q2 = (np.arctan2(u, w)[..., None] - beta[..., None] * elbow) - ik.psi
    q3 = theta2 - ik.phi + ik.psi
    up = np.where(np.abs(u[..., None]) > 1e-12, u[..., None] * (sin_t2[..., None] * elbow) > 0, theta2 < 0)
    return q1, c1, s1, q2, q3, reachable, theta2_abs, up, rho


def _wrist(F, c1, s1, q2, q3):
    """J4, J5, J6 (N, 2, 2, 2) for R_j1_flange F (3, 3, N) and the arm's q1 (as c1, s1), q2, q3,
    and |sin q5| (N, 2, 2)."""
    # Rx(q4) Ry(q5) Rx(q6) = M = Ry(q2 + q3)ᵀ Rz(q1)ᵀ R_j1_flange, entry by entry
    A0 = [c1 * F[0, j][:, None] + s1 * F[1, j][:, None] for j in range(3)]  # rows of Rz(q1)ᵀ F, (N, 2)
    A1 = [c1 * F[1, j][:, None] - s1 * F[0, j][:, None] for j in range(2)]
    A2 = [F[2, j][:, None] for j in range(3)]
    c23, s23 = np.cos(q2 + q3), np.sin(q2 + q3)
    M0 = [c23 * A0[j][..., None] - s23 * A2[j][..., None] for j in range(3)]
    M10, M11 = A1[0][..., None], A1[1][..., None]
    M20, M21 = (s23 * A0[j][..., None] + c23 * A2[j][..., None] for j in range(2))
    s5 = np.hypot(M0[1], M0[2])
    # wrist sign +1 and -1 ("no flip" and "flip" in some order): q5 = atan2(±s5, M00) = ±q5⁺,
    # q4 = atan2(±M10, ∓M20), so the - branch is q4⁺ turned by half a turn, and with it q6
    sign = np.array([1.0, -1.0])
    q5_plus = np.arctan2(s5, M0[0])
    q5 = q5_plus[..., None] * sign
    q4_plus = np.arctan2(M10, -M20)
    h4, h5 = np.hypot(M10, M20), np.hypot(s5, M0[0])  # cos and sin of q4⁺, q5⁺ as ratios
    c4, s4 = -M20 / h4, M10 / h4
    # q6 from what is left, Rx(q6) = Ry(q5)ᵀ Rx(q4)ᵀ M: its (2,1) and (1,1) entries
    n = (s5 / h5) * M0[1] + (M0[0] / h5) * (c4 * M21 - s4 * M11)
    q6_plus = np.arctan2(n, c4 * M11 + s4 * M21)
    q4, q6 = _with_half_turn(q4_plus), _with_half_turn(q6_plus)
    return q4, q5, q6, s5


def _with_half_turn(a: np.ndarray) -> np.ndarray:
    """(..., 2): a = atan2(y, x) and atan2(-y, -x), the same angle turned by half a turn: a - π
    for a >= +0, a + π for a <= -0 (as atan2 itself treats the signed zeros), to the last bit or so."""
    out = np.empty(a.shape + (2,))
    out[..., 0] = a
    np.subtract(a, np.copysign(np.pi, a), out=out[..., 1])
    return out


def _into_range(q: np.ndarray, lower: float, upper: float) -> np.ndarray:
    """:meth:`armbook.joint_space.JointSpace.into_range` for one joint's values (any shape).

    The same choice (the value in [-π, π) if it fits, else the first of +2π, -2π, +4π, -4π that
    does, else the value itself), but only the values that need it are touched: those outside
    [-π, π) are wrapped, those outside [lower, upper] searched (to the last bit, a value already in
    [-π, π) is kept as it is instead of going through the wrap's rounding).
    """
    v = q.copy()
    far = (q < -np.pi) | (q >= np.pi)
    if far.any():
        v[far] = (q[far] + np.pi) % (2 * np.pi) - np.pi  # wrap_angle
    outside = (v < lower) | (v > upper)
    if not outside.any():
        return v
    w = v[outside]
    chosen, done = w.copy(), np.zeros(w.shape, dtype=bool)
    for alias in (0.0, 2 * np.pi, -2 * np.pi, 4 * np.pi, -4 * np.pi):  # in order: the first that fits
        cand = w + alias
        ok = ~done & (cand >= lower - LIMIT_SLACK) & (cand <= upper + LIMIT_SLACK)
        chosen[ok] = np.minimum(np.maximum(cand[ok], lower), upper)  # np.clip, without its overhead
        done |= ok
    v[outside] = chosen
    return v


#: Sort key of a branch (front 0 / back 4, up 0 / down 2, no flip 0 / flip 1) -> its label like
#: "front, elbow up, no flip"; 99, an empty slot, -> "".
_LABEL_OF_KEY = np.full(100, "", dtype=object)
for _sh, _el, _wr in ((sh, el, wr) for sh in _SHOULDERS for el in ("up", "down") for wr in _WRISTS):
    _LABEL_OF_KEY[_BRANCH_ORDER[_sh] + _BRANCH_ORDER[_el] + _BRANCH_ORDER[_wr]] = f"{_sh}, elbow {_el}, {_wr}"
_LABEL_OF_KEY = _LABEL_OF_KEY.astype(str)
