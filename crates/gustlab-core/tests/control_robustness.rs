//! Both controllers: finite output for extreme but finite observations, and no allocation.
#![allow(non_snake_case)]

use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;

use gustlab_core::config::{ControlConfig, ControllerKind};
use gustlab_core::control::{control, Command, ControlPlant, ControllerState, ManualInput, Observation, Setpoint};
use gustlab_core::math::{quat_from_rpy, Quat, Vec3};

thread_local! {
    static ALLOCS: Cell<usize> = const { Cell::new(0) };
}

/// Counts allocations made on the current thread.
struct Counting;
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, l: Layout) -> *mut u8 {
        ALLOCS.with(|c| c.set(c.get() + 1));
        unsafe { System.alloc(l) }
    }
    unsafe fn dealloc(&self, p: *mut u8, l: Layout) {
        unsafe { System.dealloc(p, l) }
    }
}
#[global_allocator]
static A: Counting = Counting;

fn plant() -> ControlPlant {
    ControlPlant {
        mass_kg: 0.7,
        inertia_diag_kg_m2: Vec3::new(0.006, 0.006, 0.012),
        gravity_mps2: 9.81,
        max_thrust_n: 32.4,
        dt_s: 0.002,
        motor_time_constant_s: 0.03,
        max_torque_B_nm: Vec3::repeat(f64::INFINITY),
        n_rotors: 4,
        cos_tilt: 1.0,
        thesis_thrust_max_n: 10.0,
        thesis_torque_input_max: 100.0,
    }
}

fn finite(cmd: &Command) -> bool {
    match *cmd {
        Command::Wrench { thrust_n, torque_B } => thrust_n.is_finite() && torque_B.iter().all(|x| x.is_finite()),
        Command::Thesis {
            thrust_per_rotor_n,
            torque_units_B,
        } => thrust_per_rotor_n.is_finite() && torque_units_B.iter().all(|x| x.is_finite()),
    }
}

fn configs() -> Vec<ControlConfig> {
    let mut v = Vec::new();
    for kind in [ControllerKind::Pid, ControllerKind::ThesisPid, ControllerKind::OpenLoop] {
        for mask in 0..8 {
            v.push(ControlConfig {
                controller: kind,
                keep_attitude: mask & 1 != 0,
                keep_altitude: mask & 2 != 0,
                keep_position: mask & 4 != 0,
                ..ControlConfig::default()
            });
        }
    }
    v
}

#[test]
fn finite_output_for_extreme_finite_observations() {
    let big = [0.0, 1.0, -1.0, 1e6, -1e6, 1e300, -1e300, f64::MAX, f64::MIN];
    let atts = [
        Quat::identity(),
        quat_from_rpy(std::f64::consts::PI, 0.0, 0.0),        // upside down
        quat_from_rpy(0.0, std::f64::consts::FRAC_PI_2, 0.0), // gimbal lock
        quat_from_rpy(0.0, -std::f64::consts::FRAC_PI_2, 1.0),
        quat_from_rpy(3.0, 1.5, -3.1),
    ];
    let sticks = [
        ManualInput::default(),
        ManualInput {
            thrust: 1e9,
            roll: -1e9,
            pitch: 1e300,
            yaw_rate: f64::MAX,
        },
    ];
    let mut n = 0;
    for cfg in configs() {
        for &q in &atts {
            for (i, &x) in big.iter().enumerate() {
                let y = big[(i * 3 + 1) % big.len()];
                for manual in &sticks {
                    let mut st = ControllerState::default();
                    for k in 0..5 {
                        let s = if k % 2 == 0 { 1.0 } else { -1.0 };
                        let obs = Observation {
                            t_s: 0.0,
                            p_W: Vec3::new(x * s, y, -x),
                            v_W: Vec3::new(y, x * s, y),
                            q_WB: q,
                            w_B: Vec3::new(x * s, -y, y * s),
                        };
                        let sp = Setpoint {
                            p_W: Vec3::new(-y, x, 15.0),
                            yaw_rad: x,
                        };
                        let cmd = control(&cfg, &plant(), &mut st, &obs, &sp, manual);
                        assert!(finite(&cmd), "{cfg:?} {obs:?} -> {cmd:?}");
                        n += 1;
                    }
                    // The state stays serialisable (finite) too.
                    assert!(serde_json::to_string(&st).is_ok());
                }
            }
        }
    }
    println!("{n} extreme control calls, all finite");
}

#[test]
fn control_does_not_allocate() {
    let p = plant();
    let cfgs = configs();
    let sp = Setpoint {
        p_W: Vec3::new(1.0, -2.0, 15.0),
        yaw_rad: 0.3,
    };
    let manual = ManualInput {
        thrust: 0.5,
        roll: 0.1,
        pitch: -0.2,
        yaw_rate: 0.3,
    };
    let mut st = ControllerState::default();
    let before = ALLOCS.with(|c| c.get());
    for cfg in &cfgs {
        for k in 0..200 {
            let t = k as f64 * 0.002;
            let obs = Observation {
                t_s: t,
                p_W: Vec3::new(t.sin(), t.cos(), 14.0 + t),
                v_W: Vec3::new(0.1, -0.2, 0.3),
                q_WB: quat_from_rpy(0.1 * t.sin(), -0.2, t),
                w_B: Vec3::new(0.5, -0.1, 0.2),
            };
            std::hint::black_box(control(cfg, &p, &mut st, &obs, &sp, &manual));
        }
    }
    let after = ALLOCS.with(|c| c.get());
    assert_eq!(after - before, 0, "control() allocated");
}
