"""Benchmark: the iterative IK solver (position-only and full pose) against the analytic one.

    .venv/bin/python benchmarks/ik_solvers.py [--n 1000] [--seed 0]

Targets: n reachable poses of arm6, made by FK of random in-limit configurations (fixed
seed). The iterative solver starts every solve from the same fixed configuration (all
joints at 0) with its default settings (printed); the analytic solver's time is per call of
solve, which returns all solutions of a pose. For each the script prints the success rate
and the median and 95th-percentile time per solve. Both solvers are built once; the times
are per solve, not per set-up.
"""

from __future__ import annotations

import argparse
import inspect
import time

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

from _timing import median_p95
from armbook.fk import KinematicChain
from armbook.ik import IKSolver
from armbook.so3 import angle_difference
from armbook.ik_analytic import SphericalWristIK
from armbook.models import load


def _times(label: str, seconds: list[float], successes: int, n: int, extra: str = "") -> None:
    med, p95 = median_p95(np.array(seconds) * 1e3)
    print(f"  {label:<28} success {successes / n:6.1%}   median {med:7.3f} ms   "
          f"95th percentile {p95:7.3f} ms{extra}")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1000, help="target poses")
    parser.add_argument("--seed", type=int, default=0, help="seed of the random configurations")
    args = parser.parse_args()
    if args.n < 1:
        parser.error("--n must be at least 1")
    model, data = load("arm6")
    chain = KinematicChain.from_model(model, "end_effector")
    Q_true = chain.sample_q(args.n, np.random.default_rng(args.seed))
    targets = [chain.fk(q) for q in Q_true]
    iterative = IKSolver(model, "end_effector")
    analytic = SphericalWristIK(model, "end_effector")
    q_start = np.zeros(chain.n)
    iterative.solve(targets[0][:3, 3], q0=q_start)  # warm-up (scratch data, caches)
    analytic.solve(targets[0])

    defaults = ", ".join(f"{p.name}={p.default!r}" for p in inspect.signature(IKSolver.solve).parameters.values()
                         if p.default is not inspect.Parameter.empty and p.name not in ("data", "q0", "mode"))
    print(f"{args.n:,} reachable poses of arm6 (FK of random in-limit q, seed {args.seed}); "
          f"iterative solves start from q = 0, settings at their defaults ({defaults})")
    for mode in ("position", "pose"):
        seconds, ok, iters = [], 0, []
        for T in targets:
            target = T[:3, 3] if mode == "position" else T
            t0 = time.perf_counter()
            result = iterative.solve(target, q0=q_start, mode=mode)
            seconds.append(time.perf_counter() - t0)
            ok += result.success
            iters.append(result.iterations)
        _times(f"iterative, {mode}", seconds, ok, args.n, f"   median {int(np.median(iters))} iterations")

    seconds, ok, worst, found, valid = [], 0, 0.0, 0, []
    for q, T in zip(Q_true, targets):
        t0 = time.perf_counter()
        result = analytic.solve(T)
        seconds.append(time.perf_counter() - t0)
        ok += bool(result.valid)
        worst = max([worst] + [s.fk_error for s in result.solutions])
        found += any(np.abs(angle_difference(s.q, q)).max() < 1e-9 for s in result.solutions)
        valid.append(len(result.valid))
    _times("analytic, all solutions", seconds, ok, args.n, "   (success: >= 1 solution within the limits)")
    counts = np.bincount(valid, minlength=9)
    print(f"  analytic: worst FK error {worst:.1e}; the generating q is among the solutions for {found}/{args.n}")
    print("  solutions within the limits per pose: " + ", ".join(f"{k}: {c}" for k, c in enumerate(counts) if c))


if __name__ == "__main__":
    main()
