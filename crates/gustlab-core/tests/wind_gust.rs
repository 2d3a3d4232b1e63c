//! Discrete 1 − cosine gust (MIL-F-8785C): analytic values.

use std::f64::consts::PI;

use gustlab_core::config::{Fidelity, WindComponentConfig};
use gustlab_core::math::Vec3;
use gustlab_core::wind::WindModel;

fn gust(hold: bool) -> WindModel {
    let cfg = [WindComponentConfig::Gust {
        amplitude_mps: 4.0,
        direction_deg: 90.0,
        start_s: 1.0,
        rise_time_s: 0.5,
        hold,
    }];
    WindModel::new(&cfg, Fidelity::Physical, 50.0).unwrap()
}

fn v_at(m: &WindModel, t: f64) -> Vec3 {
    let mut s = m.init_state(1, 0);
    m.advance(&mut s, t, 1e-3, &Vec3::zeros(), &Vec3::zeros()).v_wind_W
}

/// (time s, expected speed m/s) for A = 4, t₀ = 1, t_r = 0.5.
fn analytic(t: f64, hold: bool) -> f64 {
    let tau = t - 1.0;
    if tau < 0.0 {
        0.0
    } else if tau <= 0.5 || (!hold && tau <= 1.0) {
        2.0 * (1.0 - (PI * tau / 0.5).cos())
    } else if hold {
        4.0
    } else {
        0.0
    }
}

#[test]
fn gust_is_zero_before_start() {
    for &t in &[0.0, 0.5, 0.999_999, 1.0] {
        assert_eq!(v_at(&gust(true), t), Vec3::zeros(), "t = {t}");
        assert_eq!(v_at(&gust(false), t), Vec3::zeros(), "t = {t}");
    }
}

#[test]
fn gust_follows_exact_one_minus_cosine_and_holds_peak() {
    let m = gust(true);
    // Closed-form points: t₀ + t_r/3 → A/4, t₀ + t_r/2 → A/2, t₀ + t_r → A.
    let pts = [
        (1.0 + 0.5 / 3.0, 1.0),
        (1.25, 2.0),
        (1.5, 4.0),
        (2.0, 4.0),
        (100.0, 4.0),
    ];
    for &(t, want) in &pts {
        let v = v_at(&m, t);
        assert!((v.y - want).abs() < 1e-12, "t = {t}: got {}, want {want}", v.y);
        assert!(v.x.abs() < 1e-12 && v.z == 0.0, "azimuth 90° blows toward +y: {v:?}");
    }
    for k in 0..=400 {
        let t = k as f64 * 0.01;
        assert!((v_at(&m, t).norm() - analytic(t, true)).abs() < 1e-12, "t = {t}");
    }
}

#[test]
fn gust_without_hold_falls_back_symmetrically_to_zero() {
    let m = gust(false);
    let pts = [(1.5, 4.0), (1.75, 2.0), (2.0 - 0.5 / 3.0, 1.0), (2.0, 0.0), (2.5, 0.0)];
    for &(t, want) in &pts {
        assert!((v_at(&m, t).norm() - want).abs() < 1e-12, "t = {t}");
    }
    for k in 0..=100 {
        let tau = k as f64 * 0.005; // symmetry about the peak
        assert!((v_at(&m, 1.5 - tau).norm() - v_at(&m, 1.5 + tau).norm()).abs() < 1e-12);
        assert!((v_at(&m, 1.5 + tau).norm() - analytic(1.5 + tau, false)).abs() < 1e-12);
    }
}

#[test]
fn gust_and_constant_components_are_summed() {
    let cfg = [
        WindComponentConfig::Constant {
            velocity_mps: [1.0, 2.0, 3.0],
        },
        WindComponentConfig::Gust {
            amplitude_mps: 4.0,
            direction_deg: 0.0,
            start_s: 1.0,
            rise_time_s: 0.5,
            hold: true,
        },
    ];
    let m = WindModel::new(&cfg, Fidelity::Physical, 50.0).unwrap();
    let v = v_at(&m, 1.25);
    assert!((v - Vec3::new(3.0, 2.0, 3.0)).norm() < 1e-12, "{v:?}");
}

#[test]
fn gust_bad_rise_time_is_a_config_error_naming_the_field() {
    let cfg = [WindComponentConfig::Gust {
        amplitude_mps: 4.0,
        direction_deg: 0.0,
        start_s: 1.0,
        rise_time_s: 0.0,
        hold: true,
    }];
    let e = WindModel::new(&cfg, Fidelity::Physical, 50.0).unwrap_err();
    assert_eq!(e.field, "wind[0].rise_time_s");
}
