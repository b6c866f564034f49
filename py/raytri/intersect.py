"""Intersection of a ray with a triangle, solved as in the lecture.

The ray is p(α) = P + αr and the plane of the triangle is p(u, v) = v1 + u e12 + v e13, with
e12 = v2 − v1 and e13 = v3 − v1. Setting them equal and moving the unknowns to the left gives

    [−r  e12  e13] [α u v]ᵀ = P − v1,

which is solved with the inverse of the 3×3 matrix, in closed form: adj/det, i.e. Cramer's
rule (:mod:`raytri.many`, the same code the ray fan runs). The crossing is inside the triangle
when 0 ≤ u ≤ 1, 0 ≤ v ≤ 1 and u + v ≤ 1, inclusive. The verdict is exact for the numbers as
written (:mod:`raytri.tolerance`); the numbers shown are float64.
"""

from dataclasses import dataclass, fields

import numpy as np

from . import tolerance
from .convert import Matrix3, Vec3, matrix3, plain, scalar, vec3
from .many import Scene
from .validate import as_direction, as_vector, check_length


@dataclass(frozen=True)
class Intersection:
    """The result of :func:`intersect`; every field is a plain Python value.

    Attributes
    ----------
    status : str
        ``"inside"``, ``"outside"``, ``"parallel"`` (r·n = 0: the ray misses the plane or
        lies in it) or ``"degenerate"`` (n = 0: collinear or coincident vertices; checked
        first). Exact for the numbers as written, as are ``boundary`` and ``behind``.
    alpha, u, v : float or None
        The float64 solution (Cramer's rule); None when parallel or degenerate. When floats
        find no crossing (their det is 0) but exact arithmetic does, the exact values
        rounded to float64.
    matrix : tuple
        The matrix [−r e12 e13] as 3 rows, row i = (−r_i, e12_i, e13_i). Always present.
    rhs : tuple
        The right-hand side P − v1.
    det : float
        The determinant of ``matrix``, −r·n, computed in float64. Always present.
    inverse : tuple or None
        The inverse of ``matrix`` (adj/det) as 3 rows; None when parallel or degenerate, or
        when the float det is 0 or the inverse overflows.
    cond : float or None
        The 2-norm condition number of ``matrix`` (numpy.linalg.cond); None when there is
        no solution or it is infinite. A nearly parallel ray has a huge ``cond``.
    e12, e13 : tuple
        The edge vectors v2 − v1 and v3 − v1.
    normal : tuple
        n = e12 × e13, not normalized.
    point : tuple or None
        The crossing p(α) = P + αr.
    point_uv : tuple or None
        The same crossing computed the other way, p(u, v) = v1 + u e12 + v e13.
    behind : bool
        α < 0 exactly (the plane is crossed behind the ray's origin). False when there is
        no α, and when α = 0 (P on the plane).
    boundary : str or None
        Only when ``status`` is ``"inside"`` and the crossing is exactly on the boundary:
        ``"v1"``, ``"v2"``, ``"v3"`` (vertex names win), else ``"e12"``, ``"e13"``, ``"e23"``.
    tolerance : tuple or None
        Proven bounds (tol_α, tol_u, tol_v) on the distance of α, u, v from their exact
        values (:mod:`raytri.tolerance`); None when there is no solution or the float det
        is within its own bound of 0 (then nothing bounds them).
    decided_by : str
        ``"float"`` when the float bounds settled the verdict, ``"exact"`` when fractions
        were needed (the crossing, or n, was within its bound of a boundary, or the
        lecture's plain test on the float numbers would have said something else).
    float_verdict : dict or None
        None when the lecture's plain test on the float numbers (0 ≤ u ≤ 1, 0 ≤ v ≤ 1,
        u + v ≤ 1, boundaries by equality, behind by α < 0, parallel by det == 0,
        degenerate by n == 0) says what ``status``, ``boundary`` and ``behind`` say; else
        that test's ``{"status", "boundary", "behind"}``. Never set when ``decided_by`` is
        ``"float"``.
    exact : dict or None
        When ``decided_by`` is ``"exact"`` and there is a crossing: ``{"alpha", "u", "v"}``,
        the exact solution rounded to float64 (None for a value that overflows).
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
    decided_by: str = "float"
    float_verdict: dict | None = None
    exact: dict | None = None

    def to_dict(self) -> dict[str, object]:
        """Return the result as a JSON-ready dict (floats, lists, dicts, str, bool, None)."""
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
    Each coordinate means its shortest decimal (``Fraction(repr(x))``): a ray typed to aim
    through 0.1, 0.7, 0.3 at a vertex hits it, exactly. Parallel means r·n = 0 and degenerate
    n = 0, exactly: a ray at 1e-20 rad to the plane is solved (with a huge ``cond``, and the
    verdict from fractions when the float numbers cannot settle it).

    Examples
    --------
    >>> hit = intersect([0.25, 0.25, 1], [0, 0, -1], [0, 0, 0], [1, 0, 0], [0, 1, 0])
    >>> hit.status, hit.alpha, hit.u, hit.v, hit.decided_by
    ('inside', 1.0, 0.25, 0.25, 'float')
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
    check_length("r", r)
    scene = Scene(P, v1, v2, v3)
    e12, e13, n = scene.e12, scene.e13, scene.n
    matrix = np.column_stack((-r, e12, e13))
    rhs = P - v1
    rays = scene.rays(r[None, :])
    d, s, t, w = (float(x[0]) for x in rays.scaled)
    k12, k13, kr = scene.k12, scene.k13, rays.kr
    det = -float(np.ldexp(d, -(kr + k12 + k13)))
    common = {
        "matrix": matrix3("matrix", matrix),
        "rhs": vec3("rhs = P − v1", rhs),
        "det": scalar("det", det),
        "e12": vec3("e12", e12),
        "e13": vec3("e13", e13),
        "normal": vec3("normal", n),
    }
    alpha, u, v = (float(x[0]) for x in (rays.alpha, rays.u, rays.v))
    float_says = tolerance.plain_verdict(alpha, u, v, d == 0, not n.any())
    if scene.degenerate:
        says = ("degenerate", None, False)
        by = "exact" if scene.degenerate_by_exact else "float"
    else:
        if rays.by_float[0]:
            g = scene.g
            says = tolerance.verdict(*(tolerance.sign(x) for x in (d, s, t, w, g)))
            if says != float_says:  # a verdict the page shows beside contradicting numbers
                rays.decide_exactly(0, r, scene.exact())
        by = "float" if rays.verdicts is None else "exact"
        if by == "exact":
            says = rays.verdicts[0]
    status, boundary, behind = says
    disagree = None
    if float_says != says:
        disagree = dict(zip(("status", "boundary", "behind"), float_says, strict=True))
    if status in ("parallel", "degenerate"):
        return _no_solution(status, common, by, disagree)
    exact = None
    if by == "exact":
        solution = scene.exact().solution(r)
        finite = [x if np.isfinite(x) else None for x in solution]
        exact = dict(zip(("alpha", "u", "v"), finite, strict=True))
        if not np.isfinite([alpha, u, v]).all():
            alpha, u, v = solution
    bounds = _bounds(rays, scene, (d, s, t, w))
    inverse = _inverse(scene, r, rays.kr, d)
    return Intersection(
        status=status,
        alpha=scalar("alpha", alpha),
        u=scalar("u", u),
        v=scalar("v", v),
        inverse=inverse,
        cond=_condition(matrix, inverse),
        point=vec3("point = P + αr", P + alpha * r),
        point_uv=vec3("point_uv = v1 + u e12 + v e13", v1 + u * e12 + v * e13),
        behind=behind,
        boundary=boundary,
        tolerance=bounds,
        decided_by=by,
        float_verdict=disagree,
        exact=exact,
        **common,
    )


def _bounds(rays, scene, values) -> Vec3 | None:
    """Bound |α − α̃|, |u − ũ|, |v − ṽ| from the bounds of d, s, t and g (scaled units)."""
    d, s, t, _ = values
    bd, bs, bt, _ = (float(b[0]) for b in rays.bounds)
    g, bg = scene.g, scene.g_bound
    margin = abs(d) - bd
    if not margin > 0:
        return None
    unit, safety = tolerance.UNIT, tolerance.SAFETY

    def bound(x: float, bx: float, k: int) -> float:
        ratio = abs(x / d)
        # x / d is computed as x · fl(1/d): two roundings, 2u + u² ≤ 3u relative.
        value = ((bx + ratio * (1 + 3 * unit) * bd) / margin + 3 * unit * ratio) * safety**2
        return float(np.ldexp(value, k))

    kb, kr = scene.kb, rays.kr
    out = (bound(g, bg, kr - kb), bound(s, bs, scene.k12 - kb), bound(t, bt, scene.k13 - kb))
    return out if all(np.isfinite(out)) else None


def _inverse(scene, r: np.ndarray, kr: int, d: float) -> Matrix3 | None:
    """adj/det of [−r e12 e13] from the scaled columns; None when det is 0 or it overflows."""
    if d == 0:
        return None
    rs = r * 2.0**kr
    e12, e13 = (np.array(scene.scaled_vectors[name][0]) for name in ("e12", "e13"))
    rows = (-np.array(scene.scaled_n) / d, np.cross(e13, rs) / d, np.cross(rs, e12) / d)
    exponents = (kr, scene.k12, scene.k13)
    inverse = np.array([np.ldexp(row, k) for row, k in zip(rows, exponents, strict=True)])
    if not np.isfinite(inverse).all():
        return None
    return matrix3("inverse", inverse)


def _condition(matrix: np.ndarray, inverse: list | None) -> float | None:
    """Return the 2-norm condition number of ``matrix``, None when it is infinite.

    The SVD rounds a singular value below eps·σmax to zero (r of 1e-18 beside edges of 100),
    which would call a solvable system's κ infinite: then ‖A‖₂‖A⁻¹‖₂ from the inverse.
    """
    cond = float(np.linalg.cond(matrix))
    if not np.isfinite(cond) and inverse is not None:
        with np.errstate(over="ignore", invalid="ignore"):
            cond = float(np.linalg.norm(matrix, 2) * np.linalg.norm(np.array(inverse), 2))
    return _finite(cond)


def _finite(x: float) -> float | None:
    """Return a finite float, else None."""
    x = float(x)
    return x if np.isfinite(x) else None


def _no_solution(status: str, common: dict, by: str, disagree: dict | None) -> Intersection:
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
        decided_by=by,
        float_verdict=disagree,
        **common,
    )
