"""Matplotlib figures that live in a widget and are updated in place.

The inline backend cannot redraw a figure that is already shown, and rebuilding a figure on
every slider move is slow and flickers. A :class:`FigureView` owns one matplotlib
``Figure`` (not a pyplot one, so nothing is shown twice); callers change its artists with
``set_data`` and friends and call :meth:`FigureView.refresh`, which re-renders the same
figure into the same ``ipywidgets.Image``.
"""

from __future__ import annotations

import io

import ipywidgets as widgets
import numpy as np
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.text import Text
from PIL import Image as PILImage

#: The smallest text a figure of the book shows, in screen pixels. JupyterLab's body text is
#: 14 px; labels, ticks and legends at 13 px or more read as easily as the prose next to them.
MIN_TEXT_PX = 13.0

#: Resolution of the book's figures (pixels per inch): a 4 x 3 inch figure is 400 x 300 px.
DPI = 100


def legible(figure: Figure, min_px: float = MIN_TEXT_PX) -> Figure:
    """Raise every text of ``figure`` that would be smaller than ``min_px`` on screen to ``min_px``.

    A font size in points covers ``size * dpi / 72`` pixels. Call it before the layout is
    solved, so that the axes make room for the larger text.
    """
    min_pt = min_px * 72.0 / figure.dpi
    for text in figure.findobj(Text):
        if text.get_fontsize() < min_pt:  # empty ones too: a title may be filled in later
            text.set_fontsize(min_pt)
    return figure


class FigureView:
    """One matplotlib figure shown through an ``ipywidgets.Image`` (PNG), refreshed in place."""

    def __init__(self, figsize: tuple[float, float] = (4.0, 4.0), dpi: int = DPI, **subplot_kw) -> None:
        self.figure = Figure(figsize=figsize, dpi=dpi, layout="constrained")
        self.canvas = FigureCanvasAgg(self.figure)
        self.ax = self.figure.add_subplot(**subplot_kw)
        width, height = (int(round(s * dpi)) for s in figsize)
        self.image = widgets.Image(format="png", width=width, height=height)
        self._laid_out = False

    def freeze_layout(self) -> None:
        """Keep the axes where the first layout put them.

        Constrained layout re-solves the whole figure on every draw, which costs tens of
        milliseconds; once the axes, labels and titles exist, their places no longer change
        with the data, so interactive figures solve it once.
        """
        legible(self.figure)
        if self.figure.get_layout_engine() is not None:
            self.canvas.draw()
            self.figure.set_layout_engine("none")

    def png(self) -> bytes:
        """The figure as PNG bytes, as it is now.

        The picture is reduced to a 64-colour palette (see :func:`palette_png`).
        """
        if not self._laid_out:
            self.freeze_layout()
            self._laid_out = True
        return palette_png(self.canvas)

    def refresh(self) -> None:
        """Redraw the (already changed) figure into :attr:`image`."""
        self.image.value = self.png()

    def _repr_png_(self) -> bytes:
        return self.png()


def xz_plane_axes(ax, limit: float, grid: bool = True) -> None:
    """Set ``ax`` up for a planar arm in the world XZ plane: equal scale, ±``limit`` m, labelled axes."""
    ax.set_aspect("equal")
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_xlabel("x [m]")
    ax.set_ylabel("z [m]")
    if grid:
        ax.grid(True, lw=0.3)


def palette_png(canvas: FigureCanvasAgg, colors: int = 64) -> bytes:
    """Draw a figure's canvas and return it as a PNG reduced to a ``colors``-colour palette.

    Plots are flat colours, so the palette costs nothing visible and makes each picture about
    3 times smaller, which matters for the frames stored in notebooks and the HTML book.
    """
    canvas.draw()
    rgb = PILImage.fromarray(np.asarray(canvas.buffer_rgba())[:, :, :3])
    buf = io.BytesIO()
    rgb.quantize(colors=colors).save(buf, format="PNG", optimize=True)
    return buf.getvalue()


class StaticFigure:
    """A finished matplotlib figure that shows itself once, as a PNG.

    Its text form is its title, so a notebook's stored text output stays the same from run to
    run (nbval compares text, not pictures).
    """

    def __init__(self, figure: Figure, title: str, colors: int = 64) -> None:
        self.figure, self.title, self.colors = figure, title, colors
        self.canvas = FigureCanvasAgg(figure)

    @property
    def description(self) -> str:
        return self.title

    def png(self) -> bytes:
        legible(self.figure)
        return palette_png(self.canvas, self.colors)

    def _repr_png_(self) -> bytes:
        return self.png()

    def __repr__(self) -> str:
        return f"<figure: {self.title}>"
