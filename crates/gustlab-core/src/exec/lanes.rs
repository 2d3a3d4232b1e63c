//! The integrator step (RK4 or semi-implicit) of the rigid body + rotors for [`LANES`] vehicles at
//! once (structure of arrays).
//!
//! # What and why
//! The per-vehicle derivative ([`crate::physics::derivative::derivative`]) is a few hundred flops of
//! straight-line arithmetic on 3-vectors: too narrow to fill a SIMD register. Here the same
//! arithmetic runs on a *lane group* of 4 vehicles: every scalar of the per-vehicle kernel becomes
//! an [`F4`] (4 × f64, one lane per vehicle) and every operation is applied lane-wise. With AVX2
//! one `F4` operation is one instruction; the portable build (SSE2, 2 × f64) needs two.
//!
//! # Bit-identical to the per-vehicle kernel
//! The lane kernel performs, for every lane, *exactly* the IEEE operations of the scalar path
//! ([`crate::physics::derivative::derivative`] physical branch + the RK4 or semi-implicit step of [`crate::physics::integrate::integrate`] +
//! the quaternion renormalisation), in the same order: the same association of sums (as nalgebra
//! evaluates them: `R·v` as `(R₀·v₀ + R₁·v₁) + R₂·v₂`, the quaternion norm as
//! `(x² + z²) + (y² + w²)`; the quaternion rate and the inertia products are shared helpers
//! of `dynamics.rs`), the same divisions and reciprocal products, the same structurally zero terms
//! left out, no fused multiply-add (Rust never contracts `a*b + c`, and [`F4`] has no `mul_add`),
//! and only correctly-rounded operations (+ − × ÷ √, max, abs). So a vehicle's result does not
//! depend on which lane it occupies, on the other lanes, on the group size or on the instruction
//! set: the AVX2 build (`#[target_feature(enable = "avx2")]`, chosen at run time with
//! `is_x86_feature_detected!`, on [`crate::simd::avx4`]'s register type) and the portable build (on
//! [`F4`]) give the same bits, and both equal the scalar path. `tests/lanes_differential.rs`
//! checks all three against each other bit for bit over 2 s of flight, and `dynamics.rs`'s unit
//! tests check the lane derivative against the test-only reference derivative to 1e-12.
//!
//! So, unlike a kernel with FMA or reordered sums, the run-time choice of AVX2 does *not* make
//! results differ between machines with and without it (the portable path is forced in
//! `tests/lanes_differential.rs` to keep it tested). What can differ between machines is libm
//! (glibc selects FMA variants of `atan2`, `exp`, … at run time), used per vehicle by the
//! controller and the wind, not here.
//!
//! # Padding
//! A group that is not full (the batch size is not a multiple of 4, or a single vehicle) is padded
//! with inert copies of its first vehicle; frozen vehicles (crashed, diverged) ride along as
//! inert lanes too. Inert lanes are integrated and their results thrown away; lanes never mix, so
//! they cannot affect the others (even if they produced NaN).
//!
//! # Coverage
//! The lane path covers physical fidelity with RK4 or semi-implicit Euler, with or without rotor drag and ground effect,
//! without a yaw servo (the servo's per-vehicle deflected axis would need per-lane geometry), for
//! 3 to 8 rotors (one instance per rotor count, so the rotor loops unroll). Every
//! other configuration uses the per-vehicle path; the choice ([`Kernel`]) is made once per model,
//! so it is the same for every vehicle of a batch.

use crate::config::{Fidelity, Integrator};
#[cfg(test)]
use crate::physics::derivative::StepInputs;
use crate::physics::derivative::{inertia_times_of, quat_rate_of};
use crate::model::VehicleModel;
use crate::physics::state::{BodyState, VehicleState};
use crate::exec::vehicle;
use crate::wind::WindSample;

use crate::simd::real::{avx2_available, Mask, Real, M4};
pub use crate::simd::real::{F4, LANES};
pub use crate::simd::Kernel;

impl Kernel {
    /// Whether the lane path can integrate this model.
    pub fn lanes_supported(m: &VehicleModel) -> bool {
        m.cfg.fidelity == Fidelity::Physical
            && m.rotors.servo_rotor.is_none()
            && LANE_ROTOR_COUNTS.contains(&m.rotors.n)
    }

    /// The fastest kernel for this model on this CPU.
    pub fn best(m: &VehicleModel) -> Kernel {
        if !Self::lanes_supported(m) {
            Kernel::Scalar
        } else if avx2_available() {
            Kernel::LanesAvx2
        } else {
            Kernel::LanesPortable
        }
    }

    /// `requested`, downgraded to what the model and CPU support (never an unsupported kernel).
    pub fn supported(m: &VehicleModel, requested: Kernel) -> Kernel {
        match requested {
            Kernel::Scalar => Kernel::Scalar,
            _ if !Self::lanes_supported(m) => Kernel::Scalar,
            Kernel::LanesAvx2 if !avx2_available() => Kernel::LanesPortable,
            k => k,
        }
    }
}

type V3<L = F4> = [L; 3];

#[inline(always)]
fn cross<L: Real>(a: &V3<L>, b: &V3<L>) -> V3<L> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Lane group of body states (same fields, units and frames as [`BodyState`]); quaternion
/// `q_WB` = [w, x, y, z]. Lane type `L`: [`F4`] (portable, and how groups are stored) or the AVX2
/// build's register type (`repr(C)`: the two instantiations share one layout).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct BodyOf<L, const R: usize> {
    pub p_W: [L; 3],
    pub v_W: [L; 3],
    pub q_WB: [L; 4],
    pub w_B: [L; 3],
    pub rotor_w: [L; R],
    pub servo_rad: L,
}

