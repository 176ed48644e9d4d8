"""Demos for the singularity chapter: pinv vs DLS near a stretched arm, and the 6-axis singularities.

:func:`sweep_explorer` drives the 3-link planar arm through q = (ε, -ε, ε/2) with a log-scale
ε slider and a λ slider. The log-log plot of ‖Δq‖ against σ_min (pinv and DLS, measured and
analytic) is updated in place; the MuJoCo view shows the arm, the requested tool step and
the pose one full pinv / DLS step would command.

:func:`arm6_singularity_explorer` moves one joint of the 6-axis arm through a singular pose
and plots the six singular values of its 6x6 Jacobian, drawing the lost direction at the TCP.
"""

from __future__ import annotations

import math

import ipywidgets as widgets
import mujoco
import numpy as np
from matplotlib.ticker import NullLocator

from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.interactive import Demo
from armbook.joints import scalar_joints
from armbook.language import N_, tr
from armbook.models import body_id, joint_id, load, site_id
from armbook.planar import planar_chain_points
from armbook.plots import FigureView
from armbook.singularity import (
    dls_gain,
    dls_gain_max,
    dls_step,
    lost_direction,
    pinv_gain,
    pinv_step,
    singular_values,
)
from armbook.sliders import value_slider
from armbook.studies.ch07_singularities import (
    SWEEP_DX,
    SWEEP_LAMBDA,
    arm6_singular_poses,
    near_straight_q,
    planar_jacobian,
)
from armbook.view import FreeCamera, MujocoView, add_arrow, add_line, add_sphere

PINV_COLOUR, DLS_COLOUR = "#d62728", "#1f77b4"  # matplotlib's tab:red and tab:blue, also valid CSS
PINV_RGBA, DLS_RGBA = (0.9, 0.15, 0.1, 0.55), (0.1, 0.35, 0.95, 0.75)


# --- the planar sweep -----------------------------------------------------------------------------


