//! `thesis-pid`: Algorithm 2 bit for bit, its faithful first-frame kick, the ±25° position limit
//! and the signs of the wiring in our frames.
#![allow(non_snake_case)]

use gustlab_core::config::{ControlConfig, ControllerKind, PidGains};
use gustlab_core::control::thesis_pid::{attitude_reference_deg, ThesisPid, ThesisPidState};
use gustlab_core::control::{control, Command, ControlPlant, ControllerState, ManualInput, Observation, Setpoint};
use gustlab_core::math::{quat_from_rpy, Quat, Vec3};

/// Literal re-implementation of Algorithm 2 (thesis §6), written independently of the crate.
struct Alg2 {
    kp: f64,
    ki: f64,
    kd: f64,
    integral: f64,
    prev_error: f64,
}

impl Alg2 {
    #[allow(clippy::assign_op_pattern)] // written as the thesis writes it
    fn control(&mut self, output_value: f64, reference_value: f64) -> f64 {
        let error = reference_value - output_value;
        self.integral = self.integral + error;
        let derivate = error - self.prev_error;
        self.prev_error = error;
        self.kp * error + self.ki * self.integral + self.kd * derivate
    }
}

/// SplitMix64 → uniform in [−scale, scale).
struct Rng(u64);
impl Rng {
    fn next(&mut self, scale: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        ((z >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * scale
    }
}

fn plant() -> ControlPlant {
    ControlPlant {
        mass_kg: 0.7,
        inertia_diag_kg_m2: Vec3::new(0.006, 0.006, 0.012),
        gravity_mps2: 9.81,
        max_thrust_n: 32.4,
        dt_s: 0.02,
        motor_time_constant_s: 0.03,
        max_torque_B_nm: Vec3::repeat(f64::INFINITY),
        n_rotors: 4,
        cos_tilt: 1.0,
        thesis_thrust_max_n: 10.0,
        thesis_torque_input_max: 100.0,
    }
}

fn thesis_cfg() -> ControlConfig {
    ControlConfig {
        controller: ControllerKind::ThesisPid,
        ..ControlConfig::default()
    }
}

fn obs_at(p: Vec3, q: Quat) -> Observation {
    Observation {
        t_s: 0.0,
        p_W: p,
        v_W: Vec3::zeros(),
        q_WB: q,
        w_B: Vec3::zeros(),
    }
}

fn thesis(cmd: Command) -> (f64, Vec3) {
    match cmd {
        Command::Thesis {
            thrust_per_rotor_n,
            torque_units_B,
        } => (thrust_per_rotor_n, torque_units_B),
        other => panic!("{other:?}"),
    }
}

#[test]
fn algorithm_2_matches_a_literal_reimplementation_bit_for_bit() {
    let mut rng = Rng(42);
    for _ in 0..20 {
        let g = PidGains::new(rng.next(10.0).abs(), rng.next(0.01).abs(), rng.next(100.0).abs());
        let mut ours = ThesisPid::default();
        let mut lit = Alg2 {
            kp: g.kp,
            ki: g.ki,
            kd: g.kd,
            integral: 0.0,
            prev_error: 0.0,
        };
        for _ in 0..1000 {
            let (out, r) = (rng.next(50.0), rng.next(50.0));
            let a = ours.control(&g, out, r);
            let b = lit.control(out, r);
            assert_eq!(a.to_bits(), b.to_bits());
        }
    }
}

#[test]
fn altitude_loop_through_control_is_algorithm_2_bit_for_bit() {
    // Small errors so f_t stays inside [0, 10] N and the clamp does not hide anything.
    let cfg = thesis_cfg();
    let pl = plant();
    let sp = Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    };
    let g = cfg.thesis_pid.altitude;
    let mut lit = Alg2 {
        kp: g.kp,
        ki: g.ki,
        kd: g.kd,
        integral: 0.0,
        prev_error: 0.0,
    };
    let mut st = ControllerState::default();
    let mut rng = Rng(7);
    let mut z = 15.0;
    let mut checked = 0;
    for _ in 0..500 {
        z += rng.next(0.01);
        let (f, _) = thesis(control(
            &cfg,
            &pl,
            &mut st,
            &obs_at(Vec3::new(0.0, 0.0, z), Quat::identity()),
            &sp,
            &ManualInput::default(),
        ));
        let want = lit.control(z, 15.0);
        if (0.0..=10.0).contains(&want) {
            assert_eq!(f.to_bits(), want.to_bits());
            checked += 1;
        } else {
            assert_eq!(f, want.clamp(0.0, 10.0));
        }
    }
    assert!(checked > 100, "only {checked} unclamped frames");
}

#[test]
fn first_frame_derivative_kick_is_present_and_position_output_limited_to_25_deg() {
    let cfg = thesis_cfg();
    let sp = Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    };
    let mut st = ThesisPidState::default();
    let o = obs_at(Vec3::new(0.2, 0.0, 15.0), Quat::identity());
    // Frame 1: error −0.2, derivate −0.2 − 0: 5·(−0.2) + 50·(−0.2) = −11° (the kick: 10° of it).
    let (_, pitch1) = attitude_reference_deg(&cfg, &mut st, &o, &sp, &ManualInput::default());
    assert!((pitch1 + 11.0).abs() < 1e-12, "{pitch1}");
    // Frame 2, same position: derivate 0 ⇒ −1°.
    let (_, pitch2) = attitude_reference_deg(&cfg, &mut st, &o, &sp, &ManualInput::default());
    assert!((pitch2 + 1.0).abs() < 1e-12, "{pitch2}");
    // A 100 m offset: output limited to ±25°.
    for (p, roll_want, pitch_want) in [
        (Vec3::new(100.0, 0.0, 15.0), 0.0, -25.0),
        (Vec3::new(-100.0, 0.0, 15.0), 0.0, 25.0),
        (Vec3::new(0.0, 100.0, 15.0), 25.0, 0.0),
        (Vec3::new(0.0, -100.0, 15.0), -25.0, 0.0),
    ] {
        let mut st = ThesisPidState::default();
        for _ in 0..10 {
            let (r, pi) = attitude_reference_deg(
                &cfg,
                &mut st,
                &obs_at(p, Quat::identity()),
                &sp,
                &ManualInput::default(),
            );
            assert_eq!((r, pi), (roll_want, pitch_want), "at {p:?}");
        }
    }
}

