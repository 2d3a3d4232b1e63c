//! Wind: composable, seeded components summed into one sample per physics step.
//! (Interface; the components live in the sibling files.)

use serde::{Deserialize, Serialize};

use crate::config::{Fidelity, WindComponentConfig};
use crate::error::ConfigError;
use crate::math::Vec3;

/// What the wind does to one vehicle during one physics step (held constant over the step).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct WindSample {
    /// Air velocity at the vehicle, world frame, m/s (drag acts on v_W − v_wind_W).
    pub v_wind_W: Vec3,
    /// Direct disturbance force, world frame, N (thesis fidelity's Algorithm 1 only).
    pub force_W: Vec3,
    /// Direct disturbance torque, world frame, N·m (thesis fidelity's Algorithm 1 only).
    pub torque_W: Vec3,
}

/// Immutable wind parameters of a batch.
#[derive(Clone, Debug)]
pub struct WindModel {
    _todo: (),
}

/// Per-vehicle wind state (noise coordinates, filter states, RNG). Serialisable.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct WindState {
    _todo: (),
}

impl WindModel {
    pub fn new(_cfg: &[WindComponentConfig], _fidelity: Fidelity, _thesis_frame_rate_hz: f64) -> Result<Self, ConfigError> {
        Ok(Self { _todo: () })
    }
    pub fn init_state(&self, _seed: u64, _run_index: u64) -> WindState {
        WindState { _todo: () }
    }
    pub fn advance(&self, _state: &mut WindState, _t_s: f64, _dt_s: f64, _p_W: &Vec3, _v_W: &Vec3) -> WindSample {
        WindSample::default()
    }
}
