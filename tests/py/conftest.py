"""Test setup: import raytri from py/ without installing it, and set Hypothesis's profile."""

import sys
from pathlib import Path

from hypothesis import HealthCheck, settings

# py/raytri is run from its files (as in the browser), so put py/ first on the path.
sys.path.insert(0, str(Path(__file__).resolve().parents[2] / "py"))

# deadline=None: timings on a shared 2-core machine are noisy. Example counts are set per
# test so that the whole suite stays well under a minute.
settings.register_profile(
    "raytri", deadline=None, suppress_health_check=[HealthCheck.too_slow], max_examples=200
)
settings.load_profile("raytri")
