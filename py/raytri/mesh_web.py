"""The browser's entry points for meshes: strings and bytes in, strings and bytes out.

The worker keeps one mesh in this module's state and calls these functions with only ``str``
and ``bytes`` (in Pyodide a JavaScript ``Uint8Array`` is accepted too, read once with its
``to_bytes()``). None of them raises: a failure is ``{"ok": false, "error": "…"}``.

Loading (each answers JSON ``{"ok": true, "name", "vertices": n, "faces": m, "closed",
"bounds": [lo, hi], "seconds"}`` and replaces the current mesh):

- ``load_stl(data: bytes) -> str``: a binary or ASCII STL file (:func:`raytri.mesh.load_stl`).
- ``load_builtin(name: str) -> str``: ``"split-cube"``, ``"octahedron"``, ``"l-prism"`` or
  ``"torus"`` (:data:`raytri.shapes.BUILT_INS`).
- ``load_json(text: str) -> str``: ``{"positions": [[x, y, z], …], "cells": [[i, j, k], …]}``
  (e.g. the npm package ``bunny``, whose arrays the page can pass as they are).

Using the current mesh:

- ``mesh_bytes() -> bytes``: the mesh to draw, framed (below): header ``{"ok", "vertices": n,
  "faces": m}``, then n·3 float32 positions and m·3 uint32 indices, little-endian.
- ``crossings(scene_json: str) -> str``: ``{"P": [x, y, z], "r": [x, y, z]}`` →
  ``{"ok": true, **Crossings.to_dict()}`` (``count``, ``naive_count``, ``on_surface``,
  ``inside``, ``crossings``: [{``triangle``, ``alpha``, ``u``, ``v``, ``point``, ``entering``,
  ``boundary``, ``counted``, ``ahead``}], sorted by α) and ``"seconds"``.
- ``contains(points: bytes, naive_json: str = "false") -> bytes``: k points as 3k float64 →
  framed: header ``{"ok", "count": k, "inside": number inside, "seconds"}`` then k uint8 (1
  inside). ``naive_json`` ``"true"`` counts like the naive inclusive test (for teaching).
- ``voxelize(request_json: str) -> bytes``: ``{"shape": [nx, ny, nz], "bounds": [lo, hi]}``
  (bounds optional: the mesh's box) → framed: header ``{"ok", "shape", "bounds", "filled":
  cells inside, "seconds", "bytes"}`` then the grid as ``numpy.packbits`` of the C-order
  bool array (index (i, j, k) is bit ``(i·ny + j)·nz + k``, most significant bit first).
  ``"rows": [i0, i1]`` makes the grid a slab at a time (see :func:`voxelize`).
- ``closest(point_json: str) -> str``: ``{"P": [x, y, z]}`` →
  ``{"ok": true, **MeshClosest.to_dict(), "seconds"}``.

Framing of the ``bytes`` answers: a little-endian uint32 L, L bytes of UTF-8 JSON (the
header), then the payload. On failure the header is ``{"ok": false, "error": "…"}`` and there
is no payload.
"""

import json
import struct
import time

import numpy as np

from . import mesh, shapes

_state: dict[str, object] = {}


def _frame(header: dict[str, object], payload: bytes = b"") -> bytes:
    """Return the framed answer: uint32 length, JSON header, payload."""
    text = json.dumps(header, allow_nan=False).encode("utf-8")
    return struct.pack("<I", len(text)) + text + payload


def _error(error: Exception) -> dict[str, object]:
    """Return the failure answer for an exception (input errors keep their message)."""
    if isinstance(error, ValueError | TypeError):
        return {"ok": False, "error": str(error)}
    return {"ok": False, "error": f"internal error ({type(error).__name__}: {error})"}


def _as_bytes(data: object) -> object:
    """Copy a JsProxy of a Uint8Array into bytes; leave anything else as it is."""
    return data.to_bytes() if hasattr(data, "to_bytes") else data


