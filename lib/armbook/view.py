"""A MuJoCo view for notebooks: one renderer, CPU-friendly settings, frames in an Image widget.

On a laptop without a GPU, or a headless server rendering through Mesa's software EGL,
shadows, reflections and multisampling make each frame about 20 times slower. A
:class:`MujocoView` switches all three off, keeps a single ``mujoco.Renderer`` for its whole
life, and writes each frame as JPEG into one ``ipywidgets.Image`` that it updates in place.

Every GL call (making the renderer, rendering, closing) runs on armbook's one GL thread
(:data:`armbook._gl.GL_THREAD`), so a view made in a cell keeps working when JupyterLab calls
a slider callback from another thread. If a render fails anyway, the picture itself says so
(:func:`error_frame`): the reader sees the message in the view, not only in a log.

If no OpenGL context can be made at all, the view falls back to a plain matplotlib drawing
of the kinematic chain (body origins joined parent to child, sites as dots) and says so once.
"""

from __future__ import annotations

import io
import os
import textwrap
import warnings
import weakref
from collections.abc import Callable
from dataclasses import dataclass

import ipywidgets as widgets
import mujoco
import numpy as np
from PIL import Image as PILImage
from PIL import ImageDraw

from armbook._gl import GL_THREAD
from armbook.language import tr
from armbook.models import name_to_id

#: Set ``ARMBOOK_NO_GL=1`` to force the chain-drawing fallback (used by the tests).
FORCE_FALLBACK = os.environ.get("ARMBOOK_NO_GL", "") not in ("", "0")

_fallback_announced = False


@dataclass
class FreeCamera:
    """A free (orbiting) camera: look at ``lookat`` from ``distance`` metres, angles in degrees."""

    lookat: tuple[float, float, float] = (0.0, 0.0, 0.3)
    distance: float = 1.5
    azimuth: float = 90.0
    elevation: float = -15.0

    def to_mjv(self) -> mujoco.MjvCamera:
        cam = mujoco.MjvCamera()
        cam.type = mujoco.mjtCamera.mjCAMERA_FREE
        cam.lookat[:] = self.lookat
        cam.distance = self.distance
        cam.azimuth = self.azimuth
        cam.elevation = self.elevation
        return cam


def encode_jpeg(pixels: np.ndarray, quality: int = 85) -> bytes:
    """JPEG bytes of an (H, W, 3) uint8 image."""
    buf = io.BytesIO()
    PILImage.fromarray(pixels).save(buf, format="JPEG", quality=quality)
    return buf.getvalue()


