"""Benchmark: one "Jacobian + one DLS step", and one slider move of the Jacobian demos.

    .venv/bin/python benchmarks/jacobian_step.py [--n 2000]

"Jacobian + one DLS step" is the inner loop of the iterative IK the next chapters build:
write q into qpos, recompute the kinematics the Jacobian needs (mj_kinematics + mj_comPos),
take J_pos with site_jacobian (columns by dof address), and solve one damped least-squares
step Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx towards a target 1 cm away. It is timed for the 3-link planar
arm and for the 6-axis arm, over seeded random in-limit configurations.

A "slider update" is a reader's drag in chapter 6's demos: slider -> qpos -> kinematics ->
Jacobian -> render 320x240 with the overlay -> JPEG -> (planar: the ellipse plot -> PNG) ->
readout. Medians are printed in ms, with ratios; nothing is asserted (the machines are
shared and noisy).
"""

from __future__ import annotations

import statistics
import time

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

from _timing import demo_slider_times_ms, machine_line, parse_n
from armbook.fk import KinematicChain
from armbook.jacobian import site_jacobian
from armbook.joints import set_q
from armbook.models import load

#: Damping λ (m) of the DLS step, the source chapter's value.
DAMPING = 0.02

try:  # the singularity chapter's implementation, when it is there
    from armbook.singularity import dls_step as _book_dls_step
except ImportError:
    _book_dls_step = None


def local_dls_step(J: np.ndarray, dx: np.ndarray, damping: float = DAMPING) -> np.ndarray:
    """Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ Δx, solved (not inverted); used when armbook.singularity is absent.

    This benchmark is about the cost of the step, so it carries its own few-line version
    rather than depending on the singularity chapter's module being present.
    """
    return J.T @ np.linalg.solve(J @ J.T + damping**2 * np.eye(J.shape[0]), dx)


def dls_step(J: np.ndarray, dx: np.ndarray, damping: float = DAMPING) -> np.ndarray:
    if _book_dls_step is not None:
        return np.asarray(_book_dls_step(J, dx, damping))
    return local_dls_step(J, dx, damping)


def jacobian_step_times_ms(model_name: str, site: str, n: int, seed: int = 0) -> list[float]:
    """Wall times (ms) of ``n`` calls of set q -> Jacobian -> one DLS step, after 20 warm-up calls."""
    model, data = load(model_name)
    chain = KinematicChain.from_model(model, site)
    joints = list(chain.joints)
    rng = np.random.default_rng(seed)
    Q = chain.sample_q(n + 20, rng)
    dx = np.array([0.01, 0.0, 0.0])
    times = []
    for k, q in enumerate(Q):
        t0 = time.perf_counter()
        set_q(model, data, joints, q)
        J_pos, _ = site_jacobian(model, data, site, joints)
        dq = dls_step(J_pos, dx)
        elapsed = time.perf_counter() - t0
        if k >= 20:
            times.append(1e3 * elapsed)
    assert np.all(np.isfinite(dq))
    return times


def main() -> None:
    from armbook.demos.jacobian import arm6_jacobian_demo, planar_jacobian_demo

    n = parse_n(__doc__, 2000, "Jacobian+DLS calls per arm (slider moves: n/10, at least 3)")
    n_slider = max(3, n // 10)
    source = "armbook.singularity.dls_step" if _book_dls_step is not None else "local_dls_step (armbook.singularity absent)"
    print(machine_line())
    print(f"DLS step from {source}, damping {DAMPING} m")
    step = {}
    for name, site in (("planar_3link", "tip"), ("arm6", "end_effector")):
        step[name] = statistics.median(jacobian_step_times_ms(name, site, n))
        print(f"{name:<13} Jacobian + one DLS step: median {step[name] * 1e3:8.1f} us over {n} calls")
    print(f"ratio arm6 / planar_3link: {step['arm6'] / step['planar_3link']:.2f}x")
    for name, build in (("planar_3link", planar_jacobian_demo), ("arm6", arm6_jacobian_demo)):
        slider = statistics.median(demo_slider_times_ms(build, n_slider))
        print(f"{name:<13} demo slider update: median {slider:6.2f} ms over {n_slider} moves; "
              f"ratio slider / (Jacobian + DLS) {slider / step[name]:.0f}x")


if __name__ == "__main__":
    main()