class SweepCurves:
    """‖Δq‖ against σ_min for the 3-link arm at q = (ε, -ε, ε/2): data and log-log plot.

    The Jacobians of the fine ε grid are computed once; a λ change recomputes only the DLS
    steps (measured) and the DLS gain (analytic) and moves them with ``set_data``.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, eps_grid, dx=SWEEP_DX, lam: float = SWEEP_LAMBDA,
                 figsize=(4.4, 3.4), pinv=pinv_step, dls=dls_step) -> None:
        """``pinv(J, dx)`` and ``dls(J, dx, lam)`` make the measured steps: the library's by default, a
        reader's own functions in the write-it-yourself cell."""
        self.model, self.data = model, data
        self.pinv_fn, self.dls_fn = pinv, dls
        self.joints = scalar_joints(model)
        self.eps_grid = np.asarray(eps_grid, float)
        self.dx3 = np.asarray(dx, float)
        self.dx = self.dx3[[0, 2]]
        self.J = [planar_jacobian(model, data, near_straight_q(e), joints=self.joints)[0] for e in self.eps_grid]
        lost = [lost_direction(J) for J in self.J]
        self.sigma = np.array([s for s, _, _ in lost])
        self.dx_lost = np.array([abs(u @ self.dx) for _, u, _ in lost])  # |u_min · Δx| (m)
        self.pinv = np.array([np.linalg.norm(self.pinv_fn(J, self.dx)) for J in self.J])
        self.view = FigureView(figsize=figsize)
        ax = self.view.ax
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("σ_min [m/rad]")
        ax.set_ylabel("‖Δq‖ [rad]")
        ax.set_xlim(self.sigma.min() * 0.8, self.sigma.max() * 1.25)
        ax.set_ylim(1e-5, 3e3)
        ax.grid(True, which="major", lw=0.3)
        ax.xaxis.set_minor_locator(NullLocator())  # minor log ticks cost a third of each redraw
        ax.yaxis.set_minor_locator(NullLocator())
        ax.plot(self.sigma, self.pinv, "-", color=PINV_COLOUR, lw=2.5, alpha=0.6, label=tr("pinv, measured"))
        ax.plot(self.sigma, pinv_gain(self.sigma, self.dx_lost), "--", color="darkred", lw=1, label="|Δx|/σ")
        (self.dls_line,) = ax.plot([], [], "-", color=DLS_COLOUR, lw=2.5, alpha=0.6, label=tr("DLS, measured"))
        (self.dls_analytic,) = ax.plot([], [], "--", color="navy", lw=1, label="σ|Δx|/(σ²+λ²)")
        self.lam_line = ax.axvline(lam, color="0.4", ls=":", lw=1)
        (self.peak,) = ax.plot([], [], "*", color="navy", ms=11, label=tr("DLS max |Δx|/(2λ)"))
        (self.now_pinv,) = ax.plot([], [], "o", color=PINV_COLOUR, mec="k", ms=7)
        (self.now_dls,) = ax.plot([], [], "o", color=DLS_COLOUR, mec="k", ms=7)
        self.title = ax.set_title(tr("3-link arm, Δx = {dx_cm:g} cm along Z, λ = {lam:.3f} m/rad",
                                     dx_cm=100 * np.linalg.norm(self.dx), lam=lam),
                                  fontsize=9)  # a title before the layout is frozen, so that it gets room
        ax.legend(loc="upper right", fontsize=6.5, ncol=1)
        self.lam = None
        self.set_lambda(lam, refresh=False)
        self.view.freeze_layout()
        self.view.set_moving(self.now_pinv, self.now_dls, self.title)  # the DLS curves move with λ only

    def dls_norms(self, lam: float) -> np.ndarray:
        """Measured ‖Δq_DLS‖ (rad) over the ε grid for damping λ."""
        return np.array([np.linalg.norm(self.dls_fn(J, self.dx, lam)) for J in self.J])

    def set_lambda(self, lam: float, refresh: bool = True) -> None:
        self.lam = float(lam)
        self.dls = self.dls_norms(self.lam)
        self.dls_line.set_data(self.sigma, self.dls)
        self.dls_analytic.set_data(self.sigma, dls_gain(self.sigma, self.lam, self.dx_lost))
        self.lam_line.set_xdata([self.lam, self.lam])
        sigma_star, peak = dls_gain_max(self.lam, float(np.linalg.norm(self.dx)))
        self.peak.set_data([sigma_star], [peak])
        if refresh:
            self.view.refresh(static=self.lam)

    def mark(self, sigma: float, dq_pinv: float, dq_dls: float, eps: float) -> None:
        """Move the two markers to the current configuration and redraw."""
        self.now_pinv.set_data([sigma], [dq_pinv])
        self.now_dls.set_data([sigma], [dq_dls])
        self.title.set_text(f"ε = {eps:.3g} rad, λ = {self.lam:.3f} m/rad")
        self.view.refresh(static=self.lam)


