"""Benchmark: the singularity chapter's costs — Jacobian + DLS step, demo updates, SVD with/without U, V.

    .venv/bin/python benchmarks/singularity_sweep.py [--n 300]

1. One IK-style step: write q, recompute the kinematics and the site Jacobian
   (``armbook.jacobian.site_jacobian``), then a DLS step (``armbook.singularity.dls_step``),
   for planar_3link (3x3 position Jacobian) and arm6 (6x6 [J_pos; J_rot]).
2. One slider move of the sweep demo (ε and λ sliders: Jacobian, steps, MuJoCo render and
   JPEG, plot redraw and PNG) and of the 6-axis singularity demo.
3. ``np.linalg.svd(J)`` against ``np.linalg.svd(J, compute_uv=False)`` for the matrix sizes
   the chapter uses (2x3, 3x3, 3x6, 6x6), timed alternately in this one run; printed as
   times and ratios. The chapter claims that skipping U and V is "several times faster".

Nothing is asserted about absolute times (the machines are shared and noisy).
"""

from __future__ import annotations

import argparse
import statistics
import time
import timeit

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

from _timing import machine_line, median, set_times_ms
from armbook.jacobian import site_jacobian
from armbook.joints import path_joints, scalar_joints, set_q
from armbook.models import load
from armbook.singularity import dls_step, twist_jacobian

SVD_SIZES = ((2, 3), (3, 3), (3, 6), (6, 6))


def step_us(model_name: str, n: int, seed: int = 0) -> float:
    """Median µs of (set q, Jacobian, DLS step) over n random in-range configurations."""
    model, data = load(model_name)
    if model_name == "arm6":
        joints = path_joints(model, "end_effector")
        jac = lambda: twist_jacobian(model, data)  # noqa: E731
        dx = np.array([0.0, 0.0, 0.01, 0.0, 0.0, 0.0])
    else:
        joints = scalar_joints(model)
        jac = lambda: site_jacobian(model, data, "tip", joints)[0]  # noqa: E731
        dx = np.array([0.0, 0.0, 0.01])
    rng = np.random.default_rng(seed)
    lower, upper = np.array([j.lower for j in joints]), np.array([j.upper for j in joints])
    Q = rng.uniform(lower, upper, size=(n + 10, len(joints)))
    times = []
    for k, q in enumerate(Q):
        t0 = time.perf_counter()
        set_q(model, data, joints, q)
        dls_step(jac(), dx, 0.02)
        if k >= 10:  # warm-up
            times.append(time.perf_counter() - t0)
    return 1e6 * statistics.median(times)


def slider_ms(control, values) -> float:
    """Median ms of setting ``control.value`` to each of ``values``."""
    return median(set_times_ms(control, values))


def svd_times(shape: tuple[int, int], number: int, repeat: int, seed: int = 0) -> tuple[float, float]:
    """(µs with U and V, µs without) per call: the fastest of ``repeat`` alternating runs of ``number`` calls.

    The two variants alternate so that a change in machine load hits both; the minimum is
    the run least disturbed by other processes (the usual timeit practice).
    """
    J = np.random.default_rng(seed).standard_normal(shape)
    full, values = [], []
    for _ in range(repeat):
        full.append(timeit.timeit(lambda: np.linalg.svd(J), number=number) / number)
        values.append(timeit.timeit(lambda: np.linalg.svd(J, compute_uv=False), number=number) / number)
    return 1e6 * min(full), 1e6 * min(values)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--n", type=int, default=300, help="configurations / slider moves per measurement")
    args = parser.parse_args()
    n = max(args.n, 3)
    print(f"{machine_line()}, numpy {np.__version__}")

    print(f"\n1. set q + site Jacobian + DLS step (λ = 0.02), median of {n}:")
    for name, size in (("planar_3link", "3x3"), ("arm6", "6x6")):
        print(f"   {name:<13} ({size} J): {step_us(name, n):8.1f} µs per step")

    from armbook.demos.singularity import arm6_singularity_explorer, sweep_explorer

    rng = np.random.default_rng(1)
    demo = sweep_explorer()
    eps_ms = slider_ms(demo.controls["eps"], 10 ** rng.uniform(-4, 0, n))
    lam_ms = slider_ms(demo.controls["lam"], np.round(rng.uniform(0.005, 0.1, n), 3))
    demo.view.close()
    arm = arm6_singularity_explorer("wrist", n_curve=41)
    arm_ms = slider_ms(arm.controls["offset"], np.round(rng.uniform(-20, 20, n) * 2) / 2)
    arm.view.close()
    print(f"\n2. demo slider updates (render 320x240 + JPEG, plot redraw + PNG), median of {n}:")
    print(f"   sweep demo, ε slider:    {eps_ms:7.1f} ms per move")
    print(f"   sweep demo, λ slider:    {lam_ms:7.1f} ms per move")
    print(f"   arm6 wrist demo slider:  {arm_ms:7.1f} ms per move")

    number, repeat = max(n, 50), 15
    print(f"\n3. np.linalg.svd with vs without U and V (fastest of {repeat} alternating runs of {number} calls):")
    print(f"   {'size':<6}{'with U, V':>13}{'values only':>15}{'ratio':>9}")
    ratios = []
    for shape in SVD_SIZES:
        full, values = svd_times(shape, number, repeat)
        ratios.append(full / values)
        print(f"   {shape[0]}x{shape[1]:<4}{full:>10.2f} µs{values:>12.2f} µs{full / values:>8.1f}x")
    print(f"   compute_uv=False saves a factor {min(ratios):.1f}x to {max(ratios):.1f}x on these sizes")


if __name__ == "__main__":
    main()
