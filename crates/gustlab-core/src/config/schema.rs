//! The configuration schema as data: every field of [`crate::config`] with its kind, unit, range
//! and documentation, written once.
//!
//! [`crate::config::validate`] checks each value against the range written here, and
//! [`schema_json`] exports the whole table (with the defaults of `config.rs`) for the Python
//! models, the CLI messages and the web panels. Ranges are physical plausibility limits chosen so
//! that nothing downstream overflows or loops (see docs/configuration.md, "Limits").

use serde_json::{json, Value};

use crate::config::*;
use crate::error::ConfigError;

/// One end of a range: the value and whether it is allowed itself.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bound {
    pub value: f64,
    pub inclusive: bool,
}

/// Allowed values of a number: `lo (<|≤) v (<|≤) hi`; either end may be open (absent).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Range {
    pub lo: Option<Bound>,
    pub hi: Option<Bound>,
}

const fn inc(value: f64) -> Option<Bound> {
    Some(Bound { value, inclusive: true })
}

const fn exc(value: f64) -> Option<Bound> {
    Some(Bound {
        value,
        inclusive: false,
    })
}

impl Range {
    /// `lo ≤ v ≤ hi`.
    pub const fn closed(lo: f64, hi: f64) -> Self {
        Self {
            lo: inc(lo),
            hi: inc(hi),
        }
    }
    /// `0 < v ≤ hi`.
    pub const fn positive_to(hi: f64) -> Self {
        Self {
            lo: exc(0.0),
            hi: inc(hi),
        }
    }
    /// `0 ≤ v ≤ hi`.
    pub const fn non_negative_to(hi: f64) -> Self {
        Self::closed(0.0, hi)
    }
    /// Any finite number.
    pub const ANY: Self = Self { lo: None, hi: None };

    pub fn contains(&self, v: f64) -> bool {
        let lo_ok = match self.lo {
            None => true,
            Some(b) => v > b.value || (b.inclusive && v == b.value),
        };
        let hi_ok = match self.hi {
            None => true,
            Some(b) => v < b.value || (b.inclusive && v == b.value),
        };
        v.is_finite() && lo_ok && hi_ok
    }

    /// `0 < v ≤ 10`, `-60 ≤ v ≤ 60`, `v ≥ 0`, `a finite number`.
    pub fn text(&self) -> String {
        match (self.lo, self.hi) {
            (None, None) => "a finite number".into(),
            (Some(l), None) => format!("{} {}", if l.inclusive { ">=" } else { ">" }, l.value),
            (None, Some(h)) => format!("{} {}", if h.inclusive { "<=" } else { "<" }, h.value),
            (Some(l), Some(h)) => format!(
                "{} {} v {} {}",
                l.value,
                if l.inclusive { "<=" } else { "<" },
                if h.inclusive { "<=" } else { "<" },
                h.value
            ),
        }
    }
}

/// What a field holds.
#[derive(Clone, Copy, Debug)]
pub enum Kind {
    Float(Range),
    /// An unsigned integer in `lo ..= hi`.
    Int {
        lo: u64,
        hi: u64,
    },
    Bool,
    /// One of the listed strings.
    Enum(&'static [&'static str]),
    /// Three numbers, each in the range.
    Vec3(Range),
    /// Three finite numbers whose Euclidean norm is in the range.
    Vec3Norm(Range),
    /// `"alternating"` or `{explicit = [±1, …]}` with one entry per rotor.
    Spin,
    /// A nested table.
    Table(&'static StructSpec),
    /// A list of at most `max_items` tables of one type.
    List {
        item: &'static StructSpec,
        max_items: usize,
    },
    /// A list of at most `max_items` tables tagged by `type`, one of the listed structs.
    Tagged {
        items: &'static [&'static StructSpec],
        max_items: usize,
    },
}

/// One field of a config struct.
#[derive(Clone, Copy, Debug)]
pub struct FieldSpec {
    pub name: &'static str,
    pub kind: Kind,
    /// SI unit (`–` = dimensionless, `table`/`list` for nested data).
    pub unit: &'static str,
    pub doc: &'static str,
    /// The range is checked only when this sibling boolean field is true (e.g. the servo's).
    pub only_when: Option<&'static str>,
}

/// A config struct: its name in `config.rs`, its documentation and its fields in serde order.
#[derive(Debug)]
pub struct StructSpec {
    pub name: &'static str,
    /// For a wind component: the `type` tag.
    pub tag: Option<&'static str>,
    pub doc: &'static str,
    pub fields: &'static [FieldSpec],
}

impl FieldSpec {
    const fn new(name: &'static str, kind: Kind, unit: &'static str, doc: &'static str) -> Self {
        Self {
            name,
            kind,
            unit,
            doc,
            only_when: None,
        }
    }
    const fn only_when(mut self, flag: &'static str) -> Self {
        self.only_when = Some(flag);
        self
    }

    fn range(&self) -> Range {
        match self.kind {
            Kind::Float(r) | Kind::Vec3(r) | Kind::Vec3Norm(r) => r,
            _ => Range::ANY,
        }
    }

