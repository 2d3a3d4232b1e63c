"""The study file (TOML), as typed, frozen, validated models.

A study sweeps a base scenario over axes (Cartesian product of the axes, in file order), runs
``seeds`` replicates per cell and records one row per run::

    [study]
    name = "thesis-tilt"
    base = "thesis-quad"        # a preset name, or a scenario TOML path relative to this file
    seed = 1                    # study seed: run i of every cell has the same wind (common random numbers)
    seeds = 30                  # runs per cell (run indices 0..seeds-1)
    protocol = "thesis"         # "thesis": start on the ground at the origin and climb;
                                # "clean": start at the set-point with the rotors at hover
    settle_s = 10.0             # s, not measured (climb / settling)
    measure_s = 30.0            # s, the measurement window [settle_s, settle_s + measure_s]
    measures = ["delta_att_rad_s", "delta_alt_m", "delta_pos_m"]
    statistic = "mean"          # the per-run summary the report compares
    batch_size = 256            # most vehicles per engine call (and per Dask task)

    [[axis]]
    path = "airframe.tilt_deg"
    values = [0, 10, 20, 30, 40]

    [[axis]]                    # a zipped axis: paths that move together
    name = "rotors"
    zip = [
      { path = "airframe.rotors", values = [3, 4] },
      { path = "airframe.yaw_servo.enabled", values = [true, false] },
    ]

Instead of ``base = ...`` an inline ``[base]`` table holds a scenario (it may ``extends`` a
preset or a file). Errors are :class:`~gustlab.errors.ConfigError` s naming the TOML path
(``axis[1].values``, ``study.seeds``).
"""

from __future__ import annotations

from typing import Any, Literal

from pydantic import model_validator

from ..config._base import Bool, Float, Int, Section, Str, cross_error, field
from ..results import MEASURES

INT64_MAX = 2**63 - 1  # the results' seed and run_index columns are int64
Protocol = Literal["thesis", "clean"]
Design = Literal["paired", "independent"]
Statistic = Literal["mean", "median", "p95", "max", "rms"]
Measure = Literal["delta_att_rad_s", "delta_alt_m", "delta_pos_m"]

#: Default ``settle_s`` per protocol, s.
DEFAULT_SETTLE_S = {"thesis": 10.0, "clean": 5.0}


def _check_values(values: tuple[Any, ...] | None, where: str) -> list[tuple[str, Any, str, str | None]]:
    problems: list[tuple[str, Any, str, str | None]] = []
    if values is None:
        return [(where, None, "a non-empty list of values", "missing (required)")]
    if len(values) == 0:
        problems.append((where, [], "a non-empty list of values", "empty"))
    return problems


class ZipMember(Section):
    """One path of a zipped axis."""

    path: Str = field(..., "Config path that this member sets, e.g. airframe.arm_mass_kg", "–")
    values: tuple[Any, ...] = field(..., "One value per step of the axis (same length as the other members)",
                                    "–", allowed="a non-empty list of values")

    @model_validator(mode="after")
    def _non_empty(self) -> ZipMember:
        problems = _check_values(self.values, "values")
        if problems:
            raise cross_error(problems)
        return self


