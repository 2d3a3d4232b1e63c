//! dt-awareness of the PID element: the same gains at 100 Hz and 1000 Hz give nearly the same
//! closed-loop response (the thesis's frame-based PID does not — shown for contrast).

use gustlab_core::config::PidGains;
use gustlab_core::control::pid_element::{Derivative, PidParams, PidState};
use gustlab_core::control::thesis_pid::ThesisPid;

const TAU: f64 = 0.5; // plant time constant, s
const GAIN: f64 = 1.0; // plant gain
const SUB_DT: f64 = 1e-4; // plant integration step, s (exact discretisation of ẏ = (K u − y)/τ)
const T_END: f64 = 5.0;

/// Step response y(t) sampled every 10 ms; `ctrl(y, dt) -> u` runs at period `dt`.
fn response(ctrl_dt: f64, mut ctrl: impl FnMut(f64) -> f64) -> Vec<f64> {
    let sub = (ctrl_dt / SUB_DT).round() as usize;
    let decay = (-SUB_DT / TAU).exp();
    let mut y = 0.0;
    let mut u = 0.0;
    let mut out = Vec::new();
    let steps = (T_END / SUB_DT).round() as usize;
    for k in 0..steps {
        if k % sub == 0 {
            u = ctrl(y);
        }
        if k % 100 == 0 {
            out.push(y);
        }
        y = GAIN * u + (y - GAIN * u) * decay;
    }
    out
}

fn dt_aware(ctrl_dt: f64) -> Vec<f64> {
    let prm = PidParams::symmetric(PidGains::new(4.0, 4.0, 0.1), ctrl_dt, 50.0, 0.5, 20.0);
    let mut s = PidState::default();
    response(ctrl_dt, |y| s.update(&prm, 1.0 - y, Derivative::Difference(y)))
}

#[test]
fn same_response_at_100_hz_and_1000_hz() {
    let a = dt_aware(0.01);
    let b = dt_aware(0.001);
    let max_diff = a.iter().zip(&b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    let final_err = (b.last().unwrap() - 1.0).abs();
    // Frame-based Algorithm 2 with the same numbers, for contrast (not asserted beyond "worse").
    let thesis = |dt: f64| {
        let g = PidGains::new(4.0, 4.0 * 0.01, 0.1 / 0.01); // tuned to match at 100 Hz
        let mut p = ThesisPid::default();
        response(dt, |y| p.control(&g, y, 1.0).clamp(-50.0, 50.0))
    };
    let (ta, tb) = (thesis(0.01), thesis(0.001));
    let thesis_diff = ta.iter().zip(&tb).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    println!("unit step: max |y_100Hz − y_1000Hz| = {max_diff:.4} (dt-aware), {thesis_diff:.4} (frame-based); final error {final_err:.2e}");
    assert!(max_diff < 0.03, "dt-aware responses differ by {max_diff}");
    assert!(final_err < 5e-3);
    assert!(thesis_diff > 3.0 * max_diff);
}
