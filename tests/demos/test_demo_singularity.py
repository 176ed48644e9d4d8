"""The live demos of singularity: built as a notebook builds them, then driven like a reader."""

import numpy as np
import pytest


def test_sweep_demo_updates_in_place():
    import ipywidgets as widgets
    from armbook.demos.singularity import sweep_explorer

    demo = sweep_explorer(eps=0.01, n_grid=30)
    view_image, plot_image = demo.images
    figure, lines = demo.curves.view.figure, list(demo.curves.view.ax.lines)
    eps = demo.controls["eps"]
    assert isinstance(eps, widgets.FloatLogSlider) and (eps.min, eps.max) == (-4, 0)  # exponents of 10
    assert "7.89 rad" in demo.caption.value
    before = (view_image.value, plot_image.value, demo.curves.now_pinv.get_ydata()[0])
    eps.value = 0.001
    assert demo.images == [view_image, plot_image] and demo.curves.view.figure is figure
    assert list(demo.curves.view.ax.lines) == lines
    assert view_image.value != before[0] and plot_image.value != before[1]
    assert demo.curves.now_pinv.get_ydata()[0] == pytest.approx(78.881, rel=1e-4)
    assert "78.9 rad" in demo.caption.value
    dls_before = demo.curves.dls_line.get_ydata().copy()
    demo.controls["lam"].value = 0.05
    assert demo.curves.dls_line in demo.curves.view.ax.lines
    assert not np.allclose(demo.curves.dls_line.get_ydata(), dls_before)
    assert demo.curves.peak.get_xdata()[0] == 0.05 and demo.curves.peak.get_ydata()[0] == pytest.approx(0.1)
    # the log slider works with Demo.offline through its wrapper: values in ε, not exponents
    demo.offline("eps", [1e-3, 1e-2, 1e-1], hold={"lam": 0.02})
    assert demo.scrubbers[-1].labels == ["ε [rad] = 0.001", "ε [rad] = 0.01", "ε [rad] = 0.1"]
    assert eps.value == pytest.approx(0.001) and demo.controls["lam"].value == 0.05  # restored
    with pytest.raises(ValueError, match="outside"):
        demo.offline("eps", [10.0])
    demo.view.close()


def test_arm6_demo_updates_in_place():
    from armbook.demos.singularity import arm6_singularity_explorer

    demo = arm6_singularity_explorer("wrist", n_curve=11)
    image, plot = demo.images
    first = image.value
    demo.controls["offset"].value = 0.0
    assert demo.images == [image, plot] and image.value != first
    assert "σ_min < 1e-12, σ_min/σ_max < 1e-12 (singular)" in demo.caption.value and "-0.00" not in demo.caption.value
    assert "j4 +0.71" in demo.caption.value and "j6 -0.71" in demo.caption.value
    assert demo.plot.cursor.get_xdata()[0] == 0.0
    demo.controls["offset"].value = 10.0
    assert demo.plot.cursor.get_xdata()[0] == 10.0
    with pytest.raises(ValueError, match="kind"):
        arm6_singularity_explorer("elbow")
    demo.view.close()
