"""Independent references for the mesh tests (the generalised winding number, the bunny)."""

from pathlib import Path

import numpy as np
import pytest

from raytri.shapes import parse_js_mesh

BUNNY = Path(__file__).resolve().parents[2] / "node_modules" / "bunny" / "index.js"


def winding_number(points: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Return the generalised winding number of each point: Σ solid angles / 4π.

    Van Oosterom and Strackee's formula, tan(Ω/2) = det[a b c] / (|a||b||c| + (a·b)|c| +
    (a·c)|b| + (b·c)|a|), with a, b, c the corners seen from the point. For a closed,
    outward-oriented mesh it is 1 inside and 0 outside.
    """
    total = np.zeros(len(points))
    corners = vertices[faces]  # (m, 3, 3)
    for start in range(0, len(points), 256):
        p = points[start : start + 256, None, None, :]
        rel = corners[None] - p  # (k, m, 3, 3)
        a, b, c = rel[:, :, 0], rel[:, :, 1], rel[:, :, 2]
        la, lb, lc = (np.linalg.norm(x, axis=-1) for x in (a, b, c))
        det = np.einsum("kmi,kmi->km", a, np.cross(b, c))
        dot = lambda x, y: np.einsum("kmi,kmi->km", x, y)  # noqa: E731
        den = la * lb * lc + dot(a, b) * lc + dot(a, c) * lb + dot(b, c) * la
        total[start : start + 256] = np.sum(2 * np.arctan2(det, den), axis=1) / (4 * np.pi)
    return total


def distance_to_faces(point: np.ndarray, vertices: np.ndarray, faces: np.ndarray) -> np.ndarray:
    """Return the distance from one point to every face, by Ericson's Voronoi regions.

    The nearest point is a corner, a point on an edge or the projection onto the plane,
    whichever region of the triangle the point's projection falls in (Real-Time Collision
    Detection, 5.1.5); all faces at once, no pruning.
    """
    a, b, c = (vertices[faces[:, i]] for i in range(3))
    ab, ac, ap = b - a, c - a, point - a
    dot = lambda x, y: np.einsum("mi,mi->m", x, y)  # noqa: E731
    d1, d2 = dot(ab, ap), dot(ac, ap)
    bp, cp = point - b, point - c
    d3, d4, d5, d6 = dot(ab, bp), dot(ac, bp), dot(ab, cp), dot(ac, cp)
    va, vb, vc = d3 * d6 - d5 * d4, d5 * d2 - d1 * d6, d1 * d4 - d3 * d2
    with np.errstate(divide="ignore", invalid="ignore"):
        denom = va + vb + vc
        v, w = vb / denom, vc / denom
        nearest = a + v[:, None] * ab + w[:, None] * ac
        regions = [
            ((d1 <= 0) & (d2 <= 0), a),
            ((d3 >= 0) & (d4 <= d3), b),
            ((d6 >= 0) & (d5 <= d6), c),
            ((vc <= 0) & (d1 >= 0) & (d3 <= 0), a + (d1 / (d1 - d3))[:, None] * ab),
            ((vb <= 0) & (d2 >= 0) & (d6 <= 0), a + (d2 / (d2 - d6))[:, None] * ac),
            (
                (va <= 0) & (d4 - d3 >= 0) & (d5 - d6 >= 0),
                b + ((d4 - d3) / ((d4 - d3) + (d5 - d6)))[:, None] * (c - b),
            ),
        ]
    done = np.zeros(len(faces), dtype=bool)
    for where, q in regions:
        use = where & ~done
        nearest[use] = q[use]
        done |= use
    return np.linalg.norm(point - nearest, axis=1)


def bunny() -> tuple[np.ndarray, np.ndarray]:
    """Return the Stanford bunny from the npm package, or skip the test without it."""
    if not BUNNY.exists():
        pytest.skip("node_modules/bunny is absent: run `npm install` to test on the bunny")
    return parse_js_mesh(BUNNY.read_text())


def test_the_winding_number_of_a_cube():
    # The reference itself: 1 inside, 0 outside, 1/2 on a face (where it is no reference).
    from raytri.shapes import split_cube

    V, F = split_cube(2)
    w = winding_number(np.array([[1.0, 1.0, 1.0], [3.0, 1.0, 1.0], [1.0, 1.0, 2.0 + 1e-3]]), V, F)
    assert np.allclose(w, [1.0, 0.0, 0.0])
