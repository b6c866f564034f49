"""Many rays at once: the lecture's 3×3 system for N rays from one point, in one numpy call.

For every ray i the system is the one :func:`raytri.intersect` solves,

    [−R_i  e12  e13] [α_i u_i v_i]ᵀ = P_i − v1,

stacked into an (N, 3, 3) array and inverted by one vectorised ``np.linalg.inv`` (the same
LAPACK routine :func:`raytri.intersect` uses for one matrix, so each ray gets the same
inverse). The tests of :mod:`raytri.tolerance` are applied elementwise with the same
thresholds, so every ray gets the verdict :func:`raytri.intersect` would give it.
"""

from dataclasses import dataclass

import numpy as np

from . import tolerance
from .validate import as_vector, check_length

#: Codes of :attr:`Many.code`: which of the lecture's tests a ray's crossing failed first.
INSIDE, U_NEGATIVE, V_NEGATIVE, SUM_ABOVE_ONE, PARALLEL, DEGENERATE = range(6)

#: The names of the codes, in code order (for the page's legend and for tests).
CODE_NAMES = ("inside", "u < 0", "v < 0", "u + v > 1", "parallel", "degenerate")


@dataclass(frozen=True)
class Many:
    """The result of :func:`intersect_many`: arrays of length N, one entry per ray.

    Attributes
    ----------
    alpha, u, v : numpy.ndarray
        float64; NaN where the ray is parallel or the triangle degenerate.
    inside : numpy.ndarray
        bool; the crossing is in the triangle (boundary included, within rounding tolerance),
        exactly where :func:`raytri.intersect` says ``status == "inside"``.
    behind : numpy.ndarray
        bool; α < 0 beyond its rounding tolerance, as ``Intersection.behind``.
    code : numpy.ndarray
        uint8; :data:`INSIDE`, or the first failed test in the lecture's order:
        :data:`U_NEGATIVE` (u < 0), :data:`V_NEGATIVE` (v < 0), :data:`SUM_ABOVE_ONE`
        (u + v > 1, also used for the rare crossing with u > 1 or v > 1 only), or
        :data:`PARALLEL` / :data:`DEGENERATE` (no solution).
    point : numpy.ndarray
        (N, 3) float64; the crossing P + αr on the triangle's plane; NaN without a solution.
    """

    alpha: np.ndarray
    u: np.ndarray
    v: np.ndarray
    inside: np.ndarray
    behind: np.ndarray
    code: np.ndarray
    point: np.ndarray


def intersect_many(P: object, R: object, v1: object, v2: object, v3: object) -> Many:
    """Intersect N rays P + αR_i (or P_i + αR_i) with the triangle v1 v2 v3, vectorised.

    Parameters
    ----------
    P : array_like
        The rays' origin: 3 finite numbers, or an (N, 3) array with one origin per ray.
    R : array_like
        (N, 3) directions, finite and non-zero; each row's length sets the unit of its α.
    v1, v2, v3 : array_like
        The triangle's vertices, 3 finite numbers each.

    Returns
    -------
    Many
        α, u, v, the inside and behind masks, the failed-test code and the crossing points.

    Raises
    ------
    ValueError
        If R is not (N, 3) finite numbers, a row of R is zero, P is neither 3 numbers nor
        (N, 3), or an edge is longer or shorter than :func:`raytri.intersect` supports.

    Examples
    --------
    >>> hits = intersect_many([0.25, 0.25, 1], [[0, 0, -1], [1, 1, -1]],
    ...                       [0, 0, 0], [1, 0, 0], [0, 1, 0])
    >>> hits.inside.tolist(), hits.code.tolist()
    ([True, False], [0, 3])
    """
    R = _rows("R", R)
    P = _origins(P, len(R))
    v1, v2, v3 = as_vector("v1", v1), as_vector("v2", v2), as_vector("v3", v3)
    with np.errstate(all="ignore"):
        return _solve(P, R, v1, v2, v3)


