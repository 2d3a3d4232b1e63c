//! `se3`: the geometric tracking controller on SE(3) of Lee, Leok & McClamroch ("Geometric
//! tracking control of a quadrotor UAV on SE(3)", CDC 2010), with its gains normalised by mass
//! and inertia (as RotorPy's `SE3Control`), an optional integral term and the `pid`'s speed leash.
//! Written once over [`Real`]: lane groups run its 4-lane instance. Any rotor layout: the output
//! is a wrench, which the allocation turns into rotor speeds.
//!
//! World z up, g = `plant.gravity_mps2`, m = `plant.mass_kg`, J = diag(`plant.inertia_diag_kg_m2`),
//! dt = `plant.dt_s`; the reference gives p_r, v_r, a_r (world) and the heading ψ_r; gains are
//! `cfg.se3` (position/altitude: kp, ki, kd per axis group; k_R, k_Ω roll/pitch and yaw).
//!
//! **Force** (keep_position, keep_altitude):
//! ```text
//! e   = p_r − p  (horizontal part limited in norm to kd·max_horizontal_speed/kp,
//!                 vertical to kd·max_vertical_speed/kp; the integral holds while limited and
//!                 while |v_r − v| exceeds half that speed)
//! I  += e·dt,    |ki·I| ≤ integral_limit_mps2 per axis
//! a_c = a_r + kp·e + ki·I + kd·(v_r − v)
//! a_c,z clamped to [−0.8 g, T_max/m − g];  |a_c,xy| ≤ (g + a_c,z)·tan(max_tilt)
//! F   = m·(a_c + g·ẑ)                       (the paper's −k_x e_x − k_v e_v + m g e₃ + m ẍ_d)
//! f   = F·(R ẑ)  clamped to [0, T_max]      (collective thrust along body z, N)
//! ```
//! Keep position off: a_c,xy is the acceleration of the stick attitude (roll, pitch =
//! stick × max_tilt, in the vehicle's heading frame). Keep altitude off: f = stick × T_max, and
//! F = m·(a_c,xy, g) only sets the thrust direction.
//!
//! **Attitude** (keep_attitude): ψ_c = ψ_r + Ψ_stick (the yaw-rate stick integrated, as `pid`),
//! ```text
//! b₃ = F/|F|,  b₂ = b₃ × (cos ψ_c, sin ψ_c, 0) / |…|,  b₁ = b₂ × b₃,  R_d = [b₁ b₂ b₃]
//! e_R = ½·(R_dᵀR − RᵀR_d)^∨
//! ḃ₃  = m·(j_r − (b₃·j_r)·b₃)/|F|,   Ω_d = (−b₂·ḃ₃, b₁·ḃ₃, 0)   (reference jerk j_r; F's feedback
//!                                     part is not differentiated)
//! e_Ω = ω − RᵀR_d·Ω_d
//! τ   = J·(−K_R·e_R − K_Ω·e_Ω) + ω × Jω,   K_R = diag(k_R, k_R, k_R,yaw), K_Ω likewise
//! ```
//! The paper's Ω̇_d terms (from the reference's snap) and the heading rate in Ω_d are left out:
//! the references here are smooth against the attitude loop, and the tracking tests state the
//! error that leaves. In hover Ω_d = 0, and with k_R,yaw = k_R and k_Ω,yaw = k_Ω the attitude
//! loop is the paper's with J = I (τ is scaled by J), so its exponential stability from any
//! error with Ψ = ½ tr(I − R_dᵀR) < 2 holds as stated there.
//! Keep attitude off (rate mode): `τ = J·(−K_Ω·(ω − ω_c)) + ω × Jω`,
//! ω_c = sticks × (max_rate, max_rate, max_yaw_rate).

use serde::{Deserialize, Serialize};

use super::angles::wrap_pi_of;
use super::controller::{lane_form_of_memory, wrench_period, Controller, InputsOf, LaneController, VehicleView};
use super::{Command, ControlPlant};
use crate::config::ControlConfig;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::{Mask, Real};

