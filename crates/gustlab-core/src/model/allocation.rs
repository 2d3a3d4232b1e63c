//! Control allocation: from a wrench request (collective thrust along body z, body torques) to
//! per-rotor thrusts, for any supported geometry and tilt.
//!
//! The effectiveness matrix B (4 × m) maps actuator thrusts u (N) to (F_z, τ_x, τ_y, τ_z) in the
//! body frame. Column k of rotor k, with unit axis a_k at hub p_k and spin s_k:
//!   [a_k.z ; p_k × a_k − s_k·(k_m/k_f)·a_k]
//! (the second part is the moment of the thrust plus the reaction torque). A yaw servo adds one
//! virtual actuator: the lateral thrust of its rotor along d = hinge × a (the derivative of the
//! axis with the deflection), so that thrust T and deflection δ follow from the axial and lateral
//! parts as T = hypot(u_ax, u_lat), δ = atan2(u_lat, u_ax). The minimum-norm solution is
//! u = B⁺·w with B⁺ = Bᵀ(BBᵀ)⁻¹, computed once.
//!
//! Saturation priority (documented in docs/conventions.md): **attitude before thrust before yaw.**
//! 1. roll/pitch torque and collective thrust: keep the roll/pitch torque whole and move the
//!    collective as little as possible to fit every rotor into [T_min, T_max]; only if no collective
//!    fits, scale the roll/pitch torque down (largest feasible scale, by bisection) and then fit.
//!    Stage 1 uses the minimum-norm solution of the three rows (F_z, τ_x, τ_y) alone, B₃⁺, so it
//!    never trades thrust or roll/pitch for yaw: on layouts whose collective cannot be produced
//!    yaw-neutral within the bounds (uniform cant above ≈ 6°, a canted tricopter) the thrust stays
//!    and the yaw gives.
//! 2. yaw: the yaw torque still missing, τ_z − τ_z(u₁), is added along B⁺·e_z (which changes
//!    nothing else); the largest fraction (0..1) that keeps every rotor within bounds is taken.
//!    Unsaturated, u₁ + (τ_z − τ_z(u₁))·B⁺e_z equals B⁺·w exactly (both are minimum-norm).

use nalgebra::DMatrix;

use crate::error::ConfigError;
use crate::math::Vec3;
use crate::model::airframe::{Airframe, MAX_ROTORS};
use crate::simd::real::{Mask, Real};

/// Rotors plus one possible servo (lateral) actuator.
pub const MAX_ACTUATORS: usize = MAX_ROTORS + 1;

/// Result of one allocation.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Allocation {
    /// Thrust of each rotor along its (deflected) axis, N. Entries ≥ n are zero.
    pub thrust_n: [f64; MAX_ROTORS],
    /// Servo deflection command, rad (0 without a servo).
    pub servo_rad: f64,
    /// Fraction of the roll/pitch torque delivered (1 = unsaturated).
    pub attitude_scale: f64,
    /// Fraction of the missing yaw torque τ_z − τ_z(stage 1) delivered (1 = unsaturated).
    pub yaw_scale: f64,
}

/// Precomputed mixer for one airframe.
#[derive(Clone, Debug)]
pub struct Mixer {
    /// Number of actuators m (n rotors, +1 with a servo).
    pub m: usize,
    n: usize,
    /// B, 4 × m, row-major: rows F_z, τ_x, τ_y, τ_z.
    pub effectiveness: [[f64; MAX_ACTUATORS]; 4],
    /// B⁺, m × 4.
    pinv: [[f64; 4]; MAX_ACTUATORS],
    /// B₃⁺, m × 3: pseudo-inverse of the rows F_z, τ_x, τ_y alone (stage 1).
    pinv3: [[f64; 3]; MAX_ACTUATORS],
    /// B₃⁺·(1, 0, 0): the actuator pattern of a unit collective (computed once).
    a_t: [f64; MAX_ACTUATORS],
    thrust_min_n: f64,
    thrust_max_n: f64,
    servo: Option<(usize, f64)>, // (rotor index, tan of the deflection limit)
}

