//! RK4 is 4th-order: halving the step divides the error by ≈16 on a smooth trajectory
//! (torque-free tumbling plus motor spin-up, against a fine-step reference).

mod common;

use gustlab_core::batch::Batch;
use gustlab_core::state::OpenLoop;

fn final_state(dt: f64) -> (nalgebra::Vector3<f64>, nalgebra::Vector3<f64>, f64) {
    let mut cfg = common::bare_config(4, 10.0);
    cfg.ground.enabled = false;
    cfg.airframe.body_size_m = [0.6, 0.2, 0.1];
    cfg.simulation.dt_s = dt;
    cfg.control.rate_hz = 1.0 / dt;
    cfg.initial.position_m = [0.0, 0.0, 50.0];
    cfg.initial.body_rates_rad_s = [1.0, 2.0, 0.5];
    let mut b = Batch::new(&cfg, 1, 1, 0, 1).unwrap();
    let mut rad_s = [0.0; 12];
    rad_s[..4].copy_from_slice(&[500.0, 520.0, 480.0, 510.0]);
    b.set_open_loop(0, OpenLoop::RotorSpeeds { rad_s, servo_rad: 0.0 });
    let steps = (1.0 / dt).round() as u64;
    b.step(steps);
    let s = &b.states()[0].body;
    (s.p_W, s.w_B, s.rotor_w[0])
}

#[test]
fn rk4_error_falls_at_fourth_order() {
    let (p_ref, w_ref, r_ref) = final_state(0.0005 / 8.0);
    let err = |dt: f64| {
        let (p, w, r) = final_state(dt);
        (p - p_ref).norm() + (w - w_ref).norm() + (r - r_ref).abs() * 1e-3
    };
    let e1 = err(0.004);
    let e2 = err(0.002);
    let e3 = err(0.001);
    let order12 = (e1 / e2).log2();
    let order23 = (e2 / e3).log2();
    assert!(
        order12 > 3.6 && order12 < 4.5,
        "observed order {order12} (errors {e1:e} {e2:e})"
    );
    assert!(
        order23 > 3.6 && order23 < 4.5,
        "observed order {order23} (errors {e2:e} {e3:e})"
    );
}
