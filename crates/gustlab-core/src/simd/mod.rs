//! Number types and lanes: [`real::Real`] (`f64` for one vehicle, [`real::F4`] = 4 × f64 for a
//! lane group), the AVX2 lane type (`avx4`) and the engine's own arctangents ([`trig`]), and
//! [`Kernel`], which instance of the kernel a batch runs. Imports nothing else of the engine.

pub(crate) mod avx4;
pub mod lane_form;
pub mod real;
pub mod trig;

/// How a batch integrates its vehicles (chosen once per model: `exec::lanes`, `Kernel::best`).
/// Every kernel gives the same bits.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kernel {
    /// One vehicle at a time (`physics::integrate::integrate`).
    Scalar,
    /// Lane groups, portable code (whatever the build's baseline instruction set vectorises to).
    LanesPortable,
    /// Lane groups, compiled for AVX2 (only chosen when the CPU has it).
    LanesAvx2,
}
