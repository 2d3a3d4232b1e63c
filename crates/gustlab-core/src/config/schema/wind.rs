//! The schema of the wind components (`[[wind]]` tables tagged by `type`).

use super::fields::*;

/// Largest number of wind components (their sum is evaluated every physics step).
pub const MAX_WIND_COMPONENTS: usize = 2048; // a sinusoidal wind is a train of ~1,200 gusts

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