impl Mixer {
    /// Build from the airframe and the rotor coefficients k_f (N/(rad/s)²), k_m (N·m/(rad/s)²),
    /// thrust limits in N. Fails if the geometry cannot produce independent F_z, τ_x, τ_y, τ_z.
    pub fn new(af: &Airframe, k_f: f64, k_m: f64, thrust_min_n: f64, thrust_max_n: f64) -> Result<Self, ConfigError> {
        let n = af.n;
        let m = n + usize::from(af.servo.is_some());
        let ratio = k_m / k_f;
        let mut b = [[0.0; MAX_ACTUATORS]; 4];
        let mut set_col = |j: usize, p: &Vec3, a: &Vec3, spin: f64| {
            let tau = p.cross(a) - spin * ratio * a;
            b[0][j] = a.z;
            b[1][j] = tau.x;
            b[2][j] = tau.y;
            b[3][j] = tau.z;
        };
        for k in 0..n {
            set_col(k, &af.p_rotor_B[k], &af.axis_B[k], af.spin[k]);
        }
        let mut servo = None;
        if let Some(s) = &af.servo {
            let d = s.hinge_B.cross(&af.axis_B[s.rotor]);
            set_col(n, &af.p_rotor_B[s.rotor], &d, af.spin[s.rotor]);
            servo = Some((s.rotor, s.max_angle_rad.tan()));
        }

        let bm = DMatrix::from_fn(4, m, |r, c| b[r][c]);
        // nalgebra's SVD iterates until convergence, which never comes for a non-finite or
        // overflowing matrix (arm_length_m = 1e308 once hung here): check first, and bound the
        // iterations (a 4×m SVD converges in a few dozen).
        if !bm.iter().all(|x| x.is_finite() && x.abs() < 1e150) {
            let hub_m = af.p_rotor_B.iter().map(|p| p.norm()).fold(0.0, f64::max);
            return Err(if ratio.is_finite() && ratio.abs() < 1e150 {
                ConfigError::new(
                    "airframe.arm_length_m",
                    format!("hub distance {hub_m} m makes the effectiveness matrix overflow"),
                )
            } else {
                ConfigError::new(
                    "rotor.thrust_coefficient",
                    format!("got {k_f}; k_m/k_f = {ratio} makes the effectiveness matrix overflow"),
                )
            });
        }
        let sv = bm
            .clone()
            .try_svd(false, false, f64::EPSILON, 10_000)
            .map(|s| s.singular_values)
            .ok_or_else(|| ConfigError::new("airframe", "the effectiveness matrix's SVD did not converge"))?;
        let (smax, smin) = (sv.max(), sv.min());
        // Not greater, NaN included: a non-finite singular value is refused too.
        if smin.partial_cmp(&(1e-9 * smax)) != Some(std::cmp::Ordering::Greater) {
            return Err(ConfigError::new(
                "airframe",
                "this rotor layout cannot produce independent thrust, roll, pitch and yaw (rank-deficient \
                 effectiveness matrix); check airframe.spin, airframe.yaw_servo and airframe.tilt_deg",
            ));
        }
        let bbt = &bm * bm.transpose();
        let inv = bbt
            .try_inverse()
            .ok_or_else(|| ConfigError::new("airframe", "effectiveness matrix is singular"))?;
        let pm = bm.transpose() * inv;
        let mut pinv = [[0.0; 4]; MAX_ACTUATORS];
        for (r, row) in pinv.iter_mut().enumerate().take(m) {
            for (c, v) in row.iter_mut().enumerate() {
                *v = pm[(r, c)];
            }
        }
        let b3 = DMatrix::from_fn(3, m, |r, c| b[r][c]);
        let inv3 = (&b3 * b3.transpose())
            .try_inverse()
            .ok_or_else(|| ConfigError::new("airframe", "effectiveness matrix is singular"))?;
        let pm3 = b3.transpose() * inv3;
        let mut pinv3 = [[0.0; 3]; MAX_ACTUATORS];
        for (r, row) in pinv3.iter_mut().enumerate().take(m) {
            for (c, v) in row.iter_mut().enumerate() {
                *v = pm3[(r, c)];
            }
        }
        let mut mixer = Self {
            m,
            n,
            effectiveness: b,
            pinv,
            pinv3,
            a_t: [0.0; MAX_ACTUATORS],
            thrust_min_n,
            thrust_max_n,
            servo,
        };
        mixer.a_t = mixer.column3([1.0, 0.0, 0.0]);
        Ok(mixer)
    }

