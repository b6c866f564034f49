"""Intersection of a ray with a triangle, solved as in the lecture.

The ray is p(α) = P + αr and the plane of the triangle is p(u, v) = v1 + u e12 + v e13, with
e12 = v2 − v1 and e13 = v3 − v1. Setting them equal and moving the unknowns to the left gives

    [−r  e12  e13] [α u v]ᵀ = P − v1,

which is solved with the explicit inverse of the 3×3 matrix. The crossing is inside the
triangle when 0 ≤ u ≤ 1, 0 ≤ v ≤ 1 and u + v ≤ 1 (inclusive, within rounding tolerance; see
:mod:`raytri.tolerance`).
"""

from dataclasses import dataclass, fields

import numpy as np

from . import tolerance
from .convert import Matrix3, Vec3, matrix3, plain, scalar, vec3
from .validate import as_direction, as_vector, check_length


@dataclass(frozen=True)
class Intersection:
    """The result of :func:`intersect`; every field is a plain Python value.

    Attributes
    ----------
    status : str
        ``"inside"``, ``"outside"``, ``"parallel"`` (r·n = 0 within tolerance: the ray
        misses the plane or lies in it) or ``"degenerate"`` (n = 0 within tolerance:
        collinear or coincident vertices; checked first).
    alpha, u, v : float or None
        The solution; None when parallel or degenerate.
    matrix : tuple
        The matrix [−r e12 e13] as 3 rows, row i = (−r_i, e12_i, e13_i). Always present.
    rhs : tuple
        The right-hand side P − v1.
    det : float
        The determinant of ``matrix`` (numpy.linalg.det). Always present.
    inverse : tuple or None
        The inverse of ``matrix`` as 3 rows; None when parallel or degenerate.
    cond : float or None
        The 2-norm condition number of ``matrix``; None when parallel or degenerate. A
        nearly parallel ray (not below the tolerance) has a huge ``cond`` and ``inverse``.
    e12, e13 : tuple
        The edge vectors v2 − v1 and v3 − v1.
    normal : tuple
        n = e12 × e13, not normalized.
    point : tuple or None
        The crossing p(α) = P + αr.
    point_uv : tuple or None
        The same crossing computed the other way, p(u, v) = v1 + u e12 + v e13.
    behind : bool
        True when α < 0 by more than its rounding tolerance (the plane is crossed behind
        the ray's origin). False when there is no α, and when α is 0 within rounding (P on
        the plane).
    boundary : str or None
        Only when ``status`` is ``"inside"`` and the crossing is on the boundary:
        ``"v1"``, ``"v2"``, ``"v3"`` (vertex names win), else ``"e12"``, ``"e13"``,
        ``"e23"``.
    tolerance : tuple or None
        The rounding tolerances (tol_α, tol_u, tol_v) used for ``behind``, ``status``
        and ``boundary`` (u + v uses tol_u + tol_v); None when there is no solution.
    """

    status: str
    alpha: float | None
    u: float | None
    v: float | None
    matrix: Matrix3
    rhs: Vec3
    det: float
    inverse: Matrix3 | None
    cond: float | None
    e12: Vec3
    e13: Vec3
    normal: Vec3
    point: Vec3 | None
    point_uv: Vec3 | None
    behind: bool
    boundary: str | None
    tolerance: Vec3 | None

    def to_dict(self) -> dict[str, object]:
        """Return the result as a JSON-ready dict (floats, lists, str, bool, None)."""
        return {field.name: plain(getattr(self, field.name)) for field in fields(self)}


