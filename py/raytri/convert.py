"""Turn numpy results into plain, finite Python values, ready for ``json.dumps``.

The result objects hold only Python floats, tuples, str, bool and None, so that their
``to_dict()`` is JSON-ready and nothing numpy-specific (or NaN, or inf) reaches the browser.
"""

import math

import numpy as np

Vec3 = tuple[float, float, float]
Matrix3 = tuple[Vec3, Vec3, Vec3]


def scalar(name: str, value: float | np.floating) -> float:
    """Return ``value`` as a Python float, checking it is finite.

    Parameters
    ----------
    name : str
        What the value is, for the error message (e.g. ``"alpha"``).
    value : float or numpy.floating
        The number.

    Returns
    -------
    float
        The same number as a built-in float (−0.0 becomes 0.0).

    Raises
    ------
    ValueError
        If the value is NaN or infinite (an overflow the input checks did not prevent).
    """
    # Adding 0.0 turns -0.0 (e.g. the entry −r_x of r_x = 0) into 0.0 for display.
    number = float(value) + 0.0
    if not math.isfinite(number):
        raise ValueError(
            f"{name} is not finite ({number}): the scene's numbers are too large or too "
            "small to solve in double precision"
        )
    return number


def vec3(name: str, values: np.ndarray) -> Vec3:
    """Return a length-3 array as a tuple of finite Python floats (see :func:`scalar`)."""
    x, y, z = (scalar(name, value) for value in values)
    return (x, y, z)


def matrix3(name: str, values: np.ndarray) -> Matrix3:
    """Return a 3×3 array as a tuple of 3 rows of finite Python floats."""
    a, b, c = (vec3(name, row) for row in values)
    return (a, b, c)


def plain(value: object) -> object:
    """Turn the tuples of a result field into lists; leave other values as they are."""
    if isinstance(value, tuple):
        return [plain(item) for item in value]
    return value
