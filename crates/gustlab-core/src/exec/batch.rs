//! N vehicles that share one [`VehicleModel`], stepped in parallel.
//!
//! States are kept one contiguous record per vehicle: the per-vehicle RK4 kernel then works out
//! of L1 cache for many steps in a row, and vehicles are independent, so the batch splits across
//! threads without synchronisation. Results do not depend on N, order or thread count: each
//! vehicle's streams come from (seed, run index) alone.
//!
//! Long calls are cut into parallel *blocks* of about [`BLOCK_VEHICLE_STEPS_PER_THREAD`] vehicle
//! steps per thread; between blocks every vehicle is at the same time, and the `*_until` calls
//! ask their `stop` function whether to go on (Ctrl-C in the Python binding). Cutting a call into
//! blocks does not change a bit of the results.

use rayon::prelude::*;

use crate::config::{ControlConfig, SimConfig};
use crate::control::{ManualInput, Setpoint};
use crate::error::ConfigError;
use crate::exec::lanes::{self, Kernel, LANES};
use crate::exec::telemetry::{self, Layout};
use crate::exec::vehicle;
use crate::model::VehicleModel;
use crate::physics::state::{OpenLoop, VehicleState};

/// Vehicle steps each engine thread runs between two `stop` checks: about 0.1 s of work on one
/// loaded core, so an interrupt is seen well within a second.
pub const BLOCK_VEHICLE_STEPS_PER_THREAD: u64 = 1 << 17;

/// Bytes of one vehicle's state ([`VehicleState`]); a batch of N holds N of them.
pub const VEHICLE_STATE_BYTES: usize = std::mem::size_of::<VehicleState>();

/// Bytes of a telemetry buffer of `n` vehicles × `samples` × `width` channels (f64), or `None`
/// when the product overflows.
pub fn telemetry_bytes(n: usize, samples: usize, width: usize) -> Option<u64> {
    (n as u64)
        .checked_mul(samples as u64)?
        .checked_mul(width as u64)?
        .checked_mul(std::mem::size_of::<f64>() as u64)
}

/// Batches up to this size step on the calling thread (they are one rayon task anyway).
const SMALL_BATCH: usize = 8;

