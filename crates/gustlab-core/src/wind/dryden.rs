//! Dryden turbulence, MIL-F-8785C §3.7.2 low-altitude model (below 1000 ft).
//!
//! Physics. Atmospheric turbulence is a random velocity field frozen in the air mass (Taylor's
//! hypothesis): a vehicle moving through it at airspeed V sees a spatial correlation length L as
//! a time scale T = L/V. Dryden fits the measured spectra with rational forms; with
//! Ω = ω/V and one-sided spectra (∫₀^∞ Φ dΩ = σ²):
//! ```text
//! Φ_u(Ω) = σ_u² · 2L_u/π · 1 / (1 + (L_u Ω)²)                     R_u(τ) = σ_u² e^{−Vτ/L_u}
//! Φ_v(Ω) = σ_v² · L_v/π · (1 + 3(L_v Ω)²) / (1 + (L_v Ω)²)²       R_v(τ) = σ_v² (1 − Vτ/(2L_v)) e^{−Vτ/L_v}
//! ```
//! and w like v with L_w, σ_w. These are the spectra of unit white noise through
//! H_u(s) = σ_u √(2L_u/(πV)) / (1 + (L_u/V) s) and
//! H_v(s) = σ_v √(L_v/(πV)) (1 + √3 (L_v/V) s) / (1 + (L_v/V) s)² — the MIL-F-8785C form with
//! L_v = L_u (we use this form, not the MIL-HDBK-1797 rewrite with 2L_v, 2L_w and halved scales,
//! which is the same process).
//!
//! Low-altitude scales and intensities (MIL-F-8785C / MIL-HDBK-1797), h in feet:
//! L_w = h, L_u = L_v = h / (0.177 + 0.000823 h)^1.2, σ_w = 0.1 W₂₀,
//! σ_u = σ_v = σ_w / (0.177 + 0.000823 h)^0.4, with W₂₀ the wind speed at 20 ft. The formulas are
//! evaluated with h in feet (h_ft = h_m / 0.3048); the lengths are converted to metres and the
//! ratio σ/W₂₀ is unit-free, so σ comes out in m/s from W₂₀ in m/s. h is clamped to
//! [10 ft, 1000 ft] (below 10 ft L_w → 0; above 1000 ft the medium-altitude model applies, where
//! these formulas meet it continuously: L_u = L_w = 1000 ft, σ_u = σ_w). A non-finite altitude
//! counts as 10 ft.
//!
//! Discretisation (exact for any dt, for V and h held over the step). Each axis is a linear
//! Gauss–Markov state x with continuous dynamics dx = A x dt + B dW; its stationary covariance
//! P satisfies P = A_d P A_dᵀ + Q_d with A_d = e^{A dt}, so the exact discrete process noise is
//! Q_d = P − A_d P A_dᵀ. In the coordinates chosen here P does not depend on the time scale, so
//! a changing V (or h) never changes the stationary variance.
//! * u: x ~ N(0, 1), x ← φ x + √(1 − φ²) n, φ = e^{−V dt/L_u}; u = σ_u x.
//! * v, w: two identical first-order lags in cascade, x₁' = a(n − x₁), x₂' = a(x₁ − x₂), a = V/L;
//!   output y = σ (√3 x₁ + (1 − √3) x₂) = σ (1 + √3 s/a)/(1 + s/a)² · n, and with the noise
//!   intensity normalised, P = [[1/2, 1/4], [1/4, 1/4]] and Var y = σ². A_d = e^{−h}[[1, 0], [h, 1]],
//!   h = a dt; Q_d is written out in closed form and Cholesky-factored (negative round-off
//!   clamped to 0).
//!
//! Each step draws five independent standard normals (u: 1, v: 2, w: 2) from the vehicle's wind
//! RNG; the states start from their stationary distribution (three more draws each for v and w,
//! one for u), so there is no warm-up transient.
//!
//! Update rate. The engine updates the filters every `k` physics steps (`WindModel`'s
//! `dryden_update_steps`, from `simulation.wind_update_hz`; default the control rate):
//! [`DrydenWind::advance_held`] samples at the update step, advances the states over `k·dt` with
//! the exact discretisation above, and holds the sample for the `k` steps. A `WindModel` built
//! directly updates every step.
//!
//! Hover. As V → 0 the time scales L/V blow up. We use V = max(|v_mean − v_W|, min_airspeed_mps),
//! with v_mean the sum of the non-turbulent components' air velocity at this step: the frozen
//! field is carried past the vehicle by the mean wind and by the vehicle's own motion.
//!
//! Axes: u along the mean-wind azimuth `direction_deg` (horizontal), v horizontal 90° to its left
//! (CCW), w up; the output is u e_u + v e_v + w e_z in the world frame.

