//! The body state and step inputs as the kernel sees them, generic over the number type `L`
//! ([`crate::simd::real::Real`]): `f64` for one vehicle, a 4-lane type for a lane group (one
//! vehicle per lane). The derivative and the integrators ([`super::derivative`],
//! [`super::integrate`]) are written once over these types.
//!
//! `R` is the rotor capacity of an instance: a lane group is instantiated with exactly the
//! model's rotor count (the rotor loops unroll); one vehicle with [`MAX_ROTORS`] and the model's
//! count at run time ([`rotor_count`]). [`BodyState`] (nalgebra fields, serialisable) converts to
//! and from `BodyOf<f64, MAX_ROTORS>` around a step.

use crate::math::{Quaternion, Vec3};
use crate::model::airframe::MAX_ROTORS;
use crate::model::VehicleModel;
use crate::physics::state::BodyState;
use crate::simd::real::Real;

/// Body state (same fields, units and frames as [`BodyState`]); quaternion `q_WB` = [w, x, y, z].
/// `repr(C)`: the portable and the AVX2 lane types share one layout (`simd::avx4::recast_ref`).
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct BodyOf<L, const R: usize> {
    /// Position of the centre of mass, world, m.
    pub p_W: [L; 3],
    /// Velocity, world, m/s.
    pub v_W: [L; 3],
    /// Attitude body → world, (w, x, y, z).
    pub q_WB: [L; 4],
    /// Body rates, body frame, rad/s.
    pub w_B: [L; 3],
    /// Rotor speeds, rad/s (entries ≥ the rotor count unused).
    pub rotor_w: [L; R],
    /// Yaw-servo deflection, rad.
    pub servo_rad: L,
}

/// The inputs held over one step that every fidelity reads; lane type `L` as [`BodyOf`].
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C)]
pub struct InputsOf<L, const R: usize> {
    /// Rotor speed commands in force, rad/s.
    pub rotor_cmd_rad_s: [L; R],
    /// Remaining thrust fraction of each rotor (motor failures), 0..=1.
    pub rotor_health: [L; R],
    /// Air velocity (the wind's only action in physical fidelity), world, m/s.
    pub v_wind_W: [L; 3],
    /// Yaw-servo command in force, rad (read only when a servo is fitted).
    pub servo_cmd_rad: L,
}

/// The inputs only thesis fidelity reads: its common thrust and torque inputs and the thesis
/// wind's direct force and torque.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThesisInputsOf<L> {
    /// Thrust of every rotor, N.
    pub thrust_per_rotor_n: L,
    /// Roll/pitch/yaw torque inputs, thesis units, body.
    pub torque_units_B: [L; 3],
    /// Direct wind force, world, N.
    pub force_W: [L; 3],
    /// Direct wind torque, world, N·m.
    pub torque_W: [L; 3],
}

/// Rotors an instance loops over: the model's count for one vehicle (`R` = [`MAX_ROTORS`]), all
/// `R` for a lane instance (built for exactly the model's count, so its loops unroll).
#[inline(always)]
pub fn rotor_count<const R: usize>(m: &VehicleModel) -> usize {
    if R == MAX_ROTORS {
        m.rotors.n
    } else {
        debug_assert_eq!(R, m.rotors.n);
        R
    }
}

/// `a + b·h` entry-wise, as a loop: `std::array::from_fn` and closures are not inlined into the
/// `#[target_feature]` entry points, and their calls pass every lane through memory.
#[inline(always)]
pub fn add_times_each<L: Real, const N: usize>(a: &[L; N], b: &[L; N], h: L) -> [L; N] {
    let mut out = *a;
    for k in 0..N {
        out[k] = a[k] + b[k] * h;
    }
    out
}

/// The first `n` rotor entries `a + h·b` (RK4's operand order), the others as in `a`.
#[inline(always)]
pub fn add_scaled_rotors<L: Real, const R: usize>(a: &[L; R], b: &[L; R], h: L, n: usize) -> [L; R] {
    let mut out = *a;
    for k in 0..n {
        out[k] = a[k] + h * b[k];
    }
    out
}

/// The first `n` rotor entries `a + b·h` (the semi-implicit step's operand order), the others as in `a`.
#[inline(always)]
pub fn add_times_rotors<L: Real, const R: usize>(a: &[L; R], b: &[L; R], h: L, n: usize) -> [L; R] {
    let mut out = *a;
    for k in 0..n {
        out[k] = a[k] + b[k] * h;
    }
    out
}

impl<L: Real, const R: usize> BodyOf<L, R> {
    /// `self + h·d` for a derivative `d` (rotors ≥ `n` keep their value).
    #[inline(always)]
    pub fn add_scaled(&self, d: &Self, h: L, n: usize) -> Self {
        // Built field by field (no copy of `self` first: a whole-struct copy becomes a memcpy call).
        Self {
            p_W: add_times_each(&self.p_W, &d.p_W, h),
            v_W: add_times_each(&self.v_W, &d.v_W, h),
            q_WB: add_times_each(&self.q_WB, &d.q_WB, h),
            w_B: add_times_each(&self.w_B, &d.w_B, h),
            rotor_w: add_scaled_rotors(&self.rotor_w, &d.rotor_w, h, n),
            servo_rad: self.servo_rad + h * d.servo_rad,
        }
    }
}

impl BodyOf<f64, MAX_ROTORS> {
    /// The kernel's view of one vehicle's body state.
    #[inline(always)]
    pub fn of_state(x: &BodyState) -> Self {
        Self {
            p_W: [x.p_W.x, x.p_W.y, x.p_W.z],
            v_W: [x.v_W.x, x.v_W.y, x.v_W.z],
            q_WB: [x.q_WB.w, x.q_WB.i, x.q_WB.j, x.q_WB.k],
            w_B: [x.w_B.x, x.w_B.y, x.w_B.z],
            rotor_w: x.rotor_w,
            servo_rad: x.servo_rad,
        }
    }

    /// Back to the stored form.
    #[inline(always)]
    pub fn to_state(&self) -> BodyState {
        let [w, x, y, z] = self.q_WB;
        BodyState {
            p_W: Vec3::from(self.p_W),
            v_W: Vec3::from(self.v_W),
            q_WB: Quaternion::new(w, x, y, z),
            w_B: Vec3::from(self.w_B),
            rotor_w: self.rotor_w,
            servo_rad: self.servo_rad,
        }
    }
}
