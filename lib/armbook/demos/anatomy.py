"""Demo for the anatomy chapter: drive the 6-axis arm joint by joint and read the TCP pose.

:func:`arm_explorer` shows ``models/arm6.xml`` from its "iso" camera with one slider per arm
joint (j1..j6, degrees) and one "gripper" slider that opens both fingers together (m). The
three wrist axes are drawn as thin lines through the wrist centre, and an HTML readout shows
the pose of the ``end_effector`` site (the TCP). Every move updates the same Image widget
and the same readout in place.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping, Sequence

import ipywidgets as widgets
import mujoco
import numpy as np

from armbook.anatomy import axis_angle_deg
from armbook.arm import ArmState
from armbook.errors import InputValueError
from armbook.frames import Pose, site_pose
from armbook.interactive import Demo
from armbook.joints import get_q
from armbook.language import tr
from armbook.models import joint_id
from armbook.sliders import JointSliders
from armbook.view import MujocoView, add_line

FINGERS = ("finger_left", "finger_right")
TCP_SITE = "end_effector"

#: Colours of the drawn wrist axes (RGBA): J4 magenta, J5 green, J6 blue.
WRIST_AXIS_RGBA = {"j4": (0.85, 0.15, 0.75, 1.0), "j5": (0.10, 0.65, 0.15, 1.0), "j6": (0.10, 0.35, 0.95, 1.0)}


# --- drawing the wrist axes -----------------------------------------------------------------


def joint_axes_overlay(model: mujoco.MjModel, data: mujoco.MjData, colours: Mapping[str, Sequence[float]],
                       half_lengths: Sequence[float] = (0.17, 0.17, 0.27),
                       radii: Sequence[float] = (0.006, 0.006, 0.0042)) -> Callable[[mujoco.MjvScene], None]:
    """An overlay drawing each named joint's axis as the segment anchor ± half_length * axis (m).

    Joint k gets ``half_lengths[k]`` and ``radii[k]`` (m); by default the third line is longer
    and thinner, so that when it coincides with the first (J6 and J4 at J5 = 0) both show.
    Reads ``data.xanchor``/``data.xaxis`` at render time, so the lines follow the arm.
    """
    ids = [joint_id(model, name) for name in colours]
    if len(half_lengths) < len(ids) or len(radii) < len(ids):
        raise InputValueError(f"need a half-length and a radius for each of the {len(ids)} joints")
    styles = list(zip(ids, colours.values(), half_lengths, radii))

    def draw(scene: mujoco.MjvScene) -> None:
        for j, rgba, half, r in styles:
            anchor, axis = data.xanchor[j], data.xaxis[j]
            add_line(scene, anchor - half * axis, anchor + half * axis, r, rgba)

    return draw


# --- the gripper slider -------------------------------------------------------------------------


class GripperSlider:
    """One slider that opens both fingers by the same amount w (m), i.e. q_left = q_right = w.

    The range is the overlap of the finger joints' ranges. ``view.update()`` runs after each
    move, then the ``on_change`` callbacks get w.
    """

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, view=None,
                 finger_names: Sequence[str] = FINGERS,
                 on_change: list[Callable[[float], None]] | None = None) -> None:
        self.model, self.data, self.view = model, data, view
        self.fingers = ArmState(model, None, list(finger_names), data)
        self.joints = self.fingers.joints
        not_slides = [j.name for j in self.joints if j.kind != "slide"]
        if not_slides:
            raise InputValueError(f"a gripper is driven by slide joints; {', '.join(not_slides)} are not slides")
        lower, upper = max(j.lower for j in self.joints), min(j.upper for j in self.joints)
        if lower >= upper:
            raise InputValueError(f"the finger ranges of {', '.join(finger_names)} do not overlap")
        self.on_change = list(on_change or [])
        w0 = float(np.clip(get_q(data, self.joints).mean(), lower, upper))
        self.slider = widgets.FloatSlider(
            value=w0, min=lower, max=upper, step=0.0005, readout_format=".4f", description=tr("gripper [m]"),
            continuous_update=True, style={"description_width": "110px"}, layout=widgets.Layout(width="420px"),
            tooltip=tr("opening of each finger (both move together)"),
        )
        self.slider.observe(self._moved, names="value")
        self._jids = list(self.fingers.joint_ids)
        self._bodies = [int(model.jnt_bodyid[j]) for j in self._jids]
        self.fingers.update([w0] * len(self.joints))

    @property
    def opening(self) -> float:
        """The slider value w: how far each finger has moved out (m)."""
        return float(self.slider.value)

    def pad_gap(self) -> float:
        """Distance between the inner faces of two box finger pads (m), from the current kinematics.

        Centre distance along the first finger's opening axis minus each box's half-width along it.
        """
        if len(self._bodies) != 2:
            raise InputValueError("pad_gap() is defined for a two-finger gripper")
        axis = self.data.xaxis[self._jids[0]]
        centre_distance = float((self.data.xpos[self._bodies[0]] - self.data.xpos[self._bodies[1]]) @ axis)
        half_widths = []
        for b in self._bodies:
            boxes = [g for g in range(self.model.ngeom)
                     if self.model.geom_bodyid[g] == b and self.model.geom_type[g] == mujoco.mjtGeom.mjGEOM_BOX]
            if not boxes:
                raise InputValueError("pad_gap() needs a box geom on each finger")
            R = self.data.geom_xmat[boxes[0]].reshape(3, 3)
            half_widths.append(float(np.abs(R.T @ axis) @ self.model.geom_size[boxes[0]]))
        return centre_distance - sum(half_widths)

    def _moved(self, change=None) -> None:
        w = self.opening
        self.fingers.update([w] * len(self.joints), clip=True)
        if self.view is not None:
            self.view.update()
        for callback in self.on_change:
            callback(w)


# --- the readout ------------------------------------------------------------------------------


def tcp_readout_html(pose: Pose, notes: Sequence[str] = ()) -> str:
    """HTML for a TCP pose: position (m, 4 decimals), quaternion (w, x, y, z) and the 3x3 matrix."""
    p, q, R = pose.p + 0.0, pose.quat + 0.0, pose.R + 0.0  # + 0.0 turns -0.0 into 0.0
    rows = "".join("<tr>" + "".join(f'<td style="padding:0 6px;text-align:right">{v:.4f}</td>' for v in r) + "</tr>"
                   for r in R)
    extra = "".join(f"<div>{n}</div>" for n in notes)
    position = f'<span class="tcp-p">{p[0]:.4f}, {p[1]:.4f}, {p[2]:.4f}</span>'
    return (
        '<div style="font-family:monospace;font-size:90%;line-height:1.4">'
        "<div>" + tr("<b>TCP</b> (site {site}) in the world frame", site=TCP_SITE) + "</div>"
        "<div>" + tr("position p = ({position}) m", position=position) + "</div>"
        "<div>" + tr("quaternion (w, x, y, z) = ({w:.4f}, {x:.4f}, {y:.4f}, {z:.4f})", w=q[0], x=q[1], y=q[2], z=q[3])
        + "</div>"
        '<div style="display:flex;align-items:center">' + tr("rotation matrix R =") + "&nbsp;"
        f'<table style="border-left:1px solid #444;border-right:1px solid #444;margin:2px 0">{rows}</table></div>'
        f"{extra}</div>"
    )


# --- the explorer ----------------------------------------------------------------------------------


class ExplorerDemo(Demo):
    """A :class:`Demo` that also keeps the model, data, view and panels it drives."""

    def __init__(self, widget, images, controls, caption, *, model, data, view, panel, gripper) -> None:
        super().__init__(widget, images=images, controls=controls, caption=caption)
        self.model, self.data, self.view = model, data, view
        self.panel, self.gripper = panel, gripper


def arm_explorer(keyframe: str = "home", opening: float = 0.015,
                 show_wrist_axes: bool = True, width: int = 480, height: int = 360) -> ExplorerDemo:
    """The 6-axis arm with sliders for j1..j6 (deg) and the gripper (m), and a live TCP readout.

    The arm starts at the model's ``keyframe`` (default "home"); the fingers start ``opening``
    metres out (out of their range: JointRangeError).
    """
    arm = ArmState.load("arm6", keyframe=keyframe)
    model, data = arm.model, arm.data
    ArmState(model, None, list(FINGERS), data).update([opening] * len(FINGERS))

    overlays = [joint_axes_overlay(model, data, WRIST_AXIS_RGBA)] if show_wrist_axes else []
    view = MujocoView(model, data, camera="iso", width=width, height=height, overlays=overlays)
    readout = widgets.HTML()
    j4, j6 = joint_id(model, "j4"), joint_id(model, "j6")
    gripper: GripperSlider | None = None

    def refresh(_=None) -> None:
        notes = [tr("angle between the J4 and J6 axes: {angle:.1f}&deg;",
                    angle=axis_angle_deg(data.xaxis[j4], data.xaxis[j6]))]
        if gripper is not None:
            notes.append(tr("gripper: each finger {opening:.4f} m out, gap between the pads {gap:.4f} m",
                            opening=gripper.opening, gap=gripper.pad_gap()))
        readout.value = tcp_readout_html(site_pose(model, data, TCP_SITE), notes)

    panel = JointSliders(model, data, view=view, joint_names=list(arm.names), on_change=[refresh])
    gripper = GripperSlider(model, data, view=view, on_change=[refresh])
    view.update()
    refresh()

    legend = widgets.HTML(
        '<div style="font-size:85%">' + tr("Lines through the wrist centre:") + " "
        '<span style="color:#d926bf">&#9632; J4</span> '
        '<span style="color:#1aa626">&#9632; J5</span> '
        '<span style="color:#1a59f2">&#9632; J6</span></div>' if show_wrist_axes else "")
    box = widgets.HBox([widgets.VBox([view.image, legend]), widgets.VBox([panel.widget, gripper.slider, readout])])
    controls = {**panel.sliders, "gripper": gripper.slider}
    return ExplorerDemo(box, images=[view.image], controls=controls, caption=readout,
                        model=model, data=data, view=view, panel=panel, gripper=gripper)
