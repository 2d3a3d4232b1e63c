"""Synthetic study folders that follow docs/results-contract.md (for the report tests)."""

from __future__ import annotations

import itertools
import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq

MEASURES = ("delta_att_rad_s", "delta_alt_m", "delta_pos_m")
STATS = ("mean", "median", "q1", "q3", "whisker_low", "whisker_high", "p95", "max", "rms")
ROTORS = [3, 4, 5, 6, 7, 8]
FIDELITY = ["thesis", "physical"]
CRASHED_CELLS = {(3, "thesis"): 2, (4, "physical"): 1}  # crashed runs per (rotors, fidelity) cell
_STAT_FACTOR = {"mean": 1.0, "median": 0.9, "q1": 0.6, "q3": 1.3, "whisker_low": 0.2}


def default_deltas(labels: dict[str, Any], rng: np.random.Generator) -> dict[str, float]:
    """δ_pos falls strongly with the rotor count; δ_att and δ_alt do not depend on any axis."""
    r = labels.get("rotors", 4)
    return {"delta_att_rad_s": rng.lognormal(np.log(0.30), 0.25),
            "delta_alt_m": rng.lognormal(np.log(0.05), 0.3),
            "delta_pos_m": rng.lognormal(np.log(1.2 / r), 0.15)}


def write_study(folder: Path, axes: dict[str, list], runs_per_cell: int = 12, seed: int = 7,
                deltas: Callable[[dict, np.random.Generator], dict[str, float]] = default_deltas,
                crashes: Callable[[dict, int], bool] = lambda labels, i: False,
                study: dict | None = None, statistic: str = "mean") -> Path:
    """Write DIR/study.json and DIR/results.parquet for the Cartesian product of ``axes``."""
    rng = np.random.default_rng(seed)
    folder.mkdir(parents=True, exist_ok=True)
    names = list(axes)
    rows: dict[str, list] = {k: [] for k in ["cell", "run_index", "seed", *[f"axis.{n}" for n in names],
                                             "crashed", "status", "energy_j", "hover_power_w"]}
    for m in MEASURES:
        for s in STATS:
            rows[f"{m}_{s}"] = []
    cells = []
    for c, combo in enumerate(itertools.product(*axes.values())):
        labels = dict(zip(names, combo))
        cells.append({"cell": c, "labels": labels, "overrides": {}})
        for i in range(runs_per_cell):
            crash = crashes(labels, i)
            base = deltas(labels, rng)
            rows["cell"].append(c)
            rows["run_index"].append(i)
            rows["seed"].append(1)
            for n in names:
                rows[f"axis.{n}"].append(labels[n])
            rows["crashed"].append(crash)
            rows["status"].append(1 if crash else 0)
            rows["energy_j"].append(1000.0)
            rows["hover_power_w"].append(30.0)
            for m in MEASURES:
                v = base[m] * (40.0 if crash else 1.0)  # a crashed run's δ is huge: must stay out of the stats
                for s in STATS:
                    rows[f"{m}_{s}"].append(v * _STAT_FACTOR.get(s, 1.5))
    types = {"cell": pa.int64(), "run_index": pa.int64(), "seed": pa.int64(), "crashed": pa.bool_(),
             "status": pa.uint8()}
    table = pa.table({k: pa.array(v, type=types.get(k, None if k.startswith("axis.") else pa.float64()))
                      for k, v in rows.items()})
    pq.write_table(table, folder / "results.parquet")
    meta = {"gustlab_version": "0.1.0", "git_revision": "synthetic", "created_utc": "2026-01-01T00:00:00Z",
            "study": {"name": folder.name, **(study or {})},
            "axes": [{"name": n, "paths": [f"x.{n}"], "labels": list(v)} for n, v in axes.items()],
            "cells": cells, "seeds_per_cell": runs_per_cell, "seed": 1, "protocol": "thesis",
            "window_s": [5.0, 35.0], "statistic": statistic, "timings": {"simulation_s": 1.0, "total_s": 2.0}}
    (folder / "study.json").write_text(json.dumps(meta, indent=2))
    return folder


def make_study(folder: Path, runs_per_cell: int = 12, seed: int = 7, rotors=ROTORS, fidelity=FIDELITY,
               crashed=CRASHED_CELLS, **kw) -> Path:
    """The rotors × fidelity study of the tests, with a few crashed runs (see CRASHED_CELLS)."""
    return write_study(folder, {"rotors": list(rotors), "fidelity": list(fidelity)}, runs_per_cell, seed,
                       crashes=lambda lab, i: i < crashed.get((lab["rotors"], lab["fidelity"]), 0), **kw)
