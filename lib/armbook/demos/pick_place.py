"""The capstone's panel: set up a pick and place, run it on physics, watch it in place.

Five sliders set the task (the block's start x, y and yaw, the place target's x, y). Each
change plans the task (:class:`armbook.motion_plan.PickPlacePlanner`) and, if the plan holds,
runs it on MuJoCo's physics (:class:`armbook.physics.Simulation`); a refusal or a failed
grasp is printed with its numbers. The time slider shows the recorded run at any instant
(one renderer: each move writes a recorded qpos into the view's data and renders it again),
the play button steps through it, and the plots of the planned path (joint angles, tool
speed, σ_min, distance to the joint limits) move a cursor to the same instant.
"""

from __future__ import annotations

import html
import math

import ipywidgets as widgets
import mujoco
import numpy as np

from armbook.arm import ArmState
from armbook.grasp import BlockTask
from armbook.interactive import Demo
from armbook.language import N_, tr
from armbook.motion_plan import PathProfile, PickPlacePlanner, Plan, path_profile, segment_label
from armbook.physics import RECORD_RATE, RunResult, Simulation
from armbook.plots import FigureView
from armbook.sliders import value_slider
from armbook.view import FreeCamera, MujocoView, add_polyline, add_sphere

#: A view from the front left, above the table, that frames the arm's reach on the table.
CAMERA = FreeCamera(lookat=(-0.15, 0.0, 0.15), distance=1.3, azimuth=65.0, elevation=-30.0)
TARGET_RGBA = (0.1, 0.75, 0.2, 0.45)
PATH_RGBA = (1.0, 0.55, 0.0, 0.9)
#: Width of the drawn tool path (screen pixels).
PATH_WIDTH_PX = 2.0
#: Largest distance (m) of the drawn tool path from the planned one (the polyline is thinned to it).
PATH_TOLERANCE = 0.0005
JOINT_COLOURS = ("tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown")



def thin_polyline(points: np.ndarray, tolerance: float) -> np.ndarray:
    """The points of a polyline kept by the Ramer-Douglas-Peucker rule: every dropped point lies
    within ``tolerance`` (m) of the thinned line."""
    keep = np.zeros(len(points), bool)
    keep[[0, -1]] = True
    stack = [(0, len(points) - 1)]
    while stack:
        a, b = stack.pop()
        if b <= a + 1:
            continue
        ab = points[b] - points[a]
        rel = points[a + 1:b] - points[a]
        length = np.linalg.norm(ab)
        dist = (np.linalg.norm(np.cross(rel, ab), axis=1) / length) if length > 0 else np.linalg.norm(rel, axis=1)
        k = int(np.argmax(dist))
        if dist[k] > tolerance:
            keep[a + 1 + k] = True
            stack += [(a, a + 1 + k), (a + 1 + k, b)]
    return points[keep]


class PathPlots:
    """Four small plots of the planned path against time, with a cursor at the shown instant."""

    def __init__(self) -> None:
        self.view = FigureView(figsize=(4.6, 3.9))
        figure = self.view.figure
        figure.delaxes(self.view.ax)
        axes = figure.subplots(4, 1, sharex=True)
        self.axes = axes
        self.joints = [axes[0].plot([], [], lw=1.1, color=c, label=f"j{k + 1}")[0] for k, c in enumerate(JOINT_COLOURS)]
        (self.speed,) = axes[1].plot([], [], lw=1.1, color="k")
        (self.sigma,) = axes[2].plot([], [], lw=1.1, color="tab:blue")
        (self.margin,) = axes[3].plot([], [], lw=1.1, color="tab:green")
        labels = ("q [deg]", N_("tool [m/s]"), "σ_min", N_("limit margin"))
        for ax, label in zip(axes, labels):
            ax.set_ylabel(tr(label), fontsize=8)
            ax.grid(True, lw=0.3)
            ax.tick_params(labelsize=8)
        axes[0].legend(fontsize=6, ncol=6, loc="upper center", bbox_to_anchor=(0.5, 1.45), frameon=False)
        axes[3].set_xlabel("t [s]", fontsize=8)
        self.cursors = [ax.axvline(0.0, color="0.3", lw=0.9, ls="--") for ax in axes]
        self.view.set_moving(*self.cursors)  # the curves change only with a new plan

    def show_path(self, profile: PathProfile | None) -> None:
        self.view.invalidate()
        if profile is None:
            for line in (*self.joints, self.speed, self.sigma, self.margin):
                line.set_data([], [])
            return
        for k, line in enumerate(self.joints):
            line.set_data(profile.t, np.degrees(profile.q[:, k]))
        self.speed.set_data(profile.t, profile.tool_speed)
        self.sigma.set_data(profile.t, profile.sigma_min)
        self.margin.set_data(profile.t, profile.limit_margin)
        for ax in self.axes:
            ax.relim()
            ax.autoscale_view()
        self.axes[3].set_ylim(0.0, 0.5)

    def show_time(self, t: float) -> None:
        for cursor in self.cursors:
            cursor.set_xdata([t, t])
        self.view.refresh()


