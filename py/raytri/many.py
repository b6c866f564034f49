"""Many rays at once: the lecture's 3×3 system for N rays, solved in closed form for all of them.

For every ray i the system is the one :func:`raytri.intersect` solves,

    [−R_i  e12  e13] [α_i u_i v_i]ᵀ = P − v1,

and its inverse is adj/det (Cramer's rule). e12, e13 and b = P − v1 are shared by all rays, so
the cross products n = e12 × e13, b × e13 and e12 × b are computed once and each ray costs
three dot products with R_i: d = R_i·n (= −det), then α = −b·n / d, u = R_i·(b × e13) / d,
v = R_i·(e12 × b) / d. :func:`raytri.intersect` runs this very code for its one ray.

Verdicts are exact (:mod:`raytri.tolerance`): each ray's signs come with a proven error bound,
and only the rays whose crossing lies within that bound of an edge, a vertex or the plane of
the ray are decided again in fractions, one by one.
"""

from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from . import tolerance as tol
from .validate import MAX_LENGTH, MIN_LENGTH, as_vector, check_length

#: Codes of :attr:`Many.code`: which of the lecture's tests a ray's crossing failed first.
INSIDE, U_NEGATIVE, V_NEGATIVE, SUM_ABOVE_ONE, PARALLEL, DEGENERATE = range(6)

# Up to this many rays each gets its own bound at once (no shared first pass).
_PRECISE_BELOW = 16

#: The names of the codes, in code order (for the page's legend and for tests).
CODE_NAMES = ("inside", "u < 0", "v < 0", "u + v > 1", "parallel", "degenerate")


@dataclass(frozen=True)
class Many:
    """The result of :func:`intersect_many`: arrays of length N, one entry per ray.

    Attributes
    ----------
    alpha, u, v : numpy.ndarray
        float64, computed in floating point; NaN where the ray is parallel or the triangle
        degenerate (exactly), ±inf or NaN where floats found no crossing but exact arithmetic
        did (the code still says which test failed).
    inside : numpy.ndarray
        bool; the crossing is in the triangle, boundary included, in exact arithmetic,
        exactly where :func:`raytri.intersect` says ``status == "inside"``.
    behind : numpy.ndarray
        bool; α < 0 in exact arithmetic, as ``Intersection.behind``.
    code : numpy.ndarray
        uint8; :data:`INSIDE`, or the first failed test in the lecture's order:
        :data:`U_NEGATIVE` (u < 0), :data:`V_NEGATIVE` (v < 0), :data:`SUM_ABOVE_ONE`
        (u + v > 1, also used for the rare crossing with u > 1 or v > 1 only), or
        :data:`PARALLEL` / :data:`DEGENERATE` (no solution).
    point : numpy.ndarray
        (N, 3) float64; the crossing P + αr on the triangle's plane; NaN without a solution.
    exact : numpy.ndarray
        bool; the ray's verdict needed the exact path (it was within its float error bound
        of a boundary).
    """

    alpha: np.ndarray
    u: np.ndarray
    v: np.ndarray
    inside: np.ndarray
    behind: np.ndarray
    code: np.ndarray
    point: np.ndarray
    exact: np.ndarray


