"""raytri.mesh: contains, crossings, voxelize and closest_point on closed meshes."""

import doctest
import itertools
from collections import Counter

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

import raytri
from raytri import mesh, shapes
from raytri.mesh import cell_centres, closest_point, contains, crossings, is_closed, voxelize
from test_mesh_reference import bunny, distance_to_faces, winding_number

# The lattice of the exact tests: integer and half-integer points around the meshes.
STEP = 0.5


def lattice(lo: float, hi: float, step: float = STEP) -> np.ndarray:
    g = np.arange(lo, hi + step / 2, step)
    return np.stack(np.meshgrid(g, g, g, indexing="ij"), -1).reshape(-1, 3)


def cube_inside(P, k):
    return np.all((P > 0) & (k > P), axis=-1)


def octahedron_inside(P, R=2.0):
    return np.abs(P).sum(axis=1) < R


def l_prism_inside(P):
    x, y, z = P.T
    return (
        (z > 0)
        & (z < 1)
        & (((x > 0) & (x < 2) & (y > 0) & (y < 1)) | ((x > 0) & (x < 1) & (y > 0) & (y < 2)))
    )


EXACT_CASES = {
    "split-cube-1": (lambda: shapes.split_cube(1), lambda P: cube_inside(P, 1), (-1, 2)),
    "split-cube-2": (lambda: shapes.split_cube(2), lambda P: cube_inside(P, 2), (-1, 3)),
    "split-cube-3": (lambda: shapes.split_cube(3), lambda P: cube_inside(P, 3), (-1, 4)),
    "octahedron": (shapes.octahedron, octahedron_inside, (-3, 3)),
    "l-prism": (shapes.l_prism, l_prism_inside, (-1, 3)),
}

# Exact in float64: lattice points times 2^-20, plus 10^6, are still exactly representable.
TRANSFORMS = {
    "as-is": (1.0, 0.0),
    "scaled": (2.0**-20, 0.0),
    "shifted": (1.0, 1e6),
    "scaled-and-shifted": (2.0**-20, 1e6),
}


@pytest.mark.parametrize("transform", TRANSFORMS)
@pytest.mark.parametrize("case", EXACT_CASES)
def test_contains_is_exact_on_the_lattice(case, transform):
    make, inside, (lo, hi) = EXACT_CASES[case]
    scale, shift = TRANSFORMS[transform]
    V, F = make()
    P = lattice(lo, hi)
    expected = inside(P)
    assert expected.any()
    assert not expected.all()
    Vt, Pt = V * scale + shift, P * scale + shift
    assert np.array_equal((Pt - shift) / scale, P)  # the transform is exact
    got = contains(Pt, Vt, F)
    assert np.array_equal(got, expected), P[got != expected][:5]


@pytest.mark.parametrize("case", EXACT_CASES)
def test_the_naive_inclusive_count_is_wrong_on_the_lattice(case):
    # The rule matters: counting every boundary hit gets lattice points wrong.
    make, inside, (lo, hi) = EXACT_CASES[case]
    V, F = make()
    P = lattice(lo, hi)
    assert np.any(contains(P, V, F, naive=True) != inside(P))


DIRECTIONS = [(0, 0, 1), (0, -1, 0), (1, 1, 0), (1, 1, 1), (-1, 2, 0), (1, -1, 2)]


@pytest.mark.parametrize("r", DIRECTIONS)
@pytest.mark.parametrize("case", ["split-cube-2", "octahedron", "l-prism"])
def test_crossings_parity_is_exact_along_lattice_directions(case, r):
    # Rays from lattice points along lattice directions go through edges and vertices.
    make, inside, (lo, hi) = EXACT_CASES[case]
    V, F = make()
    P = lattice(lo, hi, 1.0)
    expected = inside(P)
    for p, want in zip(P, expected, strict=True):
        hits = crossings(p, r, V, F)
        data = hits.to_dict()
        on_surface = data["on_surface"]
        assert data["inside"] == want, (p, r, data)
        if not on_surface:
            assert hits.count % 2 == int(want)


