"""Rays per second of raytri.many.intersect_many (the ray fan) in CPython: 3 runs.

Usage: .venv/bin/python scripts/bench_many.py [N]   (default N = 100,000 rays)

The rays are the fan the page shoots for the default scene (a cone around r from P, wide enough
to cover the triangle), so hits and every kind of miss are mixed as in the browser.
"""

import json
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "py"))

from raytri.fan import fan_bytes
from raytri.many import intersect_many

SCENE = {
    "v1": [-1, -1, 0],
    "v2": [1.5, -0.5, 0],
    "v3": [-0.5, 1.5, 0],
    "P": [0.2, 0.1, 2],
}


def fan(n: int) -> np.ndarray:
    """N directions in a cone of tan(half-angle) 1.3 around −z (a Vogel spiral)."""
    k = np.arange(n)
    radius = 1.3 * np.sqrt((k + 0.5) / n)
    angle = k * np.pi * (3 - np.sqrt(5))
    return np.column_stack(
        (radius * np.cos(angle), radius * np.sin(angle), -np.ones(n))
    )


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 100_000
    R = fan(n)
    scene = json.dumps(SCENE)
    payload = R.astype("<f8").tobytes()
    fan_bytes(scene, payload)  # warm up
    for label, call in (
        (
            "intersect_many",
            lambda: intersect_many(
                SCENE["P"], R, SCENE["v1"], SCENE["v2"], SCENE["v3"]
            ),
        ),
        ("fan_bytes", lambda: fan_bytes(scene, payload)),
    ):
        rates = []
        for _ in range(3):
            start = time.perf_counter()
            call()
            rates.append(n / (time.perf_counter() - start))
        print(
            f"{label}: {' '.join(f'{r / 1e6:.2f}' for r in rates)} M rays/s ({n} rays, 3 runs)"
        )
    many = intersect_many(SCENE["P"], R, SCENE["v1"], SCENE["v2"], SCENE["v3"])
    print(f"decided exactly: {int(many.exact.sum())} of {n} rays")


if __name__ == "__main__":
    main()
