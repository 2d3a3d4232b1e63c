//! Shared test fixture: an idealised rigid body (point mass + rigid-body rotation) that applies a
//! commanded wrench exactly, stepped semi-implicitly at 1 kHz, with the controller at 500 Hz.
#![allow(dead_code, non_snake_case)]

use gustlab_core::config::{ControlConfig, ControllerKind};
use gustlab_core::control::{control, Command, ControlPlant, ControllerState, ManualInput, Observation, Setpoint};
use gustlab_core::math::{Quat, Vec3};

pub const G: f64 = 9.81;
pub const PHYS_DT: f64 = 0.001;
pub const CTRL_DT: f64 = 0.002;

/// A plant resembling a thesis multicopter with `n` rotors: m = 0.2 + 0.125 n kg,
/// J ≈ (0.5, 0.5, 1)·n·0.125·0.15² + a 0.2 kg 10×10×5 cm centre box; 8.1 N per rotor.
pub fn thesis_like_plant(n: usize) -> ControlPlant {
    let nf = n as f64;
    let arms = nf * 0.125 * 0.15 * 0.15;
    let box_xy = 0.2 / 12.0 * (0.1 * 0.1 + 0.05 * 0.05);
    let box_z = 0.2 / 12.0 * (0.1 * 0.1 + 0.1 * 0.1);
    ControlPlant {
        mass_kg: 0.2 + 0.125 * nf,
        inertia_diag_kg_m2: Vec3::new(0.5 * arms + box_xy, 0.5 * arms + box_xy, arms + box_z),
        gravity_mps2: G,
        max_thrust_n: nf * 8.1,
        dt_s: CTRL_DT,
        motor_time_constant_s: 0.03,
        max_torque_B_nm: Vec3::repeat(f64::INFINITY),
        n_rotors: n,
        cos_tilt: 1.0,
        thesis_thrust_max_n: 10.0,
        thesis_torque_input_max: 100.0,
    }
}

#[derive(Clone, Copy, Debug)]
pub struct Body {
    pub p_W: Vec3,
    pub v_W: Vec3,
    pub q_WB: Quat,
    pub w_B: Vec3,
}

impl Body {
    pub fn at_rest(p_W: Vec3) -> Self {
        Self {
            p_W,
            v_W: Vec3::zeros(),
            q_WB: Quat::identity(),
            w_B: Vec3::zeros(),
        }
    }
    pub fn obs(&self, t_s: f64) -> Observation {
        Observation {
            t_s,
            p_W: self.p_W,
            v_W: self.v_W,
            q_WB: self.q_WB,
            w_B: self.w_B,
        }
    }
    pub fn tilt_deg(&self) -> f64 {
        gustlab_core::math::tilt_angle(&self.q_WB).to_degrees()
    }
}

/// One semi-implicit Euler step applying thrust (body z) and torque (body) exactly,
/// plus a constant world force; the ground z = 0 stops penetration.
pub fn physics_step(b: &mut Body, plant: &ControlPlant, thrust_n: f64, torque_B: Vec3, f_W: Vec3) {
    let m = plant.mass_kg;
    let j = plant.inertia_diag_kg_m2;
    let a_W = b.q_WB * Vec3::new(0.0, 0.0, thrust_n) / m + Vec3::new(0.0, 0.0, -G) + f_W / m;
    b.v_W += a_W * PHYS_DT;
    b.p_W += b.v_W * PHYS_DT;
    let jw = j.component_mul(&b.w_B);
    let w_dot = (torque_B - b.w_B.cross(&jw)).component_div(&j);
    b.w_B += w_dot * PHYS_DT;
    b.q_WB *= Quat::from_scaled_axis(b.w_B * PHYS_DT);
    if b.p_W.z < 0.0 {
        b.p_W.z = 0.0;
        b.v_W.z = b.v_W.z.max(0.0);
    }
}

/// Sample of a closed-loop run.
#[derive(Clone, Copy, Debug)]
pub struct Sample {
    pub t_s: f64,
    pub body: Body,
}

/// Run the cascaded `pid` in closed loop for `t_end` s; returns a sample every control period.
pub fn run(
    cfg: &ControlConfig,
    plant: &ControlPlant,
    body: Body,
    sp: &Setpoint,
    manual: &ManualInput,
    f_W: Vec3,
    t_end: f64,
) -> Vec<Sample> {
    run_mismatched(cfg, plant, plant, body, sp, manual, f_W, t_end)
}

/// As [`run`], but the controller believes `ctrl_plant` while the body follows `true_plant`.
#[allow(clippy::too_many_arguments)]
pub fn run_mismatched(
    cfg: &ControlConfig,
    ctrl_plant: &ControlPlant,
    true_plant: &ControlPlant,
    mut body: Body,
    sp: &Setpoint,
    manual: &ManualInput,
    f_W: Vec3,
    t_end: f64,
) -> Vec<Sample> {
    let plant = ctrl_plant;
    assert_eq!(cfg.controller, ControllerKind::Pid);
    let mut st = ControllerState::default();
    let steps = (t_end / PHYS_DT).round() as usize;
    let every = (CTRL_DT / PHYS_DT).round() as usize;
    let mut out = Vec::with_capacity(steps / every + 1);
    let (mut thrust, mut torque) = (0.0, Vec3::zeros());
    for k in 0..steps {
        let t = k as f64 * PHYS_DT;
        if k % every == 0 {
            match control(cfg, plant, &mut st, &body.obs(t), sp, manual) {
                Command::Wrench { thrust_n, torque_B } => {
                    thrust = thrust_n;
                    torque = torque_B;
                }
                other => panic!("pid returned {other:?}"),
            }
            out.push(Sample { t_s: t, body });
        }
        physics_step(&mut body, true_plant, thrust, torque, f_W);
    }
    out
}

/// Max position error (m) and max tilt (deg) over samples with t ≥ t_from.
pub fn hold_errors(samples: &[Sample], sp: &Vec3, t_from: f64) -> (f64, f64) {
    let mut e: f64 = 0.0;
    let mut tilt: f64 = 0.0;
    for s in samples.iter().filter(|s| s.t_s >= t_from) {
        e = e.max((s.body.p_W - sp).norm());
        tilt = tilt.max(s.body.tilt_deg());
    }
    (e, tilt)
}

/// First time after which the position error stays below `tol` m.
pub fn settling_time(samples: &[Sample], sp: &Vec3, tol: f64) -> f64 {
    let mut t_settle = 0.0;
    for s in samples {
        if (s.body.p_W - sp).norm() >= tol {
            t_settle = s.t_s;
        }
    }
    t_settle
}
