"""The live demos of sliders: built as a notebook builds them, then driven like a reader."""

import pytest


def test_demos_refuse_out_of_range_starting_values():
    from armbook.demos.ik import follow_target
    from armbook.demos.singularity import sweep_explorer
    from armbook.sliders import ControlRangeError

    with pytest.raises(ControlRangeError, match=r"λ \[m/rad\]: 0.5 lies outside"):
        sweep_explorer(lam=0.5, n_grid=10)
    with pytest.raises(ControlRangeError, match=r"ε \[rad\]: 1e-06 lies outside"):
        sweep_explorer(eps=1e-6, n_grid=10)
    with pytest.raises(ControlRangeError, match="not a finite number"):
        sweep_explorer(eps=float("nan"), n_grid=10)
    with pytest.raises(ControlRangeError, match=r"x \[m\]: 5 lies outside the control's range \[-0.8, 0.8\]"):
        follow_target(start=(5.0, 0.15, 0.3))