use std::f64::consts::FRAC_1_SQRT_2;

use rand_distr::{Distribution, StandardNormal};
use rand_pcg::Pcg64Mcg;
use serde::{Deserialize, Serialize};

use crate::math::Vec3;
use crate::simd::real::{avx2_available, Mask, Real, F4, LANES};
use crate::simd::Kernel;

/// One foot, m.
pub const FT_M: f64 = 0.3048;
/// Altitude clamp of the low-altitude model, ft.
pub const H_MIN_FT: f64 = 10.0;
/// Altitude clamp of the low-altitude model, ft.
pub const H_MAX_FT: f64 = 1000.0;

const SQRT_3: f64 = 1.732_050_807_568_877_2;

/// Scale lengths (m) and intensities (m/s) at one altitude.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DrydenScales {
    /// Longitudinal scale length L_u, m.
    pub L_u_m: f64,
    /// Lateral scale length L_v (= L_u), m.
    pub L_v_m: f64,
    /// Vertical scale length L_w, m.
    pub L_w_m: f64,
    /// Longitudinal intensity σ_u, m/s.
    pub sigma_u_mps: f64,
    /// Lateral intensity σ_v (= σ_u), m/s.
    pub sigma_v_mps: f64,
    /// Vertical intensity σ_w, m/s.
    pub sigma_w_mps: f64,
}

/// Immutable parameters of one Dryden component.
#[derive(Clone, Debug)]
pub struct DrydenWind {
    /// Wind speed at 20 ft, W₂₀, m/s.
    pub wind_speed_20ft_mps: f64,
    /// Unit u axis (mean-wind azimuth, horizontal), world frame.
    pub e_u_W: Vec3,
    /// Unit v axis (horizontal, 90° CCW of u), world frame.
    pub e_v_W: Vec3,
    /// Fixed altitude for the scales, m; `None` = the vehicle's altitude p_W.z.
    pub altitude_m: Option<f64>,
    /// Lowest airspeed used to turn lengths into time scales, m/s (> 0).
    pub min_airspeed_mps: f64,
}

/// Per-vehicle Dryden filter states (dimensionless, unit stationary output variance).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DrydenState {
    /// u filter state, stationary N(0, 1).
    pub x_u: f64,
    /// v filter states (x₁, x₂), stationary N(0, [[1/2, 1/4], [1/4, 1/4]]).
    pub x_v: [f64; 2],
    /// w filter states (x₁, x₂), same stationary law as v.
    pub x_w: [f64; 2],
    /// Turbulence velocity of the last update, held between updates, world, m/s.
    #[serde(default)]
    pub held_v_W: Vec3,
    /// Physics steps left before the next update (0 = update at this step).
    #[serde(default)]
    pub steps_to_update: u64,
}

#[inline]
fn normal(rng: &mut Pcg64Mcg) -> f64 {
    StandardNormal.sample(rng)
}

/// A draw from the stationary law of the second-order filter state.
fn stationary_pair(rng: &mut Pcg64Mcg) -> [f64; 2] {
    let (n1, n2) = (normal(rng), normal(rng));
    // Cholesky of [[1/2, 1/4], [1/4, 1/4]] = [[1/√2, 0], [1/(2√2), 1/(2√2)]].
    let c = 0.5 * FRAC_1_SQRT_2;
    [FRAC_1_SQRT_2 * n1, c * n1 + c * n2]
}

