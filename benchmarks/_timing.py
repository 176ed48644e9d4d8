"""Timing helpers shared by the benchmark scripts in this folder.

The scripts run as ``python benchmarks/<name>.py``, so this module is importable as
``import _timing`` (the script's own folder is first on ``sys.path``).

Everything here measures wall time with :func:`time.perf_counter` around one call and
returns plain lists of seconds or milliseconds; the summaries are medians and 95th
percentiles (robust against the odd slow call on a shared machine). Nothing asserts a time.
"""

from __future__ import annotations

import argparse
import platform
import statistics
import time
from collections.abc import Callable, Iterable, Sequence
from typing import Any

import numpy as np


def machine_line() -> str:
    """One line: CPU architecture, OS, the GL backend armbook chose and the MuJoCo version."""
    import armbook  # chooses MUJOCO_GL before mujoco is imported
    import mujoco

    return (f"machine: {platform.machine()}, {platform.system()}, MUJOCO_GL={armbook.GL_BACKEND}, "
            f"mujoco {mujoco.__version__}")


def parse_n(doc: str, default: int, help: str) -> int:
    """The script's one option, ``--n`` (at least 1), with ``doc``'s first line as the description."""
    parser = argparse.ArgumentParser(description=doc.splitlines()[0])
    parser.add_argument("--n", type=int, default=default, help=help)
    n = parser.parse_args().n
    if n < 1:
        parser.error("--n must be at least 1")
    return n


def median(values: Sequence[float]) -> float:
    """The median of ``values`` (same unit)."""
    return float(statistics.median(values))


def p95(values: Sequence[float]) -> float:
    """The 95th percentile of ``values`` (numpy's linear interpolation, same unit)."""
    return float(np.percentile(np.asarray(values, dtype=float), 95))


def median_p95(values: Sequence[float]) -> tuple[float, float]:
    """(median, 95th percentile) of ``values``."""
    return median(values), p95(values)


def timed(fn: Callable[[], Any]) -> tuple[Any, float]:
    """(fn(), seconds it took)."""
    t0 = time.perf_counter()
    out = fn()
    return out, time.perf_counter() - t0


def time_each(fn: Callable[[Any], Any], items: Iterable[Any]) -> tuple[list[Any], list[float]]:
    """Call ``fn(item)`` for every item; return (results, seconds per call)."""
    results, seconds = [], []
    for item in items:
        t0 = time.perf_counter()
        results.append(fn(item))
        seconds.append(time.perf_counter() - t0)
    return results, seconds


# --- slider moves ---------------------------------------------------------------------------


def set_times_ms(control, values: Iterable[float]) -> list[float]:
    """Wall times (ms) of setting ``control.value`` to each of ``values`` in turn.

    Setting the value of an ipywidgets control runs its observers synchronously, so this is
    the whole update a reader's drag triggers (kinematics, render, JPEG, plot redraw, readout).
    """
    times = []
    for v in values:
        t0 = time.perf_counter()
        control.value = v
        times.append(1e3 * (time.perf_counter() - t0))
    return times


def cycle_slider_times_ms(sliders: Sequence, n: int, seed: int = 0, warmup: int = 5) -> list[float]:
    """Wall times (ms) of ``n`` slider moves, the sliders picked in turn, each set to a seeded
    uniform value in its [min, max]; ``warmup`` untimed moves of the first slider first."""
    rng = np.random.default_rng(seed)
    for _ in range(warmup):
        sliders[0].value = rng.uniform(sliders[0].min, sliders[0].max)
    times = []
    for k in range(n):
        s = sliders[k % len(sliders)]
        value = rng.uniform(s.min, s.max)
        t0 = time.perf_counter()
        s.value = value
        times.append(1e3 * (time.perf_counter() - t0))
    return times


def demo_slider_times_ms(build: Callable[[], Any], n: int, seed: int = 0) -> list[float]:
    """Wall times (ms) of ``n`` moves of the controls of the demo ``build()`` returns, picked in
    turn (see :func:`cycle_slider_times_ms`, 5 warm-up moves first); closes the demo's view."""
    demo = build()
    try:
        return cycle_slider_times_ms(list(demo.controls.values()), n, seed)
    finally:
        demo.view.close()


# --- forward kinematics -----------------------------------------------------------------------


def mj_kinematics_loop(model, data, qpos_adr: Sequence[int], site: int, Q: np.ndarray) -> tuple[np.ndarray, float]:
    """Site positions for every row of ``Q`` by a Python loop over ``mujoco.mj_kinematics``.

    Writes each q into ``data.qpos[qpos_adr]``; returns (p_world (N, 3) in m, seconds).
    """
    import mujoco

    p = np.empty((len(Q), 3))
    t0 = time.perf_counter()
    for k, q in enumerate(Q):
        data.qpos[qpos_adr] = q
        mujoco.mj_kinematics(model, data)
        p[k] = data.site_xpos[site]
    return p, time.perf_counter() - t0
