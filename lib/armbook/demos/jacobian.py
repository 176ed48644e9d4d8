"""Demos for the Jacobian chapter: the columns of J as arrows, and the manipulability ellipse.

:func:`planar_jacobian_demo` drives the 3-link planar arm (``models/planar_3link.xml``) with
joint sliders. At the tip, each column of J_pos is drawn as an arrow in its joint's link
colour (column k = the tip velocity when joint k alone turns at 1 rad/s); next to the render
a plot shows the arm in the XZ plane with the velocity ellipse {J q̇ : ‖q̇‖ = 1} built from
the two meaningful (x, z) rows, and the readout prints the singular values live.

:func:`arm6_jacobian_demo` does the same for the 6-axis arm: at the TCP it draws the
position ellipsoid of J_pos (3x6) as a translucent shape with its principal semi-axes
σ_i u_i as arrows, and prints the singular values of J_pos and of the 6x6 [J_pos; J_rot].

The planar demo can draw a finite-difference Jacobian instead of MuJoCo's: pass ``numeric``, a
function (f, q) -> J such as the reader's own, and it is run on the tip position f(q) at every
move. Both compute the Jacobian once per slider move, inside the view's overlay (which runs after
the view has recomputed the kinematics), and reuse it for the plot and the readout. Every
move updates the same Image widgets and the same figure in place.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence

import ipywidgets as widgets
import mujoco
import numpy as np

from armbook._checks import callable_
from armbook.arm import ArmState
from armbook.fk import KinematicChain
from armbook.interactive import Demo
from armbook.jacobian import ellipse_outline, force_ellipsoid, manipulability, task_rows
from armbook.language import N_, tr, translated
from armbook.models import body_id, site_id
from armbook.plots import DPI, FigureView, StaticFigure
from armbook.sliders import JointSliders
from armbook.studies.ch06_jacobian import MACHINE_EPS
from armbook.view import MujocoView, add_arrow

#: Column arrows in the colour of the link each joint turns (the materials seg1..seg3 of
#: planar_3link.xml): j1 orange, j2 blue, j3 green.
PLANAR_JOINT_RGBA = {"j1": (0.95, 0.55, 0.10, 1.0), "j2": (0.20, 0.45, 0.90, 1.0), "j3": (0.20, 0.75, 0.30, 1.0)}

#: Drawing scale of velocities, for both arms: metres on screen per (m/s per rad/s). A column
#: of the planar arm is at most 0.9 m/rad long (the whole arm swinging about j1), so arrows
#: stay under 0.36 m.
VELOCITY_SCALE = 0.4

#: Semi-axis arrows of the position ellipsoid, largest σ first: red, green, blue.
AXIS_RGBA = ((0.90, 0.15, 0.15, 1.0), (0.10, 0.70, 0.20, 1.0), (0.15, 0.35, 0.95, 1.0))
ELLIPSOID_RGBA = (0.95, 0.75, 0.20, 0.22)

#: Curve labels, figure titles and scrubber titles that chapter 6's notebook passes to these demos
#: and figures. Its code cells are the same in both editions, so they are marked here, and shown in
#: the reader's language by :func:`armbook.language.translated`; any other text is shown as given.
NOTEBOOK_TEXT = (
    N_("forward (position)"),
    N_("central (position)"),
    N_("rotation, forward (log map)"),
    N_("planar arm with the elbow bent, q = (20°, -90°, 60°)"),
    N_("Sweep j2 with j3 = 0: the ellipse collapses at j2 = 0"),
    N_("Sweep j3 at the chapter's j1, j2"),
    N_("Sweep the elbow j3: the position ellipsoid flattens"),
    N_("Sweep the wrist pitch j5: the 6x6 loses rank at j5 = 0"),
)


def _hex(rgba) -> str:
    return "#" + "".join(f"{int(round(255 * c)):02x}" for c in rgba[:3])


def add_ellipsoid(scene: mujoco.MjvScene, p_world, semi_axes, R_world_axes, rgba=ELLIPSOID_RGBA) -> None:
    """Add an ellipsoid with the given semi-axes (m) along the columns of ``R_world_axes`` at ``p_world``.

    ``R_world_axes`` must be a rotation (det +1); a flat ellipsoid (a semi-axis near 0) is
    drawn with a small minimum thickness so that it stays visible.
    """
    if scene.ngeom >= scene.maxgeom:
        return
    geom = scene.geoms[scene.ngeom]
    scene.ngeom += 1
    size = np.maximum(np.asarray(semi_axes, float), 1e-3)
    mujoco.mjv_initGeom(geom, mujoco.mjtGeom.mjGEOM_ELLIPSOID, size, np.asarray(p_world, float),
                        np.asarray(R_world_axes, float).ravel(), np.asarray(rgba, np.float32))


class JacobianDemo(Demo):
    """A :class:`Demo` that keeps what it drives: the arm state, view, sliders and plot, and its Jacobian."""

    def __init__(self, widget, images, controls, caption, *, arm: ArmState, view, panel, plot=None,
                 jacobian: Callable[[np.ndarray], np.ndarray] | None = None) -> None:
        super().__init__(widget, images=images, controls=controls, caption=caption)
        self.arm, self.view, self.panel, self.plot = arm, view, panel, plot
        self.model, self.data = arm.model, arm.data
        self.jacobian = jacobian

    def offline(self, name: str, values, title: str | None = None, hold=None) -> "JacobianDemo":
        """:meth:`Demo.offline`, with the chapter's scrubber titles in the reader's language."""
        return super().offline(name, values, title=translated(title), hold=hold)

    @property
    def J_pos(self) -> np.ndarray:
        """J_pos of the tool at the sliders' configuration (m/rad), as the demo draws it."""
        return self.arm.site_jacobian()[0] if self.jacobian is None else self.jacobian(self.arm.q)

    @property
    def J_rot(self) -> np.ndarray:
        """J_rot of the tool at the sliders' configuration (rad/rad)."""
        return self.arm.site_jacobian()[1]


