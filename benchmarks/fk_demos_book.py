"""The other parts of benchmarks/compare.py: forward kinematics, the chapters' demos, the book, the machine."""

from __future__ import annotations

import math
import os
import platform
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import armbook  # noqa: F401  (chooses MUJOCO_GL before mujoco is imported)
import numpy as np

import _timing
import peers
from armbook.fk import KinematicChain
from armbook.models import load
from ik_bench import MAX_ITER, SITE


# --- FK ---------------------------------------------------------------------------------------


@dataclass
class FKRow:
    method: str
    n: int
    ns_per_config: float
    worst: float | None  # worst |Δp| against mj_kinematics (m)
    note: str = ""


def fk_benchmark(model, data, chain: KinematicChain, n_batch: int, n_loop: int, n_ikpy: int) -> list[FKRow]:
    """Batched armbook FK vs loops over mj_kinematics, armbook's one-pose fk and ikpy's FK."""
    Q = chain.sample_q(n_batch, np.random.default_rng(11))
    adr = [j.qpos_adr for j in chain.joints]
    sid = model.site(SITE).id
    chain.fk_batch(Q[:1000])  # warm-up
    p_batch, t_batch = _timing.timed(lambda: chain.fk_batch(Q))
    Q_loop = Q[:n_loop]
    p_mj, t_mj = _timing.mj_kinematics_loop(model, data, adr, sid, Q_loop)
    rows = [FKRow("armbook `KinematicChain.fk_batch(Q)` (vectorised, positions)", n_batch, 1e9 * t_batch / n_batch,
                  float(np.abs(p_batch[:n_loop] - p_mj).max())),
            FKRow("Python loop over `mujoco.mj_kinematics` (write qpos, read site_xpos)", n_loop, 1e9 * t_mj / n_loop, 0.0)]
    p_one, t_one = _timing.timed(lambda: np.array([chain.fk(q)[:3, 3] for q in Q_loop[:n_ikpy]]))
    rows.append(FKRow("Python loop over armbook `KinematicChain.fk(q)` (one 4x4 each)", n_ikpy, 1e9 * t_one / n_ikpy,
                      float(np.abs(p_one - p_mj[:n_ikpy]).max())))
    if peers.installed("ikpy"):
        ik = peers.IkpyPeer(model, SITE, np.zeros(chain.n), MAX_ITER)
        full = np.zeros((n_ikpy, len(ik.chain.links)))
        full[:, ik.active] = Q_loop[:n_ikpy]
        p_ik, t_ik = _timing.timed(lambda: np.array([ik.chain.forward_kinematics(f)[:3, 3] for f in full]))
        rows.append(FKRow("Python loop over ikpy `Chain.forward_kinematics` (numpy backend)", n_ikpy,
                          1e9 * t_ik / n_ikpy, float(np.abs(p_ik - p_mj[:n_ikpy]).max())))
    else:
        rows.append(FKRow("Python loop over ikpy `Chain.forward_kinematics` (numpy backend)", 0, math.nan, None,
                          "not installed"))
    return rows


# --- interaction ------------------------------------------------------------------------------


@dataclass
class SliderRow:
    chapter: str
    builder: str
    control: str
    n: int = 0
    median: float = math.nan
    p95: float = math.nan
    note: str = ""
    goal: bool = True  # held to the slider goal (False: a control that re-plans by design)


def _values(control, n: int, rng: np.random.Generator) -> np.ndarray:
    """n seeded values across a control's range (log-uniform for a log slider)."""
    lo, hi = float(control.min), float(control.max)
    if type(control).__name__ == "FloatLogSlider":  # its min and max are exponents of its base
        lo, hi = control.base ** lo, control.base ** hi
        return np.exp(rng.uniform(math.log(lo), math.log(hi), n))
    step = getattr(control, "step", None)
    values = rng.uniform(lo, hi, n)
    if isinstance(step, int) or type(control).__name__ == "IntSlider":
        values = np.round(values).astype(int)
    return values


