"""Tolerances: when a triangle is degenerate, a ray parallel, a crossing on the boundary.

Every test here is invariant under scaling the whole scene: multiplying every coordinate of
P, r, v1, v2, v3 by the same factor (a power of two, so the scaling itself is exact) gives the
same verdict, because each test compares quantities of the same physical dimension.

Two kinds of tolerance are used.

* **Angles** (degenerate triangle, parallel ray) use a fixed relative threshold,
  :data:`ANGLE_TOL`, on the sine of an angle.
* **Barycentric coordinates** (inside, boundary, behind) use a computed bound on the
  rounding error of α, u and v themselves (:func:`solution_tolerance`), because how far
  rounding moves u depends on the scene: on the condition of the matrix, and on how far the
  ray's origin is compared with the size of the triangle. A fixed number such
  as 1e-12 is far too loose for a unit triangle near the origin (rounding there is ~1e-16) and
  too tight for a ray fired from a million triangle-widths away (rounding there is ~1e-10).
"""

import numpy as np

#: Machine epsilon of float64, 2**-52 ≈ 2.2e-16.
EPS = float(np.finfo(np.float64).eps)

#: Sine threshold for the two angle tests.
#:
#: * degenerate: ``|n| <= ANGLE_TOL * |e12| * |e13|``, i.e. sin(angle between e12 and e13)
#:   ≤ 1e-12;
#: * parallel: ``|r·n| <= ANGLE_TOL * |r| * |n|``, i.e. sin(angle between r and the plane)
#:   ≤ 1e-12.
#:
#: Why 1e-12: vertices typed as decimals that are collinear on paper (0.1, 0.2, 0.3 …) are
#: collinear in floating point only up to rounding, ~1e-16 times the ratio of the
#: coordinates to the triangle's size; 1e-12 catches them unless that ratio exceeds ~1e3.
#: Below 1e-12 the matrix's condition number exceeds ~1e12, so α, u, v would keep at most
#: ~4 significant digits, which is not a meaningful answer. Above it, a "nearly parallel"
#: ray or a thin sliver triangle is solved normally, with a huge inverse and ``cond``.
ANGLE_TOL = 1e-12

#: Safety factor K in :func:`solution_tolerance` and :func:`segment_tolerance`. Against exact
#: rational arithmetic (40,000 random scenes: slivers, nearly parallel rays, far origins,
#: integer and decimal inputs) the worst error seen was 0.8 * EPS * bound; K = 16 leaves a
#: 20x margin for a rounded direction such as r = v1 − P and for scenes the tests have not
#: met. (Pyodide's numpy and CPython's differ in the last bits of the inverse; measured,
#: the difference stays under 2% of the tolerance, so their verdicts agree.)
ROUNDING_FACTOR = 16.0


def is_degenerate(e12: np.ndarray, e13: np.ndarray, n: np.ndarray) -> bool:
    """Tell whether the triangle has no area (collinear or coincident vertices).

    Parameters
    ----------
    e12, e13 : numpy.ndarray
        Edge vectors v2 − v1 and v3 − v1.
    n : numpy.ndarray
        Their cross product e12 × e13.

    Returns
    -------
    bool
        True when ``|n| <= ANGLE_TOL * |e12| * |e13|``; always True when an edge is zero.
    """
    return bool(np.linalg.norm(n) <= ANGLE_TOL * np.linalg.norm(e12) * np.linalg.norm(e13))


def is_parallel(r: np.ndarray, n: np.ndarray) -> bool:
    """Tell whether the ray direction lies in (or parallel to) the triangle's plane.

    Parameters
    ----------
    r : numpy.ndarray
        Ray direction, non-zero.
    n : numpy.ndarray
        Normal e12 × e13 of a non-degenerate triangle.

    Returns
    -------
    bool
        True when ``|r·n| <= ANGLE_TOL * |r| * |n|``. Note ``r·n = -det([-r e12 e13])``.
    """
    return bool(abs(r @ n) <= ANGLE_TOL * np.linalg.norm(r) * np.linalg.norm(n))