/// A batch of vehicles.
pub struct Batch {
    model: VehicleModel,
    states: Vec<VehicleState>,
    seed: u64,
    first_run_index: u64,
    pool: rayon::ThreadPool,
    /// How the vehicles are integrated (chosen once: [`Kernel::best`] for the model and CPU).
    kernel: Kernel,
    /// Vehicle steps per thread in one parallel block (see [`BLOCK_VEHICLE_STEPS_PER_THREAD`]).
    block_vehicle_steps: u64,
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
        if first_run_index.checked_add(n as u64).is_none() {
            return Err(ConfigError::new(
                "first_run_index",
                format!("got {first_run_index}; run indices first_run_index + 0 .. + {n} must stay below 2^64"),
            ));
        }
        let model = VehicleModel::new(cfg)?;
        let mut states = Vec::new();
        // Refuse a batch the machine cannot hold instead of aborting on a failed allocation.
        states.try_reserve_exact(n).map_err(|_| {
            ConfigError::new(
                "n",
                format!("got {n}; cannot allocate the state of {n} vehicles ({VEHICLE_STATE_BYTES} bytes each)"),
            )
        })?;
        states.extend((0..n as u64).map(|i| vehicle::initial_state(&model, seed, first_run_index + i)));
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
            block_vehicle_steps: BLOCK_VEHICLE_STEPS_PER_THREAD,
        })
    }

    /// Set the vehicle steps per thread of one parallel block (tests: results do not depend on it).
    pub fn set_block_vehicle_steps(&mut self, vehicle_steps: u64) {
        self.block_vehicle_steps = vehicle_steps.max(1);
    }

    /// Steps of every vehicle in one parallel block (at least 1).
    fn block_steps(&self) -> u64 {
        let threads = self.pool.current_num_threads().max(1) as u64;
        (self.block_vehicle_steps.saturating_mul(threads) / self.states.len() as u64).max(1)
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
    pub fn step(&mut self, steps: u64) {
        self.step_until(steps, &mut || false);
    }

    /// Advance every vehicle by up to `steps` physics steps, asking `stop` between parallel
    /// blocks; returns the steps run (every vehicle ran the same number).
    pub fn step_until(&mut self, steps: u64, stop: &mut dyn FnMut() -> bool) -> u64 {
        let block = self.block_steps();
        let mut done = 0;
        while done < steps {
            let k = block.min(steps - done);
            self.step_block(k);
            done += k;
            if done < steps && stop() {
                break;
            }
        }
        done
    }

    /// One parallel block of `steps` steps.
    ///
    /// Scalar kernel: each vehicle runs all `steps` on its own (its record stays in L1). Lane
    /// kernels: each group of [`LANES`] consecutive vehicles runs all `steps` together. Rayon
    /// splits the batch into whole vehicles (groups) of at least 8 vehicles per task.
    fn step_block(&mut self, steps: u64) {
        let m = &self.model;
        let states = &mut self.states;
        let kernel = self.kernel;
        if states.len() <= SMALL_BATCH {
            // One task either way: run it on the calling thread. Handing it to the pool costs a
            // thread wake-up, far more than a few vehicles' steps (a Gymnasium env steps N = 1
            // by 10 steps per call). The same per-vehicle and per-group code, so the same bits.
            match kernel {
                Kernel::Scalar => states.iter_mut().for_each(|st| vehicle::step_n(m, st, steps)),
                _ => states
                    .chunks_mut(LANES)
                    .for_each(|group| lanes::step_group(kernel, m, group, steps)),
            }
            return;
        }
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
    ///
    /// Panics if the buffer cannot be allocated; [`Batch::record_until`] returns an error instead.
    pub fn record(&mut self, samples: usize, steps_per_sample: u64, layout: Layout) -> Vec<f64> {
        match self.record_until(samples, steps_per_sample, layout, &mut || false) {
            Ok((buf, _)) => buf,
            Err(e) => panic!("{e}"),
        }
    }

    /// [`Batch::record`] that asks `stop` between parallel blocks. Returns the buffer (shaped
    /// for all `samples`) and the number of samples recorded; samples after that are zero. The
    /// buffer is allocated before any step: a size that overflows or cannot be allocated is an
    /// error naming the figure, and the batch is left untouched.
    pub fn record_until(
        &mut self,
        samples: usize,
        steps_per_sample: u64,
        layout: Layout,
        stop: &mut dyn FnMut() -> bool,
    ) -> Result<(Vec<f64>, usize), ConfigError> {
        let n = self.states.len();
        let w = telemetry::width(&self.model, layout);
        let too_large = |what: &str| {
            ConfigError::new(
                "samples",
                format!("{n} vehicles × {samples} samples × {w} channels of 8 bytes {what}"),
            )
        };
        let bytes = telemetry_bytes(n, samples, w).ok_or_else(|| too_large("overflow a 64-bit size"))?;
        let len = usize::try_from(bytes / 8).map_err(|_| too_large("do not fit in memory"))?;
        let mut buf = Vec::new();
        buf.try_reserve_exact(len)
            .map_err(|_| too_large(&format!("= {bytes} bytes cannot be allocated")))?;
        buf.resize(len, 0.0);
        let block = self.block_steps();
        let mut done = 0;
        if steps_per_sample <= block {
            let per_block = ((block / steps_per_sample.max(1)) as usize).max(1);
            while done < samples {
                let end = samples.min(done + per_block);
                self.record_block(&mut buf, samples, done..end, steps_per_sample, layout);
                done = end;
                if done < samples && stop() {
                    break;
                }
            }
        } else {
            // A sample takes more than a block: step in blocks, then write the sample.
            while done < samples {
                if self.step_until(steps_per_sample, stop) < steps_per_sample {
                    break;
                }
                self.write_sample(&mut buf, samples, done, layout);
                done += 1;
                if done < samples && stop() {
                    break;
                }
            }
        }
        Ok((buf, done))
    }

    /// Samples `range` of a buffer of `samples` per vehicle, each after `steps_per_sample` steps.
    fn record_block(
        &mut self,
        buf: &mut [f64],
        samples: usize,
        range: std::ops::Range<usize>,
        steps_per_sample: u64,
        layout: Layout,
    ) {
        let m = &self.model;
        let w = telemetry::width(m, layout);
        if samples == 0 || w == 0 {
            return;
        }
        let states = &mut self.states;
        let kernel = self.kernel;
        self.pool.install(|| match kernel {
            Kernel::Scalar => states
                .par_iter_mut()
                .zip(buf.par_chunks_mut(samples * w))
                .with_min_len(8)
                .for_each(|(st, out)| {
                    for s in range.clone() {
                        vehicle::step_n(m, st, steps_per_sample);
                        telemetry::write_sample(m, st, layout, &mut out[s * w..(s + 1) * w]);
                    }
                }),
            _ => states
                .par_chunks_mut(LANES)
                .zip(buf.par_chunks_mut(LANES * samples * w))
                .with_min_len(8 / LANES)
                .for_each(|(group, out)| {
                    for s in range.clone() {
                        lanes::step_group(kernel, m, group, steps_per_sample);
                        for (j, st) in group.iter().enumerate() {
                            let o = (j * samples + s) * w;
                            telemetry::write_sample(m, st, layout, &mut out[o..o + w]);
                        }
                    }
                }),
        });
    }

    /// Write sample `s` of every vehicle (no stepping).
    fn write_sample(&mut self, buf: &mut [f64], samples: usize, s: usize, layout: Layout) {
        let m = &self.model;
        let w = telemetry::width(m, layout);
        if samples == 0 || w == 0 {
            return;
        }
        for (st, out) in self.states.iter().zip(buf.chunks_mut(samples * w)) {
            telemetry::write_sample(m, st, layout, &mut out[s * w..(s + 1) * w]);
        }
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
