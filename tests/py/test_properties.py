"""Property tests of raytri.intersect against exact rational arithmetic (Cramer's rule).

``exact.solve`` gives the true α, u, v of the numbers as written (Fraction(repr(x))), so the
numpy answer can be judged without trusting numpy: its error must be within the reported
tolerance and within a condition-number bound, every verdict must equal the exact one, and rays
aimed exactly at a vertex or an edge must come out inside with that vertex or edge named.
"""

from fractions import Fraction

import numpy as np
import pytest
from hypothesis import assume, example, given, settings
from hypothesis import strategies as st

from exact import solve, verdict
from raytri import intersect
from raytri.tolerance import EPS

# Magnitudes below 1e-30 become 0, so that no edge is shorter than the supported 1e-75.
real = st.floats(-100, 100).map(lambda x: 0.0 if abs(x) < 1e-30 else x)
# Decimals such as 0.1 or -3.7, which binary floats cannot represent exactly.
decimal = st.integers(-100, 100).map(lambda k: k / 10)
integer = st.integers(-20, 20).map(float)


def vectors(numbers):
    """Strategy for a 3-vector of the given numbers."""
    return st.tuples(numbers, numbers, numbers).map(np.array)


def scenes(numbers):
    """Strategy for (P, r, v1, v2, v3) with r non-zero."""
    r = vectors(numbers).filter(lambda x: x.any())
    return st.tuples(vectors(numbers), r, vectors(numbers), vectors(numbers), vectors(numbers))


def solved(P, r, v1, v2, v3):
    """Intersect, keeping only scenes that have a solution (not parallel or degenerate)."""
    hit = intersect(P, r, v1, v2, v3)
    assume(hit.status in ("inside", "outside"))
    return hit


def error_bounds(hit):
    """Return a condition-number bound on the error of (α, u, v), one for each.

    The solver computes x = X b with X the computed inverse; X is off by about
    EPS * cond * |inverse|, so x is off by at most a small multiple of
    EPS * cond * |inverse| * |b| (2-norms), plus the rounding of the product itself.
    """
    inverse = np.array(hit.inverse)
    size = np.linalg.norm(inverse, 2) * np.linalg.norm(hit.rhs)
    return np.full(3, 32 * EPS * (hit.cond + 3) * size)


@settings(max_examples=400)
@given(scenes(real) | scenes(integer) | scenes(decimal))
# A sliver whose SVD rounds its smallest singular value to 0: κ still comes out finite.
@example(
    tuple(
        map(
            np.array,
            ([0.0, 0, 0], [0.0, 0, 1], [0.0, 0, 1], [0.0, 1, 0], [4.570566460237854e-18, 0, 0]),
        )
    )
)
def test_solution_matches_exact_cramer(scene):
    hit = solved(*scene)
    assume(hit.tolerance is not None and hit.inverse is not None)
    exact = solve(*scene)
    assert exact is not None  # a solved system is not singular
    got = (hit.alpha, hit.u, hit.v)
    for name, value, true, tol, bound in zip(
        "αuv", got, exact, hit.tolerance, error_bounds(hit), strict=True
    ):
        error = abs(Fraction(value) - true)
        assert error <= Fraction(tol), f"{name}: error {float(error):.3g} > tolerance {tol:.3g}"
        assert error <= Fraction(bound), f"{name}: error {float(error):.3g} > cond bound"


@settings(max_examples=400)
@given(scenes(real) | scenes(integer) | scenes(decimal))
def test_verdict_equals_exact_arithmetic(scene):
    hit = intersect(*scene)
    assert (hit.status, hit.boundary, hit.behind) == verdict(*scene)
    if hit.decided_by == "float":
        assert hit.float_verdict is None


VERTICES = ("v1", "v2", "v3")
EDGES = {"e12": (0, 1), "e13": (0, 2), "e23": (1, 2)}


