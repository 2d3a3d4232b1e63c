//! Range checks on a parsed [`SimConfig`]: the engine's own guard, independent of the Python layer.

use crate::config::*;
use crate::error::ConfigError;

fn finite(field: &str, v: f64) -> Result<(), ConfigError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(ConfigError::new(field, format!("got {v}; must be a finite number")))
    }
}

fn in_range(field: &str, v: f64, lo: f64, hi: f64) -> Result<(), ConfigError> {
    finite(field, v)?;
    if v < lo || v > hi {
        return Err(ConfigError::new(field, format!("got {v}; allowed {lo} ..= {hi}")));
    }
    Ok(())
}

fn positive(field: &str, v: f64) -> Result<(), ConfigError> {
    finite(field, v)?;
    if v <= 0.0 {
        return Err(ConfigError::new(field, format!("got {v}; must be > 0")));
    }
    Ok(())
}

fn non_negative(field: &str, v: f64) -> Result<(), ConfigError> {
    finite(field, v)?;
    if v < 0.0 {
        return Err(ConfigError::new(field, format!("got {v}; must be >= 0")));
    }
    Ok(())
}

fn all_finite(field: &str, v: &[f64]) -> Result<(), ConfigError> {
    for (i, x) in v.iter().enumerate() {
        finite(&format!("{field}[{i}]"), *x)?;
    }
    Ok(())
}

fn all_non_negative(field: &str, v: &[f64]) -> Result<(), ConfigError> {
    for (i, x) in v.iter().enumerate() {
        non_negative(&format!("{field}[{i}]"), *x)?;
    }
    Ok(())
}

fn gains(field: &str, g: &PidGains) -> Result<(), ConfigError> {
    non_negative(&format!("{field}.kp"), g.kp)?;
    non_negative(&format!("{field}.ki"), g.ki)?;
    non_negative(&format!("{field}.kd"), g.kd)
}