def test_crossings_through_a_shared_edge_count_once():
    V, F = shapes.split_cube(1)
    hits = crossings([0.5, 0.5, -1.0], [0, 0, 1], V, F)
    assert hits.naive_count == 4  # both faces of the bottom and of the top diagonal
    assert hits.count == 2  # the surface is crossed twice
    data = hits.to_dict()
    assert [c["counted"] for c in data["crossings"]].count(True) == 2
    assert all(c["boundary"] for c in data["crossings"])
    alphas = [c["alpha"] for c in data["crossings"]]
    assert alphas == sorted(alphas) == [1.0, 1.0, 2.0, 2.0]
    assert [c["entering"] for c in data["crossings"]] == [True, True, False, False]
    for c in data["crossings"]:
        assert c["point"][:2] == [0.5, 0.5]
        assert set(c) == {
            "triangle",
            "alpha",
            "u",
            "v",
            "point",
            "entering",
            "boundary",
            "counted",
            "ahead",
        }


def test_crossings_through_a_vertex_shared_by_many_faces_count_once():
    V, F = shapes.split_cube(2)  # (1, 1, 2) is the centre vertex of the top face
    hits = crossings([1.0, 1.0, 1.0], [0, 0, 1], V, F)
    ahead = hits.ahead > 0
    assert hits.naive_count == ahead.sum() > 2
    assert hits.count == 1


def test_crossings_solve_the_lectures_system():
    V, F = shapes.torus()
    hits = crossings([-4.0, 0.1, 0.1], [1.0, 0.02, 0.01], V, F)
    assert len(hits.triangle) == 4
    for q, t in enumerate(hits.triangle):
        v1, v2, v3 = V[F[t]]
        matrix = np.column_stack([-hits.r, v2 - v1, v3 - v1])
        alpha, u, v = np.linalg.solve(matrix, hits.P - v1)
        assert np.allclose([alpha, u, v], [hits.alpha[q], hits.u[q], hits.v[q]], atol=1e-12)
        assert u >= 0
        assert v >= 0
        assert u + v <= 1
    assert np.all(np.diff(hits.alpha) >= 0)
    assert list(hits.entering) == [True, False, True, False]


# ----- against the generalised winding number --------------------------------------------


def agree_with_winding_number(V, F, P):
    w = winding_number(P, V, F)
    clean = np.abs(w - np.round(w)) < 1e-6  # not numerically on the surface
    assert clean.mean() > 0.9
    assert set(np.round(w[clean]).astype(int).tolist()) <= {0, 1}
    got = contains(P[clean], V, F)
    assert np.array_equal(got, np.round(w[clean]) == 1)
    return got


MESHES = {
    "torus": shapes.torus,
    "l-prism": shapes.l_prism,
    "bunny": bunny,
}


@pytest.mark.parametrize("name", MESHES)
def test_contains_agrees_with_the_winding_number_on_random_points(name):
    V, F = MESHES[name]()
    lo, hi = V.min(axis=0), V.max(axis=0)
    rng = np.random.default_rng(7)
    P = lo - 0.1 * (hi - lo) + rng.random((800, 3)) * 1.2 * (hi - lo)
    got = agree_with_winding_number(V, F, P)
    assert 0 < got.sum() < len(got)


coordinate = st.floats(-0.2, 1.2, allow_nan=False)


def away_from_surface(P, V, F):
    # On the surface the winding number is not 0 or 1 (nor is "inside" defined by it).
    far = [closest_point(p, V, F).distance > 1e-9 for p in P]
    return P[np.array(far, dtype=bool)]


@settings(max_examples=25)
@given(st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=1, max_size=20))
def test_contains_agrees_with_the_winding_number_hypothesis(points):
    for make in (shapes.torus, shapes.l_prism):
        V, F = make()
        lo, hi = V.min(axis=0), V.max(axis=0)
        P = lo + np.array(points) * (hi - lo)
        P = away_from_surface(P, V, F)
        w = winding_number(P, V, F)
        clean = np.abs(w - np.round(w)) < 1e-6
        assert np.array_equal(contains(P[clean], V, F), np.round(w[clean]) == 1)


def test_contains_on_the_bunny_agrees_with_hypothesis_points():
    V, F = bunny()

    @settings(max_examples=15)
    @given(st.lists(st.tuples(coordinate, coordinate, coordinate), min_size=1, max_size=20))
    def check(points):
        lo, hi = V.min(axis=0), V.max(axis=0)
        P = lo + np.array(points) * (hi - lo)
        P = away_from_surface(P, V, F)
        w = winding_number(P, V, F)
        clean = np.abs(w - np.round(w)) < 1e-6
        assert np.array_equal(contains(P[clean], V, F), np.round(w[clean]) == 1)

    check()