/// Exact step of the second-order filter `x` over h = V dt / L (dimensionless, > 0), given
/// e = e^{−h}, om = 1 − e^{−2h} and the two standard normals `n` of the step; per lane.
#[inline(always)]
fn step_pair<R: Real>(x: &mut [R; 2], h: R, e: R, om: R, n: [R; 2]) {
    let s = R::splat;
    let e2 = e * e;
    let q11 = s(0.5) * om;
    let q12 = s(0.25) * om - s(0.5) * e2 * h;
    let q22 = s(0.25) * om - s(0.5) * e2 * h * (s(1.0) + h);
    let l11 = q11.sqrt();
    let l21 = R::select(l11.gt(s(0.0)), q12 / l11, s(0.0));
    let l22 = (q22 - l21 * l21).max(s(0.0)).sqrt();
    let x1 = e * x[0];
    let x2 = e * (h * x[0] + x[1]);
    x[0] = x1 + l11 * n[0];
    x[1] = x2 + l21 * n[0] + l22 * n[1];
}

/// (e^{−h}, 1 − e^{−2h}), the latter accurate for small h. For h ≤ 1/4 (always, in practice:
/// h = V·dt/L ~ 1e-3) from one `expm1`, m = e^{−h} − 1: e^{−h} = 1 + m and
/// 1 − e^{−2h} = (1 − e^{−h})(1 + e^{−h}) = −m·(2 + m), without cancellation (1 + m ≥ 0.77), one libm
/// call instead of an `exp` and an `expm1`; for larger h as `exp` and `expm1`.
#[inline]
fn decay(h: f64) -> (f64, f64) {
    if (0.0..=EXPM1_SERIES_MAX).contains(&h) {
        let m = expm1_small(-h);
        (1.0 + m, -m * (2.0 + m))
    } else if h <= 0.25 {
        let m = (-h).exp_m1();
        (1.0 + m, -m * (2.0 + m))
    } else {
        ((-h).exp(), -(-2.0 * h).exp_m1())
    }
}

/// [`decay`] per lane: the series (the common case) 4-wide when every lane is in its range, else
/// lane by lane.
#[inline(always)]
fn decay_of<R: Real>(h: R) -> (R, R) {
    let s = R::splat;
    if (h.ge(s(0.0)) & h.le(s(EXPM1_SERIES_MAX))).all() {
        let m = expm1_small(-h);
        (s(1.0) + m, -m * (s(2.0) + m))
    } else {
        (h.map(|h| decay(h).0), h.map(|h| decay(h).1))
    }
}

/// Largest |x| of [`expm1_small`].
const EXPM1_SERIES_MAX: f64 = 1.0 / 64.0;

/// e^x − 1 for |x| ≤ 1/64 by its Taylor series to x⁸ (the first omitted term is below 1e-17·|x|),
/// x + x²·(1/2 + x/6 + …): the common case (h = V·Δt/L ≈ 1e-4 … 1e-2 for multicopter speeds and
/// update rates), cheaper than libm's `expm1` and the same bits on every CPU.
#[inline(always)]
fn expm1_small<R: Real>(x: R) -> R {
    // 1/k! for k = 2..=8.
    const C: [f64; 7] = [
        1.0 / 2.0,
        1.0 / 6.0,
        1.0 / 24.0,
        1.0 / 120.0,
        1.0 / 720.0,
        1.0 / 5040.0,
        1.0 / 40320.0,
    ];
    let mut p = R::splat(C[6]);
    for c in C[..6].iter().rev() {
        p = R::splat(*c) + x * p;
    }
    x + (x * x) * p
}

/// Least-squares (Chebyshev) fit of k^0.4 on [0.18, 1], degree 5, ascending powers: relative
/// error ≤ 9.2e-4, the start of [`pow_0_4_of`]'s Halley steps.
const POW_0_4_START: [f64; 6] = [
    0.248_854_015_342_596_44,
    1.830_322_303_000_018,
    -2.828_880_864_403_461,
    3.371_067_662_683_837_6,
    -2.230_463_694_900_528,
    0.609_324_401_309_765_6,
];

