//! The 2013 thesis's wind (§5, Algorithm 1 `SimulateWind`), reproduced per thesis frame.
//!
//! Physics (as the thesis models it): a weak, slowly varying "constant" wind plus rare, strong,
//! short positive gusts, blowing mostly horizontally along a direction that wanders by up to ±5°,
//! with the same wander tilting it out of the horizontal; the wind also rocks the vehicle with
//! small noise torques. All four signals are 1-D simplex noise generators ([`NoiseGenerator`]),
//! each started at an independent random coordinate drawn from the vehicle's wind RNG, so two
//! vehicles see different but equally distributed wind.
//!
//! Per thesis frame (period 1/`frame_rate_hz`; the sample is held between frames), with
//! `step_c = intensity_fluctuation · noise_rate_per_s / frame_rate_hz` and
//! `step_d = direction_fluctuation · noise_rate_per_s / frame_rate_hz`:
//! ```text
//! constant = Between0And1(step_c) / 2 · intensity / 2          ∈ [0, intensity/4]
//! gust     = OnlyPositive(3 · step_c) · intensity              ∈ [0, intensity]
//! total    = constant + gust                                   ∈ [0, 1.25 · intensity]
//! δ        = 5 · GenerateNext(step_d)                          ∈ [−5°, 5°]
//! τ_thesis = (Next(r₁)/250, Next(r₂)/300, Next(r₃)/250) · total,  rᵢ ~ U[0.01, 0.03] (literal)
//! ```
//! Direction. The thesis rotates (1, 0, 0) about its Y (up) axis by a = θ + δ, where 90° points to
//! its +Z, then about its X axis by δ so that the vertical component is +sin a · sin δ:
//! `d_thesis = (cos a, sin a · sin δ, sin a · cos δ)` (unit length). The thesis frame
//! (x, y-up, z) maps to ours as (x, −z, y), so
//! `d_W = (cos a, −sin a · cos δ, sin a · sin δ)`: our horizontal azimuth is ≈ −a (exactly
//! atan2(−sin a cos δ, cos a), within sin(2a)/2·(1 − cos δ) ≤ 0.11° of −a for |δ| ≤ 5°), e.g. Table 1's θ = 45° blows
//! toward −45° ± 5°. Torques map the same way: `τ_W = (τx, −τz, τy)`.
//!
//! Output. Thesis fidelity: `force_W = d_W · total` (N), `torque_W = τ_W` (N·m), no air velocity.
//! Physical fidelity: `v_wind_W = d_W · total · speed_per_intensity_mps` (m/s), no force/torque.

use rand_core::Rng;
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use super::simplex::{NoiseGenerator, PERIOD};
use super::WindSample;
use crate::config::Fidelity;
use crate::math::Vec3;

/// Uniform f64 in [0, 1) from the top 53 bits of one RNG draw.
#[inline]
pub(crate) fn uniform01(rng: &mut Pcg64Mcg) -> f64 {
    (rng.next_u64() >> 11) as f64 * (1.0 / 9_007_199_254_740_992.0)
}

/// At most this many missed thesis frames are replayed in one `advance` (larger time jumps skip
/// the remaining frames instead of looping unboundedly).
const MAX_CATCH_UP_FRAMES: u32 = 1000;

/// Frame times within this many seconds after `t_s` count as reached (absorbs t = n·dt rounding).
const FRAME_TIME_TOL_S: f64 = 1e-9;

/// Immutable parameters of one thesis component.
#[derive(Clone, Debug)]
pub struct ThesisWind {
    /// Thesis wind direction θ, degrees (thesis convention; our azimuth ≈ −θ).
    pub direction_deg: f64,
    /// Thesis wind intensity (force scale, N, in thesis fidelity).
    pub intensity: f64,
    /// Noise step per frame of the constant wind, `step_c` (the gust uses 3·step_c).
    pub step_intensity: f64,
    /// Noise step per frame of the direction fluctuation, `step_d`.
    pub step_direction: f64,
    /// Physical fidelity: air speed per unit of intensity, m/s.
    pub speed_per_intensity_mps: f64,
    /// Thesis frame rate, Hz.
    pub frame_rate_hz: f64,
    /// 1/`frame_rate_hz`, s.
    pub frame_period_s: f64,
    /// Which output the component produces.
    pub fidelity: Fidelity,
}

/// The thesis terms of the current frame (for diagnostics and tests).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct ThesisTerms {
    /// `constantWind` after scaling, in intensity units, ∈ [0, intensity/4].
    pub constant: f64,
    /// `windGust`, in intensity units, ∈ [0, intensity].
    pub gust: f64,
    /// `totalWindIntensity` = constant + gust.
    pub total: f64,
    /// `windDirectionChange` δ, degrees, ∈ [−5, 5].
    pub direction_change_deg: f64,
    /// Unit wind direction, world frame.
    pub dir_W: [f64; 3],
    /// Disturbance torque (already scaled by `total`), world frame, N·m.
    pub torque_W: [f64; 3],
}

