"""Hostile model files (tests/loaders/hostile.py) through ``scenegraph.loaders._dispatch.load`` and the loaders.

The promise: every hostile file gives a loader exception (IncorrectFormatException
when the file is not of the format at all, ParsingErrorException when it is but
is broken, FileNotFoundError for a missing file) whose message names the file
and the reason, within 5 seconds and 1 GiB of address space, without crashing
the interpreter; nothing outside the model's folder is opened and no socket is
made; a texture that cannot be read safely is skipped with a LoaderWarning
naming it while the geometry still loads.

Every case runs in a child process (``_hostile_runner.py``) with
``RLIMIT_AS`` = 1 GiB, a 5 s watchdog and an audit hook: the cases run in a
few batches (a child that hangs or dies takes only the case it was running;
the rest of its batch goes on in a new child), the heavy ones (big files,
FIFOs) each in a child of its own.  All selected cases are written and run
once per session, when the first of them is reached.
"""

from __future__ import annotations

import json
import os
import re
import subprocess
import sys
import traceback
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent))
import hostile  # noqa: E402

RUNNER = Path(__file__).resolve().with_name("_hostile_runner.py")
TIMEOUT_S = 5.0
#: The address-space limit of a child (RLIMIT_AS).  SCENEGRAPH_HOSTILE_MEMORY (bytes) overrides it, for diagnosis
#: only: the promise is 1 GiB.
MEMORY_BYTES = int(os.environ.get("SCENEGRAPH_HOSTILE_MEMORY", 1 << 30))
LIGHT_BATCHES = 2
WORKERS = max(1, min(3, os.cpu_count() or 1))
WARMUP_IDS = ("glb-texture-valid-control", "gltf-valid-control", "obj-valid-control", "ply-ascii-valid-control",
              "ply-binary-valid-control", "stl-ascii-valid-control", "stl-binary-valid-control", "off-valid-control")

CASES = hostile.cases_by_id()


def _qualname(cls) -> str:
    return f"{cls.__module__}.{cls.__qualname__}"


def _child_env() -> dict:
    import scenegraph

    env = dict(os.environ)
    repo = str(Path(scenegraph.__file__).resolve().parent.parent)
    env["PYTHONPATH"] = os.pathsep.join([repo] + [p for p in env.get("PYTHONPATH", "").split(os.pathsep) if p])
    for var in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS", "NUMEXPR_NUM_THREADS"):
        env[var] = "1"
    env.pop("http_proxy", None)
    env.pop("https_proxy", None)
    return env


def _run_jobs(jobs: list[dict], warmup: list[str], env: dict, timeout: float = TIMEOUT_S) -> dict[str, dict]:
    """Outcome of each job; a child that dies blames the job it had started and the rest go on in a new one."""
    outcomes: dict[str, dict] = {}
    remaining = list(jobs)
    while remaining:
        spec = {"timeout": timeout, "memory": MEMORY_BYTES, "warmup": warmup, "jobs": remaining}
        backstop = 60 + 2 * timeout * len(remaining)
        try:
            proc = subprocess.run([sys.executable, str(RUNNER)], input=json.dumps(spec), capture_output=True,
                                  text=True, timeout=backstop, env=env)
            stdout, stderr, rc = proc.stdout, proc.stderr, proc.returncode
        except subprocess.TimeoutExpired as exc:
            stdout = exc.stdout.decode() if isinstance(exc.stdout, bytes) else exc.stdout or ""
            stderr = exc.stderr.decode() if isinstance(exc.stderr, bytes) else exc.stderr or ""
            rc = "killed after the backstop timeout"
        started, ended, fatal = None, False, None
        for line in stdout.splitlines():
            try:
                record = json.loads(line)
            except ValueError:
                continue
            if record["event"] == "start":
                started = record["id"]
            elif record["event"] == "done":
                outcomes[record["id"]] = record
                started = None
            elif record["event"] == "end":
                ended = True
            elif record["event"] == "fatal":
                fatal = record["error"]
        if ended:
            break
        if fatal is not None or started is None:
            why = fatal or f"the child process ended (rc {rc}) before it started a job:\n{stderr[-3000:]}"
            for job in remaining:
                outcomes.setdefault(job["id"], {"status": "died", "why": why})
            break
        timed_out = "Timeout (" in stderr
        outcomes[started] = {
            "status": "died",
            "why": (f"ran past {timeout} s (killed by the watchdog)" if timed_out else
                    f"the interpreter died (return code {rc})"),
            "stderr": stderr[-4000:],
        }
        index = next(i for i, job in enumerate(remaining) if job["id"] == started)
        remaining = [job for job in remaining[index + 1:] if job["id"] not in outcomes]
    return outcomes


