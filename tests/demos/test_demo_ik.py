"""The live demos of ik: built as a notebook builds them, then driven like a reader."""

import numpy as np
import pytest
from armbook.fk import KinematicChain
from armbook.models import load


def test_follow_demo_updates_in_place():
    from armbook.demos.ik import follow_target

    demo = follow_target(start=(-0.35, 0.15, 0.30))
    view_image = demo.images[0]
    assert "reached" in demo.caption.value and "NOT" not in demo.caption.value
    demo.controls["x"].value = -0.75  # beyond the reach
    assert "NOT reached" in demo.caption.value and "beyond the reach" in demo.caption.value
    assert demo.images[0] is view_image  # the same widget, new picture
    demo.controls["x"].value = -0.40  # warm start from the stretched arm: reached again
    assert "NOT" not in demo.caption.value


def test_solution_browser_marks_limit_breaks():
    from armbook.demos.ik import solution_browser

    chain = KinematicChain.from_model(load("arm6")[0], "end_effector")
    demo = solution_browser(chain.fk(np.radians([20.0, -35.0, 40.0, 10.0, -60.0, 15.0])))
    slider = demo.controls["solution"]
    assert slider.max == 7
    import io

    from PIL import Image

    frames = []
    for k in range(slider.max + 1):
        slider.value = k
        pixels = np.asarray(Image.open(io.BytesIO(bytes(demo.images[0].value))).convert("L"), float)
        if all(np.abs(pixels - f).mean() > 1.0 for f in frames):  # a new picture, not JPEG noise
            frames.append(pixels)
        assert "background:#eef" in demo.caption.value
    # 4 distinct pictures: a wrist-flip pair differs by half a turn of J4 and of J6, and arm6's
    # wrist and gripper shapes look the same after a half turn, so only the table tells them apart
    assert len(frames) == 4
    assert demo.caption.value.count("breaks j2") == 2
    T_far = np.eye(4)
    T_far[0, 3] = 2.0
    with pytest.raises(ValueError, match="no solution"):
        solution_browser(T_far)
