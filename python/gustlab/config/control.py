"""Control modes, set-points and gains (mirrors ``ControlConfig``, ``CascadedPidConfig``,
``ThesisPidConfig``, ``PidGains`` and ``ControllerKind``)."""

from __future__ import annotations

from typing import Literal

from ._base import Bool, Float, NonNegFloat, Section, Vec3, field

ControllerKind = Literal["thesis-pid", "pid", "open-loop"]


class PidGains(Section):
    """Gains of one PID element; units depend on the loop (see the loop's description)."""

    kp: NonNegFloat = field(0.0, "Proportional gain (loop output per unit of error)", "loop units")
    ki: NonNegFloat = field(0.0, "Integral gain (loop output per unit of error·time; thesis: per frame)",
                            "loop units")
    kd: NonNegFloat = field(0.0, "Derivative gain (loop output per unit of error/time; thesis: per frame)",
                            "loop units")


def _gains(kp: float, ki: float, kd: float) -> PidGains:
    return PidGains(kp=kp, ki=ki, kd=kd)


class CascadedPidConfig(Section):
    """Gains of the cascaded, dt-aware ``pid`` controller."""

    position: PidGains = field(_gains(3.0, 1.0, 3.0), "Horizontal position error (m) → acceleration command "
                               "(m/s²), world frame", "(m/s²)/m")
    altitude: PidGains = field(_gains(4.0, 0.2, 3.0), "Altitude error (m) → vertical acceleration command (m/s²)",
                               "(m/s²)/m")
    attitude: PidGains = field(_gains(8.0, 0.0, 0.0), "Roll/pitch angle error (rad) → body-rate command (rad/s)",
                               "(rad/s)/rad")
    yaw: PidGains = field(_gains(3.0, 0.0, 0.0), "Yaw angle error (rad) → yaw-rate command (rad/s)",
                          "(rad/s)/rad")
    rate: PidGains = field(_gains(25.0, 5.0, 0.0), "Roll/pitch rate error (rad/s) → angular acceleration (rad/s²), "
                           "scaled by inertia; body frame", "(rad/s²)/(rad/s)")
    yaw_rate: PidGains = field(_gains(10.0, 1.0, 0.0), "Yaw-rate error (rad/s) → angular acceleration (rad/s²), "
                               "scaled by inertia; body frame", "(rad/s²)/(rad/s)")
    derivative_cutoff_hz: Float = field(20.0, "Cut-off of the first-order filter on every derivative term", "Hz",
                                        gt=0.0)
    max_horizontal_accel_mps2: Float = field(6.0, "Limit on the commanded horizontal acceleration, world frame",
                                             "m/s²", gt=0.0)
    max_rate_rad_s: Float = field(6.0, "Limit on body-rate commands", "rad/s", gt=0.0)
    integral_limit_fraction: Float = field(0.5, "Integrator clamp as a fraction of the loop's output limit", "–",
                                           ge=0.0, le=1.0)
    max_angular_accel_rad_s2: Float = field(200.0, "Limit on the rate loop's angular-acceleration command (also "
                                            "sets the rate integrators' clamp); the mixer still saturates",
                                            "rad/s²", gt=0.0)
    max_horizontal_speed_mps: Float = field(5.0, "Approach-speed leash of the position loop: the error fed to "
                                            "the loop is limited to kd·v/kp and the integrator holds meanwhile",
                                            "m/s", gt=0.0)
    max_vertical_speed_mps: Float = field(3.0, "Approach-speed leash of the altitude loop (as the horizontal one)",
                                          "m/s", gt=0.0)


class ThesisPidConfig(Section):
    """Gains of the thesis's frame-based PID (Algorithm 2, Table 1)."""

    attitude: PidGains = field(_gains(2.0, 0.001, 100.0), "Attitude angle (deg) → roll/pitch torque input; "
                               "Table 1: (2, 0.001, 100)", "input/deg")
    altitude: PidGains = field(_gains(2.0, 0.001, 50.0), "Altitude (m) → per-rotor thrust input f_t (N); "
                               "Table 1: (2, 0.001, 50)", "N/m")
    position: PidGains = field(_gains(5.0, 0.0, 50.0), "Position (m) → attitude set-point (deg, limited to "
                               "±max_tilt_deg); Table 1: (5, 0, 50)", "deg/m")
    yaw: PidGains = field(_gains(0.0, 0.0, 0.0), "Yaw rate (deg/frame) → yaw input; the thesis does not regulate "
                          "yaw (0 = off)", "input/(deg/frame)")


class ControlConfig(Section):
    """Control modes, set-points and controller gains."""

    controller: ControllerKind = field("pid", 'Controller: "thesis-pid" (Algorithm 2, frame-based), "pid" '
                                       '(cascaded, dt-aware) or "open-loop" (user sets rotor commands)', "–")
    rate_hz: Float = field(500.0, "Controller rate; must divide the physics rate 1/simulation.dt_s evenly", "Hz",
                           ge=1.0, le=100_000.0)
    keep_attitude: Bool = field(True, "Keep attitude (roll and pitch held at their set-points)", "–")
    keep_altitude: Bool = field(True, "Keep altitude (collective thrust from the altitude loop)", "–")
    keep_position: Bool = field(True, "Keep position (roll/pitch set-points from the position loop; needs "
                                "keep_attitude)", "–")
    setpoint_position_m: Vec3 = field((0.0, 0.0, 15.0), "Position set-point, world frame", "m",
                                      allowed="3 finite numbers")
    setpoint_yaw_deg: Float = field(0.0, "Heading set-point, CCW from +x world", "deg")
    max_tilt_deg: Float = field(25.0, "Tilt limit of the position loop's attitude set-points (thesis: 25)", "deg",
                                ge=1.0, le=80.0)
    max_yaw_rate_deg_s: Float = field(90.0, "Stick yaw rate at full deflection, body z", "deg/s", gt=0.0)
    pid: CascadedPidConfig = field(CascadedPidConfig(), "Gains of the cascaded pid controller", "table")
    thesis_pid: ThesisPidConfig = field(ThesisPidConfig(), "Gains of the thesis-pid controller", "table")
