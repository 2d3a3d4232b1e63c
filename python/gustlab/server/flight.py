"""What the browser's pilot needs beyond the scenario: a yaw hold for the thesis controller and
the thrust stick that hovers.

**Why the thesis controller gets a yaw hold here.** Algorithm 2 (``thesis-pid``) does not
regulate yaw (``thesis_pid.yaw`` is 0 in every thesis preset) and its yaw stick is the thesis's
raw yaw torque: a held Q/E spins the vehicle up to several hundred °/s. Its position loop turns
x/y errors into pitch/roll references of the *heading* frame and its attitude loop applies the
torques in *world* axes, so both hold only near heading 0; far from it the loops fight and the
vehicle rolls over and crashes. A live session therefore starts with ``thesis_pid.yaw`` =
:data:`THESIS_YAW_HOLD` when the scenario leaves it at zero: the proportional term damps the
yaw rate (a full stick settles near 50 °/s) and the integral term, whose input is the yaw rate in
degrees per frame, sums to the heading change and pulls it back (a full stick holds at most
about 50° off; releasing returns to heading 0). The PID panel shows and changes these gains
(0, 0, 0 flies the literal thesis). Studies and ``gustlab fly`` are not affected.
"""

from __future__ import annotations

from ..config import Scenario
from ..sim import Simulator

THESIS_YAW_HOLD = {"kp": 80.0, "ki": 2.0, "kd": 0.0}
"""thesis_pid.yaw of a live session whose scenario has none (input deg/frame, output torque units)."""


def interactive(sc: Scenario) -> Scenario:
    """``sc`` with the thesis yaw hold if its thesis_pid.yaw gains are all zero."""
    y = sc.control.thesis_pid.yaw
    if y.kp == 0.0 and y.ki == 0.0 and y.kd == 0.0:
        return sc.with_updates({"control": {"thesis_pid": {"yaw": dict(THESIS_YAW_HOLD)}}})
    return sc


def _per_rotor_stick_max_n(sim: Simulator) -> float:
    """Per-rotor thrust (N) of a full thrust stick: the thesis controller commands
    ``stick · thesis_model.thrust_max_n`` per rotor (also the cascaded one in thesis fidelity),
    the cascaded one ``stick · (largest collective thrust)`` in physical fidelity."""
    sc = sim.scenario
    if sc.control.controller == "thesis-pid" or sc.fidelity == "thesis":
        return float(sc.thesis_model.thrust_max_n)
    return float(sim.model_info["rotor_thrust_max_n"])


def thrust_stick_for(sim: Simulator, per_rotor_n: float) -> float:
    """The thrust stick (0..1) whose command is ``per_rotor_n`` per rotor with the current controller."""
    per_rotor_max = _per_rotor_stick_max_n(sim)
    return min(1.0, max(0.0, per_rotor_n / per_rotor_max)) if per_rotor_max > 0 else 0.5


def hover_thrust_stick(sim: Simulator) -> float:
    """The thrust stick (0..1) whose command equals the model's hover thrust (level, calm air)."""
    return thrust_stick_for(sim, float(sim.model_info["hover_thrust_per_rotor_n"]))
