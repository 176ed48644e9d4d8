"""The automatic MUJOCO_GL choice."""

from armbook._gl import preferred_backend


def test_headless_linux_gets_egl():
    assert preferred_backend({}, "Linux") == "egl"


def test_desktops_keep_the_platform_default():
    assert preferred_backend({"DISPLAY": ":0"}, "Linux") is None
    assert preferred_backend({"WAYLAND_DISPLAY": "wayland-0"}, "Linux") is None
    assert preferred_backend({}, "Darwin") is None
    assert preferred_backend({}, "Windows") is None


def run_import(env_changes: dict[str, str | None]) -> str:
    """MUJOCO_GL as a fresh interpreter sees it after ``import armbook`` (then mujoco)."""
    import os
    import subprocess
    import sys

    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "DISPLAY", "WAYLAND_DISPLAY")}
    env.update({k: v for k, v in env_changes.items() if v is not None})
    code = "import armbook, mujoco, os; print(os.environ.get('MUJOCO_GL', ''), armbook.GL_BACKEND)"
    return subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True).stdout.split()


def test_import_picks_egl_headless_and_keeps_the_readers_choice():
    import platform

    if platform.system() == "Linux":
        assert run_import({}) == ["egl", "egl"]  # no display: off-screen EGL
    assert run_import({"MUJOCO_GL": "osmesa"}) == ["osmesa", "osmesa"]  # the reader's value wins
