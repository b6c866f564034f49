"""raytri.closest_point: each region, brute force, degenerate triangles, scaling."""

import json
import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from exact import json_ready
from raytri import ClosestPoint, closest_point
from raytri.tolerance import EPS

T = ([0.0, 0.0, 0.0], [1.0, 0.0, 0.0], [0.0, 1.0, 0.0])
AWKWARD = ([0.1, 0.2, 0.3], [1.7, 0.3, 0.1], [0.3, 1.1, 0.7])
KEYS = {"status", "distance", "closest", "foot", "alpha", "u", "v", "region", "decided_by"}


def test_face_region_is_the_foot_of_the_perpendicular():
    near = closest_point([0.25, 0.5, 3.0], *T)
    assert isinstance(near, ClosestPoint)
    assert (near.status, near.region) == ("ok", "face")
    assert near.closest == near.foot == (0.25, 0.5, 0.0)
    assert (near.u, near.v) == (0.25, 0.5)
    assert near.distance == 3.0
    # P + α n̂ = foot with n̂ = (0, 0, 1): P is 3 above the plane, so α = −3.
    assert near.alpha == -3.0
    assert closest_point([0.25, 0.5, -3.0], *T).alpha == 3.0


@pytest.mark.parametrize(
    ("P", "region", "closest"),
    [
        ([0.5, -1.0, 2.0], "e12", (0.5, 0.0, 0.0)),
        ([-1.0, 0.5, -2.0], "e13", (0.0, 0.5, 0.0)),
        ([1.0, 1.0, 0.5], "e23", (0.5, 0.5, 0.0)),
        ([-1.0, -2.0, 1.0], "v1", (0.0, 0.0, 0.0)),
        ([3.0, -0.5, 1.0], "v2", (1.0, 0.0, 0.0)),
        ([-0.5, 3.0, -1.0], "v3", (0.0, 1.0, 0.0)),
    ],
)
def test_edge_and_vertex_regions(P, region, closest):
    near = closest_point(P, *T)
    assert (near.status, near.region) == ("ok", region)
    np.testing.assert_allclose(near.closest, closest, atol=1e-15)
    assert near.distance == pytest.approx(np.linalg.norm(np.subtract(P, closest)))
    assert near.foot == (P[0], P[1], 0.0)


@pytest.mark.parametrize(
    ("P", "region"),
    [([0.0, -1.0, 1.0], "v1"), ([1.0, -1.0, 1.0], "v2"), ([-1.0, 1.0, 1.0], "v3")],
)
def test_on_the_border_between_edge_and_vertex_regions_the_vertex_is_named(P, region):
    # The perpendicular onto the edge's line lands exactly on the vertex (t = 0 or 1).
    assert closest_point(P, *T).region == region


def test_point_on_the_triangle_has_distance_zero():
    near = closest_point([0.2, 0.3, 0.0], *T)
    assert (near.region, near.distance, near.alpha) == ("face", 0.0, 0.0)


def test_awkward_point_on_a_vertex_edge_border_names_the_vertex():
    # P projects onto the line of e12 exactly at v2 (t = 1 as written), outside the triangle.
    triangle = ([0.1, 0.2, 0.0], [1.7, 0.2, 0.0], [0.3, 1.1, 0.0])
    near = closest_point([1.7, -0.3, 0.4], *triangle)
    assert near.region == "v2"
    assert near.closest == (1.7, 0.2, 0.0)
    # A hair before v2 the clamp is inside the edge.
    assert closest_point([1.6999999999999, -0.3, 0.4], *triangle).region == "e12"


@pytest.mark.parametrize(
    "triangle",
    [
        ([0, 0, 0], [1, 1, 1], [2, 2, 2]),
        ([1, 2, 3], [1, 2, 3], [4, 5, 6]),
        ([1, 2, 3], [1, 2, 3], [1, 2, 3]),
    ],
)
def test_degenerate_triangle_gives_no_values(triangle):
    data = closest_point([0, 0, 5], *triangle).to_dict()
    assert data == dict.fromkeys(KEYS) | {"status": "degenerate"}


def test_to_dict_is_strict_json_with_the_contract_keys():
    for P in ([0.2, 0.2, 1.0], [5.0, 5.0, 5.0]):
        data = closest_point(P, *AWKWARD).to_dict()
        assert set(data) == KEYS
        assert json_ready(data)
        assert json.loads(json.dumps(data, allow_nan=False)) == data


