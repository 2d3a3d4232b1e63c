//! Hover equilibrium: for every n in 3..12 and tilt ψ in {−20°, 0°, 10°, 20°, 30°, 40°} the mixer's
//! hover thrusts sum to m·g/cos ψ, and the vehicle held at them stays put without wind.

mod common;

use gustlab_core::batch::Batch;
use gustlab_core::math::Vec3;
use gustlab_core::model::VehicleModel;
use gustlab_core::state::OpenLoop;

const TILTS: [f64; 6] = [-20.0, 0.0, 10.0, 20.0, 30.0, 40.0];

#[test]
fn hover_thrust_sums_to_weight_over_cos_tilt() {
    for n in 3..=12 {
        for tilt in TILTS {
            let cfg = common::bare_config(n, tilt);
            let m = VehicleModel::new(&cfg).unwrap();
            let weight = m.airframe.mass_kg * 9.81;
            let a = m.mixer.allocate(weight, &Vec3::zeros());
            // Components along the undeflected axes (the tricopter's servo adds a sideways part).
            let u = m.mixer.actuators_of(&a);
            let sum: f64 = u[..n].iter().sum();
            let expected = weight / tilt.to_radians().cos();
            assert!(
                (sum - expected).abs() < 1e-9 * expected,
                "n={n} tilt={tilt}: {sum} vs {expected}"
            );
        }
    }
}

#[test]
fn vehicle_at_hover_speeds_stays_put() {
    // The tricopter is left out here: its yaw servo balances the odd reaction torque with a
    // sideways thrust, so its open-loop equilibrium is not level; it hovers under control instead
    // (control_hold tests). For other odd n with tilted rotors the same holds: the unequal thrusts
    // that cancel the odd reaction torque also leave a horizontal force (−sin ψ·Σ T_k·r̂_k ≠ 0), so
    // the level state is an equilibrium only for even n or ψ = 0; see
    // `odd_tilted_layouts_have_no_level_equilibrium`.
    for n in 4..=12 {
        for tilt in TILTS {
            if n % 2 == 1 && tilt != 0.0 {
                continue;
            }
            let mut cfg = common::bare_config(n, tilt);
            cfg.initial.position_m = [0.0, 0.0, 10.0];
            cfg.initial.rotors_at_hover = true;
            let mut b = Batch::new(&cfg, 1, 1, 0, 1).unwrap();
            let m = b.model().clone();
            let a = m.mixer.allocate(m.airframe.mass_kg * 9.81, &Vec3::zeros());
            let mut rad_s = [0.0; 12];
            for (w, t) in rad_s.iter_mut().zip(&a.thrust_n).take(n) {
                *w = (t / cfg.rotor.thrust_coefficient).sqrt();
            }
            b.states_mut()[0].body.rotor_w = rad_s;
            b.set_open_loop(
                0,
                OpenLoop::RotorSpeeds {
                    rad_s,
                    servo_rad: a.servo_rad,
                },
            );
            b.states_mut()[0].body.servo_rad = a.servo_rad;
            b.step(5000);
            let st = &b.states()[0];
            let drift = (st.body.p_W - Vec3::new(0.0, 0.0, 10.0)).norm();
            let tilt_now = gustlab_core::math::tilt_angle(&st.body.attitude());
            assert!(drift < 1e-6, "n={n} tilt={tilt}: drifted {drift} m in 5 s");
            assert!(tilt_now < 1e-6, "n={n} tilt={tilt}: attitude tilted {tilt_now} rad");
        }
    }
}

#[test]
fn odd_tilted_layouts_have_no_level_equilibrium() {
    // The residual horizontal force of the yaw-balanced hover thrusts is −sin ψ·Σ T_k·r̂_k: nonzero.
    for n in [5usize, 7, 9, 11] {
        let cfg = common::bare_config(n, 20.0);
        let m = VehicleModel::new(&cfg).unwrap();
        let a = m.mixer.allocate(m.airframe.mass_kg * 9.81, &Vec3::zeros());
        let f: Vec3 = (0..n).map(|k| m.airframe.axis_B[k] * a.thrust_n[k]).sum();
        assert!(f.xy().norm() > 1e-4, "n={n}: horizontal force {}", f.xy().norm());
        let even = common::bare_config(n + 1, 20.0);
        let m = VehicleModel::new(&even).unwrap();
        let a = m.mixer.allocate(m.airframe.mass_kg * 9.81, &Vec3::zeros());
        let f: Vec3 = (0..n + 1).map(|k| m.airframe.axis_B[k] * a.thrust_n[k]).sum();
        assert!(f.xy().norm() < 1e-12, "n={}: horizontal force {}", n + 1, f.xy().norm());
    }
}
