"""AlphaBatch: many Alphas at one time, bit-identical to Alpha.value()/finished(); alpha_epoch().

The batch is held against the real Java3D 1.5.2 values of
``tests/data/java3d_alpha/alpha.json`` (as ``test_alpha.py`` holds the scalar
Alpha) and against the scalar Alpha over thousands of random parameter sets and
times, every value compared bit for bit (NaN included).
"""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from scenegraph.behaviors import Alpha, ManualClock
from scenegraph.behaviors import _alpha_math as m
from scenegraph.behaviors._alpha_batch import AlphaBatch, _long_to_float, _mfmod
from scenegraph.behaviors.alpha import alpha_epoch
from test_alpha import _replay  # how the Java3D dump's cases are rebuilt (tests/behaviors/test_alpha.py)

DATA = Path(__file__).resolve().parents[1] / "data" / "java3d_alpha" / "alpha.json"
INC, DEC = Alpha.INCREASING_ENABLE, Alpha.DECREASING_ENABLE
LONG_MIN, LONG_MAX = m.LONG_MIN, m.LONG_MAX


def _bits(values) -> np.ndarray:
    return np.asarray(values, dtype=np.float32).view(np.uint32)


def _cases():
    return json.loads(DATA.read_text())["cases"]


def _scalar_values(alphas, now):
    """What ``alpha.value()`` gives for each Alpha when its clock reads ``now``."""
    return _bits([a.value(a.get_pause_time() if a.is_paused() else now) for a in alphas])


def _scalar_finished(alphas, now, clock):
    clock.set_time(now)
    return np.array([a.finished() for a in alphas], dtype=bool)


# -- the real Java3D ------------------------------------------------------------------------------
@pytest.mark.parametrize("case", _cases(), ids=lambda c: c["name"])
def test_batch_bit_identical_to_java3d(case):
    alpha = _replay(case["ops"])
    bits = case["bits"]
    expected = np.array([int(bits[i:i + 8], 16) for i in range(0, len(bits), 8)], dtype=np.uint32)
    times = case["times"]
    if alpha.is_paused():
        # value() of a paused alpha is its value at the pause time, whatever the clock shows
        batch = AlphaBatch([alpha, alpha])
        for now in (times[0], 0, times[-1]):
            assert (batch.values(now).view(np.uint32) == int(case["paused_value"], 16)).all()
            assert (batch.finished(now) == case["paused_finished"]).all()
        return
    batch = AlphaBatch([alpha])
    got = np.array([batch.values(t)[0] for t in times], dtype=np.float32).view(np.uint32)
    mismatched = [(t, hex(e), hex(g)) for t, e, g in zip(times, expected, got) if e != g]
    assert not mismatched, f"{len(mismatched)} of {len(expected)} differ, first: {mismatched[:5]}"
    finished = "".join("1" if batch.finished(t)[0] else "0" for t in times if t > 0)
    assert finished == case["finished"]


def test_all_java3d_cases_in_one_batch():
    """All the cases side by side (many groups, start times, a paused lane) at each of the dump's times."""
    cases = _cases()
    alphas = [_replay(c["ops"]) for c in cases]
    batch = AlphaBatch(alphas + alphas[::-1])
    times = sorted({t for c in cases for t in c["times"]})[::7]
    for t in times:
        expected = np.concatenate([_scalar_values(alphas, t), _scalar_values(alphas[::-1], t)])
        assert np.array_equal(batch.values(t).view(np.uint32), expected), t


# -- the long -> float conversion --------------------------------------------------------------------
def test_long_to_float_rounds_once():
    rng = np.random.default_rng(7)
    xs = [0, 1, -1, LONG_MIN, LONG_MAX, LONG_MIN + 1, (1 << 24) + 1, (1 << 24) + 3, -(1 << 24) - 1,
          (1 << 53) + 1, (1 << 53) - 1, (1 << 62) + (1 << 38) + 1]
    for shift in range(1, 40):                        # exact ties and near-ties above 2**24
        for q in ((1 << 23) + 0, (1 << 23) + 1, (1 << 24) - 1):
            base = q << shift
            half = 1 << (shift - 1)
            for x in (base + half, base + half - 1, base + half + 1, base + 1):
                if x <= LONG_MAX:
                    xs += [x, -x]
    for e in range(64):
        xs += [int(v) >> e for v in rng.integers(LONG_MIN, LONG_MAX, size=200, dtype=np.int64)]
    expected = _bits([m.long_to_float(x) for x in xs])
    assert np.array_equal(_long_to_float(np.array(xs, dtype=np.int64)).view(np.uint32), expected)


