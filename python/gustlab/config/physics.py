"""Rotor, aerodynamics, thesis model, initial state, ground, failures and stepping sections.

Mirrors ``RotorConfig``, ``AeroConfig``, ``ThesisModelConfig``, ``InitialConfig``, ``GroundConfig``,
``MotorFailureConfig`` and ``SimulationConfig`` of ``crates/gustlab-core/src/config.rs``; ranges as
in ``validate.rs``. World frame W: z up, gravity (0, 0, −g). Body frame B: x forward, y left, z up.
"""

from __future__ import annotations

import math

from typing import Literal

from pydantic import model_validator

from ._base import USIZE_MAX, Bool, Float, Int, Section, Vec3, Vec3NonNeg, cross_error, field

Integrator = Literal["rk4", "semi_implicit"]


class RotorConfig(Section):
    """Rotor and motor: thrust k_f·ω², reaction torque k_m·ω² against the spin, first-order lag."""

    thrust_coefficient: Float = field(1.0e-5, "Thrust coefficient k_f: T = k_f·ω² along the rotor axis",
                                      "N/(rad/s)²", gt=0.0)
    torque_coefficient: Float = field(1.6e-7, "Reaction-torque coefficient k_m: Q = k_m·ω² against the spin",
                                      "N·m/(rad/s)²", ge=0.0)
    motor_time_constant_s: Float = field(0.03, "Motor time constant τ_m (first-order lag commanded → actual speed)",
                                         "s", gt=0.0)
    speed_min_rad_s: Float = field(0.0, "Lowest rotor speed", "rad/s", ge=0.0)
    speed_max_rad_s: Float = field(900.0, "Highest rotor speed; must exceed speed_min_rad_s", "rad/s", gt=0.0)
    prop_radius_m: Float = field(0.1, "Propeller radius (ground effect, momentum-theory hover power)", "m", gt=0.0)
    drag_coefficient: Float = field(0.0, "Rotor H-force drag k_d: F = −k_d·ω·v_perp (air-relative velocity "
                                    "perpendicular to the rotor axis); 0 = off", "N/((rad/s)·(m/s))", ge=0.0)
    ground_effect: Bool = field(False, "Cheeseman–Bennett ground effect on thrust near z = 0 (world)", "–")

    @model_validator(mode="after")
    def _speed_order(self) -> "RotorConfig":
        if self.speed_max_rad_s <= self.speed_min_rad_s:
            raise cross_error([("speed_max_rad_s", self.speed_max_rad_s,
                                f"speed_max_rad_s > rotor.speed_min_rad_s ({self.speed_min_rad_s})", None)])
        return self


class AeroConfig(Section):
    """Body aerodynamics on the air-relative velocity (v − v_wind), body frame, per axis."""

    drag_linear: Vec3NonNeg = field((0.0, 0.0, 0.0), "Linear drag per body axis x, y, z: F = −c·v", "N/(m/s)",
                                    allowed="3 finite numbers, each ≥ 0")
    drag_quadratic: Vec3NonNeg = field((0.05, 0.05, 0.08), "Quadratic drag per body axis x, y, z: F = −c·|v|·v",
                                       "N/(m/s)²", allowed="3 finite numbers, each ≥ 0")
    angular_damping: Vec3NonNeg = field((2.0e-4, 2.0e-4, 2.0e-4), "Angular damping per body axis x, y, z: "
                                        "τ = −c·ω", "N·m/(rad/s)", allowed="3 finite numbers, each ≥ 0")
    air_density_kg_m3: Float = field(1.225, "Air density (hover power)", "kg/m³", gt=0.0)


class ThesisModelConfig(Section):
    """Parameters of the thesis fidelity model (an approximation: PhysX internals are unknown)."""

    frame_rate_hz: Float = field(50.0, "Frame rate at which the thesis applied inputs, wind and PID", "Hz",
                                 ge=1.0, le=10_000.0)
    linear_damping_per_s: Float = field(0.5, "PhysX-style linear damping: dv/dt gains −c·v (world)", "1/s", ge=0.0)
    angular_damping_per_s: Float = field(1.0, "PhysX-style angular damping: dω/dt gains −c·ω (body)", "1/s",
                                         ge=0.0)
    thrust_max_n: Float = field(10.0, "Limit of the per-rotor thrust input f_t", "N", gt=0.0)
    torque_per_unit_nm: Float = field(0.002, "Torque per unit of the roll/pitch/yaw inputs (the thesis does not "
                                      "state its units)", "N·m", gt=0.0)
    torque_input_max: Float = field(100.0, "Limit of the roll, pitch and yaw inputs f_r, f_p, f_y", "input units",
                                    gt=0.0)


