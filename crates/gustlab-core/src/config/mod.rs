//! The resolved vehicle/scenario configuration the engine is built from.
//!
//! This is plain data: every field is SI unless its name says otherwise (`*_deg`), every struct
//! has the documented default and rejects unknown keys. Each field's kind, unit, range and
//! documentation are in [`schema`]; the Python package builds its models from that table
//! (exported with the defaults below), validates the user-facing TOML and hands the engine the
//! fully resolved JSON. [`SimConfig::validate`] is the engine's own last line of defence and
//! never panics.

pub mod schema;
pub mod validate;

use serde::{Deserialize, Serialize};

use crate::error::ConfigError;

/// Which physics and control model the vehicle uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Fidelity {
    /// Rotor-level model: every force and torque comes from the rotors, drag and wind.
    Physical,
    /// The 2013 thesis model: one common thrust along the tilted axes plus a directly applied
    /// torque, damping drag, wind as a force and torque, frame-based PID.
    Thesis,
}

/// Time integrator of the rigid-body + rotor ODE.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Classic 4th-order Runge–Kutta with quaternion renormalisation after each step.
    Rk4,
    /// Semi-implicit (symplectic) Euler: velocities first, then positions with the new velocities.
    SemiImplicit,
}

/// Spin-direction rule for the rotors (seen from above, along +z body).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SpinRule {
    /// Rotor 1 spins counter-clockwise, then alternating. For odd n the last rotor spins like
    /// rotor 1 (counter-clockwise), its neighbour (documented in docs/conventions.md).
    Alternating,
    /// Explicit list of +1 (counter-clockwise) / -1 (clockwise), one per rotor.
    Explicit(Vec<i8>),
}

/// How the total mass is obtained.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MassMode {
    /// m = m_Z + n·m_A + payload (thesis §4.2).
    Parts,
    /// The arm mass is chosen so that m_Z + n·m_A = `total_mass_kg` (thesis §7.3, 500 g).
    ConstantTotal,
}

/// Yaw servo on one rotor (a real tricopter yaws by tilting its tail rotor sideways).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct YawServoConfig {
    /// Whether a servo tilts one rotor about its arm axis. Required for n = 3.
    pub enabled: bool,
    /// Which rotor (1-based, arm 1 = front) sits on the servo.
    pub rotor: usize,
    /// Servo deflection limit, degrees either side.
    pub max_angle_deg: f64,
    /// First-order servo lag, s.
    pub time_constant_s: f64,
}

impl Default for YawServoConfig {
    fn default() -> Self {
        Self {
            enabled: false,
            rotor: 1,
            max_angle_deg: 30.0,
            time_constant_s: 0.02,
        }
    }
}

/// Geometry and mass of the airframe.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AirframeConfig {
    /// Number of rotors n, 3..=12, on equally spaced arms; arm k at (k-1)·360°/n CCW from +x.
    pub rotors: usize,
    /// Distance from the centre of the airframe to each rotor hub, m.
    pub arm_length_m: f64,
    /// Rotor tilt ψ, degrees: positive tilts every thrust axis inward toward the centre.
    pub tilt_deg: f64,
    /// Rotor cant, degrees: the tilted axis is turned toward the arm's +tangent direction by this
    /// angle (a = cos γ·a_tilted + sin γ·t̂; a rotation about the arm when the tilt is zero).
    pub cant_deg: f64,
    /// Spin directions.
    pub spin: SpinRule,
    /// Height of the rotor plane above the centre of mass, m (positive = low centre of gravity).
    pub rotor_height_m: f64,
    /// Centre-body mass m_Z, kg (thesis: 0.2).
    pub center_mass_kg: f64,
    /// Mass of one arm with motor and propeller m_A, kg (thesis: 0.125), as a point at the hub.
    pub arm_mass_kg: f64,
    /// Whether the mass comes from the parts or is held at `total_mass_kg`.
    pub mass_mode: MassMode,
    /// Total mass for [`MassMode::ConstantTotal`], kg (thesis §7.3: 0.5); payload excluded.
    pub total_mass_kg: f64,
    /// Payload point mass at the centre of mass, kg.
    pub payload_kg: f64,
    /// Centre body as a solid box (x, y, z extents), m.
    pub body_size_m: [f64; 3],
    /// Yaw servo (tricopter).
    pub yaw_servo: YawServoConfig,
}

