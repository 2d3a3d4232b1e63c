//! The `[control]` section: controller, modes, set-points and the controllers' gains.

use serde::{Deserialize, Serialize};

/// Per-loop gains of a PID element.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PidGains {
    pub kp: f64,
    pub ki: f64,
    pub kd: f64,
}

impl Default for PidGains {
    fn default() -> Self {
        Self {
            kp: 0.0,
            ki: 0.0,
            kd: 0.0,
        }
    }
}

impl PidGains {
    pub const fn new(kp: f64, ki: f64, kd: f64) -> Self {
        Self { kp, ki, kd }
    }
}

/// Gains of the cascaded, dt-aware `pid` controller.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct CascadedPidConfig {
    /// Horizontal position error (m) → acceleration command (m/s²).
    pub position: PidGains,
    /// Altitude error (m) → vertical acceleration command (m/s²).
    pub altitude: PidGains,
    /// Roll/pitch angle error (rad) → body-rate command (rad/s); kp only is the usual choice.
    pub attitude: PidGains,
    /// Yaw angle error (rad) → yaw-rate command (rad/s).
    pub yaw: PidGains,
    /// Roll/pitch rate error (rad/s) → angular acceleration (rad/s²), scaled by inertia.
    pub rate: PidGains,
    /// Yaw-rate error (rad/s) → angular acceleration (rad/s²), scaled by inertia.
    pub yaw_rate: PidGains,
    /// Cut-off of the first-order filter on every derivative term, Hz.
    pub derivative_cutoff_hz: f64,
    /// Limit on the commanded horizontal speed-free acceleration, m/s².
    pub max_horizontal_accel_mps2: f64,
    /// Limit on body-rate commands, rad/s.
    pub max_rate_rad_s: f64,
    /// Integrator clamp as a fraction of the loop's output limit.
    pub integral_limit_fraction: f64,
    /// Limit on the rate loop's angular-acceleration command, rad/s² (default 200; the mixer
    /// still saturates at what the rotors can give). Sets the rate integrators' clamp too.
    pub max_angular_accel_rad_s2: f64,
    /// Approach-speed leash of the position loop, m/s: the horizontal error fed to the loop is
    /// limited to kd·v/kp (its steady approach speed is then ≤ v) and the integrator holds while
    /// the leash is active. Without it a large set-point step overshoots badly.
    pub max_horizontal_speed_mps: f64,
    /// Approach-speed leash of the altitude loop, m/s (as `max_horizontal_speed_mps`); the
    /// downward braking is limited to 0.8 g, so an unleashed 15 m climb overshoots by metres.
    pub max_vertical_speed_mps: f64,
}

impl Default for CascadedPidConfig {
    fn default() -> Self {
        Self {
            position: PidGains::new(3.0, 1.0, 3.0),
            altitude: PidGains::new(4.0, 0.2, 3.0),
            attitude: PidGains::new(8.0, 0.0, 0.0),
            yaw: PidGains::new(3.0, 0.0, 0.0),
            rate: PidGains::new(25.0, 5.0, 0.0),
            yaw_rate: PidGains::new(10.0, 1.0, 0.0),
            derivative_cutoff_hz: 20.0,
            max_horizontal_accel_mps2: 6.0,
            max_rate_rad_s: 6.0,
            integral_limit_fraction: 0.5,
            max_angular_accel_rad_s2: 200.0,
            max_horizontal_speed_mps: 5.0,
            max_vertical_speed_mps: 3.0,
        }
    }
}

/// Gains of the thesis's frame-based PID (Algorithm 2, Table 1).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ThesisPidConfig {
    /// Attitude angle (degrees) → roll/pitch torque input. Table 1: (2, 0.001, 100).
    pub attitude: PidGains,
    /// Altitude (m) → per-rotor thrust input f_t (N). Table 1: (2, 0.001, 50).
    pub altitude: PidGains,
    /// Position (m) → attitude set-point (degrees, limited to ±max_tilt). Table 1: (5, 0, 50).
    pub position: PidGains,
    /// Yaw rate (degrees/frame) → yaw input; the thesis does not regulate yaw (0 = off).
    pub yaw: PidGains,
}

