//! Number types and lanes: [`real::Real`] (`f64` for one vehicle, [`real::F4`] = 4 × f64 for a
//! lane group), the AVX2 lane type (`avx4`) and the engine's own arctangents ([`trig`]).

pub(crate) mod avx4;
pub mod real;
pub mod trig;
