//! The `[reference]` section: what the position loops track — the set-point itself (the thesis's
//! hover task), waypoints flown at a speed limit, a circle or a figure-8 (lemniscate). Every
//! shape is placed relative to the set-point (`control.setpoint_position_m`) and starts there at
//! rest; `control::reference` evaluates it with its velocity and acceleration.

use serde::{Deserialize, Serialize};

/// The shape of the reference.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ReferenceKind {
    /// Hold the set-point (the thesis task).
    Hover,
    /// Fly from the set-point through `waypoints` (offsets from the set-point), each leg a
    /// minimum-jerk path whose peak speed is `speed_mps`; hold the last one.
    Waypoints,
    /// A horizontal circle of `radius_m` through the set-point, one lap per `period_s`, CCW.
    Circle,
    /// A horizontal figure-8 (lemniscate of Gerono) through the set-point: x = r·sin θ,
    /// y = (r/2)·sin 2θ, one lap per `period_s`.
    Lemniscate,
}

/// One waypoint of a `waypoints` reference.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WaypointConfig {
    /// Offset from the set-point, world frame, m.
    pub offset_m: [f64; 3],
}

/// What the position loops track.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ReferenceConfig {
    #[serde(rename = "type")]
    pub kind: ReferenceKind,
    /// Circle radius, or the figure-8's half length along x, m.
    pub radius_m: f64,
    /// Time of one lap (circle, figure-8), s.
    pub period_s: f64,
    /// Time at which the reference leaves the set-point, s (it holds the set-point before).
    pub start_s: f64,
    /// Circle and figure-8: the lap speed is reached smoothly over this time, s (0 = at once).
    pub ramp_s: f64,
    /// Waypoints: the peak speed of each leg, m/s.
    pub speed_mps: f64,
    /// Waypoints, in order.
    pub waypoints: Vec<WaypointConfig>,
}

impl Default for ReferenceConfig {
    fn default() -> Self {
        Self {
            kind: ReferenceKind::Hover,
            radius_m: 2.0,
            period_s: 10.0,
            start_s: 0.0,
            ramp_s: 2.0,
            speed_mps: 2.0,
            waypoints: Vec::new(),
        }
    }
}
