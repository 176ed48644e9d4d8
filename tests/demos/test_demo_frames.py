"""The live demos of frames: built as a notebook builds them, then driven like a reader."""

import numpy as np
from armbook.frames import format_vector, transform_point, xyz_yaw_transform


def test_base_demo_moves_the_base_and_the_pick_point():
    from armbook.demos.frames import base_frames_explorer
    from armbook.studies.ch02_pose_and_frames import PICK_POS_BASE

    demo = base_frames_explorer(width=160, height=120)
    first = bytes(demo.images[0].value)
    demo.controls["x"].value = 0.2
    demo.controls["yaw"].value = 90.0
    T = xyz_yaw_transform(0.2, 0.0, 0.0, np.pi / 2)
    assert np.allclose(demo.base.T_world_base, T, atol=1e-12)
    assert np.allclose(demo.data.xpos[demo.base.body], [0.2, 0, 0])  # the view recomputed the kinematics
    assert format_vector(transform_point(T, PICK_POS_BASE)).replace(" ", "&nbsp;") in demo.caption.value
    assert bytes(demo.images[0].value) != first
    demo.offline("yaw", [-90.0, 0.0, 90.0])
    assert demo.controls["yaw"].value == 90.0 and len(demo.scrubbers[0].frames) == 3
    assert len(set(demo.scrubbers[0].captions)) == 3


def test_base_demo_in_chinese():
    from armbook.demos.frames import base_frames_explorer
    from armbook.language import set_language

    try:
        set_language("zh")
        demo = base_frames_explorer(width=160, height=120)
    finally:
        set_language("en")
    assert "抓取点" in demo.caption.value and "基座" in demo.controls["x"].description
    assert "pick in" not in demo.caption.value