def _json(text: object, what: str) -> dict:
    """Parse a JSON object, or raise ValueError / TypeError naming ``what``."""
    if not isinstance(text, str):
        raise TypeError(f"{what} must be a JSON string, got {type(text).__name__}")
    try:
        value = json.loads(text)
    except (ValueError, RecursionError):
        raise ValueError(f"{what} is not valid JSON") from None
    if not isinstance(value, dict):
        raise TypeError(f"{what} must be a JSON object")
    return value


def _keep(name: str, vertices: object, faces: object, started: float) -> str:
    """Check and store a mesh; answer its summary."""
    solid = mesh.Mesh(vertices, faces)
    vertices, faces = solid.vertices, solid.faces
    _state.clear()
    _state.update(name=name, mesh=solid)
    lo, hi = solid.bounds
    return json.dumps(
        {
            "ok": True,
            "name": name,
            "vertices": len(vertices),
            "faces": len(faces),
            "closed": mesh.is_closed(faces),
            "bounds": [lo.tolist(), hi.tolist()],
            "seconds": time.perf_counter() - started,
        }
    )


def _current_mesh() -> mesh.Mesh:
    """Return the current mesh (see :class:`raytri.mesh.Mesh`), or raise ValueError when none."""
    if "mesh" not in _state:
        raise ValueError("no mesh is loaded: call load_stl, load_builtin or load_json first")
    return _state["mesh"]


def _current() -> tuple[np.ndarray, np.ndarray]:
    """Return the current mesh's vertices and faces."""
    solid = _current_mesh()
    return solid.vertices, solid.faces


def load_stl(data: object) -> str:
    """Load an STL file (bytes) as the current mesh; answer its summary as JSON."""
    started = time.perf_counter()
    try:
        vertices, faces = mesh.load_stl(_as_bytes(data))
        return _keep("stl", vertices, faces, started)
    except Exception as error:  # noqa: BLE001 - the worker must always get an answer
        return json.dumps(_error(error))


def load_builtin(name: object) -> str:
    """Load a built-in mesh by name as the current mesh; answer its summary as JSON."""
    started = time.perf_counter()
    try:
        if not isinstance(name, str) or name not in shapes.BUILT_INS:
            known = ", ".join(shapes.BUILT_INS)
            raise ValueError(f"name must be one of {known}, got {name!r}")
        vertices, faces = shapes.BUILT_INS[name]()
        return _keep(name, vertices, faces, started)
    except Exception as error:  # noqa: BLE001
        return json.dumps(_error(error))


def load_json(text: object) -> str:
    """Load ``{"positions": …, "cells": …}`` as the current mesh; answer its summary."""
    started = time.perf_counter()
    try:
        value = _json(text, "the mesh")
        if "positions" not in value or "cells" not in value:
            raise ValueError("the mesh needs 'positions' and 'cells'")
        return _keep("json", value["positions"], value["cells"], started)
    except Exception as error:  # noqa: BLE001
        return json.dumps(_error(error))


def mesh_bytes() -> bytes:
    """Return the current mesh framed: float32 positions, then uint32 indices."""
    try:
        vertices, faces = _current()
        header = {"ok": True, "vertices": len(vertices), "faces": len(faces)}
        payload = vertices.astype("<f4").tobytes() + faces.astype("<u4").tobytes()
        return _frame(header, payload)
    except Exception as error:  # noqa: BLE001
        return _frame(_error(error))


def crossings(scene_json: object) -> str:
    """Answer every crossing of the line P + αr with the current mesh, as JSON."""
    started = time.perf_counter()
    try:
        scene = _json(scene_json, "the scene")
        missing = [key for key in ("P", "r") if key not in scene]
        if missing:
            raise ValueError(f"missing {', '.join(missing)} in the scene")
        answer = _current_mesh().crossings(scene["P"], scene["r"]).to_dict()
        answer = {"ok": True, **answer, "seconds": time.perf_counter() - started}
        return json.dumps(answer, allow_nan=False)
    except Exception as error:  # noqa: BLE001
        return json.dumps(_error(error))