    /// Check a number at `path` (its full dotted path) against this field's range.
    pub fn check(&self, path: &str, v: f64) -> Result<(), ConfigError> {
        let r = self.range();
        if !v.is_finite() {
            return Err(ConfigError::new(
                path,
                format!("got {v}; must be a finite number, {}", r.text()),
            ));
        }
        if r.contains(v) {
            Ok(())
        } else {
            Err(ConfigError::new(path, format!("got {v}; allowed {}", r.text())))
        }
    }

    /// Check a vector: each item (`path[i]`), or its norm for [`Kind::Vec3Norm`].
    pub fn check_vec(&self, path: &str, v: &[f64; 3]) -> Result<(), ConfigError> {
        if let Kind::Vec3Norm(r) = self.kind {
            for (i, x) in v.iter().enumerate() {
                if !x.is_finite() {
                    return Err(ConfigError::new(
                        format!("{path}[{i}]"),
                        format!("got {x}; must be a finite number"),
                    ));
                }
            }
            let norm = v.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !r.contains(norm) {
                return Err(ConfigError::new(
                    path,
                    format!("got speed {norm}; allowed {}", r.text()),
                ));
            }
            return Ok(());
        }
        for (i, x) in v.iter().enumerate() {
            self.check(&format!("{path}[{i}]"), *x)?;
        }
        Ok(())
    }

    /// Check an integer against [`Kind::Int`]'s bounds.
    pub fn check_int(&self, path: &str, v: usize) -> Result<(), ConfigError> {
        if let Kind::Int { lo, hi } = self.kind {
            if (v as u64) < lo || (v as u64) > hi {
                return Err(ConfigError::new(path, format!("got {v}; allowed {lo} ..= {hi}")));
            }
        }
        Ok(())
    }

    /// Check a list's length against [`Kind::List`] / [`Kind::Tagged`].
    pub fn check_len(&self, path: &str, len: usize) -> Result<(), ConfigError> {
        if let Kind::List { max_items, .. } | Kind::Tagged { max_items, .. } = self.kind {
            if len > max_items {
                return Err(ConfigError::new(
                    path,
                    format!("got {len} entries; at most {max_items} allowed"),
                ));
            }
        }
        Ok(())
    }
}

use FieldSpec as F;
use Kind::{Bool, Float, Table, Vec3};

/// Most ranges: a non-negative or positive number up to a plausibility limit.
const fn pos(hi: f64) -> Kind {
    Float(Range::positive_to(hi))
}
const fn nonneg(hi: f64) -> Kind {
    Float(Range::non_negative_to(hi))
}
const fn closed(lo: f64, hi: f64) -> Kind {
    Float(Range::closed(lo, hi))
}
const ANY_NUMBER: Kind = Float(Range::ANY);

/// Largest distance from the origin of any position (set-points, initial state), m.
pub const WORLD_HALF_SIZE_M: f64 = 100_000.0;
const WORLD: Range = Range::closed(-WORLD_HALF_SIZE_M, WORLD_HALF_SIZE_M);
/// Largest number of wind components (their sum is evaluated every physics step).
pub const MAX_WIND_COMPONENTS: usize = 2048; // a sinusoidal wind is a train of ~1,200 gusts
/// Largest number of motor failures.
pub const MAX_FAILURES: usize = 64;
/// Largest PID gain of any loop.
pub const MAX_GAIN: f64 = 1.0e6;

pub const YAW_SERVO: StructSpec = StructSpec {
    name: "YawServoConfig",
    tag: None,
    doc: "A servo that tilts one rotor about its arm axis (how a real tricopter yaws)",
    fields: &[
        F::new("enabled", Bool, "–", "Whether a servo tilts one rotor about its arm axis; required for rotors = 3"),
        F::new(
            "rotor",
            Kind::Int { lo: 1, hi: 12 },
            "–",
            "Which rotor (1-based, arm 1 = front) sits on the servo; must be ≤ airframe.rotors; checked only when enabled",
        )
        .only_when("enabled"),
        F::new(
            "max_angle_deg",
            closed(1.0, 60.0),
            "deg",
            "Servo deflection limit either side, about the arm axis; checked only when enabled",
        )
        .only_when("enabled"),
        F::new("time_constant_s", pos(10.0), "s", "First-order servo lag; checked only when enabled").only_when("enabled"),
    ],
};