def error_frame(width: int, height: int, message: str) -> np.ndarray:
    """An (H, W, 3) uint8 picture that shows ``message`` in dark red on light grey."""
    picture = PILImage.new("RGB", (width, height), (236, 236, 236))
    draw = ImageDraw.Draw(picture)
    lines = textwrap.wrap(message, width=max(20, width // 7))[: max(1, height // 14 - 1)]
    draw.multiline_text((8, 8), "\n".join(lines), fill=(150, 0, 0), spacing=3)
    return np.asarray(picture)


def make_renderer(model: mujoco.MjModel, width: int, height: int, cpu_friendly: bool = True) -> mujoco.Renderer:
    """A ``mujoco.Renderer`` made on the GL thread; with ``cpu_friendly`` no multisampling,
    shadows or reflections.

    Multisampling is fixed when the GL context is made, from ``model.vis.quality.offsamples``,
    so it is set to 0 for the creation only and the model is left as it was.
    """
    return GL_THREAD.call(_make_renderer, model, width, height, cpu_friendly)


def _make_renderer(model: mujoco.MjModel, width: int, height: int, cpu_friendly: bool) -> mujoco.Renderer:
    saved = int(model.vis.quality.offsamples)
    if cpu_friendly:
        model.vis.quality.offsamples = 0
    try:
        renderer = mujoco.Renderer(model, height=height, width=width)
    finally:
        model.vis.quality.offsamples = saved
    if cpu_friendly:
        renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SHADOW] = 0
        renderer.scene.flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = 0
        renderer.scene.flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = 0
    return renderer


Overlay = Callable[[mujoco.MjvScene], None]


class MujocoView:
    """Render ``data`` of ``model`` into :attr:`image` (an ``ipywidgets.Image``), in place.

    ``camera`` is the name of a camera in the model, a :class:`FreeCamera`, or None for a
    default free camera. ``overlays`` are functions that add marker geoms (arrows, spheres)
    to the scene after MuJoCo has filled it; see :func:`add_sphere` and :func:`add_arrow`.
    """

    def __init__(
        self,
        model: mujoco.MjModel,
        data: mujoco.MjData,
        *,
        width: int = 480,
        height: int = 360,
        camera: str | FreeCamera | None = None,
        cpu_friendly: bool = True,
        overlays: list[Overlay] | None = None,
    ) -> None:
        self.model, self.data = model, data
        self.width, self.height = int(width), int(height)
        if isinstance(camera, str):
            cam = mujoco.MjvCamera()
            cam.type = mujoco.mjtCamera.mjCAMERA_FIXED
            cam.fixedcamid = name_to_id(model, "camera", camera)
            self.camera = cam
        else:
            self.camera = (camera or FreeCamera()).to_mjv()
        self.overlays: list[Overlay] = list(overlays or [])
        self.renderer: mujoco.Renderer | None = None
        self.fallback_reason: str | None = None
        if FORCE_FALLBACK:
            self.fallback_reason = "ARMBOOK_NO_GL is set"
        else:
            try:
                self.renderer = make_renderer(model, self.width, self.height, cpu_friendly)
            except Exception as err:  # no GL at all: EGL/GLFW/OSMesa missing or failing
                self.fallback_reason = f"{type(err).__name__}: {err}"
        if self.renderer is None:
            self._drawing = ChainDrawing(model, self.width, self.height)
            _announce_fallback(self.fallback_reason)
        else:  # a view that is garbage-collected frees its context on the GL thread
            self._finalizer = weakref.finalize(self, GL_THREAD.post, _close_renderer, self.renderer)
        #: The message of the last failed render, or None when the picture is current.
        self.error: str | None = None
        self.image = widgets.Image(format="jpeg", width=self.width, height=self.height)
        self.update()

    @property
    def uses_fallback(self) -> bool:
        """True when frames are matplotlib chain drawings because no GL context could be made."""
        return self.fallback_reason is not None

    def frame(self) -> np.ndarray:
        """Render the current state of ``data`` (kinematics must be up to date) as (H, W, 3) uint8."""
        if self.uses_fallback:
            return self._drawing.draw(self.data, self.camera)
        if self.renderer is None:
            raise RuntimeError("this view was closed; make a new MujocoView to render again")
        return GL_THREAD.call(self._render)

    def _render(self) -> np.ndarray:  # runs on the GL thread
        self.renderer.update_scene(self.data, camera=self.camera)
        for overlay in self.overlays:
            overlay(self.renderer.scene)
        return self.renderer.render()

    def update(self) -> None:
        """Recompute kinematics (poses, and what Jacobians need) from ``data.qpos``, render, and put the JPEG into :attr:`image`.

        A failed render does not raise: the picture becomes a message saying what failed (and
        :attr:`error` holds it), so the reader sees it in the view itself; a warning also
        reaches the cell's output (or JupyterLab's Log Console, from a slider).
        """
        mujoco.mj_kinematics(self.model, self.data)
        mujoco.mj_comPos(self.model, self.data)  # so that an overlay may read Jacobians too
        mujoco.mj_camlight(self.model, self.data)
        try:
            pixels = self.frame()
            self.error = None
        except Exception as err:  # noqa: BLE001  (shown to the reader, see the docstring)
            self.error = f"armbook: this view could not render ({type(err).__name__}: {err})"
            warnings.warn(self.error, RuntimeWarning, stacklevel=2)  # and in the cell or the Log Console
            pixels = error_frame(self.width, self.height, self.error)
        self.image.value = encode_jpeg(pixels)

    def close(self) -> None:
        """Release the GL context (the view cannot render afterwards)."""
        if self.renderer is not None:
            self._finalizer.detach()
            GL_THREAD.call(_close_renderer, self.renderer)
            self.renderer = None

    def _repr_mimebundle_(self, **kwargs):
        return self.image._repr_mimebundle_(**kwargs)


def _close_renderer(renderer: mujoco.Renderer) -> None:  # runs on the GL thread
    renderer.close()


def _announce_fallback(reason: str | None) -> None:
    global _fallback_announced
    if not _fallback_announced:
        _fallback_announced = True
        print(tr(
            "armbook: no OpenGL context could be made, so views show a plain drawing of the "
            "kinematic chain instead of a rendered image ({reason}). See environment.md, "
            "'No OpenGL'.", reason=reason
        ))


# --- markers drawn into the scene -------------------------------------------------------


def _next_geom(scene: mujoco.MjvScene) -> mujoco.MjvGeom | None:
    if scene.ngeom >= scene.maxgeom:
        return None
    geom = scene.geoms[scene.ngeom]
    scene.ngeom += 1
    return geom


def add_sphere(scene: mujoco.MjvScene, p_world, radius: float, rgba=(1.0, 0.2, 0.2, 1.0)) -> None:
    """Add a marker sphere of ``radius`` metres at ``p_world`` to a filled scene."""
    geom = _next_geom(scene)
    if geom is None:
        return
    mujoco.mjv_initGeom(
        geom, mujoco.mjtGeom.mjGEOM_SPHERE, np.array([radius, 0, 0], float),
        np.asarray(p_world, float), np.eye(3).ravel(), np.asarray(rgba, np.float32),
    )


def _add_connector(scene: mujoco.MjvScene, kind: mujoco.mjtGeom, p_from, p_to, width: float, rgba) -> None:
    p_from, p_to = np.asarray(p_from, float), np.asarray(p_to, float)
    if np.linalg.norm(p_to - p_from) < 1e-9:
        return
    geom = _next_geom(scene)
    if geom is None:
        return
    mujoco.mjv_initGeom(geom, kind, np.zeros(3), np.zeros(3), np.eye(3).ravel(), np.asarray(rgba, np.float32))
    mujoco.mjv_connector(geom, kind, width, p_from, p_to)


def add_arrow(scene: mujoco.MjvScene, p_from, p_to, width: float = 0.008, rgba=(0.1, 0.6, 1.0, 1.0)) -> None:
    """Add an arrow from ``p_from`` to ``p_to`` (world, metres) to a filled scene."""
    _add_connector(scene, mujoco.mjtGeom.mjGEOM_ARROW, p_from, p_to, width, rgba)


def add_line(scene: mujoco.MjvScene, p_from, p_to, radius: float, rgba) -> None:
    """Add a thin capsule (a line segment of ``radius`` m) from ``p_from`` to ``p_to`` (world, m)."""
    _add_connector(scene, mujoco.mjtGeom.mjGEOM_CAPSULE, p_from, p_to, radius, rgba)


def add_polyline(scene: mujoco.MjvScene, points, width_px: float, rgba) -> None:
    """Add a polyline through ``points`` (N x 3, world, m) drawn as flat lines ``width_px`` pixels wide.

    For long paths: a hundred capsules cost a software renderer about 20 ms a frame, lines almost nothing.
    """
    for a, b in zip(points, points[1:]):
        _add_connector(scene, mujoco.mjtGeom.mjGEOM_LINE, a, b, width_px, rgba)


# --- the no-GL fallback -------------------------------------------------------------------


class ChainDrawing:
    """Draw the kinematic chain with matplotlib: each body origin joined to its parent's.

    Points are projected orthographically onto the camera's image plane (for a fixed
    camera its orientation ``cam_xmat``; for a free camera its azimuth and elevation).
    """

    def __init__(self, model: mujoco.MjModel, width: int, height: int) -> None:
        from matplotlib.backends.backend_agg import FigureCanvasAgg
        from matplotlib.figure import Figure

        self.model = model
        dpi = 80
        self.figure = Figure(figsize=(width / dpi, height / dpi), dpi=dpi)
        self.canvas = FigureCanvasAgg(self.figure)
        self.ax = self.figure.add_axes((0.02, 0.02, 0.96, 0.88))
        self.ax.set_aspect("equal")
        self.ax.axis("off")
        self.figure.suptitle(tr("no OpenGL: kinematic chain drawing"), fontsize=8)
        parents = model.body_parentid
        self.links = [self.ax.plot([], [], "-o", color="tab:blue", lw=3, ms=4)[0] for b in range(1, model.nbody) if parents[b] >= 0]
        self.sites = self.ax.plot([], [], "o", color="tab:red", ms=5)[0]

    def draw(self, data: mujoco.MjData, camera: mujoco.MjvCamera) -> np.ndarray:
        right, up = self._image_axes(data, camera)
        project = lambda p: (p @ right, p @ up)  # noqa: E731
        for line, b in zip(self.links, range(1, self.model.nbody)):
            seg = np.array([data.xpos[self.model.body_parentid[b]], data.xpos[b]])
            line.set_data(*project(seg))
        if self.model.nsite:
            self.sites.set_data(*project(data.site_xpos))
        pts = np.vstack([data.xpos, data.site_xpos]) if self.model.nsite else data.xpos
        u, v = project(pts)
        pad = 0.1 + 0.1 * max(np.ptp(u), np.ptp(v))
        self.ax.set_xlim(u.min() - pad, u.max() + pad)
        self.ax.set_ylim(v.min() - pad, v.max() + pad)
        self.canvas.draw()
        return np.asarray(self.canvas.buffer_rgba())[:, :, :3].copy()

    @staticmethod
    def _image_axes(data: mujoco.MjData, camera: mujoco.MjvCamera) -> tuple[np.ndarray, np.ndarray]:
        if camera.type == mujoco.mjtCamera.mjCAMERA_FIXED:
            R_world_cam = data.cam_xmat[camera.fixedcamid].reshape(3, 3)
            return R_world_cam[:, 0], R_world_cam[:, 1]
        az, el = np.radians(camera.azimuth), np.radians(camera.elevation)
        forward = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        right = np.cross(forward, [0.0, 0.0, 1.0])
        right /= np.linalg.norm(right)
        return right, np.cross(right, forward)