/// Lane group of the inputs held over one step (the physical-fidelity part of
/// [`crate::physics::derivative::StepInputs`]); lane type `L` as [`BodyOf`].
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct InputsOf<L, const R: usize> {
    pub rotor_cmd_rad_s: [L; R],
    pub rotor_health: [L; R],
    /// Air velocity (the wind's only action in physical fidelity), world, m/s.
    pub v_wind_W: [L; 3],
}

/// A lane group's body states as stored between steps.
pub type BodyLanes<const R: usize> = BodyOf<F4, R>;
/// A lane group's step inputs as gathered.
pub type InputLanes<const R: usize> = InputsOf<F4, R>;

impl<const R: usize> BodyLanes<R> {
    /// Lane group of the vehicles `x` (their R rotors), built in registers (writing one lane at a
    /// time into memory and reading whole vectors back stalls store forwarding).
    #[inline(always)]
    pub fn gather(x: [&BodyState; LANES]) -> Self {
        fn v3(x: &[&BodyState; LANES], f: impl Fn(&BodyState) -> &crate::math::Vec3) -> V3 {
            std::array::from_fn(|i| F4([f(x[0])[i], f(x[1])[i], f(x[2])[i], f(x[3])[i]]))
        }
        Self {
            p_W: v3(&x, |b| &b.p_W),
            v_W: v3(&x, |b| &b.v_W),
            q_WB: [
                F4(x.map(|b| b.q_WB.w)),
                F4(x.map(|b| b.q_WB.i)),
                F4(x.map(|b| b.q_WB.j)),
                F4(x.map(|b| b.q_WB.k)),
            ],
            w_B: v3(&x, |b| &b.w_B),
            rotor_w: std::array::from_fn(|k| F4(x.map(|b| b.rotor_w[k]))),
            servo_rad: F4(x.map(|b| b.servo_rad)),
        }
    }

    /// Vehicle of lane `l`: rotors `0..R` from the lane, the unused entries from `base`.
    #[inline]
    pub fn get(&self, l: usize, base: &BodyState) -> BodyState {
        let mut x = BodyState {
            p_W: crate::math::Vec3::new(self.p_W[0].0[l], self.p_W[1].0[l], self.p_W[2].0[l]),
            v_W: crate::math::Vec3::new(self.v_W[0].0[l], self.v_W[1].0[l], self.v_W[2].0[l]),
            q_WB: crate::math::Quaternion::new(
                self.q_WB[0].0[l],
                self.q_WB[1].0[l],
                self.q_WB[2].0[l],
                self.q_WB[3].0[l],
            ),
            w_B: crate::math::Vec3::new(self.w_B[0].0[l], self.w_B[1].0[l], self.w_B[2].0[l]),
            rotor_w: base.rotor_w,
            servo_rad: self.servo_rad.0[l],
        };
        for k in 0..R {
            x.rotor_w[k] = self.rotor_w[k].0[l];
        }
        x
    }

    /// Write lane `l` into `x` (rotors `0..R`; the others keep their value).
    #[inline(always)]
    pub fn write_lane(&self, l: usize, x: &mut BodyState) {
        for i in 0..3 {
            x.p_W[i] = self.p_W[i].0[l];
            x.v_W[i] = self.v_W[i].0[l];
            x.w_B[i] = self.w_B[i].0[l];
        }
        x.q_WB = crate::math::Quaternion::new(
            self.q_WB[0].0[l],
            self.q_WB[1].0[l],
            self.q_WB[2].0[l],
            self.q_WB[3].0[l],
        );
        for k in 0..R {
            x.rotor_w[k] = self.rotor_w[k].0[l];
        }
        x.servo_rad = self.servo_rad.0[l];
    }
}

/// `a + h·b` entry-wise, as a loop: `std::array::from_fn` and closures are not inlined into the
/// `#[target_feature]` entry points, and their calls pass every lane through memory (and call the
/// intrinsics out of line).
#[inline(always)]
fn add_scaled_each<L: Real, const N: usize>(a: &[L; N], b: &[L; N], h: L) -> [L; N] {
    let mut out = *a;
    for k in 0..N {
        out[k] = a[k] + h * b[k];
    }
    out
}

/// `a + b·h` entry-wise (the operand order of the semi-implicit step), as [`add_scaled_each`].
#[inline(always)]
fn add_times_each<L: Real, const N: usize>(a: &[L; N], b: &[L; N], h: L) -> [L; N] {
    let mut out = *a;
    for k in 0..N {
        out[k] = a[k] + b[k] * h;
    }
    out
}

impl<L: Real, const R: usize> BodyOf<L, R> {
    /// `self + h·d` (as [`BodyState::add_scaled`]: rotors ≥ n keep their value).
    #[inline(always)]
    fn add_scaled(&self, d: &Self, h: L) -> Self {
        // Built field by field (no copy of `self` first: a whole-struct copy becomes a memcpy call).
        Self {
            p_W: add_times_each(&self.p_W, &d.p_W, h),
            v_W: add_times_each(&self.v_W, &d.v_W, h),
            q_WB: add_times_each(&self.q_WB, &d.q_WB, h),
            w_B: add_times_each(&self.w_B, &d.w_B, h),
            rotor_w: add_scaled_each(&self.rotor_w, &d.rotor_w, h),
            servo_rad: self.servo_rad + h * d.servo_rad,
        }
    }
}