@pytest.mark.parametrize("scale", [2.0**20, 2.0**-20])
@pytest.mark.parametrize(
    "P", [[0.25, 0.5, 3.0], [0.5, -1.0, 2.0], [0.0, -1.0, 1.0], [3.0, -0.5, 1.0], [1, 1, 0.5]]
)
def test_scaling_changes_neither_region_nor_coordinates(P, scale):
    base = closest_point(P, *T)
    scaled = closest_point(*(np.multiply(x, scale) for x in (P, *T)))
    assert scaled.region == base.region
    assert (scaled.u, scaled.v) == (base.u, base.v)
    assert scaled.distance == base.distance * scale
    assert scaled.alpha == base.alpha * scale  # α is a length here: r = n̂ is a unit vector


# Brute force: sample the triangle on a grid of barycentric coordinates.
GRID = 120
_i, _j = np.meshgrid(np.arange(GRID + 1), np.arange(GRID + 1), indexing="ij")
_keep = _i + _j <= GRID
SAMPLES_U, SAMPLES_V = _i[_keep] / GRID, _j[_keep] / GRID

# Magnitudes below 1e-30 become 0, so that no edge is shorter than the supported 1e-75.
coordinate = st.floats(-5, 5).map(lambda x: 0.0 if abs(x) < 1e-30 else x)
point = st.tuples(coordinate, coordinate, coordinate)


@settings(max_examples=150)
@given(P=point, v1=point, v2=point, v3=point)
def test_distance_matches_brute_force_and_closest_is_in_the_triangle(P, v1, v2, v3):
    near = closest_point(P, v1, v2, v3)
    if near.status == "degenerate":
        return
    P, v1, v2, v3 = map(np.array, (P, v1, v2, v3))
    e12, e13 = v2 - v1, v3 - v1
    samples = v1 + np.outer(SAMPLES_U, e12) + np.outer(SAMPLES_V, e13)
    brute = np.min(np.linalg.norm(samples - P, axis=1))
    # Every sample is in the triangle, so none can beat the true minimum; and the true
    # closest point is within one grid cell's diagonal of a sample.
    cell = (np.linalg.norm(e12) + np.linalg.norm(e13)) / GRID
    # Rounding: the cross product n = e12 × e13, hence n̂ and the solve, lose accuracy like
    # EPS / sin(angle at v1), which matters only for slivers near the degenerate threshold.
    sine = np.linalg.norm(np.cross(e12, e13)) / (np.linalg.norm(e12) * np.linalg.norm(e13))
    size = np.linalg.norm(P - v1) + np.linalg.norm(e12) + np.linalg.norm(e13)
    scale = 1e-12 * (1 + np.abs(np.concatenate((P, v1, v2, v3))).max()) + 64 * EPS / sine * size
    assert near.distance <= brute + scale
    assert brute <= near.distance + cell + scale
    assert near.distance == pytest.approx(np.linalg.norm(P - near.closest), abs=scale)
    if near.region == "face":
        assert near.distance == pytest.approx(abs(near.alpha), rel=1e-9, abs=scale)
    # The closest point is in the triangle: in its plane, and within a cell of a sample.
    closest = np.array(near.closest)
    n = np.cross(e12, e13)
    assert abs((closest - v1) @ n) / np.linalg.norm(n) <= scale
    assert np.min(np.linalg.norm(samples - closest, axis=1)) <= cell + scale


def test_a_sliver_whose_float_normal_vanishes_still_has_a_closest_point():
    # v3 = 2 v2 − v1 in floats is not collinear for the decimals as written: n ≠ 0 exactly,
    # though e12 × e13 rounds to (almost) 0. The answer must still be finite and on the triangle.
    v1, v2, v3 = [-0.4, -0.8, 2.8], [4.4, 1.2, 4.5], [9.200000000000001, 3.2, 6.2]
    result = closest_point([-1.6, -4.2, 2.6], v1, v2, v3)
    assert result.status == "ok"
    assert result.distance is not None
    assert math.isfinite(result.distance)
    assert result.region in {"face", "e12", "e13", "e23", "v1", "v2", "v3"}
