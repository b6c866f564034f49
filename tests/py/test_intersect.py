"""Hand-made cases for raytri.intersect: hits, misses, boundary, behind, parallel, degenerate."""

import json
from decimal import Decimal

import numpy as np
import pytest

from exact import json_ready
from raytri import Intersection, intersect

# The unit right triangle in z = 0: n = e12 × e13 = (0, 0, 1).
T = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
DOWN = [0.0, 0.0, -1.0]

# A tilted triangle with coordinates that are not representable in binary (0.1, 0.7 …): a ray
# typed to aim at its vertices and edges is on them as written, only approximately in binary.
AWKWARD = ([0.1, 0.2, 0.3], [1.7, 0.3, 0.1], [0.3, 1.1, 0.7])
AWKWARD_P = [0.7, 0.9, 2.3]
# From P = target + OFFSET (added in decimal), r = −OFFSET reaches the target at α = 1.
OFFSET = (0.6, 0.7, 2.0)

KEYS = {
    "status",
    "alpha",
    "u",
    "v",
    "matrix",
    "rhs",
    "det",
    "inverse",
    "cond",
    "e12",
    "e13",
    "normal",
    "point",
    "point_uv",
    "behind",
    "boundary",
    "tolerance",
    "decided_by",
    "float_verdict",
    "exact",
}


def above(x, y, z=1.0):
    """Intersect the unit triangle with a ray straight down from (x, y, z)."""
    return intersect([x, y, z], DOWN, *T)


def dec(x):
    """Return the number as written."""
    return Decimal(repr(float(x)))


def aimed(target, triangle=AWKWARD):
    """Intersect a triangle with the ray typed to hit target: P = target + OFFSET, r = −OFFSET."""
    P = [float(dec(x) + dec(d)) for x, d in zip(target, OFFSET, strict=True)]
    return intersect(P, [-d for d in OFFSET], *triangle)


def along(a, b, t):
    """Return the point a + t (b − a), in decimal (its floats' shortest decimals are exact)."""
    return [float(dec(x) + dec(t) * (dec(y) - dec(x))) for x, y in zip(a, b, strict=True)]


def test_clean_hit_solves_the_lecture_system():
    hit = above(0.25, 0.5, 2.0)
    assert isinstance(hit, Intersection)
    assert (hit.status, hit.boundary, hit.behind) == ("inside", None, False)
    assert (hit.alpha, hit.u, hit.v) == (2.0, 0.25, 0.5)
    assert hit.point == hit.point_uv == (0.25, 0.5, 0.0)
    assert hit.matrix == ((0.0, 1.0, 0.0), (0.0, 0.0, 1.0), (1.0, 0.0, 0.0))
    assert hit.rhs == (0.25, 0.5, 2.0)
    assert (hit.e12, hit.e13, hit.normal) == ((1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0))
    assert hit.det == pytest.approx(1.0)
    assert hit.cond == pytest.approx(1.0)


def test_matrix_columns_are_minus_r_e12_e13_and_inverse_is_its_inverse():
    P, r = [0.3, -0.2, 4.0], [0.1, 0.2, -1.5]
    hit = intersect(P, r, *AWKWARD)
    v1, v2, v3 = map(np.array, AWKWARD)
    matrix = np.array(hit.matrix)
    np.testing.assert_array_equal(matrix, np.column_stack((-np.array(r), v2 - v1, v3 - v1)))
    np.testing.assert_array_equal(hit.rhs, np.array(P) - v1)
    np.testing.assert_array_equal(hit.normal, np.cross(v2 - v1, v3 - v1))
    assert hit.det == pytest.approx(np.linalg.det(matrix), rel=1e-14)
    np.testing.assert_allclose(np.array(hit.inverse) @ matrix, np.eye(3), atol=1e-14)
    np.testing.assert_allclose([hit.alpha, hit.u, hit.v], np.linalg.solve(matrix, hit.rhs))
    assert hit.cond == pytest.approx(np.linalg.cond(matrix))
    np.testing.assert_allclose(hit.point, hit.point_uv, atol=1e-14)


def test_to_dict_has_exactly_the_contract_keys_and_is_strict_json():
    for hit in (above(0.2, 0.2), above(2, 2), intersect([0, 0, 1], [1, 0, 0], *T)):
        data = hit.to_dict()
        assert set(data) == KEYS
        assert json_ready(data)
        assert json.loads(json.dumps(data, allow_nan=False)) == data


def test_negative_zero_is_shown_as_zero():
    # −r_x for r_x = 0 is −0.0 in numpy; the page should not print "-0".
    matrix = above(0.2, 0.2).to_dict()["matrix"]
    assert all(np.copysign(1.0, x) == 1.0 for row in matrix for x in row if x == 0)


@pytest.mark.parametrize(
    ("x", "y", "why"),
    [(-0.1, 0.5, "u < 0"), (0.5, -0.1, "v < 0"), (0.6, 0.6, "u + v > 1"), (1.5, 0.2, "u > 1")],
)
def test_miss_past_each_edge(x, y, why):
    hit = above(x, y)
    assert hit.status == "outside", why
    assert hit.boundary is None
    assert (hit.u, hit.v) == (x, y)


