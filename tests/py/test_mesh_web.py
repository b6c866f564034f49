"""raytri.mesh_web: the worker's entry points take and give only str and bytes, never raise."""

import json
import struct

import numpy as np
import pytest

from raytri import mesh, mesh_web, shapes
from test_mesh_reference import BUNNY


def unframe(data: bytes):
    assert isinstance(data, bytes)
    (length,) = struct.unpack_from("<I", data, 0)
    header = json.loads(data[4 : 4 + length])
    return header, data[4 + length :]


def test_builtin_crossings_voxelize_closest():
    answer = json.loads(mesh_web.load_builtin("split-cube"))
    assert answer["ok"]
    assert answer["faces"] == 48
    assert answer["closed"]
    assert answer["bounds"] == [[0, 0, 0], [2, 2, 2]]
    V, F = shapes.split_cube()
    data = json.loads(mesh_web.crossings(json.dumps({"P": [0.5, 0.5, -1], "r": [0, 0, 1]})))
    expected = mesh.crossings([0.5, 0.5, -1], [0, 0, 1], V, F).to_dict()
    assert data.pop("ok")
    assert data.pop("seconds") >= 0
    assert data == expected
    assert data["count"] == 2
    assert data["naive_count"] == 4
    header, bits = unframe(mesh_web.voxelize(json.dumps({"shape": [5, 6, 7]})))
    assert header["ok"]
    assert header["shape"] == [5, 6, 7]
    assert header["bytes"] == len(bits)
    grid = np.unpackbits(np.frombuffer(bits, np.uint8), count=5 * 6 * 7).reshape(5, 6, 7)
    assert np.array_equal(grid.astype(bool), mesh.voxelize(V, F, (5, 6, 7)))
    assert header["filled"] == int(grid.sum())
    near = json.loads(mesh_web.closest(json.dumps({"P": [1, 1, 1.5]})))
    assert near["ok"]
    assert near["signed_distance"] == -0.5
    assert near["inside"]


def test_contains_and_mesh_bytes():
    mesh_web.load_builtin("octahedron")
    points = np.array([[0, 0, 0], [1, 0, 0], [0, 0, 3], [0.5, 0.5, 0.5]], dtype="<f8")
    header, payload = unframe(mesh_web.contains(points.tobytes()))
    assert header["ok"]
    assert list(payload) == [1, 1, 0, 1]
    assert header["inside"] == 3
    header, payload = unframe(mesh_web.contains(points.tobytes(), "true"))
    assert header["ok"]
    assert len(payload) == 4
    header, payload = unframe(mesh_web.mesh_bytes())
    assert header == {"ok": True, "vertices": 6, "faces": 8}
    V = np.frombuffer(payload[: 6 * 12], "<f4").reshape(6, 3)
    F = np.frombuffer(payload[6 * 12 :], "<u4").reshape(8, 3)
    assert np.array_equal(V, shapes.octahedron()[0])
    assert np.array_equal(F, shapes.octahedron()[1])


def test_load_stl_and_json():
    V, F = shapes.l_prism()
    answer = json.loads(mesh_web.load_stl(mesh.save_stl(V, F)))
    assert answer["ok"]
    assert answer["faces"] == 20
    assert answer["closed"]

    class JsBytes:  # what Pyodide hands over for a Uint8Array
        def to_bytes(self):
            return mesh.save_stl(V, F, ascii=True)

    assert json.loads(mesh_web.load_stl(JsBytes()))["ok"]
    text = json.dumps({"positions": V.tolist(), "cells": F.tolist()})
    assert json.loads(mesh_web.load_json(text))["faces"] == 20
    if BUNNY.exists():
        Vb, Fb = shapes.parse_js_mesh(BUNNY.read_text())
        text = json.dumps({"positions": Vb.tolist(), "cells": Fb.tolist()})
        answer = json.loads(mesh_web.load_json(text))
        assert answer["ok"]
        assert answer["faces"] == 3674
        assert answer["closed"]


@pytest.mark.parametrize(
    ("call", "word"),
    [
        (lambda: mesh_web.load_builtin("teapot"), "name"),
        (lambda: mesh_web.load_builtin(3), "name"),
        (lambda: mesh_web.load_stl(b""), "empty"),
        (lambda: mesh_web.load_stl("solid"), "bytes"),
        (lambda: mesh_web.load_json("{"), "JSON"),
        (lambda: mesh_web.load_json("[]"), "object"),
        (lambda: mesh_web.load_json('{"positions": [[0,0,0]], "cells": [[0,0,1]]}'), "faces"),
        (lambda: mesh_web.crossings('{"P": [0, 0, 0]}'), "missing r"),
        (lambda: mesh_web.crossings('{"P": [0, 0, "x"], "r": [0, 0, 1]}'), "P"),
        (lambda: mesh_web.crossings(None), "JSON"),
        (lambda: mesh_web.closest('{"P": [NaN, 0, 0]}'), "P"),
        (lambda: mesh_web.voxelize('{"shape": [4, 4]}'), "shape"),
        (lambda: mesh_web.voxelize('{"shape": [9999, 9999, 9999]}'), "limit"),
        (lambda: mesh_web.voxelize('{"shape": [4, 4, 4], "bounds": [[0,0,0],[0,1,1]]}'), "bounds"),
        (lambda: mesh_web.contains(b"\0" * 10), "24 bytes"),
        (lambda: mesh_web.contains(b"", "maybe"), "naive"),
    ],
)
def test_errors_are_answers_not_exceptions(call, word):
    mesh_web.load_builtin("torus")
    answer = call()
    data = unframe(answer)[0] if isinstance(answer, bytes) else json.loads(answer)
    assert data["ok"] is False
    assert word in data["error"], data["error"]


def test_voxelize_a_slab_at_a_time():
    mesh_web.load_builtin("torus")
    request = {"shape": [7, 5, 6]}
    whole_header, whole_bits = unframe(mesh_web.voxelize(json.dumps(request)))
    for i0, i1 in [(0, 3), (3, 4)]:
        header, payload = unframe(mesh_web.voxelize(json.dumps({**request, "rows": [i0, i1]})))
        assert header == {"ok": True, "done": i1, "total": 7, "seconds": header["seconds"]}
        assert payload == b""
    header, bits = unframe(mesh_web.voxelize(json.dumps({**request, "rows": [4, 7]})))
    assert bits == whole_bits
    assert header["filled"] == whole_header["filled"]
    assert header["shape"] == [7, 5, 6]


@pytest.mark.parametrize("rows", [[3, 5], [0, 3, 9], [1, 2]])
def test_voxelize_slabs_must_continue_the_grid(rows):
    mesh_web.load_builtin("torus")
    unframe(mesh_web.voxelize(json.dumps({"shape": [7, 5, 6], "rows": [0, 2]})))
    header, _ = unframe(mesh_web.voxelize(json.dumps({"shape": [7, 5, 6], "rows": rows})))
    assert header["ok"] is False
    assert "rows" in header["error"]
    # A new mesh forgets a grid half made.
    unframe(mesh_web.voxelize(json.dumps({"shape": [7, 5, 6], "rows": [0, 2]})))
    mesh_web.load_builtin("split-cube")
    header, _ = unframe(mesh_web.voxelize(json.dumps({"shape": [7, 5, 6], "rows": [2, 7]})))
    assert header["ok"] is False


def test_no_mesh_loaded():
    mesh_web._state.clear()
    assert "no mesh" in json.loads(mesh_web.crossings('{"P": [0,0,0], "r": [0,0,1]}'))["error"]
    assert unframe(mesh_web.mesh_bytes())[0]["ok"] is False