/// k^0.4 for k ∈ [0.18, 1] (the Dryden scale factor's range), per lane, from + − × ÷ only (the
/// same bits on every CPU and in every lane, and 4-wide, unlike libm's `pow`): y⁵ = a = k² solved
/// by two Halley steps y ← y·(2y⁵ + 3a)/(3y⁵ + 2a) (cubic convergence: relative error 9e-4 from
/// [`POW_0_4_START`] → 1e-9 → below rounding); within 2 ulp of `powf` (tested).
#[inline(always)]
fn pow_0_4_of<R: Real>(k: R) -> R {
    let s = R::splat;
    let c = POW_0_4_START;
    let mut y = s(c[5]);
    for &ci in c[..5].iter().rev() {
        y = s(ci) + k * y;
    }
    let a = k * k;
    for _ in 0..2 {
        let y2 = y * y;
        let y5 = y2 * y2 * y;
        y = y * (s(2.0) * y5 + s(3.0) * a) / (s(3.0) * y5 + s(2.0) * a);
    }
    y
}

/// Output of the second-order filter for unit σ.
#[inline(always)]
fn out_pair<R: Real>(x: &[R; 2]) -> R {
    R::splat(SQRT_3) * x[0] + R::splat(1.0 - SQRT_3) * x[1]
}

/// The filter states of one Dryden component for one vehicle (`f64`) or a lane group (`F4`).
#[derive(Clone, Copy, Debug)]
#[repr(C)]
pub struct FiltersOf<R> {
    pub x_u: R,
    pub x_v: [R; 2],
    pub x_w: [R; 2],
}

impl DrydenWind {
    /// Scales and intensities at altitude `h_m` (m; clamped to [10, 1000] ft, NaN → 10 ft).
    pub fn scales(&self, h_m: f64) -> DrydenScales {
        // The update's inverse lengths (`inverse_scales_of`), as lengths.
        let (inv_L_u, inv_L_w, sigma_u) = self.inverse_scales_of(h_m);
        let (L_u_m, L_w_m) = (1.0 / inv_L_u, 1.0 / inv_L_w);
        let sigma_w = 0.1 * self.wind_speed_20ft_mps;
        DrydenScales {
            L_u_m,
            L_v_m: L_u_m,
            L_w_m,
            sigma_u_mps: sigma_u,
            sigma_v_mps: sigma_u,
            sigma_w_mps: sigma_w,
        }
    }

    /// (h_ft, k, k^0.4) at altitude `h_m` (m): the altitude in feet clamped to [10, 1000] (NaN →
    /// 10) and the low-altitude factor k = 0.177 + 0.000823·h_ft, per lane. Then
    /// L_u = L_v = h_ft/k^1.2 ft, L_w = h_ft ft, σ_u = σ_v = 0.1·W₂₀/k^0.4, σ_w = 0.1·W₂₀.
    #[inline(always)]
    fn scale_factors_of<R: Real>(h_m: R) -> (R, R, R) {
        let s = R::splat;
        // max/min rather than clamp: f64::max maps NaN to the lower bound instead of propagating.
        let h_ft = (h_m / s(FT_M)).max(s(H_MIN_FT)).min(s(H_MAX_FT));
        let k = s(0.177) + s(0.000823) * h_ft;
        // k ∈ [0.185, 1] for h in [10, 1000] ft.
        (h_ft, k, pow_0_4_of(k))
    }

    /// (1/L_u = 1/L_v (1/m), 1/L_w (1/m), σ_u = σ_v (m/s)) at altitude `h_m` (m), per lane (one
    /// division for both lengths: 1/L_w = 1/(h_ft·ft), 1/L_u = k·√(k^0.4)/L_w, k^1.2 = k·√(k^0.4)).
    #[inline(always)]
    fn inverse_scales_of<R: Real>(&self, h_m: R) -> (R, R, R) {
        let s = R::splat;
        let (h_ft, k, k_04) = Self::scale_factors_of(h_m);
        let inv_L_w = s(1.0) / (h_ft * s(FT_M));
        let inv_L_u = k * k_04.sqrt() * inv_L_w;
        let sigma_u = s(0.1 * self.wind_speed_20ft_mps) / k_04;
        (inv_L_u, inv_L_w, sigma_u)
    }

