"""``gustlab bench``: engine throughput as called from Python, and start-up times.

Scenario (issue "Engine"): the physical F450 quadrotor, RK4 at 1 kHz, the `pid` controller at
500 Hz, Dryden turbulence + the thesis Table-1 wind, hovering at 15 m. Each figure is the median
of several repetitions; results go to ``bench.md`` and ``bench.json`` in the output folder.
"""

from __future__ import annotations

import datetime as _dt
import os
import platform
import statistics
import subprocess
import sys
import time
from pathlib import Path
from typing import Any

from .output import write_json
from .sim import Simulator


def bench_scenario():
    """The benchmark scenario: f450, hovering at 15 m in Dryden + thesis wind."""
    from .config import load_preset

    return load_preset("f450").with_updates({
        "initial": {"position_m": [0.0, 0.0, 15.0], "rotors_at_hover": True},
        "control": {"controller": "pid", "rate_hz": 500.0, "setpoint_position_m": [0.0, 0.0, 15.0]},
        "simulation": {"dt_s": 0.001, "integrator": "rk4"},
        "wind": [
            {"type": "dryden", "wind_speed_20ft_mps": 5.0, "direction_deg": 0.0, "altitude_m": -1.0,
             "min_airspeed_mps": 1.0},
            {"type": "thesis", "direction_deg": 45.0, "intensity": 1.2, "direction_fluctuation": 1.0,
             "intensity_fluctuation": 1.0, "speed_per_intensity_mps": 5.0, "noise_rate_per_s": 0.1},
        ],
    })


def _median_rate(n: int, steps: int, reps: int, threads: int = 0) -> dict[str, float]:
    sim = Simulator(bench_scenario(), n=n, threads=threads)
    sim.step(min(steps, 1000))  # warm-up (caches, thread pool)
    rates = []
    for _ in range(reps):
        t0 = time.perf_counter()
        sim.step(steps)
        rates.append(n * steps / (time.perf_counter() - t0))
    crashed = int((sim.state["status"] != 0).sum())
    return {"vehicles": n, "steps": steps, "reps": reps, "median_vehicle_steps_per_s": statistics.median(rates),
            "min": min(rates), "max": max(rates), "crashed": crashed}


def _median_wall(cmd: list[str], reps: int) -> float:
    times = []
    for _ in range(reps):
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def _machine() -> dict[str, Any]:
    cpu = "unknown"
    try:
        for line in Path("/proc/cpuinfo").read_text().splitlines():
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return {"cpu": cpu, "cores": os.cpu_count(), "python": platform.python_version(), "platform": platform.platform()}


def _git_revision() -> str:
    try:
        return subprocess.run(["git", "rev-parse", "--short", "HEAD"], capture_output=True, text=True,
                              check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def run_benchmarks(out_dir: Path, quick: bool = False) -> dict[str, Any]:
    reps = 3 if quick else 5
    single_steps = 100_000 if quick else 1_000_000
    results: dict[str, Any] = {
        "date": _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds"),
        "machine": _machine(),
        "git_revision": _git_revision(),
        "scenario": "f450 physical quadrotor, RK4 1 kHz, pid 500 Hz, Dryden + thesis Table-1 wind, hover at 15 m",
    }
    print("single vehicle, one call for many steps …", flush=True)
    results["single_vehicle"] = _median_rate(1, single_steps, reps)
    batches = []
    for n, steps in ([(100, 2000), (1000, 500), (10_000, 100)] if quick else [(100, 10_000), (1000, 2000), (10_000, 500)]):
        print(f"N = {n} …", flush=True)
        batches.append(_median_rate(n, steps, reps))
    results["batches"] = batches
    print("start-up times …", flush=True)
    results["import_gustlab_s"] = _median_wall([sys.executable, "-c", "import gustlab"], reps)
    results["fly_startup_s"] = _median_wall(
        [sys.executable, "-m", "gustlab", "fly", "--preset", "thesis-quad", "--seconds", "0.01"], reps)

    out_dir.mkdir(parents=True, exist_ok=True)
    write_json(out_dir / "bench.json", results)
    lines = [
        "# gustlab engine benchmark (`gustlab bench`)", "",
        f"- date: {results['date']}",
        f"- machine: {results['machine']['cpu']}, {results['machine']['cores']} cores, Python {results['machine']['python']}",
        f"- git revision: {results['git_revision']}",
        f"- scenario: {results['scenario']}",
        f"- each figure: median of {reps} repetitions, release build, driven from Python (GIL released in the core)", "",
        "| case | vehicles | steps per call | vehicle-steps/s (median) | min | max |",
        "|---|---:|---:|---:|---:|---:|",
    ]
    s = results["single_vehicle"]
    lines.append(f"| one vehicle | 1 | {s['steps']:,} | {s['median_vehicle_steps_per_s']:,.0f} | {s['min']:,.0f} | {s['max']:,.0f} |")
    for b in batches:
        lines.append(f"| batch | {b['vehicles']:,} | {b['steps']:,} | {b['median_vehicle_steps_per_s']:,.0f} | "
                     f"{b['min']:,.0f} | {b['max']:,.0f} |")
    lines += ["", f"- `import gustlab`: {results['import_gustlab_s'] * 1000:.0f} ms (median wall, fresh interpreter)",
              f"- `gustlab fly --preset thesis-quad --seconds 0.01`: {results['fly_startup_s'] * 1000:.0f} ms (median wall)", ""]
    (out_dir / "bench.md").write_text("\n".join(lines), encoding="utf-8")
    print("\n".join(lines))
    return results
