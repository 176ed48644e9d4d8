"""Demos for the inverse-kinematics chapter: an arm that follows a target, the analytic
solutions one by one, and the chapter's plots (convergence curves, solution counts)."""

from __future__ import annotations

import html
import math
from collections.abc import Mapping, Sequence

import ipywidgets as widgets
import mujoco
import numpy as np
from matplotlib.figure import Figure

from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.ik import IKResult, IKSolver
from armbook.ik_analytic import AnalyticIK, SphericalWristIK
from armbook.interactive import Demo
from armbook.language import N_, tr
from armbook.plots import DPI, FigureView, StaticFigure
from armbook.sliders import value_slider
from armbook.view import FreeCamera, MujocoView, add_arrow, add_sphere

OK_RGBA = (0.1, 0.75, 0.2, 0.55)
FAIL_RGBA = (0.9, 0.15, 0.15, 0.8)

#: A view from the arm's front left, a little above the shoulder, that frames the whole reach.
CAMERA = FreeCamera(lookat=(-0.2, 0.0, 0.32), distance=1.35, azimuth=65.0, elevation=-24.0)

#: How an IKResult's reason (a code word that programs compare) is shown to the reader.
REASON_LABELS = {"converged": N_("converged"), "stalled": N_("stalled"), "max_iter": N_("max_iter")}


class ConvergencePlot:
    """Position error against iteration (log scale) for the last solve, updated in place."""

    def __init__(self, tol: float, max_iter: int = 60) -> None:
        self.view = FigureView(figsize=(3.4, 2.6))
        ax = self.view.ax
        ax.set_yscale("log")
        ax.set_xlim(0, max_iter)
        ax.set_ylim(1e-6, 2.0)
        ax.set_xlabel(tr("iteration"))
        ax.set_ylabel(tr("position error [m]"))
        ax.axhline(tol, color="0.5", ls="--", lw=1)
        ax.text(max_iter, tol * 1.3, "tol", ha="right", va="bottom", fontsize=8, color="0.4")
        ax.grid(True, which="major", lw=0.3)
        (self.line,) = ax.plot([], [], "-o", ms=2.5, lw=1.2, color="tab:blue")
        self.title = ax.set_title("", fontsize=9)
        self.view.set_moving(self.line, self.title)

    def draw(self, result: IKResult) -> None:
        h = np.maximum(result.history, 1e-7)
        self.line.set_data(np.arange(len(h)), h)
        self.line.set_color("tab:green" if result.success else "tab:red")
        self.title.set_text(tr("{reason}: {iterations} iterations", iterations=result.iterations,
                               reason=tr(REASON_LABELS.get(result.reason, result.reason))))
        self.view.refresh()


def follow_target(start=(-0.35, 0.15, 0.30), *, keyframe: str = "ik_start", lam: float = 0.02, alpha: float = 0.5, tol: float = 1e-4,
                  camera: str | FreeCamera = CAMERA) -> Demo:
    """arm6 follows a target moved by x, y, z sliders (position-only IK, warm-started).

    Each slider move solves from the arm's current q, writes the answer into the same MjData,
    redraws the one view (a sphere marks the target: green when reached, red when not) and
    the convergence plot of that solve, and prints iterations, residual and the solver's
    sentence. Nothing is rebuilt per move.
    """
    arm = ArmState.load("arm6", keyframe=keyframe)  # the solver warm-starts from this data's q
    model, data = arm.model, arm.data
    solver = IKSolver(model, "end_effector")
    target = np.array(start, dtype=float)
    state = {"success": True}

    def marker(scene: mujoco.MjvScene) -> None:
        add_sphere(scene, target, 0.03, OK_RGBA if state["success"] else FAIL_RGBA)

    view = MujocoView(model, data, camera=camera, overlays=[marker])
    plot = ConvergencePlot(tol)
    readout = widgets.HTML()
    ranges = {"x": (-0.8, 0.8), "y": (-0.8, 0.8), "z": (-0.3, 1.0)}  # m, around the arm's reach
    controls = {name: value_slider(f"{name} [m]", v, *ranges[name], 0.01, ".2f", width="320px", label_width="60px")
                for name, v in zip(ranges, start)}

    def resolve(change=None) -> None:
        target[:] = [controls[k].value for k in "xyz"]
        result = solver.solve(target, data, mode="position", lam=lam, alpha=alpha, tol=tol)  # warm start: q0 = current q
        state["success"] = result.success
        view.update()
        plot.draw(result)
        colour = "green" if result.success else "#c00"
        q_deg = ", ".join(f"{round(math.degrees(v))}" for v in result.q)  # round(): never "-0"
        verdict = tr("reached") if result.success else tr("NOT reached")
        where = tr("target ({x:.2f}, {y:.2f}, {z:.2f}) m &middot; {iterations} iterations &middot; residual "
                   "{residual:.3g} mm", x=target[0], y=target[1], z=target[2], iterations=result.iterations,
                   residual=result.residual * 1000)
        readout.value = (f"<b style='color:{colour}'>{verdict}</b> {where}<br>{tr('q = ({q}) deg', q=q_deg)}<br>"
                         f"<span style='font-size:90%'>{html.escape(result.message)}</span>")

    for s in controls.values():
        s.observe(resolve, names="value")
    resolve()
    box = widgets.VBox([widgets.HBox([view.image, plot.view.image]), widgets.HBox(list(controls.values())), readout])
    demo = Demo(box, images=[view.image, plot.view.image], controls=controls, caption=readout)
    demo.view, demo.plot = view, plot  # for tests and benchmarks
    return demo