# ----- robustness ------------------------------------------------------------------------


def test_degenerate_faces_do_not_break_parity():
    V, F = shapes.split_cube(2)
    # Repeated vertices, and a sliver along an edge of the surface (collinear corners).
    extra = np.array([[0, 0, 1], [3, 3, 3], [5, 7, 5]])
    edge_start, edge_end = V[F[0, 0]], V[F[0, 1]]
    mid = (edge_start + edge_end) / 2
    V2 = np.vstack([V, mid])
    sliver = np.array([[F[0, 0], len(V), F[0, 1]], [F[0, 1], len(V), F[0, 0]]])
    F2 = np.vstack([F, extra, sliver])
    P = lattice(-1, 3)
    assert np.array_equal(contains(P, V2, F2), cube_inside(P, 2))
    _xc, _yc, _zc = cell_centres((6, 6, 6), ([-0.25] * 3, [2.75] * 3))
    assert np.array_equal(
        voxelize(V2, F2, (6, 6, 6), ([-0.25] * 3, [2.75] * 3)),
        voxelize(V, F, (6, 6, 6), ([-0.25] * 3, [2.75] * 3)),
    )


def test_points_on_the_surface_are_not_inside():
    V, F = shapes.split_cube(2)
    on = np.array(
        [[0, 1, 1], [2, 0.5, 0.5], [1, 1, 2], [1, 1, 0], [0, 0, 0], [2, 2, 2], [0.3, 0, 1.7]]
    )
    assert not contains(on, V, F).any()
    assert not contains(on, V, F, naive=True).any()


def test_an_open_mesh_gives_the_parity_of_the_ray():
    V, F = shapes.split_cube(1)
    top = F[np.all(V[F][:, :, 2] == 1, axis=1)]
    open_faces = F[~np.all(V[F][:, :, 2] == 1, axis=1)]
    assert len(top) == 2
    assert not is_closed(open_faces)
    # Without its top, a +z ray from inside crosses nothing: documented, not an error.
    assert contains([[0.5, 0.5, 0.5]], V, open_faces).tolist() == [False]
    assert contains([[0.5, 0.5, -0.5]], V, open_faces).tolist() == [True]


def test_the_torus_is_closed():
    V, F = shapes.torus()
    edges = Counter(
        tuple(sorted(e)) for f in F.tolist() for e in ((f[0], f[1]), (f[1], f[2]), (f[2], f[0]))
    )
    assert set(edges.values()) == {2}
    assert len(V) == 32 * 16  # the seams share their vertices
    for make in shapes.BUILT_INS.values():
        assert is_closed(make()[1])
    assert is_closed(bunny()[1])


def test_built_ins_point_out():
    for make in shapes.BUILT_INS.values():
        V, F = make()
        a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
        volume = np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6
        assert volume > 0
    V, F = shapes.l_prism()
    a, b, c = V[F[:, 0]], V[F[:, 1]], V[F[:, 2]]
    assert np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6 == pytest.approx(3.0)


@pytest.mark.parametrize(
    ("call", "error", "word"),
    [
        (
            lambda V, F: contains([[0, 0, 0]], [*V.tolist(), [np.nan, 0, 0]], F),
            ValueError,
            "vertices",
        ),
        (lambda V, F: contains([[0, 0, 0]], V, F.astype(float)), TypeError, "faces"),
        (lambda V, F: contains([[0, 0, 0]], V, F + 100), ValueError, "faces"),
        (lambda V, F: contains([[0, 0, 0]], V, F[:, :2]), ValueError, "faces"),
        (lambda V, F: contains([[0, 0, 0]], V, np.zeros((0, 3), int)), ValueError, "faces"),
        (lambda V, F: contains([0, 0, 0], V, F), ValueError, "points"),
        (lambda V, F: contains("points", V, F), TypeError, "points"),
        (lambda V, F: contains([[True, False, True]], V, F), TypeError, "points"),
        (lambda V, F: contains([[1e300, 0, 0]], V, F), ValueError, "points"),
        (lambda V, F: contains([[0, 0, 0]], V * 1e80, F), ValueError, "vertices"),
        (lambda V, F: crossings([0, 0], [0, 0, 1], V, F), ValueError, "P"),
        (lambda V, F: crossings([0, 0, 0], [0, 0, 0], V, F), ValueError, "r"),
        (lambda V, F: voxelize(V, F, (4, 4)), TypeError, "shape"),
        (lambda V, F: voxelize(V, F, (4, 0, 4)), ValueError, "shape"),
        (lambda V, F: voxelize(V, F, (4, 4.0, 4)), TypeError, "shape"),
        (lambda V, F: voxelize(V, F, (4096, 4096, 4096)), ValueError, "shape"),
        (lambda V, F: voxelize(V, F, (4, 4, 4), ([0, 0, 0], [1, 0, 1])), ValueError, "bounds"),
        (lambda V, F: closest_point([0, 0, np.inf], V, F), ValueError, "P"),
    ],
)
def test_bad_input_is_refused_naming_the_argument(call, error, word):
    V, F = shapes.split_cube(1)
    with pytest.raises(error, match=word):
        call(V, F)