    /// Filter states drawn from their stationary distribution.
    pub fn init_state(&self, rng: &mut Pcg64Mcg) -> DrydenState {
        let x_u = normal(rng);
        let x_v = stationary_pair(rng);
        let x_w = stationary_pair(rng);
        DrydenState {
            x_u,
            x_v,
            x_w,
            held_v_W: Vec3::zeros(),
            steps_to_update: 0,
        }
    }

    /// The turbulence for one physics step of `dt_s` with updates every `every` steps: at an
    /// update step, [`Self::advance`] over `every · dt_s` (sample now, propagate over the whole
    /// interval) and hold the sample; in between, the held sample. `every` = 1 is `advance`.
    #[inline]
    pub fn advance_held(
        &self,
        s: &mut DrydenState,
        rng: &mut Pcg64Mcg,
        dt_s: f64,
        every: u64,
        p_W: &Vec3,
        v_rel_W: &Vec3,
    ) -> Vec3 {
        if s.steps_to_update == 0 {
            s.held_v_W = self.advance(s, rng, dt_s * every as f64, p_W, v_rel_W);
            s.steps_to_update = every.max(1) - 1;
        } else {
            s.steps_to_update -= 1;
        }
        s.held_v_W
    }

    /// Turbulence air velocity for this step (world frame, m/s), then propagate the states by
    /// `dt_s`. `v_rel_W` = v_mean − v_W (m/s, world), whose norm is the airspeed V.
    pub fn advance(&self, s: &mut DrydenState, rng: &mut Pcg64Mcg, dt_s: f64, p_W: &Vec3, v_rel_W: &Vec3) -> Vec3 {
        let normals = Self::propagates(dt_s).then(|| Self::draw_normals(rng));
        let mut f = FiltersOf {
            x_u: s.x_u,
            x_v: s.x_v,
            x_w: s.x_w,
        };
        let h_m = self.altitude_m.unwrap_or(p_W.z);
        let [x, y, z] = self.update_of(&mut f, h_m, [v_rel_W.x, v_rel_W.y, v_rel_W.z], dt_s, normals);
        (s.x_u, s.x_v, s.x_w) = (f.x_u, f.x_v, f.x_w);
        Vec3::new(x, y, z)
    }

    /// Whether an update over `dt_s` propagates the states (and draws its five normals).
    #[inline]
    pub fn propagates(dt_s: f64) -> bool {
        dt_s > 0.0 && dt_s.is_finite()
    }

    /// [`Self::advance`] per lane: the turbulence (world, m/s) from the filter states `f` at
    /// altitude `h_m` (m; the component's fixed altitude is the caller's choice), then, when
    /// `normals` (the update's standard normals u, v₁, v₂, w₁, w₂; `None` when not
    /// [`Self::propagates`]) are given, `f` propagated over `dt_s` at the airspeed |`v_rel_W`|.
    /// One code for one vehicle (`f64`) and for a lane group ([`crate::simd::real::F4`]): the same
    /// operations per lane, so the same bits.
    #[inline(always)]
    pub fn update_of<R: Real>(
        &self,
        f: &mut FiltersOf<R>,
        h_m: R,
        v_rel_W: [R; 3],
        dt_s: f64,
        normals: Option<[R; 5]>,
    ) -> [R; 3] {
        let s = R::splat;
        let (inv_L_u, inv_L_w, sigma_u) = self.inverse_scales_of(h_m);
        let u = sigma_u * f.x_u;
        let v = sigma_u * out_pair(&f.x_v);
        let w = s(0.1 * self.wind_speed_20ft_mps) * out_pair(&f.x_w);
        // e_u·u + e_v·v + (0, 0, w), component by component as nalgebra adds the vectors.
        let (e_u, e_v) = (&self.e_u_W, &self.e_v_W);
        let out = [
            (s(e_u.x) * u + s(e_v.x) * v) + s(0.0),
            (s(e_u.y) * u + s(e_v.y) * v) + s(0.0),
            (s(e_u.z) * u + s(e_v.z) * v) + w,
        ];

        if let Some(n) = normals {
            // |v_rel| as nalgebra's norm ((x² + y²) + z²); NaN → min airspeed.
            let [a, b, c] = v_rel_W;
            let V = ((a * a + b * b) + c * c).sqrt().max(s(self.min_airspeed_mps));
            let h_u = V * s(dt_s) * inv_L_u;
            let (phi, om_u) = decay_of(h_u);
            let g = om_u.sqrt(); // √(1 − φ²)
            f.x_u = phi * f.x_u + g * n[0];
            // L_v = L_u: the v filter has the same h, so it reuses e^{−h} and 1 − e^{−2h}.
            step_pair(&mut f.x_v, h_u, phi, om_u, [n[1], n[2]]);
            let h_w = V * s(dt_s) * inv_L_w;
            let (e_w, om_w) = decay_of(h_w);
            step_pair(&mut f.x_w, h_w, e_w, om_w, [n[3], n[4]]);
        }
        out
    }

