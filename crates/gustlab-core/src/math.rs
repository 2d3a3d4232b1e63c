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
