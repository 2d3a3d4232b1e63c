//! [`Avx4`]: the lane type of the AVX2 builds of the lane kernels — [`F4`]'s 4 × f64 in one
//! `__m256d`, every [`Real`] operation one AVX instruction (or a fixed short sequence).
//!
//! Why a second lane type. [`F4`] is an array whose operations are written lane by lane; in an
//! AVX2 function LLVM's SLP vectoriser usually turns each into one instruction, but not always: a
//! small change to a kernel could make it split a whole function into 128-bit halves and scalars
//! (seen: the same derivative with fewer operations ran 10 % slower). With intrinsics the
//! instruction selection does not depend on the vectoriser's judgement. The AVX2 entry points
//! (`lanes::step_avx2`, `lane_control::period_avx2`, `dryden::update_avx2`) run the generic kernels
//! with `Avx4`; the portable build keeps `F4`. Both do the same IEEE operations per lane, so the
//! same bits (`tests/lanes_differential.rs` compares them).
//!
//! Semantics per lane, matching [`Real`] for `f64`: + − × ÷ √ correctly rounded; `max`/`min` as
//! [`Real`]'s explicit definition (`o` where `self < o` (`>` for min) or `self` is NaN, else
//! `self`); compares ordered (false with NaN); `is_finite` = |x| < ∞; `sign_negative` = the sign
//! bit; `select` by all-ones / all-zeros masks ([`AvxMask`]).
//!
//! Soundness. The methods execute AVX/AVX2 instructions without being `#[target_feature]`
//! functions themselves: they are `#[inline(always)]` and only ever called (inlined) from the
//! `#[target_feature(enable = "avx2")]` entry points, which run only after `avx2_available()`.
//! The type is crate-private for that reason; unit tests call it on CPUs with AVX2 only.

#![cfg(target_arch = "x86_64")]

use std::arch::x86_64::*;
use std::ops::{Add, BitAnd, BitOr, Div, Mul, Neg, Not, Sub};

use crate::simd::real::{Mask, Real, F4, LANES, M4};

/// 4 × f64 in an AVX register; lane l is `F4.0[l]`.
#[derive(Clone, Copy)]
#[repr(transparent)]
pub(crate) struct Avx4(__m256d);

/// 4 lane masks (all bits set = true) in an AVX register; the layout of [`M4`].
#[derive(Clone, Copy)]
#[repr(transparent)]
pub(crate) struct AvxMask(__m256d);

impl Avx4 {
    #[inline(always)]
    fn array(self) -> [f64; LANES] {
        // SAFETY: __m256d and [f64; 4] have the same size; every bit pattern is valid for both.
        unsafe { std::mem::transmute::<__m256d, [f64; LANES]>(self.0) }
    }
    #[inline(always)]
    fn of_array(a: [f64; LANES]) -> Avx4 {
        // SAFETY: as in `array`.
        Avx4(unsafe { std::mem::transmute::<[f64; LANES], __m256d>(a) })
    }
}

impl From<F4> for Avx4 {
    #[inline(always)]
    fn from(x: F4) -> Avx4 {
        Avx4::of_array(x.0)
    }
}

impl From<Avx4> for F4 {
    #[inline(always)]
    fn from(x: Avx4) -> F4 {
        F4(x.array())
    }
}

impl From<M4> for AvxMask {
    #[inline(always)]
    fn from(m: M4) -> AvxMask {
        // SAFETY: [u64; 4] and __m256d have the same size; every bit pattern is valid for both.
        AvxMask(unsafe { std::mem::transmute::<[u64; LANES], __m256d>(m.0) })
    }
}

impl From<AvxMask> for M4 {
    #[inline(always)]
    fn from(m: AvxMask) -> M4 {
        // SAFETY: as above.
        M4(unsafe { std::mem::transmute::<__m256d, [u64; LANES]>(m.0) })
    }
}

impl std::fmt::Debug for Avx4 {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "Avx4({:?})", self.array())
    }
}

impl std::fmt::Debug for AvxMask {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "AvxMask({:?})", M4::from(*self).0)
    }
}

macro_rules! binary {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for Avx4 {
            type Output = Avx4;
            #[inline(always)]
            fn $f(self, o: Avx4) -> Avx4 {
                // SAFETY: reached only inside AVX2 functions (module docs).
                Avx4(unsafe { $intr(self.0, o.0) })
            }
        }
    };
}
binary!(Add, add, _mm256_add_pd);
binary!(Sub, sub, _mm256_sub_pd);
binary!(Mul, mul, _mm256_mul_pd);
binary!(Div, div, _mm256_div_pd);

impl Neg for Avx4 {
    type Output = Avx4;
    #[inline(always)]
    fn neg(self) -> Avx4 {
        // SAFETY: as above. −x flips the sign bit, as f64 negation.
        Avx4(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)) })
    }
}

