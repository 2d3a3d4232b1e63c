//! The shared dt-aware PID element of the cascaded `pid` controller.
//!
//! One update with period `dt` (s), error `e = r − y`, measurement `y`:
//!
//! ```text
//! P      = kp·e
//! I_new  = clamp(I + ki·e·dt, i_min, i_max)          (I is kept in output units)
//! ẏ_raw  = (y − y_prev)/dt          (difference the measurement, 0 on the first call)
//!        | ẏ_meas                   (or a directly measured rate of y, e.g. velocity)
//! ẏ_f   += α·(ẏ_raw − ẏ_f),   α = 1 − exp(−2π·f_c·dt)   (exact first-order low-pass)
//! D      = −kd·ẏ_f                  (derivative on the measurement: no set-point kick)
//! u      = P + I_new + D
//! conditional integration: if u > out_max and I_new > I, or u < out_min and I_new < I,
//!                          keep I (the error would drive the saturated output further)
//! out    = clamp(P + I + D, out_min, out_max)
//! ```
//!
//! Keeping `I` in output units (not ∫e) means a live change of `ki` does not make the output jump.
//! The update never panics; a non-finite intermediate (only possible from non-finite or
//! astronomically large input) resets the element and yields a finite output.

use serde::{Deserialize, Serialize};

use crate::config::PidGains;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::{Mask, Real};

/// Clamp that never panics: `lo > hi` yields `hi`, NaN yields `lo` (then `hi` if `lo` is NaN).
#[inline]
pub fn clamp(x: f64, lo: f64, hi: f64) -> f64 {
    x.max(lo).min(hi)
}

/// `x` if finite, else `fallback`.
#[inline]
pub fn finite_or(x: f64, fallback: f64) -> f64 {
    if x.is_finite() {
        x
    } else {
        fallback
    }
}

/// Fixed parameters of one update (computed by the caller from config and plant each period).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PidParams {
    pub gains: PidGains,
    /// Controller period, s (≤ 0 or non-finite: no integration, no differencing).
    pub dt_s: f64,
    /// Output limits, output units (`out_min ≤ 0 ≤ out_max` expected).
    pub out_min: f64,
    pub out_max: f64,
    /// Integrator limits, output units.
    pub i_min: f64,
    pub i_max: f64,
    /// Cut-off of the derivative low-pass, Hz.
    pub derivative_cutoff_hz: f64,
}

impl PidParams {
    /// Symmetric limits `±out_limit`, integrator `±integral_fraction·out_limit`.
    pub fn symmetric(gains: PidGains, dt_s: f64, out_limit: f64, integral_fraction: f64, cutoff_hz: f64) -> Self {
        Self::asymmetric(gains, dt_s, -out_limit, out_limit, integral_fraction, cutoff_hz)
    }

    /// Limits `[out_min, out_max]`, integrator `integral_fraction·[out_min, out_max]`.
    pub fn asymmetric(
        gains: PidGains,
        dt_s: f64,
        out_min: f64,
        out_max: f64,
        integral_fraction: f64,
        cutoff_hz: f64,
    ) -> Self {
        Self {
            gains,
            dt_s,
            out_min,
            out_max,
            i_min: integral_fraction * out_min,
            i_max: integral_fraction * out_max,
            derivative_cutoff_hz: cutoff_hz,
        }
    }

    /// Filter coefficient α = 1 − exp(−2π f_c dt) ∈ [0, 1].
    #[inline]
    pub fn alpha(&self) -> f64 {
        if self.dt_s.is_nan() || self.dt_s <= 0.0 || !self.dt_s.is_finite() {
            return 0.0;
        }
        clamp(
            1.0 - (-2.0 * std::f64::consts::PI * self.derivative_cutoff_hz * self.dt_s).exp(),
            0.0,
            1.0,
        )
    }
}

/// How the element gets the rate of its measurement.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Derivative {
    /// Difference successive values of this measurement (units of y).
    Difference(f64),
    /// A directly measured rate of the measurement (units of y per s), e.g. velocity for position.
    Rate(f64),
}

