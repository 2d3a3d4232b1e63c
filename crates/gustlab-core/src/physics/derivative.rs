//! Equations of motion: the time derivative of [`BodyState`] for both fidelities.
//!
//! Physical fidelity (rigid body, Newton–Euler in the body frame for rotation):
//!   ṗ_W = v_W
//!   v̇_W = (R_WB·F_B + f_W)/m + g_W
//!   q̇_WB = ½·q_WB ⊗ (0, w_B)
//!   ẇ_B = J⁻¹·(τ_B − w_B × J·w_B)
//!   ω̇_k = (ω_cmd,k − ω_k)/τ_m          (first-order motor lag)
//!   δ̇ = (δ_cmd − δ)/τ_servo
//! with rotor k contributing thrust T_k = η_k·k_f·ω_k² along its axis a_k at hub p_k, reaction
//! torque −s_k·η_k·k_m·ω_k²·a_k (η_k: remaining fraction after a motor failure, times the ground
//! effect on thrust), optional rotor drag H_k = −k_d·ω_k·v⊥ (air velocity in the rotor plane),
//! body drag −c_lin∘v_rel − c_quad∘|v_rel|∘v_rel per body axis on the air-relative velocity
//! v_rel = R_WBᵀ·(v_W − v_wind_W), and angular damping −c_ang∘w_B.
//!
//! Thesis fidelity (thesis §4.2.2, an approximation of its PhysX model): every rotor pushes the
//! same thrust f_t along its tilted axis; the roll/pitch/yaw inputs are a torque applied directly;
//! PhysX-style damping −c·(v − v_wind) and −c·w; the thesis wind acts as a world force and torque.

use crate::model::airframe::MAX_ROTORS;
use crate::config::Fidelity;
use crate::math::{rotation_matrix, Mat3, Quaternion, Vec3};
use crate::model::VehicleModel;
use crate::simd::real::Real;
use crate::physics::state::BodyState;
use crate::wind::WindSample;

/// Inputs held constant over one physics step. `Default`: no commands, full health, no wind.
#[derive(Clone, Copy, Debug)]
pub struct StepInputs {
    pub rotor_cmd_rad_s: [f64; MAX_ROTORS],
    pub servo_cmd_rad: f64,
    /// Remaining thrust fraction of each rotor (motor failures), 0..=1.
    pub rotor_health: [f64; MAX_ROTORS],
    pub wind: WindSample,
    pub thesis_thrust_per_rotor_n: f64,
    pub thesis_torque_units_B: Vec3,
}

impl Default for StepInputs {
    fn default() -> Self {
        Self {
            rotor_cmd_rad_s: [0.0; MAX_ROTORS],
            servo_cmd_rad: 0.0,
            rotor_health: [1.0; MAX_ROTORS],
            wind: WindSample::default(),
            thesis_thrust_per_rotor_n: 0.0,
            thesis_torque_units_B: Vec3::zeros(),
        }
    }
}

/// Cheeseman–Bennett ground-effect factor T_IGE/T_OGE = 1/(1 − (R/4z)²), with the rotor height
/// z held at or above R/2 (factor ≤ 4/3) where the formula stops being meaningful.
#[inline]
pub fn ground_effect_factor(prop_radius_m: f64, rotor_height_m: f64) -> f64 {
    let z = Real::max(rotor_height_m, 0.5 * prop_radius_m);
    let r = prop_radius_m / (4.0 * z);
    1.0 / (1.0 - r * r)
}

/// Thrust of one rotor (N) at speed ω, given the health factor and (if enabled) the ground effect.
#[inline]
pub fn rotor_thrust_n(m: &VehicleModel, omega: f64, health: f64, rotor_z_W: f64) -> f64 {
    let w = omega.max(0.0);
    let mut t = health * m.cfg.rotor.thrust_coefficient * w * w;
    if m.cfg.rotor.ground_effect {
        t *= ground_effect_factor(m.cfg.rotor.prop_radius_m, rotor_z_W);
    }
    t
}

