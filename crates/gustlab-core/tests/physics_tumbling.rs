//! Torque-free rigid body: world-frame angular momentum L_W = R·J·w_B and rotational energy
//! ½·wᵀJw are invariants. An asymmetric body (payload making J anisotropic via the box size)
//! spinning near its unstable intermediate axis tumbles; RK4 at 1 ms must conserve both.

mod common;

use gustlab_core::batch::Batch;
use gustlab_core::state::OpenLoop;

#[test]
fn tumbling_conserves_angular_momentum_and_energy() {
    let mut cfg = common::bare_config(4, 0.0);
    cfg.ground.enabled = false;
    cfg.simulation.gravity_mps2 = 0.0;
    cfg.airframe.body_size_m = [0.6, 0.2, 0.1]; // distinct principal moments
    cfg.airframe.arm_mass_kg = 0.01;
    cfg.initial.body_rates_rad_s = [0.05, 4.0, 0.05]; // near the intermediate axis: it flips
    let mut b = Batch::new(&cfg, 1, 1, 0, 1).unwrap();
    b.set_open_loop(
        0,
        OpenLoop::RotorSpeeds {
            rad_s: [0.0; 12],
            servo_rad: 0.0,
        },
    );
    let j = b.model().airframe.inertia_B;
    let invariants = |b: &Batch| {
        let s = &b.states()[0].body;
        let l_w = s.attitude() * (j * s.w_B);
        (l_w, 0.5 * s.w_B.dot(&(j * s.w_B)))
    };
    let (l0, e0) = invariants(&b);
    let mut flipped = false;
    for _ in 0..20 {
        b.step(1000);
        let (l, e) = invariants(&b);
        assert!(
            (l - l0).norm() < 1e-9 * l0.norm(),
            "L drift {}",
            (l - l0).norm() / l0.norm()
        );
        assert!((e - e0).abs() < 1e-9 * e0, "E drift {}", (e - e0).abs() / e0);
        flipped |= b.states()[0].body.w_B.y < 0.0;
    }
    assert!(flipped, "the body should tumble (intermediate-axis instability)");
}
