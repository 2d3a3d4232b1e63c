"""Read a study's output folder (DIR/study.json, DIR/results.parquet) as the results contract
(docs/results-contract.md) describes it, with clear errors for anything missing."""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import ConfigError, GustlabError
from ..stats import STAT_NAMES


class ReportInputError(GustlabError):
    """The study folder cannot be reported on (missing file, missing column, empty table)."""


@dataclass(frozen=True)
class Measure:
    column: str  # contract name, e.g. "delta_pos_m"
    symbol: str  # plain text, e.g. "δ_pos"
    tex: str  # matplotlib mathtext, e.g. r"$\delta_{pos}$"
    unit: str
    what: str  # what it measures


MEASURES: dict[str, Measure] = {
    "delta_att_rad_s": Measure("delta_att_rad_s", "δ_att", r"$\delta_{att}$", "rad/s", "attitude"),
    "delta_alt_m": Measure("delta_alt_m", "δ_alt", r"$\delta_{alt}$", "m", "altitude"),
    "delta_pos_m": Measure("delta_pos_m", "δ_pos", r"$\delta_{pos}$", "m", "position"),
}
_ALIASES = {alias: key for key, m in MEASURES.items()
            for alias in (key, m.symbol, m.symbol.replace("δ", "delta"), m.what)}

# Friendlier names of common axes in sentences ("rotor count has …"); unknown axes use their name.
AXIS_TITLES = {"rotors": "rotor count", "tilt_deg": "tilt angle", "tilt": "tilt angle", "fidelity": "fidelity",
               "mass": "mass", "mass_mode": "mass mode", "mass_kg": "mass", "wind": "wind"}
AXIS_UNITS = {"tilt_deg": "°", "mass_kg": "kg"}


@dataclass(frozen=True)
class Axis:
    name: str
    labels: tuple[Any, ...]

    @property
    def column(self) -> str:
        return f"axis.{self.name}"

    @property
    def title(self) -> str:
        return AXIS_TITLES.get(self.name, self.name)

    @property
    def numeric(self) -> bool:
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.labels)

    def fmt(self, label: Any) -> str:
        """``rotors = 3``, ``tilt_deg = 20`` (the form used in findings and tables)."""
        return f"{self.name} = {format_label(label)}"


def format_label(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, float) and v.is_integer():
        return str(int(v)) if abs(v) < 1e15 else repr(v)
    return str(v)


@dataclass
class StudyData:
    folder: Path
    meta: dict[str, Any]
    statistic: str
    measures: list[Measure]
    axes: list[Axis]
    columns: dict[str, Any] = field(repr=False)  # name → list (axis columns) or numpy array
    n_rows: int = 0

    @property
    def window_s(self) -> tuple[float, float] | None:
        w = self.meta.get("window_s")
        try:
            a, b = float(w[0]), float(w[1])
        except (TypeError, ValueError, IndexError):
            return None
        return (a, b) if math.isfinite(a) and math.isfinite(b) else None


def _read_json(path: Path) -> dict[str, Any]:
    if not path.is_file():
        raise ReportInputError(f"{path}: not found (expected the output folder of `gustlab study FILE --out DIR`)")
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError) as err:
        raise ReportInputError(f"{path}: cannot read it as JSON ({err})") from None
    if not isinstance(data, dict):
        raise ReportInputError(f"{path}: expected a JSON object at the top level")
    return data


def _parse_axes(meta: dict[str, Any], path: Path) -> list[Axis]:
    raw = meta.get("axes")
    if not isinstance(raw, list):
        raise ReportInputError(f"{path}: missing key \"axes\" (a list of {{name, paths, labels}})")
    axes = []
    for i, a in enumerate(raw):
        if not isinstance(a, dict) or not isinstance(a.get("name"), str) or not isinstance(a.get("labels"), list):
            raise ReportInputError(f"{path}: axes[{i}] needs a string \"name\" and a list \"labels\"")
        axes.append(Axis(a["name"], tuple(a["labels"])))
    return axes


