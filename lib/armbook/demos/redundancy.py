"""Demos and figures for the redundancy chapter.

:func:`self_motion_explorer` moves the planar 3-link arm through its one-dimensional null
space with the tip held still. The path is integrated once, when the demo is built (with
and without the drift correction, :meth:`armbook.redundancy.SelfMotion.path`), so a slider
move only looks up a stored configuration: cheap, and the same configuration every time
the slider comes back to the same value. The MuJoCo view, the drawing of the arm in the XZ
plane and the drift plot are updated in place.

The static figures (:func:`iteration_figure`, :func:`distance_distribution_figure`,
:func:`margin_figure`, :func:`planar_configurations_figure`) are drawn once each.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

import ipywidgets as widgets
import numpy as np
from matplotlib.figure import Figure

from armbook.arm import ArmState
from armbook.ik import IKResult
from armbook.interactive import Demo
from armbook.language import N_, cjk_font, pad, text_width, tr
from armbook.plots import DPI, FigureView, StaticFigure
from armbook.redundancy import limit_margins
from armbook.self_motion import SelfMotion, SelfMotionPath
from armbook.sliders import value_slider
from armbook.studies.ch09_redundancy import SELF_MOTION_DIRECTION
from armbook.view import MujocoView, add_sphere

#: One colour per variant, used in every figure of the chapter.
COLOURS = {"no bias": "0.45", "naive": "tab:red", "projected": "tab:blue", "projected, then settled": "tab:green"}
STYLES = {"no bias": ":", "naive": "--", "projected": "-", "projected, then settled": "-."}
#: The variants' names as the legends show them (the keys stay English: code compares them).
VARIANT_LABELS = (N_("no bias"), N_("naive"), N_("projected"), N_("projected, then settled"))


HOLD_RGBA = (0.95, 0.6, 0.05, 0.9)



def _colour(name: str) -> str:
    return COLOURS.get(name, "k")


# --- static figures ---------------------------------------------------------------------------


def iteration_figure(runs: Mapping[str, IKResult], margins: Mapping[str, Sequence[float]], *,
                     equilibrium: float | None = None, tol: float = 1e-4, show_iterations: int = 100) -> StaticFigure:
    """Left: distance to the target against iteration (log scale), one line per variant, with the
    predicted resting distance of the naive sum. Right: the smallest limit margin of each iterate.
    Both show the first ``show_iterations`` iterations (the legend gives each run's total)."""
    fig = Figure(figsize=(8.6, 3.3), dpi=DPI, layout="constrained")
    ax, bx = fig.subplots(1, 2)
    for name, r in runs.items():
        ax.semilogy(np.maximum(r.history, 1e-7), STYLES.get(name, "-"), color=_colour(name), lw=1.6,
                    label=tr("{name} ({reason}, {iterations} it.)", name=tr(name), reason=r.reason,
                             iterations=r.iterations))
    ax.set_xlim(0, show_iterations)
    ax.axhline(tol, color="0.6", lw=0.8)
    ax.text(show_iterations, tol * 1.25, tr("tol"), ha="right", va="bottom", fontsize=7, color="0.4")
    if equilibrium is not None:
        ax.axhline(equilibrium, color=_colour("naive"), lw=0.8, alpha=0.6)
        ax.text(show_iterations * 0.3, equilibrium * 1.3,
                tr("predicted resting distance |e*| = {distance:.2f} cm", distance=equilibrium * 100),
                fontsize=7, color=_colour("naive"))
    ax.set_xlabel(tr("iteration"))
    ax.set_ylabel(tr("distance to the target [m]"))
    ax.set_title(tr("the task"), fontsize=10)
    ax.grid(True, which="major", lw=0.3)
    ax.legend(fontsize=7, loc="center right")
    for name, m in margins.items():
        bx.plot(np.arange(len(m)), m, STYLES.get(name, "-"), color=_colour(name), lw=1.6, label=tr(name))
    bx.set_xlim(0, show_iterations)
    bx.set_ylim(0, 0.5)
    bx.set_xlabel(tr("iteration"))
    bx.set_ylabel(tr("smallest limit margin (0 to 0.5)"))
    bx.set_title(tr("the secondary objective"), fontsize=10)
    bx.grid(True, lw=0.3)
    bx.legend(fontsize=7)
    return StaticFigure(fig, tr("distance to the target and limit margin against iteration"), colors=128)


def _ecdf(ax, values, name: str) -> None:
    v = np.sort(np.asarray(values, float))
    ax.step(v, np.arange(1, v.size + 1) / v.size, where="post", color=_colour(name), ls=STYLES.get(name, "-"),
            lw=1.6, label=tr(name))


def distance_distribution_figure(distances: Mapping[str, Sequence[float]], *, chapter_value: float | None = None,
                                 tol: float = 1e-4) -> StaticFigure:
    """The distribution (empirical CDF, log x) of the final distance to the target, one curve per variant."""
    fig = Figure(figsize=(5.6, 3.2), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    n = 0
    for name, d in distances.items():
        _ecdf(ax, np.maximum(d, 1e-6), name)
        n = len(d)
    ax.set_xscale("log")
    ax.axvline(tol, color="0.6", lw=0.8)
    ax.text(tol * 1.1, 0.03, tr("tol"), fontsize=7, color="0.4")
    if chapter_value is not None:
        ax.axvline(chapter_value, color="k", lw=1.0, ls="--")
        ax.text(chapter_value * 1.08, 0.5, tr("chapter: {value:.1f} cm", value=chapter_value * 100), fontsize=7,
                rotation=90, va="center")
    ax.set_xlabel(tr("distance from the target when the solver stops [m]"))
    ax.set_ylabel(tr("fraction of targets"))
    ax.set_ylim(0, 1.02)
    ax.set_title(tr("{n} reachable targets", n=n), fontsize=10)
    ax.grid(True, which="major", lw=0.3)
    ax.legend(fontsize=7, loc="center left")
    return StaticFigure(fig, tr("final distance to the target over {n} targets", n=n), colors=128)


def margin_figure(margins: Mapping[str, Sequence[float]]) -> StaticFigure:
    """The distribution (empirical CDF) of the smallest limit margin of the returned q, one curve per variant."""
    fig = Figure(figsize=(5.6, 3.2), dpi=DPI, layout="constrained")
    ax = fig.subplots()
    for name, m in margins.items():
        _ecdf(ax, m, name)
    ax.set_xlim(0, 0.5)
    ax.set_ylim(0, 1.02)
    ax.set_xlabel(tr("smallest limit margin of the answer (0 = at a limit, 0.5 = centred)"))
    ax.set_ylabel(tr("fraction of targets"))
    ax.set_title(tr("further right = further from the limits"), fontsize=10)
    ax.grid(True, lw=0.3)
    ax.legend(fontsize=7, loc="upper left")
    return StaticFigure(fig, tr("limit margins of the answers"), colors=128)


def planar_configurations_figure(motion: SelfMotion, targets: Sequence, answers: Sequence[Mapping[str, np.ndarray]],
                                 q0=None) -> StaticFigure:
    """One panel per target: the planar arm in each variant's answer (XZ plane), the target as a star.

    ``answers[i]`` maps a variant name to its q for ``targets[i]`` ((x, y, z) or (x, z), m).
    Each panel lists every answer's smallest limit margin and the joint it belongs to.
    """
    k = len(targets)
    fig = Figure(figsize=(3.3 * k, 4.5), dpi=DPI, layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, k))
    handles = {}
    for ax, target, by_variant in zip(axes, targets, answers):
        target = np.asarray(target, float)
        t_xz = target[[0, 2]] if target.size == 3 else target
        if q0 is not None:
            p = motion.chain_points(q0)
            handles[N_("start")] = ax.plot(p[:, 0], p[:, 1], "-", color="0.85", lw=5, solid_capstyle="round", zorder=0)[0]
        lines = []
        for name, q in by_variant.items():
            p = motion.chain_points(q)
            m = limit_margins(q, motion.lower, motion.upper)
            handles[name] = ax.plot(p[:, 0], p[:, 1], STYLES.get(name, "-"), marker="o", ms=3.5, color=_colour(name),
                                    lw=2)[0]
            lines.append((tr(name), f"{m.min():.2f} ({motion.joints[int(np.argmin(m))].name})"))
        ax.plot(*t_xz, "*", ms=14, color="gold", mec="k", zorder=5)
        ax.plot(0, 0, "ks", ms=5)
        width = max(text_width(n) for n, _ in lines)
        ax.text(0.0, -0.21, tr("smallest limit margin") + "\n" + "\n".join(pad(n, width) + f"  {v}" for n, v in lines),
                transform=ax.transAxes, fontsize=7, va="top", ha="left", family=_monospace())
        ax.set_aspect("equal")
        ax.set_xlim(-0.95, 0.95)
        ax.set_ylim(-0.95, 1.0)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
        ax.grid(True, lw=0.3)
        ax.set_title(tr("target ({x:.2f}, {z:.2f}) m", x=t_xz[0], z=t_xz[1]), fontsize=9)
    fig.legend(list(handles.values()), [tr(name) for name in handles], loc="outside lower center", ncol=len(handles),
               fontsize=7)
    return StaticFigure(fig, tr("planar 3-link answers for {k} targets", k=k), colors=128)


def _monospace() -> list[str]:
    """A monospace font, then the font with Chinese glyphs that set_language("zh") chose (if any)."""
    return ["monospace", cjk_font()] if cjk_font() else ["monospace"]



# --- the live demo: self-motion -----------------------------------------------------------------


class SelfMotionPlot:
    """Left: the arm in the XZ plane, the held tip, and the joint traces along the path.
    Right: the tip's drift against s, with and without the correction (log scale)."""

    def __init__(self, motion: SelfMotion, corrected: SelfMotionPath, pure: SelfMotionPath) -> None:
        self.motion = motion
        self.view = FigureView(figsize=(7.0, 3.3))
        fig = self.view.figure
        fig.delaxes(self.view.ax)  # FigureView makes one axes; this plot needs two side by side
        self.ax, self.bx = fig.subplots(1, 2, gridspec_kw={"width_ratios": [1.0, 1.1]})
        ax, bx = self.ax, self.bx
        traces = np.array([motion.chain_points(q) for q in corrected.Q])  # (K, n + 1, 2)
        names = [j.name for j in motion.joints]
        for k, colour in zip(range(1, traces.shape[1] - 1), ("tab:orange", "tab:blue", "tab:purple")):
            ax.plot(traces[:, k, 0], traces[:, k, 1], "-", color=colour, lw=1.2, alpha=0.8, label=tr("{joint} path", joint=names[k]))
        start = motion.chain_points(corrected.at(0.0))
        ax.plot(start[:, 0], start[:, 1], "-", color="0.82", lw=5, solid_capstyle="round", zorder=0, label=tr("start (s = 0)"))
        (self.arm,) = ax.plot([], [], "-o", color="0.2", lw=2.2, ms=4, zorder=3)
        (self.pure_tip,) = ax.plot([], [], "x", color="tab:red", ms=7, mew=2, zorder=4)
        ax.plot(*corrected.p_hold, "*", ms=13, color="gold", mec="k", zorder=5)
        ax.plot(0, 0, "ks", ms=5)
        pts = traces.reshape(-1, 2)
        centre, half = 0.5 * (pts.min(0) + pts.max(0)), 0.5 * float(np.ptp(pts, axis=0).max()) + 0.08
        ax.set_aspect("equal")
        ax.set_xlim(centre[0] - half, centre[0] + half)
        ax.set_ylim(centre[1] - half, centre[1] + half)
        ax.set_xlabel("x [m]")
        ax.set_ylabel("z [m]")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=6, loc="lower left")
        ax.set_title(tr("tip held at the star"), fontsize=9)
        bx.semilogy(corrected.s, np.maximum(corrected.drift, 1e-12), "-", color="tab:green", lw=1.5,
                    label=tr("N z step + correction"))
        bx.semilogy(pure.s, np.maximum(pure.drift, 1e-12), "-", color="tab:red", lw=1.5, label=tr("N z step only"))
        (self.dot_c,) = bx.plot([], [], "o", color="tab:green", ms=5)
        (self.dot_p,) = bx.plot([], [], "o", color="tab:red", ms=5)
        self.cursor = bx.axvline(0.0, color="0.3", lw=0.8)
        bx.set_ylim(1e-12, 0.1)
        bx.set_xlabel(tr("s: joint travel along the null space [rad]"))
        bx.set_ylabel(tr("tip drift [m]"))
        bx.grid(True, which="major", lw=0.3)
        bx.legend(fontsize=7, loc="center left")
        bx.set_title(tr("step h = {h:g} rad", h=corrected.h), fontsize=9)
        self.view.set_moving(self.arm, self.pure_tip, self.dot_c, self.dot_p, self.cursor)

    def draw(self, q: np.ndarray, s: float, drift_c: float, q_pure: np.ndarray | None, drift_p: float | None) -> None:
        p = self.motion.chain_points(q)
        self.arm.set_data(p[:, 0], p[:, 1])
        if q_pure is None:
            self.pure_tip.set_data([], [])
            self.dot_p.set_data([], [])
        else:
            tip = self.motion.tip(q_pure)
            self.pure_tip.set_data([tip[0]], [tip[1]])
            self.dot_p.set_data([s], [max(drift_p, 1e-12)])
        self.dot_c.set_data([s], [max(drift_c, 1e-12)])
        self.cursor.set_xdata([s, s])
        self.view.refresh()


