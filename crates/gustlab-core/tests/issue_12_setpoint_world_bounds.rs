//! Issue 12: a set-point of 1e308 m was accepted; the vehicle's δ_pos overflowed to inf while its
//! status stayed ok. Set-points must lie inside the world, |x| ≤ WORLD_HALF_SIZE_M (the schema's
//! bound, well inside the one beyond which a vehicle counts as diverged).

use gustlab_core::config::SimConfig;
use gustlab_core::physics::finish::MAX_POSITION_M;
use gustlab_core::schema::WORLD_HALF_SIZE_M;

fn with_setpoint(sp: [f64; 3]) -> SimConfig {
    let mut c = SimConfig::default();
    c.control.setpoint_position_m = sp;
    c
}

#[test]
fn setpoints_inside_the_world_are_accepted() {
    for sp in [[0.0, 0.0, 15.0], [WORLD_HALF_SIZE_M, -WORLD_HALF_SIZE_M, 0.0]] {
        with_setpoint(sp).validate().unwrap();
    }
}

#[test]
fn setpoints_outside_the_world_name_the_component_and_the_bound() {
    for (sp, field) in [
        ([1e308, 0.0, 1.0], "control.setpoint_position_m[0]"),
        (
            [0.0, -1.000001 * WORLD_HALF_SIZE_M, 1.0],
            "control.setpoint_position_m[1]",
        ),
        ([0.0, 0.0, f64::INFINITY], "control.setpoint_position_m[2]"),
    ] {
        let err = with_setpoint(sp).validate().unwrap_err();
        assert_eq!(err.field, field);
        let finite = sp.iter().all(|x| x.is_finite());
        let bound = format!("{WORLD_HALF_SIZE_M}");
        assert!(!finite || err.message.contains(&bound), "{}", err.message);
    }
}

// A set-point at the world's edge must not already count as diverged.
const _: () = assert!(WORLD_HALF_SIZE_M < MAX_POSITION_M);