    /// Draw the five standard normals of one update (u, v₁, v₂, w₁, w₂) from `rng`.
    #[inline]
    pub fn draw_normals(rng: &mut Pcg64Mcg) -> [f64; 5] {
        std::array::from_fn(|_| normal(rng))
    }

    /// The update of the lanes of a group marked `due` (a state whose `steps_to_update` is 0),
    /// as [`Self::advance_held`] does it for each: sample at its position `p_W` with the airspeed
    /// |`v_rel_W`|, propagate over `interval_s` (= `every` physics steps), hold the sample for
    /// `every` steps; returns the samples (lanes not due: copies of a due lane). 4-wide; lanes
    /// not due carry copies of a due lane and are discarded.
    #[allow(clippy::too_many_arguments)] // the group's lanes, their motion and the update interval
    #[inline(always)] // into the group loop (built with AVX2 there)
    pub fn update_group(
        &self,
        kernel: Kernel,
        lanes: &mut [Option<(&mut DrydenState, &mut Pcg64Mcg)>; LANES],
        due: [bool; LANES],
        p_W: &[&Vec3; LANES],
        v_rel_W: &[Vec3; LANES],
        interval_s: f64,
        every: u64,
    ) -> [F4; 3] {
        let Some(first) = (0..LANES).find(|&l| due[l] && lanes[l].is_some()) else {
            return [F4::splat(0.0); 3];
        };
        let propagates = Self::propagates(interval_s);
        let mut normals = [[0.0; 5]; LANES];
        let mut x = [FiltersOf {
            x_u: 0.0,
            x_v: [0.0; 2],
            x_w: [0.0; 2],
        }; LANES];
        for l in 0..LANES {
            if let (true, Some((s, rng))) = (due[l], &mut lanes[l]) {
                if propagates {
                    normals[l] = Self::draw_normals(rng);
                }
                x[l] = FiltersOf {
                    x_u: s.x_u,
                    x_v: s.x_v,
                    x_w: s.x_w,
                };
            }
        }
        let src: [usize; LANES] = std::array::from_fn(|l| if due[l] && lanes[l].is_some() { l } else { first });
        // The lane vector of g(source lane) (statically dispatched: a `dyn` closure per lane
        // here cost an indirect call per value).
        #[inline(always)]
        fn lane(src: &[usize; LANES], g: impl Fn(usize) -> f64) -> F4 {
            F4([g(src[0]), g(src[1]), g(src[2]), g(src[3])])
        }
        let mut f = FiltersOf {
            x_u: lane(&src, |l| x[l].x_u),
            x_v: [lane(&src, |l| x[l].x_v[0]), lane(&src, |l| x[l].x_v[1])],
            x_w: [lane(&src, |l| x[l].x_w[0]), lane(&src, |l| x[l].x_w[1])],
        };
        let h_m = match self.altitude_m {
            Some(h) => F4::splat(h),
            None => lane(&src, |l| p_W[l].z),
        };
        let v_rel = [
            lane(&src, |l| v_rel_W[l].x),
            lane(&src, |l| v_rel_W[l].y),
            lane(&src, |l| v_rel_W[l].z),
        ];
        let n = propagates.then(|| {
            let k = |k: usize| lane(&src, |l| normals[l][k]);
            [k(0), k(1), k(2), k(3), k(4)]
        });
        let out = self.update_lanes(kernel, &mut f, h_m, v_rel, interval_s, n);
        for l in 0..LANES {
            if let (true, Some((s, _))) = (due[l], &mut lanes[l]) {
                (s.x_u, s.x_v, s.x_w) = (
                    f.x_u.lane(l),
                    [f.x_v[0].lane(l), f.x_v[1].lane(l)],
                    [f.x_w[0].lane(l), f.x_w[1].lane(l)],
                );
                s.held_v_W = Vec3::new(out[0].lane(l), out[1].lane(l), out[2].lane(l));
                s.steps_to_update = every.max(1) - 1;
            }
        }
        out
    }