def self_motion_explorer(keyframe: str = "folded", direction=SELF_MOTION_DIRECTION, *, h: float = 0.02,
                         s_max: float = 2 * math.pi, projector: Callable | None = None) -> Demo:
    """The planar 3-link arm moved through its null space by an ``s`` slider, its tip held still.

    Two paths are integrated once, from the model's ``keyframe`` both ways until a joint limit: with a
    position-IK correction after every null-space step, and without (pure q ← q + h N z).
    The slider picks the stored configuration nearest to s on the corrected path; the red
    cross in the drawing is where the uncorrected path has carried the tip by then. The
    readout prints both drifts. ``projector`` (J -> N): the reader's own null-space projector for
    the integration (default :func:`armbook.redundancy.nullspace_projector`).
    """
    arm = ArmState.load("planar_3link", "tip", keyframe=keyframe)
    model, data = arm.model, arm.data
    q_start = arm.q
    motion = SelfMotion(model, "tip", plane="xz", projector=projector)
    corrected = motion.path(q_start, direction, h=h, s_max=s_max, correct=True)
    pure = motion.path(q_start, direction, h=h, s_max=s_max, correct=False)
    p_hold_world = np.array([corrected.p_hold[0], 0.0, corrected.p_hold[1]])
    view = MujocoView(model, data, camera="side",
                      overlays=[lambda scene: add_sphere(scene, p_hold_world, 0.035, HOLD_RGBA)])
    plot = SelfMotionPlot(motion, corrected, pure)
    readout = widgets.HTML()
    slider = value_slider(tr("s [rad]"), 0.0, float(corrected.s[0]), float(corrected.s[-1]), h, ".2f",
                          width="460px", label_width="60px")

    def show(change=None) -> None:
        s = float(slider.value)
        i = corrected.index(s)
        q = corrected.Q[i]
        arm.update(q)
        view.update()
        inside = pure.s[0] - 1e-9 <= s <= pure.s[-1] + 1e-9
        j = pure.index(s)
        plot.draw(q, corrected.s[i], corrected.drift[i], pure.Q[j] if inside else None, pure.drift[j] if inside else None)
        m = limit_margins(q, motion.lower, motion.upper)
        k = int(np.argmin(m))
        pure_text = (f"{pure.drift[j] * 1000:.2f} mm" if inside
                     else "&mdash; " + tr("(that path ended at s = {s:.2f}: {why})", s=pure.s[0] if s < 0 else pure.s[-1],
                                          why=pure.stops[0 if s < 0 else 1]))
        readout.value = (
            f"s = {corrected.s[i]:+.2f} rad &middot; q = ({', '.join(f'{math.degrees(v):.1f}' for v in q)}) deg<br>"
            + tr("tip drift: <b>{drift:.1e} m</b> with the correction, <span style='color:#c00'>{pure}</span> with N z "
                 "steps alone", drift=corrected.drift[i], pure=pure_text) + "<br>"
            + tr("smallest limit margin {margin:.2f} ({joint})", margin=m[k], joint=motion.joints[k].name))

    slider.observe(show, names="value")
    show()
    ends = ("<div style='font-size:85%'>" + tr("path ends: s = {s0:.2f} rad ({stop0}), s = {s1:.2f} rad ({stop1})",
                                                s0=corrected.s[0], stop0=corrected.stops[0], s1=corrected.s[-1],
                                                stop1=corrected.stops[1]) + "</div>")
    box = widgets.VBox([widgets.HBox([view.image, plot.view.image]), slider, readout, widgets.HTML(ends)])
    demo = Demo(box, images=[view.image, plot.view.image], controls={"s": slider}, caption=readout)
    demo.view, demo.plot = view, plot  # for tests and benchmarks
    return demo
