#!/usr/bin/env bash
# Lint, format-check and test the Python solver (py/raytri, tests/py) in .venv.
# Extra arguments go to pytest, e.g. `scripts/test-python.sh -k closest`.
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

bash scripts/setup-python.sh
.venv/bin/ruff check py tests/py scripts
.venv/bin/ruff format --check py tests/py scripts
.venv/bin/python -m pytest -q tests/py "$@"
