"""Chapter 9's study: the three ways of adding the centring bias, solved over many targets.

The concept (the null-space projector, the centring bias, the naive and projected steps) is
:mod:`armbook.redundancy`; this module runs them side by side, with the same start, λ, α and
stopping rules, and summarises the outcome.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook.errors import InputValueError
from armbook.ik import IKResult, IKSolver
from armbook.redundancy import (
    CENTRE_GAIN,
    IK_DAMPING,
    limit_margin,
    naive_bias,
    projected_bias,
)

VARIANTS = ("no bias", "naive", "projected")


@dataclass
class VariantRuns:
    """One variant's solves over a list of targets.

    ``residual``: what solve_ik returned, |p_target - p(q)| of its best q (m);
    ``final``: the error at the last iteration (m), where the naive iteration settles;
    ``margin``: :func:`limit_margin` of the returned q.
    """

    name: str
    results: list[IKResult]
    residual: np.ndarray
    final: np.ndarray
    success: np.ndarray
    iterations: np.ndarray
    margin: np.ndarray

    @property
    def success_rate(self) -> float:
        return float(self.success.mean())


def summarise(values) -> tuple[float, float, float]:
    """(median, 90th percentile, max) of a sample."""
    v = np.asarray(values, dtype=float)
    return float(np.median(v)), float(np.percentile(v, 90)), float(v.max())


def bias_study(model: mujoco.MjModel, targets, *, site: str = "end_effector", q0=None, gain: float = CENTRE_GAIN,
               lam: float = IK_DAMPING, alpha: float = 0.5, max_iter: int = 200, stall_iter: int = 25,
               variants: Sequence[str] = VARIANTS, naive_alpha: float | None = None) -> dict[str, VariantRuns]:
    """Solve every target (position mode) with each variant; the same start, λ, α and stopping rules.

    ``variants``: any of "no bias" (solve_ik's own DLS step), "naive" (:func:`naive_bias`) and
    "projected" (:func:`projected_bias`). ``q0``: the start for every target (default q = 0,
    clipped into the limits). ``naive_alpha``: see :func:`naive_bias`.
    """
    solver = IKSolver(model, site)
    lower, upper = solver.lower, solver.upper
    q_start = np.clip(np.zeros(len(solver.joints)), lower, upper) if q0 is None else np.asarray(q0, float)
    hooks = {"no bias": None,
             "naive": naive_bias(lower, upper, gain=gain, lam=lam, alpha=naive_alpha),
             "projected": projected_bias(lower, upper, gain=gain, lam=lam)}
    out = {}
    for name in variants:
        if name not in hooks:
            raise InputValueError(f"unknown variant {name!r}; choose from {', '.join(hooks)}")
        runs = [solver.solve(p, q0=q_start, lam=lam, alpha=alpha, max_iter=max_iter, stall_iter=stall_iter,
                             step=hooks[name]) for p in targets]
        out[name] = VariantRuns(
            name, runs, np.array([r.residual for r in runs]), np.array([r.history[-1] for r in runs]),
            np.array([r.success for r in runs]), np.array([r.iterations for r in runs]),
            np.array([limit_margin(r.q, lower, upper) for r in runs]))
    return out


#: The first null-space direction (joint space, rad) the chapter's self-motion follows from the
#: planar 3-link arm's "folded" keyframe (tip at about (-0.03, 0.63) m): z = e1, "turn j1".
SELF_MOTION_DIRECTION = np.array([1.0, 0.0, 0.0])
