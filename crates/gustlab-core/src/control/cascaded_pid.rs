//! `pid`: the cascaded, dt-aware PID controller (position → attitude → rate, plus altitude).
//!
//! Every loop is a [`PidMem`] element (derivative on the measurement, filtered at
//! `derivative_cutoff_hz`, integrator clamped at `integral_limit_fraction` × the loop's output
//! limit, conditional integration). dt = `plant.dt_s`. Angles are the Z-Y-X Euler roll φ, pitch θ,
//! yaw ψ of `q_WB` (rad); `wrap` maps to (−π, π]. g = `plant.gravity_mps2` (≥ 0.1 used as divisor).
//!
//! **Position** (keep_position && keep_attitude), world xy, m → m/s²:
//! `a_x = PID_pos(e_x; D from v_x) + kd·v_ref,x + a_ref,x`, `a_y` likewise (the feed-forward of a
//! moving reference, zero while hovering), where the error vector (x_sp − x, y_sp − y)
//! is first limited in norm to the leash `kd·max_horizontal_speed_mps/kp` (steady approach speed
//! ≤ that speed; the integrator holds while the leash is active); the vector (a_x, a_y) is clamped to
//! `|a| ≤ max_horizontal_accel_mps2`, rotated into the yaw frame
//! `a_f = cosψ·a_x + sinψ·a_y`, `a_l = −sinψ·a_x + cosψ·a_y`, and turned into the attitude whose
//! thrust axis is parallel to (a_f, a_l, g):
//! `θ_ref = atan(a_f/g)`, `φ_ref = −atan(a_l·cos θ_ref / g)` (the exact Z-Y-X decomposition; for
//! small angles this is −atan(a_l/g)). Positive pitch tilts the thrust toward +x, positive roll
//! toward −y. The combined tilt `acos(cos φ·cos θ) = atan(|a|/g)` is limited to `max_tilt_deg` by
//! scaling (a_f, a_l); each angle is then within the limit too. Without keep_position:
//! `φ_ref = manual.roll·max_tilt`, `θ_ref = manual.pitch·max_tilt`, combined tilt limited the same way.
//!
//! The set-point here is the reference position at the vehicle's time (`control::reference`).
//!
//! **Altitude** (keep_altitude): `a_z = PID_alt(e_z; D from v_z) + kd·v_ref,z + a_ref,z`,
//! e_z = z_sp − z limited to the
//! leash `±kd·max_vertical_speed_mps/kp` (integrator holds while limited), clamped to
//! `[−0.8 g, max(max_thrust_n/m − g, 0)]`;
//! `T = m (g + a_z) / max(cos φ cos θ, 0.5)` clamped to `[0, max_thrust_n]` (N, along body z).
//! Off: `T = manual.thrust · max_thrust_n`.
//!
//! **Attitude** (keep_attitude), Euler-angle errors (not a quaternion error):
//! `φ̇_c = PID_att(wrap(φ_ref − φ))`, `θ̇_c = PID_att(wrap(θ_ref − θ))`,
//! `ψ̇_c = PID_yaw(wrap(ψ_sp − ψ))`, D from the measured Euler rates, each limited to
//! ±max_rate_rad_s; the heading set-point is `ψ_sp = wrap(setpoint.yaw_rad + Ψ_stick)`, where
//! `Ψ_stick += manual.yaw_rate · max_yaw_rate · dt` is kept in the state (so a live change of the
//! configured heading takes effect). Euler rates → body rates (Z-Y-X kinematics):
//! `p = φ̇ − sinθ ψ̇`, `q = cosφ θ̇ + sinφ cosθ ψ̇`, `r = −sinφ θ̇ + cosφ cosθ ψ̇`.
//! Off (rate mode): `(p, q, r)_c = (manual.roll·max_rate, manual.pitch·max_rate,
//! manual.yaw_rate·max_yaw_rate)`. Body-rate commands are limited to ±max_rate_rad_s.
//!
//! **Rate** (always): `α_i = PID_rate(ω_c,i − ω_i; D from ω_i)` (roll/pitch: `pid.rate`, yaw:
//! `pid.yaw_rate`), limited to ±`max_angular_accel_rad_s2`;
//! `τ_B = J α + ω × (J ω)`, J = diag(`plant.inertia_diag_kg_m2`) (N·m, body).