def resolve_measures(spec: Any) -> list[Measure]:
    """Measures from study.json["study"]["measures"] (names or aliases); default all three."""
    if spec is None:
        return list(MEASURES.values())
    if isinstance(spec, str):
        spec = [spec]
    if not isinstance(spec, (list, tuple)) or not spec:
        raise ConfigError("study.measures", spec, "a non-empty list of " + ", ".join(MEASURES))
    out = []
    for name in spec:
        key = _ALIASES.get(name) if isinstance(name, str) else None
        if key is None:
            raise ConfigError("study.measures", name, "one of " + ", ".join(f'"{k}"' for k in MEASURES))
        if MEASURES[key] not in out:
            out.append(MEASURES[key])
    return out


def resolve_statistic(stat: Any) -> str:
    if stat is None:
        return "mean"
    if stat not in STAT_NAMES:
        raise ConfigError("statistic", stat, "one of " + ", ".join(f'"{s}"' for s in STAT_NAMES))
    return stat


def load_study(folder: str | Path, statistic: str | None = None) -> StudyData:
    """Read and check DIR/study.json and DIR/results.parquet."""
    import pyarrow as pa
    import pyarrow.parquet as pq

    folder = Path(folder)
    if not folder.is_dir():
        raise ReportInputError(f"{folder}: no such folder (expected the output folder of `gustlab study FILE --out DIR`)")
    spath = folder / "study.json"
    meta = _read_json(spath)
    stat = resolve_statistic(statistic if statistic is not None else meta.get("statistic"))
    study = meta.get("study") if isinstance(meta.get("study"), dict) else {}
    measures = resolve_measures(study.get("measures"))
    axes = _parse_axes(meta, spath)

    rpath = folder / "results.parquet"
    if not rpath.is_file():
        parts = sorted((folder / "parts").glob("*.parquet")) if (folder / "parts").is_dir() else []
        hint = (f"; {len(parts)} part file(s) in {folder / 'parts'}: the study has not finished (resume it)"
                if parts else "")
        raise ReportInputError(f"{rpath}: not found{hint}")
    try:
        table = pq.read_table(rpath)
    except (OSError, pa.ArrowException) as err:
        raise ReportInputError(f"{rpath}: cannot read it as Parquet ({err})") from None

    needed = ["cell", "run_index", "crashed", "status"] + [a.column for a in axes] + \
             [f"{m.column}_{stat}" for m in measures]
    missing = [c for c in needed if c not in table.column_names]
    if missing:
        raise ReportInputError(f"{rpath}: missing column{'s' if len(missing) > 1 else ''} "
                               + ", ".join(f'"{c}"' for c in missing)
                               + " (see docs/results-contract.md)")
    if table.num_rows == 0:
        raise ReportInputError(f"{rpath}: the results table is empty (no runs to report on)")

    cols: dict[str, Any] = {}
    for name in needed:
        col = table.column(name)
        t = col.type
        if name.startswith("axis."):
            cols[name] = col.to_pylist()
        elif name == "crashed":
            if not (pa.types.is_boolean(t) or pa.types.is_integer(t)):
                raise ReportInputError(f"{rpath}: column \"crashed\" has type {t}; expected bool")
            cols[name] = np.array([bool(v) for v in col.to_pylist()], dtype=bool)
        elif name == "status":
            if not pa.types.is_integer(t):
                raise ReportInputError(f"{rpath}: column \"status\" has type {t}; expected uint8")
            cols[name] = np.array([-1 if v is None else int(v) for v in col.to_pylist()], dtype=np.int64)
        elif name in ("cell", "run_index"):
            cols[name] = np.array(col.to_pylist(), dtype=object)
        else:
            if not (pa.types.is_floating(t) or pa.types.is_integer(t)):
                raise ReportInputError(f"{rpath}: column \"{name}\" has type {t}; expected float64")
            cols[name] = np.array([np.nan if v is None else float(v) for v in col.to_pylist()], dtype=float)
    return StudyData(folder, meta, stat, measures, axes, cols, table.num_rows)
