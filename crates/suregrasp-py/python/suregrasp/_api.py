"""The Python API: a part, a spec, their analysis, its diagrams, plan and answers.

The values come from the Rust core through the extension module ``suregrasp._suregrasp``; the
``to_dict()`` of every document is the command line's JSON (schema ``suregrasp/1``) for the
same request, and ``to_json()`` its exact text.
"""

from __future__ import annotations

import copy
import json
import warnings
from dataclasses import dataclass, field
from typing import (
    Any,
    Callable,
    Dict,
    Generic,
    Iterator,
    List,
    NamedTuple,
    Optional,
    Sequence,
    Tuple,
    TypeVar,
    Union,
    overload,
)

import numpy as np

from . import _inputs
from . import _suregrasp as _native
from ._errors import InputError, PartWarning

__all__ = [
    "KINDS",
    "MOTIONS",
    "GRASP_TYPES",
    "MOTION_DIAGRAMS",
    "HAS_SIM",
    "Part",
    "Edge",
    "CofRegion",
    "Spec",
    "Analysis",
    "analyse",
    "Feature",
    "Label",
    "Region",
    "Boundary",
    "Diagram",
    "Tolerated",
    "Candidate",
    "Recommendation",
    "Plan",
    "Outcome",
    "Query",
    "simulate",
    "validate",
]

#: The diagram kinds, in the paper's order (and the order of :meth:`Analysis.diagrams`).
KINDS: Tuple[str, ...] = tuple(_native.KINDS)
#: The motions: one finger pushing, squeezing (either finger first), offset squeezes with
#: finger 1 or finger 2 first, push-grasp.
MOTIONS: Tuple[str, ...] = tuple(_native.MOTIONS)
#: The grasp types a plan ranks, and the motion that executes each.
GRASP_TYPES: Dict[str, str] = {
    "squeeze-grasp": "squeeze",
    "offset-grasp": "offset",
    "offset-grasp-plane2": "offset2",
    "push-grasp": "push-grasp",
}
#: The diagram that tells what each motion does (the one :meth:`Analysis.query` locates a move
#: in).
MOTION_DIAGRAMS: Dict[str, str] = {
    "push": "push-stability",
    "squeeze": "squeeze-grasp",
    "offset": "offset-grasp",
    "offset2": "offset-grasp-plane2",
    "push-grasp": "push-grasp",
}
#: ``True`` when the physics simulation (:func:`simulate`, :func:`validate`) was built in.
HAS_SIM: bool = bool(_native.HAS_SIM)

Vertices = Any  # a sequence of [x, y] points, an (n, 2) numpy array, or a shapely Polygon
Mu = Union[float, Tuple[float, float], Dict[str, float]]


_T = TypeVar("_T")


class cached_property(Generic[_T]):  # noqa: N801 (as functools')
    """A value computed on first access and kept in the instance (like Python 3.12's
    ``functools.cached_property``; 3.11's holds one lock for all instances, which would make
    threads wait on each other's conversions). Two threads may both compute it once."""

    def __init__(self, f: Callable[[Any], _T]) -> None:
        self.f = f
        self.name = f.__name__
        self.__doc__ = f.__doc__

    def __set_name__(self, owner: Any, name: str) -> None:
        self.name = name

    @overload
    def __get__(self, obj: None, cls: Any = None) -> "cached_property[_T]": ...
    @overload
    def __get__(self, obj: object, cls: Any = None) -> _T: ...
    def __get__(self, obj: Any, cls: Any = None) -> Any:
        if obj is None:
            return self
        value = self.f(obj)
        obj.__dict__[self.name] = value
        return value


def _frozen(a: np.ndarray) -> np.ndarray:
    a.setflags(write=False)
    return a


def _kind(kind: Any) -> str:
    return _inputs.choice("kind", kind, KINDS, "a diagram kind")


def _motion(motion: Any) -> str:
    return _inputs.choice("motion", motion, MOTIONS, "a motion")


def _known_kind(kind: Any) -> str:
    """A diagram kind, checked here (the extension checks it too, in the same words)."""
    kind = _kind(kind)
    if kind not in KINDS:
        raise InputError(
            "kind", f"unknown diagram kind {json.dumps(kind)}; the kinds are {', '.join(KINDS)}"
        )
    return kind


# ---------------------------------------------------------------------------------------------
# Parts and specs


@dataclass(frozen=True)
class Edge:
    """An edge ``e<number>`` of the renumbered part: its input vertex indices (``V_k``,
    ``V_{k+1}``), its edge-angle ``xi`` (degrees, clockwise from ``e1``) and length."""

    number: int
    input: Tuple[int, int]
    xi: float
    length: float

    def __str__(self) -> str:
        return f"e{self.number}"