def sweep_explorer(eps: float = 0.01, lam: float = SWEEP_LAMBDA, n_grid: int = 200) -> Demo:
    """The 3-link arm near its stretched pose: an ε slider (log scale) and a λ slider.

    Left: the MuJoCo arm at q = (ε, -ε, ε/2), the requested 1 cm tool step (black arrow, drawn
    10x longer), and the arm after one full pinv step (red) and DLS step (blue). Right: ‖Δq‖
    against σ_min over ε in [1e-4, 1], with the current pose marked.
    """
    model, data = load("planar_3link")
    tip = site_id(model, "tip")
    lengths = [float(model.body("link1").pos[2]), float(model.body("link2").pos[2]), float(model.site_pos[tip][2])]
    curves = SweepCurves(model, data, np.geomspace(1e-4, 1.0, n_grid), lam=lam)
    joints = curves.joints
    ghosts: dict[str, np.ndarray] = {}

    def overlay(scene: mujoco.MjvScene) -> None:
        p_tip = data.site_xpos[tip]
        add_arrow(scene, p_tip, p_tip + 10 * curves.dx3, width=0.012, rgba=(0.05, 0.05, 0.05, 1))
        for name, rgba in (("pinv", PINV_RGBA), ("dls", DLS_RGBA)):
            pts = planar_chain_points(ghosts[name], lengths) if name in ghosts else np.empty((0, 2))
            for a, b in zip(pts[:-1], pts[1:]):
                add_line(scene, (a[0], -0.08, a[1]), (b[0], -0.08, b[1]), 0.012, rgba)

    view = MujocoView(model, data, camera="side", overlays=[overlay])
    eps_slider = value_slider("ε [rad]", eps, 1e-4, 1.0, 0.02, ".3g", log=True)
    lam_slider = value_slider("λ [m/rad]", lam, 0.002, 0.1, 0.001, ".3f")
    readout = widgets.HTML()

    def update(change=None) -> None:
        e, lam_now = eps_slider.value, lam_slider.value
        if curves.lam != lam_now:
            curves.set_lambda(lam_now, refresh=False)
        q = near_straight_q(e)
        J, _ = planar_jacobian(model, data, q, joints=joints)
        sigma = float(singular_values(J)[-1])
        dq_p, dq_d = pinv_step(J, curves.dx), dls_step(J, curves.dx, lam_now)
        ghosts["pinv"], ghosts["dls"] = q + dq_p, q + dq_d
        n_p, n_d = float(np.linalg.norm(dq_p)), float(np.linalg.norm(dq_d))
        reached = float(curves.dx @ (J @ dq_d)) / float(curves.dx @ curves.dx)
        view.update()
        curves.mark(sigma, n_p, n_d, e)
        readout.value = tr(
            "σ_min = {sigma:.3g} m/rad &nbsp; ‖Δq‖ pinv = <b style='color:{pinv_colour}'>{n_p:.3g} rad</b> "
            "({p_deg:.0f}°) &nbsp; ‖Δq‖ DLS = <b style='color:{dls_colour}'>{n_d:.3g} rad</b> "
            "({d_deg:.2g}°); DLS moves the tip {percent:.3g} % of the 1 cm asked for",
            sigma=sigma, pinv_colour=PINV_COLOUR, n_p=n_p, p_deg=math.degrees(n_p), dls_colour=DLS_COLOUR, n_d=n_d,
            d_deg=math.degrees(n_d), percent=100 * reached)

    eps_slider.observe(update, names="value")
    lam_slider.observe(update, names="value")
    update()
    box = widgets.VBox([widgets.HBox([view.image, curves.view.image]), eps_slider, lam_slider, readout])
    demo = Demo(box, images=[view.image, curves.view.image],
                controls={"eps": eps_slider, "lam": lam_slider}, caption=readout)
    demo.view, demo.curves = view, curves  # for tests and benchmarks
    return demo


# --- the 6-axis singularities -------------------------------------------------------------------------

#: The slider moves one joint up to this many degrees either side of the singular pose.
ARM6_SLIDER_RANGE_DEG = 20.0
#: Length (m) of the drawn lost-direction arrows for a unit twist.
ARROW_SCALE = 0.3


#: Singular values below this are rounding noise (the exact singular poses give ~1e-17).
SIGMA_NOISE = 1e-12
#: Plotted σ are floored here, below the axis (1e-4), so that noise-level values draw identically.
SIGMA_FLOOR = 1e-5


def _sigma_text(name: str, value: float, fmt: str) -> str:
    """"name = value" for a readout; rounding noise at an exact singularity reads "name < 1e-12", not digits."""
    return f"{name} < {SIGMA_NOISE:g}" if value < SIGMA_NOISE else f"{name} = {value:{fmt}}"


def _signed(x: float) -> str:
    """x to two decimals with a sign, and never "-0.00" for a noise-level negative value."""
    return f"{round(float(x), 2) + 0.0:+.2f}"


