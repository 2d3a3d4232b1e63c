//! The test-only `hover-hold` controller (`control/hover_hold.rs`, feature `test-controllers`):
//! a controller added as one file plus its registration runs in both widths of the engine. Its
//! lane instance equals its per-vehicle instance bit for bit (scalar kernel vs the portable and
//! AVX2 lane kernels, with lane groups that are and are not full), its memory travels between
//! the vehicle states and the lanes, and it does what it says: the vehicles settle at their
//! set-point altitudes, level.

use gustlab_core::batch::Batch;
use gustlab_core::config::{ControllerKind, SimConfig};
use gustlab_core::control::Setpoint;
use gustlab_core::lanes::{Kernel, LANES};
use gustlab_core::math::{euler_rpy, Vec3};
use gustlab_core::telemetry::Layout;

fn config() -> SimConfig {
    let mut c = SimConfig::default();
    c.control.controller = ControllerKind::HoverHold;
    c.initial.position_m = [0.0, 0.0, 10.0];
    c.initial.attitude_deg = [8.0, -5.0, 0.0];
    c.initial.rotors_at_hover = true;
    c.wind = vec![];
    c
}

/// (telemetry bits, final states' altitude, roll, pitch and the memory's integral) of `n`
/// vehicles flown `seconds` with `kernel`; vehicle i holds 10 + 0.25·i m.
fn run(n: usize, kernel: Kernel, seconds: f64) -> (Vec<u64>, Vec<[f64; 4]>) {
    let mut b = Batch::new(&config(), n, 7, 0, 1).unwrap();
    b.set_kernel(kernel);
    assert_eq!(b.kernel(), Kernel::supported(b.model(), kernel));
    for i in 0..n {
        b.set_setpoint(
            i,
            Setpoint {
                p_W: Vec3::new(0.0, 0.0, 10.0 + 0.25 * i as f64),
                yaw_rad: 0.0,
            },
        );
    }
    let per = (0.01 / b.model().dt_s()).round() as u64;
    let samples = (seconds / 0.01).round() as usize;
    let data = b.record(samples, per, Layout::Full);
    let last = b
        .states()
        .iter()
        .map(|s| {
            let (roll, pitch, _) = euler_rpy(&s.body.attitude());
            [s.body.p_W.z, roll, pitch, s.controller.hover_hold.z_integral_m_s]
        })
        .collect();
    (data.iter().map(|x| x.to_bits()).collect(), last)
}

#[test]
fn hover_hold_runs_in_lanes_bit_for_bit_as_per_vehicle() {
    let m = gustlab_core::model::VehicleModel::new(&config()).unwrap();
    assert!(Kernel::lanes_supported(&m));
    for n in [2usize, LANES, 2 * LANES + 3] {
        let (scalar, _) = run(n, Kernel::Scalar, 2.0);
        for kernel in [Kernel::LanesPortable, Kernel::LanesAvx2] {
            let (lanes, _) = run(n, kernel, 2.0);
            assert!(
                lanes == scalar,
                "n = {n}, {kernel:?}: differs from the per-vehicle path"
            );
        }
    }
}

#[test]
fn hover_hold_settles_level_at_each_set_point() {
    let m = gustlab_core::model::VehicleModel::new(&config()).unwrap();
    let (_, last) = run(2 * LANES + 3, Kernel::best(&m), 20.0);
    for (i, [z, roll, pitch, integral]) in last.iter().enumerate() {
        let z_sp = 10.0 + 0.25 * i as f64;
        assert!((z - z_sp).abs() < 0.01, "vehicle {i}: z = {z}, set-point {z_sp}");
        assert!(
            roll.abs() < 1e-4 && pitch.abs() < 1e-4,
            "vehicle {i}: roll {roll}, pitch {pitch}"
        );
        // The integrator carries the memory across control periods: it is what holds z at the
        // set-point against anything the proportional term leaves (here, nothing at rest, but
        // the climb leaves it non-zero), so the memory really moved between states and lanes.
        assert!(
            integral.is_finite() && *integral != 0.0,
            "vehicle {i}: integral {integral}"
        );
    }
}

#[test]
fn hover_hold_reaches_the_schema_and_the_config_accepts_it() {
    let schema: serde_json::Value = serde_json::from_str(&gustlab_core::config::schema::schema_json()).unwrap();
    let listed = schema["controllers"].as_array().unwrap();
    assert!(listed.iter().any(|c| c["name"] == "hover-hold"), "{listed:?}");
    let control = &schema["structs"]["ControlConfig"]["fields"];
    let field = control
        .as_array()
        .unwrap()
        .iter()
        .find(|f| f["name"] == "controller")
        .unwrap();
    assert!(field.to_string().contains("hover-hold"), "{field}");
    let cfg = SimConfig::from_json(r#"{"control": {"controller": "hover-hold"}}"#).unwrap();
    assert_eq!(cfg.control.controller, ControllerKind::HoverHold);
}
