//! A steady, uniform wind: the air moves with the same velocity everywhere, at all times.

use crate::math::Vec3;

/// Immutable parameters of a constant wind.
#[derive(Clone, Debug)]
pub struct ConstantWind {
    /// Air velocity, world frame, m/s.
    pub v_wind_W: Vec3,
}

impl ConstantWind {
    /// Air velocity, world frame, m/s (independent of time and position).
    #[inline]
    pub fn velocity(&self) -> Vec3 {
        self.v_wind_W
    }
}