def intersect_many(P: object, R: object, v1: object, v2: object, v3: object) -> Many:
    """Intersect N rays P + αR_i (or P_i + αR_i) with the triangle v1 v2 v3, vectorised.

    Parameters
    ----------
    P : array_like
        The rays' origin: 3 finite numbers, or an (N, 3) array with one origin per ray.
    R : array_like
        (N, 3) directions, finite and non-zero; each row's length sets the unit of its α.
    v1, v2, v3 : array_like
        The triangle's vertices, 3 finite numbers each.

    Returns
    -------
    Many
        α, u, v, the inside and behind masks, the failed-test code and the crossing points.

    Raises
    ------
    ValueError
        If R is not (N, 3) finite numbers, a row of R is zero, too short or too long
        (:data:`raytri.validate.MIN_LENGTH`, :data:`~raytri.validate.MAX_LENGTH`), P is
        neither 3 numbers nor (N, 3), or an edge is longer or shorter than
        :func:`raytri.intersect` supports.

    Examples
    --------
    >>> hits = intersect_many([0.25, 0.25, 1], [[0, 0, -1], [1, 1, -1]],
    ...                       [0, 0, 0], [1, 0, 0], [0, 1, 0])
    >>> hits.inside.tolist(), hits.code.tolist()
    ([True, False], [0, 3])
    """
    P, R, columns, extent, vertices = checked(P, R, v1, v2, v3)
    with np.errstate(all="ignore"):
        if P.ndim == 2:  # one origin per ray: one scene each (slower, rarely used)
            parts = [intersect_many(P[i], R[i : i + 1], *vertices) for i in range(len(R))]
            return Many(
                *(np.concatenate([getattr(m, f) for m in parts]) for f in Many.__dataclass_fields__)
            )
        rays = solve(P, R, columns, extent, vertices)
        point = (columns * rays.alpha + P[:, None]).T  # (3, N) in memory: numpy is fast along N
        return Many(
            rays.alpha,
            rays.u,
            rays.v,
            rays.code == INSIDE,
            rays.behind,
            rays.code,
            point,
            ~rays.by_float,
        )


def checked(P: object, R: object, v1: object, v2: object, v3: object) -> tuple:
    """Check the arguments of :func:`intersect_many`; return them as float64 arrays.

    Returns ``(P, R, columns, extent, (v1, v2, v3))``: R also as (3, N) columns, and the
    largest and smallest |entry| of R (see :func:`_rows`).
    """
    R, columns, extent = _rows("R", R)
    P = _origins(P, len(R))
    return (
        P,
        R,
        columns,
        extent,
        tuple(as_vector(n, v) for n, v in zip(("v1", "v2", "v3"), (v1, v2, v3), strict=True)),
    )


def solve(
    P: np.ndarray, R: np.ndarray, columns: np.ndarray, extent: tuple, vertices: tuple
) -> "Rays":
    """Solve checked rays from one origin (:func:`checked`); NaN α, u, v without a solution."""
    rays = Scene(P, *vertices).rays(R, extent=extent, columns=columns)
    none = rays.code >= PARALLEL
    if none.any():
        rays.alpha, rays.u, rays.v = (
            np.where(none, np.nan, x) for x in (rays.alpha, rays.u, rays.v)
        )
    return rays


