#!/usr/bin/env bash
# Install dist/gustlab-*.whl into a fresh virtual environment and run a smoke test from a folder
# outside the source tree, so only what the wheel holds is importable (catches missing package
# data: presets, the web bundle, the engine). The environment sees the system's packages (so the
# dependencies need not be downloaded again); gustlab itself must come from the wheel, which the
# test checks.
set -euo pipefail
cd "$(dirname "$0")/.."
wheel=$(ls dist/gustlab-*.whl | head -n1)
case "$wheel" in *abi3*manylinux*) ;; *) echo "not an abi3 manylinux wheel: $wheel" >&2; exit 1 ;; esac
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"${PYTHON:-python3}" -m venv --system-site-packages "$work/venv"
"$work/venv/bin/python" -m pip install -q --no-deps --force-reinstall "$wheel"
# Its dependencies: those the system already has are kept, missing ones come from PyPI.
"$work/venv/bin/python" -m pip install -q "$wheel"
cp tests/wheel_smoke.py "$work/"
(cd "$work" && "$work/venv/bin/python" wheel_smoke.py "$work/venv")