#[test]
fn signs_displaced_x_pitches_back_displaced_y_rolls_back() {
    let cfg = thesis_cfg();
    let pl = plant();
    let sp = Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    };
    // +x ⇒ negative pitch reference ⇒ (level vehicle) negative pitch torque; roll untouched.
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(Vec3::new(0.1, 0.0, 15.0), Quat::identity()),
        &sp,
        &ManualInput::default(),
    ));
    assert!(t.y < 0.0 && t.x == 0.0 && t.z == 0.0, "{t:?}");
    // +y ⇒ positive roll reference ⇒ positive roll torque.
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(Vec3::new(0.0, 0.1, 15.0), Quat::identity()),
        &sp,
        &ManualInput::default(),
    ));
    assert!(t.x > 0.0 && t.y == 0.0, "{t:?}");
    // Rolled +5° at the set-point ⇒ negative roll torque (back to level).
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(sp.p_W, quat_from_rpy(5f64.to_radians(), 0.0, 0.0)),
        &sp,
        &ManualInput::default(),
    ));
    assert!(t.x < 0.0, "{t:?}");
    // Below the set-point ⇒ positive thrust; far above ⇒ 0 (clamped, never negative).
    let mut st = ControllerState::default();
    let (f, _) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(Vec3::new(0.0, 0.0, 14.0), Quat::identity()),
        &sp,
        &ManualInput::default(),
    ));
    assert_eq!(f, 10.0);
    let mut st = ControllerState::default();
    let (f, _) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(Vec3::new(0.0, 0.0, 30.0), Quat::identity()),
        &sp,
        &ManualInput::default(),
    ));
    assert_eq!(f, 0.0);
}

