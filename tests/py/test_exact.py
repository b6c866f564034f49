"""Every verdict equals exact arithmetic for the numbers as written (Cramer's rule in fractions).

The scenes are the ones a rounding tolerance gets wrong: P far from the triangle (up to 1e300
along well-conditioned rays), triangles far from the origin, mixed scales, and rays typed to hit
a vertex or an edge through decimals such as 0.1 and 0.7.
"""

from decimal import Decimal

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import exact
from raytri import closest_point, intersect
from raytri.many import CODE_NAMES, intersect_many

decimal = st.integers(-30, 30).map(lambda k: k / 10)
small = st.integers(-9, 9).map(float)


def vec(numbers):
    """Strategy for a 3-vector of the given numbers."""
    return st.tuples(numbers, numbers, numbers).map(list)


def agree(P, r, v1, v2, v3):
    """Assert intersect, intersect_many and closest_point give the exact verdicts."""
    hit = intersect(P, r, v1, v2, v3)
    want = exact.verdict(P, r, v1, v2, v3)
    assert (hit.status, hit.boundary, hit.behind) == want, (hit.to_dict(), want)
    assert hit.decided_by in ("float", "exact")
    if hit.decided_by == "float":
        assert hit.float_verdict is None
    many = intersect_many(P, [r], v1, v2, v3)
    assert bool(many.inside[0]) == (want[0] == "inside")
    assert bool(many.behind[0]) == want[2]
    if want[0] in ("parallel", "degenerate"):
        assert CODE_NAMES[many.code[0]] == want[0]
    assert closest_point(P, v1, v2, v3).region == exact.region(P, v1, v2, v3)
    return hit


def plus(a, b):
    """Add a + b in decimal: the float whose shortest decimal is the exact sum (≤ 15 digits)."""
    return [float(Decimal(repr(x)) + Decimal(repr(y))) for x, y in zip(a, b, strict=True)]


# The scenes: each was "inside" under the old tolerance.
UNIT = ([0, 0, 0], [1, 0, 0], [0, 1, 0])
FAR = ([1e15, 1e15, 0], [1e15 + 1, 1e15, 0], [1e15, 1e15 + 1, 0])


@pytest.mark.parametrize(
    ("P", "r", "triangle", "status"),
    [
        ([-3, -3, 1e17], [0, 0, -1], UNIT, "outside"),
        ([1000, 0.25, 1e20], [0, 0, -1], UNIT, "outside"),
        ([1.01, 0, 1e14], [0, 0, -1], UNIT, "outside"),
        ([1e15 - 2, 1e15 + 0.5, 10], [0, 0, -1], FAR, "outside"),
        ([1e15 + 0.25, 1e15 + 0.25, 10], [0, 0, -1], FAR, "inside"),
        ([1e19, -1e-21, 1], [0, 0, -1], ([0, 0, 0], [1e20, 0, 0], [0, 1e-20, 0]), "outside"),
    ],
)
def test_clear_misses_far_away_are_outside(P, r, triangle, status):
    hit = agree(P, r, *triangle)
    assert hit.status == status
    assert hit.decided_by == "float"  # clear cases cost nothing extra


def test_a_vertex_typed_in_decimals_is_hit_exactly():
    v = ([0.1, 0.7, 0.3], [1.7, 0.3, 0.1], [0.3, 1.1, 0.7])
    hit = agree([0.1, 0.7, 1.3], [0, 0, -1], *v)
    assert (hit.status, hit.boundary) == ("inside", "v1")
    assert hit.decided_by == "exact"


def test_float_and_exact_disagree_and_say_so():
    # As written, (0.01, 0.27) is 0.1 of the way from v3 to v2: on the edge e23. In binary
    # floats u + v comes out 1.0000000000000002.
    hit = intersect([0.01, 0.27, 1], [0, 0, -1], [0, 0, 0], [0.1, 0, 0], [0, 0.3, 0])
    assert (hit.status, hit.boundary, hit.decided_by) == ("inside", "e23", "exact")
    assert hit.u + hit.v > 1
    assert hit.float_verdict == {"status": "outside", "boundary": None, "behind": False}
    assert hit.exact == {"alpha": 1.0, "u": 0.1, "v": 0.9}
    assert hit.to_dict()["float_verdict"]["status"] == "outside"


def test_decimal_collinear_vertices_are_degenerate():
    hit = agree([0, 0, 5], [0.3, 0.1, -1], [0.1, 0.2, 0.3], [0.2, 0.4, 0.6], [0.3, 0.6, 0.9])
    assert hit.status == "degenerate"


def test_a_nearly_parallel_ray_is_solved():
    hit = agree([0.2, 0.2, 1e-12], [1.0, 0.0, -1e-20], *UNIT)
    assert hit.status == "outside"
    assert hit.alpha == pytest.approx(1e8)


