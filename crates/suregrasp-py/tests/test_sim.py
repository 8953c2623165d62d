"""``simulate`` and ``validate`` (the physics engine, built in by default: the ``sim`` feature)
answer as the CLI's commands of the same names, apart from wall-clock times."""

from __future__ import annotations

import json
import math

import pytest

import suregrasp
from _support import PARTS_DIR, load

pytestmark = pytest.mark.skipif(not suregrasp.HAS_SIM, reason="built without the physics simulation")

MOVES = [
    ("push", 230.0, 45.0, None),
    ("push", 10.0, 90.0, None),
    ("squeeze", 10.0, 90.0, None),
    ("offset", 350.0, 80.0, 2.5),
    ("offset2", -170.0, 100.0, None),
    ("push-grasp", 173.3, 90.0, None),
]


def _without(d, *keys):
    return {k: v for k, v in d.items() if k not in keys}


@pytest.mark.parametrize("motion,phi,delta,delay", MOVES)
def test_simulate_answers_as_the_cli(run_cli, motion, phi, delta, delay):
    path = PARTS_DIR / "triangle.json"
    args = ["--motion", motion, "--phi", phi, "--delta", delta] + (["--delay", delay] if delay is not None else [])
    _, line, _ = run_cli.run("simulate", path, *args, "--table-mu", "0.5")
    part, _ = load(path)
    got = suregrasp.simulate(part, motion, phi, delta, delay=delay, table_mu=0.5)
    expected = json.loads(line)
    assert _without(got, "wall_ms") == _without(expected, "wall_ms")
    assert got["wall_ms"] > 0
    # The prediction is the query answer.
    assert got["prediction"] == part.analyse().query(phi, delta, motion).to_dict()


def test_simulate_uses_the_lowest_friction_of_an_interval_and_says_so():
    part = suregrasp.Part([[0, 0], [10, 0], [3, 2.5]], (2.6, 1.0), mu=(0.2, 0.4), name="triangle")
    with pytest.warns(UserWarning, match="uses one friction coefficient; using the part's lowest, mu 0.2"):
        r = suregrasp.simulate(part, "push", 230, 45)
    assert r["mu"] == 0.2
    assert suregrasp.simulate(part, "push", 230, 45, mu=0.3)["mu"] == 0.3


def test_validate_reports_as_the_cli(run_cli, tmp_path):
    path = PARTS_DIR / "square.json"
    out = tmp_path / "v.json"
    run_cli.run("validate", path, "--samples", 3, "--seed", 7, "--jobs", 2, "--json", out)
    part, _ = load(path)
    got = suregrasp.validate(part, samples=3, seed=7, jobs=2)
    expected = json.loads(out.read_text())
    assert _without(got, "timing") == _without(expected, "timing")
    assert got["timing"]["moves"] == expected["timing"]["moves"]
    assert [d["diagram"] for d in got["diagrams"]] == list(suregrasp.KINDS)


def test_validate_under_a_cof_region_reports_as_the_cli(run_cli, tmp_path):
    """``validate(part, cof=r)`` is ``validate --cof-radius r``: the diagrams guaranteed for the
    disk, each move simulated with a COF drawn in it (the same draws from the same seed)."""
    path = PARTS_DIR / "square.json"
    out = tmp_path / "v.json"
    run_cli.run("validate", path, "--samples", 2, "--seed", 5, "--jobs", 2, "--cof-radius", 1.5, "--json", out)
    part, _ = load(path)
    got = suregrasp.validate(part, samples=2, seed=5, jobs=2, cof=1.5)
    expected = json.loads(out.read_text())
    assert _without(got, "timing") == _without(expected, "timing")
    assert got["cof_region"] == {"kind": "disk", "center": [5.0, 5.0], "radius": 1.5}
    cofs = [t["cof"] for d in got["diagrams"] for t in d["trials"]]
    assert cofs and all(math.hypot(x - 5, y - 5) <= 1.5 + 1e-9 for x, y in cofs)
    assert "cof_region" not in suregrasp.validate(part, samples=1, seed=5, jobs=2, cof=0)
