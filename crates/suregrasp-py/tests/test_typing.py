"""The package is typed (``py.typed``, the extension's stubs): mypy finds no error in it
(skipped without mypy; ``.ci/run`` installs it). User code that reads ``plan.recommended``
must handle ``None`` (a plan may have no move to recommend), as mypy would tell it."""

from __future__ import annotations

import subprocess
import sys

import pytest

from _support import REPO

PY_DIR = REPO / "crates" / "suregrasp-py"


def test_mypy_finds_no_error_in_the_package(tmp_path):
    pytest.importorskip("mypy")
    r = subprocess.run(
        [sys.executable, "-m", "mypy", "--cache-dir", str(tmp_path / "cache"), str(PY_DIR / "python" / "suregrasp")],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert r.returncode == 0, r.stdout + r.stderr
    assert "no issues found" in r.stdout
