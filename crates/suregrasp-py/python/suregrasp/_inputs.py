"""Turning Python values into the core's inputs, with the command line's messages.

Every problem raises :class:`~suregrasp.InputError` naming the part-file field (``vertices[2][1]``,
``mu.min``, ``uncertainty.ori``, ``avoid_edges[0]``) with the CLI's text for the same value in a
part file. Shapes and types only Python has (numpy arrays, shapely polygons) get messages of
their own.
"""

from __future__ import annotations

import json
import math
import numbers
from typing import Any, Dict, Optional, Sequence, Tuple, Union

import numpy as np

from ._errors import InputError

Mu = Union[float, Tuple[float, float]]


def describe(v: Any) -> str:
    """What a value is, in the CLI's words: ``the string "x"``, ``a list of 3 values``."""
    if v is None:
        return "None"
    if isinstance(v, (bool, np.bool_)):
        return f"the boolean {bool(v)}"
    if isinstance(v, (numbers.Real, np.integer, np.floating)):
        return f"the number {v!r}" if not isinstance(v, np.generic) else f"the number {v.item()!r}"
    if isinstance(v, str):
        return f"the string {json.dumps(v, ensure_ascii=False)}"
    if isinstance(v, np.ndarray):
        return f"a numpy array of shape {v.shape} and dtype {v.dtype}"
    if isinstance(v, (list, tuple)):
        kind = "list" if isinstance(v, list) else "tuple"
        return f"a {kind} of 1 value" if len(v) == 1 else f"a {kind} of {len(v)} values"
    if isinstance(v, dict):
        return "a dict"
    geom = getattr(v, "geom_type", None)
    if isinstance(geom, str):
        return f"a shapely {geom}"
    return f"a {type(v).__name__}"


def _is_number(v: Any) -> bool:
    return isinstance(v, (numbers.Real, np.integer, np.floating)) and not isinstance(
        v, (bool, np.bool_)
    )


def number(field: str, v: Any, what: str = "a number") -> float:
    """A real number (bools are not numbers, as in JSON)."""
    if not _is_number(v):
        raise InputError(field, f"expected {what}, found {describe(v)}")
    try:
        return float(v)
    except OverflowError:
        raise InputError(
            field, "number out of range (not a finite 64-bit floating-point number)"
        ) from None


def _finite(field: str, v: Any) -> float:
    x = number(field, v)
    if not math.isfinite(x):
        raise InputError(field, "the number is not finite")
    return x


def point(field: str, v: Any) -> Tuple[float, float]:
    """A point ``[x, y]`` (list, tuple or numpy array of two finite numbers)."""
    if isinstance(v, np.ndarray) and v.ndim == 1:
        v = v.tolist()
    if isinstance(v, (list, tuple)) and len(v) == 2:
        return (_finite(f"{field}[0]", v[0]), _finite(f"{field}[1]", v[1]))
    raise InputError(field, f"expected a point [x, y] of two numbers, found {describe(v)}")


def _check_array(a: np.ndarray, field: str = "vertices") -> np.ndarray:
    if a.ndim != 2 or a.shape[1] != 2:
        raise InputError(
            field,
            f"expected a numpy array of shape (n, 2), one [x, y] row per vertex, got shape {a.shape}",
        )
    if a.dtype.kind not in "fiu":
        raise InputError(
            field,
            f"expected a numpy array of real numbers (a float or integer dtype), got dtype {a.dtype}",
        )
    out = np.ascontiguousarray(a, dtype=np.float64)
    bad = np.argwhere(~np.isfinite(out))
    if len(bad):
        i, k = bad[0]
        raise InputError(f"{field}[{i}][{k}]", "the number is not finite")
    return out


