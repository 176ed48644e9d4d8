"""The live demos of troubleshooting: built as a notebook builds them, then driven like a reader."""

import pytest
from armbook.plots import StaticFigure
from armbook.demos.troubleshooting import error_figure


def test_error_figure_is_a_png_with_a_stable_text_form():
    fig = error_figure({"panel A": {"x": [1.0, 0.1, 0.01]}, "panel B": {"y": [3, 2, 1]}}, tol=1e-3)
    assert isinstance(fig, StaticFigure)
    assert fig._repr_png_()[:8] == b"\x89PNG\r\n\x1a\n"
    assert repr(fig) == "<figure: panel A; panel B>"
    assert len(fig.figure.axes) == 2
    with pytest.raises(ValueError):
        error_figure({})
