"""Bad input raises with a message naming the argument; good input of every kind is accepted."""

import numpy as np
import pytest

from raytri import closest_point, intersect
from raytri.validate import as_direction, as_vector

GOOD = {
    "P": [0.2, 0.2, 1.0],
    "r": [0.0, 0.0, -1.0],
    "v1": [0, 0, 0],
    "v2": [1, 0, 0],
    "v3": [0, 1, 0],
}

BAD = [
    pytest.param([1.0, float("nan"), 0.0], ValueError, id="nan"),
    pytest.param([float("inf"), 0.0, 0.0], ValueError, id="inf"),
    pytest.param([0.0, 0.0, -float("inf")], ValueError, id="-inf"),
    pytest.param([1.0, 2.0], ValueError, id="too short"),
    pytest.param([1.0, 2.0, 3.0, 4.0], ValueError, id="too long"),
    pytest.param([], ValueError, id="empty"),
    pytest.param([[1.0, 2.0, 3.0]], ValueError, id="nested in a list"),
    pytest.param([[1.0], [2.0], [3.0]], TypeError, id="column of lists"),
    pytest.param(np.zeros((3, 1)), ValueError, id="array of shape (3, 1)"),
    pytest.param(np.float64(1.0), TypeError, id="numpy scalar"),
    pytest.param(None, TypeError, id="None"),
    pytest.param(1.0, TypeError, id="a number"),
    pytest.param("1,2,3", TypeError, id="a string"),
    pytest.param(b"123", TypeError, id="bytes"),
    pytest.param({"x": 1, "y": 2, "z": 3}, TypeError, id="a dict"),
    pytest.param({1.0, 2.0, 3.0}, TypeError, id="a set"),
    pytest.param(["1.0", 2.0, 3.0], TypeError, id="a numeric string item"),
    pytest.param([None, 2.0, 3.0], TypeError, id="a None item"),
    pytest.param([True, 0.0, 0.0], TypeError, id="a bool item"),
    pytest.param(np.array([True, False, True]), TypeError, id="bool array"),
    pytest.param(np.array(["1", "2", "3"]), TypeError, id="string array"),
    pytest.param([1j, 0.0, 0.0], TypeError, id="a complex item"),
    pytest.param(np.array([1j, 0, 0]), TypeError, id="complex array"),
    pytest.param([10**400, 0, 0], ValueError, id="an int too large for a float"),
    pytest.param(np.array([1.0, np.nan, 0.0]), ValueError, id="nan in an array"),
]


@pytest.mark.parametrize("name", ["P", "r", "v1", "v2", "v3"])
@pytest.mark.parametrize(("bad", "error"), BAD)
def test_intersect_names_the_bad_argument(name, bad, error):
    with pytest.raises(error, match=f"^{name} must"):
        intersect(**(GOOD | {name: bad}))


@pytest.mark.parametrize("name", ["P", "v1", "v2", "v3"])
@pytest.mark.parametrize(("bad", "error"), BAD)
def test_closest_point_names_the_bad_argument(name, bad, error):
    arguments = {key: GOOD[key] for key in ("P", "v1", "v2", "v3")}
    with pytest.raises(error, match=f"^{name} must"):
        closest_point(**(arguments | {name: bad}))


def test_message_shows_the_value():
    with pytest.raises(ValueError, match=r"^v2 must have 3 finite numbers, got \[1, nan, 0\]$"):
        as_vector("v2", [1, float("nan"), 0])
    with pytest.raises(TypeError, match=r"^P must have 3 finite numbers.*'1\.0' is not a number"):
        as_vector("P", [0, "1.0", 0])
    with pytest.raises(TypeError, match=r"^v1 must be a list of 3 finite numbers, got str"):
        as_vector("v1", "abc")


def test_long_values_are_shortened_in_messages():
    with pytest.raises(ValueError, match="…") as caught:
        as_vector("P", list(range(1000)))
    assert len(str(caught.value)) < 200


def test_zero_direction_is_rejected():
    for zero in ([0, 0, 0], (0.0, -0.0, 0.0), np.zeros(3)):
        with pytest.raises(ValueError, match=r"^r must be a non-zero direction"):
            as_direction("r", zero)


@pytest.mark.parametrize(
    "value",
    [
        [1, 2, 3],
        (1.0, 2.0, 3.0),
        [1, 2.5, -3],
        np.array([1, 2, 3]),
        np.array([1, 2, 3], dtype=np.uint8),
        np.array([1.0, 2.0, 3.0], dtype=np.float32),
        np.array([1.0, 2.0, 3.0], dtype=object),
        [np.int64(1), np.float32(2.0), np.float64(3.0)],
    ],
)
def test_accepted_inputs(value):
    vector = as_vector("P", value)
    assert vector.dtype == np.float64
    np.testing.assert_array_equal(vector, [1.0, float(value[1]), float(value[2])])


def test_returns_a_copy():
    value = np.array([1.0, 2.0, 3.0])
    vector = as_vector("P", value)
    vector[0] = 99.0
    assert value[0] == 1.0


@pytest.mark.parametrize(
    ("triangle", "name"),
    [
        (([0, 0, 0], [1e200, 0, 0], [0, 1, 0]), "e12"),
        (([0, 0, 0], [1, 0, 0], [0, 1e-200, 0]), "e13"),
    ],
)
def test_edges_too_long_or_too_short_for_float64_are_named(triangle, name):
    with pytest.raises(ValueError, match=rf"^{name} = .* outside the supported range"):
        intersect([0, 0, 1], [0, 0, -1], *triangle)
    with pytest.raises(ValueError, match=f"^{name} = "):
        closest_point([0, 0, 1], *triangle)


def test_direction_too_long_or_too_short_is_named():
    for r in ([0, 0, -1e-200], [0, 0, -1e200]):
        with pytest.raises(ValueError, match=r"^r has length"):
            intersect([0, 0, 1], r, [0, 0, 0], [1, 0, 0], [0, 1, 0])
