//! `pid`: the cascaded, dt-aware PID controller (position → attitude → rate, plus altitude).
//!
//! Every loop is a [`PidState`] element (derivative on the measurement, filtered at
//! `derivative_cutoff_hz`, integrator clamped at `integral_limit_fraction` × the loop's output
//! limit, conditional integration). dt = `plant.dt_s`. Angles are the Z-Y-X Euler roll φ, pitch θ,
//! yaw ψ of `q_WB` (rad); `wrap` maps to (−π, π]. g = `plant.gravity_mps2` (≥ 0.1 used as divisor).
//!
//! **Position** (keep_position && keep_attitude), world xy, m → m/s²:
//! `a_x = PID_pos(e_x; D from v_x)`, `a_y` likewise, where the error vector (x_sp − x, y_sp − y)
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
//! **Altitude** (keep_altitude): `a_z = PID_alt(e_z; D from v_z)`, e_z = z_sp − z limited to the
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

use super::pid_element::{DerivativeOf, PidMem, PidParams, PidState};
use super::{Command, ControlPlant, ManualInput, Observation, Setpoint};
use crate::config::ControlConfig;
use crate::math::{Quat, Quaternion, Vec3};
use crate::simd::real::{Mask, Real, F4, LANES};
use crate::simd::trig::{asin_with_cos_of, atan2_of, atan_of};

use std::f64::consts::PI;

/// Memory of the cascaded controller: one PID element per loop and axis.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CascadedPidState {
    pub position_x: PidState,
    pub position_y: PidState,
    pub altitude: PidState,
    pub roll: PidState,
    pub pitch: PidState,
    pub yaw: PidState,
    pub rate_x: PidState,
    pub rate_y: PidState,
    pub rate_z: PidState,
    /// Integral of the yaw-rate stick, rad, wrapped to (−π, π]; the heading set-point is
    /// `setpoint.yaw_rad` plus this.
    pub yaw_stick_rad: f64,
}

/// Angle wrapped to (−π, π]; non-finite → 0.
#[inline]
pub fn wrap_pi(a: f64) -> f64 {
    // Fast path, bit-identical to the general formula: for |a| < 3 < π the floor below is 0.
    if a.abs() < 3.0 {
        return a;
    }
    if !a.is_finite() {
        return 0.0;
    }
    let w = a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor();
    // w ∈ [−π, π); map −π to π.
    if w <= -PI {
        w + 2.0 * PI
    } else {
        w
    }
}

/// [`wrap_pi`] per lane.
#[inline(always)]
fn wrap_pi_of<R: Real>(a: R) -> R {
    let fast = a.abs().lt(R::splat(3.0));
    if fast.all() {
        return a;
    }
    wrap_pi_lanes(a)
}

#[cold]
#[inline(never)]
fn wrap_pi_lanes<R: Real>(a: R) -> R {
    a.map(wrap_pi)
}

/// √(x² + y²) by one sqrt (within 1 ulp of `hypot`, several times cheaper); falls back to
/// `hypot` where the squares would overflow or underflow.
#[inline]
pub fn fast_hypot(x: f64, y: f64) -> f64 {
    fast_hypot_of(x, y)
}

#[inline(always)]
fn fast_hypot_of<R: Real>(x: R, y: R) -> R {
    let s = x * x + y * y;
    let ok = s.is_finite() & s.gt(R::splat(1e-290));
    let mut r = s.sqrt();
    if !ok.all() {
        hypot_fallback(ok, x, y, &mut r);
    }
    r
}

/// The lanes of [`fast_hypot_of`] not `ok`: libm's `hypot`.
#[cold]
#[inline(never)]
fn hypot_fallback<R: Real>(ok: R::Mask, x: R, y: R, r: &mut R) {
    for l in 0..R::LANES {
        if !ok.lane(l) {
            r.set_lane(l, x.lane(l).hypot(y.lane(l)));
        }
    }
}