def test_mfmod_matches_scalar_on_special_floats():
    """-0.0, NaN, infinities, quotients beyond the int range, negative divisors: as Java's (int) cast."""
    special = [0.0, -0.0, np.nan, -np.nan, np.inf, -np.inf, 1.0, -1.0, 0.5, -0.5, 3.0e9, -3.0e9,
               2147483520.0, 2147483648.0, -2147483648.0, 1e-45, -1e-45, 3.4e38, -3.4e38, 7.25, -0.001]
    rng = np.random.default_rng(3)
    randoms = list(rng.standard_normal(60) * 10.0 ** rng.integers(-6, 12, 60))
    values = np.array(special + randoms, dtype=np.float32)
    a, b = (x.ravel() for x in np.meshgrid(values, values))
    tb = np.where(b < 0, -b, b)
    with np.errstate(all="ignore"):
        expected = _bits([m.mfmod(x, y) for x, y in zip(a, b)])
        assert np.array_equal(_mfmod(a, b, tb).view(np.uint32), expected)


# -- randomized cross-check against the scalar Alpha -------------------------------------------------
def _duration(rng) -> int:
    kind = rng.integers(0, 10)
    if kind <= 2:
        return 0
    if kind <= 5:
        return int(rng.integers(1, 5000))
    if kind == 6:
        return int(rng.integers(1, 40))
    if kind == 7:
        return -int(rng.integers(1, 3000))
    if kind == 8:
        return int(rng.integers(1, 1 << 40)) * int(rng.choice([1, -1]))
    return int(rng.integers(LONG_MIN, LONG_MAX, dtype=np.int64))


def _random_alpha(rng) -> Alpha:
    loop = int(rng.choice([-1, -1, -1, 0, 1, 2, 3, 10, 1000, -5, m.INT_MAX, m.INT_MIN]))
    mode = int(rng.choice([1, 1, 2, 3, 3, 0, 7, 5, 6, -1, 4, m.INT_MIN]))
    args = [loop, mode] + [_duration(rng) for _ in range(8)]
    # ramps: often zero, sometimes above half the duration (clamped), sometimes negative
    for i, d in ((5, args[4]), (8, args[7])):
        k = rng.integers(0, 4)
        if k <= 1:
            args[i] = 0
        elif k == 2:
            args[i] = int(rng.integers(0, min(2 * abs(d) + 2, LONG_MAX)))
    kind = rng.integers(0, 8)
    if kind == 0:
        alpha = Alpha(loop, max(_duration(rng), 0))
    elif kind == 1:
        alpha = Alpha(*(args[:1] + args[2:7]))
    elif kind == 2:
        alpha = Alpha()
        for setter, value in zip(("setMode", "setIncreasingAlphaRampDuration", "setIncreasingAlphaDuration",
                                  "setAlphaAtOneDuration", "setDecreasingAlphaRampDuration",
                                  "setDecreasingAlphaDuration", "setAlphaAtZeroDuration",
                                  "setTriggerTime", "setPhaseDelayDuration", "setLoopCount"),
                                 (mode, args[5], args[4], args[6], args[8], args[7], args[9], args[2],
                                  args[3], loop)):
            getattr(alpha, setter)(value)
    else:
        alpha = Alpha(*args)
    k = rng.integers(0, 5)
    if k == 1:
        alpha.set_start_time(int(rng.integers(-100000, 100000)))
    elif k == 2:
        alpha.set_start_time(int(rng.integers(LONG_MIN, LONG_MAX, dtype=np.int64)))
    elif k == 3:
        alpha.set_start_time(int(rng.choice([0, 1000, 5000])))
    if rng.integers(0, 6) == 0:
        alpha.pause(int(rng.integers(1, 1 << 20)) if rng.integers(0, 2) else
                    int(rng.integers(1, LONG_MAX, dtype=np.int64)))
        if rng.integers(0, 3) == 0:
            alpha.resume(int(rng.integers(1, 1 << 21)))
    return alpha