    #[inline]
    fn column(&self, w: [f64; 4]) -> [f64; MAX_ACTUATORS] {
        let mut u = [0.0; MAX_ACTUATORS];
        for (j, uj) in u.iter_mut().enumerate().take(self.m) {
            let p = &self.pinv[j];
            *uj = p[0] * w[0] + p[1] * w[1] + p[2] * w[2] + p[3] * w[3];
        }
        u
    }

    /// B₃⁺·w₃ for w₃ = (F_z, τ_x, τ_y).
    #[inline(always)]
    fn column3(&self, w: [f64; 3]) -> [f64; MAX_ACTUATORS] {
        let mut u = [0.0; MAX_ACTUATORS];
        for (j, uj) in u.iter_mut().enumerate().take(self.m) {
            let p = &self.pinv3[j];
            *uj = p[0] * w[0] + p[1] * w[1] + p[2] * w[2];
        }
        u
    }

    /// Bounds of actuator j (the servo's lateral actuator is bounded in the yaw stage only).
    #[inline]
    fn bounds(&self, j: usize) -> (f64, f64) {
        if j < self.n {
            (self.thrust_min_n, self.thrust_max_n)
        } else {
            (f64::NEG_INFINITY, f64::INFINITY)
        }
    }

    /// Interval of collective values t for which t·a_T + s·u_rp fits every rotor's bounds.
    fn collective_interval(&self, a_t: &[f64; MAX_ACTUATORS], u_rp: &[f64; MAX_ACTUATORS], s: f64) -> (f64, f64) {
        let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
        for j in 0..self.m {
            let (bl, bh) = self.bounds(j);
            let base = s * u_rp[j];
            if a_t[j].abs() > 1e-12 {
                let (t1, t2) = ((bl - base) / a_t[j], (bh - base) / a_t[j]);
                let (a, b) = if t1 <= t2 { (t1, t2) } else { (t2, t1) };
                lo = lo.max(a);
                hi = hi.min(b);
            } else if base < bl - 1e-12 || base > bh + 1e-12 {
                return (1.0, -1.0); // infeasible whatever the collective
            }
        }
        (lo, hi)
    }

    /// Rotor thrusts (N) of a request whose collective with the whole roll/pitch torque fits every
    /// rotor (stage 1 unsaturated; the yaw stage as in [`Mixer::allocate`]) and the yaw fraction,
    /// per lane; the mask says where that holds (elsewhere the values are meaningless). Airframes without a servo
    /// only (`None` otherwise). The same operations as `allocate`, which uses it: the lane kernel
    /// gets the same bits.
    #[inline(always)]
    pub fn allocate_unsaturated<R: Real>(
        &self,
        thrust_n: R,
        torque_B: [R; 3],
    ) -> Option<(R::Mask, [R; MAX_ROTORS], R)> {
        self.allocate_unsaturated_n::<R, MAX_ROTORS>(self.n, thrust_n, torque_B)
    }

