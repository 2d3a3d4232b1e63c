"""The output folder of a study: study.json, parts/ (one Parquet file per chunk), results.parquet.

Every file is written atomically (:mod:`gustlab.output`), so a killed process leaves only complete
parts. Resume: a chunk whose part exists (and reads back with the right row count) is not run
again. The study's fingerprint (a digest of everything that decides the rows) is stored in
study.json; an output folder holding another study's results is refused, never mixed.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any, Iterable

from ..errors import ConfigError, GustlabError
from ..output import write_json, write_table
from .cells import Study
from .chunks import Chunk, results_schema


class StudyMismatch(ConfigError):
    """The output folder holds results of a study with another fingerprint."""


class StudyStore:
    def __init__(self, out_dir: str | Path) -> None:
        self.out = Path(out_dir)
        self.parts = self.out / "parts"
        self.meta_path = self.out / "study.json"
        self.results_path = self.out / "results.parquet"

    # -- opening / resuming ---------------------------------------------------------------------
    def read_meta(self) -> dict[str, Any] | None:
        if not self.meta_path.exists():
            return None
        try:
            return json.loads(self.meta_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise GustlabError(f"{self.meta_path}: unreadable ({err}); remove the folder or choose another --out") \
                from None

    def open(self, study: Study) -> set[str]:
        """Check the folder against ``study``; returns the names of the parts already complete."""
        meta = self.read_meta()
        has_parts = self.parts.exists() and any(self.parts.glob("*.parquet"))
        if meta is None:
            if has_parts:
                raise StudyMismatch("--out", str(self.out), "an empty folder or the folder of this same study",
                                    reason="holds parts/ but no study.json; not resuming into it")
            return set()
        old = meta.get("fingerprint")
        if old != study.fingerprint:
            changed = _changed(meta.get("fingerprint_inputs", {}), study.fingerprint_inputs())
            raise StudyMismatch(
                "--out", str(self.out), "a new --out folder for a changed study (or the unchanged study file)",
                reason="holds results of a different study (changed: " + (", ".join(changed) or "unknown") +
                       "); refusing to mix results")
        for tmp in self.parts.glob(".*.partial") if self.parts.exists() else ():
            tmp.unlink(missing_ok=True)  # left by a killed process; the part was never renamed in place
        return {p.name for p in self.parts.glob("*.parquet") if self._part_ok(p)}

    def _part_ok(self, path: Path) -> bool:
        import pyarrow.parquet as pq

        try:
            rows = pq.read_metadata(path).num_rows
        except Exception:  # noqa: BLE001 - an unreadable part is simply run again
            path.unlink(missing_ok=True)
            return False
        name = path.name  # cell-0003_runs-0000-0029.parquet
        try:
            a, b = name[len("cell-0000_runs-"):-len(".parquet")].split("-")
            expected = int(b) - int(a) + 1
        except ValueError:
            return False
        if rows != expected:
            path.unlink(missing_ok=True)
            return False
        return True

    # -- writing ------------------------------------------------------------------------------
    def write_meta(self, meta: dict[str, Any]) -> None:
        write_json(self.meta_path, meta)

    def write_part(self, chunk: Chunk, table: "pyarrow.Table") -> None:  # noqa: F821
        write_table(self.parts / chunk.name, table)

    def finalize(self, study: Study, chunks: Iterable[Chunk]) -> "pyarrow.Table":  # noqa: F821
        """Concatenate every part (in cell, run order) into results.parquet, atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        schema = results_schema(study)
        tables = []
        for c in chunks:
            t = pq.read_table(self.parts / c.name)
            if t.num_rows != c.count:
                raise GustlabError(f"{self.parts / c.name}: {t.num_rows} rows, expected {c.count}")
            tables.append(t.select(schema.names).cast(schema))
        table = pa.concat_tables(tables) if tables else schema.empty_table()
        keys = list(zip(table.column("cell").to_pylist(), table.column("run_index").to_pylist()))
        if len(set(keys)) != len(keys) or len(keys) != study.n_runs:
            raise GustlabError(f"results: {len(keys)} rows ({len(set(keys))} distinct), expected {study.n_runs}")
        write_table(self.results_path, table)
        return table


def _changed(old: dict[str, Any], new: dict[str, Any]) -> list[str]:
    out = []
    for key in sorted(set(old) | set(new)):
        if old.get(key) != new.get(key):
            if key == "cells" and isinstance(old.get(key), list) and len(old[key]) == len(new[key]):
                diff = [i for i, (a, b) in enumerate(zip(old[key], new[key])) if a != b]
                out.append("scenario of cell(s) " + ", ".join(map(str, diff[:10])) + ("…" if len(diff) > 10 else ""))
            else:
                out.append(key)
    return out