use serde::{Deserialize, Serialize};

pub use super::angles::{attitude_from_tilt_vector, euler_with_trig, fast_hypot, wrap_pi};
use super::angles::{attitude_from_tilt_vector_of, euler_with_trig_of, fast_hypot_of, wrap_pi_of};
pub use super::controller::InputsOf;
use super::controller::{lane_form_of_memory, wrench_period, Controller, LaneController, VehicleView};
use super::pid_element::{DerivativeOf, PidMem, PidParams};
use super::{Command, ControlPlant};
use crate::config::ControlConfig;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::Real;

/// Approach-speed leash: limit the error vector (e_a, e_b) to the norm kd·v_max/kp, at which the
/// loop's steady approach speed (a = 0 ⇒ v = kp·e/kd) is v_max; while it is active the
/// integrator holds (the returned `ki` is 0 for this update; the integral, kept in output units,
/// stays). No leash when kp or kd is 0. Returns (e_a, e_b, ki).
#[inline(always)]
fn leash_xy<R: Real>(e_a: R, e_b: R, prm: &PidParams, v_max: f64) -> (R, R, R) {
    let g = prm.gains;
    let s = R::splat;
    if !(g.kp > 0.0 && g.kd > 0.0) {
        return (e_a, e_b, s(g.ki));
    }
    let e_max = s(g.kd * v_max / g.kp);
    let b_zero = e_b.le(s(0.0)) & e_b.ge(s(0.0));
    let n = R::select(b_zero, e_a.abs(), fast_hypot_of(e_a, e_b));
    let active = n.gt(e_max) & n.is_finite();
    let k = e_max / n;
    (
        R::select(active, e_a * k, e_a),
        R::select(active, e_b * k, e_b),
        R::select(active, s(0.0), s(g.ki)),
    )
}

/// [`leash_xy`] of a scalar error (|e| as its norm).
#[inline(always)]
fn leash_1d<R: Real>(e: R, prm: &PidParams, v_max: f64) -> (R, R) {
    let g = prm.gains;
    let s = R::splat;
    if !(g.kp > 0.0 && g.kd > 0.0) {
        return (e, s(g.ki));
    }
    let e_max = s(g.kd * v_max / g.kp);
    let n = e.abs();
    let active = n.gt(e_max) & n.is_finite();
    (
        R::select(active, e * (e_max / n), e),
        R::select(active, s(0.0), s(g.ki)),
    )
}

/// Memory of the cascaded controller, one PID element per loop and axis, for one vehicle
/// (`R = f64`, stored in the vehicle's state) or a lane group (`R = F4`).
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(bound(
    serialize = "R: Serialize, R::Mask: Serialize",
    deserialize = "R: Deserialize<'de>, R::Mask: Deserialize<'de>"
))]
#[repr(C)]
pub struct CascadedMem<R: Real> {
    pub position_x: PidMem<R>,
    pub position_y: PidMem<R>,
    pub altitude: PidMem<R>,
    pub roll: PidMem<R>,
    pub pitch: PidMem<R>,
    pub yaw: PidMem<R>,
    pub rate_x: PidMem<R>,
    pub rate_y: PidMem<R>,
    pub rate_z: PidMem<R>,
    /// Integral of the yaw-rate stick, rad, wrapped to (−π, π]; the heading set-point is
    /// `setpoint.yaw_rad` plus this.
    pub yaw_stick_rad: R,
}

lane_memory!(CascadedMem {
    position_x,
    position_y,
    altitude,
    roll,
    pitch,
    yaw,
    rate_x,
    rate_y,
    rate_z,
    yaw_stick_rad
});

/// One vehicle's memory of the cascaded controller.
pub type CascadedPidState = CascadedMem<f64>;

