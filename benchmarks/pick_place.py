"""Benchmark: the wall time of whole pick-and-place tasks, planning and simulation separately.

    .venv/bin/python benchmarks/pick_place.py [--n 10]

N seeded tasks over the reachable table area (block and place target at 0.28 to 0.45 m from the
J1 axis, at every azimuth J1 can face, random yaws), each planned by
``motion_plan.PickPlacePlanner.plan`` and run by ``physics.Simulation.run`` (mj_step at the
model's 2 ms step, the servos, contacts and friction). Prints, over the N tasks, the median, min
and max wall time of planning, of the simulation call, and of the whole task; the simulated-to-wall
time ratio of the simulation; how many tasks were planned and placed; and the machine's load
average before and after. One warm-up task runs first and is not counted. Nothing is asserted
about times.
"""

from __future__ import annotations

import math
import os
import statistics
import sys
import time

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

import _timing
from armbook.arm import ArmState
from armbook.grasp import BlockTask
from armbook.models import name_to_id
from armbook.motion_plan import PickPlacePlanner
from armbook.physics import Simulation

SEED = 2026
RADII = (0.28, 0.45)


def tasks(n: int, j1_upper: float, first: int = 10_000) -> list[BlockTask]:
    """n seeded tasks; azimuths keep 2° clear of the wedge about +X that J1's range cannot face."""
    wedge = math.pi - j1_upper + math.radians(2.0)

    def xy(rng):
        r, theta = rng.uniform(*RADII), rng.uniform(wedge, 2 * math.pi - wedge)
        return (r * math.cos(theta), r * math.sin(theta))

    out = []
    for k in range(n):
        rng = np.random.default_rng([SEED, first + k])
        out.append(BlockTask(xy(rng), rng.uniform(-math.pi, math.pi), xy(rng), rng.uniform(-math.pi, math.pi)))
    return out


def summary(label: str, seconds: list[float]) -> str:
    return (f"  {label:<28} median {statistics.median(seconds):7.3f} s   min {min(seconds):7.3f} s   "
            f"max {max(seconds):7.3f} s")


def main() -> int:
    n = _timing.parse_n(__doc__, 10, "seeded tasks")
    load_before = os.getloadavg()
    arm = ArmState.load("arm6", keyframe="home")
    planner = PickPlacePlanner(arm)
    sim = Simulation.load()
    j1_upper = float(sim.model.jnt_range[name_to_id(sim.model, "joint", "j1")][1])
    warm = tasks(1, j1_upper, first=0)[0]  # a task of its own, not one of the N
    sim.run(planner.plan(warm, arm.q), arm.q)

    plan_s, sim_s, total_s, simulated, failures = [], [], [], [], []
    planned = placed = 0
    for k, task in enumerate(tasks(n, j1_upper)):
        t0 = time.perf_counter()
        plan = planner.plan(task, arm.q)
        t1 = time.perf_counter()
        result = sim.run(plan, arm.q)
        t2 = time.perf_counter()
        plan_s.append(t1 - t0)
        total_s.append(t2 - t0)
        planned += plan.ok
        placed += result.ok
        if plan.ok:
            sim_s.append(t2 - t1)
            simulated.append(result.sim_seconds)
        if not result.ok:
            failures.append(f"  task {k}: {result.message}")
    load_after = os.getloadavg()

    print(_timing.machine_line())
    print(f"{n} seeded tasks (seed {SEED}); {planned} of {n} planned, {placed} of {n} placed within 5 mm and 5 deg")
    print(summary("planning (plan)", plan_s))
    if sim_s:
        print(summary("simulation (run)", sim_s))
    print(summary("whole task", total_s))
    if sim_s:
        ratios = [s / w for s, w in zip(simulated, sim_s)]
        print(f"  simulated time per task      median {statistics.median(simulated):7.2f} s "
              f"({round(statistics.median(simulated) / sim.model.opt.timestep)} steps of "
              f"{1e3 * sim.model.opt.timestep:g} ms)")
        print(f"  simulated-to-wall time ratio median {statistics.median(ratios):7.1f}x   min {min(ratios):7.1f}x   "
              f"max {max(ratios):7.1f}x   (overall {sum(simulated) / sum(sim_s):.1f}x)")
    print(f"load average (1, 5, 15 min): before {load_before[0]:.2f} {load_before[1]:.2f} {load_before[2]:.2f}, "
          f"after {load_after[0]:.2f} {load_after[1]:.2f} {load_after[2]:.2f}; {os.cpu_count()} logical cores")
    for line in failures:
        print(line)
    return 0


if __name__ == "__main__":
    sys.exit(main())
