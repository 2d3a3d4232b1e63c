//! The thesis stability measures (§7.2), per vehicle and sample, against the reference.

use crate::model::VehicleModel;
use crate::physics::state::VehicleState;

/// The thesis stability measures (§7.2) in our frames: δ_att = |ω_x| + |ω_y| (body roll and pitch
/// rates, rad/s), δ_alt = |z − z_ref| (m), δ_pos = |x − x_ref| + |y − y_ref| (m), where the
/// reference position is the set-point for a hover reference and the tracked point of the
/// trajectory at the vehicle's time otherwise (so δ_alt and δ_pos are the tracking errors).
#[inline]
pub fn measures(m: &VehicleModel, st: &VehicleState) -> [f64; 3] {
    let r = m.reference.sample(st.step_index as f64 * m.dt_s(), &st.inputs.setpoint);
    measures_against(st, &r.p_W)
}

/// [`measures`] against a reference position already evaluated, world, m.
#[inline]
pub fn measures_against(st: &VehicleState, sp: &crate::math::Vec3) -> [f64; 3] {
    let b = &st.body;
    [
        b.w_B.x.abs() + b.w_B.y.abs(),
        (b.p_W.z - sp.z).abs(),
        (b.p_W.x - sp.x).abs() + (b.p_W.y - sp.y).abs(),
    ]
}
