"""Sliders for the demos: joint sliders built from the model, and range-checked value sliders.

Hinges are shown in degrees (the model stores radians), slides in metres. Moving a slider
writes ``data.qpos`` through :func:`armbook.joints.set_q` and asks the bound view to
update itself in place; nothing is reloaded or recreated.

An ``ipywidgets`` slider silently clamps a value outside its range (λ = 0.5 on a slider that
ends at 0.1 becomes 0.1). :func:`value_slider` refuses such a value instead, with the allowed
range in the message, and refuses NaN and inf before anything reaches the widget protocol.
"""

from __future__ import annotations

import math
from collections.abc import Callable

import ipywidgets as widgets
import mujoco
import numpy as np

from armbook.arm import ArmState
from armbook.errors import ControlRangeError, InputTypeError, InputValueError
from armbook.joints import Joint, get_q
from armbook.language import tr


def checked_value(description: str, value, lo: float, hi: float) -> float:
    """``value`` as a float if it is a finite real number in [lo, hi]; else a clear error."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise InputTypeError(f"{description}: expected a real number, got {value!r}")
    value = float(value)
    if not math.isfinite(value):
        raise ControlRangeError(f"{description}: {value} is not a finite number")
    if not lo <= value <= hi:
        raise ControlRangeError(f"{description}: {value:g} lies outside the control's range [{lo:g}, {hi:g}]; "
                                "pass a value inside it")
    return value


def value_slider(description: str, value, lo: float, hi: float, step: float, fmt: str = ".3f", *,
                 width: str = "360px", label_width: str = "70px", log: bool = False,
                 integer: bool = False) -> widgets.ValueWidget:
    """A slider over [lo, hi] starting at ``value``, which must lie in the range (no silent clamp).

    ``log=True`` makes a base-10 log slider (lo, hi and step are still in value units; step is
    the factor per step as a power of ten, e.g. 0.02); ``integer=True`` an integer slider.
    """
    value = checked_value(description, value, lo, hi)
    common = dict(description=description, continuous_update=True,
                  style={"description_width": label_width}, layout=widgets.Layout(width=width))
    if integer:
        if value != int(value):
            raise ControlRangeError(f"{description}: expected a whole number, got {value:g}")
        return widgets.IntSlider(value=int(value), min=int(lo), max=int(hi), step=int(step), **common)
    if log:
        if lo <= 0:
            raise InputValueError(f"{description}: a log slider needs a positive lower end, got {lo:g}")
        return widgets.FloatLogSlider(value=value, base=10, min=math.log10(lo), max=math.log10(hi), step=step,
                                      readout_format=fmt, **common)
    return widgets.FloatSlider(value=value, min=lo, max=hi, step=step, readout_format=fmt, **common)


def joint_slider(joint: Joint, value: float) -> widgets.FloatSlider:
    """A slider for one joint; ``value`` is in model units (rad or m)."""
    if joint.kind == "hinge":
        lo, hi, v, step, fmt = math.degrees(joint.lower), math.degrees(joint.upper), math.degrees(value), 0.5, ".1f"
        unit = "deg"
    else:
        lo, hi, v, step, fmt = joint.lower, joint.upper, value, 0.0005, ".4f"
        unit = "m"
    v = checked_value(f"joint {joint.name} [{unit}]", v, lo, hi)
    low, high = f"{lo:{fmt}}", f"{hi:{fmt}}"
    if joint.kind == "hinge":
        description = tr("{name} [deg]", name=joint.name)
        tooltip = tr("hinge joint {name}: {low} .. {high} deg", name=joint.name, low=low, high=high)
    else:
        description = f"{joint.name} [m]"
        tooltip = tr("slide joint {name}: {low} .. {high} m", name=joint.name, low=low, high=high)
    return widgets.FloatSlider(
        value=v, min=lo, max=hi, step=step, readout_format=fmt,
        description=description, continuous_update=True,
        style={"description_width": "110px"}, layout=widgets.Layout(width="420px"),
        tooltip=tooltip,
    )


class JointSliders:
    """A panel of sliders, one per joint, that drives ``data`` and a view bound to it.

    ``view`` is anything with an ``update()`` method (a :class:`armbook.view.MujocoView`);
    ``on_change`` callbacks run after the view has updated, with the joint vector q (model
    units), e.g. to refresh a readout or a plot.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        view=None,
        joint_names: list[str] | None = None,
        on_change: list[Callable[[np.ndarray], None]] | None = None,
    ) -> None:
        self.model, self.data, self.view = model, data, view
        self.arm = ArmState(model, None, joint_names, data)
        self.joints = self.arm.joints
        self.on_change = list(on_change or [])
        q0 = get_q(data, self.joints)
        self.sliders = {j.name: joint_slider(j, v) for j, v in zip(self.joints, q0)}
        for s in self.sliders.values():
            s.observe(self._moved, names="value")
        self.widget = widgets.VBox(list(self.sliders.values()))
        self._muted = False

    @property
    def q(self) -> np.ndarray:
        """The slider values as a joint vector in model units (rad, m)."""
        return np.array([math.radians(self.sliders[j.name].value) if j.kind == "hinge" else self.sliders[j.name].value
                         for j in self.joints])

    def set(self, q) -> None:
        """Move every slider to the joint vector ``q`` (model units) with one update."""
        q = np.asarray(q, float)
        if q.shape != (len(self.joints),):
            raise InputValueError(f"expected {len(self.joints)} joint values, got shape {q.shape}")
        shown = []  # checked first, so that a bad value leaves every slider as it was
        for j, v in zip(self.joints, q):
            slider = self.sliders[j.name]
            shown.append(checked_value(slider.description, math.degrees(v) if j.kind == "hinge" else float(v),
                                       slider.min, slider.max))
        self._muted = True
        try:
            for j, v in zip(self.joints, shown):
                self.sliders[j.name].value = v
        finally:
            self._muted = False
        self._moved()

    def _moved(self, change=None) -> None:
        if self._muted:
            return
        q = self.q
        self.arm.update(q, clip=True)  # poses and Jacobians valid; slider rounding may step past a limit
        if self.view is not None:
            self.view.update()
        for callback in self.on_change:
            callback(q)

    def _repr_mimebundle_(self, **kwargs):
        return self.widget._repr_mimebundle_(**kwargs)