/// Z-Y-X Euler angles (roll φ, pitch θ, yaw ψ), rad, of a unit quaternion and their sines and
/// cosines `(sin φ, cos φ, sin θ, cos θ, sin ψ, cos ψ)`, from the rotation-matrix entries:
/// θ = −asin R₂₀ = −atan2(R₂₀, cos θ), φ = atan2(R₂₁, R₂₂), ψ = atan2(R₁₀, R₀₀) (the arctangents of
/// [`crate::simd::trig`], not libm); sin φ = R₂₁/ρ_φ, cos φ = R₂₂/ρ_φ with ρ_φ = √(R₂₁² + R₂₂²) (likewise
/// for ψ; by one reciprocal each), cos θ = √((1 − R₂₀)(1 + R₂₀)). Equal to `euler_angles` + three
/// `sin_cos` up to rounding. Near gimbal lock (ρ < 1e-6) or for non-finite input it falls back to
/// `euler_angles` + `sin_cos`.
#[inline]
pub fn euler_with_trig(q: &Quat) -> ((f64, f64, f64), [f64; 6]) {
    let ([r, p, y], t) = euler_with_trig_of([q.w, q.i, q.j, q.k]);
    ((r, p, y), t)
}

/// [`euler_with_trig`] of the unit quaternion (w, x, y, z), per lane.
#[inline(always)]
fn euler_with_trig_of<R: Real>(q: [R; 4]) -> ([R; 3], [R; 6]) {
    let s = R::splat;
    let [w, x, y, z] = q;
    // The entries of R(q) for a unit q (as nalgebra's to_rotation_matrix).
    let r00 = w * w + x * x - y * y - z * z;
    let r10 = s(2.0) * (x * y + w * z);
    let r20 = s(2.0) * (x * z - w * y);
    let r21 = s(2.0) * (y * z + w * x);
    let r22 = w * w - x * x - y * y + z * z;
    let rho_r = fast_hypot_of(r21, r22);
    let rho_y = fast_hypot_of(r10, r00);
    let ok = rho_r.gt(s(1e-6)) & rho_y.gt(s(1e-6)) & r20.abs().lt(s(1.0)) & rho_r.is_finite() & rho_y.is_finite();
    let cp = ((s(1.0) - r20) * (s(1.0) + r20)).sqrt();
    let pitch = -asin_with_cos_of(r20, cp);
    let roll = atan2_of(r21, r22);
    let yaw = atan2_of(r10, r00);
    let (inv_r, inv_y) = (s(1.0) / rho_r, s(1.0) / rho_y);
    let mut angles = [roll, pitch, yaw];
    let mut trig = [r21 * inv_r, r22 * inv_r, -r20, cp, r10 * inv_y, r00 * inv_y];
    if !ok.all() {
        euler_fallback(ok, q, &mut angles, &mut trig);
    }
    (angles, trig)
}

/// The lanes of [`euler_with_trig_of`] not `ok`: nalgebra's `euler_angles` and libm's `sin_cos`.
#[cold]
#[inline(never)]
fn euler_fallback<R: Real>(ok: R::Mask, q: [R; 4], angles: &mut [R; 3], trig: &mut [R; 6]) {
    let [w, x, y, z] = q;
    for l in 0..R::LANES {
        if !ok.lane(l) {
            let ql = Quat::new_unchecked(Quaternion::new(w.lane(l), x.lane(l), y.lane(l), z.lane(l)));
            let (r, p, y) = ql.euler_angles();
            let ((sr, cr), (sp, cp), (sy, cy)) = (r.sin_cos(), p.sin_cos(), y.sin_cos());
            for (a, v) in angles.iter_mut().zip([r, p, y]) {
                a.set_lane(l, v);
            }
            for (t, v) in trig.iter_mut().zip([sr, cr, sp, cp, sy, cy]) {
                t.set_lane(l, v);
            }
        }
    }
}

/// (roll, pitch), rad, of the level-yaw attitude whose thrust axis is parallel to
/// (t_f, t_l, 1) in the yaw frame, with the tilt limited to `max_tilt_rad`.
pub fn attitude_from_tilt_vector(t_f: f64, t_l: f64, max_tilt_rad: f64) -> (f64, f64) {
    attitude_from_tilt_vector_of(t_f, t_l, max_tilt_rad.clamp(0.0, 1.5).tan())
}