/// Memory of the se3 controller: the position error's integral and the yaw-stick heading.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(bound(serialize = "R: Serialize", deserialize = "R: Deserialize<'de>"))]
#[repr(C)]
pub struct Se3Mem<R: Real> {
    /// ∫ e dt, world, m·s.
    pub integral_m_s: [R; 3],
    /// Integral of the yaw-rate stick, rad, wrapped to (−π, π].
    pub yaw_stick_rad: R,
}

lane_memory!(Se3Mem {
    integral_m_s,
    yaw_stick_rad
});

/// What depends on the configuration and plant only.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Se3Constants {
    /// tan of the tilt limit (clamped to [0, 1.5] rad).
    pub tan_max_tilt: f64,
    /// Largest upward acceleration the thrust gives, m/s² (≥ 0).
    pub climb_max_mps2: f64,
}

/// The `se3` controller (module docs).
pub struct Se3;

impl Controller for Se3 {
    type Constants = Se3Constants;
    type Memory = Se3Mem<f64>;

    fn constants(cfg: &ControlConfig, plant: &ControlPlant) -> Se3Constants {
        Se3Constants {
            tan_max_tilt: cfg.max_tilt_deg.to_radians().clamp(0.0, 1.5).tan(),
            climb_max_mps2: (plant.max_thrust_n.max(0.0) / plant.mass_kg.max(1e-9) - plant.gravity_mps2).max(0.0),
        }
    }

    #[inline(always)]
    fn period(
        k: &Se3Constants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut Se3Mem<f64>,
        v: &VehicleView,
    ) -> Command {
        wrench_period::<Self>(k, cfg, plant, mem, v)
    }
}

impl LaneController for Se3 {
    type MemoryOf<R: Real> = Se3Mem<R>;

    lane_form_of_memory!();

    #[inline(always)]
    fn period_of<R: Real>(
        k: &Se3Constants,
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut Se3Mem<R>,
        x: &InputsOf<R>,
    ) -> (R, [R; 3]) {
        control_of(k, cfg, plant, mem, x)
    }
}

