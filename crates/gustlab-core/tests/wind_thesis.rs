//! Thesis Algorithm 1: term ranges, Table-1 direction mapping, per-frame updates, determinism.

use gustlab_core::config::{Fidelity, WindComponentConfig};
use gustlab_core::math::Vec3;
use gustlab_core::wind::{WindModel, WindSample, WindState};

const FRAME_HZ: f64 = 50.0;

/// Table 1 of the thesis (direction 45°, intensity 1.2, fluctuations 1).
fn table1(noise_rate_per_s: f64) -> WindComponentConfig {
    WindComponentConfig::thesis_table1(noise_rate_per_s)
}

fn model(fidelity: Fidelity) -> WindModel {
    WindModel::new(&[table1(1.0)], fidelity, FRAME_HZ).unwrap()
}

/// Advance one thesis frame (one call at the frame time).
fn frame(m: &WindModel, s: &mut WindState, k: u64) -> WindSample {
    m.advance(s, k as f64 / FRAME_HZ, 1.0 / FRAME_HZ, &Vec3::zeros(), &Vec3::zeros())
}

#[test]
fn thesis_gust_never_negative_and_total_within_bounds_for_many_seeds() {
    let m = model(Fidelity::Thesis);
    let i = 1.2;
    let (mut max_gust, mut max_total, mut frames_with_gust) = (0.0_f64, 0.0_f64, 0usize);
    for run in 0..40u64 {
        let mut s = m.init_state(0xC0FFEE, run);
        for k in 0..5000 {
            frame(&m, &mut s, k);
            let t = s.thesis_terms(0).unwrap();
            assert!(t.gust >= 0.0, "run {run} frame {k}: gust {}", t.gust);
            assert!(t.gust <= i);
            assert!((0.0..=i / 4.0).contains(&t.constant), "constant {}", t.constant);
            assert!(t.total >= 0.0 && t.total <= 1.5 * i, "total {}", t.total);
            assert!(t.total <= 1.25 * i + 1e-12); // the algebraic bound I/4 + I
            assert!(t.direction_change_deg.abs() <= 5.0);
            max_gust = max_gust.max(t.gust);
            max_total = max_total.max(t.total);
            frames_with_gust += (t.gust > 0.0) as usize;
        }
    }
    // Gusts occur (about half the noise is positive) and reach a good part of the intensity.
    let frac = frames_with_gust as f64 / 200_000.0;
    assert!(frac > 0.3 && frac < 0.7, "fraction of frames with a gust: {frac}");
    assert!(max_gust > 0.8 * i, "max gust {max_gust}");
    assert!(max_total > i, "max total {max_total}");
}

#[test]
fn thesis_table1_direction_45_blows_toward_minus_45_within_fluctuation() {
    let m = model(Fidelity::Thesis);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for run in 0..10u64 {
        let mut s = m.init_state(7, run);
        for k in 0..3000 {
            let w = frame(&m, &mut s, k);
            let t = s.thesis_terms(0).unwrap();
            if t.total <= 0.0 {
                continue;
            }
            let az = w.force_W.y.atan2(w.force_W.x).to_degrees();
            // atan2(−sin a cos δ, cos a) deviates from −a = −(45 + δ) by ≈ sin(2a)/2 · (1 − cos δ) ≤ 0.11°.
            assert!(
                (az + 45.0 + t.direction_change_deg).abs() < 0.11,
                "az {az}, δ {}",
                t.direction_change_deg
            );
            lo = lo.min(az);
            hi = hi.max(az);
            // Unit direction, vertical part sin a · sin δ, force magnitude = total.
            let (a, d) = (
                (45.0 + t.direction_change_deg).to_radians(),
                t.direction_change_deg.to_radians(),
            );
            assert!((w.force_W.z - t.total * a.sin() * d.sin()).abs() < 1e-12);
            assert!((w.force_W.norm() - t.total).abs() < 1e-12);
            assert_eq!(w.v_wind_W, Vec3::zeros());
        }
    }
    assert!(lo >= -50.11 && hi <= -39.89, "azimuth range [{lo}, {hi}]°");
    assert!(hi - lo > 2.0, "the direction should fluctuate: range [{lo}, {hi}]°");
}

