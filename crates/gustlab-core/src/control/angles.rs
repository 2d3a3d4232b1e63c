//! Angle helpers of the controllers, each for one vehicle (`f64`) and generic over [`Real`]:
//! wrapping to (−π, π], a cheap hypot, Z-Y-X Euler angles with their sines and cosines from a
//! quaternion (the engine's own arctangents), and the level-yaw attitude of a tilt vector.

use crate::math::{Quat, Quaternion};
use crate::simd::real::{Mask, Real};
use crate::simd::trig::{asin_with_cos_of, atan2_of, atan_of};

use std::f64::consts::PI;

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

/// [`wrap_pi`] per lane.
#[inline(always)]
pub(crate) fn wrap_pi_of<R: Real>(a: R) -> R {
    let fast = a.abs().lt(R::splat(3.0));
    if fast.all() {
        return a;
    }
    wrap_pi_lanes(a)
}

#[cold]
#[inline(never)]
fn wrap_pi_lanes<R: Real>(a: R) -> R {
    a.map(wrap_pi)
}

/// √(x² + y²) by one sqrt (within 1 ulp of `hypot`, several times cheaper); falls back to
/// `hypot` where the squares would overflow or underflow.
#[inline]
pub fn fast_hypot(x: f64, y: f64) -> f64 {
    fast_hypot_of(x, y)
}

#[inline(always)]
pub(crate) fn fast_hypot_of<R: Real>(x: R, y: R) -> R {
    let s = x * x + y * y;
    let ok = s.is_finite() & s.gt(R::splat(1e-290));
    let mut r = s.sqrt();
    if !ok.all() {
        hypot_fallback(ok, x, y, &mut r);
    }
    r
}

/// The lanes of [`fast_hypot_of`] not `ok`: libm's `hypot`.
#[cold]
#[inline(never)]
fn hypot_fallback<R: Real>(ok: R::Mask, x: R, y: R, r: &mut R) {
    for l in 0..R::LANES {
        if !ok.lane(l) {
            r.set_lane(l, x.lane(l).hypot(y.lane(l)));
        }
    }
}

/// Z-Y-X Euler angles (roll φ, pitch θ, yaw ψ), rad, of a unit quaternion and their sines and
/// cosines `(sin φ, cos φ, sin θ, cos θ, sin ψ, cos ψ)`, from the rotation-matrix entries:
/// θ = −asin R₂₀ = −atan2(R₂₀, cos θ), φ = atan2(R₂₁, R₂₂), ψ = atan2(R₁₀, R₀₀) (the arctangents of
/// [`crate::simd::trig`], not libm); sin φ = R₂₁/ρ_φ, cos φ = R₂₂/ρ_φ with ρ_φ = √(R₂₁² + R₂₂²) (likewise
/// for ψ; by one reciprocal each), cos θ = √((1 − R₂₀)(1 + R₂₀)). Equal to `euler_angles` + three
/// `sin_cos` up to rounding. Near gimbal lock (ρ < 1e-6) or for non-finite input it falls back to
/// `euler_angles` + `sin_cos`.
#[inline]
pub fn euler_with_trig(q: &Quat) -> ((f64, f64, f64), [f64; 6]) {
    let ([r, p, y], t) = euler_with_trig_of([q.w, q.i, q.j, q.k]);
    ((r, p, y), t)
}

/// [`euler_with_trig`] of the unit quaternion (w, x, y, z), per lane.
#[inline(always)]
pub(crate) fn euler_with_trig_of<R: Real>(q: [R; 4]) -> ([R; 3], [R; 6]) {
    let s = R::splat;
    let [w, x, y, z] = q;
    // The entries of R(q) for a unit q (as nalgebra's to_rotation_matrix).
    let r00 = w * w + x * x - y * y - z * z;
    let r10 = s(2.0) * (x * y + w * z);
    let r20 = s(2.0) * (x * z - w * y);
    let r21 = s(2.0) * (y * z + w * x);
    let r22 = w * w - x * x - y * y + z * z;
    let rho_r = fast_hypot_of(r21, r22);
    let rho_y = fast_hypot_of(r10, r00);
    let ok = rho_r.gt(s(1e-6)) & rho_y.gt(s(1e-6)) & r20.abs().lt(s(1.0)) & rho_r.is_finite() & rho_y.is_finite();
    let cp = ((s(1.0) - r20) * (s(1.0) + r20)).sqrt();
    let pitch = -asin_with_cos_of(r20, cp);
    let roll = atan2_of(r21, r22);
    let yaw = atan2_of(r10, r00);
    let (inv_r, inv_y) = (s(1.0) / rho_r, s(1.0) / rho_y);
    let mut angles = [roll, pitch, yaw];
    let mut trig = [r21 * inv_r, r22 * inv_r, -r20, cp, r10 * inv_y, r00 * inv_y];
    if !ok.all() {
        euler_fallback(ok, q, &mut angles, &mut trig);
    }
    (angles, trig)
}

