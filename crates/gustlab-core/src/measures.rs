//! The thesis stability measures (§7.2), per vehicle and sample.

use crate::physics::state::VehicleState;

/// The thesis stability measures (§7.2) in our frames: δ_att = |ω_x| + |ω_y| (body roll and pitch
/// rates, rad/s), δ_alt = |z − z_sp| (m), δ_pos = |x − x_sp| + |y − y_sp| (m).
#[inline]
pub fn measures(st: &VehicleState) -> [f64; 3] {
    let b = &st.body;
    let sp = &st.inputs.setpoint.p_W;
    [
        b.w_B.x.abs() + b.w_B.y.abs(),
        (b.p_W.z - sp.z).abs(),
        (b.p_W.x - sp.x).abs() + (b.p_W.y - sp.y).abs(),
    ]
}