def intersect(P: object, r: object, v1: object, v2: object, v3: object) -> Intersection:
    """Intersect the ray P + αr with the triangle v1 v2 v3.

    Parameters
    ----------
    P : array_like
        The ray's origin: 3 finite numbers (list, tuple or numpy array).
    r : array_like
        The ray's direction: 3 finite numbers, not all zero. Its length sets the unit of α.
    v1, v2, v3 : array_like
        The triangle's vertices, 3 finite numbers each. Their order sets the direction of
        n = e12 × e13 (right-hand rule).

    Returns
    -------
    Intersection
        Status, solution, and every intermediate (matrix, inverse, …) for the teaching page.

    Raises
    ------
    TypeError
        If an argument is not a list/tuple/array of numbers.
    ValueError
        If an argument does not have 3 finite numbers; if r is the zero vector ("r must be
        a non-zero direction"); if r, e12 or e13 is too long or too short to solve in
        double precision (see :data:`raytri.validate.MAX_LENGTH`), or a result overflows.

    Notes
    -----
    The tolerances (all invariant under scaling the whole scene) are in
    :mod:`raytri.tolerance`: degenerate when ``|n| <= 1e-12 |e12| |e13|``, parallel when
    ``|r·n| <= 1e-12 |r| |n|``; inside, boundary and behind use a computed bound on the
    rounding error of α, u and v (:func:`raytri.tolerance.solution_tolerance`), so a ray
    aimed exactly at a vertex or an edge is reported inside with the boundary named even
    when rounding puts u or v a hair below 0.

    Examples
    --------
    >>> hit = intersect([0.25, 0.25, 1], [0, 0, -1], [0, 0, 0], [1, 0, 0], [0, 1, 0])
    >>> hit.status, hit.alpha, hit.u, hit.v
    ('inside', 1.0, 0.25, 0.25)
    """
    P = as_vector("P", P)
    r = as_direction("r", r)
    v1, v2, v3 = as_vector("v1", v1), as_vector("v2", v2), as_vector("v3", v3)
    # An overflow is reported by the checks on lengths and results, so numpy need not warn.
    with np.errstate(all="ignore"):
        return _solve(P, r, v1, v2, v3)


def _solve(
    P: np.ndarray, r: np.ndarray, v1: np.ndarray, v2: np.ndarray, v3: np.ndarray
) -> Intersection:
    """Do the work of :func:`intersect` on checked float64 vectors."""
    e12, e13 = v2 - v1, v3 - v1
    check_length("r", r)
    check_length("e12 = v2 − v1", e12, allow_zero=True)
    check_length("e13 = v3 − v1", e13, allow_zero=True)
    n = np.cross(e12, e13)
    matrix = np.column_stack((-r, e12, e13))
    rhs = P - v1
    common = {
        "matrix": matrix3("matrix", matrix),
        "rhs": vec3("rhs = P − v1", rhs),
        "det": scalar("det", np.linalg.det(matrix)),
        "e12": vec3("e12", e12),
        "e13": vec3("e13", e13),
        "normal": vec3("normal", n),
    }
    if tolerance.is_degenerate(e12, e13, n):
        return _no_solution("degenerate", common)
    if tolerance.is_parallel(r, n):
        return _no_solution("parallel", common)
    inverse = np.linalg.inv(matrix)
    alpha, u, v = inverse @ rhs
    tol_alpha, tol_u, tol_v = tolerance.solution_tolerance(inverse, matrix, rhs)
    inside, boundary = tolerance.classify(u, v, tol_u, tol_v)
    return Intersection(
        status="inside" if inside else "outside",
        alpha=scalar("alpha", alpha),
        u=scalar("u", u),
        v=scalar("v", v),
        inverse=matrix3("inverse", inverse),
        cond=scalar("cond", np.linalg.cond(matrix)),
        point=vec3("point = P + αr", P + alpha * r),
        point_uv=vec3("point_uv = v1 + u e12 + v e13", v1 + u * e12 + v * e13),
        behind=bool(alpha < -tol_alpha),
        boundary=boundary,
        tolerance=vec3("tolerance", np.array([tol_alpha, tol_u, tol_v])),
        **common,
    )


def _no_solution(status: str, common: dict) -> Intersection:
    """Build the result for a parallel ray or a degenerate triangle: no α, u, v."""
    return Intersection(
        status=status,
        alpha=None,
        u=None,
        v=None,
        inverse=None,
        cond=None,
        point=None,
        point_uv=None,
        behind=False,
        boundary=None,
        tolerance=None,
        **common,
    )