class Part:
    """A polygonal part lying on the table, renumbered to the paper's convention.

    ``vertices``: the outline, either winding, as a list of ``[x, y]`` points, an ``(n, 2)``
    numpy array (float or integer dtype) or a shapely ``Polygon``; a non-convex outline is
    replaced by its convex hull (with a :class:`~suregrasp.PartWarning`). ``cof``: the centre of
    friction, strictly inside (default: the area centroid). ``mu``: the finger-part friction
    coefficient, or an interval ``(min, max)`` (or ``{"min": a, "max": b}``) when it is only
    known to lie in between; the part is analysed at the lowest value. ``name``: used in the
    pictures' titles and the JSON (the CLI's rule for part names applies).

    Afterwards ``vertices`` are in the paper's order (``vertices[0]`` is ``V1``, ``e1`` the
    longest edge, counter-clockwise) and ``input_index[i]`` says which input vertex each is.

    >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
    >>> len(tri), tri.name, tri.cof
    (3, 'triangle', (2.6, 1.0))
    >>> [str(e) for e in tri.edges], tri.edges[0].input
    (['e1', 'e2', 'e3'], (0, 1))
    >>> round(tri.alpha_deg, 3)
    14.036
    >>> Part([[0, 0], [1, 1], [2, 2]], mu=0.3)
    Traceback (most recent call last):
    ...
    suregrasp.InputError: field "vertices": the outline has zero area (all points are collinear)
    """

    def __init__(
        self,
        vertices: Vertices,
        cof: Optional[Sequence[float]] = None,
        *,
        mu: Mu,
        name: str = "part",
    ) -> None:
        pts = _inputs.vertices(vertices)
        c = _inputs.cof(cof)
        n = _inputs.name(name)
        lo, hi = _inputs.mu(mu)
        native, warns = _native.NativePart.new(n, pts.tobytes(), c, lo, hi)
        self._native = native
        self._args = (pts.tolist(), c, mu, n)
        self._mu: Mu = lo if hi is None else (lo, hi)
        #: What was changed in the outline (hull taken, vertices dropped), in words.
        self.warnings: Tuple[str, ...] = tuple(warns)
        for w in warns:
            warnings.warn(w, PartWarning, stacklevel=2)

    @cached_property
    def _doc(self) -> Dict[str, Any]:
        return json.loads(self._native.report_json())

    @property
    def name(self) -> str:
        return self._doc["name"]

    @cached_property
    def vertices(self) -> np.ndarray:
        """``(n, 2)`` float64, the paper's order (``vertices[0]`` is ``V1``), read-only."""
        return _frozen(np.array(self._doc["vertices"], dtype=np.float64).reshape(-1, 2))

    @property
    def input_index(self) -> Tuple[int, ...]:
        """The input index of each vertex, in the paper's order."""
        return tuple(self._doc["input_index"])

    @cached_property
    def edges(self) -> Tuple[Edge, ...]:
        """``e1`` to ``en``."""
        return tuple(
            Edge(e["edge"], tuple(e["input"]), e["xi"], e["length"]) for e in self._doc["edges"]
        )

    @property
    def cof(self) -> Tuple[float, float]:
        return tuple(self._doc["cof"])

    @property
    def mu(self) -> Mu:
        """The friction as given: one coefficient, or the interval ``(min, max)``."""
        return self._mu

    @property
    def alpha_deg(self) -> float:
        """The friction angle ``atan(mu)`` at the lowest coefficient, degrees."""
        return self._doc["alpha_deg"]

    def __len__(self) -> int:
        return len(self._native)

    def __reduce__(self):  # pickling (e.g. to a process pool): built again from the inputs
        return (_rebuild_part, self._args)

    def __repr__(self) -> str:
        return f"Part({self.name!r}: {len(self)} vertices, cof {self.cof}, mu {self.mu})"

    def to_dict(self) -> Dict[str, Any]:
        """The ``part`` member of the CLI's documents (at the lowest friction coefficient)."""
        return copy.deepcopy(self._doc)

    def analyse(self, spec: Optional["Spec"] = None, **kwargs: Any) -> "Analysis":
        """The analysis of this part under ``spec`` (or ``Spec(**kwargs)``): see :func:`analyse`."""
        return analyse(self, spec, **kwargs)

    analyze = analyse

    def plan(self, spec: Optional["Spec"] = None, **kwargs: Any) -> "Plan":
        """Shorthand for ``self.analyse(spec, **kwargs).plan()``."""
        return analyse(self, spec, **kwargs).plan()


def _rebuild_part(vertices: Any, cof: Any, mu: Any, name: str) -> Part:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", PartWarning)
        return Part(vertices, cof, mu=mu, name=name)