macro_rules! mask_binary {
    ($tr:ident, $f:ident, $intr:ident) => {
        impl $tr for AvxMask {
            type Output = AvxMask;
            #[inline(always)]
            fn $f(self, o: AvxMask) -> AvxMask {
                // SAFETY: as above.
                AvxMask(unsafe { $intr(self.0, o.0) })
            }
        }
    };
}
mask_binary!(BitAnd, bitand, _mm256_and_pd);
mask_binary!(BitOr, bitor, _mm256_or_pd);

impl Not for AvxMask {
    type Output = AvxMask;
    #[inline(always)]
    fn not(self) -> AvxMask {
        // SAFETY: as above.
        AvxMask(unsafe { _mm256_xor_pd(self.0, _mm256_castsi256_pd(_mm256_set1_epi64x(-1))) })
    }
}

impl AvxMask {
    #[inline(always)]
    fn bits(self) -> i32 {
        // SAFETY: as above. One bit per lane (its sign bit; masks are all-ones or all-zeros).
        unsafe { _mm256_movemask_pd(self.0) }
    }
}

impl Mask for AvxMask {
    #[inline(always)]
    fn splat(b: bool) -> AvxMask {
        AvxMask::from(M4::splat(b))
    }
    #[inline(always)]
    fn any(self) -> bool {
        self.bits() != 0
    }
    #[inline(always)]
    fn all(self) -> bool {
        self.bits() == 0b1111
    }
    #[inline(always)]
    fn lane(self, l: usize) -> bool {
        (self.bits() >> l) & 1 != 0
    }
}

/// Ordered, non-signalling compare predicates (false where either operand is NaN), as Rust's
/// `<`, `<=`, `>`, `>=` on f64.
macro_rules! compare {
    ($f:ident, $pred:ident) => {
        #[inline(always)]
        fn $f(self, o: Avx4) -> AvxMask {
            // SAFETY: as above.
            AvxMask(unsafe { _mm256_cmp_pd::<$pred>(self.0, o.0) })
        }
    };
}

impl Real for Avx4 {
    type Mask = AvxMask;
    const LANES: usize = LANES;
    #[inline(always)]
    fn splat(x: f64) -> Avx4 {
        // SAFETY: as above.
        Avx4(unsafe { _mm256_set1_pd(x) })
    }
    #[inline(always)]
    fn lane(self, l: usize) -> f64 {
        self.array()[l]
    }
    #[inline(always)]
    fn set_lane(&mut self, l: usize, x: f64) {
        let mut a = self.array();
        a[l] = x;
        *self = Avx4::of_array(a);
    }
    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Avx4 {
        Avx4::of_array(self.array().map(f))
    }
    #[inline(always)]
    fn zip_map(self, o: Avx4, f: impl Fn(f64, f64) -> f64) -> Avx4 {
        let (a, b) = (self.array(), o.array());
        Avx4::of_array([f(a[0], b[0]), f(a[1], b[1]), f(a[2], b[2]), f(a[3], b[3])])
    }
    #[inline(always)]
    fn select(m: AvxMask, a: Avx4, b: Avx4) -> Avx4 {
        // SAFETY: as above. blendv takes `a` where the mask lane's sign bit is set.
        Avx4(unsafe { _mm256_blendv_pd(b.0, a.0, m.0) })
    }
    compare!(lt, _CMP_LT_OQ);
    compare!(le, _CMP_LE_OQ);
    compare!(gt, _CMP_GT_OQ);
    compare!(ge, _CMP_GE_OQ);
    #[inline(always)]
    fn is_finite(self) -> AvxMask {
        self.abs().lt(Avx4::splat(f64::INFINITY))
    }
    #[inline(always)]
    fn sign_negative(self) -> AvxMask {
        // SAFETY: as above. A 64-bit lane is negative as an integer iff its sign bit is set.
        AvxMask(unsafe { _mm256_castsi256_pd(_mm256_cmpgt_epi64(_mm256_setzero_si256(), _mm256_castpd_si256(self.0))) })
    }
    #[inline(always)]
    fn max(self, o: Avx4) -> Avx4 {
        // maxpd(o, self) = o > self ? o : self; then NaN self → o (Real::max).
        // SAFETY: as above.
        let m = Avx4(unsafe { _mm256_max_pd(o.0, self.0) });
        Avx4::select(self.is_nan(), o, m)
    }
    #[inline(always)]
    fn min(self, o: Avx4) -> Avx4 {
        // minpd(o, self) = o < self ? o : self; then NaN self → o (Real::min).
        // SAFETY: as above.
        let m = Avx4(unsafe { _mm256_min_pd(o.0, self.0) });
        Avx4::select(self.is_nan(), o, m)
    }
    #[inline(always)]
    fn abs(self) -> Avx4 {
        // SAFETY: as above. Clears the sign bit, as f64::abs.
        Avx4(unsafe { _mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0) })
    }
    #[inline(always)]
    fn sqrt(self) -> Avx4 {
        // SAFETY: as above.
        Avx4(unsafe { _mm256_sqrt_pd(self.0) })
    }
}

