"""A synthetic study folder that follows docs/results-contract.md (for the report tests)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

MEASURES = ("delta_att_rad_s", "delta_alt_m", "delta_pos_m")
STATS = ("mean", "median", "q1", "q3", "whisker_low", "whisker_high", "p95", "max", "rms")
ROTORS = [3, 4, 5, 6, 7, 8]
FIDELITY = ["thesis", "physical"]
CRASHED_CELLS = {(3, "thesis"): 2, (4, "physical"): 1}  # runs that crash, per cell


def make_study(folder: Path, runs_per_cell: int = 12, seed: int = 7, rotors=ROTORS, fidelity=FIDELITY,
               crashed=CRASHED_CELLS, measures=None) -> Path:
    """rotors × fidelity study: δ_pos falls strongly with rotors, δ_att and δ_alt do not depend on it."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    rows: dict[str, list] = {k: [] for k in ["cell", "run_index", "seed", "axis.rotors", "axis.fidelity",
                                             "crashed", "status", "energy_j", "hover_power_w"]}
    for m in MEASURES:
        for s in STATS:
            rows[f"{m}_{s}"] = []
    cells = []
    for c, (r, f) in enumerate((r, f) for r in rotors for f in fidelity):
        cells.append({"cell": c, "labels": {"rotors": r, "fidelity": f},
                      "overrides": {"airframe.rotors": r, "fidelity": f}})
        n_crash = crashed.get((r, f), 0)
        for i in range(runs_per_cell):
            crash = i < n_crash
            base = {"delta_att_rad_s": rng.lognormal(np.log(0.30), 0.25),
                    "delta_alt_m": rng.lognormal(np.log(0.05), 0.3),
                    "delta_pos_m": rng.lognormal(np.log(1.2 / r), 0.15)}
            rows["cell"].append(c)
            rows["run_index"].append(i)
            rows["seed"].append(1)
            rows["axis.rotors"].append(r)
            rows["axis.fidelity"].append(f)
            rows["crashed"].append(crash)
            rows["status"].append(1 if crash else 0)
            rows["energy_j"].append(1000.0 + 50 * r)
            rows["hover_power_w"].append(30.0 + r)
            for m in MEASURES:
                v = base[m] * (40.0 if crash else 1.0)  # a crashed run's δ is huge: must not enter the stats
                for s in STATS:
                    rows[f"{m}_{s}"].append(v * {"mean": 1.0, "median": 0.9, "q1": 0.6, "q3": 1.3}.get(s, 1.5))
    types = {"cell": pa.int64(), "run_index": pa.int64(), "seed": pa.int64(), "axis.rotors": pa.int64(),
             "axis.fidelity": pa.string(), "crashed": pa.bool_(), "status": pa.uint8()}
    table = pa.table({k: pa.array(v, type=types.get(k, pa.float64())) for k, v in rows.items()})
    pq.write_table(table, folder / "results.parquet")
    study = {"name": "rotors-by-fidelity", "seeds_per_cell": runs_per_cell}
    if measures is not None:
        study["measures"] = measures
    meta = {"gustlab_version": "0.1.0", "git_revision": "synthetic", "created_utc": "2026-01-01T00:00:00Z",
            "study": study,
            "axes": [{"name": "rotors", "paths": ["airframe.rotors"], "labels": list(rotors)},
                     {"name": "fidelity", "paths": ["fidelity"], "labels": list(fidelity)}],
            "cells": cells, "seeds_per_cell": runs_per_cell, "seed": 1, "protocol": "thesis",
            "window_s": [5.0, 35.0], "statistic": "mean", "timings": {"simulation_s": 1.0, "total_s": 2.0}}
    (folder / "study.json").write_text(json.dumps(meta, indent=2))
    return folder
