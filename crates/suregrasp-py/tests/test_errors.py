"""Every class of bad input raises :class:`suregrasp.InputError` naming the field, and where the
command line can be given the same value its message is the CLI's, word for word (the CLI prints
``error: FILE: field "F": PROBLEM``; Python's ``str(error)`` is ``field "F": PROBLEM``)."""

from __future__ import annotations

import math
import pickle

import numpy as np
import pytest

import suregrasp
from _support import PARTS_DIR, split_cof, write_part

TRI = [[0, 0], [10, 0], [3, 2.5]]

# (id, part-file fields, the field named). Each is given to the CLI as a file and to Python as
# Part(...) then analyse(...), with the same values.
PART_FILE_CASES = [
    ("two-points", {"vertices": [[0, 0], [1, 0]], "mu": 0.25}, "vertices"),
    ("repeated", {"vertices": [[0, 0], [0, 0], [1, 0]], "mu": 0.25}, "vertices"),
    ("collinear", {"vertices": [[0, 0], [1, 1], [2, 2]], "mu": 0.25}, "vertices"),
    ("too-large", {"vertices": [[0, 0], [1e101, 0], [0, 1]], "mu": 0.25}, "vertices[1]"),
    ("too-small", {"vertices": [[0, 0], [1e-101, 0], [0, 1e-101]], "mu": 0.25}, "vertices"),
    ("merged", {"vertices": [[1e17, 0], [100000000000000001, 0], [1e17, 1]], "mu": 0.25}, "vertices"),
    ("lost", {"vertices": [[1e16, 0], [1e16, 1], [1.0000000000000002e16, 0.5]], "mu": 0.25}, "vertices"),
    ("sliver", {"vertices": [[0, 0], [1, 0], [0.5, 1e-10]], "mu": 0.25}, "vertices"),
    ("bowtie-cof", {"vertices": [[0, 0], [4, 0], [0, 2], [3, 2]], "mu": 0.25}, "vertices"),
    ("vertex-type", {"vertices": [[0, 0], [10, "0"], [3, 2.5]], "mu": 0.25}, "vertices[1][1]"),
    ("vertex-null", {"vertices": [[0, 0], [10, None], [3, 2.5]], "mu": 0.25}, "vertices[1][1]"),
    ("vertex-bool", {"vertices": [[0, 0], [True, 0], [3, 2.5]], "mu": 0.25}, "vertices[1][0]"),
    ("vertex-shape", {"vertices": [[0, 0], [10, 0, 1], [3, 2.5]], "mu": 0.25}, "vertices[1]"),
    ("vertex-scalar", {"vertices": [[0, 0], 10, [3, 2.5]], "mu": 0.25}, "vertices[1]"),
    ("cof-outside", {"vertices": TRI, "cof": [20, 1], "mu": 0.25}, "cof"),
    ("cof-boundary", {"vertices": TRI, "cof": [5, 0], "mu": 0.25}, "cof"),
    ("cof-shape", {"vertices": TRI, "cof": [1, 2, 3], "mu": 0.25}, "cof"),
    ("cof-type", {"vertices": TRI, "cof": ["a", 1], "mu": 0.25}, "cof[0]"),
    ("mu-negative", {"vertices": TRI, "mu": -0.1}, "mu"),
    ("mu-type", {"vertices": TRI, "mu": "0.25"}, "mu"),
    ("mu-bool", {"vertices": TRI, "mu": True}, "mu"),
    ("mu-interval-order", {"vertices": TRI, "mu": {"min": 0.3, "max": 0.2}}, "mu"),
    ("mu-min-negative", {"vertices": TRI, "mu": {"min": -0.1, "max": 0.2}}, "mu.min"),
    ("mu-max-negative", {"vertices": TRI, "mu": {"min": 0.1, "max": -2}}, "mu.max"),
    ("mu-max-missing", {"vertices": TRI, "mu": {"min": 0.3}}, "mu.max"),
    ("mu-max-null", {"vertices": TRI, "mu": {"min": 0.3, "max": None}}, "mu.max"),
    ("mu-unknown-key", {"vertices": TRI, "mu": {"min": 0.1, "max": 0.2, "mid": 0.15}}, "mu.mid"),
    ("mu-typo-key", {"vertices": TRI, "mu": {"min": 0.1, "mx": 0.2}}, "mu.mx"),
    ("mu-min-type", {"vertices": TRI, "mu": {"min": "0.1", "max": 0.2}}, "mu.min"),
    ("name-space", {"name": "my part", "vertices": TRI, "mu": 0.25}, "name"),
    ("name-slash", {"name": "a/b", "vertices": TRI, "mu": 0.25}, "name"),
    ("name-empty", {"name": "", "vertices": TRI, "mu": 0.25}, "name"),
    ("name-dash", {"name": "-x", "vertices": TRI, "mu": 0.25}, "name"),
    ("name-long", {"name": "x" * 101, "vertices": TRI, "mu": 0.25}, "name"),
    ("name-unicode", {"name": "dreieck-ä", "vertices": TRI, "mu": 0.25}, "name"),
    ("name-type", {"name": 5, "vertices": TRI, "mu": 0.25}, "name"),
    ("u-phi-negative", {"vertices": TRI, "mu": 0.2, "uncertainty": {"phi": -1}}, "uncertainty.phi"),
    ("u-ori-huge", {"vertices": TRI, "mu": 0.2, "uncertainty": {"ori": 200}}, "uncertainty.ori"),
    ("u-phi-ori-sum", {"vertices": TRI, "mu": 0.2, "uncertainty": {"phi": 100, "ori": 80}}, "uncertainty.phi"),
    ("u-delta-90", {"vertices": TRI, "mu": 0.2, "uncertainty": {"delta": 90}}, "uncertainty.delta"),
    ("u-phi-type", {"vertices": TRI, "mu": 0.2, "uncertainty": {"phi": "1"}}, "uncertainty.phi"),
    ("avoid-zero", {"vertices": TRI, "mu": 0.2, "avoid_edges": [0]}, "avoid_edges[0]"),
    ("avoid-range", {"vertices": TRI, "mu": 0.2, "avoid_edges": [1, 4]}, "avoid_edges[1]"),
    ("avoid-negative", {"vertices": TRI, "mu": 0.2, "avoid_edges": [2, -1]}, "avoid_edges[1]"),
    ("avoid-float", {"vertices": TRI, "mu": 0.2, "avoid_edges": [1.5]}, "avoid_edges[0]"),
    ("avoid-string", {"vertices": TRI, "mu": 0.2, "avoid_edges": ["e2"]}, "avoid_edges[0]"),
    ("avoid-not-list", {"vertices": TRI, "mu": 0.2, "avoid_edges": 2}, "avoid_edges"),
    # A COF known only to a region (the region form of "cof"): each bad region names its field.
    ("cof-radius-missing", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1]}}, "cof.radius"),
    ("cof-radius-null", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1], "radius": None}}, "cof.radius"),
    ("cof-radius-negative", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1], "radius": -1}}, "cof.radius"),
    ("cof-radius-type", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1], "radius": "1"}}, "cof.radius"),
    ("cof-disk-reaches-edge", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1], "radius": 5}}, "cof.radius"),
    ("cof-disk-default-centre", {"vertices": TRI, "mu": 0.25, "cof": {"radius": 0.9}}, "cof.radius"),
    ("cof-disk-centre-outside", {"vertices": TRI, "mu": 0.25, "cof": {"center": [20, 1], "radius": 0.1}}, "cof"),
    ("cof-centre-shape", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3], "radius": 0.1}}, "cof.center"),
    ("cof-centre-type", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, True], "radius": 0.1}}, "cof.center[1]"),
    ("cof-both", {"vertices": TRI, "mu": 0.25, "cof": {"radius": 0.1, "polygon": [[0, 0]]}}, "cof"),
    ("cof-centre-and-polygon", {"vertices": TRI, "mu": 0.25, "cof": {"center": [3, 1], "polygon": [[0, 0]]}}, "cof"),
    ("cof-polygon-short", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": [[2, 0.5], [3, 0.5]]}}, "cof.polygon"),
    ("cof-polygon-type", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": 4}}, "cof.polygon"),
    ("cof-polygon-point", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": [[2, 0.5], [3, "a"], [3, 1]]}}, "cof.polygon[1][1]"),
    ("cof-polygon-leaves", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": [[1, 0.5], [9, 0.5], [3, 2.4]]}}, "cof.polygon"),
    ("cof-polygon-concave", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": [[2, 0.5], [4, 0.5], [3, 0.8], [3, 1.5]]}}, "cof.polygon"),
    ("cof-polygon-flat", {"vertices": TRI, "mu": 0.25, "cof": {"polygon": [[2, 0.5], [3, 0.5], [4, 0.5]]}}, "cof.polygon"),
    ("cof-unknown-key", {"vertices": TRI, "mu": 0.25, "cof": {"centre": [3, 1], "radius": 0.1}}, "cof.centre"),
    ("cof-empty", {"vertices": TRI, "mu": 0.25, "cof": {}}, "cof"),
    (
        "avoid-hull",
        {"vertices": [[0, 0], [2, 0], [2, 2], [0, 2], [1, 1]], "mu": 0.2, "avoid_edges": [5]},
        "avoid_edges[0]",
    ),
]


def in_python_words(cli_message: str) -> str:
    """The CLI's message with its values named as Python names them (``None`` for ``null``, a
    list for a JSON array): the one difference allowed."""
    return (
        cli_message.replace("found null", "found None")
        .replace("the boolean true", "the boolean True")
        .replace("the boolean false", "the boolean False")
        .replace("found an array of 1 value", "found a list of 1 value")
        .replace("values, found an array of", "values, found a list of")
        .replace("found an array of", "found a list of")
    )


def _python(doc):
    """The same request through the Python API: the error it raises."""
    u = doc.get("uncertainty") or {}
    cof, region = split_cof(doc.get("cof"))
    with pytest.raises(suregrasp.InputError) as info:
        part = suregrasp.Part(doc["vertices"], cof, mu=doc["mu"], name=doc.get("name", "part"))
        part.analyse(
            phi=u.get("phi"), ori=u.get("ori"), delta=u.get("delta"), avoid_edges=doc.get("avoid_edges"), cof=region
        )
    return info.value


@pytest.mark.filterwarnings("ignore::suregrasp.PartWarning")
@pytest.mark.parametrize("doc,field", [c[1:] for c in PART_FILE_CASES], ids=[c[0] for c in PART_FILE_CASES])
def test_part_file_errors_are_the_clis(run_cli, tmp_path, doc, field):
    e = _python(doc)
    assert e.field == field
    path = write_part(tmp_path, "p", {"name": "p", **doc})
    cli = run_cli.error("plan", path, "--out", tmp_path / "out")
    assert in_python_words(cli) == f"{path}: {e}"
    assert str(e) == f'field "{field}": {e.problem}'


def test_the_flags_override_like_spec_arguments(run_cli, tmp_path):
    """A Spec's mu replaces the part's, as --mu-min/--mu-max replace the file's, and is checked
    the same way."""
    path = write_part(tmp_path, "p", {"name": "p", "vertices": TRI, "mu": 0.25})
    cli = run_cli.error("plan", path, "--mu-min", "0.3", "--mu-max", "0.2")
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Spec(mu=(0.3, 0.2))
    assert info.value.field == "mu"
    assert cli == f"--mu-min/--mu-max: {info.value.problem}"
    cli = run_cli.error("plan", path, "--u-ori", "-3")
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Spec(ori=-3)
    assert (info.value.field, cli) == ("uncertainty.ori", f"--u-ori: {info.value.problem}")


def test_a_cof_radius_is_refused_as_the_cli_refuses_the_flag(run_cli):
    """``Spec(cof=r)`` is ``--cof-radius r``: a disk that reaches an edge has the CLI's words
    (after its ``--cof-radius R: FILE:``), naming ``cof.radius`` as the part file would; so
    does a region given as a CofRegion or its dict, or to ``validate``."""
    path = PARTS_DIR / "triangle.json"
    cli = run_cli.error("plan", path, "--cof-radius", "1.5")
    tri = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")
    for cof in (1.5, suregrasp.CofRegion.disk(1.5), {"radius": 1.5}, {"center": [2.6, 1.0], "radius": 1.5}):
        with pytest.raises(suregrasp.InputError) as info:
            tri.analyse(cof=cof)
        assert info.value.field == "cof.radius"
        assert cli == f"--cof-radius 1.5: {path}: {info.value.problem}"
    if suregrasp.HAS_SIM:
        assert run_cli.error("validate", path, "--cof-radius", "1.5") == cli
        with pytest.raises(suregrasp.InputError) as info:
            suregrasp.validate(tri, samples=1, cof=1.5)
        assert cli == f"--cof-radius 1.5: {path}: {info.value.problem}"
    # A negative radius: the part file's message (the flag's words differ: a distance).
    with pytest.raises(suregrasp.InputError, match=r'field "cof.radius": the radius must be a finite number >= 0, not -0.5$'):
        suregrasp.Spec(cof=-0.5)
    assert "expected a finite distance >= 0" in run_cli.error("plan", path, "--cof-radius", "-0.5")


@pytest.mark.parametrize(
    "phi,delta,field",
    [(math.nan, 90, "phi"), (math.inf, 90, "phi"), (1e7, 90, "phi"), (-2e6, 90, "phi"), (10, math.nan, "delta"), (10, -math.inf, "delta")],
)
def test_query_angles_are_checked_as_the_cli(run_cli, phi, delta, field):
    path = PARTS_DIR / "triangle.json"
    cli = run_cli.error("query", path, "--motion", "push", "--phi", repr(phi), "--delta", repr(delta))
    a = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle").analyse()
    d = a.diagram("push-stability")
    for call in (lambda: a.query(phi, delta, "push"), lambda: d.query(phi, delta), lambda: d.locate(phi, delta), lambda: d.margin(phi, delta)):
        with pytest.raises(suregrasp.InputError) as info:
            call()
        assert info.value.field == field
        assert cli == f"--{field}: {info.value.problem}"


@pytest.mark.skipif(not suregrasp.HAS_SIM, reason="built without the physics simulation")
@pytest.mark.parametrize(
    "args,kwargs,flag",
    [
        (["--motion", "push", "--phi", "0", "--delta", "90", "--delay", "3"], dict(motion="push", phi=0, delta=90, delay=3), "--delay "),
        (["--motion", "push", "--phi", "0", "--delta", "190"], dict(motion="push", phi=0, delta=190), "--delta: "),
        (["--motion", "squeeze", "--phi", "0", "--delta", "0"], dict(motion="squeeze", phi=0, delta=0), "--delta: "),
        (["--motion", "push", "--phi", "0", "--delta", "90", "--mu", "-1"], dict(motion="push", phi=0, delta=90, mu=-1), "--mu: "),
        (["--motion", "push", "--phi", "0", "--delta", "90", "--table-mu", "-1"], dict(motion="push", phi=0, delta=90, table_mu=-1), "--table-mu: "),
        (["--motion", "push", "--phi", "nan", "--delta", "90"], dict(motion="push", phi=math.nan, delta=90), "--phi: "),
    ],
)
def test_simulation_inputs_are_checked_as_the_cli(run_cli, args, kwargs, flag):
    path = PARTS_DIR / "triangle.json"
    cli = run_cli.error("simulate", path, *args)
    part = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.simulate(part, **kwargs)
    assert info.value.field == flag.strip(" :-").replace("-", "_")
    assert cli == f"{flag}{info.value.problem}"


@pytest.mark.skipif(not suregrasp.HAS_SIM, reason="built without the physics simulation")
def test_validation_inputs_are_checked_as_the_cli(run_cli):
    path = PARTS_DIR / "triangle.json"
    part = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")
    for flag, kwargs in (("--samples", dict(samples=0)), ("--jobs", dict(jobs=0))):
        cli = run_cli.error("validate", path, flag, "0")
        with pytest.raises(suregrasp.InputError) as info:
            suregrasp.validate(part, **kwargs)
        assert (info.value.field, cli) == (flag[2:], f"{flag}: {info.value.problem}")
    with pytest.raises(suregrasp.InputError, match='field "samples": expected a whole number'):
        suregrasp.validate(part, samples=2.5)


# Inputs only Python has: each names its field.
PYTHON_CASES = [
    ("vertices-str", lambda: suregrasp.Part("abc", mu=0.2), "vertices", "expected a list of [x, y] points, an (n, 2) numpy array or a shapely Polygon, found the string \"abc\""),
    ("vertices-dict", lambda: suregrasp.Part({"x": 1}, mu=0.2), "vertices", "found a dict"),
    ("vertices-none", lambda: suregrasp.Part(None, mu=0.2), "vertices", "found None"),
    ("vertex-nan", lambda: suregrasp.Part([[0, 0], [math.nan, 0], [0, 1]], mu=0.2), "vertices[1][0]", "the number is not finite"),
    ("vertex-inf", lambda: suregrasp.Part([[0, 0], [1, 0], [0, math.inf]], mu=0.2), "vertices[2][1]", "the number is not finite"),
    ("vertex-huge-int", lambda: suregrasp.Part([[0, 0], [10**400, 0], [0, 1]], mu=0.2), "vertices[1][0]", "number out of range (not a finite 64-bit floating-point number)"),
    ("cof-nan", lambda: suregrasp.Part(TRI, (math.nan, 1), mu=0.2), "cof[0]", "the number is not finite"),
    ("cof-scalar", lambda: suregrasp.Part(TRI, 1.0, mu=0.2), "cof", "expected a point [x, y] of two numbers, found the number 1.0"),
    ("mu-nan", lambda: suregrasp.Part(TRI, mu=math.nan), "mu", "the friction coefficient must be a finite number >= 0, got NaN"),
    ("mu-inf-max", lambda: suregrasp.Part(TRI, mu=(0.1, math.inf)), "mu.max", "got inf"),
    ("mu-triple", lambda: suregrasp.Part(TRI, mu=(0.1, 0.2, 0.3)), "mu", "expected a number or an interval (min, max), found a tuple of 3 values"),
    ("mu-none", lambda: suregrasp.Part(TRI, mu=None), "mu", "expected a number, found None"),
    ("spec-mu", lambda: suregrasp.Spec(mu=-1), "mu", "the friction coefficient must be a finite number >= 0, got -1"),
    ("spec-delta-nan", lambda: suregrasp.Spec(delta=math.nan), "uncertainty.delta", "an uncertainty bound must be a finite number of degrees >= 0, got NaN"),
    ("avoid-huge", lambda: suregrasp.Spec(avoid_edges=[2**64]), "avoid_edges[0]", "found the number 18446744073709551616"),
    ("spec-avoid-bool", lambda: suregrasp.Spec(avoid_edges=[True]), "avoid_edges[0]", "found the boolean True"),
    ("spec-cof-type", lambda: suregrasp.Spec(cof="0.3"), "cof", 'expected a COF region (suregrasp.CofRegion.disk(radius, center) or .polygon(vertices)'),
    ("spec-cof-nan", lambda: suregrasp.Spec(cof=math.nan), "cof.radius", "the radius must be a finite number >= 0, not NaN"),
    ("cof-centre-nan", lambda: suregrasp.CofRegion.disk(0.1, (math.nan, 1)), "cof.center[0]", "the number is not finite"),
    ("cof-polygon-array", lambda: suregrasp.CofRegion.polygon(np.zeros((3, 3))), "cof.polygon", "expected a numpy array of shape (n, 2)"),
    ("cof-polygon-inf", lambda: suregrasp.CofRegion.polygon(np.array([[2, 0.5], [3, np.inf], [3, 1]])), "cof.polygon[1][1]", "the number is not finite"),
    ("cof-kind", lambda: suregrasp.CofRegion("circle", radius=1), "cof.kind", 'expected "disk" or "polygon", found the string "circle"'),
    ("part-cof-region", lambda: suregrasp.Part(TRI, {"radius": 0.2}, mu=0.2), "cof", "a COF known only to a region goes in the request: Spec(cof=...)"),
    ("spec-avoid-str", lambda: suregrasp.Spec(avoid_edges="12"), "avoid_edges", "found the string \"12\""),
    ("kind", lambda: _tri().analyse().diagram("squeeze"), "kind", 'unknown diagram kind "squeeze"; the kinds are push-stability, seek-avoidance, offset-grasp, offset-grasp-plane2, squeeze-grasp, push-grasp'),
    ("kind-type", lambda: _tri().analyse().diagram(3), "kind", "expected a diagram kind name"),
    ("plan-kind", lambda: _tri().plan().diagram("squeeze"), "kind", 'unknown diagram kind "squeeze"'),
    ("grasp-type", lambda: _tri().plan().candidates("push-stability"), "grasp_type", 'unknown grasp type "push-stability"'),
    ("motion", lambda: _tri().analyse().query(0, 90, "pull"), "motion", 'unknown motion "pull"; the motions are push, squeeze, offset, offset2, push-grasp'),
    ("query-phi-type", lambda: _tri().analyse().query("0", 90, "push"), "phi", 'expected a number of degrees, found the string "0"'),
    ("seek-query", lambda: _tri().analyse().diagram("seek-avoidance").query(0, 90), "kind", "the seek-avoidance diagram answers for no motion of its own"),
]


def _tri():
    return suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")


@pytest.mark.parametrize("call,field,text", [c[1:] for c in PYTHON_CASES], ids=[c[0] for c in PYTHON_CASES])
def test_python_only_inputs_name_their_field(call, field, text):
    with pytest.raises(suregrasp.InputError) as info:
        call()
    assert info.value.field == field
    assert text in info.value.problem, info.value.problem
    assert isinstance(info.value, ValueError)


def test_missing_arguments_are_type_errors_naming_them():
    with pytest.raises(TypeError, match="'mu'"):
        suregrasp.Part(TRI)  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="vertices"):
        suregrasp.Part(mu=0.2)  # type: ignore[call-arg]
    with pytest.raises(TypeError, match="Spec or keyword arguments"):
        suregrasp.analyse(_tri(), suregrasp.Spec(), ori=3)
    with pytest.raises(TypeError, match="suregrasp.Part"):
        suregrasp.analyse(TRI)  # type: ignore[arg-type]
    with pytest.raises(TypeError):
        suregrasp.Analysis()


def test_errors_pickle_and_keep_their_parts():
    e = suregrasp.InputError("cof", "the COF (20, 1) lies outside the part's convex hull")
    back = pickle.loads(pickle.dumps(e))
    assert (type(back), back.field, back.problem, str(back)) == (suregrasp.InputError, e.field, e.problem, str(e))


@pytest.mark.filterwarnings("ignore::suregrasp.PartWarning")
def test_no_panic_reaches_python_on_odd_inputs():
    """Inputs at the limits raise InputError or succeed; nothing else escapes."""
    odd = [
        [[0, 0], [1e100, 0], [0, 1e100]],
        [[0, 0], [1e-100, 0], [0, 1e-100]],
        [[0, 0], [5e-324, 0], [0, 5e-324]],
        [[-1e100, -1e100], [1e100, -1e100], [0, 1e100]],
        np.random.default_rng(1).normal(size=(40, 2)).tolist(),
        [[0, 0]] * 100 + [[1, 0], [0, 1]],
    ]
    for v in odd:
        try:
            p = suregrasp.Part(v, mu=0.3)
        except suregrasp.InputError:
            continue
        for spec in ({}, {"mu": (0.0, 5.0), "phi": 89.0, "ori": 90.9, "delta": 89.9}):
            plan = p.analyse(**spec).plan()
            plan.to_dict()
            for d in plan.diagrams():
                d.to_svg()
