"""Demos for the workspace chapter: the 2-link annulus, and a MuJoCo arm tracing its reach."""

from __future__ import annotations

import math

import ipywidgets as widgets
import numpy as np
from matplotlib.patches import Circle

from armbook.interactive import Demo
from armbook.language import tr
from armbook.models import load, site_id
from armbook.planar import ik_2link, planar_chain_points
from armbook.plots import FigureView, xz_plane_axes
from armbook.sliders import JointSliders, value_slider
from armbook.view import MujocoView
from armbook.workspace import annulus_radii, raster_2link, reach_report

REACHABLE, UNREACHABLE = "tab:green", "tab:red"


class AnnulusPlot:
    """The annulus |L1-L2| <= r <= L1+L2, a test point, and the arm reaching it (both elbows)."""

    def __init__(self, L1: float, L2: float, limit: float = 1.0) -> None:
        self.view = FigureView(figsize=(4.2, 4.2))
        ax = self.view.ax
        xz_plane_axes(ax, limit)
        self.outer = ax.add_patch(Circle((0, 0), 1, color="tab:blue", alpha=0.18, lw=0))
        self.inner = ax.add_patch(Circle((0, 0), 0, color="white", lw=0))
        self.outer_edge = ax.add_patch(Circle((0, 0), 1, fill=False, color="tab:blue", lw=1))
        self.inner_edge = ax.add_patch(Circle((0, 0), 0, fill=False, color="tab:blue", lw=1, ls="--"))
        (self.arm_a,) = ax.plot([], [], "-o", color="0.25", lw=2.5, ms=4, label=tr("elbow A"))
        (self.arm_b,) = ax.plot([], [], "--o", color="0.55", lw=2, ms=4, label=tr("elbow B"))
        (self.point,) = ax.plot([], [], "*", ms=14, mec="k")
        ax.plot([0], [0], "ks", ms=6)
        self.title = ax.set_title("")
        ax.legend(loc="lower left", fontsize=7)
        self.view.set_moving(self.arm_a, self.arm_b, self.point, self.title)  # the annulus moves with L1, L2 only

    def draw(self, L1: float, L2: float, p) -> str:
        """Redraw for link lengths L1, L2 and test point p = (x, z); return the verdict text."""
        r_min, r_max = annulus_radii(L1, L2)
        self.outer.set_radius(r_max)
        self.outer_edge.set_radius(r_max)
        self.inner.set_radius(r_min)
        self.inner_edge.set_radius(r_min)
        report = reach_report(p, L1, L2)
        self.point.set_data([p[0]], [p[1]])
        self.point.set_color(REACHABLE if report.reachable else UNREACHABLE)
        result = ik_2link(p, L1, L2)
        for line, q in zip((self.arm_a, self.arm_b), list(result.solutions.values()) or [None, None]):
            pts = planar_chain_points(q, [L1, L2]) if q is not None else np.empty((0, 2))
            line.set_data(pts[:, 0], pts[:, 1])
        if report.reachable:
            self.title.set_text(tr("({x:.2f}, {z:.2f}) reachable", x=p[0], z=p[1]))
        else:
            self.title.set_text(tr("({x:.2f}, {z:.2f}) unreachable", x=p[0], z=p[1]))
        self.title.set_color(REACHABLE if report.reachable else UNREACHABLE)
        self.view.refresh(static=(L1, L2))
        if report.reachable:
            return tr("reachable: {reason}", reason=report.reason)
        return tr("unreachable: {reason}", reason=report.reason)


def annulus_explorer(L1: float = 0.3, L2: float = 0.25, point=(0.4, 0.2)) -> Demo:
    """Sliders for L1, L2 and a test point (x, z); the annulus and the arm redraw in place."""
    plot = AnnulusPlot(L1, L2)
    controls = {
        "L1": value_slider("L1 [m]", L1, 0.05, 0.5, 0.005, width="330px"),
        "L2": value_slider("L2 [m]", L2, 0.05, 0.5, 0.005, width="330px"),
        "x": value_slider("x [m]", point[0], -0.95, 0.95, 0.005, width="330px"),
        "z": value_slider("z [m]", point[1], -0.95, 0.95, 0.005, width="330px"),
    }
    readout = widgets.HTML()

    def redraw(change=None) -> None:
        c = {k: s.value for k, s in controls.items()}
        readout.value = plot.draw(c["L1"], c["L2"], (c["x"], c["z"]))

    for s in controls.values():
        s.observe(redraw, names="value")
    redraw()
    box = widgets.HBox([plot.view.image, widgets.VBox([*controls.values(), readout])])
    demo = Demo(box, images=[plot.view.image], controls=controls, caption=readout)
    demo.plot = plot  # for tests
    return demo


