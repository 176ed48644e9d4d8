"""The live demos of jacobian: built as a notebook builds them, then driven like a reader."""

import io
import numpy as np
import pytest
from PIL import Image
from armbook.exercises.ch06_jacobian import exercise_6_1_reference
from armbook.jacobian import manipulability, task_rows
from armbook.models import UnknownNameError


def _pixels(image) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(bytes(image.value))).convert("RGB"), float)


@pytest.fixture(scope="module")
def planar_demo():
    from armbook.demos.jacobian import planar_jacobian_demo

    return planar_jacobian_demo()


def test_planar_demo_updates_in_place(planar_demo):
    demo = planar_demo
    render, plot = demo.images
    figure, readout = demo.plot.view.figure, demo.caption
    before = [_pixels(render), _pixels(plot)]
    text = readout.value
    demo.controls["j2"].value = -80.0
    assert demo.images[0] is render and demo.images[1] is plot and demo.plot.view.figure is figure
    assert demo.caption is readout and readout.value != text
    for img, old in zip((render, plot), before):
        assert np.abs(_pixels(img) - old).mean() > 0.05
    q = np.radians([demo.controls[j].value for j in ("j1", "j2", "j3")])
    assert np.allclose(demo.J_pos, exercise_6_1_reference(q), atol=1e-12)
    sigma = manipulability(task_rows(demo.J_pos, "xz")).sigma
    assert f"{sigma[0]:.4f}, {sigma[1]:.4f}" in readout.value


def test_planar_demo_ellipse_collapses_when_stretched(planar_demo):
    demo = planar_demo
    for name in ("j1", "j2", "j3"):
        demo.controls[name].value = 0.0
    assert manipulability(task_rows(demo.J_pos, "xz")).w < 1e-12
    xy = demo.plot.ellipse.get_xy()
    assert np.ptp(xy[:, 1]) < 1e-9  # upright arm: every column is horizontal


def test_planar_demo_scrubber_restores_the_slider(planar_demo):
    before = planar_demo.controls["j3"].value
    planar_demo.offline("j3", np.linspace(-60, 180, 4), title="t")
    assert planar_demo.controls["j3"].value == before
    assert len(planar_demo.scrubbers[-1].frames) == 4 and len(planar_demo.scrubbers[-1].frames[0]) == 2


def test_planar_demo_draws_a_numeric_jacobian():
    from armbook.demos.jacobian import planar_jacobian_demo
    from armbook.jacobian import numeric_jacobian

    good = planar_jacobian_demo(numeric=lambda f, q: numeric_jacobian(f, q, 1e-6, "central"))
    good.controls["j2"].value = -50.0
    q = np.radians([good.controls[j].value for j in ("j1", "j2", "j3")])
    assert np.abs(good.J_pos - exercise_6_1_reference(q)).max() < 1e-8
    bad = planar_jacobian_demo(numeric=lambda f, q: -numeric_jacobian(f, q, 1e-6, "central"))
    bad.controls["j2"].value = -50.0
    assert np.allclose(bad.J_pos, -good.J_pos, atol=1e-8) and bad.caption.value != good.caption.value
    with pytest.raises(TypeError, match="numeric"):
        planar_jacobian_demo(numeric="central")
    good.view.close()
    bad.view.close()


def test_arm6_demo_updates_in_place():
    from armbook.demos.jacobian import arm6_jacobian_demo

    demo = arm6_jacobian_demo()
    image, readout = demo.images[0], demo.caption
    before, text = _pixels(image), readout.value
    demo.controls["j3"].value = 100.0
    assert demo.images[0] is image and demo.caption is readout
    assert np.abs(_pixels(image) - before).mean() > 0.05 and readout.value != text
    sigma = manipulability(demo.J_pos).sigma
    assert ", ".join(f"{s:.4f}" for s in sigma) in readout.value
    with pytest.raises(UnknownNameError, match="keyframe"):
        arm6_jacobian_demo("no_such_pose")
    demo.view.close()
