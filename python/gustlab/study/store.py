"""The output folder of a study: study.json, parts/ (one Parquet file per chunk), results.parquet.

Every file is written atomically (:mod:`gustlab.output`), so a killed process leaves only complete
parts. Each part has a checksum beside it (``<part>.sha256``, in ``sha256sum`` format), written
after the part. Resume: a chunk whose part exists, matches its checksum and holds exactly the rows
of its chunk (cell, run indices) is not run again; any other part is named on stderr (the reason
too), removed and run again. The study's fingerprint (a digest of everything that decides the
rows) is stored in study.json; an output folder holding another study's results is refused, never
mixed.
"""

from __future__ import annotations

import hashlib
import json
import sys
from collections.abc import Iterable
from pathlib import Path
from typing import TYPE_CHECKING, Any

from ..errors import ConfigError, GustlabError
from ..output import atomic_path, table_to, write_json, write_table
from .cells import Study
from .chunks import Chunk, results_schema

if TYPE_CHECKING:
    import pyarrow


class StudyMismatch(ConfigError):
    """The output folder holds results of a study with another fingerprint."""


CHECKSUM_SUFFIX = ".sha256"


def file_sha256(path: Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as f:
        for block in iter(lambda: f.read(1 << 20), b""):
            h.update(block)
    return h.hexdigest()


class StudyStore:
    def __init__(self, out_dir: str | Path) -> None:
        self.out = Path(out_dir)
        self.parts = self.out / "parts"
        self.meta_path = self.out / "study.json"
        self.results_path = self.out / "results.parquet"
        #: Parts found bad by the last :meth:`open` (removed, to be run again): "name: reason".
        self.rejected: list[str] = []

    # -- opening / resuming ---------------------------------------------------------------------
    def read_meta(self) -> dict[str, Any] | None:
        if not self.meta_path.exists():
            return None
        try:
            meta = json.loads(self.meta_path.read_text(encoding="utf-8"))
        except (OSError, ValueError) as err:
            raise GustlabError(f"{self.meta_path}: unreadable ({err}); remove the folder or choose another --out") \
                from None
        if not isinstance(meta, dict):
            raise GustlabError(f"{self.meta_path}: not a gustlab study record (a JSON {type(meta).__name__}, expected "
                               f"an object); remove the folder or choose another --out")
        return meta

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
        self.rejected = []
        done = set()
        for part in sorted(self.parts.glob("*.parquet")) if self.parts.exists() else ():
            problem = self._part_problem(part)
            if problem is None:
                done.add(part.name)
                continue
            self.rejected.append(f"{part.name}: {problem}")
            print(f"gustlab: {part}: {problem}; removed, its runs will be run again", file=sys.stderr)
            part.unlink(missing_ok=True)
            self._checksum_path(part).unlink(missing_ok=True)
        return done

    @staticmethod
    def _checksum_path(part: Path) -> Path:
        return part.with_name(part.name + CHECKSUM_SUFFIX)

    def _part_problem(self, path: Path) -> str | None:
        """Why the part at ``path`` cannot be kept, or None if it is complete and intact."""
        import pyarrow.parquet as pq

        try:
            cell, first, last = _chunk_of_name(path.name)
        except ValueError:
            return "not a part name (cell-CCCC_runs-AAAA-BBBB.parquet)"
        try:
            recorded = self._checksum_path(path).read_text(encoding="utf-8").split()[0]
        except (OSError, IndexError, UnicodeDecodeError):
            return f"no checksum ({path.name}{CHECKSUM_SUFFIX} missing or empty)"
        if file_sha256(path) != recorded:
            return "checksum mismatch (the file changed after it was written)"
        try:
            with open(path, "rb") as f:  # a file object: pyarrow cannot take a path that is not UTF-8
                t = pq.read_table(f, columns=["cell", "run_index"])
        except Exception as err:  # noqa: BLE001 - whatever pyarrow raises for a damaged file
            return f"unreadable ({type(err).__name__}: {err})"
        cells, runs = t.column("cell").to_pylist(), t.column("run_index").to_pylist()
        if cells != [cell] * len(cells) or runs != list(range(first, last + 1)):
            held = f"cell(s) {sorted(set(cells))}, run indices {min(runs, default='-')}–{max(runs, default='-')}"
            return f"holds the rows of {held} ({len(runs)} rows); its name says cell {cell}, runs {first}–{last}"
        return None

    # -- writing ------------------------------------------------------------------------------
    def write_meta(self, meta: dict[str, Any]) -> None:
        write_json(self.meta_path, meta)

    def write_part(self, chunk: Chunk, table: pyarrow.Table) -> None:
        """Write the part and its checksum; the checksum is in place before the part is renamed into
        place, so a part under its final name always has one."""
        final = self.parts / chunk.name
        with atomic_path(final) as tmp:
            table_to(tmp, table)
            with atomic_path(self._checksum_path(final)) as sha:
                sha.write_text(f"{file_sha256(tmp)}  {final.name}\n", encoding="utf-8")

    def finalize(self, study: Study, chunks: Iterable[Chunk]) -> pyarrow.Table:
        """Concatenate every part (in cell, run order) into results.parquet, atomically."""
        import pyarrow as pa
        import pyarrow.parquet as pq

        schema = results_schema(study)
        tables = []
        for c in chunks:
            with open(self.parts / c.name, "rb") as f:
                t = pq.read_table(f)
            if t.num_rows != c.count:
                raise GustlabError(f"{self.parts / c.name}: {t.num_rows} rows, expected {c.count}")
            cells, runs = t.column("cell").to_pylist(), t.column("run_index").to_pylist()
            if cells != [c.cell] * c.count or runs != list(range(c.start, c.start + c.count)):
                raise GustlabError(f"{self.parts / c.name}: holds the rows of cell(s) {sorted(set(cells))}, run indices "
                                   f"{min(runs, default='-')}–{max(runs, default='-')}; expected cell {c.cell}, runs "
                                   f"{c.start}–{c.start + c.count - 1}. Remove it and run the study again.")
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


def _chunk_of_name(name: str) -> tuple[int, int, int]:
    """(cell, first run, last run) of a part name ``cell-0003_runs-0000-0029.parquet``."""
    if not (name.startswith("cell-") and name.endswith(".parquet") and "_runs-" in name):
        raise ValueError(name)
    cell, runs = name[len("cell-"):-len(".parquet")].split("_runs-")
    first, last = runs.split("-")
    return int(cell), int(first), int(last)