class InitialConfig(Section):
    """Initial state of the vehicle."""

    position_m: Vec3 = field((0.0, 0.0, 0.0), "Position of the centre of mass, world frame; z = 0 starts on the "
                             "ground (z must be ≥ 0 while the ground is enabled)", "m",
                             allowed="3 finite numbers")
    velocity_mps: Vec3 = field((0.0, 0.0, 0.0), "Velocity, world frame", "m/s", allowed="3 finite numbers")
    attitude_deg: Vec3 = field((0.0, 0.0, 0.0), "Roll, pitch, yaw (Z-Y-X intrinsic), body → world", "deg",
                               allowed="3 finite numbers")
    body_rates_rad_s: Vec3 = field((0.0, 0.0, 0.0), "Angular velocity, body frame x, y, z", "rad/s",
                                   allowed="3 finite numbers")
    rotors_at_hover: Bool = field(False, "Start the rotors at hover speed (true) or at their minimum (false)", "–")


class GroundConfig(Section):
    """Ground plane z = 0 (world) and crash rules."""

    enabled: Bool = field(True, "Whether the ground plane z = 0 exists", "–")
    crash_speed_mps: Float = field(3.0, "Touching the ground faster than this (vertical, world) is a crash", "m/s",
                                   gt=0.0)
    crash_tilt_deg: Float = field(60.0, "Touching the ground tilted more than this is a crash", "deg",
                                  ge=1.0, le=180.0)


class MotorFailureConfig(Section):
    """Rotor ``rotor`` keeps only ``thrust_fraction`` of its thrust (and torque) from ``time_s`` on.

    No defaults (as in config.rs): a failure must say all three.
    """

    rotor: Int = field(..., "1-based rotor index; must be ≤ airframe.rotors", "–", ge=0, le=USIZE_MAX)
    time_s: Float = field(..., "Simulation time of the failure", "s", ge=0.0)
    thrust_fraction: Float = field(..., "Remaining fraction of thrust and torque", "–", ge=0.0, le=1.0)


class SimulationConfig(Section):
    """Stepping."""

    dt_s: Float = field(0.001, "Physics time step", "s", ge=1e-5, le=0.05)
    integrator: Integrator = field("rk4", 'Time integrator: "rk4" (with quaternion renormalisation) or '
                                   '"semi_implicit" (symplectic Euler)', "–")
    gravity_mps2: Float = field(9.81, "Gravitational acceleration, acting along −z world", "m/s²",
                                ge=0.0, le=100.0)
    wind_update_hz: Float = field(0.0, "Update rate of the Dryden turbulence filters (exact discretisation over "
                                  "each interval, held in between); 0 = the control rate control.rate_hz, "
                                  "otherwise it must divide the physics rate 1/dt_s", "Hz", ge=0.0, le=100_000.0)


def rate_divides(rate_hz: float, dt_s: float) -> bool:
    """validate.rs's test that ``rate_hz`` divides the physics rate 1/dt evenly (and is ≤ it)."""
    product = dt_s * rate_hz  # 0 for a subnormal rate such as 5e-324
    ratio = 1.0 / product if product > 0 else math.inf
    if not math.isfinite(ratio):  # a rate so small that 1/(dt·rate) overflows divides nothing
        return False
    return not (ratio < 0.999 or abs(ratio - round(ratio)) > 1e-6)


def dividing_rates(dt_s: float, limit: int = 8) -> str:
    """A few rates that would divide 1/dt evenly, for messages: ``1000, 500, 250, ...``."""
    physics = 1.0 / dt_s
    out: list[str] = []
    k = 1
    while len(out) < limit and k <= 100_000:
        rate = physics / k
        if rate < 1.0:
            break
        if abs(rate - round(rate)) < 1e-9:
            out.append(_num(rate))
        k += 1
    return ", ".join(out)


def _num(x: float) -> str:
    return str(int(x)) if float(x).is_integer() else repr(float(x))
