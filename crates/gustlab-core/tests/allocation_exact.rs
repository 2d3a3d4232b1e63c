//! Unsaturated requests are reproduced exactly: for every rotor count 3..=12 (the tricopter with
//! its yaw servo), tilts −20°..40° and a few cant angles, random requests around hover with small
//! torques give rotor thrusts u with B·u = request to 1e-9 relative, and the mixer reports no
//! saturation (attitude_scale = yaw_scale = 1). The wrench is also recomputed from the airframe
//! geometry directly (thrust axes with the servo deflection, hub positions, reaction torques),
//! so the effectiveness matrix itself is checked against the physics, not only its pseudo-inverse.

mod common;

use gustlab_core::allocation::Mixer;
use gustlab_core::math::Vec3;
use gustlab_core::model::VehicleModel;
use proptest::prelude::*;
use proptest::test_runner::{Config, TestRunner};

const TILTS: [f64; 6] = [-20.0, 0.0, 10.0, 20.0, 30.0, 40.0];

/// Wrench (F_z, τ) of rotor thrusts `t` with servo deflection `servo_rad`, straight from the
/// airframe: Σ T_k a_k(δ) and Σ p_k × T_k a_k − s_k (k_m/k_f) T_k a_k(δ) (body frame).
fn wrench_from_geometry(m: &VehicleModel, t: &[f64], servo_rad: f64) -> [f64; 4] {
    let af = &m.airframe;
    let ratio = m.cfg.rotor.torque_coefficient / m.cfg.rotor.thrust_coefficient;
    let (mut f, mut tau) = (Vec3::zeros(), Vec3::zeros());
    for (k, &t_k) in t.iter().enumerate().take(af.n) {
        let a = af.axis_with_servo(k, servo_rad);
        f += a * t_k;
        tau += af.p_rotor_B[k].cross(&(a * t_k)) - a * (af.spin[k] * ratio * t_k);
    }
    [f.z, tau.x, tau.y, tau.z]
}

/// Check one geometry with `cases` random unsaturated requests.
fn check_geometry(n: usize, tilt: f64, cant: f64, cases: u32) {
    let mut cfg = common::bare_config(n, tilt);
    cfg.airframe.cant_deg = cant;
    let m = VehicleModel::new(&cfg).unwrap();
    let mixer: &Mixer = &m.mixer;
    let weight = m.airframe.mass_kg * 9.81;
    let hover_per_rotor = weight / m.axis_z_sum;
    let l = cfg.airframe.arm_length_m;
    // Torque scales that stay far inside the rotor limits (T_min = 0, T_max = 8.1 N against a
    // hover thrust ≤ 2.5 N): 5 % of one hover thrust on the arm for roll/pitch, 5 % of the hover
    // reaction torque (k_m/k_f)·T_hover for yaw — also well inside the 30° servo limit.
    let rp = 0.05 * hover_per_rotor * l;
    let yaw = 0.05 * hover_per_rotor * cfg.rotor.torque_coefficient / cfg.rotor.thrust_coefficient * n as f64;
    let strategy = (0.8..1.2f64, -1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64);
    let mut runner = TestRunner::new(Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    });
    runner
        .run(&strategy, |(tf, rx, ry, rz)| {
            let req = [tf * weight, rx * rp, ry * rp, rz * yaw];
            let a = mixer.allocate(req[0], &Vec3::new(req[1], req[2], req[3]));
            prop_assert_eq!(a.attitude_scale, 1.0, "n={} tilt={} cant={}: {:?}", n, tilt, cant, a);
            prop_assert_eq!(a.yaw_scale, 1.0, "n={} tilt={} cant={}: {:?}", n, tilt, cant, a);
            let u = mixer.actuators_of(&a);
            let got = mixer.wrench_of(&u);
            let geo = wrench_from_geometry(&m, &a.thrust_n, a.servo_rad);
            // Relative to the request's size: thrust in N, torques in N·m turned into N by the arm
            // length, so a 1e-9 error budget means the same thing for every component.
            let scale = req[0].abs() + (req[1].abs() + req[2].abs() + req[3].abs()) / l;
            for i in 0..4 {
                let unit = if i == 0 { 1.0 } else { 1.0 / l };
                prop_assert!(
                    ((got[i] - req[i]) * unit).abs() <= 1e-9 * scale,
                    "n={} tilt={} cant={} component {}: B·u = {:e}, requested {:e}",
                    n,
                    tilt,
                    cant,
                    i,
                    got[i],
                    req[i]
                );
                prop_assert!(
                    ((geo[i] - req[i]) * unit).abs() <= 1e-9 * scale,
                    "n={} tilt={} cant={} component {}: geometry gives {:e}, requested {:e}",
                    n,
                    tilt,
                    cant,
                    i,
                    geo[i],
                    req[i]
                );
            }
            for k in 0..n {
                prop_assert!(a.thrust_n[k] >= m.thrust_min_n && a.thrust_n[k] <= m.thrust_max_n);
            }
            Ok(())
        })
        .unwrap();
}

#[test]
fn every_rotor_count_and_tilt_reproduces_unsaturated_requests() {
    for n in 3..=12 {
        for tilt in TILTS {
            check_geometry(n, tilt, 0.0, 200);
        }
    }
}

#[test]
fn canted_rotors_reproduce_unsaturated_requests() {
    // Every rotor is canted the same way, so the tangential thrust parts add up to a yaw torque
    // n·L·sin γ·T that the reaction torques (k_m/k_f·T = 0.016 m·T) must cancel: a yaw-neutral
    // hover exists only for tan γ < (k_m/k_f)/L ≈ 0.107, |γ| < 6.1°. Larger uniform cants make
    // every thrust request yaw-saturated (allocation_saturation.rs: the thrust stays, yaw gives).
    for n in [4usize, 6, 8] {
        for (tilt, cant) in [(0.0, -5.0), (0.0, 3.0), (20.0, 5.0), (-10.0, -2.0)] {
            check_geometry(n, tilt, cant, 200);
        }
    }
    // The tricopter's tail servo cancels the cant's yaw torque ≈ 3·L·sin γ·T_hover with a lateral
    // thrust; at γ = 15° that needs ≈ 38° of deflection, beyond its 30° limit, so small cants only.
    for (tilt, cant) in [(0.0, -5.0), (0.0, 5.0), (20.0, 3.0), (-10.0, 4.0)] {
        check_geometry(3, tilt, cant, 200);
    }
}

#[test]
fn tricopter_balances_its_reaction_torque_with_the_servo() {
    // Hover with zero torque request: the three reaction torques do not cancel (two rotors spin
    // one way, one the other), so the tail servo must deflect; the yaw torque is still exactly 0.
    for tilt in TILTS {
        let cfg = common::bare_config(3, tilt);
        let m = VehicleModel::new(&cfg).unwrap();
        let a = m.mixer.allocate(m.airframe.mass_kg * 9.81, &Vec3::zeros());
        assert!(a.servo_rad.abs() > 1e-3, "tilt={tilt}: servo at {}", a.servo_rad);
        let w = wrench_from_geometry(&m, &a.thrust_n, a.servo_rad);
        assert!(
            w[3].abs() < 1e-12 && w[1].abs() < 1e-12 && w[2].abs() < 1e-12,
            "tilt={tilt}: {w:?}"
        );
    }
}
