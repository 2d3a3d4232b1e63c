#!/usr/bin/env bash
# Physics cross-check against RotorPy (not part of the default test suite).
# Sets up the peers' environments if needed, then writes benchmarks/results/crosscheck_rotorpy.md.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
[[ -x "$HERE/.venv/bin/python" ]] || bash "$HERE/setup_envs.sh"
exec "$HERE/.venv/bin/python" "$HERE/crosscheck_rotorpy.py" "$@"