    /// [`Self::allocate_unsaturated`] into `N` ≥ `n` = the rotor count entries (the lane
    /// controller's N = n is a constant: its loops unroll).
    #[inline(always)]
    // Index loops on purpose: inlined into the `#[target_feature]` group loop, where chained
    // iterators are not inlined (docs/architecture.md, "Written once, run at two widths").
    #[allow(clippy::needless_range_loop)]
    pub fn allocate_unsaturated_n<R: Real, const N: usize>(
        &self,
        n: usize,
        thrust_n: R,
        torque_B: [R; 3],
    ) -> Option<(R::Mask, [R; N], R)> {
        debug_assert!(n == self.n && n <= N);
        if self.servo.is_some() {
            return None;
        }
        let s = R::splat;
        let zero = s(0.0);
        let mut u = [zero; N];
        let mut fits = R::Mask::splat(true);
        for j in 0..n {
            // B₃⁺·(0, τ_x, τ_y) (without the term in the zero), then the collective along a_T
            // (s_rp = 1).
            let p = &self.pinv3[j];
            let u_rp = s(p[1]) * torque_B[0] + s(p[2]) * torque_B[1];
            let v = thrust_n * s(self.a_t[j]) + u_rp;
            fits = fits & v.ge(s(self.thrust_min_n)) & v.le(s(self.thrust_max_n));
            u[j] = v;
        }
        // Stage 2: the largest fraction of the missing yaw torque that fits.
        let mut yaw_1 = s(-0.0);
        for j in 0..n {
            yaw_1 = yaw_1 + s(self.effectiveness[3][j]) * u[j];
        }
        let d_yaw = torque_B[2] - yaw_1;
        let mut u_y = [zero; N];
        let mut s_y = s(1.0);
        for j in 0..n {
            let p = &self.pinv[j];
            // B⁺·(0, 0, 0, Δτ_z): its last column only.
            let d = s(p[3]) * d_yaw;
            u_y[j] = d;
            // The bound the yaw moves this rotor toward (by the sign of d): one division.
            let bound = R::select(d.gt(zero), s(self.thrust_max_n), s(self.thrust_min_n));
            let room = ((bound - u[j]) / d).max(zero);
            s_y = R::select(d.gt(s(1e-15)) | d.lt(s(-1e-15)), s_y.min(room), s_y);
        }
        let mut thrust = [zero; N];
        for j in 0..n {
            thrust[j] = (u[j] + s_y * u_y[j]).clamp_like_f64(self.thrust_min_n, self.thrust_max_n);
        }
        Some((fits, thrust, s_y))
    }

    /// Allocate a request: collective thrust along body z (N) and body torques (N·m).
    pub fn allocate(&self, thrust_n: f64, torque_B: &Vec3) -> Allocation {
        if let Some((true, thrust_n, yaw_scale)) =
            self.allocate_unsaturated(thrust_n, [torque_B.x, torque_B.y, torque_B.z])
        {
            return Allocation {
                thrust_n,
                servo_rad: 0.0,
                attitude_scale: 1.0,
                yaw_scale,
            };
        }
        let a_t = self.a_t;
        let u_rp = self.column3([0.0, torque_B.x, torque_B.y]);

        // Stage 1: attitude, then collective. Fast path: when the requested collective with the
        // whole roll/pitch torque already fits every rotor, it lies inside the feasible interval
        // (clamping to it would return it unchanged), so the interval is not computed.
        let fits = (0..self.n).all(|j| {
            let v = thrust_n * a_t[j] + u_rp[j];
            v >= self.thrust_min_n && v <= self.thrust_max_n
        });
        let mut s_rp = 1.0;
        let (mut lo, mut hi) = if fits {
            (thrust_n, thrust_n)
        } else {
            self.collective_interval(&a_t, &u_rp, 1.0)
        };
        if lo > hi {
            let (mut a, mut b) = (0.0, 1.0);
            for _ in 0..40 {
                let mid = 0.5 * (a + b);
                let (l, h) = self.collective_interval(&a_t, &u_rp, mid);
                if l <= h {
                    a = mid;
                } else {
                    b = mid;
                }
            }
            s_rp = a;
            let (l, h) = self.collective_interval(&a_t, &u_rp, s_rp);
            lo = l;
            hi = h;
        }
        let t = if lo <= hi { thrust_n.clamp(lo, hi) } else { thrust_n };
        let mut u = [0.0; MAX_ACTUATORS];
        for j in 0..self.m {
            u[j] = t * a_t[j] + s_rp * u_rp[j];
        }

        // Stage 2: the largest fraction of the missing yaw torque that fits.
        let yaw_1: f64 = (0..self.m).map(|j| self.effectiveness[3][j] * u[j]).sum();
        let u_y = self.column([0.0, 0.0, 0.0, torque_B.z - yaw_1]);
        let mut s_y: f64 = 1.0;
        for j in 0..self.m {
            let (bl, bh) = match self.servo {
                Some((rotor, tan_max)) if j == self.n => {
                    let axial = u[rotor].max(0.0);
                    (-tan_max * axial, tan_max * axial)
                }
                _ => self.bounds(j),
            };
            let d = u_y[j];
            if d > 1e-15 {
                s_y = s_y.min(((bh - u[j]) / d).max(0.0));
            } else if d < -1e-15 {
                s_y = s_y.min(((bl - u[j]) / d).max(0.0));
            }
        }
        for j in 0..self.m {
            u[j] += s_y * u_y[j];
        }

        let mut out = Allocation {
            thrust_n: [0.0; MAX_ROTORS],
            servo_rad: 0.0,
            attitude_scale: s_rp,
            yaw_scale: s_y,
        };
        for (t, &uk) in out.thrust_n.iter_mut().zip(&u).take(self.n) {
            *t = uk.clamp(self.thrust_min_n, self.thrust_max_n);
        }
        if let Some((rotor, tan_max)) = self.servo {
            let axial = u[rotor].max(0.0);
            let lateral = u[self.n].clamp(-tan_max * axial, tan_max * axial);
            out.servo_rad = lateral.atan2(axial.max(1e-12));
            out.thrust_n[rotor] = axial.hypot(lateral).clamp(self.thrust_min_n, self.thrust_max_n);
        }
        out
    }

