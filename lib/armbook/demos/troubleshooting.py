"""Chapter 10's figures: the troubleshooting gallery's error and joint-angle plots."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from armbook.errors import InputValueError
from armbook.language import N_, tr, translated
from armbook.plots import DPI, StaticFigure

#: The panel titles, axis labels and legend labels that chapter 10 passes in, marked for the catalog;
#: :func:`error_figure` shows every title and label in the reader's language.
NOTEBOOK_LABELS = (N_("plain pseudo-inverse loop, target out of reach"), N_("joint angle [deg]"),
                   N_("planar arm, max_step off"), N_("max_step off"), N_("max_step = 0.5 rad"))



def error_figure(panels: Mapping[str, Mapping[str, Sequence[float]]], *, tol: float | None = None,
                 ylabel: str = N_("position error [m]"), logy: bool = True) -> StaticFigure:
    """One panel per entry of ``panels`` (title -> {label: values per iteration}), side by side."""
    if not panels:
        raise InputValueError("panels must hold at least one panel")
    return _error_figure(panels, tol, ylabel, logy)


def _error_figure(panels, tol, ylabel, logy) -> StaticFigure:
    fig = Figure(figsize=(4.0 * len(panels), 3.0), dpi=DPI, layout="constrained")
    axes = fig.subplots(1, len(panels), squeeze=False)[0]
    for ax, (title, curves) in zip(axes, panels.items()):
        for label, values in curves.items():
            y = np.asarray(values, dtype=float)
            ax.plot(np.arange(len(y)), np.maximum(y, 1e-9) if logy else y, ".-", lw=1.3, ms=3, label=translated(label))
        if logy:
            ax.set_yscale("log")
        if tol is not None:
            ax.axhline(tol, color="0.4", ls="--", lw=1)
        ax.set_xlabel(tr("iteration"))
        ax.set_ylabel(translated(ylabel))
        ax.set_title(translated(title), fontsize=10)
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=7)
    return StaticFigure(fig, "; ".join(translated(title) for title in panels))