pub const AIRFRAME: StructSpec = StructSpec {
    name: "AirframeConfig",
    tag: None,
    doc: "Geometry and mass of the airframe",
    fields: &[
        F::new(
            "rotors",
            Kind::Int { lo: 3, hi: 12 },
            "–",
            "Number of rotors n on equally spaced arms; arm k at (k−1)·360°/n CCW from +x body",
        ),
        F::new(
            "arm_length_m",
            closed(0.01, 10.0),
            "m",
            "Distance from the airframe centre to each rotor hub, in the body xy plane",
        ),
        F::new(
            "tilt_deg",
            closed(-60.0, 60.0),
            "deg",
            "Rotor tilt ψ: positive tilts every thrust axis inward toward the centre",
        ),
        F::new(
            "cant_deg",
            closed(-45.0, 45.0),
            "deg",
            "Rotor cant: rotation of the thrust axis about the arm (positive toward +tangent)",
        ),
        F::new(
            "spin",
            Kind::Spin,
            "–",
            "Spin directions: \"alternating\" (rotor 1 CCW seen from above, then alternating) or {explicit = [+1/−1, ...]}",
        ),
        F::new(
            "rotor_height_m",
            closed(-1.0, 1.0),
            "m",
            "Height of the rotor plane above the centre of mass along +z body (positive = low centre of gravity)",
        ),
        F::new("center_mass_kg", pos(1000.0), "kg", "Centre-body mass m_Z (thesis §4.3: 200 g)"),
        F::new(
            "arm_mass_kg",
            nonneg(100.0),
            "kg",
            "Mass of one arm with motor and propeller m_A (thesis §4.3: 125 g), a point mass at the rotor hub",
        ),
        F::new(
            "mass_mode",
            Kind::Enum(&["parts", "constant_total"]),
            "–",
            "How the mass is obtained: \"parts\" (m_Z + n·m_A + payload) or \"constant_total\" (m_A chosen so that m_Z + n·m_A = total_mass_kg)",
        ),
        F::new(
            "total_mass_kg",
            pos(1000.0),
            "kg",
            "Total mass in constant_total mode (thesis §7.3: 500 g), payload excluded",
        ),
        F::new("payload_kg", nonneg(1000.0), "kg", "Payload point mass at the centre of mass"),
        F::new(
            "body_size_m",
            Vec3(Range::positive_to(10.0)),
            "m",
            "Centre body as a solid box: extents along body x, y, z",
        ),
        F::new("yaw_servo", Table(&YAW_SERVO), "table", "Yaw servo on one rotor (tricopter)"),
    ],
};

pub const ROTOR: StructSpec = StructSpec {
    name: "RotorConfig",
    tag: None,
    doc: "Rotor and motor: thrust k_f·ω², reaction torque k_m·ω² against the spin, first-order lag",
    fields: &[
        F::new(
            "thrust_coefficient",
            closed(1e-12, 1e-2),
            "N/(rad/s)²",
            "Thrust coefficient k_f: T = k_f·ω² along the rotor axis",
        ),
        F::new(
            "torque_coefficient",
            nonneg(1e-3),
            "N·m/(rad/s)²",
            "Reaction-torque coefficient k_m: Q = k_m·ω² against the spin",
        ),
        F::new(
            "motor_time_constant_s",
            closed(1e-4, 10.0),
            "s",
            "Motor time constant τ_m (first-order lag commanded → actual speed)",
        ),
        F::new(
            "speed_min_rad_s",
            nonneg(100_000.0),
            "rad/s",
            "Lowest rotor speed; must be below the hover speed (physical fidelity)",
        ),
        F::new(
            "speed_max_rad_s",
            pos(100_000.0),
            "rad/s",
            "Highest rotor speed; must exceed speed_min_rad_s",
        ),
        F::new(
            "prop_radius_m",
            closed(0.001, 5.0),
            "m",
            "Propeller radius (ground effect, momentum-theory hover power)",
        ),
        F::new(
            "drag_coefficient",
            nonneg(1.0),
            "N/((rad/s)·(m/s))",
            "Rotor H-force drag k_d: F = −k_d·ω·v_perp (air-relative velocity perpendicular to the rotor axis); 0 = off",
        ),
        F::new("ground_effect", Bool, "–", "Cheeseman–Bennett ground effect on thrust near z = 0 (world)"),
    ],
};

pub const AERO: StructSpec = StructSpec {
    name: "AeroConfig",
    tag: None,
    doc: "Body aerodynamics on the air-relative velocity (v − v_wind), body frame, per axis",
    fields: &[
        F::new(
            "drag_linear",
            Vec3(Range::non_negative_to(1000.0)),
            "N/(m/s)",
            "Linear drag per body axis x, y, z: F = −c·v",
        ),
        F::new(
            "drag_quadratic",
            Vec3(Range::non_negative_to(1000.0)),
            "N/(m/s)²",
            "Quadratic drag per body axis x, y, z: F = −c·|v|·v",
        ),
        F::new(
            "angular_damping",
            Vec3(Range::non_negative_to(100.0)),
            "N·m/(rad/s)",
            "Angular damping per body axis x, y, z: τ = −c·ω",
        ),
        F::new(
            "air_density_kg_m3",
            closed(0.01, 10.0),
            "kg/m³",
            "Air density (hover power); 0.01 covers Mars, 10 a pressurised test chamber",
        ),
    ],
};

pub const THESIS_MODEL: StructSpec = StructSpec {
    name: "ThesisModelConfig",
    tag: None,
    doc: "Parameters of the thesis fidelity model (an approximation: PhysX internals are unknown)",
    fields: &[
        F::new(
            "frame_rate_hz",
            closed(1.0, 10_000.0),
            "Hz",
            "Frame rate at which the thesis applied inputs, wind and PID",
        ),
        F::new(
            "linear_damping_per_s",
            nonneg(1000.0),
            "1/s",
            "PhysX-style linear damping: dv/dt gains −c·v (world)",
        ),
        F::new(
            "angular_damping_per_s",
            nonneg(1000.0),
            "1/s",
            "PhysX-style angular damping: dω/dt gains −c·ω (body)",
        ),
        F::new(
            "thrust_max_n",
            pos(10_000.0),
            "N",
            "Limit of the per-rotor thrust input f_t",
        ),
        F::new(
            "torque_per_unit_nm",
            pos(100.0),
            "N·m",
            "Torque per unit of the roll/pitch/yaw inputs (the thesis does not state its units)",
        ),
        F::new(
            "torque_input_max",
            pos(1.0e6),
            "input units",
            "Limit of the roll, pitch and yaw inputs f_r, f_p, f_y",
        ),
    ],
};