/// q̇ = ½·q ⊗ (0, w_B).
#[inline(always)]
fn quat_rate(q: &Quaternion<f64>, w_B: &Vec3) -> Quaternion<f64> {
    let [w, x, y, z] = quat_rate_of([q.w, q.i, q.j, q.k], [w_B.x, w_B.y, w_B.z]);
    Quaternion::new(w, x, y, z)
}

/// q̇ = ½·q ⊗ (0, ω) for q = [w, x, y, z], per lane: the Hamilton product without its terms in
/// the zero scalar part, shared by the per-vehicle and the lane derivative (the same bits).
#[inline(always)]
pub fn quat_rate_of<R: Real>(q: [R; 4], w_B: [R; 3]) -> [R; 4] {
    let [w, qx, qy, qz] = q;
    let [ox, oy, oz] = w_B;
    let half = R::splat(0.5);
    [
        (-(qx * ox) - qy * oy - qz * oz) * half,
        (w * ox + qy * oz - qz * oy) * half,
        (w * oy - qx * oz + qz * ox) * half,
        (w * oz + qx * oy - qy * ox) * half,
    ]
}

/// J·ω for the inertia `J` (body, kg·m²), its diagonal only when `diagonal` (the off-diagonal
/// entries are then exactly 0); shared by both kernels. `J` by rows.
#[inline(always)]
pub fn inertia_times_of<R: Real>(J: &Mat3, diagonal: bool, w: [R; 3]) -> [R; 3] {
    let s = R::splat;
    if diagonal {
        [s(J[(0, 0)]) * w[0], s(J[(1, 1)]) * w[1], s(J[(2, 2)]) * w[2]]
    } else {
        // Row by row (no `from_fn` closure: it is not inlined into the AVX2 entry points).
        let row = |i: usize| s(J[(i, 0)]) * w[0] + s(J[(i, 1)]) * w[1] + s(J[(i, 2)]) * w[2];
        [row(0), row(1), row(2)]
    }
}

/// Time derivative of the state (the derivative's fields hold rates, e.g. `p_W` holds ṗ).
#[inline]
pub fn derivative(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
    match m.cfg.fidelity {
        Fidelity::Physical => derivative_physical(m, x, u),
        Fidelity::Thesis => derivative_thesis(m, x, u),
    }
}

/// q̇ and ẇ_B = J⁻¹·(τ_B − ω × J·ω) from the body torque `tau_B`.
#[inline(always)]
fn rotation_rates(m: &VehicleModel, x: &BodyState, tau_B: Vec3) -> (Quaternion<f64>, Vec3) {
    let af = &m.airframe;
    let w: [f64; 3] = x.w_B.into();
    let jw = Vec3::from(inertia_times_of(&af.inertia_B, af.inertia_diagonal, w));
    let wdot = inertia_times_of(
        &af.inertia_inv_B,
        af.inertia_diagonal,
        (tau_B - x.w_B.cross(&jw)).into(),
    );
    (quat_rate(&x.q_WB, &x.w_B), Vec3::from(wdot))
}

