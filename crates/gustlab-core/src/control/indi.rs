//! `indi`: incremental nonlinear dynamic inversion. The attitude loop is the INDI of Smeur, Chu &
//! de Croon ("Adaptive incremental nonlinear dynamic inversion for attitude control of micro air
//! vehicles", JGCD 2016): angular-acceleration feedback from the filtered rate derivative, an
//! actuator model, and the increment of the torque. Above it an incremental loop on the linear
//! acceleration, as in Tal & Karaman ("Accurate tracking of aggressive quadrotor trajectories using
//! incremental nonlinear dynamic inversion and differential flatness", IEEE TCST 2021): the
//! increment of the specific thrust vector. Neither loop needs a model of the air: whatever force
//! or torque the wind adds shows in the measured accelerations and is cancelled at the next
//! period. Written once over [`Real`] (lane groups run its 4-lane instance); any rotor layout (the
//! output is a wrench, which the allocation turns into rotor speeds).
//!
//! World z up, g = `plant.gravity_mps2`, m = `plant.mass_kg`, J = diag(`plant.inertia_diag_kg_m2`),
//! dt = `plant.dt_s`; gains are `cfg.indi`. Every period:
//!
//! **Filters** — one second-order Butterworth low-pass H(s) (`filter_cutoff_hz`, exact
//! discretisation, [`SecondOrderLowPass`]) on each signal, so their delays match:
//! ```text
//! ω_f, ω̇_f  = H·ω                       (body rates and their filtered derivative)
//! v_f, a_f  = H·v                       (velocity and the measured acceleration, world)
//! τ_f       = H·τ_m                     (actuator-model torque)
//! T_f       = H·(f_m/m · R ẑ)            (actuator-model specific thrust vector, world)
//! ```
//! **Acceleration loop** (keep_position, keep_altitude) — with a_c the position loops' command
//! (`tracking::position_accel`: a_r + kp·e + ki·∫e + kd·ė, the pid's speed leash):
//! ```text
//! T_c = T_f + (a_c − a_f)               (the specific thrust that adds the missing acceleration)
//! T_c,z ∈ [0.2 g, T_max/m],  |T_c,xy| ≤ T_c,z·tan(max_tilt)
//! f   = m·T_c·(R ẑ)  clamped to [0, T_max]
//! ```
//! v̇ = T + g·(−ẑ) + d/m for any outside force d, and T_f, a_f carry the same delay, so
//! T_c = a_c + g·ẑ − d/m without knowing d. Keep position off: T_c,xy is the stick attitude's
//! acceleration (as `se3`); keep altitude off: f = stick × T_max and T_c,z = g.
//!
//! **Attitude loop** — the desired attitude R_d has its thrust axis along T_c at the heading
//! ψ_r + Ψ_stick; e_R, e_Ω and Ω_d (from the reference jerk) as `se3` (`tracking::attitude_errors`):
//! ```text
//! α_d = −K_R·e_R − K_Ω·e_Ω              (rate mode: −K_Ω·(ω − ω_c))
//! τ_c = τ_f + J·(α_d − ω̇_f)             each axis clamped to ±τ_max (plant.max_torque_B_nm)
//! ```
//! J·ω̇ = τ + τ_d − ω × Jω, so τ_c − τ_f = J·(α_d − ω̇_f) cancels the outside torque τ_d and the
//! gyroscopic term at once.
//!
//! **Actuator model** — the rotors follow their commands with the motor time constant τ_mot
//! (`plant.motor_time_constant_s`); the model applies that first-order lag to the command itself:
//! `τ_m += (1 − e^{−dt/τ_mot})·(τ_c − τ_m)`, `f_m` likewise. It does not see the allocation's
//! saturation (the clamp to ±τ_max keeps the increment from winding up there). On the first period
//! the filters start at the measured ω and v, the model at hover (f_m = m·g, τ_m = 0).

use serde::{Deserialize, Serialize};

use super::angles::wrap_pi_of;
use super::controller::{lane_form_of_memory, wrench_period, Controller, InputsOf, LaneController, VehicleView};
use super::lowpass2::{SecondOrderLowPass, BUTTERWORTH_DAMPING};
use super::tracking::{
    angular_accel, attitude_errors, column, dot, position_accel, rotation_of, stick_accel_xy, AttitudeGains,
    PositionLoops,
};
use super::{Command, ControlPlant};
use crate::config::ControlConfig;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::Real;

