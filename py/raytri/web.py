"""The JSON entry point the browser's Web Worker calls (through Pyodide).

A string goes in and a string comes out, so no Python object ever crosses into JavaScript and
nothing has to be released there.
"""

import json

from .closest import closest_point
from .intersect import intersect

#: The scene's keys, in the order of :func:`raytri.intersect`'s arguments.
SCENE_KEYS = ("P", "r", "v1", "v2", "v3")


def solve(scene_json: str) -> str:
    """Solve one scene given as JSON and answer in JSON; never raises.

    Parameters
    ----------
    scene_json : str
        A JSON object ``{"P": [x, y, z], "r": […], "v1": […], "v2": […], "v3": […]}``.
        Other keys are ignored.

    Returns
    -------
    str
        Strict JSON (no NaN or Infinity): either ``{"ok": true, "intersect": {…},
        "closest": {…}}`` with the ``to_dict()`` of :func:`raytri.intersect` and of
        :func:`raytri.closest_point` (P, v1, v2, v3), or ``{"ok": false, "error": "…"}``
        with a message that names the offending argument. Malformed JSON, a missing key,
        bad numbers and results that overflow all give ``ok: false``.

    Examples
    --------
    >>> json.loads(solve('{"P": [0, 0, 1], "r": [0, 0, -1], "v1": [0, 0, 0]}'))
    {'ok': False, 'error': 'missing v2, v3 in the scene'}
    """
    try:
        return _solve(scene_json)
    except Exception as error:  # noqa: BLE001 - the worker must always get an answer
        return _failure(f"internal error in the solver ({type(error).__name__}: {error})")


def _solve(scene_json: object) -> str:
    """Do the work of :func:`solve`; input and numeric errors become ``ok: false``."""
    try:
        P, r, v1, v2, v3 = parse_scene(scene_json)
        answer = {
            "ok": True,
            "intersect": intersect(P, r, v1, v2, v3).to_dict(),
            "closest": closest_point(P, v1, v2, v3).to_dict(),
        }
        return json.dumps(answer, allow_nan=False)
    except (ValueError, TypeError) as error:
        return _failure(str(error))


def parse_scene(scene_json: object, keys: tuple[str, ...] = SCENE_KEYS) -> list[object]:
    """Read the scene's vectors named ``keys`` from JSON text (values are checked later).

    Raises
    ------
    TypeError, ValueError
        If the text is not a JSON object or a key is missing; the message says which.
    """
    if not isinstance(scene_json, str):
        raise TypeError(f"the scene must be a JSON string, got {type(scene_json).__name__}")
    try:
        scene = json.loads(scene_json)
    except ValueError as error:  # JSONDecodeError, or an integer with too many digits
        raise ValueError(f"the scene is not valid JSON: {error}") from None
    except RecursionError:
        raise ValueError("the scene is not valid JSON: it is nested too deeply") from None
    if not isinstance(scene, dict):
        raise TypeError(f"the scene must be a JSON object, got {type(scene).__name__}")
    missing = [key for key in keys if key not in scene]
    if missing:
        raise ValueError(f"missing {', '.join(missing)} in the scene")
    return [scene[key] for key in keys]


def _failure(message: str) -> str:
    """Answer ``{"ok": false, "error": message}``."""
    return json.dumps({"ok": False, "error": message})
