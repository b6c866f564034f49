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

from . import tolerance
from .convert import Vec3, plain, scalar, vec3
from .validate import as_vector, check_length

# Each edge as (name, start vertex, end vertex).
_EDGES = (("e12", "v1", "v2"), ("e13", "v1", "v3"), ("e23", "v2", "v3"))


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
        Where the closest point is: ``"face"`` (the foot, inside the triangle within
        tolerance), an edge ``"e12"``, ``"e13"``, ``"e23"`` or a vertex ``"v1"``, ``"v2"``,
        ``"v3"`` (when the clamp onto an edge lands on its end, within tolerance).
    """

    status: str
    distance: float | None
    closest: Vec3 | None
    foot: Vec3 | None
    alpha: float | None
    u: float | None
    v: float | None
    region: str | None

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
    The foot is inside under the same inclusive, rounding-aware test as a ray's crossing
    (:func:`raytri.tolerance.classify`). On an edge the clamp parameter t is snapped to a
    vertex when it is within its own rounding bound of 0 or 1
    (:func:`raytri.tolerance.segment_tolerance`), so vertex names win there too.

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
    e12, e13 = v2 - v1, v3 - v1
    check_length("e12 = v2 − v1", e12, allow_zero=True)
    check_length("e13 = v3 − v1", e13, allow_zero=True)
    n = np.cross(e12, e13)
    if tolerance.is_degenerate(e12, e13, n):
        return ClosestPoint("degenerate", None, None, None, None, None, None, None)
    n_hat = n / np.linalg.norm(n)
    matrix, rhs = np.column_stack((-n_hat, e12, e13)), P - v1
    inverse = np.linalg.inv(matrix)
    alpha, u, v = inverse @ rhs
    _, tol_u, tol_v = tolerance.solution_tolerance(inverse, matrix, rhs)
    foot = P + alpha * n_hat
    inside, _ = tolerance.classify(u, v, tol_u, tol_v)
    if inside:
        closest, region = foot, "face"
    else:
        closest, region = _nearest_on_edges(P, vertices)
    return ClosestPoint(
        status="ok",
        distance=scalar("distance", np.linalg.norm(P - closest)),
        closest=vec3("closest", closest),
        foot=vec3("foot", foot),
        alpha=scalar("alpha", alpha),
        u=scalar("u", u),
        v=scalar("v", v),
        region=region,
    )


def _nearest_on_edges(P: np.ndarray, vertices: dict[str, np.ndarray]) -> tuple[np.ndarray, str]:
    """Return the nearest point to P on the three edges, and its region name."""
    candidates = [
        _nearest_on_segment(P, vertices[a], vertices[b], edge, a, b) for edge, a, b in _EDGES
    ]
    # On a tie (P nearest a vertex shared by two edges) the first edge's answer is kept.
    return min(candidates, key=lambda candidate: np.linalg.norm(P - candidate[0]))


def _nearest_on_segment(
    P: np.ndarray, a: np.ndarray, b: np.ndarray, edge: str, a_name: str, b_name: str
) -> tuple[np.ndarray, str]:
    """Clamp P onto the segment a b: the nearest point and ``edge``, ``a_name`` or ``b_name``."""
    e = b - a
    t = float((P - a) @ e / (e @ e))
    tol_t = tolerance.segment_tolerance(P, a, b, t)
    if t <= tol_t:
        return a, a_name
    if t >= 1 - tol_t:
        return b, b_name
    return a + t * e, edge