def _random_times(rng, alphas) -> list[int]:
    times = [0, 1, -1, LONG_MIN, LONG_MAX, 1 << 24, (1 << 24) + 1, 1 << 34, (1 << 34) + 1, 1 << 62,
             -(1 << 62)]
    times += [int(t) for t in rng.integers(-5000, 30000, size=40)]
    times += [int(t) for t in rng.integers(LONG_MIN, LONG_MAX, size=10, dtype=np.int64)]
    times += [int(t) for t in rng.integers(-(1 << 45), 1 << 45, size=10)]
    for a in rng.choice(len(alphas), size=10):          # near the start, the trigger, the stop time
        alpha = alphas[int(a)]
        s = alpha.get_start_time()
        for offset in (0, 1, -1, alpha.get_trigger_time() + alpha.get_phase_delay_duration(),
                       m.float_to_long(alpha._stop_time * m.THOUSAND)):
            times.append(m.wrap_long(s + offset))
    return times


@pytest.mark.parametrize("seed", range(6))
def test_random_batches_match_scalar_alpha(seed):
    rng = np.random.default_rng(seed)
    alphas = [_random_alpha(rng) for _ in range(500)]
    alphas += [alphas[int(i)] for i in rng.choice(len(alphas), size=100)]   # shared Alpha objects
    clock = ManualClock()
    for a in alphas:
        a._set_clock(clock)
    batch = AlphaBatch(alphas)
    for now in sorted(_random_times(rng, alphas)):   # the clock only runs forward
        assert np.array_equal(batch.values(now).view(np.uint32), _scalar_values(alphas, now)), now
        if 0 <= now <= 1 << 52:       # value() and finished() without a time read the clock
            clock.set_time(now)
            assert np.array_equal(batch.values(now).view(np.uint32), _bits([a.value() for a in alphas]))
            assert np.array_equal(batch.finished(now), _scalar_finished(alphas, now, clock)), now
        else:                         # a time the clock cannot show: finished() by its definition
            expected = np.array([a._loop_count != -1 and m.long_to_float(m.wrap_long(
                (a.get_pause_time() if a.is_paused() else now) - a.get_start_time())) * m.MS > a._stop_time
                for a in alphas], dtype=bool)
            assert np.array_equal(batch.finished(now), expected), now


@pytest.mark.parametrize("seed", range(4))
def test_random_single_case_batches(seed):
    """Batches of one case only (the fast paths: one group, one shared start, scalar elapsed time)."""
    rng = np.random.default_rng(100 + seed)
    for mode, ramps in ((INC, False), (INC, True), (DEC, False), (DEC, True), (INC | DEC, False),
                        (INC | DEC, True), (0, False)):
        alphas = []
        for _ in range(200):
            inc, dec = (int(rng.integers(0, 5000)) for _ in range(2))
            ir, dr = (int(rng.integers(1, 3000)) if ramps else 0 for _ in range(2))
            alphas.append(Alpha(int(rng.choice([-1, -1, 2, 5])), mode, int(rng.integers(0, 500)),
                                int(rng.integers(0, 500)), inc, ir, int(rng.integers(0, 800)), dec, dr,
                                int(rng.integers(0, 800))))
        shared = int(rng.integers(0, 10000))
        for a in alphas:
            a.set_start_time(shared)
        mixed = [Alpha(a.loop_count, a.mode, a.trigger_time, a.phase_delay_duration,
                       a.increasing_alpha_duration, a.increasing_alpha_ramp_duration,
                       a.alpha_at_one_duration, a.decreasing_alpha_duration,
                       a.decreasing_alpha_ramp_duration, a.alpha_at_zero_duration) for a in alphas[:50]]
        mixed[0].pause(12345)
        for group in (alphas, alphas + mixed):
            batch = AlphaBatch(group)
            for now in [int(t) for t in rng.integers(-1000, 60000, size=60)] + [LONG_MAX, LONG_MIN]:
                assert np.array_equal(batch.values(now).view(np.uint32), _scalar_values(group, now)), now


