"""The objects themselves: parts renumbered as the paper numbers them, specs normalised, plans,
candidates, labels and queries consistent with each other and with the pictures."""

from __future__ import annotations

import pickle
import re
from concurrent.futures import ProcessPoolExecutor

import pytest

import suregrasp
from _support import FIGURE3, PART_FILES, load

TRI = [[0, 0], [10, 0], [3, 2.5]]


def tri(**kw):
    return suregrasp.Part(TRI, (2.6, 1.0), mu=kw.pop("mu", 0.25), name="triangle", **kw)


def test_parts_are_renumbered_to_the_paper():
    # A clockwise 2:1 rectangle whose longest edge is not first (the core's example).
    p = suregrasp.Part([[0, 0], [0, 1], [2, 1], [2, 0]], mu=0.3)
    assert len(p) == 4 and p.name == "part"
    assert p.edges[0].length == 2.0 and p.edges[0].xi == 0.0
    assert p.cof == (1.0, 0.5)
    assert sorted(p.input_index) == [0, 1, 2, 3]
    for k, e in enumerate(p.edges):
        assert e.input == (p.input_index[k], p.input_index[(k + 1) % 4])
    assert p.to_dict()["input_index"] == list(p.input_index)


def test_friction_intervals_in_every_form():
    for mu in ((0.15, 0.35), [0.15, 0.35], {"min": 0.15, "max": 0.35}):
        p = tri(mu=mu)
        assert p.mu == (0.15, 0.35)
        assert p.to_dict()["mu"] == 0.15  # analysed at the lowest
        assert p.analyse().uncertainty == {"mu_min": 0.15, "mu_max": 0.35, "phi": 0.0, "ori": 0.0, "delta": 0.0}
        assert p.analyse().uncertain
    # A Spec's mu replaces the part's.
    a = tri(mu=(0.15, 0.35)).analyse(mu=0.3)
    assert not a.uncertain and a.uncertainty["mu_min"] == 0.3


def test_specs_are_normalised_and_hashable():
    s = suregrasp.Spec(mu={"min": 0.1, "max": 0.2}, phi=None, ori=3, avoid_edges={3, 1})
    assert s == suregrasp.Spec(mu=(0.1, 0.2), ori=3.0, avoid_edges=(1, 3))
    assert isinstance(s.ori, float) and s.phi == 0.0
    assert len({s, suregrasp.Spec(mu=(0.1, 0.2), ori=3, avoid_edges=[1, 3])}) == 1
    a = tri().analyse(avoid_edges=[3, 1, 3])
    assert a.avoided_edges == (1, 3)
    assert suregrasp.analyse(tri(), s).spec is s


def test_plans_rank_and_recommend_consistently():
    for path in PART_FILES:
        part, _ = load(path)
        for spec in ({}, FIGURE3):
            plan = part.analyse(**spec).plan()
            assert len(plan) == sum(plan.grasp_types.values()) == len(list(plan))
            assert [c.overall_rank for c in plan.ranking] == list(range(1, len(plan) + 1))
            for kind in suregrasp.GRASP_TYPES:
                cs = plan.candidates(kind)
                assert [c.rank for c in cs] == list(range(1, len(cs) + 1))
                assert all(c.grasp_type == kind and c.motion == suregrasp.GRASP_TYPES[kind] for c in cs)
                d = plan.diagram(kind)
                assert d.chosen == ((cs[0].phi, cs[0].delta) if cs else None)
            r = plan.recommended
            if r is None:
                assert len(plan) == 0
                continue
            first = plan.ranking[0]
            assert r.why and {**r.to_dict(), "why": None} == {**first.to_dict(), "why": None}
            assert suregrasp.Candidate._from_dict(first.to_dict()) == first
            for c in plan.ranking:
                # Each candidate's move does what it promises, with the margin it claims.
                q = plan.analysis.query(c.phi, c.delta, c.motion)
                assert q.guaranteed and q.outcome is not None
                assert (str(q.outcome.plane1), str(q.outcome.plane2)) == (str(c.label.plane1), str(c.label.plane2))
                assert abs(q.margin_deg - c.margin_deg) < 1e-9
                if spec:
                    assert c.tolerated == (FIGURE3["delta"] + c.margin_deg, FIGURE3["phi"] + FIGURE3["ori"] + c.margin_deg)
                else:
                    assert c.tolerated is None
            text = str(plan)
            assert f"plan of {part.name}" in text and text.count("\n") >= len(plan) + 2


