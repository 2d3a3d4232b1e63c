"""Atomic file output: everything is written under a temporary name in the target folder and
renamed when complete, so an interrupted run never leaves a half-written file under a final name.

Temporary names are ``.<final name>.<random>.partial``. A killed process (SIGKILL) cannot remove
its own; :func:`remove_stale_partials` does, for the names a command owns. :func:`replace_file_set`
writes several files as one set (``gustlab fly --out``): an earlier set in the folder is replaced
only once every new file is complete, and files of the earlier set the new one does not write are
removed, so old and new files are never mixed."""

from __future__ import annotations

import json
import os
import tempfile
from collections.abc import Callable, Iterable, Iterator, Mapping
from contextlib import contextmanager
from pathlib import Path
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    import pyarrow

SCENARIO_METADATA_KEY = b"gustlab.scenario"
"""Parquet schema metadata key holding the scenario as TOML (``gustlab fly`` telemetry and the web
page's recordings carry it, so a replay can draw the recorded airframe)."""


def _temporary_beside(final: Path) -> Path:
    """A new empty file ``.<name>.<random>.partial`` in ``final``'s folder (created if missing)."""
    final.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{final.name}.", suffix=".partial", dir=final.parent)
    os.close(fd)
    umask = os.umask(0)
    os.umask(umask)
    os.chmod(tmp, 0o666 & ~umask)  # mkstemp makes 0600; the final file gets normal permissions
    return Path(tmp)


def remove_stale_partials(folder: str | os.PathLike[str], names: Iterable[str]) -> list[Path]:
    """Remove the temporary files ``.<name>.*.partial`` of ``names`` in ``folder`` (left by a killed
    writer); returns the paths removed. Other files are never touched."""
    folder = Path(folder)
    if not folder.is_dir():
        return []
    removed = []
    for name in names:
        for tmp in folder.glob(f".{name}.*.partial"):
            tmp.unlink(missing_ok=True)
            removed.append(tmp)
    return removed


def replace_file_set(folder: str | os.PathLike[str], writers: Mapping[str, Callable[[Path], None]],
                     owned: Iterable[str]) -> list[Path]:
    """Write the files ``writers`` (name → function writing that file at the path it is given) into
    ``folder`` as one set. Each is written under a temporary name; only when all are complete are
    the files of ``owned`` that this set does not write removed and the new ones renamed in place.
    An error or interrupt before that leaves the folder as it was. Returns the final paths."""
    folder = Path(folder)
    temps: dict[str, Path] = {}
    try:
        for name, write in writers.items():
            temps[name] = _temporary_beside(folder / name)
            write(temps[name])
        for name in owned:
            if name not in writers:
                (folder / name).unlink(missing_ok=True)
        for name, tmp in temps.items():
            os.replace(tmp, folder / name)
    finally:
        for tmp in temps.values():
            tmp.unlink(missing_ok=True)
    return [folder / name for name in writers]


@contextmanager
def atomic_path(path: str | os.PathLike[str]) -> Iterator[Path]:
    """Yield a temporary path beside ``path``; rename it onto ``path`` only if the block succeeds."""
    final = Path(path)
    tmp_path = _temporary_beside(final)
    try:
        yield tmp_path
        os.replace(tmp_path, final)
    finally:
        if tmp_path.exists():
            tmp_path.unlink()


def write_json(path: str | os.PathLike[str], data: Any) -> Path:
    with atomic_path(path) as tmp:
        json_to(tmp, data)
    return Path(path)


def json_to(path: Path, data: Any) -> None:
    """Write ``data`` as indented JSON (non-atomic; see :func:`write_json`)."""
    path.write_text(json.dumps(data, indent=2, allow_nan=True) + "\n", encoding="utf-8")


def write_table(path: str | os.PathLike[str], table: pyarrow.Table, fmt: str = "parquet") -> Path:
    """Write a pyarrow table as Parquet (zstd) or CSV, atomically."""
    with atomic_path(path) as tmp:
        table_to(tmp, table, fmt)
    return Path(path)


def table_to(path: Path, table: pyarrow.Table, fmt: str = "parquet") -> None:
    """Write a pyarrow table as Parquet (zstd) or CSV (non-atomic; see :func:`write_table`)."""
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    if fmt not in ("parquet", "csv"):
        raise ValueError(f"fmt: got {fmt!r}; allowed 'parquet' or 'csv'")
    with open(path, "wb") as f:  # a file object: pyarrow cannot take a path that is not UTF-8
        if fmt == "parquet":
            pq.write_table(table, f, compression="zstd")
        else:
            pacsv.write_csv(table, f)


def with_scenario_metadata(table: pyarrow.Table, scenario_toml: str) -> pyarrow.Table:
    """``table`` with the scenario TOML under :data:`SCENARIO_METADATA_KEY` in its schema metadata."""
    meta = dict(table.schema.metadata or {})
    meta[SCENARIO_METADATA_KEY] = scenario_toml.encode("utf-8")
    return table.replace_schema_metadata(meta)