def test_nan_values_are_bit_identical():
    """A zero increasing duration with an at-one duration: 0/0 at the period boundaries (NaN), as Java3D."""
    alphas = [Alpha(-1, INC, 0, 0, 0, 0, 1000, 0, 0, 0), Alpha(-1, DEC, 0, 0, 0, 0, 0, 0, 0, 1000),
              Alpha(2, INC | DEC, 0, 0, 0, 0, 500, 1000, 0, 500), Alpha(1, INC, 0, 0, 0, 0, 0, 0, 0, 0)]
    batch = AlphaBatch(alphas)
    seen_nan = False
    for now in list(range(-10, 5000, 250)) + list(range(0, 5000, 500)):
        got = batch.values(now)
        seen_nan |= bool(np.isnan(got).any())
        assert np.array_equal(got.view(np.uint32), _scalar_values(alphas, now)), now
    assert seen_nan


def test_empty_and_paused_only_batches():
    assert AlphaBatch([]).values(100).shape == (0,)
    assert AlphaBatch([]).finished(100).dtype == bool
    alpha = Alpha(3, 1000)
    alpha.pause(1500)
    batch = AlphaBatch([alpha])
    assert batch.values(99999)[0] == np.float32(0.5) and not batch.finished(99999)[0]
    assert batch.values(0).dtype == np.float32


def test_snapshot_is_taken_at_construction():
    alpha = Alpha(-1, 4000)
    batch = AlphaBatch([alpha])
    alpha.set_increasing_alpha_duration(2000)
    assert batch.values(1000)[0] == np.float32(0.25)
    assert AlphaBatch([alpha]).values(1000)[0] == np.float32(0.5)


# -- alpha_epoch -------------------------------------------------------------------------------------
@pytest.mark.parametrize("call", [
    lambda a: a.set_start_time(5),
    lambda a: a.setStartTime(6),
    lambda a: a.set_loop_count(3),
    lambda a: a.set_mode(3),
    lambda a: a.set_trigger_time(10),
    lambda a: a.set_phase_delay_duration(10),
    lambda a: a.set_increasing_alpha_duration(10),
    lambda a: a.set_increasing_alpha_ramp_duration(10),
    lambda a: a.set_alpha_at_one_duration(10),
    lambda a: a.set_decreasing_alpha_duration(10),
    lambda a: a.set_decreasing_alpha_ramp_duration(10),
    lambda a: a.set_alpha_at_zero_duration(10),
    lambda a: a.setAlphaAtZeroDuration(11),
    lambda a: setattr(a, "loop_count", 4),
    lambda a: a.pause(100),
    lambda a: a.pause(),
    lambda a: (a.pause(100), alpha_epoch(), a.resume(200))[1],
    lambda a: a._set_clock(ManualClock()),
    lambda a: a._set_clock(None),
])
def test_epoch_moves_on_every_mutation(call):
    alpha = Alpha(-1, INC | DEC, 0, 0, 1000, 100, 0, 1000, 100, 0)
    before = alpha_epoch()
    result = call(alpha)
    if isinstance(result, int):          # pause then resume: the resume moves it too
        assert alpha_epoch() != result
    assert alpha_epoch() != before


def test_epoch_stays_on_reads_and_new_alphas():
    """Reads change nothing; a new Alpha (or a copy) is in no batch yet, so making one moves nothing."""
    alpha = Alpha(2, 1000)
    before = alpha_epoch()
    Alpha(1, INC | DEC, 0, 0, 100, 10, 0, 100, 10, 0)
    alpha.clone_node_component(True)
    alpha.value(500)
    alpha.value()
    alpha.finished()
    alpha.get_start_time()
    alpha.is_paused()
    AlphaBatch([alpha]).values(10)
    assert alpha_epoch() == before