def _solve(P: np.ndarray, R: np.ndarray, v1: np.ndarray, v2: np.ndarray, v3: np.ndarray) -> Many:
    """Do the work of :func:`intersect_many` on checked float64 arrays."""
    n_rays = len(R)
    e12, e13 = v2 - v1, v3 - v1
    check_length("e12 = v2 − v1", e12, allow_zero=True)
    check_length("e13 = v3 − v1", e13, allow_zero=True)
    n = np.cross(e12, e13)
    nan = np.full(n_rays, np.nan)
    if tolerance.is_degenerate(e12, e13, n):
        code = np.full(n_rays, DEGENERATE, dtype=np.uint8)
        false = np.zeros(n_rays, dtype=bool)
        return Many(
            nan, nan.copy(), nan.copy(), false, false.copy(), code, np.full((n_rays, 3), np.nan)
        )
    # The same elementwise test as tolerance.is_parallel, one ray per row.
    parallel = np.abs(R @ n) <= tolerance.ANGLE_TOL * np.linalg.norm(R, axis=1) * np.linalg.norm(n)
    matrix = np.empty((n_rays, 3, 3))
    matrix[:, :, 0] = -R
    matrix[:, :, 1] = e12
    matrix[:, :, 2] = e13
    # Parallel rays get a harmless stand-in (the normal) so the stacked inverse never fails.
    matrix[parallel, :, 0] = n
    rhs = P - v1
    inverse = np.linalg.inv(matrix)
    x = np.matmul(inverse, rhs[:, :, None])[:, :, 0]
    tol = _solution_tolerance(inverse, matrix, rhs)
    alpha, u, v = x[:, 0], x[:, 1], x[:, 2]
    tol_a, tol_u, tol_v = tol[:, 0], tol[:, 1], tol[:, 2]
    u_neg, v_neg = u < -tol_u, v < -tol_v
    too_big = (u > 1 + tol_u) | (v > 1 + tol_v) | (u + v > 1 + tol_u + tol_v)
    code = np.where(
        u_neg, U_NEGATIVE, np.where(v_neg, V_NEGATIVE, np.where(too_big, SUM_ABOVE_ONE, INSIDE))
    )
    code = np.where(parallel, PARALLEL, code).astype(np.uint8)
    alpha, u, v = (np.where(parallel, np.nan, a) for a in (alpha, u, v))
    point = P + alpha[:, None] * R
    return Many(alpha, u, v, code == INSIDE, ~parallel & (alpha < -tol_a), code, point)


def _solution_tolerance(inverse: np.ndarray, matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """:func:`raytri.tolerance.solution_tolerance` for a stack of systems, row by row."""
    size = np.abs(inverse)
    b = np.abs(rhs)
    column_max = np.max(np.abs(matrix), axis=1)  # (N, 3): the largest |entry| of each column
    spread = np.einsum("nij,nj->ni", size, b)
    # S @ spread with every entry of S's column j equal to column_max[j]: the same sum per row.
    through_columns = np.sum(column_max * spread, axis=1, keepdims=True)
    return (
        tolerance.ROUNDING_FACTOR
        * tolerance.EPS
        * np.einsum("nij,nj->ni", size, b + through_columns)
    )


def _rows(name: str, value: object) -> np.ndarray:
    """Check an (N, 3) array of finite, non-zero directions; return it as float64."""
    try:
        rows = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an (N, 3) array of finite numbers") from None
    if rows.ndim != 2 or rows.shape[1] != 3 or not np.isfinite(rows).all():
        raise ValueError(
            f"{name} must be an (N, 3) array of finite numbers, got shape {rows.shape}"
        )
    with np.errstate(all="ignore"):
        length = np.linalg.norm(rows, axis=1)
    if not (length > 0).all():
        raise ValueError(f"{name} must not contain a zero direction")
    if (length < 1e-75).any() or (length > 1e75).any():
        raise ValueError(
            f"{name} has a direction too short or too long to solve in double precision"
        )
    return rows


def _origins(P: object, n_rays: int) -> np.ndarray:
    """Read one origin for all rays (3 numbers) or one per ray ((N, 3)); return (N, 3)."""
    try:
        shape = np.shape(P)
    except ValueError:
        shape = None
    if shape == (n_rays, 3):
        array = np.asarray(P, dtype=np.float64)
        if not np.isfinite(array).all():
            raise ValueError("P must have finite numbers")
        return array
    return np.broadcast_to(as_vector("P", P), (n_rays, 3))
