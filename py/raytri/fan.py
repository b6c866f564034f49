"""The browser's entry point for the ray fan: directions in as bytes, arrays out as bytes.

Only ``bytes`` cross between JavaScript and Python, so the worker holds no Python object
after a call (it destroys the one proxy the call returns) and the arrays reach the page as
typed arrays without a per-number conversion.
"""

import json

import numpy as np

from .many import intersect_many
from .validate import as_vector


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
    """Solve every ray P + αR_i with :func:`raytri.many.intersect_many`; pack the arrays.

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
    ValueError
        If the directions are not a whole number of float64 triples, or an input is invalid.
    """
    if hasattr(directions, "to_bytes"):  # a JsProxy of a Uint8Array, copied once
        directions = directions.to_bytes()
    scene = json.loads(scene_json)
    if not isinstance(scene, dict):
        raise ValueError("the scene must be a JSON object")
    P, v1, v2, v3 = (scene.get(key) for key in ("P", "v1", "v2", "v3"))
    if len(directions) % 24:
        raise ValueError("the directions must be whole float64 triples")
    R = np.frombuffer(directions, dtype="<f8").reshape(-1, 3)
    many = intersect_many(as_vector("P", P), R, v1, v2, v3)
    return b"".join(
        (
            many.alpha.astype("<f8").tobytes(),
            many.u.astype("<f8").tobytes(),
            many.v.astype("<f8").tobytes(),
            many.point.astype("<f4").tobytes(),
            many.code.astype(np.uint8).tobytes(),
            many.behind.astype(np.uint8).tobytes(),
        )
    )
