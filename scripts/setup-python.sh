#!/usr/bin/env bash
# Create or refresh .venv at the repo root with py/requirements-dev.txt.
# Fast and quiet when nothing changed: the sha256 of the requirements file is kept in a stamp
# file inside .venv, and pip runs only when the venv is new or the file has changed.
# PYTHON may name the interpreter (default python3; it must be 3.11 or newer).
set -euo pipefail

cd "$(dirname "${BASH_SOURCE[0]}")/.."

venv=.venv
requirements=py/requirements-dev.txt
stamp="$venv/.requirements-dev.sha256"
python="${PYTHON:-python3}"

sha256() {
  "$python" -c 'import hashlib, sys; print(hashlib.sha256(open(sys.argv[1], "rb").read()).hexdigest())' "$1"
}

if ! "$python" -c 'import sys; sys.exit(sys.version_info < (3, 11))'; then
  echo "setup-python: $python is $("$python" --version 2>&1); raytri needs Python 3.11 or newer" >&2
  exit 1
fi

wanted="$(sha256 "$requirements")"
if [[ -x "$venv/bin/python" && -f "$stamp" && "$(cat "$stamp")" == "$wanted" ]]; then
  exit 0
fi

if [[ ! -x "$venv/bin/python" ]]; then
  echo "setup-python: creating $venv"
  "$python" -m venv "$venv"
fi
echo "setup-python: installing $requirements"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$requirements"
echo "$wanted" >"$stamp"
