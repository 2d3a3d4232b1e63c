//! Arctangents from + − × ÷ and selects only, generic over [`Real`], for the controller.
//!
//! libm's `atan2`/`atan`/`asin` cannot run on a lane group without leaving the vector registers
//! (one call per lane, every live register spilled around it), and glibc picks different
//! implementations on different CPUs (with or without FMA), so their last bits depend on the
//! machine. These are written once over [`Real`]: the same operations for one vehicle and for a
//! lane group, and the same bits on every x86-64 CPU.
//!
//! Method: with a = min(|x|, |y|)/max(|x|, |y|) ∈ [0, 1], atan a = c + atan u, u = (a − tan c)/(1 +
//! a·tan c) (one division from min and max directly) with c ∈ {0, π/8, π/4} chosen so that
//! |u| ≤ tan(π/16) ≈ 0.199; atan u is its Taylor series u − u³/3 + u⁵/5 − … to the u²³ term (the
//! first omitted term is below 1e-18·|u|); then the
//! octant: π/2 − r where |y| > |x|, π − r where x < 0, the sign of y. Accuracy: within a few ulp of
//! the correctly rounded value (tested against libm over the whole range, `tests` below).

use crate::simd::real::Real;

use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, FRAC_PI_8, PI};

/// tan(π/16), tan(3π/16), tan(π/8) = √2 − 1.
const TAN_PI_16: f64 = 0.198_912_367_379_658_02;
const TAN_3PI_16: f64 = 0.668_178_637_919_298_9;
const TAN_PI_8: f64 = 0.414_213_562_373_095_03;

/// Number of Taylor terms after u (u³ … u²³).
const TERMS: usize = 11;

/// (−1)^k/(2k+1) for k = 1..=TERMS: the Taylor coefficients of atan u / u − 1 in u².
const fn taylor() -> [f64; TERMS] {
    let mut c = [0.0; TERMS];
    let mut k = 0;
    while k < TERMS {
        let d = (2 * (k + 1) + 1) as f64;
        c[k] = if k % 2 == 0 { -1.0 / d } else { 1.0 / d };
        k += 1;
    }
    c
}
const TAYLOR: [f64; TERMS] = taylor();

/// atan(lo/hi) for 0 ≤ lo ≤ hi, hi > 0 (NaN in, NaN out), by one division:
/// u = (lo − hi·tan c)/(hi + lo·tan c) = (a − tan c)/(1 + a·tan c) for a = lo/hi.
#[inline(always)]
fn atan_ratio<R: Real>(lo: R, hi: R) -> R {
    let s = R::splat;
    let upper = lo.gt(hi * s(TAN_3PI_16));
    let middle = lo.gt(hi * s(TAN_PI_16));
    let tc = R::select(upper, s(1.0), R::select(middle, s(TAN_PI_8), s(0.0)));
    let c = R::select(upper, s(FRAC_PI_4), R::select(middle, s(FRAC_PI_8), s(0.0)));
    // For c = 0 this is lo/hi exactly.
    let u = (lo - hi * tc) / (hi + lo * tc);
    c + (u + u * odd_series(u * u))
}

/// (atan u − u)/u³·u² … i.e. Σ_{k=1..TERMS} (−1)^k u^{2k}/(2k+1) as a function of z = u², by
/// Estrin's scheme (shorter dependency chains than Horner: the controller calls it five times
/// per period).
#[inline(always)]
fn odd_series<R: Real>(z: R) -> R {
    let s = R::splat;
    let c = |k: usize| s(TAYLOR[k]);
    let z2 = z * z;
    let z4 = z2 * z2;
    let z8 = z4 * z4;
    // Terms z¹ … z¹¹ with coefficients TAYLOR[0..11].
    let p01 = c(0) + z * c(1);
    let p23 = c(2) + z * c(3);
    let p45 = c(4) + z * c(5);
    let p67 = c(6) + z * c(7);
    let p89 = c(8) + z * c(9);
    let p03 = p01 + z2 * p23;
    let p47 = p45 + z2 * p67;
    let p8a = p89 + z2 * c(10);
    z * ((p03 + z4 * p47) + z8 * p8a)
}

/// atan2(y, x), rad, in [−π, π], for finite y and x (as libm's, up to a few ulp; atan2(±0, +0) =
/// ±0, atan2(±0, −0) = ±π; NaN if either is NaN; an infinite y gives ±π/2 for finite x).
#[inline(always)]
pub fn atan2_of<R: Real>(y: R, x: R) -> R {
    let s = R::splat;
    let (ax, ay) = (x.abs(), y.abs());
    let (lo, hi) = (ax.min(ay), ax.max(ay));
    // An infinite hi (with a finite lo: a = 0) would make hi·tan c = ∞·0 = NaN.
    let r = R::select(hi.gt(s(0.0)), atan_ratio(lo, hi.min(s(f64::MAX))), s(0.0));
    let r = R::select(ay.gt(ax), s(FRAC_PI_2) - r, r);
    let r = R::select(x.sign_negative(), s(PI) - r, r);
    // NaN in, NaN out (min/max above would have dropped it).
    let ordered = x.le(x) & y.le(y);
    R::select(ordered, r.zip_map(y, f64::copysign), s(f64::NAN))
}

