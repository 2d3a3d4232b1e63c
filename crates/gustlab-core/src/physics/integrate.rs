//! Fixed-step integrators over [`BodyState`].
//!
//! RK4: the classic four-stage Runge–Kutta; the quaternion is renormalised once per step (the
//! stages use it as is, and the rotation is always taken from its normalised value).
//! Semi-implicit Euler: velocities (linear, angular, rotor) first from the derivative at the start
//! of the step, then positions and attitude with the new velocities (symplectic for the rigid
//! body, one derivative evaluation per step); the attitude by [`crate::physics::attitude_step`], shared with
//! the lane kernel.

use crate::physics::attitude_step::{quat_mul, rotation_of_scaled_axis};
use crate::config::Integrator;
use crate::physics::derivative::{derivative, StepInputs};
use crate::math::Quaternion;
use crate::model::VehicleModel;
use crate::physics::state::BodyState;

/// Advance `x` by one step `h` (s).
pub fn integrate(m: &VehicleModel, x: &BodyState, u: &StepInputs, h: f64) -> BodyState {
    let n = m.airframe.n;
    let mut next = match m.integrator() {
        Integrator::Rk4 => {
            let k1 = derivative(m, x, u);
            let k2 = derivative(m, &x.add_scaled(&k1, 0.5 * h, n), u);
            let k3 = derivative(m, &x.add_scaled(&k2, 0.5 * h, n), u);
            let k4 = derivative(m, &x.add_scaled(&k3, h, n), u);
            let mut sum = k1.add_scaled(&k2, 2.0, n);
            sum = sum.add_scaled(&k3, 2.0, n);
            sum = sum.add_scaled(&k4, 1.0, n);
            x.add_scaled(&sum, h / 6.0, n)
        }
        Integrator::SemiImplicit => {
            let d = derivative(m, x, u);
            let mut y = *x;
            y.v_W += d.v_W * h;
            y.w_B += d.w_B * h;
            for k in 0..n {
                y.rotor_w[k] += d.rotor_w[k] * h;
            }
            y.servo_rad += d.servo_rad * h;
            y.p_W += y.v_W * h;
            // Attitude with the new body rates: exact rotation by w·h about the body axis.
            let wh = y.w_B * h;
            let dq = rotation_of_scaled_axis([wh.x, wh.y, wh.z]);
            let q = quat_mul([x.q_WB.w, x.q_WB.i, x.q_WB.j, x.q_WB.k], dq);
            y.q_WB = Quaternion::new(q[0], q[1], q[2], q[3]);
            y
        }
    };
    let norm = next.q_WB.norm();
    if norm > 0.0 && norm.is_finite() {
        next.q_WB = Quaternion::from(next.q_WB.coords / norm);
    }
    next
}
