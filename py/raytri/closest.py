"""Distance from a point to a triangle, following the lecture's three steps.

1. Let the ray direction be the unit normal, r = n̂, so the ray is the shortest path from P to
   the plane of the triangle.
2. Solve the same system [−n̂ e12 e13] [α u v]ᵀ = P − v1 for the foot of the perpendicular,
   foot = P + α n̂ (so α is minus the signed height of P above the plane).
3. If the foot is inside the triangle, it is the closest point ("face"). Otherwise the
   closest point lies on an edge or a vertex: clamp P onto each edge as a segment and take
   the nearest.
"""

from dataclasses import dataclass, fields

import numpy as np

from . import tolerance as tol
from .convert import Vec3, plain, scalar, vec3
from .many import Scene
from .validate import as_vector

# Each edge's start and end vertex.
_EDGES = {"e12": ("v1", "v2"), "e13": ("v1", "v3"), "e23": ("v2", "v3")}


@dataclass(frozen=True)
class ClosestPoint:
    """The result of :func:`closest_point`; every field is a plain Python value.

    Attributes
    ----------
    status : str
        ``"ok"``, or ``"degenerate"`` when the triangle has no area (same test as
        :func:`raytri.intersect`); then every other field is None.
    distance : float or None
        |P − closest|, ≥ 0.
    closest : tuple or None
        The point of the triangle nearest to P.
    foot : tuple or None
        The foot of the perpendicular from P on the triangle's plane, P + α n̂.
    alpha : float or None
        The foot's α: P + α n̂ = foot, so α = −(signed height of P above the plane, n̂ side
        positive), and |α| is the distance from P to the plane.
    u, v : float or None
        The foot's barycentric coordinates.
    region : str or None
        Where the closest point is: ``"face"`` (the foot, inside the triangle or on its
        boundary, exactly), an edge ``"e12"``, ``"e13"``, ``"e23"`` or a vertex ``"v1"``, ``"v2"``,
        ``"v3"`` (when the clamp onto an edge lands on its end, exactly).
    decided_by : str or None
        ``"float"`` or ``"exact"``: whether fractions were needed for the region (None when
        degenerate).
    """

    status: str
    distance: float | None
    closest: Vec3 | None
    foot: Vec3 | None
    alpha: float | None
    u: float | None
    v: float | None
    region: str | None
    decided_by: str | None = None

    def to_dict(self) -> dict[str, object]:
        """Return the result as a JSON-ready dict (floats, lists, str, None)."""
        return {field.name: plain(getattr(self, field.name)) for field in fields(self)}


def closest_point(P: object, v1: object, v2: object, v3: object) -> ClosestPoint:
    """Find the point of the triangle v1 v2 v3 nearest to P, and the distance.

    Parameters
    ----------
    P : array_like
        The point: 3 finite numbers (list, tuple or numpy array).
    v1, v2, v3 : array_like
        The triangle's vertices, 3 finite numbers each.

    Returns
    -------
    ClosestPoint
        The distance, the closest point, the foot on the plane with its α, u, v, and the
        region. For a degenerate triangle (collinear or coincident vertices) the status is
        ``"degenerate"`` and the other fields are None: the lecture's method needs a
        plane.

    Raises
    ------
    TypeError, ValueError
        For bad input, as :func:`raytri.intersect`.

    Notes
    -----
    The region is exact for the numbers as written (:mod:`raytri.tolerance`): the foot is
    inside under the lecture's inclusive test, with r = n (u, v do not depend on r's
    length, and n is rational where n̂ is not); outside, the closest point is on an edge or
    at a vertex by the signs of six dot products (P − a)·(b − a), the Voronoi regions of the
    triangle's edges and vertices (Ericson, *Real-Time Collision Detection*, §5.1.5), vertex
    names winning at the ends. Each sign is settled by floats with a proven bound, or by
    fractions when the bound does not settle it.

    Accuracy: n = e12 × e13 loses relative accuracy like EPS / sin θ, θ the angle at v1, and
    so do n̂, the foot and the distance. That matters only for slivers near the degenerate
    threshold (sin θ ≤ 1e-12, :data:`raytri.tolerance.ANGLE_TOL`), where about 4 significant
    digits remain.

    Examples
    --------
    >>> near = closest_point([2, 0, 1], [0, 0, 0], [1, 0, 0], [0, 1, 0])
    >>> near.region, near.closest, near.distance == 2**0.5
    ('v2', (1.0, 0.0, 0.0), True)
    """
    P = as_vector("P", P)
    vertices = {"v1": as_vector("v1", v1), "v2": as_vector("v2", v2), "v3": as_vector("v3", v3)}
    # An overflow is reported by the checks on lengths and results, so numpy need not warn.
    with np.errstate(all="ignore"):
        return _solve(P, vertices)


