"""Inverse kinematics by iteration: from a wanted tool pose back to joint values, for any arm.

Jacobian iteration with damped least squares (:func:`solve_ik`, :class:`IKSolver`), joint
limits kept after every step, and an honest :class:`IKResult` that says whether FK of the
returned q reaches the target and, if not, why. The 2-link arm's closed form is
:func:`armbook.planar.ik_2link`, the 6-axis arm's :mod:`armbook.ik_analytic`.

For any arm, with no closed form needed:

  1. FK: p(q) (and R(q)) of the tool site, from MuJoCo's mj_kinematics;
  2. error: e = p_target - p(q)  (m), and in "pose" mode also the rotation vector of
     R_target R(q)ᵀ (axis * angle, rad), the turn still missing, in world coordinates;
  3. stop if |e_pos| < tol (and |e_rot| < tol_rot);
  4. Jacobian J(q) (3 x n, or 6 x n stacked [J_pos; J_rot]) from mj_jacSite;
  5. damped least-squares step  Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e  (armbook.singularity.dls_step);
  6. q <- clip(q + α Δq, q_min, q_max), and repeat (α Δq is shortened to at most max_step per
     joint; a joint held at a limit is taken out of
     the step; a hinge with a range of a full turn or more wraps by 2π instead of stopping);
  7. stop as "stalled" when the error has not shrunk by STALL_PROGRESS within stall_iter
     iterations, or as "max_iter".

α < 1 takes only part of each linearised step (Δx = J Δq holds for small steps only);
λ keeps the step finite near a singularity, at the price of slower convergence there: along
a direction in which J stretches by σ, DLS moves σ / (σ² + λ²) per unit error instead of the
pseudo-inverse's 1/σ, the same far from a singularity (σ ≫ λ) and never more than 1/(2λ).

The loop in :meth:`IKSolver.solve` is the readable version (``fast=False``); without a ``step=``
hook the solver runs :class:`armbook.ik_fast.FastIteration`, the same iteration with its
scratch data kept across solves, which the tests check gives the same iterates to the last bit.
Many targets at once: :func:`armbook.ik_batch.solve_batch`.
"""

from __future__ import annotations

import math
import weakref
from collections.abc import Callable
from dataclasses import dataclass, field

import mujoco
import numpy as np

from armbook._checks import finite_vector, positive_number, whole_number
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError, JointRangeError
from armbook.frames import check_transform
from armbook.ik_fast import FastIteration, _check_step
from armbook.joints import check_q
from armbook.language import tr
from armbook.models import check_model
from armbook.singularity import _damping, dls_step_fast
from armbook.so3 import check_rotation, so3_log
from armbook.workspace import ReachBound, reach_bound

MODES = ("position", "pose")
#: "Progress" for the stall test: the error shrank by at least this fraction within the window.
STALL_PROGRESS = 0.01

#: The signature of the ``step=`` hook: (J, e, q) -> Δq.
Step = Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray]


def orientation_error(R_target, R_current) -> np.ndarray:
    """The turn still missing, as a rotation vector in world coordinates (rad):

        e_rot = axis * angle of  R_target R_currentᵀ,

    i.e. rotating the current frame by |e_rot| about e_rot / |e_rot| gives the target frame.
    Its length is the orientation error angle in [0, π]. Both inputs must be rotation matrices.
    """
    R_target = check_rotation(R_target, "R_target")
    R_current = check_rotation(R_current, "R_current")
    return so3_log(R_target @ R_current.T, checked=False)


@dataclass
class IKResult:
    """What the iterative solver found, and honestly whether it worked.

    ``q``: joint values (rad / m), always finite and within the joint limits; on failure the
    best configuration met. ``success``: the FK of exactly this q is within the tolerance(s).
    ``residual``: |p_target - p(q)| in m; ``residual_rot``: orientation error in rad (pose
    mode, else None). ``reason``: "converged", "stalled" or "max_iter"; ``message``: a
    sentence that says what happened and, on failure, why it probably failed. ``history``:
    the position error at every FK evaluation (iterations + 1 values), ``history_rot`` the
    orientation error (pose mode).
    """

    q: np.ndarray
    success: bool
    iterations: int
    residual: float
    reason: str
    message: str
    history: np.ndarray
    residual_rot: float | None = None
    history_rot: np.ndarray | None = None
    mode: str = "position"
    joints: tuple[str, ...] = ()

    def __str__(self) -> str:
        return self.message



