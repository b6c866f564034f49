"""From one triangle to a solid: rays through a closed triangle mesh, in numpy.

A mesh is ``vertices`` ((n, 3) float64) and ``faces`` ((m, 3) int64 indices into vertices),
each face the lecture's triangle v1 v2 v3 with e12 = v2 − v1, e13 = v3 − v1, n = e12 × e13
(outward for a consistently oriented closed mesh). A point is inside a closed surface when a
ray from it crosses the surface an odd number of times.

- :func:`load_stl` / :func:`save_stl`: binary and ASCII STL, vertices merged.
- :func:`crossings`: every crossing of the line P + αr, the lecture's system
  [−r e12 e13][α u v]ᵀ = P − v1 solved for all M triangles in one vectorised call.
- :func:`contains`: strictly inside, by the parity of crossings along a +z ray.
- :func:`voxelize`: a grid of cells, one +z ray per column of cells.
- :func:`closest_point`: the nearest point of the surface, the distance signed by
  :func:`contains`.
- :class:`Mesh`: a checked mesh kept for many queries (its ``crossings``, ``closest_point``
  and ``voxelize`` skip the checks and gathers the functions above make on every call).

The tie rule (why an edge is counted once)
------------------------------------------
A ray through a shared edge meets both triangles of the edge on their boundary; an inclusive
test (0 ≤ u, 0 ≤ v, u + v ≤ 1) counts that one crossing of the surface twice, and a strict
one zero times; both break the parity. Here the ray's origin is moved symbolically by
(ε, ε², 0) in the coordinates of the plane across the ray (simulation of simplicity), ε > 0
smaller than any number the data can make. The moved line passes through no edge and no
vertex, so it crosses the surface only in the interior of triangles, each crossing once.
In the tests that decide a crossing, the signs of det[r, a − P, b − P] for the edge a → b,
only an exact zero is affected: it is replaced by the sign of the perturbation's term,
det[r, d1, a − b], or if that is zero det[r, d2, a − b] (d1, d2 the two axes after r's
largest component; for r = +z, d1 = x, d2 = y). That depends on the edge alone and flips
with its direction, so of two triangles sharing an edge exactly one owns the crossing, and
of the triangles around a vertex exactly the one the moved line enters. A triangle parallel
to r (r·n = 0) is never crossed by the moved line.

Every sign is exact: each determinant is computed in float64 with a rigorous error bound
(Shewchuk's static filter) and, where the bound cannot decide, again in exact integer
arithmetic (float64 numbers are integers times a common power of two). So verdicts equal
exact arithmetic on the float64 inputs, however the mesh is scaled or shifted.

Strictly inside: a point exactly on a triangle (boundary of the solid) is not inside; that
is decided exactly too. A degenerate triangle (zero area, e.g. a face with a repeated
vertex) bounds no volume: it is never crossed and a point on it alone is not "on the
surface".

Meshes that are not closed: the answer is the parity of crossings of the moved +z ray, as
for a closed mesh; it is well defined (the same every time) but is not an "inside" in any
geometric sense when some edge is used by an odd number of faces (:func:`is_closed` tells).
Orientation does not matter for :func:`contains`; it sets "entering" / "leaving" in
:func:`crossings` (entering: r·n < 0, n pointing out).
"""

import math
import struct
from dataclasses import dataclass

import numpy as np

#: The largest coordinate magnitude accepted. Within it the determinants (products of three
#: differences) neither overflow nor lose the error bound to underflow by more than _TINY.
MAX_COORDINATE = 1e75
#: The most triangles a mesh (or an STL file) may have.
MAX_TRIANGLES = 5_000_000
#: The most cells :func:`voxelize` makes (about 322³).
MAX_CELLS = 2**25
#: The most points one call of :func:`contains` takes.
MAX_POINTS = 10_000_000

_EPS = 2.0**-53
# Shewchuk's bounds for orient2d and orient3d (relative to the permanent), rounded up.
_ERR2 = (3.0 + 16.0 * _EPS) * _EPS
_ERR3 = (7.0 + 56.0 * _EPS) * _EPS
# Absolute slack for products that underflow (|coordinates| ≤ 1e75 bounds the multipliers).
_TINY = 1e-200
# Pairs (point or column, triangle) handled per numpy batch, to bound memory.
_BATCH = 1 << 20
# Up to this many (point, triangle) pairs, contains pairs them all instead of building a grid.
_FEW_PAIRS = 4096


# --------------------------------------------------------------------------------------
# Input checks
# --------------------------------------------------------------------------------------