impl<const R: usize> InputLanes<R> {
    /// Lane group of what the vehicles `st` hold over this step (their R rotors): the rotor
    /// commands in force, the rotor health (as [`vehicle::held_inputs`]) and the wind samples
    /// `wind`, built in registers straight from the states.
    #[inline(always)]
    /// `air_W`: the group's air velocity already in lanes (the held wind), else from `wind`.
    pub fn held(
        m: &VehicleModel,
        st: [&VehicleState; LANES],
        wind: [&WindSample; LANES],
        air_W: Option<&[F4; 3]>,
    ) -> Self {
        let rotor_health = if m.cfg.failures.is_empty() {
            [F4::splat(1.0); R]
        } else {
            let h = st.map(|s| vehicle::rotor_health(m, s.step_index as f64 * m.dt_s()));
            std::array::from_fn(|k| F4(h.map(|h| h[k])))
        };
        Self {
            rotor_cmd_rad_s: std::array::from_fn(|k| F4(st.map(|s| s.rotor_cmd_rad_s[k]))),
            rotor_health,
            v_wind_W: match air_W {
                Some(a) => *a,
                None => std::array::from_fn(|i| F4(wind.map(|w| w.v_wind_W[i]))),
            },
        }
    }

    /// Lane group of the inputs `u` (their R rotors) and wind samples `wind`, for the unit test of
    /// the lane derivative (the step gathers with [`Self::held`]).
    #[cfg(test)]
    pub fn gather(u: [&StepInputs; LANES], wind: [&WindSample; LANES]) -> Self {
        Self {
            rotor_cmd_rad_s: std::array::from_fn(|k| F4(u.map(|x| x.rotor_cmd_rad_s[k]))),
            rotor_health: std::array::from_fn(|k| F4(u.map(|x| x.rotor_health[k]))),
            v_wind_W: std::array::from_fn(|i| F4(wind.map(|w| w.v_wind_W[i]))),
        }
    }
}

/// R·v for R given by rows.
#[inline(always)]
fn mat_vec<L: Real>(r: &[V3<L>; 3], v: &V3<L>) -> V3<L> {
    [
        r[0][0] * v[0] + r[0][1] * v[1] + r[0][2] * v[2],
        r[1][0] * v[0] + r[1][1] * v[1] + r[1][2] * v[2],
        r[2][0] * v[0] + r[2][1] * v[1] + r[2][2] * v[2],
    ]
}

/// Rᵀ·v for R given by rows.
#[inline(always)]
fn mat_tr_vec<L: Real>(r: &[V3<L>; 3], v: &V3<L>) -> V3<L> {
    [
        r[0][0] * v[0] + r[1][0] * v[1] + r[2][0] * v[2],
        r[0][1] * v[0] + r[1][1] * v[1] + r[2][1] * v[2],
        r[0][2] * v[0] + r[1][2] * v[1] + r[2][2] * v[2],
    ]
}

