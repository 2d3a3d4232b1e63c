//! Shared helpers for the integration tests (included with `mod common;`).
#![allow(dead_code)]

use gustlab_core::config::{ControllerKind, SimConfig};

/// Physical fidelity, no wind, no drag, no damping, open loop: the bare rigid body + rotors.
pub fn bare_config(rotors: usize, tilt_deg: f64) -> SimConfig {
    let mut c = SimConfig::default();
    c.airframe.rotors = rotors;
    c.airframe.tilt_deg = tilt_deg;
    c.airframe.yaw_servo.enabled = rotors == 3;
    c.aero.drag_quadratic = [0.0; 3];
    c.aero.drag_linear = [0.0; 3];
    c.aero.angular_damping = [0.0; 3];
    c.control.controller = ControllerKind::OpenLoop;
    c
}
