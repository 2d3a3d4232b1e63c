"""Running a study: plan chunks, skip the ones already on disk, run the rest (locally or on Dask),
write each part as it completes, then results.parquet and study.json.

Interrupting (Ctrl-C, a killed process) keeps every completed chunk; running again resumes.
"""

from __future__ import annotations

import datetime as _dt
import subprocess
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from .cells import Study
from .chunks import chunk_task, plan_chunks, results_schema
from .flight_metrics import STATUS_NAMES
from .store import StudyStore

FORMAT = "gustlab-study/1"


@dataclass
class StudyOutcome:
    out_dir: Path
    runs_total: int
    runs_run: int  # in this session (the rest were on disk)
    crashed: int
    timings: dict[str, float | None]
    meta: dict[str, Any]


def _now() -> str:
    return _dt.datetime.now(_dt.UTC).isoformat(timespec="seconds")


def git_revision() -> tuple[str | None, bool | None]:
    """(commit, dirty) of the repository gustlab is imported from, if it is a git checkout."""
    here = Path(__file__).resolve().parent
    try:
        rev = subprocess.run(["git", "-C", str(here), "rev-parse", "HEAD"], capture_output=True, text=True,
                             timeout=5, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", str(here), "status", "--porcelain", "--untracked-files=no"],
                               capture_output=True, text=True, timeout=5, check=True).stdout.strip() != ""
        return rev or None, dirty
    except (OSError, subprocess.SubprocessError):
        return None, None


def _progress(total: int, initial: int, enabled: bool):
    from tqdm import tqdm

    return tqdm(total=total, initial=initial, unit="run", desc="study", disable=not enabled,
                file=sys.stderr, dynamic_ncols=True, smoothing=0.1)


def run_study(study: Study, out_dir: str | Path, *, workers: int | None = None, scheduler: str | None = None,
              progress: bool = True, validate_s: float = 0.0, study_file: str | None = None) -> StudyOutcome:
    """Run every cell × seed of ``study`` into ``out_dir`` (resuming what is there).

    ``workers``: engine threads per chunk (0 = all cores; default 0 locally, 1 per Dask task).
    ``scheduler``: a Dask scheduler address (``tcp://host:port``) to run the chunks on.
    """
    from .. import __version__

    t_start = time.perf_counter()
    started = _now()
    store = StudyStore(out_dir)
    done = store.open(study)
    chunks = plan_chunks(study)
    todo = [c for c in chunks if c.name not in done]
    threads = (0 if scheduler is None else 1) if workers is None else workers
    executor = {"kind": "local", "threads": threads} if scheduler is None else \
        {"kind": "dask", "scheduler": scheduler, "threads_per_task": threads}
    rev, dirty = git_revision()
    old = store.read_meta() or {}
    sessions = list(old.get("sessions", []))
    session: dict[str, Any] = {"started_at": started, "executor": executor, "runs_on_disk": sum(
        c.count for c in chunks if c.name in done), "runs_to_run": sum(c.count for c in todo)}
    if store.rejected:  # damaged or misplaced parts found on resume (removed, run again)
        session["parts_rejected"] = list(store.rejected)
    schema = results_schema(study)
    resolved = study.to_dict()
    meta: dict[str, Any] = {
        "format": FORMAT,
        "name": study.settings.name,
        "description": study.settings.description,
        "sources": list(study.settings.sources),
        "study_file": study_file,
        "gustlab_version": __version__,
        "git_revision": rev,
        "git_dirty": dirty,
        "created_utc": old.get("created_utc", started),
        "study": {k: v for k, v in resolved.items() if k != "cells"},
        "axes": resolved["axes"],
        "cells": resolved["cells"],
        "seeds_per_cell": study.settings.seeds,
        "seed": study.settings.seed,
        "protocol": study.settings.protocol,
        "window_s": list(study.window_s),
        "duration_s": study.settings.duration_s,
        "statistic": study.settings.statistic,
        "measures": list(study.settings.measures),
        "design": study.settings.design,  # "paired": cells share common random numbers (the report pairs runs)
        "status_names": {str(k): v for k, v in STATUS_NAMES.items()},
        "status": "running",
        "runs_total": study.n_runs,
        "runs_done": session["runs_on_disk"],
        "fingerprint": study.fingerprint,
        "fingerprint_inputs": study.fingerprint_inputs(),
        "columns": [{"name": f.name, "type": str(f.type)} for f in schema],
        "results": "results.parquet",
        "timings": old.get("timings", {}),
        "sessions": sessions + [session],
    }
    store.write_meta(meta)

    tasks = [(c, chunk_task(study, c, threads)) for c in todo]
    if scheduler is None:
        from .local import run_local

        stream = run_local(tasks)
    else:
        from .dask_executor import run_dask

        stream = run_dask(tasks, scheduler, key_prefix=f"gustlab-study-{study.fingerprint[:12]}")
    sim_s = 0.0
    runs_run = 0
    t_run = time.perf_counter()
    bar = _progress(study.n_runs, session["runs_on_disk"], progress)
    status = "failed"
    try:
        for chunk, table, wall in stream:
            store.write_part(chunk, table)
            sim_s += wall
            runs_run += chunk.count
            bar.update(chunk.count)
        status = "complete"
    except KeyboardInterrupt:
        status = "interrupted"
        raise
    finally:
        bar.close()
        run_wall = time.perf_counter() - t_run
        session.update(runs_run=runs_run, simulate_s=sim_s, run_wall_s=run_wall)
        if status != "complete":
            session.update(finished_at=_now(), status=status)
            meta.update(status=status, runs_done=session["runs_on_disk"] + runs_run)
            store.write_meta(meta)

    t_cat = time.perf_counter()
    table = store.finalize(study, chunks)
    concat_s = time.perf_counter() - t_cat
    crashed_col = table.column("crashed").to_pylist()
    cells_col = table.column("cell").to_pylist()
    per_cell = {c.index: 0 for c in study.cells}
    for cell, crashed in zip(cells_col, crashed_col):
        per_cell[cell] += bool(crashed)
    steps = sum(c.count for c in todo) * round(study.settings.duration_s / study.base.simulation.dt_s)
    total = time.perf_counter() - t_start + validate_s
    timings = {
        # simulation_s, total_s: cumulative over every session that contributed rows (a resumed
        # study sums its sessions); this_session_*: this invocation only.
        "simulation_s": sim_s + sum(float(x.get("simulate_s", 0.0)) for x in sessions),
        "total_s": total + sum(float(x.get("total_s", x.get("run_wall_s", 0.0))) for x in sessions),
        "this_session_simulation_s": sim_s,
        "this_session_total_s": total,
        "validate_s": validate_s,
        "run_wall_s": run_wall,
        "concat_s": concat_s,
        "runs_per_s": runs_run / run_wall if run_wall > 0 else None,
        "vehicle_steps_per_s": steps / sim_s if sim_s > 0 else None,
    }
    session.update(finished_at=_now(), status="complete", total_s=total)
    meta.update(status="complete", runs_done=study.n_runs, crashed=sum(per_cell.values()),
                crashed_by_cell={str(k): v for k, v in per_cell.items()}, timings=timings,
                finished_at=session["finished_at"])
    store.write_meta(meta)
    return StudyOutcome(Path(out_dir), study.n_runs, runs_run, sum(per_cell.values()), timings, meta)