/// Physical-fidelity derivative, lane-wise; the operations of `dynamics::derivative_physical`
/// (without the yaw-servo branch) in the same order.
#[inline(always)]
fn derivative<L: Real, const R: usize>(m: &VehicleModel, x: &BodyOf<L, R>, u: &InputsOf<L, R>) -> BodyOf<L, R> {
    let rs = &m.rotors;
    let aero = &m.cfg.aero;
    let s = L::splat;
    let zero = s(0.0);

    // rotation_matrix(q) (math.rs).
    let [w, qx, qy, qz] = x.q_WB;
    let sc = s(2.0) / (w * w + qx * qx + qy * qy + qz * qz);
    let (xs, ys, zs) = (qx * sc, qy * sc, qz * sc);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (qx * xs, qx * ys, qx * zs);
    let (yy, yz, zz) = (qy * ys, qy * zs, qz * zs);
    let one = s(1.0);
    let r: [V3<L>; 3] = [
        [one - (yy + zz), xy - wz, xz + wy],
        [xy + wz, one - (xx + zz), yz - wx],
        [xz - wy, yz + wx, one - (xx + yy)],
    ];
    let dv = [
        x.v_W[0] - u.v_wind_W[0],
        x.v_W[1] - u.v_wind_W[1],
        x.v_W[2] - u.v_wind_W[2],
    ];
    let v_rel_B = mat_tr_vec(&r, &dv);

    let mut f_B = [zero; 3];
    let mut tau_B = [zero; 3];
    let mut rotor_w = [zero; R];
    let (k_f, inv_tau_m) = (s(rs.k_f), s(rs.inv_motor_time_constant_per_s));
    for k in 0..R {
        let omega = x.rotor_w[k].max(zero);
        let health = u.rotor_health[k];
        let mut thrust = health * k_f * omega * omega;
        let p_k = [s(rs.p_B[k].x), s(rs.p_B[k].y), s(rs.p_B[k].z)];
        if rs.ground_effect {
            let rotor_z_W = x.p_W[2] + (r[2][0] * p_k[0] + r[2][1] * p_k[1] + r[2][2] * p_k[2]);
            // ground_effect_factor (dynamics.rs).
            let rad = s(rs.prop_radius_m);
            let z = rotor_z_W.max(s(0.5) * rad);
            let q = rad / (s(4.0) * z);
            thrust = thrust * (one / (one - q * q));
        }
        let reaction = s(rs.spin_k_m[k]) * health * omega * omega;
        let axis = [s(rs.axis_B[k].x), s(rs.axis_B[k].y), s(rs.axis_B[k].z)];
        let arm = [
            s(rs.p_cross_axis_B[k].x),
            s(rs.p_cross_axis_B[k].y),
            s(rs.p_cross_axis_B[k].z),
        ];
        if rs.axes_along_z {
            // Axis (0, 0, 1), moment arm (p_y, −p_x, 0): the terms in the zeros left out.
            f_B[2] = f_B[2] + thrust;
            tau_B[0] = tau_B[0] + arm[0] * thrust;
            tau_B[1] = tau_B[1] + arm[1] * thrust;
            tau_B[2] = tau_B[2] - reaction;
        } else {
            for i in 0..3 {
                f_B[i] = f_B[i] + axis[i] * thrust;
            }
            for i in 0..3 {
                tau_B[i] = tau_B[i] + (arm[i] * thrust - axis[i] * reaction);
            }
        }
        if rs.rotor_drag {
            let along = v_rel_B[0] * axis[0] + v_rel_B[1] * axis[1] + v_rel_B[2] * axis[2];
            let v_perp = [
                v_rel_B[0] - axis[0] * along,
                v_rel_B[1] - axis[1] * along,
                v_rel_B[2] - axis[2] * along,
            ];
            let c = s(-rs.drag_coefficient) * omega;
            let h = [v_perp[0] * c, v_perp[1] * c, v_perp[2] * c];
            for i in 0..3 {
                f_B[i] = f_B[i] + h[i];
            }
            let t = cross(&p_k, &h);
            for i in 0..3 {
                tau_B[i] = tau_B[i] + t[i];
            }
        }
        rotor_w[k] = (u.rotor_cmd_rad_s[k] - x.rotor_w[k]) * inv_tau_m;
    }
    for i in 0..3 {
        let vi = v_rel_B[i];
        f_B[i] = f_B[i] - (s(aero.drag_linear[i]) * vi + s(aero.drag_quadratic[i]) * vi.abs() * vi);
        tau_B[i] = tau_B[i] - s(aero.angular_damping[i]) * x.w_B[i];
    }

    // rigid_body_rates (dynamics.rs).
    let af = &m.airframe;
    let rf = mat_vec(&r, &f_B);
    let inv_mass = s(m.inv_mass_per_kg);
    // The wind acts through the air velocity only (no direct force or torque in physical fidelity).
    let a_W = [
        rf[0] * inv_mass + s(m.g_W.x),
        rf[1] * inv_mass + s(m.g_W.y),
        rf[2] * inv_mass + s(m.g_W.z),
    ];
    let jw = inertia_times_of(&af.inertia_B, af.inertia_diagonal, x.w_B);
    let wxjw = cross(&x.w_B, &jw);
    let wdot = inertia_times_of(
        &af.inertia_inv_B,
        af.inertia_diagonal,
        [tau_B[0] - wxjw[0], tau_B[1] - wxjw[1], tau_B[2] - wxjw[2]],
    );
    let qdot = quat_rate_of(x.q_WB, x.w_B);
    BodyOf {
        p_W: x.v_W,
        v_W: a_W,
        q_WB: qdot,
        w_B: wdot,
        rotor_w,
        servo_rad: zero,
    }
}

/// One RK4 step of `h` s and the quaternion renormalisation, as `integrate::integrate`.
#[inline(always)]
fn rk4_impl<L: Real, const R: usize>(m: &VehicleModel, x: &BodyOf<L, R>, u: &InputsOf<L, R>, h: f64) -> BodyOf<L, R> {
    let s = L::splat;
    let k1 = derivative(m, x, u);
    let k2 = derivative(m, &x.add_scaled(&k1, s(0.5 * h)), u);
    let k3 = derivative(m, &x.add_scaled(&k2, s(0.5 * h)), u);
    let k4 = derivative(m, &x.add_scaled(&k3, s(h)), u);
    let mut sum = k1.add_scaled(&k2, s(2.0));
    sum = sum.add_scaled(&k3, s(2.0));
    sum = sum.add_scaled(&k4, s(1.0));
    let mut next = x.add_scaled(&sum, s(h / 6.0));
    normalise_quaternion(&mut next);
    next
}