def _selected_ids(session) -> list[str]:
    ids = []
    for item in session.items:
        callspec = getattr(item, "callspec", None)
        if callspec is not None and item.module is sys.modules[__name__] and "case_id" in callspec.params:
            ids.append(callspec.params["case_id"])
    return ids or list(CASES)


@pytest.fixture(scope="session")
def hostile_outcomes(request, tmp_path_factory) -> dict:
    """case id -> (Expect or None, outcome dict) for every selected case, all run at once."""
    root = tmp_path_factory.mktemp("hostile")
    (root / "cases").mkdir()
    warmup = []
    for case_id in WARMUP_IDS:
        folder = root / "warmup" / case_id
        folder.mkdir(parents=True)
        warmup.append(str(CASES[case_id].write(folder).path))
    expects, outcomes, light, heavy = {}, {}, [], []
    for case_id in dict.fromkeys(_selected_ids(request.session)):
        case = CASES[case_id]
        folder = root / "cases" / case_id
        folder.mkdir()
        try:
            expect = case.write(folder)
        except Exception:  # noqa: BLE001 - a broken writer fails its own case only
            outcomes[case_id] = {"status": "build-error", "why": traceback.format_exc()}
            continue
        expects[case_id] = expect
        job = {"id": case_id, "path": str(expect.path), "folder": str(folder), "loader": case.loader}
        (heavy if case.heavy else light).append(job)
    batches = [[job] for job in heavy] + [light[k::LIGHT_BATCHES] for k in range(LIGHT_BATCHES)]
    env = _child_env()
    with ThreadPoolExecutor(WORKERS) as pool:
        for result in pool.map(lambda jobs: _run_jobs(jobs, warmup, env), [b for b in batches if b]):
            outcomes.update(result)
    return {case_id: (expects.get(case_id), outcomes.get(case_id, {"status": "died", "why": "no outcome"}))
            for case_id in set(expects) | set(outcomes)}


def _describe(outcome: dict) -> str:
    if outcome["status"] == "raised":
        return f"raised {outcome['class']}: {outcome['message'][:600]}\n{outcome.get('traceback', '')}"
    if outcome["status"] == "ok":
        warned = [w["message"][:300] for w in outcome["warnings"]]
        return f"loaded ({outcome['shapes']} Shape3Ds, {outcome['nodes']} nodes), warnings: {warned}"
    return f"{outcome['status']}: {outcome.get('why', '')}\n{outcome.get('stderr', '')[-2500:]}"


def _without_names(text: str, expect: hostile.Expect) -> str:
    """``text`` without the file's path, folder, name and case folder name (a reason must not match those)."""
    folder = expect.path.parent
    for part in (str(expect.path), os.path.realpath(expect.path), str(folder), os.path.realpath(folder),
                 expect.path.name, expect.name or "", folder.name):
        if part:
            text = text.replace(part, "<file>")
    return text