def contains(points: object, naive_json: object = "false") -> bytes:
    """Answer which of k points (3k float64 bytes) are inside the current mesh, framed."""
    started = time.perf_counter()
    try:
        data = _as_bytes(points)
        if not isinstance(data, bytes):
            raise TypeError(f"points must be bytes, got {type(data).__name__}")
        if len(data) % 24:
            raise ValueError("points must be whole float64 triples (24 bytes each)")
        if naive_json not in ("true", "false"):
            raise ValueError(f"naive_json must be 'true' or 'false', got {naive_json!r}")
        naive = naive_json == "true"
        vertices, faces = _current()
        P = np.frombuffer(data, dtype="<f8").reshape(-1, 3)
        inside = mesh.contains(P, vertices, faces, naive=naive)
        header = {
            "ok": True,
            "count": len(P),
            "inside": int(inside.sum()),
            "seconds": time.perf_counter() - started,
        }
        return _frame(header, inside.astype(np.uint8).tobytes())
    except Exception as error:  # noqa: BLE001
        return _frame(_error(error))


def voxelize(request_json: object) -> bytes:
    """Voxelize the current mesh; answer the packed grid, framed with its header.

    With ``"rows": [i0, i1]`` in the request only that slab of x rows is made, into a grid
    kept here between calls: the first slab starts at 0, each next one where the last ended,
    and until the last (i1 = nx) the answer is only ``{"ok", "done": i1, "total": nx}``.
    """
    started = time.perf_counter()
    try:
        request = _json(request_json, "the request")
        if "shape" not in request:
            raise ValueError("missing shape in the request")
        solid = _current_mesh()
        shape = request["shape"]
        shape = tuple(shape) if isinstance(shape, list) else shape
        bounds = request.get("bounds")
        if bounds is None:
            bounds = solid.bounds
        rows = request.get("rows")
        if rows is None:
            grid = solid.voxelize(shape, bounds)
            seconds = time.perf_counter() - started
        else:
            grid, seconds = _voxelize_rows(solid, shape, bounds, rows, started)
            if grid is None:
                return _frame({"ok": True, "done": rows[1], "total": shape[0], "seconds": seconds})
        packed = np.packbits(grid, axis=None).tobytes()
        lo, hi = (np.asarray(b, dtype=np.float64).tolist() for b in bounds)
        header = {
            "ok": True,
            "shape": list(grid.shape),
            "bounds": [lo, hi],
            "filled": int(grid.sum()),
            "seconds": seconds,
            "bytes": len(packed),
        }
        return _frame(header, packed)
    except Exception as error:  # noqa: BLE001
        _state.pop("grid", None)
        return _frame(_error(error))


def _voxelize_rows(solid, shape, bounds, rows, started):
    """Fill one slab of the kept grid; return (the grid when complete else None, seconds)."""
    slab = solid.voxelize(shape, bounds, rows=rows)
    i0, i1 = rows
    key = (tuple(shape), json.dumps(np.asarray(bounds, dtype=np.float64).tolist()))
    if i0 == 0:
        _state["grid"] = {
            "key": key,
            "cells": np.zeros(shape, dtype=bool),
            "next": 0,
            "seconds": 0.0,
        }
    kept = _state.get("grid")
    if kept is None or kept["key"] != key or kept["next"] != i0:
        _state.pop("grid", None)
        raise ValueError(
            "rows must continue the grid begun with rows [0, …] for the same shape and bounds"
        )
    kept["cells"][i0:i1] = slab
    kept["next"] = i1
    kept["seconds"] += time.perf_counter() - started
    if i1 < shape[0]:
        return None, kept["seconds"]
    _state.pop("grid")
    return kept["cells"], kept["seconds"]


def closest(point_json: object) -> str:
    """Answer the nearest surface point of the current mesh to P, as JSON."""
    started = time.perf_counter()
    try:
        request = _json(point_json, "the request")
        if "P" not in request:
            raise ValueError("missing P in the request")
        answer = _current_mesh().closest_point(request["P"]).to_dict()
        answer = {"ok": True, **answer, "seconds": time.perf_counter() - started}
        return json.dumps(answer, allow_nan=False)
    except Exception as error:  # noqa: BLE001
        return json.dumps(_error(error))