/// The lanes of [`euler_with_trig_of`] not `ok`: nalgebra's `euler_angles` and libm's `sin_cos`.
#[cold]
#[inline(never)]
fn euler_fallback<R: Real>(ok: R::Mask, q: [R; 4], angles: &mut [R; 3], trig: &mut [R; 6]) {
    let [w, x, y, z] = q;
    for l in 0..R::LANES {
        if !ok.lane(l) {
            let ql = Quat::new_unchecked(Quaternion::new(w.lane(l), x.lane(l), y.lane(l), z.lane(l)));
            let (r, p, y) = ql.euler_angles();
            let ((sr, cr), (sp, cp), (sy, cy)) = (r.sin_cos(), p.sin_cos(), y.sin_cos());
            for (a, v) in angles.iter_mut().zip([r, p, y]) {
                a.set_lane(l, v);
            }
            for (t, v) in trig.iter_mut().zip([sr, cr, sp, cp, sy, cy]) {
                t.set_lane(l, v);
            }
        }
    }
}

/// (roll, pitch), rad, of the level-yaw attitude whose thrust axis is parallel to
/// (t_f, t_l, 1) in the yaw frame, with the tilt limited to `max_tilt_rad`.
pub fn attitude_from_tilt_vector(t_f: f64, t_l: f64, max_tilt_rad: f64) -> (f64, f64) {
    attitude_from_tilt_vector_of(t_f, t_l, max_tilt_rad.clamp(0.0, 1.5).tan())
}

/// [`attitude_from_tilt_vector`] per lane, with `tan_max_tilt` = tan(clamp(max_tilt, 0, 1.5)).
#[inline(always)]
pub(crate) fn attitude_from_tilt_vector_of<R: Real>(t_f: R, t_l: R, tan_max_tilt: f64) -> (R, R) {
    let s = R::splat;
    let t_f = t_f.finite_or(0.0);
    let t_l = t_l.finite_or(0.0);
    let lim = s(tan_max_tilt);
    let n = fast_hypot_of(t_f, t_l);
    let finite = n.is_finite();
    let scale = R::select(n.gt(lim) & finite, lim / n, R::select(finite, s(1.0), s(0.0)));
    let x = t_f * scale;
    let pitch = atan_of(x);
    // cos(atan x) = 1/√(1 + x²) (x finite here): one sqrt instead of a cos.
    let roll = -atan_of(t_l * scale / (s(1.0) + x * x).sqrt());
    (roll, pitch)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec3;

    #[test]
    fn wrap_maps_into_half_open_interval() {
        for (a, e) in [
            (0.0, 0.0),
            (PI, PI),
            (-PI, PI),
            (3.0 * PI, PI),
            (0.5 - 4.0 * PI, 0.5),
            (7.0, 7.0 - 2.0 * PI),
        ] {
            assert!((wrap_pi(a) - e).abs() < 1e-12, "{a} -> {} want {e}", wrap_pi(a));
        }
    }

    #[test]
    fn euler_with_trig_matches_euler_angles_and_sin_cos() {
        use crate::math::quat_from_rpy;
        let mut cases = vec![];
        for i in 0..200 {
            let t = i as f64;
            cases.push(quat_from_rpy(
                1.4 * (0.37 * t).sin(),
                1.5 * (0.11 * t).cos(),
                3.1 * (0.23 * t).sin(),
            ));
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
