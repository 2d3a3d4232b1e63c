"""The Settings panel's view of a scenario, and back: airframe, fidelity and every wind component;
and the vehicle as the engine built it (what the page draws).

The wind list travels as tables of the config schema (``python/gustlab/config/wind.py``), so the
same scenario validation checks it and its errors name the field (``wind[1].intensity``).
"""

from __future__ import annotations

import typing
from typing import Any

from ..config import Scenario
from ..config.wind import WIND_TYPES
from ..sim import Simulator
from . import protocol as P

WIND_EXAMPLES: dict[str, dict[str, Any]] = {
    "thesis": {"type": "thesis", "direction_deg": 45.0, "intensity": 1.2, "direction_fluctuation": 1.0,
               "intensity_fluctuation": 1.0, "speed_per_intensity_mps": 5.0, "noise_rate_per_s": 0.1},  # Table 1
    "constant": {"type": "constant", "velocity_mps": [3.0, 0.0, 0.0]},
    "gust": {"type": "gust", "amplitude_mps": 3.0, "direction_deg": 0.0, "start_s": 5.0, "rise_time_s": 1.0,
             "hold": False},
    "dryden": {"type": "dryden", "wind_speed_20ft_mps": 5.0, "direction_deg": 0.0, "altitude_m": -1.0,
               "min_airspeed_mps": 1.0},
}
"""What Add puts in the list for each type (complete: wind fields have no defaults)."""


def _kind(annotation: Any) -> str:
    if typing.get_origin(annotation) is tuple:
        return "vec3"
    base = typing.get_args(annotation)[0] if typing.get_origin(annotation) is typing.Annotated else annotation
    return "bool" if base is bool else "number"


def wind_types() -> list[P.WindType]:
    """Every wind component type with its editable fields, read from the config models."""
    out = []
    for tag, model in WIND_TYPES.items():
        fields = [P.WindField(name=name, kind=_kind(f.annotation), unit=(f.json_schema_extra or {}).get("unit", "–"),
                              doc=(f.description or "").rsplit(" [", 1)[0])
                  for name, f in model.model_fields.items() if name != "type"]
        out.append(P.WindType(type=tag, doc=(model.__doc__ or "").strip().splitlines()[0], fields=fields,
                              example=WIND_EXAMPLES[tag]))
    return out


def settings_of(sc: Scenario) -> P.Settings:
    """The Settings panel's view of a scenario."""
    a = sc.airframe
    return P.Settings(rotors=a.rotors, tilt_deg=a.tilt_deg, arm_length_m=a.arm_length_m,
                      center_mass_kg=a.center_mass_kg, arm_mass_kg=a.arm_mass_kg, payload_kg=a.payload_kg,
                      fidelity=sc.fidelity, wind=[c.to_dict() for c in sc.wind])


def apply_settings(sc: Scenario, s: P.Settings) -> Scenario:
    """A new scenario with the Settings laid over ``sc`` (validated; raises ConfigError)."""
    air = {"rotors": s.rotors, "tilt_deg": s.tilt_deg, "arm_length_m": s.arm_length_m,
           "center_mass_kg": s.center_mass_kg, "arm_mass_kg": s.arm_mass_kg, "payload_kg": s.payload_kg}
    if s.rotors == 3:  # a tricopter needs its yaw servo (the config says so if it is off)
        air["yaw_servo"] = {"enabled": True}
    return sc.with_updates({"airframe": air, "fidelity": s.fidelity, "wind": [dict(c) for c in s.wind]})


def model_of(sim: Simulator) -> P.ModelInfo:
    m = sim.model_info
    return P.ModelInfo(mass_kg=float(m["mass_kg"]), rotors=sim.n_rotors,
                       rotor_position_B_m=[tuple(map(float, r)) for r in m["rotor_position_B_m"]],
                       rotor_axis_B=[tuple(map(float, r)) for r in m["rotor_axis_B"]],
                       rotor_spin=[float(x) for x in m["rotor_spin"]],
                       hover_thrust_per_rotor_n=float(m["hover_thrust_per_rotor_n"]),
                       rotor_thrust_max_n=float(m["rotor_thrust_max_n"]),
                       body_size_m=tuple(sim.scenario.airframe.body_size_m))
