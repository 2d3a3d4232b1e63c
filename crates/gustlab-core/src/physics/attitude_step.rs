//! The attitude update of the semi-implicit integrator, written once over [`Real`] for the
//! per-vehicle and the lane kernels: q ← q ⊗ exp(θ/2), θ = ω_B·h (rad, body), the exact rotation by
//! the angle |θ| about θ.
//!
//! exp(θ/2) = (cos n, sin n/n · θ/2), n = |θ|/2. For n ≤ 1/2 (|ω| ≤ 500 rad/s at 2 ms) cos n and
//! sin n/n are their Taylor series in n² to the n¹⁶ term (the first omitted term is below 1e-18);
//! beyond, libm's `sin_cos` per lane. Pure + − × ÷ √ otherwise, so every lane gets the bits of the
//! per-vehicle path, on every CPU.

use crate::simd::real::{Mask, Real};

/// Taylor terms after the constant.
const TERMS: usize = 8;

/// (−1)^k/(2k)! and (−1)^k/(2k+1)! for k = 1..=TERMS.
const fn coefficients() -> ([f64; TERMS], [f64; TERMS]) {
    let (mut cos, mut sinc) = ([0.0; TERMS], [0.0; TERMS]);
    let mut fact = 1.0; // (2k)! as f64 (exact up to 22!)
    let mut k = 1;
    while k <= TERMS {
        fact *= ((2 * k - 1) * (2 * k)) as f64;
        let sign = if k % 2 == 1 { -1.0 } else { 1.0 };
        cos[k - 1] = sign / fact;
        sinc[k - 1] = sign / (fact * (2 * k + 1) as f64);
        k += 1;
    }
    (cos, sinc)
}
const COEFFICIENTS: ([f64; TERMS], [f64; TERMS]) = coefficients();

/// Largest n² = (|θ|/2)² of the series.
const SERIES_MAX_N2: f64 = 0.25;

/// The unit quaternion (w, x, y, z) of the rotation by θ (rad).
#[inline(always)]
pub fn rotation_of_scaled_axis<R: Real>(theta: [R; 3]) -> [R; 4] {
    let s = R::splat;
    let v = [theta[0] * s(0.5), theta[1] * s(0.5), theta[2] * s(0.5)];
    let z = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
    let (cos_c, sinc_c) = (&COEFFICIENTS.0, &COEFFICIENTS.1);
    let (mut c, mut sc) = (s(cos_c[TERMS - 1]), s(sinc_c[TERMS - 1]));
    for k in (0..TERMS - 1).rev() {
        c = s(cos_c[k]) + z * c;
        sc = s(sinc_c[k]) + z * sc;
    }
    let mut cos_n = s(1.0) + z * c;
    let mut sinc_n = s(1.0) + z * sc;
    let series = z.le(s(SERIES_MAX_N2));
    if !series.all() {
        large_angles(series, z, &mut cos_n, &mut sinc_n);
    }
    [cos_n, v[0] * sinc_n, v[1] * sinc_n, v[2] * sinc_n]
}

/// The lanes beyond the series (and non-finite ones): libm.
#[cold]
#[inline(never)]
fn large_angles<R: Real>(series: R::Mask, z: R, cos_n: &mut R, sinc_n: &mut R) {
    for l in 0..R::LANES {
        if !series.lane(l) {
            let n = z.lane(l).sqrt();
            let (sn, cn) = n.sin_cos();
            cos_n.set_lane(l, cn);
            sinc_n.set_lane(l, sn / n);
        }
    }
}

/// Hamilton product a ⊗ b of quaternions (w, x, y, z).
#[inline(always)]
pub fn quat_mul<R: Real>(a: [R; 4], b: [R; 4]) -> [R; 4] {
    let [aw, ax, ay, az] = a;
    let [bw, bx, by, bz] = b;
    [
        aw * bw - ax * bx - ay * by - az * bz,
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::{Quaternion, UnitQuaternion, Vector3};

    #[test]
    fn coefficients_are_the_taylor_series() {
        let (c, s) = COEFFICIENTS;
        assert_eq!(c[0], -0.5);
        assert_eq!(s[0], -1.0 / 6.0);
        assert_eq!(c[1], 1.0 / 24.0);
        assert_eq!(s[1], 1.0 / 120.0);
        assert!((c[TERMS - 1] - 1.0 / 20_922_789_888_000.0).abs() < 1e-30); // 1/16!
    }

    #[test]
    fn matches_nalgebra_from_scaled_axis() {
        for i in 0..2000 {
            let t = i as f64 * 0.37;
            let mag = 10f64.powf((i % 40) as f64 * 0.2 - 7.0); // 1e-7 .. 1e1 rad
            let th = Vector3::new(t.sin(), (1.3 * t).cos(), (0.7 * t).sin() - 0.2).normalize() * mag;
            let want = UnitQuaternion::from_scaled_axis(th).into_inner();
            let got = rotation_of_scaled_axis([th.x, th.y, th.z]);
            let got = Quaternion::new(got[0], got[1], got[2], got[3]);
            assert!((got - want).norm() < 4e-16, "θ = {th:?}: {got:?} vs {want:?}");
        }
        assert_eq!(rotation_of_scaled_axis([0.0; 3]), [1.0, 0.0, 0.0, 0.0]);
    }

    #[test]
    fn product_matches_nalgebra() {
        let a = Quaternion::new(0.3, -0.5, 0.7, 0.1);
        let b = Quaternion::new(-0.2, 0.4, 0.9, -0.6);
        let p = a * b;
        let q = quat_mul([a.w, a.i, a.j, a.k], [b.w, b.i, b.j, b.k]);
        assert_eq!([p.w, p.i, p.j, p.k], q);
    }
}