# --- the planar arm ------------------------------------------------------------------------------


class PlanarEllipsePlot:
    """The arm in the XZ plane, its column arrows and the velocity ellipse at the tip, in one figure."""

    def __init__(self, scale: float = VELOCITY_SCALE, limit: float = 1.3) -> None:
        self.scale = scale
        self.view = FigureView(figsize=(3.6, 3.6))  # wide enough for the title at 13 px
        ax = self.view.ax
        ax.set_aspect("equal")
        ax.set_xlim(-limit, limit)
        ax.set_ylim(-limit, limit)
        ax.set_xlabel("x [m]", fontsize=8)
        ax.set_ylabel("z [m]", fontsize=8)
        ax.tick_params(labelsize=7)
        ticks = [-1.0, -0.5, 0.0, 0.5, 1.0]  # fixed ticks: nothing to recompute on a move
        ax.set_xticks(ticks)
        ax.set_yticks(ticks)
        ax.grid(True, lw=0.3)
        ax.plot([0], [0], "ks", ms=5)
        (self.arm,) = ax.plot([], [], "-o", color="0.35", lw=2.5, ms=3.5)
        (self.ellipse,) = ax.fill([0, 0], [0, 0], facecolor="tab:purple", alpha=0.15, edgecolor="tab:purple", lw=1.2)
        (self.major,) = ax.plot([], [], ":", color="tab:purple", lw=0.8)
        (self.minor,) = ax.plot([], [], ":", color="tab:purple", lw=0.8)
        colours = [_hex(c) for c in PLANAR_JOINT_RGBA.values()]
        self.columns = ax.quiver(np.zeros(3), np.zeros(3), np.zeros(3), np.zeros(3), color=colours, zorder=4,
                                 angles="xy", scale_units="xy", scale=1.0, width=0.014, headwidth=3.5,
                                 headlength=4, headaxislength=3.5)
        self.title = ax.set_title("", fontsize=8)

    def draw(self, points_xz: np.ndarray, J_xz: np.ndarray) -> None:
        """Redraw for the chain points (n, 2) and the (2, 3) Jacobian rows (x, z)."""
        tip = points_xz[-1]
        self.arm.set_data(points_xz[:, 0], points_xz[:, 1])
        outline = tip + self.scale * ellipse_outline(J_xz)
        self.ellipse.set_xy(outline)
        m = manipulability(J_xz)
        for line, axis in zip((self.major, self.minor), m.axes.T):
            ends = np.array([tip - self.scale * axis, tip + self.scale * axis])
            line.set_data(ends[:, 0], ends[:, 1])
        self.columns.set_offsets(np.repeat(tip[None, :], J_xz.shape[1], axis=0))
        self.columns.set_UVC(self.scale * J_xz[0], self.scale * J_xz[1])
        self.title.set_text(tr("ellipse {{J q̇ : |q̇| = 1}} (x{scale:g}), w = {w:.3f}", scale=self.scale, w=m.w))
        self.view.refresh()  # the first refresh solves the layout once (FigureView.freeze_layout)


