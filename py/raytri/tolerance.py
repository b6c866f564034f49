"""Exact verdicts: floating point decides when its proven error bound allows, fractions else.

Every verdict (inside / outside, which edge or vertex, behind, parallel, degenerate) is the one
exact arithmetic gives for the numbers of the scene **as written**: each coordinate is read as
its shortest decimal form, ``Fraction(repr(x))``, so 0.1 is 1/10 (what was typed, and what
JavaScript sends as JSON). The verdict is a matter of five signs. With a_i = v_i − P,
b = P − v1 and n = e12 × e13, Cramer's rule for the lecture's system gives

    d = r·n,  s = r·(b × e13),  t = r·(e12 × b),  w = r·(a2 × a3) = d − s − t,  g = b·n,

    α = −g / d,   u = s / d,   v = t / d,   1 − u − v = w / d.

So the ray is parallel when d = 0, the crossing is inside when s, t, w all have the sign of d
(or are 0), on an edge or at a vertex when some of them are 0, and behind P when g has the sign
of d. The triangle is degenerate when n = 0.

**The float path.** Each of these triple products is computed in float64 together with a
proven bound B on its distance from the exact value (:func:`cross`, :func:`dot`):
input rounding of the decimals (|decimal − float| ≤ half an ulp, 0 when the float *is* the
decimal), the rounding of e12 = v2 − v1 etc. (|fl(x − y) − (x − y)| ≤ u |fl(x − y)|), of the
cross products (γ₂ per component) and of the dot products (γ₃), with u = 2⁻⁵³ and
γ_k = k u / (1 − k u) (Higham, *Accuracy and Stability of Numerical Algorithms*, §3.1). A sign
is settled when |value| > B, or when B = 0 (then the value is exact: every term is 0). The
bound is evaluated in floating point too, so it is multiplied by :data:`SAFETY` = 1 + 2⁻⁴⁰,
which covers its own rounding (at most ~20 operations, each off by ≤ u, all terms ≥ 0).

The bound holds without underflow: each vector is first scaled by a power of two (exact) to
a largest entry in [½, 1), which also keeps P = 1e300 from overflowing, and a scene or ray
with a non-zero entry below :data:`TINY` = 2⁻²⁹⁰ of its vector's largest, after scaling, is
decided exactly instead. Above it every product of three entries is ≥ 2⁻⁹⁵⁰ and no operation
leaves the normal range.

**The exact path** (:class:`Exact`) runs only when a sign is not settled, i.e. when the crossing
is within its error bound of an edge, a vertex, the plane of P or of the ray, or n within its
bound of 0: the same five signs in ``fractions.Fraction``. It costs about 50 µs per ray in
CPython (a few hundred in Pyodide); scenes away from every boundary never run it. Rays of an
integer scene aimed exactly at a vertex or an edge are usually settled by the float path too,
because their bounds are 0.
"""

import math
from decimal import Decimal
from fractions import Fraction

import numpy as np

#: Machine epsilon of float64, 2**-52 ≈ 2.2e-16.
EPS = float(np.finfo(np.float64).eps)

#: The unit roundoff u = 2**-53: |fl(x ∘ y) − x ∘ y| ≤ u |fl(x ∘ y)| for + − × ÷.
UNIT = EPS / 2

#: Entries (and error bounds) below this fraction of their vector's largest entry, after
#: scaling, send the scene or the ray to the exact path: see the module docstring.
TINY = 2.0**-290

#: Covers the rounding of the bound's own evaluation (see the module docstring).
SAFETY = 1 + 2.0**-40

# Every bit of a float64 but its sign.
_MAGNITUDE_BITS = np.int64(0x7FFF_FFFF_FFFF_FFFF)


def gamma(k: int) -> float:
    """Return γ_k = k u / (1 − k u), the bound on the relative error of k roundings."""
    return k * UNIT / (1 - k * UNIT)


def exact(x: float) -> Fraction:
    """Return the number as written: the shortest decimal that reads back as ``x``."""
    return Fraction(repr(float(x)))


def decimal_error(vector: np.ndarray) -> tuple[float, float, float]:
    """Bound |decimal − float| for the 3 numbers: 0 where the float is exactly its decimal.

    The shortest decimal lies in the float's rounding interval, so it is within half an ulp
    (one ulp for subnormals, whose half may not be representable).
    """
    out = []
    for x in vector:
        x = float(x)
        if (abs(x) < 2.0**53 and x == int(x)) or Decimal(repr(x)) == Decimal(
            x
        ):  # Decimal(x) is the exact binary
            out.append(0.0)
        else:
            out.append(math.ulp(x) / 2 if abs(x) >= 2.0**-1021 else math.ulp(x))
    return out[0], out[1], out[2]


Vec = tuple[float, float, float]


def exponent(x: Vec) -> int:
    """Return k such that 2^k x has its largest |entry| in [½, 1) (k ≤ 1000: no overflow)."""
    largest = max(abs(x[0]), abs(x[1]), abs(x[2]))
    if largest == 0.0 or not math.isfinite(largest):
        return 0
    return min(-math.frexp(largest)[1], 1000)


