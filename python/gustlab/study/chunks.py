"""Chunks: a cell's runs split into engine calls of at most ``batch_size`` vehicles.

Chunk (cell k, runs a..b) is one ``Simulator(scenario_k, n=b-a+1, seed=study seed,
first_run_index=a)`` call, and one part file. :func:`run_chunk` is a pure function of a
JSON-able task dict (so it can run on a Dask worker that has only ``gustlab`` installed) and
returns the chunk's rows as a pyarrow table in the results schema.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any

import numpy as np

from ..results import MEASURES
from ..stats import STAT_NAMES
from .cells import Study

_ARROW_TYPES = {"bool": "bool_", "int": "int64", "float": "float64", "string": "string"}


@dataclass(frozen=True)
class Chunk:
    cell: int
    start: int  # first run index
    count: int

    @property
    def name(self) -> str:
        """Part file name, e.g. ``cell-0003_runs-0000-0029.parquet``."""
        return f"cell-{self.cell:04d}_runs-{self.start:04d}-{self.start + self.count - 1:04d}.parquet"


def plan_chunks(study: Study) -> list[Chunk]:
    """Every chunk of the study, in cell order then run order."""
    seeds, size = study.settings.seeds, study.settings.batch_size
    return [Chunk(c.index, a, min(size, seeds - a)) for c in study.cells for a in range(0, seeds, size)]


def axis_column(name: str) -> str:
    """Column of an axis in results.parquet: ``axis.<name>`` (docs/results-contract.md)."""
    return f"axis.{name}"


def results_schema(study: Study) -> "pyarrow.Schema":  # noqa: F821
    """Column names and types of results.parquet (and of every part)."""
    import pyarrow as pa

    fields = [pa.field("cell", pa.int64())]
    fields += [pa.field(axis_column(a.name), getattr(pa, _ARROW_TYPES[a.label_type])()) for a in study.axes]
    fields += [pa.field("seed", pa.int64()), pa.field("run_index", pa.int64()),
               pa.field("status", pa.uint8()), pa.field("crashed", pa.bool_()),
               pa.field("crash_time_s", pa.float64())]
    fields += [pa.field(f"{m}_{s}", pa.float64()) for m in MEASURES for s in STAT_NAMES]
    fields += [pa.field(c, pa.float64()) for c in ("energy_j", "mean_power_w", "hover_power_w", "mass_kg")]
    return pa.schema(fields)


def chunk_task(study: Study, chunk: Chunk, threads: int) -> dict[str, Any]:
    """The JSON-able description of a chunk that :func:`run_chunk` runs."""
    from .. import __version__

    cell = study.cells[chunk.cell]
    return {
        "gustlab_version": __version__,
        "cell": chunk.cell,
        "labels": dict(cell.labels),
        "label_types": {a.name: a.label_type for a in study.axes},
        "scenario": cell.scenario.to_dict(),
        "seed": study.settings.seed,
        "start": chunk.start,
        "count": chunk.count,
        "threads": threads,
    }


def run_chunk(task: dict[str, Any]) -> tuple["pyarrow.Table", float]:  # noqa: F821
    """Run one chunk; returns (rows as a pyarrow table, simulation wall time in s)."""
    import pyarrow as pa

    from .. import __version__
    from ..config import load_scenario
    from ..errors import SimulationError
    from ..sim import Simulator

    if task["gustlab_version"] != __version__:
        raise SimulationError(f"worker runs gustlab {__version__}, the study needs {task['gustlab_version']}")
    sc = load_scenario(task["scenario"])
    n = int(task["count"])
    t0 = time.perf_counter()
    sim = Simulator(sc, n=n, seed=int(task["seed"]), first_run_index=int(task["start"]), threads=int(task["threads"]))
    result = sim.run(sc.run.duration_s, record="measures", measure_start_s=sc.run.measure_start_s)
    wall = time.perf_counter() - t0
    per = result.per_run()
    state = sim.state
    info = sim.model_info
    status = per["status"]
    cols: dict[str, Any] = {"cell": pa.array(np.full(n, task["cell"], np.int64))}
    for name, kind in task["label_types"].items():
        cols[axis_column(name)] = pa.array([task["labels"][name]] * n, type=getattr(pa, _ARROW_TYPES[kind])())
    cols["seed"] = pa.array(np.full(n, task["seed"], np.int64))
    cols["run_index"] = pa.array(per["run_index"].astype(np.int64))
    cols["status"] = pa.array(status.astype(np.uint8), type=pa.uint8())  # 0 ok, 1 crashed, 2 diverged
    cols["crashed"] = pa.array(per["crashed"].astype(bool))
    cols["crash_time_s"] = pa.array(np.where(status != 0, np.asarray(state["status_time_s"], float), np.nan))
    for m in MEASURES:
        for s in STAT_NAMES:
            cols[f"{m}_{s}"] = pa.array(np.asarray(per[f"{m}_{s}"], np.float64))
    energy = np.asarray(per["energy_j"], np.float64)
    cols["energy_j"] = pa.array(energy)
    cols["mean_power_w"] = pa.array(energy / sc.run.duration_s)
    cols["hover_power_w"] = pa.array(np.full(n, float(info["hover_power_w"])))
    cols["mass_kg"] = pa.array(np.full(n, float(info["mass_kg"])))
    return pa.table(cols), wall