def check_outcome(expect: hostile.Expect, outcome: dict) -> None:
    """Assert that ``outcome`` (a runner record) keeps the promise for ``expect`` (see the module doc)."""
    assert outcome["status"] in ("ok", "raised"), _describe(outcome)
    name = expect.name or expect.path.name
    assert outcome["seconds"] < TIMEOUT_S, f"took {outcome['seconds']:.1f} s; {_describe(outcome)}"
    assert not outcome["events"], f"network / process events: {outcome['events']}; {_describe(outcome)}"
    sentinels = {os.path.realpath(s) for s in expect.sentinels}
    read = sentinels & set(outcome["opened"]) | sentinels & set(outcome["opened_outside"])
    assert not read, f"opened the sentinel(s) outside the model's folder {sorted(read)}; {_describe(outcome)}"
    assert not outcome["opened_outside"], f"opened outside the model's folder: {outcome['opened_outside']}"
    allowed = expect.expected if isinstance(expect.expected, tuple) else (expect.expected,)
    classes = [e for e in allowed if isinstance(e, type)]
    if outcome["status"] == "raised":
        assert any(_qualname(c) in outcome["mro"] for c in classes), (
            f"expected {' or '.join(e if isinstance(e, str) else e.__name__ for e in allowed)}; {_describe(outcome)}"
        )
        message = outcome["message"]
        assert name in message, f"the message does not name the file {name!r}: {message[:600]!r}"
        assert re.search(expect.reason, _without_names(message, expect), re.IGNORECASE), (
            f"the message does not give the reason /{expect.reason}/: {message[:600]!r}"
        )
        return
    assert hostile.OK in allowed or hostile.WARNING in allowed, (
        f"expected {' or '.join(c.__name__ for c in classes)}, but it {_describe(outcome)}"
    )
    assert outcome["shapes"] >= expect.min_shapes, f"the geometry did not load: {_describe(outcome)}"
    if hostile.OK not in allowed:  # a LoaderWarning naming the file and the skipped part is required
        loader_warnings = [w["message"] for w in outcome["warnings"] if w["loader_warning"]]
        assert any(name in m and re.search(expect.reason, _without_names(m, expect), re.IGNORECASE)
                   for m in loader_warnings), (
            f"no LoaderWarning naming {name!r} and matching /{expect.reason}/; {_describe(outcome)}"
        )


@pytest.mark.parametrize("case_id", list(CASES))
def test_hostile_file(case_id, hostile_outcomes):
    expect, outcome = hostile_outcomes[case_id]
    if expect is None:
        pytest.fail(f"the case could not be written: {outcome.get('why')}")
    check_outcome(expect, outcome)


def test_every_format_has_cases():
    formats = {c.fmt for c in CASES.values()}
    assert {"glb", "gltf", "obj", "ply-ascii", "ply-binary", "stl-ascii", "stl-binary", "off"} <= formats


def test_the_runner_sees_reads_sockets_memory_crashes_and_hangs(tmp_path):
    """The harness itself: an open outside the folder, a socket, a MemoryError, a crash and a hang are all seen,
    and the jobs after a crash or a hang still run."""
    folder, elsewhere = tmp_path / "model", tmp_path / "secret.bin"
    folder.mkdir()
    elsewhere.write_bytes(b"secret")
    (folder / "inside.bin").write_bytes(b"inside")
    job = lambda name, loader, path=elsewhere: {"id": name, "path": str(path), "folder": str(folder), "loader": loader}
    jobs = [job("read", "selftest-read"), job("read-inside", "selftest-read", folder / "inside.bin"),
            job("socket", "selftest-socket"), job("memory", "selftest-memory"), job("crash", "selftest-crash"),
            job("hang", "selftest-hang"), job("after", "selftest-read")]
    out = _run_jobs(jobs, [], _child_env(), timeout=1.0)
    assert out["read"]["opened_outside"] == [os.path.realpath(elsewhere)]
    assert out["read-inside"]["status"] == "ok" and out["read-inside"]["opened_outside"] == []
    assert [e[0] for e in out["socket"]["events"]][:1] == ["socket.__new__"]
    assert out["memory"]["status"] == "raised" and out["memory"]["class"] == "builtins.MemoryError"
    assert out["crash"]["status"] == "died" and "died" in out["crash"]["why"]
    assert out["hang"]["status"] == "died" and "watchdog" in out["hang"]["why"]
    assert out["after"]["status"] == "ok" and out["after"]["opened_outside"] == [os.path.realpath(elsewhere)]
