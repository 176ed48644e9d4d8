"""The iterative IK of :mod:`armbook.ik` for many targets at once.

The same iteration as :meth:`armbook.ik.IKSolver.solve` (damped least squares, α, λ,
max_step, joints held at a limit taken out of the step, full-turn hinges wrapping, the stall
test, the best configuration met kept), written with whole-array operations over N targets:
the site poses and Jacobians come from the kinematic chain for all targets at once
(:func:`armbook.jacobian_batch.jacobian_batch`, no MuJoCo call per target), the N small linear
systems J Jᵀ + λ² I are solved together, and a target that has converged or stalled leaves
the batch, so that the others iterate on smaller arrays. It is a fast path: the single solve
is the readable version, and the tests check that both reach the same verdicts.

Each target's success is judged on its own: its answer q is inside the joint limits and its
FK (the chain's) is within ``tol`` (and ``tol_rot``) of its target. Units: m, rad.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from armbook._checks import float_array, instance, positive_number, whole_number
from armbook.errors import InputValueError
from armbook.fk import KinematicChain
from armbook.jacobian_batch import ChainPlan
from armbook.singularity import _damping
from armbook.so3 import ROTATION_TOLERANCE

MODES = ("position", "pose")
#: As armbook.ik.STALL_PROGRESS: progress = the error shrank by this fraction within the window.
STALL_PROGRESS = 0.01
#: Reasons, coded as small integers while iterating.
REASONS = ("converged", "stalled", "max_iter")


@dataclass(frozen=True)
class IKBatchResult:
    """What :func:`solve_batch` found for each of N targets.

    ``Q`` (N, n): answers (rad / m), inside the limits; on failure the best configuration met.
    ``success`` (N,): FK of exactly that q is within the tolerance(s). ``iterations`` (N,),
    ``residual`` (N,) m, ``residual_rot`` (N,) rad (pose mode, else None), ``reason`` (N,):
    "converged", "stalled" or "max_iter", as for :class:`armbook.ik.IKResult`.
    """

    Q: np.ndarray
    success: np.ndarray
    iterations: np.ndarray
    residual: np.ndarray
    residual_rot: np.ndarray | None
    reason: np.ndarray
    mode: str

    @property
    def n_success(self) -> int:
        return int(self.success.sum())


def _targets(targets, mode: str):
    """(p (N, 3), R (N, 3, 3) or None) from N positions (position mode) or N 4x4 poses (pose mode)."""
    T = float_array("targets", targets)
    if not np.all(np.isfinite(T)):
        raise InputValueError("targets must be finite; they contain NaN or inf")
    if mode == "position":
        if T.ndim != 2 or T.shape[1] != 3 or T.shape[0] == 0:
            hint = "; for 4x4 poses use mode='pose'" if T.shape[1:] == (4, 4) else ""
            raise InputValueError(f"targets must have shape (N, 3) in position mode, got {T.shape}{hint}")
        return T.copy(), None
    if T.ndim != 3 or T.shape[1:] != (4, 4) or T.shape[0] == 0:
        raise InputValueError(f"targets must have shape (N, 4, 4) in pose mode, got {T.shape}")
    R = T[:, :3, :3]
    bottom = np.abs(T[:, 3] - np.array([0.0, 0.0, 0.0, 1.0])).max(axis=1)
    orthonormal = np.abs(R @ np.swapaxes(R, 1, 2) - np.eye(3)).max(axis=(1, 2)) <= ROTATION_TOLERANCE
    bad = np.flatnonzero((bottom > 1e-9) | ~orthonormal | (np.linalg.det(R) < 0))
    if bad.size:
        raise InputValueError(f"targets[{bad[0]}] is not a rigid transform ({bad.size} of {T.shape[0]} are not)")
    return T[:, :3, 3].copy(), R.copy()


def _starts(chain: KinematicChain, q0, N: int) -> np.ndarray:
    """q0 as (N, n): one start for all, one per target, or the chain's qpos0; inside the limits."""
    if q0 is None:
        q = np.array([link.q_ref for link in chain.links if link.joint is not None])
    else:
        q = float_array("q0", q0)
    if q.shape not in ((chain.n,), (N, chain.n)):
        raise InputValueError(f"q0 must have shape ({chain.n},) or ({N}, {chain.n}), got {q.shape}")
    if not np.all(np.isfinite(q)):
        raise InputValueError("q0 must be finite; it contains NaN or inf")
    limited = np.array([j.limited for j in chain.joints])
    if np.any(limited & ((q < chain.lower) | (q > chain.upper))):
        raise InputValueError("q0 has values outside the joint limits (never clipped silently)")
    return np.array(np.broadcast_to(q, (N, chain.n)))


