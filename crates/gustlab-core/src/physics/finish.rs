//! The end-of-step checks and energy, written once over the number type: the per-vehicle step
//! end (`exec::vehicle::finish_step`) and a lane group's commit use the same predicates.

use crate::model::VehicleModel;
use crate::physics::body::{rotor_count, BodyOf};
use crate::simd::real::Real;

/// Largest |position| (m), |velocity| (m/s) and |body rate| (rad/s) before a vehicle counts as diverged.
/// Set-points stay inside the schema's smaller world, `config::schema::WORLD_HALF_SIZE_M`.
pub const MAX_POSITION_M: f64 = 1.0e6;
pub const MAX_SPEED_MPS: f64 = 1.0e3;
pub const MAX_BODY_RATE_RAD_S: f64 = 1.0e4;

/// Whether position, velocity and body rates are within the plausible envelope (squared norms
/// against squared limits, exact squares: no square roots), per lane. False for NaN.
#[inline(always)]
pub fn within_envelope<R: Real>(p_W: &[R; 3], v_W: &[R; 3], w_B: &[R; 3]) -> R::Mask {
    #[inline(always)] // a closure here is not inlined into the AVX2 entry points
    fn sq<R: Real>(v: &[R; 3]) -> R {
        (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]
    }
    let s = R::splat;
    sq(p_W).le(s(MAX_POSITION_M * MAX_POSITION_M))
        & sq(v_W).le(s(MAX_SPEED_MPS * MAX_SPEED_MPS))
        & sq(w_B).le(s(MAX_BODY_RATE_RAD_S * MAX_BODY_RATE_RAD_S))
}

/// Per lane: every component of `x` (its rotors in use) finite, and within the envelope. A step
/// that fails it diverged.
#[inline(always)]
pub fn finite_within_envelope<L: Real, const R: usize>(m: &VehicleModel, x: &BodyOf<L, R>) -> L::Mask {
    let n = rotor_count::<R>(m);
    finite_within_envelope_of(&x.p_W, &x.v_W, &x.q_WB, &x.w_B, &x.rotor_w[..n], x.servo_rad)
}

/// [`finite_within_envelope`] of the body's parts (the per-vehicle step passes its stored
/// `BodyState`'s fields as they are: the order of the quaternion's components does not matter).
#[inline(always)]
#[allow(clippy::eq_op)] // c − c on purpose: 0 for finite c, NaN for ±∞ and NaN
pub fn finite_within_envelope_of<L: Real>(
    p_W: &[L; 3],
    v_W: &[L; 3],
    q_WB: &[L; 4],
    w_B: &[L; 3],
    rotor_w: &[L],
    servo_rad: L,
) -> L::Mask {
    // c − c is 0 for finite c and NaN for ±∞ or NaN; a sum of them is finite iff all c are.
    // Array by array (a chain of iterators is not unrolled: a jump table per element).
    let mut any_not_finite = servo_rad - servo_rad;
    for c in p_W.iter().chain(v_W) {
        any_not_finite = any_not_finite + (*c - *c);
    }
    for c in q_WB.iter().chain(w_B) {
        any_not_finite = any_not_finite + (*c - *c);
    }
    for c in rotor_w {
        any_not_finite = any_not_finite + (*c - *c);
    }
    any_not_finite.is_finite() & within_envelope(p_W, v_W, w_B)
}

/// Per lane: whether the step needs nothing of the step end but the commit (finite, within the
/// envelope, clear of the ground), and the shaft power, W (physical fidelity).
#[inline(always)]
pub fn in_air_and_power_of<L: Real, const R: usize>(
    m: &VehicleModel,
    x: &BodyOf<L, R>,
    health: &[L; R],
) -> (L::Mask, L) {
    let mut ok = finite_within_envelope(m, x);
    if m.cfg.ground.enabled {
        ok = ok & x.p_W[2].gt(L::splat(0.0));
    }
    let n = rotor_count::<R>(m);
    (
        ok,
        shaft_power_w(&x.rotor_w[..n], &health[..n], m.cfg.rotor.torque_coefficient),
    )
}

/// Shaft power Σ h_k·k_m·max(ω_k, 0)³, W, of rotors at speeds `rotor_w` (rad/s) with thrust
/// health `health`, per lane.
#[inline(always)]
pub fn shaft_power_w<R: Real>(rotor_w: &[R], health: &[R], k_m: f64) -> R {
    let mut p = R::splat(-0.0);
    for (w, h) in rotor_w.iter().zip(health) {
        let w = w.max(R::splat(0.0));
        p = p + *h * R::splat(k_m) * (w * w * w);
    }
    p
}
