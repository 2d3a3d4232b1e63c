//! Fixed-step integrators, written once over the number type (`f64` for one vehicle, the 4-lane
//! types for a lane group): [`step_of`]; [`integrate`] is its per-vehicle instance.
//!
//! RK4: the classic four-stage Runge–Kutta; the quaternion is renormalised once per step (the
//! stages use it as is, and the rotation is always taken from its normalised value).
//! Semi-implicit Euler: velocities (linear, angular, rotor) first from the derivative at the start
//! of the step, then positions and attitude with the new velocities (symplectic for the rigid
//! body, one derivative evaluation per step); the attitude by [`crate::physics::attitude_step`].

use crate::config::Integrator;
use crate::model::airframe::MAX_ROTORS;
use crate::model::VehicleModel;
use crate::physics::attitude_step::{quat_mul, rotation_of_scaled_axis};
use crate::physics::body::{add_times_each, add_times_rotors, rotor_count, BodyOf, InputsOf, ThesisInputsOf};
use crate::physics::derivative::{derivative_of, StepInputs};
use crate::physics::state::BodyState;
use crate::simd::real::Real;

/// One RK4 step of `h` s and the quaternion renormalisation.
#[inline(always)]
fn rk4<L: Real, const R: usize>(
    m: &VehicleModel,
    x: &BodyOf<L, R>,
    u: &InputsOf<L, R>,
    th: Option<&ThesisInputsOf<L>>,
    h: f64,
) -> BodyOf<L, R> {
    let s = L::splat;
    let n = rotor_count::<R>(m);
    let k1 = derivative_of(m, x, u, th);
    let k2 = derivative_of(m, &x.add_scaled(&k1, s(0.5 * h), n), u, th);
    let k3 = derivative_of(m, &x.add_scaled(&k2, s(0.5 * h), n), u, th);
    let k4 = derivative_of(m, &x.add_scaled(&k3, s(h), n), u, th);
    let mut sum = k1.add_scaled(&k2, s(2.0), n);
    sum = sum.add_scaled(&k3, s(2.0), n);
    sum = sum.add_scaled(&k4, s(1.0), n);
    let mut next = x.add_scaled(&sum, s(h / 6.0), n);
    normalise_quaternion(&mut next);
    next
}

/// One semi-implicit Euler step of `h` s and the quaternion renormalisation: velocities, body
/// rates and rotor speeds from the derivative at the start, then position and attitude with the
/// new velocities.
#[inline(always)]
fn semi_implicit<L: Real, const R: usize>(
    m: &VehicleModel,
    x: &BodyOf<L, R>,
    u: &InputsOf<L, R>,
    th: Option<&ThesisInputsOf<L>>,
    h: f64,
) -> BodyOf<L, R> {
    let hs = L::splat(h);
    let d = derivative_of(m, x, u, th);
    let v_W = add_times_each(&x.v_W, &d.v_W, hs);
    let w_B = add_times_each(&x.w_B, &d.w_B, hs);
    let rotor_w = add_times_rotors(&x.rotor_w, &d.rotor_w, hs, rotor_count::<R>(m));
    let servo_rad = x.servo_rad + d.servo_rad * hs;
    let p_W = add_times_each(&x.p_W, &v_W, hs);
    // Attitude with the new body rates: exact rotation by w·h about the body axis.
    let dq = rotation_of_scaled_axis([w_B[0] * hs, w_B[1] * hs, w_B[2] * hs]);
    let q_WB = quat_mul(x.q_WB, dq);
    let mut next = BodyOf {
        p_W,
        v_W,
        q_WB,
        w_B,
        rotor_w,
        servo_rad,
    };
    normalise_quaternion(&mut next);
    next
}

/// q / |q| where |q| is positive and finite (else q as it is).
#[inline(always)]
fn normalise_quaternion<L: Real, const R: usize>(next: &mut BodyOf<L, R>) {
    let s = L::splat;
    // nalgebra's norm of the coordinates [x, y, z, w]: 0 + ((x² + z²) + (y² + w²)) (its unrolled
    // 4-vector dot product), so the bits of `Quaternion::norm`.
    let [w, qx, qy, qz] = next.q_WB;
    let norm = (s(0.0) + ((qx * qx + qz * qz) + (qy * qy + w * w))).sqrt();
    let ok = norm.gt(s(0.0)) & norm.is_finite();
    for c in next.q_WB.iter_mut() {
        *c = L::select(ok, *c / norm, *c);
    }
}

/// One step of `h` s with the model's integrator (RK4 or semi-implicit); `th`: the thesis-only
/// inputs (`None`: physical fidelity).
#[inline(always)]
pub fn step_of<L: Real, const R: usize>(
    m: &VehicleModel,
    x: &BodyOf<L, R>,
    u: &InputsOf<L, R>,
    th: Option<&ThesisInputsOf<L>>,
    h: f64,
) -> BodyOf<L, R> {
    match m.integrator() {
        Integrator::Rk4 => rk4(m, x, u, th, h),
        Integrator::SemiImplicit => semi_implicit(m, x, u, th, h),
    }
}

/// Advance one vehicle's `x` by one step `h` (s): the `f64` instance of [`step_of`].
#[inline]
pub fn integrate(m: &VehicleModel, x: &BodyState, u: &StepInputs, h: f64) -> BodyState {
    let (ui, th) = u.kernel_inputs(m.cfg.fidelity);
    step_of::<f64, MAX_ROTORS>(m, &BodyOf::of_state(x), &ui, th.as_ref(), h).to_state()
}
