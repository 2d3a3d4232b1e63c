//! Cascaded `pid` in closed loop on an idealised rigid body (tests/common), default gains.
#![allow(non_snake_case)]

mod ideal_plant;

use gustlab_core::config::ControlConfig;
use gustlab_core::control::{control, Command, ControllerState, ManualInput, Setpoint};
use gustlab_core::math::{quat_from_rpy, Vec3};
use ideal_plant::*;

fn hold_sp() -> Setpoint {
    Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    }
}

#[test]
fn takes_off_and_holds_0_0_15_for_3_to_8_rotors() {
    let cfg = ControlConfig::default();
    let sp = hold_sp();
    for n in 3..=8 {
        let plant = thesis_like_plant(n);
        let s = run(
            &cfg,
            &plant,
            Body::at_rest(Vec3::zeros()),
            &sp,
            &ManualInput::default(),
            Vec3::zeros(),
            15.0,
        );
        let (e, tilt) = hold_errors(&s, &sp.p_W, 10.0);
        let t5 = settling_time(&s, &sp.p_W, 0.05);
        let overshoot = s.iter().map(|x| x.body.p_W.z).fold(f64::MIN, f64::max) - 15.0;
        println!("n={n}: after 10 s max |p − sp| = {e:.2e} m, max tilt = {tilt:.2e}°, settles to 5 cm at {t5:.2} s, overshoot {overshoot:.3} m");
        assert!(e < 0.05, "n={n}: position error {e} m");
        assert!(tilt < 1.0, "n={n}: tilt {tilt}°");
    }
}

#[test]
fn recovers_from_initial_20_degree_tilt() {
    let cfg = ControlConfig::default();
    let sp = hold_sp();
    for (n, rpy) in [
        (4, (20.0, 0.0, 0.0)),
        (6, (0.0, -20.0, 0.0)),
        (3, (14.0, 14.0, 30.0)),
        (8, (-20.0, 5.0, -60.0)),
    ] {
        let plant = thesis_like_plant(n);
        let mut b = Body::at_rest(sp.p_W);
        b.q_WB = quat_from_rpy(f64::to_radians(rpy.0), f64::to_radians(rpy.1), f64::to_radians(rpy.2));
        let s = run(&cfg, &plant, b, &sp, &ManualInput::default(), Vec3::zeros(), 15.0);
        // Time until tilt stays below 1°.
        let t_level = s
            .iter()
            .filter(|x| x.body.tilt_deg() >= 1.0)
            .map(|x| x.t_s)
            .fold(0.0, f64::max);
        let (e, tilt) = hold_errors(&s, &sp.p_W, 10.0);
        let yaw_end = s.last().unwrap().body.q_WB.euler_angles().2.to_degrees();
        println!("n={n} start rpy={rpy:?}°: tilt < 1° from {t_level:.2} s; after 10 s |p − sp| ≤ {e:.2e} m, tilt ≤ {tilt:.2e}°, final yaw {yaw_end:.2e}°");
        assert!(t_level < 3.0, "tilt not recovered within 3 s ({t_level} s)");
        assert!(e < 0.05 && tilt < 1.0);
        assert!(yaw_end.abs() < 1.0, "heading not recovered: {yaw_end}°");
    }
}

#[test]
fn rate_mode_with_centred_sticks_drives_body_rates_to_zero() {
    let cfg = ControlConfig {
        keep_attitude: false,
        keep_position: false,
        ..ControlConfig::default()
    };
    let sp = hold_sp();
    let plant = thesis_like_plant(4);
    let mut b = Body::at_rest(sp.p_W);
    b.w_B = Vec3::new(2.0, -1.5, 1.0);
    b.q_WB = quat_from_rpy(0.1, -0.05, 0.3);
    let s = run(&cfg, &plant, b, &sp, &ManualInput::default(), Vec3::zeros(), 20.0);
    let w_at = |t: f64| s.iter().find(|x| x.t_s >= t).unwrap().body.w_B.norm();
    // The rate loop is PI (kp 25, ki 5): the fast pole removes most of the rate within ~0.2 s,
    // the integrator's slow pole (≈ ki/kp = 0.2 /s) removes the remainder.
    println!(
        "rate mode: |w_B| = {:.3} rad/s at 0, {:.2e} at 0.2 s, {:.2e} at 1 s, {:.2e} at 10 s, {:.2e} at 20 s",
        w_at(0.0),
        w_at(0.2),
        w_at(1.0),
        w_at(10.0),
        s.last().unwrap().body.w_B.norm()
    );
    assert!(w_at(1.0) < 0.05 * w_at(0.0));
    assert!(w_at(10.0) < 5e-3);
    assert!(s.last().unwrap().body.w_B.norm() < 1e-3 * w_at(0.0));
}