/// Per-vehicle state of one thesis component.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct ThesisState {
    /// `sngConstantWind`.
    pub constant: NoiseGenerator,
    /// `sngWindGust`.
    pub gust: NoiseGenerator,
    /// `sngWindDirectionFluctuation`.
    pub direction: NoiseGenerator,
    /// `sngAttitudeDisturbances` (called three times per frame).
    pub attitude: NoiseGenerator,
    /// Index of the next thesis frame to compute (frame k starts at t = k / frame_rate_hz).
    pub next_frame: u64,
    /// The terms of the last computed frame (held until the next frame).
    pub terms: ThesisTerms,
}

impl ThesisWind {
    /// Draw the four independent start coordinates, uniform over one noise period.
    pub fn init_state(&self, rng: &mut Pcg64Mcg) -> ThesisState {
        let mut start = || NoiseGenerator::new(uniform01(rng) * PERIOD);
        ThesisState {
            constant: start(),
            gust: start(),
            direction: start(),
            attitude: start(),
            next_frame: 0,
            terms: ThesisTerms::default(),
        }
    }

    /// Compute any thesis frames whose start time has been reached, then return the held sample.
    #[inline]
    pub fn advance(&self, s: &mut ThesisState, rng: &mut Pcg64Mcg, t_s: f64) -> WindSample {
        self.catch_up(s, rng, t_s);
        self.sample(&s.terms)
    }

    /// [`Self::advance`]'s air velocity only (world, m/s; zero in thesis fidelity), for the lane
    /// path, which needs nothing else of the sample.
    #[inline]
    pub fn advance_air(&self, s: &mut ThesisState, rng: &mut Pcg64Mcg, t_s: f64) -> Vec3 {
        self.catch_up(s, rng, t_s);
        match self.fidelity {
            Fidelity::Physical => Self::air_velocity(&s.terms, self.speed_per_intensity_mps),
            Fidelity::Thesis => Vec3::zeros(),
        }
    }

    /// Compute any thesis frames whose start time has been reached.
    #[inline(always)]
    fn catch_up(&self, s: &mut ThesisState, rng: &mut Pcg64Mcg, t_s: f64) {
        let mut n = 0;
        // Frame k starts at k/frame_rate (as a product with the period: the tolerance covers its rounding).
        while (s.next_frame as f64) * self.frame_period_s <= t_s + FRAME_TIME_TOL_S {
            if n == MAX_CATCH_UP_FRAMES {
                // Skip the rest of a huge time jump; resume at the frame after t_s.
                let k = ((t_s + FRAME_TIME_TOL_S) * self.frame_rate_hz).floor();
                s.next_frame = if k.is_finite() && k >= 0.0 {
                    k as u64 + 1
                } else {
                    s.next_frame + 1
                };
                break;
            }
            self.frame(s, rng);
            s.next_frame += 1;
            n += 1;
        }
    }

    /// Physical fidelity's air velocity of the frame `t`, m/s: d_W · total · speed per intensity.
    #[inline(always)]
    fn air_velocity(t: &ThesisTerms, speed_per_intensity_mps: f64) -> Vec3 {
        Vec3::new(t.dir_W[0], t.dir_W[1], t.dir_W[2]) * (t.total * speed_per_intensity_mps)
    }

    /// One pass of Algorithm 1.
    #[inline(never)]
    fn frame(&self, s: &mut ThesisState, rng: &mut Pcg64Mcg) {
        let i = self.intensity;
        let constant = s.constant.next_between_0_and_1(self.step_intensity) / 2.0 * (i / 2.0);
        let gust = s.gust.next_only_positive(3.0 * self.step_intensity) * i;
        let total = constant + gust;
        let delta_deg = 5.0 * s.direction.next(self.step_direction);
        // Literal thesis: rand(0.01, 0.03) noise steps, not scaled by the frame rate.
        let tx = s.attitude.next(0.01 + 0.02 * uniform01(rng)) / 250.0;
        let ty = s.attitude.next(0.01 + 0.02 * uniform01(rng)) / 300.0;
        let tz = s.attitude.next(0.01 + 0.02 * uniform01(rng)) / 250.0;

        let a = (self.direction_deg + delta_deg).to_radians();
        let d = delta_deg.to_radians();
        // d_thesis = (cos a, sin a sin δ, sin a cos δ)  →  ours (x, −z, y).
        let dir_W = [a.cos(), -a.sin() * d.cos(), a.sin() * d.sin()];
        let torque_W = [tx * total, -tz * total, ty * total];
        s.terms = ThesisTerms {
            constant,
            gust,
            total,
            direction_change_deg: delta_deg,
            dir_W,
            torque_W,
        };
    }

    fn sample(&self, t: &ThesisTerms) -> WindSample {
        let dir = Vec3::new(t.dir_W[0], t.dir_W[1], t.dir_W[2]);
        match self.fidelity {
            Fidelity::Thesis => WindSample {
                v_wind_W: Vec3::zeros(),
                force_W: dir * t.total,
                torque_W: Vec3::new(t.torque_W[0], t.torque_W[1], t.torque_W[2]),
            },
            Fidelity::Physical => WindSample {
                v_wind_W: Self::air_velocity(t, self.speed_per_intensity_mps),
                force_W: Vec3::zeros(),
                torque_W: Vec3::zeros(),
            },
        }
    }
}