def _solve(P: np.ndarray, vertices: dict[str, np.ndarray]) -> ClosestPoint:
    """Do the work of :func:`closest_point` on checked float64 vectors."""
    v1, v2, v3 = vertices.values()
    scene = Scene(P, v1, v2, v3)
    if scene.degenerate:
        return ClosestPoint("degenerate", None, None, None, None, None, None, None)
    n_hat = scene.n / np.linalg.norm(scene.n)
    numbers = scene.rays(n_hat[None, :], decide=False)
    alpha, u, v = (float(x[0]) for x in (numbers.alpha, numbers.u, numbers.v))
    if not np.all(np.isfinite([alpha, u, v, *n_hat])):
        # A sliver whose float n rounds to (nearly) 0 but is not 0 for the numbers as written:
        # n̂ and the foot's α, u, v come from the exact n instead (rare, and slower).
        exact = scene.exact()
        n_float = np.array([float(c) for c in exact.n])
        n_hat = n_float / np.linalg.norm(n_float)
        alpha, u, v = exact.solution(exact.n) or (np.nan, np.nan, np.nan)
    foot = P + alpha * n_hat
    region, by = _region(scene, P, vertices)
    if region == "face":
        closest = foot
    elif region in vertices:
        closest = vertices[region]
    else:
        a, b = (vertices[name] for name in _EDGES[region])
        e = b - a
        closest = a + min(max(float((P - a) @ e / (e @ e)), 0.0), 1.0) * e
    return ClosestPoint(
        status="ok",
        distance=scalar("distance", _length(P - closest)),
        closest=vec3("closest", closest),
        foot=vec3("foot", foot),
        alpha=scalar("alpha", alpha),
        u=scalar("u", u),
        v=scalar("v", v),
        region=region,
        decided_by=by,
    )


def _length(x: np.ndarray) -> float:
    """|x| without overflow in the squares (P may be 1e300 away)."""
    return float(np.hypot(np.hypot(x[0], x[1]), x[2]))


def _region(scene: Scene, P: np.ndarray, vertices: dict) -> tuple[str, str]:
    """Return the exact region, and whether floats settled it."""
    n, En = scene.scaled_n, scene.scaled_n_error
    # r = n itself, with its own error bound, so that its exact value is n (not n̂).
    rays = scene.rays(np.array([n]), np.array([En]), exact_r=lambda: scene.exact().n)
    by_float = bool(rays.by_float[0])
    if rays.code[0] == 0:
        return "face", "float" if by_float else "exact"
    if by_float:
        d, s, t, w = (tol.sign(float(x[0])) for x in rays.scaled)
        foot = (s * d, t * d, w * d)
    else:
        d, s, t, w = scene.exact().ray(scene.exact().n)
        foot = tuple(tol.sign(x) * tol.sign(d) for x in (s, t, w))
    ends, ends_by_float = _ends(scene, P, vertices)
    by = "float" if by_float and ends_by_float else "exact"
    return _voronoi(foot, ends), by


def _ends(scene: Scene, P: np.ndarray, vertices: dict) -> tuple[tuple[int, ...], bool]:
    """Signs of (P−v1)·e12, (P−v1)·e13, (P−v2)·e12, (P−v2)·e23, (P−v3)·e13, (P−v3)·e23."""
    _, w2, w3 = (tuple(float(c) for c in x) for x in vertices.values())
    vec = dict(scene.scaled_vectors)
    e23 = tol.sub(w3, w2)
    err = tuple(a + b for a, b in zip(tol.decimal_error(w2), tol.decimal_error(w3), strict=True))
    vec["e23"] = tol.scaled(e23, err, tol.exponent(e23))
    pairs = (("b", 1, "e12"), ("b", 1, "e13"), ("a2", -1, "e12"), ("a2", -1, "e23"))
    pairs += (("a3", -1, "e13"), ("a3", -1, "e23"))
    signs, settled = [], not (scene.tiny or tol.has_tiny(vec["e23"][0]))
    for start, flip, edge in pairs:
        (x, ex), (y, ey) = vec[start], vec[edge]
        value = tol.dot(x, y)
        settled = settled and tol.settled(value, tol.bound(x, ex, y, ey))
        signs.append(flip * tol.sign(value))
    if settled:
        return tuple(signs), True
    exact = scene.exact()
    Pf, w1, w2, w3 = ([tol.exact(c) for c in x] for x in (P, *vertices.values()))
    e = {"e12": exact.e12, "e13": exact.e13, "e23": tol._sub(w3, w2)}
    starts = {"b": tol._sub(Pf, w1), "a2": tol._sub(w2, Pf), "a3": tol._sub(w3, Pf)}
    signs = [flip * tol.sign(tol._dot(starts[name], e[edge])) for name, flip, edge in pairs]
    return tuple(signs), False


def _voronoi(foot: tuple[int, int, int], ends: tuple[int, ...]) -> str:
    """Return the region of a point whose foot is outside, from exact signs (vertices first)."""
    su, sv, _ = foot
    d1, d2, d3, d4, d5, d6 = ends
    if d1 <= 0 and d2 <= 0:
        return "v1"
    if d3 >= 0 and d4 <= 0:
        return "v2"
    if sv <= 0 and d1 >= 0 and d3 <= 0:
        return "e12"
    if d5 >= 0 and d6 >= 0:
        return "v3"
    if su <= 0 and d2 >= 0 and d5 <= 0:
        return "e13"
    return "e23"  # the remaining region: w ≤ 0, (P−v2)·e23 ≥ 0, (P−v3)·e23 ≤ 0
