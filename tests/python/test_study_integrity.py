"""A study resumed over damaged or misplaced parts: every part has a checksum verified on resume;
a changed byte, a missing checksum or a part holding another cell's rows is named, removed and
run again, so the results equal an undisturbed run bit for bit. A study.json that is not a study
record is refused naming the file."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pyarrow.parquet as pq
import pytest

from gustlab.errors import GustlabError
from gustlab.study import load_study, run_study

ROOT = Path(__file__).resolve().parents[2]
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "python")}

STUDY = """
[study]
name = "integrity"
base = "thesis-quad"
seed = 5
seeds = 4
settle_s = 0.5
measure_s = 1.0
batch_size = 2

[[axis]]
path = "airframe.tilt_deg"
values = [0, 10, 20]
"""


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A finished study (3 cells × 2 parts) and its results table."""
    root = tmp_path_factory.mktemp("study")
    f = root / "study.toml"
    f.write_text(STUDY, encoding="utf-8")
    run_study(load_study(f), root / "reference", progress=False)
    return f, root / "reference"


def _copy(finished, tmp_path: Path) -> Path:
    out = tmp_path / "out"
    shutil.copytree(finished[1], out)
    (out / "results.parquet").unlink()
    return out


def _rerun(f: Path, out: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "gustlab", "study", str(f), "--out", str(out), "--no-report",
                           "--no-progress"], env=ENV, capture_output=True, text=True, timeout=300)


def _same_table(a: Path, b: Path) -> None:
    x, y = pq.read_table(a), pq.read_table(b)
    assert x.schema == y.schema and x.num_rows == y.num_rows
    for name in x.column_names:
        p, q = x.column(name).to_numpy(zero_copy_only=False), y.column(name).to_numpy(zero_copy_only=False)
        if p.dtype.kind == "f":
            assert np.array_equal(p.view(np.uint64), q.view(np.uint64)), name
        else:
            assert list(p) == list(q), name


def test_every_part_has_a_sha256sum_checksum(finished):
    parts = sorted((finished[1] / "parts").glob("*.parquet"))
    assert len(parts) == 6
    for part in parts:
        digest, name = (part.parent / (part.name + ".sha256")).read_text().split()
        assert name == part.name
        import hashlib

        assert digest == hashlib.sha256(part.read_bytes()).hexdigest()


@pytest.mark.parametrize("flips", [1, 64])
def test_a_flipped_byte_is_named_and_the_part_run_again(finished, tmp_path, flips):
    f, reference = finished
    out = _copy(finished, tmp_path)
    part = out / "parts" / "cell-0001_runs-0002-0003.parquet"
    data = bytearray(part.read_bytes())
    middle = len(data) // 2
    for i in range(flips):
        data[middle + i] ^= 0x01
    part.write_bytes(bytes(data))
    r = _rerun(f, out)
    assert r.returncode == 0, r.stderr
    assert "cell-0001_runs-0002-0003.parquet: checksum mismatch" in r.stderr
    assert "(2 run now, 10 already on disk)" in r.stdout
    _same_table(out / "results.parquet", reference / "results.parquet")
    session = json.loads((out / "study.json").read_text())["sessions"][-1]
    assert session["parts_rejected"][0].startswith("cell-0001_runs-0002-0003.parquet: checksum mismatch")


def test_a_part_holding_another_cells_rows_is_named_and_run_again(finished, tmp_path):
    f, reference = finished
    out = _copy(finished, tmp_path)
    parts = out / "parts"
    for suffix in ("", ".sha256"):  # copied with its checksum: the checksum matches, the rows do not
        shutil.copy(parts / f"cell-0002_runs-0000-0001.parquet{suffix}", parts / f"cell-0001_runs-0000-0001.parquet{suffix}")
    r = _rerun(f, out)
    assert r.returncode == 0, r.stderr
    assert "cell-0001_runs-0000-0001.parquet: holds the rows of cell(s) [2]" in r.stderr
    _same_table(out / "results.parquet", reference / "results.parquet")


def test_a_part_copied_over_another_without_its_checksum_is_a_checksum_mismatch(finished, tmp_path):
    f, reference = finished
    out = _copy(finished, tmp_path)
    parts = out / "parts"
    shutil.copy(parts / "cell-0002_runs-0000-0001.parquet", parts / "cell-0001_runs-0000-0001.parquet")
    (parts / "cell-0000_runs-0002-0003.parquet.sha256").unlink()
    r = _rerun(f, out)
    assert r.returncode == 0, r.stderr
    assert "cell-0001_runs-0000-0001.parquet: checksum mismatch" in r.stderr
    assert "cell-0000_runs-0002-0003.parquet: no checksum" in r.stderr
    assert "(4 run now, 8 already on disk)" in r.stdout
    _same_table(out / "results.parquet", reference / "results.parquet")


def test_finalize_names_a_part_that_holds_the_wrong_rows(finished, tmp_path):
    from gustlab.study import StudyStore, plan_chunks

    out = _copy(finished, tmp_path)
    parts = out / "parts"
    shutil.copy(parts / "cell-0002_runs-0000-0001.parquet", parts / "cell-0001_runs-0000-0001.parquet")
    study = load_study(finished[0])
    with pytest.raises(GustlabError, match=r"cell-0001_runs-0000-0001.parquet: holds the rows of cell\(s\) \[2\]"):
        StudyStore(out).finalize(study, plan_chunks(study))


@pytest.mark.parametrize("content", ["[]", "42", '"study"', "null"])
def test_a_study_json_that_is_not_a_record_is_refused_naming_the_file(finished, tmp_path, content):
    out = _copy(finished, tmp_path)
    (out / "study.json").write_text(content)
    r = _rerun(finished[0], out)
    assert r.returncode == 1, r.stderr
    assert "Traceback" not in r.stderr
    assert "study.json: not a gustlab study record" in r.stderr
