"""intersect_many against intersect, ray by ray: the same α, u, v and the same verdict."""

import numpy as np
import pytest
from hypothesis import example, given, settings
from hypothesis import strategies as st

from raytri import intersect
from raytri.many import (
    CODE_NAMES,
    DEGENERATE,
    INSIDE,
    PARALLEL,
    SUM_ABOVE_ONE,
    U_NEGATIVE,
    V_NEGATIVE,
    intersect_many,
)

real = st.floats(-100, 100).map(lambda x: 0.0 if abs(x) < 1e-30 else x)
decimal = st.integers(-30, 30).map(lambda k: k / 10)
integer = st.integers(-5, 5).map(float)


def vec(numbers):
    """Strategy for a 3-vector of the given numbers."""
    return st.lists(numbers, min_size=3, max_size=3)


def rays(numbers):
    """Strategy for 1..12 non-zero directions."""
    return st.lists(vec(numbers).filter(any), min_size=1, max_size=12)


def scenes(numbers):
    """Strategy for (P, R, v1, v2, v3)."""
    return st.tuples(vec(numbers), rays(numbers), vec(numbers), vec(numbers), vec(numbers))


def expected_code(hit):
    """Return the code intersect_many must give for intersect's answer `hit`."""
    if hit.status in ("parallel", "degenerate"):
        return PARALLEL if hit.status == "parallel" else DEGENERATE
    if hit.status == "inside":
        return INSIDE
    # The first of the lecture's tests that fails, by the signs that decided the verdict: the
    # exact solution where fractions decided, else the floats (their signs are then settled).
    by_exact = hit.decided_by == "exact" and hit.exact
    u, v = (hit.exact["u"], hit.exact["v"]) if by_exact else (hit.u, hit.v)
    if u < 0:
        return U_NEGATIVE
    if v < 0:
        return V_NEGATIVE
    return SUM_ABOVE_ONE


def check_against_intersect(P, R, v1, v2, v3):
    """Assert that every ray of intersect_many agrees with intersect."""
    many = intersect_many(P, R, v1, v2, v3)
    for i, r in enumerate(R):
        hit = intersect(P, r, v1, v2, v3)
        assert many.code[i] == expected_code(hit), (i, hit.status, CODE_NAMES[many.code[i]])
        assert many.inside[i] == (hit.status == "inside")
        assert many.behind[i] == hit.behind
        if hit.alpha is None:
            assert np.isnan([many.alpha[i], many.u[i], many.v[i]]).all()
            continue
        # The stacked inverse is the same LAPACK routine; the products may round differently
        # in the last bits, far below the rounding bound the verdict uses.
        got = np.array([many.alpha[i], many.u[i], many.v[i]])
        want = np.array([hit.alpha, hit.u, hit.v])
        assert np.all(np.abs(got - want) <= np.array(hit.tolerance) / 16 + 1e-300)
        assert np.allclose(many.point[i], hit.point, rtol=1e-9, atol=1e-9 * np.abs(hit.point).max())


@settings(max_examples=300)
@given(scenes(real) | scenes(integer) | scenes(decimal))
@example(([0.0, 1e-14, 0.0], [[1.0, 0.0, 0.0]], [0.0, -12.0, -1.0], [0, 0, 0.0], [0, 0, 1.0]))
def test_many_agrees_with_intersect(scene):
    check_against_intersect(*scene)


@settings(max_examples=100)
@given(
    vec(integer),
    vec(integer),
    vec(integer),
    vec(integer),
    st.lists(
        st.tuples(st.sampled_from([0, 1, 2]), st.sampled_from([0.0, 0.5, 1.0])),
        min_size=1,
        max_size=6,
    ),
)
def test_rays_aimed_at_vertices_and_edges(P, v1, v2, v3, aims):
    """Rays aimed exactly at a vertex or an edge's midpoint come out inside, as intersect says."""
    vs = [np.array(v, dtype=float) for v in (v1, v2, v3)]
    targets = [vs[i] + t * (vs[(i + 1) % 3] - vs[i]) for i, t in aims]
    R = [
        list(t - np.array(P, dtype=float)) for t in targets if np.any(t != np.array(P, dtype=float))
    ]
    if R:
        check_against_intersect(P, R, v1, v2, v3)


def test_codes_name_the_failed_test():
    v1, v2, v3 = [0, 0, 0], [1, 0, 0], [0, 1, 0]
    P = [0.25, 0.25, 1]
    aims = [[0.25, 0.25], [-0.5, 0.25], [0.25, -0.5], [0.8, 0.8], [-1, -1]]
    R = [[x - 0.25, y - 0.25, -1] for x, y in aims] + [[1, 0, 0]]
    many = intersect_many(P, R, v1, v2, v3)
    assert many.code.tolist() == [
        INSIDE,
        U_NEGATIVE,
        V_NEGATIVE,
        SUM_ABOVE_ONE,
        U_NEGATIVE,
        PARALLEL,
    ]
    assert many.inside.tolist() == [True, False, False, False, False, False]
    np.testing.assert_allclose(many.point[0], [0.25, 0.25, 0])
    assert np.isnan(many.point[5]).all()


def test_degenerate_triangle_gives_no_solutions():
    many = intersect_many([0, 0, 1], [[0, 0, -1]] * 4, [0, 0, 0], [1, 1, 1], [2, 2, 2])
    assert (many.code == DEGENERATE).all()
    assert not many.inside.any()
    assert np.isnan(many.u).all()


def test_one_origin_per_ray():
    P = [[0.25, 0.25, 1], [0.25, 0.25, -1], [5, 5, 1]]
    many = intersect_many(P, [[0, 0, -1]] * 3, [0, 0, 0], [1, 0, 0], [0, 1, 0])
    assert many.inside.tolist() == [True, True, False]
    assert many.behind.tolist() == [False, True, False]


@pytest.mark.parametrize(
    "R",
    [[[0, 0, 0]], [[np.nan, 0, 1]], [[1, 2]], [1, 2, 3], [["a", 0, 1]], [[1e200, 0, 0]]],
)
def test_bad_directions_are_refused(R):
    with pytest.raises(ValueError, match="R "):
        intersect_many([0, 0, 1], R, [0, 0, 0], [1, 0, 0], [0, 1, 0])


def test_bad_origin_is_refused():
    with pytest.raises((ValueError, TypeError)):
        intersect_many([0, np.inf, 1], [[0, 0, -1]], [0, 0, 0], [1, 0, 0], [0, 1, 0])


def test_fan_bytes_packs_the_arrays_as_layout_says():
    from raytri.fan import fan_bytes, layout

    R = np.array([[0, 0, -1], [1, 1, -1], [1, 0, 0]], dtype="<f8")
    scene = '{"P": [0.25, 0.25, 1], "v1": [0, 0, 0], "v2": [1, 0, 0], "v3": [0, 1, 0]}'
    out = fan_bytes(scene, R.tobytes())
    parts = layout(3)
    assert len(out) == 38 * 3

    def read(name, dtype):
        offset, count = parts[name]
        return np.frombuffer(out, dtype=dtype, count=count, offset=offset)

    many = intersect_many([0.25, 0.25, 1], R, [0, 0, 0], [1, 0, 0], [0, 1, 0])
    np.testing.assert_array_equal(read("u", "<f8"), many.u)
    np.testing.assert_array_equal(read("code", np.uint8), many.code)
    np.testing.assert_allclose(read("point", "<f4")[:3], [0.25, 0.25, 0])
    with pytest.raises(ValueError, match="triples"):
        fan_bytes(scene, b"123")