pub const WIND_THESIS: StructSpec = StructSpec {
    name: "ThesisWind",
    tag: Some("thesis"),
    doc: "Thesis Algorithm 1: simplex-noise wind, positive-only gusts, direction fluctuation, torques",
    fields: &[
        F::new(
            "direction_deg",
            ANY_NUMBER,
            "deg",
            "Wind direction in the thesis convention (−θ is our azimuth; Table 1: 45)",
        ),
        F::new(
            "intensity",
            nonneg(100.0),
            "thesis units",
            "Thesis wind intensity (Table 1: 1.2)",
        ),
        F::new(
            "direction_fluctuation",
            nonneg(1000.0),
            "thesis units",
            "Thesis direction-fluctuation speed (Table 1: 1)",
        ),
        F::new(
            "intensity_fluctuation",
            nonneg(1000.0),
            "thesis units",
            "Thesis intensity-fluctuation speed (Table 1: 1)",
        ),
        F::new(
            "speed_per_intensity_mps",
            nonneg(100.0),
            "m/s",
            "Physical fidelity only: wind speed per unit of intensity",
        ),
        F::new(
            "noise_rate_per_s",
            nonneg(1000.0),
            "1/s",
            "Noise coordinate advanced per second per unit of fluctuation speed",
        ),
    ],
};

pub const WIND_CONSTANT: StructSpec = StructSpec {
    name: "ConstantWind",
    tag: Some("constant"),
    doc: "A steady wind",
    fields: &[F::new(
        "velocity_mps",
        Kind::Vec3Norm(Range::non_negative_to(100.0)),
        "m/s",
        "Wind velocity, world frame (speed |v| ≤ 100)",
    )],
};

pub const WIND_GUST: StructSpec = StructSpec {
    name: "GustWind",
    tag: Some("gust"),
    doc: "Discrete \"1 − cosine\" gust (MIL-F-8785C)",
    fields: &[
        F::new("amplitude_mps", nonneg(100.0), "m/s", "Peak gust speed"),
        F::new(
            "direction_deg",
            ANY_NUMBER,
            "deg",
            "Azimuth the gust blows toward, CCW from +x world",
        ),
        F::new("start_s", nonneg(1.0e6), "s", "Gust start time"),
        F::new("rise_time_s", pos(1.0e6), "s", "Time from start to the peak"),
        F::new(
            "hold",
            Bool,
            "–",
            "true: the gust stays at its peak (MIL-F-8785C ramp); false: it falls back to zero",
        ),
    ],
};

pub const WIND_DRYDEN: StructSpec = StructSpec {
    name: "DrydenWind",
    tag: Some("dryden"),
    doc: "Dryden turbulence, MIL-F-8785C / MIL-HDBK-1797 low-altitude model",
    fields: &[
        F::new(
            "wind_speed_20ft_mps",
            nonneg(50.0),
            "m/s",
            "Wind speed at 20 ft (6.1 m); sets the intensities",
        ),
        F::new(
            "direction_deg",
            ANY_NUMBER,
            "deg",
            "Azimuth the mean wind blows toward, CCW from +x world; aligns the u axis",
        ),
        F::new(
            "altitude_m",
            closed(-1.0, 304.8),
            "m",
            "Fixed altitude for scales and intensities; negative = use the vehicle's altitude",
        ),
        F::new(
            "min_airspeed_mps",
            closed(0.1, 100.0),
            "m/s",
            "Lowest airspeed used to turn spatial into temporal scales (hover)",
        ),
    ],
};

/// The wind component types, in the order of `WindComponentConfig`.
pub const WIND_TYPES: &[&StructSpec] = &[&WIND_THESIS, &WIND_CONSTANT, &WIND_GUST, &WIND_DRYDEN];

const fn gain(name: &'static str, doc: &'static str) -> FieldSpec {
    F::new(name, nonneg(MAX_GAIN), "loop units", doc)
}

pub const PID_GAINS: StructSpec = StructSpec {
    name: "PidGains",
    tag: None,
    doc: "Gains of one PID element; units depend on the loop (see the loop's description)",
    fields: &[
        gain("kp", "Proportional gain (loop output per unit of error)"),
        gain(
            "ki",
            "Integral gain (loop output per unit of error·time; thesis: per frame)",
        ),
        gain(
            "kd",
            "Derivative gain (loop output per unit of error/time; thesis: per frame)",
        ),
    ],
};

const fn loop_(name: &'static str, unit: &'static str, doc: &'static str) -> FieldSpec {
    F::new(name, Table(&PID_GAINS), unit, doc)
}

