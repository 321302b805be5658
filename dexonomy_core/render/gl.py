"""The offscreen OpenGL context MuJoCo renders into: EGL where a GPU exists, OSMesa on the CPU.

MuJoCo's own :class:`mujoco.Renderer` picks its backend once, from ``MUJOCO_GL``, when
``mujoco`` is first imported — usually long before a render command runs. This module chooses
at call time instead and keeps one context per process (made current for every render and freed
at exit, before the interpreter tears down PyOpenGL).

Backend order: ``MUJOCO_GL`` when it names ``egl`` or ``osmesa``; otherwise EGL when an NVIDIA
device node exists, else OSMesa (Debian ``libosmesa6``).
"""

from __future__ import annotations

import atexit
import contextlib
import ctypes.util
import os
from pathlib import Path
from typing import Any

from dexonomy_core.errors import DexonomyError

MAX_SIZE = (1920, 1920)
"""Largest image (width, height) in pixels the shared context can render."""

_state: dict[str, Any] = {}


class RenderUnavailableError(DexonomyError):
    """No offscreen OpenGL backend can be loaded on this machine."""


def choose_backend() -> str:
    """``"egl"`` or ``"osmesa"``: ``MUJOCO_GL`` if it names one, else EGL with an NVIDIA GPU."""
    wanted = os.environ.get("MUJOCO_GL", "").strip().lower()
    if wanted in ("egl", "osmesa"):
        return wanted
    if Path("/dev/nvidia0").exists() and ctypes.util.find_library("EGL"):
        return "egl"
    return "osmesa"


def _create(backend: str, width: int, height: int) -> Any:
    platform = os.environ.get("PYOPENGL_PLATFORM")
    if platform and platform.lower() != backend:
        raise RenderUnavailableError(
            f"PYOPENGL_PLATFORM={platform} but rendering needs {backend}",
            f"unset PYOPENGL_PLATFORM or set MUJOCO_GL={platform}",
        )
    try:
        if backend == "egl":
            from mujoco.egl import GLContext
        else:
            if not ctypes.util.find_library("OSMesa"):
                raise ImportError("libOSMesa not found")
            from mujoco.osmesa import GLContext
        return GLContext(width, height)
    except Exception as exc:  # ImportError, RuntimeError, ctypes errors of a missing driver
        fix = (
            "install OSMesa (apt-get install libosmesa6) and set MUJOCO_GL=osmesa"
            if backend == "osmesa"
            else "set MUJOCO_GL=osmesa to render on the CPU"
        )
        raise RenderUnavailableError(
            f"cannot create an offscreen OpenGL context ({backend}): {str(exc).splitlines()[0]}", fix
        ) from None


def gl_context() -> Any:
    """The process's offscreen GL context (created on first use), made current.

    Raises:
        RenderUnavailableError: neither EGL nor OSMesa can be loaded.
    """
    ctx = _state.get("context")
    if ctx is None:
        if "error" in _state:
            raise _state["error"]
        backend = choose_backend()
        try:
            ctx = _create(backend, *MAX_SIZE)
        except RenderUnavailableError as exc:
            _state["error"] = exc
            raise
        _state["context"] = ctx
        _state["backend"] = backend
        atexit.register(_free)
    ctx.make_current()
    return ctx


def backend_name() -> str | None:
    """The backend of the live context (``"egl"`` / ``"osmesa"``), None before the first render."""
    return _state.get("backend")


def render_available() -> tuple[bool, str]:
    """Can this process render? ``(True, backend)`` or ``(False, the reason)``."""
    try:
        gl_context()
    except RenderUnavailableError as exc:
        return False, str(exc)
    return True, str(_state["backend"])


def _free() -> None:
    ctx = _state.pop("context", None)
    if ctx is not None:
        with contextlib.suppress(Exception):  # best effort at interpreter exit
            ctx.free()
