"""raytri.mesh.load_stl and save_stl: both formats, merged vertices, bad files refused."""

import struct

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from raytri import mesh, shapes
from raytri.mesh import load_stl, save_stl


def triangles(V, F):
    """Return the mesh as sorted coordinate triples (whatever the vertex numbering)."""
    return sorted(tuple(map(tuple, V[f].tolist())) for f in F)


def binary(corners, header=b"binary", count=None):
    corners = np.asarray(corners, dtype="<f4").reshape(-1, 3, 3)
    n = len(corners) if count is None else count
    records = b"".join(b"\0" * 12 + c.tobytes() + b"\0\0" for c in corners)
    return header.ljust(80, b" ") + struct.pack("<I", n) + records


ASCII_CUBE_FACET = """solid one
  facet normal 0 0 1
    outer loop
      vertex 0 0 0
      vertex 1 0 0
      vertex 0 1 0
    endloop
  endfacet
endsolid one
"""


@pytest.mark.parametrize("make", list(shapes.BUILT_INS.values()))
@pytest.mark.parametrize("ascii", [False, True])
def test_round_trip(make, ascii):
    V, F = make()
    if not ascii:
        V = V.astype(np.float32).astype(np.float64)  # binary STL holds float32
    V2, F2 = load_stl(save_stl(V, F, ascii=ascii))
    assert triangles(V2, F2) == triangles(V, F)
    assert len(V2) == len(np.unique(V, axis=0))  # identical corners are merged
    assert mesh.is_closed(F2)
    assert F2.dtype == np.int64
    assert V2.dtype == np.float64


@settings(max_examples=50)
@given(st.lists(st.floats(-1e6, 1e6, allow_nan=False, width=32), min_size=9, max_size=90))
def test_round_trip_of_random_triangles(values):
    values = values[: len(values) // 9 * 9]
    corners = np.array(values, dtype=np.float64).reshape(-1, 3, 3)
    for data in (binary(corners), binary(corners, header=b"solid but binary")):
        V, F = load_stl(data)
        assert np.array_equal(V[F], corners + 0.0)
    ascii = "solid t\n" + "".join(
        "facet normal 0 0 0\nouter loop\n"
        + "".join("vertex {!r} {!r} {!r}\n".format(*map(float, p)) for p in tri)
        + "endloop\nendfacet\n"
        for tri in corners
    )
    V, F = load_stl((ascii + "endsolid t\n").encode())
    assert np.array_equal(V[F], corners + 0.0)


def test_binary_whose_header_says_solid_is_binary():
    data = binary([[0, 0, 0, 1, 0, 0, 0, 1, 0]], header=b"solid looks like ascii")
    V, F = load_stl(data)
    assert F.tolist() == [[0, 2, 1]] or len(V) == 3
    assert np.array_equal(V[F][0], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])


def test_ascii_facet():
    V, F = load_stl(ASCII_CUBE_FACET.encode())
    assert np.array_equal(V[F][0], [[0, 0, 0], [1, 0, 0], [0, 1, 0]])
    two = ASCII_CUBE_FACET + ASCII_CUBE_FACET.replace("one", "two")
    V, F = load_stl(two.encode())
    assert len(F) == 2
    assert len(V) == 3


def test_minus_zero_is_merged_with_zero():
    V, _F = load_stl(binary([[0, 0, 0, 1, 0, 0, 0, 1, 0], [-0.0, 0, 0, 0, 1, 0, 0, 0, 1]]))
    assert len(V) == 4


@pytest.mark.parametrize(
    ("data", "word"),
    [
        (b"", "empty"),
        (b"\0" * 40, "truncated"),
        (binary([[0] * 9])[:-10], "truncated"),
        (binary([[0] * 9]) + b"\0" * 7, "does not match"),
        (binary([[0] * 9], count=0), r"does not match|no triangles"),
        (binary([[np.nan, 0, 0, 1, 0, 0, 0, 1, 0]]), "non-finite"),
        (binary([[np.inf, 0, 0, 1, 0, 0, 0, 1, 0]]), "non-finite"),
        (ASCII_CUBE_FACET.replace("vertex 1 0 0", "vertex 1 0").encode(), "malformed"),
        (ASCII_CUBE_FACET.replace("vertex 1 0 0", "vertex 1 nan 0").encode(), "malformed"),
        (ASCII_CUBE_FACET.replace("vertex 1 0 0", "vertex 1 1_0 0").encode(), "malformed"),
        (ASCII_CUBE_FACET.replace("vertex 1 0 0", "vertex 1.0.0 0 0").encode(), "malformed"),
        (ASCII_CUBE_FACET.replace("vertex 1 0 0", "vertex 1e999 0 0").encode(), "non-finite"),
        (ASCII_CUBE_FACET.replace("endloop", "endlop").encode(), "malformed"),
        (ASCII_CUBE_FACET.replace("endsolid one", "").encode(), "endsolid"),
        ("solid é\nendsolid".encode(), "ASCII"),
        (b"solid x\nendsolid x\n", "no facets"),
    ],
)
def test_bad_files_are_refused(data, word):
    with pytest.raises(ValueError, match=word):
        load_stl(data)


def test_binary_with_no_triangles_is_refused():
    with pytest.raises(ValueError, match="triangle"):
        load_stl(b"\0" * 84)


@pytest.mark.parametrize("data", ["solid", bytearray(b"solid"), None, [1, 2], memoryview(b"x")])
def test_anything_but_bytes_is_a_type_error(data):
    with pytest.raises(TypeError, match="data must be bytes"):
        load_stl(data)


def test_the_triangle_count_has_a_limit(monkeypatch):
    data = binary([[0, 0, 0, 1, 0, 0, 0, 1, 0]] * 3)
    monkeypatch.setattr(mesh, "MAX_TRIANGLES", 2)
    with pytest.raises(ValueError, match="limit"):
        load_stl(data)
    # A huge count in the header is refused without reading (or allocating) anything.
    monkeypatch.undo()
    with pytest.raises(ValueError, match=r"limit|truncated"):
        load_stl(b"\0" * 80 + struct.pack("<I", 2**32 - 1) + b"\0" * 50)


def test_a_large_file_loads_and_voxelizes():
    # 200,000 triangles (the bench script does 1,000,000): vectorised throughout.
    V, F = shapes.torus(n_major=500, n_minor=200)
    data = save_stl(V, F)
    V2, F2 = load_stl(data)
    assert len(F2) == 200_000
    assert len(V2) == len(V)
    grid = mesh.voxelize(V2, F2, (32, 32, 32))
    assert 0 < grid.sum() < grid.size
