//! Values that once hung or were accepted as nonsense are refused, naming the field.
//!
//! The hangs: nalgebra's SVD in `Mixer::new` looped forever on an effectiveness matrix with
//! infinite or overflowing entries (`arm_length_m = 1e200 / 1e308`, `thrust_coefficient = 5e-324`
//! so that k_m/k_f = inf). The mixer now refuses such a matrix even when the config range checks
//! are bypassed, and the ranges themselves (`schema.rs`) refuse the values first.

use gustlab_core::airframe::Airframe;
use gustlab_core::allocation::Mixer;
use gustlab_core::config::{Fidelity, SimConfig, WindComponentConfig};
use gustlab_core::model::VehicleModel;
use gustlab_core::schema::MAX_WIND_COMPONENTS;

fn field_of(cfg: &SimConfig) -> String {
    VehicleModel::new(cfg).expect_err("must be refused").field
}

fn tricopter() -> SimConfig {
    let mut c = SimConfig::default();
    c.airframe.rotors = 3;
    c.airframe.yaw_servo.enabled = true;
    c
}

#[test]
fn the_mixer_refuses_an_overflowing_layout_instead_of_looping() {
    for arm in [1e200, 1e308] {
        let mut c = tricopter();
        c.airframe.arm_length_m = arm;
        let af = Airframe::new(&c.airframe).expect("the airframe itself has no range checks");
        let e = Mixer::new(&af, 1e-5, 1.6e-7, 0.0, 8.1).expect_err("overflowing layout");
        assert_eq!(e.field, "airframe.arm_length_m", "{e}");
    }
    let af = Airframe::new(&SimConfig::default().airframe).unwrap();
    let e = Mixer::new(&af, 5e-324, 1.6e-7, 0.0, 8.1).expect_err("k_m/k_f = inf");
    assert_eq!(e.field, "rotor.thrust_coefficient", "{e}");
}

#[test]
fn values_that_hung_are_refused_by_their_range() {
    let mut c = SimConfig::default();
    c.rotor.thrust_coefficient = 5e-324;
    assert_eq!(field_of(&c), "rotor.thrust_coefficient");
    for arm in [1e15, 1e200, 1e308] {
        let mut c = tricopter();
        c.airframe.arm_length_m = arm;
        assert_eq!(field_of(&c), "airframe.arm_length_m", "arm {arm}");
    }
}

#[test]
fn a_huge_mass_is_blamed_on_the_mass_not_on_the_rotors() {
    let mut c = SimConfig::default();
    c.airframe.center_mass_kg = 1e308;
    assert_eq!(field_of(&c), "airframe.center_mass_kg");
    let mut c = SimConfig::default();
    c.airframe.payload_kg = 1e9;
    c.fidelity = Fidelity::Thesis;
    assert_eq!(field_of(&c), "airframe.payload_kg");
}

#[test]
fn a_minimum_rotor_speed_above_hover_is_refused() {
    let mut c = SimConfig::default();
    let hover = VehicleModel::new(&c).unwrap().hover_speed_rad_s;
    c.rotor.speed_min_rad_s = hover * 1.01;
    let e = VehicleModel::new(&c).unwrap_err();
    assert_eq!(e.field, "rotor.speed_min_rad_s", "{e}");
    assert!(e.message.contains("hover speed"), "{e}");
    c.rotor.speed_min_rad_s = hover * 0.9;
    assert!(VehicleModel::new(&c).is_ok(), "below hover is fine");
}

#[test]
fn thin_air_and_a_crowd_of_wind_components_are_refused() {
    let mut c = SimConfig::default();
    c.aero.air_density_kg_m3 = 1e-300;
    assert_eq!(field_of(&c), "aero.air_density_kg_m3");
    let mut c = SimConfig {
        wind: vec![
            WindComponentConfig::Constant {
                velocity_mps: [3.0, 0.0, 0.0]
            };
            MAX_WIND_COMPONENTS + 1
        ],
        ..Default::default()
    };
    let e = VehicleModel::new(&c).unwrap_err();
    assert_eq!(e.field, "wind", "{e}");
    assert!(e.message.contains(&MAX_WIND_COMPONENTS.to_string()), "{e}");
    c.wind.truncate(MAX_WIND_COMPONENTS);
    assert!(
        VehicleModel::new(&c).is_ok(),
        "{MAX_WIND_COMPONENTS} components are allowed"
    );
}
