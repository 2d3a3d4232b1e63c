"""Running studies: one row per run, crashes recorded, resume after Ctrl-C or SIGKILL without
duplicating, losing or corrupting a row, and refusal to mix a changed study into old results."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pyarrow as pa
import pyarrow.parquet as pq
import pytest

from gustlab import Simulator
from gustlab.errors import ConfigError
from gustlab.study import load_study, run_study, study_from_dict

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}

SMALL = """
[study]
name = "small"
base = "thesis-quad"
seed = 7
seeds = {seeds}
settle_s = {settle}
measure_s = {measure}
batch_size = {batch}

[[axis]]
path = "airframe.tilt_deg"
values = [0, 20]

[[axis]]
name = "fidelity"
zip = [
  {{ path = "fidelity", values = ["thesis", "physical"] }},
  {{ path = "control.controller", values = ["thesis-pid", "pid"] }},
  {{ path = "control.rate_hz", values = [50, 500] }},
]
"""


def write_study(tmp: Path, seeds=3, settle=1.0, measure=1.0, batch=2, name="study.toml") -> Path:
    f = tmp / name
    f.write_text(SMALL.format(seeds=seeds, settle=settle, measure=measure, batch=batch), encoding="utf-8")
    return f


def assert_tables_identical(a: pa.Table, b: pa.Table) -> None:
    """Same columns, types and values; float columns compared bit for bit (NaN included)."""
    assert a.schema == b.schema
    assert a.num_rows == b.num_rows
    for name in a.column_names:
        x, y = a.column(name).to_numpy(zero_copy_only=False), b.column(name).to_numpy(zero_copy_only=False)
        if x.dtype.kind == "f":
            assert np.array_equal(x.view(np.uint64), y.view(np.uint64)), name
        else:
            assert list(x) == list(y), name


def test_results_have_one_row_per_run_in_the_contract_schema(tmp_path):
    study = load_study(write_study(tmp_path))
    out = run_study(study, tmp_path / "out", progress=False)
    t = pq.read_table(tmp_path / "out" / "results.parquet")
    assert t.num_rows == 12 == out.runs_total
    assert t.column_names[:6] == ["cell", "axis.tilt_deg", "axis.fidelity", "seed", "run_index", "status"]
    assert str(t.schema.field("status").type) == "uint8" and str(t.schema.field("crashed").type) == "bool"
    for m in ("delta_att_rad_s", "delta_alt_m", "delta_pos_m"):
        for s in ("mean", "median", "q1", "q3", "whisker_low", "whisker_high", "p95", "max", "rms"):
            assert str(t.schema.field(f"{m}_{s}").type) == "double"
    rows = t.to_pylist()
    assert [(r["cell"], r["run_index"]) for r in rows] == [(c, i) for c in range(4) for i in range(3)]
    assert {r["seed"] for r in rows} == {7}
    assert [r["axis.fidelity"] for r in rows[::3]] == ["thesis", "physical", "thesis", "physical"]
    meta = json.loads((tmp_path / "out" / "study.json").read_text())
    for key in ("gustlab_version", "git_revision", "created_utc", "study", "axes", "cells", "seeds_per_cell",
                "seed", "protocol", "window_s", "statistic", "timings"):
        assert key in meta, key
    assert meta["status"] == "complete" and meta["window_s"] == [1.0, 2.0] and meta["seeds_per_cell"] == 3
    cell3 = dict(meta["cells"][3])
    options = cell3.pop("options")
    assert cell3 == {"cell": 3, "labels": {"tilt_deg": 20, "fidelity": "physical"},
                     "overrides": {"airframe.tilt_deg": 20, "fidelity": "physical",
                                   "control.controller": "pid", "control.rate_hz": 500}}
    assert options["window_s"] == [1.0, 2.0] and options["station_radius_m"] == 3.0  # 20 × 0.15 m arms
    assert meta["design"] == "paired"
    assert meta["axes"][1]["paths"] == ["fidelity", "control.controller", "control.rate_hz"]
    assert meta["timings"]["simulation_s"] > 0 and meta["timings"]["total_s"] >= meta["timings"]["simulation_s"]


def test_a_row_equals_a_direct_simulator_run_of_that_cell_and_run_index(tmp_path):
    study = load_study(write_study(tmp_path))
    run_study(study, tmp_path / "out", progress=False)
    t = pq.read_table(tmp_path / "out" / "results.parquet").to_pylist()
    cell = study.cells[3]
    sim = Simulator(cell.scenario, n=1, seed=7, first_run_index=2)
    per = sim.run(2.0, record="measures", measure_start_s=1.0).per_run()
    row = next(r for r in t if r["cell"] == 3 and r["run_index"] == 2)
    for k in ("delta_att_rad_s_mean", "delta_alt_m_p95", "delta_pos_m_rms", "energy_j"):
        assert row[k] == per[k][0], k  # batching is bit-identical to a single vehicle


def test_same_run_index_shares_its_wind_across_cells_and_differs_between_runs(tmp_path):
    study = study_from_dict({"study": {"base": "thesis-quad", "seeds": 2, "settle_s": 0.5, "measure_s": 0.5},
                             "axis": [{"path": "airframe.payload_kg", "values": [0.0, 0.0001]}]})
    run_study(study, tmp_path / "o", progress=False)
    t = pq.read_table(tmp_path / "o" / "results.parquet").to_pylist()
    pos = {(r["cell"], r["run_index"]): r["delta_pos_m_mean"] for r in t}
    assert pos[(0, 0)] != pos[(0, 1)]
    assert abs(pos[(0, 0)] - pos[(1, 0)]) < 1e-3 * max(abs(pos[(0, 0)]), 1e-9) + 1e-9


def test_crashing_vehicles_are_recorded_and_counted_not_dropped(tmp_path):
    # without the altitude loop (stick thrust 0) the vehicle falls from 15 m and hits the ground at ~17 m/s
    study = study_from_dict({"study": {"base": "thesis-quad", "seeds": 3, "protocol": "clean", "settle_s": 0.5,
                                       "measure_s": 4.0},
                             "axis": [{"name": "hold", "zip": [
                                 {"path": "control.keep_altitude", "values": [True, False]},
                                 {"path": "control.keep_position", "values": [True, False]}]}]})
    out = run_study(study, tmp_path / "o", progress=False)
    t = pq.read_table(tmp_path / "o" / "results.parquet")
    assert t.num_rows == 6
    crashed = t.column("crashed").to_pylist()
    assert crashed[:3] == [False] * 3 and all(crashed[3:]), crashed
    assert set(t.column("status").to_pylist()[3:]) <= {1, 2}
    assert all(1.5 < x < 2.5 for x in t.column("crash_time_s").to_numpy()[3:])
    assert all(np.isfinite(t.column("delta_alt_m_mean").to_numpy()))
    meta = json.loads((tmp_path / "o" / "study.json").read_text())
    assert out.crashed == meta["crashed"] == 3 and meta["crashed_by_cell"] == {"0": 0, "1": 3}
    assert t.column("axis.hold").to_pylist() == [True] * 3 + [False] * 3


def test_rerun_of_a_complete_study_runs_nothing_and_keeps_the_table(tmp_path):
    study = load_study(write_study(tmp_path))
    run_study(study, tmp_path / "o", progress=False)
    before = pq.read_table(tmp_path / "o" / "results.parquet")
    again = run_study(study, tmp_path / "o", progress=False)
    assert again.runs_run == 0
    assert_tables_identical(before, pq.read_table(tmp_path / "o" / "results.parquet"))
    assert len(json.loads((tmp_path / "o" / "study.json").read_text())["sessions"]) == 2


def test_a_changed_study_is_refused_instead_of_mixing_results(tmp_path):
    f = write_study(tmp_path)
    run_study(load_study(f), tmp_path / "o", progress=False)
    changed = write_study(tmp_path, seeds=4, name="changed.toml")
    with pytest.raises(ConfigError) as info:
        run_study(load_study(changed), tmp_path / "o", progress=False)
    assert "different study" in str(info.value) and "seeds" in str(info.value)
    r = subprocess.run([sys.executable, "-m", "gustlab", "study", str(changed), "--out", str(tmp_path / "o"),
                        "--no-report"], env=ENV, capture_output=True, text=True, timeout=120)
    assert r.returncode == 2 and "refusing to mix" in r.stderr


def _start(study: Path, out: Path) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, "-m", "gustlab", "study", str(study), "--out", str(out), "--no-report",
                             "--no-progress", "--workers", "1"], env=ENV, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _wait_for_parts(proc: subprocess.Popen, parts: Path, at_least: int, timeout: float = 120.0) -> int:
    t0 = time.monotonic()
    while time.monotonic() - t0 < timeout:
        n = len(list(parts.glob("*.parquet"))) if parts.exists() else 0
        if n >= at_least:
            return n
        assert proc.poll() is None, proc.communicate()
        time.sleep(0.01)
    raise AssertionError("no parts appeared")


def _kill_study(tmp_path: Path):
    # 4 cells × 12 runs, one run per chunk → 48 part files; each chunk flies 8 s
    f = write_study(tmp_path, seeds=12, settle=2.0, measure=6.0, batch=1)
    reference = tmp_path / "reference"
    run_study(load_study(f), reference, progress=False)
    return f, pq.read_table(reference / "results.parquet")


def test_resume_after_sigkill_gives_the_table_of_an_uninterrupted_run(tmp_path):
    f, expected = _kill_study(tmp_path)
    out = tmp_path / "killed"
    proc = _start(f, out)
    _wait_for_parts(proc, out / "parts", 5)
    proc.send_signal(signal.SIGKILL)
    proc.communicate(timeout=30)
    done = len(list((out / "parts").glob("*.parquet")))
    assert 5 <= done < 48, done  # killed part way
    assert not (out / "results.parquet").exists()
    (out / "parts" / ".cell-0003_runs-0011-0011.parquet.abc.partial").write_bytes(b"half a file")  # as a kill leaves
    r = subprocess.run([sys.executable, "-m", "gustlab", "study", str(f), "--out", str(out), "--no-report",
                        "--no-progress"], env=ENV, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr
    assert f"({48 - done} run now, {done} already on disk)" in r.stdout
    assert_tables_identical(pq.read_table(out / "results.parquet"), expected)
    assert not list((out / "parts").glob(".*partial"))


def test_ctrl_c_keeps_completed_runs_exits_130_and_resumes(tmp_path):
    f, expected = _kill_study(tmp_path)
    out = tmp_path / "interrupted"
    proc = _start(f, out)
    _wait_for_parts(proc, out / "parts", 3)
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    assert proc.returncode == 130, err
    assert "Run the same command again to resume" in err
    meta = json.loads((out / "study.json").read_text())
    done = len(list((out / "parts").glob("*.parquet")))
    assert meta["status"] == "interrupted" and meta["runs_done"] == done and done < 48
    run_study(load_study(f), out, progress=False)
    assert_tables_identical(pq.read_table(out / "results.parquet"), expected)