def test_a_plan_with_nothing_guaranteed():
    plan = tri().plan(avoid_edges=[1])  # every grasp of the triangle holds e1
    assert plan.recommended is None and len(plan) == 0
    assert "no guaranteed grasp" in str(plan)
    assert plan.to_dict()["recommended"] is None
    assert [str(f) for f in plan.avoided_edges] == ["e1"]
    assert plan.diagram("squeeze-grasp").regions == ()


def test_labels_name_what_the_pictures_name():
    """``str(label)`` is the core's name of the label, which the SVG writes as data-label."""
    for path in PART_FILES:
        part, _ = load(path)
        a = part.analyse()
        for kind in suregrasp.KINDS:
            d = a.diagram(kind)
            # Regions without area (the octagon's seek/avoidance basins) are neither drawn
            # nor sketched (the render crate's `names::visible`).
            names = {str(r.label) for r in d.regions if r.area_deg2 > 1e-9}
            # (regions, and the final-configuration sketches of the squeezing diagrams)
            drawn = set(re.findall(r'data-label="([^"]*)"', d.to_svg()))
            assert names <= drawn, (path.stem, kind, names - drawn)
            for r in d.regions:
                assert suregrasp.Label._from_dict(r.label.to_dict()) == r.label
                assert r.label.kind in ("edge", "rolls", "grasp", "wedged")


def test_queries_locate_margins_and_outcomes_agree():
    a = tri().analyse()
    d = a.diagram("push-stability")
    q = d.query(230, 45)
    assert q.guaranteed and str(q.outcome.plane1) == "e2" and q.outcome.plane2 is None
    assert q.margin_deg == d.margin(230, 45) == d.margin(230 + 720, 45)
    assert d.locate(230, 45) is d.locate(-130, 45)
    assert a.query(230, 45, "push") == q
    assert d.locate(230, 0) is None and d.margin(230, 180) == 0.0
    assert a.query(370, 45, "push").to_dict()["phi"] == 370.0  # the question as asked


def test_parts_pickle_to_process_pools():
    p = tri(mu=(0.2, 0.3))
    back = pickle.loads(pickle.dumps(p))
    assert back.to_dict() == p.to_dict() and back.mu == p.mu
    with ProcessPoolExecutor(max_workers=2) as pool:
        texts = list(pool.map(_plan_json, [p, back]))
    assert texts == [p.plan().to_json()] * 2


def _plan_json(part):
    return part.plan().to_json()


def test_the_objects_repr_and_notebook_pictures():
    a = tri().analyse(**FIGURE3)
    assert repr(tri()) == "Part('triangle': 3 vertices, cof (2.6, 1.0), mu 0.25)"
    d = a.diagram("squeeze-grasp")
    assert repr(d) == "<Diagram squeeze-grasp of triangle: 2 regions>"
    assert d._repr_svg_() == d.to_svg()
    assert repr(a.plan()).startswith("<Plan of triangle: 8 candidates, best ")
    assert suregrasp.__version__ == "0.1.0" or re.fullmatch(r"\d+\.\d+\.\d+.*", suregrasp.__version__)


@pytest.mark.parametrize("path", PART_FILES, ids=lambda p: p.stem)
def test_plot_draws_every_diagram(path):
    matplotlib = pytest.importorskip("matplotlib")
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    part, _ = load(path)
    plan = part.plan(**FIGURE3)
    fig, axes = plt.subplots(2, 6, figsize=(18, 10))
    for ax, d in zip(axes[0], part.analyse().diagrams()):
        assert suregrasp.plot(d, ax=ax) is ax
        drawn = [p for p in ax.patches]
        assert len(drawn) == sum(1 for r in d.regions if r.polygons)
        assert len(ax.collections) == len({b.kind for b in d.boundaries})
    for ax, d in zip(axes[1], plan.diagrams()):
        suregrasp.plot(d, ax=ax, legend=True)
        if d.chosen is not None:  # the move and its uncertainty rectangle
            assert len(ax.patches) == sum(1 for r in d.regions if r.polygons) + 1
    fig.canvas.draw()
    plt.close(fig)