def planar_readout_html(q, J_pos: np.ndarray) -> str:
    """Joint angles, the x/z rows of J and their singular values, and the 3x3 ones for contrast."""
    J_xz = task_rows(J_pos, "xz")
    m2, m3 = manipulability(J_xz), manipulability(J_pos)
    cols = "".join(f'<span style="color:{_hex(c)}">&#9632; {name}</span> ' for name, c in PLANAR_JOINT_RGBA.items())
    rows = "".join("<tr><td>" + label + "</td>" + "".join(f'<td style="padding:0 6px;text-align:right">{v:+.3f}</td>'
                                                       for v in r) + "</tr>" for label, r in zip(("x", "z"), J_xz))
    cond = "inf" if not math.isfinite(m2.condition) else f"{m2.condition:.1f}"
    return (
        '<div style="font-family:monospace;font-size:90%;line-height:1.4">'
        f"<div>q = ({', '.join(f'{math.degrees(v):.1f}' for v in q)})&deg;</div>"
        "<div>" + tr("columns at the tip (arrows x{scale:g}): {columns}", scale=VELOCITY_SCALE, columns=cols) + "</div>"
        f'<table style="margin:2px 0"><tr><td></td><td>j1</td><td>j2</td><td>j3</td></tr>{rows}</table>'
        "<div>" + tr("x/z rows: &sigma; = ({s1:.4f}, {s2:.4f}) m/rad, w = &sigma;<sub>1</sub>&sigma;<sub>2</sub> = "
                     "{w:.4f}, &sigma;<sub>1</sub>/&sigma;<sub>2</sub> = {condition}",
                     s1=m2.sigma[0], s2=m2.sigma[1], w=m2.w, condition=cond) + "</div>"
        "<div style='color:#777'>" + tr("all 3 rows: &sigma; = ({s1:.4f}, {s2:.4f}, {s3:.4f}): the last is the zero "
                                        "y-row, not a singularity", s1=m3.sigma[0], s2=m3.sigma[1], s3=m3.sigma[2])
        + "</div></div>"
    )


