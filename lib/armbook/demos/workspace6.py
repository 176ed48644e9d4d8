"""Figures and the live demo of the 6-axis workspace chapter.

The point clouds come from :func:`armbook.workspace6.sample_workspace`; everything here only
slices, histograms and draws them. Static figures are plain matplotlib ``Figure`` objects
(not pyplot) wrapped in :class:`StaticFigure`, which shows itself once as a PNG. The live demo
keeps one :class:`~armbook.plots.FigureView` and one :class:`~armbook.view.MujocoView` and
only re-histograms and redraws them in place when a control moves.
"""

from __future__ import annotations


import ipywidgets as widgets
import mujoco
import numpy as np
from matplotlib.colors import BoundaryNorm, ListedColormap, LogNorm
from matplotlib.figure import Figure
from matplotlib.patches import Circle, Patch

from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.interactive import Demo
from armbook.language import N_, tr
from armbook.plots import FigureView, StaticFigure
from armbook.sliders import value_slider
from armbook.studies.ch05_workspace_6axis import LOST, DirectionReach, compare_map
from armbook.view import MujocoView, add_sphere
from armbook.workspace6 import DensityGrid, density_grid, probability_density, slab_grid

#: Plot windows (m) for the two slice planes: 2 cm cells over the whole reach of arm6.
WINDOWS = {
    ("x", "z"): ((-0.72, 0.72), (-0.40, 1.04)),
    ("x", "y"): ((-0.72, 0.72), (-0.72, 0.72)),
}
BINS = 72
#: Colour scale of the density maps: probability density of the tool position in 1/m³.
DENSITY_NORM = dict(vmin=0.02, vmax=50.0)

#: Colours and legend labels of the compare map's categories (NEITHER, BOTH, LOST, UNSURE, ONLY_LIMITED).
COMPARE_COLOURS = ["white", "0.80", "tab:red", "#f6c89f", "tab:blue"]
COMPARE_LABELS = [N_("reached by neither"), N_("reached with and without limits"),
                  N_("only without limits (lost to the limits)"), N_("only without limits, too few samples to tell"),
                  N_("only with limits (sampling noise)")]


def _frame_axes(ax, plane, centre, radius, normal_value) -> None:
    """Labels, equal aspect, the quick-distance circle cut by the slice, and the floor line."""
    a, b = plane
    ax.set_aspect("equal")
    ax.set_xlabel(f"{a} [m]")
    ax.set_ylabel(f"{b} [m]")
    (a_lo, a_hi), (b_lo, b_hi) = WINDOWS[tuple(plane)]
    ax.set_xlim(a_lo, a_hi)
    ax.set_ylim(b_lo, b_hi)
    normal = ({"x", "y", "z"} - set(plane)).pop()
    k = "xyz".index(normal)
    depth = normal_value - centre[k]
    cut = np.sqrt(max(radius**2 - depth**2, 0.0))  # the sphere's circle in this slice
    circle = ax.add_patch(Circle((centre["xyz".index(a)], centre["xyz".index(b)]), cut, fill=False, ls="--",
                                 lw=0.9, color="k"))
    if b == "z":
        ax.axhline(0.0, color="0.45", lw=0.8)
    ax.plot([centre["xyz".index(a)]], [centre["xyz".index(b)]], "k+", ms=7)
    return circle


def _slice_title(plane, value, half_width) -> str:
    normal = ({"x", "y", "z"} - set(plane)).pop()
    return f"{normal} = {value:+.2f} ± {half_width:.2f} m"


