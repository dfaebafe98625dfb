"""Smoke test of benchmarks/bench_compile.py (issue 12): every row at a tiny size, in this process."""

import importlib.util
import math
import sys
from pathlib import Path

import pytest

pytestmark = pytest.mark.gl

BENCH = Path(__file__).resolve().parents[2] / "benchmarks"


def _load():
    if str(BENCH) not in sys.path:
        sys.path.insert(0, str(BENCH))  # the script imports _scenes and bench_loaders from its folder
    spec = importlib.util.spec_from_file_location("bench_compile", BENCH / "bench_compile.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_every_row_tiny():
    bench = _load()
    results = bench.run(list(bench.ROWS), frames=2, size=32, local=True, long_frames=3, scale=20)
    assert [r["row"] for r in results] == list(bench.ROWS)
    for r in results:
        for column in ("naive", "ours", "ours_c", "floor"):
            cell = r["cells"][column]
            assert all(math.isfinite(cell[k]) and cell[k] > 0 for k in ("best", "median")), (r["row"], column)
        assert r["rss"]["peak_mb"] > 0
        assert r["lit"] > 0.01, f"row {r['row']}: the floor drew (almost) nothing"
        for column in ("ours", "ours_c", "naive"):
            assert r["mad"][column] < 2.0, f"row {r['row']}: {column} differs from the floor ({r['mad']})"
        assert "panda" in r["cells"] or "panda" in r["na"]
    assert results[0]["long"]["frames"] == 3
    table = bench.format_table(results)
    assert "targets" in table and len(table.splitlines()) > len(results) + 2
