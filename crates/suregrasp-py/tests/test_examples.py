"""The notebook-style tour (examples/tour.py) and the README's example run end to end, and the
picture the tour saves is the one the CLI's ``demo`` draws."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from _support import REPO

PY_DIR = REPO / "crates" / "suregrasp-py"


def _run(args, cwd):
    env = {**os.environ, "MPLBACKEND": "Agg"}
    r = subprocess.run([sys.executable, *map(str, args)], cwd=cwd, capture_output=True, text=True, env=env)
    assert r.returncode == 0, r.stderr
    return r.stdout


def test_the_tour_runs_and_saves_the_demos_picture(run_cli, tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "tour"
    stdout = _run([PY_DIR / "examples" / "tour.py", out], tmp_path)
    assert "plan of triangle" in stdout and "recommended:" in stdout
    for name in ("triangle-figure3-squeeze-grasp.svg", "triangle-diagrams.png", "triangle-figure3-plan.json"):
        assert (out / name).stat().st_size > 0, name
    assert (out / "triangle-diagrams.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    run_cli.run("demo", "--out", tmp_path / "demo")
    assert (out / "triangle-figure3-squeeze-grasp.svg").read_text() == (
        tmp_path / "demo" / "triangle-figure3-squeeze-grasp.svg"
    ).read_text()


def test_the_readme_example_prints_the_plan_and_saves_the_picture(tmp_path):
    readme = (PY_DIR / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", readme, re.S)
    assert blocks, "no python example in the README"
    example = blocks[0]
    assert len(example.strip().splitlines()) <= 10, "the README's example is meant to be 10 lines"
    (tmp_path / "example.py").write_text(example)
    stdout = _run(["example.py"], tmp_path)
    assert "plan of triangle" in stdout and "recommended" in stdout
    svg = tmp_path / "triangle-squeeze-grasp.svg"
    assert svg.read_text().startswith("<svg")
