#!/usr/bin/env bash
# gustlab vs peer simulators, one command:
#   bash benchmarks/peers/run.sh [--reps 5] [--quick]
# 1. makes benchmarks/peers/.venv (RotorPy[batched], PyFlyt, gustlab) and .venv-cf (crazyflow,
#    gustlab), pinned versions, gustlab built from this repository (skipped when they exist;
#    PEERS_REINSTALL=1 rebuilds gustlab and reinstalls);
# 2. runs bench_peers.py, which writes benchmarks/results/peers.md.
set -euo pipefail
HERE="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
if [[ "${PEERS_REINSTALL:-0}" == 1 || ! -x "$HERE/.venv/bin/python" || ! -x "$HERE/.venv-cf/bin/python" ]]; then
  bash "$HERE/setup_envs.sh"
fi
exec "$HERE/.venv/bin/python" "$HERE/bench_peers.py" "$@"