impl Default for AirframeConfig {
    fn default() -> Self {
        Self {
            rotors: 4,
            arm_length_m: 0.15,
            tilt_deg: 0.0,
            cant_deg: 0.0,
            spin: SpinRule::Alternating,
            rotor_height_m: 0.0,
            center_mass_kg: 0.2,
            arm_mass_kg: 0.125,
            mass_mode: MassMode::Parts,
            total_mass_kg: 0.5,
            payload_kg: 0.0,
            body_size_m: [0.10, 0.10, 0.05],
            yaw_servo: YawServoConfig::default(),
        }
    }
}

/// Rotor and motor model: thrust k_f·ω², reaction torque k_m·ω², first-order lag.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct RotorConfig {
    /// Thrust coefficient k_f, N/(rad/s)².
    pub thrust_coefficient: f64,
    /// Reaction-torque coefficient k_m, N·m/(rad/s)².
    pub torque_coefficient: f64,
    /// Motor time constant τ_m, s (first-order lag from commanded to actual speed).
    pub motor_time_constant_s: f64,
    /// Lowest rotor speed, rad/s.
    pub speed_min_rad_s: f64,
    /// Highest rotor speed, rad/s.
    pub speed_max_rad_s: f64,
    /// Propeller radius, m (ground effect, momentum-theory hover power).
    pub prop_radius_m: f64,
    /// Rotor (H-force) drag coefficient k_d, N/((rad/s)·(m/s)): F = −k_d·ω·v_perp; 0 = off.
    pub drag_coefficient: f64,
    /// Cheeseman–Bennett ground effect on thrust near z = 0.
    pub ground_effect: bool,
}

impl Default for RotorConfig {
    fn default() -> Self {
        Self {
            thrust_coefficient: 1.0e-5,
            torque_coefficient: 1.6e-7,
            motor_time_constant_s: 0.03,
            speed_min_rad_s: 0.0,
            speed_max_rad_s: 900.0,
            prop_radius_m: 0.1,
            drag_coefficient: 0.0,
            ground_effect: false,
        }
    }
}

/// Body aerodynamics on the velocity relative to the air, body frame, per axis.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct AeroConfig {
    /// Linear drag, N/(m/s), body x, y, z.
    pub drag_linear: [f64; 3],
    /// Quadratic drag, N/(m/s)², body x, y, z: F = −c·|v|·v per axis.
    pub drag_quadratic: [f64; 3],
    /// Angular damping, N·m/(rad/s), body x, y, z.
    pub angular_damping: [f64; 3],
    /// Air density, kg/m³ (hover power).
    pub air_density_kg_m3: f64,
}

impl Default for AeroConfig {
    fn default() -> Self {
        Self {
            drag_linear: [0.0; 3],
            drag_quadratic: [0.05, 0.05, 0.08],
            angular_damping: [2.0e-4, 2.0e-4, 2.0e-4],
            air_density_kg_m3: 1.225,
        }
    }
}

/// Parameters of the thesis fidelity model (an approximation: PhysX internals are unknown).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct ThesisModelConfig {
    /// Frame rate at which the thesis applied inputs, wind and PID, Hz.
    pub frame_rate_hz: f64,
    /// PhysX-style linear damping, 1/s: dv/dt gains −c·v.
    pub linear_damping_per_s: f64,
    /// PhysX-style angular damping, 1/s: dω/dt gains −c·ω.
    pub angular_damping_per_s: f64,
    /// Limit of the per-rotor thrust input f_t, N.
    pub thrust_max_n: f64,
    /// N·m per unit of the roll/pitch/yaw inputs (the thesis does not state its units).
    pub torque_per_unit_nm: f64,
    /// Limit of the roll, pitch and yaw inputs f_r, f_p, f_y, units.
    pub torque_input_max: f64,
}

impl Default for ThesisModelConfig {
    fn default() -> Self {
        Self {
            frame_rate_hz: 50.0,
            linear_damping_per_s: 0.5,
            angular_damping_per_s: 1.0,
            thrust_max_n: 10.0,
            torque_per_unit_nm: 0.002,
            torque_input_max: 100.0,
        }
    }
}

