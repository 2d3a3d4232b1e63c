//! N vehicles that share one [`VehicleModel`], stepped in parallel.
//!
//! States are kept one contiguous record per vehicle: the per-vehicle RK4 kernel then works out
//! of L1 cache for many steps in a row, and vehicles are independent, so the batch splits across
//! threads without synchronisation. Results do not depend on N, order or thread count: each
//! vehicle's streams come from (seed, run index) alone.

use rayon::prelude::*;

use crate::config::{ControlConfig, SimConfig};
use crate::control::{ManualInput, Setpoint};
use crate::error::ConfigError;
use crate::exec::lanes::{self, Kernel, LANES};
use crate::model::VehicleModel;
use crate::physics::state::{OpenLoop, VehicleState};
use crate::exec::telemetry::{self, Layout};
use crate::exec::vehicle;

/// A batch of vehicles.
pub struct Batch {
    model: VehicleModel,
    states: Vec<VehicleState>,
    seed: u64,
    first_run_index: u64,
    pool: rayon::ThreadPool,
    /// How the vehicles are integrated (chosen once: [`Kernel::best`] for the model and CPU).
    kernel: Kernel,
}

impl Batch {
    /// `n` vehicles with run indices `first_run_index .. first_run_index + n`; `threads` = 0 uses
    /// every core.
    pub fn new(
        cfg: &SimConfig,
        n: usize,
        seed: u64,
        first_run_index: u64,
        threads: usize,
    ) -> Result<Self, ConfigError> {
        if n == 0 {
            return Err(ConfigError::new("n", "got 0; a batch needs at least one vehicle"));
        }
        let model = VehicleModel::new(cfg)?;
        let states = (0..n as u64)
            .map(|i| vehicle::initial_state(&model, seed, first_run_index + i))
            .collect();
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .map_err(|e| ConfigError::new("threads", format!("cannot start {threads} threads: {e}")))?;
        let kernel = Kernel::best(&model);
        Ok(Self {
            model,
            states,
            seed,
            first_run_index,
            pool,
            kernel,
        })
    }

    pub fn model(&self) -> &VehicleModel {
        &self.model
    }

    pub fn states(&self) -> &[VehicleState] {
        &self.states
    }

    pub fn states_mut(&mut self) -> &mut [VehicleState] {
        &mut self.states
    }

    pub fn len(&self) -> usize {
        self.states.len()
    }

    pub fn is_empty(&self) -> bool {
        self.states.is_empty()
    }

    /// Time of the batch (all vehicles step together), s.
    pub fn time_s(&self) -> f64 {
        self.states[0].step_index as f64 * self.model.dt_s()
    }

    /// Back to the initial state (same seeds).
    pub fn reset(&mut self) {
        let m = &self.model;
        for (i, st) in self.states.iter_mut().enumerate() {
            *st = vehicle::initial_state(m, self.seed, self.first_run_index + i as u64);
        }
    }

    /// The integration kernel in use.
    pub fn kernel(&self) -> Kernel {
        self.kernel
    }

    /// Use `kernel` (downgraded to what the model and CPU support; see [`Kernel::supported`]).
    /// Every kernel gives bit-identical results; this exists for tests and benchmarks.
    pub fn set_kernel(&mut self, kernel: Kernel) {
        self.kernel = Kernel::supported(&self.model, kernel);
    }

    /// Advance every vehicle by `steps` physics steps.
    ///
    /// Scalar kernel: each vehicle runs all `steps` on its own (its record stays in L1). Lane
    /// kernels: each group of [`LANES`] consecutive vehicles runs all `steps` together. Rayon
    /// splits the batch into whole vehicles (groups) of at least 8 vehicles per task.
    pub fn step(&mut self, steps: u64) {
        let m = &self.model;
        let states = &mut self.states;
        let kernel = self.kernel;
        self.pool.install(|| match kernel {
            Kernel::Scalar => states
                .par_iter_mut()
                .with_min_len(8)
                .for_each(|st| vehicle::step_n(m, st, steps)),
            _ => states
                .par_chunks_mut(LANES)
                .with_min_len(8 / LANES)
                .for_each(|group| lanes::step_group(kernel, m, group, steps)),
        });
    }

    /// Run `samples` × `steps_per_sample` steps, recording a sample after each block. Returns
    /// the samples vehicle-major: shape (N vehicles, samples, width).
    pub fn record(&mut self, samples: usize, steps_per_sample: u64, layout: Layout) -> Vec<f64> {
        let m = &self.model;
        let w = telemetry::width(m, layout);
        let mut buf = vec![0.0; self.states.len() * samples * w];
        if samples == 0 {
            return buf;
        }
        let states = &mut self.states;
        let kernel = self.kernel;
        self.pool.install(|| match kernel {
            Kernel::Scalar => states
                .par_iter_mut()
                .zip(buf.par_chunks_mut(samples * w))
                .with_min_len(8)
                .for_each(|(st, out)| {
                    for s in 0..samples {
                        vehicle::step_n(m, st, steps_per_sample);
                        telemetry::write_sample(m, st, layout, &mut out[s * w..(s + 1) * w]);
                    }
                }),
            _ => states
                .par_chunks_mut(LANES)
                .zip(buf.par_chunks_mut(LANES * samples * w))
                .with_min_len(8 / LANES)
                .for_each(|(group, out)| {
                    for s in 0..samples {
                        lanes::step_group(kernel, m, group, steps_per_sample);
                        for (j, st) in group.iter().enumerate() {
                            let o = (j * samples + s) * w;
                            telemetry::write_sample(m, st, layout, &mut out[o..o + w]);
                        }
                    }
                }),
        });
        buf
    }

    /// Replace the control configuration (gains, modes, rate) between steps. Controller memory
    /// (integrators) is kept.
    pub fn set_control(&mut self, control: ControlConfig) -> Result<(), ConfigError> {
        let mut cfg = self.model.cfg.clone();
        cfg.control = control;
        let model = VehicleModel::new(&cfg)?;
        self.kernel = Kernel::supported(&model, self.kernel);
        self.model = model;
        Ok(())
    }

    pub fn set_setpoint(&mut self, i: usize, sp: Setpoint) {
        self.states[i].inputs.setpoint = sp;
    }

    pub fn set_manual(&mut self, i: usize, manual: ManualInput) {
        self.states[i].inputs.manual = manual;
    }

    pub fn set_open_loop(&mut self, i: usize, cmd: OpenLoop) {
        self.states[i].inputs.open_loop = cmd;
    }
}
