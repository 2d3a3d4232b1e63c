"""Atomic file output: everything is written under a temporary name in the target folder and
renamed when complete, so an interrupted run never leaves a half-written file under a final name."""

from __future__ import annotations

import json
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Iterator

SCENARIO_METADATA_KEY = b"gustlab.scenario"
"""Parquet schema metadata key holding the scenario as TOML (``gustlab fly`` telemetry and the web
page's recordings carry it, so a replay can draw the recorded airframe)."""


@contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it onto ``path`` only if the block succeeds."""
    final = Path(path)
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".partial", dir=final.parent)
    os.close(fd)
    tmp_path = Path(tmp)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp_path, 0o666 & ~umask)  # mkstemp makes 0600; the final file gets normal permissions
    try:
        yield tmp_path
        os.replace(tmp_path, final)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_json(path: str | os.PathLike[str], data: Any) -> Path:
    with atomic_path(path) as tmp:
        tmp.write_text(json.dumps(data, indent=2, allow_nan=True) + "\n", encoding="utf-8")
    return Path(path)


def write_table(path: str | os.PathLike[str], table: "pyarrow.Table", fmt: str = "parquet") -> Path:  # noqa: F821
    """Write a pyarrow table as Parquet (zstd) or CSV, atomically."""
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    with atomic_path(path) as tmp:
        if fmt == "parquet":
            pq.write_table(table, tmp, compression="zstd")
        elif fmt == "csv":
            pacsv.write_csv(table, tmp)
        else:
            raise ValueError(f"fmt: got {fmt!r}; allowed 'parquet' or 'csv'")
    return Path(path)


def with_scenario_metadata(table: "pyarrow.Table", scenario_toml: str) -> "pyarrow.Table":  # noqa: F821
    """``table`` with the scenario TOML under :data:`SCENARIO_METADATA_KEY` in its schema metadata."""
    meta = dict(table.schema.metadata or {})
    meta[SCENARIO_METADATA_KEY] = scenario_toml.encode("utf-8")
    return table.replace_schema_metadata(meta)
