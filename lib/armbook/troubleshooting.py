"""Helpers for the troubleshooting gallery (chapter 10): the bugs, reproduced on purpose.

The book's solver (:func:`armbook.ik.solve_ik`) already contains every fix the gallery
talks about. To *show* a symptom we need the loop without them, the one a first IK
implementation usually is:

    repeat:  e = p_target - p(q)                      (m)
             Δq = J⁺ e   or   Jᵀ (J Jᵀ + λ² I)⁻¹ e     (rad)
             q  = q + α Δq                             (no clipping, no step limit, no stall test)

:func:`naive_ik` is that loop, and it records every iterate so that a notebook can print or
plot what the joints did. The other helpers read from the model what the quick distance
test needs (:func:`chain_lengths`), tell apart the different answers several starts give
(:func:`distinct_configurations`), and draw the gallery's two small plots.

Units: positions and lengths in m, hinge angles in rad.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import mujoco
import numpy as np
from matplotlib.figure import Figure

from armbook._checks import finite_vector
from armbook.frames import angle_difference
from armbook.ik import path_joints
from armbook.jacobian import site_jacobian
from armbook.models import joint_id, site_id
from armbook.plots import DPI, StaticFigure
from armbook.singularity import dls_step, pinv_step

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
        raise ValueError(f"step must be one of {', '.join(STEPS)}, got {step!r}")
    if isinstance(iterations, bool) or not isinstance(iterations, (int, np.integer)) or iterations < 1:
        raise ValueError(f"iterations must be a whole number >= 1, got {iterations!r}")
    alpha = float(alpha)
    if not (math.isfinite(alpha) and alpha > 0):
        raise ValueError(f"alpha must be a finite number > 0, got {alpha}")
    tol = float(tol)
    if not (math.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a finite number > 0, got {tol}")
    joints = path_joints(model, site)
    p_target = finite_vector("target", target, 3)
    q = finite_vector("q0", q0, len(joints)).copy()
    sid = site_id(model, site)
    adr = [j.qpos_adr for j in joints]
    lower = np.array([j.lower for j in joints])
    upper = np.array([j.upper for j in joints])
    Q, E = [q.copy()], []
    for k in range(iterations + 1):
        data.qpos[adr] = q
        J_pos, _ = site_jacobian(model, data, site, joints)  # recomputes the kinematics first
        e = p_target - data.site_xpos[sid]
        E.append(float(np.linalg.norm(e)))
        if E[-1] < tol or k == iterations:
            break
        dq = pinv_step(J_pos, e) if step == "pinv" else dls_step(J_pos, e, lam)
        q = q + alpha * dq
        if clip:
            q = np.clip(q, lower, upper)
        Q.append(q.copy())
    return NaiveRun(np.array(Q), np.array(E), tuple(j.name for j in joints), lower, upper, tol)


# --- reading link lengths from the model ----------------------------------------------------


def chain_lengths(model: mujoco.MjModel, site: str, from_joint: str) -> tuple[np.ndarray, list[float]]:
    """(p_world_base, lengths): where the quick distance test measures from, and the link lengths.

    ``p_world_base`` is the anchor of ``from_joint`` at the model's reference configuration
    (qpos0), in m; ``lengths`` are the distances between the anchors of consecutive hinges on
    the path from that joint to ``site``, and from the last anchor to the site (m). Each such
    distance is fixed whatever the joints do (both points sit in one body), so by the
    triangle inequality the site is never farther than their sum from the base anchor, as long
    as that anchor itself stays put (true for a joint whose anchor lies on every earlier axis,
    such as arm6's J2 on the J1 axis). Anchors that coincide (a spherical wrist) add no length
    and are skipped. A slide joint on the way raises ValueError: its length is not fixed.
    """
    chain = path_joints(model, site)
    names_ = [j.name for j in chain]
    if from_joint not in names_:
        joint_id(model, from_joint)  # unknown name: UnknownNameError naming the joints
        raise ValueError(f"joint {from_joint!r} is not on the path to site {site!r} ({', '.join(names_)})")
    rest = chain[names_.index(from_joint):]
    slides = [j.name for j in rest if j.kind != "hinge"]
    if slides:
        raise ValueError(f"slide joint(s) {', '.join(slides)} between {from_joint!r} and {site!r}: "
                         "a slide has no fixed length")
    scratch = mujoco.MjData(model)
    mujoco.mj_kinematics(model, scratch)
    points = [scratch.xanchor[joint_id(model, j.name)].copy() for j in rest]
    points.append(scratch.site_xpos[site_id(model, site)].copy())
    steps = np.linalg.norm(np.diff(np.array(points), axis=0), axis=1)
    return points[0], [float(s) for s in steps if s > 1e-12]


# --- several answers to one question -------------------------------------------------------------


def distinct_configurations(Q, tol: float = 1e-3) -> list[np.ndarray]:
    """The different joint vectors among the rows of ``Q`` (rad), comparing angles modulo 2π.

    Two rows count as the same configuration if every joint differs by less than ``tol`` rad
    after wrapping the difference into [-π, π) (J6 at +300° is J6 at -60°). Returns the first
    row of each group, in order of first appearance.
    """
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    if Q.ndim != 2 or Q.size == 0 or not np.all(np.isfinite(Q)):
        raise ValueError(f"Q must be a non-empty, finite (N, n) array of joint vectors, got shape {Q.shape}")
    if not (math.isfinite(tol) and tol > 0):
        raise ValueError(f"tol must be a finite number > 0, got {tol}")
    kept: list[np.ndarray] = []
    for q in Q:
        if not any(np.abs(angle_difference(q, k)).max() < tol for k in kept):
            kept.append(q.copy())
    return kept


# --- the gallery's plots ---------------------------------------------------------------------


def error_figure(panels: Mapping[str, Mapping[str, Sequence[float]]], *, tol: float | None = None,
                 ylabel: str = "position error [m]", logy: bool = True) -> StaticFigure:
    """One panel per entry of ``panels`` (title -> {label: values per iteration}), side by side."""
    if not panels:
        raise ValueError("panels must hold at least one panel")
    fig = Figure(figsize=(4.0 * len(panels), 3.0), dpi=DPI, layout="constrained")
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (title, curves) in zip(axes, panels.items()):
        for label, values in curves.items():
            y = np.asarray(values, dtype=float)
            ax.plot(np.arange(len(y)), np.maximum(y, 1e-9) if logy else y, ".-", lw=1.3, ms=3, label=label)
        if logy:
            ax.set_yscale("log")
        if tol is not None:
            ax.axhline(tol, color="0.4", ls="--", lw=1)
        ax.set_xlabel("iteration")
        ax.set_ylabel(ylabel)
        ax.set_title(title, fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
    return StaticFigure(fig, "; ".join(panels))
