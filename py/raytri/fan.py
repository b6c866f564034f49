"""The browser's entry point for the ray fan: directions in as bytes, arrays out as bytes.

Only ``bytes`` cross between JavaScript and Python, so the worker holds no Python object
after a call (it destroys the one proxy the call returns) and the arrays reach the page as
typed arrays without a per-number conversion.
"""

import numpy as np

from . import many
from .web import parse_scene

#: The item type of each array of :func:`fan_bytes`'s answer (little-endian).
DTYPES = {"alpha": "<f8", "u": "<f8", "v": "<f8", "point": "<f4", "code": "u1", "behind": "u1"}


def layout(n_rays: int) -> dict[str, tuple[int, int]]:
    """Return the byte offset and item count of each array in :func:`fan_bytes`'s answer.

    Parameters
    ----------
    n_rays : int
        The number of rays N.

    Returns
    -------
    dict
        ``{"alpha": (offset, N), "u": …, "v": …, "point": (…, 3N), "code": …, "behind": …}``;
        α, u, v are float64, point is float32 (x, y, z per ray), code and behind are uint8.
    """
    n = n_rays
    return {
        "alpha": (0, n),
        "u": (8 * n, n),
        "v": (16 * n, n),
        "point": (24 * n, 3 * n),
        "code": (36 * n, n),
        "behind": (37 * n, n),
    }


def fan_bytes(scene_json: str, directions: object) -> bytes:
    """Solve every ray P + αR_i as :func:`raytri.many.intersect_many` does; pack the arrays.

    Parameters
    ----------
    scene_json : str
        The scene as JSON, ``{"P": […], "v1": […], "v2": […], "v3": […]}`` (r is not used:
        the directions replace it).
    directions : bytes
        N directions as 3N little-endian float64 (x, y, z per ray); in Pyodide also a
        JavaScript Uint8Array (read with its ``to_bytes()``).

    Returns
    -------
    bytes
        α, u, v (float64), the crossing points (float32) and the code and behind masks
        (uint8), concatenated as :func:`layout` describes (38 N bytes).

    Raises
    ------
    TypeError, ValueError
        If the scene is not JSON with P, v1, v2, v3 (:func:`raytri.web.parse_scene`), the
        directions are not a whole number of float64 triples, or an input is invalid.
    """
    if hasattr(directions, "to_bytes"):  # a JsProxy of a Uint8Array, copied once
        directions = directions.to_bytes()
    P, v1, v2, v3 = parse_scene(scene_json, ("P", "v1", "v2", "v3"))
    if len(directions) % 24:
        raise ValueError("the directions must be whole float64 triples")
    R = np.frombuffer(directions, dtype="<f8").reshape(-1, 3)
    P, R, columns, extent, vertices = many.checked(P, R, v1, v2, v3)
    if P.ndim != 1:
        raise ValueError("P must have 3 finite numbers")
    n = len(R)
    out = np.empty(38 * n, dtype=np.uint8)
    with np.errstate(all="ignore"):
        rays = many.solve(P, R, columns, extent, vertices)
        parts = {
            name: out[offset : offset + count * np.dtype(DTYPES[name]).itemsize].view(DTYPES[name])
            for name, (offset, count) in layout(n).items()
        }
        parts["alpha"][:] = rays.alpha
        parts["u"][:] = rays.u
        parts["v"][:] = rays.v
        # The crossing P + αR, x y z per ray, written straight into the float32 slots.
        xyz, work = parts["point"].reshape(n, 3), np.empty(n)
        for axis in range(3):
            np.multiply(columns[axis], rays.alpha, out=work)
            np.add(work, P[axis], out=xyz[:, axis], casting="same_kind")
        parts["code"][:] = rays.code
        parts["behind"][:] = rays.behind.view(np.uint8)
    return out.tobytes()