#[test]
fn constant_horizontal_disturbance_is_rejected_by_the_integrator() {
    let sp = hold_sp();
    let plant = thesis_like_plant(4);
    // A steady push of 1 m/s² · m along (1, −1)/√2 (1.4 m/s² of acceleration would be 8° of tilt).
    let f_W = Vec3::new(1.0, -1.0, 0.0).normalize() * plant.mass_kg * 1.0;
    let cfg = ControlConfig::default();
    let s = run(
        &cfg,
        &plant,
        Body::at_rest(sp.p_W),
        &sp,
        &ManualInput::default(),
        f_W,
        120.0,
    );
    let peak = s.iter().map(|x| (x.body.p_W - sp.p_W).norm()).fold(0.0, f64::max);
    let t5 = settling_time(&s, &sp.p_W, 0.05);
    let (e, _) = hold_errors(&s, &sp.p_W, 100.0);
    // Without the integrator the same push leaves the proportional offset a/kp (1/3 m with the
    // default kp = 3 /s²; it was 1 m with the earlier kp = 1).
    let mut no_i = ControlConfig::default();
    let offset = 1.0 / no_i.pid.position.kp;
    no_i.pid.position.ki = 0.0;
    let s0 = run(
        &no_i,
        &plant,
        Body::at_rest(sp.p_W),
        &sp,
        &ManualInput::default(),
        f_W,
        30.0,
    );
    let (e0, _) = hold_errors(&s0, &sp.p_W, 25.0);
    let e0_min = s0
        .iter()
        .filter(|x| x.t_s >= 25.0)
        .map(|x| (x.body.p_W - sp.p_W).norm())
        .fold(f64::MAX, f64::min);
    println!("disturbance 1 m/s²: peak error {peak:.3} m, within 5 cm from {t5:.1} s, error over 100..120 s ≤ {e:.2e} m; without ki: {e0_min:.3}..{e0:.3} m");
    assert!(e < 0.05, "steady-state error {e} m");
    assert!(
        e0_min > 0.9 * offset,
        "without the integrator the offset a/kp = {offset:.3} m should remain"
    );
}

fn wrench(cmd: Command) -> (f64, Vec3) {
    match cmd {
        Command::Wrench { thrust_n, torque_B } => (thrust_n, torque_B),
        other => panic!("{other:?}"),
    }
}

/// One control period from a level, resting vehicle at `p` with yaw `yaw_rad`.
fn one_step(p: Vec3, yaw_rad: f64) -> (f64, Vec3) {
    let cfg = ControlConfig::default();
    let plant = thesis_like_plant(4);
    let mut b = Body::at_rest(p);
    b.q_WB = quat_from_rpy(0.0, 0.0, yaw_rad);
    let mut st = ControllerState::default();
    wrench(control(
        &cfg,
        &plant,
        &mut st,
        &b.obs(0.0),
        &hold_sp(),
        &ManualInput::default(),
    ))
}

#[test]
fn signs_of_the_commanded_torques_and_thrust() {
    let hover = thesis_like_plant(4).mass_kg * G;
    // Displaced +x ⇒ tilt toward −x ⇒ negative pitch torque (and no roll).
    let (_, t) = one_step(Vec3::new(1.0, 0.0, 15.0), 0.0);
    assert!(t.y < 0.0 && t.x.abs() < 1e-12, "{t:?}");
    // Displaced +y ⇒ tilt toward −y ⇒ positive roll torque.
    let (_, t) = one_step(Vec3::new(0.0, 1.0, 15.0), 0.0);
    assert!(t.x > 0.0 && t.y.abs() < 1e-12, "{t:?}");
    // Yawed 90° (body x = world +y, body y = world −x), displaced +x: must tilt thrust toward
    // world −x = body +y ⇒ negative roll torque.
    let (_, t) = one_step(Vec3::new(1.0, 0.0, 15.0), std::f64::consts::FRAC_PI_2);
    assert!(t.x < 0.0 && t.y.abs() < 1e-9, "{t:?}");
    // Heading +0.3 rad against a set-point 0 ⇒ negative yaw torque.
    let (_, t) = one_step(Vec3::new(0.0, 0.0, 15.0), 0.3);
    assert!(t.z < 0.0, "{t:?}");
    // Below / above the set-point ⇒ more / less than hover thrust; at it ⇒ exactly hover.
    let (f, _) = one_step(Vec3::new(0.0, 0.0, 14.0), 0.0);
    assert!(f > hover);
    let (f, _) = one_step(Vec3::new(0.0, 0.0, 16.0), 0.0);
    assert!(f < hover);
    let (f, t) = one_step(Vec3::new(0.0, 0.0, 15.0), 0.0);
    assert!((f - hover).abs() < 1e-9 && t.norm() < 1e-12);
}