@dataclass
class _Progress:
    """The error history of one solve, the best configuration met, and the stall test."""

    stall_iter: int
    history: list[float] = field(default_factory=list)
    history_rot: list[float] = field(default_factory=list)
    best: tuple = (math.inf, None, math.inf, 0.0)  # (score, q, position error, orientation error)
    ref_score: float = math.inf
    ref_iter: int = 0

    def record(self, q: np.ndarray, err_pos: float, err_rot: float | None, score: float) -> None:
        self.history.append(err_pos)
        if err_rot is not None:
            self.history_rot.append(err_rot)
        if score < self.best[0]:
            self.best = (score, q, err_pos, err_rot or 0.0)

    def stalled(self, k: int, score: float) -> bool:
        """True when the error has not shrunk by STALL_PROGRESS within the last ``stall_iter`` iterations."""
        if score < self.ref_score * (1 - STALL_PROGRESS):
            self.ref_score, self.ref_iter = score, k
            return False
        return k - self.ref_iter >= self.stall_iter


class IKSolver:
    """Jacobian-iteration IK for one site of one model (set up once, solve many targets).

    ``joints``: the joints that may move (names), default every hinge and slide on the path
    from the world to the site. Positions and Jacobians come from MuJoCo through an
    :class:`armbook.arm.ArmState` (mj_kinematics, mj_comPos, mj_jacSite).
    """

    def __init__(self, model: mujoco.MjModel, site: str = "end_effector", joints: list[str] | None = None) -> None:
        if not isinstance(site, str):
            raise InputTypeError(f"site must be a site name, got {site!r}")
        self.arm = ArmState(model, site, joints)
        self.model, self.site, self.joints = model, site, self.arm.joints
        self.lower, self.upper, self.limited = self.arm.lower, self.arm.upper, self.arm.limited
        #: Hinges whose range spans at least a full turn: at a limit they wrap by 2π instead of stopping.
        self.wraps = np.array([j.kind == "hinge" and j.limited and j.upper - j.lower >= 2 * math.pi for j in self.joints])
        self._can_hold = self.limited & ~self.wraps
        self._all_limited = bool(self.limited.all())
        self._lo_list = np.where(self.limited, self.lower, -np.inf).tolist()
        self._hi_list = np.where(self.limited, self.upper, np.inf).tolist()
        #: The fast path's scratch, kept across solves (see armbook.ik_fast).
        self._fast = FastIteration(self)

    @property
    def reach(self) -> ReachBound:
        """How far the site can be from the shoulder (:func:`armbook.workspace.reach_bound`), for the
        failure message; read from the model each time, so that a moved base is taken into account."""
        return reach_bound(self.model, self.site)

    # --- the iteration ----------------------------------------------------------------------

    def solve(self, target, data: mujoco.MjData | None = None, *, q0=None, mode: str = "position",
              lam: float = 0.02, alpha: float = 0.5, tol: float = 1e-4, tol_rot: float = 1e-3,
              max_iter: int = 200, stall_iter: int = 25, max_step: float | None = 0.5,
              step: Step | None = None, fast: bool = True) -> IKResult:
        """Iterate from ``q0`` towards ``target`` (see :func:`solve_ik` for the arguments).

        This runs :class:`armbook.ik_fast.FastIteration` (with or without a ``step`` hook), which
        gives the same iterates as the loop below with less overhead; ``fast=False`` runs the loop below,
        the readable version (chapter 8's), which the tests compare with the fast one.
        """
        p_target, R_target = self._target(target, mode)
        alpha, tol, tol_rot = (positive_number(n, v) for n, v in (("alpha", alpha), ("tol", tol), ("tol_rot", tol_rot)))
        lam = _damping(lam)
        if alpha > 1:
            raise InputValueError(f"alpha must lie in (0, 1] (a fraction of the linearised step), got {alpha}")
        max_iter, stall_iter = whole_number("max_iter", max_iter), whole_number("stall_iter", stall_iter)
        max_step = None if max_step is None else positive_number("max_step", max_step)
        if not isinstance(fast, bool):
            raise InputTypeError(f"fast must be True or False, got {fast!r}")
        arm = self.arm if data is None else self.arm.with_data(data)
        q = self._start(q0, arm, warm=data is not None)
        if fast:
            q, reason, k, err_pos, err_rot, history, history_rot = self._fast.run(
                arm, q, p_target, R_target, lam, alpha, tol, tol_rot, max_iter, stall_iter, max_step, 1 - STALL_PROGRESS,
                step)
            return self._result(arm, q, reason, k, p_target, R_target, err_pos, err_rot, history, history_rot, mode)
        progress = _Progress(stall_iter)
        reason, k = "max_iter", 0
        for k in range(max_iter + 1):
            arm.update_unchecked(q)
            e, err_pos, err_rot = self._error(arm, p_target, R_target)        # 1. the error
            score = math.sqrt(e @ e)
            progress.record(q, err_pos, err_rot, score)
            if err_pos < tol and (err_rot is None or err_rot < tol_rot):
                reason = "converged"
                break
            if progress.stalled(k, score):
                reason = "stalled"
                break
            if k == max_iter:
                break
            J = arm.twist_jacobian() if R_target is not None else arm.site_jacobian()[0]
            dq = alpha * self._step(J, e, q, lam, step)                       # 2. the step
            q = self._advance(q, _shorten(dq, max_step))                      # 3. advance, within the limits
        if reason != "converged":
            _, q, err_pos, err_rot = progress.best
        return self._result(arm, q, reason, k, p_target, R_target, err_pos, err_rot, progress.history,
                            progress.history_rot, mode)

    def _result(self, arm, q, reason, k, p_target, R_target, err_pos, err_rot, history, history_rot, mode) -> IKResult:
        """The IKResult of a finished iteration; the answer q is left in the arm's data, kinematics computed."""
        arm.update_unchecked(q)
        pose = R_target is not None
        return IKResult(
            q=q.copy(), success=reason == "converged", iterations=k, residual=err_pos, reason=reason,
            message=self._message(reason, k, p_target, q, err_pos, err_rot if pose else None),
            history=np.array(history), residual_rot=err_rot if pose else None,
            history_rot=np.array(history_rot) if pose else None, mode=mode, joints=arm.names)

    # --- the three parts of an iteration -------------------------------------------------------

    @staticmethod
    def _error(arm: ArmState, p_target: np.ndarray, R_target: np.ndarray | None):
        """(e, |e_pos|, |e_rot| or None): e = p_target - p(q), stacked with log(R_target R(q)ᵀ) in pose mode."""
        e = p_target - arm.data.site_xpos[arm.site_id]
        err_pos = math.sqrt(e @ e)
        if R_target is None:
            return e, err_pos, None
        e_rot = so3_log(R_target @ arm.data.site_xmat[arm.site_id].reshape(3, 3).T, checked=False)
        return np.concatenate([e, e_rot]), err_pos, float(np.linalg.norm(e_rot))

    def _step(self, J: np.ndarray, e: np.ndarray, q: np.ndarray, lam: float, step) -> np.ndarray:
        """One joint step Δq for the error e; joints held at a limit get no share of it.

        A joint sitting on a limit that the step would push further cannot help: clipping
        would throw its part of the step away and leave the other joints with a step that
        assumed it moved. So its column of J is zeroed and the step is solved again, which
        hands its share to the joints that can still move ("clamping").
        """
        solve = (lambda J_: dls_step_fast(J_, e, lam)) if step is None else (lambda J_: np.asarray(step(J_, e, q.copy()), dtype=float))
        dq = solve(J)
        for _ in range(2):
            _check_step(dq, q)
            if not (self._can_hold & ((q <= self.lower) | (q >= self.upper))).any():
                break  # no joint on a limit: nothing to hold (the usual case, checked in one step)
            held = self.limited & (((q <= self.lower) & (dq < 0)) | ((q >= self.upper) & (dq > 0))) & ~self.wraps
            if not held.any():
                break
            J = J.copy()
            J[:, held] = 0.0
            dq = solve(J)
            dq[held] = 0.0
        return dq

    def _advance(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        """q + Δq kept inside the limits.

        A hinge whose range spans a full turn or more (J4 at ±190°, J6 at ±360°) that runs into
        a limit continues from the other end: q ∓ 2π is the same angle, and lies inside the range.
        Every other joint is clipped to its limits.
        """
        q = q + dq
        over, under = self.wraps & (q > self.upper), self.wraps & (q < self.lower)
        q[over] -= 2 * math.pi
        q[under] += 2 * math.pi
        if self._all_limited:
            return np.clip(q, self.lower, self.upper)
        return np.where(self.limited, np.clip(q, self.lower, self.upper), q)

    # --- inputs and messages ----------------------------------------------------------------

    def _target(self, target, mode: str) -> tuple[np.ndarray, np.ndarray | None]:
        if mode not in MODES:
            raise InputValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        if mode == "position":
            arr = np.asarray(target, dtype=object) if not isinstance(target, str) else None
            if arr is not None and arr.shape == (4, 4):
                raise InputValueError("mode='position' needs a target position of shape (3,) in m; "
                                 "for a 4x4 pose use mode='pose'")
            return finite_vector("target", target, 3), None
        T = check_transform(target, "target")
        return T[:3, 3].copy(), T[:3, :3].copy()

    def _start(self, q0, arm: ArmState, warm: bool) -> np.ndarray:
        """q0 if given; else the caller's data (a warm start) or, without data, the model's qpos0."""
        if q0 is not None:
            if (isinstance(q0, np.ndarray) and q0.dtype == np.float64 and q0.shape == self.lower.shape
                    and all(lo <= x <= hi for lo, x, hi in zip(self._lo_list, q0.tolist(), self._hi_list))):
                return q0.copy()  # a valid start, as check_q would return it (NaN fails the comparisons)
            return check_q(self.joints, q0, name="q0")[0]  # wrong length, NaN or outside a limit: clear errors
        start, where = (arm.q, "the joint values in data") if warm else (self.model.qpos0[arm.qpos_adr], "the model's qpos0")
        try:
            return check_q(self.joints, start)[0]
        except JointRangeError as err:  # never clipped silently: say where the start came from
            raise JointRangeError(f"the start q0 is {where}, and it is outside the limits: {err}; "
                                  "pass q0 explicitly") from None

    def _diagnose(self, p_target: np.ndarray, q: np.ndarray) -> str:
        reach = self.reach
        d = reach.distance(p_target)
        at_limit = [j.name for j, v, lim in zip(self.joints, q, self.limited)
                    if lim and (abs(v - j.lower) < 1e-9 or abs(v - j.upper) < 1e-9)]
        if d > reach.radius:
            text = tr("the target is {d:.3f} m from the shoulder ({joint} axis), beyond the reach of {radius:.3f} m "
                      "from there: no configuration can get there", d=d, joint=reach.joint, radius=reach.radius)
        else:
            text = tr("the target is {d:.3f} m from the shoulder ({joint} axis), inside the reach bound of "
                      "{radius:.3f} m: it may lie where the joint limits cut the workspace, or another start may "
                      "reach it", d=d, joint=reach.joint, radius=reach.radius)
        if len(at_limit) == 1:
            text += tr("; {joint} is at its limit", joint=at_limit[0])
        elif at_limit:
            text += tr("; {joints} are at their limits", joints=", ".join(at_limit))
        return text

    def _message(self, reason: str, k: int, p_target, q, err_pos: float, err_rot: float | None) -> str:
        if err_rot is None:
            where = tr("{err_pos:.3g} m from the target", err_pos=err_pos)
        else:
            where = tr("{err_pos:.3g} m from the target and {err_rot:.3g} deg off in orientation",
                       err_pos=err_pos, err_rot=math.degrees(err_rot))
        if reason == "converged":
            if k == 1:
                return tr("converged in {k} iteration: {where}", k=k, where=where)
            return tr("converged in {k} iterations: {where}", k=k, where=where)
        if reason == "stalled":
            head = tr("stalled at {where} (no progress in the last iterations, {k} in all)", where=where, k=k)
        else:
            head = tr("not converged after {k} iterations (max_iter), best {where}", k=k, where=where)
        return tr("{head}; {diagnosis}", head=head, diagnosis=self._diagnose(p_target, q))



def _shorten(dq: np.ndarray, max_step: float | None) -> np.ndarray:
    """Δq scaled down, same direction, so that no joint moves more than ``max_step`` (rad / m)."""
    biggest = float(np.abs(dq).max())
    if max_step is not None and biggest > max_step:
        return dq * (max_step / biggest)
    return dq


def solve_ik(model: mujoco.MjModel, data: mujoco.MjData | None, target, *, site: str = "end_effector",
             joints: list[str] | None = None, q0=None, mode: str = "position", lam: float = 0.02,
             alpha: float = 0.5, tol: float = 1e-4, tol_rot: float = 1e-3, max_iter: int = 200,
             stall_iter: int = 25, max_step: float | None = 0.5, step=None) -> IKResult:
    """Joint values that put ``site`` at ``target``, by Jacobian iteration with damped least squares.

    ``target``: a position (3,) in m (``mode="position"``), or a 4x4 pose T_world_target
    (``mode="pose"``: position and orientation). ``data``: the MjData to work in (its qpos is
    overwritten: on return it holds the result, kinematics computed), or None for a private one.
    ``q0``: start (rad / m), default the joints' current values in ``data`` (warm start), or the
    model's qpos0 without ``data``. ``lam`` (λ, > 0): damping; ``alpha`` (α in (0, 1]): the fraction
    of each step taken; ``tol`` (m) and ``tol_rot`` (rad): convergence; ``max_iter``: the most
    steps; ``stall_iter``: stop as "stalled" when the error has not shrunk by 1 % for that many
    iterations; ``max_step`` (rad or m, None for no limit): the largest change of any joint in one
    iteration; a longer step is shortened, keeping its direction (a joint-speed limit, which keeps
    a nearly singular start from flinging the joints against their limits).
    ``step(J, e, q) -> Δq`` replaces the DLS step (e.g. to add a null-space term).

    Never raises for an unreachable target: the result says ``success=False`` and why. Raises
    for bad input (NaN or wrongly shaped target, tol <= 0, max_iter <= 0, λ <= 0, α outside
    (0, 1], unknown site or joint, q0 outside the limits, or no q0 and a start from data or qpos0
    outside the limits: it is never clipped silently).
    """
    return _solver(model, site, joints).solve(target, data, q0=q0, mode=mode, lam=lam, alpha=alpha, tol=tol,
                                              tol_rot=tol_rot, max_iter=max_iter, stall_iter=stall_iter,
                                              max_step=max_step, step=step)


#: solve_ik's solvers, one per (model, site, joints), kept as long as the model lives.
_SOLVERS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()


def _solver(model: mujoco.MjModel, site: str, joints) -> IKSolver:
    """The IKSolver for this model, site and joints, made once (a new MjData costs more than a short solve)."""
    key = (site, None if joints is None else tuple(joints) if not isinstance(joints, str) else joints)
    per_model = _SOLVERS.setdefault(check_model(model), {})
    if key not in per_model:
        per_model[key] = IKSolver(model, site, joints)
    return per_model[key]
