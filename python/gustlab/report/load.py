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
    per_run_statistic: bool = True  # the compared column is <column>_<statistic> (else <column> itself)

    def value_column(self, statistic: str) -> str:
        return f"{self.column}_{statistic}" if self.per_run_statistic else self.column

    def part_columns(self, statistic: str) -> dict[str, str]:
        """Columns summarised beside the compared one: offset, fluctuation, zero-wind baseline."""
        if not self.per_run_statistic:
            return {}
        return {"offset": f"{self.column}_offset", "fluctuation": f"{self.column}_fluctuation",
                "baseline": f"baseline_{self.column}_{statistic}"}


MEASURES: dict[str, Measure] = {
    "delta_att_rad_s": Measure("delta_att_rad_s", "δ_att", r"$\delta_{att}$", "rad/s", "attitude"),
    "delta_alt_m": Measure("delta_alt_m", "δ_alt", r"$\delta_{alt}$", "m", "altitude"),
    "delta_pos_m": Measure("delta_pos_m", "δ_pos", r"$\delta_{pos}$", "m", "position"),
}
EVENT_METRICS = {"peak": ("peak after the event", "peak", "{u}"),
                 "recovery_s": ("recovery time after the event", "recovery", "s")}


def event_measure(base: Measure, kind: str) -> Measure:
    """The event-aligned metric ``kind`` ("peak", "recovery_s") of a δ measure."""
    what, short, unit = EVENT_METRICS[kind]
    sub = base.tex.strip("$")
    tex = rf"$\mathrm{{{short}}}\ {sub}$" if kind == "peak" else rf"$t_{{rec}}({sub})$"
    return Measure(f"{base.column}_event_{kind}", f"{short} {base.symbol}", tex, unit.format(u=base.unit),
                   what, per_run_statistic=False)


_ALIASES = {alias: key for key, m in MEASURES.items()
            for alias in (key, m.symbol, m.symbol.replace("δ", "delta"), m.what)}

# Friendlier names of common axes in sentences ("rotor count has …"); unknown axes use their name.
AXIS_TITLES = {"rotors": "rotor count", "tilt_deg": "tilt angle", "tilt": "tilt angle", "fidelity": "fidelity",
               "mass": "mass", "mass_mode": "mass mode", "mass_kg": "mass", "wind": "wind",
               "wind_mps": "mean wind speed", "frequency_hz": "wind frequency", "controller": "controller",
               "gust_length_s": "gust rise time", "gust_mps": "gust amplitude"}
# Figure labels: the quantity's name and symbol (the unit comes from the config schema or the name).
AXIS_SYMBOLS = {"rotors": "rotor count n", "tilt_deg": "tilt ψ", "frequency_hz": "wind frequency f",
                "wind_mps": "mean wind speed", "mass_kg": "mass m", "gust_length_s": "gust rise time",
                "gust_mps": "gust amplitude"}
AXIS_UNITS = {"tilt_deg": "°", "mass_kg": "kg"}
_SUFFIX_UNITS = {"_deg": "°", "_mps": "m/s", "_hz": "Hz", "_s": "s", "_kg": "kg", "_m": "m"}
_UNIT_TEXT = {"deg": "°", "–": "", "-": ""}


def _short_path(path: str) -> str:
    """``airframe.yaw_servo.enabled`` → ``yaw_servo``; ``control.rate_hz`` → ``rate_hz``."""
    parts = path.split(".")
    return parts[-2] if parts[-1] == "enabled" and len(parts) > 1 else parts[-1]


def schema_unit(path: str) -> str:
    """Unit of a config path from the scenario schema ("" if dimensionless or unknown)."""
    from ..config import Scenario
    from ..config.overrides import parse_key
    from ..config.schema import locate

    try:
        info = locate(Scenario, parse_key(path)).info
    except Exception:  # noqa: BLE001 - a path the schema does not know simply has no unit
        return ""
    extra = info.json_schema_extra if info is not None and isinstance(info.json_schema_extra, dict) else {}
    unit = str(extra.get("unit", ""))
    return _UNIT_TEXT.get(unit, unit)


