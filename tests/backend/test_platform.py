"""The headless GL platform: chosen from what PyOpenGL's platform object can do, on PyOpenGL 3.1 and 4.

PyOpenGL 3.1 loads one class per context API (``EGLPlatform``, ``GLXPlatform``,
``OSMesaPlatform``); PyOpenGL 4 loads one ``LinuxPlatform`` for the ``egl``,
``glx`` and ``linux`` keys and finds the current EGL or GLX context at run time.
The unit tests below hold :func:`choose_platform` to both shapes with stand-in
platform objects; the subprocess tests render for real with the PyOpenGL of
this environment and with the other line, installed by ``make test`` under
``<venv>/pyopengl-3.1`` (or named by ``SCENEGRAPH_TEST_PYOPENGL_ALT``).
"""

from __future__ import annotations

import os
import subprocess
import sys
from pathlib import Path

import pytest

from scenegraph.backend import platform

# -- stand-ins shaped like PyOpenGL's platform classes -----------------------------------------------------
LIB = object()  # a loaded ctypes library


class EGLPlatform31:  # OpenGL.platform.egl.EGLPlatform (3.1): EGL only
    EGL = LIB


class GLXPlatform31:  # OpenGL.platform.glx.GLXPlatform (3.1): GLX, and a lazily loaded EGL library
    GLX = LIB
    EGL = LIB


class GLXPlatform31NoEGL:  # the same on a machine without libEGL: the lazy property raises
    GLX = LIB

    @property
    def EGL(self):
        raise ImportError("Unable to load EGL library")


class OSMesaPlatform31:  # OpenGL.platform.osmesa.OSMesaPlatform: GL dispatched through libOSMesa
    OSMesa = LIB
    GL = LIB


class LinuxPlatform4:  # OpenGL.platform.linux.LinuxPlatform (4.x): EGL and GLX found at run time
    EGL = LIB
    GLX = LIB

    def __getattr__(self, name):  # 4.x names the platform that provides an API it lacks
        raise AttributeError(f"{name} needs PYOPENGL_PLATFORM=osmesa")


class LinuxPlatform4GLXOnly(LinuxPlatform4):  # 4.x on a machine without libEGL: EGL is None
    EGL = None


@pytest.mark.parametrize("plat, egl, osmesa", [
    (EGLPlatform31(), True, False),
    (GLXPlatform31(), True, False),
    (GLXPlatform31NoEGL(), False, False),
    (OSMesaPlatform31(), False, True),
    (LinuxPlatform4(), True, False),
    (LinuxPlatform4GLXOnly(), False, False),
])
def test_what_a_platform_object_serves(plat, egl, osmesa):
    assert platform.platform_serves(plat, "egl") is egl
    assert platform.platform_serves(plat, "osmesa") is osmesa


@pytest.fixture
def loaded(monkeypatch):
    """Pretend PyOpenGL loaded ``plat``; environment without the two variables."""
    monkeypatch.delenv("SCENEGRAPH_GL", raising=False)
    monkeypatch.delenv("PYOPENGL_PLATFORM", raising=False)

    def set_loaded(plat):
        monkeypatch.setattr(platform, "loaded_platform", lambda: plat)

    return set_loaded


@pytest.mark.parametrize("key", [None, "egl", "glx", "linux", "x11", "wayland"])
def test_pyopengl4_linux_platform_is_egl_whatever_key_loaded_it(loaded, monkeypatch, key):
    """The bug of PyOpenGL 4.0: its LinuxPlatform was read as a 'linux' platform and refused."""
    loaded(LinuxPlatform4())
    if key:
        monkeypatch.setenv("PYOPENGL_PLATFORM", key)
    assert platform.choose_platform() == "egl"
    assert platform.choose_platform() == "egl"  # the second call (every backend module makes one) too
    assert os.environ["PYOPENGL_PLATFORM"] == "egl"


def test_pyopengl31_glx_platform_serves_egl(loaded):
    loaded(GLXPlatform31())
    assert platform.choose_platform() == "egl"


def test_osmesa_loaded_is_kept(loaded):
    loaded(OSMesaPlatform31())
    assert platform.choose_platform() == "osmesa"


@pytest.mark.parametrize("plat, forced", [(LinuxPlatform4(), "osmesa"), (EGLPlatform31(), "osmesa"),
                                          (OSMesaPlatform31(), "egl")])
def test_a_real_conflict_says_what_works(loaded, monkeypatch, plat, forced):
    loaded(plat)
    monkeypatch.setenv("SCENEGRAPH_GL", forced)
    with pytest.raises(RuntimeError) as err:
        platform.choose_platform()
    msg = str(err.value)
    assert type(plat).__qualname__ in msg and f"PYOPENGL_PLATFORM={forced}" in msg
    assert "Start the process with" in msg and "cannot change now" in msg


def test_no_headless_platform_at_all(loaded):
    loaded(LinuxPlatform4GLXOnly())
    with pytest.raises(RuntimeError, match="cannot drive the 'egl' context"):
        platform.choose_platform()


