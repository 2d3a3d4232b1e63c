"""Replay files: a telemetry file of ``gustlab fly`` or a recording downloaded from the page, parsed
and checked once, then played back frame by frame through the same State messages the live
simulation sends.

Accepted files (Parquet or CSV, told apart by their content, not their name):

- ``gustlab fly --out DIR``: ``telemetry.parquet`` / ``telemetry.csv``, long format with a
  ``run_index`` column (one run is replayed; the first unless asked for another);
- the page's recording download (``gustlab-recording.csv`` / ``.parquet``): the same channels,
  no ``run_index``.

Required columns: :data:`REQUIRED`. Every other channel the page draws (velocity, body rates, rotor
speeds and thrusts, wind, δ measures, status) is used where present and zero where absent. Parquet
files written by gustlab carry the scenario as TOML in the schema metadata (key
:data:`SCENARIO_METADATA_KEY`); the replay then draws that airframe.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field

import numpy as np

from ..errors import GustlabError
from ..output import SCENARIO_METADATA_KEY

MAX_REPLAY_BYTES = 64 * 1024 * 1024
"""Largest accepted replay upload, bytes (a 30 s fly at 100 Hz is about 0.5 MB)."""
MAX_FILE_ROWS = 2_000_000
"""Most rows in a replay file (all runs), read from the Parquet metadata (CSV: its line count)
before anything is decoded."""
MAX_FILE_COLUMNS = 1024
"""Most columns in a replay file."""
MAX_REPLAY_DECODED_BYTES = 80 * 1024 * 1024
"""Most memory one replayed run may hold decoded: samples × used columns × 8 bytes (an hour at
60 Hz of a 12-rotor vehicle's 45 channels is 78 MB), checked before the columns are decoded."""
MAX_METADATA_BYTES = 8 * 1024 * 1024
"""Largest string in a Parquet footer (the scenario TOML is a few kB)."""
_BATCH_ROWS = 65_536
REQUIRED = ("t_s", "x_m", "y_m", "z_m", "qw", "qx", "qy", "qz")
"""Columns a replay cannot do without: time [s], position (world) [m], attitude quaternion w x y z."""
OPTIONAL_VECTORS = {
    "v_W": ("vx_mps", "vy_mps", "vz_mps"),
    "w_B": ("wx_rad_s", "wy_rad_s", "wz_rad_s"),
    "wind_v_W": ("wind_x_mps", "wind_y_mps", "wind_z_mps"),
}
OPTIONAL_SCALARS = ("delta_att_rad_s", "delta_alt_m", "delta_pos_m", "status")
FORMATS = "Parquet (telemetry.parquet of `gustlab fly`, or the page's recording) or CSV with a header row"
_ROTOR = re.compile(r"rotor(\d+)_(speed_rad_s|thrust_n)$")


class ReplayFileError(GustlabError):
    """A replay file that cannot be played; ``field`` names the column (or ``file``)."""

    def __init__(self, field: str, message: str) -> None:
        self.field = field
        super().__init__(message)


@dataclass
class ReplayData:
    """One run's samples, columns as (T,) float arrays; ``rotor_*`` as (T, n rotors)."""

    source: str
    t_s: np.ndarray
    columns: dict[str, np.ndarray]
    rotor_speed_rad_s: np.ndarray
    rotor_thrust_n: np.ndarray
    run_index: int | None
    runs: list[int]
    scenario_toml: str | None
    missing: list[str] = field(default_factory=list)

    @property
    def rows(self) -> int:
        return int(self.t_s.shape[0])

    def frame_index(self, t_s: float) -> int:
        """The last sample at or before ``t_s`` (the first if before the start)."""
        return max(0, int(np.searchsorted(self.t_s, t_s, side="right")) - 1)


class _Columns:
    """A replay file opened for reading: its column names and row bound (from the metadata or the
    header, nothing decoded yet) and batched reads of chosen columns as float64 arrays."""

    def __init__(self, data: bytes | bytearray, name: str) -> None:
        self.name = name
        if not data:
            raise ReplayFileError("file", f"{name}: the file is empty; allowed: {FORMATS}")
        if data[:4] == b"PAR1":
            self._open_parquet(data)
        else:
            self._open_csv(data)
        if len(self.names) > MAX_FILE_COLUMNS:
            raise ReplayFileError("file", f"{name}: {len(self.names)} columns exceeds the limit of {MAX_FILE_COLUMNS}")
        if self.max_rows > MAX_FILE_ROWS:
            raise ReplayFileError("file", f"{name}: {self.max_rows} rows exceeds the limit of {MAX_FILE_ROWS} rows "
                                  "(all runs); allowed: fewer vehicles or a lower telemetry rate")

    def _open_parquet(self, data) -> None:
        import pyarrow as pa
        import pyarrow.parquet as pq

        try:
            self._pf = pq.ParquetFile(pa.BufferReader(data), thrift_string_size_limit=MAX_METADATA_BYTES,
                                      thrift_container_size_limit=4 * MAX_FILE_COLUMNS)
            schema = self._pf.schema_arrow
        except (pa.ArrowException, OSError, ValueError) as err:
            raise ReplayFileError("file", f"{self.name}: not a readable Parquet file ({str(err)[:200]}); "
                                  f"allowed: {FORMATS}") from None
        self.names = list(schema.names)
        self.types = {f.name: f.type for f in schema}
        self.max_rows = int(self._pf.metadata.num_rows)
        meta = schema.metadata or {}
        raw = meta.get(SCENARIO_METADATA_KEY)
        self.scenario_toml = raw.decode("utf-8", "replace") if raw else None
        self._csv = None

    def _open_csv(self, data) -> None:
        import csv

        head = bytes(data[:4096])
        if b"\0" in head or not re.match(rb"\s*[A-Za-z_\"]", head):
            raise ReplayFileError("file", f"{self.name}: neither Parquet nor a CSV with a header row; "
                                  f"allowed: {FORMATS}")
        end = data.find(b"\n", 0, 1 << 20)
        header = bytes(data[: end if end >= 0 else 1 << 20])
        try:
            self.names = next(csv.reader([header.decode("utf-8").strip("\r\ufeff")]))
        except (UnicodeDecodeError, StopIteration, csv.Error) as err:
            raise ReplayFileError("file", f"{self.name}: not a readable CSV header ({err}); "
                                  f"allowed: {FORMATS}") from None
        self.types = {}
        self.max_rows = data.count(b"\n")
        self.scenario_toml = None
        self._csv = data

    def check_numeric(self, col: str) -> None:
        import pyarrow as pa

        t = self.types.get(col)
        if t is not None and not (pa.types.is_integer(t) or pa.types.is_floating(t)):
            raise ReplayFileError(col, f"column {col} has type {t}; allowed: numbers")

    def batches(self, cols: list[str]):
        """(row offset, {column: float64 array}) per batch of rows; bad values are ReplayFileErrors."""
        import pyarrow as pa

        for c in cols:
            self.check_numeric(c)
        try:
            offset = 0
            for batch in self._read(cols):
                out = {}
                for c in cols:
                    arr = batch.column(c)
                    if arr.null_count:
                        row = offset + arr.to_pylist().index(None)
                        raise ReplayFileError(c, f"{c} is empty in data row {row + 1}; allowed: a number in every row")
                    out[c] = np.asarray(arr.to_numpy(zero_copy_only=False), dtype=float)
                yield offset, out
                offset += batch.num_rows
        except pa.ArrowInvalid as err:
            raise self._csv_error(err) from None
        except (pa.ArrowException, OSError, ValueError) as err:
            raise ReplayFileError("file", f"{self.name}: could not be read ({str(err)[:200]}); "
                                  f"allowed: {FORMATS}") from None

    def _read(self, cols: list[str]):
        if self._csv is None:
            yield from self._pf.iter_batches(batch_size=_BATCH_ROWS, columns=cols)
            return
        import pyarrow as pa
        import pyarrow.csv as pacsv

        reader = pacsv.open_csv(pa.BufferReader(self._csv), read_options=pacsv.ReadOptions(block_size=1 << 20),
                                convert_options=pacsv.ConvertOptions(include_columns=cols,
                                                                     column_types={c: pa.float64() for c in cols}))
        yield from reader

    def _csv_error(self, err: Exception) -> ReplayFileError:
        text = str(err).splitlines()[0]
        m = re.search(r"column #(\d+)", text)
        if m and int(m.group(1)) < len(self.names):
            col = self.names[int(m.group(1))]
            value = re.search(r"invalid value '([^']{0,40})", text)
            shown = f" ({value.group(1)!r})" if value else ""
            return ReplayFileError(col, f"column {col} holds a value that is not a number{shown}; allowed: numbers")
        return ReplayFileError("file", f"{self.name}: not a readable CSV ({text[:200]}); allowed: {FORMATS}")


def parse_replay(data: bytes | bytearray, name: str, run_index: int | None = None) -> ReplayData:
    """Parse and check a replay file (see the module doc). Raises :class:`ReplayFileError`.

    Memory stays bounded by the limits above whatever the file holds: only the columns a replay
    uses are decoded, in batches, after their count and types were read from the metadata."""
    if len(data) > MAX_REPLAY_BYTES:
        raise ReplayFileError("file", f"{name}: {len(data)} bytes exceeds the limit of {MAX_REPLAY_BYTES} bytes")
    src = _Columns(data, name)
    names = set(src.names)
    missing = [c for c in REQUIRED if c not in names]
    if missing:
        raise ReplayFileError(missing[0], f"{name}: missing column {', '.join(missing)}; a replay needs "
                              f"{', '.join(REQUIRED)} (the telemetry of `gustlab fly` or a recording of the page)")
    runs: list[int] = []
    keep: np.ndarray | None = None  # (rows,) bool: the chosen run's rows
    chosen: int | None = None
    if "run_index" in names:
        ri = np.concatenate([b["run_index"] for _, b in src.batches(["run_index"])] or [np.zeros(0)])
        runs = sorted({int(v) for v in np.unique(ri)})
        chosen = (runs[0] if runs else 0) if run_index is None else run_index
        if chosen not in runs:
            raise ReplayFileError("run_index", f"run_index = {run_index}: not in the file; allowed: "
                                  f"{', '.join(map(str, runs[:20]))}{' …' if len(runs) > 20 else ''}")
        keep = ri == chosen
        del ri
    elif run_index is not None and run_index != 0:
        raise ReplayFileError("run_index", f"run_index = {run_index}: the file has no run_index column "
                              "(one run); allowed: 0")
    wanted = list(REQUIRED) + [c for v in OPTIONAL_VECTORS.values() for c in v] + list(OPTIONAL_SCALARS)
    rotors = _rotor_names(names)
    used = [c for c in wanted if c in names] + [c for kind in rotors for c in kind]
    rows = int(keep.sum()) if keep is not None else src.max_rows
    if rows * len(used) * 8 > MAX_REPLAY_DECODED_BYTES:
        raise ReplayFileError("file", f"{name}: {rows} samples × {len(used)} columns take "
                              f"{rows * len(used) * 8 / 2**20:.0f} MiB, over the limit of "
                              f"{MAX_REPLAY_DECODED_BYTES / 2**20:.0f} MiB for one replay; allowed: fewer samples "
                              "(a shorter flight or a lower telemetry rate)")
    parts: dict[str, list[np.ndarray]] = {c: [] for c in used}
    for offset, batch in src.batches(used):
        sel = None if keep is None else keep[offset:offset + len(batch[used[0]])]
        for c in used:
            parts[c].append(batch[c] if sel is None else batch[c][sel])
    data_cols = {c: np.concatenate(v) if v else np.zeros(0) for c, v in parts.items()}
    del parts
    cols = {c: data_cols[c] for c in wanted if c in data_cols}
    t = cols["t_s"]
    if t.shape[0] < 1:
        raise ReplayFileError("file", f"{name}: no samples; allowed: at least one row")
    for c, v in cols.items():
        bad = np.flatnonzero(~np.isfinite(v))
        if bad.size:
            raise ReplayFileError(c, f"{c} = {v[bad[0]]} in sample {bad[0] + 1}: allowed finite numbers")
    back = np.flatnonzero(np.diff(t) <= 0)
    if back.size:
        k = int(back[0])
        raise ReplayFileError("t_s", f"t_s = {t[k + 1]} in sample {k + 2} after {t[k]}: allowed strictly "
                              "increasing times")
    q = np.column_stack([cols[c] for c in ("qw", "qx", "qy", "qz")])
    norm = np.linalg.norm(q, axis=1)
    off = np.flatnonzero(np.abs(norm - 1.0) > 1e-3)
    if off.size:
        k = int(off[0])
        raise ReplayFileError("qw", f"quaternion (qw, qx, qy, qz) = {tuple(float(x) for x in q[k])} in sample "
                              f"{k + 1} has norm {norm[k]:.6g}: allowed unit quaternions (|q| = 1 ± 0.001)")
    if "status" in cols and np.any(~np.isin(cols["status"], (0, 1, 2))):
        k = int(np.flatnonzero(~np.isin(cols["status"], (0, 1, 2)))[0])
        raise ReplayFileError("status", f"status = {cols['status'][k]} in sample {k + 1}: allowed 0 (ok), "
                              "1 (crashed), 2 (diverged)")
    speed, thrust = (_rotor_matrix(data_cols, kind, t.shape[0], max(len(rotors[0]), len(rotors[1])))
                     for kind in rotors)
    absent = [c for c in wanted if c not in cols]
    if speed.shape[1] == 0:
        absent.append("rotor<k>_speed_rad_s")
    return ReplayData(source=name, t_s=t, columns=cols, rotor_speed_rad_s=speed, rotor_thrust_n=thrust,
                      run_index=chosen, runs=runs, scenario_toml=src.scenario_toml, missing=absent)


def _rotor_names(names: set[str]) -> tuple[list[str], list[str]]:
    """The rotor1..n speed and thrust column names (either list empty if the file has none of that
    kind); a gap in the numbering is a ReplayFileError."""
    found: dict[str, dict[int, str]] = {"speed_rad_s": {}, "thrust_n": {}}
    for c in names:
        m = _ROTOR.match(c)
        if m:
            found[m.group(2)][int(m.group(1))] = c
    n = max((max(d) for d in found.values() if d), default=0)
    out = []
    for kind in ("speed_rad_s", "thrust_n"):
        cols = found[kind]
        gap = next((k for k in range(1, n + 1) if k not in cols), None) if cols else None
        if gap is not None:
            raise ReplayFileError(f"rotor{gap}_{kind}", f"missing column rotor{gap}_{kind} (the file has "
                                  f"rotor1..rotor{n}); allowed: rotor1..rotorN, none left out")
        out.append([cols[k] for k in range(1, n + 1)] if cols else [])
    return out[0], out[1]


def _rotor_matrix(data: dict[str, np.ndarray], names: list[str], rows: int, n: int) -> np.ndarray:
    """(rows, n) of the named columns; zeros if the file has none of them."""
    if not names:
        return np.zeros((rows, n))
    arr = np.column_stack([data[c] for c in names])
    bad = np.argwhere(~np.isfinite(arr))
    if bad.size:
        r, k = bad[0]
        raise ReplayFileError(names[k], f"{names[k]} = {arr[r, k]} in sample {r + 1}: allowed finite numbers")
    return arr