class Scene:
    """What all rays share: the triangle, the origin(s), their cross products and bounds.

    Every vector is scaled by its own power of two (exact, see :mod:`raytri.tolerance`), so
    the signs below are those of the unscaled quantities; :meth:`rays` scales back.

    Parameters
    ----------
    P : numpy.ndarray
        (3,) the rays' origin.
    v1, v2, v3 : numpy.ndarray
        (3,) vertices, float64.
    """

    def __init__(self, P: np.ndarray, v1: np.ndarray, v2: np.ndarray, v3: np.ndarray) -> None:
        self.P, self.v1, self.v2, self.v3 = P, v1, v2, v3
        self.e12, self.e13 = v2 - v1, v3 - v1
        check_length("e12 = v2 − v1", self.e12, allow_zero=True)
        check_length("e13 = v3 − v1", self.e13, allow_zero=True)
        self.n = np.cross(self.e12, self.e13)
        # 3-vectors in plain Python floats: the same IEEE operations, without numpy's overhead.
        Pf, w1, w2, w3 = (tuple(float(c) for c in x) for x in (P, v1, v2, v3))
        eP, ev1, ev2, ev3 = (tol.decimal_error(x) for x in (Pf, w1, w2, w3))

        def vector(x, y, ex, ey):
            z = tol.sub(x, y)
            k = tol.exponent(z)
            zs, es = tol.scaled(z, tuple(a + b for a, b in zip(ex, ey, strict=True)), k)
            return zs, es, k

        e12, E12, self.k12 = vector(w2, w1, ev2, ev1)
        e13, E13, self.k13 = vector(w3, w1, ev3, ev1)
        b, Eb, self.kb = vector(Pf, w1, eP, ev1)
        a2, Ea2, _ = vector(w2, Pf, ev2, eP)
        a3, Ea3, _ = vector(w3, Pf, ev3, eP)
        self.scaled_vectors = {
            "e12": (e12, E12),
            "e13": (e13, E13),
            "b": (b, Eb),
            "a2": (a2, Ea2),
            "a3": (a3, Ea3),
        }
        self.tiny = any(tol.has_tiny(x) for x in (e12, e13, b, a2, a3))
        n, En = tol.cross(e12, E12, e13, E13)
        self.scaled_n, self.scaled_n_error = n, En
        # The four vectors each ray is dotted with: d, s, t, w (module docstring of tolerance).
        q, Eq = tol.cross(b, Eb, e13, E13)
        p, Ep = tol.cross(e12, E12, b, Eb)
        m, Em = tol.cross(a2, Ea2, a3, Ea3)
        self.vectors = (n, q, p, m)
        self.weights = [tol.weights(c, e) for c, e in ((n, En), (q, Eq), (p, Ep), (m, Em))]
        self.g = tol.dot(b, n)
        self.g_bound = tol.bound(b, Eb, n, En)
        self.g_settled = tol.settled(self.g, self.g_bound)
        self._exact: tol.Exact | None = None
        self.degenerate_by_exact = False
        self.degenerate = self._degenerate(n, En)

    def _degenerate(self, n: tuple, En: tuple) -> bool:
        """N = 0 in exact arithmetic; fractions only when the float n is within its bound."""
        if not self.tiny:
            if any(abs(c) > e * tol.SAFETY for c, e in zip(n, En, strict=True)):
                return False
            if not any(En) and not any(n):
                return True
        self.degenerate_by_exact = True
        return self.exact().degenerate

    def exact(self) -> tol.Exact:
        """Return the scene in fractions (made once, when first needed)."""
        if self._exact is None:
            self._exact = tol.Exact(self.P, self.v1, self.v2, self.v3)
        return self._exact

    def rays(
        self,
        R: np.ndarray,
        error: np.ndarray | None = None,
        *,
        decide: bool = True,
        exact_r: Callable[[], list] | None = None,
        extent: tuple[float, float] | None = None,
        columns: np.ndarray | None = None,
    ) -> "Rays":
        """Solve every ray; see :class:`Rays`.

        Parameters
        ----------
        R : numpy.ndarray
            (N, 3) directions (already checked).
        error : numpy.ndarray or None
            A bound on |R − R̃| per entry, R̃ the exact direction meant. None: R is as written
            (its decimal is within half an ulp, u |R|).
        decide : bool
            False: the float numbers only (the verdicts of unsettled rays are not redone).
        exact_r : callable or None
            Returns the exact direction (fractions) meant for every ray, when it is not R as
            written (:func:`raytri.closest_point` passes n for its float n).
        extent : tuple or None
            The largest and smallest |entry| of R, when the caller has them already.
        columns : numpy.ndarray or None
            R as (3, N) C-contiguous columns, when the caller has them already.
        """
        n_rays = len(R)
        if columns is None:
            columns = np.array(R.T, order="C")
        if extent is None:
            size = np.abs(R)
            extent = float(size.max()), float(size.min())
        largest, smallest = extent
        kr = tol.exponent((largest, 0.0, 0.0))
        scale = 2.0**kr
        # Scaling the shared vectors by 2^kr instead of every ray gives the same bits.
        vectors = [(c[0] * scale, c[1] * scale, c[2] * scale) for c in self.vectors]
        bounds = None
        x, y, z = columns
        # In-place products: fewer arrays to allocate (what costs most in Pyodide). Each is
        # x c0 + y c1 + z c2 in this fixed order, so every numpy build gives the same bits.
        work = np.empty(n_rays)
        values = []
        for c in vectors:
            value = x * c[0]
            value += np.multiply(y, c[1], out=work)
            value += np.multiply(z, c[2], out=work)
            values.append(value)
        d, s, t, w = values
        if error is None and n_rays > _PRECISE_BELOW:
            # One bound for all rays from the longest: looser, so a ray it leaves unsettled
            # gets its own bound below; the rays settled in the end are the same.
            known = None
            for value, (W1, W2) in zip(values, self.weights, strict=True):
                crude = largest * scale * (sum(W1) + tol.UNIT * sum(W2)) * tol.SAFETY**2
                here = tol.magnitude(value, out=work) > crude
                known = here if known is None else np.logical_and(known, here, out=known)
            check = np.flatnonzero(~known) if not known.all() else ()
        else:
            known = np.zeros(n_rays, dtype=bool)
            check = np.arange(n_rays)
        if len(check):
            bounds = self._bounds(R[check], scale, None if error is None else error[check])
            settled = [tol.settled(v[check], b) for v, b in zip(values, bounds, strict=True)]
            parallel_here = values[0][check] == 0
            known[check] = settled[0] & (parallel_here | (settled[1] & settled[2] & settled[3]))
        by_float = known
        if self.tiny or not self.g_settled:
            by_float = np.zeros(n_rays, dtype=bool)
        elif smallest * scale < tol.TINY:
            size = tol.magnitude(columns) * scale
            tiny = (size < tol.TINY) & (size > 0)
            by_float = known & ~(tiny[0] | tiny[1] | tiny[2])
        inverse = 1 / d
        us, vs = s * inverse, t * inverse
        alphas = inverse * -self.g
        # The first failed test, in the lecture's order.
        code = np.where(
            us < 0,
            np.uint8(U_NEGATIVE),
            np.where(
                vs < 0,
                np.uint8(V_NEGATIVE),
                (np.multiply(w, inverse, out=work) < 0).view(np.uint8) * np.uint8(SUM_ABOVE_ONE),
            ),
        )
        behind = alphas < 0
        parallel = d == 0
        if parallel.any():
            code[parallel] = PARALLEL
            behind &= ~parallel
            us, vs, alphas = (np.where(parallel, np.nan, a) for a in (us, vs, alphas))
        alpha = _times_power_of_two(alphas, kr - self.kb)
        u = _times_power_of_two(us, self.k12 - self.kb)
        v = _times_power_of_two(vs, self.k13 - self.kb)
        rays = Rays(alpha, u, v, code, behind, by_float, (d, s, t, w), bounds, kr)
        if self.degenerate:
            rays.code[:] = DEGENERATE
            rays.behind[:] = False
            rays.by_float[:] = not self.degenerate_by_exact
        elif decide:
            for i in np.flatnonzero(~by_float):
                rays.decide_exactly(int(i), R[i] if exact_r is None else exact_r(), self.exact())
        return rays

    def _bounds(self, R: np.ndarray, scale: float, error: np.ndarray | None) -> list:
        """Each ray's own bound on d, s, t, w (scaled units), :func:`raytri.tolerance.weights`."""
        size = np.abs(R) * scale
        if error is None:
            return [
                tol.dot(size, [a + tol.UNIT * b for a, b in zip(W1, W2, strict=True)]) * tol.SAFETY
                for W1, W2 in self.weights
            ]
        Er = np.where(error > 0, np.maximum(error * scale, tol.TINY), 0.0) + tol.UNIT * size
        return [(tol.dot(size, W1) + tol.dot(Er, W2)) * tol.SAFETY for W1, W2 in self.weights]