def _log_batch(R: np.ndarray) -> np.ndarray:
    """Rotation vectors φ (3, N) of the rotations R (3, 3, N), θ = |φ| in [0, π] (as armbook.so3.so3_log).

    sin θ · a = vee(R - Rᵀ)/2 and cos θ = (tr R - 1)/2 give θ = atan2 of the two, to full
    precision except near θ = π, where the axis is read from the symmetric part instead:
    (R + Rᵀ)/2 - cos θ I = (1 - cos θ) a aᵀ.
    """
    v = np.empty((3, R.shape[2]))
    np.subtract(R[2, 1], R[1, 2], out=v[0])
    np.subtract(R[0, 2], R[2, 0], out=v[1])
    np.subtract(R[1, 0], R[0, 1], out=v[2])
    v *= 0.5
    c = 0.5 * (R[0, 0] + R[1, 1] + R[2, 2] - 1.0)
    s = np.sqrt(np.einsum("in,in->n", v, v))
    theta = np.arctan2(s, c)
    tiny = s <= 1e-15
    phi = v * (theta / np.where(tiny, 1.0, s) + tiny)  # θ / sin θ -> 1 as θ -> 0
    near_pi = c < -0.9
    if near_pi.any():
        Rn, cn, vn = R[:, :, near_pi], c[near_pi], v[:, near_pi]
        B = 0.5 * (Rn + Rn.swapaxes(0, 1)) - cn * np.eye(3)[:, :, None]
        col = np.argmax(np.einsum("iin->in", B), axis=0)
        a = B[:, col, np.arange(col.size)]
        a /= np.sqrt(np.einsum("in,in->n", a, a))
        a *= np.where(np.einsum("in,in->n", a, vn) < 0, -1.0, 1.0)
        phi[:, near_pi] = a * theta[near_pi]
    return phi


def _cholesky_solve(A: np.ndarray, b: np.ndarray) -> np.ndarray:
    """y = A⁻¹ b for N symmetric positive definite A (m, m, N) and b (m, N): Cholesky, written out
    over the small dimensions so that each step is one operation on N numbers."""
    m = A.shape[0]
    L = np.zeros_like(A)
    for j in range(m):
        d = np.sqrt(A[j, j] - np.einsum("kn,kn->n", L[j, :j], L[j, :j])) if j else np.sqrt(A[0, 0])
        L[j, j] = d
        if j + 1 < m:
            L[j + 1:, j] = (A[j + 1:, j] - np.einsum("ikn,kn->in", L[j + 1:, :j], L[j, :j])) / d if j else A[1:, 0] / d
    z = np.empty_like(b)
    for j in range(m):
        z[j] = (b[j] - np.einsum("kn,kn->n", L[j, :j], z[:j])) / L[j, j] if j else b[0] / L[0, 0]
    for j in reversed(range(m)):
        z[j] = (z[j] - np.einsum("kn,kn->n", L[j + 1:, j], z[j + 1:])) / L[j, j] if j + 1 < m else z[j] / L[j, j]
    return z


#: Below this many targets one LAPACK call for the stack is cheaper than the written-out Cholesky.
SMALL_BATCH = 128


def _dls(J: np.ndarray, e: np.ndarray, lam2: float) -> np.ndarray:
    """Δq (n, N) = Jᵀ (J Jᵀ + λ² I)⁻¹ e for a stack J (m, n, N), e (m, N): N small linear solves at once."""
    m, N = J.shape[0], J.shape[2]
    A = np.einsum("akn,bkn->abn", J, J)
    A.reshape(m * m, N)[:: m + 1] += lam2
    try:
        if N < SMALL_BATCH:
            y = np.linalg.solve(A.transpose(2, 0, 1), e.T[:, :, None])[:, :, 0].T
        else:
            y = _cholesky_solve(A, e)
        if not math.isfinite(y.sum()):  # a NaN or inf anywhere (a sum that overflows only costs the SVD)
            raise np.linalg.LinAlgError
    except np.linalg.LinAlgError:  # λ² lost in J Jᵀ: the same step from the SVD, which needs only σ² + λ² > 0
        U, s, Vt = np.linalg.svd(J.transpose(2, 0, 1), full_matrices=False)
        c = np.einsum("nmk,mn->nk", U, e) * s / (s * s + lam2)
        return np.einsum("nkj,nk->jn", Vt, c)
    return np.einsum("akn,an->kn", J, y)