def vertices(v: Any, field: str = "vertices") -> np.ndarray:
    """The outline as a C-contiguous ``(n, 2)`` float64 array.

    Accepts a sequence of ``[x, y]`` points, an ``(n, 2)`` numpy array of a float or integer
    dtype, or a shapely ``Polygon`` (its exterior ring, without the repeated closing point;
    holes do not matter, fingers only touch the convex hull).
    """
    geom = getattr(v, "geom_type", None)
    if isinstance(geom, str):
        if geom != "Polygon":
            raise InputError(
                field,
                f"expected a shapely Polygon, found a shapely {geom} (give one polygon: fingers touch one part)",
            )
        coords = np.asarray(v.exterior.coords, dtype=np.float64)
        if coords.ndim == 2 and coords.shape[1] > 2:
            coords = coords[:, :2]
        if len(coords) > 1 and np.array_equal(coords[0], coords[-1]):
            coords = coords[:-1]
        return _check_array(coords.reshape(-1, 2), field)
    if isinstance(v, np.ndarray):
        return _check_array(v, field)
    if isinstance(v, (str, bytes, dict)) or not isinstance(v, Sequence):
        raise InputError(
            field,
            f"expected a list of [x, y] points, an (n, 2) numpy array or a shapely Polygon, found {describe(v)}",
        )
    pts = [point(f"{field}[{i}]", p) for i, p in enumerate(v)]
    return np.array(pts, dtype=np.float64).reshape(-1, 2)


def cof(v: Any) -> Optional[Tuple[float, float]]:
    """The centre of friction, or None for the default (the area centroid)."""
    if isinstance(v, dict) or type(v).__name__ == "CofRegion":
        raise InputError(
            "cof",
            f"expected a point [x, y] of two numbers, found {describe(v)} (a COF known only to a "
            "region goes in the request: Spec(cof=...), with the part's COF inside it)",
        )
    return None if v is None else point("cof", v)


#: The fields of the region form of ``cof`` (a part file's).
COF_FIELDS = ("center", "radius", "polygon")


def unknown_key(field: str, key: Any, known: Sequence[str], what: str) -> InputError:
    """The CLI's error for an unknown key of an object (``check_keys``)."""
    names = [f'"{k}"' for k in known]
    listed = f"{', '.join(names[:-1])} and {names[-1]}" if len(names) > 1 else "".join(names)
    hint = _closest(str(key), known)
    hint = f' (did you mean "{hint}"?)' if hint else ""
    return InputError(f"{field}.{key}", f"unknown field{hint}; {what} has the fields {listed}")


def cof_region_form(v: Dict[str, Any]) -> Tuple[str, Any, Any]:
    """A part file's region form of ``cof`` (``{"center": [x, y], "radius": r}``, ``center``
    optional, or ``{"polygon": [[x, y], ...]}``) as ``("disk", radius, center)`` or
    ``("polygon", vertices, None)``, with the part file's fields and messages (``None`` values
    count as absent, as ``null``)."""
    for key in v:
        if key not in COF_FIELDS:
            raise unknown_key("cof", key, COF_FIELDS, 'the region form of "cof"')
    c, r, poly = (v.get(k) for k in COF_FIELDS)
    if poly is not None and (r is not None or c is not None):
        raise InputError(
            "cof",
            'give either a disk {"center": [x, y], "radius": r} or a polygon {"polygon": [[x, y], ...]}, not both',
        )
    if r is not None:
        return "disk", r, c
    if c is not None:
        raise InputError(
            "cof.radius",
            'missing; a COF disk is {"center": [x, y], "radius": r} (for a known COF give the point [x, y] itself)',
        )
    if poly is not None:
        if not isinstance(poly, (Sequence, np.ndarray)) or isinstance(poly, (str, bytes)):
            if getattr(poly, "geom_type", None) is None:
                raise InputError(
                    "cof.polygon", f"expected a list of [x, y] points, found {describe(poly)}"
                )
        return "polygon", poly, None
    raise InputError(
        "cof",
        'an empty region; give {"center": [x, y], "radius": r} or {"polygon": [[x, y], ...]}',
    )


def name(v: Any) -> str:
    if not isinstance(v, str):
        raise InputError("name", f"expected a string, found {describe(v)}")
    return v