#[inline]
fn derivative_physical(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
    let rs = &m.rotors;
    let aero = &m.cfg.aero;
    let R_WB = rotation_matrix(&x.q_WB);
    let v_rel_B = R_WB.tr_mul(&(x.v_W - u.wind.v_wind_W));

    let mut f_B = Vec3::zeros();
    let mut tau_B = Vec3::zeros();
    let mut rotor_w = [0.0; MAX_ROTORS];
    for k in 0..rs.n {
        let omega = Real::max(x.rotor_w[k], 0.0);
        let health = u.rotor_health[k];
        let mut thrust = health * rs.k_f * omega * omega;
        if rs.ground_effect {
            let rotor_z_W = x.p_W.z + R_WB.row(2).transpose().dot(&rs.p_B[k]);
            thrust *= ground_effect_factor(rs.prop_radius_m, rotor_z_W);
        }
        let reaction = rs.spin_k_m[k] * health * omega * omega;
        let deflected = rs.servo_rotor == Some(k) && x.servo_rad != 0.0;
        let (axis, moment_arm) = if deflected {
            let a = m.airframe.axis_with_servo(k, x.servo_rad);
            (a, rs.p_B[k].cross(&a))
        } else {
            (rs.axis_B[k], rs.p_cross_axis_B[k])
        };
        if rs.axes_along_z && !deflected {
            // Axis (0, 0, 1), moment arm (p_y, −p_x, 0): the terms in the zeros left out.
            f_B.z += thrust;
            tau_B.x += moment_arm.x * thrust;
            tau_B.y += moment_arm.y * thrust;
            tau_B.z -= reaction;
        } else {
            f_B += axis * thrust;
            tau_B += moment_arm * thrust - axis * reaction;
        }
        if rs.rotor_drag {
            let v_perp = v_rel_B - axis * v_rel_B.dot(&axis);
            let h = v_perp * (-rs.drag_coefficient * omega);
            f_B += h;
            tau_B += rs.p_B[k].cross(&h);
        }
        rotor_w[k] = (u.rotor_cmd_rad_s[k] - x.rotor_w[k]) * rs.inv_motor_time_constant_per_s;
    }
    for i in 0..3 {
        let vi = v_rel_B[i];
        f_B[i] -= aero.drag_linear[i] * vi + aero.drag_quadratic[i] * vi.abs() * vi;
        tau_B[i] -= aero.angular_damping[i] * x.w_B[i];
    }
    // The wind acts through the air velocity only: in physical fidelity no component yields a
    // direct force or torque (`WindSample`).
    let a_W = (R_WB * f_B) * m.inv_mass_per_kg + m.g_W;
    let (qdot, wdot) = rotation_rates(m, x, tau_B);
    let servo_rate = match &m.airframe.servo {
        Some(s) => (u.servo_cmd_rad - x.servo_rad) / s.time_constant_s,
        None => 0.0,
    };
    BodyState {
        p_W: x.v_W,
        v_W: a_W,
        q_WB: qdot,
        w_B: wdot,
        rotor_w,
        servo_rad: servo_rate,
    }
}

fn derivative_thesis(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
    let af = &m.airframe;
    let tm = &m.cfg.thesis_model;
    let R_WB = rotation_matrix(&x.q_WB);
    let mut f_B = Vec3::zeros();
    let mut tau_B = u.thesis_torque_units_B * tm.torque_per_unit_nm;
    for k in 0..af.n {
        let thrust = u.thesis_thrust_per_rotor_n * u.rotor_health[k];
        f_B += af.axis_B[k] * thrust;
        tau_B += m.rotors.p_cross_axis_B[k] * thrust;
    }
    let damping_W = (x.v_W - u.wind.v_wind_W) * (-tm.linear_damping_per_s * af.mass_kg);
    let a_W = (R_WB * f_B + (u.wind.force_W + damping_W)) * m.inv_mass_per_kg + m.g_W;
    let (qdot, wdot) = rotation_rates(m, x, tau_B + R_WB.tr_mul(&u.wind.torque_W));
    BodyState {
        p_W: x.v_W,
        v_W: a_W,
        q_WB: qdot,
        w_B: wdot - x.w_B * tm.angular_damping_per_s,
        rotor_w: [0.0; MAX_ROTORS],
        servo_rad: 0.0,
    }
}

/// The derivative as first written (quaternion rotations, config read in the loop, p × (a·T)):
/// the slow reference the fast path is checked against.
#[cfg(test)]
mod reference {
    use super::*;

    pub fn derivative(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
        match m.cfg.fidelity {
            Fidelity::Physical => physical(m, x, u),
            Fidelity::Thesis => thesis(m, x, u),
        }
    }

    fn rates(m: &VehicleModel, x: &BodyState, f_B: Vec3, f_W: Vec3, tau_B: Vec3) -> (Vec3, Quaternion<f64>, Vec3) {
        let q = x.attitude();
        let af = &m.airframe;
        let a_W = (q * f_B + f_W) / af.mass_kg + m.g_W;
        let jw = af.inertia_B * x.w_B;
        let wdot = af.inertia_inv_B * (tau_B - x.w_B.cross(&jw));
        (a_W, quat_rate(&x.q_WB, &x.w_B), wdot)
    }

