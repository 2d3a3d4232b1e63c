"""What the position loops track (mirrors ``ReferenceConfig`` and ``WaypointConfig`` of
``crates/gustlab-core/src/config/reference.rs``): the set-point (hover), waypoints, a circle or a
figure-8, placed at ``control.setpoint_position_m`` and starting there at rest. Defaults, ranges,
units and docs come from the engine's schema. A waypoints reference needs waypoints (checked in
``models.py`` as in validate.rs); that no shape asks for more acceleration than the tilt limit
gives is checked when the engine builds the model.
"""

from __future__ import annotations

from typing import Literal

from ._base import Float, Section, Vec3
from .engine_schema import schema_field, spec

ReferenceKind = Literal["hover", "waypoints", "circle", "lemniscate"]


class WaypointConfig(Section):
    """One waypoint: an offset from the set-point."""

    schema_struct = "WaypointConfig"
    offset_m: Vec3 = schema_field("WaypointConfig", "offset_m")


class ReferenceConfig(Section):
    """What the position loops track."""

    schema_struct = "ReferenceConfig"
    type: ReferenceKind = schema_field("ReferenceConfig", "type")
    radius_m: Float = schema_field("ReferenceConfig", "radius_m")
    period_s: Float = schema_field("ReferenceConfig", "period_s")
    start_s: Float = schema_field("ReferenceConfig", "start_s")
    ramp_s: Float = schema_field("ReferenceConfig", "ramp_s")
    speed_mps: Float = schema_field("ReferenceConfig", "speed_mps")
    waypoints: tuple[WaypointConfig, ...] = schema_field(
        "ReferenceConfig", "waypoints", allowed="a list of at most {} {{offset_m = [x, y, z]}} tables".format(
            spec("ReferenceConfig", "waypoints")["max_items"]))
