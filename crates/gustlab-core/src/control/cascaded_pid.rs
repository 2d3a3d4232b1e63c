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

use super::pid_element::{clamp, finite_or, Derivative, PidParams, PidState};
use super::{Command, ControlPlant, ManualInput, Observation, Setpoint};
use crate::config::ControlConfig;
use crate::math::Vec3;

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

/// √(x² + y²) by one sqrt (within 1 ulp of `hypot`, several times cheaper); falls back to
/// `hypot` where the squares would overflow or underflow.
#[inline]
pub fn fast_hypot(x: f64, y: f64) -> f64 {
    let s = x * x + y * y;
    if s.is_finite() && s > 1e-290 {
        s.sqrt()
    } else {
        x.hypot(y)
    }
}

/// Z-Y-X Euler angles (roll φ, pitch θ, yaw ψ), rad, of a unit quaternion and their sines and
/// cosines `(sin φ, cos φ, sin θ, cos θ, sin ψ, cos ψ)`, from the rotation-matrix entries:
/// θ = −asin R₂₀, φ = atan2(R₂₁, R₂₂), ψ = atan2(R₁₀, R₀₀); sin φ = R₂₁/ρ_φ, cos φ = R₂₂/ρ_φ with
/// ρ_φ = √(R₂₁² + R₂₂²) (likewise for ψ; by one reciprocal each), cos θ = √((1 − R₂₀)(1 + R₂₀)). Three libm calls instead of
/// the seven of `euler_angles` + three `sin_cos`; equal to them up to rounding. Near gimbal lock
/// (ρ < 1e-6) or for non-finite input it falls back to `euler_angles` + `sin_cos`.
#[inline]
pub fn euler_with_trig(q: &crate::math::Quat) -> ((f64, f64, f64), [f64; 6]) {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    // The entries of R(q) for a unit q (as nalgebra's to_rotation_matrix).
    let r00 = w * w + x * x - y * y - z * z;
    let r10 = 2.0 * (x * y + w * z);
    let r20 = 2.0 * (x * z - w * y);
    let r21 = 2.0 * (y * z + w * x);
    let r22 = w * w - x * x - y * y + z * z;
    let rho_r = fast_hypot(r21, r22);
    let rho_y = fast_hypot(r10, r00);
    if rho_r > 1e-6 && rho_y > 1e-6 && r20.abs() < 1.0 && rho_r.is_finite() && rho_y.is_finite() {
        let pitch = -r20.asin();
        let roll = r21.atan2(r22);
        let yaw = r10.atan2(r00);
        let cp = ((1.0 - r20) * (1.0 + r20)).sqrt();
        let (inv_r, inv_y) = (1.0 / rho_r, 1.0 / rho_y);
        ((roll, pitch, yaw), [r21 * inv_r, r22 * inv_r, -r20, cp, r10 * inv_y, r00 * inv_y])
    } else {
        let (roll, pitch, yaw) = q.euler_angles();
        let ((sr, cr), (sp, cp), (sy, cy)) = (roll.sin_cos(), pitch.sin_cos(), yaw.sin_cos());
        ((roll, pitch, yaw), [sr, cr, sp, cp, sy, cy])
    }
}

/// (roll, pitch), rad, of the level-yaw attitude whose thrust axis is parallel to
/// (t_f, t_l, 1) in the yaw frame, with the tilt limited to `max_tilt_rad`.
pub fn attitude_from_tilt_vector(t_f: f64, t_l: f64, max_tilt_rad: f64) -> (f64, f64) {
    let t_f = finite_or(t_f, 0.0);
    let t_l = finite_or(t_l, 0.0);
    let lim = max_tilt_rad.clamp(0.0, 1.5).tan();
    let n = fast_hypot(t_f, t_l);
    let s = if n > lim && n.is_finite() { lim / n } else if n.is_finite() { 1.0 } else { 0.0 };
    let x = t_f * s;
    let pitch = x.atan();
    // cos(atan x) = 1/√(1 + x²) (x finite here): one sqrt instead of a cos.
    let roll = -(t_l * s / (1.0 + x * x).sqrt()).atan();
    (roll, pitch)
}