@dataclass(frozen=True)
class CofRegion:
    """Where the centre of friction may be when it is known only to a region (the paper's
    ``U_COF``, which Section VI names and defers; the core's ``CofRegion``): every answer then
    holds for every COF in it. A disk (:meth:`disk`: ``radius`` about ``center``, default the
    part's COF) or a convex polygon (:meth:`polygon`, either winding). The part's own COF must
    lie in the region, and the region strictly inside the part (checked when analysed, with
    the part file's fields ``cof.center``, ``cof.radius``, ``cof.polygon``).

    >>> CofRegion.disk(0.3)
    CofRegion(kind='disk', radius=0.3, center=None, vertices=None)
    >>> CofRegion.polygon([[2.4, 0.8], [2.8, 0.8], [2.8, 1.2], [2.4, 1.2]]).to_dict()
    {'polygon': [[2.4, 0.8], [2.8, 0.8], [2.8, 1.2], [2.4, 1.2]]}
    >>> CofRegion.disk(-1)
    Traceback (most recent call last):
    ...
    suregrasp.InputError: field "cof.radius": the radius must be a finite number >= 0, not -1
    """

    kind: str  # "disk" or "polygon"
    radius: Optional[float] = None
    center: Optional[Tuple[float, float]] = None
    vertices: Optional[Tuple[Tuple[float, float], ...]] = None

    def __post_init__(self) -> None:
        if self.kind == "disk":
            if self.vertices is not None:
                raise InputError("cof", 'a disk has no vertices (for a polygon: CofRegion.polygon)')
            r = _inputs.number("cof.radius", self.radius)
            _native.check_cof_radius(r)
            object.__setattr__(self, "radius", r)
            if self.center is not None:
                object.__setattr__(self, "center", _inputs.point("cof.center", self.center))
        elif self.kind == "polygon":
            if self.radius is not None or self.center is not None:
                raise InputError(
                    "cof",
                    'give either a disk {"center": [x, y], "radius": r} or a polygon {"polygon": [[x, y], ...]}, not both',
                )
            pts = _inputs.vertices(self.vertices, "cof.polygon")
            if len(pts) < 3:
                raise InputError(
                    "cof.polygon", f"a COF polygon needs at least 3 vertices, not {len(pts)}"
                )
            object.__setattr__(self, "vertices", tuple((float(x), float(y)) for x, y in pts))
        else:
            raise InputError(
                "cof.kind", f'expected "disk" or "polygon", found {_inputs.describe(self.kind)}'
            )

    @classmethod
    def disk(cls, radius: float, center: Optional[Any] = None) -> "CofRegion":
        """Anywhere within ``radius`` (the part's units) of ``center`` (``None``: the part's
        COF, as the CLI's ``--cof-radius``)."""
        return cls("disk", radius=radius, center=center)

    @classmethod
    def polygon(cls, vertices: Vertices) -> "CofRegion":
        """Anywhere in the convex polygon ``vertices`` (``[[x, y], ...]``, an ``(n, 2)`` numpy
        array or a shapely ``Polygon``)."""
        return cls("polygon", vertices=vertices)

    @classmethod
    def from_dict(cls, d: Dict[str, Any]) -> "CofRegion":
        """The region form of a part file's ``cof``: ``{"center": [x, y], "radius": r}``
        (``center`` optional) or ``{"polygon": [[x, y], ...]}``."""
        kind, a, b = _inputs.cof_region_form(d)
        return cls.disk(a, b) if kind == "disk" else cls.polygon(a)

    def to_dict(self) -> Dict[str, Any]:
        """The region as a part file's ``cof`` writes it."""
        if self.kind == "polygon":
            return {"polygon": [list(p) for p in self.vertices or ()]}
        d: Dict[str, Any] = {} if self.center is None else {"center": list(self.center)}
        d["radius"] = self.radius
        return d

    def _native_args(self) -> Tuple[Optional[float], Optional[Tuple[float, float]], Optional[List[Tuple[float, float]]]]:
        if self.kind == "polygon":
            return None, None, list(self.vertices or ())
        return self.radius, self.center, None


def _cof_region(v: Any) -> Optional[CofRegion]:
    """A spec's ``cof``: a :class:`CofRegion`, its part-file form (a dict), a number (a disk
    of that radius about the part's COF) or ``None`` (the part's COF)."""
    if v is None or isinstance(v, CofRegion):
        return v
    if isinstance(v, dict):
        return CofRegion.from_dict(v)
    if _inputs._is_number(v):
        return CofRegion.disk(v)
    raise InputError(
        "cof",
        "expected a COF region (suregrasp.CofRegion.disk(radius, center) or .polygon(vertices), "
        '{"center": [x, y], "radius": r}, {"polygon": [[x, y], ...]}, or a radius about the '
        f"part's COF), found {_inputs.describe(v)}",
    )


@dataclass(frozen=True)
class Spec:
    """What an analysis must hold for beyond the part (the core's ``Spec``).

    ``mu``: the friction coefficient or interval ``(min, max)``, replacing the part's (``None``:
    the part's own). ``phi``, ``ori``, ``delta``: the +- bounds in degrees of the gripper's
    orientation, the part's orientation and the motion direction. ``avoid_edges``:
    untouchable edges (e.g. wet glue), the paper's 1-based numbers as the outputs name them; no
    move may lie a finger flat on one. ``cof``: where the centre of friction may be, a
    :class:`CofRegion` (or its part-file form, a dict, or a number: a disk of that radius about
    the part's COF, as ``--cof-radius``); ``None``: the part's COF. Checked when made, with the
    part file's field names:

    >>> Spec(mu=(0.15, 0.35), phi=5, ori=50, delta=5)
    Spec(mu=(0.15, 0.35), phi=5.0, ori=50.0, delta=5.0, avoid_edges=(), cof=None)
    >>> Spec(cof={"radius": 0.3}).cof
    CofRegion(kind='disk', radius=0.3, center=None, vertices=None)
    >>> Spec(phi=100, ori=80)
    Traceback (most recent call last):
    ...
    suregrasp.InputError: field "uncertainty.phi": phi + ori = 180 degrees covers every orientation (it must be below 180)
    """

    mu: Optional[Mu] = None
    phi: float = 0.0
    ori: float = 0.0
    delta: float = 0.0
    avoid_edges: Tuple[int, ...] = ()
    #: A :class:`CofRegion` once made (given also as its part-file dict or a radius).
    cof: Union[CofRegion, Dict[str, Any], float, None] = None

    def __post_init__(self) -> None:
        if self.mu is not None:
            lo, hi = _inputs.mu(self.mu)
            a, b = _native.check_mu(lo, hi)
            object.__setattr__(self, "mu", a if hi is None else (a, b))
        bounds = {k: _inputs.bound(k, getattr(self, k)) for k in ("phi", "ori", "delta")}
        _native.check_bounds(bounds["phi"], bounds["ori"], bounds["delta"])
        for k, v in bounds.items():
            object.__setattr__(self, k, v)
        object.__setattr__(self, "avoid_edges", _inputs.avoid_edges(self.avoid_edges))
        object.__setattr__(self, "cof", _cof_region(self.cof))

    def _interval(self) -> Optional[Tuple[float, float]]:
        if self.mu is None:
            return None
        if isinstance(self.mu, tuple):
            return self.mu
        return (float(self.mu), float(self.mu))  # type: ignore[arg-type]  # checked: a number


