"""raytri: the intersection of a ray with a triangle, solved as in the lecture.

The ray p(α) = P + αr meets the plane p(u, v) = v1 + u e12 + v e13 where

    [−r  e12  e13] [α u v]ᵀ = P − v1,

solved with the inverse of the 3×3 matrix (numpy). The crossing is inside the triangle when
0 ≤ u ≤ 1, 0 ≤ v ≤ 1 and u + v ≤ 1. The same system with r = n̂ gives the distance from a
point to the triangle.

Public API: :func:`intersect` → :class:`Intersection`, :func:`closest_point` →
:class:`ClosestPoint` (both with a JSON-ready ``to_dict()``), and :func:`raytri.web.solve`
for the browser (JSON string in, JSON string out). Pure Python and numpy: the same files run
on CPython ≥ 3.11 and in Pyodide.
"""

from .closest import ClosestPoint, closest_point
from .intersect import Intersection, intersect

__version__ = "0.1.0"

__all__ = ["ClosestPoint", "Intersection", "__version__", "closest_point", "intersect"]
