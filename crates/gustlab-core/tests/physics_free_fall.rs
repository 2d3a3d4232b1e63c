//! Free fall follows z(t) = z0 − g·t²/2 exactly (RK4 is exact for a quadratic trajectory).

mod common;

use gustlab_core::batch::Batch;
use gustlab_core::state::OpenLoop;

#[test]
fn free_fall_matches_the_parabola() {
    let mut cfg = common::bare_config(4, 0.0);
    cfg.initial.position_m = [1.0, -2.0, 100.0];
    let mut b = Batch::new(&cfg, 1, 1, 0, 1).unwrap();
    b.set_open_loop(
        0,
        OpenLoop::RotorSpeeds {
            rad_s: [0.0; 12],
            servo_rad: 0.0,
        },
    );
    b.step(3000);
    let t = 3.0;
    let st = &b.states()[0];
    let z_expected = 100.0 - 0.5 * 9.81 * t * t;
    assert!(
        (st.body.p_W.z - z_expected).abs() < 1e-9,
        "z = {} vs {}",
        st.body.p_W.z,
        z_expected
    );
    assert!((st.body.v_W.z + 9.81 * t).abs() < 1e-9);
    assert!((st.body.p_W.x - 1.0).abs() < 1e-12 && (st.body.p_W.y + 2.0).abs() < 1e-12);
}

#[test]
fn semi_implicit_free_fall_converges_at_first_order() {
    let mut cfg = common::bare_config(4, 0.0);
    cfg.simulation.integrator = gustlab_core::config::Integrator::SemiImplicit;
    cfg.initial.position_m = [0.0, 0.0, 100.0];
    let mut b = Batch::new(&cfg, 1, 1, 0, 1).unwrap();
    b.set_open_loop(
        0,
        OpenLoop::RotorSpeeds {
            rad_s: [0.0; 12],
            servo_rad: 0.0,
        },
    );
    b.step(1000);
    // Symplectic Euler: z_n = z0 − g·h²·n(n+1)/2, an O(h) error of g·h·t/2.
    let z = b.states()[0].body.p_W.z;
    let expected = 100.0 - 9.81 * 1e-6 * 1000.0 * 1001.0 / 2.0;
    assert!((z - expected).abs() < 1e-9, "z = {z} vs {expected}");
}