def has_tiny(x: Vec) -> bool:
    """Whether a non-zero entry is below :data:`TINY`."""
    return any(0 < abs(c) < TINY for c in x)


def sub(x: Vec, y: Vec) -> Vec:
    """X − y in floating point."""
    return (x[0] - y[0], x[1] - y[1], x[2] - y[2])


def scaled(x: Vec, error: Vec, k: int) -> tuple[Vec, Vec]:
    """Scale a computed difference and the bound on its error by 2^k.

    ``error`` bounds the input part of the error (decimal rounding of the inputs), unscaled;
    the rounding of the subtraction that made ``x`` is added here as u |x'|. A non-zero error
    that would fall below :data:`TINY` is raised to it (an overestimate, so still a bound) so
    that no later product underflows.
    """
    scale = 2.0**k
    xs = (x[0] * scale, x[1] * scale, x[2] * scale)
    es = tuple(
        UNIT * abs(c) + (max(e * scale, TINY) if e > 0 else 0.0)
        for c, e in zip(xs, error, strict=True)
    )
    return xs, es


def _abs_cross(a: Vec, b: Vec) -> Vec:
    """Return the cross product's terms in absolute value: (a1 b2 + a2 b1, …) for a, b ≥ 0."""
    return (a[1] * b[2] + a[2] * b[1], a[2] * b[0] + a[0] * b[2], a[0] * b[1] + a[1] * b[0])


def cross(y: Vec, ey: Vec, z: Vec, ez: Vec) -> tuple[Vec, Vec]:
    """Compute y × z and a componentwise bound on its distance from the exact cross product.

    ``ey``, ``ez`` bound the distance of the computed y, z from the exact ones. Returns
    ``(c, ec)`` with ``|c − ỹ × z̃| ≤ γ₂ |y|×|z| + ey×(|z| + ez) + |y|×ez`` (the ×
    of absolute values, :func:`_abs_cross`), by the triangle inequality on
    y z − ỹ z̃ = (y − ỹ) z + ỹ (z − z̃) per term.
    """
    c = (y[1] * z[2] - y[2] * z[1], y[2] * z[0] - y[0] * z[2], y[0] * z[1] - y[1] * z[0])
    ay, az = (abs(y[0]), abs(y[1]), abs(y[2])), (abs(z[0]), abs(z[1]), abs(z[2]))
    g2 = gamma(2)
    a1, a2 = _abs_cross(ay, az), _abs_cross(ey, (az[0] + ez[0], az[1] + ez[1], az[2] + ez[2]))
    a3 = _abs_cross(ay, ez)
    ec = (g2 * a1[0] + a2[0] + a3[0], g2 * a1[1] + a2[1] + a3[1], g2 * a1[2] + a2[2] + a3[2])
    return c, ec


def weights(c: Vec, ec: Vec) -> tuple[Vec, Vec]:
    """Return (W1, W2) with the bound of fl(r·c) being ``|r|·W1 + er·W2``.

    With ``er`` the bound on r's error: |fl(r·c) − r̃·c̃| ≤ γ₃ |r|·|c| + er·|c| + (|r| + er)·ec,
    from r c − r̃ c̃ = (r − r̃)·c + r̃·(c − c̃), any order of summation, with or without FMA.
    """
    g3 = gamma(3)
    size = (abs(c[0]), abs(c[1]), abs(c[2]))
    W1 = (g3 * size[0] + ec[0], g3 * size[1] + ec[1], g3 * size[2] + ec[2])
    return W1, (size[0] + ec[0], size[1] + ec[1], size[2] + ec[2])


def dot(x, c) -> float:
    """x·c summed in a fixed order (the same bits in every build); rows of x if an array."""
    if isinstance(x, np.ndarray):
        return x[:, 0] * c[0] + x[:, 1] * c[1] + x[:, 2] * c[2]
    return x[0] * c[0] + x[1] * c[1] + x[2] * c[2]


def bound(x: Vec, ex: Vec, c: Vec, ec: Vec) -> float:
    """Return the bound on |fl(x·c) − x̃·c̃| (:func:`weights`), rounded up."""
    W1, W2 = weights(c, ec)
    size = (abs(x[0]), abs(x[1]), abs(x[2]))
    return (dot(size, W1) + dot(ex, W2)) * SAFETY


