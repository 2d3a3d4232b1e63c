//! The controller interface every controller implements, and what it reads of a vehicle.
//!
//! A controller is a type implementing [`Controller`]: constants derived once per model, a
//! fixed-size serialisable memory per vehicle, and one control period. A controller written once
//! over [`Real`] also implements [`LaneController`]: the engine then runs its `f64` instance for
//! one vehicle and its 4-lane instance for a lane group (the same operations per lane, so the
//! same bits), gathering and scattering its memory with the memory's [`LaneForm`] (derived by
//! `lane_memory!`). A controller without a lane form runs per vehicle inside a batch.
//!
//! Registering one: an arm in `config::ControllerKind` (and its schema entry), a line in the
//! `controllers!` list of `control/mod.rs`; see `docs/architecture.md`, "How to add".

use serde::{de::DeserializeOwned, Serialize};

use super::reference::ReferenceSample;
use super::{Command, ControlPlant, ManualInput, Observation};
use crate::config::ControlConfig;
use crate::math::{Quat, Quaternion, Vec3};
#[allow(unused_imports)] // named in the docs
use crate::simd::lane_form::LaneForm;
use crate::simd::real::{Real, F4, LANES};

/// What a controller reads of one engine vehicle: its body as stored (the quaternion of any
/// non-zero norm, as integrated), the time, the reference at that time (the set-point for a
/// hover reference) and the sticks.
#[derive(Clone, Copy, Debug)]
pub struct VehicleView<'a> {
    /// Simulation time, s.
    pub t_s: f64,
    pub p_W: &'a Vec3,
    pub v_W: &'a Vec3,
    pub q_WB: &'a Quaternion<f64>,
    pub w_B: &'a Vec3,
    pub reference: ReferenceSample,
    pub manual: &'a ManualInput,
}

impl VehicleView<'_> {
    /// The observation with the attitude normalised (as `BodyState::attitude`).
    #[inline]
    pub fn observation(&self) -> Observation {
        Observation {
            t_s: self.t_s,
            p_W: *self.p_W,
            v_W: *self.v_W,
            q_WB: Quat::new_normalize(*self.q_WB),
            w_B: *self.w_B,
        }
    }

    /// The inputs of a lane-form controller for this vehicle (the stored quaternion as it is).
    #[inline(always)]
    pub fn inputs(&self) -> InputsOf<f64> {
        InputsOf {
            p_W: (*self.p_W).into(),
            v_W: (*self.v_W).into(),
            q_WB: [self.q_WB.w, self.q_WB.i, self.q_WB.j, self.q_WB.k],
            w_B: (*self.w_B).into(),
            ref_p_W: self.reference.p_W.into(),
            ref_v_W: self.reference.v_W.into(),
            ref_a_W: self.reference.a_W.into(),
            ref_j_W: self.reference.j_W.into(),
            ref_yaw_rad: self.reference.yaw_rad,
            manual: [
                self.manual.thrust,
                self.manual.roll,
                self.manual.pitch,
                self.manual.yaw_rate,
            ],
        }
    }
}

/// What a lane-form controller reads of one vehicle (`R = f64`) or a lane group (`R = F4`):
/// the body, the reference (position, velocity, acceleration, jerk, heading; world frame) and the
/// sticks with values of type `R`; `q_WB` = (w, x, y, z), any non-zero norm (the controller
/// normalises it if it needs to).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct InputsOf<R> {
    pub p_W: [R; 3],
    pub v_W: [R; 3],
    pub q_WB: [R; 4],
    pub w_B: [R; 3],
    pub ref_p_W: [R; 3],
    pub ref_v_W: [R; 3],
    pub ref_a_W: [R; 3],
    pub ref_j_W: [R; 3],
    pub ref_yaw_rad: R,
    /// thrust, roll, pitch, yaw_rate sticks.
    pub manual: [R; 4],
}

/// A controller: constants derived once per model, per-vehicle memory, one control period.
pub trait Controller {
    /// What depends on the configuration and plant only (computed once per model, not per period).
    type Constants: Copy + std::fmt::Debug;
    /// Per-vehicle memory: fixed-size (no heap), serialisable; `Default` is the memory before the
    /// first period.
    type Memory: Copy + std::fmt::Debug + Default + PartialEq + Serialize + DeserializeOwned;

    fn constants(cfg: &ControlConfig, plant: &ControlPlant) -> Self::Constants;

    /// One control period (`plant.dt_s`) of one vehicle. Never panics, never allocates, finite
    /// output for finite input.
    fn period(
        k: &Self::Constants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut Self::Memory,
        v: &VehicleView,
    ) -> Command;
}

/// A controller written once over [`Real`] whose output is a wrench: its `f64` instance is the
/// per-vehicle period ([`wrench_period`]), its [`F4`] instance runs a lane group. `MemoryOf<R>` is
/// `repr(C)` over `R` (the AVX2 build reinterprets the `F4` form), and `Memory = MemoryOf<f64>`.
/// [`gather`](Self::gather) and [`write_lane`](Self::write_lane) are the memory's derived
/// [`LaneForm`]: implement them with [`lane_form_of_memory!`](crate::control::controller::lane_form_of_memory).
pub trait LaneController: Controller<Memory = Self::MemoryOf<f64>> {
    type MemoryOf<R: Real>: Copy;

    /// One control period: (collective thrust along body z, N; body torque, N·m), finite.
    fn period_of<R: Real>(
        k: &Self::Constants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut Self::MemoryOf<R>,
        x: &InputsOf<R>,
    ) -> (R, [R; 3]);

    /// The lane group of the memories `s[0..4]`.
    fn gather(s: [&Self::MemoryOf<f64>; LANES]) -> Self::MemoryOf<F4>;

    /// Write lane `l` of `w` into `out`.
    fn write_lane(w: &Self::MemoryOf<F4>, l: usize, out: &mut Self::MemoryOf<f64>);
}

/// [`LaneController::gather`] and [`LaneController::write_lane`] from the memory's [`LaneForm`]
/// (`lane_memory!`), inside the `impl LaneController`.
macro_rules! lane_form_of_memory {
    () => {
        #[inline(always)]
        fn gather(s: [&Self::MemoryOf<f64>; $crate::simd::real::LANES]) -> Self::MemoryOf<$crate::simd::real::F4> {
            $crate::simd::lane_form::LaneForm::gather(s)
        }
        #[inline(always)]
        fn write_lane(w: &Self::MemoryOf<$crate::simd::real::F4>, l: usize, out: &mut Self::MemoryOf<f64>) {
            $crate::simd::lane_form::LaneForm::write_lane(w, l, out)
        }
    };
}
pub(crate) use lane_form_of_memory;

/// [`Controller::period`] of a [`LaneController`]: the `f64` instance of its period, as a wrench.
#[inline(always)]
pub fn wrench_period<C: LaneController>(
    k: &C::Constants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    mem: &mut C::MemoryOf<f64>,
    v: &VehicleView,
) -> Command {
    let (thrust_n, [tx, ty, tz]) = C::period_of::<f64>(k, cfg, plant, mem, &v.inputs());
    Command::Wrench {
        thrust_n,
        torque_B: Vec3::new(tx, ty, tz),
    }
}