# ----- voxelize --------------------------------------------------------------------------


def voxel_matches_contains(V, F, shape, bounds=None):
    grid = voxelize(V, F, shape, bounds)
    if bounds is None:
        bounds = mesh.default_bounds(V, F)
    xc, yc, zc = cell_centres(shape, bounds)
    centres = np.stack(np.meshgrid(xc, yc, zc, indexing="ij"), -1).reshape(-1, 3)
    assert grid.shape == tuple(shape)
    assert grid.dtype == bool
    assert np.array_equal(grid.reshape(-1), contains(centres, V, F))
    return grid, centres


@pytest.mark.parametrize("case", EXACT_CASES)
def test_voxelize_is_exact_when_cell_centres_are_on_the_lattice(case):
    make, inside, (lo, hi) = EXACT_CASES[case]
    V, F = make()
    n = round((hi - lo) / STEP) + 1
    bounds = ([lo - STEP / 2] * 3, [lo - STEP / 2 + n * STEP] * 3)
    grid, centres = voxel_matches_contains(V, F, (n, n, n), bounds)
    assert np.array_equal(centres, lattice(lo, hi))
    assert np.array_equal(grid.reshape(-1), inside(centres))


@pytest.mark.parametrize("name", ["torus", "l-prism", "bunny", "octahedron"])
def test_voxelize_equals_contains_at_the_cell_centres(name):
    make = {**MESHES, "octahedron": shapes.octahedron}[name]
    V, F = make()
    grid, _ = voxel_matches_contains(V, F, (23, 17, 29))
    assert 0 < grid.sum() < grid.size


@settings(max_examples=30)
@given(
    st.tuples(st.integers(1, 9), st.integers(1, 9), st.integers(1, 9)),
    st.sampled_from(sorted(EXACT_CASES)),
    st.integers(-3, 3),
    st.integers(1, 4),
)
def test_voxelize_equals_contains_on_odd_grids(shape, case, offset, quarter):
    make, _, (lo, _hi) = EXACT_CASES[case]
    V, F = make()
    # Bounds on quarter-integers, so many centres meet faces, edges and vertices exactly.
    a = lo + offset * 0.25
    b = a + quarter * 0.25 * max(shape) * 2
    voxel_matches_contains(V, F, shape, ([a, a - 0.25, a], [b, b, b + 0.5]))


@settings(max_examples=30)
@given(
    st.sampled_from(sorted(EXACT_CASES)),
    st.tuples(st.integers(1, 9), st.integers(1, 9), st.integers(1, 9)),
    st.lists(st.integers(1, 8), min_size=1, max_size=9),
)
def test_voxelize_a_slab_at_a_time_equals_the_whole_grid(case, shape, widths):
    make, _, (lo, hi) = EXACT_CASES[case]
    V, F = make()
    bounds = ([lo - 0.25] * 3, [hi + 0.5] * 3)
    whole = voxelize(V, F, shape, bounds)
    edges = np.minimum(np.cumsum([0, *widths]), shape[0])
    edges = np.unique(np.append(edges, shape[0]))
    slabs = [
        voxelize(V, F, shape, bounds, rows=(int(a), int(b))) for a, b in itertools.pairwise(edges)
    ]
    assert np.array_equal(np.concatenate(slabs), whole)