def slice_pair_figure(p_limited: np.ndarray, p_unlimited: np.ndarray, plane, value: float, half_width: float,
                      centre, radius: float, dpi: int = 70) -> StaticFigure:
    """Tool-position density in one slab, with limits (left) and without (right), on a shared log scale.

    ``p_limited``/``p_unlimited``: (N, 3) tool positions (m); ``centre``/``radius``: the quick
    distance sphere, drawn dashed where it meets the slab.
    """
    plane = tuple(plane)
    fig = Figure(figsize=(8.6, 4.0 if plane == ("x", "z") else 3.9), dpi=dpi, layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    norm = LogNorm(**DENSITY_NORM)
    where = _slice_title(plane, value, half_width)
    clouds = [(tr("with joint limits: {slice}", slice=where), p_limited),
              (tr("without joint limits: {slice}", slice=where), p_unlimited)]
    for ax, (title, p) in zip(axes, clouds):
        grid = slab_grid(p, plane, value, half_width, BINS, WINDOWS[tuple(plane)])
        rho = np.ma.masked_equal(probability_density(grid, len(p), half_width), 0.0)
        image = ax.imshow(rho.T, origin="lower", extent=grid.extent, norm=norm, cmap="viridis", interpolation="nearest")
        _frame_axes(ax, plane, centre, radius, value)
        ax.set_title(title, fontsize=9)
    axes[1].set_ylabel("")
    fig.colorbar(image, ax=axes, shrink=0.85, label=tr("tool position density [1/m³]"))
    return StaticFigure(fig, tr("{plane} slice at {value:+.2f} m, with and without limits",
                                plane=plane[0] + plane[1], value=value))


def difference_figure(p_limited: np.ndarray, p_unlimited: np.ndarray, slices, half_width: float, centre,
                      radius: float, min_count: int, dpi: int = 70) -> StaticFigure:
    """Compare maps (which arm reaches each cell, see :func:`compare_map`) for (plane, value) slices side by side."""
    fig = Figure(figsize=(8.6, 4.6), dpi=dpi, layout="constrained")
    axes = np.atleast_1d(fig.subplots(1, len(slices)))
    cmap = ListedColormap(COMPARE_COLOURS)
    norm = BoundaryNorm(np.arange(-0.5, 5.5), cmap.N)
    for ax, (plane, value) in zip(axes, slices):
        plane = tuple(plane)
        lim = slab_grid(p_limited, plane, value, half_width, BINS, WINDOWS[tuple(plane)])
        free = slab_grid(p_unlimited, plane, value, half_width, BINS, WINDOWS[tuple(plane)])
        ax.imshow(compare_map(lim, free, min_count).T, origin="lower", extent=lim.extent, cmap=cmap, norm=norm,
                  interpolation="nearest")
        _frame_axes(ax, plane, centre, radius, value)
        ax.set_title(tr("{plane} slice, {slice}", plane=plane[0] + plane[1], slice=_slice_title(plane, value, half_width)),
                     fontsize=9)
    handles = [Patch(facecolor=c, edgecolor="0.5", label=tr(t)) for c, t in zip(COMPARE_COLOURS[1:], COMPARE_LABELS[1:])]
    fig.legend(handles=handles, loc="outside lower center", ncol=2, fontsize=8, frameon=False)
    return StaticFigure(fig, tr("cells reached only without joint limits"))


def direction_figure(limited: DirectionReach, unlimited: DirectionReach, radius: float, dpi: int = 70) -> StaticFigure:
    """How far short of the sphere r = radius the farthest sample falls, per direction (mm), both arms."""
    fig = Figure(figsize=(8.6, 3.3), dpi=dpi, layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    panels = [(tr("with joint limits: reach shortfall"), limited), (tr("without joint limits: reach shortfall"), unlimited)]
    for ax, (title, reach) in zip(axes, panels):
        shortfall_mm = 1000 * (radius - reach.r_max)
        extent = (-180, 180, -1, 1)
        image = ax.imshow(shortfall_mm, origin="lower", extent=extent, aspect="auto", cmap="magma_r", vmin=0, vmax=60,
                          interpolation="nearest")
        ax.set_xlabel(tr("azimuth [deg] (0 = +x, behind the arm)"))
        ax.set_title(title, fontsize=9)
        ax.set_xticks(range(-180, 181, 60))
    axes[0].set_ylabel(tr("sin(elevation)"))
    fig.colorbar(image, ax=axes, shrink=0.9, extend="max", label=tr("bound minus farthest sample [mm]"))
    return StaticFigure(fig, tr("reach shortfall by direction"))


def wrist_figure(p_wrist_limited: np.ndarray, p_wrist_unlimited: np.ndarray, half_width: float, centre,
                 radii: dict[str, float], dpi: int = 70) -> StaticFigure:
    """Wrist-centre density in the slab |y| < half_width, with and without limits, with reference circles."""
    fig = Figure(figsize=(8.6, 4.0), dpi=dpi, layout="constrained")
    axes = fig.subplots(1, 2, sharey=True)
    norm = LogNorm(**DENSITY_NORM)
    plane = ("x", "z")
    panels = [(tr("wrist centre, with limits: y = 0 ± {half_width:.2f} m", half_width=half_width), p_wrist_limited),
              (tr("wrist centre, without limits: y = 0 ± {half_width:.2f} m", half_width=half_width), p_wrist_unlimited)]
    for ax, (title, p) in zip(axes, panels):
        grid = slab_grid(p, plane, 0.0, half_width, BINS, WINDOWS[tuple(plane)])
        rho = np.ma.masked_equal(probability_density(grid, len(p), half_width), 0.0)
        image = ax.imshow(rho.T, origin="lower", extent=grid.extent, norm=norm, cmap="viridis", interpolation="nearest")
        _frame_axes(ax, plane, centre, max(radii.values()), 0.0)
        for r in radii.values():
            ax.add_patch(Circle((centre[0], centre[2]), r, fill=False, ls=":", lw=0.9, color="tab:red"))
        ax.set_title(title, fontsize=9)
    axes[1].set_ylabel("")
    fig.colorbar(image, ax=axes, shrink=0.85, label=tr("wrist centre density [1/m³]"))
    return StaticFigure(fig, tr("wrist centre slice"))


# --- the live demo ------------------------------------------------------------------------------


def _slab_overlay(state: dict):
    """A MuJoCo scene overlay: the current slice as a thin translucent box, and the chosen tool point."""

    def draw(scene: mujoco.MjvScene) -> None:
        if scene.ngeom < scene.maxgeom:
            (a_lo, a_hi), (b_lo, b_hi) = WINDOWS[state["plane"]]
            if state["plane"] == ("x", "z"):
                pos = [(a_lo + a_hi) / 2, state["value"], (b_lo + b_hi) / 2]
                size = [(a_hi - a_lo) / 2, state["half_width"], (b_hi - b_lo) / 2]
            else:
                pos = [(a_lo + a_hi) / 2, (b_lo + b_hi) / 2, state["value"]]
                size = [(a_hi - a_lo) / 2, (b_hi - b_lo) / 2, state["half_width"]]
            geom = scene.geoms[scene.ngeom]
            scene.ngeom += 1
            mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_BOX, np.array(size, float), np.array(pos, float),
                                np.eye(3).ravel(), np.array([0.2, 0.5, 1.0, 0.12], np.float32))
        if state["target"] is not None:
            add_sphere(scene, state["target"], 0.015, rgba=(1.0, 0.1, 0.1, 1.0))

    return draw


#: Slab keys: a point's coordinate along the slab normal in units of 0.1 mm, as int16 so that
#: NumPy sorts them with a linear-time radix sort (coordinates must stay within ±3.27 m).
_KEY_SCALE = 1e4


class _SlabIndex:
    """One cloud's points ordered along one axis, so that any slab is one contiguous run.

    The sorted copy is kept in float32 (a tenth of a micrometre is plenty for 2 cm cells), so
    a slab costs two binary searches and a slice of memory, not a pass over all the points.
    """

    def __init__(self, p_world: np.ndarray, normal: int) -> None:
        coordinate = p_world[:, normal]
        if np.abs(coordinate).max() * _KEY_SCALE >= np.iinfo(np.int16).max:
            raise InputValueError("the slice demo needs coordinates within ±3.2 m")
        keys = np.floor(coordinate * _KEY_SCALE).astype(np.int16)
        self.order = np.argsort(keys, kind="stable")  # radix sort for int16
        self.keys = keys[self.order]
        self.points = p_world[self.order].astype(np.float32)
        self.normal = normal

    def slab(self, value: float, half_width: float) -> tuple[np.ndarray, np.ndarray]:
        """(indices into the original cloud, points as float64) of the open slab |p[normal] - value| < half_width."""
        lo = np.searchsorted(self.keys, np.int16(np.floor((value - half_width) * _KEY_SCALE)), side="left")
        hi = np.searchsorted(self.keys, np.int16(np.floor((value + half_width) * _KEY_SCALE)), side="right")
        points = self.points[lo:hi]
        inside = np.abs(points[:, self.normal] - value) < half_width  # the keys only narrow it down
        return self.order[lo:hi][inside], points[inside].astype(np.float64)


class SliceExplorer:
    """One slice plot (density or compare map) and the real arm in the pose that reaches farthest in the slice.

    The axes, ticks and labels are drawn once per plane and kept as a background; a move only
    draws the image, circle, markers and title again (blitting, :meth:`~armbook.plots.FigureView.set_moving`)
    into the same :class:`~armbook.plots.FigureView` image widget.
    """

    MODES = ("with limits", "no limits", "compare")
    #: How each mode is shown: the toggle's label, and the plot's title over the slice.
    MODE_LABELS = {"with limits": N_("with limits"), "no limits": N_("no limits"), "compare": N_("compare")}
    MODE_TITLES = {"with limits": N_("with limits: {slice}"), "no limits": N_("no limits: {slice}"),
                   "compare": N_("compare: {slice}")}

    def __init__(self, p_limited: np.ndarray, q_limited: np.ndarray, p_unlimited: np.ndarray, centre,
                 radius: float, half_width: float = 0.02, min_count: int = 5) -> None:
        if len(p_limited) != len(q_limited):
            raise InputValueError(f"p_limited and q_limited must have one row per configuration, got {len(p_limited)} "
                             f"and {len(q_limited)}")
        self.centre, self.radius = np.asarray(centre, float), float(radius)
        self.half_width, self.min_count = float(half_width), int(min_count)
        clouds = {"with limits": np.asarray(p_limited, float), "no limits": np.asarray(p_unlimited, float)}
        # Each cloud indexed once along y (for XZ slices) and once along z (for XY slices).
        self.slabs = {(name, normal): _SlabIndex(p, normal) for name, p in clouds.items() for normal in (1, 2)}
        self.n_points = {name: len(p) for name, p in clouds.items()}
        self.q_limited = np.asarray(q_limited, float)
        self.pose: np.ndarray | None = None

        self.view = FigureView(figsize=(4.3, 4.3), dpi=72)
        # Both plot windows are square, so the axes keep one fixed place: no layout pass per move.
        self.view.figure.set_layout_engine("none")
        ax = self.view.ax
        ax.set_position((0.15, 0.1, 0.8, 0.82))
        self.image = ax.imshow(np.zeros((BINS, BINS)), origin="lower", cmap="viridis", interpolation="nearest",
                               norm=LogNorm(**DENSITY_NORM))
        self.circle = Circle((0, 0), 1, fill=False, ls="--", lw=0.9, color="k")
        ax.add_patch(self.circle)
        (self.floor,) = ax.plot([-1, 1], [0, 0], color="0.45", lw=0.8)
        (self.shoulder,) = ax.plot([], [], "k+", ms=7)
        (self.star,) = ax.plot([], [], "*", color="tab:red", mec="k", ms=12)
        ax.set_aspect("equal")
        # a plain text, not ax.set_title: a title repositions itself on every full draw
        self.title = ax.text(0.5, 1.015, "", transform=ax.transAxes, ha="center", va="bottom", fontsize=9)
        self.compare_cmap = ListedColormap(COMPARE_COLOURS)
        self.compare_norm = BoundaryNorm(np.arange(-0.5, 5.5), self.compare_cmap.N)
        self.density_norm = LogNorm(**DENSITY_NORM)
        self.state = {"plane": ("x", "z"), "value": 0.0, "half_width": self.half_width, "target": None}
        # The ticks point outwards and there is no grid, so the axes can be drawn below the map and
        # stay in the background: only the map and what lies on it are drawn again per move.
        ax.set_axisbelow(True)
        self.image.set_zorder(0.75)
        self.view.set_moving(self.image, self.circle, self.shoulder, self.star, self.title)

    def _grid(self, name: str, plane, value: float) -> tuple[DensityGrid, np.ndarray, np.ndarray]:
        """The slab's histogram, and the indices and positions of the points in the slab."""
        normal = "xyz".index(({"x", "y", "z"} - set(plane)).pop())
        index, points = self.slabs[name, normal].slab(value, self.half_width)
        grid = density_grid(points, plane, BINS, WINDOWS[plane])
        return grid, index, points

    def draw(self, plane: tuple[str, str], value: float, mode: str) -> str:
        """Redraw for a slice of ``plane`` at ``value`` (m) in ``mode``; return the readout text."""
        if mode not in self.MODES:
            raise InputValueError(f"mode must be one of {self.MODES}, got {mode!r}")
        plane = tuple(plane)
        lim, index, points = self._grid("with limits", plane, value)
        ax = self.view.ax
        if mode == "compare":
            free = self._grid("no limits", plane, value)[0]
            categories = compare_map(lim, free, self.min_count)
            self.image.set_data(categories.T)
            self.image.set_cmap(self.compare_cmap)
            self.image.set_norm(self.compare_norm)
            lost = int((categories == LOST).sum())
            summary = tr("{n_free:,} samples without limits, {n_limited:,} with; {lost} cells (2 cm) lost to the limits "
                         "(red: >= {min_count} samples without limits, none with)", n_free=int(free.counts.sum()),
                         n_limited=int(lim.counts.sum()), lost=lost, min_count=self.min_count)
        else:
            grid = lim if mode == "with limits" else self._grid("no limits", plane, value)[0]
            n_total = self.n_points[mode]
            self.image.set_data(np.ma.masked_equal(probability_density(grid, n_total, self.half_width), 0.0).T)
            self.image.set_cmap("viridis")
            self.image.set_norm(self.density_norm)
            if mode == "with limits":
                summary = tr("{n:,} of {n_total:,} samples with limits lie in this slice", n=int(grid.counts.sum()),
                             n_total=n_total)
            else:
                summary = tr("{n:,} of {n_total:,} samples no limits lie in this slice", n=int(grid.counts.sum()),
                             n_total=n_total)
        self.image.set_extent(lim.extent)
        (a_lo, a_hi), (b_lo, b_hi) = WINDOWS[plane]
        ax.set_xlim(a_lo, a_hi)
        ax.set_ylim(b_lo, b_hi)
        ax.set_xlabel(f"{plane[0]} [m]")
        ax.set_ylabel(f"{plane[1]} [m]")
        a, b = "xyz".index(plane[0]), "xyz".index(plane[1])
        normal = 3 - a - b
        cut = np.sqrt(max(self.radius**2 - (value - self.centre[normal]) ** 2, 0.0))
        self.circle.set_center((self.centre[a], self.centre[b]))
        self.circle.set_radius(cut)
        self.shoulder.set_data([self.centre[a]], [self.centre[b]])
        self.title.set_text(tr(self.MODE_TITLES[mode], slice=_slice_title(plane, value, self.half_width)))
        self.floor.set_visible(plane == ("x", "z"))

        # The in-limit pose reaching farthest from the shoulder inside this slice.
        self.state.update(plane=plane, value=value, target=None)
        if len(points):
            k = int(np.argmax(np.linalg.norm(points - self.centre, axis=1)))
            p_tool = points[k]
            self.star.set_data([p_tool[a]], [p_tool[b]])
            self.state["target"] = p_tool
            self.pose = self.q_limited[index[k]]
            reach = tr("; the real arm reaches farthest here at r = {r:.4f} m (bound {bound:.4f} m), q = {q} deg",
                       r=np.linalg.norm(p_tool - self.centre), bound=self.radius, q=np.degrees(self.pose).round(0))
        else:
            self.star.set_data([], [])
            self.pose = None
            reach = tr("; the real arm does not reach this slice")
        self.view.refresh(static=plane)  # the axes, ticks and labels change with the plane only
        return summary + reach


def slice_explorer(p_limited: np.ndarray, q_limited: np.ndarray, p_unlimited: np.ndarray, centre, radius: float,
                   half_width: float = 0.02, min_count: int = 5, mode: str = "compare") -> Demo:
    """Slide a slab through the sampled workspace; toggle limits; see the arm reach the slice.

    ``p_limited``/``q_limited``: in-limit tool positions (m) of arm6's ``end_effector`` and
    their configurations (rad), ``p_unlimited``: tool positions without limits (e.g. from
    :func:`armbook.workspace6.sample_workspace`); ``min_count``: see :func:`compare_map`;
    ``centre``/``radius``: the shoulder and the quick-distance bound (m), drawn as the dashed
    circle where the sphere meets the slice. Nothing is resampled on a move: the slab is cut
    from the stored clouds, histogrammed, and drawn into the same figure and the same render.
    """
    explorer = SliceExplorer(p_limited, q_limited, p_unlimited, centre, radius, half_width, min_count)
    arm = ArmState.load("arm6")
    model, data = arm.model, arm.data
    cameras = {("x", "z"): model.camera("side").id, ("x", "y"): model.camera("iso").id}
    view = MujocoView(model, data, camera="side", overlays=[_slab_overlay(explorer.state)])

    controls = {
        "slice": value_slider(tr("slice at [m]"), 0.0, -0.70, 1.00, 0.01, ".2f", width="420px", label_width="90px"),
        "plane": widgets.ToggleButtons(options=[(tr("XZ slice (moves in y)"), "xz"), (tr("XY slice (moves in z)"), "xy")],
                                       value="xz", description=tr("plane"), style={"description_width": "90px"}),
        "arm": widgets.ToggleButtons(options=[(tr(SliceExplorer.MODE_LABELS[m]), m) for m in SliceExplorer.MODES],
                                     value=mode, description=tr("arm"), style={"description_width": "90px"}),
    }
    readout = widgets.HTML()

    def redraw(change=None) -> None:
        plane = ("x", "z") if controls["plane"].value == "xz" else ("x", "y")
        readout.value = explorer.draw(plane, float(controls["slice"].value), controls["arm"].value)
        view.camera.fixedcamid = cameras[plane]
        if explorer.pose is not None:
            arm.update(explorer.pose)
        view.update()

    for c in controls.values():
        c.observe(redraw, names="value")
    redraw()
    box = widgets.VBox([widgets.HBox([explorer.view.image, view.image]), *controls.values(), readout])
    demo = Demo(box, images=[explorer.view.image, view.image], controls=controls, caption=readout)
    demo.explorer = explorer
    return demo
