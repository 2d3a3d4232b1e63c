//! The `[[wind]]` components (tagged by `type`; summed).

use serde::{Deserialize, Serialize};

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