/// Approach-speed leash: limit the error vector (e_a, e_b) to the norm kd·v_max/kp, at which the
/// loop's steady approach speed (a = 0 ⇒ v = kp·e/kd) is v_max; while it is active the
/// integrator holds (`ki` set to 0 for this update; the integral, kept in output units, stays).
/// No leash when kp or kd is 0.
fn leash_xy(e_a: f64, e_b: f64, prm: &mut PidParams, v_max: f64) -> (f64, f64) {
    let g = prm.gains;
    if !(g.kp > 0.0 && g.kd > 0.0) {
        return (e_a, e_b);
    }
    let e_max = g.kd * v_max / g.kp;
    let n = if e_b == 0.0 { e_a.abs() } else { fast_hypot(e_a, e_b) };
    if n > e_max && n.is_finite() {
        prm.gains.ki = 0.0;
        let s = e_max / n;
        (e_a * s, e_b * s)
    } else {
        (e_a, e_b)
    }
}

/// Roll and pitch references, rad, from the position loop or the sticks.
#[allow(clippy::too_many_arguments)]
fn attitude_reference(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut CascadedPidState,
    obs: &Observation,
    sp: &Setpoint,
    manual: &ManualInput,
    (sy, cy): (f64, f64),
    alpha: f64,
) -> (f64, f64) {
    let pc = &cfg.pid;
    let max_tilt = cfg.max_tilt_deg.to_radians();
    let g = plant.gravity_mps2.max(0.1);
    if cfg.keep_position && cfg.keep_attitude {
        let a_lim = pc.max_horizontal_accel_mps2;
        let mut prm = PidParams::symmetric(pc.position, plant.dt_s, a_lim, pc.integral_limit_fraction, pc.derivative_cutoff_hz);
        let e = leash_xy(sp.p_W.x - obs.p_W.x, sp.p_W.y - obs.p_W.y, &mut prm, pc.max_horizontal_speed_mps);
        let a_x = st.position_x.update_with_alpha(&prm, alpha, e.0, Derivative::Rate(obs.v_W.x));
        let a_y = st.position_y.update_with_alpha(&prm, alpha, e.1, Derivative::Rate(obs.v_W.y));
        let n = fast_hypot(a_x, a_y);
        let s = if n > a_lim && n > 0.0 { a_lim / n } else { 1.0 };
        let (a_x, a_y) = (a_x * s, a_y * s);
        let a_f = cy * a_x + sy * a_y;
        let a_l = -sy * a_x + cy * a_y;
        let inv_g = 1.0 / g;
        attitude_from_tilt_vector(a_f * inv_g, a_l * inv_g, max_tilt)
    } else {
        let roll = clamp(manual.roll, -1.0, 1.0) * max_tilt;
        let pitch = clamp(manual.pitch, -1.0, 1.0) * max_tilt;
        // Tilt vector of that attitude: t_f = tan θ, t_l = −tan φ / cos θ; then limit it.
        attitude_from_tilt_vector(pitch.tan(), -roll.tan() / pitch.cos(), max_tilt)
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
    let pc = &cfg.pid;
    let dt = plant.dt_s;
    let frac = pc.integral_limit_fraction;
    let fc = pc.derivative_cutoff_hz;
    let m = plant.mass_kg.max(1e-9);
    let g = plant.gravity_mps2;
    let t_max = plant.max_thrust_n.max(0.0);
    let max_rate = pc.max_rate_rad_s.max(0.0);
    let max_yaw_rate = cfg.max_yaw_rate_deg_s.to_radians();

    let ((roll, pitch, yaw), [sr, cr, sp_, cp, sy, cy]) = euler_with_trig(&obs.q_WB);
    let w = obs.w_B;
    // Every loop shares dt and the derivative cut-off: one filter coefficient (one exp) per period.
    let alpha = PidParams::symmetric(pc.rate, dt, 1.0, frac, fc).alpha();

    // Altitude → collective thrust.
    let thrust_n = if cfg.keep_altitude {
        let hi = (t_max / m - g).max(0.0);
        let mut prm = PidParams::asymmetric(pc.altitude, dt, -0.8 * g, hi, frac, fc);
        let e = leash_xy(sp.p_W.z - obs.p_W.z, 0.0, &mut prm, pc.max_vertical_speed_mps).0;
        let a_z = st.altitude.update_with_alpha(&prm, alpha, e, Derivative::Rate(obs.v_W.z));
        let c = (cr * cp).max(0.5);
        clamp(m * (g + a_z) / c, 0.0, t_max)
    } else {
        clamp(manual.thrust, 0.0, 1.0) * t_max
    };

    // Attitude → body-rate commands.
    let w_cmd = if cfg.keep_attitude {
        let (roll_ref, pitch_ref) = attitude_reference(cfg, plant, st, obs, sp, manual, (sy, cy), alpha);
        st.yaw_stick_rad = wrap_pi(st.yaw_stick_rad + clamp(manual.yaw_rate, -1.0, 1.0) * max_yaw_rate * dt);
        let yaw_sp = wrap_pi(sp.yaw_rad + st.yaw_stick_rad);

        // Measured Euler rates (for the D terms), cos θ kept away from 0.
        let cp_safe = if cp.abs() < 1e-3 { 1e-3_f64.copysign(cp) } else { cp };
        let yaw_dot = (w.y * sr + w.z * cr) / cp_safe;
        let roll_dot = w.x + yaw_dot * sp_;
        let pitch_dot = w.y * cr - w.z * sr;

        let prm_att = PidParams::symmetric(pc.attitude, dt, max_rate, frac, fc);
        let prm_yaw = PidParams::symmetric(pc.yaw, dt, max_rate, frac, fc);
        let rd = st.roll.update_with_alpha(&prm_att, alpha, wrap_pi(roll_ref - roll), Derivative::Rate(roll_dot));
        let pd = st.pitch.update_with_alpha(&prm_att, alpha, wrap_pi(pitch_ref - pitch), Derivative::Rate(pitch_dot));
        let yd = st.yaw.update_with_alpha(&prm_yaw, alpha, wrap_pi(yaw_sp - yaw), Derivative::Rate(yaw_dot));
        Vec3::new(rd - sp_ * yd, cr * pd + sr * cp * yd, -sr * pd + cr * cp * yd)
    } else {
        Vec3::new(
            clamp(manual.roll, -1.0, 1.0) * max_rate,
            clamp(manual.pitch, -1.0, 1.0) * max_rate,
            clamp(manual.yaw_rate, -1.0, 1.0) * max_yaw_rate,
        )
    };
    let w_cmd = w_cmd.map(|x| clamp(x, -max_rate, max_rate));

    // Rate loop → angular acceleration → torque.
    let a_lim = pc.max_angular_accel_rad_s2;
    let prm_rate = PidParams::symmetric(pc.rate, dt, a_lim, frac, fc);
    let prm_yaw_rate = PidParams::symmetric(pc.yaw_rate, dt, a_lim, frac, fc);
    let alpha = Vec3::new(
        st.rate_x.update_with_alpha(&prm_rate, alpha, w_cmd.x - w.x, Derivative::Difference(w.x)),
        st.rate_y.update_with_alpha(&prm_rate, alpha, w_cmd.y - w.y, Derivative::Difference(w.y)),
        st.rate_z.update_with_alpha(&prm_yaw_rate, alpha, w_cmd.z - w.z, Derivative::Difference(w.z)),
    );
    let j = plant.inertia_diag_kg_m2;
    let jw = j.component_mul(&w);
    let torque_B = (j.component_mul(&alpha) + w.cross(&jw)).map(|t| finite_or(t, 0.0));

    Command::Wrench { thrust_n: finite_or(thrust_n, 0.0), torque_B }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_maps_into_half_open_interval() {
        for (a, e) in [(0.0, 0.0), (PI, PI), (-PI, PI), (3.0 * PI, PI), (0.5 - 4.0 * PI, 0.5), (7.0, 7.0 - 2.0 * PI)] {
            assert!((wrap_pi(a) - e).abs() < 1e-12, "{a} -> {} want {e}", wrap_pi(a));
        }
    }

    #[test]
    fn euler_with_trig_matches_euler_angles_and_sin_cos() {
        use crate::math::quat_from_rpy;
        let mut cases = vec![];
        for i in 0..200 {
            let t = i as f64;
            cases.push(quat_from_rpy(1.4 * (0.37 * t).sin(), 1.5 * (0.11 * t).cos(), 3.1 * (0.23 * t).sin()));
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
