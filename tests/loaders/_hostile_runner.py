"""Child process of test_hostile.py: loads model files under hard limits and prints each outcome as JSON.

Reads one JSON object from stdin::

    {"timeout": 5.0, "memory": 1073741824, "warmup": [paths], "jobs": [{"id", "path", "folder", "loader"}]}

imports the loaders, loads the warm-up files (so lazy imports happen before
anything is measured), then installs an audit hook recording every ``open``
and every socket / subprocess event, sets ``RLIMIT_AS`` to ``memory`` and, for
each job, writes one line ``{"event": "start", "id": ...}`` and, when the load
returns or raises, one line ``{"event": "done", ...}`` with the outcome (the
exception's class, its MRO and message, or the LoaderWarnings and the number
of Shape3Ds), the seconds it took, and what was opened outside the job's
folder.  A load that runs past ``timeout`` seconds ends the process through
``faulthandler.dump_traceback_later(exit=True)`` (which needs no GIL, so a
loader stuck in C code is stopped too; the traceback goes to stderr), a
crash ends it however it does: the parent sees a "start" without its "done".

The protocol goes through a duplicate of the original stdout; the loaders'
own prints (fd 1) go to stderr.
"""

from __future__ import annotations

import faulthandler
import gc
import json
import os
import resource
import sys
import time
import traceback
import warnings

_SOCKET_EVENTS = {"socket.__new__", "socket.connect", "socket.bind", "socket.getaddrinfo", "socket.gethostbyname",
                  "socket.sendto", "urllib.Request", "http.client.connect", "ftplib.connect", "smtplib.connect",
                  "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.spawn", "os.fork"}


def _qualname(cls) -> str:
    return f"{cls.__module__}.{cls.__qualname__}"


def _count_shapes(scene) -> tuple[int, int]:
    """(Shape3Ds, nodes) under the scene group, walked without recursion (a Link's SharedGroup not followed)."""
    from scenegraph.nodes import Shape3D

    group = scene.get_scene_group() if scene is not None else None
    shapes = nodes = 0
    stack = [group] if group is not None else []
    while stack:
        node = stack.pop()
        nodes += 1
        if isinstance(node, Shape3D):
            shapes += 1
        stack.extend(getattr(node, "_children", ()) or ())
    return shapes, nodes


def main() -> int:
    spec = json.load(sys.stdin)
    proto = os.fdopen(os.dup(1), "w", buffering=1)
    os.dup2(2, 1)
    sys.stdout = sys.stderr

    def emit(record: dict) -> None:
        proto.write(json.dumps(record) + "\n")
        proto.flush()

    try:
        import numpy  # noqa: F401
        import PIL.Image

        PIL.Image.init()
        from scenegraph.loaders import _dispatch, gltf, mesh_files, objectfile
        from scenegraph.loaders._safety import LoaderWarning
        import trimesh  # noqa: F401
    except BaseException:  # noqa: BLE001 - report why nothing can run
        emit({"event": "fatal", "error": traceback.format_exc()})
        return 2
    loaders = {
        "dispatch": _dispatch.load,
        "GltfLoader": lambda p: gltf.GltfLoader().load(p),
        "ObjectFile": lambda p: objectfile.ObjectFile().load(p),
        "MeshFileLoader": lambda p: mesh_files.MeshFileLoader().load(p),
        # the harness's own checks (test_hostile.py::test_the_runner_*): each misbehaves one way
        "selftest-read": lambda p: open(p, "rb").read() and None,
        "selftest-socket": lambda p: __import__("socket").socket().close(),
        "selftest-memory": lambda p: bytearray(int(spec["memory"]) * 2),
        "selftest-crash": lambda p: os.abort(),
        "selftest-hang": lambda p: time.sleep(600),
    }
    for path in spec.get("warmup", []):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            try:
                _dispatch.load(path)
            except Exception:  # noqa: BLE001 - a warm-up only
                pass

    # What may be opened besides the job's folder: the interpreter's own files (lazy imports, data files).
    prefixes = {os.path.realpath(p) for p in (sys.prefix, sys.base_prefix, sys.exec_prefix, sys.base_exec_prefix)}
    prefixes |= {os.path.realpath(p) for p in sys.path if p and os.path.isdir(p)}
    prefixes -= {"/"}
    current: dict = {"opens": [], "events": [], "folder": None}

    def hook(event: str, args) -> None:
        if event == "open":
            path = args[0]
            if isinstance(path, int) or current["folder"] is None:
                return
            if isinstance(path, bytes):
                path = os.fsdecode(path)
            try:
                real = os.path.realpath(os.fspath(path))
            except Exception:  # noqa: BLE001 - a path os cannot handle (NUL byte): record it as given
                real = repr(path)
            current["opens"].append(real)
        elif event in _SOCKET_EVENTS or event.startswith(("socket.", "os.exec", "os.spawn")):
            current["events"].append([event, repr(args)[:200]])

    sys.addaudithook(hook)
    limit = int(spec["memory"])
    resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    timeout = float(spec["timeout"])

    for job in spec["jobs"]:
        emit({"event": "start", "id": job["id"]})
        folder = os.path.realpath(job["folder"])
        current.update(opens=[], events=[], folder=folder)
        record: dict = {"event": "done", "id": job["id"]}
        caught: list = []
        gc.collect()
        faulthandler.dump_traceback_later(timeout, exit=True)
        start = time.perf_counter()
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                scene = loaders[job["loader"]](job["path"])
            record["seconds"] = time.perf_counter() - start
            record["status"] = "ok"
            record["shapes"], record["nodes"] = _count_shapes(scene)
            del scene
        except BaseException as exc:  # noqa: BLE001 - every outcome is reported
            record["seconds"] = time.perf_counter() - start
            record["status"] = "raised"
            record["class"] = _qualname(type(exc))
            record["mro"] = [_qualname(c) for c in type(exc).__mro__]
            try:
                record["message"] = str(exc)
            except Exception:  # noqa: BLE001
                record["message"] = "<str() failed>"
            record["traceback"] = "".join(traceback.format_exception(type(exc), exc, exc.__traceback__)[-4:])[-3000:]
        finally:
            faulthandler.cancel_dump_traceback_later()
        current["folder"] = None
        record["warnings"] = [
            {"category": _qualname(w.category), "loader_warning": issubclass(w.category, LoaderWarning),
             "message": str(w.message)[:2000]}
            for w in caught
        ]
        outside = []
        for real in current["opens"]:
            if real == folder or real.startswith(folder + os.sep):
                continue
            if any(real == p or real.startswith(p + os.sep) for p in prefixes):
                continue
            outside.append(real)
        record["opened_outside"] = sorted(set(outside))
        record["opened"] = sorted(set(current["opens"]))[:50]
        record["events"] = current["events"][:20]
        emit(record)
    emit({"event": "end"})
    return 0


if __name__ == "__main__":
    sys.exit(main())
