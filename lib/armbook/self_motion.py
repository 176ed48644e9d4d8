"""Self-motion: the joints move along the null space while the tool is held still.

For a redundant arm (n joints, a task of m < n numbers) the joint motions Δq = N z with
N = I - J⁺J leave the tool where it is, to first order (:mod:`armbook.redundancy`).
Integrating q ← q + h N(q) z with finite steps h drifts: the first-order change of the tip
J h N z is zero, but the second-order one, (h²/2) times the curvature of p(q) along the
step, is not, and it accumulates over the s/h steps of a path of length s to about
s h κ / 2. One position-IK (Newton) step back to the held tip after every null step
leaves only a remainder of the order of the square of the per-step drift: nanometres for
steps of a few hundredths of a radian (:meth:`SelfMotion.correct`).

Units: q in rad (hinges), positions in m, J in m/rad.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import callable_, finite_vector, one_of, positive_number, whole_number
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.language import tr
from armbook.jacobian import PLANE_ROWS
from armbook.joints import check_q
from armbook.redundancy import (
    CENTRE_GAIN,
    RANK_RCOND,
    _centring_bias,
    _projector,
    joint_centring_bias,
    nullspace_projector,
)
from armbook.singularity import check_rcond

#: The most integration steps one call may take (a path each way, or settle): a bound on the run time.
MAX_STEPS = 100_000


@dataclass
class SelfMotionPath:
    """Configurations along a self-motion, ordered by the path parameter s (rad of joint travel).

    ``s`` (K,), ``Q`` (K, n) joint vectors, ``drift`` (K,) the tip's distance from the held
    position (m), ``stops``: why the path ends at each end (e.g. "j2 reaches its limit").
    """

    s: np.ndarray
    Q: np.ndarray
    drift: np.ndarray
    p_hold: np.ndarray
    stops: tuple[str, str] = ("", "")
    corrected: bool = True
    h: float = 0.0

    def index(self, s: float) -> int:
        """The index of the stored configuration nearest to path parameter s."""
        return int(np.argmin(np.abs(self.s - float(s))))

    def at(self, s: float) -> np.ndarray:
        """The stored configuration nearest to s (a copy): cheap, and the same every time."""
        return self.Q[self.index(s)].copy()


class SelfMotion:
    """Self-motion of one site's position: its task Jacobian, the null space, and paths in it.

    ``plane`` ("xz" for the book's planar arms, None for a 3-D task) picks the task rows;
    the task coordinates are then (x, z) instead of (x, y, z). ``joints``: default every
    hinge and slide on the path from the world to the site. Positions and Jacobians come from
    an :class:`armbook.arm.ArmState` with an MjData of its own, so the caller's data is untouched.

    :meth:`path` integrates a self-motion (tip held, joints moving along the null space),
    :meth:`settle` keeps applying the projected centring bias with the tip held, and
    :meth:`correct` is the position-IK step that pulls the tip back after a null-space step.
    ``projector``: a function J -> N used by :meth:`projector` and :meth:`path` in place of
    :func:`armbook.redundancy.nullspace_projector` (chapter 9 passes the reader's own).
    """

    def __init__(self, model: mujoco.MjModel, site: str, joints: list[str] | None = None, plane: str | None = None,
                 rcond: float = RANK_RCOND, projector: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        if not isinstance(site, str):
            raise InputTypeError(f"site must be a site name, got {site!r}")
        self.arm = ArmState(model, site, joints)
        self.model, self.site, self.joints = model, site, self.arm.joints
        self.lower, self.upper, self.limited = self.arm.lower, self.arm.upper, self.arm.limited
        if plane is not None:
            one_of("plane", plane, tuple(PLANE_ROWS))
        self.rows = None if plane is None else list(PLANE_ROWS[plane])
        self.plane = plane
        self.rcond = check_rcond(rcond)
        self._projector = None if projector is None else callable_("projector", projector)

    @property
    def n(self) -> int:
        return self.arm.n

    def _at(self, q) -> None:
        """Put the arm at q; q may lie outside the limits (a path step tries it before checking)."""
        self.arm.update_unchecked(finite_vector("q", q, self.n, f"the {self.n} joints"))

    def _task(self, points: np.ndarray) -> np.ndarray:
        return points if self.rows is None else points[..., self.rows]

    def tip(self, q) -> np.ndarray:
        """The site position in task coordinates (m): (x, z) for a planar task, else (x, y, z)."""
        self._at(q)
        return self._task(self.arm.site_position())

    def chain_points(self, q) -> np.ndarray:
        """Every joint's anchor and then the site, in task coordinates (m), shape (n + 1, 2 or 3).

        For a planar arm this is the drawing of the arm in its plane, base first.
        """
        self._at(q)
        return self._task(np.vstack([self.arm.joint_anchors(), self.arm.site_position()]))

    def jacobian(self, q) -> np.ndarray:
        """The task Jacobian at q (m/rad): 3 x n, or the 2 x n plane rows for a planar task."""
        self._at(q)
        return self._task(self.arm.site_jacobian()[0].T).T.copy()

    def projector(self, q) -> np.ndarray:
        """N(q) = I - J⁺J of the task at q (or the ``projector`` given to the constructor, applied to J(q))."""
        J = self.jacobian(q)
        if self._projector is None:
            return nullspace_projector(J, self.rcond)
        return np.asarray(self._projector(J), dtype=float)

    def correct(self, q, p_hold, iterations: int = 1, frozen=None) -> np.ndarray:
        """q after ``iterations`` Newton steps q ← q + J⁺ (p_hold - p(q)) back onto the held tip.

        The step is the minimum-norm joint change that removes the tip error to first order, so
        it moves q perpendicular to the null space and leaves the self-motion itself alone.
        ``frozen`` (bool per joint): joints that must not move (their columns of J are zeroed).
        """
        q = finite_vector("q", q, self.n, f"the {self.n} joints").copy()
        m = 3 if self.rows is None else len(self.rows)
        p_hold = finite_vector("p_hold", p_hold, m, f"the task's {m} coordinates")
        iterations = whole_number("iterations", iterations)
        if frozen is not None:
            frozen = np.asarray(frozen)
            if frozen.dtype != bool or frozen.shape != (self.n,):
                raise InputValueError(f"frozen must be {self.n} booleans (one per joint), got {frozen!r}")
        for _ in range(iterations):
            J = self.jacobian(q)
            if frozen is not None:
                J[:, frozen] = 0.0
            q = q + np.linalg.pinv(J, rcond=1e-8) @ (p_hold - self.tip(q))
        return q

    def _inside(self, q) -> np.ndarray:
        return ~self.limited | ((q >= self.lower) & (q <= self.upper))

    def _walk(self, q0: np.ndarray, z: np.ndarray, h: float, s_max: float, correct: bool) -> tuple[list, list, str]:
        p_hold = self.tip(q0)
        Q, drift = [q0.copy()], [0.0]
        q, d = q0.copy(), z.copy()
        steps = math.floor(s_max / h + 1e-9)
        for _ in range(steps):
            d = self.projector(q) @ d
            size = float(np.linalg.norm(d))
            if size < 1e-9:
                return Q, drift, tr("no null-space motion along this direction here")
            d /= size
            q_next = q + h * d
            if correct:
                q_next = self.correct(q_next, p_hold)
            outside = ~self._inside(q_next)
            if outside.any():
                return Q, drift, tr("{joints} reaches its limit",
                                    joints=", ".join(self.joints[k].name for k in np.flatnonzero(outside)))
            q = q_next
            Q.append(q.copy())
            drift.append(float(np.linalg.norm(self.tip(q) - p_hold)))
        return Q, drift, tr("s_max = {s_max:g} rad reached", s_max=s_max)

    def path(self, q_start, z, *, h: float = 0.02, s_max: float = math.pi, correct: bool = True,
             both_ways: bool = True) -> SelfMotionPath:
        """Integrate the self-motion from ``q_start`` along the null-space direction picked by z.

        Each step: d ← N(q) d / |N(q) d| (starting from d = z, then following the previous d, so
        the path goes on smoothly and never reverses), q ← q + h d, then with ``correct`` one
        :meth:`correct` step back to the tip position at q_start. The path parameter s is the
        joint-space length travelled (rad), negative for the way back along -z
        (``both_ways``). A path ends at a joint limit or at |s| = s_max.
        """
        q_start, _ = check_q(self.joints, q_start, name="q_start")
        z = finite_vector("z", z, self.n, f"the {self.n} joints")
        if np.linalg.norm(z) == 0:
            raise InputValueError("z must be a non-zero joint direction")
        h = positive_number("h", h)
        s_max = positive_number("s_max", s_max)
        if s_max / h > MAX_STEPS:
            raise InputValueError(f"s_max / h = {s_max / h:.3g} steps each way; at most {MAX_STEPS:,} "
                                  "(take a larger h or a smaller s_max)")
        Q_f, d_f, stop_f = self._walk(q_start, z, h, s_max, correct)
        if both_ways:
            Q_b, d_b, stop_b = self._walk(q_start, -z, h, s_max, correct)
        else:
            Q_b, d_b, stop_b = [q_start], [0.0], tr("not integrated")
        Q = np.array(Q_b[:0:-1] + Q_f)
        drift = np.array(d_b[:0:-1] + d_f)
        s = h * np.arange(-(len(Q_b) - 1), len(Q_f))
        return SelfMotionPath(s, Q, drift, self.tip(q_start), (stop_b, stop_f), correct, h)

    def settle(self, q_start, gain: float = CENTRE_GAIN, steps: int = 200, *, correct: bool = True,
               normalise: bool = False, fast: bool = True) -> np.ndarray:
        """Keep centring the joints in the null space with the tip held: ``steps`` times
        q ← q + N(q) b(q), b = k (q_c - q), each followed by a :meth:`correct` step.

        This is what the projected bias would go on doing if the IK iteration did not stop at
        its tolerance. N b need not point inwards for every joint (projecting mixes the joints):
        a step that would carry a joint past its limit is shortened so that the joint stops on
        it, and a joint on a limit that the step pushes outwards is held (its column of J is
        zeroed, N recomputed, and the other joints do the null-space motion without it).

        ``fast=True`` runs :meth:`_settle_fast`, the same arithmetic without the per-step input
        checks; ``fast=False`` the loop below, the readable version the tests compare it with.
        """
        q, _ = check_q(self.joints, q_start, name="q_start")
        gain = positive_number("gain", gain)
        steps = whole_number("steps", steps)
        if steps > MAX_STEPS:
            raise InputValueError(f"steps must be at most {MAX_STEPS:,}, got {steps:,}")
        if not isinstance(fast, bool):
            raise InputTypeError(f"fast must be True or False, got {fast!r}")
        p_hold = self.tip(q)
        if fast:
            return self._settle_fast(q, p_hold, gain, steps, correct, normalise)
        for _ in range(steps):
            b = joint_centring_bias(q, self.lower, self.upper, gain, normalise=normalise)
            J = self.jacobian(q)
            frozen = np.zeros(self.n, dtype=bool)
            for _ in range(self.n):  # hold the joints that sit on a limit the step pushes them through
                J_free = J.copy()
                J_free[:, frozen] = 0.0
                dq = nullspace_projector(J_free, self.rcond) @ b
                dq[frozen] = 0.0
                pushed = self.limited & ~frozen & (((q <= self.lower) & (dq < 0)) | ((q >= self.upper) & (dq > 0)))
                if not pushed.any():
                    break
                frozen |= pushed
            # a joint that the whole step would carry past its limit stops on it: shorten the step
            with np.errstate(divide="ignore", invalid="ignore"):
                room = np.where(dq > 0, (self.upper - q) / dq, np.where(dq < 0, (self.lower - q) / dq, np.inf))
            room = np.where(self.limited, room, np.inf)
            dq = dq * min(1.0, float(room.min()))
            q = q + dq
            if correct:
                q = self.correct(q, p_hold, frozen=frozen)
            q = np.where(self.limited, np.clip(q, self.lower, self.upper), q)
        return q

    def _settle_fast(self, q, p_hold, gain, steps, correct, normalise) -> np.ndarray:
        """:meth:`settle`'s loop on checked inputs: the same operations in the same order, the same
        bits, without re-checking q, J and p_hold at every step (and one kinematics pass for the
        correction's J and tip instead of two, at the same q)."""
        lower, upper, limited, n, rcond = self.lower, self.upper, self.limited, self.n, self.rcond
        arm, task = self.arm, self._task

        def jacobian(q):  # :meth:`jacobian` without its check; leaves the arm at q
            arm.update_unchecked(q)
            return task(arm.site_jacobian()[0].T).T.copy()

        for _ in range(steps):
            b = _centring_bias(q, lower, upper, gain, normalise)
            J = jacobian(q)
            frozen = np.zeros(n, dtype=bool)
            for _ in range(n):
                J_free = J.copy()
                J_free[:, frozen] = 0.0
                dq = _projector(J_free, rcond) @ b
                dq[frozen] = 0.0
                pushed = limited & ~frozen & (((q <= lower) & (dq < 0)) | ((q >= upper) & (dq > 0)))
                if not pushed.any():
                    break
                frozen |= pushed
            with np.errstate(divide="ignore", invalid="ignore"):
                room = np.where(dq > 0, (upper - q) / dq, np.where(dq < 0, (lower - q) / dq, np.inf))
            room = np.where(limited, room, np.inf)
            dq = dq * min(1.0, float(room.min()))
            q = q + dq
            if correct:  # :meth:`correct`, one iteration
                J = jacobian(q)
                J[:, frozen] = 0.0
                q = q + np.linalg.pinv(J, rcond=1e-8) @ (p_hold - task(arm.site_position()))
            q = np.where(limited, np.clip(q, lower, upper), q)
        return q