    fn physical(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
        let af = &m.airframe;
        let rc = &m.cfg.rotor;
        let aero = &m.cfg.aero;
        let q = x.attitude();
        let v_rel_B = q.inverse_transform_vector(&(x.v_W - u.wind.v_wind_W));
        let mut f_B = Vec3::zeros();
        let mut tau_B = Vec3::zeros();
        let mut rotor_w = [0.0; MAX_ROTORS];
        for k in 0..af.n {
            let omega = x.rotor_w[k].max(0.0);
            let axis = af.axis_with_servo(k, x.servo_rad);
            let rotor_z_W = if rc.ground_effect {
                x.p_W.z + (q * af.p_rotor_B[k]).z
            } else {
                0.0
            };
            let thrust = rotor_thrust_n(m, omega, u.rotor_health[k], rotor_z_W);
            let f_k = axis * thrust;
            f_B += f_k;
            tau_B += af.p_rotor_B[k].cross(&f_k)
                - axis * (af.spin[k] * u.rotor_health[k] * rc.torque_coefficient * omega * omega);
            if rc.drag_coefficient > 0.0 {
                let v_perp = v_rel_B - axis * v_rel_B.dot(&axis);
                let h = v_perp * (-rc.drag_coefficient * omega);
                f_B += h;
                tau_B += af.p_rotor_B[k].cross(&h);
            }
            rotor_w[k] = (u.rotor_cmd_rad_s[k] - x.rotor_w[k]) / rc.motor_time_constant_s;
        }
        for i in 0..3 {
            let vi = v_rel_B[i];
            f_B[i] -= aero.drag_linear[i] * vi + aero.drag_quadratic[i] * vi.abs() * vi;
            tau_B[i] -= aero.angular_damping[i] * x.w_B[i];
        }
        let (a_W, qdot, wdot) = rates(
            m,
            x,
            f_B,
            u.wind.force_W,
            tau_B + q.inverse_transform_vector(&u.wind.torque_W),
        );
        let servo_rate = match &af.servo {
            Some(s) => (u.servo_cmd_rad - x.servo_rad) / s.time_constant_s,
            None => 0.0,
        };
        BodyState {
            p_W: x.v_W,
            v_W: a_W,
            q_WB: qdot,
            w_B: wdot,
            rotor_w,
            servo_rad: servo_rate,
        }
    }

