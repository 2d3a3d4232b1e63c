//! Running vehicles: the per-vehicle step ([`vehicle`]: control, wind, integration, step end),
//! lane groups ([`lanes`], `lane_groups`, [`lane_control`]: four vehicles at once, with what they hold in lanes
//! between steps), the batch ([`batch`]) and telemetry samples ([`telemetry`]).

pub mod batch;
pub mod lane_control;
mod lane_groups;
pub mod lanes;
pub mod telemetry;
pub mod vehicle;