@dataclass(frozen=True)
class Axis:
    name: str
    labels: tuple[Any, ...]
    paths: tuple[str, ...] = ()
    values: dict[str, list[Any]] = field(default_factory=dict, compare=False, hash=False)

    @property
    def column(self) -> str:
        return f"axis.{self.name}"

    @property
    def title(self) -> str:
        return AXIS_TITLES.get(self.name, self.name)

    @property
    def numeric(self) -> bool:
        return all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in self.labels)

    @property
    def unit(self) -> str:
        if self.name in AXIS_UNITS:
            return AXIS_UNITS[self.name]
        first = self.paths[0] if self.paths else ""
        unit = schema_unit(first) if first and first != "wind" else ""
        if not unit:
            unit = next((u for suf, u in _SUFFIX_UNITS.items() if self.name.endswith(suf)), "")
        return unit

    @property
    def companions(self) -> list[str]:
        """The other paths of a zipped axis (they move with the labelled one)."""
        return [p for p in self.paths[1:] if p in self.values]

    @property
    def label(self) -> str:
        """Axis label by meaning: "tilt ψ [°]", "fidelity (control.controller, control.rate_hz)"."""
        text = AXIS_SYMBOLS.get(self.name, self.title)
        if self.unit and self.numeric:
            text += f" [{self.unit}]"
        comp = [_short_path(p) for p in self.companions]
        if comp:
            text += " (with " + ", ".join(comp) + ")"
        return text

    def _companion_text(self, label: Any) -> str:
        try:
            j = list(self.labels).index(label)
        except ValueError:
            return ""
        bits = []
        for p in self.companions:
            vals = self.values[p]
            if j < len(vals) and isinstance(vals[j], bool):
                if vals[j]:  # a switch: name it where it is on
                    bits.append(_short_path(p))
            elif j < len(vals) and not isinstance(vals[j], (list, dict)):
                u = schema_unit(p)
                bits.append(format_label(vals[j]) + (f" {u}" if u and u != "°" else u))
        return ", ".join(bits)

    def tick(self, label: Any) -> str:
        comp = self._companion_text(label)
        return format_label(label) + (f"\n({comp})" if comp else "")

    def label_of(self, label: Any) -> str:
        """``fidelity = physical (pid, 500 Hz)``, ``tilt ψ = 20°``."""
        comp = self._companion_text(label)
        unit = self.unit if self.numeric else ""
        sep = "" if unit == "°" else " "
        return f"{self.name} = {format_label(label)}" + (f"{sep}{unit}" if unit else "") + (f" ({comp})" if comp else "")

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
    design: str = "independent"  # "paired" when study.json says its cells share common random numbers

    @property
    def window_s(self) -> tuple[float, float] | None:
        w: Any = self.meta.get("window_s")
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
        paths = tuple(a["paths"]) if isinstance(a.get("paths"), list) else ()
        values = a["values"] if isinstance(a.get("values"), dict) else {}
        axes.append(Axis(a["name"], tuple(a["labels"]), paths, values))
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
    study = s if isinstance(s := meta.get("study"), dict) else {}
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
    extra = [c for c in table.column_names if c not in needed]
    for name in needed + extra:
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
        elif name == "cell":
            cols[name] = np.array(col.to_pylist(), dtype=object)
        elif name == "run_index":
            cols[name] = np.array(col.to_pylist(), dtype=np.int64)
        elif pa.types.is_boolean(t):
            cols[name] = np.array([bool(v) for v in col.to_pylist()], dtype=bool)
        elif pa.types.is_floating(t) or pa.types.is_integer(t):
            cols[name] = np.array([np.nan if v is None else float(v) for v in col.to_pylist()], dtype=float)
        elif name in needed:
            raise ReportInputError(f"{rpath}: column \"{name}\" has type {t}; expected float64")
    settings = s if isinstance(s := study.get("settings"), dict) else {}
    for kind in ("peak", "recovery_s"):
        for m in list(resolve_measures(settings["event_metrics"])) if settings.get("event_metrics") else []:
            em = event_measure(m, kind)
            if em.column in cols:
                measures.append(em)
    design = d if isinstance(d := meta.get("design"), str) and d in ("paired", "independent") else "independent"
    return StudyData(folder, meta, stat, measures, axes, cols, table.num_rows, design)