#[test]
fn attitude_torque_is_applied_in_world_axes() {
    // Yawed 90°: a world-x torque is a body −y torque. Position hold off, sticks centred, so the
    // roll reference is 0 and a +5° roll gives τ_W = (PID(5°→0), PID(0→0), 0).
    let mut cfg = thesis_cfg();
    cfg.keep_position = false;
    let pl = plant();
    let sp = Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    };
    let q = quat_from_rpy(5f64.to_radians(), 0.0, std::f64::consts::FRAC_PI_2);
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(
        &cfg,
        &pl,
        &mut st,
        &obs_at(sp.p_W, q),
        &sp,
        &ManualInput::default(),
    ));
    let (roll, pitch, _) = q.euler_angles();
    let g = cfg.thesis_pid.attitude;
    let mut ax = Alg2 {
        kp: g.kp,
        ki: g.ki,
        kd: g.kd,
        integral: 0.0,
        prev_error: 0.0,
    };
    let mut ay = Alg2 {
        kp: g.kp,
        ki: g.ki,
        kd: g.kd,
        integral: 0.0,
        prev_error: 0.0,
    };
    let tau_W = Vec3::new(
        ax.control(roll.to_degrees(), 0.0),
        ay.control(pitch.to_degrees(), 0.0),
        0.0,
    );
    let want = (q.inverse() * tau_W).map(|x| x.clamp(-100.0, 100.0));
    assert!((t - want).norm() < 1e-9, "{t:?} vs {want:?}");
    assert!(t.y > 0.0 && t.x.abs() < 1e-9, "{t:?}"); // world −x torque component ↦ body +y
}

#[test]
fn yaw_is_unregulated_by_default_and_damped_when_configured() {
    let mut cfg = thesis_cfg();
    let pl = plant();
    let sp = Setpoint {
        p_W: Vec3::new(0.0, 0.0, 15.0),
        yaw_rad: 0.0,
    };
    let mut o = obs_at(sp.p_W, Quat::identity());
    o.w_B = Vec3::new(0.0, 0.0, 1.0);
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(&cfg, &pl, &mut st, &o, &sp, &ManualInput::default()));
    assert_eq!(t.z, 0.0);
    cfg.thesis_pid.yaw = PidGains::new(1.0, 0.0, 0.0);
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(&cfg, &pl, &mut st, &o, &sp, &ManualInput::default()));
    // 1 rad/s at 50 Hz = 1.1459°/frame ⇒ −1.1459 units.
    assert!((t.z + 1f64.to_degrees() * 0.02).abs() < 1e-12, "{t:?}");
    // Manual yaw stick adds raw_yaw in body axes; torque components are clamped to ±100.
    let manual = ManualInput {
        yaw_rate: 1.0,
        roll: -1.0,
        ..Default::default()
    };
    let mut st = ControllerState::default();
    let (_, t) = thesis(control(&cfg, &pl, &mut st, &o, &sp, &manual));
    assert!(
        (t.z - (100.0 - 1.1459155902616465)).abs() < 1e-9 && t.x == -100.0,
        "{t:?}"
    );
}

#[test]
fn manual_thrust_when_altitude_hold_is_off() {
    let mut cfg = thesis_cfg();
    cfg.keep_altitude = false;
    let mut st = ControllerState::default();
    let manual = ManualInput {
        thrust: 0.37,
        ..Default::default()
    };
    let sp = Setpoint {
        p_W: Vec3::zeros(),
        yaw_rad: 0.0,
    };
    let (f, _) = thesis(control(
        &cfg,
        &plant(),
        &mut st,
        &obs_at(Vec3::zeros(), Quat::identity()),
        &sp,
        &manual,
    ));
    assert!((f - 3.7).abs() < 1e-12);
}
