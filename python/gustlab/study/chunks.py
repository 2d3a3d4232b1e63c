"""Chunks: a cell's runs split into engine calls of at most ``batch_size`` vehicles.

Chunk (cell k, runs a..b) is one ``Simulator(scenario_k, n=b-a+1, seed=study seed,
first_run_index=a)`` call, and one part file. :func:`run_chunk` is a pure function of a
JSON-able task dict (so it can run on a Dask worker that has only ``gustlab`` installed) and
returns the chunk's rows as a pyarrow table in the results schema.
"""

from __future__ import annotations

import time
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

import numpy as np

from .cells import Study
from .flight_rows import fly, measure_columns, windless

if TYPE_CHECKING:
    import pyarrow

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


def results_schema(study: Study) -> pyarrow.Schema:
    """Column names and types of results.parquet (and of every part)."""
    import pyarrow as pa

    st = study.settings
    fields = [pa.field("cell", pa.int64())]
    fields += [pa.field(axis_column(a.name), getattr(pa, _ARROW_TYPES[a.label_type])()) for a in study.axes]
    fields += [pa.field("seed", pa.int64()), pa.field("run_index", pa.int64()),
               pa.field("status", pa.uint8()), pa.field("crashed", pa.bool_()),
               pa.field("crash_time_s", pa.float64())]
    kinds = {"float": pa.float64(), "bool": pa.bool_(), "int": pa.int64()}
    fields += [pa.field(name, kinds[kind]) for name, kind in
               measure_columns(bool(st.event_metrics), study.sine is not None, st.baseline)]
    fields += [pa.field(c, pa.float64()) for c in ("energy_j", "mean_power_w", "hover_power_w", "mass_kg",
                                                   "station_radius_m")]
    return pa.schema(fields)


def cell_seed(study: Study, cell: int) -> int:
    """The seed of a cell's runs: the study seed (paired design: common random numbers across
    cells) or seed + cell index (independent design)."""
    s = study.settings
    return s.seed + (cell if s.design == "independent" else 0)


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
        "seed": cell_seed(study, chunk.cell),
        "options": cell.options,
        "baseline": study.settings.baseline,
        "start": chunk.start,
        "count": chunk.count,
        "threads": threads,
    }


def run_chunk(task: dict[str, Any]) -> tuple[pyarrow.Table, float]:
    """Run one chunk; returns (rows as a pyarrow table, simulation wall time in s)."""
    import pyarrow as pa

    from .. import __version__
    from ..config import load_scenario
    from ..errors import SimulationError

    if task["gustlab_version"] != __version__:
        raise SimulationError(f"worker runs gustlab {__version__}, the study needs {task['gustlab_version']}")
    sc = load_scenario(task["scenario"])
    n = int(task["count"])
    opts = task["options"]
    t0 = time.perf_counter()
    per, info = fly(sc, n, int(task["seed"]), int(task["start"]), int(task["threads"]), opts)
    if task["baseline"]:
        calm, _ = fly(load_scenario(windless(task["scenario"])), 1, int(task["seed"]), int(task["start"]),
                      int(task["threads"]), {**opts, "events": False, "sine": False})
        # the controller's own settling shows in the windless flight, undisturbed by slow wind
        per["settled"] = np.full(n, bool(calm["settled"][0]))
    wall = time.perf_counter() - t0
    cols: dict[str, Any] = {"cell": pa.array(np.full(n, task["cell"], np.int64))}
    for name, kind in task["label_types"].items():
        cols[axis_column(name)] = pa.array([task["labels"][name]] * n, type=getattr(pa, _ARROW_TYPES[kind])())
    cols["seed"] = pa.array(np.full(n, task["seed"], np.int64))
    cols["run_index"] = pa.array(np.arange(int(task["start"]), int(task["start"]) + n, dtype=np.int64))
    cols["status"] = pa.array(per["status"].astype(np.uint8), type=pa.uint8())  # see flight_metrics.STATUS_NAMES
    cols["crashed"] = pa.array(per["crashed"].astype(bool))
    cols["crash_time_s"] = pa.array(per["crash_time_s"])
    for name, kind in measure_columns(bool(opts["events"]), bool(opts["sine"]), bool(task["baseline"])):
        if name.startswith("baseline_"):
            value = calm[name[len("baseline_"):]][0]
            cols[name] = pa.array(np.full(n, value, np.int64 if kind == "int" else np.float64))
        else:
            cols[name] = pa.array(np.asarray(per[name], bool if kind == "bool" else np.float64))
    energy = np.asarray(per["energy_j"], np.float64)
    cols["energy_j"] = pa.array(energy)
    cols["mean_power_w"] = pa.array(energy / sc.run.duration_s)
    cols["hover_power_w"] = pa.array(np.full(n, float(info["hover_power_w"])))
    cols["mass_kg"] = pa.array(np.full(n, float(info["mass_kg"])))
    cols["station_radius_m"] = pa.array(np.full(n, float(opts["station_radius_m"])))
    return pa.table(cols), wall