class PickPlacePanel:
    """The task sliders, the recorded run in one MuJoCo view, and the path plots."""

    def __init__(self, task: BlockTask, camera: FreeCamera = CAMERA) -> None:
        self.sim = Simulation.load()
        self.home = ArmState(self.sim.model)
        self.home.go_to_keyframe("home")
        self.planner = PickPlacePlanner(self.home)
        self.shown = ArmState(self.sim.model)  # the view's own data: the recorded frames go in here
        self.plan: Plan | None = None
        self.result: RunResult | None = None
        self.tool_path = np.zeros((0, 3))
        self.controls = {
            "block x": value_slider(tr("block x [m]"), task.block_xy[0], -0.45, 0.45, 0.01, ".2f"),
            "block y": value_slider(tr("block y [m]"), task.block_xy[1], -0.45, 0.45, 0.01, ".2f"),
            "block yaw": value_slider(tr("block yaw [deg]"), math.degrees(task.block_yaw), -45.0, 45.0, 1.0, ".0f"),
            "place x": value_slider(tr("place x [m]"), task.place_xy[0], -0.45, 0.45, 0.01, ".2f"),
            "place y": value_slider(tr("place y [m]"), task.place_xy[1], -0.45, 0.45, 0.01, ".2f"),
        }
        self.view = MujocoView(self.sim.model, self.shown.data, camera=camera, overlays=[self._markers])
        self.plots = PathPlots()
        self.readout = widgets.HTML()
        self.verdict = widgets.HTML()
        self.time = value_slider("t [s]", 0.0, 0.0, 1.0, 0.1, ".1f")
        self.play = widgets.Button(description=tr("play the run"))
        self._quiet = False
        for slider in self.controls.values():
            slider.continuous_update = False  # a change plans and simulates (about half a second)
            slider.observe(self._replan, names="value")
        self.time.observe(lambda change: self._quiet or self.show(self.time.value), names="value")
        self.play.on_click(lambda _: self.play_run())
        self._replan()

    # --- what the sliders do ------------------------------------------------------------------------

    def task(self) -> BlockTask:
        c = {k: s.value for k, s in self.controls.items()}
        return BlockTask((c["block x"], c["block y"]), math.radians(c["block yaw"]), (c["place x"], c["place y"]))

    def _replan(self, change=None) -> None:
        task = self.task()
        self.plan = self.planner.plan(task)
        self.result = self.sim.run(self.plan, self.home.q) if self.plan.ok else None
        profile = path_profile(self.planner, self.plan) if self.plan.ok else None
        self.tool_path = thin_polyline(self.result.p_tcp, PATH_TOLERANCE) if self.result else np.zeros((0, 3))
        self.plots.show_path(profile)
        colour = "green" if self.result is not None and self.result.ok else "#c00"
        lines = [html.escape(self.plan.message)] + ([html.escape(self.result.message)] if self.result else [])
        self.verdict.value = f"<span style='color:{colour}'>" + "<br>".join(lines) + "</span>"
        end = self.result.sim_seconds if self.result else 0.0
        self._quiet = True
        try:  # a new run: the time slider spans it and shows its end (the block where it was put)
            self.time.max = max(end, 0.1)
            self.time.value = round(end, 1) if end <= self.time.max else self.time.max
        finally:
            self._quiet = False
        self.show(self.time.value)

    def show(self, t: float, plots: bool = True) -> None:
        """The recorded run at time t (s): view, readout and (``plots``) the plots' cursor."""
        task = self.task()
        if self.result is None:
            self.shown.go_to_keyframe("home")
            yaw = task.block_yaw
            self.shown.set_free_joint("block_free", task.block_centre, [math.cos(yaw / 2), 0, 0, math.sin(yaw / 2)])
            text = tr("no run to show: the task was refused before any motion (see below)")
        else:
            k = min(len(self.result.t) - 1, int(round(t * RECORD_RATE)))
            self.shown.load_qpos(self.result.qpos[k])
            p = self.result.p_block[k]
            held = (" &middot; " + tr("slip in the gripper {slip:.1f} mm", slip=self.result.slip[k] * 1000)
                    if self.result.held[k] else "")
            text = tr("t = {t:.1f} s ({segment}) &middot; block centre ({x:.3f}, {y:.3f}, {z:.3f}) m", t=t,
                      segment=self._segment(t), x=p[0], y=p[1], z=p[2]) + held
        self.view.update()
        if plots:
            self.plots.show_time(t)
        self.readout.value = (f"{text}<br><span style='font-size:90%'>"
                              + tr("task: block ({bx:.2f}, {by:.2f}) m, yaw {yaw:.0f} deg &rarr; place ({px:.2f}, "
                                   "{py:.2f}) m", bx=task.block_xy[0], by=task.block_xy[1],
                                   yaw=math.degrees(task.block_yaw), px=task.place_xy[0], py=task.place_xy[1])
                              + "</span>")

    def play_run(self, frames: int = 40) -> None:
        """Step the picture through the run (``frames`` pictures), ending where the time slider was."""
        if self.result is None:
            return
        end = self.time.value
        for t in np.linspace(0.0, self.result.sim_seconds, frames):
            self.show(float(t), plots=False)  # the picture and the readout only: the cursor moves once, at the end
        self.show(end)

    def _segment(self, t: float) -> str:
        for seg in self.plan.segments:
            if t <= seg.t[-1]:
                return segment_label(seg.name)
        return tr("settling")

    def _markers(self, scene: mujoco.MjvScene) -> None:
        task = self.task()
        add_sphere(scene, task.place_centre, 0.012, TARGET_RGBA)
        add_polyline(scene, self.tool_path, PATH_WIDTH_PX, PATH_RGBA)

    def demo(self, frames: int = 30) -> Demo:
        box = widgets.VBox([widgets.HBox([self.view.image, self.plots.view.image]),
                            widgets.HBox([widgets.VBox(list(self.controls.values())[:3]),
                                          widgets.VBox(list(self.controls.values())[3:])]),
                            widgets.HBox([self.time, self.play]), self.readout, self.verdict])
        demo = Demo(box, images=[self.view.image, self.plots.view.image], controls={**self.controls, "t": self.time},
                    caption=self.readout)
        demo.view, demo.panel = self.view, self  # for tests and benchmarks
        if self.result is not None:
            demo.offline("t", np.round(np.linspace(0.0, self.time.max, frames), 1), title=tr("The recorded run: drag through time"))
        return demo


def path_plots(profile: PathProfile) -> FigureView:
    """The four path plots of ``profile`` as one still figure (no time cursor)."""
    plots = PathPlots()
    plots.show_path(profile)
    for cursor in plots.cursors:
        cursor.set_visible(False)
    return plots.view


def pick_place_panel(task: BlockTask | None = None) -> Demo:
    """The chapter's panel (see the module docstring), starting with ``task``."""
    task = task or BlockTask((-0.30, 0.15), math.radians(20.0), (-0.10, -0.38))
    return PickPlacePanel(task).demo()
