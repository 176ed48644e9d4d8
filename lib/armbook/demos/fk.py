"""Demos for the forward-kinematics chapter: the 2-link arm by formula and by transforms, and
the DH frames riding on the 6-axis arm."""

from __future__ import annotations

import math
from collections.abc import Callable

import ipywidgets as widgets
import numpy as np

from armbook._checks import callable_
from armbook.dh import dh_frames_world, dh_table_from_model
from armbook.frames import make_transform, transform_point
from armbook.interactive import Demo
from armbook.joints import get_q
from armbook.language import tr
from armbook.models import load, site_id
from armbook.planar import fk_2link
from armbook.plots import FigureView, xz_plane_axes
from armbook.sliders import JointSliders, value_slider
from armbook.so3 import rot_y
from armbook.view import FreeCamera, MujocoView, add_arrow

LINK1_COLOUR, LINK2_COLOUR = "tab:blue", "tab:green"


def tip_by_transforms(q, L1: float, L2: float) -> np.ndarray:
    """Tip (x, z) in m of the planar 2-link arm as a product of homogeneous transforms:
    T_world_tip = Rot_y(q1) Trans(0, 0, L1) Rot_y(q2) Trans(0, 0, L2); q in rad."""
    up = lambda L: make_transform(np.eye(3), [0.0, 0.0, L])  # noqa: E731  (along the link's own +Z)
    turn = lambda a: make_transform(rot_y(a), np.zeros(3))  # noqa: E731
    T_world_tip = turn(q[0]) @ up(L1) @ turn(q[1]) @ up(L2)
    p_world = transform_point(T_world_tip, np.zeros(3))
    return p_world[[0, 2]]


def _xyz(p) -> str:
    """A position as "(x, y, z)" (or "(x, z)") with 4 decimals and no "-0.0000"."""
    return "(" + ", ".join(f"{round(float(v), 4) + 0.0:.4f}" for v in p) + ")"


class TwoLinkPlot:
    """The 2-link arm in the XZ plane: link contributions as arrows, the tip as a star."""

    def __init__(self, L1: float, L2: float) -> None:
        self.L1, self.L2 = L1, L2
        self.view = FigureView(figsize=(4.0, 4.0))
        ax = self.view.ax
        reach = 1.1 * (L1 + L2)
        xz_plane_axes(ax, reach)
        ax.axvline(0.0, color="0.6", lw=0.8, ls=":")  # +Z: where the angles are measured from
        ax.plot([0], [0], "ks", ms=6)
        (self.arm,) = ax.plot([], [], "-", color="0.8", lw=7, solid_capstyle="round", zorder=1)
        self.arrows = ax.quiver([0, 0], [0, 0], [0, 0], [0, 0], color=[LINK1_COLOUR, LINK2_COLOUR],
                                angles="xy", scale_units="xy", scale=1, width=0.012, zorder=2)
        (self.tip,) = ax.plot([], [], "*", color="tab:red", ms=14, mec="k", zorder=3)
        ax.legend(handles=[
            ax.plot([], [], color=LINK1_COLOUR, lw=3, label=tr("link 1: L1 (sin q1, cos q1)"))[0],
            ax.plot([], [], color=LINK2_COLOUR, lw=3, label=tr("link 2: L2 (sin(q1+q2), cos(q1+q2))"))[0],
        ], loc="lower left", fontsize=7)
        self.title = ax.set_title("", fontsize=9)

    def draw(self, q) -> tuple[np.ndarray, np.ndarray]:
        """Redraw at q (rad); return the tip by formula and by transforms, each (x, z) in m."""
        q1, q2 = q
        elbow = self.L1 * np.array([math.sin(q1), math.cos(q1)])
        link2 = self.L2 * np.array([math.sin(q1 + q2), math.cos(q1 + q2)])
        tip_formula = fk_2link(q, self.L1, self.L2)
        tip_transforms = tip_by_transforms(q, self.L1, self.L2)
        self.arm.set_data([0, elbow[0], tip_formula[0]], [0, elbow[1], tip_formula[1]])
        self.arrows.set_offsets([[0.0, 0.0], elbow])
        self.arrows.set_UVC([elbow[0], link2[0]], [elbow[1], link2[1]])
        self.tip.set_data([tip_formula[0]], [tip_formula[1]])
        self.title.set_text(tr("q = ({q1:.0f}°, {q2:.0f}°): tip ({x:.3f}, {z:.3f}) m", q1=math.degrees(q1),
                               q2=math.degrees(q2), x=tip_formula[0], z=tip_formula[1]))
        self.view.refresh()
        return tip_formula, tip_transforms