/// One wind component; the components are summed.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum WindComponentConfig {
    /// Thesis Algorithm 1 (simplex-noise wind, gusts, direction fluctuation, torques).
    Thesis {
        /// Thesis wind direction, degrees (thesis convention; −θ is our azimuth, see conventions).
        direction_deg: f64,
        /// Thesis wind intensity (Table 1: 1.2).
        intensity: f64,
        /// Thesis direction-fluctuation speed (Table 1: 1).
        direction_fluctuation: f64,
        /// Thesis intensity-fluctuation speed (Table 1: 1).
        intensity_fluctuation: f64,
        /// Physical fidelity only: wind speed per unit of intensity, m/s.
        speed_per_intensity_mps: f64,
        /// Noise coordinate advanced per second per unit of fluctuation speed.
        noise_rate_per_s: f64,
    },
    /// A steady wind.
    Constant {
        /// Wind velocity in the world frame, m/s.
        velocity_mps: [f64; 3],
    },
    /// Discrete "1 − cosine" gust (MIL-F-8785C).
    Gust {
        /// Peak gust speed, m/s.
        amplitude_mps: f64,
        /// Azimuth the gust blows toward, degrees CCW from +x.
        direction_deg: f64,
        /// Gust start time, s.
        start_s: f64,
        /// Time from start to the peak, s.
        rise_time_s: f64,
        /// true: the gust stays at its peak (MIL-F-8785C ramp); false: it falls back to zero.
        hold: bool,
    },
    /// Dryden turbulence, MIL-F-8785C / MIL-HDBK-1797 low-altitude model.
    Dryden {
        /// Wind speed at 20 ft (6.1 m), m/s; sets the intensities.
        wind_speed_20ft_mps: f64,
        /// Azimuth the mean wind blows toward, degrees; aligns the u axis.
        direction_deg: f64,
        /// Fixed altitude for scales and intensities, m; negative = use the vehicle's altitude.
        altitude_m: f64,
        /// Lowest airspeed used to turn spatial into temporal scales (hover), m/s.
        min_airspeed_mps: f64,
    },
}

impl WindComponentConfig {
    /// The thesis wind with its Table 1 settings (direction 45° in the thesis convention,
    /// intensity 1.2, both fluctuations 1), 5 m/s of air speed per unit of intensity in the
    /// physical fidelity, and the given noise rate (gustlab's presets use 0.1 per second).
    pub fn thesis_table1(noise_rate_per_s: f64) -> Self {
        WindComponentConfig::Thesis {
            direction_deg: 45.0,
            intensity: 1.2,
            direction_fluctuation: 1.0,
            intensity_fluctuation: 1.0,
            speed_per_intensity_mps: 5.0,
            noise_rate_per_s,
        }
    }
}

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

/// Which controller drives the vehicle.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ControllerKind {
    /// Thesis Algorithm 2, frame-based (no dt).
    ThesisPid,
    /// Cascaded, dt-aware PID with a rate inner loop.
    Pid,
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
        }
    }
}

/// Initial state.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct InitialConfig {
    /// Position of the centre of mass, world, m; z = 0 starts on the ground.
    pub position_m: [f64; 3],
    /// Velocity, world, m/s.
    pub velocity_mps: [f64; 3],
    /// Roll, pitch, yaw (Z-Y-X intrinsic), degrees.
    pub attitude_deg: [f64; 3],
    /// Body rates, rad/s.
    pub body_rates_rad_s: [f64; 3],
    /// Start the rotors at hover speed (true) or at their minimum (false).
    pub rotors_at_hover: bool,
}

impl Default for InitialConfig {
    fn default() -> Self {
        Self {
            position_m: [0.0; 3],
            velocity_mps: [0.0; 3],
            attitude_deg: [0.0; 3],
            body_rates_rad_s: [0.0; 3],
            rotors_at_hover: false,
        }
    }
}

/// Ground plane z = 0 and crash rules.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct GroundConfig {
    /// Whether the ground plane exists.
    pub enabled: bool,
    /// Touching the ground faster than this (m/s, vertical) is a crash.
    pub crash_speed_mps: f64,
    /// Touching the ground tilted more than this (degrees) is a crash.
    pub crash_tilt_deg: f64,
}

