//! One vehicle's value and its lane-group form: [`LaneForm`] gathers four vehicles' values into
//! one value of lanes and writes a lane back. Implemented for `f64` (→ [`F4`]), `bool` (→ [`M4`])
//! and arrays of them; [`lane_memory!`] derives it field by field for a struct generic over
//! [`crate::simd::real::Real`] (a controller's memory), so no controller writes its own gather and
//! scatter.

use crate::simd::real::{Mask, F4, LANES, M4};

/// A per-vehicle value with a lane-group form `Of4` (the same value type with `F4` for `f64`).
pub trait LaneForm: Copy {
    /// The value of a lane group of four vehicles.
    type Of4: Copy;
    /// The lane group of the vehicles `s[0..4]`.
    fn gather(s: [&Self; LANES]) -> Self::Of4;
    /// Write lane `l` of `w` into `out`.
    fn write_lane(w: &Self::Of4, l: usize, out: &mut Self);
}

impl LaneForm for f64 {
    type Of4 = F4;
    #[inline(always)]
    fn gather(s: [&Self; LANES]) -> F4 {
        F4(s.map(|x| *x))
    }
    #[inline(always)]
    fn write_lane(w: &F4, l: usize, out: &mut Self) {
        *out = w.0[l];
    }
}

impl LaneForm for bool {
    type Of4 = M4;
    #[inline(always)]
    fn gather(s: [&Self; LANES]) -> M4 {
        M4::from_bools(s.map(|x| *x))
    }
    #[inline(always)]
    fn write_lane(w: &M4, l: usize, out: &mut Self) {
        *out = w.lane(l);
    }
}

impl<T: LaneForm, const N: usize> LaneForm for [T; N] {
    type Of4 = [T::Of4; N];
    #[inline(always)]
    fn gather(s: [&Self; LANES]) -> Self::Of4 {
        std::array::from_fn(|i| T::gather(s.map(|x| &x[i])))
    }
    #[inline(always)]
    fn write_lane(w: &Self::Of4, l: usize, out: &mut Self) {
        for (w, o) in w.iter().zip(out.iter_mut()) {
            T::write_lane(w, l, o);
        }
    }
}

/// For a struct `Name<R: Real>` whose fields are `R`, `R::Mask`, arrays of them or other such
/// structs: [`LaneForm`] for `Name<f64>` (lane form `Name<F4>`), and `Default` (every field zero
/// or false) and `PartialEq` for `Name<f64>` (derives cannot bound `R::Mask`). List every field.
macro_rules! lane_memory {
    ($name:ident { $($field:ident),+ $(,)? }) => {
        impl $crate::simd::lane_form::LaneForm for $name<f64> {
            type Of4 = $name<$crate::simd::real::F4>;
            #[inline(always)]
            fn gather(s: [&Self; $crate::simd::real::LANES]) -> Self::Of4 {
                $name { $($field: $crate::simd::lane_form::LaneForm::gather(s.map(|x| &x.$field))),+ }
            }
            #[inline(always)]
            fn write_lane(w: &Self::Of4, l: usize, out: &mut Self) {
                $($crate::simd::lane_form::LaneForm::write_lane(&w.$field, l, &mut out.$field);)+
            }
        }
        impl Default for $name<f64> {
            fn default() -> Self {
                Self { $($field: Default::default()),+ }
            }
        }
        impl PartialEq for $name<f64> {
            fn eq(&self, other: &Self) -> bool {
                true $(&& self.$field == other.$field)+
            }
        }
    };
}
pub(crate) use lane_memory;
