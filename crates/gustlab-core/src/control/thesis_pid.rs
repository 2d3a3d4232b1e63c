//! `thesis-pid`: the thesis's frame-based PID (Algorithm 2, §6) and its wiring, in our frames.
//!
//! Algorithm 2, literally (no dt; one call per frame; `prev_error` starts at 0, so the first
//! frame carries a derivative kick `kd·error₀`, as in the thesis):
//!
//! ```text
//! error      = reference − output
//! integral  += error
//! derivate   = error − prev_error
//! prev_error = error
//! return kp·error + ki·integral + kd·derivate
//! ```
//!
//! Wiring (thesis Y-up (x, y, z) ↦ ours (x, −z, y); angles are the Z-Y-X Euler roll φ and pitch θ
//! of `q_WB`, in DEGREES; positive pitch tilts the thrust toward +x, positive roll toward −y):
//!
//! * keep_altitude: `f_t = clamp(PID_alt(out = z, ref = z_sp), 0, thesis_thrust_max_n)`
//!   (per-rotor thrust, N); off: `f_t = manual.thrust · thesis_thrust_max_n`.
//! * keep_position (only with keep_attitude, as in the thesis):
//!   `θ_ref = clamp(PID_posX(out = x, ref = x_sp), ±max_tilt_deg)`,
//!   `φ_ref = clamp(−PID_posY(out = y, ref = y_sp), ±max_tilt_deg)`;
//!   otherwise `θ_ref = manual.pitch·max_tilt_deg`, `φ_ref = manual.roll·max_tilt_deg`.
//! * keep_attitude: `τ_W = (PID_attX(out = φ, ref = φ_ref), PID_attY(out = θ, ref = θ_ref), 0)` in
//!   WORLD axes (the thesis calls ApplyTorque with a world vector), `τ_B = q_WB⁻¹ · τ_W`.
//! * yaw: the thesis does not regulate yaw. Only if a `thesis_pid.yaw` gain is non-zero a yaw-rate
//!   damper is added: `τ_B.z += PID_yaw(out = w_B.z in deg/frame = deg(w_B.z)·dt, ref = 0)`.
//! * manual torque inputs are the thesis's raw_roll / raw_pitch / raw_yaw, added in body axes:
//!   `τ_B += (manual.roll, manual.pitch, manual.yaw_rate) · thesis_torque_input_max` (with the
//!   sticks centred they add nothing).
//! * every torque component is clamped to `±thesis_torque_input_max` (units).

use serde::{Deserialize, Serialize};

use super::controller::{Controller, VehicleView};
use super::pid_element::{clamp, finite_or};
use super::{Command, ControlPlant, ManualInput, Observation, Setpoint};
use crate::config::{ControlConfig, PidGains};
use crate::math::Vec3;

/// Memory of one Algorithm-2 PID (thesis class `PIDController`).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ThesisPid {
    /// Sum of the errors so far (units of the error · frames).
    pub integral: f64,
    /// Error of the previous frame (0 before the first).
    pub prev_error: f64,
}

impl ThesisPid {
    /// Algorithm 2 `control(outputValue, referenceValue)`, operation for operation.
    #[inline]
    pub fn control(&mut self, g: &PidGains, output_value: f64, reference_value: f64) -> f64 {
        let error = reference_value - output_value;
        self.integral += error;
        let derivate = error - self.prev_error;
        self.prev_error = error;
        let u = g.kp * error + g.ki * self.integral + g.kd * derivate;
        // Non-finite only from absurd input (or ∞·0); keep the engine finite.
        finite_or(u, 0.0)
    }
}

/// Memory of the thesis controller: one Algorithm-2 PID per loop.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ThesisPidState {
    pub altitude: ThesisPid,
    pub position_x: ThesisPid,
    pub position_y: ThesisPid,
    pub attitude_x: ThesisPid,
    pub attitude_y: ThesisPid,
    pub yaw: ThesisPid,
}

/// The `thesis-pid` controller (module docs): per vehicle only (no lane form; its memory and
/// loops are plain `f64`).
pub struct ThesisPidController;

