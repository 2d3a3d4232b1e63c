"""Control modes, set-points and gains (mirrors ``ControlConfig``, ``CascadedPidConfig``,
``ThesisPidConfig``, ``Se3Config``, ``IndiConfig``, ``PidGains`` and ``ControllerKind``; defaults, ranges, units and docs from the
engine's schema)."""

from __future__ import annotations

from typing import Literal

from ._base import Bool, Float, Section, Vec3
from .engine_schema import schema_field

ControllerKind = Literal["thesis-pid", "pid", "se3", "indi", "open-loop"]


class PidGains(Section):
    """Gains of one PID element; units depend on the loop (see the loop's description)."""

    schema_struct = "PidGains"
    kp: Float = schema_field("PidGains", "kp")
    ki: Float = schema_field("PidGains", "ki")
    kd: Float = schema_field("PidGains", "kd")


def _loop(struct: str, name: str) -> PidGains:
    return schema_field(struct, name, model=PidGains)


class CascadedPidConfig(Section):
    """Gains of the cascaded, dt-aware ``pid`` controller."""

    schema_struct = "CascadedPidConfig"
    position: PidGains = _loop("CascadedPidConfig", "position")
    altitude: PidGains = _loop("CascadedPidConfig", "altitude")
    attitude: PidGains = _loop("CascadedPidConfig", "attitude")
    yaw: PidGains = _loop("CascadedPidConfig", "yaw")
    rate: PidGains = _loop("CascadedPidConfig", "rate")
    yaw_rate: PidGains = _loop("CascadedPidConfig", "yaw_rate")
    derivative_cutoff_hz: Float = schema_field("CascadedPidConfig", "derivative_cutoff_hz")
    max_horizontal_accel_mps2: Float = schema_field("CascadedPidConfig", "max_horizontal_accel_mps2")
    max_rate_rad_s: Float = schema_field("CascadedPidConfig", "max_rate_rad_s")
    integral_limit_fraction: Float = schema_field("CascadedPidConfig", "integral_limit_fraction")
    max_angular_accel_rad_s2: Float = schema_field("CascadedPidConfig", "max_angular_accel_rad_s2")
    max_horizontal_speed_mps: Float = schema_field("CascadedPidConfig", "max_horizontal_speed_mps")
    max_vertical_speed_mps: Float = schema_field("CascadedPidConfig", "max_vertical_speed_mps")


class ThesisPidConfig(Section):
    """Gains of the thesis's frame-based PID (Algorithm 2, Table 1)."""

    schema_struct = "ThesisPidConfig"
    attitude: PidGains = _loop("ThesisPidConfig", "attitude")
    altitude: PidGains = _loop("ThesisPidConfig", "altitude")
    position: PidGains = _loop("ThesisPidConfig", "position")
    yaw: PidGains = _loop("ThesisPidConfig", "yaw")


class Se3Config(Section):
    """Gains of the geometric ``se3`` tracking controller (Lee, Leok & McClamroch 2010)."""

    schema_struct = "Se3Config"
    position: PidGains = _loop("Se3Config", "position")
    altitude: PidGains = _loop("Se3Config", "altitude")
    attitude_kr: Float = schema_field("Se3Config", "attitude_kr")
    rate_kw: Float = schema_field("Se3Config", "rate_kw")
    yaw_kr: Float = schema_field("Se3Config", "yaw_kr")
    yaw_kw: Float = schema_field("Se3Config", "yaw_kw")
    integral_limit_mps2: Float = schema_field("Se3Config", "integral_limit_mps2")
    max_horizontal_speed_mps: Float = schema_field("Se3Config", "max_horizontal_speed_mps")
    max_vertical_speed_mps: Float = schema_field("Se3Config", "max_vertical_speed_mps")
    max_rate_rad_s: Float = schema_field("Se3Config", "max_rate_rad_s")


class IndiConfig(Section):
    """Gains of the ``indi`` controller: incremental nonlinear dynamic inversion (Smeur, Chu & de Croon
    2016) with an incremental acceleration loop (Tal & Karaman 2021)."""

    schema_struct = "IndiConfig"
    position: PidGains = _loop("IndiConfig", "position")
    altitude: PidGains = _loop("IndiConfig", "altitude")
    attitude_kr: Float = schema_field("IndiConfig", "attitude_kr")
    rate_kw: Float = schema_field("IndiConfig", "rate_kw")
    yaw_kr: Float = schema_field("IndiConfig", "yaw_kr")
    yaw_kw: Float = schema_field("IndiConfig", "yaw_kw")
    filter_cutoff_hz: Float = schema_field("IndiConfig", "filter_cutoff_hz")
    integral_limit_mps2: Float = schema_field("IndiConfig", "integral_limit_mps2")
    max_horizontal_speed_mps: Float = schema_field("IndiConfig", "max_horizontal_speed_mps")
    max_vertical_speed_mps: Float = schema_field("IndiConfig", "max_vertical_speed_mps")
    max_rate_rad_s: Float = schema_field("IndiConfig", "max_rate_rad_s")


class ControlConfig(Section):
    """Control modes, set-points and controller gains."""

    schema_struct = "ControlConfig"
    controller: ControllerKind = schema_field("ControlConfig", "controller")
    rate_hz: Float = schema_field("ControlConfig", "rate_hz")
    keep_attitude: Bool = schema_field("ControlConfig", "keep_attitude")
    keep_altitude: Bool = schema_field("ControlConfig", "keep_altitude")
    keep_position: Bool = schema_field("ControlConfig", "keep_position")
    setpoint_position_m: Vec3 = schema_field("ControlConfig", "setpoint_position_m")
    setpoint_yaw_deg: Float = schema_field("ControlConfig", "setpoint_yaw_deg")
    max_tilt_deg: Float = schema_field("ControlConfig", "max_tilt_deg")
    max_yaw_rate_deg_s: Float = schema_field("ControlConfig", "max_yaw_rate_deg_s")
    pid: CascadedPidConfig = schema_field("ControlConfig", "pid", model=CascadedPidConfig)
    thesis_pid: ThesisPidConfig = schema_field("ControlConfig", "thesis_pid", model=ThesisPidConfig)
    se3: Se3Config = schema_field("ControlConfig", "se3", model=Se3Config)
    indi: IndiConfig = schema_field("ControlConfig", "indi", model=IndiConfig)