@settings(max_examples=300)
@given(
    P=vectors(integer),
    triangle=st.tuples(vectors(integer), vectors(integer), vectors(integer)),
    target=st.sampled_from([*VERTICES, *EDGES]),
    t=st.sampled_from([0.25, 0.5, 0.75]),
)
def test_exact_vertex_and_edge_hits_are_inside_and_named(P, triangle, target, t):
    # Integer vertices, quarter steps along edges: the target is exact, and so is r.
    if target in VERTICES:
        point = triangle[VERTICES.index(target)]
    else:
        a, b = (triangle[i] for i in EDGES[target])
        point = a + t * (b - a)
    r = point - P
    assume(r.any())
    hit = solved(P, r, *triangle)
    assert (hit.status, hit.boundary) == ("inside", target)


@settings(max_examples=300)
@given(scene=scenes(decimal), target=st.sampled_from([*VERTICES, *EDGES]))
def test_rays_aimed_by_a_rounded_difference_get_the_exact_verdict(scene, target):
    # r = target − P is rounded, so the ray as written misses the target by a hair (or not):
    # whatever it does, the verdict is what exact arithmetic says.
    P, _, *triangle = scene
    if target in VERTICES:
        point = triangle[VERTICES.index(target)]
    else:
        a, b = (triangle[i] for i in EDGES[target])
        point = a + 0.3 * (b - a)
    r = point - P
    assume(r.any())
    hit = intersect(P, r, *triangle)
    assert (hit.status, hit.boundary, hit.behind) == verdict(P, r, *triangle)


@settings(max_examples=200)
@given(scene=scenes(real) | scenes(decimal), power=st.sampled_from([-60, -20, -1, 1, 20, 60]))
def test_scaling_by_a_power_of_two_changes_nothing_dimensionless(scene, power):
    base = intersect(*scene)
    scaled = intersect(*(x * 2.0**power for x in scene))
    assert (scaled.status, scaled.boundary, scaled.behind) == (
        base.status,
        base.boundary,
        base.behind,
    )
    assert (scaled.alpha, scaled.u, scaled.v) == (base.alpha, base.u, base.v)


@settings(max_examples=300)
@given(scenes(real) | scenes(decimal))
def test_both_ways_of_computing_the_crossing_agree(scene):
    hit = solved(*scene)
    assume(hit.tolerance is not None)
    P, r, v1, v2, v3 = scene
    # Both points carry the solution's error, which the tolerances bound: each coordinate
    # may be off by tol_α |r| on one side and tol_u |e12| + tol_v |e13| on the other.
    tol_alpha, tol_u, tol_v = hit.tolerance
    size = np.abs(P) + abs(hit.alpha) * np.abs(r) + np.abs(v1)
    size += abs(hit.u) * np.abs(v2 - v1) + abs(hit.v) * np.abs(v3 - v1)
    slack = tol_alpha * np.abs(r) + tol_u * np.abs(v2 - v1) + tol_v * np.abs(v3 - v1)
    difference = np.abs(np.subtract(hit.point, hit.point_uv))
    assert np.all(difference <= slack + 8 * EPS * size)


@pytest.mark.parametrize("tilt", [1e-3, 1e-6, 1e-9, 1e-11])
def test_nearly_parallel_rays_keep_their_error_within_tolerance(tilt):
    # A ray at angle ~tilt to the plane of a triangle: cond grows like 1/tilt.
    v1, v2, v3 = np.array([0.1, 0.2, 0.3]), np.array([1.7, 0.3, 0.1]), np.array([0.3, 1.1, 0.7])
    n = np.cross(v2 - v1, v3 - v1)
    n_hat = n / np.linalg.norm(n)
    P = np.array([0.5, 0.5, 0.5]) + n_hat
    r = (v2 - v1) / np.linalg.norm(v2 - v1) - tilt * n_hat
    hit = intersect(P, r, v1, v2, v3)
    assert hit.status in ("inside", "outside")
    assert hit.cond > 0.1 / tilt
    exact = solve(P, r, v1, v2, v3)
    for value, true, tol in zip((hit.alpha, hit.u, hit.v), exact, hit.tolerance, strict=True):
        assert abs(Fraction(value) - true) <= Fraction(tol)