def two_link_fk(L1: float = 0.3, L2: float = 0.3, q_deg=(45.0, -30.0)) -> Demo:
    """Sliders q1, q2 (deg) for a planar 2-link arm; the drawing and a formula-vs-transforms
    readout update in place."""
    plot = TwoLinkPlot(L1, L2)
    controls = {name: value_slider(f"{name} [deg]", v, -180.0, 180.0, 1.0, ".0f", width="330px")
                for name, v in zip(("q1", "q2"), q_deg)}
    readout = widgets.HTML()

    def redraw(change=None) -> None:
        q = np.radians([controls["q1"].value, controls["q2"].value])
        by_formula, by_transforms = plot.draw(q)
        gap = np.abs(by_formula - by_transforms).max()
        readout.value = "<br>".join([tr("formula: (x, z) = {p} m", p=_xyz(by_formula)),
                                     tr("transforms: (x, z) = {p} m", p=_xyz(by_transforms)),
                                     tr("largest difference {gap:.1e} m", gap=gap)])

    for s in controls.values():
        s.observe(redraw, names="value")
    redraw()
    box = widgets.HBox([plot.view.image, widgets.VBox([*controls.values(), readout])])
    return Demo(box, images=[plot.view.image], controls=controls, caption=readout)


def arm6_dh_frames(axis_length: float = 0.15, camera=None, link_alpha: float = 0.25,
                   fk: Callable | None = None) -> Demo:
    """The 6-axis arm with its DH frames drawn on it (x red, z blue), driven by sliders j1..j6.

    ``camera``: a camera name or :class:`FreeCamera` (default: a close oblique view).

    The frames come from :func:`armbook.dh.dh_frames_world` with the table derived from the
    model; the readout compares the tool position from the DH product with MuJoCo's site, or,
    when ``fk`` (q in rad -> T_world_tool, 4x4) is given, the tool position from ``fk``: the
    reader's own FK, so that an edit of it shows in the readout.
    """
    if fk is not None:
        callable_("fk", fk)
    model, data = load("arm6")
    # This demo's own copy of the model: the links are made see-through (the material alpha)
    # because most DH frames sit inside them, on the joint axes.
    for name in ("link1", "link2", "link3", "link4", "link5", "link6", "base"):
        model.mat_rgba[model.material(name).id, 3] = link_alpha
    camera = camera or FreeCamera(lookat=(-0.15, 0.0, 0.42), distance=1.25, azimuth=30.0, elevation=-20.0)
    table = dh_table_from_model(model, "end_effector")
    joints = list(table.joints)
    ee = site_id(model, "end_effector")

    def draw_frames(scene) -> None:
        for T in dh_frames_world(table, get_q(data, joints)):
            origin, R = T[:3, 3], T[:3, :3]
            add_arrow(scene, origin, origin + axis_length * R[:, 0], width=0.01, rgba=(0.9, 0.15, 0.1, 1.0))
            add_arrow(scene, origin, origin + axis_length * R[:, 2], width=0.01, rgba=(0.1, 0.35, 0.95, 1.0))

    view = MujocoView(model, data, camera=camera, overlays=[draw_frames])
    readout = widgets.HTML()

    def report(q) -> None:
        q_now = get_q(data, joints)
        if fk is None:
            T_tool = dh_frames_world(table, q_now)[-1] @ table.T_dhn_site
        else:
            T_tool = np.asarray(fk(q_now), dtype=float)
        p_mine, p_mj = T_tool[:3, 3], data.site_xpos[ee]
        mine = (tr("tool by DH: {p} m", p=_xyz(p_mine)) if fk is None else
                tr("tool by your FK: {p} m", p=_xyz(p_mine)))
        readout.value = "<br>".join([mine, tr("tool by MuJoCo: {p} m", p=_xyz(p_mj)),
                                     tr("largest difference {gap:.1e} m", gap=np.abs(p_mine - p_mj).max())])

    panel = JointSliders(model, data, view=view, joint_names=[j.name for j in joints], on_change=[report])
    panel.set(panel.q)
    box = widgets.HBox([view.image, widgets.VBox([panel.widget, readout])])
    return Demo(box, images=[view.image], controls=panel.sliders, caption=readout)
