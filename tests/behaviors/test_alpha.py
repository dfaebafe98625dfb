"""Alpha: bit-exact float32 values of Java3D's Alpha, getters, setters, pause/resume, errors.

``tests/data/java3d_alpha/alpha.json`` holds values produced by the real
Java3D 1.5.2 (``tools/java3d_dump/DumpAlpha.java``); every value is compared
bit for bit.  The hand-listed vectors were produced by running Java3D's
``Alpha.java``.
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from scenegraph.behaviors import Alpha, ManualClock, default_alpha_clock
from scenegraph.exceptions import IllegalArgumentException

DATA = Path(__file__).resolve().parents[1] / "data" / "java3d_alpha" / "alpha.json"
INC, DEC = Alpha.INCREASING_ENABLE, Alpha.DECREASING_ENABLE

# (constructor arguments, {t: expected value})
VECTORS = [
    ((-1, 4000), {0: 0.0, 1: 2.4986267e-4, 500: 0.125, 1000: 0.25, 2000: 0.5, 3999: 0.99975014,
                  4000: 0.0, 5000: 0.25, 8000: 0.0}),
    ((1, 4000), {3999: 0.99975014, 4000: 1.0, 20000: 1.0}),
    ((2, INC, 1000, 500, 2000, 500, 1000, 0, 0, 0),
     {0: 0.0, 1000: 0.0, 1500: 0.0, 2000: 0.16666667, 3000: 0.8333333, 3999: 1.0, 5000: 0.16666667,
      7499: 1.0, 7500: 1.0, 20000: 1.0}),
    ((-1, INC | DEC, 0, 0, 2000, 0, 1000, 2000, 0, 1000),
     {1: 4.9972534e-4, 500: 0.25, 1000: 0.5, 2000: 1.0, 3000: 1.0, 3999: 0.5004997, 4000: 0.5,
      4001: 0.49950027, 5000: 0.0, 7999: 0.9995003, 8000: 1.0, 12000: 0.0, 16000: 0.5}),
    ((-1, INC | DEC, 0, 0, 2000, 1000, 0, 2000, 1000, 0),
     {1: 4.9945083e-7, 500: 0.125, 1000: 0.5, 2000: 1.0, 3000: 0.5, 3999: 4.7683716e-7, 4000: 0.0}),
    ((-1, INC | DEC, 0, 0, 2000, 500, 0, 2000, 0, 0),
     {1: 6.6593446e-7, 500: 0.16666667, 1000: 0.5, 2000: 1.0, 3000: 0.5, 3999: 4.9728155e-4}),
    ((1, DEC, 0, 0, 0, 0, 0, 4000, 0, 0),
     {0: 1.0, 1: 0.99975014, 1000: 0.75, 3999: 2.4986267e-4, 4000: 0.0, 20000: 0.0}),
    ((-1, DEC, 0, 0, 0, 0, 0, 4000, 1000, 1000),
     {0: 1.0, 1: 0.9999998, 500: 0.9583333, 1000: 0.8333333, 2000: 0.5, 3000: 0.16666669, 4000: 0.0,
      5000: 1.0, 7999: 0.16699976, 12000: 0.5}),
    ((1, INC | DEC, 0, 0, 1000, 0, 1000, 1000, 0, 1000), {500: 0.5, 1000: 1.0, 2000: 1.0, 3000: 0.0,
                                                         4000: 0.0, 9000: 0.0}),
    ((-1, INC, 0, 0, 4000, 3000, 0, 0, 0, 0),
     {1: 1.2486271e-7, 500: 0.03125, 1000: 0.125, 2000: 0.5, 3000: 0.875, 3999: 0.9999999}),
    ((-1, 0, 0, 0, 1000, 0, 0, 1000, 0, 0), {0: 0.0, 1: 0.0, 500: 0.0, 1500: 0.0, 10**9: 0.0}),
]


@pytest.mark.parametrize("args, expected", VECTORS, ids=[str(a) for a, _ in VECTORS])
def test_java3d_vectors(args, expected):
    alpha = Alpha(*args)
    for t, value in expected.items():
        got = alpha.value(t)
        assert isinstance(got, np.float32)
        assert np.float32(value) == got, (args, t, got)


def _replay(ops: str) -> Alpha:
    alpha = None
    for op in ops.split(";"):
        name, *numbers = op.strip().split(" ")
        numbers = [int(n) for n in numbers]
        if name == "new":
            alpha = Alpha(*numbers)
        else:
            getattr(alpha, name)(*numbers)         # the Java spelling (setLoopCount, pause ...)
    return alpha


def _cases():
    return json.loads(DATA.read_text())["cases"]


def test_dump_is_java3d_1_5_2():
    data = json.loads(DATA.read_text())
    assert data["java3d_version"].startswith("1.5.2")
    assert 40 <= len(data["cases"])
    assert 20000 <= sum(len(c["times"]) for c in data["cases"]) <= 60000


@pytest.mark.parametrize("case", _cases(), ids=lambda c: c["name"])
def test_values_bit_identical_to_java3d(case):
    alpha = _replay(case["ops"])
    bits = case["bits"]
    expected = np.array([int(bits[i:i + 8], 16) for i in range(0, len(bits), 8)], dtype=np.uint32)
    assert len(expected) == len(case["times"])
    got = np.array([alpha.value(t) for t in case["times"]], dtype=np.float32).view(np.uint32)
    mismatched = [(t, hex(e), hex(g)) for t, e, g in zip(case["times"], expected, got) if e != g]
    assert not mismatched, f"{len(mismatched)} of {len(expected)} differ, first: {mismatched[:5]}"


@pytest.mark.parametrize("case", _cases(), ids=lambda c: c["name"])
def test_getters_and_finished_match_java3d(case):
    alpha = _replay(case["ops"])
    for getter, expected in case["getters"].items():
        assert getattr(alpha, getter)() == expected, getter
    if alpha.isPaused():
        assert alpha.value().view(np.uint32) == int(case["paused_value"], 16)
        assert alpha.finished() == case["paused_finished"]
        return
    finished = "".join(
        "1" if _finished_at(alpha, t) else "0" for t in case["times"] if t > 0
    )
    assert finished == case["finished"]


def _finished_at(alpha: Alpha, t: int) -> bool:
    alpha.pause(t)
    try:
        return alpha.finished()
    finally:
        alpha.resume(t)


def test_defaults_and_both_spellings():
    alpha = Alpha()
    assert (alpha.getLoopCount(), alpha.getMode(), alpha.getIncreasingAlphaDuration()) == (-1, INC, 1000)
    assert alpha.get_start_time() == alpha.getStartTime() == 0
    for getter in ("trigger_time", "phase_delay_duration", "increasing_alpha_ramp_duration",
                   "alpha_at_one_duration", "decreasing_alpha_duration", "decreasing_alpha_ramp_duration",
                   "alpha_at_zero_duration", "pause_time"):
        assert getattr(alpha, "get_" + getter)() == 0
    assert not alpha.is_paused() and not alpha.finished()
    assert (Alpha.INCREASING_ENABLE, Alpha.DECREASING_ENABLE) == (1, 2)


def test_keywords_equal_the_positional_constructors():
    both = (3, INC | DEC, 100, 50, 1200, 300, 400, 900, 200, 100)
    keywords = Alpha(loop_count=3, mode=INC | DEC, trigger_time=100, phase_delay_duration=50,
                     increasing_alpha_duration=1200, increasing_alpha_ramp_duration=300,
                     alpha_at_one_duration=400, decreasing_alpha_duration=900,
                     decreasing_alpha_ramp_duration=200, alpha_at_zero_duration=100)
    mixed = Alpha(-1, 2500, trigger_time=0)
    for t in range(-10, 9000, 37):
        assert Alpha(*both).value(t) == keywords.value(t)
        assert Alpha(-1, 2500).value(t) == mixed.value(t)
    assert Alpha(2, 4000).value(8000) == Alpha(loop_count=2, increasing_alpha_duration=4000).value(8000) == 1


def test_setters_properties_and_clamped_ramp():
    alpha = Alpha(-1, INC | DEC, 0, 0, 1000, 0, 0, 1000, 0, 0)
    alpha.increasing_alpha_ramp_duration = 800          # clamped to 500 inside, returned as set
    assert alpha.increasing_alpha_ramp_duration == alpha.getIncreasingAlphaRampDuration() == 800
    assert alpha.value(500) == Alpha(-1, INC | DEC, 0, 0, 1000, 500, 0, 1000, 0, 0).value(500)
    alpha.setLoopCount(1)
    assert alpha.value(2000) == 0 and alpha.loop_count == 1
    alpha.set_trigger_time(1001)
    assert alpha.get_trigger_time() == 1001 and alpha.trigger_time == 1001
    alpha.mode = DEC
    assert alpha.getMode() == DEC and alpha.value(0) == 1


def test_time_conversions():
    alpha = Alpha(-1, 4000)
    assert alpha.value(1000.9) == alpha.value(1000)           # floats are floored to whole ms
    assert alpha.value(np.int64(2000)) == np.float32(0.5)
    alpha.set_start_time(1000.5)
    assert alpha.get_start_time() == 1000 and alpha.value(2000) == np.float32(0.25)
    assert alpha.value(-(1 << 62)) == 0                        # a long difference, rounded once to float


def test_value_without_time_reads_the_default_clock_or_the_set_one():
    clock = default_alpha_clock()
    assert isinstance(clock, ManualClock)
    alpha = Alpha(-1, 4000)
    assert alpha.value() == alpha.value(int(clock.current_time_millis()))
    own = ManualClock()
    alpha._set_clock(own)
    own.advance(1000)
    assert alpha.value() == np.float32(0.25)
    alpha._set_clock(None)
    assert alpha.value() == alpha.value(int(clock.current_time_millis()))
    with pytest.raises(TypeError, match="Clock"):
        alpha._set_clock("clock")


def test_pause_and_resume():
    alpha = Alpha(-1, 4000)
    clock = ManualClock()
    alpha._set_clock(clock)
    clock.set_time(1000)
    alpha.pause()
    assert alpha.isPaused() and alpha.getPauseTime() == 1000
    clock.set_time(3000)
    assert alpha.value() == np.float32(0.25)                 # frozen at the pause time
    alpha.resume()                                            # start moves by 3000 - 1000
    assert not alpha.is_paused() and alpha.get_pause_time() == 0 and alpha.get_start_time() == 2000
    assert alpha.value() == np.float32(0.25)
    alpha.resume(5000)                                        # not paused: nothing happens
    assert alpha.get_start_time() == 2000
    alpha.pause(5000)
    assert alpha.value() == np.float32(0.75)                 # 3000 ms after the start
    alpha.pause(7000)                                         # pausing again moves the pause time
    assert alpha.get_pause_time() == 7000


def test_pause_at_clock_start_is_allowed_without_a_time():
    alpha = Alpha(1, 1000)
    alpha._set_clock(ManualClock())
    alpha.pause()
    assert alpha.is_paused() and alpha.get_pause_time() == 0 and alpha.value() == 0


def test_finished():
    alpha = Alpha(1, 1000)
    clock = ManualClock()
    alpha._set_clock(clock)
    clock.set_time(1000)
    assert not alpha.finished()                                # strictly after stopTime
    clock.set_time(1001)
    assert alpha.finished()
    assert not Alpha(-1, 1000).finished()


@pytest.mark.parametrize("call", ["pause", "resume"])
@pytest.mark.parametrize("time", [0, -5, 0.5])
def test_pause_resume_reject_time_not_positive(call, time):
    alpha = Alpha()
    alpha.pause(10)
    with pytest.raises(IllegalArgumentException, match="^Alpha: time <= 0$"):
        getattr(alpha, call)(time)


@pytest.mark.parametrize(
    "args, kwargs, error, message",
    [
        ((1,), {}, TypeError, "0, 2, 6 or 10 positional"),
        ((1, 2, 3), {}, TypeError, "got 3"),
        ((), {"loops": 2}, TypeError, "unknown parameter 'loops'"),
        ((-1, 1000), {"loop_count": 2}, TypeError, "given twice"),
        ((-1, 1000.5), {}, TypeError, "increasingAlphaDuration: expects a Java long"),
        ((-1, "1000"), {}, TypeError, "expects a Java long"),
        ((True, 1000), {}, TypeError, "loopCount: expects a Java int, got bool"),
        ((1 << 31, 1000), {}, IllegalArgumentException, "outside the range of a Java int"),
        ((-1, 1 << 63), {}, IllegalArgumentException, "outside the range of a Java long"),
    ],
)
def test_constructor_errors(args, kwargs, error, message):
    with pytest.raises(error, match=message):
        Alpha(*args, **kwargs)


def test_setter_and_time_errors():
    alpha = Alpha()
    with pytest.raises(TypeError, match="Alpha.setMode: expects a Java int"):
        alpha.setMode(1.5)
    with pytest.raises(IllegalArgumentException, match="Alpha.value: a time must be finite"):
        alpha.value(float("nan"))
    with pytest.raises(TypeError, match="Alpha.setStartTime"):
        alpha.setStartTime(None)
    assert Alpha(-1, 1000.0).getIncreasingAlphaDuration() == 1000    # an integral float is a long


def test_clone_node_component_copies_the_state_not_the_clock():
    alpha = Alpha(2, INC | DEC, 10, 20, 300, 100, 40, 500, 600, 70)
    alpha.set_start_time(123)
    alpha._set_clock(ManualClock())
    copy = alpha.cloneNodeComponent(False)
    assert copy is not alpha and copy._clock is None
    for t in range(0, 3000, 13):
        assert copy.value(t) == alpha.value(t)
    assert copy.getDecreasingAlphaRampDuration() == 600 and copy.getStartTime() == 123
