//! Discrete "1 − cosine" gust (MIL-F-8785C §3.7.4), as a function of time.
//!
//! The standard discrete gust rises smoothly from 0 to its amplitude A over the rise time
//! t_r with the half-cosine shape, so both the speed and its rate are continuous at the start:
//! ```text
//! V(t) = 0                                   t < t₀
//! V(t) = A/2 · (1 − cos(π (t − t₀) / t_r))    t₀ ≤ t ≤ t₀ + t_r
//! V(t) = A                                   t > t₀ + t_r, hold = true  (the 8785C ramp)
//! V(t) = A/2 · (1 − cos(π (t − t₀) / t_r))    t₀ + t_r < t ≤ t₀ + 2 t_r, hold = false
//! V(t) = 0                                   t > t₀ + 2 t_r, hold = false
//! ```
//! (hold = false is the full 1 − cos pulse of length 2 t_r.) The gust blows horizontally toward
//! azimuth `direction_deg` (CCW from +x). MIL-F-8785C states the shape over distance; here the
//! shape is over time (equivalently, distance at the vehicle's speed through the gust field).

use std::f64::consts::PI;

use crate::math::Vec3;

/// Immutable parameters of a 1 − cos gust.
#[derive(Clone, Debug)]
pub struct GustWind {
    /// Peak gust speed A, m/s.
    pub amplitude_mps: f64,
    /// Unit horizontal direction the gust blows toward, world frame.
    pub dir_W: Vec3,
    /// Gust start time t₀, s.
    pub start_s: f64,
    /// Rise time t_r (start to peak), s; > 0.
    pub rise_time_s: f64,
    /// Stay at the peak (true) or fall back to zero over another rise time (false).
    pub hold: bool,
}

impl GustWind {
    /// Gust speed at time `t_s` (s), m/s, ≥ 0.
    pub fn speed(&self, t_s: f64) -> f64 {
        let tau = t_s - self.start_s;
        if tau.is_nan() || tau < 0.0 {
            return 0.0; // before the start (or NaN time)
        }
        let end = if self.hold {
            self.rise_time_s
        } else {
            2.0 * self.rise_time_s
        };
        if tau <= end {
            0.5 * self.amplitude_mps * (1.0 - (PI * tau / self.rise_time_s).cos())
        } else if self.hold {
            self.amplitude_mps
        } else {
            0.0
        }
    }

    /// Air velocity at time `t_s` (s), world frame, m/s.
    #[inline]
    pub fn velocity(&self, t_s: f64) -> Vec3 {
        self.dir_W * self.speed(t_s)
    }
}
