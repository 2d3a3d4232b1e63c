"""One timed run of one simulator, in its own process: `python worker.py SIM JSON_KWARGS`.
Prints one JSON line (the adapter's result) as the last line of stdout."""

from __future__ import annotations

import json
import sys
import warnings
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
warnings.filterwarnings("ignore")


def main() -> int:
    sim, kwargs = sys.argv[1], json.loads(sys.argv[2])
    if sim == "gustlab":
        from adapters.gustlab_adapter import bench as fn
    elif sim == "rotorpy":
        from adapters.rotorpy_adapter import bench_single as fn
    elif sim == "rotorpy-batched":
        from adapters.rotorpy_adapter import bench_batched as fn
    elif sim == "pyflyt":
        from adapters.pyflyt_adapter import bench as fn
    elif sim == "crazyflow":
        from adapters.crazyflow_adapter import bench as fn
    elif sim == "gustlab-env":
        from adapters.env_adapters import bench_gustlab as fn
    elif sim == "pyflyt-env":
        from adapters.env_adapters import bench_pyflyt as fn
    elif sim == "crazyflow-env":
        from adapters.env_adapters import bench_crazyflow as fn
    else:
        raise SystemExit(f"unknown simulator {sim!r}")
    out = fn(**kwargs)
    sys.stdout.flush()
    print("\n" + json.dumps(out))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
