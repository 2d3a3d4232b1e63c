#![allow(non_snake_case)]
//! The lane-group wind (`WindModel::advance_group`, the Dryden updates 4-wide) equals the
//! per-vehicle wind (`WindModel::advance`) bit for bit: samples and the states they leave, over
//! many steps, with every case a group can hold — lanes not stepped, a state made by another
//! model, vehicles whose Dryden updates fall on different steps, a fixed and a vehicle altitude,
//! airspeeds from hover to far beyond the expm1 series' range, a NaN velocity, a zero step.

mod common;

use common::table1_wind;
use gustlab_core::config::{Fidelity, WindComponentConfig};
use gustlab_core::lanes::{Kernel, LANES};
use gustlab_core::math::Vec3;
use gustlab_core::wind::{WindModel, WindSample, WindState};

fn dryden(altitude_m: f64, w20: f64) -> WindComponentConfig {
    WindComponentConfig::Dryden { wind_speed_20ft_mps: w20, direction_deg: 30.0, altitude_m, min_airspeed_mps: 1.0 }
}

fn model(update_steps: u64) -> WindModel {
    let cfg = vec![
        table1_wind(),
        dryden(-1.0, 8.0),
        WindComponentConfig::Constant { velocity_mps: [1.0, -2.0, 0.5] },
        dryden(40.0, 3.0),
    ];
    WindModel::new(&cfg, Fidelity::Physical, 60.0).unwrap().with_dryden_update_steps(update_steps)
}

fn bits(w: &WindSample) -> Vec<u64> {
    w.v_wind_W.iter().chain(w.force_W.iter()).chain(w.torque_W.iter()).map(|x| x.to_bits()).collect()
}

fn state_bits(s: &WindState) -> String {
    // Serialised: RNG position, noise coordinates, filter states, held samples, counters.
    serde_json::to_string(s).unwrap()
}

/// Position and velocity of lane `l` at step `k`: altitudes from below 10 ft to above 1000 ft,
/// speeds from hover to 300 m/s (h = V·Δt/L far beyond 1/64 at low altitude), and a NaN.
fn motion(l: usize, k: u64) -> (Vec3, Vec3) {
    let t = k as f64;
    let z = [0.5, 15.0, 120.0, 400.0][l] + (0.1 * t).sin();
    let speed = [0.0, 3.0, 40.0, 300.0][l] * (0.05 * t).cos();
    let v = if l == 2 && k % 17 == 5 { Vec3::new(f64::NAN, 0.0, 0.0) } else { Vec3::new(speed, -0.5 * speed, 0.2 * speed) };
    (Vec3::new(0.3 * t, -0.1 * t, z), v)
}

/// Step `n` vehicles (some lanes not stepped at some steps, one state of another model) with
/// the group wind and the per-vehicle wind, and compare everything at every step.
fn compare(m: &WindModel, kernel: Kernel, dt_s: f64, steps: u64) {
    let other = WindModel::new(&[dryden(-1.0, 5.0)], Fidelity::Physical, 60.0).unwrap();
    let mut group: Vec<WindState> = (0..LANES as u64).map(|i| m.init_state(7, i)).collect();
    group[1] = other.init_state(7, 1); // mismatched: its Dryden state sits at another index
                                       // Desynchronise the Dryden updates: vehicle 3 takes two extra steps first.
    for k in 0..2 {
        let (p, v) = motion(3, k);
        m.advance(&mut group[3], k as f64 * dt_s, dt_s, &p, &v);
    }
    let mut single = group.clone();
    for k in 0..steps {
        let t = k as f64 * dt_s;
        let stepped: [bool; LANES] = std::array::from_fn(|l| !(l == 0 && k % 5 == 3));
        let p_W: [Vec3; LANES] = std::array::from_fn(|l| motion(l, k).0);
        let v_W: [Vec3; LANES] = std::array::from_fn(|l| motion(l, k).1);
        let mut out = [Vec3::repeat(9.0); LANES];
        let mut states: [Option<&mut WindState>; LANES] = std::array::from_fn(|_| None);
        for ((s, st), on) in states.iter_mut().zip(group.iter_mut()).zip(stepped) {
            if on {
                *s = Some(st);
            }
        }
        m.advance_group(kernel, states, t, dt_s, p_W.each_ref(), v_W.each_ref(), &mut out);
        for l in 0..LANES {
            if stepped[l] {
                let want = m.advance(&mut single[l], t, dt_s, &p_W[l], &v_W[l]);
                // The group gives the air velocity only: physical fidelity has no direct force
                // or torque.
                let got = WindSample { v_wind_W: out[l], ..Default::default() };
                assert_eq!(bits(&got), bits(&want), "{kernel:?} dt {dt_s}: sample of lane {l} at step {k}");
            } else {
                assert_eq!(out[l], Vec3::repeat(9.0), "a lane not stepped was written");
            }
            assert_eq!(state_bits(&group[l]), state_bits(&single[l]), "{kernel:?} dt {dt_s}: state of lane {l} at step {k}");
        }
    }
}

#[test]
fn group_wind_equals_per_vehicle_wind_bit_for_bit() {
    for kernel in [Kernel::LanesPortable, Kernel::LanesAvx2] {
        for update_steps in [1, 3] {
            let m = model(update_steps);
            compare(&m, kernel, 1e-3, 600);
            compare(&m, kernel, 0.05, 200); // larger h: the series' range is left more often
            compare(&m, kernel, 0.0, 20); // no propagation: no draws
        }
    }
}

#[test]
fn the_turbulence_is_not_constant_in_the_comparison() {
    // Guard against a comparison of two frozen outputs: the Dryden part varies step to step.
    let m = model(1);
    let mut s = m.init_state(7, 0);
    let (p, v) = motion(1, 0);
    let a = m.advance(&mut s, 0.0, 1e-3, &p, &v).v_wind_W;
    let b = m.advance(&mut s, 1e-3, 1e-3, &p, &v).v_wind_W;
    assert_ne!(a, b);
}
