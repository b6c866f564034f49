"""Built-in closed meshes for :mod:`raytri.mesh`, made here so the page and the tests share them.

Every generator returns ``(vertices, faces)``: (n, 3) float64 and (m, 3) int64, closed (every
edge shared by exactly two faces, in opposite directions) and oriented with n = e12 × e13
pointing out.

- :func:`split_cube`: the cube [0, k]³, each face cut into k × k unit squares and each square
  split on a diagonal (alternating), so lattice rays meet shared edges and vertices exactly.
- :func:`octahedron`: |x| + |y| + |z| ≤ R, vertices on the axes.
- :func:`l_prism`: an L-shaped prism (not convex).
- :func:`torus`: a closed torus, vertices shared across both seams.
- :func:`parse_js_mesh`: read a mesh from a JavaScript module such as the npm package
  ``bunny`` (``exports.positions=[[x, y, z], …]; exports.cells=[[i, j, k], …]``).
"""

import json
import math
import re

import numpy as np


def _orient_out(vertices: np.ndarray, faces: np.ndarray, outward: np.ndarray) -> np.ndarray:
    """Flip faces whose normal points against ``outward`` (one direction per face)."""
    a, b, c = (vertices[faces[:, i]] for i in range(3))
    n = np.cross(b - a, c - a)
    flip = np.einsum("ij,ij->i", n, outward) < 0
    faces = faces.copy()
    faces[flip] = faces[flip][:, ::-1]
    return faces


def split_cube(k: int = 2) -> tuple[np.ndarray, np.ndarray]:
    """Make the cube [0, k]³ with every face cut into k² unit squares split on their diagonals.

    Parameters
    ----------
    k : int
        Unit squares along each edge (1 ≤ k ≤ 64). Diagonals alternate like a chessboard.

    Returns
    -------
    vertices, faces : numpy.ndarray
        Integer-valued vertices, 12 k² faces.

    Examples
    --------
    >>> V, F = split_cube(1)
    >>> V.shape, F.shape
    ((8, 3), (12, 3))
    """
    if isinstance(k, bool) or not isinstance(k, int) or not 1 <= k <= 64:
        raise ValueError(f"k must be an int from 1 to 64, got {k!r}")
    index: dict[tuple[int, int, int], int] = {}
    faces, outward = [], []

    def vertex(p: tuple[int, int, int]) -> int:
        return index.setdefault(p, len(index))

    for axis in range(3):
        u, w = (axis + 1) % 3, (axis + 2) % 3
        for side in (0, k):
            for i in range(k):
                for j in range(k):
                    corners = []
                    for du, dw in ((0, 0), (1, 0), (1, 1), (0, 1)):
                        p = [0, 0, 0]
                        p[axis], p[u], p[w] = side, i + du, j + dw
                        corners.append(vertex(tuple(p)))
                    q0, q1, q2, q3 = corners
                    pair = (
                        ((q0, q1, q2), (q0, q2, q3))
                        if (i + j) % 2
                        else ((q0, q1, q3), (q1, q2, q3))
                    )
                    direction = [0.0, 0.0, 0.0]
                    direction[axis] = 1.0 if side else -1.0
                    faces.extend(pair)
                    outward.extend([direction, direction])
    vertices = np.array(sorted(index, key=index.get), dtype=np.float64)
    return vertices, _orient_out(vertices, np.array(faces, dtype=np.int64), np.array(outward))


def octahedron(R: float = 2.0) -> tuple[np.ndarray, np.ndarray]:
    """Make the octahedron |x| + |y| + |z| ≤ R: 6 vertices on the axes, 8 faces.

    Examples
    --------
    >>> V, F = octahedron()
    >>> V.shape, F.shape
    ((6, 3), (8, 3))
    """
    vertices = np.array(
        [[R, 0, 0], [-R, 0, 0], [0, R, 0], [0, -R, 0], [0, 0, R], [0, 0, -R]], dtype=np.float64
    )
    faces = np.array([[x, y, z] for x in (0, 1) for y in (2, 3) for z in (4, 5)], dtype=np.int64)
    centroid = vertices[faces].mean(axis=1)
    return vertices, _orient_out(vertices, faces, centroid)


