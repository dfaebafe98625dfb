"""Choose the headless OpenGL platform before anything imports ``OpenGL``.

PyOpenGL reads ``PYOPENGL_PLATFORM`` once, when ``OpenGL.platform`` is first
imported, and the choice cannot change afterwards in that process.  The
backend therefore calls :func:`choose_platform` before it imports pyrender.

Rules, in order
    1. ``SCENEGRAPH_GL`` = ``"egl"`` or ``"osmesa"`` forces that platform (it
       overrides ``PYOPENGL_PLATFORM``).
    2. Otherwise an already set ``PYOPENGL_PLATFORM`` is respected.
    3. Otherwise EGL when ``libEGL`` can be loaded (Debian ``libegl1`` +
       ``libegl-mesa0``: present on the project's machines), else OSMesa when
       ``libOSMesa`` is present (Debian ``libosmesa6``), else a
       ``RuntimeError`` saying what to install.

If ``OpenGL.platform`` was already imported with a different platform (for
example a GLX one chosen by an earlier ``import pyrender`` without
``PYOPENGL_PLATFORM``), a ``RuntimeError`` explains how to fix it.

This module imports neither OpenGL nor pyrender.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

__all__ = ["choose_platform"]

_PLATFORMS = ("egl", "osmesa")
_LIBS = {"egl": ("EGL", ("libEGL.so.1", "libEGL.so")),
         "osmesa": ("OSMesa", ("libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"))}
_PACKAGES = {"egl": "libegl1 libegl-mesa0", "osmesa": "libosmesa6"}
_INSTALL_HINT = (
    "no headless OpenGL library found: install EGL (Debian/Ubuntu: apt-get install libegl1 libegl-mesa0) "
    "or OSMesa (apt-get install libosmesa6), or set SCENEGRAPH_GL=egl|osmesa"
)


def _loadable(name: str, sonames: tuple[str, ...]) -> bool:
    """True when the shared library ``name`` (or one of ``sonames``) can be loaded."""
    candidates = [ctypes.util.find_library(name), *sonames]
    for lib in candidates:
        if not lib:
            continue
        try:
            ctypes.CDLL(lib)
        except OSError:
            continue
        return True
    return False


def _loaded_platform() -> str | None:
    """The platform PyOpenGL already installed in this process ("egl", "osmesa", "glx" ...), or None."""
    mod = sys.modules.get("OpenGL.platform")
    plat = getattr(mod, "PLATFORM", None) if mod is not None else None
    if plat is None:
        return None
    return type(plat).__module__.rsplit(".", 1)[-1]


def choose_platform() -> str:
    """Select the headless GL platform and export it as ``PYOPENGL_PLATFORM``.

    Returns
    -------
    str
        ``"egl"`` or ``"osmesa"`` (or whatever ``PYOPENGL_PLATFORM`` already
        named, when it was set by the user).

    Raises
    ------
    ValueError
        ``SCENEGRAPH_GL`` names something other than ``egl``/``osmesa``.
    RuntimeError
        No headless GL library can be loaded, or PyOpenGL was already
        initialised with a different platform in this process.
    """
    forced = os.environ.get("SCENEGRAPH_GL", "").strip().lower()
    if forced:
        if forced not in _PLATFORMS:
            raise ValueError(f"SCENEGRAPH_GL must be one of {_PLATFORMS}, got {forced!r}")
        if _loaded_platform() is None and not _loadable(*_LIBS[forced]):
            raise RuntimeError(
                f"SCENEGRAPH_GL={forced}, but lib{_LIBS[forced][0]} cannot be loaded "
                f"(Debian/Ubuntu: apt-get install {_PACKAGES[forced]})"
            )
        choice = forced
    elif os.environ.get("PYOPENGL_PLATFORM"):
        choice = os.environ["PYOPENGL_PLATFORM"].strip().lower()
    elif _loadable(*_LIBS["egl"]):
        choice = "egl"
    elif _loadable(*_LIBS["osmesa"]):
        choice = "osmesa"
    else:
        raise RuntimeError(_INSTALL_HINT)

    loaded = _loaded_platform()
    if loaded is not None and loaded != choice:
        raise RuntimeError(
            f"OpenGL was already initialised with the {loaded!r} platform in this process, but the "
            f"scenegraph backend needs {choice!r}: set PYOPENGL_PLATFORM={choice} (or SCENEGRAPH_GL) before "
            "anything imports OpenGL or pyrender, or import scenegraph.backend first"
        )
    os.environ["PYOPENGL_PLATFORM"] = choice
    return choice