impl Avx4 {
    #[inline(always)]
    fn is_nan(self) -> AvxMask {
        // SAFETY: as above.
        AvxMask(unsafe { _mm256_cmp_pd::<_CMP_UNORD_Q>(self.0, self.0) })
    }
}

/// Reinterpret a lane structure over [`F4`]/[`M4`] as the same structure over [`Avx4`]/[`AvxMask`]
/// or back (`T` and `U` instantiate one `#[repr(C)]` generic struct with the two lane types).
///
/// # Safety
/// `T` and `U` must be one `#[repr(C)]` struct (or array) generic over its lane type, instantiated
/// with `F4`/`M4` and `Avx4`/`AvxMask`: those pairs have the same size, alignment (32) and lane
/// order, so the two instantiations have one layout.
#[inline(always)]
pub(crate) unsafe fn recast<T: Copy, U: Copy>(x: &T) -> U {
    const { assert!(std::mem::size_of::<T>() == std::mem::size_of::<U>()) };
    std::mem::transmute_copy(x)
}

/// [`recast`] of a reference, in place (no copy of a large structure).
///
/// # Safety
/// As [`recast`]; `U`'s alignment must not exceed `T`'s (both are 32 for the lane types).
#[inline(always)]
pub(crate) unsafe fn recast_ref<T, U>(x: &T) -> &U {
    const {
        assert!(
            std::mem::size_of::<T>() == std::mem::size_of::<U>()
                && std::mem::align_of::<U>() <= std::mem::align_of::<T>()
        )
    };
    &*(x as *const T as *const U)
}

/// [`recast_ref`] for a mutable reference.
///
/// # Safety
/// As [`recast_ref`].
#[inline(always)]
pub(crate) unsafe fn recast_mut<T, U>(x: &mut T) -> &mut U {
    const {
        assert!(
            std::mem::size_of::<T>() == std::mem::size_of::<U>()
                && std::mem::align_of::<U>() <= std::mem::align_of::<T>()
        )
    };
    &mut *(x as *mut T as *mut U)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::simd::real::avx2_available;

    const SPECIAL: [f64; 12] = [
        0.0,
        -0.0,
        1.0,
        -1.5,
        1e-310,
        -1e-310,
        f64::MAX,
        f64::MIN,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
        3.25,
    ];

    #[target_feature(enable = "avx2")]
    unsafe fn check_pairs() {
        let same = |a: f64, b: f64| a.to_bits() == b.to_bits() || (a.is_nan() && b.is_nan());
        for &a in &SPECIAL {
            for &b in &SPECIAL {
                let (x, y) = (F4::splat(a), F4::splat(b));
                let (p, q) = (Avx4::from(x), Avx4::from(y));
                let pairs: [(F4, Avx4, &str); 8] = [
                    (x + y, p + q, "+"),
                    (x - y, p - q, "-"),
                    (x * y, p * q, "*"),
                    (x / y, p / q, "/"),
                    (x.max(y), p.max(q), "max"),
                    (x.min(y), p.min(q), "min"),
                    (-x, -p, "neg"),
                    (x.abs().sqrt(), p.abs().sqrt(), "abs sqrt"),
                ];
                for (want, got, op) in pairs {
                    for l in 0..LANES {
                        assert!(
                            same(want.0[l], got.lane(l)),
                            "{a:e} {op} {b:e}: F4 {} vs Avx4 {}",
                            want.0[l],
                            got.lane(l)
                        );
                    }
                }
                for (w, g, op) in [
                    (x.lt(y), p.lt(q), "<"),
                    (x.le(y), p.le(q), "<="),
                    (x.gt(y), p.gt(q), ">"),
                    (x.ge(y), p.ge(q), ">="),
                    (x.is_finite(), p.is_finite(), "finite"),
                    (x.sign_negative(), p.sign_negative(), "sign"),
                ] {
                    assert_eq!(w, M4::from(g), "{a:e} {op} {b:e}");
                }
                let m = M4::from_bools([true, false, a < b, true]);
                let (sel, sel_avx) = (F4::select(m, x, y), Avx4::select(AvxMask::from(m), p, q));
                assert_eq!(sel.0.map(f64::to_bits), F4::from(sel_avx).0.map(f64::to_bits));
                let am = AvxMask::from(m);
                assert_eq!((m.any(), m.all(), m.lane(2)), (am.any(), am.all(), am.lane(2)));
                assert_eq!(!m, M4::from(!am));
            }
        }
    }

    /// Every operation agrees with [`F4`] (and so with f64) bit for bit on special values: signed
    /// zeros, subnormals, the extremes, infinities and NaN, in every pairing.
    #[test]
    fn avx4_is_f4_bit_for_bit() {
        assert!(avx2_available(), "the test machine has AVX2");
        // SAFETY: checked just above.
        unsafe { check_pairs() }
    }
}