def solve_batch(chain: KinematicChain, targets, *, q0=None, mode: str = "position", lam: float = 0.02,
                alpha: float = 0.5, tol: float = 1e-4, tol_rot: float = 1e-3, max_iter: int = 200,
                stall_iter: int = 25, max_step: float | None = 0.5) -> IKBatchResult:
    """Solve the IK of N targets at once: (N, 3) positions (``mode="position"``) or (N, 4, 4) poses.

    ``chain``: :meth:`armbook.fk.KinematicChain.from_model` (model, site); ``q0``: one start (n,)
    for all, one per target (N, n), or None for the model's qpos0. The other arguments are those
    of :func:`armbook.ik.solve_ik`, with the same defaults and meaning. Never raises for an
    unreachable target: its row says ``success=False``.
    """
    instance("chain", chain, KinematicChain, " (KinematicChain.from_model(model, site))")
    if mode not in MODES:
        raise InputValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
    p_target, R_target = _targets(targets, mode)
    alpha, tol, tol_rot = (positive_number(n, v) for n, v in (("alpha", alpha), ("tol", tol), ("tol_rot", tol_rot)))
    if alpha > 1:
        raise InputValueError(f"alpha must lie in (0, 1] (a fraction of the linearised step), got {alpha}")
    lam = _damping(lam)
    max_iter, stall_iter = whole_number("max_iter", max_iter), whole_number("stall_iter", stall_iter)
    max_step = None if max_step is None else positive_number("max_step", max_step)
    N = p_target.shape[0]
    q = _starts(chain, q0, N)
    return _iterate(chain, q, p_target, R_target, lam, alpha, tol, tol_rot, max_iter, stall_iter, max_step, mode)