@settings(max_examples=60)
@given(
    st.integers(-20, 300),
    st.integers(1, 9).map(lambda k: k / 10),
    st.integers(1, 9).map(lambda k: k / 10),
    vec(st.integers(-5, 5).map(lambda k: k / 4)),
    vec(decimal),
    vec(decimal),
    vec(decimal),
)
def test_far_from_the_triangle(power, tu, tv, tilt, v1, v2, v3):
    """P up to 1e300 away along a well-conditioned ray aimed at a point of the plane."""
    e12, e13 = np.subtract(v2, v1), np.subtract(v3, v1)
    n = np.cross(e12, e13)
    if np.linalg.norm(n) < 1e-3:
        return
    r = -(n / np.linalg.norm(n) + 0.3 * np.array(tilt))
    target = np.add(v1, tu * e12 + tv * e13)
    P = list(target - 10.0**power * r)
    if np.isfinite(P).all():
        agree(P, list(r), v1, v2, v3)


@settings(max_examples=60)
@given(st.integers(3, 18), vec(small), vec(small), vec(small), vec(decimal), vec(small))
def test_far_from_the_origin(power, v1, v2, v3, P, r):
    shift = [10.0**power, -(10.0**power), 3 * 10.0**power]
    if any(r):
        agree(
            *(np.add(x, shift).tolist() for x in (P,)),
            r,
            *(np.add(x, shift).tolist() for x in (v1, v2, v3)),
        )


@settings(max_examples=60)
@given(
    vec(st.integers(-40, 40)), vec(decimal), vec(decimal), vec(decimal), vec(decimal), vec(decimal)
)
def test_mixed_scales(powers, P, r, v1, v2, v3):
    """Each axis has its own scale, from 1e-40 to 1e40."""
    scale = np.array([10.0**p for p in powers])
    if any(r):
        agree(*(list(np.array(x) * scale) for x in (P, r, v1, v2, v3)))


@settings(max_examples=80)
@given(
    vec(decimal),
    vec(decimal),
    vec(decimal),
    vec(decimal),
    st.sampled_from(["v1", "v2", "v3", "e12", "e13", "e23"]),
    st.sampled_from([0.1, 0.3, 0.5, 0.7]),
)
def test_decimal_vertex_and_edge_hits(v1, v2, v3, offset, aim, t):
    """A ray typed to hit a vertex or an edge point whose decimals are exact sums."""
    if not any(offset):
        return
    points = {"v1": v1, "v2": v2, "v3": v3}
    if aim in points:
        target = points[aim]
    else:
        a, b = points["v" + aim[1]], points["v" + aim[2]]
        target = [
            float(Decimal(repr(x)) + Decimal(repr(t)) * (Decimal(repr(y)) - Decimal(repr(x))))
            for x, y in zip(a, b, strict=True)
        ]
    P = plus(target, offset)
    r = [-x for x in offset]
    hit = agree(P, r, v1, v2, v3)
    if hit.status not in ("degenerate", "parallel"):
        assert hit.status == "inside"


@settings(max_examples=50)
@given(
    vec(decimal),
    vec(decimal),
    vec(decimal),
    vec(decimal),
    st.lists(vec(decimal), min_size=1, max_size=8),
)
def test_the_fan_uses_the_same_rule_per_ray(P, v1, v2, v3, R):
    R = [r for r in R if any(r)]
    if not R:
        return
    many = intersect_many(P, R, v1, v2, v3)
    for i, r in enumerate(R):
        status, _, behind = exact.verdict(P, r, v1, v2, v3)
        assert bool(many.inside[i]) == (status == "inside")
        assert bool(many.behind[i]) == behind


@settings(max_examples=200, deadline=None)
@given(st.lists(st.floats(allow_nan=True, allow_infinity=True, width=64), min_size=1, max_size=40))
def test_magnitude_is_numpy_abs_bit_for_bit(values):
    """The sign-bit magnitude the bounds use gives the very bits of numpy.abs, NaN and −0 too."""
    from raytri.tolerance import magnitude

    x = np.array(values, dtype=np.float64)
    want = np.abs(x).view(np.int64)
    assert np.array_equal(magnitude(x).view(np.int64), want)
    out = np.empty_like(x)
    assert magnitude(x, out=out) is out
    assert np.array_equal(out.view(np.int64), want)
    strided = np.repeat(x, 2)[::2]  # a view that is not contiguous
    assert np.array_equal(magnitude(strided).view(np.int64), want)


def test_magnitude_leaves_other_dtypes_to_numpy():
    from raytri.tolerance import magnitude

    assert magnitude(np.array([-3, 4])).tolist() == [3, 4]
    assert magnitude(np.array([-3.5], dtype=np.float32)).dtype == np.float32
