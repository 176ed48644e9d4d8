"""Kernel-free scrubbers recorded from a live demo."""

import json
import re

import ipywidgets as widgets
import numpy as np
import pytest
from armbook.interactive import Demo
from armbook.demos.workspace import annulus_explorer, mujoco_tip_trace

WIDGET_MIME = "application/vnd.jupyter.widget-view+json"


def frames_of(html: str) -> list:
    payload = re.search(r'<script type="application/json" class="armbook-data">(.*?)</script>', html, re.S).group(1)
    return json.loads(payload)["frames"]  # exactly what the browser's JSON.parse sees


def test_offline_frames_differ_and_control_is_restored():
    demo = annulus_explorer()
    x = demo.controls["x"]
    before = x.value
    demo.offline("x", np.linspace(-0.9, 0.9, 7))
    assert x.value == before
    frames = frames_of(demo.offline_html())
    assert len(frames) == 7 and len({f[0] for f in frames}) == 7
    bundle = demo._repr_mimebundle_()
    assert WIDGET_MIME in bundle and "armbook-scrubber" in bundle["text/html"]


def test_captions_follow_the_frames():
    demo = annulus_explorer(point=(0.4, 0.02))  # x = 0 is then inside the hole
    demo.offline("x", [0.0, 0.4, 0.8])
    captions = demo.scrubbers[0].captions
    assert captions[0].startswith("unreachable") and captions[1].startswith("reachable")
    assert captions[2].startswith("unreachable")


def test_mujoco_demo_records_both_images():
    demo = mujoco_tip_trace(n_explore=50)
    demo.offline("explore", [0, 25, 49])
    frames = demo.scrubbers[0].frames
    assert all(len(f) == 2 for f in frames)
    assert len({f[0] for f in frames}) == 3 and len({f[1] for f in frames}) == 3


def test_hold_fixes_other_controls_during_the_recording():
    demo = annulus_explorer(point=(0.4, 0.2))
    demo.offline("x", [0.0, 0.3], hold={"z": 0.02})
    assert demo.controls["z"].value == 0.2  # restored afterwards
    assert demo.scrubbers[0].captions[0].startswith("unreachable: too close: r = 0.020")
    with pytest.raises(KeyError, match="no control 'w'"):
        demo.offline("x", [0.1], hold={"w": 1.0})


def test_bad_offline_requests():
    demo = annulus_explorer()
    with pytest.raises(KeyError, match="no control 'y'"):
        demo.offline("y", [0.1])
    with pytest.raises(ValueError, match="outside"):
        demo.offline("x", [5.0])
    with pytest.raises(ValueError, match="finite"):
        demo.offline("x", [np.nan])
    with pytest.raises(ValueError, match="non-empty"):
        demo.offline("x", [])


def test_demo_without_scrubber_has_no_html():
    slider = widgets.FloatSlider()
    demo = Demo(slider, images=[], controls={"s": slider})
    assert "text/html" not in demo._repr_mimebundle_()


def test_log_slider_ranges_are_values_not_exponents():
    image = widgets.Image(format="png", value=b"")
    eps = widgets.FloatLogSlider(value=0.01, base=10, min=-4, max=0, description="eps")
    seen = []

    def draw(change=None):
        seen.append(eps.value)
        image.value = f"{eps.value:.6f}".encode()

    eps.observe(draw, names="value")
    demo = Demo(eps, images=[image], controls={"eps": eps})
    demo.offline("eps", [1e-4, 1e-2, 1.0])
    assert seen[:3] == pytest.approx([1e-4, 1e-2, 1.0])
    with pytest.raises(ValueError, match="outside"):
        demo.offline("eps", [2.0])