class SigmaPlot:
    """σ_1..σ_6 of arm6's 6x6 Jacobian against a joint offset (deg), with a marker."""

    def __init__(self, offsets_deg: np.ndarray, sigma: np.ndarray, xlabel: str, figsize=(4.0, 3.0)) -> None:
        self.view = FigureView(figsize=figsize)
        ax = self.view.ax
        colours = ["C0", "C1", "C2", "C4", "C5", "C6", "C7", "C8"]
        n = sigma.shape[1]
        for i in range(n):
            last = i == n - 1
            ax.plot(offsets_deg, np.maximum(sigma[:, i], SIGMA_FLOOR), "-", lw=2.2 if last else 1.1,
                    color="tab:red" if last else colours[i % len(colours)], label=f"σ{i + 1}")
        ax.set_yscale("log")
        ax.yaxis.set_minor_locator(NullLocator())
        ax.set_xlabel(xlabel, fontsize=8)
        ax.set_ylabel(tr("σ_i [m/rad or rad/rad]"))
        ax.set_xlim(offsets_deg[0], offsets_deg[-1])
        ax.set_ylim(1e-4, 4.0)
        ax.grid(True, lw=0.3)
        self.cursor = ax.axvline(0.0, color="0.3", ls=":", lw=1)
        (self.dots,) = ax.plot([], [], "o", color="k", ms=4)
        self.title = ax.set_title("σ_min = 0", fontsize=9)  # placeholder, so that the frozen layout leaves room
        ax.legend(loc="lower left", fontsize=6.5, ncol=3)
        self.view.freeze_layout()
        self.view.set_moving(self.cursor, self.dots, self.title)

    def mark(self, offset_deg: float, sigma: np.ndarray, title: str) -> None:
        self.cursor.set_xdata([offset_deg, offset_deg])
        self.dots.set_data(np.full(len(sigma), offset_deg), np.maximum(sigma, SIGMA_FLOOR))
        self.title.set_text(title)
        self.view.refresh()


#: The plot's title for each kind of singularity ({sigma}: "σ_min = ..." or "σ_min < 1e-12").
KIND_TITLES = {"boundary": N_("boundary singularity: {sigma}"), "wrist": N_("wrist singularity: {sigma}"),
               "shoulder": N_("shoulder singularity: {sigma}")}

#: A free camera from the front-left, a little below the shoulder: the whole arm and its tool.
ARM6_CAMERA = FreeCamera(lookat=(-0.2, 0.0, 0.48), distance=1.5, azimuth=75.0, elevation=-8.0)