class TipTrace:
    """The annulus outline and the tip positions the MuJoCo arm has visited so far."""

    def __init__(self, L1: float, L2: float) -> None:
        self.view = FigureView(figsize=(3.0, 3.0))
        ax = self.view.ax
        r_min, r_max = annulus_radii(L1, L2)
        lim = 1.1 * r_max
        xz_plane_axes(ax, lim, grid=False)
        for r in (r_min, r_max):
            ax.add_patch(Circle((0, 0), r, fill=False, color="tab:blue", lw=1, ls="--"))
        self.points: list[np.ndarray] = []
        self.scatter = ax.scatter([], [], s=4, color="tab:orange")
        (self.current,) = ax.plot([], [], "o", color="tab:red", ms=6)
        self.title = ax.set_title("", fontsize=9)

    def add(self, p_xz, refresh: bool = True) -> None:
        """Append one tip position (x, z) in m; redraw unless ``refresh`` is False."""
        self.points.append(np.asarray(p_xz, float))
        if refresh:
            pts = np.array(self.points)
            self.scatter.set_offsets(pts)
            self.current.set_data([pts[-1, 0]], [pts[-1, 1]])
            n = len(self.points)
            self.title.set_text(tr("tip trace: {n} point", n=n) if n == 1 else tr("tip trace: {n} points", n=n))
            self.view.refresh()

    def clear(self) -> None:
        self.points.clear()
        self.scatter.set_offsets(np.empty((0, 2)))
        self.view.refresh()


def mujoco_tip_trace(model_name: str = "planar_2link", n_explore: int = 400) -> Demo:
    """The planar MuJoCo arm driven by its joint sliders; every tip position joins a trace.

    An "explore" slider walks the joints along :func:`raster_2link`, so moving it from 0 to
    the end fills the reachable set row by row.
    """
    model, data = load(model_name)
    tip = site_id(model, "tip")
    L1 = float(np.linalg.norm(model.body("forearm").pos))
    L2 = float(np.linalg.norm(model.site_pos[tip]))
    view = MujocoView(model, data, camera="side")
    trace = TipTrace(L1, L2)
    readout = widgets.HTML()

    def record(q) -> None:
        p_world = data.site_xpos[tip]
        trace.add((p_world[0], p_world[2]))
        readout.value = tr("q = ({q1:.1f}°, {q2:.1f}°) &rarr; tip (x, z) = ({x:.3f}, {z:.3f}) m, r = {r:.3f} m",
                           q1=math.degrees(q[0]), q2=math.degrees(q[1]), x=p_world[0], z=p_world[2],
                           r=math.hypot(p_world[0], p_world[2]))

    panel = JointSliders(model, data, view=view, on_change=[record])
    path = raster_2link(n_explore, panel.arm.lower, panel.arm.upper)
    explore = widgets.IntSlider(value=0, min=0, max=n_explore - 1, description=tr("explore step"),
                                continuous_update=True, layout=widgets.Layout(width="420px"),
                                style={"description_width": "110px"})

    def walk(change) -> None:
        # Trace every path point between the old and the new slider position, render only the last.
        old, new = change["old"], change["new"]
        step = 1 if new >= old else -1
        for k in range(old + step, new, step):
            panel.arm.update(path[k])
            p_world = panel.arm.site_position("tip")
            trace.add((p_world[0], p_world[2]), refresh=False)
        panel.set(path[new])

    explore.observe(walk, names="value")
    clear = widgets.Button(description=tr("clear trace"))
    clear.on_click(lambda _: trace.clear())
    panel.set(panel.q)  # draw the first frame and the first trace point
    box = widgets.VBox([widgets.HBox([view.image, trace.view.image]), panel.widget, explore, clear, readout])
    return Demo(box, images=[view.image, trace.view.image], controls={**panel.sliders, "explore": explore}, caption=readout)
