//! Small linear-algebra vocabulary on top of nalgebra (f64 throughout).

pub use nalgebra::{Matrix3, Quaternion, UnitQuaternion, Vector3};

pub type Vec3 = Vector3<f64>;
pub type Mat3 = Matrix3<f64>;
pub type Quat = UnitQuaternion<f64>;

/// Degrees → radians.
#[inline]
pub fn deg_to_rad(deg: f64) -> f64 {
    deg.to_radians()
}

/// Roll, pitch, yaw (Z-Y-X intrinsic, radians) of `q_WB`.
#[inline]
pub fn euler_rpy(q_WB: &Quat) -> (f64, f64, f64) {
    q_WB.euler_angles()
}

/// `q_WB` from roll, pitch, yaw (Z-Y-X intrinsic, radians).
#[inline]
pub fn quat_from_rpy(roll: f64, pitch: f64, yaw: f64) -> Quat {
    Quat::from_euler_angles(roll, pitch, yaw)
}

/// Tilt of the body z axis from world z, radians (0 = level, π = upside down).
#[inline]
pub fn tilt_angle(q_WB: &Quat) -> f64 {
    let z_W = q_WB * Vec3::z();
    z_W.z.clamp(-1.0, 1.0).acos()
}

/// Rotation matrix R_WB of the *normalised* quaternion q / |q| (w, x, y, z), without a square
/// root: R = I + s·[…] with s = 2/|q|². Rotating with R (R·v_B, Rᵀ·v_W) costs 9 multiply-adds
/// per vector instead of a quaternion sandwich, so the dynamics build R once per evaluation.
/// A zero or non-finite q gives a non-finite R (the step is then flagged as diverged).
#[inline]
pub fn rotation_matrix(q: &Quaternion<f64>) -> Mat3 {
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let s = 2.0 / (w * w + x * x + y * y + z * z);
    let (xs, ys, zs) = (x * s, y * s, z * s);
    let (wx, wy, wz) = (w * xs, w * ys, w * zs);
    let (xx, xy, xz) = (x * xs, x * ys, x * zs);
    let (yy, yz, zz) = (y * ys, y * zs, z * zs);
    Mat3::new(
        1.0 - (yy + zz),
        xy - wz,
        xz + wy, //
        xy + wz,
        1.0 - (xx + zz),
        yz - wx, //
        xz - wy,
        yz + wx,
        1.0 - (xx + yy),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotation_matrix_matches_the_normalised_quaternion() {
        for q in [
            Quaternion::new(1.0, 0.0, 0.0, 0.0),
            Quaternion::new(0.3, -1.2, 0.7, 2.0),
            Quaternion::new(-0.1, 0.2, -0.3, 0.05),
        ] {
            let r = rotation_matrix(&q);
            let want = Quat::new_normalize(q).to_rotation_matrix().into_inner();
            assert!((r - want).abs().max() < 1e-15, "{q:?}");
        }
    }
}
