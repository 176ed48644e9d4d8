"""The iterative IK solver's fast path: the same iteration as :meth:`armbook.ik.IKSolver.solve`'s
readable loop, with its scratch data kept across solves.

:class:`armbook.ik.IKSolver` runs this loop whenever no ``step=`` hook is given; the readable
loop in :mod:`armbook.ik` is the one chapter 8 teaches, and the tests check that both produce
the same iterates (the same q, bit for bit, at every iteration, in both modes). Nothing is
computed differently, only with less overhead:

* every array of the iteration (the error e, J, J Jᵀ + λ² I, the Cholesky solution, Δq) is
  allocated once per solver and written in place (``out=``), and mj_jacSite writes into a
  buffer that the :class:`armbook.arm.ArmState` keeps;
* J Jᵀ + λ² I is factored and solved by MuJoCo's ``mju_cholFactor`` / ``mju_cholSolve``, as
  :func:`armbook.singularity.dls_step_fast` does (its SVD fallback where the factor fails);
* the joint-limit bookkeeping (clamping a joint held at a limit, wrapping, clipping) runs only
  when some joint touches a limit: otherwise q + Δq is already inside every range, and
  the readable loop's clip would leave it unchanged. When a joint does touch one, the solver's
  own ``_step`` and ``_advance`` run, so that logic exists once;
* the error history and the stall test are plain Python floats;
* with a ``step=`` hook (chapter 9's biases) only the step differs: the solver's own ``_step``
  calls the hook, with its checks and clamping, on copies of J and e (a hook may keep them,
  as :class:`armbook.redundancy.RecordingStep` does), and the rest of the loop stays fast.

Units as in :mod:`armbook.ik`: m, rad.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from armbook.errors import InputValueError
from armbook.singularity import _dls_step_svd


def _check_step(dq: np.ndarray, q: np.ndarray) -> None:
    """A step (from a hook) must be a finite vector with one change per joint."""
    if dq.shape != q.shape or not all(map(math.isfinite, dq.ravel().tolist())):  # a few floats: faster than np.isfinite
        raise InputValueError(f"the step must be a finite vector of {q.size} joint changes, got {dq!r}")


class FastIteration:
    """Preallocated scratch for one solver's chain (n joints), and the loop that uses it.

    ``solver``: the :class:`armbook.ik.IKSolver` whose limits (``lower``, ``upper``,
    ``limited``) and limit handling (``_step``, ``_advance``) the loop uses.
    """

    def __init__(self, solver) -> None:
        self.solver = solver
        n = solver.arm.n
        # Fortran order, as numpy gives the readable loop's J = J_all[:, dof_adr]: the same layout, the same BLAS path
        self.J3, self.J6 = np.empty((3, n), order="F"), np.empty((6, n), order="F")
        self.A3, self.A6 = np.empty((3, 3)), np.empty((6, 6))
        self.diag3, self.diag6 = self.A3.ravel()[::4], self.A6.ravel()[::7]  # views on the diagonals
        self.y3, self.y6 = np.empty(3), np.empty(6)
        self.e3, self.e6 = np.empty(3), np.empty(6)
        self.R_err, self.quat = np.empty((3, 3)), np.empty(4)
        self.dq = np.empty(n)
        # A joint "touches" a limit when q <= lo or q >= hi; unlimited joints never do.
        # (Python floats: for six numbers a loop over a list is faster than numpy's comparisons)
        self.lo = np.where(solver.limited, solver.lower, -np.inf).tolist()
        self.hi = np.where(solver.limited, solver.upper, np.inf).tolist()

    def _touches(self, q: np.ndarray) -> bool:
        return not all(lo < x < hi for lo, x, hi in zip(self.lo, q.tolist(), self.hi))

    def run(self, arm, q, p_target, R_target, lam, alpha, tol, tol_rot, max_iter, stall_iter, max_step, keep,
            hook=None):
        """Iterate from q (a valid start) as the readable loop does; ``keep`` = 1 - STALL_PROGRESS;
        ``hook``: the solver's ``step=`` hook, or None for its own DLS step.

        Returns (q, reason, k, err_pos, err_rot, history, history_rot): the answer (the best
        configuration met unless converged), "converged" / "stalled" / "max_iter", the last
        iteration index, its errors (err_rot None in position mode) and the error histories.
        """
        pose = R_target is not None
        e = self.e6 if pose else self.e3
        e_pos, e_rot = e[:3], self.e6[3:]
        J, A, diag, y = (self.J6, self.A6, self.diag6, self.y6) if pose else (self.J3, self.A3, self.diag3, self.y3)
        m = 6 if pose else 3
        lam2 = lam * lam
        dq = self.dq
        solver, data, sid = self.solver, arm.data, arm.site_id
        site_p, site_RT = data.site_xpos[sid], data.site_xmat[sid].reshape(3, 3).T  # views, valid across updates
        history, history_rot = [], []
        best_score, best = math.inf, (q, math.inf, 0.0)
        ref_score, ref_iter = math.inf, 0
        held_possible = self._touches(q)
        reason, k = "max_iter", 0
        err_rot = None
        for k in range(max_iter + 1):
            arm.update_unchecked(q)
            # 1. the error, as IKSolver._error computes it
            np.subtract(p_target, site_p, out=e_pos)
            err_pos = math.sqrt(e_pos @ e_pos)
            if pose:
                np.matmul(R_target, site_RT, out=self.R_err)
                mujoco.mju_mat2Quat(self.quat, self.R_err.ravel())
                qw, qx, qy, qz = self.quat.tolist()  # so3_log's arithmetic, on Python floats
                if qw < 0:
                    qw, qx, qy, qz = -qw, -qx, -qy, -qz
                s = math.sqrt(qx ** 2 + qy ** 2 + qz ** 2)
                f = 2.0 if s < 1e-15 else 2.0 * math.atan2(s, qw) / s
                e_rot[0], e_rot[1], e_rot[2] = qx * f, qy * f, qz * f
                err_rot = math.sqrt(e_rot @ e_rot)  # np.linalg.norm's own arithmetic, without its overhead
                score = math.sqrt(e @ e)
                history_rot.append(err_rot)
            else:
                score = err_pos
            history.append(err_pos)
            if score < best_score:
                best_score, best = score, (q, err_pos, err_rot or 0.0)
            if err_pos < tol and (err_rot is None or err_rot < tol_rot):
                reason = "converged"
                break
            if score < ref_score * keep:  # the stall test of ik._Progress
                ref_score, ref_iter = score, k
            elif k - ref_iter >= stall_iter:
                reason = "stalled"
                break
            if k == max_iter:
                break
            # 2. the step: J into its buffer, then DLS by Cholesky (dls_step_fast's arithmetic)
            arm.jacobian_into(J)
            if hook is not None and not held_possible:  # no joint on a limit: nothing to clamp, only the check
                step = np.asarray(hook(J.copy(order="K"), e.copy(), q.copy()), dtype=float)  # arrays of its own
                _check_step(step, q)
            elif hook is not None:  # the readable step around the hook, with its clamping
                step = solver._step(J.copy(order="K"), e.copy(), q, lam, hook)
            elif held_possible:  # a joint on a limit: the readable step, with its clamping
                step = solver._step(J, e, q, lam, None)
            else:
                np.matmul(J, J.T, out=A)
                diag += lam2
                if mujoco.mju_cholFactor(A, 0.0) < m:
                    step = _dls_step_svd(J, e, lam)
                else:
                    mujoco.mju_cholSolve(y, A, e)
                    step = np.matmul(J.T, y, out=dq)
            if alpha != 1.0:
                step = np.multiply(step, alpha, out=dq)
            # 3. shorten to max_step, advance within the limits
            if max_step is not None:
                biggest = max(map(abs, step.tolist()))
                if biggest > max_step:
                    step = np.multiply(step, max_step / biggest, out=dq)
            q_next = q + step
            held_possible = self._touches(q_next)
            q = solver._advance(q, step) if held_possible else q_next
        if reason != "converged":
            q, err_pos, err_rot = best
        return q, reason, k, err_pos, err_rot, history, history_rot