impl Default for GroundConfig {
    fn default() -> Self {
        Self {
            enabled: true,
            crash_speed_mps: 3.0,
            crash_tilt_deg: 60.0,
        }
    }
}

/// Motor failure: rotor `rotor` keeps only `thrust_fraction` of its thrust from `time_s` on.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct MotorFailureConfig {
    /// 1-based rotor index.
    pub rotor: usize,
    /// Time of the failure, s.
    pub time_s: f64,
    /// Remaining fraction of thrust and torque, 0..=1.
    pub thrust_fraction: f64,
}

/// Stepping.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimulationConfig {
    /// Physics time step, s.
    pub dt_s: f64,
    pub integrator: Integrator,
    /// Gravitational acceleration, m/s² (acts along −z world).
    pub gravity_mps2: f64,
    /// Update rate of the Dryden turbulence filters, Hz. Default 0 = the control rate
    /// (`control.rate_hz`). Otherwise it must divide the physics rate 1/`dt_s` evenly. Every
    /// 1/`wind_update_hz` s the filters advance over that whole interval (the discretisation is
    /// exact for any interval, so the turbulence statistics do not change) and the turbulence
    /// velocity is held until the next update. The other wind components are evaluated every
    /// physics step (the thesis wind keeps its own `thesis_model.frame_rate_hz`). Set it to
    /// 1/`dt_s` for a turbulence update every physics step.
    pub wind_update_hz: f64,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            integrator: Integrator::Rk4,
            gravity_mps2: 9.81,
            wind_update_hz: 0.0,
        }
    }
}

impl SimulationConfig {
    /// Physics steps per Dryden update (`wind_update_hz`, 0 → `control_rate_hz`); ≥ 1.
    pub fn wind_update_steps(&self, control_rate_hz: f64) -> u64 {
        let hz = if self.wind_update_hz == 0.0 {
            control_rate_hz
        } else {
            self.wind_update_hz
        };
        (1.0 / (self.dt_s * hz)).round().max(1.0) as u64
    }
}

/// Everything needed to build one vehicle in its environment. All vehicles of a batch share it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SimConfig {
    pub fidelity: Fidelity,
    pub airframe: AirframeConfig,
    pub rotor: RotorConfig,
    pub aero: AeroConfig,
    pub thesis_model: ThesisModelConfig,
    pub wind: Vec<WindComponentConfig>,
    pub control: ControlConfig,
    pub initial: InitialConfig,
    pub ground: GroundConfig,
    pub failures: Vec<MotorFailureConfig>,
    pub simulation: SimulationConfig,
}

impl Default for SimConfig {
    fn default() -> Self {
        Self {
            fidelity: Fidelity::Physical,
            airframe: AirframeConfig::default(),
            rotor: RotorConfig::default(),
            aero: AeroConfig::default(),
            thesis_model: ThesisModelConfig::default(),
            wind: Vec::new(),
            control: ControlConfig::default(),
            initial: InitialConfig::default(),
            ground: GroundConfig::default(),
            failures: Vec::new(),
            simulation: SimulationConfig::default(),
        }
    }
}

impl SimConfig {
    /// Parse the JSON the Python package sends; errors name the field path.
    pub fn from_json(text: &str) -> Result<Self, ConfigError> {
        let de = &mut serde_json::Deserializer::from_str(text);
        let cfg: SimConfig = serde_path_to_error::deserialize(de).map_err(|e| {
            let field = e.path().to_string();
            // Inside a wind component serde names only the component; find the field.
            let item = field
                .strip_prefix("wind[")
                .and_then(|rest| rest.strip_suffix(']'))
                .and_then(|i| i.parse::<usize>().ok())
                .and_then(|i| {
                    serde_json::from_str::<serde_json::Value>(text)
                        .ok()?
                        .get("wind")?
                        .get(i)
                        .cloned()
                });
            item.and_then(|v| schema::tagged_item_error(&field, &v, schema::WIND_TYPES))
                .unwrap_or(ConfigError {
                    field,
                    message: e.inner().to_string(),
                })
        })?;
        cfg.validate()?;
        Ok(cfg)
    }

    /// The configuration as JSON (the defaults, for the schema-agreement test).
    pub fn to_json(&self) -> String {
        serde_json::to_string(self).expect("config is always serialisable")
    }
}