    /// [`Self::update_of`] for a lane group (`kernel` picks AVX2 or portable).
    #[inline(always)]
    pub(crate) fn update_lanes(
        &self,
        kernel: Kernel,
        f: &mut FiltersOf<F4>,
        h_m: F4,
        v_rel_W: [F4; 3],
        dt_s: f64,
        n: Option<[F4; 5]>,
    ) -> [F4; 3] {
        #[cfg(target_arch = "x86_64")]
        {
            if kernel == Kernel::LanesAvx2 && avx2_available() {
                // SAFETY: the CPU supports AVX2 (checked just above).
                return unsafe { update_avx2(self, f, h_m, v_rel_W, dt_s, n) };
            }
        }
        let _ = kernel;
        update_portable(self, f, h_m, v_rel_W, dt_s, n)
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2")]
unsafe fn update_avx2(
    w: &DrydenWind,
    f: &mut FiltersOf<F4>,
    h_m: F4,
    v_rel_W: [F4; 3],
    dt_s: f64,
    n: Option<[F4; 5]>,
) -> [F4; 3] {
    use crate::simd::avx4::{recast, recast_mut, Avx4};
    // SAFETY: FiltersOf is repr(C) over its lane type, the others arrays of it; F4 and Avx4 share
    // a layout.
    let (f, h, v, na): (&mut FiltersOf<Avx4>, Avx4, [Avx4; 3], Option<[Avx4; 5]>) =
        unsafe { (recast_mut(f), recast(&h_m), recast(&v_rel_W), n.map(|n| recast(&n))) };
    let out = w.update_of(f, h, v, dt_s, na);
    // SAFETY: as above.
    unsafe { recast(&out) }
}

#[inline(never)]
fn update_portable(
    w: &DrydenWind,
    f: &mut FiltersOf<F4>,
    h_m: F4,
    v_rel_W: [F4; 3],
    dt_s: f64,
    n: Option<[F4; 5]>,
) -> [F4; 3] {
    w.update_of(f, h_m, v_rel_W, dt_s, n)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn pow_0_4_matches_libm_over_the_range() {
        let mut worst: f64 = 0.0;
        for i in 0..=100_000 {
            let h_ft = H_MIN_FT + (H_MAX_FT - H_MIN_FT) * i as f64 / 100_000.0;
            let k = 0.177 + 0.000823 * h_ft;
            let (ours, libm) = (pow_0_4_of(k), k.powf(0.4));
            worst = worst.max(((ours - libm) / libm).abs());
            // Lane-wise the same bits.
            assert_eq!(pow_0_4_of(F4::splat(k)).0[3].to_bits(), ours.to_bits());
        }
        assert!(worst <= 4.0 * f64::EPSILON, "worst relative error {worst:e}");
    }

    fn model() -> DrydenWind {
        DrydenWind {
            wind_speed_20ft_mps: 10.0,
            e_u_W: Vec3::x(),
            e_v_W: Vec3::y(),
            altitude_m: None,
            min_airspeed_mps: 1.0,
        }
    }

    #[test]
    fn scales_at_1000ft_meet_medium_altitude() {
        let sc = model().scales(1000.0 * FT_M);
        assert!((sc.L_u_m - 1000.0 * FT_M).abs() < 1e-9);
        assert!((sc.sigma_u_mps - sc.sigma_w_mps).abs() < 1e-12);
        assert!((sc.sigma_w_mps - 1.0).abs() < 1e-12);
    }

    #[test]
    fn expm1_series_within_an_ulp_of_libm() {
        for i in -10_000..=10_000 {
            let x = i as f64 / 10_000.0 * EXPM1_SERIES_MAX;
            let (got, want) = (expm1_small(x), x.exp_m1());
            assert!(
                (got - want).abs() <= 1.5 * f64::EPSILON * want.abs(),
                "x={x}: {got} vs {want}"
            );
        }
        assert_eq!(expm1_small(0.0), 0.0);
    }

    #[test]
    fn decay_from_one_expm1_matches_exp_and_expm1() {
        for &h in &[
            1e-9_f64,
            1e-6,
            2e-4,
            1e-2,
            1.0 / 64.0,
            0.02,
            0.1,
            0.25,
            0.3,
            1.0,
            5.0,
            40.0,
        ] {
            let (e, om) = decay(h);
            let (e0, om0) = ((-h).exp(), -(-2.0 * h).exp_m1());
            assert!((e - e0).abs() <= 2.0 * f64::EPSILON * e0, "h={h}: {e} vs {e0}");
            assert!((om - om0).abs() <= 4.0 * f64::EPSILON * om0, "h={h}: {om} vs {om0}");
        }
    }

    #[test]
    fn decay_per_lane_is_decay_of_each_lane() {
        // The lane form takes the series only where every lane is in its range; a group with one
        // lane out of it (or a NaN) goes lane by lane. Either way each lane is `decay` exactly.
        let hs = [0.0, 1e-4, 1.0 / 64.0, 0.017, 0.2, 3.0, f64::NAN, -1e-3];
        for a in hs {
            for b in hs {
                let h = F4([a, 1e-3, b, 2e-3]);
                let (e, om) = decay_of(h);
                for l in 0..LANES {
                    let (e0, om0) = decay(h.0[l]);
                    assert_eq!(
                        (e.0[l].to_bits(), om.0[l].to_bits()),
                        (e0.to_bits(), om0.to_bits()),
                        "h = {:?}",
                        h.0
                    );
                }
                let (e1, om1) = decay_of(a);
                assert_eq!(
                    (e1.to_bits(), om1.to_bits()),
                    (decay(a).0.to_bits(), decay(a).1.to_bits())
                );
            }
        }
    }

    #[test]
    fn altitude_is_clamped_and_nan_safe() {
        let m = model();
        assert_eq!(m.scales(0.0), m.scales(H_MIN_FT * FT_M));
        assert_eq!(m.scales(f64::NAN), m.scales(H_MIN_FT * FT_M));
        assert_eq!(m.scales(1e6), m.scales(H_MAX_FT * FT_M));
    }

    #[test]
    fn second_order_process_noise_keeps_stationary_covariance() {
        // P = A_d P A_dᵀ + L Lᵀ must hold for any h.
        for &h in &[1e-6_f64, 1e-3, 0.1, 1.0, 10.0] {
            let e = (-h).exp();
            let om = -(-2.0 * h).exp_m1();
            let q11 = 0.5 * om;
            let q12 = 0.25 * om - 0.5 * e * e * h;
            let q22 = 0.25 * om - 0.5 * e * e * h * (1.0 + h);
            let (p11, p12, p22) = (0.5, 0.25, 0.25);
            let a11 = e * e * p11;
            let a12 = e * e * (h * p11 + p12);
            let a22 = e * e * (h * h * p11 + 2.0 * h * p12 + p22);
            assert!((a11 + q11 - p11).abs() < 1e-15);
            assert!((a12 + q12 - p12).abs() < 1e-15);
            assert!((a22 + q22 - p22).abs() < 1e-15, "h={h}");
            assert!(q11 * q22 - q12 * q12 >= -1e-18, "h={h}");
        }
    }
}
