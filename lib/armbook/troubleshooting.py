"""Helpers for the troubleshooting gallery (chapter 10): the bugs, reproduced on purpose.

The book's solver (:func:`armbook.ik.solve_ik`) already contains every fix the gallery
talks about. To *show* a symptom we need the loop without them, the one a first IK
implementation usually is:

    repeat:  e = p_target - p(q)                      (m)
             Δq = J⁺ e   or   Jᵀ (J Jᵀ + λ² I)⁻¹ e     (rad)
             q  = q + α Δq                             (no clipping, no step limit, no stall test)

:func:`naive_ik` is that loop, and it records every iterate so that a notebook can print or
plot what the joints did. :func:`distinct_configurations` tells apart the different answers
several starts give. (The quick distance test's shoulder and lengths come from
:func:`armbook.workspace.reach_bound`; the gallery's plots are in :mod:`armbook.demos.troubleshooting`.)

Units: positions and lengths in m, hinge angles in rad.
"""

from __future__ import annotations

from dataclasses import dataclass

import mujoco
import numpy as np

from armbook.models import check_data
from armbook._checks import (
    finite_matrix,
    finite_vector,
    float_array,
    positive_number,
    whole_number,
)
from armbook.arm import ArmState
from armbook.errors import InputTypeError, InputValueError
from armbook.singularity import dls_step, pinv_step
from armbook.so3 import angle_difference

STEPS = ("pinv", "dls")


# --- the loop without safeguards ------------------------------------------------------------


@dataclass(frozen=True)
class NaiveRun:
    """Every iterate of :func:`naive_ik`.

    ``q``: (k + 1, n) joint vectors, ``q[0]`` the start (rad); ``error``: (k + 1,) position
    error |p_target - p(q)| at each of them (m); ``joints``: the joint names, in column order;
    ``lower``/``upper``: their limits (the loop ignores them; they are here to compare).
    """

    q: np.ndarray
    error: np.ndarray
    joints: tuple[str, ...]
    lower: np.ndarray
    upper: np.ndarray
    tol: float

    @property
    def iterations(self) -> int:
        """Number of steps taken."""
        return len(self.q) - 1

    @property
    def converged(self) -> bool:
        """True if the last iterate is within ``tol`` of the target."""
        return bool(self.error[-1] < self.tol)

    @property
    def steps(self) -> np.ndarray:
        """(k,) the largest single-joint change |Δq_i| of each step (rad)."""
        return np.abs(np.diff(self.q, axis=0)).max(axis=1) if self.iterations else np.zeros(0)

    @property
    def step_norms(self) -> np.ndarray:
        """(k,) the length ‖Δq‖ of each step (rad)."""
        return np.linalg.norm(np.diff(self.q, axis=0), axis=1) if self.iterations else np.zeros(0)

    def outside_limits(self, k: int = -1) -> list[str]:
        """Names of the joints whose value at iterate ``k`` (default the last) is outside its range."""
        q = self.q[k]
        return [n for n, v, lo, hi in zip(self.joints, q, self.lower, self.upper) if v < lo or v > hi]


def naive_ik(model: mujoco.MjModel, data: mujoco.MjData, target, *, site: str, q0,
             step: str = "pinv", alpha: float = 1.0, lam: float = 0.02, iterations: int = 30,
             clip: bool = False, tol: float = 1e-4) -> NaiveRun:
    """The textbook position IK loop, with none of :func:`armbook.ik.solve_ik`'s safeguards.

    From ``q0`` (rad, one value per hinge on the path to ``site``), repeat ``iterations``
    times or until |e| < ``tol`` (m): e = target - p(q), Δq = J⁺ e (``step="pinv"``) or the DLS
    step Jᵀ (J Jᵀ + λ² I)⁻¹ e (``step="dls"``, damping ``lam`` in m/rad), q ← q + α Δq, and,
    only with ``clip=True``, q ← clip(q, q_min, q_max). No step limit, no stall detection, no
    special care at the limits: whatever the joints do is recorded. ``data.qpos`` is
    overwritten (it holds the last iterate on return).
    """
    if step not in STEPS:
        raise InputValueError(f"step must be one of {', '.join(STEPS)}, got {step!r}")
    iterations = whole_number("iterations", iterations)
    alpha, tol = positive_number("alpha", alpha), positive_number("tol", tol)
    if not isinstance(site, str):
        raise InputTypeError(f"site must be a site name, got {site!r}")
    arm = ArmState(model, site, data=check_data(model, data))
    p_target = finite_vector("target", target, 3)
    q = finite_vector("q0", q0, arm.n).copy()
    lower, upper = arm.lower, arm.upper
    Q, E = [q.copy()], []
    for k in range(iterations + 1):
        arm.update_unchecked(q)  # no range check: the plain loop lets the joints go anywhere
        J_pos, _ = arm.site_jacobian()
        e = p_target - arm.site_position()
        E.append(float(np.linalg.norm(e)))
        if E[-1] < tol or k == iterations:
            break
        dq = pinv_step(J_pos, e) if step == "pinv" else dls_step(J_pos, e, lam)
        q = q + alpha * dq
        if clip:
            q = np.clip(q, lower, upper)
        Q.append(q.copy())
    return NaiveRun(np.array(Q), np.array(E), arm.names, lower, upper, tol)


# --- several answers to one question -------------------------------------------------------------


def distinct_configurations(Q, tol: float = 1e-3) -> list[np.ndarray]:
    """The different joint vectors among the rows of ``Q`` (rad), comparing angles modulo 2π.

    Two rows count as the same configuration if every joint differs by less than ``tol`` rad
    after wrapping the difference into [-π, π) (J6 at +300° is J6 at -60°). Returns the first
    row of each group, in order of first appearance.
    """
    Q = finite_matrix("Q", np.atleast_2d(float_array("Q", Q)), "configurations x joints")
    tol = positive_number("tol", tol)
    kept: list[np.ndarray] = []
    for q in Q:
        if not any(np.abs(angle_difference(q, k)).max() < tol for k in kept):
            kept.append(q.copy())
    return kept