#[test]
fn thesis_torques_map_thesis_axes_to_world_and_scale_with_intensity() {
    let m = model(Fidelity::Thesis);
    let mut s = m.init_state(3, 1);
    let mut max = [0.0_f64; 3];
    for k in 0..5000 {
        let w = frame(&m, &mut s, k);
        let total = s.thesis_terms(0).unwrap().total;
        // thesis (X/250, Y/300, Z/250) → world (X, −Z, Y): |τ_W| ≤ total·(1/250, 1/250, 1/300).
        assert!(w.torque_W.x.abs() <= total / 250.0 + 1e-15);
        assert!(w.torque_W.y.abs() <= total / 250.0 + 1e-15);
        assert!(w.torque_W.z.abs() <= total / 300.0 + 1e-15);
        for (j, m) in max.iter_mut().enumerate() {
            *m = m.max(w.torque_W[j].abs() / total.max(1e-300));
        }
    }
    // Each axis's noise does reach close to its bound.
    assert!(
        max[0] > 0.6 / 250.0 && max[1] > 0.6 / 250.0 && max[2] > 0.6 / 300.0,
        "{max:?}"
    );
}

#[test]
fn thesis_physical_fidelity_gives_air_velocity_not_force() {
    let m = model(Fidelity::Physical);
    let mut s = m.init_state(11, 2);
    for k in 0..500 {
        let w = frame(&m, &mut s, k);
        let t = s.thesis_terms(0).unwrap();
        assert_eq!(w.force_W, Vec3::zeros());
        assert_eq!(w.torque_W, Vec3::zeros());
        let d = Vec3::from(t.dir_W);
        assert!((w.v_wind_W - d * t.total * 5.0).norm() < 1e-12);
    }
}

#[test]
fn thesis_updates_once_per_frame_and_holds_between() {
    let m = model(Fidelity::Thesis);
    let mut s = m.init_state(5, 0);
    let dt = 1e-3; // 20 physics steps per 50 Hz thesis frame
    let mut prev = WindSample::default();
    let mut changes = 0;
    for n in 0..2000u64 {
        let w = m.advance(&mut s, n as f64 * dt, dt, &Vec3::zeros(), &Vec3::zeros());
        if n % 20 != 0 {
            assert_eq!(w, prev, "step {n} is inside a frame: the sample must be held");
        } else if n > 0 && w != prev {
            changes += 1;
        }
        prev = w;
    }
    assert!(
        changes >= 95,
        "the sample should change at (nearly) every frame boundary: {changes}"
    );
    // And the result equals the frame-rate sequence.
    let mut s2 = m.init_state(5, 0);
    for k in 0..100 {
        frame(&m, &mut s2, k);
    }
    assert_eq!(s.thesis_terms(0), s2.thesis_terms(0));
}

#[test]
fn thesis_vehicles_differ_and_same_seed_and_run_is_bit_identical() {
    let m = model(Fidelity::Thesis);
    let run = |seed: u64, idx: u64| -> Vec<u64> {
        let mut s = m.init_state(seed, idx);
        (0..2000)
            .flat_map(|k| {
                let w = frame(&m, &mut s, k);
                [
                    w.force_W.x.to_bits(),
                    w.force_W.z.to_bits(),
                    w.torque_W.x.to_bits(),
                    w.torque_W.z.to_bits(),
                ]
            })
            .collect()
    };
    assert_eq!(run(42, 3), run(42, 3));
    assert_ne!(run(42, 3), run(42, 4));
    assert_ne!(run(42, 3), run(43, 3));
}

#[test]
fn thesis_state_serde_round_trip_continues_bit_identically() {
    let m = model(Fidelity::Thesis);
    let mut a = m.init_state(9, 9);
    for k in 0..777 {
        frame(&m, &mut a, k);
    }
    let json = serde_json::to_string(&a).unwrap();
    let mut b: WindState = serde_json::from_str(&json).unwrap();
    for k in 777..1500 {
        let (wa, wb) = (frame(&m, &mut a, k), frame(&m, &mut b, k));
        assert_eq!(wa, wb, "frame {k}");
    }
}

#[test]
fn thesis_rejects_non_positive_frame_rate() {
    let e = WindModel::new(&[table1(1.0)], Fidelity::Thesis, 0.0).unwrap_err();
    assert_eq!(e.field, "thesis_model.frame_rate_hz");
    let e = WindModel::new(&[table1(f64::NAN)], Fidelity::Thesis, 50.0).unwrap_err();
    assert_eq!(e.field, "wind[0].noise_rate_per_s");
}