    /// The body torque (N·m, per axis, either sign) that [`Mixer::allocate`] delivers whole on top
    /// of a collective of `thrust_n` along body z, each axis alone: the largest t for which a
    /// request of ±t about that axis comes out of the rotors unchanged (every wrench component
    /// within 1e-9 relative), found by bisection on the allocation itself (so it holds for every
    /// layout, tilt and servo). Controllers that integrate a torque estimate (`indi`) clamp to it.
    pub fn torque_limits_at(&self, thrust_n: f64) -> Vec3 {
        let whole = |axis: usize, t: f64| {
            let mut tau = Vec3::zeros();
            tau[axis] = t;
            let w = self.wrench_of(&self.actuators_of(&self.allocate(thrust_n, &tau)));
            let want = [thrust_n, tau.x, tau.y, tau.z];
            (0..4).all(|r| (w[r] - want[r]).abs() <= 1e-9 * (1.0 + want[r].abs()))
        };
        let limit = |axis: usize, sign: f64| {
            if !whole(axis, 0.0) {
                return 0.0;
            }
            let (mut lo, mut hi) = (0.0, 1.0);
            while whole(axis, sign * hi) {
                (lo, hi) = (hi, 2.0 * hi);
                if hi > 1e9 {
                    return f64::INFINITY;
                }
            }
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if whole(axis, sign * mid) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            lo
        };
        Vec3::from_fn(|axis, _| limit(axis, 1.0).min(limit(axis, -1.0)))
    }

    /// The wrench (F_z, τ_x, τ_y, τ_z) that actuator values u produce: B·u (for tests and checks).
    pub fn wrench_of(&self, u: &[f64]) -> [f64; 4] {
        let mut w = [0.0; 4];
        for (r, row) in self.effectiveness.iter().enumerate() {
            w[r] = (0..self.m).map(|j| row[j] * u[j]).sum();
        }
        w
    }

    /// Actuator vector (rotor thrusts, then the servo's lateral thrust) of an allocation.
    pub fn actuators_of(&self, a: &Allocation) -> [f64; MAX_ACTUATORS] {
        let mut u = [0.0; MAX_ACTUATORS];
        u[..self.n].copy_from_slice(&a.thrust_n[..self.n]);
        if let Some((rotor, _)) = self.servo {
            let t = a.thrust_n[rotor];
            u[rotor] = t * a.servo_rad.cos();
            u[self.n] = t * a.servo_rad.sin();
        }
        u
    }
}
