"""The distributed executor against a real distributed.LocalCluster (separate worker processes):
results are bit-identical to a local run with the same seeds."""

from __future__ import annotations

import os
from pathlib import Path

import dask
import pyarrow.parquet as pq
import pytest
from distributed import Client, LocalCluster

from gustlab.errors import ConfigError
from gustlab.study import load_study, run_study
from test_study_run import assert_tables_identical, write_study

ROOT = Path(__file__).resolve().parents[2]


def _probe() -> tuple[int, str]:
    import gustlab

    return os.getpid(), gustlab.__file__


@pytest.fixture(scope="module")
def cluster():
    # The workers inherit the environment: make them import this worktree's gustlab.
    old = os.environ.get("PYTHONPATH")
    os.environ["PYTHONPATH"] = str(ROOT / "python") + (os.pathsep + old if old else "")
    try:
        with LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None) as c:
            yield c
    finally:
        if old is None:
            os.environ.pop("PYTHONPATH", None)
        else:
            os.environ["PYTHONPATH"] = old


def test_workers_are_separate_processes_importing_this_worktree(cluster):
    with Client(cluster.scheduler_address) as client:
        probes = client.run(_probe)
    assert len(probes) == 2
    pids = {pid for pid, _ in probes.values()}
    assert len(pids) == 2 and os.getpid() not in pids
    assert all(Path(f).resolve().is_relative_to(ROOT / "python") for _, f in probes.values())


def test_dask_results_are_bit_identical_to_a_local_run(cluster, tmp_path):
    study = load_study(write_study(tmp_path, seeds=5, settle=1.0, measure=2.0, batch=2))  # 12 chunks over 2 workers
    run_study(study, tmp_path / "local", progress=False)
    outcome = run_study(study, tmp_path / "dask", scheduler=cluster.scheduler_address, progress=False)
    assert outcome.runs_run == 20
    assert outcome.meta["sessions"][-1]["executor"]["kind"] == "dask"
    assert_tables_identical(pq.read_table(tmp_path / "dask" / "results.parquet"),
                            pq.read_table(tmp_path / "local" / "results.parquet"))
    parts = sorted(p.name for p in (tmp_path / "dask" / "parts").glob("*.parquet"))
    assert parts == sorted(p.name for p in (tmp_path / "local" / "parts").glob("*.parquet"))


def test_dask_resumes_a_local_partial_run(cluster, tmp_path):
    study = load_study(write_study(tmp_path, seeds=4, batch=2))
    run_study(study, tmp_path / "ref", progress=False)
    run_study(study, tmp_path / "mixed", progress=False)
    for p in sorted((tmp_path / "mixed" / "parts").glob("*.parquet"))[::2]:
        p.unlink()  # as if interrupted: half the parts missing
    (tmp_path / "mixed" / "results.parquet").unlink()
    outcome = run_study(study, tmp_path / "mixed", scheduler=cluster.scheduler_address, progress=False)
    assert outcome.runs_run == 8
    assert_tables_identical(pq.read_table(tmp_path / "mixed" / "results.parquet"),
                            pq.read_table(tmp_path / "ref" / "results.parquet"))


def test_unreachable_scheduler_is_a_clear_error(tmp_path):
    study = load_study(write_study(tmp_path, seeds=1))
    with dask.config.set({"distributed.comm.timeouts.connect": "2s"}), pytest.raises(ConfigError) as info:
        run_study(study, tmp_path / "o", scheduler="tcp://127.0.0.1:1", progress=False)
    assert info.value.field == "--scheduler" and "cannot connect" in str(info.value)