def test_bad_scenegraph_gl_value(loaded, monkeypatch):
    monkeypatch.setenv("SCENEGRAPH_GL", "vulkan")
    with pytest.raises(ValueError, match="SCENEGRAPH_GL must be one of"):
        platform.choose_platform()


def test_unknown_api_name():
    with pytest.raises(ValueError, match="unknown GL platform 'vulkan'"):
        platform.platform_serves(LinuxPlatform4(), "vulkan")


# -- for real, in fresh interpreters --------------------------------------------------------------------
RENDER = """
import os, sys
{first}
before = type(getattr(sys.modules.get("OpenGL.platform"), "PLATFORM", None)).__name__
import OpenGL
from scenegraph import ColorCube, snapshot
from scenegraph.backend import gl_info
image = snapshot(ColorCube(0.4), size=(32, 32))
info = gl_info()
print(OpenGL.__version__, os.environ["PYOPENGL_PLATFORM"], before, image.getpixel((16, 16)) != (0, 0, 0), sep="|")
"""


def _python(code: str, pythonpath: str | None = None, **env) -> subprocess.CompletedProcess:
    base = {k: v for k, v in os.environ.items() if k not in ("PYOPENGL_PLATFORM", "SCENEGRAPH_GL", "DISPLAY")}
    if pythonpath:
        base["PYTHONPATH"] = os.pathsep.join(filter(None, [pythonpath, base.get("PYTHONPATH")]))
    return subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, env={**base, **env},
                          timeout=120)


def _alt_pyopengl() -> str | None:
    path = os.environ.get("SCENEGRAPH_TEST_PYOPENGL_ALT") or str(Path(sys.prefix) / "pyopengl-3.1")
    return path if (Path(path) / "OpenGL" / "__init__.py").is_file() else None


#: Each PyOpenGL line to test: this environment's, and the 3.1 install beside it.
LINES = [pytest.param(None, id="installed"), pytest.param("alt", id="pyopengl-3.1")]


def _run_render(which, first=""):
    path = None
    if which == "alt":
        path = _alt_pyopengl()
        if path is None:
            msg = "no PyOpenGL 3.1 install beside this environment (make test puts one in <venv>/pyopengl-3.1)"
            if os.environ.get("SCENEGRAPH_REQUIRE_GL", "").strip() not in ("", "0"):
                pytest.fail(f"SCENEGRAPH_REQUIRE_GL is set: {msg}")
            pytest.skip(msg)
    out = _python(RENDER.format(first=first), path)
    assert out.returncode == 0, out.stderr[-3000:]
    version, chosen, cls, drew = out.stdout.strip().splitlines()[-1].split("|")
    if which == "alt":
        assert version.startswith("3.1."), version
    return version, chosen, cls, drew == "True"


@pytest.mark.gl
@pytest.mark.parametrize("which", LINES)
def test_renders_with_each_pyopengl_line(which):
    version, chosen, cls, drew = _run_render(which)
    assert chosen == "egl" and drew, (version, cls)


@pytest.mark.gl
@pytest.mark.parametrize("which", LINES)
def test_renders_when_opengl_was_imported_first_without_a_platform(which):
    """PyOpenGL picks GLXPlatform (3.1) or LinuxPlatform (4.x) by itself; both can serve our EGL context.

    (pyrender's EGL module then installs PyOpenGL's ``egl`` plugin; the GL
    entry points OpenGL.GL already bound stay libGL's, which reach the EGL
    context through GLVND.)
    """
    version, chosen, cls, drew = _run_render(which, first="import OpenGL.GL")
    assert chosen == "egl" and drew, (version, cls)
    assert cls in ("GLXPlatform", "LinuxPlatform")


def test_the_installed_pyopengl_lines_cover_3_and_4():
    """On CI the 3.1 line is present beside the venv (which holds the lock's or the newest PyOpenGL)."""
    alt = _alt_pyopengl()
    if alt is None and os.environ.get("SCENEGRAPH_REQUIRE_GL", "").strip() in ("", "0"):
        pytest.skip("no PyOpenGL 3.1 install beside this environment")
    assert alt is not None
    out = _python("import OpenGL; print(OpenGL.__version__)", alt)
    assert out.stdout.strip().startswith("3.1."), out


def test_importing_the_backend_loads_no_gl_and_defaults_to_egl():
    out = _python(
        "import sys, os, scenegraph.backend as b\n"
        "print(sorted(m for m in sys.modules if m.split('.')[0] in ('pyrender', 'OpenGL', 'pyglet')))\n"
        "print(b.choose_platform(), os.environ['PYOPENGL_PLATFORM'])"
    )
    assert out.returncode == 0, out.stderr
    assert out.stdout.split("\n")[:2] == ["[]", "egl egl"]


def test_forcing_a_missing_platform_names_the_package():
    if platform._loadable(*platform._LIBS["osmesa"]):
        pytest.skip("OSMesa is installed here")
    out = _python("from scenegraph.backend import choose_platform\nchoose_platform()", SCENEGRAPH_GL="osmesa")
    assert out.returncode != 0 and "apt-get install libosmesa6" in out.stderr