#[test]
fn position_loop_tilt_is_limited_to_25_degrees() {
    let cfg = ControlConfig::default();
    let sp = hold_sp();
    let plant = thesis_like_plant(4);
    // 100 m away: the tilt must saturate at 25° (plus a small transient overshoot of the inner loops).
    let s = run(
        &cfg,
        &plant,
        Body::at_rest(Vec3::new(100.0, -100.0, 15.0)),
        &sp,
        &ManualInput::default(),
        Vec3::zeros(),
        6.0,
    );
    let max_tilt = s.iter().map(|x| x.body.tilt_deg()).fold(0.0, f64::max);
    println!("100 m x/y offset: max tilt {max_tilt:.2}° (limit 25°)");
    assert!(max_tilt < 26.0 && max_tilt > 24.0);
}

#[test]
fn yaw_stick_moves_the_heading_set_point() {
    let cfg = ControlConfig::default();
    let sp = hold_sp();
    let plant = thesis_like_plant(4);
    // Full stick for 1 s at 90°/s, then centred: the heading should settle near +90°.
    let mut st = ControllerState::default();
    let mut b = Body::at_rest(sp.p_W);
    let (mut f, mut tq) = (0.0, Vec3::zeros());
    for k in 0..8000 {
        let t = k as f64 * PHYS_DT;
        if k % 2 == 0 {
            let manual = ManualInput {
                yaw_rate: if t < 1.0 { 1.0 } else { 0.0 },
                ..Default::default()
            };
            (f, tq) = wrench(control(&cfg, &plant, &mut st, &b.obs(t), &sp, &manual));
        }
        physics_step(&mut b, &plant, f, tq, Vec3::zeros());
    }
    let yaw = b.q_WB.euler_angles().2.to_degrees();
    println!(
        "yaw stick 1 s at full deflection: heading {yaw:.3}° (expect ≈ 90°), held-set-point {:.3}°",
        st.pid.yaw_stick_rad.to_degrees()
    );
    assert!((st.pid.yaw_stick_rad.to_degrees() - 90.0).abs() < 0.2);
    assert!((yaw - 90.0).abs() < 1.0);
}

#[test]
fn holds_with_a_wrong_mass_and_inertia_model() {
    // The controller believes 15 % less mass and 30 % less inertia than the body has: the
    // altitude integrator must make up the missing thrust (≈ 1.5 m/s² of acceleration).
    // It does, but slowly (see the assertion).
    let cfg = ControlConfig::default();
    let sp = hold_sp();
    for n in [3, 8] {
        let truth = thesis_like_plant(n);
        let mut believed = truth;
        believed.mass_kg *= 0.85;
        believed.inertia_diag_kg_m2 *= 0.7;
        let s = run_mismatched(
            &cfg,
            &believed,
            &truth,
            Body::at_rest(Vec3::zeros()),
            &sp,
            &ManualInput::default(),
            Vec3::zeros(),
            40.0,
        );
        let (e10, _) = hold_errors(&s, &sp.p_W, 10.0);
        let (e30, tilt) = hold_errors(&s, &sp.p_W, 30.0);
        let t5 = settling_time(&s, &sp.p_W, 0.05);
        println!("n={n} model mass −15 %, inertia −30 %: max error after 10 s {e10:.3} m, after 30 s {e30:.2e} m (tilt {tilt:.1e}°), within 5 cm from {t5:.1} s");
        // Weak point, pinned as measured: with the default altitude ki = 0.2 the integrator's slow
        // pole (≈ 0.05 /s) removes a 15 % mass error only over about a minute.
        assert!(e30 < 0.15 && e30 < 0.5 * e10 && tilt < 1.0);
    }
}
