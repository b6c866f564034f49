"""The examples in the package's docstrings are true, and the public API is as documented."""

import doctest
import importlib

import pytest

import raytri

MODULES = ["raytri", *(f"raytri.{name}" for name in ("closest", "convert", "intersect"))]
MODULES += [f"raytri.{name}" for name in ("tolerance", "validate", "web")]


@pytest.mark.parametrize("name", MODULES)
def test_docstring_examples(name):
    # import_module: the attribute raytri.intersect is the function, not the module.
    failed, _ = doctest.testmod(importlib.import_module(name), verbose=False)
    assert failed == 0


def test_public_api():
    assert raytri.__version__ == "0.1.0"
    assert set(raytri.__all__) == {
        "ClosestPoint",
        "Intersection",
        "__version__",
        "closest_point",
        "intersect",
    }
    for name in raytri.__all__:
        assert hasattr(raytri, name)