/// [`attitude_from_tilt_vector`] per lane, with `tan_max_tilt` = tan(clamp(max_tilt, 0, 1.5)).
#[inline(always)]
fn attitude_from_tilt_vector_of<R: Real>(t_f: R, t_l: R, tan_max_tilt: f64) -> (R, R) {
    let s = R::splat;
    let t_f = t_f.finite_or(0.0);
    let t_l = t_l.finite_or(0.0);
    let lim = s(tan_max_tilt);
    let n = fast_hypot_of(t_f, t_l);
    let finite = n.is_finite();
    let scale = R::select(n.gt(lim) & finite, lim / n, R::select(finite, s(1.0), s(0.0)));
    let x = t_f * scale;
    let pitch = atan_of(x);
    // cos(atan x) = 1/√(1 + x²) (x finite here): one sqrt instead of a cos.
    let roll = -atan_of(t_l * scale / (s(1.0) + x * x).sqrt());
    (roll, pitch)
}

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

/// [`CascadedPidState`] for one vehicle (`R = f64`) or a lane group (`R = F4`).
#[derive(Clone, Copy, Debug)]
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
    pub yaw_stick_rad: R,
}

impl From<CascadedPidState> for CascadedMem<f64> {
    #[inline(always)]
    fn from(s: CascadedPidState) -> Self {
        Self {
            position_x: s.position_x.into(),
            position_y: s.position_y.into(),
            altitude: s.altitude.into(),
            roll: s.roll.into(),
            pitch: s.pitch.into(),
            yaw: s.yaw.into(),
            rate_x: s.rate_x.into(),
            rate_y: s.rate_y.into(),
            rate_z: s.rate_z.into(),
            yaw_stick_rad: s.yaw_stick_rad,
        }
    }
}

impl From<CascadedMem<f64>> for CascadedPidState {
    #[inline(always)]
    fn from(m: CascadedMem<f64>) -> Self {
        Self {
            position_x: m.position_x.into(),
            position_y: m.position_y.into(),
            altitude: m.altitude.into(),
            roll: m.roll.into(),
            pitch: m.pitch.into(),
            yaw: m.yaw.into(),
            rate_x: m.rate_x.into(),
            rate_y: m.rate_y.into(),
            rate_z: m.rate_z.into(),
            yaw_stick_rad: m.yaw_stick_rad,
        }
    }
}

impl CascadedMem<F4> {
    /// Lane group of the controller states `s[0..4]`.
    #[inline(always)]
    pub fn gather(s: [&CascadedPidState; LANES]) -> Self {
        Self {
            position_x: PidMem::gather(s.map(|x| &x.position_x)),
            position_y: PidMem::gather(s.map(|x| &x.position_y)),
            altitude: PidMem::gather(s.map(|x| &x.altitude)),
            roll: PidMem::gather(s.map(|x| &x.roll)),
            pitch: PidMem::gather(s.map(|x| &x.pitch)),
            yaw: PidMem::gather(s.map(|x| &x.yaw)),
            rate_x: PidMem::gather(s.map(|x| &x.rate_x)),
            rate_y: PidMem::gather(s.map(|x| &x.rate_y)),
            rate_z: PidMem::gather(s.map(|x| &x.rate_z)),
            yaw_stick_rad: F4(s.map(|x| x.yaw_stick_rad)),
        }
    }

