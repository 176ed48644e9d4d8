"""Benchmark: armbook against the tools a reader would otherwise use, side by side in one run.

    .venv/bin/python benchmarks/compare.py [--targets 1000] [--unreachable 300] [--out benchmarks/RESULTS.md]
    .venv/bin/python benchmarks/compare.py --smoke --out /tmp/results.md      (a few of everything, ~30 s)

On the same 6-axis model (models/arm6.xml, site end_effector, joints j1..j6) and the same
seeded targets, in this one process:

1. IK (benchmarks/ik_bench.py). armbook's iterative solver (position-only and full pose; with
   the full step α = 1 and the joint-speed cap max_step, and with the library default α = 0.5),
   its batched form (armbook.ik_batch, all targets in one call) and its analytic solver against
   ikpy, dm_control and mink (adapters in benchmarks/peers.py).
   Every answer is judged here, not by the solver: MuJoCo's mj_kinematics recomputes the site
   pose from the returned q, and the answer counts as a success only if the position error is
   < 1e-4 m (and the orientation error < 1e-3 rad in pose mode) AND every joint is inside its
   range. Per solver and mode: success rate, false successes (the solver says "success" but
   FK or the limits refute it), answers that reach the target but break a limit, and the
   median and 95th-percentile wall time per solve. Unreachable targets: how many each solver
   reports as failures, and its false successes. The solvers take turns in blocks of targets
   (see ik_bench.run_interleaved), so that load from other processes falls on all of them
   alike. cProfile profiles of the armbook solvers and of the one-pose FK.
2. FK (benchmarks/fk_demos_book.py). armbook's batched, vectorised FK against a Python loop
   over mj_kinematics, over armbook's one-pose FK and over ikpy's forward_kinematics, in ns
   per configuration.
3. Interaction. The median slider-update time of each chapter's main demo, built by its
   builder in lib/armbook/demos and moved through one control.
4. The book. Every notebook executed in a fresh kernel (nbconvert's ExecutePreprocessor, as
   lib/armbook/authoring.py does, but nothing is written back), with the sum.

The report (benchmarks/report.py: machine, package versions, date, the goals as measured
ratios with computed verdicts, every table) goes to --out and to stdout. A peer that is not
installed gets rows that say so. Nothing is asserted about times.
"""

from __future__ import annotations

import argparse
import datetime
import os
import sys
import time
from pathlib import Path

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

import fk_demos_book
import ik_bench
import report
from armbook.fk import KinematicChain
from armbook.ik_analytic import SphericalWristIK
from armbook.models import load

REPO = Path(__file__).resolve().parents[1]


def parse(argv: list[str] | None) -> argparse.Namespace:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--targets", type=int, default=1000, help="reachable targets")
    parser.add_argument("--unreachable", type=int, default=300, help="unreachable targets (per mode)")
    parser.add_argument("--fk", type=int, default=200_000, help="configurations for the batched FK")
    parser.add_argument("--moves", type=int, default=100, help="slider moves per chapter demo")
    parser.add_argument("--book", choices=("all", "index", "none"), default="all",
                        help="notebooks to execute: all, only the front page, or none")
    parser.add_argument("--profile", type=int, default=200, help="solves per armbook profile (0: none)")
    parser.add_argument("--smoke", action="store_true",
                        help="a few of everything: 5 + 4 targets, small FK and interaction counts, only the front page")
    parser.add_argument("--out", type=Path, default=REPO / "benchmarks" / "RESULTS.md")
    args = parser.parse_args(argv)
    if args.smoke:
        args.targets, args.unreachable, args.fk, args.moves, args.profile = 5, 4, 2_000, 3, 10
        if args.book == "all":
            args.book = "index"
    if args.targets < 1 or args.unreachable < 2 or args.fk < 10 or args.moves < 1 or args.profile < 0:
        parser.error("--targets >= 1, --unreachable >= 2, --fk >= 10, --moves >= 1, --profile >= 0")
    return args


def main(argv: list[str] | None = None) -> int:
    args = parse(argv)
    started = time.perf_counter()
    load_before = os.getloadavg()
    date = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")

    def log(msg: str) -> None:
        print(f"[{time.perf_counter() - started:7.1f} s] {msg}", file=sys.stderr, flush=True)

    model, data = load("arm6")
    chain = KinematicChain.from_model(model, ik_bench.SITE)
    targets = ik_bench.make_targets(model, chain, args.targets, args.unreachable)
    judge = ik_bench.Judge(model, chain)
    solvers, settings = ik_bench.build_solvers(model, chain, np.zeros(chain.n))
    analytic = SphericalWristIK(model, ik_bench.SITE)
    reach, unreach = ik_bench.ik_benchmark(solvers, analytic, targets, judge, log)
    log("IK, batched analytic")
    batch = ik_bench.batched_analytic(analytic, targets.reachable, judge)
    log("IK, batched iterative")
    batch_iterative = ik_bench.batched_iterative(chain, targets.reachable, judge, np.zeros(chain.n))

    log("profiles")
    profiles = ik_bench.profiles(args.profile, chain, analytic, solvers, targets) if args.profile else []
    log("FK")
    n_loop = min(args.fk, 100_000)
    fk_rows = fk_demos_book.fk_benchmark(model, data, chain, args.fk, n_loop, min(n_loop, 200 if args.smoke else 2_000))
    log("interaction")
    slider_rows = fk_demos_book.interaction_benchmark(args.moves, args.smoke)
    log(f"book ({args.book})")
    book_rows, book_what = fk_demos_book.book_benchmark(args.book)

    command = "benchmarks/compare.py " + " ".join(argv if argv is not None else sys.argv[1:])
    run = report.Run(command.strip(), date, time.perf_counter() - started, load_before, os.getloadavg(),
                     fk_demos_book.machine(), targets, reach, unreach, settings, profiles, fk_rows, args.moves,
                     slider_rows, book_rows, book_what, batch, batch_iterative)
    text = report.render(run)
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(text)
    print(text)
    print("\n".join(["", "goals:", *[f"  {v}" for v in report.goals(run)[1]]]))
    log(f"wrote {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