impl Default for ThesisPidConfig {
    fn default() -> Self {
        Self {
            attitude: PidGains::new(2.0, 0.001, 100.0),
            altitude: PidGains::new(2.0, 0.001, 50.0),
            position: PidGains::new(5.0, 0.0, 50.0),
            yaw: PidGains::new(0.0, 0.0, 0.0),
        }
    }
}

/// Gains of the geometric `se3` tracking controller (Lee, Leok & McClamroch 2010), normalised by
/// mass and inertia so that one set flies every airframe (`control/se3.rs` has the equations).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct Se3Config {
    /// Horizontal position PID on the reference: kp 1/s² (error m → m/s²), ki 1/s³, kd 1/s on
    /// the velocity error.
    pub position: PidGains,
    /// Vertical, as `position`.
    pub altitude: PidGains,
    /// Attitude error e_R → angular acceleration, 1/s² (roll, pitch), scaled by inertia.
    pub attitude_kr: f64,
    /// Body-rate error → angular acceleration, 1/s (roll, pitch), scaled by inertia.
    pub rate_kw: f64,
    /// Yaw component of `attitude_kr`, 1/s² (yaw torque is weaker than roll and pitch torque).
    pub yaw_kr: f64,
    /// Yaw component of `rate_kw`, 1/s.
    pub yaw_kw: f64,
    /// Clamp of each integral term, m/s².
    pub integral_limit_mps2: f64,
    /// Approach-speed leash (as `pid`): the horizontal error is limited to kd·v/kp, m/s.
    pub max_horizontal_speed_mps: f64,
    /// Approach-speed leash of the vertical error, m/s.
    pub max_vertical_speed_mps: f64,
    /// Body-rate command at full stick in rate mode (keep_attitude off), rad/s.
    pub max_rate_rad_s: f64,
}

impl Default for Se3Config {
    fn default() -> Self {
        // Position and altitude: the pid's horizontal gains, s³ + 3s² + 3s + 1 = (s + 1)³ (a
        // triple pole at −1 rad/s: no overshoot, and a bias the climb leaves in the integral
        // decays in seconds, not the ~20 s of the pid's altitude ki = 0.2). Attitude: the pid's
        // cascade (8 rad/s per rad into 25 /s: 200 /s² and 25 /s; yaw 3 into 10: 30 and 10).
        Self {
            position: PidGains::new(3.0, 1.0, 3.0),
            altitude: PidGains::new(3.0, 1.0, 3.0),
            attitude_kr: 200.0,
            rate_kw: 25.0,
            yaw_kr: 30.0,
            yaw_kw: 10.0,
            integral_limit_mps2: 3.0,
            max_horizontal_speed_mps: 5.0,
            max_vertical_speed_mps: 3.0,
            max_rate_rad_s: 6.0,
        }
    }
}

/// Gains of the `indi` controller: incremental nonlinear dynamic inversion of the attitude
/// (Smeur, Chu & de Croon 2016) under an incremental loop on linear acceleration (Tal & Karaman
/// 2021); normalised by mass and inertia (`control/indi.rs` has the equations).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct IndiConfig {
    /// Horizontal position PID on the reference → acceleration reference: kp 1/s², ki 1/s³, kd 1/s
    /// on the velocity error (ki 0: the acceleration feedback rejects steady forces).
    pub position: PidGains,
    /// Vertical, as `position`.
    pub altitude: PidGains,
    /// Attitude error e_R → angular-acceleration reference, 1/s² (roll, pitch).
    pub attitude_kr: f64,
    /// Body-rate error → angular-acceleration reference, 1/s (roll, pitch).
    pub rate_kw: f64,
    /// Yaw component of `attitude_kr`, 1/s².
    pub yaw_kr: f64,
    /// Yaw component of `rate_kw`, 1/s.
    pub yaw_kw: f64,
    /// Cut-off of the second-order Butterworth filter on the rates, the velocity and the actuator
    /// model (one filter, so their delays match), Hz; below half the control rate.
    pub filter_cutoff_hz: f64,
    /// Clamp of each integral term, m/s².
    pub integral_limit_mps2: f64,
    /// Approach-speed leash (as `pid`): the horizontal error is limited to kd·v/kp, m/s.
    pub max_horizontal_speed_mps: f64,
    /// Approach-speed leash of the vertical error, m/s.
    pub max_vertical_speed_mps: f64,
    /// Body-rate command at full stick in rate mode (keep_attitude off), rad/s.
    pub max_rate_rad_s: f64,
}

