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

import io
import re
from dataclasses import dataclass, field
from typing import Any

import numpy as np

from ..errors import GustlabError
from ..output import SCENARIO_METADATA_KEY

MAX_REPLAY_BYTES = 64 * 1024 * 1024
"""Largest accepted replay upload, bytes (a 30 s fly at 100 Hz is about 0.5 MB)."""
MAX_REPLAY_ROWS = 2_000_000
"""Most samples replayed from one run."""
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


def read_table(data: bytes, name: str):
    """Parquet (by its ``PAR1`` magic) or CSV → pyarrow Table; anything else is a ReplayFileError."""
    import pyarrow as pa
    import pyarrow.csv as pacsv
    import pyarrow.parquet as pq

    if not data:
        raise ReplayFileError("file", f"{name}: the file is empty; allowed: {FORMATS}")
    if data[:4] == b"PAR1":
        try:
            return pq.read_table(io.BytesIO(data))
        except (pa.ArrowException, OSError, ValueError) as err:
            raise ReplayFileError("file", f"{name}: not a readable Parquet file ({err}); allowed: {FORMATS}") from None
    head = data[:4096]
    if b"\0" in head or not re.match(rb"\s*[A-Za-z_\"]", head):
        raise ReplayFileError("file", f"{name}: neither Parquet nor a CSV with a header row; allowed: {FORMATS}")
    try:
        return pacsv.read_csv(io.BytesIO(data))
    except (pa.ArrowException, OSError, ValueError) as err:
        first = str(err).splitlines()[0]
        raise ReplayFileError("file", f"{name}: not a readable CSV ({first}); allowed: {FORMATS}") from None


def _numeric(table, col: str) -> np.ndarray:
    import pyarrow as pa

    arr = table.column(col)
    if not (pa.types.is_integer(arr.type) or pa.types.is_floating(arr.type)):
        sample = next((v for v in arr.to_pylist() if v is not None), None)
        raise ReplayFileError(col, f"column {col} has type {arr.type} (e.g. {sample!r}); allowed: numbers")
    if arr.null_count:
        row = arr.to_pylist().index(None)
        raise ReplayFileError(col, f"{col} is empty in data row {row + 1}; allowed: a number in every row")
    return np.asarray(arr.to_numpy(zero_copy_only=False), dtype=float)


def parse_replay(data: bytes, name: str, run_index: int | None = None) -> ReplayData:
    """Parse and check a replay file (see the module doc). Raises :class:`ReplayFileError`."""
    if len(data) > MAX_REPLAY_BYTES:
        raise ReplayFileError("file", f"{name}: {len(data)} bytes exceeds the limit of {MAX_REPLAY_BYTES} bytes")
    table = read_table(data, name)
    names = set(table.column_names)
    missing = [c for c in REQUIRED if c not in names]
    if missing:
        raise ReplayFileError(missing[0], f"{name}: missing column {', '.join(missing)}; a replay needs "
                              f"{', '.join(REQUIRED)} (the telemetry of `gustlab fly` or a recording of the page)")
    runs: list[int] = []
    sel = slice(None)
    chosen: int | None = None
    if "run_index" in names:
        ri = _numeric(table, "run_index")
        runs = sorted({int(v) for v in np.unique(ri)})
        chosen = runs[0] if run_index is None else run_index
        if chosen not in runs:
            raise ReplayFileError("run_index", f"run_index = {run_index}: not in the file; allowed: "
                                  f"{', '.join(map(str, runs[:20]))}{' …' if len(runs) > 20 else ''}")
        sel = np.flatnonzero(ri == chosen)
    elif run_index is not None and run_index != 0:
        raise ReplayFileError("run_index", f"run_index = {run_index}: the file has no run_index column "
                              "(one run); allowed: 0")
    cols: dict[str, np.ndarray] = {}
    wanted = list(REQUIRED) + [c for v in OPTIONAL_VECTORS.values() for c in v] + list(OPTIONAL_SCALARS)
    for c in wanted:
        if c in names:
            cols[c] = _numeric(table, c)[sel]
    t = cols["t_s"]
    if t.shape[0] < 1:
        raise ReplayFileError("file", f"{name}: no samples; allowed: at least one row")
    if t.shape[0] > MAX_REPLAY_ROWS:
        raise ReplayFileError("file", f"{name}: {t.shape[0]} samples exceeds the limit of {MAX_REPLAY_ROWS}")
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
    speed, thrust = _rotor_columns(table, names, sel)
    absent = [c for c in wanted if c not in cols]
    if speed.shape[1] == 0:
        absent.append("rotor<k>_speed_rad_s")
    return ReplayData(source=name, t_s=t, columns=cols, rotor_speed_rad_s=speed, rotor_thrust_n=thrust,
                      run_index=chosen, runs=runs, scenario_toml=_scenario_toml(table), missing=absent)


def _rotor_columns(table, names: set[str], sel: Any) -> tuple[np.ndarray, np.ndarray]:
    """rotor1..n speed and thrust columns as (T, n); a missing kind is zeros, n from the other."""
    found: dict[str, dict[int, str]] = {"speed_rad_s": {}, "thrust_n": {}}
    for c in names:
        m = _ROTOR.match(c)
        if m:
            found[m.group(2)][int(m.group(1))] = c
    n = max((max(d) for d in found.values() if d), default=0)
    T = len(table) if isinstance(sel, slice) else len(sel)
    out = []
    for kind in ("speed_rad_s", "thrust_n"):
        cols = found[kind]
        if not cols:
            out.append(np.zeros((T, n)))
            continue
        gap = next((k for k in range(1, n + 1) if k not in cols), None)
        if gap is not None:
            raise ReplayFileError(f"rotor{gap}_{kind}", f"missing column rotor{gap}_{kind} (the file has "
                                  f"rotor1..rotor{n}); allowed: rotor1..rotorN, none left out")
        arr = np.column_stack([_numeric(table, cols[k])[sel] for k in range(1, n + 1)])
        bad = np.argwhere(~np.isfinite(arr))
        if bad.size:
            r, k = bad[0]
            raise ReplayFileError(cols[k + 1], f"{cols[k + 1]} = {arr[r, k]} in sample {r + 1}: allowed finite numbers")
        out.append(arr)
    return out[0], out[1]


def _scenario_toml(table) -> str | None:
    meta = table.schema.metadata or {}
    raw = meta.get(SCENARIO_METADATA_KEY)
    return raw.decode("utf-8", "replace") if raw else None