@pytest.mark.parametrize(
    ("rows", "error"),
    [
        ((0, 0), ValueError),
        ((2, 1), ValueError),
        ((0, 5), ValueError),
        ((-1, 2), ValueError),
        ((0.0, 1), TypeError),
        ((0,), TypeError),
        ("01", TypeError),
        ((True, 2), TypeError),
    ],
)
def test_voxelize_rows_are_checked(rows, error):
    V, F = shapes.split_cube(1)
    with pytest.raises(error, match="rows"):
        voxelize(V, F, (4, 4, 4), rows=rows)


def test_voxelize_default_bounds_are_the_box():
    V, F = shapes.split_cube(1)
    grid = voxelize(V, F, (2, 2, 2))
    assert grid.all()


# ----- closest point ---------------------------------------------------------------------


def cube_distance(P, k):
    outside = np.linalg.norm(np.maximum(np.maximum(-P, P - k), 0), axis=-1)
    inside = np.min(np.minimum(P, k - P), axis=-1)
    return np.where(cube_inside(P, k), -inside, outside)


@settings(max_examples=60)
@given(st.tuples(*[st.floats(-2, 4, allow_nan=False)] * 3))
def test_closest_point_on_the_cube_is_the_signed_distance(p):
    V, F = shapes.split_cube(2)
    near = closest_point(p, V, F)
    expected = cube_distance(np.array(p), 2)
    assert near.signed_distance == pytest.approx(float(expected), abs=1e-12)
    assert near.inside == bool(cube_inside(np.array([p]), 2)[0])
    assert np.linalg.norm(np.array(p) - near.point) == pytest.approx(near.distance, abs=1e-12)


def test_closest_point_regions_and_dict():
    V, F = shapes.split_cube(1)
    assert closest_point([2, 2, 2], V, F).region in ("v1", "v2", "v3")
    assert closest_point([2, 2, 0.5], V, F).region in ("e12", "e13", "e23")
    data = closest_point([0.5, 0.5, 3], V, F).to_dict()
    assert data["region"] == "face"
    assert data["distance"] == 2.0
    assert data["point"] == [0.5, 0.5, 1.0]
    assert set(data) == {
        "triangle",
        "point",
        "distance",
        "signed_distance",
        "inside",
        "region",
        "alpha",
        "u",
        "v",
    }


MESHES = {"bunny": bunny, "torus": shapes.torus, "l-prism": shapes.l_prism}


@pytest.mark.parametrize("far", [1.0, 1e-3, 30.0])
@pytest.mark.parametrize("name", sorted(MESHES))
def test_closest_point_is_the_nearest_of_every_face(name, far):
    """The pruned search finds the nearest of all faces, each measured independently."""
    V, F = (np.asarray(x) for x in MESHES[name]())
    centre, size = V.mean(axis=0), np.ptp(V, axis=0).max()
    P = centre + far * size * np.random.default_rng(3).uniform(-1, 1, (60, 3))
    kept = mesh.Mesh(V, F)
    for p in P:
        near = kept.closest_point(p)
        assert near.distance == pytest.approx(distance_to_faces(p, V, F).min(), rel=1e-9)
        own = raytri.closest_point(p, *V[F[near.triangle]])
        assert own.distance == pytest.approx(near.distance, rel=1e-9)


def test_a_mesh_kept_for_many_queries_is_a_read_only_copy():
    V, F = shapes.split_cube(1)
    kept = mesh.Mesh(V, F)
    V[:] = 7.0  # the caller's arrays change; the kept mesh does not
    assert kept.crossings([0.5, 0.5, 0.5], [0, 0, 1]).to_dict()["inside"]
    assert kept.closest_point([0.5, 0.5, 0.25]).distance == 0.25
    for array in (kept.vertices, kept.faces, kept.corners):
        with pytest.raises(ValueError, match="read-only"):
            array[0] = 0


def test_contains_pairs_few_points_directly_and_many_by_grid_alike():
    V, F = bunny()
    P = np.random.default_rng(5).uniform(-0.1, 0.1, (300, 3)) + V.mean(axis=0)
    one_by_one = [contains(p[None], V, F)[0] for p in P]  # below _FEW_PAIRS: no grid
    assert len(F) <= mesh._FEW_PAIRS < len(P) * len(F)
    assert contains(P, V, F).tolist() == one_by_one


def test_docstring_examples():
    for module in (mesh, shapes):
        failed, _ = doctest.testmod(module, verbose=False)
        assert failed == 0
