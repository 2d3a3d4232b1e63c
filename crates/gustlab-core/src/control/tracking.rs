//! What the tracking controllers (`se3`, `indi`) share, written once over [`Real`]: small vector
//! algebra, the position loops with their speed leash and integral, the stick acceleration of the
//! hold modes, the geometric attitude and rate errors of Lee, Leok & McClamroch (2010) and the
//! stick rates of rate mode. Each controller's module documents the equations it builds from these.

use super::controller::InputsOf;
use crate::config::{ControlConfig, PidGains};
use crate::simd::real::{Mask, Real};

/// The rotation matrix (rows) of a quaternion (w, x, y, z) of any non-zero norm.
#[inline(always)]
pub(crate) fn rotation_of<R: Real>(q: [R; 4]) -> [[R; 3]; 3] {
    let [w, x, y, z] = q;
    let s = R::splat(2.0) / (w * w + x * x + y * y + z * z);
    let one = R::splat(1.0);
    [
        [one - s * (y * y + z * z), s * (x * y - w * z), s * (x * z + w * y)],
        [s * (x * y + w * z), one - s * (x * x + z * z), s * (y * z - w * x)],
        [s * (x * z - w * y), s * (y * z + w * x), one - s * (x * x + y * y)],
    ]
}

/// Column `j` of a rotation matrix given by rows (body axis `j` in the world frame).
#[inline(always)]
pub(crate) fn column<R: Real>(r: &[[R; 3]; 3], j: usize) -> [R; 3] {
    [r[0][j], r[1][j], r[2][j]]
}