def analyse(part: Part, spec: Optional[Spec] = None, **kwargs: Any) -> "Analysis":
    """Analyse ``part`` under ``spec``, or under ``Spec(**kwargs)`` (``mu``, ``phi``, ``ori``,
    ``delta``, ``avoid_edges``, ``cof``); nothing: the nominal analysis at the part's friction.

    Under uncertainty every diagram is the guaranteed one: the moves whose outcome is certain
    for every friction value in the interval, every error within the bounds and every COF in
    the region.

    >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
    >>> a = analyse(tri, mu=(0.15, 0.35), phi=5, ori=50, delta=5)
    >>> a.uncertain, len(a.diagram("squeeze-grasp").regions)
    (True, 2)
    >>> disk = analyse(tri, cof=CofRegion.disk(0.3))   # the COF anywhere within 0.3 of (2.6, 1)
    >>> disk.cof_region, round(disk.plan().recommended.margin_deg, 2)
    ({'kind': 'disk', 'center': [2.6, 1.0], 'radius': 0.3}, 86.09)
    >>> analyse(tri, avoid_edges=[4])
    Traceback (most recent call last):
    ...
    suregrasp.InputError: field "avoid_edges[0]": the part has no edge e4: its edges are e1 to e3 (numbered as in the outputs: e1 the longest, counter-clockwise)
    """
    if not isinstance(part, Part):
        raise TypeError(f"analyse() needs a suregrasp.Part, got {type(part).__name__}")
    if spec is None:
        spec = Spec(**kwargs)
    elif kwargs:
        raise TypeError("give a Spec or keyword arguments, not both")
    elif not isinstance(spec, Spec):
        raise TypeError(f"spec must be a suregrasp.Spec, got {type(spec).__name__}")
    cof = spec.cof._native_args() if isinstance(spec.cof, CofRegion) else (None, None, None)
    native = part._native.analyse(
        spec._interval(), spec.phi, spec.ori, spec.delta, list(spec.avoid_edges), *cof
    )
    return Analysis._wrap(native, part, spec)


analyze = analyse


class Analysis:
    """A part analysed under a spec: its diagrams, its plan, the answer for one move.

    Each method computes (with the interpreter released, so threads run in parallel); keep
    what you reuse.
    """

    __slots__ = ("_native", "part", "spec")
    _native: Any
    part: Part
    spec: Spec

    def __init__(self) -> None:
        raise TypeError("use suregrasp.analyse(part, ...) or Part.analyse(...)")

    @classmethod
    def _wrap(cls, native: Any, part: Part, spec: Spec) -> "Analysis":
        a = object.__new__(cls)
        a._native = native
        a.part = part
        a.spec = spec
        return a

    @property
    def uncertain(self) -> bool:
        """``True`` unless one friction coefficient and no bounds: the diagrams are then the
        guaranteed ones, and a margin is what a move absorbs beyond the bounds."""
        return self._native.uncertain

    @property
    def uncertainty(self) -> Dict[str, float]:
        """``{"mu_min", "mu_max", "phi", "ori", "delta"}`` as analysed."""
        return dict(zip(("mu_min", "mu_max", "phi", "ori", "delta"), self._native.uncertainty))

    @property
    def avoided_edges(self) -> Tuple[int, ...]:
        """The untouchable edges, 1-based, ascending, without repeats."""
        return tuple(self._native.avoided_edges)

    @property
    def cof_region(self) -> Optional[Dict[str, Any]]:
        """Where the COF may be as analysed, the documents' ``cof_region`` (``{"kind": "disk",
        "center": [x, y], "radius": r}`` with the centre resolved, or ``{"kind": "polygon",
        "vertices": [...]}``); ``None`` for the part's own COF (a disk of radius 0 is that
        point)."""
        text = self._native.cof_region_json()
        return None if text is None else json.loads(text)

    def diagram(self, kind: str) -> "Diagram":
        """The diagram of ``kind`` (one of :data:`KINDS`), guaranteed under the spec.

        >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
        >>> d = tri.analyse().diagram("push-stability")
        >>> [str(r.label) for r in d.regions]
        ['e1', 'e2', 'e3']
        >>> d.regions[1].polygons[0].shape[1]
        2
        """
        return Diagram._wrap(self._native.diagram(_kind(kind)), self)

    def diagrams(self) -> List["Diagram"]:
        """Every diagram, in the order of :data:`KINDS`."""
        return [self.diagram(k) for k in KINDS]

    def plan(self) -> "Plan":
        """The plan: for each grasp type and each reachable grasp the move with the largest
        margin, all of them ranked, and the recommendation (Brost's Section VII).

        >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
        >>> p = tri.analyse().plan()
        >>> best = p.recommended
        >>> best.grasp_type, str(best.label), round(best.phi, 1), best.delta, round(best.margin_deg, 1)
        ('push-grasp', '(V3,e1)', 173.3, 90.0, 90.0)
        >>> [str(c.label) for c in p.candidates("squeeze-grasp")]
        ['(e1,V3)', '(V3,e1)']
        """
        return Plan._wrap(self._native.plan(), self)

    def query(self, phi: float, delta: float, motion: str) -> "Query":
        """What the move ``(phi, delta)`` of ``motion`` (one of :data:`MOTIONS`) does under the
        spec: the CLI's ``query`` answer.

        >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
        >>> q = tri.analyse().query(phi=10, delta=90, motion="squeeze")
        >>> q.guaranteed, str(q.outcome.plane1), str(q.outcome.plane2), round(q.margin_deg, 2)
        (True, 'e1', 'V3', 44.93)
        """
        phi = _inputs.angle("phi", phi)
        delta = _inputs.angle("delta", delta)
        return Query._from_json(self._native.query(_motion(motion), phi, delta))

    def __repr__(self) -> str:
        return f"<Analysis of {self.part.name}: {self.spec}>"


