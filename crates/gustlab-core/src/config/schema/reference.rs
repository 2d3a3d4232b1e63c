//! The schema of the reference section: what the position loops track.

use super::fields::*;

/// Most waypoints of one reference.
pub const MAX_WAYPOINTS: usize = 256;

pub const WAYPOINT: StructSpec = StructSpec {
    name: "WaypointConfig",
    tag: None,
    doc: "One waypoint: an offset from the set-point",
    fields: &[F::new(
        "offset_m",
        Vec3(WORLD),
        "m",
        "Offset from control.setpoint_position_m, world frame",
    )],
};

/// The reference shapes (config value, description), in `ReferenceKind` order.
pub const REFERENCE_TYPES: &[&str] = &["hover", "waypoints", "circle", "lemniscate"];

pub const REFERENCE: StructSpec = StructSpec {
    name: "ReferenceConfig",
    tag: None,
    doc: "What the position loops track: the set-point (hover), waypoints, a circle or a figure-8, placed at the set-point",
    fields: &[
        F::new(
            "type",
            Kind::Enum(REFERENCE_TYPES),
            "–",
            "\"hover\" (hold the set-point), \"waypoints\" (minimum-jerk legs through the waypoints at speed_mps), \"circle\" or \"lemniscate\" (figure-8 of Gerono: x = r·sin θ, y = r/2·sin 2θ), each starting at the set-point at rest",
        ),
        F::new(
            "radius_m",
            pos(10_000.0),
            "m",
            "Circle radius, or the figure-8's half length along x",
        ),
        F::new("period_s", closed(0.1, 1.0e6), "s", "Time of one lap (circle, figure-8)"),
        F::new(
            "start_s",
            nonneg(1.0e6),
            "s",
            "Time at which the reference leaves the set-point (it holds the set-point before)",
        ),
        F::new(
            "ramp_s",
            nonneg(1.0e4),
            "s",
            "Circle, figure-8: the lap speed is reached smoothly over this time (0 = at once)",
        ),
        F::new("speed_mps", pos(100.0), "m/s", "Waypoints: peak speed of each leg"),
        F::new(
            "waypoints",
            Kind::List {
                item: &WAYPOINT,
                max_items: MAX_WAYPOINTS,
            },
            "list",
            "Waypoints ([[reference.waypoints]] tables with offset_m), in order",
        ),
    ],
};