def arm6_singularity_explorer(kind: str, n_curve: int = 161, camera: str | FreeCamera = ARM6_CAMERA) -> Demo:
    """Move one joint of arm6 through its ``kind`` singularity ("boundary", "wrist", "shoulder").

    The slider sets that joint's offset (deg) from the singular pose. The plot shows the six
    singular values of [J_pos; J_rot] at the end_effector; the view draws the lost
    direction u_min at the TCP (red: its linear part, m; blue: its angular part, the axis of
    the rotation it asks for), scaled to ARROW_SCALE = 0.3 m for a unit twist, plus the lines that align.
    """
    model, data = load("arm6")
    poses = arm6_singular_poses(model)
    if kind not in poses:
        raise InputValueError(f"kind must be one of {', '.join(poses)}, got {kind!r}")
    pose = poses[kind]
    arm = ArmState(model, data=data)
    name = arm.names[pose.joint]
    offsets = np.linspace(-ARM6_SLIDER_RANGE_DEG, ARM6_SLIDER_RANGE_DEG, n_curve)

    def q_at(offset_deg: float) -> np.ndarray:
        q = pose.q.copy()
        q[pose.joint] += math.radians(offset_deg)
        return q

    sigma_curve = []
    for off in offsets:
        arm.update(q_at(off))
        sigma_curve.append(singular_values(np.vstack(arm.site_jacobian())))
    label = tr("{joint} offset from the singular pose [deg]", joint=name.upper())
    plot = SigmaPlot(offsets, np.array(sigma_curve), label)
    tcp = site_id(model, "end_effector")
    j1, j4, j6 = (joint_id(model, n) for n in ("j1", "j4", "j6"))
    shoulder, wrist = body_id(model, "link2"), body_id(model, "link4")
    elbow = body_id(model, "link3")
    state: dict[str, np.ndarray] = {}

    def overlay(scene: mujoco.MjvScene) -> None:
        p, u = data.site_xpos[tcp], state.get("u")
        if u is not None:
            add_arrow(scene, p, p + ARROW_SCALE * u[:3], width=0.012, rgba=(0.9, 0.1, 0.1, 1))
            add_arrow(scene, p, p + ARROW_SCALE * u[3:], width=0.008, rgba=(0.1, 0.3, 0.95, 1))
        if kind == "boundary":
            add_line(scene, data.xpos[shoulder], data.xpos[elbow], 0.006, (1, 0.85, 0.1, 1))
            add_line(scene, data.xpos[elbow], data.xpos[wrist], 0.006, (1, 0.85, 0.1, 1))
        elif kind == "wrist":
            for j, half, r in ((j4, 0.2, 0.007), (j6, 0.3, 0.004)):
                a, ax = data.xanchor[j], data.xaxis[j]
                add_line(scene, a - half * ax, a + half * ax, r, (1, 0.85, 0.1, 1) if j == j4 else (0.1, 0.8, 0.2, 1))
        else:
            a, ax = data.xanchor[j1], data.xaxis[j1]
            add_line(scene, a - 0.1 * ax, a + 0.9 * ax, 0.005, (1, 0.85, 0.1, 1))
            add_sphere(scene, data.xpos[wrist], 0.02, (1, 0.85, 0.1, 1))

    view = MujocoView(model, data, camera=camera, overlays=[overlay])
    slider = widgets.FloatSlider(value=ARM6_SLIDER_RANGE_DEG / 2, min=-ARM6_SLIDER_RANGE_DEG, max=ARM6_SLIDER_RANGE_DEG,
                                 step=0.5, readout_format=".1f", description=tr("Δ{joint} [deg]", joint=name), continuous_update=True,
                                 style={"description_width": "80px"}, layout=widgets.Layout(width="400px"))
    readout = widgets.HTML()

    def update(change=None) -> None:
        arm.update(q_at(slider.value))
        J = np.vstack(arm.site_jacobian())
        sigma = singular_values(J)
        s_min, u, v = lost_direction(J)
        if u[:3] @ (data.site_xpos[tcp] - data.xpos[shoulder]) < -1e-9:  # show the linear part pointing outwards
            u, v = -u, -v
        state["u"] = u
        view.update()
        plot.mark(slider.value, sigma, tr(KIND_TITLES[kind], sigma=_sigma_text("σ_min", s_min, ".2g")))
        joints_text = ", ".join(f"{n} {_signed(x)}" for n, x in zip(arm.names, v))
        readout.value = tr(
            "{why}.<br>{sigma_min}, {ratio}{singular}; "
            "lost direction u_min: v = ({v}) <span style='color:#d00'>(red)</span>, "
            "ω = ({w}) <span style='color:#25f'>(blue)</span>;<br>"
            "joint motion that (nearly) does nothing v_min: {joints}",
            why=tr(pose.why), sigma_min=_sigma_text("σ_min", s_min, ".3g"),
            ratio=_sigma_text("σ_min/σ_max", s_min / sigma[0], ".2g"),
            singular=tr(" (singular)") if s_min < SIGMA_NOISE else "",
            v=", ".join(_signed(x) for x in u[:3]), w=", ".join(_signed(x) for x in u[3:]), joints=joints_text)

    slider.observe(update, names="value")
    update()
    box = widgets.VBox([widgets.HBox([view.image, plot.view.image]), slider, readout])
    demo = Demo(box, images=[view.image, plot.view.image], controls={"offset": slider}, caption=readout)
    demo.view, demo.plot = view, plot
    return demo