/// Memory of one PID element. Serialisable, fixed-size.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct PidState {
    /// Integral term, output units.
    pub integral: f64,
    /// Filtered measurement rate ẏ_f, units of y per s.
    pub rate_filtered: f64,
    /// Previous measurement (for `Derivative::Difference`).
    pub prev_measurement: f64,
    /// Whether `prev_measurement` holds a value.
    pub has_prev: bool,
}

/// The three terms and the output of the last update (for tests and telemetry).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct PidTerms {
    pub p: f64,
    pub i: f64,
    pub d: f64,
    pub out: f64,
}

impl PidState {
    /// One update; returns the clamped output.
    #[inline]
    pub fn update(&mut self, prm: &PidParams, error: f64, derivative: Derivative) -> f64 {
        self.update_terms(prm, error, derivative).out
    }

    /// One update with the filter coefficient `alpha` = `prm.alpha()` computed by the caller
    /// (the cascaded controller's loops share dt and cut-off, so it computes the exp once per
    /// period instead of once per loop); returns the clamped output.
    #[inline]
    pub fn update_with_alpha(&mut self, prm: &PidParams, alpha: f64, error: f64, derivative: Derivative) -> f64 {
        self.update_terms_with_alpha(prm, alpha, error, derivative).out
    }

    /// One update; returns every term.
    #[inline]
    pub fn update_terms(&mut self, prm: &PidParams, error: f64, derivative: Derivative) -> PidTerms {
        self.update_terms_with_alpha(prm, prm.alpha(), error, derivative)
    }

    #[inline]
    fn update_terms_with_alpha(&mut self, prm: &PidParams, alpha: f64, error: f64, derivative: Derivative) -> PidTerms {
        let mut mem = PidMem::<f64>::from(*self);
        let d = match derivative {
            Derivative::Rate(r) => DerivativeOf::Rate(r),
            Derivative::Difference(y) => DerivativeOf::Difference(y),
        };
        let t = mem.update(prm, prm.gains.ki, alpha, error, d);
        *self = mem.into();
        PidTerms {
            p: t.p,
            i: t.i,
            d: t.d,
            out: t.out,
        }
    }
}

/// [`PidState`] for one vehicle (`R = f64`) or a lane group (`R = F4`).
/// Serialisable as [`PidState`] (the same fields); `Default`, `PartialEq` and the lane form from
/// [`lane_memory!`].
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(bound(
    serialize = "R: Serialize, R::Mask: Serialize",
    deserialize = "R: Deserialize<'de>, R::Mask: Deserialize<'de>"
))]
#[repr(C)]
pub struct PidMem<R: Real> {
    pub integral: R,
    pub rate_filtered: R,
    pub prev_measurement: R,
    pub has_prev: R::Mask,
}

lane_memory!(PidMem {
    integral,
    rate_filtered,
    prev_measurement,
    has_prev
});

impl From<PidState> for PidMem<f64> {
    #[inline(always)]
    fn from(s: PidState) -> Self {
        Self {
            integral: s.integral,
            rate_filtered: s.rate_filtered,
            prev_measurement: s.prev_measurement,
            has_prev: s.has_prev,
        }
    }
}

impl From<PidMem<f64>> for PidState {
    #[inline(always)]
    fn from(m: PidMem<f64>) -> Self {
        Self {
            integral: m.integral,
            rate_filtered: m.rate_filtered,
            prev_measurement: m.prev_measurement,
            has_prev: m.has_prev,
        }
    }
}

/// [`Derivative`] with values of type `R`.
#[derive(Clone, Copy, Debug)]
pub enum DerivativeOf<R> {
    Difference(R),
    Rate(R),
}

/// [`PidTerms`] with values of type `R`.
#[derive(Clone, Copy, Debug)]
pub struct TermsOf<R> {
    pub p: R,
    pub i: R,
    pub d: R,
    pub out: R,
}

