"""Ctrl-C: SIGINT sent to a real subprocess while the engine steps. The run stops long before it
would have ended (the engine checks between blocks of about 0.1 s of work; the runs here take
minutes), exits 130 without a traceback, and keeps what was finished: the API's partial result,
the flown part of `gustlab fly`, every finished batch of a study.

How fast it stops is not timed against a fixed figure (this machine is shared and its load
varies by an order of magnitude): the time from SIGINT to exit must be well under the time the
rest of the run would have taken at the pace observed before the signal."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pyarrow.parquet as pq

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}


def assert_stopped_early(latency_s: float, elapsed_s: float, done: float, total: float) -> None:
    """SIGINT → exit took well under what the remaining ``total − done`` would have taken at the
    pace ``done / elapsed_s`` seen before the signal (``elapsed_s`` includes start-up, so the
    pace is underestimated and the bound is generous)."""
    assert 0 < done < total, (done, total)
    remaining_s = (total - done) * elapsed_s / done
    assert latency_s < 0.25 * remaining_s, (latency_s, remaining_s)


def _cpu_s(pid: int) -> float:
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def _start(args: list[str]) -> subprocess.Popen:
    return subprocess.Popen([sys.executable, *args], env=ENV, cwd=ROOT, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True)


def _wait_until(proc: subprocess.Popen, ready, timeout_s: float = 240.0) -> None:
    t0 = time.monotonic()
    while not ready():
        assert proc.poll() is None, proc.communicate()
        assert time.monotonic() - t0 < timeout_s, "the run never got going"
        time.sleep(0.1)


def _interrupt(proc: subprocess.Popen) -> tuple[str, str, float]:
    t0 = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=600)
    return out, err, time.monotonic() - t0


def _stepping(proc: subprocess.Popen, marker: Path | None = None, cpu_s: float = 0.0):
    """Ready once ``marker`` exists (written just before the long call) and ``cpu_s`` more CPU
    seconds have been spent."""
    state: dict[str, float] = {}

    def ready() -> bool:
        if marker is not None and not marker.exists():
            return False
        base = state.setdefault("base", _cpu_s(proc.pid))
        return _cpu_s(proc.pid) - base >= cpu_s

    return ready


def test_ctrl_c_stops_simulator_run_quickly_and_keeps_the_partial_result(tmp_path):
    marker = tmp_path / "stepping"
    script = textwrap.dedent(f"""
        import pathlib, sys
        from gustlab import RunInterrupted, Simulator
        sim = Simulator("f450", n=64, threads=1)
        pathlib.Path({str(marker)!r}).write_text("")
        try:
            sim.run(3000, telemetry_hz=10, record="measures")
        except RunInterrupted as stop:
            r = stop.result
            assert isinstance(stop, KeyboardInterrupt)
            print(r.data.shape[0], r.data.shape[1], r.t_s[-1], stop.flown_s, sim.time_s)
            r.summary  # usable
            sim.run(0.1)  # and so is the simulator
            sys.exit(130)
        sys.exit(1)
    """)
    proc = _start(["-c", script])
    _wait_until(proc, _stepping(proc, marker, cpu_s=1.0))
    started = marker.stat().st_mtime
    out, err, latency = _interrupt(proc)
    assert proc.returncode == 130, err
    n, samples, t_last, flown, now = out.split()
    assert int(n) == 64 and int(samples) >= 1
    assert float(t_last) <= float(flown) + 1e-9 <= float(now) + 1e-9
    assert_stopped_early(latency, time.time() - latency - started, float(flown), 3000.0)


def test_ctrl_c_in_fly_exits_130_without_traceback_and_writes_what_was_flown(tmp_path):
    out_dir = tmp_path / "run"
    t0 = time.monotonic()
    proc = _start(["-m", "gustlab", "fly", "--preset", "f450", "--seconds", "3000", "-n", "64",
                   "--telemetry-hz", "10", "--threads", "1", "--out", str(out_dir)])
    _wait_until(proc, _stepping(proc, cpu_s=4.0))  # imports and start-up take about 1 s of CPU
    out, err, latency = _interrupt(proc)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "PanicException" not in err
    assert "interrupted after" in err and "of the 3000 s flight" in err
    summary = json.loads((out_dir / "summary.json").read_text())["summary"]
    assert_stopped_early(latency, time.monotonic() - t0 - latency, summary["flown_s"], 3000.0)
    assert summary["interrupted"] is True and 0 < summary["flown_s"] < 3000 and summary["requested_s"] == 3000
    table = pq.read_table(out_dir / "telemetry.parquet")
    assert table.num_rows == 64 * int(round(summary["flown_s"] * 10 + 1e-9))
    assert not list(out_dir.glob(".*partial"))


STUDY = """
[study]
name = "long"
base = "f450"
seed = 3
seeds = {seeds}
settle_s = 1.0
measure_s = {measure}
batch_size = {batch}

[[axis]]
path = "airframe.tilt_deg"
values = [0, 10]
"""


def _study(tmp_path: Path, seeds: int, measure: float, batch: int) -> Path:
    f = tmp_path / "study.toml"
    f.write_text(STUDY.format(seeds=seeds, measure=measure, batch=batch), encoding="utf-8")
    return f


def test_ctrl_c_in_a_studys_first_batch_ends_interrupted_not_failed(tmp_path):
    f = _study(tmp_path, seeds=32, measure=1000.0, batch=32)  # 2 batches of 32 M vehicle steps each
    out = tmp_path / "out"
    proc = _start(["-m", "gustlab", "study", str(f), "--out", str(out), "--workers", "1", "--no-report",
                   "--no-progress"])
    _wait_until(proc, _stepping(proc, out / "study.json", cpu_s=2.0))
    _, err, _ = _interrupt(proc)
    assert proc.returncode == 130, err
    assert "Traceback" not in err and "PanicException" not in err
    assert "Run the same command again to resume" in err
    meta = json.loads((out / "study.json").read_text())
    assert meta["status"] == "interrupted" and meta["runs_done"] == 0
    assert meta["sessions"][-1]["status"] == "interrupted"


def test_ctrl_c_in_a_later_batch_keeps_every_finished_batch(tmp_path):
    # 2 cells × 4 runs, one run of 2 M steps per batch: wait for 2 parts, interrupt the next.
    f = _study(tmp_path, seeds=4, measure=2000.0, batch=1)
    out = tmp_path / "out"
    proc = _start(["-m", "gustlab", "study", str(f), "--out", str(out), "--workers", "1", "--no-report",
                   "--no-progress"])
    parts = out / "parts"
    _wait_until(proc, lambda: len(list(parts.glob("*.parquet.sha256"))) >= 2, timeout_s=400)
    _, err, _ = _interrupt(proc)
    assert proc.returncode == 130, err
    assert "Traceback" not in err
    meta = json.loads((out / "study.json").read_text())
    done = sorted(p.name for p in parts.glob("*.parquet"))
    assert meta["status"] == "interrupted" and meta["runs_done"] == len(done) >= 2
    assert all((parts / (name + ".sha256")).exists() for name in done)
