//! Simplex noise: bounded, continuous, and the thesis generator semantics.

use gustlab_core::wind::simplex::{noise, NoiseGenerator, PERIOD};

/// Lipschitz bound of the noise: two corners, |g| ≤ 8, max |d/dx (1 − x²)⁴ x| = 1, times 0.395.
const LIPSCHITZ: f64 = 2.0 * 8.0 * 0.395;

#[test]
fn simplex_noise_stays_within_unit_interval_over_dense_sweep() {
    // 4 periods (incl. negative x) at 1/997 spacing: ~1e6 points, off-lattice.
    let n = 4 * 256 * 997;
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for k in 0..n {
        let x = -2.0 * PERIOD + k as f64 / 997.0;
        let v = noise(x);
        lo = lo.min(v);
        hi = hi.max(v);
    }
    assert!(lo >= -1.0 && hi <= 1.0, "range [{lo}, {hi}]");
    // It actually uses most of the interval (max is 0.395 · 2.53125 = 0.99984).
    assert!(lo < -0.9 && hi > 0.9, "range [{lo}, {hi}]");
}

#[test]
fn simplex_noise_is_continuous_small_step_small_change() {
    let eps = 1e-4;
    let mut worst = 0.0_f64;
    for k in 0..(256 * 1000) {
        let x = k as f64 * 1e-3 + 0.000_37;
        let d = (noise(x + eps) - noise(x)).abs();
        worst = worst.max(d);
    }
    assert!(worst <= LIPSCHITZ * eps, "max |Δ| = {worst} for step {eps}");
    // Across integer lattice points too (both corners' ramps vanish smoothly there).
    for i in -10..10 {
        let x = i as f64;
        assert!((noise(x + 1e-9) - noise(x - 1e-9)).abs() <= LIPSCHITZ * 2e-9);
    }
}

#[test]
fn generator_variants_return_value_at_current_x_then_advance() {
    let x0 = 17.123;
    let step = 0.05;
    let mut a = NoiseGenerator::new(x0);
    let mut b = NoiseGenerator::new(x0);
    let mut c = NoiseGenerator::new(x0);
    for k in 0..2000 {
        let x = x0 + k as f64 * step;
        let n = noise(x);
        let va = a.next(step);
        let vb = b.next_only_positive(step);
        let vc = c.next_between_0_and_1(step);
        assert!((va - n).abs() < 1e-9, "GenerateNext at k={k}");
        assert!((vb - n.max(0.0)).abs() < 1e-9 && vb >= 0.0, "OnlyPositive at k={k}");
        assert!(
            (vc - 0.5 * (n + 1.0)).abs() < 1e-9 && (0.0..=1.0).contains(&vc),
            "Between0And1 at k={k}"
        );
    }
    assert!((a.x - (x0 + 2000.0 * step)).abs() < 1e-9);
}