impl<R: Real> PidMem<R> {
    /// One update (the equations of the module doc), every lane at once; `ki` per lane (the
    /// callers' leash sets it to 0 where it holds the integrator), the rest of `prm.gains` and the
    /// limits shared. `prm.gains.ki` is not used.
    #[inline(always)]
    pub fn update(&mut self, prm: &PidParams, ki: R, alpha: f64, error: R, derivative: DerivativeOf<R>) -> TermsOf<R> {
        let g = &prm.gains;
        let s = R::splat;
        let dt_ok = prm.dt_s > 0.0 && prm.dt_s.is_finite();
        let dt = if dt_ok { prm.dt_s } else { 0.0 };

        // Measurement rate.
        let raw_rate = match derivative {
            DerivativeOf::Rate(r) => r,
            DerivativeOf::Difference(y) => {
                // × 1/dt (one reciprocal per update, shared by the lanes) rather than ÷ dt.
                let r = if dt_ok {
                    R::select(self.has_prev, (y - self.prev_measurement) * s(1.0 / dt), s(0.0))
                } else {
                    s(0.0)
                };
                self.prev_measurement = y;
                self.has_prev = R::Mask::splat(true);
                r
            }
        };
        self.rate_filtered = self.rate_filtered + s(alpha) * (raw_rate - self.rate_filtered);

        let p = s(g.kp) * error;
        let d = s(-g.kd) * self.rate_filtered;
        let i_old = self.integral;
        let i_new = (i_old + ki * error * s(dt)).clamp_to(prm.i_min, prm.i_max);
        let u = p + i_new + d;
        let winding = (u.gt(s(prm.out_max)) & i_new.gt(i_old)) | (u.lt(s(prm.out_min)) & i_new.lt(i_old));
        self.integral = R::select(winding, i_old, i_new);
        let out = (p + self.integral + d).clamp_to(prm.out_min, prm.out_max);
        let mut terms = TermsOf {
            p,
            i: self.integral,
            d,
            out,
        };

        let ok = out.is_finite()
            & self.integral.is_finite()
            & self.rate_filtered.is_finite()
            & self.prev_measurement.is_finite();
        if !ok.all() {
            self.reset_lanes(ok, prm, &mut terms);
        }
        terms
    }

