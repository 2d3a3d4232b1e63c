#!/usr/bin/env bash
# Creates the peers' virtual environments (gitignored) and installs pinned peer versions plus
# gustlab built from this repository. Idempotent: an existing environment is reused.
#
#   .venv      rotorpy[batched] 3.0.0 (pulls torch), PyFlyt 0.29.0 (needs numpy < 2), gustlab
#   .venv-cf   crazyflow 0.4.0 (JAX; needs numpy >= 2, so it cannot share .venv with PyFlyt), gustlab
#
# gym-pybullet-drones is not on PyPI; setup records the failed attempt in .install-gym-pybullet-drones.log.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
ROOT="$(cd "$HERE/../.." && pwd)"
PY="${PYTHON:-python3}"
cd "$HERE"

# gustlab from the repository: one wheel (Rust engine in release mode, maturin), installed in both.
if [[ -z "${GUSTLAB_WHEEL:-}" ]]; then
  rm -rf .wheel && mkdir -p .wheel
  "$PY" -m pip wheel --no-deps "$ROOT" -w .wheel
  GUSTLAB_WHEEL="$(ls .wheel/gustlab-*.whl | head -1)"
fi

if [[ ! -x .venv/bin/python ]]; then "$PY" -m venv .venv; fi
.venv/bin/pip install "rotorpy[batched]==3.0.0" "pyflyt==0.29.0" "numpy<2"
.venv/bin/pip install --force-reinstall --no-deps "$GUSTLAB_WHEEL"
.venv/bin/pip install "$GUSTLAB_WHEEL"   # its dependencies, resolved against the pins above

if [[ ! -x .venv-cf/bin/python ]]; then "$PY" -m venv .venv-cf; fi
.venv-cf/bin/pip install "crazyflow==0.4.0"
.venv-cf/bin/pip install --force-reinstall --no-deps "$GUSTLAB_WHEEL"
.venv-cf/bin/pip install "$GUSTLAB_WHEEL"

# gym-pybullet-drones: tried, expected to fail (not published on PyPI).
if .venv/bin/pip install --dry-run gym-pybullet-drones > .install-gym-pybullet-drones.log 2>&1; then
  echo "gym-pybullet-drones resolves on PyPI (not benchmarked by this harness)" >> .install-gym-pybullet-drones.log
fi
.venv/bin/pip check || true
.venv-cf/bin/pip check || true
