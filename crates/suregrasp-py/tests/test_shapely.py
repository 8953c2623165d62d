"""A shapely Polygon is accepted where vertices are (shapely is optional: skipped without it)."""

from __future__ import annotations

import pytest

import suregrasp

shapely = pytest.importorskip("shapely")
from shapely.geometry import MultiPolygon, Point, Polygon  # noqa: E402

TRI = [(0, 0), (10, 0), (3, 2.5)]


def test_polygon_is_its_exterior_ring():
    from_list = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")
    from_shapely = suregrasp.Part(Polygon(TRI), (2.6, 1.0), mu=0.25, name="triangle")
    assert from_shapely.to_dict() == from_list.to_dict()
    assert from_shapely.plan().to_json() == from_list.plan().to_json()
    # No spurious "repeated vertex" warning from the ring's closing point.
    assert from_shapely.warnings == ()


def test_holes_do_not_matter_and_3d_rings_drop_z():
    square = [(0, 0), (10, 0), (10, 10), (0, 10)]
    holed = Polygon(square, [[(4, 4), (6, 4), (6, 6), (4, 6)]])
    plain = suregrasp.Part(square, mu=0.3)
    assert suregrasp.Part(holed, mu=0.3).to_dict()["vertices"] == plain.to_dict()["vertices"]
    z = Polygon([(x, y, 7.0) for x, y in square])
    assert suregrasp.Part(z, mu=0.3).to_dict() == plain.to_dict()


def test_other_geometries_are_rejected():
    multi = MultiPolygon([Polygon(TRI), Polygon([(20, 0), (30, 0), (25, 5)])])
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Part(multi, mu=0.25)
    assert info.value.field == "vertices"
    assert "found a shapely MultiPolygon" in info.value.problem
    with pytest.raises(suregrasp.InputError, match="found a shapely Point"):
        suregrasp.Part(Point(0, 0), mu=0.25)
    with pytest.raises(suregrasp.InputError, match="needs at least 3 distinct points, found 0"):
        suregrasp.Part(Polygon(), mu=0.25)


def test_a_cof_polygon_may_be_a_shapely_polygon():
    square = [(2.3, 0.7), (2.9, 0.7), (2.9, 1.3), (2.3, 1.3)]
    tri = suregrasp.Part(TRI, (2.6, 1.0), mu=0.25, name="triangle")
    from_shapely = suregrasp.CofRegion.polygon(Polygon(square))
    assert from_shapely == suregrasp.CofRegion.polygon(square)
    a = tri.analyse(cof=from_shapely)
    assert a.cof_region == {"kind": "polygon", "vertices": [list(p) for p in square]}
    assert a.plan().to_json() == tri.analyse(cof={"polygon": square}).plan().to_json()
    with pytest.raises(suregrasp.InputError, match='field "cof.polygon": expected a shapely Polygon, found a shapely Point'):
        suregrasp.CofRegion.polygon(Point(2.6, 1.0))