    fn thesis(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
        let af = &m.airframe;
        let tm = &m.cfg.thesis_model;
        let q = x.attitude();
        let mut f_B = Vec3::zeros();
        let mut tau_B = u.thesis_torque_units_B * tm.torque_per_unit_nm;
        for k in 0..af.n {
            let f_k = af.axis_B[k] * (u.thesis_thrust_per_rotor_n * u.rotor_health[k]);
            f_B += f_k;
            tau_B += af.p_rotor_B[k].cross(&f_k);
        }
        let damping_W = (x.v_W - u.wind.v_wind_W) * (-tm.linear_damping_per_s * af.mass_kg);
        let (a_W, qdot, wdot) = rates(
            m,
            x,
            f_B,
            u.wind.force_W + damping_W,
            tau_B + q.inverse_transform_vector(&u.wind.torque_W),
        );
        BodyState {
            p_W: x.v_W,
            v_W: a_W,
            q_WB: qdot,
            w_B: wdot - x.w_B * tm.angular_damping_per_s,
            rotor_w: [0.0; MAX_ROTORS],
            servo_rad: 0.0,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SimConfig;
    use crate::wind::WindSample;

    fn close(a: f64, b: f64, scale: f64) -> bool {
        (a - b).abs() <= 1e-12 * (scale + a.abs().max(b.abs()))
    }

    /// The fast derivative equals the reference up to rounding, with every optional effect on.
    #[test]
    fn fast_derivative_matches_reference() {
        let mut cases = Vec::new();
        let mut quad = SimConfig::default();
        quad.aero.drag_linear = [0.01, 0.02, 0.03];
        cases.push(quad.clone());
        let mut tri = SimConfig::default();
        tri.airframe.rotors = 3;
        tri.airframe.yaw_servo.enabled = true;
        tri.airframe.tilt_deg = 12.0;
        tri.airframe.cant_deg = 3.0;
        tri.rotor.drag_coefficient = 2e-4;
        tri.rotor.ground_effect = true;
        cases.push(tri);
        let mut quad_ge = quad.clone();
        quad_ge.rotor.drag_coefficient = 2e-4;
        quad_ge.rotor.ground_effect = true;
        quad_ge.airframe.tilt_deg = 8.0;
        cases.push(quad_ge);
        let mut hexa = quad.clone();
        hexa.airframe.rotors = 6;
        hexa.airframe.rotor_height_m = 0.03;
        cases.push(hexa.clone());
        hexa.fidelity = Fidelity::Thesis;
        cases.push(hexa);
        for cfg in cases {
            let m = VehicleModel::new(&cfg).unwrap();
            let n = m.airframe.n;
            for s in 0..20 {
                let t = s as f64;
                let mut x = BodyState {
                    p_W: Vec3::new(0.3 * t, -0.2, 0.05 + 0.02 * t),
                    v_W: Vec3::new(1.0 - 0.1 * t, 0.5, -0.3 + 0.05 * t),
                    // Not unit on purpose: RK4 stages evaluate unnormalised quaternions.
                    q_WB: Quaternion::new(1.0 + 0.01 * t, 0.1 * (t * 0.7).sin(), -0.2 * (t * 0.3).cos(), 0.05 * t),
                    w_B: Vec3::new(0.5 * (t * 0.9).sin(), -0.3, 1.0 - 0.1 * t),
                    rotor_w: [0.0; MAX_ROTORS],
                    servo_rad: if s % 3 == 0 { 0.0 } else { 0.1 - 0.01 * t },
                };
                let mut u = StepInputs {
                    rotor_cmd_rad_s: [0.0; MAX_ROTORS],
                    servo_cmd_rad: 0.05,
                    rotor_health: [1.0; MAX_ROTORS],
                    // A direct force and torque come from the thesis wind in thesis fidelity only.
                    wind: if cfg.fidelity == Fidelity::Thesis {
                        WindSample {
                            v_wind_W: Vec3::new(2.0, -1.0, 0.3 * t),
                            force_W: Vec3::new(0.1, 0.0, -0.2),
                            torque_W: Vec3::new(0.01, -0.02, 0.003 * t),
                        }
                    } else {
                        WindSample {
                            v_wind_W: Vec3::new(2.0, -1.0, 0.3 * t),
                            ..Default::default()
                        }
                    },
                    thesis_thrust_per_rotor_n: 1.5 + 0.1 * t,
                    thesis_torque_units_B: Vec3::new(3.0, -2.0, 1.0),
                };
                for k in 0..n {
                    x.rotor_w[k] = 500.0 + 17.0 * k as f64 + 3.0 * t;
                    u.rotor_cmd_rad_s[k] = 520.0 - 11.0 * k as f64;
                }
                u.rotor_health[n - 1] = 0.7;
                let (a, b) = (derivative(&m, &x, &u), reference::derivative(&m, &x, &u));
                let pairs = a
                    .p_W
                    .iter()
                    .zip(b.p_W.iter())
                    .chain(a.v_W.iter().zip(b.v_W.iter()))
                    .chain(a.q_WB.coords.iter().zip(b.q_WB.coords.iter()))
                    .chain(a.w_B.iter().zip(b.w_B.iter()))
                    .chain(a.rotor_w.iter().zip(b.rotor_w.iter()));
                for (p, q) in pairs {
                    assert!(close(*p, *q, 1.0), "{:?} case {s}: {p} vs {q}", cfg.airframe.rotors);
                }
                assert_eq!(a.servo_rad, b.servo_rad);
                if cfg.fidelity == Fidelity::Physical && m.rotors.servo_rotor.is_none() {
                    // The lane kernel: the same operations as the fast path, so the same bits
                    // (and hence within 1e-12 of the reference).
                    let l = crate::exec::lanes::derivative_one(&m, &x, &u);
                    assert_eq!(l, a, "lane derivative differs from the scalar one, case {s}");
                }
            }
        }
    }
}
