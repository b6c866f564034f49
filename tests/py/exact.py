"""Independent exact arithmetic for the tests: Cramer's rule in fractions.Fraction.

Each input means the number as written, its shortest decimal: Fraction(repr(x)) (0.1 is 1/10).
These are the true α, u, v of the scene, with no rounding at all, to compare the solver against.
"""

from fractions import Fraction

import numpy as np


def fractions(vector) -> list[Fraction]:
    """Return the 3 numbers as written (shortest decimal of each float)."""
    return [Fraction(repr(float(x))) for x in vector]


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


def _names(u, v) -> str | None:
    """Return the boundary name of an inside point, vertex names first."""
    w = 1 - u - v
    zeros = (u == 0, v == 0, w == 0)
    return {
        (True, True, False): "v1",
        (False, True, True): "v2",
        (True, False, True): "v3",
        (True, False, False): "e13",
        (False, True, False): "e12",
        (False, False, True): "e23",
    }.get(zeros)


def verdict(P, r, v1, v2, v3) -> tuple[str, str | None, bool]:
    """(status, boundary, behind) in exact arithmetic, from Cramer's rule alone."""
    F = [fractions(x) for x in (P, r, v1, v2, v3)]
    e12 = [b - a for a, b in zip(F[2], F[3], strict=True)]
    e13 = [c - a for a, c in zip(F[2], F[4], strict=True)]
    n = [e12[1] * e13[2] - e12[2] * e13[1], e12[2] * e13[0] - e12[0] * e13[2]]
    n.append(e12[0] * e13[1] - e12[1] * e13[0])
    if not any(n):
        return "degenerate", None, False
    x = solve(P, r, v1, v2, v3)
    if x is None:
        return "parallel", None, False
    alpha, u, v = x
    if not inside(u, v):
        return "outside", None, alpha < 0
    return "inside", _names(u, v), alpha < 0


def region(P, v1, v2, v3) -> str | None:
    """Return the closest point's region, exactly: the foot if inside, else the nearest clamp."""
    P, a, b, c = (fractions(x) for x in (P, v1, v2, v3))
    e12 = [y - x for x, y in zip(a, b, strict=True)]
    e13 = [y - x for x, y in zip(a, c, strict=True)]
    n = [e12[1] * e13[2] - e12[2] * e13[1], e12[2] * e13[0] - e12[0] * e13[2]]
    n.append(e12[0] * e13[1] - e12[1] * e13[0])
    if not any(n):
        return None
    x = solve(P, n, a, b, c)
    if inside(x[1], x[2]):
        return "face"
    best = None
    for edge, (p, q), (pn, qn) in (
        ("e12", (a, b), ("v1", "v2")),
        ("e13", (a, c), ("v1", "v3")),
        ("e23", (b, c), ("v2", "v3")),
    ):
        e = [y - x for x, y in zip(p, q, strict=True)]
        t = sum((s - x) * y for s, x, y in zip(P, p, e, strict=True)) / sum(y * y for y in e)
        name = pn if t <= 0 else qn if t >= 1 else edge
        t = min(max(t, Fraction(0)), Fraction(1))
        point = [x + t * y for x, y in zip(p, e, strict=True)]
        dist = sum((s - y) ** 2 for s, y in zip(P, point, strict=True))
        if best is None or dist < best[0]:
            best = (dist, name)
    return best[1]
