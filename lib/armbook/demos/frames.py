"""Demos for the pose-and-frames chapter: move and turn the arm's base, watch the frames follow.

The world frame stays put; the base frame moves with the sliders (through
:class:`armbook.base.MovableBase`); the tool frame rides on the end effector. A pick
point defined in *base* coordinates moves with the base, so its world coordinates change
while its base coordinates do not.
"""

from __future__ import annotations

import math

import ipywidgets as widgets
import mujoco
import numpy as np

from armbook.arm import ArmState
from armbook.base import MovableBase
from armbook.frames import (
    format_matrix,
    format_vector,
    invert_transform,
    site_pose,
    transform_point,
    xyz_yaw_transform,
)
from armbook.interactive import Demo
from armbook.language import tr
from armbook.models import name_to_id
from armbook.sliders import value_slider
from armbook.studies.ch02_pose_and_frames import HOVER_KEYFRAME, PICK_POS_BASE
from armbook.view import FreeCamera, MujocoView, add_arrow, add_sphere

AXIS_COLOURS = ((0.9, 0.1, 0.1, 1.0), (0.1, 0.75, 0.1, 1.0), (0.1, 0.3, 0.95, 1.0))  # x red, y green, z blue


def add_frame(scene: mujoco.MjvScene, T_world_frame, length: float, width: float = 0.008, alpha: float = 1.0) -> None:
    """Draw a frame as three arrows of ``length`` m along its x (red), y (green), z (blue) axes."""
    T = np.asarray(T_world_frame, float)
    origin = T[:3, 3]
    for k, rgba in enumerate(AXIS_COLOURS):
        add_arrow(scene, origin, origin + length * T[:3, k], width=width, rgba=(*rgba[:3], alpha))


#: The base explorer's view, and how translucent it draws the pedestal and the turret.
BASE_CAMERA = FreeCamera(lookat=(0.0, 0.0, 0.3), distance=1.8, azimuth=150.0, elevation=-48.0)
BASE_FADE = 0.35
#: Its sliders: base x, y (m) and yaw (deg), each (min, max, step).
BASE_SLIDERS = {"x": (-0.4, 0.4, 0.01), "y": (-0.4, 0.4, 0.01), "yaw": (-180.0, 180.0, 1.0)}
#: The frames it draws: (frame, arrow length (m), arrow width (m), opacity); and the pick point (radius m, RGBA).
BASE_FRAMES = (("world", 0.45, 0.007, 0.8), ("base", 0.28, 0.014, 1.0), ("tool", 0.12, 0.009, 1.0))
PICK_MARKER = (0.025, (1.0, 0.85, 0.0, 1.0))


def _fade_bodies(model: mujoco.MjModel, bodies: list[int], alpha: float):
    """An overlay that makes the geoms of ``bodies`` translucent, so that frames inside them show."""
    geoms = {g for g in range(model.ngeom) if int(model.geom_bodyid[g]) in bodies}

    def fade(scene: mujoco.MjvScene) -> None:
        for i in range(scene.ngeom):
            g = scene.geoms[i]
            if g.objtype == mujoco.mjtObj.mjOBJ_GEOM and g.objid in geoms:
                g.rgba[3] = alpha

    return fade


def _vec(p) -> str:
    return format_vector(p).replace(" ", "&nbsp;") + " m"


def _matrix_html(T) -> str:
    return f"<pre style='margin:2px 0;line-height:1.15'>{format_matrix(T)}</pre>"


def base_frames_explorer(keyframe: str = HOVER_KEYFRAME, pick_base=PICK_POS_BASE, camera: FreeCamera | None = None,
                         width: int = 400, height: int = 300) -> Demo:
    """arm6 with a movable base: sliders for base x, y (m), yaw (deg) and joint j1 (deg).

    The view draws the world frame (long thin arrows at the origin), the base frame and the
    tool frame (TCP), and the pick point as a yellow sphere. The readout lists the pick point
    in base coordinates (fixed) and world coordinates (moving), the TCP in both, and T_world_base.
    The pedestal and the turret are drawn translucent so that the frames at their centre show.
    """
    arm = ArmState.load("arm6", keyframe=keyframe)
    model, data = arm.model, arm.data
    base = MovableBase(model)
    tool = "end_effector"
    p_pick_base = np.asarray(pick_base, float)
    j1 = arm.joints[0]
    state = {}

    def frames_overlay(scene: mujoco.MjvScene) -> None:
        poses = {"world": np.eye(4), "base": state["T_world_base"], "tool": site_pose(model, data, tool).T}
        for frame, length, width, alpha in BASE_FRAMES:
            add_frame(scene, poses[frame], length, width=width, alpha=alpha)
        add_sphere(scene, state["p_pick_world"], PICK_MARKER[0], rgba=PICK_MARKER[1])

    camera = camera or BASE_CAMERA
    fade = _fade_bodies(model, [base.body, name_to_id(model, "body", "link1")], BASE_FADE)

    labels = {"x": tr("base x [m]"), "y": tr("base y [m]"), "yaw": tr("base yaw [deg]")}
    controls = {
        **{k: value_slider(labels[k], 0.0, lo, hi, step, ".0f" if k == "yaw" else ".2f", label_width="90px")
           for k, (lo, hi, step) in BASE_SLIDERS.items()},
        "j1": value_slider("j1 [deg]", round(math.degrees(arm.q[0]), 9), math.degrees(j1.lower), math.degrees(j1.upper), 1.0, ".0f",
                           label_width="90px"),
    }
    readout = widgets.HTML()

    def place_base() -> None:
        c = {k: s.value for k, s in controls.items()}
        state["T_world_base"] = xyz_yaw_transform(c["x"], c["y"], 0.0, math.radians(c["yaw"]))
        state["p_pick_world"] = transform_point(state["T_world_base"], p_pick_base)
        base.place(state["T_world_base"])
        q = arm.q
        q[0] = math.radians(c["j1"])
        arm.update(q)

    place_base()
    view = MujocoView(model, data, camera=camera, width=width, height=height, overlays=[fade, frames_overlay])

    def update(change=None) -> None:
        place_base()
        view.update()  # mj_kinematics with the new base pose, then render
        p_tcp_world = data.site_xpos[name_to_id(model, "site", tool)]
        p_tcp_base = transform_point(invert_transform(state["T_world_base"]), p_tcp_world)
        readout.value = (
            "<div style='font-family:monospace;font-size:12px'>"
            + tr("pick in base:&nbsp; {p} (fixed)", p=_vec(p_pick_base)) + "<br>"
            + tr("pick in world: {p}", p=_vec(state["p_pick_world"])) + "<br>"
            + tr("TCP in base:&nbsp;&nbsp; {p}", p=_vec(p_tcp_base)) + "<br>"
            + tr("TCP in world:&nbsp; {p}", p=_vec(p_tcp_world)) + "<br>"
            + f"T_world_base:{_matrix_html(state['T_world_base'])}</div>"
        )

    for s in controls.values():
        s.observe(update, names="value")
    update()
    legend = widgets.HTML("<div style='font-size:12px'>"
                          + tr("arrows: <b style='color:#d11'>x</b> <b style='color:#1b1'>y</b> "
                               "<b style='color:#24f'>z</b>; long thin = world, thick = base, short = tool (TCP); "
                               "yellow ball = pick point") + "</div>")
    box = widgets.HBox([widgets.VBox([view.image, legend]), widgets.VBox([*controls.values(), readout])])
    demo = Demo(box, images=[view.image], controls=controls, caption=readout)
    demo.view, demo.base, demo.model, demo.data = view, base, model, data  # for tests and curious readers
    return demo