# ---------------------------------------------------------------------------------------------
# Features, labels, regions, diagrams


@dataclass(frozen=True)
class Feature:
    """A vertex ``V<number>`` or an edge ``e<number>`` (1-based, as the paper names them) with
    its input vertex index (a vertex) or indices (an edge's ends)."""

    kind: str  # "edge" or "vertex"
    number: int
    input: Union[int, Tuple[int, int]]

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Feature":
        if "edge" in d:
            return cls("edge", d["edge"], tuple(d["input"]))
        return cls("vertex", d["vertex"], d["input"])

    def __str__(self) -> str:
        return f"{'e' if self.kind == 'edge' else 'V'}{self.number}"

    def to_dict(self) -> Dict[str, Any]:
        """The JSON ``FEATURE``."""
        if self.kind == "edge":
            return {"edge": self.number, "input": list(self.input)}  # type: ignore[arg-type]
        return {"vertex": self.number, "input": self.input}


@dataclass(frozen=True)
class Label:
    """The guaranteed outcome of a region: ``kind`` is ``"edge"`` (a push ends with edge
    ``plane1`` flat on the finger), ``"rolls"`` (it never settles), ``"grasp"`` (squeezing ends
    with ``plane1`` on finger 1 and ``plane2`` on finger 2) or ``"wedged"`` (squeezing wedges on
    two vertices: no grasp). ``str()`` is the paper's name: ``e2``, ``rolls``, ``(e1,V3)``,
    ``wedged (V1,V2)``."""

    kind: str
    plane1: Optional[Feature] = None
    plane2: Optional[Feature] = None

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Label":
        if d.get("rolls"):
            return cls("rolls")
        if d.get("wedged"):
            return cls("wedged", Feature._from_dict(d["plane1"]), Feature._from_dict(d["plane2"]))
        if "plane1" in d:
            return cls("grasp", Feature._from_dict(d["plane1"]), Feature._from_dict(d["plane2"]))
        return cls("edge", Feature._from_dict(d))

    def __str__(self) -> str:
        if self.kind == "rolls":
            return "rolls"
        if self.kind == "edge":
            return str(self.plane1)
        pair = f"({self.plane1},{self.plane2})"
        return f"wedged {pair}" if self.kind == "wedged" else pair

    def to_dict(self) -> Dict[str, Any]:
        """The JSON ``LABEL``."""
        if self.kind == "rolls":
            return {"rolls": True}
        if self.kind == "edge":
            assert self.plane1 is not None
            return self.plane1.to_dict()
        assert self.plane1 is not None and self.plane2 is not None
        pair = {"plane1": self.plane1.to_dict(), "plane2": self.plane2.to_dict()}
        return {"wedged": True, **pair} if self.kind == "wedged" else pair


@dataclass(frozen=True, eq=False)
class Region:
    """A labelled region of a diagram: every move ``(delta, phi)`` strictly inside reaches
    ``label``. ``polygons`` are ``(k, 2)`` float64 arrays of ``[delta, phi]`` points,
    counter-clockwise, phi in ``[0, 360]`` (a region crossing ``phi = 0`` comes as two);
    ``holes`` clockwise. ``final_phi`` is plane #1's orientation at the end (``None`` when the
    part rolls or wedges)."""

    label: Label
    final_phi: Optional[float]
    area_deg2: float
    polygons: Tuple[np.ndarray, ...]
    holes: Tuple[np.ndarray, ...]
    _dict: Dict[str, Any] = field(repr=False)

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Region":
        ring = lambda p: _frozen(np.array(p, dtype=np.float64).reshape(-1, 2))  # noqa: E731
        return cls(
            Label._from_dict(d["label"]),
            d.get("final_phi"),
            d["area_deg2"],
            tuple(ring(p) for p in d["polygons"]),
            tuple(ring(p) for p in d.get("holes", [])),
            d,
        )

    def to_dict(self) -> Dict[str, Any]:
        """The JSON region."""
        return copy.deepcopy(self._dict)


@dataclass(frozen=True, eq=False)
class Boundary:
    """A drawn boundary segment from ``start`` to ``end`` (``[delta, phi]``); ``kind`` is
    ``divergent``, ``convergent``, ``partial``, ``seek``, ``avoidance`` or ``outline``."""

    kind: str
    start: Tuple[float, float]
    end: Tuple[float, float]

    def to_dict(self) -> Dict[str, Any]:
        return {"kind": self.kind, "from": list(self.start), "to": list(self.end)}