MU_INTERVAL = '{"min": a, "max": b}'


def _edit_distance(a: str, b: str) -> int:
    row = list(range(len(b) + 1))
    for i, ca in enumerate(a):
        prev, row[0] = row[0], i + 1
        for j, cb in enumerate(b):
            cur = row[j + 1]
            row[j + 1] = min(prev + (ca != cb), row[j] + 1, cur + 1)
            prev = cur
    return row[len(b)]


def _closest(unknown: str, known: Sequence[str]) -> Optional[str]:
    """The CLI's suggestion for an unknown field (edit distance 1, 2 or 3 by length)."""
    u = unknown.lower()
    limit = 1 if len(u) <= 3 else 2 if len(u) <= 5 else 3
    best = min(((_edit_distance(u, k), k) for k in known), default=None)
    return best[1] if best is not None and best[0] <= limit else None


def mu(v: Any) -> Tuple[float, Optional[float]]:
    """A friction coefficient or interval as ``(mu, None)`` or ``(min, max)`` (unchecked
    values: the extension checks them as the CLI does)."""
    if isinstance(v, dict):
        for key in v:
            if key not in ("min", "max"):
                hint = _closest(str(key), ("min", "max"))
                hint = f' (did you mean "{hint}"?)' if hint else ""
                raise InputError(
                    f"mu.{key}",
                    f'unknown field{hint}; the interval form of "mu" has the fields "min" and "max"',
                )
        bounds = []
        for key in ("min", "max"):
            if v.get(key) is None:
                raise InputError(
                    f"mu.{key}",
                    'missing; the interval form of "mu" is {"min": a, "max": b}, e.g. {"min": 0.15, "max": 0.35}',
                )
            bounds.append(number(f"mu.{key}", v[key]))
        return bounds[0], bounds[1]
    if isinstance(v, (list, tuple)):
        if len(v) != 2:
            raise InputError(
                "mu",
                f"expected a number or an interval (min, max), found {describe(v)}",
            )
        return number("mu.min", v[0]), number("mu.max", v[1])
    if not _is_number(v):
        raise InputError(
            "mu",
            f"expected a number, found {describe(v)} (for a friction interval: {MU_INTERVAL})",
        )
    return number("mu", v), None


def bound(key: str, v: Any) -> float:
    """An uncertainty bound in degrees (None is 0, as null in a part file)."""
    if v is None:
        return 0.0
    return number(f"uncertainty.{key}", v, "a number of degrees")


EDGE_NUMBER = (
    "an edge number K >= 1 (the paper's e1..en, as the outputs name edges: e1 the longest, "
    "counter-clockwise)"
)


def avoid_edges(v: Any) -> Tuple[int, ...]:
    """Untouchable edges: the paper's 1-based numbers (their range is checked against the
    part)."""
    if v is None:
        return ()
    if isinstance(v, (str, bytes, dict)) or not isinstance(v, (Sequence, np.ndarray, set, frozenset)):
        raise InputError(
            "avoid_edges",
            "expected a list of edge numbers such as [1, 3] (the paper's 1-based e1..en, as the "
            f"outputs name edges), found {describe(v)}",
        )
    items = sorted(v) if isinstance(v, (set, frozenset)) else list(v)
    out = []
    for i, k in enumerate(items):
        ok = isinstance(k, (int, np.integer)) and not isinstance(k, (bool, np.bool_))
        if not ok or not 1 <= int(k) < 2**64:
            raise InputError(f"avoid_edges[{i}]", f"expected {EDGE_NUMBER}, found {describe(k)}")
        out.append(int(k))
    return tuple(out)


def angle(field: str, v: Any) -> float:
    """A move's angle (degrees); finiteness is checked by the extension (the CLI's words)."""
    return number(field, v, "a number of degrees")


def choice(field: str, v: Any, names: Sequence[str], what: str) -> str:
    if not isinstance(v, str):
        raise InputError(field, f"expected {what} name ({', '.join(names)}), found {describe(v)}")
    return v
