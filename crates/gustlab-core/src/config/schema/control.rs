//! The schema of the control section: modes, set-points and the controllers' gains.

use super::fields::*;

/// Largest PID gain of any loop.
pub const MAX_GAIN: f64 = 1.0e6;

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

// The fields the tracking controllers (se3, indi) share: each range, unit and doc once.

const TRACKING_LOOP_UNIT: &str = "1/s², 1/s³, 1/s";
const TRACKING_ALTITUDE: FieldSpec = loop_(
    "altitude",
    TRACKING_LOOP_UNIT,
    "Vertical position PID on the reference, as position",
);

const fn attitude_kr(doc: &'static str) -> FieldSpec {
    F::new("attitude_kr", nonneg(MAX_GAIN), "1/s²", doc)
}

const fn rate_kw(doc: &'static str) -> FieldSpec {
    F::new("rate_kw", nonneg(MAX_GAIN), "1/s", doc)
}

const YAW_KR: FieldSpec = F::new("yaw_kr", nonneg(MAX_GAIN), "1/s²", "Yaw component of attitude_kr");
const YAW_KW: FieldSpec = F::new("yaw_kw", nonneg(MAX_GAIN), "1/s", "Yaw component of rate_kw");
const INTEGRAL_LIMIT: FieldSpec = F::new(
    "integral_limit_mps2",
    nonneg(1000.0),
    "m/s²",
    "Clamp of each integral term",
);
const HORIZONTAL_LEASH: FieldSpec = F::new(
    "max_horizontal_speed_mps",
    pos(1000.0),
    "m/s",
    "Approach-speed leash: the horizontal error is limited to kd·v/kp and the integrator holds meanwhile",
);
const VERTICAL_LEASH: FieldSpec = F::new(
    "max_vertical_speed_mps",
    pos(1000.0),
    "m/s",
    "Approach-speed leash of the vertical error",
);
const STICK_RATE: FieldSpec = F::new(
    "max_rate_rad_s",
    pos(1000.0),
    "rad/s",
    "Body-rate command at full stick in rate mode (keep_attitude off)",
);

pub const SE3: StructSpec = StructSpec {
    name: "Se3Config",
    tag: None,
    doc: "Geometric tracking controller on SE(3) (Lee, Leok & McClamroch 2010), gains normalised by mass and inertia",
    fields: &[
        loop_(
            "position",
            TRACKING_LOOP_UNIT,
            "Horizontal position PID on the reference, world frame: kp (m → m/s²), ki, kd on the velocity error",
        ),
        TRACKING_ALTITUDE,
        attitude_kr(
            "Attitude error e_R → angular acceleration, roll and pitch (torque = J·(−k_R·e_R − k_Ω·ω) + ω × Jω)",
        ),
        rate_kw("Body-rate error → angular acceleration, roll and pitch"),
        YAW_KR,
        YAW_KW,
        INTEGRAL_LIMIT,
        HORIZONTAL_LEASH,
        VERTICAL_LEASH,
        STICK_RATE,
    ],
};

pub const INDI: StructSpec = StructSpec {
    name: "IndiConfig",
    tag: None,
    doc: "Incremental nonlinear dynamic inversion (Smeur, Chu & de Croon 2016) with an incremental acceleration loop (Tal & Karaman 2021), gains normalised by mass and inertia",
    fields: &[
        loop_(
            "position",
            TRACKING_LOOP_UNIT,
            "Horizontal position PID on the reference → acceleration reference, world frame: kp (m → m/s²), ki, kd on the velocity error",
        ),
        TRACKING_ALTITUDE,
        attitude_kr("Attitude error e_R → angular-acceleration reference, roll and pitch"),
        rate_kw("Body-rate error → angular-acceleration reference, roll and pitch"),
        YAW_KR,
        YAW_KW,
        F::new(
            "filter_cutoff_hz",
            pos(50_000.0),
            "Hz",
            "Cut-off of the second-order Butterworth filter on rates, velocity and actuator model; below half of control.rate_hz",
        ),
        INTEGRAL_LIMIT,
        HORIZONTAL_LEASH,
        VERTICAL_LEASH,
        STICK_RATE,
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
        "se3",
        Some("se3"),
        "Geometric tracking on SE(3) (Lee, Leok & McClamroch 2010): position, velocity and acceleration references",
    ),
    (
        "indi",
        Some("indi"),
        "Incremental nonlinear dynamic inversion (Smeur et al. 2016) with an acceleration loop: rejects wind without a wind model",
    ),
    (
        "open-loop",
        None,
        "No controller: the user sets rotor speeds or a thrust-and-torque request",
    ),
    #[cfg(feature = "test-controllers")]
    (
        "hover-hold",
        None,
        "Test-only: holds altitude, level (control/hover_hold.rs)",
    ),
];

/// The config values of [`CONTROLLERS`], in order.
const CONTROLLER_NAMES: [&str; CONTROLLERS.len()] = {
    let mut out = [""; CONTROLLERS.len()];
    let mut i = 0;
    while i < out.len() {
        out[i] = CONTROLLERS[i].0;
        i += 1;
    }
    out
};

pub const CONTROL: StructSpec = StructSpec {
    name: "ControlConfig",
    tag: None,
    doc: "Control modes, set-points and controller gains",
    fields: &[
        F::new(
            "controller",
            Kind::Enum(&CONTROLLER_NAMES),
            "–",
            "Controller: \"thesis-pid\" (Algorithm 2, frame-based), \"pid\" (cascaded, dt-aware), \"se3\" (geometric tracking), \"indi\" (incremental dynamic inversion) or \"open-loop\" (user sets rotor commands)",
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
        F::new("se3", Table(&SE3), "table", "Gains of the se3 controller"),
        F::new("indi", Table(&INDI), "table", "Gains of the indi controller"),
    ],
};