@pytest.mark.parametrize(
    ("x", "y", "name"),
    [(0, 0, "v1"), (1, 0, "v2"), (0, 1, "v3"), (0.5, 0, "e12"), (0, 0.5, "e13"), (0.5, 0.5, "e23")],
)
def test_exact_hit_on_each_vertex_and_edge(x, y, name):
    hit = above(x, y)
    assert (hit.status, hit.boundary) == ("inside", name)


@pytest.mark.parametrize(("index", "name"), [(0, "v1"), (1, "v2"), (2, "v3")])
def test_ray_aimed_at_awkward_vertex_is_inside_with_vertex_named(index, name):
    hit = aimed(AWKWARD[index])
    assert (hit.status, hit.boundary) == ("inside", name)


def test_rounding_really_moves_u_and_v_at_the_awkward_vertices():
    # Why exact arithmetic: in binary the computed u, v miss the vertex by a hair.
    hits = [aimed(vertex) for vertex in AWKWARD]
    assert any((h.u, h.v) not in ((0, 0), (1, 0), (0, 1)) for h in hits)
    assert all(h.decided_by == "exact" for h in hits)


@pytest.mark.parametrize(("a", "b", "name"), [(0, 1, "e12"), (0, 2, "e13"), (1, 2, "e23")])
@pytest.mark.parametrize("t", [0.3, 0.5, 0.9])
def test_ray_aimed_at_awkward_edge_is_inside_with_edge_named(a, b, name, t):
    hit = aimed(along(AWKWARD[a], AWKWARD[b], t))
    assert (hit.status, hit.boundary) == ("inside", name)


def test_tolerance_is_tiny_for_a_well_conditioned_scene():
    hit = aimed([0.5, 0.5, 0.4])
    assert all(0 < tol < 1e-13 for tol in hit.tolerance)


def test_just_outside_by_more_than_rounding_is_outside():
    assert above(-1e-9, 0.5).status == "outside"
    assert above(0.5, 0.5 + 1e-9).status == "outside"
    assert above(1e-9, 0.5).boundary is None


def test_crossing_behind_the_origin():
    hit = intersect([0.2, 0.2, 1.0], [0, 0, 1], *T)
    assert (hit.status, hit.behind) == ("inside", True)
    assert hit.alpha == -1.0
    assert intersect([5, 5, 1.0], [0, 0, 1], *T).behind  # behind also for a miss


def test_origin_on_the_triangle_is_not_behind():
    # P is the midpoint of edge e23, as written: the ray starts on the triangle, α = 0.
    on_edge = along(AWKWARD[1], AWKWARD[2], 0.5)
    for r in ([0.3, -0.1, 1.0], [-0.3, 0.1, -1.0]):
        hit = intersect(on_edge, r, *AWKWARD)
        assert abs(hit.alpha) <= hit.tolerance[0]
        assert hit.exact["alpha"] == 0
        assert (hit.status, hit.boundary, hit.behind) == ("inside", "e23", False)


@pytest.mark.parametrize(
    ("P", "r", "case"),
    [
        ([0.2, 0.2, 1.0], [1.0, 0.0, 0.0], "above the plane"),
        ([0.2, 0.2, 0.0], [1.0, 1.0, 0.0], "in the plane, through the triangle"),
        ([2.0, 2.0, 0.0], [0.1, 0.7, 0.0], "in the plane, missing"),
    ],
)
def test_parallel_ray(P, r, case):
    hit = intersect(P, r, *T)
    assert hit.status == "parallel", case
    data = hit.to_dict()
    for key in ("alpha", "u", "v", "inverse", "cond", "point", "point_uv", "tolerance"):
        assert data[key] is None, key
    assert (data["behind"], data["boundary"]) == (False, None)
    assert data["det"] == 0.0
    assert len(data["matrix"]) == 3


def test_ray_along_an_awkward_tilted_edge_is_parallel():
    # r = v2 − v1 as written, (1.6, 0.1, −0.2); P = v1 − 2 (v2 − v1) on the edge's line.
    assert intersect([-3.1, 0.0, 0.7], [1.6, 0.1, -0.2], *AWKWARD).status == "parallel"
    assert intersect([5.0, 5.0, 5.0], [5.92, 0.37, -0.74], *AWKWARD).status == "parallel"
    # The float difference v2 − v1 is (1.6, 0.09999999999999998, …): not parallel, as written.
    v1, v2, _ = map(np.array, AWKWARD)
    assert intersect([5.0, 5.0, 5.0], v2 - v1, *AWKWARD).status != "parallel"


