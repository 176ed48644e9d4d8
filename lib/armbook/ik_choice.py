"""Choosing one of several IK solutions: nearest, a preferred branch, or the least weighted motion.

The analytic solver (:mod:`armbook.ik_analytic`) returns up to 8 answers for one pose; a robot
needs one. Each strategy looks only at the answers within the joint limits (unless told
otherwise), and compares joint angles modulo 2π where a joint's range allows two copies of an
angle (J6 at ±360°). Angles in rad.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from armbook._checks import finite_vector
from armbook.errors import InputTypeError, InputValueError
from armbook.ik_analytic import AnalyticIK, Solution

STRATEGIES = ("nearest", "within_limits", "least_motion")


def select_solution(solutions: AnalyticIK | Sequence[Solution], q_current, strategy: str = "nearest", *,
                    weights=None, allow_limit_breaks: bool = False) -> Solution | None:
    """Pick one of several IK solutions; None if no solution qualifies.

    Strategies (each considers only solutions within the joint limits unless
    ``allow_limit_breaks``):

    * ``"nearest"``: the smallest ‖q - q_current‖ (rad), the smoothest next move;
    * ``"within_limits"``: the first solution that respects every limit, in the fixed branch
      order (front, elbow up, no flip first), i.e. a preferred configuration, whatever the
      current q;
    * ``"least_motion"``: the smallest weighted motion sqrt(Σ w_k (q_k - q_current,k)²), with
      ``weights`` (used by this strategy only) defaulting to the mass each joint swings (kg, read
      from the model: big joints weigh more). With weights in kg the cost is in √kg·rad; only the
      ratios of the weights change the choice. A proxy for effort, not an energy (that would need
      each joint's inertia and the speed of the move).

    For "nearest" and "least_motion" each angle is first moved by a multiple of 2π as close to
    ``q_current`` as its range allows (J6 at +300° and at -60° is the same tool roll, but not
    the same motion), and the returned Solution carries that q.
    """
    if isinstance(solutions, AnalyticIK):
        solutions = solutions.solutions
    if not isinstance(solutions, (list, tuple)) or not all(isinstance(s, Solution) for s in solutions):
        raise InputTypeError(f"solutions must be an AnalyticIK result or a list of its Solutions, got {solutions!r}")
    solutions = list(solutions)
    if strategy not in STRATEGIES:
        raise InputValueError(f"unknown strategy {strategy!r}; use one of {', '.join(STRATEGIES)}")
    if not solutions:
        return None
    n = len(solutions[0].q)
    q_current = finite_vector("q_current", q_current, n)
    pool = solutions if allow_limit_breaks else [s for s in solutions if s.within_limits]
    if not pool:
        return None
    if strategy == "within_limits":
        return pool[0]
    if weights is None:
        space = solutions[0].space
        w = space.weights if (strategy == "least_motion" and space is not None) else np.ones(n)
    else:
        w = finite_vector("weights", weights, n)
        if np.any(w < 0):
            raise InputValueError(f"weights must be >= 0, got {w}")
    if strategy == "nearest":
        w = np.ones(n)
    best, best_cost = None, math.inf
    for s in pool:
        q = s.space.nearest_alias(s.q, q_current) if s.space is not None else s.q
        cost = float(np.sqrt(np.sum(w * (q - q_current) ** 2)))
        if cost < best_cost:
            best, best_cost = (s if q is s.q else _with_q(s, q)), cost
    return best


def _with_q(s: Solution, q: np.ndarray) -> Solution:
    inside = s.space.within(q) if s.space is not None else np.ones(len(q), bool)
    breaks = tuple(n for n, ok in zip(s.space.names, inside) if not ok) if s.space is not None else ()
    return Solution(q, not breaks, s.branch, s.fk_error, breaks, s.shoulder, s.elbow, s.wrist, s.space)


def motion_cost(q_from, q_to, weights=None) -> float:
    """sqrt(Σ w_k (q_to,k - q_from,k)²) in rad (weights default to 1): the cost "least_motion" minimises."""
    q_from, q_to = finite_vector("q_from", q_from), finite_vector("q_to", q_to)
    if q_from.shape != q_to.shape:
        raise InputValueError(f"q_from and q_to differ in length: {q_from.shape} vs {q_to.shape}")
    w = np.ones_like(q_from) if weights is None else finite_vector("weights", weights, len(q_from))
    return float(np.sqrt(np.sum(w * (q_to - q_from) ** 2)))