def planar_jacobian_demo(q=None, width: int = 480, height: int = 360,
                         numeric: Callable[[Callable, np.ndarray], np.ndarray] | None = None) -> JacobianDemo:
    """The 3-link planar arm with its Jacobian columns drawn at the tip and its velocity ellipse.

    ``q`` (rad): the start, default the model's "bent" keyframe. ``numeric``: draw the Jacobian
    ``numeric(f, q)`` of the tip position f (m, chained transforms) instead of ``mj_jacSite``'s.
    """
    arm = ArmState.load("planar_3link", "tip", keyframe="bent")
    if q is not None:
        arm.update(q)
    model, data = arm.model, arm.data
    jacobian = None
    if numeric is not None:
        callable_("numeric", numeric)
        chain = KinematicChain.from_model(model, "tip")

        def tip_position(q_now: np.ndarray) -> np.ndarray:
            return chain.fk_batch(np.asarray(q_now, float)[None], check_limits=False)[0]

        def jacobian(q_now: np.ndarray) -> np.ndarray:
            return np.asarray(numeric(tip_position, q_now), float)

    def current_J_pos() -> np.ndarray:
        return arm.site_jacobian()[0] if jacobian is None else jacobian(arm.q)

    tip = site_id(model, "tip")
    bodies = [body_id(model, b) for b in ("base", "link1", "link2")]
    plot = PlanarEllipsePlot()
    readout = widgets.HTML()

    def columns_overlay(scene: mujoco.MjvScene) -> None:
        J_pos = current_J_pos()
        for k, rgba in enumerate(PLANAR_JOINT_RGBA.values()):
            # Nearly parallel columns would hide each other: each later arrow is thinner and a
            # little nearer the camera (-y), so all three stay visible.
            p_from = data.site_xpos[tip] + np.array([0.0, -0.05 - 0.03 * k, 0.0])
            add_arrow(scene, p_from, p_from + VELOCITY_SCALE * J_pos[:, k], width=0.024 - 0.006 * k, rgba=rgba)

    view = MujocoView(model, data, camera="side", width=width, height=height, overlays=[columns_overlay])

    def refresh(q_now) -> None:
        J_pos = current_J_pos()
        points = np.vstack([data.xpos[bodies], data.site_xpos[tip]])[:, [0, 2]]
        plot.draw(points, task_rows(J_pos, "xz"))
        readout.value = planar_readout_html(q_now, J_pos)

    panel = JointSliders(model, data, view=view, on_change=[refresh])
    box = widgets.HBox([widgets.VBox([widgets.HBox([view.image, plot.view.image]), panel.widget]), readout])
    demo = JacobianDemo(box, images=[view.image, plot.view.image], controls=panel.sliders, caption=readout,
                        arm=arm, view=view, panel=panel, plot=plot, jacobian=jacobian)
    panel.set(panel.q)  # first frame, plot and readout
    return demo


# --- the 6-axis arm ------------------------------------------------------------------------------


def ellipsoid_frame(U: np.ndarray) -> np.ndarray:
    """The left singular vectors as a proper rotation (flip the last column if det U = -1)."""
    R = np.array(U, float)
    if np.linalg.det(R) < 0:
        R[:, -1] *= -1
    return R


def arm6_readout_html(q, J_pos: np.ndarray, J_rot: np.ndarray) -> str:
    """Singular values of J_pos (position ellipsoid) and of the 6x6 [J_pos; J_rot]."""
    mp, m6 = manipulability(J_pos), manipulability(np.vstack([J_pos, J_rot]))
    axes = "".join(f'<span style="color:{_hex(c)}">&#9632; &sigma;<sub>{i + 1}</sub>u<sub>{i + 1}</sub></span> '
                   for i, c in enumerate(AXIS_RGBA))
    return (
        '<div style="font-family:monospace;font-size:90%;line-height:1.4">'
        f"<div>q = ({', '.join(f'{math.degrees(v):.1f}' for v in q)})&deg;</div>"
        "<div>" + tr("TCP arrows (x{scale:g}): {axes}", scale=VELOCITY_SCALE, axes=axes) + "</div>"
        f"<div>J_pos (3x6): &sigma; = ({', '.join(f'{s:.4f}' for s in mp.sigma)}) m/rad, "
        f"w = {mp.w:.5f}</div>"
        f"<div>[J_pos; J_rot] (6x6): &sigma; = ({', '.join(f'{s:.3f}' for s in m6.sigma)})</div>"
        "<div>" + (tr("smallest: J_pos {pos:.4f}, 6x6 {full:.4f} &larr; (near) singular", pos=mp.sigma[-1],
                      full=m6.sigma[-1]) if m6.sigma[-1] < 0.02 else
                   tr("smallest: J_pos {pos:.4f}, 6x6 {full:.4f}", pos=mp.sigma[-1], full=m6.sigma[-1])) + "</div>"
        "<div style='color:#777'>" + tr("(the 6x6 mixes m/rad and rad/rad rows: its &sigma; depend on the length "
                                        "unit)") + "</div>"
        "</div>"
    )