/// Memory of the indi controller: the filters' states, the actuator model, the position integral
/// and the yaw-stick heading.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(bound(serialize = "R: Serialize", deserialize = "R: Deserialize<'de>"))]
#[repr(C)]
pub struct IndiMem<R: Real> {
    /// 0 before the first period (the filters then start at the measurements), 1 after.
    pub started: R,
    /// Filtered body rates, rad/s, and their derivative (the angular acceleration), rad/s².
    pub rate_f_rad_s: [R; 3],
    pub ang_accel_f_rad_s2: [R; 3],
    /// Filtered velocity, world, m/s, and its derivative (the measured acceleration), m/s².
    pub vel_f_mps: [R; 3],
    pub accel_f_mps2: [R; 3],
    /// Actuator-model body torque, N·m; filtered, and the filter's derivative state, N·m/s.
    pub torque_model_nm: [R; 3],
    pub torque_f_nm: [R; 3],
    pub torque_f_dot_nm_s: [R; 3],
    /// Actuator-model collective thrust, N.
    pub thrust_model_n: R,
    /// Filtered actuator-model specific thrust vector, world, m/s², and its derivative state.
    pub spec_thrust_f_mps2: [R; 3],
    pub spec_thrust_f_dot_mps3: [R; 3],
    /// ∫ e dt of the position loops, world, m·s.
    pub integral_m_s: [R; 3],
    /// Integral of the yaw-rate stick, rad, wrapped to (−π, π].
    pub yaw_stick_rad: R,
}

lane_memory!(IndiMem {
    started,
    rate_f_rad_s,
    ang_accel_f_rad_s2,
    vel_f_mps,
    accel_f_mps2,
    torque_model_nm,
    torque_f_nm,
    torque_f_dot_nm_s,
    thrust_model_n,
    spec_thrust_f_mps2,
    spec_thrust_f_dot_mps3,
    integral_m_s,
    yaw_stick_rad
});

/// What depends on the configuration and plant only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IndiConstants {
    pub filter: SecondOrderLowPass,
    /// 1 − e^{−dt/τ_mot}: the actuator model's step toward its command.
    pub actuator_step: f64,
    /// tan of the tilt limit (clamped to [0, 1.5] rad).
    pub tan_max_tilt: f64,
    /// Torque clamp per body axis, N·m (≥ 0).
    pub torque_max_nm: [f64; 3],
}

/// The `indi` controller (module docs).
pub struct Indi;

impl Controller for Indi {
    type Constants = IndiConstants;
    type Memory = IndiMem<f64>;

    fn constants(cfg: &ControlConfig, plant: &ControlPlant) -> IndiConstants {
        // The schema keeps the cutoff below half the control rate when indi flies; clamp here too
        // so that constants of any configuration are finite.
        let cutoff = cfg.indi.filter_cutoff_hz.clamp(1e-3, 0.45 / plant.dt_s.max(1e-9));
        let tau = plant.motor_time_constant_s.max(1e-6);
        let t = plant.max_torque_B_nm;
        IndiConstants {
            filter: SecondOrderLowPass::new(cutoff, BUTTERWORTH_DAMPING, plant.dt_s),
            actuator_step: 1.0 - (-plant.dt_s / tau).exp(),
            tan_max_tilt: cfg.max_tilt_deg.to_radians().clamp(0.0, 1.5).tan(),
            torque_max_nm: [t.x, t.y, t.z].map(|v| if v.is_nan() { 0.0 } else { v.max(0.0) }),
        }
    }

    #[inline(always)]
    fn period(
        k: &IndiConstants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut IndiMem<f64>,
        v: &VehicleView,
    ) -> Command {
        wrench_period::<Self>(k, cfg, plant, mem, v)
    }
}

impl LaneController for Indi {
    type MemoryOf<R: Real> = IndiMem<R>;

    lane_form_of_memory!();

    #[inline(always)]
    fn period_of<R: Real>(
        k: &IndiConstants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut IndiMem<R>,
        x: &InputsOf<R>,
    ) -> (R, [R; 3]) {
        control_of(k, cfg, plant, mem, x)
    }
}

/// Start the filters at the measurements and the actuator model at hover (first period only).
#[inline(always)]
// Index loops on purpose: inlined into the `#[target_feature]` group loop, where chained
// iterators are not inlined (docs/architecture.md, "Written once, run at two widths").
#[allow(clippy::needless_range_loop)]
fn start<R: Real>(st: &mut IndiMem<R>, m: f64, g: f64, b3: [R; 3], x: &InputsOf<R>) {
    let s = R::splat;
    let first = st.started.lt(s(0.5));
    let pick = |now: R, fresh: R| R::select(first, fresh, now);
    for i in 0..3 {
        st.rate_f_rad_s[i] = pick(st.rate_f_rad_s[i], x.w_B[i]);
        st.ang_accel_f_rad_s2[i] = pick(st.ang_accel_f_rad_s2[i], s(0.0));
        st.vel_f_mps[i] = pick(st.vel_f_mps[i], x.v_W[i]);
        st.accel_f_mps2[i] = pick(st.accel_f_mps2[i], s(0.0));
        st.torque_model_nm[i] = pick(st.torque_model_nm[i], s(0.0));
        st.torque_f_nm[i] = pick(st.torque_f_nm[i], s(0.0));
        st.torque_f_dot_nm_s[i] = pick(st.torque_f_dot_nm_s[i], s(0.0));
        st.spec_thrust_f_mps2[i] = pick(st.spec_thrust_f_mps2[i], s(g) * b3[i]);
        st.spec_thrust_f_dot_mps3[i] = pick(st.spec_thrust_f_dot_mps3[i], s(0.0));
    }
    st.thrust_model_n = pick(st.thrust_model_n, s(m * g));
    st.started = s(1.0);
}

