"""Inverse kinematics: from a wanted tool position back to joint values.

For the planar 2-link arm there is a closed form (law of cosines):

    cos(q2) = (r² - L1² - L2²) / (2 L1 L2),      r = |p|
    q1 = atan2(x, z) - atan2(L2 sin(q2), L1 + L2 cos(q2))

with two answers, q2 > 0 and q2 < 0 (the two elbow configurations), which meet at the
workspace boundaries, and none when the target lies outside the annulus.

For any other arm there is the iterative solver below (:func:`solve_ik`, :class:`IKSolver`):
Jacobian iteration with damped least squares, joint limits kept after every step, and an
honest :class:`IKResult` that says whether FK of the returned q reaches the target and, if
not, why. The closed form for the 6-axis arm lives in :mod:`armbook.ik_analytic`.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from armbook._checks import finite_vector, positive_length
from armbook.workspace import reach_report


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
    for name, sign in (("elbow A (q2 >= 0)", 1.0), ("elbow B (q2 <= 0)", -1.0)):
        q2 = sign * math.acos(cos_q2)
        q1 = math.atan2(x, z) - math.atan2(L2 * math.sin(q2), L1 + L2 * math.cos(q2))
        q1 = (q1 + math.pi) % (2 * math.pi) - math.pi
        solutions[name] = np.array([q1, q2])
    return TwoLinkIK(p, True, report.reason, solutions)


# --- the iterative solver: Jacobian iteration with damped least squares ----------------------
#
# For any arm, with no closed form needed:
#
#   1. FK: p(q) (and R(q)) of the tool site, from MuJoCo's mj_kinematics;
#   2. error: e = p_target - p(q)  (m), and in "pose" mode also the rotation vector of
#      R_target R(q)ᵀ (axis * angle, rad), the turn still missing, in world coordinates;
#   3. stop if |e_pos| < tol (and |e_rot| < tol_rot);
#   4. Jacobian J(q) (3 x n, or 6 x n stacked [J_pos; J_rot]) from mj_jacSite;
#   5. damped least-squares step  Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e  (armbook.singularity.dls_step);
#   6. q <- clip(q + α Δq, q_min, q_max), and repeat (α Δq is shortened to at most max_step per
#      joint; a joint held at a limit is taken out of
#      the step; a hinge with a range of a full turn or more wraps by 2π instead of stopping);
#   7. stop as "stalled" when the error has not shrunk by STALL_PROGRESS within stall_iter
#      iterations, or as "max_iter".
#
# α < 1 takes only part of each linearised step (Δx = J Δq holds for small steps only);
# λ keeps the step finite near a singularity, at the price of slower convergence there: along
# a direction in which J stretches by σ, DLS moves σ / (σ² + λ²) per unit error instead of the
# pseudo-inverse's 1/σ, the same far from a singularity (σ ≫ λ) and never more than 1/(2λ).

from collections.abc import Callable  # noqa: E402

import mujoco  # noqa: E402

from armbook.frames import check_rotation, check_transform, so3_log  # noqa: E402
from armbook.jacobian import site_jacobian  # noqa: E402
from armbook.joints import Joint, check_q, get_q, joint_by_id, scalar_joints  # noqa: E402
from armbook.models import site_id  # noqa: E402
from armbook.singularity import dls_step, dls_step_unchecked  # noqa: E402,F401  (Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx)

MODES = ("position", "pose")
#: "Progress" for the stall test: the error shrank by at least this fraction within the window.
STALL_PROGRESS = 0.01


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


def path_joints(model: mujoco.MjModel, site: str) -> list[Joint]:
    """The hinge and slide joints on the path from the world to ``site``, base first."""
    body = int(model.site_bodyid[site_id(model, site)])
    ids = []
    while body != 0:
        first, count = int(model.body_jntadr[body]), int(model.body_jntnum[body])
        ids = list(range(first, first + count)) + ids
        body = int(model.body_parentid[body])
    return [joint_by_id(model, j) for j in ids]


def _positive(name: str, value, *, integer: bool = False):
    if integer:
        if isinstance(value, bool) or not isinstance(value, (int, np.integer)) or value < 1:
            raise ValueError(f"{name} must be a whole number >= 1, got {value!r}")
        return int(value)
    try:
        v = float(value)
    except (TypeError, ValueError):
        raise TypeError(f"{name} must be a number, got {value!r}") from None
    if not (math.isfinite(v) and v > 0):
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return v


class IKSolver:
    """Jacobian-iteration IK for one site of one model (set up once, solve many targets).

    ``joints``: the joints that may move (names), default every hinge and slide on the path
    from the world to the site. The solver reads positions and Jacobians from MuJoCo
    (mj_kinematics, mj_jacSite through :func:`armbook.jacobian.site_jacobian`).
    """

    def __init__(self, model: mujoco.MjModel, site: str = "end_effector", joints: list[str] | None = None) -> None:
        self.model = model
        self.site = site
        self.site_id = site_id(model, site)
        self.joints = path_joints(model, site) if joints is None else scalar_joints(model, joints)
        if not self.joints:
            raise ValueError(f"no joint moves site {site!r}: it has no hinge or slide on its path from the world")
        self.lower = np.array([j.lower for j in self.joints])
        self.upper = np.array([j.upper for j in self.joints])
        self.limited = np.array([j.limited for j in self.joints])
        self.qpos_adr = np.array([j.qpos_adr for j in self.joints])
        #: Hinges whose range spans at least a full turn: at a limit they wrap by 2π instead of stopping.
        self.wraps = np.array([j.kind == "hinge" and j.limited and j.upper - j.lower >= 2 * math.pi for j in self.joints])
        self._scratch: mujoco.MjData | None = None
        self._reach: tuple[str, np.ndarray, float] | None = None

    # --- inputs ---------------------------------------------------------------------------

    def _target(self, target, mode: str) -> tuple[np.ndarray, np.ndarray | None]:
        if mode == "position":
            arr = np.asarray(target, dtype=float) if not isinstance(target, str) else None
            if arr is not None and arr.shape == (4, 4):
                raise ValueError("mode='position' needs a target position of shape (3,) in m; "
                                 "for a 4x4 pose use mode='pose'")
            return finite_vector("target", target, 3), None
        T = check_transform(target, "target")
        return T[:3, 3].copy(), T[:3, :3].copy()

    def _start(self, q0, data: mujoco.MjData) -> np.ndarray:
        if q0 is None:
            q, _ = check_q(self.joints, get_q(data, self.joints), clip=True)
            return q
        q, _ = check_q(self.joints, q0)  # wrong length, NaN or outside a limit: clear errors
        return q

    # --- reach: for the failure message -----------------------------------------------------

    def reach(self) -> tuple[str, np.ndarray, float]:
        """(joint, anchor, bound): the "shoulder" and how far the site can be from it.

        The shoulder is the last joint on the path to the site whose anchor stays put whatever
        the joints before it do (checked at a few seeded configurations; for arm6 J2, which lies
        on the J1 axis). Consecutive anchors along the chain are a fixed distance apart (each
        pair sits in one body), so the site can be at most the sum of those distances, plus the
        last anchor's distance to the site, from the shoulder (m), plus the travel of any slide
        joint on the way. Every joint on the path counts, also those this solver does not move,
        so the bound holds whatever values they have.
        """
        if self._reach is None:
            model, data = self.model, mujoco.MjData(self.model)
            chain = path_joints(model, self.site)
            jids = [mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_JOINT, j.name) for j in chain]
            adr = [j.qpos_adr for j in chain]
            lower, upper = np.array([j.lower for j in chain]), np.array([j.upper for j in chain])
            rng = np.random.default_rng(0)
            anchors = []
            for q in [np.clip(np.zeros(len(chain)), lower, upper), *rng.uniform(lower, upper, size=(3, len(chain)))]:
                data.qpos[adr] = q
                mujoco.mj_kinematics(model, data)
                anchors.append((data.xanchor[jids].copy(), data.site_xpos[self.site_id].copy()))
            A0, p0 = anchors[0]
            k = 0
            while k + 1 < len(chain) and all(np.allclose(A[k + 1], A0[k + 1], atol=1e-9) for A, _ in anchors):
                k += 1
            points = np.vstack([A0[k:], p0])
            bound = float(np.linalg.norm(np.diff(points, axis=0), axis=1).sum())
            bound += sum(max(abs(j.lower), abs(j.upper)) for j in chain[k:] if j.kind == "slide")
            self._reach = (chain[k].name, A0[k].copy(), bound)
        return self._reach

    def _diagnose(self, p_target: np.ndarray, q: np.ndarray) -> str:
        joint, anchor, bound = self.reach()
        d = float(np.linalg.norm(p_target - anchor))
        at_limit = [j.name for j, v, lim in zip(self.joints, q, self.limited)
                    if lim and (abs(v - j.lower) < 1e-9 or abs(v - j.upper) < 1e-9)]
        if d > bound:
            text = (f"the target is {d:.3f} m from the shoulder ({joint} axis), beyond the reach of "
                    f"{bound:.3f} m from there: no configuration can get there")
        else:
            text = (f"the target is {d:.3f} m from the shoulder ({joint} axis), inside the reach bound of "
                    f"{bound:.3f} m: it may lie where the joint limits cut the workspace, or another start may reach it")
        if at_limit:
            text += f"; {', '.join(at_limit)} {'is at its limit' if len(at_limit) == 1 else 'are at their limits'}"
        return text

    # --- the iteration ----------------------------------------------------------------------

    def solve(self, target, data: mujoco.MjData | None = None, *, q0=None, mode: str = "position",
              lam: float = 0.02, alpha: float = 0.5, tol: float = 1e-4, tol_rot: float = 1e-3,
              max_iter: int = 200, stall_iter: int = 25, max_step: float | None = 0.5,
              step: Callable[[np.ndarray, np.ndarray, np.ndarray], np.ndarray] | None = None) -> IKResult:
        """Iterate from ``q0`` towards ``target`` (see :func:`solve_ik` for the arguments)."""
        if mode not in MODES:
            raise ValueError(f"mode must be one of {', '.join(MODES)}, got {mode!r}")
        p_target, R_target = self._target(target, mode)
        tol, tol_rot, lam = _positive("tol", tol), _positive("tol_rot", tol_rot), _positive("lam", lam)
        max_iter = _positive("max_iter", max_iter, integer=True)
        stall_iter = _positive("stall_iter", stall_iter, integer=True)
        alpha = _positive("alpha", alpha)
        max_step = None if max_step is None else _positive("max_step", max_step)
        if alpha > 1:
            raise ValueError(f"alpha must lie in (0, 1] (a fraction of the linearised step), got {alpha}")
        if data is None:
            if self._scratch is None:
                self._scratch = mujoco.MjData(self.model)
            data = self._scratch
        elif data.qpos.shape[0] != self.model.nq:
            raise ValueError(f"data does not belong to this model: nq = {data.qpos.shape[0]}, model nq = {self.model.nq}")
        q = self._start(q0, data)
        pose = mode == "pose"
        model, sid, adr = self.model, self.site_id, self.qpos_adr
        hist, hist_rot = [], []
        best = (math.inf, q, math.inf, 0.0)  # (score, q, position error, orientation error)
        ref_score, ref_iter = math.inf, 0
        reason = "max_iter"
        k = 0
        for k in range(max_iter + 1):
            data.qpos[adr] = q
            J_pos, J_rot = site_jacobian(model, data, self.site, self.joints)  # runs mj_kinematics first
            e = p_target - data.site_xpos[sid]
            err_pos = float(np.linalg.norm(e))
            hist.append(err_pos)
            err_rot = 0.0
            if pose:
                e_rot = so3_log(R_target @ data.site_xmat[sid].reshape(3, 3).T, checked=False)
                err_rot = float(np.linalg.norm(e_rot))
                hist_rot.append(err_rot)
                e = np.concatenate([e, e_rot])
            score = float(np.linalg.norm(e))
            if score < best[0]:
                best = (score, q, err_pos, err_rot)
            if err_pos < tol and (not pose or err_rot < tol_rot):
                reason = "converged"
                break
            if score < ref_score * (1 - STALL_PROGRESS):
                ref_score, ref_iter = score, k
            elif k - ref_iter >= stall_iter:
                reason = "stalled"
                break
            if k == max_iter:
                break
            J = np.vstack([J_pos, J_rot]) if pose else J_pos
            dq = alpha * self._step(J, e, q, lam, step)
            biggest = float(np.abs(dq).max())
            if max_step is not None and biggest > max_step:
                dq *= max_step / biggest  # same direction, shorter: at most max_step per joint
            q = self._advance(q, dq)
        if reason == "converged":
            q_out, err_pos_out, err_rot_out = q, err_pos, err_rot
        else:
            _, q_out, err_pos_out, err_rot_out = best
        data.qpos[adr] = q_out
        mujoco.mj_kinematics(model, data)
        success = reason == "converged"
        return IKResult(
            q=q_out.copy(), success=success, iterations=k, residual=err_pos_out, reason=reason,
            message=self._message(reason, k, p_target, q_out, err_pos_out, err_rot_out if pose else None),
            history=np.array(hist), residual_rot=err_rot_out if pose else None,
            history_rot=np.array(hist_rot) if pose else None, mode=mode, joints=tuple(j.name for j in self.joints))

    def _step(self, J: np.ndarray, e: np.ndarray, q: np.ndarray, lam: float, step) -> np.ndarray:
        """One joint step Δq for the error e; joints held at a limit get no share of it.

        A joint sitting on a limit that the step would push further cannot help: clipping
        would throw its part of the step away and leave the other joints with a step that
        assumed it moved. So its column of J is zeroed and the step is solved again, which
        hands its share to the joints that can still move ("clamping").
        """
        solve = (lambda J_: dls_step_unchecked(J_, e, lam)) if step is None else (lambda J_: np.asarray(step(J_, e, q.copy()), dtype=float))
        dq = solve(J)
        for _ in range(2):
            if dq.shape != q.shape or not np.all(np.isfinite(dq)):
                raise ValueError(f"the step must be a finite vector of {q.size} joint changes, got {dq!r}")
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
        return np.where(self.limited, np.clip(q, self.lower, self.upper), q)

    def _message(self, reason: str, k: int, p_target, q, err_pos: float, err_rot: float | None) -> str:
        where = f"{err_pos:.3g} m from the target"
        if err_rot is not None:
            where += f" and {math.degrees(err_rot):.3g} deg off in orientation"
        if reason == "converged":
            return f"converged in {k} iteration{'s' if k != 1 else ''}: {where}"
        head = (f"stalled at {where} (no progress in the last iterations, {k} in all)" if reason == "stalled"
                else f"not converged after {k} iterations (max_iter), best {where}")
        return f"{head}; {self._diagnose(p_target, q)}"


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
    (0, 1], unknown site or joint, q0 outside the limits).
    """
    return IKSolver(model, site, joints).solve(target, data, q0=q0, mode=mode, lam=lam, alpha=alpha, tol=tol,
                                               tol_rot=tol_rot, max_iter=max_iter, stall_iter=stall_iter,
                                               max_step=max_step, step=step)
