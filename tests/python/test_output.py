"""Atomic output: a failure part-way leaves neither a partial file nor a damaged old one."""

import os

import pyarrow as pa
import pytest

from gustlab.output import atomic_path, write_json, write_table


def test_interrupted_write_leaves_the_previous_file_intact(tmp_path):
    target = tmp_path / "summary.json"
    write_json(target, {"version": 1})
    with pytest.raises(KeyboardInterrupt):
        with atomic_path(target) as tmp:
            tmp.write_text("{half")
            raise KeyboardInterrupt
    assert target.read_text().strip().startswith("{") and '"version": 1' in target.read_text()
    assert sorted(p.name for p in tmp_path.iterdir()) == ["summary.json"]


def test_table_written_whole_with_normal_permissions(tmp_path):
    t = pa.table({"a": [1.0, 2.0]})
    p = write_table(tmp_path / "x" / "t.parquet", t)
    assert p.exists() and oct(p.stat().st_mode & 0o777) != oct(0o600)
    write_table(tmp_path / "t.csv", t, "csv")
    assert (tmp_path / "t.csv").read_text().splitlines()[0] == '"a"'
    with pytest.raises(ValueError, match="fmt"):
        write_table(tmp_path / "t.xyz", t, "xlsx")
    assert not os.path.exists(tmp_path / "t.xyz")