def solution_tolerance(inverse: np.ndarray, matrix: np.ndarray, rhs: np.ndarray) -> np.ndarray:
    """Bound the rounding error of the solution x = (α, u, v) = inverse @ rhs.

    With ``A = |inverse|`` and ``b = |rhs|`` (elementwise), and ``S`` the 3×3 matrix whose
    every entry in column j is the largest ``|matrix[i, j]|`` of that column::

        tol = K * EPS * A @ (b + S @ (A @ b))

    The inputs P, r, v1, v2, v3 are taken as exact. Each entry of rhs = P − v1 is then
    exact or one rounding away, which moves x by at most ``EPS * A @ b``. The computed
    inverse is off by at most about ``EPS * A @ |L| @ |U| @ A`` (L U the pivoted factors
    numpy inverts with), and since pivoting only mixes rows, ``|L| @ |U|`` is bounded by the
    column maxima S, not by ``|matrix|``: a zero entry does not stay error-free. Applied to
    rhs this gives ``EPS * A @ S @ A @ b``, which also covers a relative EPS change of the
    matrix (``A @ S @ |x|``, as ``|x| <= A @ b``), e.g. the rounding of the edges
    e12 = v2 − v1, e13 = v3 − v1 or of a direction computed as r = v1 − P. The factor K
    (:data:`ROUNDING_FACTOR`) covers the constants of the 3×3 factorization.

    The bound is dimensionless: scaling the scene, or any one column of the matrix, does not
    change it. It grows with the condition of the matrix, as real rounding does: for a unit
    triangle near the origin and a ray from a few units away it is ~1e-15; for a nearly
    parallel ray it can be large, which is honest, since then u and v really are uncertain.

    Parameters
    ----------
    inverse : numpy.ndarray
        The computed 3×3 inverse of ``matrix``.
    matrix : numpy.ndarray
        The matrix [−r e12 e13].
    rhs : numpy.ndarray
        The right-hand side P − v1.

    Returns
    -------
    numpy.ndarray
        Tolerances (tol_α, tol_u, tol_v); each is at least K·EPS·|x_i|.
    """
    size = np.abs(inverse)
    columns = np.broadcast_to(np.max(np.abs(matrix), axis=0), (3, 3))
    spread = size @ np.abs(rhs)
    return ROUNDING_FACTOR * EPS * (size @ (np.abs(rhs) + columns @ spread))


def classify(u: float, v: float, tol_u: float, tol_v: float) -> tuple[bool, str | None]:
    """Apply the lecture's inclusive test 0 ≤ u ≤ 1, 0 ≤ v ≤ 1, u + v ≤ 1, within tolerance.

    Parameters
    ----------
    u, v : float
        Barycentric coordinates of the crossing.
    tol_u, tol_v : float
        Their rounding tolerances (see :func:`solution_tolerance`); u + v gets
        ``tol_u + tol_v``.

    Returns
    -------
    inside : bool
        Whether the point is in the triangle, boundary included.
    boundary : str or None
        For a point inside and on the boundary: ``"v1"``, ``"v2"``, ``"v3"`` (vertex names
        win) or ``"e12"`` (v ≈ 0), ``"e13"`` (u ≈ 0), ``"e23"`` (u + v ≈ 1); else None.
    """
    tol_w = tol_u + tol_v
    inside = -tol_u <= u <= 1 + tol_u and -tol_v <= v <= 1 + tol_v and u + v <= 1 + tol_w
    if not inside:
        return False, None
    u_zero, v_zero = abs(u) <= tol_u, abs(v) <= tol_v
    u_one, v_one = abs(u - 1) <= tol_u, abs(v - 1) <= tol_v
    sum_one = abs(u + v - 1) <= tol_w
    if u_zero and v_zero:
        return True, "v1"
    if v_zero and (u_one or sum_one):
        return True, "v2"
    if u_zero and (v_one or sum_one):
        return True, "v3"
    if v_zero:
        return True, "e12"
    if u_zero:
        return True, "e13"
    if sum_one:
        return True, "e23"
    return True, None


def segment_tolerance(P: np.ndarray, a: np.ndarray, b: np.ndarray, t: float) -> float:
    """Bound the rounding error of t = (P − a)·(b − a) / |b − a|², the clamp onto an edge.

    ``b − a`` and ``P − a`` are each one rounding away from exact, the dot product and the
    division add a few more, so t is off by at most a small multiple of
    ``EPS * (|P − a| / |b − a| + |t|)``; K (:data:`ROUNDING_FACTOR`) is the multiple.
    Dimensionless, so scale-invariant.

    Parameters
    ----------
    P : numpy.ndarray
        The point.
    a, b : numpy.ndarray
        The segment's end points (distinct).
    t : float
        The computed, unclamped parameter of the projection of P onto the line a b.

    Returns
    -------
    float
        Tolerance on t: within it of 0 or 1, the nearest point is named after the vertex.
    """
    spread = np.linalg.norm(P - a) / np.linalg.norm(b - a) + abs(t)
    return float(ROUNDING_FACTOR * EPS * spread)
