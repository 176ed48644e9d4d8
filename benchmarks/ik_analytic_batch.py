"""Benchmark: the batched closed-form IK against the single solve and the iterative peers, in one run.

    .venv/bin/python benchmarks/ik_analytic_batch.py [--n 1000]

On N seeded reachable arm6 poses (FK of in-limit configurations): the time per pose of one
``solve_batch`` call over all N, of ``SphericalWristIK.solve`` pose by pose, and the median time
per solve of each iterative solver in pose mode (armbook's and, when installed, dm_control's
and mink's, through the adapters of ``benchmarks/peers.py``). Prints the ratios and checks that
the batch found an in-limit solution for every pose, verified by FK. Nothing is asserted about times.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

import ik_bench
from armbook.fk import KinematicChain
from armbook.ik_analytic import SphericalWristIK
from armbook.ik_analytic_batch import solve_batch
from armbook.models import load


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=1000, help="poses")
    args = parser.parse_args(argv)
    model, _ = load("arm6")
    chain = KinematicChain.from_model(model, "end_effector")
    ik = SphericalWristIK(model)
    p, R = chain.fk_batch(chain.sample_q(args.n, np.random.default_rng(2024)), with_rotation=True)
    T = np.zeros((args.n, 4, 4))
    T[:, :3, :3], T[:, :3, 3], T[:, 3, 3] = R, p, 1.0

    solve_batch(ik, T[: min(10, args.n)])  # warm-up
    started = time.perf_counter()
    batch = solve_batch(ik, T)
    batch_us = 1e6 * (time.perf_counter() - started) / args.n

    def per_solve_us(fn, poses) -> float:
        fn(poses[0])
        times = []
        for T_k in poses:
            t0 = time.perf_counter()
            fn(T_k)
            times.append(time.perf_counter() - t0)
        return 1e6 * statistics.median(times)

    sample = T[: min(300, args.n)]
    rows = {"armbook analytic, one pose per call": per_solve_us(ik.solve, sample)}
    solvers, _ = ik_bench.build_solvers(model, chain, np.zeros(chain.n))
    for name in ("armbook iterative", "dm_control", "mink"):
        if (name, "pose") in solvers:
            rows[f"{name}, pose mode (median per solve)"] = per_solve_us(solvers[(name, "pose")], sample)
    print(f"{args.n} poses; batched: {batch_us:.2f} µs per pose (one call); "
          f"{int((batch.n_valid >= 1).sum())} of {args.n} with an in-limit solution; "
          f"largest FK error {np.nanmax(batch.fk_error):.1e}; {int(batch.degenerate.sum())} degenerate poses")
    for label, us in rows.items():
        print(f"  {label:<45} {us:9.1f} µs   ratio to the batch {us / batch_us:7.1f}x")
    peers = {k: v for k, v in rows.items() if k.startswith(("dm_control", "mink"))}
    if peers:
        fastest = min(peers, key=peers.get)
        print(f"goal: batched analytic at least 100x faster per pose than the fastest iterative peer "
              f"({fastest.split(',')[0]}): {peers[fastest] / batch_us:.1f}x -> "
              f"{'met' if peers[fastest] / batch_us >= 100 else 'NOT met'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