def magnitude(x: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """|x| for a float64 array: the bits of ``numpy.abs(x)``, by clearing the sign bit.

    Pyodide's numpy takes about six times as long for ``numpy.abs`` on float64 as for a
    product; one integer AND costs less than a product. Other dtypes go to ``numpy.abs``.

    Parameters
    ----------
    x : numpy.ndarray
        The values (NaN stays NaN, −0.0 becomes 0.0, as with ``numpy.abs``).
    out : numpy.ndarray or None
        A float64 array of x's shape to write into.

    Examples
    --------
    >>> magnitude(np.array([-1.5, -0.0, 2.0])).tolist()
    [1.5, 0.0, 2.0]
    """
    x = np.asarray(x)
    if x.dtype != np.float64 or (out is not None and out.dtype != np.float64):
        return np.abs(x, out=out)
    if out is None:
        return np.bitwise_and(x.view(np.int64), _MAGNITUDE_BITS).view(np.float64)
    np.bitwise_and(x.view(np.int64), _MAGNITUDE_BITS, out=out.view(np.int64))
    return out


def settled(value, bound):
    """Whether the sign of the exact value is certain: |value| > bound, or bound = 0."""
    if isinstance(value, np.ndarray):
        return (np.abs(value) > bound) | (bound == 0)
    return abs(value) > bound or bound == 0


class Exact:
    """The scene's numbers as written (fractions), and the five signs, computed exactly.

    Parameters
    ----------
    P, v1, v2, v3 : numpy.ndarray
        Float64 vectors (3,); each entry is read as ``Fraction(repr(x))``.
    """

    def __init__(self, P: np.ndarray, v1: np.ndarray, v2: np.ndarray, v3: np.ndarray) -> None:
        P, v1, v2, v3 = ([exact(x) for x in vector] for vector in (P, v1, v2, v3))
        self.e12, self.e13 = _sub(v2, v1), _sub(v3, v1)
        self.b = _sub(P, v1)
        self.n = _cross(self.e12, self.e13)
        self.q = _cross(self.b, self.e13)
        self.p = _cross(self.e12, self.b)
        self.g = _dot(self.b, self.n)

    @property
    def degenerate(self) -> bool:
        """N = 0 exactly."""
        return not any(self.n)

    def ray(self, r: np.ndarray) -> tuple[Fraction, Fraction, Fraction, Fraction]:
        """Return the exact d, s, t, w of the ray with direction r (read as written)."""
        r = [x if isinstance(x, Fraction) else exact(x) for x in r]
        d, s, t = _dot(r, self.n), _dot(r, self.q), _dot(r, self.p)
        return d, s, t, d - s - t

    def solution(self, r: np.ndarray) -> tuple[float, float, float] | None:
        """Return the exact α, u, v of the ray rounded to float64; None when parallel."""
        d, s, t, _ = self.ray(r)
        if d == 0:
            return None
        return _to_float(-self.g / d), _to_float(s / d), _to_float(t / d)


def _to_float(x: Fraction) -> float:
    """Return the nearest float, or ±inf when out of range."""
    try:
        return float(x)
    except OverflowError:
        return math.inf if x > 0 else -math.inf


def _sub(a: list, b: list) -> list:
    return [x - y for x, y in zip(a, b, strict=True)]


def _cross(a: list, b: list) -> list:
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]


def _dot(a: list, b: list) -> Fraction:
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]


def sign(x: float) -> int:
    """Return −1, 0 or 1."""
    return (x > 0) - (x < 0)


def verdict(sd: int, ss: int, st: int, sw: int, sg: int) -> tuple[str, str | None, bool]:
    """Turn the signs of d, s, t, w, g into (status, boundary, behind).

    Parameters
    ----------
    sd, ss, st, sw, sg : int
        −1, 0 or 1: the signs of d = r·n, s, t, w = d − s − t and g = b·n (module docstring).

    Returns
    -------
    status : str
        ``"parallel"`` (d = 0), ``"inside"`` (u, v, 1 − u − v all ≥ 0) or ``"outside"``.
    boundary : str or None
        For a crossing inside and on the boundary: ``"v1"``, ``"v2"``, ``"v3"`` (vertex names
        win), else ``"e12"`` (v = 0), ``"e13"`` (u = 0), ``"e23"`` (u + v = 1).
    behind : bool
        α < 0: g has the sign of d. False when α = 0 (P on the plane).
    """
    if sd == 0:
        return "parallel", None, False
    su, sv, sr = ss * sd, st * sd, sw * sd
    behind = sg * sd > 0
    if su < 0 or sv < 0 or sr < 0:
        return "outside", None, behind
    u0, v0, r0 = su == 0, sv == 0, sr == 0
    names = {
        (True, True, False): "v1",
        (False, True, True): "v2",
        (True, False, True): "v3",
        (False, True, False): "e12",
        (True, False, False): "e13",
        (False, False, True): "e23",
    }
    return "inside", names.get((u0, v0, r0)), behind


def plain_verdict(
    alpha: float, u: float, v: float, parallel: bool, degenerate: bool
) -> tuple[str, str | None, bool]:
    """Apply the lecture's test to the float numbers as they are, no bound: what floats say.

    ``degenerate``/``parallel`` mean the float n or det came out exactly 0. Boundaries need
    exact float equalities (u == 0, u + v == 1 …), as a student's script would test.
    """
    if degenerate:
        return "degenerate", None, False
    if parallel:
        return "parallel", None, False
    behind = bool(alpha < 0)
    total = u + v
    if not (0 <= u <= 1 and 0 <= v <= 1 and total <= 1):
        return "outside", None, behind
    u0, v0, r0 = u == 0, v == 0, total == 1
    if u0 and v0:
        return "inside", "v1", behind
    if v0 and (r0 or u == 1):
        return "inside", "v2", behind
    if u0 and (r0 or v == 1):
        return "inside", "v3", behind
    name = "e12" if v0 else "e13" if u0 else "e23" if r0 else None
    return "inside", name, behind