impl Controller for ThesisPidController {
    type Constants = ();
    type Memory = ThesisPidState;

    fn constants(_: &ControlConfig, _: &ControlPlant) {}

    #[inline]
    fn period(_: &(), cfg: &ControlConfig, plant: &ControlPlant, mem: &mut ThesisPidState, v: &VehicleView) -> Command {
        let sp = Setpoint {
            p_W: v.reference.p_W,
            yaw_rad: v.reference.yaw_rad,
        };
        control(cfg, plant, mem, &v.observation(), &sp, v.manual)
    }
}

/// Attitude references (degrees) the position loop (or the sticks) ask for: (roll, pitch).
pub fn attitude_reference_deg(
    cfg: &ControlConfig,
    st: &mut ThesisPidState,
    obs: &Observation,
    sp: &Setpoint,
    manual: &ManualInput,
) -> (f64, f64) {
    let lim = cfg.max_tilt_deg;
    if cfg.keep_position && cfg.keep_attitude {
        let g = &cfg.thesis_pid.position;
        let pitch = clamp(st.position_x.control(g, obs.p_W.x, sp.p_W.x), -lim, lim);
        let roll = clamp(-st.position_y.control(g, obs.p_W.y, sp.p_W.y), -lim, lim);
        (roll, pitch)
    } else {
        (
            clamp(manual.roll, -1.0, 1.0) * lim,
            clamp(manual.pitch, -1.0, 1.0) * lim,
        )
    }
}

/// One thesis frame.
pub fn control(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut ThesisPidState,
    obs: &Observation,
    sp: &Setpoint,
    manual: &ManualInput,
) -> Command {
    let tp = &cfg.thesis_pid;
    let f_max = plant.thesis_thrust_max_n.max(0.0);
    let tau_max = plant.thesis_torque_input_max.max(0.0);

    let thrust = if cfg.keep_altitude {
        clamp(st.altitude.control(&tp.altitude, obs.p_W.z, sp.p_W.z), 0.0, f_max)
    } else {
        clamp(manual.thrust * f_max, 0.0, f_max)
    };

    let (roll_ref, pitch_ref) = attitude_reference_deg(cfg, st, obs, sp, manual);

    let mut tau_B = Vec3::zeros();
    if cfg.keep_attitude {
        let (roll, pitch, _) = obs.q_WB.euler_angles();
        let tx = st.attitude_x.control(&tp.attitude, roll.to_degrees(), roll_ref);
        let ty = st.attitude_y.control(&tp.attitude, pitch.to_degrees(), pitch_ref);
        let tau_W = Vec3::new(tx, ty, 0.0);
        tau_B += obs.q_WB.inverse_transform_vector(&tau_W);
    }
    let g = &tp.yaw;
    if g.kp != 0.0 || g.ki != 0.0 || g.kd != 0.0 {
        let yaw_rate_deg_per_frame = obs.w_B.z.to_degrees() * plant.dt_s;
        tau_B.z += st.yaw.control(g, yaw_rate_deg_per_frame, 0.0);
    }
    // raw_roll / raw_pitch / raw_yaw of the thesis (zero with the sticks centred).
    tau_B += Vec3::new(manual.roll, manual.pitch, manual.yaw_rate) * tau_max;

    let torque_units_B = tau_B.map(|t| clamp(finite_or(t, 0.0), -tau_max, tau_max));
    Command::Thesis {
        thrust_per_rotor_n: finite_or(thrust, 0.0),
        torque_units_B,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn first_frame_has_the_derivative_kick() {
        let g = PidGains::new(2.0, 0.001, 100.0);
        let mut p = ThesisPid::default();
        // out = 0, ref = 1: error 1, integral 1, derivate 1 − 0 = 1.
        let u = p.control(&g, 0.0, 1.0);
        assert_eq!(u, 2.0 * 1.0 + 0.001 * 1.0 + 100.0 * 1.0);
        // Second frame, same error: derivate 0.
        let u = p.control(&g, 0.0, 1.0);
        assert_eq!(u, 2.0 * 1.0 + 0.001 * 2.0);
    }
}
