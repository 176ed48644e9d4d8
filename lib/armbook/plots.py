"""Matplotlib figures that live in a widget and are updated in place.

The inline backend cannot redraw a figure that is already shown, and rebuilding a figure on
every slider move is slow and flickers. A :class:`FigureView` owns one matplotlib
``Figure`` (not a pyplot one, so nothing is shown twice); callers change its artists with
``set_data`` and friends and call :meth:`FigureView.refresh`, which re-renders the same
figure into the same ``ipywidgets.Image``. A figure whose sliders move only a few artists
declares them with :meth:`FigureView.set_moving`: a refresh then draws only those over a kept
background (blitting), each picture still pixel for pixel the full drawing
(``tests/demos/test_demo_blitting.py`` checks it for every demo that blits).
"""

from __future__ import annotations

import contextlib
import io

import ipywidgets as widgets
import numpy as np
from matplotlib.axis import Axis
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.legend import Legend
from matplotlib.lines import Line2D
from matplotlib.patches import Patch
from matplotlib.spines import Spine
from matplotlib.transforms import Bbox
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
        self._layer: list = []  # the artists a slider moves, and those drawn over them (see set_moving)
        self._moving: list = []
        self._covering: list = []
        self._background = None  # the pixels of everything else, once drawn (see render)
        self._static_key = None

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

    def _lay_out(self) -> None:
        if not self._laid_out:
            with self._all_drawn():  # the layout makes room for the moving titles and legends too
                self.freeze_layout()
            self._laid_out = True

    def png(self) -> bytes:
        """The whole figure as PNG bytes, as it is now, for a still picture.

        The picture is reduced to a 64-colour palette (see :func:`palette_png`).
        """
        self._lay_out()
        with self._all_drawn():
            return palette_png(self.canvas)

    # --- blitting: redraw only what moves ----------------------------------------------------------

    def set_moving(self, *artists) -> None:
        """Declare the artists that the sliders move; :meth:`refresh` then redraws only those.

        The rest of the figure (axes, ticks, labels, fixed curves) is drawn once and kept as
        pixels, the *background*; a refresh copies it back and draws the moving artists over it
        (blitting). Whatever an axes draws over its first moving artist (spines, a legend, a
        title, ...) is kept twice, once without and once with those *covering* artists: where a
        moving artist comes near a covering one, the picture starts from the background without
        them and draws them again, in matplotlib's own order, so that each picture is pixel for
        pixel the full drawing. The axes must not overlap each other.
        """
        for artist in self._layer:  # a second call starts afresh
            artist.set_animated(False)
        moving = set(artists)
        self._layer = []  # the moving and the covering artists, in drawing order
        for ax in self.figure.axes:  # in the figure's drawing order, and within an axes in its own
            children = _drawn_children(ax)
            first = next((k for k, a in enumerate(children) if a in moving), None)
            if first is not None:
                self._layer += children[first:]
        if self._layer:  # figure-level texts and legends are drawn over every axes
            self._layer += [a for a in self.figure.get_children() if a not in self.figure.axes
                            and a is not self.figure.patch]
        self._moving = [a for a in self._layer if a in moving]
        self._covering = [a for a in self._layer if a not in moving]
        for artist in self._layer:
            artist.set_animated(True)  # matplotlib's full draw leaves them out: that draws the background
        self.invalidate()

    def invalidate(self) -> None:
        """Something outside the moving artists changed: the next refresh draws the background again."""
        self._background = None

    def render(self, full: bool = False) -> None:
        """Bring the canvas's pixels up to date: blitted if moving artists are declared, else (or
        with ``full``) one full drawing of the figure."""
        self._lay_out()
        if full or not self._layer:
            with self._all_drawn():
                self.canvas.draw()
            return
        renderer = self.canvas.get_renderer()
        if self._background is None:
            self.canvas.draw()
            bare = self.canvas.copy_from_bbox(self.figure.bbox)
            self._draw(self._covering)
            covered = self.canvas.copy_from_bbox(self.figure.bbox)
            self._background = bare, covered, {a: _footprint(a, renderer) for a in self._covering}
        bare, covered, covering_boxes = self._background
        near = _near(_footprints(self._moving, renderer), covering_boxes)
        self.canvas.restore_region(covered)
        width, height = self.canvas.get_width_height()
        for box in (box for artist in near for box in covering_boxes[artist]):  # take them away again
            (x0, y0), (x1, y1) = np.clip(box.get_points(), 0, (width, height))
            if x0 < x1 and y0 < y1:  # Agg counts the rows from the top
                self.canvas.restore_region(bare, bbox=(x0, height - y1, x1, height - y0), xy=(0, 0))
        self._draw([a for a in self._layer if a in near or a not in covering_boxes])

    def _draw(self, artists) -> None:
        for artist in artists:
            if artist.get_visible():
                self.figure.draw_artist(artist)

    def refresh(self, static=None) -> None:
        """Redraw the (already changed) figure into :attr:`image`.

        ``static``: anything that names the state of the non-moving part (e.g. the link
        lengths that size a drawn annulus); when it changes, the background is drawn again.
        """
        if static != self._static_key:
            self._static_key = static
            self.invalidate()
        self.render()
        self.image.value = fast_png(self.canvas)

    @contextlib.contextmanager
    def _all_drawn(self):
        """A context in which a full draw includes the moving artists too."""
        for artist in self._layer:
            artist.set_animated(False)
        try:
            yield
        finally:
            for artist in self._layer:
                artist.set_animated(True)
            self.invalidate()  # the canvas no longer holds the background alone