impl SimConfig {
    /// Check every range the engine relies on. Errors name the field, the value and the range.
    pub fn validate(&self) -> Result<(), ConfigError> {
        let a = &self.airframe;
        if !(3..=12).contains(&a.rotors) {
            return Err(ConfigError::new(
                "airframe.rotors",
                format!("got {}; allowed 3 ..= 12", a.rotors),
            ));
        }
        positive("airframe.arm_length_m", a.arm_length_m)?;
        in_range("airframe.tilt_deg", a.tilt_deg, -60.0, 60.0)?;
        in_range("airframe.cant_deg", a.cant_deg, -45.0, 45.0)?;
        if let SpinRule::Explicit(s) = &a.spin {
            if s.len() != a.rotors {
                return Err(ConfigError::new(
                    "airframe.spin",
                    format!("got {} directions; need one per rotor ({})", s.len(), a.rotors),
                ));
            }
            if let Some(bad) = s.iter().find(|d| **d != 1 && **d != -1) {
                return Err(ConfigError::new(
                    "airframe.spin",
                    format!("got {bad}; each entry must be +1 (ccw) or -1 (cw)"),
                ));
            }
        }
        in_range("airframe.rotor_height_m", a.rotor_height_m, -1.0, 1.0)?;
        positive("airframe.center_mass_kg", a.center_mass_kg)?;
        non_negative("airframe.arm_mass_kg", a.arm_mass_kg)?;
        positive("airframe.total_mass_kg", a.total_mass_kg)?;
        if a.mass_mode == MassMode::ConstantTotal && a.total_mass_kg <= a.center_mass_kg {
            return Err(ConfigError::new(
                "airframe.total_mass_kg",
                format!(
                    "got {}; must exceed airframe.center_mass_kg ({}) in constant_total mode",
                    a.total_mass_kg, a.center_mass_kg
                ),
            ));
        }
        non_negative("airframe.payload_kg", a.payload_kg)?;
        for (i, s) in a.body_size_m.iter().enumerate() {
            positive(&format!("airframe.body_size_m[{i}]"), *s)?;
        }
        let servo = &a.yaw_servo;
        if servo.enabled {
            if servo.rotor < 1 || servo.rotor > a.rotors {
                return Err(ConfigError::new(
                    "airframe.yaw_servo.rotor",
                    format!("got {}; allowed 1 ..= {}", servo.rotor, a.rotors),
                ));
            }
            in_range("airframe.yaw_servo.max_angle_deg", servo.max_angle_deg, 1.0, 60.0)?;
            positive("airframe.yaw_servo.time_constant_s", servo.time_constant_s)?;
        } else if a.rotors == 3 {
            return Err(ConfigError::new(
                "airframe.yaw_servo.enabled",
                "got false; a tricopter (rotors = 3) cannot control yaw without its tail-rotor servo",
            ));
        }

        let r = &self.rotor;
        positive("rotor.thrust_coefficient", r.thrust_coefficient)?;
        non_negative("rotor.torque_coefficient", r.torque_coefficient)?;
        positive("rotor.motor_time_constant_s", r.motor_time_constant_s)?;
        non_negative("rotor.speed_min_rad_s", r.speed_min_rad_s)?;
        positive("rotor.speed_max_rad_s", r.speed_max_rad_s)?;
        if r.speed_max_rad_s <= r.speed_min_rad_s {
            return Err(ConfigError::new(
                "rotor.speed_max_rad_s",
                format!(
                    "got {}; must exceed rotor.speed_min_rad_s ({})",
                    r.speed_max_rad_s, r.speed_min_rad_s
                ),
            ));
        }
        positive("rotor.prop_radius_m", r.prop_radius_m)?;
        non_negative("rotor.drag_coefficient", r.drag_coefficient)?;

        all_non_negative("aero.drag_linear", &self.aero.drag_linear)?;
        all_non_negative("aero.drag_quadratic", &self.aero.drag_quadratic)?;
        all_non_negative("aero.angular_damping", &self.aero.angular_damping)?;
        positive("aero.air_density_kg_m3", self.aero.air_density_kg_m3)?;

        let t = &self.thesis_model;
        in_range("thesis_model.frame_rate_hz", t.frame_rate_hz, 1.0, 10_000.0)?;
        non_negative("thesis_model.linear_damping_per_s", t.linear_damping_per_s)?;
        non_negative("thesis_model.angular_damping_per_s", t.angular_damping_per_s)?;
        positive("thesis_model.thrust_max_n", t.thrust_max_n)?;
        positive("thesis_model.torque_per_unit_nm", t.torque_per_unit_nm)?;
        positive("thesis_model.torque_input_max", t.torque_input_max)?;

        for (i, w) in self.wind.iter().enumerate() {
            Self::validate_wind(&format!("wind[{i}]"), w)?;
        }

        let sim = &self.simulation;
        in_range("simulation.dt_s", sim.dt_s, 1e-5, 0.05)?;
        in_range("simulation.gravity_mps2", sim.gravity_mps2, 0.0, 100.0)?;

        let c = &self.control;
        in_range("control.rate_hz", c.rate_hz, 1.0, 100_000.0)?;
        let ratio = 1.0 / (sim.dt_s * c.rate_hz);
        if !ratio.is_finite() || ratio < 0.999 || (ratio - ratio.round()).abs() > 1e-6 {
            return Err(ConfigError::new(
                "control.rate_hz",
                format!(
                    "got {}; must divide the physics rate 1/simulation.dt_s = {} Hz evenly",
                    c.rate_hz,
                    1.0 / sim.dt_s
                ),
            ));
        }
        if sim.wind_update_hz != 0.0 {
            in_range("simulation.wind_update_hz", sim.wind_update_hz, 1.0, 100_000.0)?;
            let ratio = 1.0 / (sim.dt_s * sim.wind_update_hz);
            if ratio < 0.999 || (ratio - ratio.round()).abs() > 1e-6 {
                return Err(ConfigError::new(
                    "simulation.wind_update_hz",
                    format!(
                        "got {}; must be 0 (= control.rate_hz) or divide the physics rate 1/simulation.dt_s = {} Hz evenly",
                        sim.wind_update_hz,
                        1.0 / sim.dt_s
                    ),
                ));
            }
        }
        all_finite("control.setpoint_position_m", &c.setpoint_position_m)?;
        finite("control.setpoint_yaw_deg", c.setpoint_yaw_deg)?;
        in_range("control.max_tilt_deg", c.max_tilt_deg, 1.0, 80.0)?;
        positive("control.max_yaw_rate_deg_s", c.max_yaw_rate_deg_s)?;
        let p = &c.pid;
        for (name, g) in [
            ("position", &p.position),
            ("altitude", &p.altitude),
            ("attitude", &p.attitude),
            ("yaw", &p.yaw),
            ("rate", &p.rate),
            ("yaw_rate", &p.yaw_rate),
        ] {
            gains(&format!("control.pid.{name}"), g)?;
        }
        positive("control.pid.derivative_cutoff_hz", p.derivative_cutoff_hz)?;
        positive("control.pid.max_horizontal_accel_mps2", p.max_horizontal_accel_mps2)?;
        positive("control.pid.max_rate_rad_s", p.max_rate_rad_s)?;
        in_range(
            "control.pid.integral_limit_fraction",
            p.integral_limit_fraction,
            0.0,
            1.0,
        )?;
        positive("control.pid.max_angular_accel_rad_s2", p.max_angular_accel_rad_s2)?;
        positive("control.pid.max_horizontal_speed_mps", p.max_horizontal_speed_mps)?;
        positive("control.pid.max_vertical_speed_mps", p.max_vertical_speed_mps)?;
        let tp = &c.thesis_pid;
        for (name, g) in [
            ("attitude", &tp.attitude),
            ("altitude", &tp.altitude),
            ("position", &tp.position),
            ("yaw", &tp.yaw),
        ] {
            gains(&format!("control.thesis_pid.{name}"), g)?;
        }

        let ini = &self.initial;
        all_finite("initial.position_m", &ini.position_m)?;
        if self.ground.enabled && ini.position_m[2] < 0.0 {
            return Err(ConfigError::new(
                "initial.position_m[2]",
                format!("got {}; must be >= 0 (above the ground)", ini.position_m[2]),
            ));
        }
        all_finite("initial.velocity_mps", &ini.velocity_mps)?;
        all_finite("initial.attitude_deg", &ini.attitude_deg)?;
        all_finite("initial.body_rates_rad_s", &ini.body_rates_rad_s)?;

        positive("ground.crash_speed_mps", self.ground.crash_speed_mps)?;
        in_range("ground.crash_tilt_deg", self.ground.crash_tilt_deg, 1.0, 180.0)?;

        for (i, f) in self.failures.iter().enumerate() {
            if f.rotor < 1 || f.rotor > a.rotors {
                return Err(ConfigError::new(
                    format!("failures[{i}].rotor"),
                    format!("got {}; allowed 1 ..= {}", f.rotor, a.rotors),
                ));
            }
            non_negative(&format!("failures[{i}].time_s"), f.time_s)?;
            in_range(&format!("failures[{i}].thrust_fraction"), f.thrust_fraction, 0.0, 1.0)?;
        }
        Ok(())
    }

