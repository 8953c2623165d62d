"""numpy in and out: arrays of any real dtype are accepted as vertices (and give the same part
as lists); arrays of the wrong shape or dtype are rejected, saying what was expected and what
was given; every array handed out is float64, ``(k, 2)`` and read-only."""

from __future__ import annotations

import numpy as np
import pytest

import suregrasp

TRI = [[0, 0], [10, 0], [3, 2.5]]
SQUARE = [[0, 0], [10, 0], [10, 10], [0, 10]]


def _same(a: suregrasp.Part, b: suregrasp.Part) -> None:
    assert a.to_dict() == b.to_dict()
    assert a.plan().to_json() == b.plan().to_json()


@pytest.mark.parametrize("dtype", [np.float64, np.float32, np.int64, np.int32, np.int8, np.uint16, np.float16])
def test_real_dtypes_are_accepted(dtype):
    as_list = suregrasp.Part(SQUARE, (5, 5), mu=0.25)
    as_array = suregrasp.Part(np.array(SQUARE, dtype=dtype), np.array([5, 5], dtype=dtype), mu=np.float32(0.25))
    _same(as_list, as_array)


def test_float32_values_are_taken_as_they_are():
    # float32 rounds 2.5 exactly but not 0.1: the part is built from the float32 value.
    v = np.array([[0, 0], [10, 0], [3, 0.1]], dtype=np.float32)
    p = suregrasp.Part(v, mu=0.25)
    assert p.to_dict()["vertices"][2][1] == float(np.float32(0.1))


def test_views_and_fortran_order_are_accepted():
    big = np.array([[0, 0, 9], [10, 0, 9], [3, 2.5, 9]], dtype=np.float64)
    _same(suregrasp.Part(TRI, mu=0.25), suregrasp.Part(big[:, :2], mu=0.25))
    _same(suregrasp.Part(TRI, mu=0.25), suregrasp.Part(np.asfortranarray(np.array(TRI, float)), mu=0.25))
    rows = np.array(TRI, dtype=float)[::-1]  # the other winding, a negative stride
    _same(suregrasp.Part(TRI[::-1], mu=0.25), suregrasp.Part(rows, mu=0.25))
    # A list of 1-D arrays is a list of points.
    _same(suregrasp.Part(TRI, mu=0.25), suregrasp.Part([np.array(p, float) for p in TRI], mu=0.25))


@pytest.mark.parametrize(
    "array,shape",
    [
        (np.zeros((3, 3)), "(3, 3)"),
        (np.zeros(6), "(6,)"),
        (np.zeros((3, 2, 1)), "(3, 2, 1)"),
        (np.zeros((2, 3)), "(2, 3)"),
        (np.ones(()), "()"),
    ],
)
def test_wrong_shapes_are_rejected(array, shape):
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Part(array, mu=0.25)
    assert info.value.field == "vertices"
    assert info.value.problem == (
        f"expected a numpy array of shape (n, 2), one [x, y] row per vertex, got shape {shape}"
    )


@pytest.mark.parametrize(
    "array",
    [
        np.array(TRI, dtype=complex),
        np.array(TRI, dtype=object),
        np.array(TRI).astype(str),
        np.ones((3, 2), dtype=bool),
        np.zeros((3, 2), dtype="m8[s]"),
    ],
    ids=["complex", "object", "str", "bool", "timedelta"],
)
def test_wrong_dtypes_are_rejected(array):
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Part(array, mu=0.25)
    assert info.value.field == "vertices"
    assert info.value.problem == (
        f"expected a numpy array of real numbers (a float or integer dtype), got dtype {array.dtype}"
    )


def test_non_finite_entries_are_named_by_index():
    v = np.array([[0, 0], [10, 0], [3, np.nan]])
    with pytest.raises(suregrasp.InputError) as info:
        suregrasp.Part(v, mu=0.25)
    assert (info.value.field, info.value.problem) == ("vertices[2][1]", "the number is not finite")
    with pytest.raises(suregrasp.InputError, match=r'field "cof\[1\]": the number is not finite'):
        suregrasp.Part(TRI, np.array([1.0, np.inf]), mu=0.25)
    with pytest.raises(suregrasp.InputError, match=r'field "cof": expected a point'):
        suregrasp.Part(TRI, np.zeros((1, 2)), mu=0.25)


def test_empty_arrays_reach_the_core_check():
    with pytest.raises(suregrasp.InputError, match="needs at least 3 distinct points, found 0"):
        suregrasp.Part(np.zeros((0, 2)), mu=0.25)


def test_arrays_out_are_float64_pairs_and_read_only():
    p = suregrasp.Part(np.array(TRI, dtype=np.int64) * 2, mu=0.25)
    assert p.vertices.dtype == np.float64 and p.vertices.shape == (3, 2)
    with pytest.raises(ValueError):
        p.vertices[0, 0] = 1.0
    d = p.analyse().diagram("squeeze-grasp")
    for r in d.regions:
        for poly in r.polygons + r.holes:
            assert poly.dtype == np.float64 and poly.ndim == 2 and poly.shape[1] == 2
            assert not poly.flags.writeable
            # delta across [0, 180], phi up [0, 360], as in the JSON.
            assert (poly[:, 0] >= 0).all() and (poly[:, 0] <= 180).all()
            assert (poly[:, 1] >= 0).all() and (poly[:, 1] <= 360).all()
        assert [poly.tolist() for poly in r.polygons] == r.to_dict()["polygons"]
    segs = d.segments()
    assert segs.shape == (len(d.boundaries), 2, 2)
    assert d.segments("seek").shape[1:] == (2, 2)
    assert len(d.segments("no-such-kind")) == 0


def test_numpy_scalars_are_numbers_everywhere():
    p = suregrasp.Part(TRI, (np.float64(2.6), np.int64(1)), mu=(np.float32(0.25), np.float64(0.5)))
    a = p.analyse(phi=np.int16(2), ori=np.float64(3), avoid_edges=np.array([2]))
    assert a.avoided_edges == (2,)
    q = a.query(np.float32(10), np.int64(90), "squeeze")
    assert q.phi == 10.0 and q.delta == 90.0
    with pytest.raises(suregrasp.InputError, match=r'avoid_edges\[0\]'):
        p.analyse(avoid_edges=np.array([1.0]))