/// atan x, rad, in [−π/2, π/2].
#[inline(always)]
pub fn atan_of<R: Real>(x: R) -> R {
    atan2_of(x, R::splat(1.0))
}

/// asin x for |x| ≤ 1 given c = √((1 − x)(1 + x)) (= cos asin x, which the caller has), rad.
#[inline(always)]
pub fn asin_with_cos_of<R: Real>(x: R, c: R) -> R {
    atan2_of(x, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::real::F4;

    fn ulps(a: f64, b: f64) -> f64 {
        if a == b {
            return 0.0;
        }
        (a - b).abs() / (f64::EPSILON * b.abs().max(f64::MIN_POSITIVE))
    }

    #[test]
    fn taylor_coefficients() {
        assert_eq!(TAYLOR[0], -1.0 / 3.0);
        assert_eq!(TAYLOR[1], 1.0 / 5.0);
        assert_eq!(TAYLOR[TERMS - 1], -1.0 / 23.0);
        assert!((TAN_PI_16 - (PI / 16.0).tan()).abs() < 1e-16);
        assert!((TAN_3PI_16 - (3.0 * PI / 16.0).tan()).abs() < 1e-16);
        assert!((TAN_PI_8 - (PI / 8.0).tan()).abs() < 1e-16);
    }

    #[test]
    fn atan2_within_few_ulp_of_libm_everywhere() {
        // Angles over the whole circle and radii over many decades, plus the axes.
        let mut worst = 0.0_f64;
        let mut rng = 0x9e37_79b9_7f4a_7c15_u64;
        let mut next = || {
            rng ^= rng << 13;
            rng ^= rng >> 7;
            rng ^= rng << 17;
            (rng >> 11) as f64 / (1u64 << 53) as f64
        };
        for _ in 0..200_000 {
            let th = (next() * 2.0 - 1.0) * PI;
            let r = 10f64.powf(next() * 12.0 - 6.0);
            let (y, x) = (r * th.sin(), r * th.cos());
            let got = atan2_of(y, x);
            let want = y.atan2(x);
            worst = worst.max(ulps(got, want));
            assert!(ulps(got, want) <= 4.0, "atan2({y:e}, {x:e}) = {got:e}, libm {want:e}");
        }
        for (y, x) in [
            (0.0, 1.0),
            (1.0, 0.0),
            (0.0, -1.0),
            (-1.0, 0.0),
            (-0.0, 1.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (1e-300, 1.0),
            (1.0, 1e-300),
            (0.0, 0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (-0.0, -0.0),
        ] {
            let (got, want) = (atan2_of(y, x), f64::atan2(y, x));
            assert!(
                ulps(got, want) <= 2.0 && got.is_sign_negative() == want.is_sign_negative(),
                "atan2({y}, {x}) = {got}, libm {want}"
            );
        }
        println!("atan2 worst {worst} ulp");
    }

    #[test]
    fn atan_and_asin_within_few_ulp_of_libm() {
        for i in -20_000..=20_000 {
            let x = i as f64 * 1e-3;
            let (got, want) = (atan_of(x), x.atan());
            assert!(ulps(got, want) <= 4.0, "atan({x}) = {got}, libm {want}");
            let v = x / 20.0; // [−1, 1]
            let (got, want) = (asin_with_cos_of(v, ((1.0 - v) * (1.0 + v)).sqrt()), v.asin());
            assert!(
                ulps(got, want) <= 4.0 || (got - want).abs() < 1e-15,
                "asin({v}) = {got}, libm {want}"
            );
        }
        for x in [1e300, -1e300, f64::INFINITY, f64::NEG_INFINITY] {
            assert!(ulps(atan_of(x), x.atan()) <= 1.0);
        }
        assert!(atan_of(f64::NAN).is_nan());
    }

    #[test]
    fn lanes_equal_scalar_bit_for_bit() {
        let ys = F4([0.3, -2.0, 1e-9, -0.0]);
        let xs = F4([-0.7, 0.1, 5.0, -3.0]);
        let g = atan2_of(ys, xs);
        for l in 0..4 {
            assert_eq!(g.0[l].to_bits(), atan2_of(ys.0[l], xs.0[l]).to_bits());
        }
    }
}
