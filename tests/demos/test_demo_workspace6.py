"""The live demos of workspace6: built as a notebook builds them, then driven like a reader."""

import numpy as np
import pytest
from armbook.fk import KinematicChain
from armbook.models import load
from armbook.workspace6 import sample_workspace


@pytest.fixture(scope="module")
def small_demo():
    from armbook.demos.workspace6 import slice_explorer

    chain = KinematicChain.from_model(load("arm6")[0], "end_effector")
    sample = sample_workspace(chain, 40_000, seed=8)
    centre = np.array([0.0, 0.0, 0.32])
    return slice_explorer(sample.p_limited, sample.q_limited, sample.p_world, centre, 0.6566)


def test_demo_redraws_in_place_and_records_scrubbers(small_demo):
    demo = small_demo
    plot, render = demo.images
    slider = demo.controls["slice"]
    before = (bytes(plot.value), bytes(render.value))
    slider.value = 0.3
    assert bytes(plot.value) != before[0] and "samples without limits" in demo.caption.value
    demo.controls["arm"].value = "with limits"
    assert "lie in this slice" in demo.caption.value
    demo.controls["plane"].value = "xy"
    assert "z = +0.30" in demo.explorer.title.get_text()
    slider.value = 1.0  # above the arm's reach: nothing to show, and the readout says so
    assert "does not reach this slice" in demo.caption.value
    demo.controls["plane"].value, demo.controls["arm"].value, slider.value = "xz", "compare", 0.0
    demo.offline("slice", np.linspace(-0.5, 0.5, 5))
    assert slider.value == 0.0 and len(demo.scrubbers[-1].labels) == 5
