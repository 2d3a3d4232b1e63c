"""Resolving a study file into cells: the base scenario, the axes and one validated scenario per cell.

Every cell's scenario is built and checked up front — by the config schema and by the engine
(``gustlab._core.validate_config_json``) — so a bad axis value or an impossible combination is
reported, with the TOML path and the reason, before any run starts.
"""

from __future__ import annotations

import hashlib
import itertools
import json
import math
import os
import re
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from .. import _core
from ..config import Scenario, load_preset, load_scenario
from ..config.loading import read_toml_file, scenario_from_dict
from ..config.overrides import _set, parse_key
from ..errors import ConfigError, Problem, format_value
from .options import SINE_AXIS, cell_options, sine_axis
from .spec import Axis, SineSweep, StudyFile, StudySettings

#: Config paths the study itself sets (from its protocol and window); an axis may not sweep them.
PROTOCOL_PATHS = ("run", "run.duration_s", "run.measure_start_s", "run.seed",
                  "initial", "initial.position_m", "initial.rotors_at_hover")


_MAX_PROBLEMS = 20


@dataclass(frozen=True)
class ResolvedAxis:
    """An axis after validation. ``labels[j]`` names step j; ``values[m][j]`` is what member m sets."""

    name: str
    paths: tuple[str, ...]
    values: tuple[tuple[Any, ...], ...]
    labels: tuple[Any, ...]
    label_type: str  # "bool" | "int" | "float" | "string": the Arrow type of the column

    def to_dict(self) -> dict[str, Any]:
        return {"name": self.name, "paths": list(self.paths), "labels": list(self.labels),
                "label_type": self.label_type, "values": {p: list(v) for p, v in zip(self.paths, self.values)}}


@dataclass(frozen=True)
class Cell:
    """One combination of axis steps: ``labels`` (axis name → label), ``settings`` (path → value)."""

    index: int
    steps: tuple[int, ...]
    labels: dict[str, Any]
    settings: dict[str, Any]
    scenario: Scenario = field(repr=False)
    options: dict[str, Any] = field(default_factory=dict, repr=False)  # per-run measure options (JSON-able)

    def describe(self) -> str:
        return ", ".join(f"{k}={format_value(v)}" for k, v in self.labels.items()) or "base"


@dataclass(frozen=True)
class Study:
    """A validated study: settings, base scenario, axes and cells (Cartesian product, file order)."""

    settings: StudySettings
    base: Scenario
    axes: tuple[ResolvedAxis, ...]
    cells: tuple[Cell, ...]
    source: str | None = None
    sine: SineSweep | None = None  # the [sine_wind] table, if any

    @property
    def n_runs(self) -> int:
        return len(self.cells) * self.settings.seeds

    @property
    def window_s(self) -> tuple[float, float]:
        s = self.settings
        return (s.settle, s.settle + s.measure_s)

    def fingerprint_inputs(self) -> dict[str, Any]:
        """Everything that decides the rows of results.parquet (names and descriptions do not)."""
        s = self.settings
        return {
            "format": 1,
            "seed": s.seed,
            "seeds": s.seeds,
            "batch_size": s.batch_size,
            "protocol": s.protocol,
            "window_s": list(self.window_s),
            "measures": list(s.measures),
            "design": s.design,
            "baseline": s.baseline,
            "options": [c.options for c in self.cells],
            "axes": [{"name": a.name, "paths": list(a.paths), "labels": list(a.labels)} for a in self.axes],
            "cells": [_digest(_scenario_key(c.scenario)) for c in self.cells],
        }

    @property
    def fingerprint(self) -> str:
        return _digest(self.fingerprint_inputs())

    def to_dict(self) -> dict[str, Any]:
        """The resolved study (for study.json): settings, base scenario, axes, every cell."""
        return {
            "settings": {**self.settings.to_dict(), "settle_s": self.settings.settle},
            "duration_s": self.settings.duration_s,
            "window_s": list(self.window_s),
            "base": self.base.to_dict(),
            "axes": [a.to_dict() for a in self.axes],
            "cells": [{"cell": c.index, "labels": c.labels, "overrides": c.settings, "options": c.options}
                      for c in self.cells],
            "sine_wind": self.sine.to_dict() if self.sine is not None else None,
        }