class Axis(Section):
    """A sweep axis: ``path`` + ``values``, or ``name`` + ``zip`` (paths that move together)."""

    name: Str | None = field(None, "Column name in results.parquet (default: the last path component; "
                                   "required for a zipped axis)", "–", allowed="a string")
    path: Str | None = field(None, "Config path, e.g. airframe.tilt_deg or wind[0].intensity", "–",
                             allowed="a string")
    values: tuple[Any, ...] | None = field(None, "The values of the axis (also its labels)", "–",
                                           allowed="a non-empty list of values")
    zip: tuple[ZipMember, ...] | None = field(None, "Paths that move together; the first one's values label "
                                                    "the axis", "–", allowed="a list of {path, values} tables")

    @model_validator(mode="after")
    def _shape(self) -> Axis:
        if self.zip is None:
            if self.path is None:
                raise cross_error([("path", None, 'path = "section.key" with values = [...], or name + zip',
                                    "missing (required)")])
            problems = _check_values(self.values, "values")
            if problems:
                raise cross_error(problems)
            return self
        if self.path is not None or self.values is not None:
            raise cross_error([("zip", "…", "either path + values or zip, not both", "both given")])
        if not self.zip:
            raise cross_error([("zip", [], "at least one {path, values} member", "empty")])
        if self.name is None:
            raise cross_error([("name", None, "a column name for the zipped axis", "missing (required)")])
        n = len(self.zip[0].values)
        bad: list[tuple[str, Any, str, str | None]] = [(f"zip[{i}].values", list(m.values), f"{n} values (as many as zip[0].values)",
                f"{len(m.values)} values") for i, m in enumerate(self.zip) if len(m.values) != n]
        if bad:
            raise cross_error(bad)
        return self

    @property
    def members(self) -> list[tuple[str, tuple[Any, ...], str]]:
        """(path, values, TOML path of the values) of every member."""
        if self.zip is None:
            assert self.path is not None and self.values is not None
            return [(self.path, self.values, "values")]
        return [(m.path, m.values, f"zip[{i}].values") for i, m in enumerate(self.zip)]

    @property
    def label_values(self) -> tuple[Any, ...]:
        return self.members[0][1]


class StudySettings(Section):
    """The ``[study]`` table."""

    name: Str = field("study", "Short name of the study", "–")
    description: Str = field("", "What the study asks", "–")
    sources: tuple[Str, ...] = field((), "Citations (thesis section, paper)", "–", allowed="a list of strings")
    base: Str | None = field(None, "Base scenario: a preset name or a scenario TOML path relative to the "
                                   "study file (or give an inline [base] table)", "–", allowed="a string")
    seed: Int = field(1, "Study seed; run i of a cell uses the random streams of (seed, i) (≤ 2^63 − 1: "
                         "results.parquet stores it as an int64)", "–", ge=0, le=INT64_MAX)
    seeds: Int = field(30, "Runs per cell (run indices 0..seeds-1)", "–", ge=1, le=1_000_000)
    protocol: Protocol = field("thesis", '"thesis": start on the ground at the origin and climb to the '
                                         'set-point; "clean": start at the set-point with the rotors at hover', "–")
    settle_s: Float | None = field(None, "Time before the measurement window (climb / settling), not measured "
                                         "(default 10 for thesis, 5 for clean)", "s", ge=0.0)
    measure_s: Float = field(30.0, "Length of the measurement window (thesis §7.3: 30 s)", "s", gt=0.0)
    measures: tuple[Measure, ...] = field(MEASURES, "Measures summarised in results.parquet (thesis §7.2)", "–",
                                          allowed="a list of " + ", ".join(f'"{m}"' for m in MEASURES))
    statistic: Statistic = field("mean", "Per-run summary the report compares", "–")
    batch_size: Int = field(256, "Most vehicles per engine call (and per Dask task)", "–", ge=1, le=100_000)
    design: Design = field("paired", '"paired": run i of every cell flies the wind of (seed, i) (common random '
                                     'numbers; paired tests); "independent": cell k uses seed + k (unpaired '
                                     'tests)', "–")
    baseline: Bool = field(True, "Also fly every cell with the wind removed (zero-wind baseline columns)", "–")
    station_radius_m: Float | None = field(None, "A run farther than this from the set-point in the window is "
                                                 "lost-station (default: max(2 m, 20 × arm length))", "m", gt=0.0)
    saturation_max_s: Float = field(2.0, "A run at the tilt limit or with a rotor at a speed limit for longer "
                                         "than this in one stretch of the window is saturated", "s", gt=0.0)
    settle_tolerance_m: Float = field(0.02, "Settled: the mean altitude and horizontal position errors of the "
                                            "window's two halves differ by at most this", "m", gt=0.0)
    event_s: Float | Literal["gust"] | None = field(None, 'Event the event metrics align to: "gust" (the start '
                                                          "of each cell's first gust wind component) or a time",
                                                    "s", allowed='"gust" or a time in the window')
    event_metrics: tuple[Measure, ...] = field((), "Measures reported aligned to the event: peak, time of the "
                                                   "peak, recovery time (needs event_s)", "–",
                                               allowed="a list of " + ", ".join(f'"{m}"' for m in MEASURES))
    envelope_axis: Str | None = field(None, "Axis (numeric labels, e.g. the mean wind speed) whose critical value "
                                            "per design the report gives: the highest label at which ≥ 95 % of runs "
                                            "hold station", "–", allowed="the name of an axis with numeric labels")
    recovery_fraction: Float = field(0.1, "Recovered: δ back within the pre-event level + this fraction of the "
                                          "peak's rise", "–", gt=0.0, lt=1.0)

    @model_validator(mode="after")
    def _events(self) -> StudySettings:
        if self.event_metrics and self.event_s is None:
            raise cross_error([("event_metrics", list(self.event_metrics),
                                'event metrics with an event: set study.event_s ("gust" or a time in s)',
                                "no event given")])
        return self

    @model_validator(mode="after")
    def _measures(self) -> StudySettings:
        if not self.measures:
            raise cross_error([("measures", [], "at least one measure", "empty")])
        dup = sorted({m for m in self.measures if self.measures.count(m) > 1})
        if dup:
            raise cross_error([("measures", list(self.measures), "each measure once", f"repeated: {', '.join(dup)}")])
        return self

    @property
    def settle(self) -> float:
        return DEFAULT_SETTLE_S[self.protocol] if self.settle_s is None else self.settle_s

    @property
    def duration_s(self) -> float:
        return self.settle + self.measure_s