@dataclass
class Rays:
    """Every ray's float solution and its exact verdict (see :meth:`Scene.rays`).

    ``alpha``, ``u``, ``v`` are the float solution (NaN where the float d is 0); ``code`` and
    ``behind`` the exact verdict; ``by_float`` whether the float bounds settled it;
    ``verdicts`` the exact (status, boundary, behind) of rays decided exactly (by index);
    ``scaled`` and ``bounds`` the scaled d, s, t, w and their error bounds, ``kr`` the rays'
    scale exponent (for :func:`raytri.intersect`).
    """

    alpha: np.ndarray
    u: np.ndarray
    v: np.ndarray
    code: np.ndarray
    behind: np.ndarray
    by_float: np.ndarray
    scaled: tuple
    bounds: tuple
    kr: int
    verdicts: dict | None = None

    def decide_exactly(self, i: int, r: object, exact: tol.Exact) -> None:
        """Replace ray i's verdict by the one of exact arithmetic."""
        d, s, t, w = exact.ray(r)
        signs = [tol.sign(x) for x in (d, s, t, w, exact.g)]
        status, boundary, behind = tol.verdict(*signs)
        self.code[i] = _code(status, signs)
        self.behind[i] = behind
        if self.verdicts is None:
            self.verdicts = {}
        self.verdicts[i] = (status, boundary, behind)


