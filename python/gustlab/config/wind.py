"""Wind components (mirrors ``WindComponentConfig``: a list of tables tagged by ``type``).

The components are summed. Directions are azimuths the wind blows *toward*, degrees CCW from +x
world — except the thesis component, whose ``direction_deg`` is in the thesis convention
(§5.1: 0° toward thesis +X, 90° toward thesis +Z = our −y), so a thesis θ is −θ in our frame.

As in config.rs, no wind field has a default: a wind component must state all its parameters.
"""

from __future__ import annotations

import math
from typing import Annotated, Literal, Union

from pydantic import Field, model_validator

from ._base import Bool, Float, Section, Vec3, cross_error, field


class ThesisWind(Section):
    """Thesis Algorithm 1: simplex-noise wind, positive-only gusts, direction fluctuation, torques."""

    type: Literal["thesis"] = field(..., 'Component tag: "thesis"', "–")
    direction_deg: Float = field(..., "Wind direction in the thesis convention (−θ is our azimuth; Table 1: 45)",
                                 "deg")
    intensity: Float = field(..., "Thesis wind intensity (Table 1: 1.2)", "thesis units", ge=0.0, le=100.0)
    direction_fluctuation: Float = field(..., "Thesis direction-fluctuation speed (Table 1: 1)", "thesis units",
                                         ge=0.0, le=1000.0)
    intensity_fluctuation: Float = field(..., "Thesis intensity-fluctuation speed (Table 1: 1)", "thesis units",
                                         ge=0.0, le=1000.0)
    speed_per_intensity_mps: Float = field(..., "Physical fidelity only: wind speed per unit of intensity", "m/s",
                                           ge=0.0, le=100.0)
    noise_rate_per_s: Float = field(..., "Noise coordinate advanced per second per unit of fluctuation speed",
                                    "1/s", ge=0.0, le=1000.0)


class ConstantWind(Section):
    """A steady wind."""

    type: Literal["constant"] = field(..., 'Component tag: "constant"', "–")
    velocity_mps: Vec3 = field(..., "Wind velocity, world frame (speed |v| ≤ 100)", "m/s",
                               allowed="3 finite numbers with speed ≤ 100")

    @model_validator(mode="after")
    def _speed_limit(self) -> "ConstantWind":
        speed = math.sqrt(sum(x * x for x in self.velocity_mps))
        if not speed <= 100.0:
            raise cross_error([("velocity_mps", list(self.velocity_mps), "speed |velocity_mps| ≤ 100",
                                f"speed {speed:.6g} m/s")])
        return self


class GustWind(Section):
    """Discrete "1 − cosine" gust (MIL-F-8785C)."""

    type: Literal["gust"] = field(..., 'Component tag: "gust"', "–")
    amplitude_mps: Float = field(..., "Peak gust speed", "m/s", ge=0.0, le=100.0)
    direction_deg: Float = field(..., "Azimuth the gust blows toward, CCW from +x world", "deg")
    start_s: Float = field(..., "Gust start time", "s", ge=0.0)
    rise_time_s: Float = field(..., "Time from start to the peak", "s", gt=0.0)
    hold: Bool = field(..., "true: the gust stays at its peak (MIL-F-8785C ramp); false: it falls back to zero", "–")


class DrydenWind(Section):
    """Dryden turbulence, MIL-F-8785C / MIL-HDBK-1797 low-altitude model."""

    type: Literal["dryden"] = field(..., 'Component tag: "dryden"', "–")
    wind_speed_20ft_mps: Float = field(..., "Wind speed at 20 ft (6.1 m); sets the intensities", "m/s",
                                       ge=0.0, le=50.0)
    direction_deg: Float = field(..., "Azimuth the mean wind blows toward, CCW from +x world; aligns the u axis",
                                 "deg")
    altitude_m: Float = field(..., "Fixed altitude for scales and intensities; negative = use the vehicle's "
                              "altitude", "m", ge=-1.0, le=304.8)
    min_airspeed_mps: Float = field(..., "Lowest airspeed used to turn spatial into temporal scales (hover)", "m/s",
                                    ge=0.1, le=100.0)


WIND_TYPES: dict[str, type[Section]] = {
    "thesis": ThesisWind,
    "constant": ConstantWind,
    "gust": GustWind,
    "dryden": DrydenWind,
}
"""Tag → model of every wind component."""

WindComponent = Annotated[Union[ThesisWind, ConstantWind, GustWind, DrydenWind], Field(discriminator="type")]