class SineSweep(Section):
    """``[sine_wind]``: a sinusoidal wind added to every cell, one cell per frequency (an axis
    ``frequency_hz``); the report gives gain and phase of the position error per frequency."""

    frequencies_hz: tuple[Float, ...] = field(..., "Frequencies of the sinusoidal wind (one axis label each)", "Hz",
                                              allowed="a non-empty list of frequencies > 0")
    amplitude_mps: Float = field(1.0, "Amplitude of the sinusoidal wind", "m/s", gt=0.0, le=50.0)
    direction_deg: Float = field(0.0, "Azimuth the wind blows toward, CCW from +x world", "deg")

    @model_validator(mode="after")
    def _freqs(self) -> SineSweep:
        problems = _check_values(self.frequencies_hz, "frequencies_hz")
        problems += [(f"frequencies_hz[{i}]", f, "a frequency > 0", None)
                     for i, f in enumerate(self.frequencies_hz) if not f > 0]
        if len(set(self.frequencies_hz)) != len(self.frequencies_hz):
            problems.append(("frequencies_hz", list(self.frequencies_hz), "distinct frequencies", "repeated"))
        if problems:
            raise cross_error(problems)
        return self


class StudyFile(Section):
    """A whole study file: ``[study]``, optional inline ``[base]``, ``[[axis]]`` tables."""

    study: StudySettings = field(..., "Study settings", "table")
    base: dict[str, Any] | None = field(None, "Inline base scenario (may use extends)", "table",
                                        allowed="a scenario table")
    axis: tuple[Axis, ...] = field((), "Sweep axes (Cartesian product, in file order)", "–",
                                   allowed="a list of [[axis]] tables")
    sine_wind: SineSweep | None = field(None, "Sinusoidal wind swept over frequency (an extra last axis "
                                              "frequency_hz)", "table")

    @model_validator(mode="after")
    def _base(self) -> StudyFile:
        if self.base is None and self.study.base is None:
            raise cross_error([("study.base", None, 'a preset name (e.g. "thesis-quad"), a scenario .toml path, '
                                                    "or an inline [base] table", "missing (required)")])
        if self.base is not None and self.study.base is not None:
            raise cross_error([("study.base", self.study.base, "either study.base or an inline [base] table",
                                "both given")])
        return self
