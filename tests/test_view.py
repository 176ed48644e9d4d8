"""The MuJoCo view: CPU-friendly settings, one renderer, in-place updates, and the no-GL fallback."""

import io

import armbook.view as view_module
import mujoco
import numpy as np
import pytest
from armbook.models import UnknownNameError, load
from armbook.view import FreeCamera, MujocoView, add_arrow, add_sphere
from PIL import Image


def decode(jpeg: bytes) -> np.ndarray:
    return np.asarray(Image.open(io.BytesIO(jpeg)).convert("RGB"), dtype=float)


def test_view_renders_the_arm_and_updates_in_place():
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera="side")
    assert not view.uses_fallback
    image, renderer = view.image, view.renderer
    first = decode(image.value)
    assert first.shape == (360, 480, 3) and first.std() > 5
    data.qpos[:] = [1.2, -0.8]
    view.update()
    assert view.image is image and view.renderer is renderer  # same widget, same renderer
    assert np.abs(decode(image.value) - first).mean() > 0.5  # and a different picture


def test_cpu_friendly_scene_and_model_left_alone():
    model, data = load("planar_2link")
    model.vis.quality.offsamples = 4
    view = MujocoView(model, data, camera="side")
    flags = view.renderer.scene.flags
    assert flags[mujoco.mjtRndFlag.mjRND_SHADOW] == 0
    assert flags[mujoco.mjtRndFlag.mjRND_REFLECTION] == 0
    assert model.vis.quality.offsamples == 4


def test_free_camera_and_unknown_camera():
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera=FreeCamera(lookat=(0, 0, 0.2), distance=1.2, azimuth=90, elevation=0))
    assert decode(view.image.value).std() > 5
    with pytest.raises(UnknownNameError, match="camera"):
        MujocoView(model, data, camera="no_such_camera")


def test_overlays_are_drawn():
    model, data = load("planar_2link")
    plain = decode(MujocoView(model, data, camera="side").image.value)
    marked = MujocoView(model, data, camera="side", overlays=[
        lambda scene: add_sphere(scene, [0.3, 0, 0.3], 0.05, (1, 0, 1, 1)),
        lambda scene: add_arrow(scene, [0, 0, 0], [0.4, 0, 0], 0.02),
    ])
    assert np.abs(decode(marked.image.value) - plain).mean() > 0.5


def test_fallback_when_no_gl_context_can_be_made(monkeypatch, capsys):
    def no_gl(*args, **kwargs):
        raise RuntimeError("no EGL display")

    monkeypatch.setattr(view_module, "make_renderer", no_gl)
    monkeypatch.setattr(view_module, "_fallback_announced", False)
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera="side")
    assert view.uses_fallback and "no EGL display" in view.fallback_reason
    first = decode(view.image.value)
    assert first.std() > 5
    data.qpos[:] = [1.5, 0.5]
    view.update()
    assert np.abs(decode(view.image.value) - first).mean() > 0.1
    MujocoView(model, data)  # a second view: the message is not repeated
    out = capsys.readouterr().out
    assert out.count("no OpenGL context") == 1


def test_jpeg_encoding_roundtrip():
    pixels = np.zeros((24, 32, 3), np.uint8)
    pixels[:, 16:] = 255
    back = decode(view_module.encode_jpeg(pixels))
    assert back.shape == (24, 32, 3) and back[:, :10].mean() < 10 and back[:, 22:].mean() > 245


def test_views_render_from_any_thread():
    """JupyterLab calls slider callbacks on a subshell thread, cells run on the main thread:
    every view must render from both, in any order (it failed with EGL_BAD_ACCESS before)."""
    import threading

    model, data = load("planar_2link")
    views = [MujocoView(model, data, camera="side") for _ in range(3)]
    pictures, problems = [], []

    def move(q):
        data.qpos[:] = q
        for v in views:
            try:
                v.update()
            except Exception as err:  # noqa: BLE001  (the old views raised here)
                problems.append(repr(err))
            if getattr(v, "error", None):
                problems.append(v.error)
        pictures.append(decode(views[-1].image.value))

    for k, q in enumerate([[0.3, 0.2], [1.0, -0.5], [-0.7, 1.1], [0.2, 0.9]]):
        if k % 2:
            worker = threading.Thread(target=move, args=(q,))
            worker.start()
            worker.join()
        else:
            move(q)
    assert problems == []
    assert len(pictures) == 4
    assert all(np.abs(a - b).mean() > 0.5 for a, b in zip(pictures, pictures[1:]))  # each move shows


def test_a_failed_render_shows_its_message_in_the_picture(monkeypatch):
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera="side")
    good = decode(view.image.value)

    def broken():
        raise RuntimeError("Failed to make the EGL context current.")

    monkeypatch.setattr(view, "_render", broken)
    with pytest.warns(RuntimeWarning, match="could not render"):
        view.update()  # does not raise: the reader sees the message
    assert "Failed to make the EGL context current" in view.error
    shown = decode(view.image.value)
    assert np.abs(shown - good).mean() > 5
    assert (shown[..., 0] - shown[..., 1] > 60).sum() > 50  # dark-red text on grey
    monkeypatch.undo()
    view.update()
    assert view.error is None


def test_a_closed_view_says_so():
    model, data = load("planar_2link")
    view = MujocoView(model, data, camera="side")
    view.close()
    with pytest.warns(RuntimeWarning, match="closed"):
        view.update()
    assert "closed" in view.error
