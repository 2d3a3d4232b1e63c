"""``Scenario``: the user-facing file — ``[meta]`` + ``[run]`` + every SimConfig section at top level.

A scenario TOML looks like::

    fidelity = "thesis"
    [meta]
    name = "thesis-quad"
    description = "..."
    sources = ["thesis §7.1 Table 1"]
    [run]
    duration_s = 30.0
    [airframe]
    rotors = 4
    [[wind]]
    type = "thesis"
    ...
"""

from __future__ import annotations

from typing import Any, Sequence

from pydantic import model_validator

from ._base import USIZE_MAX, Float, Int, Section, Str, cross_error, field
from .models import SIM_SECTIONS, SimConfig, SimSections
from .physics import dividing_rates, rate_divides


class Meta(Section):
    """What the scenario is and where its numbers come from."""

    name: Str = field("untitled", "Short name of the scenario (presets: the preset name)", "–")
    description: Str = field("", "One-line description (the first line is what list_presets shows)", "–")
    sources: tuple[Str, ...] = field((), "Citations for the numbers used (paper/thesis section, table, URL)", "–",
                                     allowed="a list of strings")


class Run(Section):
    """How long to run, with which seed, what to record and measure."""

    duration_s: Float = field(30.0, "Simulated duration of a run (thesis §7.3: 30 s)", "s", gt=0.0)
    seed: Int = field(1, "Study seed; each vehicle's random streams derive from (seed, run index)", "–",
                      ge=0, le=USIZE_MAX)
    telemetry_hz: Float = field(100.0, "Telemetry sample rate; must divide the physics rate 1/simulation.dt_s "
                                "evenly (and so be ≤ it)", "Hz", gt=0.0)
    measure_start_s: Float = field(0.0, "Start of the measurement window (simulation time); must be < duration_s",
                                   "s", ge=0.0)

    @model_validator(mode="after")
    def _window(self) -> "Run":
        if not self.measure_start_s < self.duration_s:
            raise cross_error([("measure_start_s", self.measure_start_s,
                                f"0 ≤ measure_start_s < run.duration_s ({self.duration_s:g})", None)])
        return self


class Scenario(SimSections):
    """A runnable scenario: metadata, run settings and the SimConfig sections."""

    meta: Meta = field(Meta(), "Name, description and sources", "table")
    run: Run = field(Run(), "Duration, seed, telemetry rate, measurement window", "table")

    @model_validator(mode="after")
    def _telemetry_rate(self) -> "Scenario":
        dt = self.simulation.dt_s
        if not rate_divides(self.run.telemetry_hz, dt):
            raise cross_error([(
                "run.telemetry_hz", self.run.telemetry_hz,
                f"a rate ≤ 1/simulation.dt_s = {1.0 / dt:g} Hz dividing it evenly, e.g. {dividing_rates(dt)}",
                f"does not divide the physics rate 1/simulation.dt_s = {1.0 / dt:g} Hz evenly",
            )])
        return self

    @property
    def sim_config(self) -> SimConfig:
        """The SimConfig part (what the engine is built from)."""
        data = {name: getattr(self, name) for name in SIM_SECTIONS}
        return SimConfig.model_construct(**data)

    def to_core_json(self) -> str:
        """Exact serde JSON of :attr:`sim_config` for the engine (every field of config.rs)."""
        return self.sim_config.to_core_json()

    def to_toml(self) -> str:
        """The fully resolved scenario as TOML; ``load_scenario`` of it gives an equal Scenario."""
        from .toml_writer import scenario_to_toml

        return scenario_to_toml(self)

    def with_overrides(self, overrides: Sequence[str] | str) -> "Scenario":
        """A new scenario with ``key.path=value`` overrides applied (and fully re-validated)."""
        from .overrides import apply_overrides

        return apply_overrides(self, overrides)

    def with_updates(self, updates: dict[str, Any]) -> "Scenario":
        """A new scenario with a nested dict of changes laid over this one (re-validated)."""
        from .overrides import deep_merge

        return Scenario.model_validate(deep_merge(self.to_dict(), updates))
