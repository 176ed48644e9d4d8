"""The live demos of anatomy: built as a notebook builds them, then driven like a reader."""

import io
import re
import mujoco
import numpy as np
import pytest
from PIL import Image
from armbook.demos.anatomy import GripperSlider, arm_explorer
from armbook.joints import JointRangeError
from armbook.models import UnknownNameError, joint_id, load, site_id


@pytest.fixture(scope="module")
def explorer():
    demo = arm_explorer()
    yield demo
    demo.view.close()


def readout_position(html: str) -> np.ndarray:
    return np.array([float(v) for v in re.search(r'class="tcp-p">([^<]*)<', html).group(1).split(",")])


def decode(jpeg: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(jpeg)).convert("RGB"), dtype=float)


@pytest.mark.parametrize("name, value", [("j1", 60.0), ("j5", 0.0), ("j3", 80.0), ("gripper", 0.03)])
def test_explorer_updates_in_place(explorer, name, value):
    image, readout = explorer.images[0], explorer.caption
    before = bytes(image.value)
    explorer.controls[name].value = value
    assert explorer.images[0] is image and explorer.caption is readout and explorer.view.image is image
    assert bytes(image.value) != before and np.abs(decode(image.value) - decode(before)).mean() > 0.05
    tcp = site_id(explorer.model, "end_effector")
    assert np.allclose(readout_position(readout.value), explorer.data.site_xpos[tcp], atol=5.1e-5)


def test_explorer_readout_follows_the_sliders(explorer):
    q = np.radians([10.0, -30.0, 40.0, 25.0, -50.0, 70.0])
    explorer.panel.set(q)
    model, data = explorer.model, explorer.data
    assert np.allclose(data.qpos[:6], q)
    # The readout's pose is that of an independent forward pass from the same q.
    fresh = mujoco.MjData(model)
    fresh.qpos[:] = data.qpos
    mujoco.mj_kinematics(model, fresh)
    tcp = site_id(model, "end_effector")
    assert np.allclose(readout_position(explorer.caption.value), fresh.site_xpos[tcp], atol=5.1e-5)
    assert "angle between the J4 and J6 axes: 50.0&deg;" in explorer.caption.value


def test_gripper_slider_moves_both_fingers(explorer):
    explorer.controls["gripper"].value = 0.02
    model, data = explorer.model, explorer.data
    left, right = (data.qpos[model.jnt_qposadr[joint_id(model, n)]] for n in ("finger_left", "finger_right"))
    assert left == right == pytest.approx(0.02)
    assert explorer.gripper.pad_gap() == pytest.approx(0.04, abs=1e-12)
    assert "gap between the pads 0.0400 m" in explorer.caption.value
    explorer.controls["gripper"].value = 0.0
    assert explorer.gripper.pad_gap() == pytest.approx(0.0, abs=1e-12)


def test_explorer_bad_input():
    model, data = load("arm6")
    with pytest.raises(ValueError, match="not slides"):
        GripperSlider(model, data, finger_names=("finger_left", "j1"))
    with pytest.raises(UnknownNameError):
        GripperSlider(model, data, finger_names=("finger_left", "thumb"))
    with pytest.raises(UnknownNameError, match="keyframe"):
        arm_explorer(keyframe="no_such_pose")
    with pytest.raises(JointRangeError, match="finger"):
        arm_explorer(opening=0.5)


def test_explorer_scrubbers(explorer):
    before = explorer.controls["j5"].value
    explorer.offline("j5", [-30.0, 0.0, 30.0])
    scrubber = explorer.scrubbers[-1]
    assert len({f[0] for f in scrubber.frames}) == 3
    assert "0.0&deg;" in scrubber.captions[1] and "30.0&deg;" in scrubber.captions[2]
    assert explorer.controls["j5"].value == before