def _scenario_key(sc: Scenario) -> dict[str, Any]:
    d = sc.to_dict()
    d.pop("meta", None)
    return d


def _digest(data: Any) -> str:
    text = json.dumps(data, sort_keys=True, separators=(",", ":"), allow_nan=True)
    return hashlib.sha256(text.encode()).hexdigest()


# -- loading -----------------------------------------------------------------------------------
def load_study(path: str | os.PathLike[str]) -> Study:
    """Read, validate and resolve a study TOML file (raises ConfigError naming the TOML path)."""
    p = Path(path)
    data = read_toml_file(p)
    try:
        return study_from_dict(data, base_dir=p.parent)
    except ConfigError as err:
        raise (err.with_source(str(p)) if not err.source else err) from None


def study_from_dict(data: Mapping[str, Any], *, base_dir: Path | None = None) -> Study:
    """Validate and resolve a study given as a dict (the TOML structure)."""
    spec = StudyFile.model_validate(dict(data))
    base = _load_base(spec, base_dir or Path.cwd())
    axes = _resolve_axes(spec.axis, base)
    raw_axes = spec.axis
    if spec.sine_wind is not None:
        raw, resolved = sine_axis(spec.sine_wind, base, spec.study, [a.name for a in axes])
        axes, raw_axes = (*axes, resolved), (*raw_axes, raw)
    _check_envelope_axis(spec.study, axes)
    cells = _build_cells(spec.study, base, axes, raw_axes, spec.sine_wind)
    return Study(settings=spec.study, base=base, axes=axes, cells=cells, sine=spec.sine_wind)


def _check_envelope_axis(s: StudySettings, axes: tuple[ResolvedAxis, ...]) -> None:
    if s.envelope_axis is None:
        return
    numeric = [a.name for a in axes if a.label_type in ("int", "float")]
    if s.envelope_axis not in numeric:
        names = ", ".join(f'"{n}"' for n in numeric) or "none (no axis has numeric labels)"
        known = any(a.name == s.envelope_axis for a in axes)
        raise ConfigError("study.envelope_axis", s.envelope_axis, f"the name of an axis with numeric labels: {names}",
                          reason="its labels are not numbers" if known else "no such axis")


def _load_base(spec: StudyFile, base_dir: Path) -> Scenario:
    if spec.base is not None:
        try:
            return scenario_from_dict(spec.base, base_dir=base_dir)
        except ConfigError as err:
            raise ConfigError(problems=[Problem(f"base.{p.field}" if not p.field.startswith("<") else "base",
                                                p.value, p.allowed, p.reason, p.line) for p in err.problems]) from None
    name = spec.study.base
    assert name is not None
    if name.endswith(".toml") or "/" in name or os.sep in name:
        path = Path(name) if Path(name).is_absolute() else base_dir / name
        if not path.exists():
            raise ConfigError("study.base", name, "a preset name or an existing scenario .toml file "
                              "(relative to the study file)", reason=f"file not found: {path}")
        return load_scenario(path)
    try:
        return load_preset(name)
    except ConfigError as err:
        if err.field == "preset":
            raise ConfigError("study.base", name, err.allowed, reason="unknown preset") from None
        raise


def _label_type(values: tuple[Any, ...]) -> str:
    if all(isinstance(v, bool) for v in values):
        return "bool"
    if all(isinstance(v, int) and not isinstance(v, bool) for v in values):
        return "int"
    if all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in values):
        return "float"
    return "string"


def _label(value: Any, kind: str) -> Any:
    if kind == "float":
        return float(value)
    if kind == "string":
        return value if isinstance(value, str) else format_value(value, limit=200)
    return value


