//! The `[run]` table of a scenario file ([`RunConfig`]) and its schema.

use super::fields::*;

/// Longest run, s (one day of simulated flight; a study runs many short ones).
pub const MAX_DURATION_S: f64 = 86_400.0;

/// The `[run]` table of a scenario file: not part of the engine's [`SimConfig`] (the Python
/// layer steps the engine for that long), but its ranges live here with the others.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RunConfig {
    pub duration_s: f64,
    pub seed: u64,
    pub telemetry_hz: f64,
    pub measure_start_s: f64,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            duration_s: 30.0,
            seed: 1,
            telemetry_hz: 100.0,
            measure_start_s: 0.0,
        }
    }
}

pub const RUN: StructSpec = StructSpec {
    name: "RunConfig",
    tag: None,
    doc: "How long to run, with which seed, what to record and measure",
    fields: &[
        F::new(
            "duration_s",
            pos(MAX_DURATION_S),
            "s",
            "Simulated duration of a run (thesis §7.3: 30 s); a whole number of physics steps and of telemetry periods",
        ),
        F::new(
            "seed",
            Kind::Int { lo: 0, hi: u64::MAX },
            "–",
            "Study seed; each vehicle's random streams derive from (seed, run index)",
        ),
        F::new(
            "telemetry_hz",
            closed(0.001, 100_000.0),
            "Hz",
            "Telemetry sample rate; must divide the physics rate 1/simulation.dt_s evenly (and so be ≤ it)",
        ),
        F::new(
            "measure_start_s",
            nonneg(MAX_DURATION_S),
            "s",
            "Start of the measurement window (simulation time); must be < duration_s",
        ),
    ],
};