    /// Range checks of one wind component at `path` (e.g. `wind[0]`); also used by `WindModel::new`.
    pub(crate) fn validate_wind(path: &str, w: &WindComponentConfig) -> Result<(), ConfigError> {
        match w {
            WindComponentConfig::Thesis {
                direction_deg,
                intensity,
                direction_fluctuation,
                intensity_fluctuation,
                speed_per_intensity_mps,
                noise_rate_per_s,
            } => {
                finite(&format!("{path}.direction_deg"), *direction_deg)?;
                in_range(&format!("{path}.intensity"), *intensity, 0.0, 100.0)?;
                in_range(
                    &format!("{path}.direction_fluctuation"),
                    *direction_fluctuation,
                    0.0,
                    1000.0,
                )?;
                in_range(
                    &format!("{path}.intensity_fluctuation"),
                    *intensity_fluctuation,
                    0.0,
                    1000.0,
                )?;
                in_range(
                    &format!("{path}.speed_per_intensity_mps"),
                    *speed_per_intensity_mps,
                    0.0,
                    100.0,
                )?;
                in_range(&format!("{path}.noise_rate_per_s"), *noise_rate_per_s, 0.0, 1000.0)
            }
            WindComponentConfig::Constant { velocity_mps } => {
                all_finite(&format!("{path}.velocity_mps"), velocity_mps)?;
                let speed = velocity_mps.iter().map(|x| x * x).sum::<f64>().sqrt();
                in_range(&format!("{path}.velocity_mps (speed)"), speed, 0.0, 100.0)
            }
            WindComponentConfig::Gust {
                amplitude_mps,
                direction_deg,
                start_s,
                rise_time_s,
                ..
            } => {
                in_range(&format!("{path}.amplitude_mps"), *amplitude_mps, 0.0, 100.0)?;
                finite(&format!("{path}.direction_deg"), *direction_deg)?;
                non_negative(&format!("{path}.start_s"), *start_s)?;
                positive(&format!("{path}.rise_time_s"), *rise_time_s)
            }
            WindComponentConfig::Dryden {
                wind_speed_20ft_mps,
                direction_deg,
                altitude_m,
                min_airspeed_mps,
            } => {
                in_range(&format!("{path}.wind_speed_20ft_mps"), *wind_speed_20ft_mps, 0.0, 50.0)?;
                finite(&format!("{path}.direction_deg"), *direction_deg)?;
                in_range(&format!("{path}.altitude_m"), *altitude_m, -1.0, 304.8)?;
                in_range(&format!("{path}.min_airspeed_mps"), *min_airspeed_mps, 0.1, 100.0)
            }
        }
    }
}

#[cfg(test)]
mod wind_update_tests {
    use crate::config::SimConfig;

    #[test]
    fn wind_update_hz_must_divide_the_physics_rate() {
        let mut c = SimConfig::default();
        assert_eq!(c.simulation.wind_update_hz, 0.0, "default: the control rate");
        assert!(c.validate().is_ok());
        assert_eq!(c.simulation.wind_update_steps(c.control.rate_hz), 2);
        c.simulation.wind_update_hz = 1000.0;
        assert!(c.validate().is_ok());
        assert_eq!(c.simulation.wind_update_steps(c.control.rate_hz), 1);
        c.simulation.wind_update_hz = 250.0;
        assert_eq!(c.simulation.wind_update_steps(c.control.rate_hz), 4);
        for bad in [300.0, 2000.0, -1.0, f64::NAN, 0.5] {
            c.simulation.wind_update_hz = bad;
            let e = c.validate().unwrap_err();
            assert!(e.to_string().contains("simulation.wind_update_hz"), "{bad}: {e}");
        }
    }
}