def solution_browser(T_world_tcp, *, camera: str | FreeCamera = CAMERA) -> Demo:
    """Step through every analytic solution for one TCP pose on the rendered arm.

    An IntSlider picks the solution; the view shows the arm in it (also when it breaks a
    limit: the joints are written straight into qpos for the picture) with a sphere and an
    arrow marking the target position and tool direction; the readout lists all solutions,
    the shown one in bold, those breaking a limit in red.
    """
    arm = ArmState.load("arm6")
    model, data = arm.model, arm.data
    ik = SphericalWristIK(model, "end_effector")
    result = ik.solve(T_world_tcp)
    if not result.solutions:
        raise InputValueError(f"no solution to browse: {result.reason}")
    T = result.target
    tool_dir = T[:3, :3] @ np.array([-1.0, 0.0, 0.0])  # the tool points along -X of the TCP frame in arm6

    def marker(scene: mujoco.MjvScene) -> None:
        add_sphere(scene, T[:3, 3], 0.018, (1.0, 0.55, 0.0, 0.8))
        add_arrow(scene, T[:3, 3] - 0.12 * tool_dir, T[:3, 3] - 0.02 * tool_dir, width=0.01, rgba=(1.0, 0.55, 0.0, 1.0))

    view = MujocoView(model, data, camera=camera, overlays=[marker])
    readout = widgets.HTML()
    index = widgets.IntSlider(value=0, min=0, max=len(result.solutions) - 1, description=tr("solution"),
                              continuous_update=True, style={"description_width": "70px"},
                              layout=widgets.Layout(width="320px"))

    def show(change=None) -> None:
        k = index.value
        arm.update_unchecked(result.solutions[k].q)  # unchecked: a solution that breaks a limit is shown too
        view.update()
        readout.value = solutions_table(result, highlight=k)

    index.observe(show, names="value")
    show()
    box = widgets.VBox([widgets.HBox([view.image, widgets.VBox([index, readout])])])
    return Demo(box, images=[view.image], controls={"solution": index}, caption=readout,
                inputs={"T_world_tcp": T.tolist()})


def solutions_table(result: AnalyticIK, highlight: int | None = None) -> str:
    """An HTML table of the solutions: branch, q in degrees, limits; ``highlight`` in bold."""
    names = result.solutions[0].space.names if result.solutions else ()
    head = "".join(f"<th>{n}</th>" for n in names)
    rows = []
    for k, s in enumerate(result.solutions):
        style = "font-weight:bold;background:#eef;" if k == highlight else ""
        cells = "".join(
            f"<td style='text-align:right;{'color:#c00;' if n in s.limit_breaks else ''}'>{math.degrees(v) + 0.0:.1f}</td>"
            for n, v in zip(names, np.round(s.q, 10)))
        status = (f"<span style='color:green'>{tr('ok')}</span>" if s.within_limits
                  else f"<span style='color:#c00'>{tr('breaks {joints}', joints=', '.join(s.limit_breaks))}</span>")
        rows.append(f"<tr style='{style}'><td>{k}</td><td>{s.branch}</td>{cells}<td>{status}</td></tr>")
    return (f"<div style='font-size:85%'>{html.escape(result.reason)}</div>"
            f"<table style='font-size:80%;border-collapse:collapse'><tr><th>#</th><th>{tr('branch')}</th>{head}"
            f"<th>{tr('limits')}</th></tr>{''.join(rows)}</table>"
            f"<div style='font-size:80%'>{tr('angles in degrees')}</div>")


# --- static figures for the chapter --------------------------------------------------------


def convergence_figure(panels: Mapping[str, Mapping[str, IKResult]], tol: float) -> StaticFigure:
    """One log-scale panel per entry of ``panels`` (title -> {label: result}): error vs iteration."""
    fig = Figure(figsize=(4.2 * len(panels), 3.3), dpi=DPI, layout="constrained")
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (title, runs) in zip(axes, panels.items()):
        for label, result in runs.items():
            legend = (f"{label} ({result.iterations})" if result.success
                      else tr("{label} ({iterations}, failed)", label=label, iterations=result.iterations))
            ax.semilogy(np.maximum(result.history, 1e-9), "-", lw=1.5, label=legend)
        ax.axhline(tol, color="0.4", ls="--", lw=1)
        ax.set_xlabel(tr("iteration"))
        ax.set_ylabel(tr("position error [m]"))
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="major", lw=0.3)
        ax.legend(fontsize=7, title=tr("(iterations)"), title_fontsize=7)
    return StaticFigure(fig, tr("convergence: {panels}", panels="; ".join(panels)))


def count_histogram_figure(counts: Sequence[int], max_count: int = 8) -> StaticFigure:
    """Bar chart: how many poses have 0, 1, ..., max_count solutions within the limits."""
    counts = np.asarray(counts, dtype=int)
    freq = np.bincount(counts, minlength=max_count + 1)
    fig = Figure(figsize=(4.8, 2.8), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    bars = ax.bar(np.arange(max_count + 1), freq, color="tab:blue")
    for b, f in zip(bars, freq):
        if f:
            ax.text(b.get_x() + b.get_width() / 2, f, str(f), ha="center", va="bottom", fontsize=8)
    ax.set_xticks(np.arange(max_count + 1))
    ax.set_xlabel(tr("solutions within the joint limits"))
    ax.set_ylabel(tr("poses"))
    ax.set_title(tr("{n} random reachable poses of arm6", n=len(counts)), fontsize=10)
    ax.set_ylim(0, freq.max() * 1.15)
    return StaticFigure(fig, tr("solution counts over {n} poses", n=len(counts)))