def arm6_jacobian_demo(keyframe: str = "ready", width: int = 480, height: int = 360) -> JacobianDemo:
    """The 6-axis arm with the position ellipsoid of J_pos and its semi-axes σ_i u_i at the TCP.

    It starts at the model's ``keyframe`` (default "ready": elbow bent, wrist pitched, away
    from every singularity).
    """
    arm = ArmState.load("arm6", keyframe=keyframe)
    model, data = arm.model, arm.data
    tcp = site_id(model, "end_effector")
    readout = widgets.HTML()

    def ellipsoid_overlay(scene: mujoco.MjvScene) -> None:
        m = manipulability(arm.site_jacobian()[0])
        p = data.site_xpos[tcp]
        add_ellipsoid(scene, p, VELOCITY_SCALE * m.sigma, ellipsoid_frame(m.U))
        for axis, rgba in zip(m.axes.T, AXIS_RGBA):
            add_arrow(scene, p, p + VELOCITY_SCALE * axis, width=0.01, rgba=rgba)

    view = MujocoView(model, data, camera="iso", width=width, height=height, overlays=[ellipsoid_overlay])

    def refresh(q_now) -> None:
        readout.value = arm6_readout_html(q_now, *arm.site_jacobian())

    panel = JointSliders(model, data, view=view, joint_names=list(arm.names), on_change=[refresh])
    box = widgets.HBox([view.image, widgets.VBox([panel.widget, readout])])
    demo = JacobianDemo(box, images=[view.image], controls=panel.sliders, caption=readout,
                        arm=arm, view=view, panel=panel)
    panel.set(panel.q)
    return demo


# --- static figures for the chapter ---------------------------------------------------------------


def fd_error_figure(eps: np.ndarray, errors: Mapping[str, np.ndarray], u: float = MACHINE_EPS) -> StaticFigure:
    """Log-log plot of finite-difference error against the step ε, with slope guides and the optimal steps.

    ``errors`` maps a label (containing "forward" or "central") to max errors per ε. Guides:
    slope 1 and 2 (truncation, through the largest-step error of the first forward/central
    curve) and slope -1 (round-off, u/ε); dotted verticals at √u and ∛u.
    """
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 4.0), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    styles = {"forward": ("tab:blue", "o"), "central": ("tab:orange", "s"), "rotation": ("tab:green", "^")}
    for label, err in errors.items():
        key = next((k for k in ("rotation", "central", "forward") if k in label), "forward")
        colour, marker = styles[key]
        ax.loglog(eps, np.maximum(err, 1e-17), marker=marker, ms=3.5, lw=1.2, color=colour, label=translated(label))
    e = np.asarray(eps, float)
    first = {k: next(v for lbl, v in errors.items() if k in lbl and "rotation" not in lbl) for k in ("forward", "central")}
    ax.loglog(e, first["forward"][0] * e / e[0], "--", color="tab:blue", lw=0.8, alpha=0.7, label=tr("slope 1 (truncation)"))
    ax.loglog(e, first["central"][0] * (e / e[0]) ** 2, "--", color="tab:orange", lw=0.8, alpha=0.7,
              label=tr("slope 2 (truncation)"))
    ax.loglog(e, u / e, ":", color="0.3", lw=1.0, label=tr("slope -1: u/ε (round-off)"))
    for step, colour, name in ((math.sqrt(u), "tab:blue", r"$\sqrt{u}$"), (u ** (1 / 3), "tab:orange", r"$u^{1/3}$")):
        ax.axvline(step, color=colour, ls=":", lw=1.2)
        ax.text(step, 2e-16, f" {name} = {step:.1e}", color=colour, fontsize=8, ha="right", va="bottom",
                bbox=dict(facecolor="white", edgecolor="none", alpha=0.8, pad=1))
    ax.set_ylim(1e-16, 1e3)
    ax.set_xlim(e.min() / 1.5, e.max() * 1.5)
    ax.invert_xaxis()
    ax.set_xlabel(tr("step ε [rad] (smaller to the right)"))
    ax.set_ylabel(tr("max |J_fd - J_mujoco| [m/rad or rad/rad]"))
    ax.grid(True, which="major", lw=0.3)
    ax.legend(fontsize=7, loc="upper right", ncol=2)
    return StaticFigure(fig, tr("finite-difference error against the step"))