def _code(status: str, signs: list[int]) -> int:
    """Return the fan's code for an exact verdict."""
    if status == "parallel":
        return PARALLEL
    sd, ss, st, sw, _ = signs
    if ss * sd < 0:
        return U_NEGATIVE
    if st * sd < 0:
        return V_NEGATIVE
    if sw * sd < 0:
        return SUM_ABOVE_ONE
    return INSIDE


def _times_power_of_two(x: np.ndarray, k: int) -> np.ndarray:
    """X · 2^k, exactly unless it overflows or underflows."""
    if -1000 <= k <= 1000:
        return x * 2.0**k
    return np.ldexp(x, k)


def _rows(name: str, value: object) -> tuple[np.ndarray, np.ndarray, tuple[float, float]]:
    """Check an (N, 3) array of finite, non-zero directions; return it as float64.

    Also returns it as (3, N) columns (numpy is fast along N, slow along rows of 3) and the
    largest and the smallest |entry|, which :meth:`Scene.rays` needs.
    """
    try:
        rows = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be an (N, 3) array of finite numbers") from None
    if rows.ndim != 2 or rows.shape[1] != 3:
        raise ValueError(
            f"{name} must be an (N, 3) array of finite numbers, got shape {rows.shape}"
        )
    columns = np.empty((3, len(rows)))
    for axis in range(3):  # three 1-D copies: faster than one transposing copy
        columns[axis] = rows[:, axis]
    if not len(rows):
        return rows, columns, (0.0, 0.0)
    size = tol.magnitude(columns)
    largest, smallest = float(size.max()), float(size.min())
    if not np.isfinite(largest):
        raise ValueError(f"{name} must be an (N, 3) array of finite numbers")
    # The length is between the largest entry and √3 times it: rows are measured one by one
    # only when some entry is below MIN_LENGTH (a zero, say) or near MAX_LENGTH.
    if smallest < MIN_LENGTH or 2 * largest > MAX_LENGTH:
        row_max = np.maximum(np.maximum(size[0], size[1]), size[2])
        if not row_max.min() > 0:
            raise ValueError(f"{name} must not contain a zero direction")
        for row in rows[(row_max < MIN_LENGTH) | (2 * row_max > MAX_LENGTH)]:
            try:
                check_length(name, row)
            except ValueError:
                raise ValueError(
                    f"{name} has a direction too short or too long to solve in double precision"
                ) from None
    return rows, columns, (largest, smallest)


def _origins(P: object, n_rays: int) -> np.ndarray:
    """Read one origin for all rays (3 numbers, returned as (3,)) or one per ray ((N, 3))."""
    try:
        shape = np.shape(P)
    except ValueError:
        shape = None
    if shape == (n_rays, 3):
        array = np.asarray(P, dtype=np.float64)
        if not np.isfinite(array).all():
            raise ValueError("P must have finite numbers")
        return array
    return as_vector("P", P)