def _resolve_axes(axes: tuple[Axis, ...], base: Scenario) -> tuple[ResolvedAxis, ...]:
    problems: list[Problem] = []
    out: list[ResolvedAxis] = []
    seen_paths: dict[str, str] = {}
    seen_names: dict[str, int] = {}
    data = base.to_dict()
    for i, ax in enumerate(axes):
        paths: list[str] = []
        for path, values, where in ax.members:
            tpath = f"axis[{i}].path" if ax.zip is None else f"axis[{i}].{where.rsplit('.', 1)[0]}.path"
            try:
                key = parse_key(path)
            except ConfigError as err:
                problems.append(Problem(tpath, path, err.allowed, err.problems[0].reason))
                continue
            norm = _norm_path(key)
            if norm in PROTOCOL_PATHS or any(norm.startswith(p + "[") for p in PROTOCOL_PATHS):
                problems.append(Problem(tpath, path, "a config path the study does not set itself",
                                        "set by the study (protocol, settle_s, measure_s, seed)"))
                continue
            if norm in seen_paths:
                problems.append(Problem(tpath, path, "each path on one axis only",
                                        f"already swept by {seen_paths[norm]}"))
                continue
            try:
                _set(json.loads(json.dumps(data)), key, values[0])
            except ConfigError as err:
                problems.append(Problem(tpath, path, err.allowed, err.problems[0].reason or "unknown path"))
                continue
            for j, v in enumerate(values):
                if v is None or (isinstance(v, float) and not math.isfinite(v)):
                    problems.append(Problem(f"axis[{i}].{where}[{j}]", v, "a finite value", "not a finite value"))
            seen_paths[norm] = f"axis[{i}]"
            paths.append(norm)
        if len(paths) != len(ax.members):
            continue
        labels_raw = ax.label_values
        kind = _label_type(labels_raw)
        labels = tuple(_label(v, kind) for v in labels_raw)
        name = ax.name or _last_name(parse_key(ax.members[0][0]))
        tname = f"axis[{i}].name"
        if len(set(map(repr, labels))) != len(labels):
            dup = sorted({format_value(v) for v in labels if labels.count(v) > 1})
            problems.append(Problem(f"axis[{i}].{ax.members[0][2]}", list(labels_raw), "distinct values (they label "
                                    "the rows)", f"repeated: {', '.join(dup)}"))
        if name in seen_names:
            problems.append(Problem(tname, name, "a name no other axis has",
                                    f"same name as axis[{seen_names[name]}]; set name = \"...\""))
        seen_names[name] = i
        out.append(ResolvedAxis(name, tuple(paths), tuple(tuple(m[1]) for m in ax.members), labels, kind))
    if problems:
        raise ConfigError(problems=problems)
    return tuple(out)


def _norm_path(key: list[str | int]) -> str:
    from ..config.schema import format_path

    return format_path(key)


def _last_name(key: list[str | int]) -> str:
    names = [k for k in key if isinstance(k, str)]
    return names[-1]


def _apply_protocol(data: dict[str, Any], s: StudySettings) -> None:
    run = dict(data.get("run", {}))
    run.update(duration_s=s.duration_s, measure_start_s=s.settle, seed=s.seed)
    data["run"] = run
    init = dict(data.get("initial", {}))
    if s.protocol == "thesis":
        init.update(position_m=[0.0, 0.0, 0.0], velocity_mps=[0.0, 0.0, 0.0], rotors_at_hover=False)
    else:
        init.update(position_m=list(data["control"]["setpoint_position_m"]), velocity_mps=[0.0, 0.0, 0.0],
                    rotors_at_hover=True)
    data["initial"] = init