/// The rotation matrix (rows) of a quaternion (w, x, y, z) of any non-zero norm.
#[inline(always)]
fn rotation_of<R: Real>(q: [R; 4]) -> [[R; 3]; 3] {
    let [w, x, y, z] = q;
    let s = R::splat(2.0) / (w * w + x * x + y * y + z * z);
    let one = R::splat(1.0);
    [
        [one - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
        [s * (x * y + w * z), one - s * (x * x + z * z), s * (y * z - w * x)],
        [s * (x * z - w * y), s * (y * z + w * x), one - s * (x * x + y * y)],
    ]
}

#[inline(always)]
fn cross<R: Real>(a: [R; 3], b: [R; 3]) -> [R; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline(always)]
fn dot<R: Real>(a: [R; 3], b: [R; 3]) -> R {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a` scaled to unit norm, or `fallback` when its norm is below 1e-9.
#[inline(always)]
fn unit_or<R: Real>(a: [R; 3], fallback: [f64; 3]) -> [R; 3] {
    let n = dot(a, a).sqrt();
    let tiny = n.lt(R::splat(1e-9));
    let inv = R::splat(1.0) / n;
    std::array::from_fn(|i| R::select(tiny, R::splat(fallback[i]), a[i] * inv))
}

/// The leash of a PD pair on the error `e` (norm `n`): `(scale, integrate)`, scale ≤ 1 bringing
/// the error to kd·v_max/kp, and whether the integral runs (not while limited).
#[inline(always)]
fn leash<R: Real>(n: R, kp: f64, kd: f64, v_max: f64) -> (R, R::Mask) {
    if !(kp > 0.0 && kd > 0.0) {
        return (R::splat(1.0), R::Mask::splat(true));
    }
    let e_max = R::splat(kd * v_max / kp);
    let active = n.gt(e_max) & n.is_finite();
    (R::select(active, e_max / n, R::splat(1.0)), !active)
}

/// One control period of one vehicle or a lane group: (collective thrust, N; body torque, N·m).
#[inline(always)]
pub fn control_of<R: Real>(
    k: &Se3Constants,
    cfg: &ControlConfig,
    plant: &ControlPlant,
    st: &mut Se3Mem<R>,
    x: &InputsOf<R>,
) -> (R, [R; 3]) {
    let c = &cfg.se3;
    let s = R::splat;
    let dt = plant.dt_s;
    let m = plant.mass_kg.max(1e-9);
    let g = plant.gravity_mps2;
    let t_max = plant.max_thrust_n.max(0.0);
    let r = rotation_of(x.q_WB);
    let body_z = [r[0][2], r[1][2], r[2][2]];

    // Commanded acceleration, world.
    let (ph, pv) = (c.position, c.altitude);
    let mut e: [R; 3] = std::array::from_fn(|i| x.ref_p_W[i] - x.p_W[i]);
    let (scale_h, run_h) = leash(
        (e[0] * e[0] + e[1] * e[1]).sqrt(),
        ph.kp,
        ph.kd,
        c.max_horizontal_speed_mps,
    );
    let (scale_v, run_v) = leash(e[2].abs(), pv.kp, pv.kd, c.max_vertical_speed_mps);
    e = [e[0] * scale_h, e[1] * scale_h, e[2] * scale_v];
    // The integral also holds while the vehicle approaches at more than half the leash speed
    // (a climb's approach would otherwise wind it up into an overshoot).
    let ev: [R; 3] = std::array::from_fn(|i| x.ref_v_W[i] - x.v_W[i]);
    let run_h =
        run_h & (ev[0] * ev[0] + ev[1] * ev[1]).lt(s(0.25 * c.max_horizontal_speed_mps * c.max_horizontal_speed_mps));
    let run_v = run_v & ev[2].abs().lt(s(0.5 * c.max_vertical_speed_mps));
    let gains = [ph, ph, pv];
    let run = [run_h, run_h, run_v];
    let mut a_c = [s(0.0); 3];
    for i in 0..3 {
        let gi = gains[i];
        if gi.ki > 0.0 {
            let lim = c.integral_limit_mps2 / gi.ki;
            let next = (st.integral_m_s[i] + e[i] * s(dt)).clamp_to(-lim, lim);
            st.integral_m_s[i] = R::select(run[i], next, st.integral_m_s[i]).finite_or(0.0);
        }
        a_c[i] = x.ref_a_W[i] + s(gi.kp) * e[i] + s(gi.ki) * st.integral_m_s[i] + s(gi.kd) * ev[i];
    }
    a_c[2] = a_c[2].clamp_to(-0.8 * g, k.climb_max_mps2);
    if !(cfg.keep_position && cfg.keep_attitude) {
        // The stick attitude's acceleration in the heading frame (body x projected on the ground).
        let tilt = cfg.max_tilt_deg.to_radians();
        let roll = x.manual[1].clamp_to(-1.0, 1.0) * s(tilt);
        let pitch = x.manual[2].clamp_to(-1.0, 1.0) * s(tilt);
        let a_f = s(g) * pitch.map(f64::tan);
        let a_l = -s(g) * roll.map(f64::tan) / pitch.map(f64::cos);
        let h = unit_or([r[0][0], r[1][0], s(0.0)], [1.0, 0.0, 0.0]);
        a_c[0] = h[0] * a_f - h[1] * a_l;
        a_c[1] = h[1] * a_f + h[0] * a_l;
    }
    let a_xy_max = (s(g) + a_c[2]) * s(k.tan_max_tilt);
    let n_xy = (a_c[0] * a_c[0] + a_c[1] * a_c[1]).sqrt();
    let lim = R::select(n_xy.gt(a_xy_max) & n_xy.gt(s(0.0)), a_xy_max / n_xy, s(1.0));
    let (a_x, a_y) = (a_c[0] * lim, a_c[1] * lim);
    let a_z = if cfg.keep_altitude { a_c[2] } else { s(0.0) };
    let f_w = [s(m) * a_x, s(m) * a_y, s(m) * (s(g) + a_z)];
    let thrust_n = if cfg.keep_altitude {
        dot(f_w, body_z).clamp_to(0.0, t_max)
    } else {
        x.manual[0].clamp_to(0.0, 1.0) * s(t_max)
    };

    // Attitude → angular acceleration.
    let w = x.w_B;
    let alpha = if cfg.keep_attitude {
        st.yaw_stick_rad = wrap_pi_of(
            st.yaw_stick_rad + x.manual[3].clamp_to(-1.0, 1.0) * s(cfg.max_yaw_rate_deg_s.to_radians() * dt),
        );
        let psi = x.ref_yaw_rad + st.yaw_stick_rad;
        let b3 = unit_or(f_w, [0.0, 0.0, 1.0]);
        let b2 = unit_or(
            cross(b3, [psi.map(f64::cos), psi.map(f64::sin), s(0.0)]),
            [0.0, 1.0, 0.0],
        );
        let b1 = cross(b2, b3);
        let col = |j: usize| [r[0][j], r[1][j], r[2][j]];
        // E = R_dᵀR: E[i][j] = b_i · r_j; e_R = ½ (E − Eᵀ)^∨.
        let (r1, r2, r3) = (col(0), col(1), col(2));
        let e_r = [
            s(0.5) * (dot(b3, r2) - dot(b2, r3)),
            s(0.5) * (dot(b1, r3) - dot(b3, r1)),
            s(0.5) * (dot(b2, r1) - dot(b1, r2)),
        ];
        // Ω_d from the reference's jerk (Ḟ ≈ m·j_r): ḃ₃ = m·(j_r − (b₃·j_r)·b₃)/|F|,
        // Ω_d = (−b₂·ḃ₃, b₁·ḃ₃, 0) in the desired frame; e_Ω = ω − RᵀR_dΩ_d.
        let e_w = if cfg.keep_position && cfg.keep_attitude {
            let jr = x.ref_j_W;
            let k_f = s(m) / dot(f_w, f_w).sqrt().max(s(0.1 * m * g.max(0.1)));
            let b3j = dot(b3, jr);
            let b3_dot: [R; 3] = std::array::from_fn(|i| (jr[i] - b3j * b3[i]) * k_f);
            let (wd1, wd2) = (-dot(b2, b3_dot), dot(b1, b3_dot));
            let wd_w: [R; 3] = std::array::from_fn(|i| b1[i] * wd1 + b2[i] * wd2);
            [w[0] - dot(r1, wd_w), w[1] - dot(r2, wd_w), w[2] - dot(r3, wd_w)]
        } else {
            w
        };
        [
            s(-c.attitude_kr) * e_r[0] - s(c.rate_kw) * e_w[0],
            s(-c.attitude_kr) * e_r[1] - s(c.rate_kw) * e_w[1],
            s(-c.yaw_kr) * e_r[2] - s(c.yaw_kw) * e_w[2],
        ]
    } else {
        let w_c = [
            x.manual[1].clamp_to(-1.0, 1.0) * s(c.max_rate_rad_s),
            x.manual[2].clamp_to(-1.0, 1.0) * s(c.max_rate_rad_s),
            x.manual[3].clamp_to(-1.0, 1.0) * s(cfg.max_yaw_rate_deg_s.to_radians()),
        ];
        [
            s(-c.rate_kw) * (w[0] - w_c[0]),
            s(-c.rate_kw) * (w[1] - w_c[1]),
            s(-c.yaw_kw) * (w[2] - w_c[2]),
        ]
    };
    let j = plant.inertia_diag_kg_m2;
    let j = [s(j.x), s(j.y), s(j.z)];
    let jw = [j[0] * w[0], j[1] * w[1], j[2] * w[2]];
    let wxjw = cross(w, jw);
    let torque_B = std::array::from_fn(|i| (j[i] * alpha[i] + wxjw[i]).finite_or(0.0));
    (thrust_n.finite_or(0.0), torque_B)
}
