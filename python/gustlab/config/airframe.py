"""Airframe geometry and mass (mirrors ``AirframeConfig`` / ``YawServoConfig`` / ``SpinRule``).

Body frame B: x forward (arm 1), y left, z up (FLU). Arm k sits at (k−1)·360°/n counter-clockwise
from +x seen from above. Mass model (thesis §4.2): m = m_Z + n·m_A (+ payload), centre body a
solid box, each arm a point mass at its rotor hub.
"""

from __future__ import annotations

from typing import Annotated, Any, Literal, Union

from pydantic import BeforeValidator, Field, model_validator
from pydantic_core import PydanticCustomError

from ._base import USIZE_MAX, Bool, Float, Int, Section, Vec3Pos, cross_error, field

MassMode = Literal["parts", "constant_total"]


class YawServoConfig(Section):
    """A servo that tilts one rotor about its arm axis (how a real tricopter yaws)."""

    enabled: Bool = field(False, "Whether a servo tilts one rotor about its arm axis; required for rotors = 3", "–")
    rotor: Int = field(1, "Which rotor (1-based, arm 1 = front) sits on the servo; checked only when enabled", "–",
                       ge=0, le=USIZE_MAX)
    max_angle_deg: Float = field(30.0, "Servo deflection limit either side, about the arm axis; checked (1..60) only "
                                 "when enabled", "deg")
    time_constant_s: Float = field(0.02, "First-order servo lag; checked (> 0) only when enabled", "s")


class SpinExplicit(Section):
    """Explicit spin directions, one per rotor: +1 counter-clockwise, −1 clockwise (seen from above)."""

    explicit: tuple[Int, ...] = field(..., "Spin direction of rotor 1..n: +1 = CCW, −1 = CW, seen from above (+z body)",
                                      "–", allowed="a list of +1/-1, one per rotor")


def _check_spin(value: Any) -> Any:
    """``"alternating"`` or ``{explicit = [1, -1, ...]}``; anything else gets one clear message."""
    if value == "alternating" and isinstance(value, str):
        return value
    if isinstance(value, SpinExplicit):
        return value
    if isinstance(value, dict) and set(value) == {"explicit"}:
        dirs = value["explicit"]
        if isinstance(dirs, (list, tuple)) and all(type(d) is int and d in (1, -1) for d in dirs):
            return SpinExplicit(explicit=tuple(dirs))
    raise PydanticCustomError(
        "gustlab_spin",
        'expected "alternating" or {explicit = [1, -1, ...]} with each entry +1 (ccw) or -1 (cw)',
    )


Spin = Annotated[Union[Literal["alternating"], SpinExplicit], Field(union_mode="left_to_right"),
                 BeforeValidator(_check_spin)]


class AirframeConfig(Section):
    """Geometry and mass of the airframe."""

    rotors: Int = field(4, "Number of rotors n on equally spaced arms; arm k at (k−1)·360°/n CCW from +x body", "–",
                        ge=3, le=12)
    arm_length_m: Float = field(0.15, "Distance from the airframe centre to each rotor hub, in the body xy plane", "m",
                                gt=0.0)
    tilt_deg: Float = field(0.0, "Rotor tilt ψ: positive tilts every thrust axis inward toward the centre", "deg",
                            ge=-60.0, le=60.0)
    cant_deg: Float = field(0.0, "Rotor cant: rotation of the thrust axis about the arm (positive toward +tangent)",
                            "deg", ge=-45.0, le=45.0)
    spin: Spin = field("alternating", 'Spin directions: "alternating" (rotor 1 CCW seen from above, then alternating) '
                       "or {explicit = [+1/−1, ...]}", "–",
                       allowed='"alternating" or {explicit = [1, -1, ...]} with one +1/-1 per rotor')
    rotor_height_m: Float = field(0.0, "Height of the rotor plane above the centre of mass along +z body "
                                  "(positive = low centre of gravity)", "m", ge=-1.0, le=1.0)
    center_mass_kg: Float = field(0.2, "Centre-body mass m_Z (thesis §4.3: 200 g)", "kg", gt=0.0)
    arm_mass_kg: Float = field(0.125, "Mass of one arm with motor and propeller m_A (thesis §4.3: 125 g), a point "
                               "mass at the rotor hub", "kg", ge=0.0)
    mass_mode: MassMode = field("parts", 'How the mass is obtained: "parts" (m_Z + n·m_A + payload) or '
                                '"constant_total" (m_A chosen so that m_Z + n·m_A = total_mass_kg)', "–")
    total_mass_kg: Float = field(0.5, "Total mass in constant_total mode (thesis §7.3: 500 g), payload excluded",
                                 "kg", gt=0.0)
    payload_kg: Float = field(0.0, "Payload point mass at the centre of mass", "kg", ge=0.0)
    body_size_m: Vec3Pos = field((0.10, 0.10, 0.05), "Centre body as a solid box: extents along body x, y, z", "m",
                                 allowed="3 finite numbers, each > 0")
    yaw_servo: YawServoConfig = field(YawServoConfig(), "Yaw servo on one rotor (tricopter)", "table")

    @model_validator(mode="after")
    def _cross_checks(self) -> "AirframeConfig":
        # Same checks, same order as validate.rs (each only when its premise holds).
        problems: list[tuple[str, Any, str, str | None]] = []
        n = self.rotors
        if isinstance(self.spin, SpinExplicit) and len(self.spin.explicit) != n:
            problems.append(("spin", self.spin.to_dict(), f"exactly one +1/-1 per rotor ({n} entries)",
                             f"{len(self.spin.explicit)} directions for {n} rotors"))
        if self.mass_mode == "constant_total" and self.total_mass_kg <= self.center_mass_kg:
            problems.append(("total_mass_kg", self.total_mass_kg,
                             f"total_mass_kg > airframe.center_mass_kg ({self.center_mass_kg}) in constant_total mode",
                             None))
        servo = self.yaw_servo
        if servo.enabled:
            if not 1 <= servo.rotor <= n:
                problems.append(("yaw_servo.rotor", servo.rotor, f"1 ≤ rotor ≤ {n} (airframe.rotors)", None))
            if not 1.0 <= servo.max_angle_deg <= 60.0:
                problems.append(("yaw_servo.max_angle_deg", servo.max_angle_deg, "1 ≤ max_angle_deg ≤ 60", None))
            if not servo.time_constant_s > 0.0:
                problems.append(("yaw_servo.time_constant_s", servo.time_constant_s, "0 < time_constant_s", None))
        elif n == 3:
            problems.append(("yaw_servo.enabled", False, "true when rotors = 3",
                             "a tricopter (rotors = 3) cannot control yaw without its tail-rotor servo"))
        if problems:
            raise cross_error(problems)
        return self
