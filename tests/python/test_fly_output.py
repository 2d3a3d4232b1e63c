"""`gustlab fly --out DIR` as a careless user meets it: temporary files a SIGKILL left behind, a
rerun into a used folder, a folder name that is not UTF-8, flights of no sample, numbers too large
for the engine or the machine. Real subprocesses; every answer is exit 0 or 2, never a traceback."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pyarrow.parquet as pq
import pytest

from gustlab.output import remove_stale_partials, replace_file_set

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}


def gustlab(*args, cwd=None):
    return subprocess.run([sys.executable, "-m", "gustlab", *args], capture_output=True, text=True, cwd=cwd,
                          env=ENV, timeout=300)


def test_a_rerun_removes_the_partials_a_sigkill_left(tmp_path):
    out = tmp_path / "run"
    proc = subprocess.Popen([sys.executable, "-m", "gustlab", "fly", "--preset", "f450", "--seconds", "120",
                             "-n", "64", "--threads", "1", "--out", str(out)], env=ENV, stdout=subprocess.DEVNULL,
                            stderr=subprocess.DEVNULL)
    t0 = time.monotonic()
    while not list(out.glob(".telemetry.parquet.*.partial")):  # killed while writing
        assert proc.poll() is None and time.monotonic() - t0 < 300
        time.sleep(0.02)
    proc.send_signal(signal.SIGKILL)
    proc.wait(timeout=30)
    assert list(out.glob(".*.partial"))
    (out / "notes.txt").write_text("mine")  # not gustlab's: must survive
    r = gustlab("fly", "--preset", "f450", "--seconds", "1", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert not list(out.glob(".*.partial"))
    assert (out / "notes.txt").read_text() == "mine"


def test_a_rerun_into_a_used_folder_replaces_the_earlier_run_as_a_whole(tmp_path):
    out = tmp_path / "run"
    assert gustlab("fly", "--preset", "f450", "--seconds", "2", "--csv", "--out", str(out)).returncode == 0
    assert (out / "telemetry.csv").exists()
    r = gustlab("fly", "--preset", "thesis-tri", "--seconds", "1", "--out", str(out))
    assert r.returncode == 0, r.stderr
    assert not (out / "telemetry.csv").exists()  # the earlier run's CSV would not match the new Parquet
    summary = json.loads((out / "summary.json").read_text())
    assert summary["scenario"]["airframe"]["rotors"] == 3
    assert pq.read_table(out / "telemetry.parquet").num_rows == 100


def test_a_failing_write_leaves_the_earlier_set_untouched(tmp_path):
    (tmp_path / "summary.json").write_text("old")
    (tmp_path / "telemetry.parquet").write_text("old")

    def broken(path):
        raise OSError("disk full")

    with pytest.raises(OSError):
        replace_file_set(tmp_path, {"telemetry.parquet": lambda p: p.write_text("new"), "summary.json": broken},
                         ["telemetry.parquet", "telemetry.csv", "summary.json"])
    assert (tmp_path / "summary.json").read_text() == "old"
    assert (tmp_path / "telemetry.parquet").read_text() == "old"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json", "telemetry.parquet"]


def test_stale_partials_of_other_names_are_left_alone(tmp_path):
    (tmp_path / ".telemetry.parquet.x1.partial").write_text("")
    (tmp_path / ".other.txt.x2.partial").write_text("")
    removed = remove_stale_partials(tmp_path, ["telemetry.parquet"])
    assert [p.name for p in removed] == [".telemetry.parquet.x1.partial"]
    assert (tmp_path / ".other.txt.x2.partial").exists()


def test_an_out_folder_that_is_not_utf8_works_and_prints_escaped(tmp_path):
    name = os.fsdecode(b"run-\xff")
    r = subprocess.run([sys.executable, "-m", "gustlab", "fly", "--seconds", "1", "--out",
                        os.fsencode(tmp_path) + b"/run-\xff"], capture_output=True, env=ENV, timeout=300)
    assert r.returncode == 0, r.stderr
    assert b"Traceback" not in r.stderr
    assert b"run-\\udcff" in r.stdout or b"run-\\xff" in r.stdout
    assert (tmp_path / name / "telemetry.parquet").exists()


@pytest.mark.parametrize("args", [
    ["--seconds", "0"],
    ["--set", "run.duration_s=1e-300"],
])
def test_a_flight_of_no_sample_prints_an_empty_window(args):
    r = gustlab("fly", *args)
    assert r.returncode in (0, 2), r.stderr
    assert "Traceback" not in r.stderr
    if r.returncode == 0:
        assert "no telemetry sample in the window" in r.stdout


@pytest.mark.parametrize("args, field", [
    (["--seconds", "1e9"], "duration_s"),
    (["-n", "1000000000", "--seconds", "1"], "n = 1000000000"),
    (["--set", "run.duration_s=1e15"], "duration_s"),
    (["--set", "run.duration_s=1e308"], "duration_s"),
    (["--set", "run.telemetry_hz=5e-324"], "telemetry_hz"),
    (["--seed", "1180591620717411303424"], "seed = 1180591620717411303424"),
    (["--threads", "10000"], "threads = 10000"),
])
def test_numbers_too_large_for_the_engine_or_the_machine_exit_2_naming_the_field(args, field):
    r = gustlab("fly", *args)
    assert r.returncode == 2, (r.returncode, r.stderr)
    assert "Traceback" not in r.stderr and "memory allocation" not in r.stderr
    assert field in r.stderr


def test_help_states_the_thread_bound():
    r = gustlab("fly", "--help")
    assert "this machine's cores" in r.stdout
