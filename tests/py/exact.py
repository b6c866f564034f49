"""Independent exact arithmetic for the tests: Cramer's rule in fractions.Fraction.

Fraction(x) of a float is exact, so these are the true α, u, v of the float inputs, with no
rounding at all, to compare the solver's numpy results against.
"""

from fractions import Fraction

import numpy as np


def fractions(vector) -> list[Fraction]:
    """Return the exact values of 3 floats."""
    return [Fraction(float(x)) for x in vector]


def _det(c0, c1, c2) -> Fraction:
    """Return the determinant of the 3×3 matrix with columns c0, c1, c2."""
    return (
        c0[0] * (c1[1] * c2[2] - c1[2] * c2[1])
        - c1[0] * (c0[1] * c2[2] - c0[2] * c2[1])
        + c2[0] * (c0[1] * c1[2] - c0[2] * c1[1])
    )


def solve(P, r, v1, v2, v3) -> tuple[Fraction, Fraction, Fraction] | None:
    """Solve [−r e12 e13][α u v]ᵀ = P − v1 exactly; None when the matrix is singular."""
    P, r, v1, v2, v3 = (fractions(x) for x in (P, r, v1, v2, v3))
    e12 = [b - a for a, b in zip(v1, v2, strict=True)]
    e13 = [c - a for a, c in zip(v1, v3, strict=True)]
    rhs = [p - a for a, p in zip(v1, P, strict=True)]
    minus_r = [-x for x in r]
    det = _det(minus_r, e12, e13)
    if det == 0:
        return None
    return (
        _det(rhs, e12, e13) / det,
        _det(minus_r, rhs, e13) / det,
        _det(minus_r, e12, rhs) / det,
    )


def inside(u: Fraction, v: Fraction) -> bool:
    """Apply the lecture's inclusive test 0 ≤ u ≤ 1, 0 ≤ v ≤ 1, u + v ≤ 1, exactly."""
    return 0 <= u <= 1 and 0 <= v <= 1 and u + v <= 1


def json_ready(value) -> bool:
    """Whether value holds only built-in float/int/str/bool/None, lists and str-keyed dicts."""
    if value is None or isinstance(value, bool | str):
        return True
    if type(value) is float:  # not a numpy float64, which subclasses float
        return bool(np.isfinite(value))
    if isinstance(value, list):
        return all(json_ready(item) for item in value)
    if isinstance(value, dict):
        return all(isinstance(k, str) and json_ready(v) for k, v in value.items())
    return False
