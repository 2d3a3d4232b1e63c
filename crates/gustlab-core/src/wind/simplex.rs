//! One-dimensional simplex noise and the thesis's `SimplexNoiseGenerator`.
//!
//! Simplex (gradient) noise gives a pseudo-random but *continuous* signal: at every integer
//! lattice point `p` a pseudo-random gradient `g(p) ∈ {±1, …, ±8}` is chosen from Ken Perlin's
//! permutation table; the value at `x` is the sum of the two neighbouring corners' radially
//! attenuated ramps `(1 − d²)⁴ · g · d` (`d` = signed distance to the corner). The result is 0 on
//! integers, smooth in between, and repeats with period 256. This follows Stefan Gustavson's
//! public-domain `SimplexNoise1234::noise(x)` (2003–2012), in f64: its maximum magnitude is
//! 8·(3/4)⁴ = 2.53125 (at half-integers with opposite extreme gradients), and the factor 0.395
//! scales it into [−1, 1].
//!
//! The thesis (§5.2) wraps the function in a generator that remembers its coordinate
//! `currentNoiseX`; each call returns the noise at the current coordinate and *then* advances it
//! by `step`. The three variants differ only in how the value is mapped.

use serde::{Deserialize, Serialize};

/// Ken Perlin's reference permutation of 0..=255 (as used by Gustavson).
const PERM: [u8; 256] = [
    151, 160, 137, 91, 90, 15, 131, 13, 201, 95, 96, 53, 194, 233, 7, 225, 140, 36, 103, 30, 69, 142, 8, 99, 37, 240,
    21, 10, 23, 190, 6, 148, 247, 120, 234, 75, 0, 26, 197, 62, 94, 252, 219, 203, 117, 35, 11, 32, 57, 177, 33, 88,
    237, 149, 56, 87, 174, 20, 125, 136, 171, 168, 68, 175, 74, 165, 71, 134, 139, 48, 27, 166, 77, 146, 158, 231, 83,
    111, 229, 122, 60, 211, 133, 230, 220, 105, 92, 41, 55, 46, 245, 40, 244, 102, 143, 54, 65, 25, 63, 161, 1, 216,
    80, 73, 209, 76, 132, 187, 208, 89, 18, 169, 200, 196, 135, 130, 116, 188, 159, 86, 164, 100, 109, 198, 173, 186,
    3, 64, 52, 217, 226, 250, 124, 123, 5, 202, 38, 147, 118, 126, 255, 82, 85, 212, 207, 206, 59, 227, 47, 16, 58, 17,
    182, 189, 28, 42, 223, 183, 170, 213, 119, 248, 152, 2, 44, 154, 163, 70, 221, 153, 101, 155, 167, 43, 172, 9, 129,
    22, 39, 253, 19, 98, 108, 110, 79, 113, 224, 232, 178, 185, 112, 104, 218, 246, 97, 228, 251, 34, 242, 193, 238,
    210, 144, 12, 191, 179, 162, 241, 81, 51, 145, 235, 249, 14, 239, 107, 49, 192, 214, 31, 181, 199, 106, 157, 184,
    84, 204, 176, 115, 121, 50, 45, 127, 4, 150, 254, 138, 236, 205, 93, 222, 114, 67, 29, 24, 72, 243, 141, 128, 195,
    78, 66, 215, 61, 156, 180,
];

/// Period of the noise along x (the permutation table length).
pub const PERIOD: f64 = 256.0;

/// Gradient ramp of lattice corner `i` evaluated at signed distance `d`: g·d, g ∈ {±1..±8}.
#[inline]
fn grad(i: i64, d: f64) -> f64 {
    let h = PERM[(i & 0xff) as usize] & 15;
    let g = 1.0 + f64::from(h & 7);
    if h & 8 != 0 {
        -g * d
    } else {
        g * d
    }
}

/// 1-D simplex noise at `x` (dimensionless), in [−1, 1]; 0 at integers; period 256.
/// Non-finite `x` gives NaN (never panics).
#[inline]
pub fn noise(x: f64) -> f64 {
    let fl = x.floor();
    let i0 = fl as i64; // saturating cast: no panic for huge or non-finite x
    let x0 = x - fl; // distance to the left corner, [0, 1)
    let x1 = x0 - 1.0; // distance to the right corner, (−1, 0]
    let mut t0 = 1.0 - x0 * x0;
    t0 *= t0;
    let n0 = t0 * t0 * grad(i0, x0);
    let mut t1 = 1.0 - x1 * x1;
    t1 *= t1;
    let n1 = t1 * t1 * grad(i0.wrapping_add(1), x1);
    0.395 * (n0 + n1)
}

/// The thesis's `SimplexNoiseGenerator`: a noise coordinate that advances on every call.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct NoiseGenerator {
    /// `currentNoiseX`: the noise coordinate the next call evaluates (dimensionless).
    pub x: f64,
}

impl NoiseGenerator {
    /// A generator starting at noise coordinate `x0`.
    pub fn new(x0: f64) -> Self {
        Self { x: x0 }
    }

    /// `GenerateNext(step)`: noise(x) ∈ [−1, 1], then x += step.
    #[inline]
    pub fn next(&mut self, step: f64) -> f64 {
        let v = noise(self.x);
        self.x += step;
        v
    }

    /// `GenerateNext_OnlyPositive(step)`: max(noise(x), 0) ∈ [0, 1], then x += step.
    #[inline]
    pub fn next_only_positive(&mut self, step: f64) -> f64 {
        let v = self.next(step);
        if v > 0.0 {
            v
        } else {
            0.0
        }
    }

    /// `GenerateNext_Between0And1(step)`: (noise(x) + 1)/2 ∈ [0, 1], then x += step.
    #[inline]
    pub fn next_between_0_and_1(&mut self, step: f64) -> f64 {
        0.5 * (self.next(step) + 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn perm_is_a_permutation_of_0_to_255() {
        let mut seen = [false; 256];
        for &p in PERM.iter() {
            assert!(!seen[p as usize], "duplicate {p}");
            seen[p as usize] = true;
        }
    }

    #[test]
    fn noise_is_zero_on_integers_and_periodic() {
        for i in -300..300 {
            assert_eq!(noise(i as f64), 0.0);
        }
        for k in 0..1000 {
            let x = k as f64 * 0.0137;
            assert!((noise(x) - noise(x + PERIOD)).abs() < 1e-12);
        }
    }

    #[test]
    fn noise_peaks_near_but_inside_unit_bound() {
        // Corner pair with gradients +8 then −8 at x = i + 0.5 gives the analytic maximum.
        let max = (0..256 * 64).map(|k| noise(k as f64 / 64.0).abs()).fold(0.0, f64::max);
        assert!(max <= 1.0 && max > 0.9, "max |noise| = {max}");
    }

    #[test]
    fn generator_returns_current_value_then_steps() {
        let mut g = NoiseGenerator::new(3.3);
        assert_eq!(g.next(0.25), noise(3.3));
        assert_eq!(g.x, 3.55);
        let v = g.next_only_positive(0.1);
        assert_eq!(v, noise(3.55).max(0.0));
        let w = g.next_between_0_and_1(0.1);
        assert_eq!(w, 0.5 * (noise(3.65) + 1.0));
    }
}