def _float_array(name: str, value: object, width: int = 3) -> np.ndarray:
    """Return ``value`` as a C-contiguous (k, width) float64 array of allowed coordinates."""
    array = _numeric_array(name, value)
    if array.dtype.kind not in "iuf":
        raise TypeError(f"{name} must hold numbers, got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != width:
        raise ValueError(f"{name} must have shape (k, {width}), got {array.shape}")
    array = np.ascontiguousarray(array, dtype=np.float64)
    with np.errstate(invalid="ignore"):
        bad = ~(np.abs(array) <= MAX_COORDINATE)
    if bad.any():
        row = int(np.argwhere(bad)[0][0])
        raise ValueError(
            f"{name} must have finite coordinates of magnitude at most {MAX_COORDINATE:.0e}; "
            f"row {row} is {array[row].tolist()}"
        )
    # +0.0 turns -0.0 into 0.0, so that equal points are equal in their bits too.
    return array + 0.0


def _numeric_array(name: str, value: object) -> np.ndarray:
    """Return ``value`` as a numpy array, refusing strings, bools and ragged lists."""
    if isinstance(value, str | bytes | dict) or value is None:
        raise TypeError(f"{name} must be an array of numbers, got {type(value).__name__}")
    try:
        array = np.asarray(value)
    except (ValueError, TypeError):
        raise ValueError(f"{name} must be a rectangular array of numbers") from None
    if array.dtype.kind == "b":
        raise TypeError(f"{name} must hold numbers, not bools")
    if array.dtype.kind == "O":
        raise ValueError(f"{name} must be a rectangular array of numbers")
    return array


def check_mesh(vertices: object, faces: object) -> tuple[np.ndarray, np.ndarray]:
    """Check a mesh and return it as (float64 (n, 3), int64 (m, 3)) arrays.

    Parameters
    ----------
    vertices : array_like
        (n, 3) finite numbers, |x| ≤ :data:`MAX_COORDINATE`.
    faces : array_like
        (m, 3) integers, 1 ≤ m ≤ :data:`MAX_TRIANGLES`, each in 0 … n − 1.

    Returns
    -------
    tuple of numpy.ndarray
        The vertices and faces, as new arrays.

    Raises
    ------
    TypeError
        If an array holds something other than numbers (faces: integers).
    ValueError
        For a wrong shape, a non-finite or too large coordinate, an index out of range,
        no faces or too many.
    """
    vertices = _float_array("vertices", vertices)
    array = _numeric_array("faces", faces)
    if array.dtype.kind not in "iu":
        raise TypeError(f"faces must hold integer vertex indices, got dtype {array.dtype}")
    if array.ndim != 2 or array.shape[1] != 3:
        raise ValueError(f"faces must have shape (m, 3), got {array.shape}")
    if len(array) == 0:
        raise ValueError("faces must have at least one triangle")
    if len(array) > MAX_TRIANGLES:
        raise ValueError(f"faces has {len(array)} triangles, more than the limit {MAX_TRIANGLES}")
    if array.min() < 0 or array.max() >= len(vertices):
        bad = array[(array < 0) | (array >= len(vertices))][0]
        raise ValueError(
            f"faces refers to vertex {int(bad)}, but vertices has only {len(vertices)} rows"
        )
    return vertices, np.ascontiguousarray(array, dtype=np.int64)


def _points(name: str, value: object) -> np.ndarray:
    """Check (k, 3) query points."""
    points = _float_array(name, value)
    if len(points) > MAX_POINTS:
        raise ValueError(f"{name} has {len(points)} rows, more than the limit {MAX_POINTS}")
    return points


def _point(name: str, value: object) -> np.ndarray:
    """Check one point or direction: 3 finite numbers."""
    array = _numeric_array(name, value)
    if array.shape != (3,):
        raise ValueError(f"{name} must be 3 finite numbers, got shape {array.shape}")
    return _float_array(name, array[None, :])[0]


# --------------------------------------------------------------------------------------
# Exact signs of determinants
# --------------------------------------------------------------------------------------


def _exact_ints(arrays: list[np.ndarray]) -> list[np.ndarray]:
    """Return float arrays as object arrays of Python ints, all scaled by one power of 2.

    A homogeneous polynomial keeps its sign under a common positive scale, so the exact
    sign of a determinant of these integers is that of the floats.
    """
    stacked = np.stack([np.asarray(a, dtype=np.float64) for a in arrays])
    mantissa, exponent = np.frexp(stacked)
    integer = (mantissa * 2.0**53).astype(np.int64)
    nonzero = integer != 0
    lowest = int(exponent[nonzero].min()) if nonzero.any() else 0
    shift = np.where(nonzero, exponent - lowest, 0)
    ints = [int(m) << int(s) for m, s in zip(integer.ravel(), shift.ravel(), strict=True)]
    out = np.empty(len(ints), dtype=object)
    out[:] = ints
    out = out.reshape(stacked.shape)
    return list(out)


def _signs(values: np.ndarray) -> np.ndarray:
    """Return the signs of an object array of Python ints as int8."""
    return np.array([(x > 0) - (x < 0) for x in values], dtype=np.int8)


def _orient2d(
    ax: np.ndarray, ay: np.ndarray, bx: np.ndarray, by: np.ndarray, px: np.ndarray, py: np.ndarray
) -> np.ndarray:
    """Exact sign of (b − a) × (p − a) (z component), elementwise; int8 in {−1, 0, 1}."""
    left = (bx - ax) * (py - ay)
    right = (by - ay) * (px - ax)
    det = left - right
    bound = _ERR2 * (np.abs(left) + np.abs(right)) + _TINY
    sign = np.sign(det).astype(np.int8)
    unsure = np.flatnonzero(~(np.abs(det) > bound))
    if len(unsure):
        arrays = np.broadcast_arrays(ax, ay, bx, by, px, py)
        Ax, Ay, Bx, By, Px, Py = _exact_ints([a[unsure] for a in arrays])
        sign[unsure] = _signs((Bx - Ax) * (Py - Ay) - (By - Ay) * (Px - Ax))
    return sign


def _det3(columns: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Exact sign of det[A1 − O1, A2 − O2, A3 − O3]; each A, O an (k, 3) or (3,) array.

    Returns int8 signs of length k.
    """
    (ux, uy, uz), (vx, vy, vz), (wx, wy, wz) = (
        [a[..., i] - o[..., i] for i in range(3)] for a, o in columns
    )
    m1a, m1b = vy * wz, vz * wy
    m2a, m2b = vz * wx, vx * wz
    m3a, m3b = vx * wy, vy * wx
    det = ux * (m1a - m1b) + uy * (m2a - m2b) + uz * (m3a - m3b)
    permanent = (
        np.abs(ux) * (np.abs(m1a) + np.abs(m1b))
        + np.abs(uy) * (np.abs(m2a) + np.abs(m2b))
        + np.abs(uz) * (np.abs(m3a) + np.abs(m3b))
    )
    bound = _ERR3 * permanent + _TINY
    sign = np.atleast_1d(np.sign(det).astype(np.int8))
    unsure = np.flatnonzero(~(np.atleast_1d(np.abs(det)) > np.atleast_1d(bound)))
    if len(unsure):
        k = len(sign)
        parts = []
        for a, o in columns:
            for array in (a, o):
                wide = np.broadcast_to(array, (k, 3))[unsure]
                parts.extend(wide.T)
        X = _exact_ints(parts)
        cols = [
            [X[6 * c + i] - X[6 * c + 3 + i] for i in range(3)] for c in range(3)
        ]  # column c, component i
        (Ux, Uy, Uz), (Vx, Vy, Vz), (Wx, Wy, Wz) = cols
        exact = Ux * (Vy * Wz - Vz * Wy) + Uy * (Vz * Wx - Vx * Wz) + Uz * (Vx * Wy - Vy * Wx)
        sign[unsure] = _signs(exact)
    return sign


# --------------------------------------------------------------------------------------
# The triangles, prepared for +z rays
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Triangles:
    """Per-triangle data for rays along +z (x, y across the ray)."""

    a: np.ndarray  # (m, 3) v1
    b: np.ndarray  # (m, 3) v2
    c: np.ndarray  # (m, 3) v3
    s: np.ndarray  # int8 sign of n_z (0: parallel to z, or degenerate)
    alt: np.ndarray  # int8: 0 use (y, z) for a triangle parallel to z, 1 use (z, x); −1 none
    alt_s: np.ndarray  # int8 sign of n_x or n_y for that projection
    tie: np.ndarray  # (m, 3) int8 sign of the perturbation term for edges ab, bc, ca
    lo: np.ndarray  # (m, 3) bounding box
    hi: np.ndarray


def _prepare(
    a: np.ndarray, b: np.ndarray, c: np.ndarray, lo: np.ndarray, hi: np.ndarray
) -> _Triangles:
    """Compute the exact orientation signs and the edge tie-breaks of the faces a b c.

    ``lo`` and ``hi`` are the faces' bounding boxes (see :meth:`Mesh._triangles`).
    """
    x, y, z = 0, 1, 2
    s = _orient2d(a[:, x], a[:, y], b[:, x], b[:, y], c[:, x], c[:, y])
    sx = _orient2d(a[:, y], a[:, z], b[:, y], b[:, z], c[:, y], c[:, z])
    sy = _orient2d(a[:, z], a[:, x], b[:, z], b[:, x], c[:, z], c[:, x])
    alt = np.where(s != 0, -1, np.where(sx != 0, 0, np.where(sy != 0, 1, -1))).astype(np.int8)
    alt_s = np.where(alt == 0, sx, np.where(alt == 1, sy, 0)).astype(np.int8)
    tie = np.stack([_edge_tie(p, q) for p, q in ((a, b), (b, c), (c, a))], axis=1)
    return _Triangles(a, b, c, s, alt, alt_s, tie, lo, hi)


def _edge_tie(p: np.ndarray, q: np.ndarray) -> np.ndarray:
    """Sign of the ε term of orient2d(p, q, P + (ε, ε²)): −sign(q_y − p_y), else sign(q_x − p_x)."""
    dy = np.sign(q[:, 1] - p[:, 1])  # the sign of a float difference is exact
    dx = np.sign(q[:, 0] - p[:, 0])
    return np.where(dy != 0, -dy, dx).astype(np.int8)


def _signs_2d(tris: _Triangles, t: np.ndarray, px: np.ndarray, py: np.ndarray) -> np.ndarray:
    """Return the raw exact signs (k, 3) of the point (px, py) against the edges ab, bc, ca of t."""
    a, b, c = tris.a[t], tris.b[t], tris.c[t]
    return np.stack(
        [
            _orient2d(p[:, 0], p[:, 1], q[:, 0], q[:, 1], px, py)
            for p, q in ((a, b), (b, c), (c, a))
        ],
        axis=1,
    )


def _classify_2d(tris: _Triangles, t: np.ndarray, raw: np.ndarray) -> tuple[np.ndarray, ...]:
    """Return (closed, owned, boundary) for non-parallel triangles from the raw signs.

    closed: the point is in the closed projected triangle; owned: the moved point is in it
    (the tie rule); boundary: closed with a zero sign (on a projected edge or vertex).
    """
    s = tris.s[t].astype(np.int16)[:, None]
    closed = np.all(raw * s >= 0, axis=1) & (s[:, 0] != 0)
    moved = np.where(raw != 0, raw, tris.tie[t])
    owned = np.all(moved == s, axis=1) & (s[:, 0] != 0)
    boundary = closed & np.any(raw == 0, axis=1)
    return closed, owned, boundary


def _height_sign(tris: _Triangles, t: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Exact sign of D = det[b − a, c − a, P − a] = n·(P − a), for each pair."""
    a = tris.a[t]
    return _det3([(tris.b[t], a), (tris.c[t], a), (P, a)])


def _on_parallel(tris: _Triangles, t: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Whether P (in the triangle's plane) lies on the closed triangle t, parallel to z."""
    axes = np.where(tris.alt[t] == 0, 1, 2)  # first coordinate of the (y, z) or (z, x) view
    rows = np.arange(len(t))
    second = np.where(axes == 1, 2, 0)

    def view(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return points[rows, axes], points[rows, second]

    a, b, c, p = (view(q) for q in (tris.a[t], tris.b[t], tris.c[t], P))
    s = tris.alt_s[t].astype(np.int16)
    signs = [_orient2d(*u, *w, *p) * s for u, w in ((a, b), (b, c), (c, a))]
    return (signs[0] >= 0) & (signs[1] >= 0) & (signs[2] >= 0) & (s != 0)


# --------------------------------------------------------------------------------------
# contains
# --------------------------------------------------------------------------------------


def contains(points: object, vertices: object, faces: object, *, naive: bool = False) -> np.ndarray:
    """Return which points are strictly inside the closed mesh, by the parity of crossings.

    Each point casts a ray along +z; the crossings above it are counted under the tie rule
    of the module's docstring, so a ray through a shared edge or vertex counts that
    crossing of the surface once. A point on the surface is not inside.

    Parameters
    ----------
    points : array_like
        (k, 3) finite numbers.
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).
    naive : bool
        For teaching: count every triangle whose closed triangle the ray meets (the
        inclusive test 0 ≤ u, v, u + v ≤ 1), so a ray through a shared edge counts two
        crossings. Wrong on such rays; never use it for real work.

    Returns
    -------
    numpy.ndarray
        bool, shape (k,).

    Raises
    ------
    TypeError, ValueError
        For bad input, naming the argument.

    Examples
    --------
    >>> from raytri.shapes import split_cube
    >>> V, F = split_cube(1)
    >>> contains([[0.5, 0.5, 0.5], [0.5, 0.5, 1.0], [1.5, 0.5, 0.5]], V, F).tolist()
    [True, False, False]
    """
    P = _points("points", points)
    solid = Mesh(vertices, faces)
    with np.errstate(all="ignore"):
        return _contains(P, solid._triangles(slice(None)), naive=naive)


def _contains(P: np.ndarray, tris: _Triangles, *, naive: bool) -> np.ndarray:
    """Do the work of :func:`contains`."""
    count = np.zeros(len(P), dtype=np.int64)
    surface = np.zeros(len(P), dtype=bool)
    for p, t in _point_pairs(P, tris):
        raw = _signs_2d(tris, t, P[p, 0], P[p, 1])
        closed, owned, _ = _classify_2d(tris, t, raw)
        counted = closed if naive else owned
        # n·(P − a) for the pairs that matter: crossing above P when its sign is −s.
        check = np.flatnonzero(closed)
        height = _height_sign(tris, t[check], P[p[check]])
        above = height == -tris.s[t[check]]
        np.add.at(count, p[check[above & counted[check]]], 1)
        surface[p[check[height == 0]]] = True
        # Triangles parallel to z: on the surface when in the plane and in the triangle.
        par = np.flatnonzero((tris.s[t] == 0) & (tris.alt[t] >= 0))
        if len(par):
            in_plane = par[_height_sign(tris, t[par], P[p[par]]) == 0]
            on = in_plane[_on_parallel(tris, t[in_plane], P[p[in_plane]])]
            surface[p[on]] = True
    return (count % 2 == 1) & ~surface


def _point_pairs(P: np.ndarray, tris: _Triangles):
    """Yield (point index, triangle index) pairs whose closed xy boxes contain the point.

    A uniform grid over the mesh's xy box lists the triangles meeting each cell; a point
    is paired with the triangles of its cell. Cell indices are a monotone function of the
    coordinate, so a point in a triangle's box is in one of the box's cells.
    """
    m = len(tris.s)
    if len(P) * m <= _FEW_PAIRS:
        # Few enough to pair every point with every triangle (a grid costs more to build).
        p, t = np.repeat(np.arange(len(P)), m), np.tile(np.arange(m), len(P))
        keep = np.all((P[p, :2] >= tris.lo[t, :2]) & (P[p, :2] <= tris.hi[t, :2]), axis=1)
        yield p[keep], t[keep]
        return
    lo, hi = tris.lo.min(axis=0), tris.hi.max(axis=0)
    inside_box = np.all((P[:, :2] >= lo[:2]) & (P[:, :2] <= hi[:2]), axis=1)
    candidates = np.flatnonzero(inside_box)
    if len(candidates) == 0:
        return
    extent = np.maximum(hi[:2] - lo[:2], 0.0)
    side = int(min(1024, max(1, math.isqrt(m))))
    while True:
        shape = _grid_shape(extent, side)
        scale = np.where(extent > 0, shape / np.where(extent > 0, extent, 1.0), 0.0)
        c0 = _cell(tris.lo[:, :2], lo[:2], scale, shape)
        c1 = _cell(tris.hi[:, :2], lo[:2], scale, shape)
        span = (c1 - c0 + 1).astype(np.int64)
        per_tri = span[:, 0] * span[:, 1]
        if per_tri.sum() <= 16 * m + 4 * shape[0] * shape[1] or side == 1:
            break
        side = max(1, side // 2)
    # Enumerate (cell, triangle) for every cell of every triangle's box.
    # np.repeat wants counts of the platform's index type (int32 in the browser's wasm32).
    per_tri = per_tri.astype(np.intp)
    tri_of = np.repeat(np.arange(m), per_tri)
    local = np.arange(len(tri_of)) - np.repeat(np.cumsum(per_tri) - per_tri, per_tri)
    width = span[tri_of, 0]
    cx = c0[tri_of, 0] + local % width
    cy = c0[tri_of, 1] + local // width
    cell = cy * shape[0] + cx
    order = np.argsort(cell, kind="stable")
    cell_tris = tri_of[order]
    starts = np.searchsorted(cell[order], np.arange(shape[0] * shape[1] + 1))
    pc = _cell(P[candidates, :2], lo[:2], scale, shape)
    pcell = pc[:, 1] * shape[0] + pc[:, 0]
    first, n_in = starts[pcell], starts[pcell + 1] - starts[pcell]
    for chunk in _chunks(n_in):
        k = n_in[chunk].astype(np.intp)
        p = np.repeat(candidates[chunk], k)
        offset = np.arange(len(p)) - np.repeat(np.cumsum(k) - k, k) + np.repeat(first[chunk], k)
        t = cell_tris[offset]
        keep = np.all((P[p, :2] >= tris.lo[t, :2]) & (P[p, :2] <= tris.hi[t, :2]), axis=1)
        yield p[keep], t[keep]


def _grid_shape(extent: np.ndarray, side: int) -> np.ndarray:
    """Return the cells along x and y: about side² cells in all, in the box's aspect ratio."""
    if extent[0] <= 0 or extent[1] <= 0:
        return np.array([side if extent[0] > 0 else 1, side if extent[1] > 0 else 1])
    ratio = extent[0] / extent[1]
    nx = int(np.clip(round(side * math.sqrt(ratio)), 1, 4 * side))
    ny = int(np.clip(round(side / math.sqrt(ratio)), 1, 4 * side))
    return np.array([nx, ny])


def _cell(xy: np.ndarray, lo: np.ndarray, scale: np.ndarray, shape: np.ndarray) -> np.ndarray:
    """Return the grid cell of each xy row (monotone in each coordinate), clipped to the grid."""
    index = np.floor((xy - lo) * scale).astype(np.int64)
    return np.clip(index, 0, shape - 1)


def _chunks(sizes: np.ndarray):
    """Yield slices of ``sizes`` whose sums stay about within _BATCH."""
    total = np.cumsum(sizes)
    start = 0
    while start < len(sizes):
        base = total[start - 1] if start else 0
        stop = int(np.searchsorted(total, base + _BATCH, side="right"))
        stop = max(stop, start + 1)
        yield slice(start, stop)
        start = stop


# --------------------------------------------------------------------------------------
# voxelize
# --------------------------------------------------------------------------------------


def cell_centres(shape: object, bounds: object) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return the cell centres of :func:`voxelize` along x, y, z: lo + (idx + 0.5)·(hi − lo)/shape.

    Parameters
    ----------
    shape : tuple of 3 int
        Cells along x, y, z.
    bounds : (lo, hi)
        Two points, lo < hi in every coordinate.

    Returns
    -------
    tuple of numpy.ndarray
        Three float64 arrays of lengths shape[0], shape[1], shape[2].
    """
    shape = _shape(shape)
    lo, hi = _bounds(bounds)
    return tuple(lo[d] + (np.arange(shape[d]) + 0.5) * (hi[d] - lo[d]) / shape[d] for d in range(3))


def default_bounds(vertices: np.ndarray, faces: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return the bounding box of the faces' vertices, widened by one ulp along a flat axis."""
    used = np.zeros(len(vertices), dtype=bool)
    used[faces.ravel()] = True
    corners = vertices[used] if not used.all() else vertices
    lo, hi = corners.min(axis=0), corners.max(axis=0)
    return lo, np.where(hi > lo, hi, np.nextafter(lo, np.inf))


def _shape(shape: object) -> tuple[int, int, int]:
    """Check a grid shape: 3 positive ints, at most MAX_CELLS cells."""
    if not isinstance(shape, list | tuple) or len(shape) != 3:
        raise TypeError(f"shape must be a tuple of 3 ints, got {shape!r}")
    for n in shape:
        if isinstance(n, bool) or not isinstance(n, int | np.integer):
            raise TypeError(f"shape must be a tuple of 3 ints, got {shape!r}")
        if n < 1:
            raise ValueError(f"shape must be positive, got {tuple(shape)!r}")
    nx, ny, nz = (int(n) for n in shape)
    if nx * ny * nz > MAX_CELLS:
        raise ValueError(f"shape {nx, ny, nz} has more cells than the limit {MAX_CELLS}")
    return nx, ny, nz


def _bounds(bounds: object) -> tuple[np.ndarray, np.ndarray]:
    """Check (lo, hi): two points with lo < hi in every coordinate."""
    if not isinstance(bounds, list | tuple | np.ndarray) or len(bounds) != 2:
        raise TypeError("bounds must be a pair (lo, hi) of points")
    lo, hi = _point("bounds lo", bounds[0]), _point("bounds hi", bounds[1])
    if not np.all(lo < hi):
        raise ValueError(f"bounds must have lo < hi in every coordinate, got {lo}, {hi}")
    return lo, hi


def voxelize(
    vertices: object, faces: object, shape: object, bounds: object = None, *, rows: object = None
) -> np.ndarray:
    """Fill a grid of cells: True where the cell's centre is strictly inside the mesh.

    Cell ``idx`` holds ``contains(lo + (idx + 0.5)·(hi − lo)/shape)`` (:func:`cell_centres`),
    computed the engineering way: one +z ray per column (i, j) of cells, all of that
    column's crossings at once, and the parity filled along the column.

    Parameters
    ----------
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).
    shape : tuple of 3 int
        Cells along x, y, z; at most :data:`MAX_CELLS` in all.
    bounds : (lo, hi), optional
        The grid's box; default the mesh's bounding box.
    rows : (i0, i1), optional
        Only the cells with i0 ≤ i < i1 (x index), exactly as the whole grid has them: each
        column is its own ray, so a grid made a slab at a time equals the grid made at once
        (the page voxelizes this way, to show progress and to stay cancellable).

    Returns
    -------
    numpy.ndarray
        bool, of the given shape (with ``rows``: of shape (i1 − i0, ny, nz)).

    Examples
    --------
    >>> from raytri.shapes import split_cube
    >>> V, F = split_cube(1)
    >>> int(voxelize(V, F, (4, 4, 4), bounds=([-1, -1, -1], [2, 2, 2])).sum())
    8
    """
    return Mesh(vertices, faces).voxelize(shape, bounds, rows=rows)


def _rows(rows: object, nx: int) -> tuple[int, int]:
    """Check a slab of rows (i0, i1): ints with 0 ≤ i0 < i1 ≤ nx."""
    if not isinstance(rows, list | tuple) or len(rows) != 2:
        raise TypeError(f"rows must be a pair (i0, i1) of ints, got {rows!r}")
    if any(isinstance(i, bool) or not isinstance(i, int | np.integer) for i in rows):
        raise TypeError(f"rows must be a pair (i0, i1) of ints, got {rows!r}")
    i0, i1 = int(rows[0]), int(rows[1])
    if not 0 <= i0 < i1 <= nx:
        raise ValueError(f"rows must have 0 <= i0 < i1 <= {nx}, got {(i0, i1)!r}")
    return i0, i1


def _voxelize(tris: _Triangles, xc: np.ndarray, yc: np.ndarray, zc: np.ndarray) -> np.ndarray:
    """Do the work of :func:`voxelize` on prepared triangles and cell centres."""
    nx, ny, nz = len(xc), len(yc), len(zc)
    flips = np.zeros(nx * ny * (nz + 1), dtype=np.uint8)
    surface: list[np.ndarray] = []  # flat indices of cells exactly on the surface
    useful = np.flatnonzero((tris.s != 0) | (tris.alt >= 0))  # degenerate faces: nothing
    i0 = np.searchsorted(xc, tris.lo[useful, 0], "left")
    i1 = np.searchsorted(xc, tris.hi[useful, 0], "right")
    j0 = np.searchsorted(yc, tris.lo[useful, 1], "left")
    j1 = np.searchsorted(yc, tris.hi[useful, 1], "right")
    wi, wj = np.maximum(i1 - i0, 0), np.maximum(j1 - j0, 0)
    count = wi * wj
    # The (face, column) pairs are numbered 0 … total − 1 and made a batch at a time, so
    # memory stays bounded even when one face covers every column.
    ends = np.cumsum(count)
    total = int(ends[-1]) if len(ends) else 0
    for first in range(0, total, _BATCH):
        number = np.arange(first, min(first + _BATCH, total))
        t_local = np.searchsorted(ends, number, side="right")
        local = number - (ends[t_local] - count[t_local])
        i = i0[t_local] + local % wi[t_local]
        j = j0[t_local] + local // wi[t_local]
        t = useful[t_local]
        _column_pairs(tris, t, i, j, xc, yc, zc, flips, surface)
    inside = np.bitwise_xor.accumulate(flips.reshape(nx, ny, nz + 1) & 1, axis=2)[:, :, :nz]
    inside = inside.astype(bool)
    if surface:
        inside.reshape(-1)[np.concatenate(surface)] = False
    return inside


def _column_pairs(
    tris: _Triangles,
    t: np.ndarray,
    i: np.ndarray,
    j: np.ndarray,
    xc: np.ndarray,
    yc: np.ndarray,
    zc: np.ndarray,
    flips: np.ndarray,
    surface: list[np.ndarray],
) -> None:
    """Record the crossings of the columns (i, j) with the triangles t."""
    nz = len(zc)
    px, py = xc[i], yc[j]
    raw = _signs_2d(tris, t, px, py)
    closed, owned, _ = _classify_2d(tris, t, raw)
    column = (i * len(yc) + j) * (nz + 1)
    # Crossing height, then the first cell not below it, checked exactly on both sides.
    sel = np.flatnonzero(closed)
    ts, s = t[sel], tris.s[t[sel]]
    a, b, c = tris.a[ts], tris.b[ts], tris.c[ts]
    n = np.cross(b - a, c - a)
    height = a[:, 2] - (n[:, 0] * (px[sel] - a[:, 0]) + n[:, 1] * (py[sel] - a[:, 1])) / n[:, 2]
    k = np.searchsorted(zc, height, "left")
    k = np.where(np.isfinite(height), k, 0)
    sure = np.ones(len(sel), dtype=bool)
    for step, want in ((-1, -1), (0, 1)):
        kk = k + step
        valid = (kk >= 0) & (kk < nz)
        idx = np.flatnonzero(valid & sure)
        P = np.stack([px[sel[idx]], py[sel[idx]], zc[kk[idx]]], axis=1)
        D = _height_sign(tris, ts[idx], P)
        # Cells below the crossing have D·s < 0, cells at or above D·s ≥ 0 (D = 0: on it).
        good = (D * s[idx] == want) if want < 0 else (D * s[idx] > 0)
        bad = idx[~good]
        sure[bad] = False
    slow = np.flatnonzero(~sure)
    for q in slow:
        k[q], on = _exact_threshold(tris, int(ts[q]), px[sel[q]], py[sel[q]], zc)
        if on:
            surface.append(np.array([column[sel[q]] // (nz + 1) * nz + k[q]]))
    counted = owned[sel]
    ok = np.flatnonzero(counted)
    np.add.at(flips, column[sel[ok]], 1)
    np.add.at(flips, column[sel[ok]] + k[ok], 1)
    # Triangles parallel to z whose plane holds the column: the cells on them are surface.
    par = np.flatnonzero((tris.s[t] == 0) & (tris.alt[t] >= 0))
    if len(par):
        P = np.stack([px[par], py[par], np.full(len(par), zc[0])], axis=1)
        in_plane = par[_height_sign(tris, t[par], P) == 0]
        for q in in_plane:
            tq = int(t[q])
            ks = np.flatnonzero((zc >= tris.lo[tq, 2]) & (zc <= tris.hi[tq, 2]))
            if len(ks) == 0:
                continue
            cells = np.stack([np.full(len(ks), px[q]), np.full(len(ks), py[q]), zc[ks]], axis=1)
            on = _on_parallel(tris, np.full(len(ks), tq), cells)
            surface.append((i[q] * len(yc) + j[q]) * nz + ks[on])


def _exact_threshold(
    tris: _Triangles, t: int, px: float, py: float, zc: np.ndarray
) -> tuple[int, bool]:
    """First cell k with D·s ≥ 0 along the column (exact binary search), and whether D = 0."""
    s = int(tris.s[t])
    lo, hi = 0, len(zc)
    tt = np.array([t])

    def side(kk: int) -> int:
        P = np.array([[px, py, zc[kk]]])
        return int(_height_sign(tris, tt, P)[0]) * s

    while lo < hi:
        mid = (lo + hi) // 2
        if side(mid) < 0:
            lo = mid + 1
        else:
            hi = mid
    return lo, lo < len(zc) and side(lo) == 0


# --------------------------------------------------------------------------------------
# crossings (any direction)
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class Crossings:
    """Every crossing of the line P + αr with the mesh, sorted by α (arrays of length c).

    Attributes
    ----------
    triangle : numpy.ndarray
        int64 face index.
    alpha, u, v : numpy.ndarray
        float64, the solution of [−r e12 e13][α u v]ᵀ = P − v1 of that face.
    entering : numpy.ndarray
        bool, r·n < 0 (the ray goes in through the face, n pointing out).
    boundary : numpy.ndarray
        bool, the line passes exactly through an edge or vertex of the face.
    counted : numpy.ndarray
        bool, the face owns the crossing under the tie rule (a crossing through a shared
        edge is counted by exactly one of its faces). The naive inclusive test counts all.
    ahead : numpy.ndarray
        int8, the exact sign of α: 1 ahead of P (on the ray), 0 at P, −1 behind.
    P, r : numpy.ndarray
        The line.
    on_surface : bool
        P lies exactly on a (non-degenerate) face, crossed or parallel to r.
    """

    triangle: np.ndarray
    alpha: np.ndarray
    u: np.ndarray
    v: np.ndarray
    entering: np.ndarray
    boundary: np.ndarray
    counted: np.ndarray
    ahead: np.ndarray
    P: np.ndarray
    r: np.ndarray
    on_surface: bool = False

    @property
    def count(self) -> int:
        """Crossings ahead of P under the tie rule (parity: odd means P is inside)."""
        return int(np.sum(self.counted & (self.ahead > 0)))

    @property
    def naive_count(self) -> int:
        """Crossings ahead of P under the naive inclusive test (every boundary hit)."""
        return int(np.sum(self.ahead > 0))

    def to_dict(self) -> dict[str, object]:
        """Return a JSON-ready dict.

        Keys: ``count``, ``naive_count``, ``on_surface`` (P lies on a crossed face),
        ``inside`` (count is odd and P is not on the surface; meaningful for a closed mesh)
        and ``crossings``: a list, sorted by α, of ``{"triangle", "alpha", "u", "v",
        "point", "entering", "boundary", "counted", "ahead"}``.
        """
        items = []
        for q in range(len(self.triangle)):
            point = self.P + self.alpha[q] * self.r
            items.append(
                {
                    "triangle": int(self.triangle[q]),
                    "alpha": _finite(self.alpha[q]),
                    "u": _finite(self.u[q]),
                    "v": _finite(self.v[q]),
                    "point": [_finite(x) for x in point],
                    "entering": bool(self.entering[q]),
                    "boundary": bool(self.boundary[q]),
                    "counted": bool(self.counted[q]),
                    "ahead": int(self.ahead[q]),
                }
            )
        on_surface = bool(self.on_surface or np.any(self.ahead == 0))
        return {
            "count": self.count,
            "naive_count": self.naive_count,
            "on_surface": on_surface,
            "inside": self.count % 2 == 1 and not on_surface,
            "crossings": items,
        }


def _finite(x: float) -> float | None:
    """Return a Python float, or None when not finite (JSON has no NaN)."""
    x = float(x) + 0.0
    return x if math.isfinite(x) else None


def crossings(P: object, r: object, vertices: object, faces: object) -> Crossings:
    """Every crossing of the line P + αr with the mesh, sorted by α.

    The lecture's system [−r e12 e13][α u v]ᵀ = P − v1 is solved for all M faces in one
    vectorised ``np.linalg.solve``; whether the line crosses a face (boundary included),
    whether the face owns a crossing through an edge (the tie rule), the sign of α and of
    r·n are decided exactly. Faces parallel to r (r·n = 0) and degenerate faces have no
    single crossing and are left out.

    Parameters
    ----------
    P : array_like
        The origin, 3 finite numbers.
    r : array_like
        The direction, 3 finite numbers, not zero.
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).

    Returns
    -------
    Crossings

    Examples
    --------
    >>> from raytri.shapes import split_cube
    >>> V, F = split_cube(1)
    >>> hits = crossings([0.5, 0.5, 0.5], [0, 0, 1], V, F)  # through the top's diagonal
    >>> hits.naive_count, hits.count, hits.to_dict()["inside"]
    (2, 1, True)
    """
    P, r = _line(P, r)
    return Mesh(vertices, faces).crossings(P, r)


def _line(P: object, r: object) -> tuple[np.ndarray, np.ndarray]:
    """Check the line's P and r."""
    P, r = _point("P", P), _point("r", r)
    if not r.any():
        raise ValueError("r must be a non-zero direction")
    return P, r


class Mesh:
    """A checked mesh for many queries: the corners of every face gathered once.

    Dragging P asks the same mesh for its crossings and nearest point again and again; the
    module's :func:`crossings` and :func:`closest_point` build a Mesh on every call, this
    keeps one. Its arrays are read-only copies, so no caller can change it under a cache.

    Parameters
    ----------
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).
    """

    def __init__(self, vertices: object, faces: object) -> None:
        self.vertices, self.faces = check_mesh(vertices, faces)
        # corners[c, i]: coordinate i of corner c (v1, v2, v3) of every face, contiguous.
        self.corners = np.ascontiguousarray(
            np.stack([self.vertices.take(self.faces[:, c], axis=0).T for c in range(3)])
        )
        self.lo, self.hi = self.corners.min(axis=0), self.corners.max(axis=0)
        self.scale = float(np.max(np.abs(self.vertices)))
        #: The bounding box of the faces' vertices (see :func:`default_bounds`).
        self.bounds = default_bounds(self.vertices, self.faces)
        self._column_key: tuple | None = None
        self._column_rows: tuple[np.ndarray, ...] = ()
        for array in (self.vertices, self.faces, self.corners, self.lo, self.hi, *self.bounds):
            array.flags.writeable = False

    def crossings(self, P: object, r: object) -> Crossings:
        """:func:`crossings` of the line P + αr with this mesh."""
        P, r = _line(P, r)
        with np.errstate(all="ignore"):
            return _crossings(P, r, self)

    def closest_point(self, P: object) -> "MeshClosest":
        """:func:`closest_point` of P on this mesh."""
        P = _point("P", P)
        with np.errstate(all="ignore"):
            return _closest(P, self)

    def voxelize(self, shape: object, bounds: object = None, *, rows: object = None) -> np.ndarray:
        """:func:`voxelize` this mesh; a slab of ``rows`` costs only the faces it meets."""
        shape = _shape(shape)
        if bounds is None:
            bounds = self.bounds
        xc, yc, zc = cell_centres(shape, bounds)
        i0, i1 = (0, shape[0]) if rows is None else _rows(rows, shape[0])
        # Only faces whose box holds a column's centre can meet a column's ray.
        first, stop, across = self._columns(shape, xc, yc)
        keep = np.flatnonzero(across & (first < i1) & (stop > i0))
        with np.errstate(all="ignore"):
            return _voxelize(self._triangles(keep), xc[i0:i1], yc, zc)

    def _triangles(self, keep: np.ndarray) -> _Triangles:
        """Return the faces ``keep`` (indices, a mask or a slice) prepared for +z rays."""
        a, b, c = (self.corners[n][:, keep].T for n in range(3))
        return _prepare(a, b, c, self.lo[:, keep].T, self.hi[:, keep].T)

    def _columns(self, shape: tuple, xc: np.ndarray, yc: np.ndarray) -> tuple[np.ndarray, ...]:
        """Each face's x rows [first, stop) of column centres, and whether it spans one in y.

        Kept for the last grid: a grid made a slab at a time asks for it once per slab.
        """
        key = (shape, xc.tobytes(), yc.tobytes())
        if self._column_key != key:
            first = np.searchsorted(xc, self.lo[0], "left")
            stop = np.searchsorted(xc, self.hi[0], "right")
            across = np.searchsorted(yc, self.hi[1], "right") > np.searchsorted(
                yc, self.lo[1], "left"
            )
            self._column_key, self._column_rows = key, (first, stop, across)
        return self._column_rows


def _crossings(P: np.ndarray, r: np.ndarray, mesh: Mesh) -> Crossings:
    """Do the work of :func:`crossings`."""
    # Only faces whose projected box holds the line can be crossed: the rest cost nothing more.
    sel = np.flatnonzero(_near_line(P, r, mesh))
    # The lecture's system [−r e12 e13][α u v]ᵀ = P − v1 for all of them at once, by its
    # inverse in closed form (Cramer's rule, det = det[−r e12 e13] = −r·n), on one
    # contiguous array per coordinate.
    corners = mesh.corners[:, :, sel]
    v1 = list(corners[0])
    e12 = [corners[1, i] - v1[i] for i in range(3)]
    e13 = [corners[2, i] - v1[i] for i in range(3)]
    T = [P[i] - v1[i] for i in range(3)]
    n = _cross3(e12, e13)
    with np.errstate(divide="ignore", invalid="ignore"):
        det = -(n[0] * r[0] + n[1] * r[1] + n[2] * r[2])
        alpha_near = (n[0] * T[0] + n[1] * T[1] + n[2] * T[2]) / det
        q = _cross3(T, e13)
        u_near = -(q[0] * r[0] + q[1] * r[1] + q[2] * r[2]) / det
        q = _cross3(e12, T)
        v_near = -(q[0] * r[0] + q[1] * r[1] + q[2] * r[2]) / det
    a, b, c = (corners[i].T for i in range(3))
    A, B, C = a - P, b - P, c - P
    # The edge signs det[r, a − P, b − P] = (r × A)·B, and r·n, n·(P − v1), in float64
    # with their error bounds; only the undecided ones are redone exactly.
    rA, rB, rC = (_cross_terms(r, X) for X in (A, B, C))
    raw = np.stack(
        [
            _filtered(rX, Y, [(r, 0.0 * r), (p, P), (q, P)])
            for rX, Y, p, q in ((rA, B, a, b), (rB, C, b, c), (rC, A, c, a))
        ],
        axis=1,
    )
    n_terms = _cross_terms(b - a, c - a)
    zero = np.zeros(3)
    rn = _filtered(n_terms, r, [(b, a), (c, a), (r, zero)])
    height = _filtered(n_terms, -A, [(b, a), (c, a), (P, a)])
    has_pos, has_neg = np.any(raw > 0, axis=1), np.any(raw < 0, axis=1)
    closed = (rn != 0) & ~(has_pos & has_neg)
    boundary = closed & np.any(raw == 0, axis=1)
    moved = raw.copy()
    ties = np.argwhere(boundary[:, None] & (raw == 0))
    if len(ties):
        moved[ties[:, 0], ties[:, 1]] = _tie(r, (a, b, c), ties)
    owned = closed & np.all(moved == moved[:, :1], axis=1)
    # α > 0 exactly when n·(P − v1) and r·n differ in sign.
    ahead = (-height * rn).astype(np.int8)
    # P on a face parallel to r: in its plane and in the closed triangle.
    flat = np.flatnonzero((rn == 0) & (height == 0))
    on_surface = bool(np.any(closed & (height == 0)))
    if len(flat) and not on_surface:
        on_surface = bool(np.any(_on_triangles(a[flat], b[flat], c[flat], P)))
    hit = np.flatnonzero(closed)
    order = hit[np.lexsort((sel[hit], alpha_near[hit]))]
    return Crossings(
        triangle=sel[order],
        alpha=alpha_near[order],
        u=u_near[order],
        v=v_near[order],
        entering=rn[order] < 0,
        boundary=boundary[order],
        counted=owned[order],
        ahead=ahead[order],
        P=P,
        r=r,
        on_surface=on_surface,
    )


def _on_triangles(a: np.ndarray, b: np.ndarray, c: np.ndarray, P: np.ndarray) -> np.ndarray:
    """Whether P, in the plane of each face a b c, lies on the closed face (exact).

    The faces are seen along the axis of a non-zero component of their normal; a
    degenerate face (no such axis) holds no point.
    """
    P = np.broadcast_to(P, a.shape)
    result = np.zeros(len(a), dtype=bool)
    todo = np.ones(len(a), dtype=bool)
    for i, j in ((0, 1), (1, 2), (2, 0)):  # the normal's z, x and y component
        s = _orient2d(a[:, i], a[:, j], b[:, i], b[:, j], c[:, i], c[:, j])
        use = np.flatnonzero(todo & (s != 0))
        todo[use] = False
        if len(use) == 0:
            continue
        A, B, C, Q = (x[use] for x in (a, b, c, P))
        si = s[use].astype(np.int16)
        inside = np.ones(len(use), dtype=bool)
        for p, q in ((A, B), (B, C), (C, A)):
            inside &= _orient2d(p[:, i], p[:, j], q[:, i], q[:, j], Q[:, i], Q[:, j]) * si >= 0
        result[use] = inside
    return result


def _near_line(P: np.ndarray, r: np.ndarray, mesh: Mesh) -> np.ndarray:
    """Return the faces whose closed triangle the line P + αr might meet (a safe superset).

    The corners are projected along r onto the coordinate plane across r's largest
    component, x_j − x_k r_j / r_k; a face can meet the line only if its projected box
    holds the line's own projection. The margin exceeds the rounding of both.
    """
    k = int(np.argmax(np.abs(r)))
    margin = 1e-14 * (mesh.scale + float(np.max(np.abs(P)))) + _TINY
    near = None
    for j in ((k + 1) % 3, (k + 2) % 3):
        ratio = r[j] / r[k]
        s0, s1, s2 = (mesh.corners[c, j] - mesh.corners[c, k] * ratio for c in range(3))
        line = P[j] - P[k] * ratio
        low = np.minimum(np.minimum(s0, s1), s2) <= line + margin
        low &= np.maximum(np.maximum(s0, s1), s2) >= line - margin
        near = low if near is None else near & low
    return near


def _cross3(x: list[np.ndarray], y: list[np.ndarray]) -> list[np.ndarray]:
    """Return x × y for vectors given as three coordinate arrays."""
    return [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]]


def _cross_terms(x: np.ndarray, y: np.ndarray) -> list[tuple[np.ndarray, np.ndarray]]:
    """Return the products of x × y: for each component i the pair (x_j y_k, x_k y_j)."""
    out = []
    for i in range(3):
        j, k = (i + 1) % 3, (i + 2) % 3
        out.append((x[..., j] * y[..., k], x[..., k] * y[..., j]))
    return out


def _combine(terms: list[tuple[np.ndarray, np.ndarray]]) -> np.ndarray:
    """Return the cross product from its terms, as an (m, 3) array."""
    return np.stack([p - q for p, q in terms], axis=-1)


def _filtered(
    terms: list[tuple[np.ndarray, np.ndarray]],
    y: np.ndarray,
    columns: list[tuple[np.ndarray, np.ndarray]],
) -> np.ndarray:
    """Exact sign of (x × z)·y from the terms of x × z; undecided ones via :func:`_det3`.

    ``columns`` gives the same determinant as (A, O) pairs for the exact recomputation.
    """
    det = 0.0
    permanent = 0.0
    for i, (p, q) in enumerate(terms):
        yi = y[..., i]
        det = det + yi * (p - q)
        permanent = permanent + np.abs(yi) * (np.abs(p) + np.abs(q))
    sign = np.sign(det).astype(np.int8)
    unsure = np.flatnonzero(~(np.abs(det) > _ERR3 * permanent + _TINY))
    if len(unsure):
        m = len(sign)
        sub = [
            (np.broadcast_to(x, (m, 3))[unsure], np.broadcast_to(o, (m, 3))[unsure])
            for x, o in columns
        ]
        sign[unsure] = _det3(sub)
    return sign


def _tie(r: np.ndarray, corners: tuple[np.ndarray, ...], ties: np.ndarray) -> np.ndarray:
    """Return the tie rule's sign for the edges (face, edge) whose raw sign is zero."""
    k = int(np.argmax(np.abs(r)))
    d1, d2 = np.eye(3)[(k + 1) % 3], np.eye(3)[(k + 2) % 3]
    p = np.stack(corners, axis=1)[ties[:, 0], ties[:, 1]]
    q = np.stack(corners, axis=1)[ties[:, 0], (ties[:, 1] + 1) % 3]
    zero = np.zeros(3)
    first = _det3([(r, zero), (d1, zero), (p, q)])
    second = _det3([(r, zero), (d2, zero), (p, q)])
    return np.where(first != 0, first, second)


def _solve_all(matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Solve the stacked 3×3 systems; a singular one in float64 (rare) gets NaN."""
    try:
        return np.linalg.solve(matrix, rhs[:, :, None])[:, :, 0]
    except np.linalg.LinAlgError:
        return np.einsum("nij,nj->ni", np.linalg.pinv(matrix), rhs)


# --------------------------------------------------------------------------------------
# closest point
# --------------------------------------------------------------------------------------


@dataclass(frozen=True)
class MeshClosest:
    """The point of the surface nearest to P (see :func:`closest_point`).

    Attributes
    ----------
    triangle : int
        The face it lies on.
    point : tuple of 3 float
        The nearest point.
    distance : float
        |P − point|.
    signed_distance : float
        −distance when P is strictly inside (:func:`contains`), else +distance.
    inside : bool
        :func:`contains` of P.
    region : str
        ``"face"``, an edge ``"e12"``, ``"e13"``, ``"e23"`` or a vertex ``"v1"`` … ``"v3"``.
    alpha, u, v : float or None
        The foot of the perpendicular from P on the face's plane: the lecture's system with
        r = n̂ (None for a degenerate face).
    """

    triangle: int
    point: tuple[float, float, float]
    distance: float
    signed_distance: float
    inside: bool
    region: str
    alpha: float | None
    u: float | None
    v: float | None

    def to_dict(self) -> dict[str, object]:
        """Return a JSON-ready dict with the attributes as keys (point as a list)."""
        return {
            "triangle": self.triangle,
            "point": list(self.point),
            "distance": self.distance,
            "signed_distance": self.signed_distance,
            "inside": self.inside,
            "region": self.region,
            "alpha": self.alpha,
            "u": self.u,
            "v": self.v,
        }


def closest_point(P: object, vertices: object, faces: object) -> MeshClosest:
    """Find the nearest surface point to P and the distance, signed by :func:`contains`.

    The lecture's last part for every face at once: r = n̂, the system
    [−n̂ e12 e13][α u v]ᵀ = P − v1 gives the foot of the perpendicular; when (u, v) is in
    the triangle the foot is the face's nearest point, else P is clamped onto the three
    edges. The nearest over all faces wins (the lowest face index on a tie).

    Parameters
    ----------
    P : array_like
        3 finite numbers.
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).

    Returns
    -------
    MeshClosest

    Examples
    --------
    >>> from raytri.shapes import split_cube
    >>> V, F = split_cube(1)
    >>> near = closest_point([0.5, 0.5, 0.25], V, F)
    >>> near.region, near.point, near.signed_distance
    ('face', (0.5, 0.5, 0.0), -0.25)
    """
    P = _point("P", P)
    return Mesh(vertices, faces).closest_point(P)


def _closest(P: np.ndarray, mesh: Mesh) -> MeshClosest:
    """Do the work of :func:`closest_point`."""
    index = _closer_than_a_corner(P, mesh)
    a, b, c = (mesh.corners[i][:, index].T for i in range(3))
    e12, e13 = b - a, c - a
    n = np.cross(e12, e13)
    length = np.linalg.norm(n, axis=1)
    flat = ~(length > 0)
    n_hat = n / np.where(flat, 1.0, length)[:, None]
    matrix = np.empty((len(a), 3, 3))
    matrix[:, :, 0] = -n_hat
    matrix[:, :, 1] = e12
    matrix[:, :, 2] = e13
    matrix[flat] = np.eye(3)
    alpha, u, v = _solve_all(matrix, P - a).T
    face = ~flat & (u >= 0) & (v >= 0) & (u + v <= 1)
    best = np.where(face, np.abs(alpha), np.inf)
    where = np.where(face, 0, -1)
    point = P + alpha[:, None] * n_hat
    # The three edges as segments (also the whole of a degenerate face).
    ends = (("e12", "v1", "v2"), ("e13", "v1", "v3"), ("e23", "v2", "v3"))
    clamp = np.full(len(a), np.nan)
    for e, (p, q) in enumerate(((a, b), (a, c), (b, c))):
        d = q - p
        dd = np.einsum("ij,ij->i", d, d)
        t = np.clip(np.einsum("ij,ij->i", P - p, d) / np.where(dd > 0, dd, 1.0), 0.0, 1.0)
        near = p + t[:, None] * d
        dist = np.linalg.norm(P - near, axis=1)
        better = ~face & (dist < best)
        best = np.where(better, dist, best)
        where = np.where(better, e + 1, where)
        clamp = np.where(better, t, clamp)
        point = np.where(better[:, None], near, point)
    tri = int(np.argmin(best))
    face_index = int(index[tri])
    if where[tri] == 0:
        region = "face"
    else:
        edge, start, stop = ends[where[tri] - 1]
        region = start if clamp[tri] == 0.0 else stop if clamp[tri] == 1.0 else edge
    # Only faces whose xy box holds P can meet its +z ray or hold P.
    lo, hi = mesh.lo, mesh.hi
    under = (lo[0] <= P[0]) & (lo[1] <= P[1]) & (hi[0] >= P[0]) & (hi[1] >= P[1])
    below = mesh._triangles(under)
    inside = len(below.s) > 0 and bool(_contains(P[None, :], below, naive=False)[0])
    distance = float(best[tri])
    return MeshClosest(
        triangle=face_index,
        point=tuple(float(x) + 0.0 for x in point[tri]),
        distance=distance,
        signed_distance=-distance if inside else distance,
        inside=inside,
        region=region,
        alpha=None if flat[tri] else float(alpha[tri]) + 0.0,
        u=None if flat[tri] else float(u[tri]) + 0.0,
        v=None if flat[tri] else float(v[tri]) + 0.0,
    )


def _closer_than_a_corner(P: np.ndarray, mesh: Mesh) -> np.ndarray:
    """Return, in order, the faces whose bounding box is about as near to P as the nearest v1.

    The nearest face is among them: its distance is at most the nearest v1's, and no face
    is nearer than its box. The margin dwarfs the rounding of both distances.
    """
    box = 0.0
    corner = 0.0
    for i in range(3):
        gap = np.maximum(np.maximum(mesh.lo[i] - P[i], P[i] - mesh.hi[i]), 0.0)
        box = box + gap * gap
        d = mesh.corners[0, i] - P[i]
        corner = corner + d * d
    return np.flatnonzero(box <= np.min(corner) * (1 + 1e-9) + _TINY)


# --------------------------------------------------------------------------------------
# Topology
# --------------------------------------------------------------------------------------


def is_closed(faces: object) -> bool:
    """Whether every edge is shared by exactly two faces, in opposite directions.

    That makes the surface closed and consistently oriented (watertight), the meshes
    :func:`contains` gives a geometric answer for. Degenerate faces count like others.

    Parameters
    ----------
    faces : array_like
        (m, 3) integer vertex indices.

    Returns
    -------
    bool
    """
    array = _numeric_array("faces", faces)
    if array.dtype.kind not in "iu" or array.ndim != 2 or array.shape[1] != 3:
        raise ValueError("faces must be an (m, 3) array of integers")
    faces = array.astype(np.int64)
    if len(faces) == 0 or faces.min() < 0:
        return False
    n = int(faces.max()) + 1
    # Each directed edge u → v as one integer; closed and oriented: every key is unique
    # and its reverse v → u is a key too.
    u = faces.ravel()
    v = np.roll(faces, -1, axis=1).ravel()
    keys = np.sort(u * n + v)
    if np.any(keys[1:] == keys[:-1]):
        return False
    # Sorting beats searching here (also in the browser's wasm): equal sorted lists.
    return bool(np.array_equal(keys, np.sort(v * n + u)))


# --------------------------------------------------------------------------------------
# STL
# --------------------------------------------------------------------------------------

_BINARY = np.dtype([("normal", "<f4", (3,)), ("v", "<f4", (3, 3)), ("attr", "<u2")])
_NUMBER = r"[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?"


def load_stl(data: bytes) -> tuple[np.ndarray, np.ndarray]:
    """Read a binary or ASCII STL file; identical vertices are merged.

    A file is binary when it is exactly 84 + 50·count bytes long (count: the little-endian
    uint32 after the 80-byte header), even if its header starts with "solid"; otherwise it
    is ASCII if it starts with "solid". Normals are read but not used (faces keep the
    file's vertex order, which sets n = e12 × e13).

    Parameters
    ----------
    data : bytes
        The file's contents.

    Returns
    -------
    vertices : numpy.ndarray
        (n, 3) float64, the distinct vertices.
    faces : numpy.ndarray
        (m, 3) int64 indices into vertices.

    Raises
    ------
    TypeError
        If ``data`` is not bytes.
    ValueError
        For an empty or truncated file, a count that does not match the size, more than
        :data:`MAX_TRIANGLES` triangles, a non-finite coordinate (or one beyond
        :data:`MAX_COORDINATE`), a malformed ASCII facet or number.
    """
    if not isinstance(data, bytes):
        raise TypeError(f"data must be bytes, got {type(data).__name__}")
    if len(data) == 0:
        raise ValueError("data is empty: not an STL file")
    if len(data) >= 84:
        (count,) = struct.unpack_from("<I", data, 80)
        if len(data) == 84 + 50 * count:
            if count > MAX_TRIANGLES:
                raise ValueError(f"data has {count} triangles, more than the limit {MAX_TRIANGLES}")
            if count == 0:
                raise ValueError("data is a binary STL with no triangles")
            corners = np.frombuffer(data, dtype=_BINARY, count=count, offset=84)["v"]
            return _merge(corners.astype(np.float64).reshape(-1, 3))
    if data.lstrip()[:5].lower() == b"solid" and (len(data) < 84 or not _looks_binary(data)):
        return _merge(_ascii_corners(data))
    if len(data) < 84:
        raise ValueError(
            f"data is truncated: a binary STL has an 84-byte header, got {len(data)} bytes"
        )
    expected = 84 + 50 * count
    if count > MAX_TRIANGLES:
        raise ValueError(f"data has {count} triangles, more than the limit {MAX_TRIANGLES}")
    if len(data) < expected:
        raise ValueError(
            f"data is truncated: its header counts {count} triangles ({expected} bytes), "
            f"got {len(data)} bytes"
        )
    raise ValueError(
        f"data's triangle count {count} does not match its size: expected {expected} "
        f"bytes, got {len(data)}"
    )


def _looks_binary(data: bytes) -> bool:
    """Tell whether a file that starts with "solid" is binary all the same (NUL bytes)."""
    return b"\x00" in data[84:4096]


def _ascii_corners(data: bytes) -> np.ndarray:
    """Parse ASCII STL: solid name, facets of 21 tokens, endsolid; return (3m, 3) corners."""
    import re

    try:
        text = data.decode("ascii")
    except UnicodeDecodeError as error:
        raise ValueError(f"data is not an ASCII STL: byte {error.start} is not ASCII") from None
    tokens = text.split()
    blocks = []
    at = 0
    while at < len(tokens):
        if tokens[at].lower() != "solid":
            raise ValueError(f"malformed ASCII STL: expected 'solid', got {tokens[at]!r}")
        try:
            end = tokens.index("endsolid", at)
        except ValueError:
            raise ValueError("malformed ASCII STL: no 'endsolid'") from None
        try:
            first = tokens.index("facet", at, end)
        except ValueError:
            first = end
        body = tokens[first:end]
        if len(body) % 21:
            raise ValueError(
                "malformed ASCII STL facet: a facet is 'facet normal x y z outer loop "
                "vertex x y z (3 times) endloop endfacet'"
            )
        blocks.append(body)
        # endsolid's name runs to the next 'solid' (another solid) or to the end.
        at = end + 1
        while at < len(tokens) and tokens[at].lower() != "solid":
            if tokens[at] in ("facet", "vertex", "endloop", "endfacet", "outer"):
                raise ValueError(f"malformed ASCII STL: {tokens[at]!r} after 'endsolid'")
            at += 1
    body = [token for block in blocks for token in block]
    m = len(body) // 21
    if m == 0:
        raise ValueError("the ASCII STL has no facets")
    if m > MAX_TRIANGLES:
        raise ValueError(f"data has {m} triangles, more than the limit {MAX_TRIANGLES}")
    grid = np.array(body, dtype=object).reshape(m, 21)
    keywords = {0: "facet", 1: "normal", 5: "outer", 6: "loop", 7: "vertex", 11: "vertex"}
    keywords |= {15: "vertex", 19: "endloop", 20: "endfacet"}
    for column, word in keywords.items():
        wrong = np.flatnonzero(grid[:, column] != word)
        if len(wrong):
            raise ValueError(
                f"malformed ASCII STL facet {int(wrong[0])}: expected {word!r}, "
                f"got {grid[wrong[0], column]!r}"
            )
    number_columns = [2, 3, 4, 8, 9, 10, 12, 13, 14, 16, 17, 18]
    numbers = grid[:, number_columns].ravel().tolist()
    joined = "\n".join(numbers)
    if not re.fullmatch(rf"(?:{_NUMBER}\n)*{_NUMBER}", joined):
        bad = next(x for x in numbers if not re.fullmatch(_NUMBER, x))
        raise ValueError(f"malformed number in the ASCII STL: {bad!r}")
    values = np.array(numbers, dtype=np.float64).reshape(m, 12)
    return values[:, 3:].reshape(-1, 3)


def _merge(corners: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Merge identical corners into shared vertices; return (vertices, faces)."""
    with np.errstate(invalid="ignore", over="ignore"):
        bad = ~(np.abs(corners) <= MAX_COORDINATE)
    if bad.any():
        row = int(np.argwhere(bad)[0][0])
        raise ValueError(
            f"triangle {row // 3} has a non-finite or too large coordinate: {corners[row].tolist()}"
        )
    corners = np.ascontiguousarray(corners + 0.0)
    bits = corners.view(np.uint64)
    # One 64-bit key per corner (a hash of its bits), checked for collisions afterwards.
    key = _mix(bits[:, 0])
    key = _mix(key ^ bits[:, 1])
    key = _mix(key ^ bits[:, 2])
    order, sorted_key = _sort_with_order(key)
    new_group = np.empty(len(key), dtype=bool)
    new_group[0] = True
    np.not_equal(sorted_key[1:], sorted_key[:-1], out=new_group[1:])
    group = np.cumsum(new_group) - 1
    inverse = np.empty(len(key), dtype=np.int64)
    inverse[order] = group
    vertices = corners[order[new_group]]
    if not np.array_equal(vertices[inverse], corners):
        vertices, inverse = np.unique(corners, axis=0, return_inverse=True)
        inverse = inverse.ravel()
    faces = inverse.reshape(-1, 3).astype(np.int64)
    return vertices, faces


def _sort_with_order(key: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """Return (order, key[order]) for uint64 keys, truncated to 40 bits when that is faster.

    np.sort is several times faster than np.argsort, so the index rides in the low 24
    bits of the key. Two keys equal in their top 40 bits then share a group, which the
    caller's check finds; it then falls back to the exact (slower) grouping.
    """
    if len(key) >= 1 << 24:
        order = np.argsort(key)
        return order, key[order]
    low = np.uint64((1 << 24) - 1)
    packed = np.sort((key & ~low) | np.arange(len(key), dtype=np.uint64))
    return (packed & low).astype(np.intp), packed >> np.uint64(24)


def _mix(x: np.ndarray) -> np.ndarray:
    """Return splitmix64's finaliser of x: every input bit reaches every output bit."""
    x = x ^ (x >> np.uint64(30))
    x = x * np.uint64(0xBF58476D1CE4E5B9)
    x = x ^ (x >> np.uint64(27))
    x = x * np.uint64(0x94D049BB133111EB)
    return x ^ (x >> np.uint64(31))


def save_stl(
    vertices: object, faces: object, *, ascii: bool = False, name: str = "raytri"
) -> bytes:
    """Write a mesh as a binary (default) or ASCII STL file.

    Parameters
    ----------
    vertices, faces : array_like
        The mesh (see :func:`check_mesh`).
    ascii : bool
        Write ASCII (17 significant digits, so float64 round-trips) instead of binary
        (float32).
    name : str
        The solid's name (ASCII) or the start of the header (binary).

    Returns
    -------
    bytes
    """
    vertices, faces = check_mesh(vertices, faces)
    corners = vertices[faces]
    n = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    length = np.linalg.norm(n, axis=1, keepdims=True)
    n = np.where(length > 0, n / np.where(length > 0, length, 1.0), 0.0)
    if ascii:
        lines = [f"solid {name}"]
        for normal, tri in zip(n, corners, strict=True):
            lines.append("  facet normal {:.9g} {:.9g} {:.9g}".format(*normal))
            lines.append("    outer loop")
            lines.extend("      vertex {!r} {!r} {!r}".format(*map(float, p)) for p in tri)
            lines.append("    endloop")
            lines.append("  endfacet")
        lines.append(f"endsolid {name}")
        return ("\n".join(lines) + "\n").encode("ascii")
    records = np.zeros(len(faces), dtype=_BINARY)
    records["normal"] = n
    records["v"] = corners
    header = name.encode("ascii", "replace")[:80].ljust(80, b" ")
    return header + struct.pack("<I", len(faces)) + records.tobytes()
