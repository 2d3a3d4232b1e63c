//! gustlab-core: a batched, rotor-level multicopter flight engine with wind and control.
//!
//! Pure Rust, no Python. A [`batch::Batch`] holds N vehicles that share one parameter set
//! ([`model::VehicleModel`], built once from a validated [`config::SimConfig`]) and each have their
//! own state and random streams (derived from the study seed and the vehicle's run index), so a
//! vehicle's trajectory is bit-identical whatever N, batch order or thread count.
//!
//! Frames and units: see `docs/conventions.md`. World W is z-up, body B is x-forward (arm 1),
//! y-left, z-up; attitude is the unit quaternion `q_WB` (w, x, y, z); body rates `w_B` are in B.
#![allow(non_snake_case)] // frame suffixes (`p_W`, `w_B`, `R_WB`) are part of the names on purpose

pub mod config;
pub mod control;
pub mod error;
pub mod math;
pub mod rng;
pub mod schema;
pub mod validate;
pub mod wind;

pub use config::SimConfig;
pub use error::ConfigError;
pub mod airframe;
pub mod allocation;
pub mod attitude_step;
mod avx4;
pub mod batch;
pub mod dynamics;
pub mod integrate;
pub mod lane_control;
pub mod lanes;
pub mod model;
pub mod real;
pub mod rotor_set;
pub mod state;
pub mod telemetry;
pub mod trig;
pub mod vehicle;