/// Roll and pitch references, rad, from the position loop or the sticks.
#[inline(always)]
fn attitude_reference<R: Real>(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedMem<R>,
    x: &InputsOf<R>,
    (sy, cy): (R, R),
    k: &PidConstants,
) -> (R, R) {
    let pc = &cfg.pid;
    let s = R::splat;
    let (alpha, tan_max_tilt) = (k.alpha, k.tan_max_tilt);
    let max_tilt = cfg.max_tilt_deg.to_radians();
    let g = plant.gravity_mps2.max(0.1);
    if cfg.keep_position && cfg.keep_attitude {
        let a_lim = pc.max_horizontal_accel_mps2;
        let prm = k.position;
        let (e_x, e_y, ki) = leash_xy(
            x.ref_p_W[0] - x.p_W[0],
            x.ref_p_W[1] - x.p_W[1],
            &prm,
            pc.max_horizontal_speed_mps,
        );
        let a_x = st
            .position_x
            .update(&prm, ki, alpha, e_x, DerivativeOf::Rate(x.v_W[0]))
            .out;
        let a_y = st
            .position_y
            .update(&prm, ki, alpha, e_y, DerivativeOf::Rate(x.v_W[1]))
            .out;
        // Feed-forward of a moving reference (zero for hover): kd·v_ref makes the D term act on
        // the velocity error, a_ref is the reference's own acceleration.
        let a_x = a_x + (s(prm.gains.kd) * x.ref_v_W[0] + x.ref_a_W[0]);
        let a_y = a_y + (s(prm.gains.kd) * x.ref_v_W[1] + x.ref_a_W[1]);
        let n = fast_hypot_of(a_x, a_y);
        let lim = R::select(n.gt(s(a_lim)) & n.gt(s(0.0)), s(a_lim) / n, s(1.0));
        let (a_x, a_y) = (a_x * lim, a_y * lim);
        let a_f = cy * a_x + sy * a_y;
        let a_l = -sy * a_x + cy * a_y;
        let inv_g = s(1.0 / g);
        attitude_from_tilt_vector_of(a_f * inv_g, a_l * inv_g, tan_max_tilt)
    } else {
        let roll = x.manual[1].clamp_to(-1.0, 1.0) * s(max_tilt);
        let pitch = x.manual[2].clamp_to(-1.0, 1.0) * s(max_tilt);
        // Tilt vector of that attitude: t_f = tan θ, t_l = −tan φ / cos θ; then limit it.
        attitude_from_tilt_vector_of(
            pitch.map(f64::tan),
            -roll.map(f64::tan) / pitch.map(f64::cos),
            tan_max_tilt,
        )
    }
}

/// The controller's constants that depend on the configuration and plant only (an `exp`, a
/// `tan` and each loop's parameters): computed once per model by the engine instead of once per
/// period.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidConstants {
    /// Derivative filter coefficient α = 1 − exp(−2π f_c dt) shared by every loop.
    pub alpha: f64,
    /// tan of the tilt limit (clamped to [0, 1.5] rad).
    pub tan_max_tilt: f64,
    /// Each loop's gains and limits (module docs).
    pub position: PidParams,
    pub altitude: PidParams,
    pub attitude: PidParams,
    pub yaw: PidParams,
    pub rate: PidParams,
    pub yaw_rate: PidParams,
}