def _drawn_children(ax) -> list:
    """What ``ax.draw`` draws after its background patch, in its order (matplotlib's rules)."""
    children = [a for a in ax.get_children() if a is not ax.patch]
    if not (ax.axison and ax.get_frame_on()):
        children = [a for a in children if a not in ax.spines.values()]
    if not ax.axison:
        children = [a for a in children if a not in (ax.xaxis, ax.yaxis)]
    return sorted(children, key=lambda a: a.get_zorder())


#: How far (px) matplotlib may move a path to snap it to pixel centres.
SNAP = 0.5


def _footprint(artist, renderer) -> list:
    """Whole-pixel boxes that hold every pixel ``artist`` draws: its geometry, padded for its
    stroke and for snapping, rounded out to whole pixels (which holds the antialiased edge); one
    box per segment and marker of a short line, else its extent; the whole figure for an artist
    that may draw anywhere (an axis: its ticks and grid lines) or cannot say where."""
    if not artist.get_visible() or (isinstance(artist, Text) and not artist.get_text()):
        return []
    px = renderer.dpi / 72.0
    if isinstance(artist, Line2D):
        return _line_footprint(artist, px)
    if isinstance(artist, Axis):
        return [artist.figure.bbox]
    try:
        if isinstance(artist, Spine):  # its own extent makes room for the ticks, which the axis draws
            box = Patch.get_window_extent(artist, renderer)
        else:
            box = artist.get_window_extent(renderer)
    except Exception:  # an artist that cannot say where it draws
        return [artist.figure.bbox]
    if isinstance(artist, Text):  # Agg places text at whole pixels, one row lower
        return _pixel_boxes(box.get_points(), 1.5)
    stroke = artist.get_frame() if isinstance(artist, Legend) else artist
    width = np.max(np.atleast_1d(getattr(stroke, "get_linewidth", lambda: 0.0)()), initial=0.0)
    return _pixel_boxes(box.get_points(), SNAP + 0.75 * float(width) * px)


def _line_footprint(line: Line2D, px: float) -> list:
    xy = line.get_transform().transform(np.asarray(line.get_xydata(), float))
    xy = xy[np.all(np.isfinite(xy), axis=1)]
    stroke = 0.75 * line.get_linewidth() * px  # a projecting cap reaches lw/2 * sqrt(2) along x or y
    mark = 0.5 * (line.get_markersize() + line.get_markeredgewidth()) * px if line.get_marker() not in (None, "None", "", " ") else 0.0
    pad = SNAP + max(stroke, mark)
    if len(xy) < 2 or len(xy) > 64 or line.get_linestyle() in ("None", "", " "):
        points = [xy[k:k + 1] for k in range(len(xy))] if len(xy) <= 64 else [xy]
    else:
        points = [xy[k:k + 2] for k in range(len(xy) - 1)]
    return [box for p in points for box in _pixel_boxes(np.array([p.min(axis=0), p.max(axis=0)]), pad)]


def _pixel_boxes(points: np.ndarray, pad: float) -> list:
    """[the box of ``points`` (2 x 2: corners) padded by ``pad`` and rounded out to whole pixels]"""
    if not np.all(np.isfinite(points)):
        return []  # nothing to draw
    return [Bbox([np.floor(points[0] - pad), np.ceil(points[1] + pad)])]


def _footprints(artists, renderer) -> list:
    return [box for artist in artists for box in _footprint(artist, renderer)]


def _near(moving_boxes: list, covering: dict) -> set:
    """The covering artists that must be drawn again: those that meet a moving artist, and then
    those that meet one of them (taking one away takes away what lies in its boxes)."""
    near, region = set(), list(moving_boxes)
    while True:
        new = {a for a, boxes in covering.items() if a not in near and _meet(boxes, region)}
        if not new:
            return near
        near |= new
        region = [box for a in new for box in covering[a]]


def _meet(a: list, b: list) -> bool:
    """Whether two lists of whole-pixel boxes share a pixel (boxes that only touch do not)."""
    return any(x.x0 < y.x1 and y.x0 < x.x1 and x.y0 < y.y1 and y.y0 < x.y1 for x in a for y in b)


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


def fast_png(canvas: FigureCanvasAgg, colors: int = 64) -> bytes:
    """The canvas's current pixels (not drawn again) as a ``colors``-colour palette PNG, fast.

    For the frames of a moving figure: the fast octree palette and zlib's default level take
    about 4 ms where :func:`palette_png`'s median cut and exhaustive compression take about 20;
    the pictures look the same and are about a tenth larger.
    """
    rgba = PILImage.frombuffer("RGBA", canvas.get_width_height(), canvas.buffer_rgba(), "raw", "RGBA", 0, 1)
    buf = io.BytesIO()
    rgba.convert("RGB").quantize(colors=colors, method=PILImage.Quantize.FASTOCTREE).save(buf, format="PNG")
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
