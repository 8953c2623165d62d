"""The Python package answers exactly as the command line: for the shipped parts (and a few more
requests: Brost's Figure 3 uncertainty, untouchable edges, a random part), every diagram file
and the plan file are equal as text and as dicts, every SVG is the same picture, and query
answers are the same lines."""

from __future__ import annotations

import dataclasses
import json
import math
import random
from pathlib import Path

import pytest

import suregrasp
from _support import FIGURE3, FIGURE3_FLAGS, PART_FILES, flags, load, write_part

# (label, Spec keyword arguments) for every part: the nominal request and harder ones.
REQUESTS = [
    ("nominal", {}),
    ("figure3", FIGURE3),
    ("avoid-e2", {"avoid_edges": (2,)}),
    ("interval-avoid", {"mu": (0.2, 0.3), "ori": 10.0, "avoid_edges": (1, 1)}),
    # The COF anywhere within 0.2 of the file's (--cof-radius 0.2).
    ("cof-radius", {"cof": 0.2, "ori": 10.0}),
]


def _random_part_file(dir: Path) -> Path:
    rng = random.Random(15)
    angles = sorted(rng.uniform(0, 2 * math.pi) for _ in range(12))
    vertices = [[round(10 * math.cos(a), 6), round(7 * math.sin(a), 6)] for a in angles]
    return write_part(dir, "random12", {"name": "random12", "vertices": vertices, "cof": [0.3, -0.2], "mu": 0.4})


def _plan_both(run_cli, tmp_path: Path, path: Path, spec: dict):
    out = tmp_path / "out"
    run_cli.run("plan", path, "--out", out, "--json", out / "plan.json", *flags(spec))
    part, file_spec = load(path)
    assert file_spec == suregrasp.Spec()  # the shipped files carry no uncertainty
    return out, part.analyse(**spec).plan()


@pytest.mark.parametrize("label,spec", REQUESTS, ids=[r[0] for r in REQUESTS])
@pytest.mark.parametrize("path", PART_FILES, ids=[p.stem for p in PART_FILES])
def test_plan_and_diagram_files_equal_the_clis(run_cli, tmp_path, path, label, spec):
    out, plan = _plan_both(run_cli, tmp_path, path, spec)
    cli_plan = (out / "plan.json").read_text()
    assert plan.to_json() == cli_plan
    assert plan.to_dict() == json.loads(cli_plan)
    # The objects carry the same values as the document.
    doc = json.loads(cli_plan)
    assert [c.to_dict() for c in plan.ranking] == doc["ranking"]
    assert plan.grasp_types == {g["kind"]: g["candidates"] for g in doc["grasp_types"]}
    if doc["recommended"] is None:
        assert plan.recommended is None
    else:
        assert plan.recommended.to_dict() == doc["recommended"]
        assert plan.recommended.why == doc["recommended"]["why"]
        assert plan.recommended.overall_rank == 1
    for d in plan.diagrams():
        stem = f"{plan.part.name}-{d.kind}"
        text = (out / f"{stem}.json").read_text()
        assert d.to_json() == text, d.kind
        cli_doc = json.loads(text)
        assert d.to_dict() == cli_doc
        assert [r.to_dict() for r in d.regions] == cli_doc["regions"]
        assert [b.to_dict() for b in d.boundaries] == cli_doc["boundaries"]
        assert [f.to_dict() for f in d.avoided_edges] == cli_doc.get("avoided_edges", [])
        assert d.uncertainty == cli_doc.get("uncertainty")
        assert d.to_svg() == (out / f"{stem}.svg").read_text(), d.kind


def test_a_random_part_plans_as_the_cli(run_cli, tmp_path):
    path = _random_part_file(tmp_path)
    for spec in ({}, FIGURE3, {"avoid_edges": (3, 5)}):
        out, plan = _plan_both(run_cli, tmp_path, path, spec)
        assert plan.to_json() == (out / "plan.json").read_text()
        for d in plan.diagrams():
            assert d.to_json() == (out / f"random12-{d.kind}.json").read_text()
            assert d.to_svg() == (out / f"random12-{d.kind}.svg").read_text()


@pytest.mark.parametrize("path", PART_FILES[:1] + PART_FILES[3:4], ids=lambda p: p.stem)
def test_diagram_command_equals_analysis_diagram(run_cli, tmp_path, path):
    """``suregrasp diagram KIND`` (no chosen move, unlike ``plan``) is ``Analysis.diagram``."""
    part, _ = load(path)
    for spec in (FIGURE3, {"avoid_edges": (1,), "delta": 3.0}):
        a = part.analyse(**spec)
        for kind in suregrasp.KINDS:
            svg, js = tmp_path / f"{kind}.svg", tmp_path / f"{kind}.json"
            run_cli.run("diagram", kind, path, "--svg", svg, "--json", js, *flags(spec))
            d = a.diagram(kind)
            assert d.chosen is None
            assert d.to_json() == js.read_text(), kind
            assert d.to_svg() == svg.read_text(), kind