class Diagram:
    """A diagram: the regions of moves with a guaranteed outcome and the boundaries between,
    in the paper's axes (``delta`` across, ``phi`` up).

    >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
    >>> d = tri.analyse().diagram("push-stability")
    >>> str(d.locate(phi=230, delta=45).label), round(d.margin(230, 45), 3)
    ('e2', 33.66)
    >>> d.locate(0, 0) is None   # delta = 0 is no push
    True
    >>> d.to_svg().startswith("<svg")
    True
    """

    _native: Any
    analysis: Analysis

    def __init__(self) -> None:
        raise TypeError("use Analysis.diagram(kind) or Plan.diagram(kind)")

    @classmethod
    def _wrap(cls, native: Any, analysis: Analysis) -> "Diagram":
        d = object.__new__(cls)
        d._native = native
        d.analysis = analysis
        return d

    @property
    def kind(self) -> str:
        return self._native.kind

    @property
    def part(self) -> Part:
        return self.analysis.part

    @property
    def chosen(self) -> Optional[Tuple[float, float]]:
        """The plan's best move ``(phi, delta)`` for this diagram's grasp type (diagrams of a
        :class:`Plan` only; drawn with its uncertainty rectangle under uncertainty)."""
        return self._native.chosen

    @cached_property
    def _doc(self) -> Dict[str, Any]:
        return json.loads(self.to_json())

    @cached_property
    def regions(self) -> Tuple[Region, ...]:
        return tuple(Region._from_dict(r) for r in self._doc["regions"])

    @cached_property
    def boundaries(self) -> Tuple[Boundary, ...]:
        return tuple(
            Boundary(b["kind"], tuple(b["from"]), tuple(b["to"])) for b in self._doc["boundaries"]
        )

    def segments(self, kind: Optional[str] = None) -> np.ndarray:
        """The boundary segments (of one ``kind``, or all) as an ``(m, 2, 2)`` array of
        ``[[delta, phi], [delta, phi]]``."""
        segs = [
            [b["from"], b["to"]]
            for b in self._doc["boundaries"]
            if kind is None or b["kind"] == kind
        ]
        return np.array(segs, dtype=np.float64).reshape(-1, 2, 2)

    @property
    def avoided_edges(self) -> Tuple[Feature, ...]:
        return tuple(Feature._from_dict(f) for f in self._doc.get("avoided_edges", []))

    @property
    def uncertainty(self) -> Optional[Dict[str, float]]:
        """The uncertainty it is guaranteed under, ``None`` when exact."""
        u = self._doc.get("uncertainty")
        return dict(u) if u is not None else None

    def locate(self, phi: float, delta: float) -> Optional[Region]:
        """The region strictly holding the move, or ``None`` (on a boundary, in no region, or
        ``delta`` outside ``(0, 180)``). ``phi`` is taken modulo 360."""
        i = self._native.locate(_inputs.angle("phi", phi), _inputs.angle("delta", delta))
        return None if i is None else self.regions[i]

    def margin(self, phi: float, delta: float) -> float:
        """The max-norm distance in ``(delta, phi)``, degrees, from the move to the nearest
        boundary of its region: the error it absorbs (0 on a boundary or outside)."""
        return self._native.margin(_inputs.angle("phi", phi), _inputs.angle("delta", delta))

    def query(self, phi: float, delta: float) -> "Query":
        """The CLI's ``query`` answer for this diagram's motion (push-stability: ``push``,
        squeeze-grasp: ``squeeze``, ...; seek-avoidance answers for none)."""
        phi = _inputs.angle("phi", phi)
        delta = _inputs.angle("delta", delta)
        return Query._from_json(self._native.query(phi, delta))

    def to_dict(self) -> Dict[str, Any]:
        """The CLI's diagram file (schema ``suregrasp/1``) as a dict."""
        return copy.deepcopy(self._doc)

    def to_json(self) -> str:
        """The exact text of the CLI's diagram file."""
        return self._native.to_json()

    def to_svg(self) -> str:
        """The CLI's picture: ``suregrasp diagram KIND --svg`` for an analysis' diagram, the
        file ``plan`` writes for a plan's diagram (under uncertainty drawn over the nominal
        diagram, with the chosen move's rectangle)."""
        return self._native.to_svg()

    def _repr_svg_(self) -> str:  # notebooks show the picture
        return self.to_svg()

    def __repr__(self) -> str:
        return f"<Diagram {self.kind} of {self.part.name}: {len(self.regions)} regions>"


# ---------------------------------------------------------------------------------------------
# Plans


class Tolerated(NamedTuple):
    """What a move chosen under uncertainty tolerates: +- degrees in delta and in phi."""

    delta: float
    phi: float


@dataclass(frozen=True)
class Candidate:
    """One ranked candidate of a plan: the best move ``(phi, delta)`` of one final grasp of one
    grasp type, its margin, and the grasp's firmness and balance (the CLI's ``ranking``
    entries; ``to_dict()`` is the JSON entry)."""

    grasp_type: str
    rank: int
    overall_rank: int
    label: Label
    final_phi: float
    area_deg2: float
    phi: float
    delta: float
    margin_deg: float
    firmness_deg: float
    balance: float
    tolerated: Optional[Tolerated]
    _dict: Dict[str, Any] = field(repr=False, compare=False)

    @staticmethod
    def _fields(d: Dict[str, Any]) -> Dict[str, Any]:
        t = d.get("tolerated")
        return dict(
            grasp_type=d["grasp_type"],
            rank=d["rank"],
            overall_rank=d["overall_rank"],
            label=Label._from_dict(d["label"]),
            final_phi=d["final_phi"],
            area_deg2=d["area_deg2"],
            phi=d["phi"],
            delta=d["delta"],
            margin_deg=d["margin_deg"],
            firmness_deg=d["firmness_deg"],
            balance=d["balance"],
            tolerated=None if t is None else Tolerated(t["delta"], t["phi"]),
            _dict=d,
        )

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Candidate":
        return cls(**cls._fields(d))

    @property
    def motion(self) -> str:
        """The motion that executes it (``squeeze``, ``offset``, ``offset2``, ``push-grasp``)."""
        return GRASP_TYPES[self.grasp_type]

    def to_dict(self) -> Dict[str, Any]:
        return copy.deepcopy(self._dict)


