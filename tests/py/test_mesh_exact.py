"""The signs behind raytri.mesh's verdicts equal exact rational arithmetic."""

from fractions import Fraction

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st

from raytri import mesh

# Near-ties: small integers, and 10^6 plus a few ulps, and tiny numbers, mixed.
near = st.one_of(
    st.integers(-4, 4).map(float),
    st.integers(-8, 8).map(lambda k: 1e6 + k * 2.0**-33),
    st.integers(-8, 8).map(lambda k: k * 2.0**-60),
    st.floats(-1e3, 1e3, allow_nan=False),
)


def sign(x):
    return (x > 0) - (x < 0)


def exact_orient2d(ax, ay, bx, by, px, py):
    ax, ay, bx, by, px, py = map(Fraction, (ax, ay, bx, by, px, py))
    return sign((bx - ax) * (py - ay) - (by - ay) * (px - ax))


def exact_det3(columns):
    (ux, uy, uz), (vx, vy, vz), (wx, wy, wz) = (
        [Fraction(float(a[i])) - Fraction(float(o[i])) for i in range(3)] for a, o in columns
    )
    return sign(ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx))


@settings(max_examples=100)
@given(st.lists(st.tuples(*[near] * 6), min_size=1, max_size=30))
def test_orient2d_is_exact(rows):
    cols = [np.array(c) for c in zip(*rows, strict=True)]
    got = mesh._orient2d(*cols).tolist()
    assert got == [exact_orient2d(*row) for row in rows]


@settings(max_examples=100)
@given(st.lists(st.tuples(*[near] * 12), min_size=1, max_size=20))
def test_det3_is_exact(rows):
    array = np.array(rows)
    columns = [
        (array[:, 0:3], array[:, 3:6]),
        (array[:, 6:9], array[:, 9:12]),
        (array[:, 3:6], array[:, 0:3]),
    ]
    got = mesh._det3(columns).tolist()
    expected = [
        exact_det3([(row[0:3], row[3:6]), (row[6:9], row[9:12]), (row[3:6], row[0:3])])
        for row in array
    ]
    assert got == expected


@settings(max_examples=40)
@given(st.tuples(*[near] * 3), st.sampled_from([(0, 0, 1), (1, 1, 0), (1, -2, 3)]))
def test_contains_equals_the_parity_of_crossings(p, r):
    # Two routes to one answer: the +z ray of contains and crossings along any direction.
    from raytri import shapes

    V, F = shapes.split_cube(2)
    q = np.array(p) % 3 - 0.5  # fold into and around the cube, keeping near-ties
    inside = bool(mesh.contains(q[None, :], V, F)[0])
    assert mesh.crossings(q, r, V, F).to_dict()["inside"] == inside