/// One semi-implicit Euler step of `h` s and the quaternion renormalisation, as
/// `integrate::integrate`: velocities, body rates and rotor speeds from the derivative at the
/// start, then position and attitude ([`crate::physics::attitude_step`]) with the new velocities.
#[inline(always)]
fn semi_implicit_impl<L: Real, const R: usize>(
    m: &VehicleModel,
    x: &BodyOf<L, R>,
    u: &InputsOf<L, R>,
    h: f64,
) -> BodyOf<L, R> {
    let hs = L::splat(h);
    let d = derivative(m, x, u);
    let v_W = add_times_each(&x.v_W, &d.v_W, hs);
    let w_B = add_times_each(&x.w_B, &d.w_B, hs);
    let rotor_w = add_times_each(&x.rotor_w, &d.rotor_w, hs);
    let servo_rad = x.servo_rad + d.servo_rad * hs;
    let p_W = add_times_each(&x.p_W, &v_W, hs);
    let dq = crate::physics::attitude_step::rotation_of_scaled_axis([w_B[0] * hs, w_B[1] * hs, w_B[2] * hs]);
    let q_WB = crate::physics::attitude_step::quat_mul(x.q_WB, dq);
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

/// The renormalisation of `integrate::integrate`: q / |q| where |q| is positive and finite.
#[inline(always)]
fn normalise_quaternion<L: Real, const R: usize>(next: &mut BodyOf<L, R>) {
    let s = L::splat;
    // nalgebra's norm of the coordinates [x, y, z, w]: 0 + ((x² + z²) + (y² + w²)) (its unrolled
    // 4-vector dot product).
    let [w, qx, qy, qz] = next.q_WB;
    let norm = (s(0.0) + ((qx * qx + qz * qz) + (qy * qy + w * w))).sqrt();
    let ok = norm.gt(s(0.0)) & norm.is_finite();
    for c in next.q_WB.iter_mut() {
        *c = L::select(ok, *c / norm, *c);
    }
}

/// The integrator step of `integrate::integrate` for this model's integrator.
#[inline(always)]
fn step_impl<L: Real, const R: usize>(m: &VehicleModel, x: &BodyOf<L, R>, u: &InputsOf<L, R>, h: f64) -> BodyOf<L, R> {
    match m.integrator() {
        Integrator::Rk4 => rk4_impl(m, x, u, h),
        Integrator::SemiImplicit => semi_implicit_impl(m, x, u, h),
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
#[inline(never)] // a function apart: inlined into the group loop, or with the in-air check, it ran slower
unsafe fn step_avx2<const R: usize>(
    m: &VehicleModel,
    x: &BodyLanes<R>,
    u: &InputLanes<R>,
    h: f64,
    out: &mut BodyLanes<R>,
) {
    use crate::simd::avx4::{recast_mut, recast_ref, Avx4};
    // SAFETY: BodyOf and InputsOf are repr(C) over their lane type; F4 and Avx4 share a layout.
    let (x, u, out): (&BodyOf<Avx4, R>, &InputsOf<Avx4, R>, &mut BodyOf<Avx4, R>) =
        unsafe { (recast_ref(x), recast_ref(u), recast_mut(out)) };
    *out = step_impl(m, x, u, h);
}

#[inline(never)]
fn step_portable<const R: usize>(
    m: &VehicleModel,
    x: &BodyLanes<R>,
    u: &InputLanes<R>,
    h: f64,
    out: &mut BodyLanes<R>,
) {
    *out = step_impl(m, x, u, h);
}

/// One integrator step (the model's: RK4 or semi-implicit) of a lane group of R-rotor vehicles
/// (R = the model's rotor count) with `kernel` (a lane kernel; `Scalar` is treated as portable),
/// into `out` (written in place: a returned group is copied). `LanesAvx2` is checked against the
/// CPU here, so it is never unsound.
#[inline]
fn integrate<const R: usize>(
    kernel: Kernel,
    m: &VehicleModel,
    x: &BodyLanes<R>,
    u: &InputLanes<R>,
    h: f64,
    out: &mut BodyLanes<R>,
) {
    debug_assert_eq!(m.rotors.n, R);
    #[cfg(target_arch = "x86_64")]
    {
        if kernel == Kernel::LanesAvx2 && avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { step_avx2(m, x, u, h, out) };
        }
    }
    let _ = kernel;
    step_portable(m, x, u, h, out)
}

/// Per lane: whether the step needs nothing of [`vehicle::finish_step`] but the commit (every
/// component of `x` finite, within the envelope, clear of the ground), and the shaft power, W
/// (as `vehicle::power_w`).
#[inline]
fn in_air_and_power<const R: usize>(kernel: Kernel, m: &VehicleModel, x: &BodyLanes<R>, u: &InputLanes<R>) -> (M4, F4) {
    #[cfg(target_arch = "x86_64")]
    {
        if kernel == Kernel::LanesAvx2 && avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { in_air_and_power_avx2(m, x, u) };
        }
    }
    let _ = kernel;
    in_air_and_power_of(m, x, &u.rotor_health)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn in_air_and_power_avx2<const R: usize>(m: &VehicleModel, x: &BodyLanes<R>, u: &InputLanes<R>) -> (M4, F4) {
    use crate::simd::avx4::{recast, recast_ref, Avx4};
    // SAFETY: BodyOf and InputsOf are repr(C) over their lane type; F4/M4 and Avx4/AvxMask share
    // a layout.
    let (x, u): (&BodyOf<Avx4, R>, &InputsOf<Avx4, R>) = unsafe { (recast_ref(x), recast_ref(u)) };
    let (ok, power_w) = in_air_and_power_of(m, x, &u.rotor_health);
    // SAFETY: as above.
    unsafe { (recast(&ok), recast(&power_w)) }
}

#[inline(always)]
#[allow(clippy::eq_op)] // c − c on purpose: 0 for finite c, NaN for ±∞ and NaN
fn in_air_and_power_of<L: Real, const R: usize>(m: &VehicleModel, x: &BodyOf<L, R>, health: &[L; R]) -> (L::Mask, L) {
    // c − c is 0 for finite c and NaN for ±∞ or NaN; a sum of them is finite iff all c are.
    // Array by array (a chain of iterators is not unrolled: a jump table per element).
    let mut any_not_finite = x.servo_rad - x.servo_rad;
    for c in x.p_W.iter().chain(&x.v_W) {
        any_not_finite = any_not_finite + (*c - *c);
    }
    for c in x.q_WB.iter().chain(&x.w_B) {
        any_not_finite = any_not_finite + (*c - *c);
    }
    for c in &x.rotor_w {
        any_not_finite = any_not_finite + (*c - *c);
    }
    let mut ok = any_not_finite.is_finite() & vehicle::within_envelope(&x.p_W, &x.v_W, &x.w_B);
    if m.cfg.ground.enabled {
        ok = ok & x.p_W[2].gt(L::splat(0.0));
    }
    (
        ok,
        vehicle::shaft_power_w(&x.rotor_w, health, m.cfg.rotor.torque_coefficient),
    )
}

/// Rotor counts the lane kernel is instantiated for (the loops over rotors are unrolled).
pub const LANE_ROTOR_COUNTS: [usize; 6] = [3, 4, 5, 6, 7, 8];

/// `steps` physics steps of a lane group (1..=[`LANES`] vehicles); each step: per vehicle
/// [`vehicle::begin_step`] (control, wind), then one lane-wise integrator step, then per vehicle
/// [`vehicle::finish_step`]. Frozen vehicles and the lanes beyond the group are inert copies of the
/// group's first active vehicle; their results are discarded. A group with a single active vehicle
/// takes the scalar kernel instead (the same operations, so the same bits). Never allocates.
#[inline]
pub fn step_group(kernel: Kernel, m: &VehicleModel, group: &mut [VehicleState], steps: u64) {
    if let [st] = group {
        // A group of one (a batch of one): the per-vehicle step, without the group's bookkeeping
        // (the same operations, so the same bits).
        vehicle::step_n(m, st, steps);
        return;
    }
    match m.rotors.n {
        3 => step_group_dispatch::<3>(kernel, m, group, steps),
        4 => step_group_dispatch::<4>(kernel, m, group, steps),
        5 => step_group_dispatch::<5>(kernel, m, group, steps),
        6 => step_group_dispatch::<6>(kernel, m, group, steps),
        7 => step_group_dispatch::<7>(kernel, m, group, steps),
        8 => step_group_dispatch::<8>(kernel, m, group, steps),
        // Not reached (Kernel::lanes_supported); stay correct anyway.
        _ => group
            .iter_mut()
            .for_each(|st| (0..steps).for_each(|_| vehicle::step(m, st))),
    }
}

/// The group loop compiled for the kernel: with AVX2 the whole loop (the per-vehicle bookkeeping,
/// wind and checks inlined into it) is built with AVX2 enabled, which only changes the
/// instructions chosen (no FMA contraction: the same bits).
#[inline]
fn step_group_dispatch<const R: usize>(kernel: Kernel, m: &VehicleModel, group: &mut [VehicleState], steps: u64) {
    #[cfg(target_arch = "x86_64")]
    {
        if kernel == Kernel::LanesAvx2 && avx2_available() {
            // SAFETY: the CPU supports AVX2 (checked just above).
            return unsafe { step_group_avx2::<R>(kernel, m, group, steps) };
        }
    }
    step_group_n::<R>(kernel, m, group, steps)
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn step_group_avx2<const R: usize>(kernel: Kernel, m: &VehicleModel, group: &mut [VehicleState], steps: u64) {
    step_group_n::<R>(kernel, m, group, steps)
}

#[inline(always)]
fn step_group_n<const R: usize>(kernel: Kernel, m: &VehicleModel, group: &mut [VehicleState], steps: u64) {
    let dt = m.dt_s();
    // Scratch reused over the steps (built once, not per step; stays zero without wind).
    let mut winds = [WindSample::default(); LANES];
    let lane_control = crate::exec::lane_control::supported(m);
    // The group's controller memory, held in lanes while every lane is lane-controlled.
    let mut held = crate::exec::lane_control::HeldMemory::default();
    // The group's bodies, held in lanes while every step is a plain one.
    let mut bodies = HeldBodies::<R>::new();
    // The group's Dryden turbulence, held in lanes while the bodies are.
    let mut wind = crate::wind::HeldWind::default();
    for _ in 0..steps {
        // The controller for the vehicles due (at least two; one takes the per-vehicle path).
        let mut controlled = [false; LANES];
        let control_step = group.iter().any(|st| m.is_control_step(st.step_index));
        // Whether a vehicle's own control this step reads its body (then it must be current).
        let control_reads_bodies =
            |group: &[VehicleState]| group.iter().any(|st| vehicle::control_due_reads_body(m, st));
        if lane_control {
            for (c, st) in controlled.iter_mut().zip(group.iter()) {
                *c = vehicle::controller_due(m, st);
            }
            let due = controlled.iter().filter(|c| **c).count();
            if due == LANES && bodies.is_held() {
                let motion = bodies.motion();
                crate::exec::lane_control::control_group::<R>(kernel, m, group, controlled, &mut held, Some(&motion));
            } else if due >= 2 {
                // Per-vehicle control may run below for the others: the states need their bodies.
                bodies.release(group);
                crate::exec::lane_control::control_group::<R>(kernel, m, group, controlled, &mut held, None);
            } else {
                if control_step {
                    // Per-vehicle control may run below: give the states their memory back.
                    held.release(group);
                    if control_reads_bodies(group) {
                        bodies.release(group);
                    }
                }
                controlled = [false; LANES];
            }
        } else if control_step && control_reads_bodies(group) {
            bodies.release(group);
        }
        let mut active = [false; LANES];
        for (l, st) in group.iter_mut().enumerate() {
            // A vehicle controlled above is active; the others run their own control (if due).
            active[l] = controlled[l] || vehicle::begin_step_control(m, st);
        }
        let Some(first) = active.iter().position(|a| *a) else {
            continue;
        };
        if active.iter().any(|a| !a) {
            // Not a full group this step: the per-vehicle paths below read the states' bodies.
            // (Not reached while bodies are held today: a vehicle stops only in a step that is
            // not plain, which drops them; kept so that another way to stop stays correct.)
            bodies.release(group);
        }
        // With the bodies held (a full group, all active) and the clocks together, the wind too.
        let step = group[0].step_index;
        let air_W = match group {
            [a, b, c, d]
                if bodies.is_held() && !m.wind.is_calm() && [&b, &c, &d].iter().all(|s| s.step_index == step) =>
            {
                let x = bodies.motion();
                let states = [&mut a.wind, &mut b.wind, &mut c.wind, &mut d.wind];
                m.wind
                    .advance_group_held(kernel, &mut wind, states, step as f64 * dt, dt, x.p_W, x.v_W)
            }
            _ => None,
        };
        if air_W.is_none() {
            release_wind(m, &mut wind, group);
            group_wind(
                kernel,
                m,
                group,
                &active,
                first,
                &mut winds,
                bodies.is_held().then(|| bodies.motion()).as_ref(),
            );
        }
        if active.iter().filter(|a| **a).count() == 1 {
            // One active vehicle (a batch of one, or the rest frozen): the scalar kernel does the
            // same operations (bit-identical, tested) at a quarter of the work.
            let st = &mut group[first];
            let u = vehicle::held_inputs(m, st, &winds[first]);
            let next = crate::physics::integrate::integrate(m, &st.body, &u, dt);
            vehicle::finish_step(m, st, &u, next);
            continue;
        }
        let src: [usize; LANES] = std::array::from_fn(|l| if active[l] { l } else { first });
        let ul = InputLanes::<R>::held(m, src.map(|i| &group[i]), src.map(|i| &winds[i]), air_W.as_ref());
        // The step from the held bodies (or the states') into the spare buffer.
        let held_now = bodies.is_held();
        let (current, spare) = bodies.buffers();
        if held_now {
            integrate(kernel, m, current, &ul, dt, spare);
        } else {
            integrate(
                kernel,
                m,
                &BodyLanes::<R>::gather(src.map(|i| &group[i].body)),
                &ul,
                dt,
                spare,
            );
        }
        let (in_air, power_w) = in_air_and_power(kernel, m, spare, &ul);
        if group.len() == LANES && active.iter().all(|a| *a) && in_air.all() {
            // A plain step of the full group: the bodies stay in lanes (written back by release).
            for (l, st) in group.iter_mut().enumerate() {
                vehicle::commit_step_in_place(st, power_w.lane(l) * dt);
            }
            bodies.hold_spare(group);
            continue;
        }
        // Otherwise every active state gets its body (those not held are current).
        bodies.forget();
        let next = bodies.spare();
        if let Some(a) = &air_W {
            // The per-vehicle path below reads the samples.
            for (l, w) in winds.iter_mut().enumerate() {
                w.v_wind_W = crate::math::Vec3::new(a[0].lane(l), a[1].lane(l), a[2].lane(l));
            }
        }
        for (l, st) in group.iter_mut().enumerate() {
            if active[l] {
                if in_air.lane(l) {
                    // What finish_step does for such a step, with the lane-wise power.
                    next.write_lane(l, &mut st.body);
                    vehicle::commit_step_in_place(st, power_w.lane(l) * dt);
                } else {
                    let x = next.get(l, &st.body);
                    let u = vehicle::held_inputs(m, st, &winds[l]);
                    vehicle::finish_step(m, st, &u, x);
                }
            }
        }
    }
    held.release(group);
    bodies.release(group);
    release_wind(m, &mut wind, group);
}

/// Write a group's held wind back into its states (no-op when none is held).
#[inline(always)]
fn release_wind(m: &VehicleModel, wind: &mut crate::wind::HeldWind, group: &mut [VehicleState]) {
    if let (true, [a, b, c, d]) = (wind.is_held(), group) {
        wind.release(
            &m.wind,
            [&mut a.wind, &mut b.wind, &mut c.wind, &mut d.wind],
            [&mut a.wind_v_W, &mut b.wind_v_W, &mut c.wind_v_W, &mut d.wind_v_W],
        );
    }
}

/// The motion part of a full group's bodies held in lanes (for the controller and the wind).
pub struct MotionLanes<'a> {
    pub p_W: &'a [F4; 3],
    pub v_W: &'a [F4; 3],
    pub q_WB: &'a [F4; 4],
    pub w_B: &'a [F4; 3],
}

/// A full group's bodies held in lanes across the plain steps of one call (every vehicle active,
/// in the air, its control in lanes or none): lane `l` is vehicle `l`'s body and the states'
/// bodies are stale meanwhile. [`Self::release`] writes them back before anything else reads
/// them (per-vehicle control, a step that is not plain) and at the end of the call; only the
/// lane step, the lane controller and the group's wind read them in between. Saves the gather
/// and the scatter of every step (the same values: the same bits).
struct HeldBodies<const R: usize> {
    /// Two buffers: the held bodies (`current`) and the next step's (the other), swapped after
    /// a plain step instead of copied.
    buffers: [BodyLanes<R>; 2],
    current: usize,
    held: bool,
}

impl<const R: usize> HeldBodies<R> {
    #[inline(always)]
    fn new() -> Self {
        let zero = F4::splat(0.0);
        let x = BodyLanes {
            p_W: [zero; 3],
            v_W: [zero; 3],
            q_WB: [zero; 4],
            w_B: [zero; 3],
            rotor_w: [zero; R],
            servo_rad: zero,
        };
        Self {
            buffers: [x; 2],
            current: 0,
            held: false,
        }
    }

    #[inline(always)]
    fn is_held(&self) -> bool {
        self.held
    }

    /// The current buffer (the held bodies, when held) and the spare one.
    #[inline(always)]
    fn buffers(&mut self) -> (&BodyLanes<R>, &mut BodyLanes<R>) {
        let [a, b] = &mut self.buffers;
        if self.current == 0 {
            (a, b)
        } else {
            (b, a)
        }
    }

    /// The spare buffer (the last step's result).
    #[inline(always)]
    fn spare(&self) -> &BodyLanes<R> {
        &self.buffers[self.current ^ 1]
    }

    /// Hold the spare buffer: the bodies of the full group `group` after a plain step (its
    /// states' bodies become stale).
    #[inline(always)]
    fn hold_spare(&mut self, group: &[VehicleState]) {
        debug_assert_eq!(group.len(), LANES);
        self.current ^= 1;
        self.held = true;
    }

    /// Drop what is held without writing it back (the caller writes every state's body).
    #[inline(always)]
    fn forget(&mut self) {
        self.held = false;
    }

    #[inline(always)]
    fn motion(&self) -> MotionLanes<'_> {
        let x = &self.buffers[self.current];
        MotionLanes {
            p_W: &x.p_W,
            v_W: &x.v_W,
            q_WB: &x.q_WB,
            w_B: &x.w_B,
        }
    }

    /// Write the held bodies back into the group's states (no-op when none are held).
    #[inline(always)]
    fn release(&mut self, group: &mut [VehicleState]) {
        if self.held {
            for (l, st) in group.iter_mut().enumerate() {
                self.buffers[self.current].write_lane(l, &mut st.body);
            }
            self.held = false;
        }
    }
}

/// The wind samples of the `active` vehicles of a group (`first` the first of them) for this
/// step, into `winds` (and each vehicle's `wind_v_W`): all at once
/// ([`crate::wind::WindModel::advance_group`], the same samples as per vehicle). Vehicles at
/// different steps (only possible if a caller set their states apart) take it one by one.
/// `held`: the group's motion when its bodies are held in lanes (the states' are stale).
#[inline(always)]
fn group_wind(
    kernel: Kernel,
    m: &VehicleModel,
    group: &mut [VehicleState],
    active: &[bool; LANES],
    first: usize,
    winds: &mut [WindSample; LANES],
    held: Option<&MotionLanes<'_>>,
) {
    let dt = m.dt_s();
    let step = group[first].step_index;
    if m.wind.is_calm() {
        // Zero samples (`winds` starts so and is never written then), as advance_into gives.
        for (st, a) in group.iter_mut().zip(active) {
            if *a {
                st.wind_v_W = crate::math::Vec3::zeros();
            }
        }
        return;
    }
    // The motion of each lane (held lanes: their own; else the state's, and lanes not active
    // take the first vehicle's).
    let mut p_W = [crate::math::Vec3::zeros(); LANES];
    let mut v_W = [crate::math::Vec3::zeros(); LANES];
    for l in 0..LANES {
        match held {
            Some(x) => {
                p_W[l] = crate::math::Vec3::new(x.p_W[0].0[l], x.p_W[1].0[l], x.p_W[2].0[l]);
                v_W[l] = crate::math::Vec3::new(x.v_W[0].0[l], x.v_W[1].0[l], x.v_W[2].0[l]);
            }
            None => {
                let b = &group[if l < group.len() && active[l] { l } else { first }].body;
                (p_W[l], v_W[l]) = (b.p_W, b.v_W);
            }
        }
    }
    if group.iter().zip(active).all(|(st, a)| !a || st.step_index == step) {
        let mut states: [Option<&mut crate::wind::WindState>; LANES] = std::array::from_fn(|_| None);
        for (l, st) in group.iter_mut().enumerate() {
            if active[l] {
                states[l] = Some(&mut st.wind);
            }
        }
        let mut air = [crate::math::Vec3::zeros(); LANES];
        m.wind.advance_group(
            kernel,
            states,
            step as f64 * dt,
            dt,
            [&p_W[0], &p_W[1], &p_W[2], &p_W[3]],
            [&v_W[0], &v_W[1], &v_W[2], &v_W[3]],
            &mut air,
        );
        // Physical fidelity (the lane path's): the air velocity is the whole sample (the direct
        // force and torque stay zero in `winds`).
        for ((w, a), v) in winds.iter_mut().zip(active).zip(&air) {
            if *a {
                w.v_wind_W = *v;
            }
        }
    } else {
        for (l, ((st, w), a)) in group.iter_mut().zip(winds.iter_mut()).zip(active).enumerate() {
            if *a {
                let t = st.step_index as f64 * dt;
                m.wind.advance_into(&mut st.wind, t, dt, &p_W[l], &v_W[l], w);
            }
        }
    }
    for ((st, w), a) in group.iter_mut().zip(winds.iter()).zip(active) {
        if *a {
            st.wind_v_W = w.v_wind_W;
        }
    }
}

/// The lane derivative of one vehicle (lane 0; the others hold copies) — for the unit test
/// against the reference derivative.
#[cfg(test)]
pub(crate) fn derivative_one(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
    fn one<const R: usize>(m: &VehicleModel, x: &BodyState, u: &StepInputs) -> BodyState {
        derivative(
            m,
            &BodyLanes::<R>::gather([x; LANES]),
            &InputLanes::<R>::gather([u; LANES], [&u.wind; LANES]),
        )
        .get(0, x)
    }
    match m.rotors.n {
        3 => one::<3>(m, x, u),
        4 => one::<4>(m, x, u),
        5 => one::<5>(m, x, u),
        6 => one::<6>(m, x, u),
        7 => one::<7>(m, x, u),
        8 => one::<8>(m, x, u),
        n => panic!("no lane kernel for {n} rotors"),
    }
}