@dataclass(frozen=True)
class Recommendation(Candidate):
    """The candidate ranked first across all grasp types, and ``why``, in words."""

    why: str = ""

    @classmethod
    def _from_dict(cls, d: Dict[str, Any]) -> "Recommendation":
        return cls(**cls._fields(d), why=d["why"])


class Plan:
    """A plan: every diagram, the ranked candidates and the recommendation.

    ``to_dict()`` is the CLI's ``plan --json`` document; ``diagram(kind)`` the diagrams ``plan``
    writes (``to_svg()`` the same pictures).

    >>> tri = Part([[0, 0], [10, 0], [3, 2.5]], cof=(2.6, 1.0), mu=0.25, name="triangle")
    >>> p = tri.plan()
    >>> p.grasp_types
    {'squeeze-grasp': 2, 'offset-grasp': 2, 'offset-grasp-plane2': 2, 'push-grasp': 2}
    >>> [c.overall_rank for c in p.ranking] == list(range(1, 9))
    True
    >>> p.to_dict()["recommended"]["why"].startswith("largest margin")
    True
    """

    _native: Any
    analysis: Analysis

    def __init__(self) -> None:
        raise TypeError("use Analysis.plan() or Part.plan()")

    @classmethod
    def _wrap(cls, native: Any, analysis: Analysis) -> "Plan":
        p = object.__new__(cls)
        p._native = native
        p.analysis = analysis
        return p

    @property
    def part(self) -> Part:
        return self.analysis.part

    @cached_property
    def _doc(self) -> Dict[str, Any]:
        return json.loads(self.to_json())

    @cached_property
    def ranking(self) -> Tuple[Candidate, ...]:
        """Every candidate of every grasp type, best first."""
        return tuple(Candidate._from_dict(c) for c in self._doc["ranking"])

    @cached_property
    def recommended(self) -> Optional[Recommendation]:
        """The first of :attr:`ranking`, with the reason; ``None`` when nothing is guaranteed."""
        r = self._doc["recommended"]
        return None if r is None else Recommendation._from_dict(r)

    @property
    def grasp_types(self) -> Dict[str, int]:
        """Each grasp type planned, in order, with its number of candidates."""
        return {g["kind"]: g["candidates"] for g in self._doc["grasp_types"]}

    def candidates(self, grasp_type: str) -> Tuple[Candidate, ...]:
        """The candidates of one grasp type, best first."""
        if grasp_type not in GRASP_TYPES:
            raise InputError(
                "grasp_type",
                f"unknown grasp type {json.dumps(grasp_type)}; the grasp types are {', '.join(GRASP_TYPES)}",
            )
        return tuple(sorted((c for c in self.ranking if c.grasp_type == grasp_type), key=lambda c: c.rank))

    @property
    def avoided_edges(self) -> Tuple[Feature, ...]:
        return tuple(Feature._from_dict(f) for f in self._doc["avoided_edges"])

    @property
    def uncertainty(self) -> Optional[Dict[str, float]]:
        u = self._doc.get("uncertainty")
        return dict(u) if u is not None else None

    @cached_property
    def _diagrams(self) -> Tuple[Diagram, ...]:
        return tuple(Diagram._wrap(d, self.analysis) for d in self._native.diagrams())

    def diagrams(self) -> List[Diagram]:
        """Every diagram, in the order of :data:`KINDS`, each with its grasp type's best move."""
        return list(self._diagrams)

    def diagram(self, kind: str) -> Diagram:
        """The diagram of ``kind`` as ``plan`` writes it."""
        return self._diagrams[KINDS.index(_known_kind(kind))]

    def to_dict(self) -> Dict[str, Any]:
        """The CLI's ``plan --json`` document."""
        return copy.deepcopy(self._doc)

    def to_json(self) -> str:
        """The exact text of the CLI's ``plan --json`` file."""
        return self._native.to_json()

    def __iter__(self) -> Iterator[Candidate]:
        return iter(self.ranking)

    def __len__(self) -> int:
        return len(self.ranking)

    def __str__(self) -> str:
        lines = [f"plan of {self.part.name} ({len(self.part)} vertices, mu {self.part.mu})"]
        u = self.uncertainty
        if u is not None:
            lines.append(
                f"  under mu {u['mu_min']} to {u['mu_max']}, +-{u['delta']} deg in delta, "
                f"+-{u['phi']} deg gripper, +-{u['ori']} deg part orientation"
            )
        if self.avoided_edges:
            lines.append("  avoiding " + ", ".join(str(f) for f in self.avoided_edges))
        lines.append("  rank  grasp type           grasp       phi     delta   margin  firmness  balance")
        for c in self.ranking:
            lines.append(
                f"  {c.overall_rank:>4}  {c.grasp_type:<19}  {str(c.label):<9}  {c.phi:7.2f}  "
                f"{c.delta:7.2f}  {c.margin_deg:6.2f}  {c.firmness_deg:8.2f}  {c.balance:7.3f}"
            )
        r = self.recommended
        if r is None:
            lines.append("  no guaranteed grasp")
        else:
            lines.append(
                f"  recommended: {r.motion} at phi {r.phi:.2f}, delta {r.delta:.2f} -> {r.label} ({r.why})"
            )
        return "\n".join(lines)

    def __repr__(self) -> str:
        best = self.recommended
        what = "no guaranteed grasp" if best is None else f"best {best.grasp_type} {best.label}"
        return f"<Plan of {self.part.name}: {len(self)} candidates, {what}>"