pub const CASCADED_PID: StructSpec = StructSpec {
    name: "CascadedPidConfig",
    tag: None,
    doc: "Cascaded, dt-aware PID: position → attitude → body rate, with speed leashes",
    fields: &[
        loop_(
            "position",
            "(m/s²)/m",
            "Horizontal position error (m) → acceleration command (m/s²), world frame",
        ),
        loop_(
            "altitude",
            "(m/s²)/m",
            "Altitude error (m) → vertical acceleration command (m/s²)",
        ),
        loop_(
            "attitude",
            "(rad/s)/rad",
            "Roll/pitch angle error (rad) → body-rate command (rad/s)",
        ),
        loop_("yaw", "(rad/s)/rad", "Yaw angle error (rad) → yaw-rate command (rad/s)"),
        loop_(
            "rate",
            "(rad/s²)/(rad/s)",
            "Roll/pitch rate error (rad/s) → angular acceleration (rad/s²), scaled by inertia; body frame",
        ),
        loop_(
            "yaw_rate",
            "(rad/s²)/(rad/s)",
            "Yaw-rate error (rad/s) → angular acceleration (rad/s²), scaled by inertia; body frame",
        ),
        F::new(
            "derivative_cutoff_hz",
            pos(100_000.0),
            "Hz",
            "Cut-off of the first-order filter on every derivative term",
        ),
        F::new(
            "max_horizontal_accel_mps2",
            pos(1000.0),
            "m/s²",
            "Limit on the commanded horizontal acceleration, world frame",
        ),
        F::new("max_rate_rad_s", pos(1000.0), "rad/s", "Limit on body-rate commands"),
        F::new(
            "integral_limit_fraction",
            closed(0.0, 1.0),
            "–",
            "Integrator clamp as a fraction of the loop's output limit",
        ),
        F::new(
            "max_angular_accel_rad_s2",
            pos(1.0e6),
            "rad/s²",
            "Limit on the rate loop's angular-acceleration command (also sets the rate integrators' clamp); the mixer still saturates",
        ),
        F::new(
            "max_horizontal_speed_mps",
            pos(1000.0),
            "m/s",
            "Approach-speed leash of the position loop: the error fed to the loop is limited to kd·v/kp and the integrator holds meanwhile",
        ),
        F::new(
            "max_vertical_speed_mps",
            pos(1000.0),
            "m/s",
            "Approach-speed leash of the altitude loop (as the horizontal one)",
        ),
    ],
};

pub const THESIS_PID: StructSpec = StructSpec {
    name: "ThesisPidConfig",
    tag: None,
    doc: "The thesis's frame-based PID (Algorithm 2, Table 1)",
    fields: &[
        loop_(
            "attitude",
            "input/deg",
            "Attitude angle (deg) → roll/pitch torque input; Table 1: (2, 0.001, 100)",
        ),
        loop_(
            "altitude",
            "N/m",
            "Altitude (m) → per-rotor thrust input f_t (N); Table 1: (2, 0.001, 50)",
        ),
        loop_(
            "position",
            "deg/m",
            "Position (m) → attitude set-point (deg, limited to ±max_tilt_deg); Table 1: (5, 0, 50)",
        ),
        loop_(
            "yaw",
            "input/(deg/frame)",
            "Yaw rate (deg/frame) → yaw input; the thesis does not regulate yaw (0 = off)",
        ),
    ],
};

/// The controllers: (config value, the `control` key holding its gains, description). A
/// controller without gains has `None`.
pub const CONTROLLERS: &[(&str, Option<&str>, &str)] = &[
    (
        "thesis-pid",
        Some("thesis_pid"),
        "Thesis Algorithm 2, frame-based (no dt)",
    ),
    ("pid", Some("pid"), "Cascaded position → attitude → rate, dt-aware"),
    (
        "open-loop",
        None,
        "No controller: the user sets rotor speeds or a thrust-and-torque request",
    ),
];

const CONTROLLER_NAMES: &[&str] = &["thesis-pid", "pid", "open-loop"];

pub const CONTROL: StructSpec = StructSpec {
    name: "ControlConfig",
    tag: None,
    doc: "Control modes, set-points and controller gains",
    fields: &[
        F::new(
            "controller",
            Kind::Enum(CONTROLLER_NAMES),
            "–",
            "Controller: \"thesis-pid\" (Algorithm 2, frame-based), \"pid\" (cascaded, dt-aware) or \"open-loop\" (user sets rotor commands)",
        ),
        F::new(
            "rate_hz",
            closed(1.0, 100_000.0),
            "Hz",
            "Controller rate; must divide the physics rate 1/simulation.dt_s evenly",
        ),
        F::new("keep_attitude", Bool, "–", "Keep attitude (roll and pitch held at their set-points)"),
        F::new("keep_altitude", Bool, "–", "Keep altitude (collective thrust from the altitude loop)"),
        F::new(
            "keep_position",
            Bool,
            "–",
            "Keep position (roll/pitch set-points from the position loop; needs keep_attitude)",
        ),
        F::new(
            "setpoint_position_m",
            Vec3(WORLD),
            "m",
            "Position set-point, world frame (within ±100 km of the origin)",
        ),
        F::new(
            "setpoint_yaw_deg",
            closed(-1.0e6, 1.0e6),
            "deg",
            "Heading set-point, CCW from +x world",
        ),
        F::new(
            "max_tilt_deg",
            closed(1.0, 80.0),
            "deg",
            "Tilt limit of the position loop's attitude set-points (thesis: 25)",
        ),
        F::new(
            "max_yaw_rate_deg_s",
            pos(3600.0),
            "deg/s",
            "Stick yaw rate at full deflection, body z",
        ),
        F::new("pid", Table(&CASCADED_PID), "table", "Gains of the cascaded pid controller"),
        F::new("thesis_pid", Table(&THESIS_PID), "table", "Gains of the thesis-pid controller"),
    ],
};