#: The L-shaped outline of :func:`l_prism`, counter-clockwise.
L_OUTLINE = ((0.0, 0.0), (2.0, 0.0), (2.0, 1.0), (1.0, 1.0), (1.0, 2.0), (0.0, 2.0))


def l_prism(height: float = 1.0) -> tuple[np.ndarray, np.ndarray]:
    """Make the L-shaped prism: :data:`L_OUTLINE` (area 3) extruded from z = 0 to ``height``.

    Examples
    --------
    >>> V, F = l_prism()
    >>> V.shape, F.shape
    ((12, 3), (20, 3))
    """
    n = len(L_OUTLINE)
    bottom = [(x, y, 0.0) for x, y in L_OUTLINE]
    top = [(x, y, float(height)) for x, y in L_OUTLINE]
    vertices = np.array(bottom + top, dtype=np.float64)
    faces = []
    for i in range(n):
        j = (i + 1) % n
        faces += [(i, j, n + j), (i, n + j, n + i)]  # the wall on edge i → j, facing out
    fan = ((0, 1, 2), (0, 2, 3), (0, 3, 4), (0, 4, 5))  # only the outline's vertices
    faces += [(n + a, n + b, n + c) for a, b, c in fan]  # top, counter-clockwise: +z
    faces += [(a, c, b) for a, b, c in fan]  # bottom: −z
    return vertices, np.array(faces, dtype=np.int64)


def torus(
    R: float = 2.0, r: float = 1.0, n_major: int = 32, n_minor: int = 16
) -> tuple[np.ndarray, np.ndarray]:
    """Make a closed torus around the z axis: tube radius r at distance R; seams share vertices.

    Examples
    --------
    >>> V, F = torus(n_major=8, n_minor=4)
    >>> V.shape, F.shape
    ((32, 3), (64, 3))
    """
    if not (n_major >= 3 and n_minor >= 3 and 0 < r < R):
        raise ValueError("torus needs n_major, n_minor ≥ 3 and 0 < r < R")
    i, j = np.meshgrid(np.arange(n_major), np.arange(n_minor), indexing="ij")
    phi, theta = 2 * math.pi * i / n_major, 2 * math.pi * j / n_minor
    ring = R + r * np.cos(theta)
    vertices = np.stack([ring * np.cos(phi), ring * np.sin(phi), r * np.sin(theta)], -1)
    vertices = vertices.reshape(-1, 3)

    def at(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        return ((a % n_major) * n_minor + (b % n_minor)).ravel()

    q0, q1, q2, q3 = at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)
    faces = np.concatenate([np.stack([q0, q1, q2], 1), np.stack([q0, q2, q3], 1)])
    centroid = vertices[faces].mean(axis=1)
    angle = np.arctan2(centroid[:, 1], centroid[:, 0])
    tube = np.stack([R * np.cos(angle), R * np.sin(angle), np.zeros(len(angle))], 1)
    return vertices, _orient_out(vertices, faces, centroid - tube)


#: The built-in meshes by name, as the page asks for them.
BUILT_INS = {
    "split-cube": split_cube,
    "octahedron": octahedron,
    "l-prism": l_prism,
    "torus": torus,
}


def parse_js_mesh(text: str) -> tuple[np.ndarray, np.ndarray]:
    """Read ``positions`` and ``cells`` arrays of numbers from a JavaScript module's text.

    Parameters
    ----------
    text : str
        E.g. the npm package ``bunny``'s ``index.js``.

    Returns
    -------
    vertices, faces : numpy.ndarray
    """
    found = {}
    for name in ("positions", "cells"):
        match = re.search(rf"{name}\s*=\s*(\[\s*\[.*?\]\s*\])", text, re.S)
        if not match:
            raise ValueError(f"no '{name}' array in the text")
        found[name] = json.loads(match.group(1))
    return np.array(found["positions"], dtype=np.float64), np.array(found["cells"], dtype=np.int64)