def _iterate(chain, q, p_target, R_target, lam, alpha, tol, tol_rot, max_iter, stall_iter, max_step, mode):
    """The iteration, with the targets on the last axis: q (n, N), p_target (3, N), R_target (3, 3, N)."""
    N, n = q.shape
    q, p_target = np.ascontiguousarray(q.T), np.ascontiguousarray(p_target.T)
    pose = R_target is not None
    if pose:
        R_target = np.ascontiguousarray(R_target.transpose(1, 2, 0))
    plan = ChainPlan(chain)
    col = lambda v: np.asarray(v, dtype=float)[:, None]  # noqa: E731  (n,) -> (n, 1)
    limited = np.array([j.limited for j in chain.joints])
    wraps = np.array([j.kind == "hinge" and j.limited and j.upper - j.lower >= 2 * math.pi for j in chain.joints])
    lower, upper = col(chain.lower), col(chain.upper)
    lo, hi = col(np.where(limited, chain.lower, -np.inf)), col(np.where(limited, chain.upper, np.inf))
    hold = (limited & ~wraps, col(np.where(limited & ~wraps, chain.lower, -np.inf)),
            col(np.where(limited & ~wraps, chain.upper, np.inf)))
    wrap_rows = [(int(i), float(chain.lower[i]), float(chain.upper[i])) for i in np.flatnonzero(wraps)]
    keep, lam2 = 1 - STALL_PROGRESS, lam * lam
    Q_out, it_out = np.empty((N, n)), np.zeros(N, int)
    res_out, rot_out, why_out = np.empty(N), np.zeros(N), np.zeros(N, int)
    idx = np.arange(N)  # the targets still iterating
    best_score, best_q = np.full(N, np.inf), q.copy()
    best_pos, best_rot = np.full(N, np.inf), np.zeros(N)
    ref_score, ref_iter = np.full(N, np.inf), np.zeros(N, int)
    for k in range(max_iter + 1):
        p, R, J = plan.site_jacobians(q, pose)
        e = p_target - p
        pos2 = np.einsum("in,in->n", e, e)
        err_pos = np.sqrt(pos2)
        if pose:
            e_rot = _log_batch(np.einsum("acn,bcn->abn", R_target, R))
            rot2 = np.einsum("in,in->n", e_rot, e_rot)
            err_rot = np.sqrt(rot2)
            e = np.concatenate([e, e_rot])
            score = np.sqrt(pos2 + rot2)  # |e| over all six entries, as the single solve's score
            done = (err_pos < tol) & (err_rot < tol_rot)
        else:
            err_rot, score, done = err_pos, err_pos, err_pos < tol
        better = score < best_score
        if better.any():
            np.copyto(best_score, score, where=better)
            np.copyto(best_q, q, where=better)
            np.copyto(best_pos, err_pos, where=better)
            np.copyto(best_rot, err_rot, where=better)
        progress = score < ref_score * keep
        np.copyto(ref_score, score, where=progress)
        np.copyto(ref_iter, k, where=progress)
        # (no target can stall before stall_iter iterations: ref_iter >= 0)
        stalled = ~(done | progress) & (k - ref_iter >= stall_iter) if k >= stall_iter else np.zeros(idx.size, bool)
        leave = done | stalled if k < max_iter else np.ones(idx.size, bool)
        if leave.any():
            out = idx[leave]
            conv = done[leave]
            why_out[out] = np.where(conv, 0, np.where(stalled[leave], 1, 2))
            it_out[out] = k
            Q_out[out] = np.where(conv, q[:, leave], best_q[:, leave]).T
            res_out[out] = np.where(conv, err_pos[leave], best_pos[leave])
            rot_out[out] = np.where(conv, err_rot[leave], best_rot[leave]) if pose else 0.0
            stay = ~leave
            if not stay.any():
                break
            idx, q, J, e, p_target = idx[stay], q[:, stay], J[:, :, stay], e[:, stay], p_target[:, stay]
            R_target = R_target[:, :, stay] if pose else None
            best_score, best_q, best_pos, best_rot = best_score[stay], best_q[:, stay], best_pos[stay], best_rot[stay]
            ref_score, ref_iter = ref_score[stay], ref_iter[stay]
        dq = _dls(J, e, lam2)
        dq = _hold(J, e, q, dq, lam2, lower, upper, limited, wraps, hold)
        if alpha != 1.0:
            dq *= alpha
        if max_step is not None:
            biggest = np.abs(dq).max(axis=0)
            over = biggest > max_step
            if over.any():
                dq *= max_step / np.maximum(biggest, max_step)  # 1 exactly where not over
        q = q + dq
        for i, low, high in wrap_rows:  # a full-turn hinge past a limit continues from the other end
            row = q[i]
            np.subtract(row, 2 * math.pi, out=row, where=row > high)
            np.add(row, 2 * math.pi, out=row, where=row < low)
        np.minimum(np.maximum(q, lo, out=q), hi, out=q)  # np.clip(q, lo, hi), without its wrapper's cost
    return IKBatchResult(Q=Q_out, success=why_out == 0, iterations=it_out, residual=res_out,
                         residual_rot=rot_out if pose else None, reason=np.array(REASONS)[why_out], mode=mode)


def _hold(J, e, q, dq, lam2, lower, upper, limited, wraps, hold):
    """IKSolver._step's clamping for the stack: a joint on a limit that the step pushes further gets
    its column of J zeroed and the step is solved again (twice at most), its share going to the others."""
    can_hold, lo_hold, hi_hold = hold
    touching = ((q <= lo_hold) | (q >= hi_hold)).any(axis=0)
    if not touching.any():
        return dq
    rows = np.flatnonzero(touching)
    Jr, dqr, qr = J[:, :, rows], dq[:, rows], q[:, rows]
    at_low, at_high = qr <= lower, qr >= upper
    active = np.ones(rows.size, bool)
    for _ in range(2):
        held = limited[:, None] & ((at_low & (dqr < 0)) | (at_high & (dqr > 0))) & ~wraps[:, None]
        active &= held.any(axis=0)
        if not active.any():
            break
        Jr = Jr * ~held[None]  # held columns zeroed (for every target, harmless where it changes nothing)
        new = _dls(Jr[:, :, active], e[:, rows[active]], lam2)
        new[held[:, active]] = 0.0
        dqr = dqr.copy()
        dqr[:, active] = new
    dq = dq.copy()
    dq[:, rows] = dqr
    return dq
