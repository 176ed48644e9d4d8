"""Choose MuJoCo's OpenGL backend before `mujoco` is imported, and own the GL thread.

MuJoCo reads the environment variable ``MUJOCO_GL`` once, when ``import mujoco`` runs.
On a Linux machine without a display (a server, CI, a container) the default backend
(GLFW) cannot open a window, so we ask for EGL, which renders off-screen (on a CPU through
Mesa's software rasteriser). On a desktop (a display is present, or macOS/Windows) the
platform default is the right choice and we leave the variable alone.

A value the reader has set themselves always wins.
"""

from __future__ import annotations

import os
import platform
import sys
import threading
from collections.abc import Callable
from concurrent.futures import ThreadPoolExecutor
from typing import TypeVar

T = TypeVar("T")


def preferred_backend(environ: dict[str, str] | None = None, system: str | None = None) -> str | None:
    """The MUJOCO_GL value armbook would pick, or None for "leave MuJoCo's default".

    Linux without ``DISPLAY`` or ``WAYLAND_DISPLAY`` -> ``"egl"``; anything else -> None.
    """
    environ = os.environ if environ is None else environ
    system = platform.system() if system is None else system
    if system == "Linux" and not environ.get("DISPLAY") and not environ.get("WAYLAND_DISPLAY"):
        return "egl"
    return None


def choose_backend() -> str:
    """Set MUJOCO_GL if the reader has not, and return the backend that will be used.

    Must run before the first ``import mujoco`` to have any effect; if mujoco is already
    imported, the backend it picked is reported instead.
    """
    if "MUJOCO_GL" not in os.environ and "mujoco" not in sys.modules:
        backend = preferred_backend()
        if backend is not None:
            os.environ["MUJOCO_GL"] = backend
    return os.environ.get("MUJOCO_GL", "") or "platform default"


# --- the one thread that owns every GL context ------------------------------------------------
#
# An OpenGL context (EGL, OSMesa, GLX, WGL) can be current on one thread at a time. JupyterLab 4
# with ipykernel 7 runs widget callbacks on a kernel *subshell* thread, while a notebook cell
# runs on the main thread; VS Code and Notebook 7 may use yet other threads. So a renderer made
# in a cell and used from a slider callback would fail in eglMakeCurrent (EGL_BAD_ACCESS).
# Instead, every GL call of the book (make a renderer, render, close) runs on this one worker
# thread, whichever thread asks; the caller waits for the result.


class GLThread:
    """Run GL work on one dedicated thread and return its result to the calling thread."""

    def __init__(self, name: str = "armbook-gl") -> None:
        self.name = name
        self._executor = None
        self._ident: int | None = None
        self._lock = threading.Lock()

    def _start(self):
        with self._lock:
            if self._executor is None:
                self._executor = ThreadPoolExecutor(max_workers=1, thread_name_prefix=self.name,
                                                    initializer=self._remember_thread)
        return self._executor

    def _remember_thread(self) -> None:
        self._ident = threading.get_ident()

    def call(self, fn: Callable[..., T], *args, **kwargs) -> T:
        """``fn(*args, **kwargs)`` on the GL thread; exceptions are re-raised here."""
        if threading.get_ident() == self._ident:  # already on the GL thread (an overlay, say)
            return fn(*args, **kwargs)
        return self._start().submit(fn, *args, **kwargs).result()

    def post(self, fn: Callable[..., object], *args) -> None:
        """Queue ``fn(*args)`` on the GL thread without waiting (used to free contexts)."""
        if threading.get_ident() == self._ident:
            fn(*args)
        elif self._executor is not None:
            try:
                self._executor.submit(fn, *args)
            except RuntimeError:  # interpreter shutting down: the process frees the context
                pass


#: The book's GL thread: :mod:`armbook.view` makes, uses and closes renderers only through it.
GL_THREAD = GLThread()