impl PidConstants {
    pub fn new(cfg: &ControlConfig, plant: &ControlPlant) -> Self {
        let pc = &cfg.pid;
        let (dt, frac, fc) = (plant.dt_s, pc.integral_limit_fraction, pc.derivative_cutoff_hz);
        let g = plant.gravity_mps2;
        let climb_max = (plant.max_thrust_n.max(0.0) / plant.mass_kg.max(1e-9) - g).max(0.0);
        let max_rate = pc.max_rate_rad_s.max(0.0);
        let a_lim = pc.max_angular_accel_rad_s2;
        Self {
            alpha: PidParams::symmetric(pc.rate, dt, 1.0, frac, fc).alpha(),
            tan_max_tilt: cfg.max_tilt_deg.to_radians().clamp(0.0, 1.5).tan(),
            position: PidParams::symmetric(pc.position, dt, pc.max_horizontal_accel_mps2, frac, fc),
            altitude: PidParams::asymmetric(pc.altitude, dt, -0.8 * g, climb_max, frac, fc),
            attitude: PidParams::symmetric(pc.attitude, dt, max_rate, frac, fc),
            yaw: PidParams::symmetric(pc.yaw, dt, max_rate, frac, fc),
            rate: PidParams::symmetric(pc.rate, dt, a_lim, frac, fc),
            yaw_rate: PidParams::symmetric(pc.yaw_rate, dt, a_lim, frac, fc),
        }
    }
}

/// The cascaded `pid` controller (module docs), written once over [`Real`].
pub struct CascadedPid;

impl Controller for CascadedPid {
    type Constants = PidConstants;
    type Memory = CascadedPidState;

    fn constants(cfg: &ControlConfig, plant: &ControlPlant) -> PidConstants {
        PidConstants::new(cfg, plant)
    }

    #[inline(always)]
    fn period(
        k: &PidConstants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut CascadedPidState,
        v: &VehicleView,
    ) -> Command {
        wrench_period::<Self>(k, cfg, plant, mem, v)
    }
}

impl LaneController for CascadedPid {
    type MemoryOf<R: Real> = CascadedMem<R>;

    lane_form_of_memory!();

    #[inline(always)]
    fn period_of<R: Real>(
        k: &PidConstants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut CascadedMem<R>,
        x: &InputsOf<R>,
    ) -> (R, [R; 3]) {
        control_of(k, cfg, plant, mem, x)
    }
}

/// q/|q| as `UnitQuaternion::new_normalize`: nalgebra's norm of the coordinates [x, y, z, w],
/// 0 + ((x² + z²) + (y² + w²)), then a division per coordinate.
#[inline(always)]
fn normalised<R: Real>(q: [R; 4]) -> [R; 4] {
    let [w, x, y, z] = q;
    let n = (R::splat(0.0) + ((x * x + z * z) + (y * y + w * w))).sqrt();
    [w / n, x / n, y / n, z / n]
}

