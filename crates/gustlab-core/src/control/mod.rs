//! Controllers: the thesis's frame-based PID (Algorithm 2) and the cascaded dt-aware `pid`.
//!
//! This file holds what controllers exchange with the engine and the list of controllers
//! ([`controllers!`]: one line each); the interface is [`controller::Controller`] (and
//! [`controller::LaneController`] for one written over `Real`), the controllers live in the
//! sibling files: [`thesis_pid`] (Algorithm 2 and its wiring, output [`Command::Thesis`], per
//! vehicle) and [`cascaded_pid`] (position → attitude → rate, output [`Command::Wrench`], with a
//! lane form), built from [`pid_element`] (the dt-aware PID element) and [`angles`]. Each module
//! documents its exact equations.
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

pub mod angles;
pub mod cascaded_pid;
pub mod controller;
#[cfg(feature = "test-controllers")]
pub mod hover_hold;
pub mod indi;
pub mod lowpass2;
pub mod pid_element;
pub mod reference;
pub mod se3;
pub mod thesis_pid;
pub mod tracking;

use serde::{Deserialize, Serialize};

use crate::config::{ControlConfig, ControllerKind};
use crate::math::{Quat, Vec3};
use controller::{Controller, LaneController, VehicleView};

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
    /// First-order time constant of the rotor speeds, s (`rotor.motor_time_constant_s`).
    pub motor_time_constant_s: f64,
    /// Body torque the rotors can add at the hover collective without saturating, per axis,
    /// N·m (`Mixer::torque_limits_at`).
    pub max_torque_B_nm: Vec3,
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

/// The engine's controllers: `kind => type, memory field[, lanes]` (`lanes`: the type is a
/// [`LaneController`] and lane groups run its 4-lane instance). Generates [`ControllerState`]
/// (each controller's memory per vehicle), [`ControllerConstants`] (each controller's constants
/// per model), [`Registered`] (where a controller finds its memory and constants), [`period`]
/// (per-vehicle dispatch) and [`visit_lane_controller`] (the lane form of the configured one).
macro_rules! controllers {
    ($($(#[$attr:meta])* $kind:ident => $ty:ty, $field:ident $(, $lanes:ident)?;)+) => {
        /// Per-vehicle controller memory of every controller (a vehicle keeps each one's memory
        /// when the controller is switched live). Serialisable, fixed-size (no heap). `Default`
        /// is the state before the first control period.
        #[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
        pub struct ControllerState {
            $($(#[$attr])* pub $field: <$ty as Controller>::Memory,)+
        }

        /// Every controller's constants for one model (derived once from the config and plant).
        #[derive(Clone, Copy, Debug)]
        pub struct ControllerConstants {
            $($(#[$attr])* pub $field: <$ty as Controller>::Constants,)+
        }

        impl ControllerConstants {
            pub fn new(cfg: &ControlConfig, plant: &ControlPlant) -> Self {
                Self { $($(#[$attr])* $field: <$ty as Controller>::constants(cfg, plant),)+ }
            }
        }

        $($(#[$attr])* impl Registered for $ty {
            #[inline(always)]
            fn memory(s: &mut ControllerState) -> &mut Self::Memory {
                &mut s.$field
            }
            #[inline(always)]
            fn memory_ref(s: &ControllerState) -> &Self::Memory {
                &s.$field
            }
            #[inline(always)]
            fn constants_of(k: &ControllerConstants) -> &Self::Constants {
                &k.$field
            }
        })+

        /// One control period of the configured controller for one vehicle; `None` for
        /// [`ControllerKind::OpenLoop`] (the user supplies the commands).
        #[inline(always)]
        pub fn period(
            k: &ControllerConstants,
            cfg: &ControlConfig,
            plant: &ControlPlant,
            st: &mut ControllerState,
            v: &VehicleView,
        ) -> Option<Command> {
            match cfg.controller {
                $($(#[$attr])* ControllerKind::$kind => Some(<$ty as Controller>::period(&k.$field, cfg, plant, &mut st.$field, v)),)+
                ControllerKind::OpenLoop => None,
            }
        }

        /// Hand the configured controller's lane form to `visitor` (`visitor.per_vehicle()` when
        /// it has none, or for open loop).
        #[inline(always)]
        pub fn visit_lane_controller<V: LaneVisitor>(kind: ControllerKind, visitor: V) -> V::Out {
            match kind {
                $($(#[$attr])* ControllerKind::$kind => controllers!(@visit visitor, $ty $(, $lanes)?),)+
                ControllerKind::OpenLoop => visitor.per_vehicle(),
            }
        }
    };
    (@visit $v:ident, $ty:ty, lanes) => { $v.lanes::<$ty>() };
    (@visit $v:ident, $ty:ty) => { $v.per_vehicle() };
}

controllers! {
    ThesisPid => thesis_pid::ThesisPidController, thesis;
    Pid => cascaded_pid::CascadedPid, pid, lanes;
    Se3 => se3::Se3, se3, lanes;
    Indi => indi::Indi, indi, lanes;
    #[cfg(feature = "test-controllers")]
    HoverHold => hover_hold::HoverHold, hover_hold, lanes;
}

/// Where a registered controller's memory and constants are (generated by [`controllers!`]).
pub trait Registered: Controller {
    fn memory(s: &mut ControllerState) -> &mut Self::Memory;
    fn memory_ref(s: &ControllerState) -> &Self::Memory;
    fn constants_of(k: &ControllerConstants) -> &Self::Constants;
}

/// What runs with the lane form of the configured controller ([`visit_lane_controller`]).
pub trait LaneVisitor {
    type Out;
    fn lanes<C: LaneController + Registered>(self) -> Self::Out;
    fn per_vehicle(self) -> Self::Out;
}

/// Run the configured controller once (one control period, `plant.dt_s`) on an observation
/// (tests and tools; the engine calls [`period`] with the model's constants). Open loop: a zero
/// wrench, the state untouched.
pub fn control(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    state: &mut ControllerState,
    obs: &Observation,
    setpoint: &Setpoint,
    manual: &ManualInput,
) -> Command {
    let q = *obs.q_WB.quaternion();
    let v = VehicleView {
        t_s: obs.t_s,
        p_W: &obs.p_W,
        v_W: &obs.v_W,
        q_WB: &q,
        w_B: &obs.w_B,
        reference: reference::ReferenceSample::hold(setpoint),
        manual,
    };
    period(&ControllerConstants::new(cfg, plant), cfg, plant, state, &v).unwrap_or(Command::Wrench {
        thrust_n: 0.0,
        torque_B: Vec3::zeros(),
    })
}