def _moves(rng: random.Random, n: int):
    # Random moves, plus special ones: on the e1 line, delta at and beyond its ends, phi not
    # reduced, negative phi.
    yield from [(0.0, 90.0), (10.0, 0.0), (370.0, 45.0), (-30.0, 120.0), (230.0, 45.0), (100.0, 180.0), (5.0, -1.0)]
    for _ in range(n):
        yield (round(rng.uniform(-360, 720), 3), round(rng.uniform(1, 179), 3))


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.stem)
def test_query_answers_equal_the_clis(run_cli, path):
    part, _ = load(path)
    rng = random.Random(path.stem)
    for spec in ({}, FIGURE3, {"avoid_edges": (2,)}):
        a = part.analyse(**spec)
        for motion, kind in suregrasp.MOTION_DIAGRAMS.items():
            d = a.diagram(kind)
            for phi, delta in _moves(rng, 3):
                _, line, _ = run_cli.run(
                    "query", path, "--motion", motion, "--phi", phi, "--delta", delta, *flags(spec)
                )
                expected = json.loads(line)
                q = a.query(phi, delta, motion)
                assert q.to_dict() == expected, (motion, phi, delta)
                assert d.query(phi, delta).to_dict() == expected
                # locate and margin agree with the answer.
                region = d.locate(phi, delta)
                if expected["guaranteed"]:
                    assert region is not None
                    assert d.margin(phi, delta) == expected["margin_deg"]
                    if expected.get("outcome"):
                        assert q.outcome.final_phi == expected["outcome"]["final_phi"]
                        assert str(q.outcome.plane1) == str(region.label.plane1)
                elif region is not None:
                    assert region.label.kind == "wedged"


def test_part_report_and_warnings_equal_the_clis(run_cli, tmp_path):
    # A non-convex, self-crossing outline: the hull is used, and the warnings are the CLI's.
    doc = {"name": "bowtie", "vertices": [[0, 0], [4, 0], [0, 3], [1, 3]], "mu": 0.25}
    path = write_part(tmp_path, "bowtie", doc)
    code, _, err = run_cli.run("diagram", "push-stability", path, "--json", tmp_path / "d.json")
    cli_warnings = [l.split(": ", 2)[2] for l in err.splitlines() if l.startswith("warning: ")]
    with pytest.warns(suregrasp.PartWarning) as caught:
        part = suregrasp.Part(doc["vertices"], mu=0.25, name="bowtie")
    assert [str(w.message) for w in caught] == cli_warnings
    assert list(part.warnings) == cli_warnings
    assert part.to_dict() == json.loads((tmp_path / "d.json").read_text())["part"]


TRI = [[0, 0], [10, 0], [3, 2.5]]
# The region forms of a part file's "cof": a disk about a given centre, a disk about the
# default COF (the area centroid), a convex polygon (its centroid the nominal COF).
COF_FILES = [
    ("disk", {"center": [2.7, 1.0], "radius": 0.3}),
    ("disk-default-centre", {"radius": 0.25}),
    ("polygon", {"polygon": [[2.3, 0.7], [2.9, 0.7], [2.9, 1.3], [2.3, 1.3]]}),
    ("zero-disk", {"center": [2.7, 1.0], "radius": 0}),
]


@pytest.mark.parametrize("label,cof", COF_FILES, ids=[c[0] for c in COF_FILES])
def test_cof_regions_plan_diagram_and_query_as_the_cli(run_cli, tmp_path, label, cof):
    path = write_part(tmp_path, "tri", {"name": "tri", "vertices": TRI, "mu": 0.25, "cof": cof})
    part, spec = load(path)
    assert spec.cof == suregrasp.CofRegion.from_dict(cof)
    rng = random.Random(label)
    for cli_flags, extra in (([], {}), (FIGURE3_FLAGS, FIGURE3)):
        out = tmp_path / f"out{len(cli_flags)}"
        run_cli.run("plan", path, "--out", out, "--json", out / "plan.json", *cli_flags)
        a = part.analyse(dataclasses.replace(spec, **extra))
        plan = a.plan()
        cli_plan = (out / "plan.json").read_text()
        assert plan.to_json() == cli_plan
        # A disk of radius 0 is the point itself: the documents state no region.
        assert a.cof_region == json.loads(cli_plan).get("cof_region")
        assert (a.cof_region is None) == (label == "zero-disk")
        for d in plan.diagrams():
            assert d.to_json() == (out / f"tri-{d.kind}.json").read_text(), d.kind
            assert d.to_svg() == (out / f"tri-{d.kind}.svg").read_text(), d.kind
        for motion in suregrasp.MOTIONS:
            for phi, delta in _moves(rng, 2):
                _, line, _ = run_cli.run(
                    "query", path, "--motion", motion, "--phi", phi, "--delta", delta, *cli_flags
                )
                assert a.query(phi, delta, motion).to_dict() == json.loads(line), (motion, phi, delta)


def test_a_cof_region_only_removes_moves(run_cli, tmp_path):
    """Guaranteed for every COF in a disk means guaranteed for its centre: each region of the
    disk's diagram lies in a region of the point's with the same label, and a larger disk keeps
    no more area (checked on sampled moves; the exact rule is the core's tests')."""
    tri = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="tri")
    rng = random.Random(12)
    moves = [(rng.uniform(0, 360), rng.uniform(0.5, 179.5)) for _ in range(400)]
    for kind in ("push-stability", "push-grasp", "offset-grasp"):
        point, small, large = (tri.analyse(cof=r).diagram(kind) for r in (None, 0.2, 0.5))
        assert sum(r.area_deg2 for r in large.regions) <= sum(r.area_deg2 for r in small.regions)
        assert sum(r.area_deg2 for r in small.regions) < sum(r.area_deg2 for r in point.regions), kind
        for phi, delta in moves:
            for inner, outer in ((small, point), (large, small)):
                r = inner.locate(phi, delta)
                if r is not None:
                    o = outer.locate(phi, delta)
                    assert o is not None and o.label == r.label, (kind, phi, delta)
