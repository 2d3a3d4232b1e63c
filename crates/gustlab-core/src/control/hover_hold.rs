//! `hover-hold`: a deliberately small controller, built only with the `test-controllers`
//! feature, that shows (and tests) what adding a controller takes: this file, an arm of
//! `config::ControllerKind`, its schema entry and one line of the `controllers!` list.
//!
//! It holds the set-point altitude with a level attitude and heading 0, written once over
//! [`Real`] (so lane groups run it in lanes):
//!
//! ```text
//! I   += e_z·dt,   e_z = z_sp − z                       (the memory)
//! T    = m·(g + KP_Z·e_z + KI_Z·I − KD_Z·v_z)  clamped to [0, max_thrust_n]
//! e_q  = 2·sgn(q_w)·(q_x, q_y, q_z) of q_WB/|q_WB|       (small-angle attitude error, body ≈ world)
//! τ_B  = J·(−KP_ATT·e_q − KD_ATT·ω_B)                     (N·m)
//! ```
//! No sticks, no horizontal hold: a test plant, not a flying mode.

use serde::{Deserialize, Serialize};

use super::controller::{lane_form_of_memory, wrench_period, Controller, InputsOf, LaneController, VehicleView};
use super::{Command, ControlPlant};
use crate::config::ControlConfig;
use crate::simd::lane_form::lane_memory;
use crate::simd::real::Real;

const KP_Z: f64 = 4.0;
const KI_Z: f64 = 1.0;
const KD_Z: f64 = 3.0;
const KP_ATT: f64 = 60.0;
const KD_ATT: f64 = 12.0;

/// The altitude error's integral, m·s.
#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
#[serde(bound(serialize = "R: Serialize", deserialize = "R: Deserialize<'de>"))]
#[repr(C)]
pub struct HoverHoldMem<R: Real> {
    pub z_integral_m_s: R,
}

lane_memory!(HoverHoldMem { z_integral_m_s });

pub struct HoverHold;

impl Controller for HoverHold {
    type Constants = ();
    type Memory = HoverHoldMem<f64>;

    fn constants(_: &ControlConfig, _: &ControlPlant) {}

    #[inline(always)]
    fn period(
        k: &(),
        cfg: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut HoverHoldMem<f64>,
        v: &VehicleView,
    ) -> Command {
        wrench_period::<Self>(k, cfg, plant, mem, v)
    }
}

impl LaneController for HoverHold {
    type MemoryOf<R: Real> = HoverHoldMem<R>;

    lane_form_of_memory!();

    #[inline(always)]
    fn period_of<R: Real>(
        _: &(),
        _: &ControlConfig,
        plant: &ControlPlant,
        mem: &mut HoverHoldMem<R>,
        x: &InputsOf<R>,
    ) -> (R, [R; 3]) {
        let s = R::splat;
        let e_z = x.ref_p_W[2] - x.p_W[2];
        mem.z_integral_m_s = (mem.z_integral_m_s + e_z * s(plant.dt_s)).finite_or(0.0);
        let a_z = s(KP_Z) * e_z + s(KI_Z) * mem.z_integral_m_s - s(KD_Z) * x.v_W[2];
        let thrust_n = (s(plant.mass_kg) * (s(plant.gravity_mps2) + a_z)).clamp_to(0.0, plant.max_thrust_n.max(0.0));
        let [w, qx, qy, qz] = x.q_WB;
        let n = (w * w + qx * qx + qy * qy + qz * qz).sqrt();
        let sign2 = R::select(w.sign_negative(), s(-2.0), s(2.0)) / n;
        let e_q = [qx * sign2, qy * sign2, qz * sign2];
        let j = plant.inertia_diag_kg_m2;
        let torque_B: [R; 3] =
            std::array::from_fn(|i| (s(j[i]) * (s(-KP_ATT) * e_q[i] - s(KD_ATT) * x.w_B[i])).finite_or(0.0));
        (thrust_n.finite_or(0.0), torque_B)
    }
}