    /// Write lane `l` into `out`, field by field (no whole-state temporary and copy).
    #[inline(always)]
    pub fn write_lane(&self, l: usize, out: &mut CascadedPidState) {
        let elements = [
            (&self.position_x, &mut out.position_x),
            (&self.position_y, &mut out.position_y),
            (&self.altitude, &mut out.altitude),
            (&self.roll, &mut out.roll),
            (&self.pitch, &mut out.pitch),
            (&self.yaw, &mut out.yaw),
            (&self.rate_x, &mut out.rate_x),
            (&self.rate_y, &mut out.rate_y),
            (&self.rate_z, &mut out.rate_z),
        ];
        for (m, e) in elements {
            e.integral = m.integral.0[l];
            e.rate_filtered = m.rate_filtered.0[l];
            e.prev_measurement = m.prev_measurement.0[l];
            e.has_prev = m.has_prev.lane(l);
        }
        out.yaw_stick_rad = self.yaw_stick_rad.0[l];
    }

    /// Controller state of lane `l`.
    #[inline(always)]
    pub fn lane(&self, l: usize) -> CascadedPidState {
        CascadedPidState {
            position_x: self.position_x.lane(l),
            position_y: self.position_y.lane(l),
            altitude: self.altitude.lane(l),
            roll: self.roll.lane(l),
            pitch: self.pitch.lane(l),
            yaw: self.yaw.lane(l),
            rate_x: self.rate_x.lane(l),
            rate_y: self.rate_y.lane(l),
            rate_z: self.rate_z.lane(l),
            yaw_stick_rad: self.yaw_stick_rad.0[l],
        }
    }
}

/// What the controller reads of one vehicle or a lane group: [`Observation`], [`Setpoint`] and
/// [`ManualInput`] with values of type `R`; `q_WB` = (w, x, y, z), any non-zero norm (the
/// controller normalises it, as `UnitQuaternion::new_normalize`).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct InputsOf<R> {
    pub p_W: [R; 3],
    pub v_W: [R; 3],
    pub q_WB: [R; 4],
    pub w_B: [R; 3],
    pub setpoint_p_W: [R; 3],
    pub setpoint_yaw_rad: R,
    /// thrust, roll, pitch, yaw_rate sticks.
    pub manual: [R; 4],
}

impl InputsOf<f64> {
    #[inline(always)]
    fn of(obs: &Observation, sp: &Setpoint, manual: &ManualInput) -> Self {
        Self::of_body(&obs.p_W, &obs.v_W, &obs.q_WB, &obs.w_B, sp, manual)
    }

    /// From the body state (the engine's vehicles: the stored quaternion as it is).
    #[inline(always)]
    pub fn of_body(
        p_W: &Vec3,
        v_W: &Vec3,
        q: &Quaternion<f64>,
        w_B: &Vec3,
        sp: &Setpoint,
        manual: &ManualInput,
    ) -> Self {
        Self {
            p_W: (*p_W).into(),
            v_W: (*v_W).into(),
            q_WB: [q.w, q.i, q.j, q.k],
            w_B: (*w_B).into(),
            setpoint_p_W: sp.p_W.into(),
            setpoint_yaw_rad: sp.yaw_rad,
            manual: [manual.thrust, manual.roll, manual.pitch, manual.yaw_rate],
        }
    }
}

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
            x.setpoint_p_W[0] - x.p_W[0],
            x.setpoint_p_W[1] - x.p_W[1],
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

/// One control period.
pub fn control(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedPidState,
    obs: &Observation,
    sp: &Setpoint,
    manual: &ManualInput,
) -> Command {
    control_one(
        &PidConstants::new(cfg, plant),
        cfg,
        plant,
        st,
        &InputsOf::of(obs, sp, manual),
    )
}