/// One control period of one vehicle or a lane group: (collective thrust, N; body torque, N·m),
/// finite.
#[inline(always)]
pub fn control_of<R: Real>(
    k: &PidConstants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedMem<R>,
    x: &InputsOf<R>,
) -> (R, [R; 3]) {
    let pc = &cfg.pid;
    let s = R::splat;
    let dt = plant.dt_s;
    let m = plant.mass_kg.max(1e-9);
    let g = plant.gravity_mps2;
    let t_max = plant.max_thrust_n.max(0.0);
    let max_rate = pc.max_rate_rad_s.max(0.0);
    let max_yaw_rate = cfg.max_yaw_rate_deg_s.to_radians();

    let ([roll, pitch, yaw], [sr, cr, sp_, cp, sy, cy]) = euler_with_trig_of(normalised(x.q_WB));
    let w = x.w_B;
    // Every loop shares dt and the derivative cut-off: one filter coefficient.
    let alpha = k.alpha;

    // Altitude → collective thrust.
    let thrust_n = if cfg.keep_altitude {
        let prm = k.altitude;
        let (e, ki) = leash_1d(x.ref_p_W[2] - x.p_W[2], &prm, pc.max_vertical_speed_mps);
        let a_z = st.altitude.update(&prm, ki, alpha, e, DerivativeOf::Rate(x.v_W[2])).out
            + (s(prm.gains.kd) * x.ref_v_W[2] + x.ref_a_W[2]);
        let c = (cr * cp).max(s(0.5));
        (s(m) * (s(g) + a_z) / c).clamp_to(0.0, t_max)
    } else {
        x.manual[0].clamp_to(0.0, 1.0) * s(t_max)
    };

    // Attitude → body-rate commands.
    let w_cmd = if cfg.keep_attitude {
        let (roll_ref, pitch_ref) = attitude_reference(cfg, plant, st, x, (sy, cy), k);
        st.yaw_stick_rad = wrap_pi_of(st.yaw_stick_rad + x.manual[3].clamp_to(-1.0, 1.0) * s(max_yaw_rate) * s(dt));
        let yaw_sp = wrap_pi_of(x.ref_yaw_rad + st.yaw_stick_rad);

        // Measured Euler rates (for the D terms), cos θ kept away from 0.
        let cp_safe = R::select(cp.abs().lt(s(1e-3)), cp.map(|c| 1e-3_f64.copysign(c)), cp);
        let yaw_dot = (w[1] * sr + w[2] * cr) / cp_safe;
        let roll_dot = w[0] + yaw_dot * sp_;
        let pitch_dot = w[1] * cr - w[2] * sr;

        let (prm_att, prm_yaw) = (&k.attitude, &k.yaw);
        let (ki_att, ki_yaw) = (s(pc.attitude.ki), s(pc.yaw.ki));
        let rd = st
            .roll
            .update(
                prm_att,
                ki_att,
                alpha,
                wrap_pi_of(roll_ref - roll),
                DerivativeOf::Rate(roll_dot),
            )
            .out;
        let pd = st
            .pitch
            .update(
                prm_att,
                ki_att,
                alpha,
                wrap_pi_of(pitch_ref - pitch),
                DerivativeOf::Rate(pitch_dot),
            )
            .out;
        let yd = st
            .yaw
            .update(
                prm_yaw,
                ki_yaw,
                alpha,
                wrap_pi_of(yaw_sp - yaw),
                DerivativeOf::Rate(yaw_dot),
            )
            .out;
        [rd - sp_ * yd, cr * pd + sr * cp * yd, -sr * pd + cr * cp * yd]
    } else {
        [
            x.manual[1].clamp_to(-1.0, 1.0) * s(max_rate),
            x.manual[2].clamp_to(-1.0, 1.0) * s(max_rate),
            x.manual[3].clamp_to(-1.0, 1.0) * s(max_yaw_rate),
        ]
    };
    let w_cmd = [
        w_cmd[0].clamp_to(-max_rate, max_rate),
        w_cmd[1].clamp_to(-max_rate, max_rate),
        w_cmd[2].clamp_to(-max_rate, max_rate),
    ];

    // Rate loop → angular acceleration → torque.
    let (prm_rate, prm_yaw_rate) = (&k.rate, &k.yaw_rate);
    let (ki_rate, ki_yaw_rate) = (s(pc.rate.ki), s(pc.yaw_rate.ki));
    let acc = [
        st.rate_x
            .update(
                prm_rate,
                ki_rate,
                alpha,
                w_cmd[0] - w[0],
                DerivativeOf::Difference(w[0]),
            )
            .out,
        st.rate_y
            .update(
                prm_rate,
                ki_rate,
                alpha,
                w_cmd[1] - w[1],
                DerivativeOf::Difference(w[1]),
            )
            .out,
        st.rate_z
            .update(
                prm_yaw_rate,
                ki_yaw_rate,
                alpha,
                w_cmd[2] - w[2],
                DerivativeOf::Difference(w[2]),
            )
            .out,
    ];
    let j = plant.inertia_diag_kg_m2;
    let j = [s(j.x), s(j.y), s(j.z)];
    let jw = [j[0] * w[0], j[1] * w[1], j[2] * w[2]];
    // J·α + ω × (J·ω), the cross product as nalgebra's.
    let wxjw = [
        w[1] * jw[2] - w[2] * jw[1],
        w[2] * jw[0] - w[0] * jw[2],
        w[0] * jw[1] - w[1] * jw[0],
    ];
    let torque_B = [
        (j[0] * acc[0] + wxjw[0]).finite_or(0.0),
        (j[1] * acc[1] + wxjw[1]).finite_or(0.0),
        (j[2] * acc[2] + wxjw[2]).finite_or(0.0),
    ];
    (thrust_n.finite_or(0.0), torque_B)
}