def linearisation_figure(norms: np.ndarray, errors: Mapping[str, np.ndarray],
                         levels: Sequence[float] = (0.01, 0.1)) -> StaticFigure:
    """Log-log plot of the relative error of Δx ≈ J Δq against ‖Δq‖, with horizontal threshold lines."""
    from matplotlib.figure import Figure

    fig = Figure(figsize=(6.4, 3.6), dpi=DPI, layout="constrained")
    ax = fig.add_subplot()
    for (label, err), colour in zip(errors.items(), ("tab:blue", "tab:red", "tab:green")):
        ax.loglog(norms, err, "o-", ms=3, lw=1.2, color=colour, label=translated(label))
    first = next(iter(errors.values()))
    ax.loglog(norms, first[0] * np.asarray(norms) / norms[0], "--", color="0.4", lw=0.8, label=tr("slope 1"))
    for level in levels:
        ax.axhline(level, color="0.5", ls=":", lw=1)
        ax.text(norms[0], level * 1.15, f"{100 * level:g} %", fontsize=8, color="0.3")
    ax.set_xlabel("‖Δq‖ [rad]")
    ax.set_ylabel("‖Δx_true - J Δq‖ / ‖Δx_true‖")
    ax.grid(True, which="major", lw=0.3)
    ax.legend(fontsize=8, loc="lower right")
    return StaticFigure(fig, tr("relative error of the linear prediction"))


def velocity_force_figure(J_xz: np.ndarray, label: str = "") -> StaticFigure:
    """The velocity ellipse {J q̇ : ‖q̇‖ = 1} and the force ellipse {F : ‖Jᵀ F‖ = 1} of a (2, n) Jacobian.

    Two panels, each centred on the tip and in its own unit (m/s per rad/s; N per N·m), with the
    semi-axes drawn: the same directions u_i, lengths σ_i on the left and 1/σ_i on the right.
    """
    from matplotlib.figure import Figure

    m, fe = manipulability(J_xz), force_ellipsoid(J_xz)
    t = np.linspace(0.0, 2 * np.pi, 181)
    circle = np.vstack([np.cos(t), np.sin(t)])
    fig = Figure(figsize=(6.4, 3.2), dpi=DPI, layout="constrained")
    panels = ((m.axes, tr("velocity ellipse: axes σ_i u_i"), tr("m/s per rad/s")),
              (fe.axes, tr("force ellipse: axes u_i / σ_i"), tr("N per N·m")))
    for i, (axes, title, unit) in enumerate(panels):
        ax = fig.add_subplot(1, 2, i + 1)
        outline = axes @ circle
        ax.fill(outline[0], outline[1], facecolor=("tab:purple", "tab:red")[i], alpha=0.18, edgecolor="0.3")
        for k, colour in enumerate(("tab:red", "tab:blue")):
            ax.plot([0, axes[0, k]], [0, axes[1, k]], color=colour, lw=1.6, label=tr("axis {k}: {length:.3g}", k=k + 1, length=np.linalg.norm(axes[:, k])))
        r = 1.1 * float(np.abs(outline).max())
        ax.set_xlim(-r, r)
        ax.set_ylim(-r, r)
        ax.set_aspect("equal")
        ax.set_xlabel(f"x [{unit}]", fontsize=8)
        ax.set_ylabel(f"z [{unit}]", fontsize=8)
        ax.tick_params(labelsize=7)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7, loc="upper left")
        ax.set_title(title, fontsize=9)
    if label:
        fig.suptitle(translated(label), fontsize=9)
    return StaticFigure(fig, tr("velocity and force ellipses"))