@pytest.mark.parametrize(
    ("triangle", "case"),
    [
        (([0, 0, 0], [1, 1, 1], [2, 2, 2]), "collinear"),
        (([0.1, 0.2, 0.3], [0.2, 0.4, 0.6], [0.3, 0.6, 0.9]), "collinear in decimals"),
        (([1, 2, 3], [1, 2, 3], [4, 5, 6]), "v1 = v2"),
        (([1, 2, 3], [4, 5, 6], [4, 5, 6]), "v2 = v3"),
        (([1, 2, 3], [1, 2, 3], [1, 2, 3]), "a point"),
    ],
)
def test_degenerate_triangle(triangle, case):
    hit = intersect([0, 0, 5], [0.3, 0.1, -1], *triangle)
    assert hit.status == "degenerate", case
    data = hit.to_dict()
    assert data["alpha"] is data["inverse"] is data["cond"] is data["boundary"] is None
    assert data["behind"] is False
    assert isinstance(data["det"], float)


def test_degenerate_wins_over_parallel():
    # For n = 0 every r has r·n = 0; the triangle is the problem, so say so.
    assert intersect([0, 0, 5], [1, 1, 1], [0, 0, 0], [1, 1, 1], [2, 2, 2]).status == "degenerate"


def test_nearly_parallel_is_solved_with_a_huge_inverse():
    hit = intersect([0.2, 0.2, 1e-3], [1.0, 0.0, -1e-9], *T)
    assert hit.status == "outside"
    assert hit.alpha == pytest.approx(1e6)
    assert hit.cond > 1e8
    assert np.max(np.abs(hit.inverse)) > 1e8
    assert abs(hit.det) == pytest.approx(1e-9)


def test_only_exact_zero_is_parallel_or_degenerate():
    # A ray at 1e-30 rad to the plane crosses it (far away); a sliver 1e-30 wide is a triangle.
    hit = intersect([0.2, 0.2, 1e-12], [1.0, 0.0, -1e-30], *T)
    assert (hit.status, hit.alpha) == ("outside", pytest.approx(1e18))
    thin = ([0, 0, 0], [1, 0, 0], [0.5, 1e-30, 0])
    assert intersect([0.5, 0, 1], DOWN, *thin).status == "inside"
    assert intersect([0.2, 0.2, 1e-12], [1.0, 0.0, 0.0], *T).status == "parallel"


def test_zero_direction_is_an_error():
    with pytest.raises(ValueError, match="r must be a non-zero direction"):
        intersect([0, 0, 1], [0, 0, 0], *T)


def test_inputs_may_be_tuples_arrays_and_ints_and_are_not_changed():
    P = np.array([1, 1, 4])
    r = (0, 0, -2)
    hit = intersect(P, r, [0, 0, 0], np.array([4.0, 0.0, 0.0]), (0, 4, 0))
    assert (hit.alpha, hit.u, hit.v) == (2.0, 0.25, 0.25)
    np.testing.assert_array_equal(P, [1, 1, 4])


def test_result_is_frozen():
    hit = above(0.2, 0.2)
    with pytest.raises(AttributeError):
        hit.status = "outside"


def test_overflowing_scene_is_a_clear_error():
    with pytest.raises(ValueError, match="e12"):
        intersect([0, 0, 1], DOWN, [0, 0, 0], [1e200, 0, 0], [0, 1e200, 0])
    with pytest.raises(ValueError, match="too large or too small"):
        intersect([1e308, 0, 1], [1, 0, 0], [-1e308, 0, 0], [-1e308, 1, 0], [-1e308, 0, 1])


# Every hand case above, to be checked under scaling.
SCALE_CASES = [
    ([0.25, 0.5, 2.0], DOWN, T),
    ([-0.1, 0.5, 1.0], DOWN, T),
    ([0.5, 0.5, 1.0], DOWN, T),
    ([0.2, 0.2, 1.0], [0, 0, 1], T),
    ([0.2, 0.2, 1.0], [1, 0, 0], T),
    ([0.2, 0.2, 1e-3], [1.0, 0.0, -1e-9], T),
    ([0, 0, 5], [0.3, 0.1, -1], ([0.1, 0.2, 0.3], [0.2, 0.4, 0.6], [0.3, 0.6, 0.9])),
    *((AWKWARD_P, np.subtract(v, AWKWARD_P), AWKWARD) for v in AWKWARD),
    (AWKWARD_P, np.subtract(np.add(AWKWARD[1], AWKWARD[2]) / 2, AWKWARD_P), AWKWARD),
]


@pytest.mark.parametrize("scale", [2.0**20, 2.0**-20])
@pytest.mark.parametrize(("P", "r", "triangle"), SCALE_CASES)
def test_scaling_the_scene_changes_nothing_dimensionless(P, r, triangle, scale):
    base = intersect(P, r, *triangle)
    scaled = intersect(*(np.multiply(x, scale) for x in (P, r, *triangle)))
    assert scaled.status == base.status
    assert scaled.boundary == base.boundary
    assert scaled.behind == base.behind
    # Scaling by a power of two is exact, so α, u, v come out bit for bit the same.
    assert (scaled.alpha, scaled.u, scaled.v) == (base.alpha, base.u, base.v)
    assert scaled.tolerance == base.tolerance
    if base.point is not None:
        assert scaled.point == tuple(x * scale for x in base.point)