def chapter_demos(smoke: bool) -> list[tuple[str, str, str, Callable]]:
    """(chapter, builder call, control, build()) for every chapter with a live demo."""
    from armbook.demos.anatomy import arm_explorer
    from armbook.demos.fk import arm6_dh_frames
    from armbook.demos.frames import base_frames_explorer
    from armbook.demos.ik import follow_target
    from armbook.demos.jacobian import arm6_jacobian_demo
    from armbook.demos.redundancy import self_motion_explorer
    from armbook.demos.singularity import sweep_explorer
    from armbook.studies.ch07_singularities import SWEEP_LAMBDA
    from armbook.demos.workspace import annulus_explorer
    from armbook.demos.pick_place import pick_place_panel

    n_free, n_confirm = (33_000, 30_000) if smoke else (3_300_000, 3_000_000)

    def slice_demo():  # the cloud of chapter 5, with the notebook's sample sizes and seeds
        from armbook.demos.workspace6 import slice_explorer
        from armbook.workspace import reach_bound
        from armbook.workspace6 import sample_workspace

        model, data = load("arm6")
        chain = KinematicChain.from_model(model, SITE)
        samples = sample_workspace(chain, n_free, seed=5)
        q_lim = samples.q_limited
        q_confirm = chain.sample_q(n_confirm, np.random.default_rng(50))
        q_all = np.vstack([q_lim, q_confirm])
        p_all = np.vstack([chain.fk_batch(q_lim), chain.fk_batch(q_confirm)])
        bound = reach_bound(model, SITE)
        return slice_explorer(p_all, q_all, samples.p_world, bound.p_world, bound.radius, half_width=0.02, min_count=5,
                              mode="compare")

    return [
        ("01 anatomy", "`anatomy.arm_explorer()`", "j1", arm_explorer),
        ("02 pose and frames", "`frames.base_frames_explorer()`", "yaw", base_frames_explorer),
        ("03 forward kinematics", "`fk.arm6_dh_frames()`", "j2", arm6_dh_frames),
        ("04 workspace", "`workspace.annulus_explorer(0.3, 0.25, point=(0.4, 0.2))`", "x",
         lambda: annulus_explorer(0.3, 0.25, point=(0.4, 0.2))),
        ("05 workspace (6-axis)", f"`workspace6.slice_explorer(...)` ({n_free + n_confirm:,} sampled poses, "
         "mode compare)", "slice", slice_demo),
        ("06 Jacobian", "`jacobian.arm6_jacobian_demo()`", "j3", arm6_jacobian_demo),
        ("07 singularities", "`singularity.sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)`", "eps",
         lambda: sweep_explorer(eps=0.01, lam=SWEEP_LAMBDA)),
        ("08 inverse kinematics", "`ik.follow_target(start=(-0.35, 0.15, 0.30))`", "x",
         lambda: follow_target(start=(-0.35, 0.15, 0.30))),
        ("09 redundancy", "`redundancy.self_motion_explorer()`", "s", self_motion_explorer),
        ("11 pick and place", "`pick_place.pick_place_panel()`", "t", pick_place_panel),
    ]


def replan_demos() -> list[tuple[str, str, str, Callable]]:
    """Controls timed and listed but not held to the slider goal: each move re-plans by design."""
    from armbook.demos.pick_place import pick_place_panel

    return [("11 pick and place (re-plan)", "`pick_place.pick_place_panel()`", "block x", pick_place_panel)]


#: Moves of a re-planning control (each takes about half a second).
REPLAN_MOVES = 5


NO_DEMO = [("00 index", "front page"), ("10 troubleshooting", "static figures only"),
           ("12 concept map", "static figures only")]


def interaction_benchmark(n_moves: int, smoke: bool) -> list[SliderRow]:
    rows = []
    demos = [(d, n_moves, True) for d in chapter_demos(smoke)] + [(d, min(n_moves, REPLAN_MOVES), False)
                                                                  for d in replan_demos()]
    for (chapter, builder, control, build), n, goal in demos:
        row = SliderRow(chapter, builder, control, goal=goal)
        try:
            demo = build()
            c = demo.controls[control]
            rng = np.random.default_rng(3)
            _timing.set_times_ms(c, _values(c, 3 if goal else 1, rng))  # warm-up
            times = _timing.set_times_ms(c, _values(c, n, rng))
            row.n, (row.median, row.p95) = len(times), _timing.median_p95(times)
            view = getattr(demo, "view", None)
            if view is not None and hasattr(view, "close"):
                view.close()
        except Exception as exc:
            row.note = f"failed: {type(exc).__name__}: {exc}"
        rows.append(row)
    return rows


# --- the book ---------------------------------------------------------------------------------


def book_benchmark(which: str) -> tuple[list[tuple[str, float, str]], str]:
    """Execute notebooks in fresh kernels without writing them back: [(name, seconds, note)]."""
    if which == "none":
        return [], "nothing (--book none)"
    import nbformat
    from nbconvert.preprocessors import ExecutePreprocessor

    from armbook.export import book_notebooks

    paths = book_notebooks()
    if which == "index":
        paths = paths[:1]
    rows = []
    for path in paths:
        nb = nbformat.read(path, as_version=4)
        t0 = time.perf_counter()
        note = ""
        try:
            ExecutePreprocessor(timeout=900, kernel_name="python3", store_widget_state=False).preprocess(
                nb, {"metadata": {"path": str(path.parent)}})
        except Exception as exc:
            note = f"failed: {type(exc).__name__}"
        rows.append((path.name, time.perf_counter() - t0, note))
    return rows, ("every notebook" if which == "all" else "only the front page (`--book index`, or `--smoke`)")


# --- the machine ------------------------------------------------------------------------------


def machine() -> list[str]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.lower().startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    try:
        usable = len(os.sched_getaffinity(0))
    except AttributeError:
        usable = os.cpu_count()
    return [f"platform: {platform.platform()}, Python {platform.python_version()}",
            f"CPU: {cpu}; {os.cpu_count()} logical cores ({usable} usable by this process)",
            f"rendering: MUJOCO_GL={armbook.GL_BACKEND}"]
