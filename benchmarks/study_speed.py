"""Speed of the three thesis studies in the physical fidelity (30 seeds per cell, 10 s settle +
30 s measure): engine time of the physical cells' chunks, run exactly as the study runner runs
them (one Simulator call per cell, all cores). Writes benchmarks/results/study.md.

    PYTHONPATH=python python benchmarks/study_speed.py
"""

from __future__ import annotations

import os
import sys
import time
from pathlib import Path

from gustlab.study import load_study, plan_chunks
from gustlab.study.chunks import chunk_task, run_chunk

ROOT = Path(__file__).resolve().parents[1]
STUDIES = ("thesis-rotor-count", "thesis-rotor-count-500g", "thesis-tilt")


def main() -> int:
    rows = []
    total_sim = total_wall = 0.0
    total_runs = 0
    total_cpu = 0.0
    for name in STUDIES:
        study = load_study(ROOT / "studies" / f"{name}.toml")
        physical = {c.index for c in study.cells if c.labels.get("fidelity") == "physical"}
        chunks = [c for c in plan_chunks(study) if c.cell in physical]
        sim = 0.0
        crashed = 0
        t0 = time.perf_counter()
        c0 = time.process_time()
        for chunk in chunks:
            table, wall = run_chunk(chunk_task(study, chunk, threads=0))
            sim += wall
            crashed += sum(table.column("crashed").to_pylist())
        wall_all = time.perf_counter() - t0
        cpu = time.process_time() - c0
        runs = sum(c.count for c in chunks)
        steps = runs * round(study.settings.duration_s / study.base.simulation.dt_s)
        rows.append((name, len(physical), runs, sim, wall_all, cpu, steps / sim, crashed))
        total_cpu += cpu
        total_sim += sim
        total_wall += wall_all
        total_runs += runs
    lines = [
        "# Study runner speed: the three thesis studies, physical fidelity",
        "",
        f"Machine: `nproc` = {os.cpu_count()}; engine threads = all cores; Python {sys.version.split()[0]}.",
        "Each cell is one `Simulator(scenario, n=30)` call of 40 s (10 s settle + 30 s measure), RK4 at "
        "1 ms, `pid` at 500 Hz, thesis Table-1 wind; 'simulation' is the engine call + per-run "
        "summaries, 'with overhead' adds building the scenario and the Arrow table.",
        "Command: `PYTHONPATH=python python benchmarks/study_speed.py`.",
        "",
        "CPU s is the process CPU time over all threads (less sensitive to other load on the machine; "
        "on 2 idle cores the wall time is about CPU s / 2).",
        f"Load average at the start: {os.getloadavg()[0]:.2f}.",
        "",
        "| study | cells | runs | simulation s | with overhead s | CPU s | vehicle-steps/s | crashed |",
        "|---|---:|---:|---:|---:|---:|---:|---:|",
    ]
    for name, cells, runs, sim, wall, cpu, vps, crashed in rows:
        lines.append(f"| {name} | {cells} | {runs} | {sim:.2f} | {wall:.2f} | {cpu:.2f} | {vps / 1e6:.2f} M | {crashed} |")
    lines.append(f"| **all three** | | {total_runs} | **{total_sim:.2f}** | {total_wall:.2f} | {total_cpu:.2f} | | |")
    text = "\n".join(lines) + "\n"
    out = ROOT / "benchmarks" / "results" / "study.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(text, encoding="utf-8")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