impl Default for IndiConfig {
    fn default() -> Self {
        // Position and altitude: the pid's kp and kd (the same bandwidth; no integral: the
        // acceleration loop cancels what the air adds). Attitude: se3's (the pid's cascade).
        Self {
            position: PidGains::new(3.0, 0.0, 3.0),
            altitude: PidGains::new(4.0, 0.0, 3.0),
            attitude_kr: 200.0,
            rate_kw: 25.0,
            yaw_kr: 30.0,
            yaw_kw: 10.0,
            filter_cutoff_hz: 30.0,
            integral_limit_mps2: 3.0,
            max_horizontal_speed_mps: 5.0,
            max_vertical_speed_mps: 3.0,
            max_rate_rad_s: 6.0,
        }
    }
}

/// Which controller drives the vehicle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Thesis Algorithm 2, frame-based (no dt).
    ThesisPid,
    /// Cascaded, dt-aware PID with a rate inner loop.
    Pid,
    /// Geometric tracking controller on SE(3) (Lee, Leok & McClamroch 2010).
    Se3,
    /// Incremental nonlinear dynamic inversion (Smeur et al. 2016) with an acceleration loop.
    Indi,
    /// No controller: the user sets rotor speeds or a thrust-and-torque request each control step.
    OpenLoop,
    /// Test-only (feature `test-controllers`): holds altitude, level (`control/hover_hold.rs`).
    #[cfg(feature = "test-controllers")]
    HoverHold,
}

/// Control modes, set-points and controller gains.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ControlConfig {
    pub controller: ControllerKind,
    /// Controller rate, Hz; must divide the physics rate (1/dt) evenly.
    pub rate_hz: f64,
    /// Keep attitude (roll and pitch held at their set-points).
    pub keep_attitude: bool,
    /// Keep altitude (collective thrust from the altitude loop).
    pub keep_altitude: bool,
    /// Keep position (roll/pitch set-points from the position loop; needs keep_attitude).
    pub keep_position: bool,
    /// Position set-point, world frame, m.
    pub setpoint_position_m: [f64; 3],
    /// Heading set-point, degrees CCW from +x.
    pub setpoint_yaw_deg: f64,
    /// Tilt limit of the position loop's attitude set-points, degrees (thesis: 25).
    pub max_tilt_deg: f64,
    /// Stick yaw-rate at full deflection, degrees/s.
    pub max_yaw_rate_deg_s: f64,
    pub pid: CascadedPidConfig,
    pub thesis_pid: ThesisPidConfig,
    pub se3: Se3Config,
    pub indi: IndiConfig,
}

impl Default for ControlConfig {
    fn default() -> Self {
        Self {
            controller: ControllerKind::Pid,
            rate_hz: 500.0,
            keep_attitude: true,
            keep_altitude: true,
            keep_position: true,
            setpoint_position_m: [0.0, 0.0, 15.0],
            setpoint_yaw_deg: 0.0,
            max_tilt_deg: 25.0,
            max_yaw_rate_deg_s: 90.0,
            pid: CascadedPidConfig::default(),
            thesis_pid: ThesisPidConfig::default(),
            se3: Se3Config::default(),
            indi: IndiConfig::default(),
        }
    }
}
