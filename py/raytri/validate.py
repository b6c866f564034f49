"""Input checking: every point or direction is exactly 3 finite real numbers.

Nothing is coerced: a string such as ``"1.0"``, a bool, None or a nested list is an error, not
a number. Lists, tuples and 1-D numpy arrays of ints or floats are accepted. Errors name the
argument, e.g. ``ValueError: v2 must have 3 finite numbers, got [1, nan, 0]``.
"""

import math

import numpy as np

#: Shortest and longest supported length of r, e12 and e13. Within these the products the
#: solver forms (n = e12 × e13, r·n, the determinant, the inverse) neither overflow nor
#: underflow in float64; coordinates as large as 1e200 are rejected instead of producing
#: inf or NaN.
MIN_LENGTH = 1e-75
MAX_LENGTH = 1e75

_SHOW_CHARS = 80


def as_vector(name: str, value: object) -> np.ndarray:
    """Check that ``value`` is 3 finite numbers and return it as a float64 array.

    Parameters
    ----------
    name : str
        The argument's name, used in error messages (``"P"``, ``"v1"`` …).
    value : list, tuple or numpy.ndarray
        Three ints or floats (Python or numpy scalars). Bools are rejected.

    Returns
    -------
    numpy.ndarray
        A new float64 array of shape (3,).

    Raises
    ------
    TypeError
        If ``value`` is not a list, tuple or 1-D numeric array, or an item is not a number.
    ValueError
        If there are not exactly 3 items, or one is NaN or infinite.
    """
    items = _items(name, value)
    if len(items) != 3:
        raise ValueError(f"{name} must have 3 finite numbers, got {_show(value)}")
    numbers = [_number(name, item, value) for item in items]
    if not all(math.isfinite(x) for x in numbers):
        raise ValueError(f"{name} must have 3 finite numbers, got {_show(value)}")
    return np.array(numbers, dtype=np.float64)


def as_direction(name: str, value: object) -> np.ndarray:
    """Check a direction: like :func:`as_vector`, and not the zero vector.

    Parameters
    ----------
    name : str
        The argument's name, used in error messages.
    value : list, tuple or numpy.ndarray
        Three finite numbers, not all zero.

    Returns
    -------
    numpy.ndarray
        A new float64 array of shape (3,).

    Raises
    ------
    TypeError, ValueError
        As :func:`as_vector`; ValueError also for the zero vector, since a ray needs a
        direction ("r must be a non-zero direction").
    """
    vector = as_vector(name, value)
    if not vector.any():
        raise ValueError(f"{name} must be a non-zero direction, got {_show(value)}")
    return vector


def check_length(name: str, vector: np.ndarray, *, allow_zero: bool = False) -> None:
    """Reject a vector whose length is outside [MIN_LENGTH, MAX_LENGTH].

    Parameters
    ----------
    name : str
        How to name the vector in the message, e.g. ``"e12 = v2 − v1"``.
    vector : numpy.ndarray
        The vector to check.
    allow_zero : bool
        Accept the zero vector (coincident vertices make a degenerate triangle, which is a
        result, not an error).

    Raises
    ------
    ValueError
        If the length is too large (or not finite) or too small to solve in float64.
    """
    length = _length(vector)
    if allow_zero and length == 0.0:
        return
    if not MIN_LENGTH <= length <= MAX_LENGTH:
        raise ValueError(
            f"{name} has length {length:.3g}, outside the supported range "
            f"{MIN_LENGTH:.0e} to {MAX_LENGTH:.0e}: the scene cannot be solved in double "
            "precision without overflow or underflow"
        )


def _length(vector: np.ndarray) -> float:
    """Return the Euclidean length, without overflow in the squares (1e200² is inf)."""
    scale = float(np.max(np.abs(vector)))
    if scale == 0.0 or not np.isfinite(scale):
        return scale
    return scale * float(np.linalg.norm(vector / scale))


def _items(name: str, value: object) -> list[object]:
    """Return the items of a list, tuple or 1-D numeric array, or raise naming ``name``."""
    if isinstance(value, np.ndarray):
        if value.ndim != 1:
            raise ValueError(
                f"{name} must have 3 finite numbers, got an array of shape {value.shape}"
            )
        if value.dtype.kind not in "iufO":
            raise TypeError(
                f"{name} must have 3 finite numbers, got an array of dtype {value.dtype}"
            )
        return list(value)
    if isinstance(value, list | tuple):
        return list(value)
    raise TypeError(
        f"{name} must be a list of 3 finite numbers, got {type(value).__name__} {_show(value)}"
    )


def _number(name: str, item: object, value: object) -> float:
    """Return ``item`` as a float if it is a real int or float (not a bool), else raise."""
    # bool is a subclass of int, but True is not a coordinate.
    if isinstance(item, bool | np.bool_) or not isinstance(
        item, int | float | np.integer | np.floating
    ):
        raise TypeError(
            f"{name} must have 3 finite numbers, got {_show(value)}: {_show(item)} is not a number"
        )
    try:
        return float(item)
    except OverflowError:
        # An int too large for a float, e.g. 10**400.
        return math.inf


def _show(value: object) -> str:
    """Return a short repr of ``value`` for an error message."""
    if isinstance(value, np.ndarray):
        value = value.tolist()
    text = repr(value)
    if len(text) > _SHOW_CHARS:
        text = text[: _SHOW_CHARS - 1] + "…"
    return text
