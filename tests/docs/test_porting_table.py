"""docs/porting.md's class table is what tools/porting_table.py generates from today's exports."""

import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT / "tools"))

import porting_table  # noqa: E402


def test_committed_porting_table_is_current():
    result = subprocess.run([sys.executable, str(ROOT / "tools" / "porting_table.py"), "--check"],
                            capture_output=True, text=True, cwd=ROOT)
    assert result.returncode == 0, result.stderr


def test_table_marks_exported_classes_done_and_notes_partial_ones():
    text = porting_table.table()
    assert "| `TransformGroup` | done |" in text
    assert "| `ConeSound` | partial | plays nothing" in text
    assert "| `ConfiguredUniverse` | not planned |" in text


def test_every_note_names_a_listed_class():
    listed = {name for names in porting_table.CLASSES.values() for name in names.split()}
    assert set(porting_table.NOTES) <= listed