#[inline(always)]
pub(crate) fn cross<R: Real>(a: [R; 3], b: [R; 3]) -> [R; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[inline(always)]
pub(crate) fn dot<R: Real>(a: [R; 3], b: [R; 3]) -> R {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// `a` scaled to unit norm, or `fallback` when its norm is below 1e-9.
#[inline(always)]
pub(crate) fn unit_or<R: Real>(a: [R; 3], fallback: [f64; 3]) -> [R; 3] {
    let n = dot(a, a).sqrt();
    let tiny = n.lt(R::splat(1e-9));
    let inv = R::splat(1.0) / n;
    std::array::from_fn(|i| R::select(tiny, R::splat(fallback[i]), a[i] * inv))
}

/// The leash of a PD pair on the error `e` (norm `n`): `(scale, integrate)`, scale ≤ 1 bringing
/// the error to kd·v_max/kp, and whether the integral runs (not while limited).
#[inline(always)]
fn leash<R: Real>(n: R, kp: f64, kd: f64, v_max: f64) -> (R, R::Mask) {
    if !(kp > 0.0 && kd > 0.0) {
        return (R::splat(1.0), R::Mask::splat(true));
    }
    let e_max = R::splat(kd * v_max / kp);
    let active = n.gt(e_max) & n.is_finite();
    (R::select(active, e_max / n, R::splat(1.0)), !active)
}

/// Gains and limits of the position loops of a tracking controller.
#[derive(Clone, Copy, Debug)]
pub(crate) struct PositionLoops {
    /// Horizontal PID (kp 1/s², ki 1/s³, kd 1/s).
    pub horizontal: PidGains,
    /// Vertical PID.
    pub vertical: PidGains,
    /// Clamp of each integral term, m/s².
    pub integral_limit_mps2: f64,
    /// Approach-speed leashes, m/s.
    pub max_horizontal_speed_mps: f64,
    pub max_vertical_speed_mps: f64,
}

/// The position loops' acceleration command, world, m/s² (before any clamp):
/// ```text
/// e   = p_r − p  (horizontal part limited in norm to kd·max_horizontal_speed/kp,
///                 vertical to kd·max_vertical_speed/kp; the integral holds while limited and
///                 while |v_r − v| exceeds half that speed)
/// I  += e·dt,    |ki·I| ≤ integral_limit_mps2 per axis   (only where ki > 0)
/// a_c = a_r + kp·e + ki·I + kd·(v_r − v)
/// ```
#[inline(always)]
pub(crate) fn position_accel<R: Real>(
    c: &PositionLoops,
    dt: f64,
    integral_m_s: &mut [R; 3],
    x: &InputsOf<R>,
) -> [R; 3] {
    let s = R::splat;
    let (ph, pv) = (c.horizontal, c.vertical);
    let mut e: [R; 3] = std::array::from_fn(|i| x.ref_p_W[i] - x.p_W[i]);
    let (scale_h, run_h) = leash(
        (e[0] * e[0] + e[1] * e[1]).sqrt(),
        ph.kp,
        ph.kd,
        c.max_horizontal_speed_mps,
    );
    let (scale_v, run_v) = leash(e[2].abs(), pv.kp, pv.kd, c.max_vertical_speed_mps);
    e = [e[0] * scale_h, e[1] * scale_h, e[2] * scale_v];
    // The integral also holds while the vehicle approaches at more than half the leash speed
    // (a climb's approach would otherwise wind it up into an overshoot).
    let ev: [R; 3] = std::array::from_fn(|i| x.ref_v_W[i] - x.v_W[i]);
    let run_h =
        run_h & (ev[0] * ev[0] + ev[1] * ev[1]).lt(s(0.25 * c.max_horizontal_speed_mps * c.max_horizontal_speed_mps));
    let run_v = run_v & ev[2].abs().lt(s(0.5 * c.max_vertical_speed_mps));
    let gains = [ph, ph, pv];
    let run = [run_h, run_h, run_v];
    let mut a_c = [s(0.0); 3];
    for i in 0..3 {
        let gi = gains[i];
        if gi.ki > 0.0 {
            let lim = c.integral_limit_mps2 / gi.ki;
            let next = (integral_m_s[i] + e[i] * s(dt)).clamp_to(-lim, lim);
            integral_m_s[i] = R::select(run[i], next, integral_m_s[i]).finite_or(0.0);
        }
        a_c[i] = x.ref_a_W[i] + s(gi.kp) * e[i] + s(gi.ki) * integral_m_s[i] + s(gi.kd) * ev[i];
    }
    a_c
}

/// The horizontal acceleration (world, m/s²) of the stick attitude when keep_position is off:
/// roll, pitch = stick × max_tilt in the vehicle's heading frame (body x projected on the ground).
#[inline(always)]
pub(crate) fn stick_accel_xy<R: Real>(cfg: &ControlConfig, g: f64, r: &[[R; 3]; 3], x: &InputsOf<R>) -> [R; 2] {
    let s = R::splat;
    let tilt = cfg.max_tilt_deg.to_radians();
    let roll = x.manual[1].clamp_to(-1.0, 1.0) * s(tilt);
    let pitch = x.manual[2].clamp_to(-1.0, 1.0) * s(tilt);
    let a_f = s(g) * pitch.map(f64::tan);
    let a_l = -s(g) * roll.map(f64::tan) / pitch.map(f64::cos);
    let h = unit_or([r[0][0], r[1][0], s(0.0)], [1.0, 0.0, 0.0]);
    [h[0] * a_f - h[1] * a_l, h[1] * a_f + h[0] * a_l]
}

/// The geometric attitude and rate errors (e_R, e_Ω), body frame, of the desired attitude whose
/// thrust axis is along `f_w` (world) at heading `psi` (rad):
/// ```text
/// b₃ = f_w/|f_w|,  b₂ = b₃ × (cos ψ, sin ψ, 0) / |…|,  b₁ = b₂ × b₃,  R_d = [b₁ b₂ b₃]
/// e_R = ½·(R_dᵀR − RᵀR_d)^∨
/// ```
/// With `jerk` = (m·j_r, |f_w| floor) the desired rates follow the reference jerk:
/// ḃ₃ = m·(j_r − (b₃·j_r)·b₃)/|F|, Ω_d = (−b₂·ḃ₃, b₁·ḃ₃, 0) in the desired frame and
/// e_Ω = ω − RᵀR_d·Ω_d; without it e_Ω = ω.
#[inline(always)]
pub(crate) fn attitude_errors<R: Real>(
    f_w: [R; 3],
    psi: R,
    r: &[[R; 3]; 3],
    w: [R; 3],
    jerk: Option<([R; 3], R)>,
) -> ([R; 3], [R; 3]) {
    let s = R::splat;
    let b3 = unit_or(f_w, [0.0, 0.0, 1.0]);
    let b2 = unit_or(
        cross(b3, [psi.map(f64::cos), psi.map(f64::sin), s(0.0)]),
        [0.0, 1.0, 0.0],
    );
    let b1 = cross(b2, b3);
    // E = R_dᵀR: E[i][j] = b_i · r_j; e_R = ½ (E − Eᵀ)^∨.
    let (r1, r2, r3) = (column(r, 0), column(r, 1), column(r, 2));
    let e_r = [
        s(0.5) * (dot(b3, r2) - dot(b2, r3)),
        s(0.5) * (dot(b1, r3) - dot(b3, r1)),
        s(0.5) * (dot(b2, r1) - dot(b1, r2)),
    ];
    let e_w = match jerk {
        Some((jr, k_f)) => {
            let b3j = dot(b3, jr);
            let b3_dot: [R; 3] = std::array::from_fn(|i| (jr[i] - b3j * b3[i]) * k_f);
            let (wd1, wd2) = (-dot(b2, b3_dot), dot(b1, b3_dot));
            let wd_w: [R; 3] = std::array::from_fn(|i| b1[i] * wd1 + b2[i] * wd2);
            [w[0] - dot(r1, wd_w), w[1] - dot(r2, wd_w), w[2] - dot(r3, wd_w)]
        }
        None => w,
    };
    (e_r, e_w)
}

/// Gains of the attitude law α = −K_R·e_R − K_Ω·e_Ω (1/s², 1/s; roll/pitch and yaw).
#[derive(Clone, Copy, Debug)]
pub(crate) struct AttitudeGains {
    pub kr: f64,
    pub kw: f64,
    pub yaw_kr: f64,
    pub yaw_kw: f64,
    /// Body-rate command at full stick in rate mode, rad/s.
    pub max_rate_rad_s: f64,
}

/// The desired angular acceleration, body, rad/s²: the attitude law from the errors, or in rate
/// mode (keep_attitude off) −K_Ω·(ω − ω_c) with ω_c = sticks × (max_rate, max_rate, max_yaw_rate).
#[inline(always)]
pub(crate) fn angular_accel<R: Real>(
    k: &AttitudeGains,
    cfg: &ControlConfig,
    errors: Option<([R; 3], [R; 3])>,
    w: [R; 3],
    manual: &[R; 4],
) -> [R; 3] {
    let s = R::splat;
    match errors {
        Some((e_r, e_w)) => [
            s(-k.kr) * e_r[0] - s(k.kw) * e_w[0],
            s(-k.kr) * e_r[1] - s(k.kw) * e_w[1],
            s(-k.yaw_kr) * e_r[2] - s(k.yaw_kw) * e_w[2],
        ],
        None => {
            let w_c = [
                manual[1].clamp_to(-1.0, 1.0) * s(k.max_rate_rad_s),
                manual[2].clamp_to(-1.0, 1.0) * s(k.max_rate_rad_s),
                manual[3].clamp_to(-1.0, 1.0) * s(cfg.max_yaw_rate_deg_s.to_radians()),
            ];
            [
                s(-k.kw) * (w[0] - w_c[0]),
                s(-k.kw) * (w[1] - w_c[1]),
                s(-k.yaw_kw) * (w[2] - w_c[2]),
            ]
        }
    }
}