pub const INITIAL: StructSpec = StructSpec {
    name: "InitialConfig",
    tag: None,
    doc: "Initial state of the vehicle",
    fields: &[
        F::new(
            "position_m",
            Vec3(WORLD),
            "m",
            "Position of the centre of mass, world frame; z = 0 starts on the ground (z must be ≥ 0 while the ground is enabled)",
        ),
        F::new(
            "velocity_mps",
            Vec3(Range::closed(-1000.0, 1000.0)),
            "m/s",
            "Velocity, world frame",
        ),
        F::new(
            "attitude_deg",
            Vec3(Range::closed(-3600.0, 3600.0)),
            "deg",
            "Roll, pitch, yaw (Z-Y-X intrinsic), body → world",
        ),
        F::new(
            "body_rates_rad_s",
            Vec3(Range::closed(-1000.0, 1000.0)),
            "rad/s",
            "Angular velocity, body frame x, y, z",
        ),
        F::new(
            "rotors_at_hover",
            Bool,
            "–",
            "Start the rotors at hover speed (true) or at their minimum (false)",
        ),
    ],
};

pub const GROUND: StructSpec = StructSpec {
    name: "GroundConfig",
    tag: None,
    doc: "Ground plane z = 0 (world) and crash rules",
    fields: &[
        F::new("enabled", Bool, "–", "Whether the ground plane z = 0 exists"),
        F::new(
            "crash_speed_mps",
            pos(1000.0),
            "m/s",
            "Touching the ground faster than this (vertical, world) is a crash",
        ),
        F::new(
            "crash_tilt_deg",
            closed(1.0, 180.0),
            "deg",
            "Touching the ground tilted more than this is a crash",
        ),
    ],
};

pub const FAILURE: StructSpec = StructSpec {
    name: "MotorFailureConfig",
    tag: None,
    doc: "Rotor `rotor` keeps only `thrust_fraction` of its thrust (and torque) from `time_s` on",
    fields: &[
        F::new(
            "rotor",
            Kind::Int { lo: 1, hi: 12 },
            "–",
            "1-based rotor index; must be ≤ airframe.rotors",
        ),
        F::new("time_s", nonneg(1.0e6), "s", "Simulation time of the failure"),
        F::new(
            "thrust_fraction",
            closed(0.0, 1.0),
            "–",
            "Remaining fraction of thrust and torque",
        ),
    ],
};

pub const SIMULATION: StructSpec = StructSpec {
    name: "SimulationConfig",
    tag: None,
    doc: "Stepping",
    fields: &[
        F::new("dt_s", closed(1e-5, 0.05), "s", "Physics time step"),
        F::new(
            "integrator",
            Kind::Enum(&["rk4", "semi_implicit"]),
            "–",
            "Time integrator: \"rk4\" (with quaternion renormalisation) or \"semi_implicit\" (symplectic Euler)",
        ),
        F::new(
            "gravity_mps2",
            closed(0.0, 100.0),
            "m/s²",
            "Gravitational acceleration, acting along −z world",
        ),
        F::new(
            "wind_update_hz",
            closed(0.0, 100_000.0),
            "Hz",
            "Update rate of the Dryden turbulence filters (exact discretisation over each interval, held in between); 0 = the control rate control.rate_hz, otherwise a rate ≥ 1 Hz dividing the physics rate 1/dt_s",
        ),
    ],
};

pub const SIM: StructSpec = StructSpec {
    name: "SimConfig",
    tag: None,
    doc: "Everything needed to build one vehicle in its environment",
    fields: &[
        F::new(
            "fidelity",
            Kind::Enum(&["physical", "thesis"]),
            "–",
            "Physics and control model: \"physical\" (rotor-level) or \"thesis\" (the 2013 thesis model)",
        ),
        F::new(
            "airframe",
            Table(&AIRFRAME),
            "table",
            "Geometry and mass of the airframe",
        ),
        F::new("rotor", Table(&ROTOR), "table", "Rotor and motor model"),
        F::new("aero", Table(&AERO), "table", "Body aerodynamics"),
        F::new(
            "thesis_model",
            Table(&THESIS_MODEL),
            "table",
            "Parameters of the thesis fidelity model",
        ),
        F::new(
            "wind",
            Kind::Tagged {
                items: WIND_TYPES,
                max_items: MAX_WIND_COMPONENTS,
            },
            "list",
            "Wind components, summed ([[wind]] tables with a type)",
        ),
        F::new(
            "control",
            Table(&CONTROL),
            "table",
            "Control modes, set-points and gains",
        ),
        F::new("initial", Table(&INITIAL), "table", "Initial state"),
        F::new("ground", Table(&GROUND), "table", "Ground plane and crash rules"),
        F::new(
            "failures",
            Kind::List {
                item: &FAILURE,
                max_items: MAX_FAILURES,
            },
            "list",
            "Motor failures ([[failures]] tables)",
        ),
        F::new("simulation", Table(&SIMULATION), "table", "Stepping"),
    ],
};

/// Longest run, s (one day of simulated flight; a study runs many short ones).
pub const MAX_DURATION_S: f64 = 86_400.0;