/// One control period of one vehicle or a lane group: (collective thrust, N; body torque, N·m).
#[inline(always)]
#[allow(clippy::needless_range_loop)] // as `start`
pub fn control_of<R: Real>(
    k: &IndiConstants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut IndiMem<R>,
    x: &InputsOf<R>,
) -> (R, [R; 3]) {
    let c = &cfg.indi;
    let s = R::splat;
    let dt = plant.dt_s;
    let m = plant.mass_kg.max(1e-9);
    let g = plant.gravity_mps2;
    let t_max = plant.max_thrust_n.max(0.0);
    let r = rotation_of(x.q_WB);
    let body_z = column(&r, 2);
    start(st, m, g, body_z, x);

    // Filters: measurements and actuator model through the same H(s).
    let f = &k.filter;
    let thrust_per_kg = st.thrust_model_n * s(1.0 / m);
    for i in 0..3 {
        f.step(&mut st.rate_f_rad_s[i], &mut st.ang_accel_f_rad_s2[i], x.w_B[i]);
        f.step(&mut st.vel_f_mps[i], &mut st.accel_f_mps2[i], x.v_W[i]);
        f.step(
            &mut st.torque_f_nm[i],
            &mut st.torque_f_dot_nm_s[i],
            st.torque_model_nm[i],
        );
        f.step(
            &mut st.spec_thrust_f_mps2[i],
            &mut st.spec_thrust_f_dot_mps3[i],
            thrust_per_kg * body_z[i],
        );
    }

    // Acceleration loop: the specific thrust vector, world, m/s².
    let loops = PositionLoops {
        horizontal: c.position,
        vertical: c.altitude,
        integral_limit_mps2: c.integral_limit_mps2,
        max_horizontal_speed_mps: c.max_horizontal_speed_mps,
        max_vertical_speed_mps: c.max_vertical_speed_mps,
    };
    let a_c = position_accel(&loops, dt, &mut st.integral_m_s, x);
    let mut t_c: [R; 3] = std::array::from_fn(|i| st.spec_thrust_f_mps2[i] + a_c[i] - st.accel_f_mps2[i]);
    if !(cfg.keep_position && cfg.keep_attitude) {
        [t_c[0], t_c[1]] = stick_accel_xy(cfg, g, &r, x);
    }
    if !cfg.keep_altitude {
        t_c[2] = s(g);
    }
    t_c[2] = t_c[2].clamp_to(0.2 * g, t_max / m);
    let xy_max = t_c[2] * s(k.tan_max_tilt);
    let n_xy = (t_c[0] * t_c[0] + t_c[1] * t_c[1]).sqrt();
    let lim = R::select(n_xy.gt(xy_max) & n_xy.gt(s(0.0)), xy_max / n_xy, s(1.0));
    t_c[0] = t_c[0] * lim;
    t_c[1] = t_c[1] * lim;
    let f_w = t_c.map(|v| s(m) * v);
    let thrust_n = if cfg.keep_altitude {
        dot(f_w, body_z).clamp_to(0.0, t_max)
    } else {
        x.manual[0].clamp_to(0.0, 1.0) * s(t_max)
    }
    .finite_or(0.0);

    // Attitude loop: the angular-acceleration reference and the torque increment.
    let w = x.w_B;
    let errors = if cfg.keep_attitude {
        st.yaw_stick_rad = wrap_pi_of(
            st.yaw_stick_rad + x.manual[3].clamp_to(-1.0, 1.0) * s(cfg.max_yaw_rate_deg_s.to_radians() * dt),
        );
        let psi = x.ref_yaw_rad + st.yaw_stick_rad;
        let jerk = (cfg.keep_position && cfg.keep_attitude)
            .then(|| (x.ref_j_W, s(m) / dot(f_w, f_w).sqrt().max(s(0.1 * m * g.max(0.1)))));
        Some(attitude_errors(f_w, psi, &r, w, jerk))
    } else {
        None
    };
    let gains = AttitudeGains {
        kr: c.attitude_kr,
        kw: c.rate_kw,
        yaw_kr: c.yaw_kr,
        yaw_kw: c.yaw_kw,
        max_rate_rad_s: c.max_rate_rad_s,
    };
    let alpha_d = angular_accel(&gains, cfg, errors, w, &x.manual);
    let j = plant.inertia_diag_kg_m2;
    let j = [j.x, j.y, j.z];
    let torque_B: [R; 3] = std::array::from_fn(|i| {
        let lim = k.torque_max_nm[i];
        (st.torque_f_nm[i] + s(j[i]) * (alpha_d[i] - st.ang_accel_f_rad_s2[i]))
            .clamp_to(-lim, lim)
            .finite_or(0.0)
    });

    // Actuator model: the commands through the rotors' first-order lag.
    let a = s(k.actuator_step);
    for i in 0..3 {
        st.torque_model_nm[i] = st.torque_model_nm[i] + a * (torque_B[i] - st.torque_model_nm[i]);
    }
    st.thrust_model_n = st.thrust_model_n + a * (thrust_n - st.thrust_model_n);
    (thrust_n, torque_B)
}
