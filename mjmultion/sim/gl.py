"""Choice of the offscreen OpenGL backend (EGL by default, OSMesa as fallback).

MuJoCo's Python renderer and dm_control read ``MUJOCO_GL`` (and PyOpenGL reads
``PYOPENGL_PLATFORM``) when they are first imported, so `configure` runs from
``mjmultion/__init__.py`` before anything imports ``mujoco``. A user's own
``MUJOCO_GL`` is always honoured.
"""

from __future__ import annotations

import ctypes.util
import functools
import os

# Debian/Ubuntu package names that provide each backend's libraries.
SYSTEM_PACKAGES = {
    "egl": "libegl1 libgl1 libgl1-mesa-dri (or libegl-mesa0)",
    "osmesa": "libosmesa6",
}


# The shared library each backend needs (as ctypes.util.find_library names it).
LIBRARIES = {"egl": "EGL", "osmesa": "OSMesa"}
# PYOPENGL_PLATFORM when the chosen backend's library is missing: `import mujoco` imports its
# renderer's backend module, which would then die inside PyOpenGL with an AttributeError; with a
# platform that is not the backend's, that module raises ImportError, which mujoco tolerates, so
# mujoco imports and `create_context` reports the missing packages.
UNAVAILABLE_PLATFORM = "unavailable"


class GLBackendError(RuntimeError):
    """No working offscreen OpenGL backend."""


@functools.lru_cache(maxsize=None)
def _has_library(name: str) -> bool:
    return ctypes.util.find_library(name) is not None


def configure() -> str:
    """Pick the GL backend for this process and its children; returns its name.

    EGL is used when ``libEGL`` is present, OSMesa when only ``libOSMesa`` is.
    When neither is found the choice stays ``egl`` and `create_context` raises a
    clear error the first time a renderer is created.
    """
    backend = os.environ.get("MUJOCO_GL", "").strip().lower()
    if not backend:
        backend = "egl"
        if not _has_library("EGL") and _has_library("OSMesa"):
            backend = "osmesa"
        os.environ["MUJOCO_GL"] = backend
    if backend in LIBRARIES:
        usable = _has_library(LIBRARIES[backend])
        os.environ.setdefault("PYOPENGL_PLATFORM", backend if usable else UNAVAILABLE_PLATFORM)
    return backend


def backend() -> str:
    """The backend chosen by `configure`."""
    return os.environ.get("MUJOCO_GL", "egl").strip().lower()


def create_context(width: int, height: int):
    """Create and make current an offscreen GL context, or raise GLBackendError."""
    name = backend()
    other = "osmesa" if name == "egl" else "egl"
    if name in LIBRARIES and not _has_library(LIBRARIES[name]):
        raise GLBackendError(
            f"MUJOCO_GL={name} needs lib{LIBRARIES[name]}, which is not installed. Install the system "
            f"packages {SYSTEM_PACKAGES[name]} (apt-get install ...), or try MUJOCO_GL={other} "
            f"(packages: {SYSTEM_PACKAGES[other]}).")
    try:
        if name == "osmesa":
            from mujoco.osmesa import GLContext
        elif name == "egl":
            from mujoco.egl import GLContext
        else:
            from mujoco.gl_context import GLContext
        context = GLContext(width, height)
        context.make_current()
    except Exception as err:  # noqa: BLE001 - every backend failure means the same to a user
        raise backend_error(err) from err
    return context


def backend_error(err: BaseException) -> GLBackendError:
    """The GLBackendError for a failure to set up GL with the current backend (context or MjrContext)."""
    name = backend()
    other = "osmesa" if name == "egl" else "egl"
    packages = SYSTEM_PACKAGES.get(name, "the GL libraries for MUJOCO_GL=" + name)
    return GLBackendError(
        f"could not create an offscreen OpenGL context with MUJOCO_GL={name}: {err}. "
        f"Install the system packages {packages} (apt-get install ...), "
        f"or try MUJOCO_GL={other} (packages: {SYSTEM_PACKAGES[other]}).")
