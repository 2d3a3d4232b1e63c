"""Wind components (mirrors ``WindComponentConfig``: a list of tables tagged by ``type``).

The components are summed. Directions are azimuths the wind blows *toward*, degrees CCW from +x
world — except the thesis component, whose ``direction_deg`` is in the thesis convention
(§5.1: 0° toward thesis +X, 90° toward thesis +Z = our −y), so a thesis θ is −θ in our frame.

As in config.rs, no wind field has a default: a wind component must state all its parameters.
Ranges, units and docs come from the engine's schema (``ThesisWind`` … ``DrydenWind`` there).
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import Field

from ._base import Bool, Float, Section, Vec3, field
from .engine_schema import schema_field


class ThesisWind(Section):
    """Thesis Algorithm 1: simplex-noise wind, positive-only gusts, direction fluctuation, torques."""

    schema_struct = "ThesisWind"
    type: Literal["thesis"] = field(..., 'Component tag: "thesis"', "–")
    direction_deg: Float = schema_field("ThesisWind", "direction_deg")
    intensity: Float = schema_field("ThesisWind", "intensity")
    direction_fluctuation: Float = schema_field("ThesisWind", "direction_fluctuation")
    intensity_fluctuation: Float = schema_field("ThesisWind", "intensity_fluctuation")
    speed_per_intensity_mps: Float = schema_field("ThesisWind", "speed_per_intensity_mps")
    noise_rate_per_s: Float = schema_field("ThesisWind", "noise_rate_per_s")


class ConstantWind(Section):
    """A steady wind."""

    schema_struct = "ConstantWind"
    type: Literal["constant"] = field(..., 'Component tag: "constant"', "–")
    velocity_mps: Vec3 = schema_field("ConstantWind", "velocity_mps")


class GustWind(Section):
    """Discrete "1 − cosine" gust (MIL-F-8785C)."""

    schema_struct = "GustWind"
    type: Literal["gust"] = field(..., 'Component tag: "gust"', "–")
    amplitude_mps: Float = schema_field("GustWind", "amplitude_mps")
    direction_deg: Float = schema_field("GustWind", "direction_deg")
    start_s: Float = schema_field("GustWind", "start_s")
    rise_time_s: Float = schema_field("GustWind", "rise_time_s")
    hold: Bool = schema_field("GustWind", "hold")


class DrydenWind(Section):
    """Dryden turbulence, MIL-F-8785C / MIL-HDBK-1797 low-altitude model."""

    schema_struct = "DrydenWind"
    type: Literal["dryden"] = field(..., 'Component tag: "dryden"', "–")
    wind_speed_20ft_mps: Float = schema_field("DrydenWind", "wind_speed_20ft_mps")
    direction_deg: Float = schema_field("DrydenWind", "direction_deg")
    altitude_m: Float = schema_field("DrydenWind", "altitude_m")
    min_airspeed_mps: Float = schema_field("DrydenWind", "min_airspeed_mps")


WIND_TYPES: dict[str, type[Section]] = {
    "thesis": ThesisWind,
    "constant": ConstantWind,
    "gust": GustWind,
    "dryden": DrydenWind,
}
"""Tag → model of every wind component."""

WindComponent = Annotated[ThesisWind | ConstantWind | GustWind | DrydenWind, Field(discriminator="type")]