def _build_cells(s: StudySettings, base: Scenario, axes: tuple[ResolvedAxis, ...], raw: tuple[Axis, ...],
                 sine: SineSweep | None = None) -> tuple[Cell, ...]:
    problems: list[Problem] = []
    cells: list[Cell] = []
    base_data = base.to_dict()
    for index, steps in enumerate(itertools.product(*(range(len(a.labels)) for a in axes))):
        data = json.loads(json.dumps(base_data))
        settings: dict[str, Any] = {}
        where: dict[str, str] = {}  # config path → TOML path of the value that set it
        for i, (ax, j) in enumerate(zip(axes, steps)):
            for (path, values), (_, _, tpath) in zip(zip(ax.paths, ax.values), raw[i].members):
                _set(data, parse_key(path), values[j])
                settings[path] = values[j]
                where[path] = f"axis[{i}].{tpath}[{j}]"
        labels = {ax.name: ax.labels[j] for ax, j in zip(axes, steps)}
        _apply_protocol(data, s)
        cell_text = ", ".join(f"{k}={format_value(v)}" for k, v in labels.items()) or "base"
        try:
            sc = Scenario.model_validate(data)
        except ConfigError as err:
            for p in err.problems:
                # The run length is the study's window: name settle_s / measure_s, not run.duration_s.
                window = _window_problems(data["run"].get("telemetry_hz"), s, index, cell_text) \
                    if p.field == "run.duration_s" else []
                problems.extend(window or [_attribute(p, where, index, cell_text)])
            continue
        try:
            _core.validate_config_json(sc.to_core_json())
        except _core.CoreConfigError as err:
            fld, msg = err.args if len(err.args) == 2 else ("config", str(err))
            value: Any = "…"
            m = re.match(r"got (.+?); (.*)", str(msg), re.S)
            if m:  # the engine's messages read "got <value>; <reason>"
                value, msg = m.group(1), m.group(2)
            problems.append(_attribute(Problem(str(fld), value, "a configuration the engine can build",
                                               f"rejected by the engine: {msg}"), where, index, cell_text))
            continue
        problems.extend(_window_problems(sc.run.telemetry_hz, s, index, cell_text))
        options, opt_problems = cell_options(sc, s, sine, labels.get(SINE_AXIS) if sine else None, index, cell_text)
        problems.extend(opt_problems)
        cells.append(Cell(index, steps, labels, settings, sc, options))
    if problems:
        unique: list[Problem] = []
        for p in problems:
            if p not in unique:
                unique.append(p)
        if len(unique) > _MAX_PROBLEMS:
            extra = len(unique) - _MAX_PROBLEMS
            unique = unique[:_MAX_PROBLEMS] + [Problem("…", f"{extra} more", "see above", "further problems")]
        raise ConfigError(problems=unique)
    return tuple(cells)


def _attribute(p: Problem, where: dict[str, str], index: int, cell_text: str) -> Problem:
    """A cell's problem, named by the axis value that caused it (or as an impossible combination)."""
    for path, tpath in where.items():
        if p.field == path or p.field.startswith(path + ".") or p.field.startswith(path + "["):
            reason = f"invalid {p.field}" + (f": {p.reason}" if p.reason else "")
            return Problem(tpath, p.value, p.allowed, reason)
    if p.field.startswith(("run.", "initial.")):
        return Problem(f"study (protocol/window) → {p.field}", p.value, p.allowed, p.reason)
    reason = "impossible combination" + (f": {p.reason}" if p.reason else "")
    return Problem(f"cell {index} ({cell_text}) → {p.field}", p.value, p.allowed, reason)


def _window_problems(telemetry_hz: Any, s: StudySettings, index: int, cell_text: str) -> list[Problem]:
    """settle_s and measure_s must be whole numbers of telemetry samples (and so of physics steps)."""
    if isinstance(telemetry_hz, bool) or not isinstance(telemetry_hz, (int, float)) or not telemetry_hz > 0:
        return []  # the scenario validation names a bad telemetry rate
    period = 1.0 / telemetry_hz
    out = []
    for name, value in (("study.settle_s", s.settle), ("study.measure_s", s.measure_s)):
        k = value / period
        if abs(k - round(k)) > 1e-6:
            out.append(Problem(name, value, f"a multiple of the telemetry period {period:g} s "
                                            f"(run.telemetry_hz = {telemetry_hz:g})",
                               f"not a whole number of samples (cell {index}: {cell_text})"))
    return out