/// One vehicle's control period on its inputs `x`, as a wrench command.
#[inline(always)]
fn control_one(
    k: &PidConstants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedPidState,
    x: &InputsOf<f64>,
) -> Command {
    let mut mem = CascadedMem::<f64>::from(*st);
    let (thrust_n, [tx, ty, tz]) = control_of(k, cfg, plant, &mut mem, x);
    *st = mem.into();
    Command::Wrench {
        thrust_n,
        torque_B: Vec3::new(tx, ty, tz),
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

/// [`control`] for an engine vehicle, with the model's constants `k`: the inputs from its body state
/// (position, velocity, attitude, body rates), the stored quaternion
/// as it is (normalised inside, as the lane path does).
#[allow(clippy::too_many_arguments)]
pub fn control_body(
    k: &PidConstants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedPidState,
    body: (&Vec3, &Vec3, &Quaternion<f64>, &Vec3),
    sp: &Setpoint,
    manual: &ManualInput,
) -> Command {
    control_one(
        k,
        cfg,
        plant,
        st,
        &InputsOf::of_body(body.0, body.1, body.2, body.3, sp, manual),
    )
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
        let (e, ki) = leash_1d(x.setpoint_p_W[2] - x.p_W[2], &prm, pc.max_vertical_speed_mps);
        let a_z = st.altitude.update(&prm, ki, alpha, e, DerivativeOf::Rate(x.v_W[2])).out;
        let c = (cr * cp).max(s(0.5));
        (s(m) * (s(g) + a_z) / c).clamp_to(0.0, t_max)
    } else {
        x.manual[0].clamp_to(0.0, 1.0) * s(t_max)
    };

    // Attitude → body-rate commands.
    let w_cmd = if cfg.keep_attitude {
        let (roll_ref, pitch_ref) = attitude_reference(cfg, plant, st, x, (sy, cy), k);
        st.yaw_stick_rad = wrap_pi_of(st.yaw_stick_rad + x.manual[3].clamp_to(-1.0, 1.0) * s(max_yaw_rate) * s(dt));
        let yaw_sp = wrap_pi_of(x.setpoint_yaw_rad + st.yaw_stick_rad);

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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_maps_into_half_open_interval() {
        for (a, e) in [
            (0.0, 0.0),
            (PI, PI),
            (-PI, PI),
            (3.0 * PI, PI),
            (0.5 - 4.0 * PI, 0.5),
            (7.0, 7.0 - 2.0 * PI),
        ] {
            assert!((wrap_pi(a) - e).abs() < 1e-12, "{a} -> {} want {e}", wrap_pi(a));
        }
    }

    #[test]
    fn euler_with_trig_matches_euler_angles_and_sin_cos() {
        use crate::math::quat_from_rpy;
        let mut cases = vec![];
        for i in 0..200 {
            let t = i as f64;
            cases.push(quat_from_rpy(
                1.4 * (0.37 * t).sin(),
                1.5 * (0.11 * t).cos(),
                3.1 * (0.23 * t).sin(),
            ));
        }
        // Gimbal lock takes the fallback.
        cases.push(quat_from_rpy(0.3, std::f64::consts::FRAC_PI_2, 0.2));
        for q in cases {
            let ((r, p, y), t) = euler_with_trig(&q);
            let (r0, p0, y0) = q.euler_angles();
            let want = [r0.sin(), r0.cos(), p0.sin(), p0.cos(), y0.sin(), y0.cos()];
            for (a, b) in [(r, r0), (p, p0), (y, y0)].into_iter().chain(t.into_iter().zip(want)) {
                assert!((a - b).abs() < 1e-9, "{q:?}: {a} vs {b}");
            }
        }
    }

    #[test]
    fn wrap_fast_path_is_bit_identical() {
        for i in -3000..3000 {
            let a = i as f64 * 1e-3;
            let w = a - 2.0 * PI * ((a + PI) / (2.0 * PI)).floor();
            assert_eq!(wrap_pi(a).to_bits(), w.to_bits());
        }
    }

    #[test]
    fn tilt_vector_decomposition_is_exact_and_limited() {
        use crate::math::quat_from_rpy;
        let (r, p) = attitude_from_tilt_vector(0.2, -0.3, 1.0);
        let z = quat_from_rpy(r, p, 0.0) * Vec3::z();
        assert!((z.x / z.z - 0.2).abs() < 1e-12 && (z.y / z.z + 0.3).abs() < 1e-12);
        let lim = 25f64.to_radians();
        let (r, p) = attitude_from_tilt_vector(3.0, 4.0, lim);
        let tilt = (r.cos() * p.cos()).acos();
        assert!((tilt - lim).abs() < 1e-12 && r.abs() <= lim && p.abs() <= lim);
    }
}
