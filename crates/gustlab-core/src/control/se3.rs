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
use super::tracking::{
    angular_accel, attitude_errors, column, cross, dot, position_accel, rotation_of, stick_accel_xy, AttitudeGains,
    PositionLoops,
};
use super::{Command, ControlPlant};
use crate::config::ControlConfig;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::Real;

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
    let body_z = column(&r, 2);

    // Commanded acceleration, world.
    let loops = PositionLoops {
        horizontal: c.position,
        vertical: c.altitude,
        integral_limit_mps2: c.integral_limit_mps2,
        max_horizontal_speed_mps: c.max_horizontal_speed_mps,
        max_vertical_speed_mps: c.max_vertical_speed_mps,
    };
    let mut a_c = position_accel(&loops, dt, &mut st.integral_m_s, x);
    a_c[2] = a_c[2].clamp_to(-0.8 * g, k.climb_max_mps2);
    if !(cfg.keep_position && cfg.keep_attitude) {
        [a_c[0], a_c[1]] = stick_accel_xy(cfg, g, &r, x);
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
    let errors = if cfg.keep_attitude {
        st.yaw_stick_rad = wrap_pi_of(
            st.yaw_stick_rad + x.manual[3].clamp_to(-1.0, 1.0) * s(cfg.max_yaw_rate_deg_s.to_radians() * dt),
        );
        let psi = x.ref_yaw_rad + st.yaw_stick_rad;
        // Ω_d from the reference's jerk (Ḟ ≈ m·j_r) while tracking.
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
    let alpha = angular_accel(&gains, cfg, errors, w, &x.manual);
    let j = plant.inertia_diag_kg_m2;
    let j = [s(j.x), s(j.y), s(j.z)];
    let jw = [j[0] * w[0], j[1] * w[1], j[2] * w[2]];
    let wxjw = cross(w, jw);
    let torque_B = std::array::from_fn(|i| (j[i] * alpha[i] + wxjw[i]).finite_or(0.0));
    (thrust_n.finite_or(0.0), torque_B)
}