    /// Only from non-finite or astronomically large input: reset the lanes not `ok`.
    #[cold]
    #[inline(never)]
    fn reset_lanes(&mut self, ok: R::Mask, prm: &PidParams, terms: &mut TermsOf<R>) {
        for l in 0..R::LANES {
            if !ok.lane(l) {
                let o = clamp(finite_or(terms.p.lane(l), 0.0), prm.out_min, prm.out_max);
                terms.out.set_lane(l, finite_or(o, 0.0));
                self.integral.set_lane(l, 0.0);
                self.rate_filtered.set_lane(l, 0.0);
                self.prev_measurement.set_lane(l, 0.0);
                terms.i.set_lane(l, 0.0);
                terms.d.set_lane(l, 0.0);
            }
        }
        self.has_prev = self.has_prev & ok;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn prm(kp: f64, ki: f64, kd: f64, dt: f64) -> PidParams {
        PidParams::symmetric(PidGains::new(kp, ki, kd), dt, 100.0, 0.5, 1.0e9)
    }

    #[test]
    fn p_i_d_terms_hand_computed() {
        // Cut-off 1e9 Hz ⇒ α = 1 (no filtering), so D is the raw difference.
        let p = prm(2.0, 10.0, 0.5, 0.01);
        let mut s = PidState::default();
        // Step 1: r = 1, y = 0: e = 1, P = 2, I = 10·1·0.01 = 0.1, D = 0 (first call).
        let t = s.update_terms(&p, 1.0 - 0.0, Derivative::Difference(0.0));
        assert!((t.p - 2.0).abs() < 1e-12 && (t.i - 0.1).abs() < 1e-12 && t.d.abs() < 1e-12);
        assert!((t.out - 2.1).abs() < 1e-12);
        // Step 2: y = 0.2: e = 0.8, P = 1.6, I = 0.1 + 0.08 = 0.18, D = −0.5·(0.2/0.01) = −10.
        let t = s.update_terms(&p, 1.0 - 0.2, Derivative::Difference(0.2));
        assert!((t.p - 1.6).abs() < 1e-12, "{t:?}");
        assert!((t.i - 0.18).abs() < 1e-12, "{t:?}");
        assert!((t.d + 10.0).abs() < 1e-9, "{t:?}");
        assert!((t.out - (1.6 + 0.18 - 10.0)).abs() < 1e-9);
        // Direct rate: ẏ = 3 ⇒ D = −1.5.
        let t = s.update_terms(&p, 0.0, Derivative::Rate(3.0));
        assert!((t.d + 1.5).abs() < 1e-12);
    }

    #[test]
    fn integrator_clamped_at_its_limit() {
        // Output limit 100, integral fraction 0.5 ⇒ |I| ≤ 50; P alone never saturates here.
        let p = PidParams::symmetric(PidGains::new(1.0, 100.0, 0.0), 0.01, 100.0, 0.5, 20.0);
        let mut s = PidState::default();
        for _ in 0..10_000 {
            s.update(&p, 1.0, Derivative::Difference(0.0));
        }
        assert_eq!(s.integral, 50.0);
        // It comes back as soon as the error reverses (no hidden wound-up state).
        s.update(&p, -1.0, Derivative::Difference(0.0));
        assert!((s.integral - 49.0).abs() < 1e-12);
    }

    #[test]
    fn conditional_integration_stops_when_saturated() {
        // kp·e = 200 > limit 100: the output is saturated and a positive error would drive it
        // further ⇒ the integrator must not grow although its clamp (50) is far away.
        let p = PidParams::symmetric(PidGains::new(200.0, 1.0, 0.0), 0.01, 100.0, 0.5, 20.0);
        let mut s = PidState::default();
        for _ in 0..1000 {
            let out = s.update(&p, 1.0, Derivative::Difference(0.0));
            assert_eq!(out, 100.0);
        }
        assert_eq!(s.integral, 0.0);
        // Saturated high (by D) with a negative error: integrating unwinds, so it is allowed.
        let p2 = PidParams::symmetric(PidGains::new(0.0, 1.0, 1.0), 0.01, 100.0, 0.5, 1.0e9);
        s.integral = 10.0;
        let out = s.update(&p2, -1.0, Derivative::Rate(-1000.0));
        assert_eq!(out, 100.0);
        assert!((s.integral - 9.99).abs() < 1e-12);
    }

    #[test]
    fn derivative_on_measurement_has_no_setpoint_kick() {
        let p = prm(0.0, 0.0, 1.0, 0.01);
        let mut s = PidState::default();
        // Measurement constant at 0; the set-point jumps 0 → 10 at step 5: D must stay 0.
        for k in 0..10 {
            let r = if k < 5 { 0.0 } else { 10.0 };
            let t = s.update_terms(&p, r - 0.0, Derivative::Difference(0.0));
            assert_eq!(t.d, 0.0);
        }
    }

    #[test]
    fn derivative_filter_step_response_is_exact_first_order() {
        let f_c = 5.0;
        let dt = 0.002;
        let p = PidParams::symmetric(PidGains::new(0.0, 0.0, 1.0), dt, 1e9, 0.5, f_c);
        let mut s = PidState::default();
        // A unit step of the measured rate at t = 0: D = −kd·ẏ_f, ẏ_f(t_k) = 1 − exp(−2π f_c t_k).
        for k in 1..=500 {
            let d = s.update_terms(&p, 0.0, Derivative::Rate(1.0)).d;
            let t = k as f64 * dt;
            let expect = 1.0 - (-2.0 * std::f64::consts::PI * f_c * t).exp();
            assert!((-d - expect).abs() < 1e-12, "k={k} got {} want {expect}", -d);
        }
    }

    #[test]
    fn never_nan_from_finite_input() {
        let p = PidParams::symmetric(PidGains::new(1e300, 1e300, 1e300), 1e-3, 1e308, 1.0, 20.0);
        let mut s = PidState::default();
        for k in 0..100 {
            let y = if k % 2 == 0 { 1e308 } else { -1e308 };
            let out = s.update(&p, 1e308, Derivative::Difference(y));
            assert!(out.is_finite());
        }
        // Degenerate params: dt = 0, inverted limits.
        let bad = PidParams {
            dt_s: 0.0,
            out_min: 1.0,
            out_max: -1.0,
            ..p
        };
        assert!(s.update(&bad, 1.0, Derivative::Difference(3.0)).is_finite());
    }
}