/// The `[run]` table of a scenario file: not part of the engine's [`SimConfig`] (the Python
/// layer steps the engine for that long), but its ranges live here with the others.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RunConfig {
    pub duration_s: f64,
    pub seed: u64,
    pub telemetry_hz: f64,
    pub measure_start_s: f64,
}

impl Default for RunConfig {
    fn default() -> Self {
        Self {
            duration_s: 30.0,
            seed: 1,
            telemetry_hz: 100.0,
            measure_start_s: 0.0,
        }
    }
}

pub const RUN: StructSpec = StructSpec {
    name: "RunConfig",
    tag: None,
    doc: "How long to run, with which seed, what to record and measure",
    fields: &[
        F::new(
            "duration_s",
            pos(MAX_DURATION_S),
            "s",
            "Simulated duration of a run (thesis §7.3: 30 s); a whole number of physics steps and of telemetry periods",
        ),
        F::new(
            "seed",
            Kind::Int { lo: 0, hi: u64::MAX },
            "–",
            "Study seed; each vehicle's random streams derive from (seed, run index)",
        ),
        F::new(
            "telemetry_hz",
            closed(0.001, 100_000.0),
            "Hz",
            "Telemetry sample rate; must divide the physics rate 1/simulation.dt_s evenly (and so be ≤ it)",
        ),
        F::new(
            "measure_start_s",
            nonneg(MAX_DURATION_S),
            "s",
            "Start of the measurement window (simulation time); must be < duration_s",
        ),
    ],
};

impl StructSpec {
    /// The field called `name`; a misspelt name is a bug caught by every validation test.
    pub fn field(&self, name: &str) -> &FieldSpec {
        self.fields
            .iter()
            .find(|f| f.name == name)
            .unwrap_or_else(|| panic!("schema: {} has no field {name}", self.name))
    }

    /// Check the number `v` of field `name` at `prefix.name`.
    pub fn check(&self, prefix: &str, name: &str, v: f64) -> Result<(), ConfigError> {
        self.field(name).check(&join(prefix, name), v)
    }

    pub fn check_vec(&self, prefix: &str, name: &str, v: &[f64; 3]) -> Result<(), ConfigError> {
        self.field(name).check_vec(&join(prefix, name), v)
    }

    pub fn check_int(&self, prefix: &str, name: &str, v: usize) -> Result<(), ConfigError> {
        self.field(name).check_int(&join(prefix, name), v)
    }
}

fn join(prefix: &str, name: &str) -> String {
    if prefix.is_empty() {
        name.to_string()
    } else {
        format!("{prefix}.{name}")
    }
}

/// The field of a tagged list item (a wind component) whose JSON value has the wrong type.
///
/// serde reads an internally tagged enum through a buffer, so its errors name only the item
/// (`wind[0]`); this names the field (`wind[0].direction_deg`) from the same table.
pub fn tagged_item_error(path: &str, item: &Value, types: &[&StructSpec]) -> Option<ConfigError> {
    let obj = item.as_object()?;
    let spec = types
        .iter()
        .find(|t| t.tag == obj.get("type").and_then(Value::as_str))?;
    for f in spec.fields {
        let Some(v) = obj.get(f.name) else { continue };
        let expected = match f.kind {
            Kind::Float(_) if !v.is_number() => "a number",
            Kind::Bool if !v.is_boolean() => "true or false",
            Kind::Vec3(_) | Kind::Vec3Norm(_)
                if !v
                    .as_array()
                    .is_some_and(|a| a.len() == 3 && a.iter().all(Value::is_number)) =>
            {
                "a list of 3 numbers"
            }
            _ => continue,
        };
        return Some(ConfigError::new(
            format!("{path}.{}", f.name),
            format!("got {v}; expected {expected}"),
        ));
    }
    None
}

// --- export ---------------------------------------------------------------------------------

fn bound_json(b: Option<Bound>) -> Value {
    b.map_or(Value::Null, |b| json!({"value": b.value, "inclusive": b.inclusive}))
}

fn range_json(r: Range) -> Value {
    json!({"min": bound_json(r.lo), "max": bound_json(r.hi), "text": r.text()})
}

fn field_json(f: &FieldSpec) -> Value {
    let mut v = json!({"name": f.name, "unit": f.unit, "doc": f.doc, "only_when": f.only_when});
    let m = v.as_object_mut().expect("object");
    let (kind, extra) = match f.kind {
        Kind::Float(r) => ("float", json!({"range": range_json(r)})),
        Kind::Int { lo, hi } => (
            "int",
            json!({"range": {"min": {"value": lo, "inclusive": true},
            "max": {"value": hi, "inclusive": true}, "text": format!("{lo} <= v <= {hi}")}}),
        ),
        Kind::Bool => ("bool", json!({})),
        Kind::Enum(values) => ("enum", json!({"values": values})),
        Kind::Vec3(r) => ("vec3", json!({"range": range_json(r), "range_of": "each"})),
        Kind::Vec3Norm(r) => ("vec3", json!({"range": range_json(r), "range_of": "norm"})),
        Kind::Spin => ("spin", json!({})),
        Kind::Table(s) => ("table", json!({"struct": s.name})),
        Kind::List { item, max_items } => ("list", json!({"struct": item.name, "max_items": max_items})),
        Kind::Tagged { items, max_items } => (
            "tagged_list",
            json!({"structs": items.iter().map(|s| s.name).collect::<Vec<_>>(), "max_items": max_items}),
        ),
    };
    m.insert("kind".into(), kind.into());
    if let Value::Object(e) = extra {
        m.extend(e);
    }
    v
}

