"""Choose the headless OpenGL platform before anything imports ``OpenGL``.

PyOpenGL picks its platform object once, when ``OpenGL.platform`` is first
imported (from ``PYOPENGL_PLATFORM`` and the session), and that object cannot
change afterwards in the process.  pyrender's ``OffscreenRenderer`` reads
``PYOPENGL_PLATFORM`` again to decide which context to create (``"egl"`` or
``"osmesa"``).  The backend therefore calls :func:`choose_platform` before it
imports pyrender.

Which platform
    1. ``SCENEGRAPH_GL`` = ``"egl"`` or ``"osmesa"`` forces that platform.
    2. Otherwise ``PYOPENGL_PLATFORM`` = ``"egl"`` or ``"osmesa"`` is respected
       (any other value, such as ``glx``, names a windowing platform that
       cannot make a headless context, and is treated as unset).
    3. Otherwise EGL when the loaded PyOpenGL platform (if one is loaded) can
       serve an EGL context and ``libEGL`` can be loaded (Debian ``libegl1`` +
       ``libegl-mesa0``: present on the project's machines), else OSMesa when
       ``libOSMesa`` is present (Debian ``libosmesa6``), else a
       ``RuntimeError`` saying what to install.

What PyOpenGL actually uses
    The decision is made from the capabilities of the platform *object*
    PyOpenGL loaded, never from its module's name: PyOpenGL 3.1 has one class
    per API (``EGLPlatform``, ``GLXPlatform``, ``OSMesaPlatform``), while
    PyOpenGL 4 serves the ``egl``, ``glx``, ``linux``, ``x11`` and ``wayland``
    keys with one ``LinuxPlatform`` that finds the current EGL or GLX context
    at run time.  :func:`platform_serves` asks the object:

    * OSMesa needs a platform that dispatches GL through ``libOSMesa`` (it has
      the ``OSMesa`` entry points);
    * EGL needs a platform that is not an OSMesa one and that can load
      ``libEGL`` (its ``EGL`` library).  A PyOpenGL 3.1 ``GLXPlatform``
      qualifies: through GLVND its GL entry points reach the current EGL
      context (checked on the project's machines).

    After the context is created the backend checks that PyOpenGL reports it
    as current (:func:`check_context_current`); if not, the error says which
    platform PyOpenGL loaded.

A real conflict (OpenGL already imported with an OSMesa platform while EGL is
wanted, or the reverse) raises a ``RuntimeError`` whose advice works: the
platform is fixed at the first import of ``OpenGL``, so ``PYOPENGL_PLATFORM``
(or ``SCENEGRAPH_GL``) must be set in the environment *before the process
starts*, or ``scenegraph.backend`` imported before whatever imported OpenGL.

This module imports neither OpenGL nor pyrender.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import sys

__all__ = ["choose_platform", "platform_serves", "loaded_platform", "check_context_current"]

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


def loaded_platform():
    """The platform object PyOpenGL installed in this process, or None when ``OpenGL.platform`` is not loaded."""
    mod = sys.modules.get("OpenGL.platform")
    return getattr(mod, "PLATFORM", None) if mod is not None else None


def _library(plat, attr: str):
    """``plat.<attr>`` (a lazily loaded ctypes library), or None when the platform has none or it fails to load."""
    try:
        return getattr(plat, attr, None)
    except (ImportError, OSError, AttributeError):  # PyOpenGL 3.1 raises when the library is missing
        return None


def platform_serves(plat, api: str) -> bool:
    """Whether PyOpenGL's platform object ``plat`` can drive a context of ``api`` (``"egl"`` or ``"osmesa"``).

    Decided from what the object can do (see the module docstring), so it
    holds for PyOpenGL 3.1's one-class-per-API platforms and for PyOpenGL 4's
    ``LinuxPlatform`` alike.
    """
    osmesa = _library(plat, "OSMesa") is not None
    if api == "osmesa":
        return osmesa
    if api == "egl":
        return not osmesa and _library(plat, "EGL") is not None
    raise ValueError(f"unknown GL platform {api!r}; expected one of {_PLATFORMS}")


def _describe(plat) -> str:
    cls = type(plat)
    version = getattr(sys.modules.get("OpenGL"), "__version__", "?")
    return f"{cls.__module__}.{cls.__qualname__} (PyOpenGL {version})"


def _conflict(plat, choice: str) -> RuntimeError:
    return RuntimeError(
        f"OpenGL was already imported in this process with the platform {_describe(plat)}, which cannot "
        f"drive the {choice!r} context the scenegraph backend needs; PyOpenGL fixes its platform at the "
        f"first import of OpenGL, so it cannot change now. Start the process with PYOPENGL_PLATFORM={choice} "
        f"(or SCENEGRAPH_GL={choice}) in its environment, or import scenegraph.backend before the module that "
        "imports OpenGL or pyrender"
    )


def _requested() -> str | None:
    forced = os.environ.get("SCENEGRAPH_GL", "").strip().lower()
    if forced:
        if forced not in _PLATFORMS:
            raise ValueError(f"SCENEGRAPH_GL must be one of {_PLATFORMS}, got {forced!r}")
        return forced
    named = os.environ.get("PYOPENGL_PLATFORM", "").strip().lower()
    return named if named in _PLATFORMS else None


def choose_platform() -> str:
    """Select the headless GL platform and export it as ``PYOPENGL_PLATFORM``.

    Returns
    -------
    str
        ``"egl"`` or ``"osmesa"``.

    Raises
    ------
    ValueError
        ``SCENEGRAPH_GL`` names something other than ``egl``/``osmesa``.
    RuntimeError
        No headless GL library can be loaded, or PyOpenGL was already
        initialised with a platform that cannot drive the chosen context.
    """
    plat = loaded_platform()
    choice = _requested()
    if choice is not None:
        if plat is None and not _loadable(*_LIBS[choice]):
            raise RuntimeError(
                f"{choice} was asked for (SCENEGRAPH_GL or PYOPENGL_PLATFORM), but lib{_LIBS[choice][0]} "
                f"cannot be loaded (Debian/Ubuntu: apt-get install {_PACKAGES[choice]})"
            )
    elif plat is not None:
        choice = next((api for api in _PLATFORMS if platform_serves(plat, api)), None)
        if choice is None:
            raise _conflict(plat, "egl")
    elif _loadable(*_LIBS["egl"]):
        choice = "egl"
    elif _loadable(*_LIBS["osmesa"]):
        choice = "osmesa"
    else:
        raise RuntimeError(_INSTALL_HINT)

    if plat is not None and not platform_serves(plat, choice):
        raise _conflict(plat, choice)
    os.environ["PYOPENGL_PLATFORM"] = choice
    return choice


def check_context_current(choice: str) -> None:
    """Raise ``RuntimeError`` unless PyOpenGL reports a current context (call right after making one current).

    This is the check of what PyOpenGL actually uses: a platform object that
    cannot see the ``choice`` context would make every GL call fail later
    with a less helpful error.
    """
    plat = loaded_platform()
    try:
        current = plat.GetCurrentContext() if plat is not None else None
    except Exception as exc:  # noqa: BLE001 - a ctypes/PyOpenGL failure is the very thing reported
        current, why = None, f" ({type(exc).__name__}: {exc})"
    else:
        why = ""
    if not current:
        raise RuntimeError(
            f"a {choice} context was made current, but PyOpenGL's platform {_describe(plat)} does not see it"
            f"{why}: start the process with PYOPENGL_PLATFORM={choice} (or SCENEGRAPH_GL={choice}) set"
        )
