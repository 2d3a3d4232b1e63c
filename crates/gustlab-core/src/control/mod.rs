//! Controllers: the thesis's frame-based PID (Algorithm 2) and the cascaded dt-aware `pid`.
//!
//! This file is the interface and the dispatch; the controllers live in the sibling files:
//! [`pid_element`] (the dt-aware PID element), [`thesis_pid`] (Algorithm 2 and its wiring, output
//! [`Command::Thesis`]) and [`cascaded_pid`] (position → attitude → rate, output
//! [`Command::Wrench`]). Each module documents its exact equations.
//!
//! Sign conventions (all controllers): world z up; body x forward (arm 1), y left, z up (FLU);
//! `q_WB` maps body to world; `w_B` are body rates, rad/s. Roll φ, pitch θ, yaw ψ are the Z-Y-X
//! intrinsic Euler angles of `q_WB`. Positive pitch (about body +y) noses down and tilts the thrust
//! toward +x (flies forward); positive roll (about body +x) tilts the thrust toward −y; yaw is CCW
//! from +x seen from above. So a vehicle displaced to +x is given a negative pitch reference, one
//! displaced to +y a positive roll reference.
//!
//! [`control`] runs one control period, never allocates, never panics and returns finite numbers
//! for finite input. For [`ControllerKind::OpenLoop`] the engine does not call it (the user supplies
//! the commands); if called it returns a zero wrench and leaves the state untouched.

pub mod cascaded_pid;
pub mod pid_element;
pub mod thesis_pid;

use serde::{Deserialize, Serialize};

use crate::config::{ControlConfig, ControllerKind};
use crate::math::{Quat, Vec3};

/// What a controller sees of one vehicle (perfect sensing).
#[derive(Clone, Copy, Debug)]
pub struct Observation {
    /// Simulation time, s.
    pub t_s: f64,
    /// Position of the centre of mass, world, m.
    pub p_W: Vec3,
    /// Velocity, world, m/s.
    pub v_W: Vec3,
    /// Attitude body → world.
    pub q_WB: Quat,
    /// Body rates, body frame, rad/s.
    pub w_B: Vec3,
}

/// Stick input for what the modes leave to the pilot. Thrust 0..1, the others −1..1.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ManualInput {
    /// Collective thrust as a fraction of the maximum (used when keep_altitude is off).
    pub thrust: f64,
    /// Roll stick: fraction of the tilt limit (attitude on) or of the rate limit (attitude off).
    pub roll: f64,
    /// Pitch stick, as roll. Positive pitch noses down (flies toward +x body).
    pub pitch: f64,
    /// Yaw-rate stick: fraction of control.max_yaw_rate_deg_s, positive CCW from above.
    pub yaw_rate: f64,
}

/// Set-point of the hold modes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Setpoint {
    /// Position to hold, world, m.
    pub p_W: Vec3,
    /// Heading to hold, rad, CCW from +x.
    pub yaw_rad: f64,
}

/// Physical facts about the vehicle a controller may use (from the airframe model).
#[derive(Clone, Copy, Debug)]
pub struct ControlPlant {
    pub mass_kg: f64,
    /// Principal moments of inertia about body x, y, z, kg·m².
    pub inertia_diag_kg_m2: Vec3,
    pub gravity_mps2: f64,
    /// Largest collective thrust along body z, N.
    pub max_thrust_n: f64,
    /// Controller period, s.
    pub dt_s: f64,
    pub n_rotors: usize,
    /// cos of the rotor tilt ψ.
    pub cos_tilt: f64,
    /// Thesis model: limit of the per-rotor thrust input f_t, N.
    pub thesis_thrust_max_n: f64,
    /// Thesis model: limit of the roll/pitch/yaw torque inputs, units.
    pub thesis_torque_input_max: f64,
}

/// What a controller asks for.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Command {
    /// Collective thrust along body z (N) and body torques (N·m): solved by the mixer.
    Wrench { thrust_n: f64, torque_B: Vec3 },
    /// Thesis inputs: per-rotor thrust f_t (N) and roll/pitch/yaw torque inputs (units, body).
    Thesis {
        thrust_per_rotor_n: f64,
        torque_units_B: Vec3,
    },
}

/// Per-vehicle controller memory (integrators, previous errors, filter states). Serialisable,
/// fixed-size (no heap). `Default` is the state before the first control period.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ControllerState {
    /// Memory of the `thesis-pid` controller.
    pub thesis: thesis_pid::ThesisPidState,
    /// Memory of the cascaded `pid` controller.
    pub pid: cascaded_pid::CascadedPidState,
}

/// Run the configured controller once (one control period, `plant.dt_s`).
pub fn control(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    state: &mut ControllerState,
    obs: &Observation,
    setpoint: &Setpoint,
    manual: &ManualInput,
) -> Command {
    match cfg.controller {
        ControllerKind::ThesisPid => thesis_pid::control(cfg, plant, &mut state.thesis, obs, setpoint, manual),
        ControllerKind::Pid => cascaded_pid::control(cfg, plant, &mut state.pid, obs, setpoint, manual),
        // Not called by the engine: the user supplies the commands.
        ControllerKind::OpenLoop => Command::Wrench {
            thrust_n: 0.0,
            torque_B: Vec3::zeros(),
        },
    }
}