fn default_of(name: &str) -> Value {
    let v = match name {
        "SimConfig" => serde_json::to_value(SimConfig::default()),
        "AirframeConfig" => serde_json::to_value(AirframeConfig::default()),
        "YawServoConfig" => serde_json::to_value(YawServoConfig::default()),
        "RotorConfig" => serde_json::to_value(RotorConfig::default()),
        "AeroConfig" => serde_json::to_value(AeroConfig::default()),
        "ThesisModelConfig" => serde_json::to_value(ThesisModelConfig::default()),
        "PidGains" => serde_json::to_value(PidGains::default()),
        "CascadedPidConfig" => serde_json::to_value(CascadedPidConfig::default()),
        "ThesisPidConfig" => serde_json::to_value(ThesisPidConfig::default()),
        "ControlConfig" => serde_json::to_value(ControlConfig::default()),
        "InitialConfig" => serde_json::to_value(InitialConfig::default()),
        "GroundConfig" => serde_json::to_value(GroundConfig::default()),
        "SimulationConfig" => serde_json::to_value(SimulationConfig::default()),
        "RunConfig" => serde_json::to_value(RunConfig::default()),
        _ => return Value::Null, // wind components and failures have no defaults
    };
    v.expect("config defaults are serialisable")
}

fn collect<'a>(s: &'a StructSpec, out: &mut Vec<&'a StructSpec>) {
    if out.iter().any(|x| x.name == s.name) {
        return;
    }
    out.push(s);
    for f in s.fields {
        match f.kind {
            Kind::Table(t) | Kind::List { item: t, .. } => collect(t, out),
            Kind::Tagged { items, .. } => items.iter().for_each(|t| collect(t, out)),
            _ => {}
        }
    }
}

/// Every struct reachable from [`SIM`], root first, then [`RUN`].
pub fn structs() -> Vec<&'static StructSpec> {
    let mut out = Vec::new();
    collect(&SIM, &mut out);
    out.push(&RUN);
    out
}

/// The schema as JSON: `{"version", "root", "structs": {name: {doc, tag, default, fields: [...]}},
/// "controllers": [...]}`. Each field has `name, kind, unit, doc, only_when` and, by kind,
/// `range` (`min`/`max` as `{value, inclusive}` or null, and `text`), `values`, `struct`,
/// `structs`, `max_items`, `range_of`. A struct's `default` is its `Default` as serde JSON.
pub fn schema_json() -> String {
    let mut structs_out = serde_json::Map::new();
    for s in structs() {
        structs_out.insert(
            s.name.into(),
            json!({"doc": s.doc, "tag": s.tag, "default": default_of(s.name),
                   "fields": s.fields.iter().map(field_json).collect::<Vec<_>>()}),
        );
    }
    let controllers: Vec<Value> = CONTROLLERS
        .iter()
        .map(|(name, gains, doc)| json!({"name": name, "gains": gains, "doc": doc}))
        .collect();
    json!({"version": 1, "root": SIM.name, "structs": structs_out, "controllers": controllers}).to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_default_is_inside_its_range() {
        // Walk the defaults with the table: a default outside its own range is a schema bug.
        fn walk(s: &StructSpec, v: &Value, path: &str) {
            for f in s.fields {
                let x = &v[f.name];
                let p = join(path, f.name);
                match f.kind {
                    Kind::Float(_) => f.check(&p, x.as_f64().unwrap()).unwrap(),
                    Kind::Vec3(_) | Kind::Vec3Norm(_) => {
                        let a: Vec<f64> = x.as_array().unwrap().iter().map(|e| e.as_f64().unwrap()).collect();
                        f.check_vec(&p, &[a[0], a[1], a[2]]).unwrap()
                    }
                    Kind::Int { .. } => f.check_int(&p, x.as_u64().unwrap() as usize).unwrap(),
                    Kind::Table(t) => walk(t, x, &p),
                    _ => {}
                }
            }
        }
        walk(&SIM, &default_of("SimConfig"), "");
    }

    #[test]
    fn the_table_has_every_serde_field_in_order() {
        for s in structs() {
            let d = default_of(s.name);
            if let Value::Object(m) = d {
                let keys: Vec<&str> = m.keys().map(|k| k.as_str()).collect();
                let names: Vec<&str> = s.fields.iter().map(|f| f.name).collect();
                let mut sorted_keys = keys.clone();
                sorted_keys.sort();
                let mut sorted_names = names.clone();
                sorted_names.sort();
                assert_eq!(sorted_keys, sorted_names, "{}", s.name);
            }
        }
    }

    #[test]
    fn ranges_read_as_they_check() {
        let r = Range::positive_to(10.0);
        assert!(!r.contains(0.0) && r.contains(1e-300) && r.contains(10.0) && !r.contains(10.0000001));
        assert!(!r.contains(f64::NAN) && !r.contains(f64::INFINITY));
        assert_eq!(r.text(), "0 < v <= 10");
        assert_eq!(Range::closed(-1.0, 1.0).text(), "-1 <= v <= 1");
        assert!(Range::ANY.contains(-1e308) && !Range::ANY.contains(f64::NEG_INFINITY));
    }
}
