"""The capstone's panel, built as the chapter builds it, then driven like a reader."""

from __future__ import annotations

import io
import math

import numpy as np
import pytest
from PIL import Image

from armbook.demos.pick_place import PickPlacePanel, path_plots, thin_polyline
from armbook.grasp import BlockTask
from armbook.motion_plan import path_profile

TASK = BlockTask((-0.30, 0.15), math.radians(20.0), (-0.10, -0.38))


def pixels(image) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(bytes(image.value))).convert("L"), float)


@pytest.fixture(scope="module")
def panel():
    return PickPlacePanel(TASK)


def test_the_panel_runs_the_task_on_physics_and_says_so(panel):
    assert panel.plan.ok and panel.result.ok
    assert "placed:" in panel.verdict.value and "color:green" in panel.verdict.value
    assert panel.time.max == pytest.approx(panel.result.sim_seconds)
    assert panel.time.value == pytest.approx(round(panel.result.sim_seconds, 1), abs=0.05)


def test_the_time_slider_shows_the_recorded_run_in_place(panel):
    image, plot = panel.view.image, panel.plots.view.image
    panel.time.value = 0.0
    start = pixels(image)
    panel.time.value = 4.5  # lifting the block
    assert panel.view.image is image and panel.plots.view.image is plot  # updated, not rebuilt
    assert np.abs(pixels(image) - start).mean() > 1.0
    assert "t = 4.5 s (lift)" in panel.readout.value and "slip in the gripper" in panel.readout.value
    k = int(round(4.5 * 50))
    assert panel.shown.data.qpos == pytest.approx(panel.result.qpos[k])


def test_moving_the_block_replans_and_an_unreachable_block_is_refused(panel):
    panel.controls["block x"].value = -0.31
    assert panel.plan.ok and panel.plan.task.block_xy[0] == pytest.approx(-0.31)
    panel.controls["block x"].value = 0.45  # with y = 0.15 and the front facing away: behind the arm
    panel.controls["block y"].value = 0.0
    assert not panel.plan.ok and panel.result is None
    assert "refused before any motion" in panel.verdict.value and "color:#c00" in panel.verdict.value
    assert "no run to show" in panel.readout.value
    block = panel.shown.data.body("block").xpos
    assert block[:2] == pytest.approx([0.45, 0.0])  # the block is shown where the sliders put it
    panel.controls["block x"].value, panel.controls["block y"].value = -0.30, 0.15
    assert panel.plan.ok and panel.result.ok


def test_play_steps_through_the_run_and_ends_where_the_slider_is(panel):
    panel.time.value = 2.0
    before = panel.readout.value
    seen = []
    panel.view.image.observe(lambda change: seen.append(1), names="value")
    panel.play_run(frames=10)
    assert len(seen) >= 10
    assert panel.readout.value == before


def test_the_scrubber_records_the_run_frame_by_frame():
    demo = PickPlacePanel(TASK).demo(frames=6)
    (scrubber,) = demo.scrubbers
    assert len(scrubber.frames) == 6 and all(len(f) == 2 for f in scrubber.frames)
    assert scrubber.labels[0] == "t [s] = 0.0" and "t = 0.0 s (to pre-grasp)" in scrubber.captions[0]
    assert len(set(f[0] for f in scrubber.frames)) == 6  # six different pictures of the arm


def test_the_path_plots_show_the_plan(panel):
    profile = path_profile(panel.planner, panel.plan)
    figure = path_plots(profile)
    assert figure.png()[:8] == b"\x89PNG\r\n\x1a\n"
    lines = [line for ax in figure.figure.axes for line in ax.get_lines() if len(line.get_xdata()) > 2]
    assert len(lines) == 6 + 3  # six joints, the tool speed, σ_min, the limit margin


def test_thin_polyline_keeps_every_point_within_the_tolerance():
    rng = np.random.default_rng(3)
    points = np.cumsum(rng.normal(0.0, 0.01, (200, 3)), axis=0)
    thin = thin_polyline(points, 0.002)
    assert len(thin) < len(points) and (thin[0] == points[0]).all() and (thin[-1] == points[-1]).all()
    for p in points:  # every original point lies within the tolerance of some thinned segment
        a, b = thin[:-1], thin[1:]
        ab = b - a
        s = np.clip(np.einsum("ij,ij->i", p - a, ab) / np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300), 0, 1)
        assert np.min(np.linalg.norm(a + s[:, None] * ab - p, axis=1)) <= 0.002 + 1e-12
