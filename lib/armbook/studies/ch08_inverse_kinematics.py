"""Chapter 8's studies: the selection strategies compared, where the iterative solver lands, and
how many analytic solutions lie within the limits, each over many seeded poses."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import mujoco
import numpy as np

from armbook._checks import positive_number, whole_number
from armbook.errors import InputValueError
from armbook.ik import IKSolver
from armbook.ik_analytic import AnalyticIK, SphericalWristIK
from armbook.ik_choice import STRATEGIES, select_solution
from armbook.so3 import angle_difference


@dataclass(frozen=True)
class StrategyStats:
    """How one selection strategy did over many (current q, target pose) pairs.

    ``mean_motion``: mean ‖Δq‖ (rad); ``mean_weighted``: mean weighted motion sqrt(Σ w_k Δq_k²) with
    the least-motion weights (the mass each joint swings, kg) divided by their mean, so that w_k is
    dimensionless and the result is in rad, comparable with ``mean_motion`` (with the raw weights
    in kg it would be in √kg·rad); ``mean_largest``: mean of the largest single-joint move (rad);
    ``agrees_with_nearest``: fraction of cases in which it chose the same branch as "nearest";
    ``none``: cases with no solution it could take.
    """

    strategy: str
    mean_motion: float
    mean_weighted: float
    mean_largest: float
    agrees_with_nearest: float
    none: int


def compare_strategies(results: Sequence[AnalyticIK], Q_current, strategies: Sequence[str] = STRATEGIES) -> list[StrategyStats]:
    """Apply each strategy to each (result, q_current) pair and summarise the joint motion it asks for."""
    Q_current = np.asarray(Q_current, dtype=float)
    if len(results) != len(Q_current):
        raise InputValueError(f"{len(results)} results but {len(Q_current)} current configurations")
    picks = {s: [select_solution(r, q, s) for r, q in zip(results, Q_current)] for s in strategies}
    nearest = picks.get("nearest") or [select_solution(r, q, "nearest") for r, q in zip(results, Q_current)]
    stats = []
    for s in strategies:
        rows = [(p, n, q) for p, n, q in zip(picks[s], nearest, Q_current) if p is not None]
        if not rows:
            stats.append(StrategyStats(s, math.nan, math.nan, math.nan, math.nan, len(Q_current)))
            continue
        dq = np.array([p.q - q for p, _, q in rows])
        w = rows[0][0].space.weights / rows[0][0].space.weights.mean()  # dimensionless: the mean joint counts 1
        stats.append(StrategyStats(
            s, float(np.linalg.norm(dq, axis=1).mean()), float(np.sqrt((w * dq**2).sum(axis=1)).mean()),
            float(np.abs(dq).max(axis=1).mean()),
            float(np.mean([n is not None and p.branch == n.branch for p, n, _ in rows])),
            len(Q_current) - len(rows)))
    return stats


@dataclass(frozen=True)
class LandingStudy:
    """Where the iterative solver lands, compared with the analytic solutions (counts of targets).

    ``nearest``: converged to the analytic solution nearest its start (‖q - q_start‖ with 2π
    aliases, among those within the limits); ``other``: converged to another analytic solution;
    ``failed``: did not converge (``failed_at_limit`` of them with some joint on a limit);
    ``unmatched``: converged to no analytic solution (should be 0).
    """

    n: int
    nearest: int
    other: int
    failed: int
    unmatched: int
    failed_at_limit: int = 0

    @property
    def fraction_nearest(self) -> float:
        return self.nearest / self.n

    @property
    def fraction_nearest_of_converged(self) -> float:
        converged = self.nearest + self.other + self.unmatched
        return self.nearest / converged if converged else math.nan


def landing_study(model: mujoco.MjModel, n: int = 200, seed: int = 0, *, site: str = "end_effector",
                  match_tol: float = 1e-4, **solver_options) -> LandingStudy:
    """Solve ``n`` seeded reachable poses (FK of random in-limit q) iteratively in pose mode
    from random in-limit starts, and classify each answer against the analytic solutions.

    The iterative solve runs to 1e-8 (m and rad) so that its answer can be matched to an
    analytic solution to ``match_tol`` rad per joint (modulo 2π).
    """
    match_tol = positive_number("match_tol", match_tol)
    n = whole_number("n", n)
    analytic = SphericalWristIK(model, site)
    iterative = IKSolver(model, site)
    rng = np.random.default_rng(seed)
    Q_true = analytic.chain.sample_q(n, rng)
    Q_start = analytic.chain.sample_q(n, rng)
    options = dict(tol=1e-8, tol_rot=1e-8) | solver_options
    nearest = other = failed = unmatched = at_limit = 0
    lower, upper = analytic.space.lower, analytic.space.upper
    for q_true, q_start in zip(Q_true, Q_start):
        T = analytic.chain.fk(q_true)
        result = iterative.solve(T, q0=q_start, mode="pose", **options)
        if not result.success:
            failed += 1
            at_limit += bool(np.any((np.abs(result.q - lower) < 1e-9) | (np.abs(result.q - upper) < 1e-9)))
            continue
        solutions = analytic.solve(T)
        if min(np.abs(angle_difference(s.q, result.q)).max() for s in solutions.solutions) > match_tol:
            unmatched += 1
            continue
        best = select_solution(solutions, q_start, "nearest")
        if best is not None and np.abs(angle_difference(best.q, result.q)).max() <= match_tol:
            nearest += 1
        else:
            other += 1
    return LandingStudy(n, nearest, other, failed, unmatched, at_limit)


def solution_counts(model: mujoco.MjModel, n: int = 1000, seed: int = 0, *, site: str = "end_effector") -> np.ndarray:
    """For ``n`` seeded reachable poses (FK of random in-limit q): how many analytic solutions
    respect every joint limit, one count per pose."""
    analytic = SphericalWristIK(model, site)
    Q = analytic.chain.sample_q(n, np.random.default_rng(seed))
    return np.array([len(analytic.solve(analytic.chain.fk(q)).valid) for q in Q])