# ---------------------------------------------------------------------------------------------
# Query answers


@dataclass(frozen=True)
class Outcome:
    """What a guaranteed move achieves: ``final_phi`` and the features on the fingers."""

    final_phi: float
    plane1: Optional[Feature]
    plane2: Optional[Feature]


@dataclass(frozen=True)
class Query:
    """The answer to "what happens if I move like this?" (the CLI's ``query`` line):
    ``guaranteed`` (false on a boundary, outside every region, for a wedge or an invalid
    ``delta``), ``rolls``, the ``outcome`` when guaranteed and settling, and ``margin_deg``."""

    motion: str
    phi: float
    delta: float
    guaranteed: bool
    rolls: bool
    outcome: Optional[Outcome]
    margin_deg: float
    _dict: Dict[str, Any] = field(repr=False, compare=False)

    @classmethod
    def _from_json(cls, text: str) -> "Query":
        d = json.loads(text)
        o = d.get("outcome")
        feature = lambda k: Feature._from_dict(o[k]) if k in o else None  # noqa: E731
        outcome = None if o is None else Outcome(o["final_phi"], feature("plane1"), feature("plane2"))
        return cls(
            d["motion"], d["phi"], d["delta"], d["guaranteed"], d["rolls"], outcome, d["margin_deg"], d
        )

    def to_dict(self) -> Dict[str, Any]:
        """The CLI's ``query`` answer."""
        return copy.deepcopy(self._dict)


# ---------------------------------------------------------------------------------------------
# The physics simulation


def _need_sim() -> None:
    if not HAS_SIM:
        raise NotImplementedError(
            "this suregrasp was built without the physics simulation (the Rust feature 'sim'); "
            "reinstall it with the default features"
        )


def _one_mu(part: Part, mu: Optional[float], what: str) -> Optional[float]:
    if mu is not None:
        return _inputs.number("mu", mu)
    if isinstance(part.mu, tuple) and part.mu[0] != part.mu[1]:
        warnings.warn(
            f"{what} uses one friction coefficient; using the part's lowest, mu {part.mu[0]}",
            UserWarning,
            stacklevel=3,
        )
    return None


def simulate(
    part: Part,
    motion: str,
    phi: float,
    delta: float,
    *,
    delay: Optional[float] = None,
    mu: Optional[float] = None,
    table_mu: Optional[float] = None,
) -> Dict[str, Any]:
    """Run one move in the rigid-body engine (rapier3d): the CLI's ``simulate`` answer as a
    dict (what happened, the prediction, whether they agree, the trajectory's numbers).

    ``delay``: for ``offset``/``offset2``, how far (mm of normal travel) the first finger
    pushes before the second closes. ``mu``: the finger friction (default the part's lowest);
    ``table_mu``: the table's (default 0.3; the analysis says it does not matter).
    """
    _need_sim()
    if not isinstance(part, Part):
        raise TypeError(f"simulate() needs a suregrasp.Part, got {type(part).__name__}")
    m = _one_mu(part, mu, "simulate")
    text = _native.simulate(
        part._native,
        _motion(motion),
        _inputs.angle("phi", phi),
        _inputs.angle("delta", delta),
        None if delay is None else _inputs.number("delay", delay),
        m,
        None if table_mu is None else _inputs.number("table_mu", table_mu),
    )
    return json.loads(text)


def validate(
    part: Part,
    *,
    samples: int = 100,
    seed: int = 1,
    mu: Optional[float] = None,
    table_mu: Optional[float] = None,
    jobs: Optional[int] = None,
    cof: Any = None,
) -> Dict[str, Any]:
    """Sample ``samples`` moves of every diagram (deep inside, near and on boundaries, outside)
    and simulate each as its diagram promises: the CLI's ``validate --json`` document as a dict
    (the same seed gives the same moves and results; ``timing`` is wall-clock). ``jobs``:
    simulation threads (default: the number of cores). ``cof``: a COF region (as
    :class:`Spec`'s): the diagrams guaranteed for every COF in it, each move simulated with a
    COF drawn in it (the CLI's ``validate --cof-radius``)."""
    _need_sim()
    if not isinstance(part, Part):
        raise TypeError(f"validate() needs a suregrasp.Part, got {type(part).__name__}")
    for name, v in (("samples", samples), ("seed", seed), ("jobs", jobs)):
        if v is not None and (not isinstance(v, (int, np.integer)) or isinstance(v, bool) or v < 0):
            raise InputError(name, f"expected a whole number >= 0, found {_inputs.describe(v)}")
    m = _one_mu(part, mu, "validate")
    region = _cof_region(cof)
    text = _native.validate(
        part._native,
        int(samples),
        int(seed),
        m,
        None if table_mu is None else _inputs.number("table_mu", table_mu),
        None if jobs is None else int(jobs),
        *((None, None, None) if region is None else region._native_args()),
    )
    return json.loads(text)
