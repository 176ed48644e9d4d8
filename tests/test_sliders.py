"""Joint sliders: built from the model, in degrees for hinges, driving the view in place."""

import math

import numpy as np
import pytest
from armbook.models import load
from armbook.sliders import JointSliders
from armbook.view import MujocoView


def test_sliders_follow_the_model():
    model, data = load("planar_3link")
    panel = JointSliders(model, data)
    assert list(panel.sliders) == ["j1", "j2", "j3"]
    j2 = panel.sliders["j2"]
    assert j2.min == pytest.approx(math.degrees(-2.7)) and j2.max == pytest.approx(math.degrees(1.17))
    assert "deg" in j2.description


def test_moving_a_slider_moves_the_arm_and_the_image():
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera="side")
    seen = []
    panel = JointSliders(model, data, view=view, on_change=[seen.append])
    before = bytes(view.image.value)
    panel.sliders["elbow"].value = 90.0
    assert data.qpos[1] == pytest.approx(math.pi / 2)
    assert bytes(view.image.value) != before
    np.testing.assert_allclose(seen[-1], [0.0, math.pi / 2])
    tip = data.site_xpos[model.site("tip").id]
    np.testing.assert_allclose(tip, [0.25, 0, 0.3], atol=1e-12)  # kinematics were recomputed


def test_set_moves_all_sliders_with_one_update():
    model, data = load("planar_2link")
    calls = []
    panel = JointSliders(model, data, on_change=[calls.append])
    panel.set([0.5, -0.25])
    assert len(calls) == 1
    np.testing.assert_allclose(panel.q, [0.5, -0.25], atol=1e-9)
    with pytest.raises(ValueError, match="expected 2"):
        panel.set([0.1, 0.2, 0.3])


def test_value_sliders_refuse_values_they_cannot_show():
    """An ipywidgets slider clamps a value outside its range without a word; ours refuse it."""
    import ipywidgets as widgets
    from armbook.sliders import ControlRangeError, value_slider

    with pytest.raises(ControlRangeError, match=r"λ \[m/rad\]: 0.5 lies outside the control's range \[0.002, 0.1\]"):
        value_slider("λ [m/rad]", 0.5, 0.002, 0.1, 0.001)
    with pytest.raises(ControlRangeError, match=r"ε \[rad\]: 1e-06 lies outside .*\[0.0001, 1\]"):
        value_slider("ε [rad]", 1e-6, 1e-4, 1.0, 0.02, log=True)
    with pytest.raises(ControlRangeError, match="not a finite number"):
        value_slider("ε [rad]", float("nan"), 1e-4, 1.0, 0.02, log=True)
    with pytest.raises(TypeError, match="x \\[m\\]: expected a real number"):
        value_slider("x [m]", "0.3", -0.8, 0.8, 0.01)
    s = value_slider("ε [rad]", 0.01, 1e-4, 1.0, 0.02, log=True)
    assert isinstance(s, widgets.FloatLogSlider) and s.value == pytest.approx(0.01)


def test_joint_panel_refuses_values_outside_the_joint_range():
    from armbook.sliders import ControlRangeError

    model, data = load("planar_2link")
    panel = JointSliders(model, data)
    before = panel.q.copy()
    with pytest.raises(ControlRangeError, match=r"lies outside the control's range"):
        panel.set([0.2, 4.0])  # 229 deg: past the elbow's limit
    with pytest.raises(ControlRangeError, match="not a finite number"):
        panel.set([float("nan"), 0.0])
    assert np.array_equal(panel.q, before)  # nothing moved
