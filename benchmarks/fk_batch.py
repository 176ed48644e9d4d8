"""Benchmark: batched, vectorised FK of the 6-axis arm vs a Python loop over mj_kinematics.

    .venv/bin/python benchmarks/fk_batch.py [--n 1000000]

Both compute the end_effector position for the same n in-limit configurations in this one
run; the script prints both times, the ratio, and the worst difference between them.
Target: the batched FK of 1,000,000 configurations in at most 1 s.
"""

from __future__ import annotations

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

from _timing import mj_kinematics_loop, parse_n, timed
from armbook.fk import KinematicChain
from armbook.joints import scalar_joints
from armbook.models import load, site_id


#: The target: the batched FK of this many configurations in at most TARGET_S seconds.
TARGET_N, TARGET_S = 1_000_000, 1.0


def main() -> None:
    n = parse_n(__doc__, TARGET_N, "configurations")
    model, data = load("arm6")
    chain = KinematicChain.from_model(model, "end_effector")
    Q = chain.sample_q(n, np.random.default_rng(0))

    chain.fk_batch(Q[:1000])  # warm-up
    p_batch, t_batch = timed(lambda: chain.fk_batch(Q))

    adr = [j.qpos_adr for j in scalar_joints(model, [j.name for j in chain.joints])]
    tcp = site_id(model, "end_effector")
    p_loop, t_loop = mj_kinematics_loop(model, data, adr, tcp, Q)

    print(f"{n:,} configurations of arm6 (end_effector position)")
    print(f"  batched armbook FK:           {t_batch:8.3f} s  ({1e9 * t_batch / n:7.1f} ns per configuration)")
    print(f"  Python loop of mj_kinematics: {t_loop:8.3f} s  ({1e9 * t_loop / n:7.1f} ns per configuration)")
    print(f"  ratio loop / batched: {t_loop / t_batch:.1f}x; worst difference {np.abs(p_batch - p_loop).max():.1e} m")
    verdict = (("met" if t_batch <= TARGET_S else "NOT met") if n == TARGET_N
               else f"not judged (this run: {n:,} configurations)")
    print(f"  target: batched <= {TARGET_S:g} s for {TARGET_N:,} -> {verdict}")


if __name__ == "__main__":
    main()
