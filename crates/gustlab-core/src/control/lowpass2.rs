//! A second-order low-pass filter with its derivative, discretised exactly (zero-order hold).
//!
//! The continuous filter is ẍ = ω²(u − x) − 2ζω·ẋ (DC gain 1, ω = 2π·cutoff, ζ = 1/√2 for
//! Butterworth). Its state (x, ẋ) holds the filtered signal and its derivative, so one filter
//! gives a smoothed signal and a smoothed rate of change with the same delay — what INDI needs
//! for the angular acceleration from the gyro and for the actuator model that must carry the same
//! delay (Smeur, Chu & de Croon 2016). For an input held over each step the update
//! (x, ẋ)ₖ₊₁ = Φ·(x, ẋ)ₖ + Γ·uₖ with Φ = e^{A·dt} and Γ = (I − Φ)·(1, 0)ᵀ is exact, at any cutoff
//! below the sampling rate (no bilinear warping, no Euler instability).

use crate::simd::real::Real;

/// The Butterworth damping ratio, 1/√2.
pub const BUTTERWORTH_DAMPING: f64 = std::f64::consts::FRAC_1_SQRT_2;

/// Exact discretisation of one second-order low-pass (module docs).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondOrderLowPass {
    /// Φ = e^{A·dt}, rows.
    pub phi: [[f64; 2]; 2],
    /// Γ = (I − Φ)·(1, 0)ᵀ.
    pub gamma: [f64; 2],
}

impl SecondOrderLowPass {
    /// The filter of cutoff `cutoff_hz` (> 0) and damping `zeta` (0 < ζ < 1) sampled every `dt_s`.
    pub fn new(cutoff_hz: f64, zeta: f64, dt_s: f64) -> Self {
        let w = 2.0 * std::f64::consts::PI * cutoff_hz;
        let sigma = zeta * w;
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let (sn, cs) = (wd * dt_s).sin_cos();
        let e = (-sigma * dt_s).exp();
        // e^{At} for A = [[0, 1], [−ω², −2ζω]] (eigenvalues −σ ± i·ω_d).
        let phi = [
            [e * (cs + sigma / wd * sn), e * sn / wd],
            [-e * w * w / wd * sn, e * (cs - sigma / wd * sn)],
        ];
        Self {
            phi,
            gamma: [1.0 - phi[0][0], -phi[1][0]],
        }
    }

    /// One step with input `u` held over it: (x, ẋ) ← Φ·(x, ẋ) + Γ·u.
    #[inline(always)]
    pub fn step<R: Real>(&self, x: &mut R, x_dot: &mut R, u: R) {
        let s = R::splat;
        let (p, g) = (&self.phi, &self.gamma);
        let nx = s(p[0][0]) * *x + s(p[0][1]) * *x_dot + s(g[0]) * u;
        let nv = s(p[1][0]) * *x + s(p[1][1]) * *x_dot + s(g[1]) * u;
        *x = nx;
        *x_dot = nv;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The continuous filter's unit-step response from rest and its derivative at t.
    fn step_response(w: f64, zeta: f64, t: f64) -> (f64, f64) {
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let e = (-zeta * w * t).exp();
        let x = 1.0 - e * ((wd * t).cos() + zeta * w / wd * (wd * t).sin());
        let v = e * w * w / wd * (wd * t).sin();
        (x, v)
    }

    #[test]
    fn the_sampled_step_response_is_the_continuous_one() {
        for (fc, dt) in [(30.0, 0.002), (5.0, 0.01), (200.0, 0.002)] {
            let f = SecondOrderLowPass::new(fc, BUTTERWORTH_DAMPING, dt);
            let (mut x, mut v) = (0.0, 0.0);
            for k in 1..=400 {
                f.step(&mut x, &mut v, 1.0);
                let (xe, ve) = step_response(2.0 * std::f64::consts::PI * fc, BUTTERWORTH_DAMPING, k as f64 * dt);
                assert!((x - xe).abs() < 1e-12, "fc {fc}, step {k}: x {x} vs {xe}");
                assert!(
                    (v - ve).abs() < 1e-9 * (1.0 + ve.abs()),
                    "fc {fc}, step {k}: ẋ {v} vs {ve}"
                );
            }
        }
    }
}
